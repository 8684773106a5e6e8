//! Sinks: where data and estimates go. The estimate files (estimates.jsonl,
//! spectra.csv, latest.json, the noise history) in [`outputs`], spectra.csv's
//! text in [`spectra_csv`]; the raw bytes of the boards ([`recorder`]); the
//! miniSEED archive in the SDS layout ([`sds`], fed live by [`archiver`]);
//! DataLink to a ringserver with its on-disk spool ([`datalink`], [`spool`]).

pub mod archiver;
pub mod datalink;
pub mod outputs;
pub mod recorder;
pub mod sds;
pub(crate) mod spectra_csv;
pub mod spool;
