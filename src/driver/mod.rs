//! Drivers: what wires sources -> pipeline -> sinks and runs it. `replay`
//! reads recordings as fast as it can (or paced); `daemon` reads live
//! boards and stations until a signal.

pub mod daemon;
pub mod export;
pub mod replay;
pub mod wiring;

/// How the process allocates, set once at its start by the binary and by
/// the benchmarks' children, so that they measure what a user runs.
///
/// Large buffers (a segment's transforms, a matrix per update) come and go
/// all the time. With glibc's adaptive mmap threshold they end up in the
/// heap's free lists, which keep their pages: at 65536-sample segments that
/// was 2 to 7 MB of peak RSS, and a spread from run to run (96 to 101 MB).
/// A fixed threshold maps each one on its own and gives it back when
/// freed. At 1 MB, not 64 kB: the estimates of an update (vectors of a
/// few hundred kB at bands to 50 Hz) were mapped, faulted in and unmapped
/// again at every update, 13 % of such a replay's time; at 1 MB they are
/// reused from the heap, for 0.3-3.6 MB more peak RSS (`cargo bench
/// --bench footprint`, 2026-12-18).
pub fn fixed_mmap_threshold() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets an allocator parameter; the binary and the
    // benches' children call it first, before any thread starts.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 1024 * 1024);
    }
}
