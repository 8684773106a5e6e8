//! huddle: self-noise calibration of collocated accelerometers.
//!
//! Data flow one way: board streams ([`wire`]) -> captures and fixtures
//! ([`capture`], [`fixture`]) -> alignment -> Welch segments -> spectra ->
//! noise estimates -> outputs. [`sim`] makes fixtures whose truth is known.

pub mod capture;
pub mod config;
pub mod error;
pub mod fixture;
pub mod sim;
pub mod wire;
