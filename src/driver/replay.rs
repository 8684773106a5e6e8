//! `huddle replay`: recorded data through the same pipeline the daemon
//! runs, as fast as possible or paced like live hardware. The data are a
//! fixture (board captures and their config) or miniSEED files, each sensor
//! a [`Source`], wired as the daemon wires its links ([`super::wiring`]).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::wiring::{Pulled, Wiring};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::format::wire::{BoardDecoder, WireFormat};
use crate::pipeline::SpectraEvery;
use crate::pipeline::align::Mismatch;
use crate::report::Record;
use crate::sink::outputs::Outputs;
use crate::source::Peeked;
use crate::source::Source;
use crate::source::capture::CaptureFile;
use crate::source::fixture;
use crate::source::mseed::Catalog;

/// How fast to replay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Speed {
    Max,
    /// Times real time (1.0 paces like live hardware).
    Factor(f64),
}

/// What a replay ends with.
pub struct ReplayResult {
    pub final_record: Record,
    /// FFT bins of the spectra (from DC, see `Config::kept_bins`).
    pub bins: usize,
    pub updates: usize,
    pub out_dir: PathBuf,
}

/// Replays the fixture at `dir` into `out`.
pub fn replay(dir: &Path, config: Option<&Path>, out: &Path, speed: Speed) -> Result<ReplayResult> {
    let config = fixture::load_config(dir, config)?;
    let sources = open_sources(dir, &config)?;
    run(&config, sources, out, speed, dir)
}

/// Runs `sources` (one per sensor of `config`) through the pipeline;
/// `input` (the fixture or the first miniSEED path) is for messages.
pub fn run(
    config: &Config,
    mut sources: Vec<Box<dyn Source>>,
    out_dir: &Path,
    speed: Speed,
    input: &Path,
) -> Result<ReplayResult> {
    let out_dir = out_dir.to_owned();
    let responses = match &config.response {
        Some(r) => Some(crate::source::inventory::responses_for(
            config,
            r,
            data_start(&mut sources)?,
        )?),
        None => None,
    };
    // At full speed spectra.csv is written once, from the whole record.
    let spectra = match speed {
        Speed::Max => SpectraEvery::End,
        Speed::Factor(_) => SpectraEvery::Update,
    };
    let mut outputs = Outputs::open(&out_dir, true)?;
    if config.output.history_every_s > 0.0 {
        outputs = outputs.with_history(true)?;
    }
    let valid_until = responses.as_ref().and_then(|r| r.valid_until.clone());
    let mut wiring = Wiring::new(config, responses, spectra, outputs, sources, false);
    let started = Instant::now();
    let mut updates = 0;
    // Read from the sensor furthest behind; stop when one has ended,
    // since nothing more can be aligned after that.
    while let Pulled::Block(next, refused) = wiring.pull()? {
        if let Some(m) = refused {
            if wiring.pipeline.lane_is_excluded(next) {
                eprintln!(
                    "warning: {}: {m}; sensor {:?} is left out, the other {} go on",
                    wiring.describe(next),
                    config.sensor[next].name,
                    wiring.pipeline.active().len()
                );
                continue;
            }
            return Err(Error::Invalid(format!(
                "{}: {m}; {}",
                wiring.describe(next),
                match m {
                    Mismatch::Channels { .. } => format!(
                        "fix sensor {:?}'s channels in the config, or put the right capture in the fixture",
                        config.sensor[next].name
                    ),
                    Mismatch::SampleRate { found, .. } => format!(
                        "set sample_rate_hz = {found} in the config if the boards run at that rate"
                    ),
                }
            )));
        }
        updates += wiring.write_updates(|_| {})?.len();
        if let Speed::Factor(x) = speed {
            let due = started + Duration::from_secs_f64(wiring.pipeline.aligned_seconds() / x);
            if let Some(wait) = due.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
        }
    }
    let aligned = wiring.pipeline.aligned_samples();
    // The responses are those of the epoch at the data's start: say so
    // where the data go on past its end (issue #39).
    let data_end =
        (wiring.pipeline.origin()).and_then(|o| wiring.pipeline.position_time_ns(o + aligned));
    if let (Some((id, until)), Some(end)) = (&valid_until, data_end) {
        if end > *until {
            eprintln!(
                "warning: {id}'s response epoch ends at {}, inside the data (to {}): the data after it were corrected with that epoch's response all the same; replay the stretches before and after it apart, or give the inventory one epoch for the data",
                crate::time::utc(*until),
                crate::time::utc(end)
            );
        }
    }
    let (rest, last) = wiring.finish(|_| {})?;
    updates += rest.len();
    let Some(final_record) = last else {
        return Err(Error::Invalid(format!(
            "{}: too little aligned data for one segment: {} samples aligned across all sensors, spectra.segment_len is {}; record longer, check that the captures overlap in {}, or lower segment_len",
            input.display(),
            aligned,
            config.spectra.segment_len,
            match config.align {
                crate::config::Align::Time => "time",
                crate::config::Align::Index => "sample index",
            }
        )));
    };
    Ok(ReplayResult {
        final_record,
        bins: crate::pipeline::plan::kept_bins(config),
        updates: updates + 1,
        out_dir,
    })
}

