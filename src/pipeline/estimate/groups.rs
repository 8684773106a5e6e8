//! Pass one (see `bins.rs`) over a group of four neighbouring bins, on
//! the four-lane kernels of `quad.rs`: what `estimate_bin` and
//! `response_terms` write for each bin, the same bits, in about a third
//! of the time. A group one of whose bins takes a rarer path (a zero
//! pivot, a singular pair, the exact noise kernel, a two-sensor huddle's
//! response) is left to the bin-by-bin code.

use nalgebra::Matrix3;
use rustfft::num_complex::Complex64;

use super::bin_plan::{BinPlan, MULTI, MULTI_PROD, ROW, THREE, THREE_PROD, TWO};
use super::lanes::{C4, F4, L, Tile4};
use super::quad::{Inverse4, add_response4, noise4, pair_inverse4, sleeman4};
use super::response::ResponsePlan;
use super::{Layout, RESPONSE_MIN_SNR};

/// Whether groups can serve this plan: a two-sensor huddle's responses
/// come from another formula, left to the bin-by-bin code.
pub(super) fn groups_serve(plan: &BinPlan) -> bool {
    plan.responses.iter().flatten().all(|p| !p.pair_only)
}

/// What one group found: its bins' rows and flags go straight to pass
/// one's, its responses' terms wait for the group to be done.
pub(super) struct Group<'a> {
    /// Four rows of `channels * ROW`, as pass one's.
    pub(super) rows: &'a mut [f64],
    /// Four rows of one flag per sensor.
    pub(super) ill: &'a mut [bool],
    /// Per response plan, the terms found (appended on success only).
    pub(super) good: &'a mut [Vec<(usize, Matrix3<Complex64>)>],
}

crate::pipeline::spectra::dispatch!(
    /// Pass one at bins `k .. k + 4` (the matrices in `t`); `fit` says
    /// which of them the responses are fit over. False, with `rows` and
    /// `ill` in an unknown state and `good` untouched, where a bin takes a
    /// rarer path. Compiled for AVX2 where the CPU has it.
    pass_one_group,
    pass_one_group_wide,
    pass_one_group_kernel,
    (
        t: &Tile4,
        k: usize,
        layout: &Layout,
        plan: &BinPlan,
        inverses: &mut Vec<Inverse4>,
        psd: &[Vec<f64>],
        fit: [bool; L],
        out: Group
    ) -> bool
);

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pass_one_group_kernel(
    t: &Tile4,
    k: usize,
    layout: &Layout,
    plan: &BinPlan,
    inverses: &mut Vec<Inverse4>,
    psd: &[Vec<f64>],
    fit: [bool; L],
    out: Group,
) -> bool {
    let channels = layout.channels();
    let sensors = layout.sensors.len();
    inverses.resize(plan.inverses.len(), Inverse4::default());
    for (&(oj, ok, n), inv) in plan.inverses.iter().zip(inverses.iter_mut()) {
        let found = match n {
            2 => pair_inverse4::<2>(t, oj, ok, inv),
            _ => pair_inverse4::<3>(t, oj, ok, inv),
        };
        if !found {
            return false;
        }
    }
    let put = |rows: &mut [f64], a: usize, what: usize, v: F4| {
        for l in 0..L {
            rows[(l * channels + a) * ROW + what] = v.0[l];
        }
    };
    for (i, s) in layout.sensors.iter().enumerate() {
        for (c, pairs) in plan.three_pairs[i].iter().enumerate() {
            let a = s.offset + c;
            if pairs.is_empty() {
                if let Some(b) = plan.two_sensor[i][c] {
                    let (aa, ab) = (t.get(a, a), t.get(a, b));
                    for l in 0..L {
                        out.rows[(l * channels + a) * ROW + TWO] = aa.re.0[l] - ab.lane(l).norm();
                    }
                }
                continue;
            }
            let (mut sum, mut prod) = (F4::default(), F4::default());
            for &(j, l) in pairs {
                let b = layout.sensors[j].offset + c;
                let d = layout.sensors[l].offset + c;
                let (n, p) = sleeman4(|x, y| t.get(x, y), a, b, d);
                sum = sum + n;
                prod = prod + p;
            }
            let len = F4::splat(pairs.len() as f64);
            put(out.rows, a, THREE, sum / len);
            put(out.rows, a, THREE_PROD, prod / len);
        }
        let pairs = &plan.multi_pairs[i];
        if pairs.is_empty() {
            continue;
        }
        let n = s.channels.len();
        let len = F4::splat(pairs.len() as f64);
        let (mut est, mut prod) = ([F4::default(); 3], [F4::default(); 3]);
        for (&(j, l), &x) in pairs.iter().zip(&plan.inverse_of[i]) {
            let (oj, ol) = (layout.sensors[j].offset, layout.sensors[l].offset);
            let inv = &inverses[x];
            let (noise, uv) = match n {
                2 => match noise4::<2>(t, &inv.inv, s.offset, oj, ol) {
                    Some((x, p)) => ([x[0], x[1], F4::default()], [p[0], p[1], F4::default()]),
                    None => return false,
                },
                _ => match noise4::<3>(t, &inv.inv, s.offset, oj, ol) {
                    Some(r) => r,
                    None => return false,
                },
            };
            for (lane, ill) in inv.ill.iter().enumerate() {
                out.ill[lane * sensors + i] |= ill;
            }
            for c in 0..n {
                est[c] = est[c] + noise[c] / len;
                prod[c] = prod[c] + uv[c] / len;
            }
        }
        for c in 0..n {
            put(out.rows, s.offset + c, MULTI, est[c]);
            put(out.rows, s.offset + c, MULTI_PROD, prod[c]);
        }
    }
    if !fit.contains(&true) {
        return true;
    }
    // The responses' terms, kept apart until every plan is done.
    let mut found: Vec<(usize, usize, Matrix3<Complex64>)> = Vec::new();
    for (x, response) in plan.responses.iter().enumerate() {
        let Some(p) = response else { continue };
        let dominated: [bool; L] = std::array::from_fn(|l| {
            let row = &out.rows[l * channels * ROW..(l + 1) * channels * ROW];
            let noise = |a: usize| plan.has_multi[a].then(|| row[a * ROW + MULTI]);
            fit[l] && dominated(p, k + l, psd, noise)
        });
        if !dominated.contains(&true) {
            continue;
        }
        let Some(sum) = response_sum(t, p) else {
            return false;
        };
        for (l, _) in dominated.iter().enumerate().filter(|(_, d)| **d) {
            let m = Matrix3::from_fn(|r, c| sum[r][c].lane(l));
            found.push((x, k + l, m));
        }
    }
    for (x, k, m) in found {
        out.good[x].push((k, m));
    }
    true
}

