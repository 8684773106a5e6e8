//! Four neighbouring bins at once. The estimators do the same arithmetic
//! at every bin, and a matrix keeps each pair's bins next to each other,
//! so four bins load as one vector and every operation below runs on all
//! four in one instruction (AVX2), where the scalar code ran it four times.
//!
//! Each lane does exactly what `num_complex` does for one `Complex64`, in
//! the same order (a product's parts as `a.re b.re - a.im b.im` and
//! `a.re b.im + a.im b.re`, a quotient through the divisor's squared
//! norm), and nothing is fused: so each lane gives the bits the scalar
//! code gives for its bin, which the kernels' tests check.

use std::ops::{Add, Div, Mul, Neg, Sub};

use rustfft::num_complex::Complex64;

use crate::pipeline::csd::CsdMatrix;

/// Bins per group.
pub(super) const L: usize = 4;

/// One f64 per bin of a group.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct F4(pub(super) [f64; L]);

macro_rules! lanewise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for F4 {
            type Output = F4;
            #[inline(always)]
            fn $method(self, o: F4) -> F4 {
                let (a, b) = (self.0, o.0);
                F4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl Neg for F4 {
    type Output = F4;
    #[inline(always)]
    fn neg(self) -> F4 {
        let a = self.0;
        F4([-a[0], -a[1], -a[2], -a[3]])
    }
}

/// One flag per bin of a group.
pub(super) type Mask = [bool; L];

impl F4 {
    #[inline(always)]
    pub(super) fn splat(x: f64) -> F4 {
        F4([x; L])
    }

    #[inline(always)]
    pub(super) fn abs(self) -> F4 {
        let a = self.0;
        F4([a[0].abs(), a[1].abs(), a[2].abs(), a[3].abs()])
    }

    /// `self > o`, per lane (false where either is NaN).
    #[inline(always)]
    pub(super) fn gt(self, o: F4) -> Mask {
        let (a, b) = (self.0, o.0);
        [a[0] > b[0], a[1] > b[1], a[2] > b[2], a[3] > b[3]]
    }

    /// `self < o`, per lane (false where either is NaN).
    #[inline(always)]
    pub(super) fn lt(self, o: F4) -> Mask {
        let (a, b) = (self.0, o.0);
        [a[0] < b[0], a[1] < b[1], a[2] < b[2], a[3] < b[3]]
    }

    /// `self == 0`, per lane (either sign).
    #[inline(always)]
    pub(super) fn is_zero(self) -> Mask {
        let a = self.0;
        [a[0] == 0.0, a[1] == 0.0, a[2] == 0.0, a[3] == 0.0]
    }

    /// `a` where `m`, else `b`.
    #[inline(always)]
    pub(super) fn select(m: Mask, a: F4, b: F4) -> F4 {
        let (x, y) = (a.0, b.0);
        F4([
            if m[0] { x[0] } else { y[0] },
            if m[1] { x[1] } else { y[1] },
            if m[2] { x[2] } else { y[2] },
            if m[3] { x[3] } else { y[3] },
        ])
    }
}

#[inline(always)]
pub(super) fn and(a: Mask, b: Mask) -> Mask {
    [a[0] & b[0], a[1] & b[1], a[2] & b[2], a[3] & b[3]]
}

#[inline(always)]
pub(super) fn or(a: Mask, b: Mask) -> Mask {
    [a[0] | b[0], a[1] | b[1], a[2] | b[2], a[3] | b[3]]
}

#[inline(always)]
pub(super) fn any(m: Mask) -> bool {
    m[0] | m[1] | m[2] | m[3]
}

/// One complex number per bin of a group.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct C4 {
    pub(super) re: F4,
    pub(super) im: F4,
}

impl C4 {
    #[inline(always)]
    pub(super) fn splat(z: Complex64) -> C4 {
        C4 {
            re: F4::splat(z.re),
            im: F4::splat(z.im),
        }
    }

    /// 1 + 0i, as nalgebra's `T::one()`.
    #[inline(always)]
    pub(super) fn one() -> C4 {
        C4::splat(Complex64::new(1.0, 0.0))
    }

    #[inline(always)]
    pub(super) fn conj(self) -> C4 {
        C4 {
            re: self.re,
            im: -self.im,
        }
    }

    #[inline(always)]
    pub(super) fn norm_sqr(self) -> F4 {
        self.re * self.re + self.im * self.im
    }

    /// `num_complex`'s `inv`: `(re / |z|^2, -im / |z|^2)`.
    #[inline(always)]
    pub(super) fn inv(self) -> C4 {
        let n = self.norm_sqr();
        C4 {
            re: self.re / n,
            im: -self.im / n,
        }
    }

    /// The real part of `self * o` alone (the same bits as the product's).
    #[inline(always)]
    pub(super) fn mul_re(self, o: C4) -> F4 {
        self.re * o.re - self.im * o.im
    }

    /// `self * x` for a real x (`Complex * f64`).
    #[inline(always)]
    pub(super) fn scale(self, x: F4) -> C4 {
        C4 {
            re: self.re * x,
            im: self.im * x,
        }
    }

    /// `norm1`: `|re| + |im|`, by which nalgebra picks its pivots.
    #[inline(always)]
    pub(super) fn norm1(self) -> F4 {
        self.re.abs() + self.im.abs()
    }

    /// Zero in both parts, per lane (`num_traits`' `is_zero`).
    #[inline(always)]
    pub(super) fn is_zero(self) -> Mask {
        and(self.re.is_zero(), self.im.is_zero())
    }

    #[inline(always)]
    pub(super) fn select(m: Mask, a: C4, b: C4) -> C4 {
        C4 {
            re: F4::select(m, a.re, b.re),
            im: F4::select(m, a.im, b.im),
        }
    }

    /// Lane `l`.
    #[inline(always)]
    pub(super) fn lane(self, l: usize) -> Complex64 {
        Complex64::new(self.re.0[l], self.im.0[l])
    }
}

impl Add for C4 {
    type Output = C4;
    #[inline(always)]
    fn add(self, o: C4) -> C4 {
        C4 {
            re: self.re + o.re,
            im: self.im + o.im,
        }
    }
}

impl Sub for C4 {
    type Output = C4;
    #[inline(always)]
    fn sub(self, o: C4) -> C4 {
        C4 {
            re: self.re - o.re,
            im: self.im - o.im,
        }
    }
}

impl Neg for C4 {
    type Output = C4;
    #[inline(always)]
    fn neg(self) -> C4 {
        C4 {
            re: -self.re,
            im: -self.im,
        }
    }
}

impl Mul for C4 {
    type Output = C4;
    #[inline(always)]
    fn mul(self, o: C4) -> C4 {
        C4 {
            re: self.re * o.re - self.im * o.im,
            im: self.re * o.im + self.im * o.re,
        }
    }
}

impl Div for C4 {
    type Output = C4;
    /// `num_complex`'s quotient.
    #[inline(always)]
    fn div(self, o: C4) -> C4 {
        let n = o.norm_sqr();
        C4 {
            re: (self.re * o.re + self.im * o.im) / n,
            im: (self.im * o.re - self.re * o.im) / n,
        }
    }
}

/// A group's full matrices, `s[a * c + b]` = `S_ab` at its four bins:
/// loaded once, read by every kernel of the group.
pub(super) struct Tile4 {
    pub(super) c: usize,
    pub(super) s: Vec<C4>,
}

impl Tile4 {
    pub(super) fn new() -> Self {
        Tile4 {
            c: 0,
            s: Vec::new(),
        }
    }

    /// Bins `k .. k + 4` of `m` (compiled for AVX2 where the CPU has it).
    pub(super) fn load(&mut self, m: &CsdMatrix, k: usize) {
        #[cfg(target_arch = "x86_64")]
        if crate::pipeline::spectra::wide_simd() {
            #[target_feature(enable = "avx2,fma")]
            fn wide(t: &mut Tile4, m: &CsdMatrix, k: usize) {
                t.load_kernel(m, k)
            }
            // SAFETY: wide_simd() checked that the CPU has AVX2 and FMA.
            return unsafe { wide(self, m, k) };
        }
        self.load_kernel(m, k)
    }

    /// A tile of `c` channels from four full matrices (row-major), one a
    /// lane: for the tests, which compare each lane with the scalar code.
    #[cfg(test)]
    pub(super) fn from_lanes(mats: &[Vec<Complex64>], c: usize) -> Tile4 {
        Tile4 {
            c,
            s: (0..c * c)
                .map(|x| C4 {
                    re: F4(std::array::from_fn(|l| mats[l][x].re)),
                    im: F4(std::array::from_fn(|l| mats[l][x].im)),
                })
                .collect(),
        }
    }

    /// The bins `bins` of `m`, one a lane, neighbours or not.
    pub(super) fn load_bins(&mut self, m: &CsdMatrix, bins: [usize; L]) {
        if (1..L).all(|l| bins[l] == bins[0] + l) {
            return self.load(m, bins[0]);
        }
        let c = m.channels();
        self.c = c;
        self.s.resize(c * c, C4::default());
        for a in 0..c {
            for b in a..c {
                let z: [Complex64; L] = std::array::from_fn(|l| m.get(bins[l], a, b));
                let z = C4 {
                    re: F4(z.map(|z| z.re)),
                    im: F4(z.map(|z| z.im)),
                };
                self.s[a * c + b] = z;
                self.s[b * c + a] = z.conj();
            }
        }
    }

    #[inline(always)]
    fn load_kernel(&mut self, m: &CsdMatrix, k: usize) {
        let c = m.channels();
        if self.c != c || self.s.len() != c * c {
            self.c = c;
            self.s = vec![C4::default(); c * c];
        }
        // Every entry is written below, the upper triangle and its mirror.
        for a in 0..c {
            for b in a..c {
                let (re, im) = m.lanes(k, a, b);
                let z = C4 {
                    re: F4(re),
                    im: F4(im),
                };
                self.s[a * c + b] = z;
                self.s[b * c + a] = z.conj();
            }
        }
    }

    #[inline(always)]
    pub(super) fn get(&self, a: usize, b: usize) -> C4 {
        self.s[a * self.c + b]
    }
}
