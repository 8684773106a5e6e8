//! Steim-1 and Steim-2 difference compression (SEED manual, appendix B).
//!
//! Data come in 64-byte frames of sixteen 32-bit words. Word 0 of a frame
//! holds sixteen 2-bit codes, one per word, saying how that word is packed.
//! In the first frame, words 1 and 2 are the first and the last sample (the
//! forward and reverse integration constants). Decoding checks that the
//! differences really end at the last sample, which catches a corrupt frame.

use super::ByteOrder;

pub const FRAME_LEN: usize = 64;

/// Why a Steim payload cannot be trusted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SteimError {
    #[error("the frames hold {found} samples, the header says {expected}")]
    ShortData { expected: usize, found: usize },
    #[error(
        "Steim integrity check failed: the differences end at {found}, the last sample is {expected}"
    )]
    Integrity { expected: i32, found: i32 },
    #[error("a Steim-2 word has an undefined sub-code")]
    BadCode,
    #[error("the header says {expected} samples; {frames} Steim frames hold at most {most}")]
    TooMany {
        expected: usize,
        most: usize,
        frames: usize,
    },
}

fn word(data: &[u8], i: usize, order: ByteOrder) -> u32 {
    let b = [
        data[i * 4],
        data[i * 4 + 1],
        data[i * 4 + 2],
        data[i * 4 + 3],
    ];
    match order {
        ByteOrder::Big => u32::from_be_bytes(b),
        ByteOrder::Little => u32::from_le_bytes(b),
    }
}

/// Sign-extends the low `bits` of `v`.
fn signed(v: u32, bits: u32) -> i32 {
    ((v << (32 - bits)) as i32) >> (32 - bits)
}

/// Integrates differences into samples as they are unpacked: the first
/// difference refers to the record before and is replaced by `x0`.
struct Integrator {
    out: Vec<i32>,
    x: i32,
    expected: usize,
}

impl Integrator {
    #[inline]
    fn push(&mut self, d: i32) {
        if self.out.len() < self.expected {
            self.x = if self.out.is_empty() {
                self.x
            } else {
                self.x.wrapping_add(d)
            };
            self.out.push(self.x);
        }
    }

    /// The `n` fields of `bits` bits in the low `n * bits` bits, first
    /// field highest.
    #[inline]
    fn fields(&mut self, w: u32, n: u32, bits: u32) {
        for i in (0..n).rev() {
            self.push(signed(w >> (i * bits), bits));
        }
    }

    /// Steim-1 in little-endian words keeps its 8-bit differences in
    /// stream order and swaps 16-bit ones one by one: first field lowest.
    #[inline]
    fn fields_low_first(&mut self, w: u32, n: u32, bits: u32) {
        for i in 0..n {
            self.push(signed(w >> (i * bits), bits));
        }
    }
}

/// Decodes `expected` samples (Steim-1 if `level` is 1, else Steim-2).
pub fn decode(
    data: &[u8],
    expected: usize,
    level: u8,
    order: ByteOrder,
) -> Result<Vec<i32>, SteimError> {
    let frames = data.len() / FRAME_LEN;
    if expected == 0 {
        return Ok(Vec::new());
    }
    if frames == 0 {
        return Err(SteimError::ShortData { expected, found: 0 });
    }
    // The most a frame can hold: 15 words of differences, 4 each in
    // Steim-1, 7 in Steim-2. A header that claims more (2^32 samples in a
    // 125-byte record) is refused before anything is reserved for them.
    let most = frames * 15 * if level == 1 { 4 } else { 7 };
    if expected > most {
        return Err(SteimError::TooMany {
            expected,
            most,
            frames,
        });
    }
    let x0 = word(data, 1, order) as i32;
    let xn = word(data, 2, order) as i32;
    let mut acc = Integrator {
        out: Vec::with_capacity(expected),
        x: x0,
        expected,
    };
    let steim1_le = level == 1 && order == ByteOrder::Little;
    'frames: for f in 0..frames {
        let frame = &data[f * FRAME_LEN..(f + 1) * FRAME_LEN];
        let codes = word(frame, 0, order);
        let first = if f == 0 { 3 } else { 1 };
        for w in first..16 {
            if acc.out.len() >= expected {
                break 'frames;
            }
            let v = word(frame, w, order);
            match ((codes >> (30 - 2 * w)) & 3, level) {
                (0, _) => {}
                (1, _) if steim1_le => acc.fields_low_first(v, 4, 8),
                (1, _) => acc.fields(v, 4, 8),
                (2, 1) if steim1_le => acc.fields_low_first(v, 2, 16),
                (2, 1) => acc.fields(v, 2, 16),
                (3, 1) => acc.push(v as i32),
                (2, _) => match v >> 30 {
                    1 => acc.fields(v, 1, 30),
                    2 => acc.fields(v, 2, 15),
                    3 => acc.fields(v, 3, 10),
                    _ => return Err(SteimError::BadCode),
                },
                (_, _) => match v >> 30 {
                    0 => acc.fields(v, 5, 6),
                    1 => acc.fields(v, 6, 5),
                    2 => acc.fields(v, 7, 4),
                    _ => return Err(SteimError::BadCode),
                },
            }
        }
    }
    if acc.out.len() < expected {
        return Err(SteimError::ShortData {
            expected,
            found: acc.out.len(),
        });
    }
    if acc.x != xn {
        return Err(SteimError::Integrity {
            expected: xn,
            found: acc.x,
        });
    }
    Ok(acc.out)
}

