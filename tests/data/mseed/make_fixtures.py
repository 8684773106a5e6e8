#!/usr/bin/env python3
"""Writes the miniSEED and StationXML fixtures of huddle's tests with other
implementations: ObsPy 1.5.1 (libmseed 2) for miniSEED 2.4 and StationXML,
pymseed 1.0.1 (libmseed 3) for miniSEED 3, and numpy/scipy for the expected
spectra. `cargo test` only reads what this wrote; it never runs Python.

Rerun (from the repository root):
    pip install obspy==1.5.1 pymseed==1.0.1
    python3 tests/data/mseed/make_fixtures.py [../shared/data/ground-motion]
"""

import json
import os
import sys

import numpy as np
import obspy
import pymseed
import scipy.signal
from obspy import Stream, Trace, UTCDateTime
from obspy.core.inventory import (
    Channel,
    InstrumentSensitivity,
    Inventory,
    Network,
    Response,
    Site,
    Station,
)
from obspy.core.inventory.response import (
    CoefficientsTypeResponseStage,
    FIRResponseStage,
    PolesZerosResponseStage,
)

HERE = os.path.dirname(os.path.abspath(__file__))
rng = np.random.default_rng(20261213)


def ns(t):
    return int(UTCDateTime(t).ns)


def write(path, obj):
    with open(os.path.join(HERE, path), "w") as f:
        json.dump(obj, f, indent=1, sort_keys=True)
        f.write("\n")


def summary(values):
    v = np.asarray(values)
    if v.dtype.kind in "iu":
        return {"npts": len(v), "sum": int(v.astype(np.int64).sum()),
                "first": [int(x) for x in v[:3]], "last": [int(x) for x in v[-3:]]}
    return {"npts": len(v), "sum": float(v.astype(np.float64).sum()),
            "first": [float(x) for x in v[:3]], "last": [float(x) for x in v[-3:]]}


