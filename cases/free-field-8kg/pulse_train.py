#!/usr/bin/python3
"""Reads a run of train-2m.toml (or of case.toml) for the pulse-train study of
docs/theory/underwater.md ("The pulse train of the free-field record").

    /usr/bin/python3 cases/free-field-8kg/pulse_train.py RUN_DIR [GAUGE ...]
        [--products] [--every N]

Per gauge (default: every gauge but `tnt0`): the pulses of the record, i.e.
the first maximum and every later local maximum that rises to more than
twice (and by more than 5 % of the peak) above the minimum before it and is
followed by a fall below half of itself; their times, heights and spacing.

--products: per snapshot (every N-th), the TNT rings' state: the radius of
the outermost ring, pressure and density of the ring nearest the centre and
the mean of the five outermost, the products' median pressure and sound
speed, and the kernel volume sum S_i = sum_j A_j W(|x_i - x_j|, h_i) over
all rings (A_j = m_j / (2 pi r_j rho_j) the meridian area, the 2-D cubic
spline, the rings mirrored across the axis; S = 1 where the densities
describe the particle distribution), with the ratio of the TNT's
continuity volume sum m/rho to the volume of revolution of the convex hull
of its rings (a lower bound of the bubble's volume)."""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from vtu_read import read_vtu  # noqa: E402


def pulses(t, p):
    """(time, height) of the pulses of record p(t), see the module text."""
    i0 = int(np.argmax(p))
    P = p[i0]
    out = [(t[i0], P)]
    low, rising, best = P, False, (P, i0)
    for k in range(i0 + 1, len(p)):
        if not rising:
            low = min(low, p[k])
            if p[k] > max(2.0 * low, low + 0.05 * P):
                rising, best = True, (p[k], k)
        else:
            if p[k] > best[0]:
                best = (p[k], k)
            if p[k] < 0.5 * best[0]:
                out.append((t[best[1]], best[0]))
                rising, low = False, p[k]
    return out


def w2(q, h):
    s = 10.0 / (7.0 * math.pi) / h**2
    return s * np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))


def hull_volume(x):
    """Volume of revolution of the convex hull of meridian points x (r, z)."""
    from matplotlib.path import Path
    from scipy.spatial import ConvexHull
    X = np.concatenate([x, x * [-1.0, 1.0]])
    path = Path(X[ConvexHull(X).vertices])
    rr = np.linspace(0.0, X[:, 0].max(), 400)
    zz = np.linspace(X[:, 1].min(), X[:, 1].max(), 400)
    R, Z = np.meshgrid(rr, zz)
    inside = path.contains_points(np.c_[R.ravel(), Z.ravel()]).reshape(R.shape)
    return 2.0 * math.pi * np.sum(R * inside) * (rr[1] - rr[0]) * (zz[1] - zz[0])


def products(run, every):
    from scipy.spatial import cKDTree
    times = {}
    for ds in ET.parse(os.path.join(run, "particles.pvd")).getroot().iter("DataSet"):
        times[os.path.basename(ds.get("file"))] = float(ds.get("timestep"))
    print("t[ms] R_out[m] | centre p[MPa] rho S | wall(5) p[MPa] rho S | TNT S min/median/max, p_med[MPa], c_med[m/s] | V_cont/V_hull")
    for f in sorted(glob.glob(os.path.join(run, "particles", "*.vtu")))[::every]:
        P3, a = read_vtu(f)
        x = P3[:, :2]
        act = a["active"].astype(bool)
        tnt = np.where((a["material"].astype(int) == a["material"].max()) & act)[0]
        A = a["mass"] / (2.0 * math.pi * np.maximum(x[:, 0], 1e-9) * a["density"])
        X = np.concatenate([x[act], x[act] * [-1.0, 1.0]])
        AX = np.concatenate([A[act], A[act]])
        tree = cKDTree(X)
        S = np.empty(len(tnt))
        for k, i in enumerate(tnt):
            nb = tree.query_ball_point(x[i], 2.0 * a["h"][i])
            S[k] = np.sum(AX[nb] * w2(np.linalg.norm(X[nb] - x[i], axis=1) / a["h"][i], a["h"][i]))
        rad = np.linalg.norm(x[tnt], axis=1)
        c, w = int(np.argmin(rad)), np.argsort(rad)[-5:]
        p, rho = a["pressure"][tnt] / 1e6, a["density"][tnt]
        vol = np.sum(a["mass"][tnt] / rho)
        print(f"{times.get(os.path.basename(f), float('nan')) * 1e3:6.3f} {rad.max():.3f} | {p[c]:8.2f} {rho[c]:7.1f} {S[c]:4.2f} | "
              f"{p[w].mean():8.2f} {rho[w].mean():7.1f} {S[w].mean():4.2f} | {S.min():4.2f} {np.median(S):4.2f} {S.max():4.2f} "
              f"{np.median(p):7.2f} {np.median(a['sound_speed'][tnt]) if 'sound_speed' in a else float('nan'):6.0f} | "
              f"{vol / hull_volume(x[tnt]):4.2f}")


def main():
    args = sys.argv[1:]
    if not args:
        sys.exit(__doc__)
    run = args.pop(0)
    every = 1
    if "--every" in args:
        k = args.index("--every")
        every = int(args[k + 1])
        del args[k:k + 2]
    want_products = "--products" in args
    names = [g for g in args if g != "--products"]
    d = np.genfromtxt(os.path.join(run, "gauges.csv"), delimiter=",", names=True)
    for g in names or [n for n in d.dtype.names[1:] if n != "tnt0"]:
        pl = pulses(d["time"], d[g] / 1e6)
        dts = np.diff([q[0] for q in pl]) * 1e3
        print(f"{g}: peak {pl[0][1]:.1f} MPa at {pl[0][0] * 1e3:.3f} ms; pulses [ms:MPa] "
              + " ".join(f"{a * 1e3:.3f}:{b:.0f}" for a, b in pl[:8])
              + "; spacing [ms] " + " ".join(f"{q:.3f}" for q in dts[:7]))
    if want_products:
        products(run, every)


if __name__ == "__main__":
    main()
