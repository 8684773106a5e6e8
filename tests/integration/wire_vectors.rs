//! The decoder against `shared/protocol-vectors.json` (copied to tests/data),
//! fed whole, one byte at a time and in random chunks.

use bytes::BytesMut;
use huddle::format::wire::binary::{self, Frame, SampleFormat};
use huddle::format::wire::{Block, BoardDecoder, Record, ascii};
use serde_json::Value;
use tokio_util::codec::Decoder;

fn vectors() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/protocol-vectors.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

fn unhex(s: &str) -> Vec<u8> {
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap())
        .collect()
}

/// Feeds `bytes` in chunks of the sizes `chunk` yields, then ends the stream.
fn decode_chunked(
    bytes: &[u8],
    mut decoder: BoardDecoder,
    mut chunk: impl FnMut() -> usize,
) -> (Vec<Block>, BoardDecoder) {
    let mut buf = BytesMut::new();
    let mut blocks = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        let n = chunk().clamp(1, bytes.len() - at);
        buf.extend_from_slice(&bytes[at..at + n]);
        at += n;
        while let Some(b) = decoder.decode(&mut buf).unwrap() {
            blocks.push(b);
        }
        assert!(buf.len() <= binary::MAX_FRAME_LEN);
    }
    while let Some(b) = decoder.decode_eof(&mut buf).unwrap() {
        blocks.push(b);
    }
    assert!(buf.is_empty());
    (blocks, decoder)
}

/// Whole, byte by byte, and a few random chunkings: all must agree.
fn decode_every_way(bytes: &[u8], make: impl Fn() -> BoardDecoder) -> Vec<Block> {
    let (whole, _) = decode_chunked(bytes, make(), || usize::MAX);
    let (bytewise, _) = decode_chunked(bytes, make(), || 1);
    assert_eq!(whole, bytewise);
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    for _ in 0..20 {
        let (chunked, _) = decode_chunked(bytes, make(), || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % 9) as usize + 1
        });
        assert_eq!(whole, chunked);
    }
    whole
}

fn frame_of(block: &Block) -> &Frame {
    match &block.record {
        Record::Frame(f) => f,
        Record::Line(_) | Record::Series(_) => panic!("expected a frame"),
    }
}

