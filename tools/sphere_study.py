"""Collects the runs of cases/sphere-1kg/study.sh (OUT/<variant>_dx<mm>/):
 - OUT/study.csv and OUT/study.md: per run from detonation_params.csv the
   detonation velocity u_D (arrival stations), P_CJ, rho_CJ and V = rho0/rho
   measured three ways (and P_CJ a fourth: the Taylor-wave fit) (peak: highest particle; extrapolated: the Taylor-wave
   profile fitted behind the front and evaluated at it; Rayleigh: rho0 D u_f
   and V = 1 - u_f/D), and the L1 error of the pressure profile behind the
   front against the Taylor-wave similarity solution, beside the JWL C-J
   values with relative errors (the gamma-law C-J, gamma = 2.727, in the CSV);
 - OUT/l1_order.md: the L1 error per dx of each variant and its observed
   order between successive dx;
 - OUT/profiles_4.3us.csv + .png: density and pressure against r along the
   radius z = 0 (particles with |z| < dx/2... dx) at t = 4.3 us (snapshot 10);
 - OUT/mass_per_radian.csv: the initial mass per radian m/(2 pi) against r
   (it grows with r: ring masses m = rho 2 pi r dr dz);
 - OUT/gauges.png: p(t) at the five gauges of the finest variable-h run.
Usage: sphere_study.py OUT"""
import csv
import glob
import os
import re
import sys
from atomic_out import atomic_open, save_figure


def read_params(path):
    with open(path, encoding="utf-8") as f:
        return {r["quantity"]: r for r in csv.DictReader(f)}


def read_vtu(path):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from vtu_read import read_vtu as read  # VTK is needed only here
    return read(path)