/// `response_terms`' test: the motion dominates the noise of every
/// channel of both sensors at bin k (never at bin 0).
#[inline(always)]
fn dominated(
    p: &ResponsePlan,
    k: usize,
    psd: &[Vec<f64>],
    noise: impl Fn(usize) -> Option<f64>,
) -> bool {
    let low = |a: usize, nz: f64| nz > 0.0 && (psd[a][k] - nz) >= RESPONSE_MIN_SNR * nz;
    let mut chans = (p.oi..p.oi + p.n).chain(p.oj..p.oj + p.n);
    k > 0 && chans.all(|a| noise(a).is_some_and(|nz| low(a, nz)))
}

/// `response_terms`' mean of `S_ik S_jk^-1` over the thirds, as a 3 x 3
/// (zero-padded for biaxial sensors); None where a lane's is singular.
#[inline(always)]
fn response_sum(t: &Tile4, p: &ResponsePlan) -> Option<[[C4; 3]; 3]> {
    let mut sum = [[C4::default(); 3]; 3];
    for &ot in &p.thirds {
        let found = match p.n {
            2 => add_response4::<2>(t, (p.oi, p.oj, ot), &mut sum),
            _ => add_response4::<3>(t, (p.oi, p.oj, ot), &mut sum),
        };
        if !found {
            return None;
        }
    }
    let len = C4::splat(Complex64::new(p.thirds.len() as f64, 0.0));
    for row in &mut sum {
        for v in row {
            *v = *v / len;
        }
    }
    Some(sum)
}

#[cfg(test)]
pub(super) mod tests {
    use std::sync::Arc;

    use rand::{RngExt, SeedableRng};

    use super::super::{Estimates, Fit, Layout, estimate_in};
    use crate::config::Config;
    use crate::pipeline::csd::{CsdMatrix, CsdSum};
    use crate::pipeline::spectra::Spectrum;

    /// A huddle of sensors with these channel counts, at 200 Hz with
    /// segments of 256.
    pub(in crate::pipeline::estimate) fn layout(counts: &[usize]) -> Layout {
        let mut text = String::from("name = \"t\"\nsample_rate_hz = 200.0\n");
        for (i, n) in counts.iter().enumerate() {
            let channels = ["\"x\"", "\"y\"", "\"z\""][..*n].join(", ");
            text += &format!(
                "[[sensor]]\nname = \"s{i}\"\nchannels = [{channels}]\nformat = \"binary\"\nport = \"/dev/ttyUSB{i}\"\n"
            );
        }
        text += "[spectra]\nsegment_len = 256\n[output]\nbands_hz = [[1.0, 50.0]]\n";
        let config = Config::parse(&text, std::path::Path::new("t.toml")).expect("a valid config");
        Layout::new(&config)
    }

