"""Makes the PPSD fixture: real data, processed by ObsPy's own PPSD.

One hour of IU.ANMO.10 (BH1, BH2, BHZ; 40 Hz; 2017-08-26 from 03:00 UTC)
from ../shared/data/ground-motion, and a second sensor, XX.ANMO.10, made
of the hour after it put at the same times (huddle needs two sensors; it
is their PSDs that are checked, not a noise floor). The responses are
IU.ANMO.10's in IU_ANMO_BH.xml from ObsPy's own test data (copied for XX).

For every channel, ObsPy's PPSD (ppsd_length = 3600 s, its defaults
otherwise) processes the hour. expected.json keeps:
- `binned`: PPSD's own binned PSD of the hour (`_binned_psds[0]`, dB re
  1 (m/s^2)^2/Hz, means of dB over period bins of an octave every 1/8
  octave), with, per bin, the first and last FFT bin it averages (k, at
  k * fs / nfft Hz);
- `raw`: the PSD before that smoothing, at every 16th FFT bin, as PPSD
  computes it (its mlab.psd call and response, caught on the way); checked
  here to give `binned` when smoothed as PPSD smooths.

Run: python3 tests/data/ppsd/make_ppsd.py [path to ground-motion]
(ObsPy 1.5). Writes mseed/*.mseed, inventory.xml and expected.json.
"""
import copy
import json
import os
import sys

import numpy as np
import obspy
from obspy import Stream, read, read_inventory
from obspy.signal import PPSD
import obspy.signal.spectral_estimation as se

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    HERE, "..", "..", "..", "..", "shared", "data", "ground-motion")
HOUR = 3  # the hour of the day taken
EXTRA_S = 10  # PPSD wants a sample past the hour; a little more

os.makedirs(os.path.join(HERE, "mseed"), exist_ok=True)
inv = read_inventory(os.path.join(HERE, "..", "responses", "IU_ANMO_BH.xml"))
inv = inv.select(location="10")
xx = copy.deepcopy(inv.networks[0])
xx.code = "XX"
inv.networks.append(xx)
inv.write(os.path.join(HERE, "inventory.xml"), format="STATIONXML")

sensors = Stream()
for cha in ["BH1", "BH2", "BHZ"]:
    day = read(os.path.join(SHARED, "IU.ANMO.10.%s.mseed" % cha))
    day.merge()
    tr = day[0]
    t0 = tr.stats.starttime + HOUR * 3600
    iu = tr.slice(t0, t0 + 3600 + EXTRA_S).copy()
    nxt = tr.slice(t0 + 3600, t0 + 7200 + EXTRA_S).copy()
    nxt.stats.network = "XX"
    nxt.stats.starttime = iu.stats.starttime
    for t in (iu, nxt):
        t.data = t.data.astype(np.int32)
        name = "%s.mseed" % t.id
        t.write(os.path.join(HERE, "mseed", name), format="MSEED",
                encoding="STEIM2", reclen=512)
        sensors += t

# Catch what PPSD computes on the way to its binned PSD.
caught = {}
psd = se.mlab.psd


def catching_psd(*args, **kwargs):
    spec, freq = psd(*args, **kwargs)
    caught["spec"], caught["freq"] = spec, freq
    return spec, freq


get_response = PPSD._get_response


def catching_response(self, tr):
    resp = get_response(self, tr)
    caught["resp"] = resp
    return resp


se.mlab.psd = catching_psd
PPSD._get_response = catching_response

out = {"obspy": obspy.__version__, "hour_start": None, "channels": {}}
for tr in sensors:
    back = read(os.path.join(HERE, "mseed", "%s.mseed" % tr.id))[0]
    assert np.array_equal(back.data, tr.data)
    ppsd = PPSD(back.stats, metadata=inv, ppsd_length=3600.0)
    assert ppsd.add(Stream([back]))
    assert len(ppsd._binned_psds) == 1, len(ppsd._binned_psds)
    binned = np.asarray(ppsd._binned_psds[0], dtype=float)
    spec, freq, resp = caught["spec"][1:], caught["freq"][1:], caught["resp"][1:]
    w = 2.0 * np.pi * freq
    raw = 10.0 * np.log10(w ** 2 * spec / np.abs(resp * np.conj(resp)))
    # PPSD's smoothing, from the raw (periods longest first, as PPSD has them).
    periods = 1.0 / freq[::-1]
    assert np.allclose(periods, ppsd.psd_periods, rtol=1e-12)
    bins = []
    for left, right, value in zip(ppsd.period_bin_left_edges,
                                  ppsd.period_bin_right_edges, binned):
        inside = (left <= ppsd.psd_periods) & (ppsd.psd_periods <= right)
        if not inside.any():
            continue
        # FFT bin numbers k (1 = the first after DC) of the periods inside.
        ks = len(freq) - np.nonzero(inside)[0]
        mine = raw[ks - 1].mean()
        # PPSD keeps its binned PSDs as float32.
        assert abs(mine - value) < 1e-4, (tr.id, left, mine, value)
        bins.append([int(ks.min()), int(ks.max()), float(value)])
    nfft = ppsd.nfft
    out["nfft"] = int(nfft)
    out["hour_start"] = str(ppsd._times_processed[0])
    out["channels"][tr.id] = {
        "binned": bins,
        "raw": [[k, float(raw[k - 1])] for k in range(1, len(raw) + 1, 16)],
    }

with open(os.path.join(HERE, "expected.json"), "w") as f:
    json.dump(out, f, indent=0)
print("%d channels, nfft %d, %d bins each" % (
    len(out["channels"]), out["nfft"], len(bins)))
