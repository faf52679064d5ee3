#!/usr/bin/python3
"""SIGTERM and SIGINT during a run (docs/deck.md 12): the run finishes its
step, writes the state to particles/interrupted.vtu, closes its records
(gauge_summary.csv), writes checkpoint.h5, ends log.txt with INTERRUPTED
and summary.json with status "interrupted" and a reason naming the signal,
and exits with
128 + the signal number (143, 130). The deck is a block of gas at rest with
a t_end far beyond what the test waits for, so the run is surely in its
step loop when the signal arrives.

    /usr/bin/python3 tests/cases/test_interrupt.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import os
import signal
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402

DECK = """\
units = "SI"
title = "gas at rest, to be interrupted"
geometry = "1d"

[domain]
min = [-1.5]
max = [1.5]

[[materials]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4

[[shapes]]
type = "box"
material = "gas"
min = [-1.0]
max = [1.0]
spacing = 0.002
density = 1.0
pressure = 1.0

[[gauges]]
name = "centre"
position = [0.0]

[numerics]
t_end = 1.0e4

[output]
interval = 1.0e4
"""


def wait_running(out, proc, timeout=60.0):
    """Waits until the run has written its first snapshot (it is then in the
    step loop); False if it ended or the time ran out."""
    log = os.path.join(out, "log.txt")
    t0 = time.time()
    while time.time() - t0 < timeout:
        if proc.poll() is not None:
            return False
        if os.path.isfile(log):
            with open(log, encoding="utf-8") as f:
                if "output 00000" in f.read():
                    return True
        time.sleep(0.05)
    return False


def interrupt(exe, chk, tmp, sig, want_rc, name):
    deck = lib.write(os.path.join(tmp, "rest.toml"), DECK)
    out = os.path.join(tmp, f"out_{name}")
    proc = subprocess.Popen([exe, "run", deck, "-o", out, "-q", "--threads", "1"], cwd=tmp,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if not chk.check(wait_running(out, proc), f"{name}: the run did not reach its step loop"):
        proc.kill()
        proc.communicate()
        return
    time.sleep(0.3)  # some steps
    proc.send_signal(sig)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate()
        chk.fail(f"{name}: the run did not stop within 60 s of the signal")
        return
    print(f"{name}: rc={proc.returncode}: {err.strip()}")
    chk.check(proc.returncode == want_rc, f"{name}: exit status {proc.returncode}, expected {want_rc}: {err!r}")
    chk.check("interrupted" in err and "interrupted.vtu" in err, f"{name}: stderr does not say so: {err!r}")
    s = lib.read_json(os.path.join(out, "summary.json"))
    chk.check(s.get("status") == "interrupted", f"{name}: summary status {s.get('status')!r}")
    sig_name = "SIGTERM" if sig == signal.SIGTERM else "SIGINT"
    chk.check(sig_name in str(s.get("reason")), f"{name}: reason {s.get('reason')!r} lacks {sig_name}")
    chk.check(0.0 < s.get("time", 0.0) < 1.0e4 and s.get("steps", 0) > 0,
              f"{name}: summary time {s.get('time')} / steps {s.get('steps')}: not a run stopped mid-way")
    with open(os.path.join(out, "log.txt"), encoding="utf-8") as f:
        chk.check("INTERRUPTED" in f.read(), f"{name}: log.txt does not record the interruption")
    chk.check(os.path.isfile(os.path.join(out, "gauge_summary.csv")), f"{name}: gauge_summary.csv not written")
    # the restart itself is tested by test_checkpoint.py (docs/checkpoint.md)
    chk.check(os.path.isfile(os.path.join(out, "checkpoint.h5")), f"{name}: checkpoint.h5 not written")
    try:
        v = lib.read_vtu(os.path.join(out, "particles", "interrupted.vtu"))
        chk.check(v["n_points"] == s.get("particles"), f"{name}: interrupted.vtu has {v['n_points']} points")
        chk.check(v["time"] is not None and abs(v["time"] - s["time"]) <= 1e-12 * max(1.0, v["time"]),
                  f"{name}: interrupted.vtu time {v['time']} differs from the summary's {s.get('time')}")
    except lib.VtuError as e:
        chk.fail(f"{name}: interrupted state: {e}")
    pvd = lib.read_pvd(os.path.join(out, "particles.pvd"))
    chk.check(any("interrupted.vtu" in str(f) for f in pvd), f"{name}: particles.pvd does not list it: {pvd}")


def main():
    exe, _ = lib.parse_args()
    chk = lib.Checker("test_interrupt")
    with lib.tempdir("interrupt") as tmp:
        interrupt(exe, chk, tmp, signal.SIGTERM, 143, "sigterm")
        interrupt(exe, chk, tmp, signal.SIGINT, 130, "sigint")
    chk.finish()


if __name__ == "__main__":
    main()
