#!/usr/bin/python3
"""Radial analysis of a 3D Sedov-Taylor snapshot (blastsph VTU output).

    /usr/bin/python3 tools/sedov_profile.py SNAPSHOT.vtu --dx DX [--time T]
        [--energy E] [--rho0 RHO0] [--gamma G] [--ball RADIUS] [--h-factor F]
        [--csv OUT.csv] [--png OUT.png] [--quiet]

For runs of cases/sedov/case.toml that did not go through the verification
test (e.g. the ~1e6-particle bench resolution, --scale 1.25: DX = 0.008,
last snapshot at t = 0.1). It computes what tests/verification/test_sedov.cpp
computes, with the same definitions:

- R_fit: the exact profile convolved in r with a Gaussian of width sigma,
  fitted to the particle densities (volume-weighted least squares, weights
  V = m/rho) over r < ball - 2 h0 in (R, sigma) - the asserted estimator;
- R_half: outer half-height radius, where the binned mean density (bins of
  width DX) falls through (rho0 + peak)/2 outside the peak bin;
- R_peak: centre of the peak bin;
- R_mom: momentum centroid sum(m v_r r)/sum(m v_r) over c_mom, the same
  ratio of the exact solution (c_mom = 0.94260 for gamma = 1.4);
- peak: the largest bin mean density (bins of DX, and bins of DX/4 with at
  least 100 particles - the estimator the octant test asserts);
  rho_max: the largest particle density;
- L1: sum |rho - rho_exact(r)| V / sum V over r < 1.1 R (and r < R).

The exact solution is the standard case of Kamm & Timmes (LA-UR-07-2849,
2007), omega = 0, j = 3, in closed parametric form; xi0 follows from the
energy integral (1.03278 for gamma = 1.4, as theory/sedov.hpp).
The fit here uses plain numpy on the binned moments and may differ from the
test's grid search by a fraction of a step (0.05 % of R).
"""
import argparse
import math
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
from atomic_out import atomic_open, save_figure


