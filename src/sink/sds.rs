//! A miniSEED archive in the SDS layout that SeisComP, ObsPy and most
//! data centres read: `YEAR/NET/STA/CHA.D/NET.STA.LOC.CHA.D.YEAR.DOY`, one
//! file per channel and UTC day. Records are 512-byte miniSEED 2.4 (Steim-2
//! for integer samples, float32 otherwise); a new record starts at every
//! gap, restart and midnight, and `flush` writes what is pending as a
//! short record, so nothing waits longer than the caller's flush interval.

use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Error, IoContext, Result};
use crate::format::mseed::SeedId;
use crate::format::mseed::pack::{ChannelSpec, SampleSlice, pack_record};
use crate::time::year_doy;

pub const RECORD_LEN: usize = 512;
const DAY_NS: i64 = 86_400_000_000_000;

/// Pending samples of one channel: integers or floats, never both.
enum Pending {
    Int(Vec<i32>),
    Float(Vec<f64>),
}

impl Pending {
    fn len(&self) -> usize {
        match self {
            Pending::Int(v) => v.len(),
            Pending::Float(v) => v.len(),
        }
    }
}

struct ChannelArchive {
    spec: ChannelSpec,
    pending: Pending,
    /// Time of the first pending sample.
    start_ns: i64,
    /// Time the next sample should have to continue the pending ones.
    next_ns: Option<i64>,
    previous: Option<i32>,
    sequence: u32,
    /// The open day file: (days since 1970, file).
    file: Option<(i64, File)>,
    records: u64,
}

/// The SDS archive of a set of channels.
pub struct SdsArchive {
    /// None: records are only handed on (to DataLink), not written.
    root: Option<PathBuf>,
    channels: Vec<ChannelArchive>,
    /// With `tap`, every record packed, for the caller to take.
    tap: Option<Vec<PackedRecord>>,
}

/// One record as packed, with what a DataLink WRITE states of it.
#[derive(Debug, Clone, PartialEq)]
pub struct PackedRecord {
    pub id: SeedId,
    pub start_ns: i64,
    /// The time of its last sample.
    pub last_ns: i64,
    pub bytes: Vec<u8>,
}

/// The SEED ids a sensor's channels are archived under: its `id`, or
/// `XX.<name>.` for a sensor without one, and its channel codes, or, for
/// a board whose channels are not SEED codes (`x`, `y`, `z`), the codes
/// `board_channel_codes` gives them at `rate_hz`.
pub fn sensor_ids(s: &crate::config::SensorConfig, rate_hz: f64) -> Vec<SeedId> {
    let codes =
        board_channel_codes(&s.channels, &s.unit, rate_hz).unwrap_or_else(|| s.channels.clone());
    codes
        .iter()
        .map(|c| match &s.id {
            Some(id) => SeedId::parse(&format!("{id}.{c}")).expect("ids are checked"),
            None => SeedId {
                network: "XX".into(),
                station: s.name.clone(),
                location: String::new(),
                channel: c.clone(),
            },
        })
        .collect()
}

/// SEED channel codes for a board's channels, which are named in frame
/// order (x, y, z) rather than by SEED's rules, so that ObsPy, SeisComP
/// and a data centre know what the archive holds. None when the channels
/// are SEED codes already, or more than three, and are kept as named.
///
/// - Band, from the rate, as for a broadband (corner period >= 10 s)
///   sensor: F, C, H, B, M, L, V, U. An accelerometer or a MEMS board has
///   no long-period corner, and SEED files accelerometers so (`HN?`).
/// - Instrument, from the unit: N for m/s^2 (and counts: the boards are
///   accelerometer boards), H for m/s and m, D for Pa.
/// - Orientation: x, y, z become 2, 1, Z; SEED's 1 and 2 are orthogonal
///   horizontals of no stated azimuth, 2 a quarter turn clockwise of 1
///   seen from above, as x is of y with z up. Huddle reads 1, 2, Z back
///   as north, east, up and tells a rotation in east-north-up order, that
///   is x, y, z again: the board frame stays the frame of the results. A
///   single pressure channel is F (infrasound), as Gem loggers write it.
pub fn board_channel_codes(channels: &[String], unit: &str, rate_hz: f64) -> Option<Vec<String>> {
    let seed = |c: &String| {
        c.len() == 3
            && c.chars()
                .all(|x| x.is_ascii_uppercase() || x.is_ascii_digit())
    };
    if channels.is_empty() || channels.len() > 3 || channels.iter().all(seed) {
        return None;
    }
    let band = match rate_hz {
        r if r >= 1000.0 => 'F',
        r if r >= 250.0 => 'C',
        r if r >= 80.0 => 'H',
        r if r >= 10.0 => 'B',
        r if r > 1.0 => 'M',
        r if r >= 0.5 => 'L',
        r if r >= 0.05 => 'V',
        _ => 'U',
    };
    let instrument = match unit {
        "m/s" | "m" => 'H',
        "Pa" => 'D',
        _ => 'N',
    };
    let orientation: &[char] = match (instrument, channels.len()) {
        ('D', 1) => &['F'],
        (_, 1) => &['Z'],
        (_, 2) => &['2', '1'],
        _ => &['2', '1', 'Z'],
    };
    Some(
        orientation
            .iter()
            .map(|o| format!("{band}{instrument}{o}"))
            .collect(),
    )
}

