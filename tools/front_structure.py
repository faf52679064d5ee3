#!/usr/bin/python3
"""Structure of a planar detonation front in a 1D run (docs/theory/burn_front.md).

    /usr/bin/python3 tools/front_structure.py RUN_DIR [--snapshot K] [--out PREFIX]

Reads RUN_DIR/particles/K.vtu (default: the snapshot in the middle of the
run) and writes PREFIX.csv and PREFIX.png (default RUN_DIR/front_structure):
per explosive particle, its distance behind the pressure peak in units of
the initial spacing dx0, pressure p, relative volume V = rho0/rho, burn
fraction F, the viscous pressure q and, for particles that have burnt out,
the V and p at the moment F reached 1 and the term that drove it (1: the
lighting-time ramp F1, 2: the compression term F2).

q is the Monaghan viscosity of the pair terms written as a pressure,
q = rho (beta mu^2 - alpha c mu) with mu = h du/dx where du/dx < 0 (0 in
expansion), du/dx by central differences of the particle velocities; the
deck's alpha and beta are read from deck.resolved.toml. The snapshot must
hold the fields velocity, density, pressure, h, sound_speed, burn_fraction,
burnout_V, burnout_pressure and burnout_term.
"""
import argparse
import csv
import os
import sys
import tomllib
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_read import read_vtu  # noqa: E402
from atomic_out import atomic_open, save_figure


def read_snapshot(path):
    points, d = read_vtu(path)
    d["x"] = points[:, 0]
    return d


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--snapshot", type=int)
    ap.add_argument("--out")
    a = ap.parse_args()
    sets = list(ET.parse(os.path.join(a.run_dir, "particles.pvd")).getroot().iter("DataSet"))
    k = a.snapshot if a.snapshot is not None else len(sets) // 2
    if not 0 <= k < len(sets):
        sys.exit(f"front_structure: snapshot {k} not in 0..{len(sets) - 1}")
    t = float(sets[k].get("timestep"))
    d = read_snapshot(os.path.join(a.run_dir, sets[k].get("file")))
    need = ["velocity", "density", "pressure", "h", "sound_speed", "burn_fraction",
            "burnout_V", "burnout_pressure", "burnout_term"]
    missing = [n for n in need if n not in d]
    if missing:
        sys.exit(f"front_structure: {sets[k].get('file')} lacks the fields {missing} (add them to [output].fields)")
    with open(os.path.join(a.run_dir, "deck.resolved.toml"), "rb") as f:
        deck = tomllib.load(f)
    num = deck.get("numerics", {})
    mat = deck["materials"][0]
    alpha, beta = mat.get("alpha", num.get("alpha", 1.0)), mat.get("beta", num.get("beta", 2.0))
    dx0 = deck["shapes"][0]["spacing"]
    rho0 = deck["shapes"][0].get("density", 1630.0)

    o = np.argsort(d["x"])
    for key in d:
        d[key] = d[key][o]
    x, p, rho, h, c = d["x"], d["pressure"], d["density"], d["h"], d["sound_speed"]
    u = d["velocity"][:, 0] if d["velocity"].ndim > 1 else d["velocity"]
    dudx = np.gradient(u, x)
    mu = np.where(dudx < 0, h * dudx, 0.0)
    q = rho * (beta * mu * mu - alpha * c * mu)
    ipk = int(np.argmax(p))
    s = (x[ipk] - x) / dx0
    sel = (s > -6) & (s < 30)
    prefix = a.out or os.path.join(a.run_dir, "front_structure")
    with atomic_open(prefix + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["behind_peak_dx0", "pressure", "V", "burn_fraction", "viscous_pressure",
                    "burnout_V", "burnout_pressure", "burnout_term"])
        for i in np.where(sel)[0]:
            w.writerow([f"{s[i]:.4f}", f"{p[i]:.6e}", f"{rho0 / rho[i]:.6f}", f"{d['burn_fraction'][i]:.6f}",
                        f"{q[i]:.6e}", f"{d['burnout_V'][i]:.6f}", f"{d['burnout_pressure'][i]:.6e}",
                        int(d["burnout_term"][i])])
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    ax[0].plot(s[sel], p[sel] / 1e9, "o-", ms=3, label="p")
    ax[0].plot(s[sel], q[sel] / 1e9, "s-", ms=3, label="viscous q")
    bo = sel & (d["burnout_term"] > 0)
    ax[0].scatter(s[bo], d["burnout_pressure"][bo] / 1e9, c=d["burnout_term"][bo], cmap="coolwarm",
                  vmin=1, vmax=2, marker="x", label="p at burn-out (blue F1, red F2)")
    ax[0].set_ylabel("pressure [GPa]")
    ax[0].legend(fontsize=8)
    ax[0].set_title(f"{os.path.basename(os.path.normpath(a.run_dir))}: front at t = {t * 1e6:.2f} us")
    ax[1].plot(s[sel], rho0 / rho[sel], "o-", ms=3, label="V = rho0/rho")
    ax[1].plot(s[sel], d["burn_fraction"][sel], "^-", ms=3, label="F")
    ax[1].scatter(s[bo], d["burnout_V"][bo], c=d["burnout_term"][bo], cmap="coolwarm", vmin=1, vmax=2,
                  marker="x", label="V at burn-out")
    ax[1].axhline(0.7317, color="k", lw=0.6, ls="--", label="V_CJ (JWL)")
    ax[1].set_xlabel("distance behind the pressure peak [dx0]")
    ax[1].legend(fontsize=8)
    ax[1].invert_xaxis()
    fig.tight_layout()
    save_figure(fig, prefix + ".png", dpi=110)
    print(f"front_structure: {prefix}.csv, {prefix}.png (t = {t * 1e6:.2f} us, peak {p[ipk] / 1e9:.3f} GPa "
          f"at V = {rho0 / rho[ipk]:.4f})")


if __name__ == "__main__":
    main()
