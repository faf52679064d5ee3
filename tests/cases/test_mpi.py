#!/usr/bin/python3
"""MPI domain decomposition (issue 13, docs/parallel.md): the same deck on one
rank and under `mpirun -np 2` gives the same particles after 50 steps:

- Sod (1d), Sedov (3d, summation density: the halo's density is refreshed
  after the sums), a coarse RZ underwater explosion (TNT burn in water, ring
  formulation with the dynamic-boundary axis, a gauge and a picture, which
  read the particles gathered on rank 0) and the same with the area
  formulation and mirror axis (mirror ghosts of halo particles), and both
  again with the water's Riemann pairs (their gradients on the halo and
  the ghosts, docs/theory/sph.md 16);
- every deck takes exactly 50 steps (dt_max below the CFL step), so the two
  runs do the same steps; particle count, ids and every mass exact; density
  within 1e-10 relative (issue 13's figure: the two runs differ only in the
  order of the neighbour sums, ~1e-16 per step); position, velocity,
  internal energy within 1e-10 of their largest magnitude;
- the MPI run writes the parallel VTU set (.pvtu + one piece per rank, read
  back by VTK's own reader), one summary.json that says 2 ranks, the same
  energy.csv columns, and the gauge CSV; the energy columns of the last row
  agree within 1e-9 relative;
- a guard (energy_error_max) trips on both ranks at the same step with the
  one-rank message and exit 3, leaving last_good as a parallel set; the
  same folder again is refused with exit 2;
- a deck with a [wall] refuses to run on two ranks with exit status 2 and a
  message, and leaves no output folder.

    /usr/bin/python3 tests/cases/test_mpi.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import os
import re
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402

UNDERWATER = """\
units = "SI"
title = "coarse underwater, rz"
geometry = "rz"
[domain]
min = [0.0, -0.7]
max = [0.7, 0.7]
[[materials]]
name = "water"
material = "water"
alpha = 0.05
beta = 0.5
[[materials]]
name = "tnt"
material = "tnt"
[[shapes]]
type = "sphere"
material = "water"
center = [0.0, 0.0]
radius = 0.6
spacing = 12.5e-3
density = 1000.0
[[shapes]]
type = "sphere"
material = "tnt"
center = [0.0, 0.0]
radius = 0.1054
spacing = 12.5e-3
density = 1630.0
[[detonators]]
type = "point"
position = [0.0, 0.0]
[[gauges]]
name = "g1"
position = [0.2, 0.0]
material = "water"
[numerics]
h_model = "density"
{axis}
alpha = 1.0
beta = 10.0
dt_max = 2.0e-7
t_end = 1.0e-5
[output]
interval = 5.0e-6
fields = ["velocity", "density", "pressure", "internal_energy", "h", "mass", "material", "id", "burn_fraction"]
[[images]]
field = "pressure"
times = [6.0e-6]
"""


def final(out, ext):
    """The last snapshot of a run's particles.pvd, if it has the extension."""
    last = lib.read_pvd(os.path.join(out, "particles.pvd"))[-1][1]
    return last if last.endswith(ext) else None


def last_energy(out):
    header, rows = lib.read_csv(os.path.join(out, "energy.csv"))
    return dict(zip(header, rows[-1]))


def run_two(exe, args, timeout=300):
    """`mpirun -np 2 --oversubscribe EXE args...` with the harness's Open MPI variables."""
    return lib.run("mpirun", ["-np", 2, "--oversubscribe", exe] + list(args), timeout=timeout, env=lib.mpi_env())