/// The earliest first-block time of `sources` (to choose the response
/// epoch); the blocks looked at stay in place.
fn data_start(sources: &mut Vec<Box<dyn Source>>) -> Result<Option<i64>> {
    let mut start: Option<i64> = None;
    for s in std::mem::take(sources) {
        let mut p = Peeked::new(s);
        if let Some(t) = p.peek()?.and_then(|b| b.time_ns()) {
            start = Some(start.map_or(t, |x| x.min(t)));
        }
        sources.push(Box::new(p));
    }
    Ok(start)
}

/// Opens every sensor's source; all missing captures are named at once.
pub fn open_sources(dir: &Path, config: &Config) -> Result<Vec<Box<dyn Source>>> {
    let mut missing = Vec::new();
    let mut sources: Vec<Box<dyn Source>> = Vec::new();
    let mut catalogs: Vec<(Vec<PathBuf>, Catalog)> = Vec::new();
    for s in &config.sensor {
        if s.format == WireFormat::Seedlink {
            return Err(Error::Usage(format!(
                "sensor {:?} is a SeedLink station, live only (huddle run); to replay its data, point the sensor at miniSEED files: format = \"mseed\" and paths = [...] (e.g. the ringserver's -MSWRITE archive, or daemon.mseed_dir)",
                s.name
            )));
        }
        if s.format == WireFormat::Mseed {
            let at = match catalogs.iter().position(|(p, _)| *p == s.paths) {
                Some(i) => i,
                None => {
                    catalogs.push((s.paths.clone(), Catalog::scan(&s.paths)?));
                    catalogs.len() - 1
                }
            };
            let catalog = &mut catalogs[at].1;
            let id = s.label();
            let channels = s
                .channels
                .iter()
                .map(|c| {
                    crate::format::mseed::SeedId::parse(&format!("{id}.{c}")).ok_or_else(|| {
                        Error::Invalid(format!("sensor {:?}: {id}.{c} is not a SEED id", s.name))
                    })
                })
                .collect::<Result<Vec<_>>>()?;
            let rate = catalog.sample_rate(&channels)?;
            if (rate - config.sample_rate_hz).abs() > 1e-9 * rate {
                return Err(Error::Invalid(format!(
                    "{id}: the records are at {rate} Hz, the config's sample_rate_hz is {} Hz; set sample_rate_hz = {rate}",
                    config.sample_rate_hz
                )));
            }
            sources.push(Box::new(catalog.open(id, &channels, rate)));
            continue;
        }
        let path = fixture::capture_path(dir, s);
        if !path.is_file() {
            missing.push(format!(
                "{} (sensor {:?}, format = \"{}\")",
                path.display(),
                s.name,
                s.format
            ));
            continue;
        }
        sources.push(Box::new(CaptureFile::open(
            &path,
            BoardDecoder::new(s.format, s.channels.len()),
        )?));
    }
    if !missing.is_empty() {
        return Err(Error::Invalid(format!(
            "missing capture(s): {}; a fixture holds one capture per sensor named <sensor>.bin (binary) or <sensor>.txt (ascii)",
            missing.join(", ")
        )));
    }
    Ok(sources)
}

/// What a miniSEED replay may override of the settings it chooses.
#[derive(Debug, Clone, Default)]
pub struct MseedOptions {
    pub inventory: Option<PathBuf>,
    pub quantity: crate::config::Quantity,
    pub segment_len: Option<usize>,
    pub overlap: Option<f64>,
    /// Process as ObsPy's PPSD does (`SpectraConfig::set_ppsd`), with
    /// every bin in spectra.csv.
    pub ppsd: bool,
}

