//! Writing miniSEED 2.4 records: fixed-length, big-endian, blockettes 1000
//! (encoding, record length) and 1001 (microseconds), as SeedLink servers,
//! SDS archives and every reader expect. Integer samples go as Steim-2
//! (int32 where a difference does not fit 30 bits), floats as float32.

use super::{Encoding, SeedId, steim};

/// The fixed header and the two blockettes take the first 64 bytes.
pub const DATA_OFFSET: usize = 64;

/// What every record of one channel shares.
#[derive(Debug, Clone)]
pub struct ChannelSpec {
    pub id: SeedId,
    pub sample_rate_hz: f64,
    /// A power of two from 128 to 65536 bytes.
    pub record_len: usize,
}

/// Samples to pack, from one contiguous stretch.
#[derive(Debug, Clone, Copy)]
pub enum SampleSlice<'a> {
    Int(&'a [i32]),
    Float(&'a [f64]),
}

impl SampleSlice<'_> {
    pub fn len(&self) -> usize {
        match self {
            SampleSlice::Int(v) => v.len(),
            SampleSlice::Float(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The SEED rate factor and multiplier of a rate, exact to 1e-4 Hz.
pub fn rate_factor_multiplier(rate: f64) -> Option<(i16, i16)> {
    if !(rate.is_finite() && rate > 0.0) {
        return None;
    }
    for k in 0..=4 {
        let scaled = rate * 10f64.powi(k);
        let r = scaled.round();
        if (scaled - r).abs() < 1e-6 && (1.0..=32767.0).contains(&r) {
            let mult = if k == 0 { 1 } else { -(10i16.pow(k as u32)) };
            return Some((r as i16, mult));
        }
    }
    let period = (1.0 / rate).round();
    ((1.0 / rate - period).abs() < 1e-9 && period <= 32767.0).then(|| (-(period as i16), 1))
}

/// Packs one record of `samples` starting at `start_ns`, with sequence
/// number `sequence`; returns the record and how many samples it holds
/// (as many as fit). `previous` is the sample before the first, if any.
pub fn pack_record(
    spec: &ChannelSpec,
    sequence: u32,
    start_ns: i64,
    samples: SampleSlice,
    previous: Option<i32>,
) -> Option<(Vec<u8>, usize)> {
    let (factor, mult) = rate_factor_multiplier(spec.sample_rate_hz)?;
    if !spec.record_len.is_power_of_two() || !(128..=65536).contains(&spec.record_len) {
        return None;
    }
    let room = spec.record_len - DATA_OFFSET;
    let (encoding, payload, n) = match samples {
        SampleSlice::Int(v) => {
            let frames = room / steim::FRAME_LEN;
            let steim_part = &v[..v.len().min(frames * 15 * 7)];
            if steim::steim2_can_encode(steim_part) {
                let (bytes, n) = steim::encode_steim2(v, previous.unwrap_or(v[0]), frames);
                (Encoding::Steim2, bytes, n)
            } else {
                let n = v.len().min(room / 4);
                let bytes = v[..n].iter().flat_map(|x| x.to_be_bytes()).collect();
                (Encoding::Int32, bytes, n)
            }
        }
        SampleSlice::Float(v) => {
            let n = v.len().min(room / 4);
            let bytes = v[..n]
                .iter()
                .flat_map(|&x| (x as f32).to_be_bytes())
                .collect();
            (Encoding::Float32, bytes, n)
        }
    };
    if n == 0 {
        return None;
    }
    let mut r = vec![0u8; spec.record_len];
    r[..6].copy_from_slice(format!("{:06}", sequence % 1_000_000).as_bytes());
    r[6] = b'D';
    r[7] = b' ';
    let put = |r: &mut [u8], at: usize, width: usize, s: &str| {
        let b = s.as_bytes();
        for i in 0..width {
            r[at + i] = b.get(i).copied().unwrap_or(b' ');
        }
    };
    put(&mut r, 8, 5, &spec.id.station);
    put(&mut r, 13, 2, &spec.id.location);
    put(&mut r, 15, 3, &spec.id.channel);
    put(&mut r, 18, 2, &spec.id.network);
    let days = start_ns.div_euclid(86_400_000_000_000);
    let in_day = start_ns.rem_euclid(86_400_000_000_000);
    let (year, doy) = crate::time::year_doy(days);
    let secs = in_day / 1_000_000_000;
    let sub_us = (in_day % 1_000_000_000) / 1000;
    r[20..22].copy_from_slice(&(year as u16).to_be_bytes());
    r[22..24].copy_from_slice(&(doy as u16).to_be_bytes());
    r[24] = (secs / 3600) as u8;
    r[25] = (secs / 60 % 60) as u8;
    r[26] = (secs % 60) as u8;
    r[28..30].copy_from_slice(&((sub_us / 100) as u16).to_be_bytes());
    r[30..32].copy_from_slice(&(n as u16).to_be_bytes());
    r[32..34].copy_from_slice(&factor.to_be_bytes());
    r[34..36].copy_from_slice(&mult.to_be_bytes());
    r[39] = 2; // blockettes
    r[44..46].copy_from_slice(&(DATA_OFFSET as u16).to_be_bytes());
    r[46..48].copy_from_slice(&48u16.to_be_bytes());
    // Blockette 1000: encoding, big-endian words, record length exponent.
    r[48..50].copy_from_slice(&1000u16.to_be_bytes());
    r[50..52].copy_from_slice(&56u16.to_be_bytes());
    r[52] = encoding.code();
    r[53] = 1;
    r[54] = spec.record_len.trailing_zeros() as u8;
    // Blockette 1001: the microseconds below BTIME's 100 us.
    r[56..58].copy_from_slice(&1001u16.to_be_bytes());
    r[61] = (sub_us % 100) as u8;
    r[63] = (payload.len() / steim::FRAME_LEN) as u8;
    r[DATA_OFFSET..DATA_OFFSET + payload.len()].copy_from_slice(&payload);
    Some((r, n))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::mseed::{Samples, parse_record};

    fn spec() -> ChannelSpec {
        ChannelSpec {
            id: SeedId::parse("XX.HUD1..HNZ").unwrap(),
            sample_rate_hz: 200.0,
            record_len: 512,
        }
    }

    #[test]
    fn packed_records_parse_back() {
        let v: Vec<i32> = (0..1000).map(|i| (i * 37 % 1001) - 500).collect();
        let t0 = 1_503_705_600_019_537_000; // 2017-08-26T00:00:00.019537
        let (rec, n) = pack_record(&spec(), 7, t0, SampleSlice::Int(&v), None).unwrap();
        assert_eq!(rec.len(), 512);
        let back = parse_record(&rec).unwrap();
        assert_eq!(back.header.start_ns, t0);
        assert_eq!(back.header.id.to_string(), "XX.HUD1..HNZ");
        assert_eq!(back.header.sequence, 7);
        assert_eq!(back.samples, Samples::Int(v[..n].to_vec()));
        let big = [i32::MIN, i32::MAX, 0];
        let (rec, n) = pack_record(&spec(), 8, t0, SampleSlice::Int(&big), None).unwrap();
        assert_eq!(n, 3);
        assert_eq!(
            parse_record(&rec).unwrap().samples,
            Samples::Int(big.to_vec())
        );
        let f = [0.5, -1.25, 3e-7];
        let (rec, _) = pack_record(&spec(), 9, t0, SampleSlice::Float(&f), None).unwrap();
        let Samples::Float(back) = parse_record(&rec).unwrap().samples else {
            panic!("floats come back as floats")
        };
        assert_eq!(back, f.map(|x| x as f32 as f64));
    }

    #[test]
    fn rates() {
        assert_eq!(rate_factor_multiplier(200.0), Some((200, 1)));
        assert_eq!(rate_factor_multiplier(12.5), Some((125, -10)));
        assert_eq!(rate_factor_multiplier(0.1), Some((1, -10)));
        assert_eq!(rate_factor_multiplier(1.0 / 60.0), Some((-60, 1)));
    }
}
