//! A board capture file read in chunks through its board's decoder.

use std::fs::File;
use std::path::{Path, PathBuf};

use super::{Next, Source};
use crate::error::{IoContext, Result};
use crate::format::wire::{BlockReader, BoardDecoder, StreamCounters};

pub struct CaptureFile {
    path: PathBuf,
    reader: BlockReader<File>,
}

impl CaptureFile {
    pub fn open(path: &Path, decoder: BoardDecoder) -> Result<Self> {
        Ok(Self {
            path: path.to_owned(),
            reader: BlockReader::new(File::open(path).at(path)?, decoder),
        })
    }
}

impl Source for CaptureFile {
    fn next(&mut self) -> Result<Next> {
        Ok(match self.reader.next_block().at(&self.path)? {
            Some(b) => Next::Block(b),
            None => Next::End,
        })
    }

    fn counters(&self) -> StreamCounters {
        *self.reader.counters()
    }

    fn describe(&self) -> String {
        format!(
            "{}: near byte {}",
            self.path.display(),
            self.reader.counters().bytes
        )
    }
}
