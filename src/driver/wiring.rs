//! The one way sources -> pipeline -> sinks are wired, for replay and the
//! daemon alike, so that a replay of a recording gives the daemon's very
//! records. A [`Wiring`] owns the pipeline, the outputs and one
//! [`Source`] per config sensor. It reads from the sensor furthest behind
//! that has a block (a recording always has, a live link may not). A
//! replay writes each update with the counters noted at the moment the
//! pipeline asked for it, so that what a record says does not depend on
//! the threads' timing; live, a record shows the links as they are when
//! it is written.

use std::collections::VecDeque;

use crate::config::Config;
use crate::error::Result;
use crate::format::response::ChannelResponses;
use crate::format::wire::StreamCounters;
use crate::pipeline::align::Mismatch;
use crate::pipeline::{Pipeline, Snapshot, SnapshotKind, SpectraEvery};
use crate::report::history::HistoryRecord;
use crate::report::{LinkHealth, LinkState, Record};
use crate::sink::outputs::Outputs;
use crate::source::{Next, Source};

/// What one [`Wiring::pull`] did.
#[derive(Debug)]
pub enum Pulled {
    /// Sensor `.0`'s block went in; `.1` is why the pipeline refused it.
    Block(usize, Option<Mismatch>),
    /// No source has a block yet (live links only).
    Idle,
    /// Every recording (every live link) has ended.
    End,
}

/// What the sources said at each snapshot the pipeline asked for, oldest
/// first.
#[derive(Default)]
struct Asked {
    seen: u64,
    noted: VecDeque<Noted>,
}

#[derive(Clone)]
struct Noted {
    counters: Vec<StreamCounters>,
    links: Vec<Option<LinkHealth>>,
}

/// One group's sources, pipeline and outputs, driven the same way by
/// replay and by the daemon's processing thread.
pub struct Wiring {
    /// Open for the drivers' own questions (stalls, alignment health,
    /// pacing) and nothing else: blocks go in through [`Wiring::pull`].
    pub pipeline: Pipeline,
    /// Open for what only a driver does to them: reopen at SIGHUP, rewrite
    /// latest.json when a link changes.
    pub outputs: Outputs,
    sources: Vec<Box<dyn Source>>,
    ended: Vec<bool>,
    /// Whether one ended source ends the run (recordings) or only itself
    /// (live links, which end one by one at shutdown).
    live: bool,
    asked: Asked,
}

impl Wiring {
    /// `sources` holds one source per sensor of `config`, in its order.
    pub fn new(
        config: &Config,
        responses: Option<ChannelResponses>,
        spectra: SpectraEvery,
        outputs: Outputs,
        sources: Vec<Box<dyn Source>>,
        live: bool,
    ) -> Self {
        let ended = vec![false; sources.len()];
        Self {
            // A window kept on disk is kept beside the outputs.
            pipeline: Pipeline::writing_in(config, responses, spectra, Some(outputs.dir())),
            outputs,
            sources,
            ended,
            live,
            asked: Asked::default(),
        }
    }

    /// Sensor `i`'s source, for messages.
    pub fn describe(&self, i: usize) -> String {
        self.sources[i].describe()
    }

    /// Every source's counters now.
    pub fn counters(&self) -> Vec<StreamCounters> {
        self.sources.iter().map(|s| s.counters()).collect()
    }

    /// Every source's link now (None for recordings).
    pub fn links(&self) -> Vec<Option<LinkHealth>> {
        self.sources.iter().map(|s| s.link()).collect()
    }

    /// Reads one block, from the sensor furthest behind that has one, into
    /// the pipeline.
    pub fn pull(&mut self) -> Result<Pulled> {
        let n = self.sources.len();
        if self.live {
            self.drain_excluded()?;
        }
        let mut tried = vec![false; n];
        loop {
            let behind = (0..n)
                .filter(|&i| !tried[i] && !self.ended[i] && !self.pipeline.lane_is_excluded(i))
                .min_by_key(|&i| self.pipeline.buffered_end(i).unwrap_or(i64::MIN));
            let Some(i) = behind else {
                let all_ended = (0..n).all(|i| self.ended[i] || self.pipeline.lane_is_excluded(i));
                return Ok(if all_ended || !self.live {
                    Pulled::End
                } else {
                    Pulled::Idle
                });
            };
            match self.sources[i].next()? {
                Next::Block(block) => {
                    let refused = self.pipeline.push(i, &block).err();
                    self.note();
                    return Ok(Pulled::Block(i, refused));
                }
                Next::Pending => tried[i] = true,
                Next::End => {
                    // The others go on without it (a recording that ends
                    // before the rest, a link at shutdown).
                    self.ended[i] = true;
                    self.pipeline.end_of(i);
                }
            }
        }
    }

