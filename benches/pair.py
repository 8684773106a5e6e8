"""Two huddle binaries, paired: whole `huddle replay` processes of each
fixture, alternating which goes first, each into an emptied --out; the
median and quartiles of the per-pair ratios (new / old) of wall and CPU
time, and whether spectra.csv and noise-history.jsonl came out the same.

    python3 benches/pair.py OLD_BINARY NEW_BINARY ROUNDS FIXTURE...

e.g. the commit before a change built in a worktree against this one:
    git worktree add /tmp/base BASE && (cd /tmp/base && cargo build --release)
    huddle simulate config/scenario.toml --out /tmp/f50   (duration_s = 3600)
    python3 benches/pair.py /tmp/base/target/release/huddle target/release/huddle 20 /tmp/f50
"""
import os
import shutil
import statistics
import subprocess
import sys
import time

old, new, rounds, fixtures = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]


def run(binary, fixture, out):
    shutil.rmtree(out, ignore_errors=True)
    t = time.perf_counter()
    p = subprocess.Popen([binary, "replay", fixture, "--out", out], stdout=subprocess.DEVNULL)
    _, status, ru = os.wait4(p.pid, 0)
    assert status == 0, f"{binary} failed on {fixture}"
    return time.perf_counter() - t, ru.ru_utime + ru.ru_stime


for fixture in fixtures:
    wall, cpu = [], []
    for i in range(rounds):
        order = [(old, "/tmp/pair-old"), (new, "/tmp/pair-new")]
        if i % 2:
            order.reverse()
        r = {b: run(b, fixture, o) for b, o in order}
        wall.append(r[new][0] / r[old][0])
        cpu.append(r[new][1] / r[old][1])
    same = all(
        open(f"/tmp/pair-old/{f}", "rb").read() == open(f"/tmp/pair-new/{f}", "rb").read()
        for f in ["spectra.csv", "noise-history.jsonl"]
    )
    q = statistics.quantiles(wall)
    print(f"{fixture}: new/old wall median {statistics.median(wall):.3f} "
          f"(quartiles {q[0]:.3f}-{q[2]:.3f}), CPU {statistics.median(cpu):.3f}, "
          f"{rounds} pairs; spectra.csv and history the same: {same}")
