#!/usr/bin/python3
"""Compares the detonation front position of two runs (front.csv of each,
driver/front_recorder.hpp) at given times, e.g. the RZ and the 3D octant
model of cases/sphere-1kg at equal dx (issue 4: within 2 %).

    /usr/bin/python3 tools/front_compare.py RUN_A RUN_B [--times T1,T2,...]
        [--csv OUT.csv] [--png OUT.png] [--labels A,B]

The front position at time t is interpolated linearly between the rows at
which the recorded front first reaches a new largest position (the
first-arrival record x(t)). The recorded front is the position of the
highest-pressure burning particle, which on a lattice advances in steps of
about dx: in RZ the peak sits on one row, so it holds a value for dx/D =
0.14 us at dx = 1 mm and then jumps by exactly dx. Interpolating every row
of such a staircase lags by up to dx between models that agree at every
jump; the first-arrival record does not. Prints a table (t, position A,
position B, B/A - 1) and the largest relative difference; exit status 1 if
a time lies outside either record.
"""
import argparse
import csv
import math
import os
import sys
from atomic_out import atomic_open, save_figure


def read_front(run):
    """First-arrival record: (t, x) where x exceeds every earlier position."""
    ts, xs = [], []
    with open(os.path.join(run, "front.csv"), encoding="utf-8") as f:
        for row in csv.DictReader(f):
            t, x = float(row["time"]), float(row["front_position"])
            if math.isfinite(x) and (not xs or x > xs[-1]):
                ts.append(t)
                xs.append(x)
    return ts, xs


def at(ts, xs, t):
    if not ts or t < ts[0] or t > ts[-1]:
        return math.nan
    for k in range(1, len(ts)):
        if ts[k] >= t:
            w = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
            return xs[k - 1] + w * (xs[k] - xs[k - 1])
    return xs[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_a")
    ap.add_argument("run_b")
    ap.add_argument("--times", default="2e-6,4e-6,6e-6,7e-6")
    ap.add_argument("--labels", default="A,B")
    ap.add_argument("--csv")
    ap.add_argument("--png")
    a = ap.parse_args()
    la, lb = a.labels.split(",")
    fa, fb = read_front(a.run_a), read_front(a.run_b)
    times = [float(t) for t in a.times.split(",")]
    rows, worst, bad = [], 0.0, False
    print(f"{'t [us]':>8} {la + ' [mm]':>12} {lb + ' [mm]':>12} {lb + '/' + la + ' - 1':>12}")
    for t in times:
        xa, xb = at(*fa, t), at(*fb, t)
        d = xb / xa - 1.0 if xa > 0 else math.nan
        bad |= not math.isfinite(d)
        if math.isfinite(d):
            worst = max(worst, abs(d))
        rows.append((t, xa, xb, d))
        print(f"{t * 1e6:8.3f} {xa * 1e3:12.3f} {xb * 1e3:12.3f} {100 * d:+11.2f} %")
    print(f"largest |{lb}/{la} - 1| = {100 * worst:.2f} % (first-arrival records)")
    if a.csv:
        with atomic_open(a.csv, "w", encoding="utf-8") as f:
            f.write(f"time_s,{la}_front_m,{lb}_front_m,rel_diff\n")
            for t, xa, xb, d in rows:
                f.write(f"{t:.6e},{xa:.6e},{xb:.6e},{d:.6e}\n")
    if a.png:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            fig, ax = plt.subplots(figsize=(6, 4))
            for (ts, xs), lab in ((fa, la), (fb, lb)):
                ax.plot([t * 1e6 for t in ts], [x * 1e3 for x in xs], label=lab)
            ax.set_xlabel("t [us]")
            ax.set_ylabel("front position [mm]")
            ax.grid(True, alpha=0.3)
            ax.legend()
            fig.tight_layout()
            save_figure(fig, a.png, dpi=100)
        except ImportError as e:
            print(f"warning: no plot ({e})")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
