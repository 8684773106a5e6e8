//! Sinks: where data and estimates go. The miniSEED archive (SDS), and
//! DataLink to a ringserver with its on-disk spool; the estimate outputs
//! (`output`) move here as they grow.

pub mod datalink;
pub mod sds;
pub mod spool;
