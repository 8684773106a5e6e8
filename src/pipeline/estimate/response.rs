//! The relative response of each sensor against the first: which sensors'
//! spectra give `A_i A_j^-1` (the plan), its terms at the bins where the
//! motion dominates both sensors' noise, and the rotation, gains and time
//! offset fitted from them.

use nalgebra::Matrix3;
use rustfft::num_complex::Complex64;

use super::kernels::{Bin, multi_axis_bin, response_bin};
use super::{Layout, RESPONSE_MIN_SNR, RelativeResponse, SensorSlot};
use crate::pipeline::csd::CsdMatrix;
use crate::pipeline::frame::Frame;

/// What the relative response of sensor i against the first needs.
pub(super) struct ResponsePlan {
    pub(super) n: usize,
    pub(super) oi: usize,
    pub(super) oj: usize,
    /// The sensors k whose `S_ik S_jk^-1` are averaged: every third
    /// sensor of i's channel count; with none, j and i themselves (see
    /// [`response_plan`]).
    pub(super) thirds: Vec<usize>,
    /// Two sensors only: `thirds` are j and i.
    pub(super) pair_only: bool,
}

/// The plan of sensor i's response relative to the first sensor's. With
/// a third sensor k, `S_ik S_jk^-1 = A_i A_j^-1` exactly (k's noise is in
/// neither). With two sensors only, it is the mean of `S_ij S_jj^-1` (low
/// by j's noise-to-motion ratio) and `S_ii S_ji^-1` (high by i's): fit only
/// where the motion dominates both, it errs by half the difference of
/// those ratios (at most 1/(2 RESPONSE_MIN_SNR)).
pub(super) fn response_plan(layout: &Layout, i: usize) -> Option<ResponsePlan> {
    let j = 0;
    let (si, sj) = (&layout.sensors[i], &layout.sensors[j]);
    let n = si.channels.len();
    if i == j || n != sj.channels.len() || !(2..=3).contains(&n) {
        return None;
    }
    let mut thirds: Vec<usize> = (0..layout.sensors.len())
        .filter(|&k| k != i && k != j && layout.sensors[k].channels.len() == n)
        .map(|k| layout.sensors[k].offset)
        .collect();
    let pair_only = thirds.is_empty() && layout.sensors.len() == 2;
    if pair_only {
        thirds = vec![sj.offset, si.offset];
    }
    (!thirds.is_empty()).then_some(ResponsePlan {
        pair_only,
        n,
        oi: si.offset,
        oj: sj.offset,
        thirds,
    })
}

/// `M(f) = A_i A_j^-1 e^{-2 pi i f tau}` at bin k (as a 3x3, zero-padded
/// for biaxial sensors), where the motion dominates both sensors' noise.
pub(super) fn response_terms(
    bin: Bin,
    k: usize,
    p: &ResponsePlan,
    psd: &[Vec<f64>],
    noise: impl Fn(usize) -> Option<f64>,
) -> Option<Matrix3<Complex64>> {
    let low = |a: usize, nz: f64| nz > 0.0 && (psd[a][k] - nz) >= RESPONSE_MIN_SNR * nz;
    let dominated = k > 0
        && if p.pair_only {
            // Two sensors: what of each the other's channels do not
            // explain, `S_ii - S_ij S_jj^-1 S_ji`, is its own noise plus the
            // other's seen through the relative response: an upper bound
            // on both noises, whatever the turn or the gains.
            let residual = |a: usize, b: usize| -> [f64; 3] {
                match p.n {
                    2 => {
                        let [x, y] = multi_axis_bin::<2>(bin, a, b, b).0;
                        [x, y, 0.0]
                    }
                    _ => multi_axis_bin::<3>(bin, a, b, b).0,
                }
            };
            let (ri, rj) = (residual(p.oi, p.oj), residual(p.oj, p.oi));
            (0..p.n).all(|c| low(p.oi + c, ri[c]) && low(p.oj + c, rj[c]))
        } else {
            let chans = (p.oi..p.oi + p.n).chain(p.oj..p.oj + p.n);
            chans.into_iter().all(|a| match noise(a) {
                Some(nz) => low(a, nz),
                None => false,
            })
        };
    if !dominated {
        return None;
    }
    let mut sum = Matrix3::<Complex64>::zeros();
    for &ot in &p.thirds {
        match p.n {
            2 => {
                let x = response_bin::<2>(bin, p.oi, p.oj, ot)?;
                let mut view = sum.fixed_view_mut::<2, 2>(0, 0);
                view += x;
            }
            _ => sum += response_bin::<3>(bin, p.oi, p.oj, ot)?,
        }
    }
    Some(sum / Complex64::new(p.thirds.len() as f64, 0.0))
}

