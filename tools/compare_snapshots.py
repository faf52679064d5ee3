#!/usr/bin/env python3
"""Compare two particle snapshots (.vtu or .pvtu) particle by particle, matched
by id: a one-rank run against an MPI run of the same deck (docs/parallel.md).

  compare_snapshots.py A B [--fields density,velocity,...] [--tol 1e-10]

Prints, per field, the largest |a - b| / max(|a|, floor) over the particles
for scalars (floor: 1e-9 of the field's largest magnitude, so values that
cross zero do not divide by zero) and |a - b| / max |a| for vectors, and whether the particle count and the total mass agree
exactly. Exit status 0 when the count and the mass are exact and every field
is within --tol, 1 otherwise."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_read import read_vtu  # noqa: E402


def by_id(path):
    pts, arr = read_vtu(path)
    order = np.argsort(arr["id"], kind="stable")
    out = {k: v[order] for k, v in arr.items()}
    out["position"] = pts[order]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--fields", default="density,position,velocity,internal_energy,h")
    ap.add_argument("--tol", type=float, default=1e-10)
    o = ap.parse_args()
    A, B = by_id(o.a), by_id(o.b)
    ok = True
    na, nb = len(A["id"]), len(B["id"])
    same_ids = na == nb and np.array_equal(A["id"], B["id"])
    print(f"particles: {na} / {nb}, same ids: {same_ids}")
    if not same_ids:
        return 1
    if "mass" in A and "mass" in B:
        ma, mb = float(np.sum(A["mass"])), float(np.sum(B["mass"]))
        exact = np.array_equal(np.sort(A["mass"]), np.sort(B["mass"]))
        print(f"total mass: {ma:.17g} / {mb:.17g}, per-particle masses identical: {exact}")
        ok = ok and exact
    act = (A["active"] == 1) & (B["active"] == 1)
    if not np.array_equal(A["active"], B["active"]):
        print(f"active flags differ at {int(np.sum(A['active'] != B['active']))} particles")
        ok = False
    for f in o.fields.split(","):
        if f not in A or f not in B:
            print(f"{f}: not in both snapshots")
            ok = False
            continue
        a, b = A[f][act].astype(float), B[f][act].astype(float)
        if a.ndim == 1:
            a, b = a[:, None], b[:, None]
        scale = max(float(np.max(np.abs(a))) if a.size else 0.0, 1e-300)
        # vectors against their largest magnitude (a velocity at rest is
        # rounding noise), scalars particle by particle
        den = scale if a.shape[1] > 1 else np.maximum(np.abs(a), 1e-9 * scale)
        rel = float(np.max(np.abs(a - b) / den)) if a.size else 0.0
        good = rel <= o.tol
        ok = ok and good
        print(f"{f}: max relative difference {rel:.3e} ({'within' if good else 'ABOVE'} {o.tol:g})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
