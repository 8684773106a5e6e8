//! Sinks: where data and estimates go. For now the miniSEED archive; the
//! estimate outputs (`output`) move here as they grow.

pub mod sds;