def codec_vectors():
    """One file per version, encoding, record length and byte order."""
    walk = np.cumsum(rng.integers(-3000, 3000, 1500)).astype(np.int32)
    walk[700] += 200_000  # a large difference: 30-bit Steim-2 words
    small = (walk // 8).astype(np.int16)  # fits int16
    start = UTCDateTime("2026-03-01T12:34:56.789012")
    cases = {}
    os.makedirs(os.path.join(HERE, "codec"), exist_ok=True)
    for enc in ["STEIM1", "STEIM2", "INT16", "INT32", "FLOAT32", "FLOAT64"]:
        data = {"INT16": small, "FLOAT32": walk.astype(np.float32) / 7,
                "FLOAT64": walk.astype(np.float64) / 7}.get(enc, walk)
        for reclen in [256, 512, 4096]:
            for order in ([">", "<"] if reclen == 512 else [">"]):
                name = f"v2-{enc.lower()}-{reclen}{'-le' if order == '<' else ''}.mseed"
                tr = Trace(data.copy(), header={"network": "XX", "station": "COD", "location": "00",
                                                "channel": "HNZ", "sampling_rate": 100.0,
                                                "starttime": start})
                tr.write(os.path.join(HERE, "codec", name), format="MSEED", encoding=enc,
                         reclen=reclen, byteorder=order)
                back = obspy.read(os.path.join(HERE, "codec", name))
                assert len(back) == 1
                cases[name] = dict(summary(back[0].data), id=back[0].id, start_ns=back[0].stats.starttime.ns,
                                   rate=back[0].stats.sampling_rate)
        for reclen in [512, 4096]:
            name = f"v3-{enc.lower()}-{reclen}.mseed"
            tl = pymseed.MS3TraceList()
            kind = "f" if data.dtype == np.float32 else ("d" if data.dtype == np.float64 else "i")
            tl.add_data("FDSN:XX_COD_00_H_N_Z", data.tolist(), kind, 100.0, starttime=start.ns)
            path = os.path.join(HERE, "codec", name)
            if os.path.exists(path):
                os.remove(path)
            tl.to_file(path, max_record_length=reclen, encoding=getattr(pymseed.DataEncoding, enc),
                       format_version=3)
            back = pymseed.MS3TraceList.from_file(path, unpack_data=True)
            segs = [s for t in back for s in t]
            assert len(segs) == 1
            vals = np.asarray(segs[0].datasamples)
            cases[name] = dict(summary(vals.astype(data.dtype)), id="XX.COD.00.HNZ", start_ns=start.ns, rate=100.0)
    write("codec/expected.json", cases)


def damage():
    """Corrupt records: a Steim-2 frame, a v3 CRC, a truncated file."""
    src = open(os.path.join(HERE, "codec", "v2-steim2-512.mseed"), "rb").read()
    bad = bytearray(src)
    bad[512 + 64 + 40] ^= 0x5A  # inside record 2's first frame
    open(os.path.join(HERE, "codec", "bad-steim2.mseed"), "wb").write(bad)
    src3 = open(os.path.join(HERE, "codec", "v3-int32-512.mseed"), "rb").read()
    bad3 = bytearray(src3)
    bad3[200] ^= 0x01  # record 1's payload: the CRC no longer matches
    open(os.path.join(HERE, "codec", "bad-crc-v3.mseed"), "wb").write(bad3)
    open(os.path.join(HERE, "codec", "truncated.mseed"), "wb").write(src[: len(src) - 100])
    nrec = len(src) // 512
    write("codec/damage.json", {"bad-steim2.mseed": {"records": nrec, "corrupt": 1, "bad_offset": 512},
                                "bad-crc-v3.mseed": {"corrupt": 1, "bad_offset": 0},
                                "truncated.mseed": {"records": nrec - 1, "truncated_at": 512 * (nrec - 1)}})


def paz_stage(n, poles, zeros, a0, gain, in_units, out_units, tf="LAPLACE (RADIANS/SECOND)", norm_f=1.0):
    return PolesZerosResponseStage(n, gain, norm_f, in_units, out_units, tf, norm_f, zeros, poles,
                                   normalization_factor=a0)


def fir_coeffs(taps, fs_in, factor):
    return scipy.signal.firwin(taps, 0.8 / factor, window="hamming") if factor > 1 else np.array([1.0])


def responses(fs):
    """Two accelerometers (one with its poles in Hz) and a velocity broadband,
    each a sensor, a digitiser gain and a decimating FIR."""
    out = {}
    fir = list(np.round(fir_coeffs(31, fs * 4, 4), 10))
    fir_raw = [c * 0.9 for c in fir]  # sums to 0.9: evalresp normalises it
    for loc, kind in [("00", "acc"), ("10", "acc_hz"), ("20", "vel")]:
        if kind == "acc":
            p = [complex(-2 * np.pi * 200, 2 * np.pi * 200 * 0.6), complex(-2 * np.pi * 200, -2 * np.pi * 200 * 0.6)]
            a0 = abs(np.prod([2j * np.pi * 1.0 - x for x in p]))
            s1 = paz_stage(1, p, [], a0, 1.02, "M/S**2", "V")
        elif kind == "acc_hz":
            p = [complex(-150, 120), complex(-150, -120)]
            a0 = abs(np.prod([1j * 1.0 - x for x in p]))
            s1 = paz_stage(1, p, [], a0, 0.98, "M/S**2", "V", tf="LAPLACE (HERTZ)")
        else:
            p = [complex(-0.03701, 0.03701), complex(-0.03701, -0.03701), complex(-251.3, 0),
                 complex(-131.0, 467.3), complex(-131.0, -467.3)]
            z = [0j, 0j, complex(-31.63, 0)]
            h = np.prod([2j * np.pi - x for x in z]) / np.prod([2j * np.pi - x for x in p])
            s1 = paz_stage(1, p, z, 1 / abs(h), 1500.0, "M/S", "V")
        s2 = CoefficientsTypeResponseStage(2, 400_000.0, 1.0, "V", "COUNTS", "DIGITAL", numerator=[1.0],
                                           denominator=[], decimation_input_sample_rate=fs * 4,
                                           decimation_factor=1, decimation_offset=0, decimation_delay=0,
                                           decimation_correction=0)
        coeffs = fir_raw if loc == "10" else fir
        s3 = FIRResponseStage(3, 1.0, 1.0, "COUNTS", "COUNTS", symmetry="NONE", coefficients=coeffs,
                              decimation_input_sample_rate=fs * 4, decimation_factor=4, decimation_offset=0,
                              decimation_delay=15 / (fs * 4), decimation_correction=15 / (fs * 4))
        in_units = "M/S" if kind == "vel" else "M/S**2"
        sens = InstrumentSensitivity(s1.stage_gain * 400_000.0, 1.0, in_units, "COUNTS")
        out[loc] = Response(instrument_sensitivity=sens, response_stages=[s1, s2, s3])
    return out


def channels_for(loc, resp, fs, band):
    chans = []
    for cha, az, dip in [(f"{band}Z", 0, -90), (f"{band}1", 0, 0), (f"{band}2", 90, 0)]:
        chans.append(Channel(cha, loc, 35.0, -106.0, 1500.0, 0.0, azimuth=az, dip=dip, sample_rate=fs,
                             response=resp, start_date=UTCDateTime("2020-01-01"),
                             end_date=UTCDateTime("2030-01-01")))
    return chans


def huddle(fs=50.0, minutes=10, seglen=1024):
    """A triaxial huddle through those responses, written in mixed encodings."""
    resp = responses(fs)
    bands = {"00": "HN", "10": "HN", "20": "HH"}
    inv = Inventory(networks=[], source="huddle make_fixtures.py")
    net = Network("XX")
    sta = Station("HUD", 35.0, -106.0, 1500.0, site=Site("huddle"))
    for loc in ["00", "10", "20"]:
        sta.channels.extend(channels_for(loc, resp[loc], fs, bands[loc]))
    # An earlier epoch of location 00 with another gain: must not be picked.
    old_resp = responses(fs)["00"]
    old_resp.response_stages[0].stage_gain *= 3
    old_resp.instrument_sensitivity.value *= 3
    old = channels_for("00", old_resp, fs, "HN")
    for c in old:
        c.start_date, c.end_date = UTCDateTime("2010-01-01"), UTCDateTime("2019-12-31")
    sta.channels.extend(old)
    net.stations.append(sta)
    inv.networks.append(net)
    inv.write(os.path.join(HERE, "huddle", "station.xml"), format="STATIONXML")

    n = int(fs * 60 * minutes)
    f = np.fft.rfftfreq(n, 1 / fs)
    # Ground acceleration: a microseism-like peak over a red background.
    shape = 1e-7 * (1 + (f / 2.0) ** 2) ** -0.5 + 3e-6 * np.exp(-((f - 0.25) / 0.1) ** 2)
    acc = np.zeros((3, len(f)), complex)
    for c in range(3):
        acc[c] = shape * (rng.normal(size=len(f)) + 1j * rng.normal(size=len(f))) * np.sqrt(n * fs / 2)
    acc[:, 0] = 0
    expected = {"fs": fs, "segment_len": seglen, "channels": {}}
    start = UTCDateTime("2026-05-04T00:00:00.000000")
    encodings = {"00": ("STEIM2", 512), "10": ("STEIM1", 4096), "20": ("INT32", 512)}
    yaws = {"00": 0.0, "10": 3.0, "20": 20.0}
    os.makedirs(os.path.join(HERE, "huddle"), exist_ok=True)
    for loc in ["00", "10", "20"]:
        y = np.deg2rad(yaws[loc])
        rot = np.array([[1, 0, 0], [0, np.cos(y), -np.sin(y)], [0, np.sin(y), np.cos(y)]])
        felt = rot @ acc
        st = Stream()
        for c, cha in enumerate([f"{bands[loc]}Z", f"{bands[loc]}1", f"{bands[loc]}2"]):
            h_acc = resp[loc].get_evalresp_response_for_frequencies(np.maximum(f, 1e-6), output="ACC")
            counts = np.fft.irfft(felt[c] * h_acc, n)
            noise = rng.normal(scale=3.0 + 2 * c, size=n)
            data = np.round(counts + noise).astype(np.int32)
            st += Trace(data, header={"network": "XX", "station": "HUD", "location": loc, "channel": cha,
                                      "sampling_rate": fs, "starttime": start})
        enc, reclen = encodings[loc]
        # Sensor 20's records are written in two files, in reverse order.
        path = os.path.join(HERE, "huddle", f"XX.HUD.{loc}.mseed")
        st.write(path, format="MSEED", encoding=enc, reclen=reclen)
        if loc == "20":
            raw = open(path, "rb").read()
            recs = [raw[i:i + reclen] for i in range(0, len(raw), reclen)]
            os.remove(path)
            recs.reverse()
            half = len(recs) // 2
            open(os.path.join(HERE, "huddle", "XX.HUD.20.a.mseed"), "wb").write(b"".join(recs[:half]))
            open(os.path.join(HERE, "huddle", "XX.HUD.20.b.mseed"), "wb").write(b"".join(recs[half:]))
    # Expected: Welch PSD of the counts (Hann, 50 %, mean detrend) over
    # |H|^2 from ObsPy, and the multi-axis noise by an independent solve.
    st = obspy.read(os.path.join(HERE, "huddle", "*.mseed"))
    st.merge()
    st.sort(keys=["location", "channel"])
    order = []
    for loc in ["00", "10", "20"]:
        b = bands[loc]
        order += [f"XX.HUD.{loc}.{b}Z", f"XX.HUD.{loc}.{b}1", f"XX.HUD.{loc}.{b}2"]
    traces = {tr.id: tr.data.astype(np.float64) for tr in st}
    x = np.array([traces[i] for i in order])
    freqs, _ = scipy.signal.csd(x[0], x[0], fs=fs, window="hann", nperseg=seglen, noverlap=seglen // 2,
                                detrend="constant")
    C = len(order)
    S = np.zeros((len(freqs), C, C), complex)
    for a in range(C):
        for b in range(C):
            # S_ab = E[X_a X_b*] = scipy.signal.csd(b, a)
            S[:, a, b] = scipy.signal.csd(x[b], x[a], fs=fs, window="hann", nperseg=seglen,
                                          noverlap=seglen // 2, detrend="constant")[1]
    H = np.zeros((len(freqs), C), complex)
    for a, cid in enumerate(order):
        loc = cid.split(".")[2]
        H[:, a] = resp[loc].get_evalresp_response_for_frequencies(np.maximum(freqs, 1e-6), output="ACC")
    H[0, :] = 1.0
    U = S / (H[:, :, None] * np.conj(H[:, None, :]))
    noise = np.zeros((len(freqs), C))
    three = np.zeros((len(freqs), C))
    for i in range(3):
        j, k = [s for s in range(3) if s != i]
        for c in range(3):
            a, b, d = 3 * i + c, 3 * j + c, 3 * k + c
            three[:, a] = np.real(U[:, a, a] - U[:, a, b] * U[:, d, a] / U[:, d, b])
    for i in range(3):
        j, k = [s for s in range(3) if s != i]
        I, J, K = (slice(3 * s, 3 * s + 3) for s in (i, j, k))
        for q in range(1, len(freqs)):
            Sij, Skj, Ski = U[q, I, J], U[q, K, J], U[q, K, I]
            N = U[q, I, I] - Sij @ np.linalg.solve(Skj, Ski)
            noise[q, I] = np.real(np.diag(N))
    # huddle corrects the finite-sample bias by default: Welch's equivalent
    # number of segments from the window's overlap correlation, then
    # K_eff / (K_eff - n) for multi-axis (n = 3) and K_eff / (K_eff - 1).
    segments = int((x.shape[1] - seglen) // (seglen // 2) + 1)
    w = scipy.signal.get_window("hann", seglen)
    rho2 = [(np.dot(w[: seglen - m * seglen // 2], w[m * seglen // 2:]) / np.dot(w, w)) ** 2
            for m in range(1, 2)]
    k_eff = segments / (1 + 2 * sum((1 - m / segments) * r for m, r in enumerate(rho2, 1)))
    expected["k_eff"] = k_eff
    for a, cid in enumerate(order):
        expected["channels"][cid] = {
            "psd": [float(v) for v in np.real(U[:, a, a])],
            "multi_axis": [float(v) for v in noise[:, a] * k_eff / (k_eff - 3)],
            "three_channel": [float(v) for v in three[1:, a] * k_eff / (k_eff - 1)],
            "multi_axis_uncorrected": [float(v) for v in noise[:, a]],
        }
    expected["freqs"] = [float(v) for v in freqs]
    # ObsPy's response at a few frequencies, for the evaluator's own test.
    probe = np.logspace(-3, np.log10(fs / 2), 40)
    expected["response"] = {}
    for loc in ["00", "10", "20"]:
        for quantity in ["ACC", "VEL", "DISP"]:
            h = resp[loc].get_evalresp_response_for_frequencies(probe, output=quantity)
            expected["response"][f"{loc}/{quantity}"] = {"freqs": [float(v) for v in probe],
                                                           "amp": [float(v) for v in np.abs(h)]}
    expected["segments"] = int((x.shape[1] - seglen) // (seglen // 2) + 1)
    write("huddle/expected.json", expected)


def anmo(src):
    """The first hour or so of the real IU.ANMO.10 day, record for record."""
    out = {}
    os.makedirs(os.path.join(HERE, "anmo"), exist_ok=True)
    for cha in ["BH1", "BH2", "BHZ"]:
        raw = open(os.path.join(src, f"IU.ANMO.10.{cha}.mseed"), "rb").read()
        part = raw[: 512 * 240]
        name = f"IU.ANMO.10.{cha}.mseed"
        open(os.path.join(HERE, "anmo", name), "wb").write(part)
        st = obspy.read(os.path.join(HERE, "anmo", name))
        out[name] = dict(summary(np.concatenate([t.data for t in st])), traces=len(st),
                         start_ns=st[0].stats.starttime.ns, rate=st[0].stats.sampling_rate)
    write("anmo/expected.json", out)


if __name__ == "__main__":
    np.seterr(all="ignore")
    os.makedirs(os.path.join(HERE, "huddle"), exist_ok=True)
    codec_vectors()
    damage()
    huddle()
    if len(sys.argv) > 1:
        anmo(sys.argv[1])
    print("fixtures written under", HERE)