/// Checks that `id` fits miniSEED 2.4's fixed fields.
pub fn check_v2_id(id: &SeedId) -> Result<()> {
    let fits = id.network.len() <= 2
        && !id.station.is_empty()
        && id.station.len() <= 5
        && id.location.len() <= 2
        && !id.channel.is_empty()
        && id.channel.len() <= 3;
    if fits {
        Ok(())
    } else {
        Err(Error::Invalid(format!(
            "{id} does not fit miniSEED 2.4 (network 2, station 5, location 2, channel 3 characters); give the sensor id = \"NET.STA.LOC\" and SEED channel codes in the config"
        )))
    }
}

impl SdsArchive {
    /// An archive under `root` for `channels` at `rate` Hz; integer
    /// channels are Steim-2 encoded, the others float32.
    pub fn new(root: &Path, channels: Vec<(SeedId, bool)>, rate: f64) -> Result<Self> {
        Self::with_tap(Some(root), channels, rate, false)
    }

    /// As [`SdsArchive::new`]; with `root` None nothing is written, and
    /// with `tap` every record is also kept for [`SdsArchive::take_packed`].
    pub fn with_tap(
        root: Option<&Path>,
        channels: Vec<(SeedId, bool)>,
        rate: f64,
        tap: bool,
    ) -> Result<Self> {
        for (id, _) in &channels {
            check_v2_id(id)?;
        }
        if crate::format::mseed::pack::rate_factor_multiplier(rate).is_none() {
            return Err(Error::Invalid(format!(
                "{rate} Hz cannot be stated in a miniSEED 2.4 header"
            )));
        }
        Ok(Self {
            root: root.map(Path::to_owned),
            tap: tap.then(Vec::new),
            channels: channels
                .into_iter()
                .map(|(id, integer)| ChannelArchive {
                    spec: ChannelSpec {
                        id,
                        sample_rate_hz: rate,
                        record_len: RECORD_LEN,
                    },
                    pending: if integer {
                        Pending::Int(Vec::new())
                    } else {
                        Pending::Float(Vec::new())
                    },
                    start_ns: 0,
                    next_ns: None,
                    previous: None,
                    sequence: 1,
                    file: None,
                    records: 0,
                })
                .collect(),
        })
    }

    /// Drops what is pending (after a write failed), so memory stays
    /// bounded; the next samples start a new record. Returns the samples
    /// dropped.
    pub fn discard_pending(&mut self) -> u64 {
        let mut n = 0;
        for c in &mut self.channels {
            n += c.pending.len() as u64;
            match &mut c.pending {
                Pending::Int(v) => v.clear(),
                Pending::Float(v) => v.clear(),
            }
            c.next_ns = None;
            c.file = None;
        }
        n
    }

    /// The records packed since the last call (with a tap).
    pub fn take_packed(&mut self) -> Vec<PackedRecord> {
        self.tap.as_mut().map(std::mem::take).unwrap_or_default()
    }

    /// Records written so far, per channel.
    pub fn records(&self) -> Vec<u64> {
        self.channels.iter().map(|c| c.records).collect()
    }

    /// The file a channel's day goes to.
    pub fn day_path(root: &Path, id: &SeedId, day: i64) -> PathBuf {
        let (year, doy) = year_doy(day);
        root.join(format!("{year}"))
            .join(&id.network)
            .join(&id.station)
            .join(format!("{}.D", id.channel))
            .join(format!("{id}.D.{year}.{doy:03}"))
    }