    /// The averaged matrix of 40 segments: every channel feels one
    /// component of a common motion (`snr` times its own noise), with a
    /// little of the others; with `snr` 0, noise alone. Channel 4 is dead
    /// (all zero) at bins 10 to 13 where `dead`.
    fn matrix(layout: &Layout, snr: f64, seed: u64, dead: bool) -> CsdMatrix {
        let (bins, channels) = (129, layout.channels());
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let gain: Vec<[f64; 3]> = (layout.sensors.iter())
            .flat_map(|s| 0..s.channels.len())
            .map(|c| {
                std::array::from_fn(
                    |m| if m == c { 1.0 } else { 0.05 } * rng.random_range(0.5..1.5),
                )
            })
            .collect();
        let mut sum = CsdSum::new(bins, channels);
        let mut x = Spectrum {
            re: vec![0.0; channels * bins],
            im: vec![0.0; channels * bins],
        };
        for _ in 0..40 {
            for k in 0..bins {
                let motion: [(f64, f64); 3] = std::array::from_fn(|_| {
                    (rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
                });
                for (a, g) in gain.iter().enumerate() {
                    let (mut re, mut im) = (0.0, 0.0);
                    for (m, w) in motion.iter().zip(g) {
                        re += snr * m.0 * w;
                        im += snr * m.1 * w;
                    }
                    x.re[a * bins + k] = re + rng.random_range(-1.0..1.0);
                    x.im[a * bins + k] = im + rng.random_range(-1.0..1.0);
                    if dead && a == 4 && (10..14).contains(&k) {
                        (x.re[a * bins + k], x.im[a * bins + k]) = (0.0, 0.0);
                    }
                }
            }
            sum.add(&x);
        }
        let freqs: Vec<f64> = (0..bins).map(|k| k as f64 * 200.0 / 256.0).collect();
        sum.density(&vec![1e-3; bins], &freqs)
    }

    /// Every number of an estimate, as bits (NaN as one).
    fn bits(e: &Estimates) -> Vec<u64> {
        let b = |v: &f64| {
            if v.is_nan() {
                0x7ff8_0000_0000_0000
            } else {
                v.to_bits()
            }
        };
        let mut out = Vec::new();
        let plain = [
            &e.psd,
            &e.three_channel,
            &e.three_channel_var,
            &e.two_sensor,
        ];
        for v in plain.iter().flat_map(|v| v.iter()) {
            out.extend(v.iter().map(b));
        }
        let optional = [
            &e.multi_axis,
            &e.multi_axis_var,
            &e.three_channel_rotated,
            &e.three_channel_rotated_var,
        ];
        for v in optional.iter().flat_map(|v| v.iter()) {
            out.push(v.is_some() as u64);
            out.extend(v.iter().flatten().map(b));
        }
        out.extend(e.ill_conditioned.iter().flatten().map(|&x| x as u64));
        for r in &e.relative {
            out.push(r.is_some() as u64);
            if let Some(r) = r {
                out.extend([r.rotation_deg, r.yaw_deg, r.time_offset_s].iter().map(b));
                out.extend(r.gain.iter().map(b));
                out.push(r.bins as u64);
            }
        }
        out
    }

    /// The estimates four bins at a time are the bin-by-bin ones, bit for
    /// bit: three, four and mixed sensors (biaxial ones, a two-sensor
    /// bound), motion 40 dB over the noise and noise alone, a dead channel
    /// (singular matrices: those groups go bin by bin), bins in runs and
    /// alone.
    #[test]
    fn groups_give_the_bits_of_bin_by_bin() {
        let runs: Vec<usize> = (1..129).collect();
        let scattered: Vec<usize> = (1..129).filter(|k| k % 7 != 3).collect();
        for counts in [&[3, 3, 3][..], &[3, 3, 3, 3], &[3, 3, 2, 2, 2]] {
            let layout = layout(counts);
            for (snr, seed, dead) in [(100.0, 1, false), (0.0, 2, false), (100.0, 3, true)] {
                let m = Arc::new(matrix(&layout, snr, seed, dead));
                for wanted in [&runs, &scattered] {
                    let at = |groups| {
                        estimate_in(Arc::clone(&m), &layout, wanted, Fit::Over(wanted), groups)
                    };
                    let (fast, slow) = (at(true), at(false));
                    assert_eq!(bits(&fast), bits(&slow), "{counts:?}, snr {snr}");
                    if snr > 0.0 && counts.len() < 5 {
                        // The responses were fit (from the groups' terms).
                        assert!(fast.relative[1].is_some(), "{counts:?}");
                    }
                }
                // With the same responses, a bin's estimates (the
                // de-rotated one too) do not depend on its neighbours:
                // every bin, in runs, alone or in a last short group.
                let given = estimate_in(Arc::clone(&m), &layout, &runs, Fit::Over(&runs), true);
                let at = |wanted: &[usize]| {
                    let fit = Fit::Given(given.relative.clone());
                    estimate_in(Arc::clone(&m), &layout, wanted, fit, true)
                };
                let all = at(&runs);
                for wanted in [&scattered[..], &[5], &[7, 9, 30, 31, 90]] {
                    let part = at(wanted);
                    for &k in wanted {
                        let v = |e: &Estimates| -> Vec<u64> {
                            (e.three_channel_rotated.iter().flatten())
                                .chain(e.multi_axis.iter().flatten())
                                .chain(&e.three_channel)
                                .map(|x| x[k].to_bits())
                                .collect()
                        };
                        assert_eq!(v(&part), v(&all), "{counts:?}, bin {k}");
                    }
                }
            }
        }
    }
}