def read_vtu(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    out = {"x": vtk_to_numpy(g.GetPoints().GetData())}
    pd = g.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        out[pd.GetArrayName(k)] = vtk_to_numpy(pd.GetArray(k))
    return out


class Sedov3D:
    """Kamm & Timmes standard case, j = 3, omega = 0: rho(r), u(r) for R = 1."""

    def __init__(self, g):
        j = 3.0
        self.g = g
        a = (j + 2) * (g + 1) / 4
        b = (g + 1) / (g - 1)
        c = (j + 2) * g / 2
        d = (j + 2) * (g + 1) / ((j + 2) * (g + 1) - 2 * (2 + j * (g - 1)))
        e = (2 + j * (g - 1)) / 2
        a0 = 2 / (j + 2)
        a2 = -(g - 1) / (2 * (g - 1) + j)
        a1 = (j + 2) * g / (2 + j * (g - 1)) * (2 * (j * (2 - g)) / (g * (j + 2) ** 2) - a2)
        a3 = j / (2 * (g - 1) + j)
        a4 = (j + 2) * j / (j * (2 - g)) * a1
        a5 = (-2 * j) / (j * (2 - g))
        v0, v2 = 2 / ((j + 2) * g), 4 / ((j + 2) * (g + 1))
        s = np.linspace(0.0, 1.0, 200001)[1:]
        v = v0 + (v2 - v0) * s ** 4
        x1, x2, x3, x4 = a * v, b * (c * v - 1), d * (1 - e * v), b * (1 - c * v / g)
        lam = x1 ** -a0 * x2 ** -a2 * x3 ** -a1
        G = x2 ** a3 * x3 ** a4 * x4 ** a5
        f = x1 * lam
        h = x1 ** (a0 * j) * x3 ** (a4 - 2 * a1) * x4 ** (1 + a5)
        o = np.argsort(lam)
        self.lam = np.concatenate([[0.0], lam[o]])
        self.G = np.concatenate([[0.0], G[o]])
        self.f = np.concatenate([[0.0], f[o]])
        self.h = np.concatenate([[h[o][0]], h[o]])  # p/p2 (finite at the centre)
        # energy integral (R = 1, t = 1, rho0 = 1): alpha = E t^2 / (rho0 R^5)
        Rd = 0.4
        u2, rho2, p2 = 2 / (g + 1) * Rd, (g + 1) / (g - 1), 2 / (g + 1) * Rd ** 2
        hh = self.h
        kin = np.trapz(0.5 * rho2 * self.G * (u2 * self.f) ** 2 * 4 * np.pi * self.lam ** 2, self.lam)
        th = np.trapz(p2 * hh / (g - 1) * 4 * np.pi * self.lam ** 2, self.lam)
        self.alpha = kin + th
        self.kinetic_fraction = kin / (kin + th)
        self.xi0 = self.alpha ** -0.2
        m = self.G * self.f * self.lam ** 2
        self.c_mom = np.trapz(m * self.lam, self.lam) / np.trapz(m, self.lam)

    def rho(self, r, R, rho0):
        lam = np.abs(np.asarray(r, dtype=float)) / R
        out = rho0 * (self.g + 1) / (self.g - 1) * np.interp(lam, self.lam, self.G)
        return np.where(lam > 1.0, rho0, out)


def fit_shock(r, rho, vol, sol, R0, dx, rho0, r_max):
    """Grid search as in test_sedov.cpp: fine bins dx/10, exact profile cell
    averages (4 sub-samples) convolved with a Gaussian of width sigma."""
    d = dx / 10.0
    n = int(math.ceil(r_max / d))
    sel = r < r_max
    k = (r[sel] / d).astype(int)
    s0 = np.bincount(k, weights=vol[sel], minlength=n)[:n]
    s1 = np.bincount(k, weights=vol[sel] * rho[sel], minlength=n)[:n]
    s2 = np.bincount(k, weights=vol[sel] * rho[sel] ** 2, minlength=n)[:n]
    pad = int(math.ceil(4.0 * 3.2 * dx / d))
    cc = (np.arange(-pad, n + pad) + 0.5) * d
    sub = (np.arange(4) - 1.5) * 0.25 * d

    def cells(R):
        return np.mean([sol.rho(cc + q, R, rho0) for q in sub], axis=0)

    def resid(c, sigma):
        half = min(pad, int(math.ceil(4.0 * sigma / d)))
        z = np.arange(-half, half + 1) * d / sigma
        w = np.exp(-0.5 * z * z)
        w /= w.sum()
        m = np.convolve(c, w[::-1], mode="valid")[pad - half: pad - half + n]
        return float(np.sum(s2 - 2 * m * s1 + m * m * s0))

    best = (math.inf, 0.0, 0.0)

    def scan(Rs, ss):
        nonlocal best
        for R in Rs:
            c = cells(R)
            for s in ss:
                s = max(s, 0.05 * dx)
                f = resid(c, s)
                if f < best[0]:
                    best = (f, R, s)

    scan(np.linspace(0.8 * R0, 1.2 * R0, 81), np.linspace(0.1 * dx, 3.0 * dx, 30))
    _, Rc, sc = best
    scan(np.linspace(Rc - 0.005 * R0, Rc + 0.005 * R0, 21), np.linspace(sc - 0.1 * dx, sc + 0.1 * dx, 21))
    return best[1], best[2]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vtu")
    ap.add_argument("--dx", type=float, required=True, help="initial lattice spacing (0.01/scale)")
    ap.add_argument("--time", type=float, default=0.1)
    ap.add_argument("--energy", type=float, default=1.0)
    ap.add_argument("--rho0", type=float, default=1.0)
    ap.add_argument("--gamma", type=float, default=1.4)
    ap.add_argument("--ball", type=float, default=0.55, help="radius of the gas ball")
    ap.add_argument("--h-factor", type=float, default=1.3)
    ap.add_argument("--csv")
    ap.add_argument("--png")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args()

    d = read_vtu(a.vtu)
    act = d["active"] > 0 if "active" in d else np.ones(len(d["x"]), bool)
    x, rho, m = d["x"][act], d["density"][act], d["mass"][act]
    v = d["velocity"][act]
    r = np.linalg.norm(x, axis=1)
    vol = m / rho
    sol = Sedov3D(a.gamma)
    R = sol.xi0 * (a.energy * a.time ** 2 / a.rho0) ** 0.2
    r_max = a.ball - 2.0 * a.h_factor * a.dx

    nb = int(r_max / a.dx)  # whole bins only
    sel = r < r_max
    idx = (r[sel] / a.dx).astype(int)
    cnt = np.bincount(idx, minlength=nb)[:nb]
    sm = np.bincount(idx, weights=rho[sel], minlength=nb)[:nb]
    rb = np.where(cnt > 0, sm / np.maximum(cnt, 1), 0.0)
    rc = (np.arange(nb) + 0.5) * a.dx
    k = int(np.argmax(rb))
    level = 0.5 * (a.rho0 + rb[k])
    r_half = float("nan")
    for i in range(k, nb - 1):
        if rb[i] >= level > rb[i + 1]:
            r_half = (i + 0.5 + (rb[i] - level) / (rb[i] - rb[i + 1])) * a.dx
            break
    rr = np.maximum(r, 1e-300)
    vr = np.sum(x * v, axis=1) / rr
    r_mom = float(np.sum(m * vr * r) / np.sum(m * vr)) / sol.c_mom
    ex = sol.rho(r, R, a.rho0)
    s1, s2 = r < 1.1 * R, r < R
    l1 = float(np.sum(np.abs(rho - ex)[s1] * vol[s1]) / np.sum(vol[s1]))
    l1_in = float(np.sum(np.abs(rho - ex)[s2] * vol[s2]) / np.sum(vol[s2]))
    R_fit, sigma = fit_shock(r, rho, vol, sol, R, a.dx, a.rho0, r_max)
    rho2 = a.rho0 * (a.gamma + 1) / (a.gamma - 1)
    ke = 0.5 * np.sum(m * np.sum(v * v, axis=1))
    ie = np.sum(m * d["internal_energy"][act]) if "internal_energy" in d else float("nan")

    def pc(q):
        return f"{100 * (q / R - 1):+.2f} %"

    print(f"{a.vtu}: {len(r)} active particles, t = {a.time}, R_exact = {R:.5f}")
    print(f"  R_fit  {R_fit:.4f} ({pc(R_fit)}), sigma = {sigma / a.dx:.2f} dx")
    print(f"  R_half {r_half:.4f} ({pc(r_half)}), R_peak {rc[k]:.4f} ({pc(rc[k])}), R_mom {r_mom:.4f} ({pc(r_mom)})")
    q = a.dx / 4.0
    iq = (r[sel] / q).astype(int)
    cq = np.bincount(iq)
    sq = np.bincount(iq, weights=rho[sel])
    mq = np.where(cq >= 100, sq / np.maximum(cq, 1), 0.0)
    print(f"  peak (bins of dx) {rb[k]:.3f} = {100 * rb[k] / rho2:.1f} % of {rho2:.1f}; bins of dx/4 {mq.max():.3f} "
          f"= {100 * mq.max() / rho2:.1f} %; largest particle density {rho.max():.3f}")
    print(f"  L1 density {l1:.4f} (r < 1.1 R), {l1_in:.4f} (r < R)")
    print(f"  kinetic fraction {ke / (ke + ie):.3f} (exact {sol.kinetic_fraction:.3f})")
    exb = sol.rho(rc, R, a.rho0)
    if not a.quiet:
        for i in range(nb):
            if 0.7 * R < rc[i] < 1.15 * R:
                print(f"  r={rc[i]:.4f} n={cnt[i]:6d} rho_bin={rb[i]:.4f} rho_exact={exb[i]:.4f}")
    if a.csv:
        with atomic_open(a.csv, "w") as f:
            np.savetxt(f, np.column_stack([rc, cnt, rb, exb]), delimiter=",",
                       header="r,count,rho_bin,rho_exact", comments="")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(r, rho, ",", alpha=0.3, label="particles")
        ax.plot(rc, rb, "o-", ms=3, label=f"bin mean (width {a.dx:g})")
        rr = np.linspace(0, a.ball, 2000)
        ax.plot(rr, sol.rho(rr, R, a.rho0), "k-", label="exact")
        ax.axvline(R, color="k", ls=":")
        ax.set_xlabel("r [m]")
        ax.set_ylabel("density [kg/m^3]")
        ax.legend()
        fig.tight_layout()
        save_figure(fig, a.png, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