    /// Adds samples (sample-major over all channels, in counts or units)
    /// whose first is at `time_ns`; `restart` breaks the record there.
    pub fn push(&mut self, time_ns: i64, samples: &[f64], restart: bool) -> Result<()> {
        let c = self.channels.len();
        let n = samples.len() / c.max(1);
        let root = self.root.clone();
        let root = root.as_deref();
        let tap = &mut self.tap;
        for (ch, arc) in self.channels.iter_mut().enumerate() {
            let rate = arc.spec.sample_rate_hz;
            let half = (0.5e9 / rate) as i64;
            let continues = arc
                .next_ns
                .is_some_and(|t| (time_ns - t).abs() <= half && !restart);
            if !continues {
                arc.write_pending(root, tap, true)?;
                arc.start_ns = time_ns;
                arc.previous = None;
            }
            for i in 0..n {
                let t = time_ns + (i as f64 * 1e9 / rate).round() as i64;
                // A record never spans midnight UTC.
                if arc.pending.len() > 0 && t.div_euclid(DAY_NS) != arc.start_ns.div_euclid(DAY_NS)
                {
                    arc.write_pending(root, tap, true)?;
                    arc.start_ns = t;
                }
                let v = samples[i * c + ch];
                match &mut arc.pending {
                    Pending::Int(p) => {
                        p.push(v.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32)
                    }
                    Pending::Float(p) => p.push(v),
                }
            }
            arc.next_ns = Some(time_ns + (n as f64 * 1e9 / rate).round() as i64);
            arc.write_pending(root, tap, false)?;
        }
        Ok(())
    }

    /// Writes every pending sample, as short records where needed, and
    /// flushes the files.
    pub fn flush(&mut self) -> Result<()> {
        let root = self.root.clone();
        let root = root.as_deref();
        for arc in &mut self.channels {
            arc.write_pending(root, &mut self.tap, true)?;
            if let (Some((_, f)), Some(root)) = (&mut arc.file, root) {
                f.flush().at(root)?;
            }
        }
        Ok(())
    }
}

impl ChannelArchive {
    /// Packs full records (or, with `all`, everything pending).
    fn write_pending(
        &mut self,
        root: Option<&Path>,
        tap: &mut Option<Vec<PackedRecord>>,
        all: bool,
    ) -> Result<()> {
        // A 512-byte Steim-2 record holds at most 7 frames x 15 words x 7.
        let full = match self.pending {
            Pending::Int(_) => 7 * 15 * 7,
            Pending::Float(_) => (RECORD_LEN - 64) / 4,
        };
        while self.pending.len() > 0 && (all || self.pending.len() >= full) {
            let slice = match &self.pending {
                Pending::Int(v) => SampleSlice::Int(v),
                Pending::Float(v) => SampleSlice::Float(v),
            };
            let (record, used) = pack_record(
                &self.spec,
                self.sequence,
                self.start_ns,
                slice,
                self.previous,
            )
            .ok_or_else(|| Error::Invalid(format!("{}: cannot pack a record", self.spec.id)))?;
            if let Some(root) = root {
                self.write_record(root, &record)?;
            }
            if let Some(tap) = tap {
                let rate = self.spec.sample_rate_hz;
                tap.push(PackedRecord {
                    id: self.spec.id.clone(),
                    start_ns: self.start_ns,
                    last_ns: self.start_ns + ((used - 1) as f64 * 1e9 / rate).round() as i64,
                    bytes: record,
                });
            }
            self.records += 1;
            self.sequence = self.sequence % 999_999 + 1;
            self.start_ns += (used as f64 * 1e9 / self.spec.sample_rate_hz).round() as i64;
            match &mut self.pending {
                Pending::Int(v) => {
                    self.previous = Some(v[used - 1]);
                    v.drain(..used);
                }
                Pending::Float(v) => {
                    v.drain(..used);
                }
            }
        }
        Ok(())
    }

    /// Appends one record to its day's file.
    fn write_record(&mut self, root: &Path, record: &[u8]) -> Result<()> {
        let day = self.start_ns.div_euclid(DAY_NS);
        let file = match &mut self.file {
            Some((d, f)) if *d == day => f,
            _ => {
                let path = SdsArchive::day_path(root, &self.spec.id, day);
                if let Some(dir) = path.parent() {
                    std::fs::create_dir_all(dir).at(dir)?;
                }
                let f = OpenOptions::new()
                    .create(true)
                    .append(true)
                    .open(&path)
                    .at(&path)?;
                &mut self.file.insert((day, f)).1
            }
        };
        file.write_all(record).at(root)
    }
}

