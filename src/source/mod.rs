//! Sources: where each sensor's blocks come from, behind one trait,
//! [`Source`], that replay and the daemon both drive through
//! [`crate::driver::wiring`]. A recording (a board capture, a sensor's
//! miniSEED) always has its next block or has ended; a live link (a board
//! on its serial port, a SeedLink station) is a task that hands blocks to
//! a [`link::LiveFeed`], which may have none yet. The pipeline never
//! knows which.

pub mod board;
pub mod capture;
pub mod fixture;
pub mod inspect;
pub mod inventory;
pub mod link;
pub mod merge;
pub mod mseed;
pub mod port;
pub mod seedlink;

use crate::error::{Error, Result};
use crate::format::wire::{Block, StreamCounters};
use link::LinkHealth;

/// What a source has next.
#[derive(Debug)]
pub enum Next {
    Block(Block),
    /// Nothing yet: a live link whose next block has not come.
    Pending,
    /// No more blocks, ever.
    End,
}

/// One sensor's blocks, in time order.
pub trait Source: Send {
    /// The next block, if there is one yet.
    fn next(&mut self) -> Result<Next>;
    /// Health so far (for miniSEED: records as frames, corrupt records as
    /// `crc_failures`, time gaps and overlaps as index gaps and overlaps).
    fn counters(&self) -> StreamCounters;
    /// A live link's state; None for a recording.
    fn link(&self) -> Option<LinkHealth> {
        None
    }
    /// For messages: the file(s) read, or the link.
    fn describe(&self) -> String;

    /// Gives up what is queued and not read yet (a daemon out of time to
    /// drain at shutdown); returns how many blocks, counted in the link's
    /// health. A recording has nothing queued.
    fn abandon(&mut self) -> u64 {
        0
    }

    /// For recordings, which never wait: the next block, or None at the
    /// end. A live source with nothing yet is an error here.
    fn next_block(&mut self) -> Result<Option<Block>> {
        match self.next()? {
            Next::Block(b) => Ok(Some(b)),
            Next::End => Ok(None),
            Next::Pending => Err(Error::Invalid(format!(
                "{}: a live source has no block yet; read it with Source::next",
                self.describe()
            ))),
        }
    }
}

/// A source whose first block can be looked at before it is read.
pub struct Peeked {
    inner: Box<dyn Source>,
    head: Option<Block>,
}

impl Peeked {
    pub fn new(inner: Box<dyn Source>) -> Self {
        Self { inner, head: None }
    }

    /// The first block, if it has come.
    pub fn peek(&mut self) -> Result<Option<&Block>> {
        if self.head.is_none() {
            if let Next::Block(b) = self.inner.next()? {
                self.head = Some(b);
            }
        }
        Ok(self.head.as_ref())
    }
}

impl Source for Peeked {
    fn next(&mut self) -> Result<Next> {
        match self.head.take() {
            Some(b) => Ok(Next::Block(b)),
            None => self.inner.next(),
        }
    }

    fn counters(&self) -> StreamCounters {
        self.inner.counters()
    }

    fn link(&self) -> Option<LinkHealth> {
        self.inner.link()
    }

    fn describe(&self) -> String {
        self.inner.describe()
    }
}
