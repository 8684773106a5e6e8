//! Turns a simulated sensor's samples (in counts) into the bytes its board
//! would send: frames or lines, time stamps, sequence numbers, and the
//! scenario's injected faults.

use rand::Rng;

use super::scenario::SimSensor;
use crate::format::wire::binary::{self, Flags, Frame, FrameHeader};
use crate::format::wire::{WireFormat, ascii};

/// What was injected, for truth.toml and the tests that check `inspect`.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Injected {
    pub frames_sent: u64,
    pub dropped_frames: u64,
    pub dropped_samples: u64,
    pub corrupt_frames: u64,
    pub restarts: u64,
    pub overflow_frames: u64,
    pub clipped_frames: u64,
    pub junk_bytes: u64,
}

/// Everything the board's stream needs besides the samples.
pub struct Timing {
    pub sample_rate_hz: f64,
    pub start_ns: i64,
}

/// Junk bytes that can never start a sync, so the counts stay predictable.
fn junk(rng: &mut impl Rng, len: usize, out: &mut Vec<u8>) {
    out.extend((0..len).map(|_| {
        let b = (rng.next_u32() & 0xFF) as u8;
        if b == binary::SYNC[0] { 0x00 } else { b }
    }));
}

/// Encodes `counts` (one series per channel) into the board's byte stream.
/// `clipped[n]` marks samples that were clipped to the format's range.
pub fn encode_stream(
    sensor: &SimSensor,
    counts: &[Vec<f64>],
    clipped: &[bool],
    timing: &Timing,
    rng: &mut impl Rng,
) -> (Vec<u8>, Injected) {
    let spec = &sensor.spec;
    let faults = &spec.faults;
    let n = counts[0].len();
    let channels = counts.len();
    let frame_len = match spec.format {
        WireFormat::Binary => spec.frame_len as usize,
        WireFormat::Ascii | WireFormat::Mseed | WireFormat::Seedlink => 1,
    };
    let mut out = Vec::new();
    let mut injected = Injected::default();
    let mut boot_id: u16 = 1;
    let mut seq: u32 = 0;
    let mut index_base = 0usize;
    for (k, start) in (0..n).step_by(frame_len).enumerate() {
        let k = k as u64;
        let len = frame_len.min(n - start);
        let mut flags = 0u8;
        if faults.restart_before_frames.contains(&k) {
            boot_id = boot_id.wrapping_add(1);
            seq = 0;
            index_base = start;
            flags |= Flags::POWER_UP;
            injected.restarts += 1;
        }
        let this_seq = seq;
        seq = seq.wrapping_add(1);
        if faults.drop_frames.contains(&k) {
            injected.dropped_frames += 1;
            injected.dropped_samples += len as u64;
            continue;
        }
        if faults.junk_before_frames.contains(&k) {
            junk(rng, faults.junk_len, &mut out);
            injected.junk_bytes += faults.junk_len as u64;
        }
        let mut samples = Vec::with_capacity(len * channels);
        for s in start..start + len {
            samples.extend(counts.iter().map(|c| c[s]));
        }
        if faults.nonfinite_frames.contains(&k) && !spec.sample_format.is_integer() {
            samples[0] = f64::NAN;
        }
        if faults.spike_frames.contains(&k) {
            let (lo, hi) = spec.sample_format.range();
            samples[0] = faults.spike_counts.clamp(lo, hi);
        }
        let steps = faults
            .time_step_before_frames
            .iter()
            .filter(|&&f| f <= k)
            .count();
        let mut shift_s = steps as f64 * faults.time_step_s;
        if faults.misstamp_frames.contains(&k) {
            shift_s += faults.misstamp_s;
        }
        let at = out.len();
        match spec.format {
            WireFormat::Binary => {
                if spec.time_valid {
                    flags |= Flags::TIME_VALID;
                }
                if clipped[start..start + len].iter().any(|&c| c) {
                    flags |= Flags::CLIPPED;
                    injected.clipped_frames += 1;
                }
                if faults.overflow_frames.contains(&k) {
                    flags |= Flags::OVERFLOW;
                    injected.overflow_frames += 1;
                }
                let offset_ns =
                    ((start as f64 / timing.sample_rate_hz + shift_s) * 1e9).round() as i64;
                let frame = Frame {
                    header: FrameHeader {
                        board_id: sensor.board_id,
                        channels: channels as u8,
                        format: spec.sample_format,
                        flags: Flags(flags),
                        samples_per_channel: len as u16,
                        boot_id,
                        rate_mhz: (timing.sample_rate_hz * 1000.0).round() as u32,
                        seq: this_seq,
                        first_index: (start - index_base) as u64,
                        time_ns: timing.start_ns + offset_ns,
                    },
                    samples,
                };
                binary::encode(&frame, &mut out);
            }
            WireFormat::Ascii | WireFormat::Mseed | WireFormat::Seedlink => {
                let line = ascii::Line {
                    sample_index: (start - index_base) as u64,
                    values: samples,
                };
                ascii::encode(&line, spec.checksum, &mut out);
            }
        }
        if faults.corrupt_frames.contains(&k) {
            // Binary: a payload byte; ASCII: the last digit before `*` or `\n`.
            let i = match spec.format {
                WireFormat::Binary => at + binary::HEADER_LEN + (out.len() - at - 40) / 2,
                WireFormat::Ascii | WireFormat::Mseed | WireFormat::Seedlink => {
                    let line = &out[at..];
                    at + line
                        .iter()
                        .position(|&b| b == b'*')
                        .unwrap_or(line.len() - 1)
                        - 1
                }
            };
            out[i] ^= match spec.format {
                WireFormat::Binary => 0xFF,
                WireFormat::Ascii | WireFormat::Mseed | WireFormat::Seedlink => 0x01,
            };
            injected.corrupt_frames += 1;
        }
        injected.frames_sent += 1;
    }
    (out, injected)
}