/// What [`crate::driver::export::export_fixture`] wrote.
pub struct Exported {
    /// Records per channel.
    pub records: Vec<(SeedId, u64)>,
    /// Samples without a valid board time, left out.
    pub untimed: u64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::mseed::{Samples, parse_record, scan};

    fn codes(c: &[&str]) -> Vec<String> {
        c.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn board_channels_get_seed_codes_that_keep_the_board_frame() {
        let xyz = codes(&["x", "y", "z"]);
        assert_eq!(
            board_channel_codes(&xyz, "m/s^2", 200.0),
            Some(codes(&["HN2", "HN1", "HNZ"]))
        );
        assert_eq!(
            board_channel_codes(&xyz, "counts", 1000.0),
            Some(codes(&["FN2", "FN1", "FNZ"]))
        );
        assert_eq!(
            board_channel_codes(&xyz, "m/s", 40.0),
            Some(codes(&["BH2", "BH1", "BHZ"]))
        );
        assert_eq!(
            board_channel_codes(&codes(&["p"]), "Pa", 100.0),
            Some(codes(&["HDF"]))
        );
        assert_eq!(
            board_channel_codes(&codes(&["HHZ", "HHN", "HHE"]), "m/s", 100.0),
            None
        );
        assert_eq!(
            board_channel_codes(&codes(&["a", "b", "c", "d"]), "m/s", 100.0),
            None
        );
        // Read back, the codes give east-north-up in x, y, z order.
        let seed = board_channel_codes(&xyz, "m/s^2", 200.0).unwrap();
        assert_eq!(
            crate::pipeline::frame::Frame::of_seed(&seed),
            crate::pipeline::frame::Frame::Enu([0, 1, 2])
        );
    }

    fn read(path: &Path) -> Vec<(i64, Vec<i32>)> {
        let b = std::fs::read(path).unwrap();
        scan(&b)
            .map(|s| {
                let h = s.result.unwrap();
                let r = parse_record(&b[s.offset..s.offset + h.length]).unwrap();
                let Samples::Int(v) = r.samples else {
                    panic!("Steim-2")
                };
                (h.start_ns, v)
            })
            .collect()
    }

    #[test]
    fn days_roll_over_at_midnight_and_gaps_start_new_records() {
        let dir = tempfile::tempdir().unwrap();
        let id = SeedId::parse("XX.HUD..HNZ").unwrap();
        let mut a = SdsArchive::new(dir.path(), vec![(id.clone(), true)], 100.0).unwrap();
        // 20 s across midnight of 2026-01-01, then a 5 s gap, then 10 s more.
        let midnight = crate::time::days_from_year_doy(2026, 2) * DAY_NS;
        let t0 = midnight - 10 * 1_000_000_000;
        let first: Vec<f64> = (0..2000).map(|i| (i % 97) as f64).collect();
        a.push(t0, &first, false).unwrap();
        let t1 = t0 + 25 * 1_000_000_000;
        let second: Vec<f64> = (0..1000).map(|i| -((i % 13) as f64)).collect();
        a.push(t1, &second, false).unwrap();
        a.flush().unwrap();
        let day1 = read(&SdsArchive::day_path(
            dir.path(),
            &id,
            midnight / DAY_NS - 1,
        ));
        let day2 = read(&SdsArchive::day_path(dir.path(), &id, midnight / DAY_NS));
        let n1: usize = day1.iter().map(|r| r.1.len()).sum();
        assert_eq!(n1, 1000, "the 10 s before midnight");
        assert_eq!(
            day2[0].0, midnight,
            "the new day starts with a record at midnight"
        );
        for (t, v) in &day1 {
            assert!(
                t + v.len() as i64 * 10_000_000 <= midnight,
                "no record spans midnight"
            );
        }
        let starts: Vec<i64> = day2.iter().map(|r| r.0).collect();
        assert!(starts.contains(&t1), "the gap starts a new record");
        let all: Vec<i32> = day1.iter().chain(&day2).flat_map(|r| r.1.clone()).collect();
        let want: Vec<i32> = first.iter().chain(&second).map(|&x| x as i32).collect();
        assert_eq!(all, want);
    }
}
