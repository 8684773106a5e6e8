//! huddle: self-noise of collocated seismic sensors and accelerometers.
//!
//! The modules are layers, each importing only those below it
//! (`docs/architecture.md`, checked by `tests/layers.rs`):
//!
//! | layer | modules |
//! |---|---|
//! | drivers | [`driver`]: replay and the daemon, one wiring for both |
//! | views | [`view`]: `tail` and `plot`, which read the outputs |
//! | sinks | [`sink`]: estimate files, the SDS archive, DataLink, recordings |
//! | records | [`report`]: what an update says |
//! | pipeline | [`pipeline`]: align, segment, spectra, estimate |
//! | sources | [`source`], [`sim`]: boards, miniSEED, SeedLink, fixtures |
//! | config | [`config`]: the TOML as plain data |
//! | formats | [`format`]: board frames, miniSEED, StationXML, responses |
//! | base | [`error`], [`time`], [`net`] |

pub mod config;
pub mod driver;
pub mod error;
pub mod format;
pub mod net;
pub mod pipeline;
pub mod report;
pub mod sim;
pub mod sink;
pub mod source;
pub mod time;
pub mod view;
