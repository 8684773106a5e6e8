//! Sources: where each sensor's samples come from, behind one trait, so the
//! pipeline (align -> segments -> spectra -> estimates) never knows which.
//! Board captures decode the boards' wire format; miniSEED sensors merge
//! their channels' records on the sample grid.

pub mod capture;
pub mod merge;
pub mod mseed;
pub mod seedlink;

use crate::error::Result;
use crate::wire::{Block, StreamCounters};

/// One sensor's stream of blocks, in time order.
pub trait BlockSource {
    /// The next block, or None at the end.
    fn next_block(&mut self) -> Result<Option<Block>>;
    /// Health so far (for miniSEED: records as frames, corrupt records as
    /// `crc_failures`, time gaps and overlaps as index gaps and overlaps).
    fn counters(&self) -> StreamCounters;
    /// For messages: the file(s) read.
    fn describe(&self) -> String;
}

/// A source whose first block can be looked at before it is read.
pub struct Peeked {
    inner: Box<dyn BlockSource>,
    head: Option<Block>,
}

impl Peeked {
    pub fn new(inner: Box<dyn BlockSource>) -> Self {
        Self { inner, head: None }
    }

    pub fn peek(&mut self) -> Result<Option<&Block>> {
        if self.head.is_none() {
            self.head = self.inner.next_block()?;
        }
        Ok(self.head.as_ref())
    }
}

impl BlockSource for Peeked {
    fn next_block(&mut self) -> Result<Option<Block>> {
        match self.head.take() {
            Some(b) => Ok(Some(b)),
            None => self.inner.next_block(),
        }
    }

    fn counters(&self) -> StreamCounters {
        self.inner.counters()
    }

    fn describe(&self) -> String {
        self.inner.describe()
    }
}