    /// Takes and drops what the links of sensors left out have handed on:
    /// their blocks would only fill their queues, and their links end at
    /// shutdown like the others.
    fn drain_excluded(&mut self) -> Result<()> {
        for i in 0..self.sources.len() {
            if self.ended[i] || !self.pipeline.lane_is_excluded(i) {
                continue;
            }
            loop {
                match self.sources[i].next()? {
                    Next::Block(_) => {}
                    Next::Pending => break,
                    Next::End => {
                        self.ended[i] = true;
                        break;
                    }
                }
            }
        }
        Ok(())
    }

    /// Gives up every block the sources still queue, counted in their
    /// links' health (see [`Source::abandon`]); returns how many.
    pub fn abandon(&mut self) -> u64 {
        self.sources.iter_mut().map(|s| s.abandon()).sum()
    }

    /// Notes what the sources say for each snapshot asked since last time.
    /// (Replay only: live, a record shows the links as they are.)
    fn note(&mut self) {
        let now = self.pipeline.requested();
        if !self.live && now > self.asked.seen {
            let noted = self.noted_now();
            for _ in self.asked.seen..now {
                self.asked.noted.push_back(noted.clone());
            }
            self.asked.seen = now;
        }
    }

    /// What the sources say now.
    fn noted_now(&self) -> Noted {
        Noted {
            counters: self.counters(),
            links: self.links(),
        }
    }

    /// latest.json before the first estimate: every sensor's link and
    /// stream as they are now (see [`Record::waiting`]).
    pub fn waiting_record(&self) -> Record {
        let noted = self.noted_now();
        let mut record = Record::waiting(&self.pipeline, &noted.counters);
        for (h, &s) in record.health.iter_mut().zip(self.pipeline.active()) {
            h.link = noted.links[s].clone();
        }
        record
    }

    /// The record of `snap` with what was noted when it was asked for: a
    /// sensor out while its link is not up is out because of its link.
    fn record(&self, snap: &Snapshot, noted: &Noted, is_final: bool) -> Record {
        let mut record = Record::new(&self.pipeline, snap, &noted.counters, is_final);
        for (h, &s) in record.health.iter_mut().zip(self.pipeline.active()) {
            h.link = noted.links[s].clone();
            let down = h.link.as_ref().is_some_and(|l| l.state != LinkState::Up);
            if let (Some(out), true) = (&mut h.out, down) {
                out.reason = "link down";
            }
        }
        record
    }

    /// Writes the updates that are ready (records, history lines, and the
    /// spectra to their writer); returns the records written, oldest first.
    pub fn write_updates(&mut self, decorate: impl FnMut(&mut Record)) -> Result<Vec<Record>> {
        self.note();
        let snaps = self.pipeline.take_updates();
        self.write(snaps, decorate)
    }

    fn write(
        &mut self,
        snaps: Vec<Snapshot>,
        mut decorate: impl FnMut(&mut Record),
    ) -> Result<Vec<Record>> {
        let mut records = Vec::new();
        for snap in &snaps {
            // Live, the freshest health is the most useful (and timing is
            // not reproducible anyway).
            let noted = if self.live {
                None
            } else {
                Some(
                    self.asked
                        .noted
                        .pop_front()
                        .expect("every snapshot was asked for"),
                )
            };
            if snap.kind == SnapshotKind::Interval {
                self.outputs
                    .write_history(&HistoryRecord::new(&self.pipeline, snap))?;
                continue;
            }
            let noted = noted.unwrap_or_else(|| self.noted_now());
            let mut record = self.record(snap, &noted, false);
            decorate(&mut record);
            self.outputs.write_record(&record)?;
            if let Some(m) = &snap.spectra {
                self.outputs.post_spectra(m, self.pipeline.layout());
            }
            records.push(record);
        }
        Ok(records)
    }

    /// Ends the record: the updates still coming, then the final,
    /// cumulative record (None when not one segment was complete), with
    /// spectra.csv written while it is made.
    pub fn finish(
        mut self,
        mut decorate: impl FnMut(&mut Record),
    ) -> Result<(Vec<Record>, Option<Record>)> {
        let (rest, cumulative) = self.pipeline.finish();
        self.note();
        let records = self.write(rest, &mut decorate)?;
        let Some(snap) = cumulative else {
            self.outputs.finish()?;
            return Ok((records, None));
        };
        if let Some(d) = &snap.spectra {
            self.outputs
                .post_final_spectra(d, &snap.estimates, self.pipeline.layout());
        }
        let noted = self.noted_now();
        let mut record = self.record(&snap, &noted, true);
        decorate(&mut record);
        self.outputs.write_record(&record)?;
        self.outputs.finish()?;
        Ok((records, Some(record)))
    }
}