def compare(chk, exe, src, name, deck_text, tmp, threads=1):
    deck = lib.write(os.path.join(tmp, f"{name}.toml"), deck_text)
    one, two = os.path.join(tmp, f"{name}_1"), os.path.join(tmp, f"{name}_2")
    p1 = lib.run(exe, ["run", deck, "-o", one, "-q", "--threads", threads], timeout=600)
    if not chk.check(p1.returncode == 0, f"{name}: one rank failed: {lib.describe(p1)}"):
        return
    p2 = run_two(exe, ["run", deck, "-o", two, "-q", "--threads", threads], timeout=600)
    if not chk.check(p2.returncode == 0, f"{name}: two ranks failed: {lib.describe(p2)}"):
        return
    s1 = lib.read_json(os.path.join(one, "summary.json"))
    s2 = lib.read_json(os.path.join(two, "summary.json"))
    chk.check(s1["steps"] == 50 and s2["steps"] == 50, f"{name}: steps {s1['steps']} / {s2['steps']}, want 50")
    chk.check(s2.get("ranks") == 2 and s2["status"] == "finished", f"{name}: summary of the MPI run {s2}")
    chk.check(s1["particles"] == s2["particles"], f"{name}: particles {s1['particles']} / {s2['particles']}")
    a, b = final(one, ".vtu"), final(two, ".pvtu")
    if not chk.check(a and b, f"{name}: final snapshots {a} / {b}"):
        return
    pieces = [f for f in os.listdir(os.path.dirname(b)) if f.startswith(os.path.basename(b)[:-5] + "_r")]
    chk.check(len(pieces) == 2, f"{name}: pieces of {b}: {pieces}")
    tool = os.path.join(src, "tools", "compare_snapshots.py")
    p = subprocess.run(["/usr/bin/python3", tool, a, b, "--fields", "density,position,velocity,internal_energy",
                        "--tol", "1e-10"], capture_output=True, text=True, timeout=120)
    print(f"--- {name}:\n{p.stdout.strip()}")
    chk.check(p.returncode == 0, f"{name}: 2 ranks differ from 1: {p.stdout[-800:]} {p.stderr[-400:]}")
    e1, e2 = last_energy(one), last_energy(two)
    chk.check(list(e1) == list(e2), f"{name}: energy.csv columns differ")
    for col in ("mass", "kinetic", "internal", "total"):
        x, y = e1[col], e2[col]
        chk.check(abs(x - y) <= 1e-9 * max(abs(x), 1e-300), f"{name}: energy.csv {col} {x!r} / {y!r}")
    return one, two


