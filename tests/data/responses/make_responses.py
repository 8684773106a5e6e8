"""Real instrument responses and ObsPy's evaluation of them, for huddle's
tests (issue #23, items 1 and 2).

Every motion response in ObsPy's own test data, RESP files and
StationXML files alike, is written here as StationXML (RESP files by
ObsPy's RESP reader, StationXML files as ObsPy reads and writes them);
the RESP files are also copied as they are, into resp/, so huddle's own
RESP reader is checked on them. All are evaluated by ObsPy (`get_evalresp_response_for_frequencies`, which
is evalresp) at log-spaced frequencies, in acceleration. huddle must
agree to 0.001 dB. Run with ObsPy installed:

    python3 tests/data/responses/make_responses.py
"""
import glob
import json
import os
import shutil

import numpy as np
import obspy
from obspy import read_inventory

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(obspy.__file__)
MOTION = {"M", "M/S", "M/S**2", "M/S/S", "NM/S", "NM", "NM/S**2", "CM/S", "CM/S**2", "MM/S"}


def candidates():
    resp = sorted(glob.glob(os.path.join(ROOT, "**", "tests", "data", "RESP*"), recursive=True))
    xml = []
    for p in sorted(glob.glob(os.path.join(ROOT, "**", "tests", "data", "*.xml"), recursive=True)):
        if os.path.getsize(p) > 300_000:
            continue
        with open(p, "rb") as f:
            if b"FDSNStationXML" in f.read(2000):
                xml.append(p)
    return [(p, "RESP") for p in resp] + [(p, "STATIONXML") for p in xml]


def main():
    expected, resp_files = {}, {}
    for path, fmt in candidates():
        try:
            inv = read_inventory(path, format=fmt)
        except Exception as e:  # not every test file is a whole, valid one
            print(f"skipped {os.path.relpath(path, ROOT)}: {type(e).__name__}")
            continue
        entries = {}
        for net in inv:
            for sta in net:
                for cha in sta:
                    r = cha.response
                    if r is None or not r.response_stages:
                        continue
                    units = (r.instrument_sensitivity.input_units if r.instrument_sensitivity
                             else r.response_stages[0].input_units) or ""
                    if units.strip().upper() not in MOTION:
                        continue
                    rate = cha.sample_rate or 1.0
                    freqs = np.logspace(-2, np.log10(0.4 * rate), 25)
                    try:
                        h = r.get_evalresp_response_for_frequencies(freqs, output="ACC")
                    except Exception as e:
                        print(f"  {cha.code}: ObsPy cannot evaluate it ({type(e).__name__})")
                        continue
                    if not np.all(np.isfinite(h)) or np.any(np.abs(h) == 0):
                        continue
                    sid = f"{net.code}.{sta.code}.{cha.location_code}.{cha.code}"
                    t = cha.start_date or obspy.UTCDateTime(2000, 1, 1)
                    entries[f"{sid}@{(t + 1).isoformat()}"] = {
                        "freqs": list(map(float, freqs)),
                        "amp": list(map(float, np.abs(h))),
                        "phase": list(map(float, np.angle(h))),
                    }
        if not entries:
            continue
        name = os.path.basename(path).replace("RESP.", "RESP_").replace(".xml", "") + ".xml"
        out = os.path.join(HERE, name)
        inv.write(out, format="STATIONXML")
        expected[name] = entries
        if fmt == "RESP" and not path.endswith(".gz"):
            os.makedirs(os.path.join(HERE, "resp"), exist_ok=True)
            shutil.copy(path, os.path.join(HERE, "resp", os.path.basename(path)))
            resp_files[name] = os.path.basename(path)
        print(f"{os.path.relpath(path, ROOT)} -> {name}: {len(entries)} channel(s)")
    with open(os.path.join(HERE, "expected.json"), "w") as f:
        json.dump({"obspy": obspy.__version__, "files": expected, "resp": resp_files}, f, indent=0)


if __name__ == "__main__":
    main()