def main():
    out = sys.argv[1]
    runs = []
    for d in sorted(glob.glob(os.path.join(out, "*_dx*"))):
        if not os.path.isdir(d):
            continue
        m = re.match(r"(.+)_dx([0-9.]+)$", os.path.basename(d))
        p = os.path.join(d, "detonation_params.csv")
        if m and os.path.isfile(p):
            runs.append((m.group(1), float(m.group(2)), d, read_params(p)))
    runs.sort(key=lambda r: (r[0], -r[1]))
    rows = []
    keys = [("D", "u_D")]
    for way in ("peak", "extrapolated", "rayleigh"):
        keys += [(f"P_CJ_{way}", f"P_CJ_{way}"), (f"rho_CJ_{way}", f"rho_CJ_{way}"), (f"V_CJ_{way}", f"V_{way}")]
    keys.append(("P_CJ_taylor_fit", "P_CJ_taylor_fit"))
    for variant, dx, d, q in runs:
        row = {"variant": variant, "dx_mm": dx}
        for k, name in keys:
            row[name] = float(q[k]["measured"]) if k in q else float("nan")
            row[name + "_jwl"] = float(q[k]["jwl_cj"]) if k in q else float("nan")
            row[name + "_gamma_law"] = float(q[k]["gamma_law_cj"]) if k in q else float("nan")
        row["L1_p_taylor"] = float(q["L1_p_taylor"]["measured"]) if "L1_p_taylor" in q else float("nan")
        rows.append(row)
    if not rows:
        sys.exit(f"{out}: no run with detonation_params.csv")
    cols = list(rows[0].keys())
    with atomic_open(os.path.join(out, "study.csv"), "w", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    scale = {"u_D": (1.0, "m/s")}
    for way in ("peak", "extrapolated", "rayleigh", "taylor_fit"):
        scale[f"P_CJ_{way}"] = (1e-9, "GPa")
    for way in ("peak", "extrapolated", "rayleigh"):
        scale[f"rho_CJ_{way}"] = (1.0, "kg/m3")
    for way in ("peak", "extrapolated", "rayleigh"):
        scale[f"V_{way}"] = (1.0, "-")

    def cell(r, k, s):
        v, ref = r[k], r[k + "_jwl"]
        return "-" if v != v else f"{v * s:.4g} ({v / ref - 1:+.1%})"

    with atomic_open(os.path.join(out, "study.md"), "w", encoding="utf-8") as f:
        f.write("| variant | dx [mm] | " + " | ".join(f"{k} [{u}]" for k, (s, u) in scale.items())
                + " | L1(p)/P_CJ vs Taylor wave |\n")
        f.write("|---|---|" + "---:|" * (len(scale) + 1) + "\n")
        for r in rows:
            cells = [cell(r, k, s) for k, (s, u) in scale.items()]
            f.write(f"| {r['variant']} | {r['dx_mm']:g} | " + " | ".join(cells) + f" | {r['L1_p_taylor']:.4f} |\n")
        r0 = rows[0]
        f.write(f"\nIn brackets: relative error against the JWL C-J state (u_D = {r0['u_D_jwl']:.1f} m/s, "
                f"P_CJ = {r0['P_CJ_peak_jwl'] * 1e-9:.3f} GPa, rho_CJ = {r0['rho_CJ_peak_jwl']:.1f} kg/m3, "
                f"V = {r0['V_peak_jwl']:.4f}). peak: highest particle; extrapolated: Taylor-wave profile fitted "
                "behind the front, evaluated at it; Rayleigh: rho0 D u_f, rho0/(1 - u_f/D), 1 - u_f/D with the "
                "extrapolated front velocity u_f. L1: pressure behind the front (r < R_f - 3 h) against the "
                "Taylor-wave similarity solution, divided by P_CJ.\n")
    with atomic_open(os.path.join(out, "l1_order.md"), "w", encoding="utf-8") as f:
        f.write("| variant | dx [mm] | L1(p)/P_CJ | order vs the next coarser dx |\n|---|---:|---:|---:|\n")
        import math
        for variant in sorted({r["variant"] for r in rows}):
            rs = sorted((r for r in rows if r["variant"] == variant), key=lambda r: -r["dx_mm"])
            for k, r in enumerate(rs):
                order = "-"
                if k > 0 and r["L1_p_taylor"] > 0 and rs[k - 1]["L1_p_taylor"] > 0:
                    order = f"{math.log(rs[k - 1]['L1_p_taylor'] / r['L1_p_taylor']) / math.log(rs[k - 1]['dx_mm'] / r['dx_mm']):.2f}"
                f.write(f"| {variant} | {r['dx_mm']:g} | {r['L1_p_taylor']:.4f} | {order} |\n")
    print(open(os.path.join(out, "study.md"), encoding="utf-8").read())
    print(open(os.path.join(out, "l1_order.md"), encoding="utf-8").read())

    import numpy as np
    prof = []
    for variant, dx, d, q in runs:
        snap = os.path.join(d, "particles", "00010.vtu")
        if not os.path.isfile(snap):
            continue
        x, a = read_vtu(snap)
        sel = np.abs(x[:, 1]) < 0.75 * dx * 1e-3
        o = np.argsort(x[sel, 0])
        prof.append((variant, dx, x[sel, 0][o], a["density"][sel][o], a["pressure"][sel][o]))
    with atomic_open(os.path.join(out, "profiles_4.3us.csv"), "w", encoding="utf-8") as f:
        f.write("variant,dx_mm,r,density,pressure\n")
        for variant, dx, r, rho, p in prof:
            for k in range(len(r)):
                f.write(f"{variant},{dx:g},{r[k]:.6e},{rho[k]:.6e},{p[k]:.6e}\n")
    finest = min((r for r in runs if r[0] == "variable"), key=lambda r: r[1], default=None)
    if finest:
        x, a = read_vtu(os.path.join(finest[2], "particles", "00000.vtu"))
        with atomic_open(os.path.join(out, "mass_per_radian.csv"), "w", encoding="utf-8") as f:
            f.write("r,z,mass_per_radian\n")
            for k in range(len(x)):
                f.write(f"{x[k, 0]:.6e},{x[k, 1]:.6e},{a['mass'][k] / (2 * np.pi):.6e}\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(2, 1, figsize=(8, 8), sharex=True)
    for variant, dx, r, rho, p in prof:
        ax[0].plot(r * 1e3, rho, ".", ms=3, label=f"{variant}, dx = {dx:g} mm")
        ax[1].plot(r * 1e3, p / 1e9, ".", ms=3)
    ax[0].set_ylabel("density [kg/m3]")
    ax[1].set_ylabel("pressure [GPa]")
    ax[1].set_xlabel("r [mm] (z = 0)")
    ax[0].legend(fontsize=7)
    ax[0].set_title("1 kg TNT sphere, RZ, t = 4.3 us")
    save_figure(fig, os.path.join(out, "profiles_4.3us.png"), dpi=100)
    if finest:
        with open(os.path.join(finest[2], "gauges.csv"), encoding="utf-8") as f:
            rd = list(csv.reader(f))
        head, data = rd[0], np.array([[float(v) for v in row] for row in rd[1:]])
        fig, ax = plt.subplots(figsize=(8, 5))
        for k in range(1, len(head)):
            ax.plot(data[:, 0] * 1e6, data[:, k] / 1e9, label=head[k])
        ax.set_xlabel("t [us]")
        ax.set_ylabel("p [GPa]")
        ax.legend()
        ax.set_title(f"gauges along z = 0, variable h, dx = {finest[1]:g} mm")
        save_figure(fig, os.path.join(out, "gauges.png"), dpi=100)


if __name__ == "__main__":
    main()
