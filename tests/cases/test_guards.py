#!/usr/bin/python3
"""Run guards stop a run with exit status 3, say why on stderr, leave
summary.json with status "failed" and a reason, and write the last good state
to particles/last_good.vtu (readable by VTK, finite):
  (a) time-step collapse (dt_min above the first dt),
  (b) energy error above energy_error_max,
  (c) a non-finite state (NaN) produced by the solver,
  (d) max_steps reached before t_end.

    /usr/bin/python3 tests/cases/test_guards.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402

# Two cold (e = 0) streams of ideal gas running into each other at 10 m/s with
# no artificial viscosity and cfl 0.99: the Benz smoothing-length rate drives h
# through zero within the first step, and the summation density evaluated with
# that h is NaN (e, p, h become NaN). The energy guard is opened wide so that
# the state guard is the one that fires.
NAN_DECK = """\
units = "SI"
geometry = "1d"

[domain]
min = [-1.5]
max = [1.5]

[[materials]]
name = "gas"
eos = "ideal_gas"
gamma = 1.4
alpha = 0.0
beta = 0.0

[[shapes]]
type = "box"
material = "gas"
min = [-1.0]
max = [0.0]
spacing = 0.01
density = 1.0
internal_energy = 0.0
velocity = [10.0]

[[shapes]]
type = "box"
material = "gas"
min = [0.0]
max = [1.0]
spacing = 0.01
density = 1.0
internal_energy = 0.0
velocity = [-10.0]

[numerics]
t_end = 0.02
cfl = 0.99
density = "summation"
h_model = "benz"
integrator = "leapfrog"
energy_error_max = 1e300
"""


def run_failing(exe, chk, tmp, name, deck_text, stderr_parts, reason_parts, want_particle_id):
    """Runs a deck that must trip a guard; checks everything common to guards."""
    import numpy as np

    deck = lib.write(os.path.join(tmp, f"{name}.toml"), deck_text)
    out = os.path.join(tmp, f"out_{name}")
    p = lib.run(exe, ["run", deck, "-o", out, "-q"], cwd=tmp)
    print(f"{name}: rc={p.returncode}: {p.stderr.strip()}")
    chk.check(p.returncode == 3, f"{name}: exit status {p.returncode}, expected 3 ({lib.describe(p)})")
    for part in stderr_parts:
        chk.check(part in p.stderr, f"{name}: stderr lacks {part!r}: {p.stderr!r}")
    last_good = os.path.join(out, "particles", "last_good.vtu")
    chk.check("last_good.vtu" in p.stderr, f"{name}: stderr does not point at last_good.vtu: {p.stderr!r}")
    sp = os.path.join(out, "summary.json")
    if not chk.check(os.path.isfile(sp), f"{name}: summary.json missing"):
        return None
    s = lib.read_json(sp)
    chk.check(s.get("status") == "failed", f"{name}: summary status {s.get('status')!r}, expected 'failed'")
    reason = s.get("reason")
    chk.check(isinstance(reason, str) and reason, f"{name}: summary has no reason: {s}")
    for part in reason_parts:
        chk.check(isinstance(reason, str) and part in reason, f"{name}: reason lacks {part!r}: {reason!r}")
    if want_particle_id:
        chk.check(isinstance(s.get("failed_particle_id"), int) and s["failed_particle_id"] >= 0,
                  f"{name}: summary failed_particle_id {s.get('failed_particle_id')!r}")
    with open(os.path.join(out, "log.txt"), encoding="utf-8") as f:
        chk.check("FAILED" in f.read(), f"{name}: log.txt does not record the failure")
    try:
        v = lib.read_vtu(last_good)
    except lib.VtuError as e:
        chk.fail(f"{name}: last good state: {e}")
        return s
    chk.check(v["n_points"] == s.get("particles"),
              f"{name}: last_good.vtu has {v['n_points']} points, summary says {s.get('particles')}")
    for arr in ("density", "pressure", "velocity", "h", "mass"):
        a = v["arrays"].get(arr)
        if chk.check(a is not None, f"{name}: last_good.vtu lacks {arr!r}"):
            chk.check(bool(np.all(np.isfinite(a))), f"{name}: last_good.vtu {arr!r} not finite")
    chk.check(bool(np.all(np.isfinite(v["points"]))), f"{name}: last_good.vtu positions not finite")
    chk.check(v["time"] is not None and abs(v["time"] - s.get("time", -1.0)) <= 1e-12 * max(1.0, v["time"]),
              f"{name}: last_good.vtu TimeValue {v['time']} differs from summary time {s.get('time')}")
    if want_particle_id and "id" in v["arrays"] and isinstance(s.get("failed_particle_id"), int):
        chk.check(s["failed_particle_id"] in set(int(i) for i in v["arrays"]["id"]),
                  f"{name}: failed_particle_id {s['failed_particle_id']} is not a particle id")
    return s


def main():
    exe, _ = lib.parse_args()
    chk = lib.Checker("test_guards")
    with lib.tempdir("guards") as tmp:
        # (a) dt collapse: dt_min far above the first CFL step (~1.5e-3 s)
        run_failing(exe, chk, tmp, "dt_collapse", lib.sod_deck(numerics_extra="dt_min = 1.0"),
                    stderr_parts=["dt", "dt_min"], reason_parts=["dt", "dt_min", "material 'gas'", "at x = ("],
                    want_particle_id=True)
        # (b) energy guard: any round-off drift exceeds 1e-12
        s = run_failing(exe, chk, tmp, "energy", lib.sod_deck(numerics_extra="energy_error_max = 1e-12"),
                        stderr_parts=["energy"],
                        reason_parts=["energy", "energy_error_max", "particle id", "material 'gas'", "at x = ("],
                        want_particle_id=True)
        if s is not None:
            chk.check(abs(s.get("energy_error", 1.0)) <= 1e-12,
                      f"energy: summary energy_error {s.get('energy_error')} is not that of the last good state")
        # (c) a NaN produced by the solver (see NAN_DECK)
        s = run_failing(exe, chk, tmp, "nan", NAN_DECK, stderr_parts=["non-finite"],
                        reason_parts=["non-finite", "nan", "material", "at x = ("], want_particle_id=True)
        # (d) max_steps reached before t_end
        run_failing(exe, chk, tmp, "max_steps", lib.sod_deck(numerics_extra="max_steps = 3"),
                    stderr_parts=["max_steps"], reason_parts=["max_steps"], want_particle_id=False)
    chk.finish()


if __name__ == "__main__":
    main()
