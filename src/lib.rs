//! huddle: self-noise calibration of collocated accelerometers.
//!
//! Data flow one way: board streams ([`wire`]) -> captures and fixtures
//! ([`capture`], [`fixture`]) -> alignment -> Welch segments -> spectra ->
//! noise estimates -> outputs. [`sim`] makes fixtures whose truth is known.

pub mod align;
pub mod capture;
pub mod config;
pub mod daemon;
pub mod error;
pub mod estimate;
pub mod fixture;
pub mod history;
pub mod mseed;
pub mod net;
pub mod output;
pub mod pipeline;
pub mod plot;
pub mod replay;
pub mod report;
pub mod response;
pub mod segment;
pub mod sim;
pub mod sink;
pub mod source;
pub mod spectra;
pub mod tail;
pub mod transient;
pub mod wire;
