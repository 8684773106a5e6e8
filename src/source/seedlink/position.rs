//! Where a SeedLink sensor's links got to, kept in a small state file
//! (written whole, then renamed): per channel, the last packet its link
//! took and the end of its last sample. A new link, after a reconnect or a
//! restart of huddle, resumes after that packet, so nothing the ring still
//! holds is lost; samples before a channel's saved end are dropped, so
//! nothing is doubled.

use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::config::SensorConfig;
use crate::source::link::{FUTURE_LIMIT_NS, now_ns};

/// The last packet one channel's link took.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Taken {
    pub sequence: u32,
    /// The data start of its record (ns since 1970): a resume names it,
    /// so a server whose ring was numbered anew is found out.
    pub start_ns: Option<i64>,
}

/// Where a station's links got to, as saved.
#[derive(Debug, Default, Clone, PartialEq, Serialize, Deserialize)]
pub struct Position {
    pub server: String,
    /// Per channel code: the last packet its link took.
    #[serde(default)]
    pub packets: BTreeMap<String, Taken>,
    /// Per channel code: ns since 1970 just after its last sample.
    pub ends_ns: BTreeMap<String, i64>,
    /// The last packet of the one station link huddle had before each
    /// channel got its own (state files of 2026-12 and earlier): every
    /// channel without a packet of its own resumes after it (kept until
    /// every channel has one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    sequence: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    packet_start_ns: Option<i64>,
}

impl Position {
    /// A position with nothing taken yet.
    pub fn new(server: &str) -> Position {
        Position {
            server: server.to_string(),
            ..Default::default()
        }
    }

    /// The saved position, if there is one for this server.
    pub fn load(path: &Path, server: &str) -> Option<Position> {
        let text = std::fs::read_to_string(path).ok()?;
        match serde_json::from_str::<Position>(&text) {
            // A state saved from a misdated record would drop every sample
            // before that date: the station would stay silent for good.
            Ok(p)
                if p.server == server
                    && p.ends_ns.values().any(|&e| e > now_ns() + FUTURE_LIMIT_NS) =>
            {
                tracing::warn!(file = %path.display(), ends = ?p.ends_ns, "the saved SeedLink state points more than an hour past this host's clock; it is ignored, starting as configured");
                None
            }
            Ok(p) if p.server == server => Some(p),
            Ok(_) => None,
            Err(e) => {
                tracing::warn!(file = %path.display(), "unreadable SeedLink state ({e}); starting as configured");
                None
            }
        }
    }

    /// The last packet channel `code`'s link took, if any.
    pub fn taken(&self, code: &str) -> Option<Taken> {
        self.packets.get(code).copied().or_else(|| {
            self.sequence.map(|sequence| Taken {
                sequence,
                start_ns: self.packet_start_ns,
            })
        })
    }

    /// Writes the position whole to a temporary file and renames it into
    /// place: a crash leaves the old state or the new, never half.
    pub fn save(&self, path: &Path) -> io::Result<()> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let tmp = path.with_extension("json.tmp");
        std::fs::write(&tmp, serde_json::to_vec(self).expect("plain data"))?;
        std::fs::rename(&tmp, path)
    }
}

/// The state file of a SeedLink sensor of group `group`.
pub fn position_path(state_dir: &Path, group: &str, sensor: &SensorConfig) -> PathBuf {
    state_dir
        .join(group)
        .join(format!("seedlink-{}.json", sensor.label()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_of_one_station_link_resumes_every_channel_after_its_packet() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.json");
        let old = r#"{"server":"h:18000","sequence":42,"packet_start_ns":7,"ends_ns":{"HHZ":9}}"#;
        std::fs::write(&path, old).unwrap();
        let mut p = Position::load(&path, "h:18000").unwrap();
        let old_taken = Taken {
            sequence: 42,
            start_ns: Some(7),
        };
        assert_eq!(p.taken("HHZ"), Some(old_taken));
        assert_eq!(p.taken("HH1"), Some(old_taken));
        let new = Taken {
            sequence: 50,
            start_ns: None,
        };
        p.packets.insert("HHZ".into(), new);
        p.save(&path).unwrap();
        let back = Position::load(&path, "h:18000").unwrap();
        assert_eq!(back.taken("HHZ"), Some(new));
        assert_eq!(back.taken("HH1"), Some(old_taken), "until it has its own");
        assert!(Position::load(&path, "other:18000").is_none());
    }
}
