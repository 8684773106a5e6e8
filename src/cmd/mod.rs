//! The subcommands' glue: parse nothing, print results, map errors.

pub mod check_config;
pub mod export;
pub mod inspect;
pub mod plot;
pub mod replay;
pub mod simulate;
pub mod tail;
