#!/usr/bin/python3
"""Line plot of columns of a CSV file into a PNG (matplotlib, Agg backend).

Called by blastsph (src/blastsph/io/plot.cpp) and usable by hand:

    /usr/bin/python3 tools/plot_csv.py --csv energy.csv --png energy.png \
        --x time --y kinetic --y internal --title Energy --xlabel "t [s]" --ylabel "E [J]"

--polar draws a polar plot: x is an angle in degrees, y the radius.
Exit status: 0 written, 2 bad arguments or data, 3 matplotlib missing.
"""
import argparse
import csv
import math
import os
import sys


def read_columns(path):
    """Returns (header, columns) where columns maps a name to a list of floats."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    if not rows:
        raise ValueError(f"{path}: no header line")
    header = [h.strip() for h in rows[0]]
    columns = {h: [] for h in header}
    for lineno, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise ValueError(f"{path}: row {lineno} has {len(r)} fields, header has {len(header)}")
        for h, v in zip(header, r):
            columns[h].append(float(v))
    return header, columns


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--csv", required=True, help="input CSV file with a header line")
    p.add_argument("--png", required=True, help="output PNG file")
    p.add_argument("--x", required=True, help="column for the x axis (degrees with --polar)")
    p.add_argument("--y", action="append", required=True, help="column to plot (repeatable)")
    p.add_argument("--title", default="")
    p.add_argument("--xlabel", default="")
    p.add_argument("--ylabel", default="")
    p.add_argument("--logy", action="store_true", help="logarithmic y (radial) axis")
    p.add_argument("--polar", action="store_true", help="polar plot, x in degrees")
    args = p.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"matplotlib is not available for {sys.executable}: {e}", file=sys.stderr)
        return 3

    try:
        header, cols = read_columns(args.csv)
    except (OSError, ValueError) as e:
        print(f"plot_csv.py: {e}", file=sys.stderr)
        return 2
    for name in [args.x] + args.y:
        if name not in cols:
            print(f"plot_csv.py: column '{name}' not in {args.csv} (columns: {', '.join(header)})",
                  file=sys.stderr)
            return 2

    x = cols[args.x]
    if args.polar:
        fig = plt.figure(figsize=(6.4, 6.4))
        ax = fig.add_subplot(projection="polar")
        x = [math.radians(v) for v in x]
    else:
        fig, ax = plt.subplots(figsize=(8, 5))
    for name in args.y:
        ax.plot(x, cols[name], label=name, marker="." if len(x) < 50 else None)
    if args.logy:
        ax.set_yscale("log")
    if args.title:
        ax.set_title(args.title)
    if not args.polar:
        ax.set_xlabel(args.xlabel or args.x)
        ax.set_ylabel(args.ylabel)
        ax.grid(True, alpha=0.3)
    elif args.ylabel:
        fig.text(0.5, 0.01, f"radius: {args.ylabel}", ha="center", va="bottom")
    if len(args.y) > 1:
        ax.legend()
    fig.tight_layout()
    tmp = args.png + ".tmp.png"  # written under a temporary name, then renamed
    try:
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, args.png)
    except OSError as e:
        print(f"plot_csv.py: cannot write {args.png}: {e}", file=sys.stderr)
        if os.path.exists(tmp):
            os.remove(tmp)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
