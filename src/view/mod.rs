//! Views: what reads the outputs back for a person. `tail` follows
//! estimates.jsonl in a terminal, `plot` draws spectra.csv and the noise
//! history, `web` serves them live to a browser and to Prometheus.

pub(crate) mod files;
mod health;
pub mod plot;
mod style;
pub mod tail;
pub mod web;