fn flat_samples(case: &Value) -> Vec<f64> {
    case["samples"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|s| s.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
        .collect()
}

#[test]
fn binary_vectors_decode_exactly() {
    let v = vectors();
    for case in v["binary"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let bytes = unhex(case["hex"].as_str().unwrap());
        let blocks = decode_every_way(&bytes, BoardDecoder::binary);
        if !case["valid"].as_bool().unwrap() {
            assert!(blocks.is_empty(), "{name}: must be rejected");
            continue;
        }
        assert_eq!(blocks.len(), 1, "{name}");
        let f = frame_of(&blocks[0]);
        let h = &f.header;
        assert_eq!(
            h.board_id as u64,
            case["board_id"].as_u64().unwrap(),
            "{name}"
        );
        assert_eq!(h.seq as u64, case["seq"].as_u64().unwrap(), "{name}");
        assert_eq!(h.first_index, case["first_sample_index"].as_u64().unwrap());
        assert_eq!(h.time_ns, case["time_ns"].as_i64().unwrap(), "{name}");
        assert_eq!(h.sample_rate_hz(), case["sample_rate_hz"].as_f64().unwrap());
        assert_eq!(
            h.boot_id as u64,
            case["boot_id"].as_u64().unwrap(),
            "{name}"
        );
        assert_eq!(h.format.to_string(), case["format"].as_str().unwrap());
        assert_eq!(h.flags.0 as u64, case["flags"].as_u64().unwrap(), "{name}");
        assert_eq!(f.samples, flat_samples(case), "{name}");
        // The encoder gives back the very same bytes.
        let mut out = Vec::new();
        binary::encode(f, &mut out);
        assert_eq!(out, bytes, "{name}: re-encoding");
    }
}

#[test]
fn invalid_binary_vectors_are_counted_by_kind() {
    let v = vectors();
    let case = |name: &str| {
        let c = v["binary"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["name"] == name)
            .unwrap();
        unhex(c["hex"].as_str().unwrap())
    };
    let (_, d) = decode_chunked(&case("bad-crc"), BoardDecoder::binary(), || 5);
    assert_eq!(d.counters().crc_failures, 1);
    assert_eq!(d.counters().header_rejects, 0);
    let (_, d) = decode_chunked(&case("bad-version"), BoardDecoder::binary(), || 5);
    assert_eq!(d.counters().header_rejects, 1);
    assert_eq!(d.counters().crc_failures, 0);
    assert_eq!(d.counters().bytes, d.counters().bytes_skipped);
}

#[test]
fn noisy_stream_yields_exactly_its_two_frames() {
    let v = vectors();
    let stream = &v["stream"];
    let bytes = unhex(stream["hex"].as_str().unwrap());
    let blocks = decode_every_way(&bytes, BoardDecoder::binary);
    let expected = stream["frames"].as_array().unwrap();
    assert_eq!(blocks.len(), expected.len());
    for (block, want) in blocks.iter().zip(expected) {
        let f = frame_of(block);
        assert_eq!(f.header.seq as u64, want["seq"].as_u64().unwrap());
        assert_eq!(
            f.header.first_index,
            want["first_sample_index"].as_u64().unwrap()
        );
        assert_eq!(f.samples, flat_samples(want));
    }
    assert!(blocks[1].continuity.is_contiguous());
    let (_, d) = decode_chunked(&bytes, BoardDecoder::binary(), || 3);
    let c = d.counters();
    assert_eq!(c.frames, 2);
    assert_eq!(c.bytes, bytes.len() as u64);
    let good: u64 = blocks
        .iter()
        .map(|b| frame_of(b).header.frame_len() as u64)
        .sum();
    assert_eq!(c.bytes_skipped, bytes.len() as u64 - good);
    assert_eq!(c.frames_lost + c.index_gaps + c.restarts, 0);
}

#[test]
fn ascii_vectors() {
    let v = vectors();
    for case in v["ascii"].as_array().unwrap() {
        let line = case["line"].as_str().unwrap().as_bytes();
        let blocks = decode_every_way(line, || BoardDecoder::ascii(3));
        if !case["valid"].as_bool().unwrap() {
            assert!(blocks.is_empty(), "{}: {}", case["line"], case["why"]);
            continue;
        }
        assert_eq!(blocks.len(), 1);
        let Record::Line(l) = &blocks[0].record else {
            panic!("expected a line")
        };
        assert_eq!(l.sample_index, case["sample_index"].as_u64().unwrap());
        let want: Vec<f64> = case["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(l.values, want);
    }
}

#[test]
fn ascii_counters_name_each_rejection() {
    let v = vectors();
    let all: String = v["ascii"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["line"].as_str().unwrap())
        .collect();
    let (blocks, d) = decode_chunked(all.as_bytes(), BoardDecoder::ascii(3), || 4);
    assert_eq!(blocks.len(), 2);
    let c = d.counters();
    assert_eq!(c.crc_failures, 1, "wrong checksum");
    assert_eq!(c.status_lines, 1);
    assert_eq!(c.header_rejects, 1, "empty field");
    assert_eq!(c.bytes, all.len() as u64);
    assert!(blocks[1].continuity.is_contiguous());
}

#[test]
fn ascii_overlong_line_is_skipped_and_the_next_line_decodes() {
    let mut bytes = vec![b'7'; ascii::MAX_LINE_LEN * 3];
    bytes.extend_from_slice(b"\n5,1,2,3\n");
    let (blocks, d) = decode_chunked(&bytes, BoardDecoder::ascii(3), || 100);
    assert_eq!(blocks.len(), 1);
    assert_eq!(blocks[0].first_index(), 5);
    assert_eq!(d.counters().header_rejects, 1);
}

#[test]
fn i24_sign_extension_and_saturation() {
    let header = binary::FrameHeader {
        board_id: 1,
        channels: 2,
        format: SampleFormat::I24,
        flags: Default::default(),
        samples_per_channel: 2,
        boot_id: 0,
        rate_mhz: 200_000,
        seq: 0,
        first_index: 0,
        time_ns: 0,
    };
    let frame = Frame {
        header,
        samples: vec![-1.0, 8_388_607.0, -8_388_608.0, 1e9],
    };
    let mut out = Vec::new();
    binary::encode(&frame, &mut out);
    let (blocks, _) = decode_chunked(&out, BoardDecoder::binary(), || 7);
    assert_eq!(
        blocks[0].samples(),
        &[-1.0, 8_388_607.0, -8_388_608.0, 8_388_607.0]
    );
}
