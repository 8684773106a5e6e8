//! Property tests of the streaming decoder: random frame sequences with
//! random corruption, random chunking, and arbitrary bytes.

use bytes::BytesMut;
use huddle::format::wire::binary::{self, Flags, Frame, FrameHeader, SampleFormat};
use huddle::format::wire::{BoardDecoder, Record};
use proptest::prelude::*;
use tokio_util::codec::Decoder;

fn arb_frame() -> impl Strategy<Value = Frame> {
    (
        1u8..=4,
        1u16..=24,
        prop_oneof![
            Just(SampleFormat::I24),
            Just(SampleFormat::I32),
            Just(SampleFormat::F32)
        ],
        any::<u32>(),
        any::<u64>(),
        0u8..16,
    )
        .prop_flat_map(|(channels, spc, format, seq, index, flags)| {
            let n = channels as usize * spc as usize;
            proptest::collection::vec(-8_388_608i32..8_388_608, n).prop_map(move |vals| Frame {
                header: FrameHeader {
                    board_id: 3,
                    channels,
                    format,
                    flags: Flags(flags),
                    samples_per_channel: spc,
                    boot_id: 1,
                    rate_mhz: 200_000,
                    seq,
                    first_index: index >> 8,
                    time_ns: 1_700_000_000_000_000_000,
                },
                samples: vals.into_iter().map(|v| v as f64).collect(),
            })
        })
}

/// What happens to one frame on the way.
#[derive(Debug, Clone)]
enum Damage {
    None,
    /// XOR a byte at this fraction of the frame's length with a non-zero mask.
    Flip(f64, u8),
    /// Cut the frame to this fraction of its length.
    Truncate(f64),
}

fn arb_damage() -> impl Strategy<Value = Damage> {
    prop_oneof![
        3 => Just(Damage::None),
        1 => (0.0..1.0f64, 1u8..=255).prop_map(|(at, m)| Damage::Flip(at, m)),
        1 => (0.0..1.0f64).prop_map(Damage::Truncate),
    ]
}

fn decode_in_chunks(bytes: &[u8], chunks: &[usize]) -> Vec<Frame> {
    let mut decoder = BoardDecoder::binary();
    let mut buf = BytesMut::new();
    let mut out = Vec::new();
    let mut at = 0;
    let mut sizes = chunks.iter().cycle();
    while at < bytes.len() {
        let n = (*sizes.next().unwrap()).min(bytes.len() - at);
        buf.extend_from_slice(&bytes[at..at + n]);
        at += n;
        while let Some(b) = decoder.decode(&mut buf).unwrap() {
            if let Record::Frame(f) = b.record {
                out.push(f);
            }
        }
        assert!(
            buf.len() <= binary::MAX_FRAME_LEN,
            "held {} bytes",
            buf.len()
        );
    }
    while let Some(b) = decoder.decode_eof(&mut buf).unwrap() {
        if let Record::Frame(f) = b.record {
            out.push(f);
        }
    }
    let c = decoder.counters();
    assert_eq!(c.bytes, bytes.len() as u64, "every byte is accounted for");
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn every_untouched_frame_decodes(
        frames in proptest::collection::vec((arb_frame(), arb_damage(),
            proptest::collection::vec(any::<u8>(), 0..12)), 1..12),
        chunks in proptest::collection::vec(1usize..300, 1..8),
    ) {
        let mut bytes = Vec::new();
        // Each frame's place in the stream and its full encoding, for the
        // ones that were truncated: the bytes after the cut may complete it
        // by chance (a 1-in-256 match of a missing last byte), and then the
        // stream really holds the frame.
        let mut untouched = Vec::new();
        let mut truncated = Vec::new();
        for (frame, damage, junk) in &frames {
            bytes.extend_from_slice(junk);
            let mut enc = Vec::new();
            binary::encode(frame, &mut enc);
            match damage {
                Damage::None => untouched.push(frame.clone()),
                Damage::Flip(at, mask) => {
                    let i = (at * enc.len() as f64) as usize;
                    enc[i] ^= mask;
                }
                Damage::Truncate(at) => {
                    truncated.push((untouched.len(), bytes.len(), enc.clone(), frame.clone()));
                    enc.truncate((at * enc.len() as f64) as usize);
                }
            }
            bytes.extend_from_slice(&enc);
        }
        for (place, start, full, frame) in truncated.into_iter().rev() {
            if bytes.get(start..start + full.len()) == Some(&full[..]) {
                untouched.insert(place, frame);
            }
        }
        let decoded = decode_in_chunks(&bytes, &chunks);
        prop_assert_eq!(decoded, untouched);
    }

    #[test]
    fn arbitrary_bytes_never_panic_nor_overfill(
        bytes in proptest::collection::vec(any::<u8>(), 0..4000),
        chunks in proptest::collection::vec(1usize..500, 1..8),
    ) {
        decode_in_chunks(&bytes, &chunks);
        let mut ascii = BoardDecoder::ascii(3);
        let mut buf = BytesMut::from(&bytes[..]);
        while ascii.decode_eof(&mut buf).unwrap().is_some() {}
        prop_assert_eq!(ascii.counters().bytes, bytes.len() as u64);
    }

    #[test]
    fn a_header_claiming_a_huge_frame_does_not_hide_later_frames(
        frame in arb_frame(),
        spc in 2000u16..=4096,
    ) {
        // A corrupt header whose length runs past the end of the stream.
        let mut fake = frame.clone();
        fake.header.channels = 4;
        fake.header.samples_per_channel = spc;
        fake.header.format = SampleFormat::I32;
        fake.samples = vec![0.0; 4 * spc as usize];
        let mut enc = Vec::new();
        binary::encode(&fake, &mut enc);
        let mut bytes = enc[..binary::HEADER_LEN].to_vec();
        binary::encode(&frame, &mut bytes);
        let decoded = decode_in_chunks(&bytes, &[64]);
        prop_assert_eq!(decoded, vec![frame]);
    }
}
