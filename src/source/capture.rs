//! A board capture file read in chunks through its board's decoder.

use std::fs::File;
use std::path::{Path, PathBuf};

use super::BlockSource;
use crate::error::{IoContext, Result};
use crate::wire::{Block, BlockReader, BoardDecoder, StreamCounters};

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

impl BlockSource for CaptureFile {
    fn next_block(&mut self) -> Result<Option<Block>> {
        self.reader.next_block().at(&self.path)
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