/// Rotation, gains and timing from the motion-dominated bins' `M(f)`.
pub(super) fn fit_response(
    m: &CsdMatrix,
    reference: &str,
    sensor: &SensorSlot,
    n: usize,
    good: Vec<(usize, Matrix3<Complex64>)>,
) -> Option<RelativeResponse> {
    if good.is_empty() {
        return None;
    }
    let df = m.freqs[1] - m.freqs[0];
    // Coarse delay from the phase step between neighbouring bins (no wrapping
    // for |tau| < 1 / (2 df)), then a least-squares fit of what is left.
    let mut step = Complex64::default();
    for w in good.windows(2) {
        if w[1].0 == w[0].0 + 1 {
            step += w[1].1.zip_fold(&w[0].1, Complex64::default(), |acc, a, b| {
                acc + a * b.conj()
            });
        }
    }
    let coarse = if step.norm() > 0.0 {
        -step.arg() / (2.0 * std::f64::consts::PI * df)
    } else {
        0.0
    };
    let derotated = |tau: f64| -> Matrix3<f64> {
        let mut acc = Matrix3::<f64>::zeros();
        for (k, mk) in &good {
            let turn = Complex64::from_polar(1.0, 2.0 * std::f64::consts::PI * m.freqs[*k] * tau);
            acc += (mk * turn).map(|v| v.re);
        }
        acc / good.len() as f64
    };
    let first = derotated(coarse);
    let (mut sfp, mut sff) = (0.0, 0.0);
    for (k, mk) in &good {
        let f = m.freqs[*k];
        let turn = Complex64::from_polar(1.0, 2.0 * std::f64::consts::PI * f * coarse);
        let c = (mk * turn).zip_fold(&first, Complex64::default(), |acc, a, b| acc + a * b);
        sfp += f * c.arg();
        sff += f * f;
    }
    let tau = coarse - sfp / sff / (2.0 * std::f64::consts::PI);
    let mreal = derotated(tau);

    let gain: Vec<f64> = (0..n).map(|r| mreal.row(r).norm()).collect();
    let mut normalised = mreal;
    for (r, g) in gain.iter().enumerate() {
        normalised.row_mut(r).scale_mut(1.0 / g);
    }
    if n == 2 {
        normalised[(2, 2)] = 1.0;
    }
    let proper = |x: &Matrix3<f64>| {
        let svd = x.svd(true, true);
        let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
        ((u * v_t).determinant() > 0.0, u, v_t, svd.singular_values)
    };
    let (is_rotation, u, v_t, singular) = proper(&normalised);
    // A reflection (a channel of reversed polarity, or too few segments) is
    // reported, not passed off as a turn: the channel whose sign flip makes
    // the matrix most nearly a rotation is named, and its rotation reported.
    let reflection = !is_rotation;
    let mut reversed_channel = None;
    let mut closest = u * v_t;
    if reflection {
        // Flipping one channel or another differs by a half turn (reversed
        // x is reversed y turned 180 degrees about z): sensors in a huddle
        // stand nearly aligned, so the flip giving the smallest turn wins.
        let best = (0..n)
            .filter_map(|c| {
                let mut flipped = normalised;
                flipped.row_mut(c).neg_mut();
                let (ok, u, v_t, _) = proper(&flipped);
                let rotation = u * v_t;
                ok.then(|| (-rotation.trace(), c, rotation))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        match best {
            Some((_, c, rotation)) => {
                reversed_channel = sensor.channels.get(c).cloned();
                closest = rotation;
            }
            None => {
                let mut flip = Matrix3::identity();
                let weakest = singular.imin();
                flip[(weakest, weakest)] = -1.0;
                closest = u * flip * v_t;
            }
        }
    }
    // M = Q_i Q_j^T maps j's readings to i's; i's orientation relative to
    // j is its transpose, told in the sensor's frame.
    let r = sensor.frame.apply(&closest.transpose());
    let rotation_deg = ((r.trace() - 1.0) / 2.0)
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees();
    let yaw = r[(1, 0)].atan2(r[(0, 0)]).to_degrees();
    let (pitch, roll) = if n == 3 {
        (
            Some((-r[(2, 0)]).clamp(-1.0, 1.0).asin().to_degrees()),
            Some(r[(2, 1)].atan2(r[(2, 2)]).to_degrees()),
        )
    } else {
        (None, None)
    };
    Some(RelativeResponse {
        reference: reference.to_string(),
        rotation_deg,
        yaw_deg: yaw,
        pitch_deg: pitch,
        roll_deg: roll,
        frame: sensor.frame.name(),
        azimuth_deg: matches!(sensor.frame, Frame::Enu(_)).then_some(-yaw),
        gain,
        time_offset_s: tau,
        bins: good.len(),
        reflection,
        reversed_channel,
        matrix: {
            let mut m = mreal;
            if n == 2 {
                m[(2, 2)] = 1.0;
            }
            m
        },
    })
}
