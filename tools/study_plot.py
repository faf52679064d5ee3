#!/usr/bin/python3
"""Pictures of a parametric study (blastsph study, docs/study.md 6), drawn
with matplotlib (Agg backend). Called by src/blastsph/study/collect.cpp
through io::run_plot_script; usable by hand on the CSVs it keeps:

  --mode=designs --csv=designs_plot.csv --png=designs.png
      the designs over the first two parameters (columns sampler, x, y);
  --mode=sphere --csv=designs_plot.csv --png=designs.png --labels=a,b,c
      zenith Phi = x and azimuth theta = y in degrees, one column per sampler
      id: the charge-axis tips (sin Phi cos theta, sin Phi sin theta, cos Phi)
      on the unit sphere, and the same in Lambert's equal-area projection;
  --mode=surface --csv=surfaces/R.csv --points=surfaces/R_designs.csv
      the metamodel over (x, y) as filled contours with the design points
      (columns x, y, value), or over x alone as a line (columns x, value).
Exit status: 0 written, 2 bad arguments or data, 3 matplotlib missing.
"""
import argparse
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the tools folder
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_csv import read_columns  # noqa: E402  (header, {column: floats})
from atomic_out import save_figure


def designs(plt, args, cols):
    fig, ax = plt.subplots(figsize=(6.4, 5.4))
    ax.plot(cols["x"], cols["y"], "o", ms=4, clip_on=False)
    ax.set_xlabel(args.xlabel)
    ax.set_ylabel(args.ylabel)
    ax.grid(True, alpha=0.3)
    ax.set_title(args.title, fontsize=10)
    return fig


def sphere(plt, args, cols):
    """Top row: the axis tips on the unit sphere (3-D view of the cap); bottom
    row: the same seen from the pole in Lambert's azimuthal equal-area
    projection (radius 2 sin(Phi/2)), where equal areas of the sphere stay
    equal, so an even spread on the sphere looks even."""
    labels = args.labels.split(",") if args.labels else []
    ids = sorted(set(int(s) for s in cols["sampler"]))
    fig = plt.figure(figsize=(4.6 * len(ids), 9.0))
    phi_max = max(cols["x"])
    for n, sid in enumerate(ids):
        pts = [(math.radians(p), math.radians(t)) for s, p, t in zip(cols["sampler"], cols["x"], cols["y"])
               if int(s) == sid]
        xs = [math.sin(p) * math.cos(t) for p, t in pts]
        ys = [math.sin(p) * math.sin(t) for p, t in pts]
        zs = [math.cos(p) for p, t in pts]
        name = labels[sid] if sid < len(labels) else f"sampler {sid}"
        ax = fig.add_subplot(2, len(ids), n + 1, projection="3d")
        ring = [math.radians(a) for a in range(0, 361, 5)]
        for k in range(0, int(phi_max) + 16, 15):  # parallels of the sphere
            ph = math.radians(k)
            ax.plot([math.sin(ph) * math.cos(a) for a in ring], [math.sin(ph) * math.sin(a) for a in ring],
                    [math.cos(ph)] * len(ring), color="0.8", lw=0.5)
        ax.scatter(xs, ys, zs, s=7, color="C0", depthshade=False)
        r = math.sin(math.radians(min(90.0, phi_max + 10)))
        ax.set_xlim(-r, r)
        ax.set_ylim(-r, r)
        ax.set_zlim(math.cos(math.radians(min(90.0, phi_max + 10))), 1.0)
        ax.view_init(elev=35, azim=-120)
        ax.set_title(f"{name} ({len(pts)} points)", fontsize=10)
        ax2 = fig.add_subplot(2, len(ids), len(ids) + n + 1)
        rho = [2.0 * math.sin(p / 2.0) for p, t in pts]
        ax2.plot([q * math.cos(t) for q, (p, t) in zip(rho, pts)], [q * math.sin(t) for q, (p, t) in zip(rho, pts)],
                 "o", ms=3, clip_on=False)
        for k in range(15, int(phi_max) + 1, 15):
            q = 2.0 * math.sin(math.radians(k) / 2.0)
            ax2.plot([q * math.cos(a) for a in ring], [q * math.sin(a) for a in ring], color="0.8", lw=0.5)
            ax2.annotate(f"{k} deg", (q * math.cos(math.radians(47)), q * math.sin(math.radians(47))), fontsize=7,
                         color="0.5")
        lim = 2.0 * math.sin(math.radians(phi_max) / 2.0) * 1.08
        ax2.set_xlim(-0.05 * lim, lim)
        ax2.set_ylim(-0.05 * lim, lim)
        ax2.set_aspect("equal")
        ax2.set_title("seen from the pole, equal-area projection", fontsize=9)
    fig.suptitle(args.title + f"\ncharge-axis tips (sin Phi cos theta, sin Phi sin theta, cos Phi); "
                 f"Phi = {args.xlabel}, theta = {args.ylabel}", fontsize=10)
    return fig


def surface(plt, args, cols):
    pts = read_columns(args.points)[1] if args.points else None
    fig, ax = plt.subplots(figsize=(7.0, 5.4))
    if "y" in cols:
        xs = sorted(set(cols["x"]))
        ys = sorted(set(cols["y"]))
        grid = {(x, y): v for x, y, v in zip(cols["x"], cols["y"], cols["value"])}
        z = [[grid[(x, y)] for x in xs] for y in ys]
        cs = ax.contourf(xs, ys, z, levels=20, cmap="viridis")
        fig.colorbar(cs, ax=ax, label=args.zlabel)
        if pts:
            ax.scatter(pts["x"], pts["y"], c="white", edgecolors="black", s=18, clip_on=False, zorder=3)
        ax.set_ylabel(args.ylabel)
    else:
        ax.plot(cols["x"], cols["value"], label="metamodel")
        if pts:
            ax.plot(pts["x"], pts["value"], "o", label="designs")
        ax.legend()
        ax.set_ylabel(args.zlabel)
        ax.grid(True, alpha=0.3)
    ax.set_xlabel(args.xlabel)
    ax.set_title(args.title, fontsize=10)
    return fig


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mode", required=True, choices=["designs", "sphere", "surface"])
    p.add_argument("--csv", required=True)
    p.add_argument("--png", required=True)
    p.add_argument("--points", default="")
    p.add_argument("--labels", default="")
    p.add_argument("--title", default="")
    p.add_argument("--xlabel", default="")
    p.add_argument("--ylabel", default="")
    p.add_argument("--zlabel", default="")
    args = p.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"matplotlib is not available for {sys.executable}: {e}", file=sys.stderr)
        return 3
    try:
        cols = read_columns(args.csv)[1]
        fig = {"designs": designs, "sphere": sphere, "surface": surface}[args.mode](plt, args, cols)
    except (OSError, ValueError, KeyError) as e:
        print(f"study_plot.py: {e}", file=sys.stderr)
        return 2
    fig.tight_layout()
    try:
        save_figure(fig, args.png, dpi=110)
    except OSError as e:
        print(f"study_plot.py: cannot write {args.png}: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
