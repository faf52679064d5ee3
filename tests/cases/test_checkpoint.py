#!/usr/bin/python3
"""Checkpoint and restart (docs/checkpoint.md, issue 14), at 1 thread:

1. `periodic`: a 1D TNT slab with a gauge (burn, front records, particles
   leaving the domain), `[output] checkpoint_every`, run to its end. A copy of
   its folder is then restarted with `blastsph run --restart`: the restart
   must cut the records back to the checkpoint (they hold rows written after
   it) and give the same final state: every snapshot, particles.pvd,
   energy.csv, gauges.csv, gauge_summary.csv, front.csv, front_profiles.csv
   and arrivals.csv byte for byte. Once with the leapfrog, once with the
   predictor-corrector, Shepard filter and reordering every few steps.
2. `sigterm`: a Sod tube stopped by SIGTERM mid-run (exit 143, checkpoint
   written), restarted to its end (exit 0): the same records and final
   snapshot, byte for byte, as an uninterrupted run.
3. `refusals`: --restart of a folder without checkpoint, of a missing folder
   and of a folder whose checkpoint.h5 is not HDF5: exit 2 with a message.

    /usr/bin/python3 tests/cases/test_checkpoint.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import filecmp
import os
import shutil
import signal
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402

SLAB = """\
units = "SI"
title = "TNT slab, checkpointed"
geometry = "1d"

[domain]
min = [-0.02]
max = [0.12]

[[materials]]
name = "tnt"
material = "tnt"

[[shapes]]
type = "box"
material = "tnt"
min = [0.0]
max = [0.1]
spacing = 100.0e-6
density = 1630.0

[[detonators]]
type = "point"
position = [0.0]
time = 0.0

[[gauges]]
name = "mid"
position = [0.05]

[numerics]
h_factor = 1.8
h_model = "benz"
alpha = 1.0
beta = 10.0
t_end = 14.0e-6
{numerics}

[output]
interval = 2.0e-6
plots = false
checkpoint_every = 8.5e-6
"""

SOD = """\
units = "SI"
title = "sod, interrupted and restarted"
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
max = [0.0]
spacing = 0.0005
density = 1.0
pressure = 1.0

[[shapes]]
type = "box"
material = "gas"
min = [0.0]
max = [1.0]
spacing = 0.004
density = 0.125
pressure = 0.1

[[gauges]]
name = "g"
position = [0.1]

[numerics]
t_end = 0.2