/// A miniSEED replay's plan: the config it chose and the sensors it found.
pub struct MseedPlan {
    pub config: Config,
    pub catalog: Catalog,
    pub groups: Vec<crate::source::mseed::SensorGroup>,
    /// The files and directories given.
    pub paths: Vec<PathBuf>,
    /// Channels left out: not seismic components, or slower streams.
    pub ignored: Vec<crate::source::mseed::LeftOut>,
    /// Seconds every channel covers.
    pub common_s: f64,
}

/// Spectral settings for `rate` Hz and `seconds` of data: the longest
/// power-of-two segment that still leaves about 100 segments at 50 %
/// overlap (256 to 65536 samples), so that the estimators' finite-sample
/// bias (about -n/K for n channels per sensor) stays near 0.1 dB; bands of a decade from ten bins up to
/// 80 % of Nyquist, where decimation filters are still flat.
pub fn default_spectra(rate: f64, seconds: f64) -> (usize, Vec<[f64; 2]>) {
    let want = (rate * seconds / 50.0).max(256.0);
    let mut len = 256usize;
    while len * 2 <= 65536 && (len * 2) as f64 <= want {
        len *= 2;
    }
    let lo = 10.0 * rate / len as f64;
    let hi = 0.8 * rate / 2.0;
    let round2 = |x: f64| {
        let p = 10f64.powf(x.log10().floor() - 1.0);
        (x / p).ceil() * p
    };
    let mut edges = vec![round2(lo)];
    let mut decade = 10f64.powf(lo.log10().floor() + 1.0);
    while decade < hi * 0.999 {
        if decade > edges[edges.len() - 1] * 1.5 {
            edges.push(decade);
        }
        decade *= 10.0;
    }
    edges.push(hi);
    let bands = edges
        .windows(2)
        .filter(|w| w[1] > w[0])
        .map(|w| [w[0], w[1]])
        .collect();
    (len, bands)
}

