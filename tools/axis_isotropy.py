"""Relative peak pressure p/p_mean - 1 against the gauge angle for the runs
OUT/<axis> of cases/axis-isotropy (gauge_summary.csv, gauges named theta<deg>).
Writes OUT/axis_isotropy.csv (theta, one column per run) and a polar PNG.
Usage: axis_isotropy.py OUT RUN [RUN ...]"""
import csv
import math
import os
import sys
from atomic_out import atomic_open, save_figure


def peaks(path):
    out = {}
    with open(path, encoding="utf-8") as f:
        for row in csv.DictReader(f):
            if row["gauge"].startswith("theta"):
                out[float(row["gauge"][5:])] = float(row["peak_pressure"])
    return out


def main():
    out, runs = sys.argv[1], sys.argv[2:]
    data = {r: peaks(os.path.join(out, r, "gauge_summary.csv")) for r in runs}
    thetas = sorted(next(iter(data.values())).keys())
    rel = {}
    for r, p in data.items():
        mean = sum(p.values()) / len(p)
        rel[r] = {t: p[t] / mean - 1.0 for t in thetas}
        worst = max(abs(v) for v in rel[r].values())
        print(f"{r}: p_mean = {mean / 1e6:.3f} MPa, max |p/p_mean - 1| = {worst:.2%}")
    with atomic_open(os.path.join(out, "axis_isotropy.csv"), "w", encoding="utf-8") as f:
        f.write("theta_deg," + ",".join(f"{r}_peak_Pa,{r}_rel" for r in runs) + "\n")
        for t in thetas:
            f.write(f"{t:g}," + ",".join(f"{data[r][t]:.6e},{rel[r][t]:.6e}" for r in runs) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"warning: no plot ({e})")
        return
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("S")  # theta = 0 at the lower end of the axis
    ax.set_theta_direction(-1)
    ax.set_thetamin(0)
    ax.set_thetamax(180)
    for r in runs:
        ax.plot([math.radians(t) for t in thetas], [100 * rel[r][t] for t in thetas], "o-", label=r)
    full = [math.radians(t) for t in range(0, 181, 2)]
    for band in (-2.0, 2.0):  # the +-2 % requirement of docs/theory/materials.md 11
        ax.plot(full, [band] * len(full), "k--", lw=0.8, label="+-2 %" if band > 0 else None)
    worst = max(abs(100 * v) for r in runs for v in rel[r].values())
    lim = max(3.0, 1.2 * worst)
    ax.set_rlim(-lim, lim)
    ax.set_rlabel_position(90)
    ax.set_title("peak pressure at R = 0.5 m: p/p_mean - 1 [%]")
    ax.legend(loc="lower left")
    save_figure(fig, os.path.join(out, "axis_isotropy.png"), dpi=100)


if __name__ == "__main__":
    main()
