"""Makes the infrasound fixture: a huddle of four Gem-like loggers.

Four loggers (stations GEM01..GEM04, blank network and location codes, one
pressure channel HDF each, 100 Hz, Steim-1, as Gem loggers write them)
record 10 minutes of one common pressure field, each with its own gain
(1.00, 1.02, 0.97, 1.05) and its own white noise (sigma 2, 3, 4, 6 counts).
Written by ObsPy into mseed/.

expected.json holds, per logger, an independent three-channel estimate
(Sleeman et al. 2006) made here with scipy: `scipy.signal.csd` with the
settings `huddle replay` chooses for 10 minutes at 100 Hz (Hann, 1024
samples, 50 % overlap, mean detrend), `N_a = Re(S_aa - S_ab S_da / S_db)`
averaged over the three pairs of other loggers, times Welch's
K_eff / (K_eff - 1) (huddle's finite-sample bias correction, from the
window's own correlation at one hop), averaged in third-octave bands
(base 10: centres 10^(n/10) Hz, edges a 20th decade either side) as the
linear mean over the FFT bins k whose k * fs / 1024 falls in [lo, hi). Each
band keeps its first and last bin, the estimate in dB, and the truth
(2 sigma^2 / fs, the one-sided PSD of the white noise).

inventory.xml gives the four loggers a pressure response (input Pa: one
zero at 0, one pole at a 0.04 Hz corner, 400 counts/Pa at 1 Hz, made with
ObsPy's Response.from_paz); each band also keeps `noise_pa_db`, the same
estimate divided by |H|^2 at each bin as ObsPy evaluates H
(`get_evalresp_response_for_frequencies`), in dB re 1 Pa^2/Hz.

Run: python3 tests/data/infrasound/make_infrasound.py (ObsPy 1.5, scipy).
"""
import json
import os

import numpy as np
import scipy.signal
from obspy import Stream, Trace, UTCDateTime
from obspy.core.inventory import Channel, Inventory, Network, Site, Station
from obspy.core.inventory.response import Response

HERE = os.path.dirname(os.path.abspath(__file__))
FS = 100.0
SECONDS = 600
NPERSEG = 1024
GAINS = [1.00, 1.02, 0.97, 1.05]
SIGMAS = [2.0, 3.0, 4.0, 6.0]
START = UTCDateTime("2026-03-01T00:00:00")

rng = np.random.default_rng(20261217)
n = int(FS * SECONDS)
# A common field: red noise (a leaky integral of white noise), band-limited
# by the loggers' anti-alias filter, some hundred counts.
white = rng.normal(0.0, 40.0, n + 2000)
red = scipy.signal.lfilter([1.0], [1.0, -0.98], white)
b, a = scipy.signal.butter(4, 40.0 / (FS / 2))
common = scipy.signal.lfilter(b, a, red)[2000:]

os.makedirs(os.path.join(HERE, "mseed"), exist_ok=True)
data = []
for i, (g, s) in enumerate(zip(GAINS, SIGMAS)):
    x = np.round(g * common + rng.normal(0.0, s, n)).astype(np.int32)
    data.append(x.astype(float))
    tr = Trace(x, header={"network": "", "station": "GEM%02d" % (i + 1),
                          "location": "", "channel": "HDF",
                          "sampling_rate": FS, "starttime": START})
    Stream([tr]).write(os.path.join(HERE, "mseed", "GEM%02d.mseed" % (i + 1)),
                       format="MSEED", encoding="STEIM1", reclen=512)


def csd(a, b):
    """huddle's S_ab = E[X_a X_b*]: scipy's csd(b, a)."""
    f, s = scipy.signal.csd(data[b], data[a], fs=FS, window="hann",
                            nperseg=NPERSEG, noverlap=NPERSEG // 2,
                            detrend="constant", scaling="density")
    return f, s


# A pressure response for every logger.
response = Response.from_paz(
    zeros=[0j], poles=[-2 * np.pi * 0.04 + 0j], stage_gain=400.0,
    stage_gain_frequency=1.0, input_units="PA", output_units="COUNTS",
    normalization_frequency=1.0)
stations = []
for i in range(4):
    cha = Channel(code="HDF", location_code="", latitude=0.0, longitude=0.0,
                  elevation=0.0, depth=0.0, sample_rate=FS, start_date=START - 86400,
                  response=response)
    stations.append(Station(code="GEM%02d" % (i + 1), latitude=0.0, longitude=0.0,
                            elevation=0.0, site=Site(name="huddle"), channels=[cha],
                            start_date=START - 86400))
Inventory(networks=[Network(code="", stations=stations)], source="huddle tests").write(
    os.path.join(HERE, "inventory.xml"), format="STATIONXML", validate=True)

freqs, _ = csd(0, 0)
h2 = np.abs(response.get_evalresp_response_for_frequencies(freqs, output="DEF")) ** 2
S = {(a, b): csd(a, b)[1] for a in range(4) for b in range(4)}
segments = (n - NPERSEG) // (NPERSEG // 2) + 1
# Welch's equivalent number of segments, from the periodic Hann window.
w = scipy.signal.get_window("hann", NPERSEG)
hop = NPERSEG // 2
rho2 = []
m = 1
while m * hop < NPERSEG:
    rho2.append((np.sum(w[:NPERSEG - m * hop] * w[m * hop:]) / np.sum(w * w)) ** 2)
    m += 1
k_eff = segments / (1 + 2 * sum((1 - (j + 1) / segments) * r for j, r in enumerate(rho2)))
factor = k_eff / (k_eff - 1)

out = {"segment_len": NPERSEG, "segments": segments, "k_eff": k_eff, "loggers": {}}
for a in range(4):
    others = [o for o in range(4) if o != a]
    pairs = [(others[x], others[y]) for x in range(3) for y in range(x + 1, 3)]
    noise = np.mean([np.real(S[a, a] - S[a, b] * S[d, a] / S[d, b]) for b, d in pairs],
                    axis=0) * factor
    bands = []
    for c in range(-3, 17):
        centre = 10 ** (c / 10)
        lo, hi = centre * 10 ** (-1 / 20), centre * 10 ** (1 / 20)
        ks = [k for k, f in enumerate(freqs) if lo <= f < hi]
        if len(ks) < 3 or hi > 0.8 * FS / 2:
            continue
        bands.append({"centre_hz": centre, "k": [ks[0], ks[-1]],
                      "noise_db": float(10 * np.log10(noise[ks[0]:ks[-1] + 1].mean())),
                      "noise_pa_db": float(10 * np.log10(
                          (noise / h2)[ks[0]:ks[-1] + 1].mean())),
                      "truth_db": float(10 * np.log10(2 * SIGMAS[a] ** 2 / FS))})
    out["loggers"][".GEM%02d." % (a + 1)] = bands

with open(os.path.join(HERE, "expected.json"), "w") as f:
    json.dump(out, f, indent=1)
print("%d segments, K_eff %.2f, %d bands" % (segments, k_eff, len(bands)))
