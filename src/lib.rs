//! huddle: self-noise calibration of collocated accelerometers.
//!
//! Data flow one way: board streams ([`wire`]) -> captures and fixtures ->
//! alignment -> Welch segments -> spectra -> noise estimates -> outputs.

pub mod config;
pub mod wire;