/// Indexes the miniSEED under `paths`, groups its channels into sensors
/// and chooses the settings.
pub fn plan_mseed(paths: &[PathBuf], opts: &MseedOptions) -> Result<MseedPlan> {
    let catalog = Catalog::scan(paths)?;
    let grouping = catalog.sensors()?;
    let groups = grouping.sensors;
    if groups.len() < 2 {
        let found: Vec<String> = catalog.channel_ids().map(|id| id.to_string()).collect();
        let left: Vec<String> = grouping.ignored.iter().map(|l| l.to_string()).collect();
        return Err(Error::Invalid(format!(
            "{} sensor(s) in {} file(s) ({}); a huddle test needs at least two NET.STA.LOC (three for more than an upper bound); give the files of every sensor. The files hold {} channel(s): {}{}",
            groups.len(),
            catalog.files().len(),
            groups
                .iter()
                .map(|g| g.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            found.len(),
            found.join(" "),
            if left.is_empty() {
                String::new()
            } else {
                format!("; left out: {}", left.join(", "))
            }
        )));
    }
    let mut rate = None;
    for g in &groups {
        let r = catalog.sample_rate(&g.channels)?;
        match rate {
            None => rate = Some((r, g.name.clone())),
            Some((r0, ref n0)) if (r - r0).abs() > 1e-9 * r0 => {
                return Err(Error::Invalid(format!(
                    "{} records at {r} Hz but {n0} at {r0} Hz; the sensors of a huddle need one rate: give files of one rate (or resample them first)",
                    g.name
                )));
            }
            _ => {}
        }
    }
    let rate = rate.expect("three sensors").0;
    let all: Vec<crate::format::mseed::SeedId> =
        groups.iter().flat_map(|g| g.channels.clone()).collect();
    let (start, end) = catalog.common_span(&all).ok_or_else(|| {
        Error::Invalid(format!(
            "the channels share no time: {}; give records that overlap in time",
            groups
                .iter()
                .filter_map(|g| catalog.span(&g.channels).map(|(a, b)| format!(
                    "{} {} to {}",
                    g.name,
                    crate::time::utc(a),
                    crate::time::utc(b)
                )))
                .collect::<Vec<_>>()
                .join("; ")
        ))
    })?;
    let common_s = (end - start) as f64 / 1e9;
    let (auto_len, bands) = default_spectra(rate, common_s);
    let segment_len = (opts.segment_len)
        .or(opts.ppsd.then(|| crate::config::ppsd_segment_len(rate)))
        .unwrap_or(auto_len);
    let bins = (segment_len / 2 + 1) as f64;
    let channels = all.len() as f64;
    // The rolling window holds a transform per segment: keep it near 64 MB
    // (the final record is cumulative; the window only shapes the others).
    let window = ((64e6 / (bins * channels * 16.0)) as usize).clamp(4, 180);
    let seg_s = segment_len as f64 / rate;
    // About six rolling records besides the final, cumulative one.
    let update = (common_s / 6.0).max(seg_s).max(60.0).round();
    let mut toml = format!(
        "name = {:?}\nsample_rate_hz = {rate}\nalign = \"time\"\n\n[spectra]\nsegment_len = {segment_len}\noverlap = {}\nwindow = \"hann\"\ndetrend = \"mean\"\naverage_segments = {window}\nupdate_every_s = {update}\n\n[output]\ndir = \"huddle-out\"\nbands_hz = [{}]\n",
        format!(
            "miniSEED {}",
            groups
                .iter()
                .map(|g| g.name.as_str())
                .collect::<Vec<_>>()
                .join(" ")
        ),
        opts.overlap.unwrap_or(0.5),
        bands
            .iter()
            .map(|[a, b]| format!("[{a}, {b}]"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    if let Some(inv) = &opts.inventory {
        toml += &format!(
            "\n[response]\ninventory = {:?}\nquantity = \"{}\"\n",
            inv.display().to_string(),
            match opts.quantity {
                crate::config::Quantity::Acceleration => "acceleration",
                crate::config::Quantity::Velocity => "velocity",
                crate::config::Quantity::Displacement => "displacement",
            }
        );
    }
    for g in &groups {
        toml += &format!(
            "\n[[sensor]]\nid = {:?}\nformat = \"mseed\"\nchannels = [{}]\npaths = [{}]\n",
            g.name,
            g.channels
                .iter()
                .map(|c| format!("{:?}", c.channel))
                .collect::<Vec<_>>()
                .join(", "),
            paths
                .iter()
                .map(|p| format!("{:?}", p.display().to_string()))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let mut config = Config::parse(&toml, Path::new("(settings chosen for the miniSEED)"))?;
    if opts.ppsd {
        config.spectra.set_ppsd(rate);
        config.output.spectra_step = Some(1);
    }
    Ok(MseedPlan {
        config,
        catalog,
        groups,
        paths: paths.to_vec(),
        ignored: grouping.ignored,
        common_s,
    })
}

/// Replays miniSEED files as planned by [`plan_mseed`].
pub fn replay_mseed(mut plan: MseedPlan, out: &Path, speed: Speed) -> Result<ReplayResult> {
    let rate = plan.config.sample_rate_hz;
    let sources: Vec<Box<dyn Source>> = plan
        .groups
        .iter()
        .map(|g| Box::new(plan.catalog.open(&g.name, &g.channels, rate)) as Box<dyn Source>)
        .collect();
    run(&plan.config, sources, out, speed, &plan.paths[0])
}

#[cfg(test)]
mod tests {
    use super::default_spectra;

    #[test]
    fn default_segments_leave_about_a_hundred() {
        // 4 h at 100 Hz: 16384 samples, 174 segments at 50 % overlap.
        let (len, bands) = default_spectra(100.0, 4.0 * 3600.0);
        assert_eq!(len, 16384);
        assert_eq!(bands.first().unwrap()[0], 0.062);
        assert_eq!(bands.last().unwrap()[1], 40.0);
        // 10 min at 50 Hz: 512; a day at 100 Hz reaches the 65536 cap.
        assert_eq!(default_spectra(50.0, 600.0).0, 512);
        assert_eq!(default_spectra(100.0, 86400.0).0, 65536);
        // Too little data still gives the shortest segment.
        assert_eq!(default_spectra(100.0, 10.0).0, 256);
        for w in bands.windows(2) {
            assert_eq!(w[0][1], w[1][0], "bands touch");
        }
    }
}