[output]
interval = 0.05
plots = false
"""

RECORDS = ["energy.csv", "gauges.csv", "gauge_summary.csv", "front.csv", "front_profiles.csv", "arrivals.csv",
           "particles.pvd"]


def same_results(chk, ref, got, name):
    """Every record present in `ref` and every snapshot, byte for byte."""
    n = 0
    for f in RECORDS:
        if os.path.isfile(os.path.join(ref, f)):
            n += 1
            chk.check(filecmp.cmp(os.path.join(ref, f), os.path.join(got, f), shallow=False),
                      f"{name}: {f} differs from the uninterrupted run")
    snaps = sorted(s for s in os.listdir(os.path.join(ref, "particles")) if s[0].isdigit())
    chk.check(len(snaps) >= 3, f"{name}: only {len(snaps)} snapshots")
    for s in snaps:
        chk.check(filecmp.cmp(os.path.join(ref, "particles", s), os.path.join(got, "particles", s), shallow=False),
                  f"{name}: particles/{s} differs from the uninterrupted run")
    sr, sg = lib.read_json(os.path.join(ref, "summary.json")), lib.read_json(os.path.join(got, "summary.json"))
    chk.check(sg.get("status") == "finished", f"{name}: restarted status {sg.get('status')!r}")
    for k in ("steps", "time", "energy_error", "deactivated", "released_energy"):
        chk.check(sr.get(k) == sg.get(k), f"{name}: summary {k} {sg.get(k)!r} != {sr.get(k)!r}")
    print(f"{name}: {n} records and {len(snaps)} snapshots identical; steps {sg.get('steps')}")


def periodic(exe, chk, tmp, name, numerics):
    deck = lib.write(os.path.join(tmp, f"{name}.toml"), SLAB.format(numerics=numerics))
    ref = os.path.join(tmp, f"{name}_ref")
    p = lib.run(exe, ["run", deck, "-o", ref, "-q", "--threads", "1", "--scale", "0.4"], cwd=tmp)
    if not chk.check(p.returncode == 0, f"{name}: reference run: {lib.describe(p)}"):
        return
    chk.check(os.path.isfile(os.path.join(ref, "checkpoint.h5")), f"{name}: no checkpoint.h5 written")
    with open(os.path.join(ref, "log.txt"), encoding="utf-8") as f:
        log = f.read()
    chk.check("checkpoint (checkpoint_every) t = 8.5" in log, f"{name}: log.txt has no checkpoint line near 8.5 us")
    # the copy holds the records of the whole run: the restart must cut them back
    got = os.path.join(tmp, f"{name}_restarted")
    shutil.copytree(ref, got)
    p = lib.run(exe, ["run", "--restart", got, "-q", "--threads", "1"], cwd=tmp)
    if not chk.check(p.returncode == 0, f"{name}: restart: {lib.describe(p)}"):
        return
    with open(os.path.join(got, "log.txt"), encoding="utf-8") as f:
        chk.check("restart from checkpoint.h5" in f.read(), f"{name}: log.txt does not record the restart")
    same_results(chk, ref, got, name)


def sigterm(exe, chk, tmp):
    deck = lib.write(os.path.join(tmp, "sod.toml"), SOD)
    ref = os.path.join(tmp, "sod_ref")
    p = lib.run(exe, ["run", deck, "-o", ref, "-q", "--threads", "1"], cwd=tmp)
    if not chk.check(p.returncode == 0, f"sigterm: reference run: {lib.describe(p)}"):
        return
    wall = lib.read_json(os.path.join(ref, "summary.json"))["wall_seconds"]  # of the step loop
    out = os.path.join(tmp, "sod_stopped")
    proc = subprocess.Popen([exe, "run", deck, "-o", out, "-q", "--threads", "1"], cwd=tmp,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log = os.path.join(out, "log.txt")
    while proc.poll() is None:  # a quarter of the way once the second snapshot is logged
        if os.path.isfile(log):
            with open(log, encoding="utf-8") as f:
                if "output 00001" in f.read():
                    break
        time.sleep(0.005)
    time.sleep(0.1 * wall)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    if proc.returncode == 0:
        print(f"sigterm: the run ({wall:.2f} s) ended before the signal; nothing to restart")
        chk.fail("sigterm: the run finished before SIGTERM arrived (machine too fast for the deck)")
        return
    chk.check(proc.returncode == 143, f"sigterm: exit {proc.returncode}, expected 143: {err!r}")
    chk.check("--restart" in err, f"sigterm: stderr does not say how to restart: {err!r}")
    chk.check(os.path.isfile(os.path.join(out, "checkpoint.h5")), "sigterm: no checkpoint.h5 after SIGTERM")
    stopped = lib.read_json(os.path.join(out, "summary.json"))
    print(f"sigterm: stopped at step {stopped.get('steps')} of {lib.read_json(os.path.join(ref, 'summary.json'))['steps']}")
    p = lib.run(exe, ["run", "--restart", out, "-q", "--threads", "1"], cwd=tmp)
    if not chk.check(p.returncode == 0, f"sigterm: restart: {lib.describe(p)}"):
        return
    same_results(chk, ref, out, "sigterm")


def refusals(exe, chk, tmp):
    empty = os.path.join(tmp, "no_checkpoint")
    os.makedirs(empty)
    lib.write(os.path.join(empty, "summary.json"), "{}\n")
    bad = os.path.join(tmp, "bad_checkpoint")
    os.makedirs(bad)
    lib.write(os.path.join(bad, "checkpoint.h5"), "not hdf5\n")
    for name, d, words in (("no checkpoint", empty, "checkpoint.h5"), ("missing folder", os.path.join(tmp, "nowhere"),
                           "not a folder"), ("not HDF5", bad, "not an HDF5 file")):
        p = lib.run(exe, ["run", "--restart", d, "-q"], cwd=tmp)
        print(f"refusals: {name}: rc={p.returncode}: {p.stderr.strip()}")
        chk.check(p.returncode == 2, f"refusals: {name}: exit {p.returncode}, expected 2")
        chk.check("cannot restart" in p.stderr and words in p.stderr,
                  f"refusals: {name}: message {p.stderr!r} lacks 'cannot restart' / {words!r}")
    chk.check(sorted(os.listdir(empty)) == ["summary.json"], "refusals: the folder without checkpoint was changed")


def main():
    exe, _ = lib.parse_args()
    chk = lib.Checker("test_checkpoint")
    with lib.tempdir("checkpoint") as tmp:
        periodic(exe, chk, tmp, "leapfrog", "")
        periodic(exe, chk, tmp, "predictor", 'integrator = "predictor_corrector"\nshepard_every = 7\nreorder_every = 5')
        sigterm(exe, chk, tmp)
        refusals(exe, chk, tmp)
    chk.finish()


if __name__ == "__main__":
    main()
