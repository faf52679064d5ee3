"""How clean a sensor max-pressure map is (cases/sensor-75g/RESULTS.md,
"Pressure map"): for each run folder, over the cells whose p_max is above
10 % of the map's largest,
  rough_median, rough_p90: median and 90th percentile of
      |p_k - mean of its 8 neighbours| / p_k  (0 for a smooth map; a map of
      isolated single-particle spikes gives values near 1 and above);
  top_to_p99: the largest cell over the 99th percentile of all cells;
  mirror_worst: the largest |p - p mirrored| over the three mirrors of the
      square plate (x -> -x, y -> -y, x <-> y), over the peak cell (the
      symmetry check of issue 11; meaningful for Phi = 0 only).
With --against REF (a folder of the same orientation at another
resolution), also the correlation of the two maps over the cells above 10 %
in either.

  /usr/bin/python3 cases/sensor-75g/tools/map_roughness.py RUN [RUN ...] [--against REF ...]
"""
import csv
import sys

import numpy as np


def load(run):
    with open(f"{run}/sensor_maxp.csv") as f:
        rows = list(csv.DictReader(f))
    i = np.array([int(r["i"]) for r in rows])
    j = np.array([int(r["j"]) for r in rows])
    p = np.array([float(r["p_max"]) for r in rows])
    m = np.zeros((j.max() + 1, i.max() + 1))
    m[j, i] = np.maximum(p, 0.0)
    return m


def roughness(m):
    pad = np.pad(m, 1, mode="edge")
    nb = sum(pad[1 + dj:1 + dj + m.shape[0], 1 + di:1 + di + m.shape[1]]
             for dj in (-1, 0, 1) for di in (-1, 0, 1) if (di, dj) != (0, 0)) / 8.0
    sel = m > 0.1 * m.max()
    r = np.abs(m[sel] - nb[sel]) / m[sel]
    mirrors = [m[:, ::-1], m[::-1, :], m.T] if m.shape[0] == m.shape[1] else [m[:, ::-1], m[::-1, :]]
    worst = max(np.abs(m - q).max() for q in mirrors) / m.max()
    return np.median(r), np.percentile(r, 90), m.max() / np.percentile(m, 99), worst


def main(argv):
    runs, refs = [], []
    target = runs
    for a in argv:
        if a == "--against":
            target = refs
            continue
        target.append(a)
    print("| run | cells > 10 % | rough_median | rough_p90 | top_to_p99 | mirror_worst | max P [GPa] |" +
          (" corr with ref |" if refs else ""))
    print("|---|---:|---:|---:|---:|---:|---:|" + ("---:|" if refs else ""))
    for k, run in enumerate(runs):
        m = load(run)
        med, p90, top, worst = roughness(m)
        line = (f"| {run} | {int((m > 0.1 * m.max()).sum())} | {med:.3f} | {p90:.3f} | {top:.2f} | {worst:.3f} | "
                f"{m.max() / 1e9:.3f} |")
        if refs:
            r = load(refs[k])
            sel = (m > 0.1 * m.max()) | (r > 0.1 * r.max())
            line += f" {np.corrcoef(m[sel], r[sel])[0, 1]:.3f} |"
        print(line)


if __name__ == "__main__":
    main(sys.argv[1:])
