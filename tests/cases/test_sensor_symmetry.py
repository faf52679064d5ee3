#!/usr/bin/python3
"""Symmetries of the sensor loads (issue 11; docs/theory/sensor.md) that hold
at any resolution, on cases/sensor-75g/case.toml at --scale 0.5 (dx = 5 mm):
  (a) Phi = 0 (charge axis along the sensor normal): max |M_x| and max |M_y|
      below 1 % of max R_total x the sensor half-width (0.25 m);
  (b) (Phi, theta) = (45, 0) and (45, 90): the azimuth turns the scene by
      90 deg about the normal, so max |M_y| of the first equals max |M_x| of
      the second and the other way round, within 5 %; max R_total and max
      M_total agree within 5 % as well.
  (c) Phi = 0: the max-pressure map (sensor_maxp.csv) is unchanged, within
      5 % of its peak cell by cell, by the mirrors x -> -x, y -> -y and the
      diagonal x <-> y;
  (d) every design stops by the deck's end condition: the last R_total of
      sensor.csv below 5 % of its peak, the one before it not;
  (e) every design: the impulse on the wall (time integral of the normal
      pair force of the wall ghosts) equals the normal momentum the products
      gained, those that left the domain included, within 2 % (measured:
      1e-15; the leapfrog's kicks are the trapezoidal rule the impulse uses).
The tolerances are the issue's (1 %, 5 %, 2 %). On this lattice both hold to
round-off (measured: Phi = 0 moments 2.2e-9 and 7.8e-10 N m against
R_total = 1.57 MN; (45, 0) M_y = (45, 90) M_x = 5.4019e4 N m; the Phi = 0
map's mirror differences 0), because the
Cartesian fill is symmetric under the mirrors and the 90 deg turn about the
normal; what the test guards is that the charge's orientation, the wall's
pair forces and the moment's axes are consistent with each other (a swapped
or mis-signed axis, or a moment about the wrong centre, breaks it).

    /usr/bin/python3 tests/cases/test_sensor_symmetry.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402


def run_design(exe, chk, tmp, deck_text, phi, theta):
    text = re.sub(r"(?m)^phi = .*$", f"phi = {phi}", deck_text)
    text = re.sub(r"(?m)^theta = .*$", f"theta = {theta}", text)
    text = text.replace("[output]", "[output]\nplots = false", 1)
    name = f"p{phi:g}_t{theta:g}"
    deck = lib.write(os.path.join(tmp, f"{name}.toml"), text)
    out = os.path.join(tmp, name)
    p = lib.run(exe, ["run", deck, "-o", out, "-q", "--scale", "0.5", "--threads", "1"], cwd=tmp)
    if not chk.check(p.returncode == 0, f"{name}: run failed: {lib.describe(p)}"):
        return None
    s = lib.read_json(os.path.join(out, "summary.json")).get("sensor", {})
    bal = s.get("impulse_balance")
    chk.check(bal is not None and abs(bal) <= 0.02,
              f"{name}: impulse {s.get('total_impulse')} N s vs products' normal momentum change "
              f"{s.get('fluid_normal_momentum_change')} N s: balance {bal}, expected within 2 %")
    # the deck's end condition ([wall] end_force_fraction = 0.05): stopped after
    # the peak, with the last R_total below 5 % of it, before t_end
    summ = lib.read_json(os.path.join(out, "summary.json"))
    header, rows = lib.read_csv(os.path.join(out, "sensor.csv"))
    rt = [r[header.index("R_total")] for r in rows]
    chk.check("end_condition" in summ and len(rt) >= 2 and rt[-1] < 0.05 * max(rt) and rt[-2] >= 0.05 * max(rt),
              f"{name}: end condition: {summ.get('end_condition')!r}, last R_total {rt[-1]:.4e} vs peak "
              f"{max(rt):.4e} (the step before must still be above 5 %)")
    s["_dir"] = out
    print(f"{name}: max R_total {s.get('max_R_total'):.4e} N, |M_x| {s.get('max_abs_M_x'):.4e}, "
          f"|M_y| {s.get('max_abs_M_y'):.4e}, M_total {s.get('max_M_total'):.4e} N m")
    return s


def check_map_mirrors(chk, path):
    header, rows = lib.read_csv(path)
    col = {name: k for k, name in enumerate(header)}
    nx = int(max(r[col["i"]] for r in rows)) + 1
    ny = int(max(r[col["j"]] for r in rows)) + 1
    m = [[0.0] * nx for _ in range(ny)]
    for r in rows:
        m[int(r[col["j"]])][int(r[col["i"]])] = r[col["p_max"]]
    peak = max(max(row) for row in m)
    if not chk.check(peak > 0.0 and nx == ny, f"Phi = 0 map: peak {peak}, {nx} x {ny} cells"):
        return
    mirrors = {"x -> -x": lambda i, j: m[j][nx - 1 - i], "y -> -y": lambda i, j: m[ny - 1 - j][i],
               "x <-> y": lambda i, j: m[i][j]}
    for name, f in mirrors.items():
        worst = max(abs(m[j][i] - f(i, j)) for j in range(ny) for i in range(nx)) / peak
        print(f"Phi = 0 map, mirror {name}: max |difference| / peak = {worst:.2e}")
        chk.check(worst <= 0.05, f"Phi = 0 max-pressure map not symmetric under {name}: {worst:.3f} of the peak")


def main():
    exe, src = lib.parse_args()
    chk = lib.Checker("test_sensor_symmetry")
    with open(os.path.join(src, "cases", "sensor-75g", "case.toml"), encoding="utf-8") as f:
        base = f.read()
    with lib.tempdir("sensor_sym") as tmp:
        s0 = run_design(exe, chk, tmp, base, 0.0, 0.0)
        if s0:
            bound = 0.01 * s0["max_R_total"] * 0.25
            for k in ("max_abs_M_x", "max_abs_M_y"):
                chk.check(s0[k] <= bound, f"Phi = 0: {k} = {s0[k]:.4e} above 1 % of R_total x 0.25 m = {bound:.4e}")
            check_map_mirrors(chk, os.path.join(s0["_dir"], "sensor_maxp.csv"))
        a = run_design(exe, chk, tmp, base, 45.0, 0.0)
        b = run_design(exe, chk, tmp, base, 45.0, 90.0)
        if a and b:
            for ka, kb in (("max_abs_M_y", "max_abs_M_x"), ("max_abs_M_x", "max_abs_M_y"),
                           ("max_R_total", "max_R_total"), ("max_M_total", "max_M_total")):
                ref = max(abs(a[ka]), abs(b[kb]))
                # the small moment of (45, 0) about x is compared on the scale of the large one
                scale = max(ref, 0.05 * a["max_abs_M_y"]) if "M_" in ka else ref
                chk.check(abs(a[ka] - b[kb]) <= 0.05 * scale,
                          f"(45, 0) {ka} = {a[ka]:.4e} vs (45, 90) {kb} = {b[kb]:.4e}: differ by more than 5 %")
    chk.finish()


if __name__ == "__main__":
    main()
