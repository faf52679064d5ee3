#!/usr/bin/python3
"""The water behind a shock with Riemann pairs (docs/theory/sph.md 16;
docs/theory/underwater.md, "Riemann pairs in the water"): the gas-water
Riemann problem of cases/gas-water with `pair_model = "riemann"` for the
water, at dx = 2 and 1 mm (--scale 0.5, 1), against its exact solution
(theory/riemann_stiffened.hpp; the figures below are those the unit test
TheoryRiemann.GasWaterStiffenedShockAndFan prints: p* = 0.8990 GPa, water
shock at 2251.1 m/s, contact at 399.3 m/s).

At t = 100 us the shocked water between the contact and the shock
(0.040 < x < 0.225 m) is the exact constant state. A wave train behind the
shock fills that whole plateau; the front itself carries a short wiggle
(an overshoot and an undershoot within about 4 h0 of the front: +17 % and
-5 % at dx = 1 mm). So:
- deep in the plateau (3 h0 from the contact to 5 h0 before the shock)
  max |p/p* - 1| <= 2 % (measured 0.53 % and 0.64 % at dx = 2, 1 mm; the
  Monaghan viscosity of the underwater decks, alpha 0.05, beta 0.5, leaves
  the dispersive train there: 50.5 % at dx = 2 mm, checked below as the
  control that shows the measure can fail), its mean within 1 % (measured
  -0.2 %);
- the shock (p = p*/2) within 2 h0 of the exact position 225.1 mm;
- the pressure overshoot at the front below 20 % of p* (measured 15.8 %,
  17.1 %: the compressive limiter's price for a front three particles wide;
  docs/theory/underwater.md).

    /usr/bin/python3 tests/cases/test_water_riemann.py PATH_TO_BLASTSPH SOURCE_DIR
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blastsph_testlib as lib  # noqa: E402

P_STAR = 8.990149695e8
X_SHOCK = 2251.113151 * 1.0e-4
X_CONTACT = 399.3202071 * 1.0e-4
H_FACTOR = 2.0  # the deck's h_factor


def profile(chk, exe, deck, out, scale):
    import numpy as np
    proc = lib.run(exe, ["run", deck, "-o", out, "-q", "--threads", 1, "--scale", scale], timeout=300)
    if not chk.check(proc.returncode == 0, f"run failed: {lib.describe(proc)}"):
        chk.finish()
    v = lib.read_vtu(os.path.join(out, "particles", "00001.vtu"))
    x = v["points"][:, 0]
    p = v["arrays"]["pressure"]
    order = np.argsort(x)
    return x[order], p[order]


def main():
    import numpy as np
    exe, src = lib.parse_args()
    chk = lib.Checker("water_riemann")
    with open(os.path.join(src, "cases", "gas-water", "case.toml"), encoding="utf-8") as f:
        text = f.read()
    text = text.replace("[output]\ninterval = 2.5e-5", "[output]\ninterval = 1.0e-4\nplots = false")
    key = "p_inf = 6.0e8\n"
    if not chk.check(key in text and "interval = 1.0e-4" in text, "gas-water deck changed: update this test"):
        chk.finish()
    riemann = text.replace(key, key + 'pair_model = "riemann"\n', 1)
    viscous = text.replace(key, key + "alpha = 0.05\nbeta = 0.5\n", 1)
    with lib.tempdir("water_riemann") as tmp:
        for name, deck_text, scales in (("riemann", riemann, (0.5, 1.0)), ("viscous", viscous, (0.5,))):
            deck = lib.write(os.path.join(tmp, name + ".toml"), deck_text)
            for scale in scales:
                x, p = profile(chk, exe, deck, os.path.join(tmp, f"{name}-{scale}"), scale)
                h0 = H_FACTOR * 1.0e-3 / scale
                plateau = (x > X_CONTACT + 3 * h0) & (x < X_SHOCK - 5 * h0)
                dev = np.abs(p[plateau] / P_STAR - 1.0).max()
                mean = p[plateau].mean() / P_STAR - 1.0
                water = x > X_CONTACT + 3 * h0
                over = p[water].max() / P_STAR - 1.0
                # the front: last particle above p*/2, and the next one
                k = np.nonzero(water & (p > 0.5 * P_STAR))[0][-1]
                xs = x[k] + (x[k + 1] - x[k]) * (p[k] - 0.5 * P_STAR) / (p[k] - p[k + 1])
                print(f"{name}, dx = {1.0 / scale:g} mm: plateau max |p/p* - 1| = {100 * dev:.2f} %, mean "
                      f"{100 * mean:+.2f} %, front overshoot {100 * over:+.1f} %, shock at {1e3 * xs:.2f} mm "
                      f"(exact {1e3 * X_SHOCK:.2f})")
                if name == "viscous":
                    chk.check(dev > 0.2, f"control: alpha 0.05, beta 0.5 shows no wave train ({100 * dev:.1f} %)")
                    continue
                chk.check(dev <= 0.02, f"dx {1 / scale:g} mm: plateau deviation {100 * dev:.2f} % (limit 2 %)")
                chk.check(abs(mean) <= 0.01, f"dx {1 / scale:g} mm: plateau mean {100 * mean:+.2f} % (limit 1 %)")
                chk.check(over <= 0.20, f"dx {1 / scale:g} mm: front overshoot {100 * over:.1f} % (limit 20 %)")
                chk.check(abs(xs - X_SHOCK) <= 2 * h0, f"dx {1 / scale:g} mm: shock at {1e3 * xs:.2f} mm")
    chk.finish()


if __name__ == "__main__":
    main()
