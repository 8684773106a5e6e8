"""Expected floors of the infrasound huddle with a stretch of GEM04 cut out.

Issue #38: a sensor's gap costs only itself. GEM04.mseed loses its
512-byte records CUT (a stretch of about two minutes); the other three
loggers recorded the whole time. The estimator huddle documents for this
case: each logger's three-channel floor is the mean over the pairs of the
other loggers of `Re(S_aa - S_ab S_da / S_db)`, each pair's cross-spectra
averaged over the Welch segments that all three of its loggers have (a
segment of 1024 samples every 512 from the first sample, kept for a logger
when the logger has every one of its samples), times that triple's
K_eff / (K_eff - 1); the pairs weighted by their segments.

Computed here from the data as ObsPy reads them (the cut file written by
this script, then read back: the gap is what ObsPy sees), with numpy:
mean detrend, periodic Hann window, one-sided density scaling as
`scipy.signal.csd`. Written to expected-gap.json: the records cut, per
logger its segments (the union of its triples') and per band (the bands of
expected.json) the weighted floor (`noise_db`), the plain mean over pairs
(`noise_db_plain`), and the full data's floor (`full_db`) for comparison.

Run: python3 tests/data/infrasound/make_gap.py (ObsPy 1.5, numpy).
"""
import itertools
import json
import os
import tempfile

import numpy as np
from obspy import read

HERE = os.path.dirname(os.path.abspath(__file__))
FS = 100.0
NPERSEG = 1024
HOP = NPERSEG // 2
RECORD = 512
CUT = [50, 80]
GAPPED = 3
NAMES = ["GEM%02d" % (i + 1) for i in range(4)]

raw = open(os.path.join(HERE, "mseed", "GEM04.mseed"), "rb").read()
records = [raw[i:i + RECORD] for i in range(0, len(raw), RECORD)]
cut = b"".join(records[:CUT[0]] + records[CUT[1]:])

traces = [read(os.path.join(HERE, "mseed", n + ".mseed"))[0] for n in NAMES[:3]]
with tempfile.NamedTemporaryFile(suffix=".mseed") as f:
    f.write(cut)
    f.flush()
    gapped = read(f.name)
t0 = min(tr.stats.starttime for tr in traces + list(gapped))
end = max(int(round((tr.stats.endtime - t0) * FS)) + 1 for tr in traces + list(gapped))
# Each logger's samples on one grid, NaN where it has none.
data = np.full((4, end), np.nan)
for i, tr in enumerate(traces):
    at = int(round((tr.stats.starttime - t0) * FS))
    data[i, at:at + tr.stats.npts] = tr.data
for tr in gapped:
    at = int(round((tr.stats.starttime - t0) * FS))
    data[GAPPED, at:at + tr.stats.npts] = tr.data

w = np.hanning(NPERSEG + 1)[:-1]
scale = 1.0 / (FS * np.sum(w * w))
starts = list(range(0, end - NPERSEG + 1, HOP))
have = np.array([[np.all(np.isfinite(data[i, s:s + NPERSEG])) for s in starts] for i in range(4)])
X = np.zeros((4, len(starts), NPERSEG // 2 + 1), complex)
for i in range(4):
    for m, s in enumerate(starts):
        if have[i, m]:
            x = data[i, s:s + NPERSEG]
            X[i, m] = np.fft.rfft((x - x.mean()) * w)
one_sided = np.full(NPERSEG // 2 + 1, 2.0)
one_sided[0] = one_sided[-1] = 1.0

rho2 = []
m = 1
while m * HOP < NPERSEG:
    rho2.append((np.sum(w[:NPERSEG - m * HOP] * w[m * HOP:]) / np.sum(w * w)) ** 2)
    m += 1


def k_eff(k):
    return k / (1 + 2 * sum((1 - (j + 1) / k) * r for j, r in enumerate(rho2) if j + 1 < k))


def S(a, b, keep):
    """huddle's S_ab = E[X_a X_b*] over the segments `keep`."""
    return np.mean(X[a, keep] * np.conj(X[b, keep]), axis=0) * scale * one_sided


expected = json.load(open(os.path.join(HERE, "expected.json")))
out = {"records_cut": CUT, "logger_cut": "." + NAMES[GAPPED] + ".",
       "segments": len(starts), "loggers": {}}
for a in range(4):
    others = [o for o in range(4) if o != a]
    estimates, weights, used = [], [], np.zeros(len(starts), bool)
    for b, d in itertools.combinations(others, 2):
        keep = have[a] & have[b] & have[d]
        k = int(keep.sum())
        n = np.real(S(a, a, keep) - S(a, b, keep) * S(d, a, keep) / S(d, b, keep))
        ke = k_eff(k)
        estimates.append(n * ke / (ke - 1))
        weights.append(k)
        used |= keep
    weighted = sum(wt * e for wt, e in zip(weights, estimates)) / sum(weights)
    plain = np.mean(estimates, axis=0)
    name = "." + NAMES[a] + "."
    bands = []
    for band in expected["loggers"][name]:
        lo, hi = band["k"]
        bands.append({"k": [lo, hi], "centre_hz": band["centre_hz"],
                      "noise_db": float(10 * np.log10(weighted[lo:hi + 1].mean())),
                      "noise_db_plain": float(10 * np.log10(plain[lo:hi + 1].mean())),
                      "full_db": band["noise_db"]})
    out["loggers"][name] = {"segments": int(used.sum()), "pair_segments": weights,
                            "bands": bands}

with open(os.path.join(HERE, "expected-gap.json"), "w") as f:
    json.dump(out, f, indent=1)
for name, v in out["loggers"].items():
    worst = max(abs(b["noise_db"] - b["full_db"]) for b in v["bands"])
    print("%s: %d segments (pairs %s), up to %.2f dB from the full data's floors"
          % (name, v["segments"], v["pair_segments"], worst))
