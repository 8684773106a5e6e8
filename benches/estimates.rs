//! The estimates alone, per bin: what one rolling update costs the
//! spectral worker, and what spectra.csv's estimates at every bin cost at
//! the end (issue #25 item 1: a lean kernel is about 345 ns per bin for
//! the noises, about 750 ns with variances and responses).
//!
//! Three triaxial sensors (the bundled config: 200 Hz, segment 4096),
//! turned and of different gains, that feel one three-component motion
//! 40 dB above their noise; 180 segments summed into the matrix. Times
//! `estimate` at the bands' 202 bins (a rolling update) and at all 2,049
//! (spectra.csv), the median of many calls, in ns per bin.
//!
//!     cargo bench --bench estimates

use std::sync::Arc;
use std::time::Instant;

use huddle::config::Config;
use huddle::pipeline::csd::CsdSum;
use huddle::pipeline::estimate::{Layout, estimate};
use huddle::pipeline::spectra::Spectrum;
use rand::{RngExt, SeedableRng};

/// The averaged matrix of `segments` random segments of the model above.
fn matrix(config: &Config, segments: usize) -> huddle::pipeline::csd::CsdMatrix {
    let bins = config.spectra.segment_len / 2 + 1;
    let channels: usize = config.sensor.iter().map(|s| s.channels.len()).sum();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(25);
    // Each channel's response to the three components of the motion.
    let gain: Vec<[f64; 3]> = (0..channels)
        .map(|a| {
            let mut g = [0.0; 3];
            for (c, v) in g.iter_mut().enumerate() {
                *v = if c == a % 3 { 1.0 } else { 0.05 } * rng.random_range(0.8..1.2);
            }
            g
        })
        .collect();
    let mut sum = CsdSum::new(bins, channels);
    let mut x = Spectrum {
        re: vec![0.0; channels * bins],
        im: vec![0.0; channels * bins],
    };
    for _ in 0..segments {
        for k in 0..bins {
            let motion: [(f64, f64); 3] =
                std::array::from_fn(|_| (rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)));
            for (a, g) in gain.iter().enumerate() {
                let (mut re, mut im) = (0.0, 0.0);
                for (m, w) in motion.iter().zip(g) {
                    re += m.0 * w;
                    im += m.1 * w;
                }
                x.re[a * bins + k] = re + 0.01 * rng.random_range(-1.0..1.0);
                x.im[a * bins + k] = im + 0.01 * rng.random_range(-1.0..1.0);
            }
        }
        sum.add(&x);
    }
    let scale = vec![1.0; bins];
    let freqs: Vec<f64> = (0..bins)
        .map(|k| k as f64 * config.sample_rate_hz / config.spectra.segment_len as f64)
        .collect();
    sum.density(&scale, &freqs)
}

/// The median ns per bin of `runs` estimates at `wanted`.
fn per_bin(
    m: &Arc<huddle::pipeline::csd::CsdMatrix>,
    layout: &Layout,
    wanted: &[usize],
    runs: usize,
) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            let e = estimate(Arc::clone(m), layout, wanted);
            std::hint::black_box(&e);
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(|a, b| a.total_cmp(b));
    times[runs / 2] * 1e9 / wanted.len() as f64
}

fn main() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = Config::from_file(&root.join("config/huddle.toml")).expect("the bundled config");
    let layout = Layout::new(&config);
    let m = Arc::new(matrix(&config, 180));
    let bands = huddle::pipeline::plan::band_bins(&config);
    let all: Vec<usize> = (0..m.bins()).collect();
    println!(
        "estimates, 3 triaxial sensors, {} cores (`lscpu` names the CPU)",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    for _ in 0..3 {
        println!(
            "  a rolling update ({} bins): {:.0} ns per bin;  spectra.csv ({} bins): {:.0} ns per bin",
            bands.len(),
            per_bin(&m, &layout, &bands, 301),
            all.len(),
            per_bin(&m, &layout, &all, 31)
        );
    }
}
