#!/usr/bin/env python3
"""Interop check, run by hand (not by cargo test): ObsPy's SeedLink client
reads back what `huddle run` wrote to a ringserver over DataLink.

The demo fixture's three boards are played into pseudo-terminals; huddle
run reads them and sends its miniSEED records to a fresh ringserver; an
ObsPy EasySeedLinkClient, subscribed before the first record, collects
every trace; each channel must equal, sample for sample, what the board
sent (decoded by `huddle inspect --samples`).

    pip install obspy==1.5.1
    cargo build
    HUDDLE_RINGSERVER=$(.ci/build-ringserver) python3 tests/interop/obspy_seedlink.py
"""
import csv, os, pty, signal, socket, subprocess, sys, tempfile, threading, time, tty

import numpy as np
from obspy import Stream
from obspy.clients.seedlink.easyseedlink import EasySeedLinkClient

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HUDDLE = os.path.join(ROOT, "target", "debug", "huddle")
DEMO = os.path.join(ROOT, "fixtures", "demo")
CHANNELS = ["HN1", "HN2", "HNZ"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def main():
    tmp = tempfile.mkdtemp(prefix="huddle-obspy-")
    port = free_port()
    os.makedirs(os.path.join(tmp, "ring"))
    rs = subprocess.Popen(
        [os.environ["HUDDLE_RINGSERVER"], "-Rd", os.path.join(tmp, "ring"), "-Rs", "50000000",
         "-L", str(port)],
        env=dict(os.environ, RS_WRITE_IP="127.0.0.1/8"),
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while True:
        try:
            socket.create_connection(("127.0.0.1", port)).close()
            break
        except OSError:
            time.sleep(0.05)

    # ObsPy subscribes first: every record arrives as the server takes it.
    got = Stream()

    class Collector(EasySeedLinkClient):
        def on_data(self, trace):
            got.append(trace)

    # create_client() leaves the connection's timeout None, which ObsPy
    # 1.5.1 then compares with a float: give it one before connecting.
    client = Collector(f"127.0.0.1:{port}", autoconnect=False)
    client.conn.timeout = 10
    client.connect()
    for i in range(3):
        client.select_stream("XX", f"B{i + 1}", "00HN?")
    threading.Thread(target=client.run, daemon=True).start()
    time.sleep(1)

    # The daemon, with the demo's boards on ptys and a DataLink sink.
    config = open(os.path.join(DEMO, "huddle.toml")).read()
    masters = []
    for i in range(3):
        master, slave = pty.openpty()
        tty.setraw(slave)
        link = os.path.join(tmp, f"tty-s{i + 1}")
        os.symlink(os.ttyname(slave), link)
        masters.append((master, slave))
        config = config.replace(f'name = "s{i + 1}"', f'name = "s{i + 1}"\nid = "XX.B{i + 1}.00"', 1)
        config = config.replace(f'port = "/dev/ttyUSB{i}"', f'port = "{link}"')
    config = config.replace('channels = ["x", "y", "z"]', 'channels = ["HN1", "HN2", "HNZ"]')
    config = config.replace('dir = "/var/lib/huddle"', f'dir = "{tmp}/out"')
    config += (f'\n[daemon]\nrecord_dir = "{tmp}/rec"\nstate_dir = "{tmp}/state"\n'
               f'datalink = "127.0.0.1:{port}"\n')
    path = os.path.join(tmp, "huddle.toml")
    open(path, "w").write(config)
    daemon = subprocess.Popen([HUDDLE, "run", "--config", path],
                              stderr=open(os.path.join(tmp, "daemon.log"), "w"))
    time.sleep(1)
    captures = [open(os.path.join(DEMO, f"s{i + 1}.bin"), "rb").read() for i in range(3)]
    pieces = 100
    for k in range(pieces):
        for (master, _), c in zip(masters, captures):
            os.write(master, c[len(c) * k // pieces:len(c) * (k + 1) // pieces])
        time.sleep(0.02)
    time.sleep(3)
    daemon.send_signal(signal.SIGTERM)
    assert daemon.wait(timeout=10) == 0, open(os.path.join(tmp, "daemon.log")).read()
    time.sleep(3)
    rs.terminate()

    got.merge(method=0)
    ok = True
    for i in range(3):
        out = os.path.join(tmp, f"s{i + 1}.csv")
        subprocess.run([HUDDLE, "inspect", os.path.join(DEMO, f"s{i + 1}.bin"), "--samples", out],
                       check=True, stdout=subprocess.DEVNULL)
        # index, time (ns), then the counts of each channel
        rows = list(csv.reader(open(out)))
        for c, cha in enumerate(CHANNELS):
            sent = np.array([float(r[2 + c]) for r in rows])
            tr = got.select(station=f"B{i + 1}", channel=cha)
            if len(tr) != 1:
                print(f"XX.B{i + 1}.00.{cha}: {len(tr)} traces (gaps?)")
                ok = False
                continue
            back = tr[0].data.astype(float)
            same = len(back) == len(sent) and np.array_equal(back, sent)
            print(f"XX.B{i + 1}.00.{cha}: {len(back)} samples read back by ObsPy, "
                  f"{len(sent)} sent, {'identical' if same else 'DIFFERENT'}; starts {tr[0].stats.starttime}")
            ok &= same
    print("ObsPy reads back exactly what huddle wrote" if ok else "MISMATCH")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
