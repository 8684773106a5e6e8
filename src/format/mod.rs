//! Formats: what knows only bytes, samples and numbers, and no config,
//! stage or file layout. Board frames and lines ([`wire`]), miniSEED
//! ([`mseed`]), StationXML ([`stationxml`]) and the evaluation of the
//! responses it describes ([`response`]).

pub mod inventory;
pub mod mseed;
pub mod resp;
pub mod response;
pub mod stationxml;
pub mod wire;