/// Steim-2 packings from densest to sparsest: (values per word, bits,
/// 2-bit code, sub-code in the word's top two bits or None).
const STEIM2: [(usize, u32, u32, Option<u32>); 7] = [
    (7, 4, 3, Some(2)),
    (6, 5, 3, Some(1)),
    (5, 6, 3, Some(0)),
    (4, 8, 1, None),
    (3, 10, 2, Some(3)),
    (2, 15, 2, Some(2)),
    (1, 30, 2, Some(1)),
];

fn fits(d: i32, bits: u32) -> bool {
    let lim = 1i64 << (bits - 1);
    (-lim..lim).contains(&(d as i64))
}

/// The true difference b - a, if it fits `bits` signed bits (readers may
/// not wrap, so a wrapped difference is not used).
fn difference(a: i32, b: i32, bits: u32) -> Option<i32> {
    let d = b as i64 - a as i64;
    let lim = 1i64 << (bits - 1);
    (-lim..lim).contains(&d).then_some(d as i32)
}

/// Whether every difference of `samples` fits Steim-2's 30 bits.
pub fn steim2_can_encode(samples: &[i32]) -> bool {
    samples
        .windows(2)
        .all(|w| difference(w[0], w[1], 30).is_some())
}

/// Packs as many of `samples` as fit in `max_frames` Steim-2 frames
/// (big-endian); returns the bytes (whole frames) and how many samples they
/// hold. `previous` is the sample before the first: its difference is
/// stored (0 if it does not fit) but readers do not use it. Every
/// difference must fit 30 bits ([`steim2_can_encode`]).
pub fn encode_steim2(samples: &[i32], previous: i32, max_frames: usize) -> (Vec<u8>, usize) {
    let diff = |i: usize| -> i32 {
        if i == 0 {
            difference(previous, samples[0], 30).unwrap_or(0)
        } else {
            samples[i].wrapping_sub(samples[i - 1])
        }
    };
    let mut frames: Vec<[u32; 16]> = Vec::new();
    let mut frame = [0u32; 16];
    let (mut w, mut first_word) = (3, 3);
    let mut i = 0;
    while i < samples.len() && frames.len() < max_frames {
        let left = samples.len() - i;
        let Some(&(n, bits, code, sub)) = STEIM2
            .iter()
            .find(|&&(n, bits, ..)| n <= left && (0..n).all(|k| fits(diff(i + k), bits)))
        else {
            break;
        };
        let mask = (1u32 << bits) - 1;
        let mut v = sub.map_or(0, |s| s << 30);
        for k in 0..n {
            v |= (diff(i + k) as u32 & mask) << ((n - 1 - k) as u32 * bits);
        }
        frame[w] = v;
        frame[0] |= code << (30 - 2 * w);
        i += n;
        w += 1;
        if w == 16 {
            frames.push(frame);
            frame = [0; 16];
            (w, first_word) = (1, 1);
        }
    }
    if w > first_word && frames.len() < max_frames {
        frames.push(frame);
    }
    if i == 0 {
        return (Vec::new(), 0);
    }
    frames[0][1] = samples[0] as u32;
    frames[0][2] = samples[i - 1] as u32;
    let mut out = Vec::with_capacity(frames.len() * FRAME_LEN);
    for v in frames.iter().flatten() {
        out.extend_from_slice(&v.to_be_bytes());
    }
    (out, i)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_in_frame_budget() {
        let mut x = 0i64;
        let samples: Vec<i32> = (0..5000)
            .map(|i| {
                x += ((i * 7919) % 2001) as i64 - 1000 + if i % 97 == 0 { 1 << 20 } else { 0 };
                x as i32
            })
            .collect();
        let mut at = 0;
        let mut prev = 0;
        while at < samples.len() {
            let (bytes, n) = encode_steim2(&samples[at..], prev, 7);
            assert!(n > 0 && bytes.len() <= 7 * FRAME_LEN);
            let back = decode(&bytes, n, 2, ByteOrder::Big).unwrap();
            assert_eq!(back, samples[at..at + n]);
            prev = samples[at + n - 1];
            at += n;
        }
    }

    #[test]
    fn corrupt_frame_fails_integrity() {
        let samples: Vec<i32> = (0..100).map(|i| i * i).collect();
        let (mut bytes, n) = encode_steim2(&samples, 0, 7);
        bytes[20] ^= 0x10;
        assert!(decode(&bytes, n, 2, ByteOrder::Big).is_err());
    }

    #[test]
    fn a_count_the_frames_cannot_hold_is_refused_before_anything_is_reserved() {
        let samples: Vec<i32> = (0..10).collect();
        let (bytes, _) = encode_steim2(&samples, 0, 1);
        // One frame: at most 105 Steim-2 samples, 60 Steim-1.
        let e = decode(&bytes, 1 << 32, 2, ByteOrder::Big).unwrap_err();
        assert!(matches!(e, SteimError::TooMany { most: 105, .. }), "{e}");
        assert!(matches!(
            decode(&bytes, 61, 1, ByteOrder::Big),
            Err(SteimError::TooMany { most: 60, .. })
        ));
    }
}
