//! Every integration test in one crate, so that the huddle library and its
//! dependencies are linked into one test binary rather than one per file
//! (most of a fresh `cargo test`'s time went to linking). Each module is a
//! subject: run one with `cargo test --test integration <module>::`.
//! `tests/daemon.rs` stays a binary of its own: its tests time a live
//! daemon, and must not share the two cores with the Monte Carlo ones.

mod common;

mod config_errors;
mod demo_and_layouts;
mod estimators;
mod faults;
mod first_day;
mod golden;
mod infrasound;
mod inspect;
mod layers;
mod mseed;
mod plot;
mod ppsd;
mod precision;
mod replay;
mod ringserver;
mod simulate;
mod tail;
mod window_store;
mod wire_props;
mod wire_vectors;
