#!/usr/bin/env python3
"""The batched numpy baseline for `cargo bench --bench replay` (issue #12).

The core of huddle's replay of a fixture, done the way a careful numpy
user would: every segment mean-detrended, windowed and transformed in one
batched rfft; the cross-spectral sums of the segments between two updates
by one BLAS batched matmul over the band bins; the window's sum at every
update from those block sums; and at every update, at every band bin, the
three-channel and the multi-axis noise of every channel (a batched 3x3
solve). No variances, rotations, records or outputs, which huddle also
computes. It reads the fixture's samples from `huddle inspect --samples`
CSVs (not timed) and prints the seconds the rest took.

    python3 benches/numpy_baseline.py FIXTURE_DIR [--huddle target/release/huddle]

`cargo bench --bench replay` runs it beside huddle's own replay when
numpy is importable, and prints both.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time
import tomllib

import numpy as np


def load(fixture, huddle):
    config = tomllib.load(open(os.path.join(fixture, "huddle.toml"), "rb"))
    data = []
    with tempfile.TemporaryDirectory() as tmp:
        for s in config["sensor"]:
            out = os.path.join(tmp, s["name"] + ".csv")
            subprocess.run([huddle, "inspect", os.path.join(fixture, s["name"] + ".bin"),
                            "--samples", out], check=True, stdout=subprocess.DEVNULL)
            # index, time (ns), then the channels' counts
            data.append(np.loadtxt(out, delimiter=",", usecols=range(2, 2 + len(s["channels"]))))
    n = min(len(d) for d in data)
    return config, np.concatenate([d[:n] for d in data], axis=1)


def run(config, x):
    fs = config["sample_rate_hz"]
    sp = config.get("spectra", {})
    nseg = sp.get("segment_len", 4096)
    hop = int(nseg * (1 - sp.get("overlap", 0.5)))
    window = sp.get("average_segments", 180)
    every = int(round(sp.get("update_every_s", 60.0) * fs / hop))
    bands = config.get("output", {}).get("bands_hz", [[0.1, 1.0], [1.0, 10.0]])
    n, c = x.shape
    t0 = time.perf_counter()
    # Segments: (segments, samples, channels), mean-detrended and windowed.
    starts = np.arange(0, n - nseg + 1, hop)
    segs = np.lib.stride_tricks.sliding_window_view(x, nseg, axis=0)[starts]  # (S, C, L)
    segs = segs - segs.mean(axis=2, keepdims=True)
    w = np.hanning(nseg + 1)[:-1]
    spec = np.fft.rfft(segs * w, axis=2)  # (S, C, B)
    freqs = np.fft.rfftfreq(nseg, 1 / fs)
    keep = np.zeros(len(freqs), bool)
    for lo, hi in bands:
        keep |= (freqs >= lo) & (freqs <= hi)
    spec = spec[:, :, keep].transpose(0, 2, 1)  # (S, K, C)
    # The CSD sums, block by block (the segments between two updates), each
    # a BLAS batched matmul over the bins: sum_s X_a conj(X_b).
    blocks = []
    for b0 in range(0, len(starts), every):
        x_blk = spec[b0:b0 + every]  # (s, K, C)
        blocks.append(np.matmul(x_blk.transpose(1, 2, 0), x_blk.transpose(1, 0, 2).conj()))
    sensors = c // 3
    per_window = max(1, window // every)
    results = 0.0
    for end in range(per_window, len(blocks) + 1):
        m = sum(blocks[end - per_window:end]) / (per_window * every)  # (K, C, C)
        for i in range(sensors):
            j, k = [(i + 1) % sensors, (i + 2) % sensors]
            ii, jj, kk = (slice(3 * s, 3 * s + 3) for s in (i, j, k))
            s_ii, s_ij, s_kj, s_ki = m[:, ii, ii], m[:, ii, jj], m[:, kk, jj], m[:, kk, ii]
            # Multi-axis: N_i = S_ii - S_ij S_kj^-1 S_ki, batched over bins.
            multi = s_ii - s_ij @ np.linalg.solve(s_kj, s_ki)
            # Three-channel, axis by axis: S_aa - S_ab S_ca / S_cb.
            three = (np.diagonal(s_ii, axis1=1, axis2=2)
                     - np.diagonal(s_ij, axis1=1, axis2=2) * np.diagonal(s_ki, axis1=1, axis2=2)
                     / np.diagonal(s_kj, axis1=1, axis2=2))
            results += float(np.real(np.diagonal(multi, axis1=1, axis2=2)).sum() + np.real(three).sum())
    return time.perf_counter() - t0, len(starts), results


def main():
    p = argparse.ArgumentParser()
    p.add_argument("fixture")
    p.add_argument("--huddle", default="target/release/huddle")
    p.add_argument("--runs", type=int, default=5,
                   help="timed runs: the first, in a fresh process as each of huddle's, "
                        "and the median of the rest, which reuse what numpy set up")
    a = p.parse_args()
    config, x = load(a.fixture, a.huddle)
    times = []
    for _ in range(max(2, a.runs)):
        seconds, segments, _ = run(config, x)
        times.append(seconds)
    first, rest = times[0], sorted(times[1:])
    warm = rest[len(rest) // 2]
    hours = len(x) / config["sample_rate_hz"] / 3600
    print(f"numpy {np.__version__}: {hours:.2f} h, {x.shape[1]} channels, {segments} segments: "
          f"first run {first:.3f} s ({hours * 3600 / first:.0f} times real time), "
          f"then {warm:.3f} s (the median of {len(rest)} more runs in the same process)")

if __name__ == "__main__":
    sys.exit(main())
