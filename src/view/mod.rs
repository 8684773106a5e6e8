//! Views: what reads the outputs back for a person. `tail` follows
//! estimates.jsonl in a terminal, `plot` draws spectra.csv and the noise
//! history.

mod health;
pub mod plot;
mod style;
pub mod tail;
