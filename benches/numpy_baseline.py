#!/usr/bin/env python3
"""The batched numpy baseline for `cargo bench --bench replay` (issue #12).

The core of huddle's replay of a fixture, done the way a careful numpy
user would: every segment mean-detrended, windowed and transformed in one
batched rfft; the cross-spectral sums of the segments between two updates
by one BLAS batched matmul over the band bins; the window's sum at every
update from those block sums; and at every update, at every band bin, the
three-channel and the multi-axis noise of every channel (a batched 3x3
solve); then, as a replay ends, the whole record's sums at every bin (one
batched matmul) and the final estimates at every bin (PSD, three-channel
and multi-axis, bias-corrected), which are checked against huddle's own
spectra.csv of the same fixture (issue #25: the same work, and the same
numbers). No variances, rotations, records or outputs, which huddle also
computes. It reads the fixture's samples from `huddle inspect --samples`
CSVs (not timed) and prints the seconds the rest took.

    python3 benches/numpy_baseline.py FIXTURE_DIR [--huddle target/release/huddle]

`cargo bench --bench replay` runs it beside huddle's own replay when
numpy is importable, with `--serve`: after its first run it prints
`ready SECONDS`, then runs once more for each `run` line on its standard
input and prints that run's seconds, so that each of huddle's replays is
paired with a warm run next to it in time; at the end of its input it
checks and prints as without.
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
            # index, time (ns), then the channels' counts, in units.
            counts = np.loadtxt(out, delimiter=",", usecols=range(2, 2 + len(s["channels"])))
            data.append(counts / np.broadcast_to(s.get("counts_per_unit", 1.0), len(s["channels"])))
    n = min(len(d) for d in data)
    return config, np.concatenate([d[:n] for d in data], axis=1)


def huddle_spectra(fixture, huddle):
    """huddle's own spectra.csv of the fixture (not timed): columns by name."""
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([huddle, "replay", fixture, "--out", os.path.join(tmp, "out")],
                       check=True, stdout=subprocess.DEVNULL)
        path = os.path.join(tmp, "out", "spectra.csv")
        names = open(path).readline().strip().split(",")
        values = np.loadtxt(path, delimiter=",", skiprows=1)
    return {n: values[:, i] for i, n in enumerate(names)}


def k_eff(w, hop, k):
    """Welch's equivalent number of independent segments among k."""
    energy = (w * w).sum()
    total = 0.0
    for m in range(1, k):
        shift = m * hop
        if shift >= len(w):
            break
        rho = (w[:-shift] * w[shift:]).sum() / energy
        total += (1 - m / k) * rho * rho
    return k / (1 + 2 * total)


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
    # The end of the record: the whole record's sums at every bin, and the
    # final estimates there, bias-corrected as huddle's.
    full = np.fft.rfft(segs * w, axis=2).transpose(2, 1, 0)  # (B, C, S)
    total = np.matmul(full, full.transpose(0, 2, 1).conj())  # (B, C, C)
    scale = np.full(len(freqs), 2.0) / (fs * (w * w).sum())
    scale[0] /= 2
    if nseg % 2 == 0:
        scale[-1] /= 2
    m = total * (scale / len(starts))[:, None, None]
    keff = k_eff(w, hop, len(starts))
    corrected = sp.get("bias_correction", True) and keff > 3
    f3, fm = (keff / (keff - 1), keff / (keff - 3)) if corrected else (1.0, 1.0)
    final = {}
    for i, s in enumerate(config["sensor"]):
        j, k = [x for x in range(sensors) if x != i]
        ii, jj, kk = (slice(3 * x, 3 * x + 3) for x in (i, j, k))
        s_ii, s_ij, s_kj, s_ki = m[:, ii, ii], m[:, ii, jj], m[:, kk, jj], m[:, kk, ii]
        multi = np.real(np.diagonal(s_ii - s_ij @ np.linalg.solve(s_kj, s_ki), axis1=1, axis2=2))
        d = lambda x: np.diagonal(x, axis1=1, axis2=2)
        three = np.real(d(s_ii) - d(s_ij) * d(m[:, kk, ii]) / d(s_kj))
        for c, name in enumerate(s["channels"]):
            key = f"{s['name']}.{name}"
            final[key + ".psd"] = np.real(d(s_ii)[:, c])
            final[key + ".noise_three_channel"] = three[:, c] * f3
            final[key + ".noise_multi_axis"] = multi[:, c] * fm
    return time.perf_counter() - t0, len(starts), final


def main():
    p = argparse.ArgumentParser()
    p.add_argument("fixture")
    p.add_argument("--huddle", default="target/release/huddle")
    p.add_argument("--runs", type=int, default=5,
                   help="timed runs: the first, in a fresh process as each of huddle's, "
                        "and the median of the rest, which reuse what numpy set up")
    p.add_argument("--serve", action="store_true",
                   help="after the first run, one run per `run` line of standard input")
    a = p.parse_args()
    config, x = load(a.fixture, a.huddle)
    times = []
    if a.serve:
        seconds, segments, final = run(config, x)
        times.append(seconds)
        print(f"ready {seconds}", flush=True)
        for line in sys.stdin:
            if line.strip() != "run":
                continue
            seconds, segments, final = run(config, x)
            times.append(seconds)
            print(seconds, flush=True)
        if len(times) < 2:
            print("numpy baseline: no warm run was asked for", file=sys.stderr)
            return 1
    else:
        for _ in range(max(2, a.runs)):
            seconds, segments, final = run(config, x)
            times.append(seconds)
    # The same numbers as huddle's: the largest relative difference of the
    # final estimates from spectra.csv, over every bin but DC.
    theirs = huddle_spectra(a.fixture, a.huddle)
    worst = max(float(np.max(np.abs(v[1:] / theirs[k][1:] - 1))) for k, v in final.items())
    first, rest = times[0], sorted(times[1:])
    warm = rest[len(rest) // 2]
    hours = len(x) / config["sample_rate_hz"] / 3600
    print(f"numpy {np.__version__}: {hours:.2f} h, {x.shape[1]} channels, {segments} segments: "
          f"first run {first:.3f} s ({hours * 3600 / first:.0f} times real time), "
          f"then {warm:.3f} s (the median of {len(rest)} more runs in the same process); "
          f"its final estimates are huddle's spectra.csv to {worst:.1e}")
    if worst > 1e-6:
        print("numpy baseline: its final estimates differ from huddle's by more than 1e-6", file=sys.stderr)
        return 1

if __name__ == "__main__":
    sys.exit(main())
