//! Drivers: what wires sources -> pipeline -> sinks and runs it. `replay`
//! reads recordings as fast as it can (or paced); `daemon` reads live
//! boards and stations until a signal.

pub mod daemon;
pub mod export;
pub mod replay;
pub mod wiring;