def main():
    exe, src = lib.parse_args()
    chk = lib.Checker("mpi")
    if not chk.check(shutil.which("mpirun") is not None, "mpirun not found (scripts/setup installs openmpi-bin)"):
        chk.finish()
    with open(os.path.join(src, "cases", "sod", "case.toml"), encoding="utf-8") as f:
        sod = f.read()
    sod = lib.replace_once(sod, "t_end = 0.2\n", "dt_max = 1.0e-4\nt_end = 5.0e-3\n")
    sod = lib.replace_once(sod, "interval = 0.05", "interval = 2.5e-3")
    sod += 'fields = ["velocity", "density", "internal_energy", "h", "mass", "id"]\n'
    # the shipped 3d Sedov deck, coarse (5,616 particles), 50 steps
    with open(os.path.join(src, "cases", "sedov", "case.toml"), encoding="utf-8") as f:
        sedov = f.read()
    sedov = lib.replace_once(sedov, "spacing = 0.01", "spacing = 0.05")
    sedov = lib.replace_once(sedov, "radius = 0.05", "radius = 0.12")  # the deposit: a few particles
    sedov = lib.replace_once(sedov, "t_end = 0.1\n", "dt_max = 2.0e-4\nt_end = 1.0e-2\n")
    sedov = lib.replace_once(sedov, "interval = 0.025", "interval = 5.0e-3")
    sedov += 'fields = ["velocity", "density", "internal_energy", "h", "mass", "id", "pressure"]\n'
    with lib.tempdir("mpi") as tmp:
        compare(chk, exe, src, "sod", sod, tmp)
        compare(chk, exe, src, "sedov", sedov, tmp)
        got = compare(chk, exe, src, "underwater_ring", UNDERWATER.format(axis='axis = "dynamic_boundary"'), tmp)
        if got:
            one, two = got
            for d in (one, two):
                chk.check(os.path.exists(os.path.join(d, "gauges.csv")), f"{d}: no gauges.csv")
                imgs = os.listdir(os.path.join(d, "images")) if os.path.isdir(os.path.join(d, "images")) else []
                chk.check(sorted(imgs) == ["pressure_0.csv", "pressure_0.png"], f"{d}: images {imgs}")
                log = open(os.path.join(d, "log.txt"), encoding="utf-8").read()
                if d == two:  # both ranks hold particles, and each has a halo
                    line = [x for x in log.splitlines() if x.startswith("MPI:")]
                    print(line)
                    held = [(int(n), int(h)) for n, h in re.findall(r"(\d+) \(halo (\d+)\)", line[0])] if line else []
                    chk.check(len(held) == 2 and all(n > 0 and h > 0 for n, h in held),
                              f"{d}/log.txt: particles (halo) per rank {held}")
            g1 = open(os.path.join(one, "gauges.csv"), encoding="utf-8").read().splitlines()
            g2 = open(os.path.join(two, "gauges.csv"), encoding="utf-8").read().splitlines()
            chk.check(len(g1) == len(g2) and g1[0] == g2[0], f"gauges.csv: {len(g1)} / {len(g2)} lines")
        compare(chk, exe, src, "underwater_area", UNDERWATER.format(
            axis='rz_formulation = "area"\naxis = "mirror"'), tmp)
        # the water's Riemann pairs: their gradients are refreshed on the halo
        # and mirrored onto the ghosts (of halo particles too) before the rates
        # (a smaller charge, so that the shock is in the water within the 50 steps)
        riemann = lib.replace_once(UNDERWATER, 'material = "water"\n', 'material = "water"\npair_model = "riemann"\n')
        riemann = lib.replace_once(riemann, "radius = 0.1054", "radius = 0.03")
        compare(chk, exe, src, "underwater_riemann_ring", riemann.format(axis='axis = "dynamic_boundary"'), tmp)
        compare(chk, exe, src, "underwater_riemann_area", riemann.format(
            axis='rz_formulation = "area"\naxis = "mirror"'), tmp)
        # a guard that trips stops both ranks at the same step with the
        # one-rank message, exit 3 and the last good state as a parallel set;
        # the same folder again is refused (exit 2)
        guard = lib.write(os.path.join(tmp, "guard.toml"),
                          lib.replace_once(sod, "dt_max = 1.0e-4\n", "dt_max = 1.0e-4\nenergy_error_max = 1e-9\n"))
        g1, g2 = os.path.join(tmp, "guard_1"), os.path.join(tmp, "guard_2")
        p1 = lib.run(exe, ["run", guard, "-o", g1, "-q"])
        p2 = run_two(exe, ["run", guard, "-o", g2, "-q"])
        chk.check(p1.returncode == 3 and p2.returncode == 3, f"guard: rc {p1.returncode} / {p2.returncode}")
        r1 = lib.read_json(os.path.join(g1, "summary.json")).get("reason")
        r2 = lib.read_json(os.path.join(g2, "summary.json")).get("reason")
        chk.check(r1 is not None and r1 == r2, f"guard: reasons differ: {r1!r} / {r2!r}")
        chk.check(all(os.path.exists(os.path.join(g2, "particles", f)) for f in
                      ("last_good.pvtu", "last_good_r0.vtu", "last_good_r1.vtu")), "guard: no last_good parallel set")
        p3 = run_two(exe, ["run", guard, "-o", g2, "-q"])
        chk.check(p3.returncode == 2 and "already holds results" in p3.stderr, f"folder reuse: {lib.describe(p3)}")
        # what two ranks cannot do yet is refused before anything is written
        wall = os.path.join(src, "cases", "sensor-75g", "case.toml")
        out = os.path.join(tmp, "wall")
        p = run_two(exe, ["run", wall, "-o", out, "-q"])
        chk.check(p.returncode == 2 and "MPI" in p.stderr, f"[wall] under mpirun: {lib.describe(p)}")
        chk.check(not os.path.exists(out), "[wall] under mpirun left an output folder")
    chk.finish()


if __name__ == "__main__":
    main()
