"""Peak pressure and fixed-window impulse on gauge arcs, relative to a
reference run (cases/charge-shape, cases/detonation-mode).

Each run folder OUT/<run> holds gauges.csv (and gauge_summary.csv) of a deck
with [[gauge_arcs]] named R<k>_theta (docs/deck.md 17): gauges
R<k>_theta<deg> at R = k r on an arc about the charge centre, theta = 0 at
the lower end of the axis. For every gauge:

- arrival t_a: the first time the overpressure reaches 10 % of its peak,
  interpolated between steps (the `arrival_time` of gauge_summary.csv,
  docs/deck.md 17, computed here from gauges.csv so that a run stopped after
  every window closed can be read; checked against gauge_summary.csv where
  the run finished);
- peak pressure: the largest p - p_ambient within one Cole decay constant
  theta_C of the arrival (the shock's peak; a later, higher pressure, as
  where the products reach a gauge near the axis, is reported separately as
  record_max_Pa), the arrival then taken again at 10 % of that peak;
- impulse: the integral of max(p - p_ambient, 0) dt from t_a to t_a + T
  (trapezoidal over the steps, p interpolated linearly at t_a + T). The window
  T(R) = F theta_C(W, R) is the same for every run at a radius, with
  theta_C = 92.5e-6 s W^(1/3) (W^(1/3)/R)^(-0.22) (Cole 1948, the law
  theta_alt of `blastsph cole`, src/blastsph/theory/cole.hpp), F = --window
  (default 5) and W the reference run's explosive mass (final `released` of
  its energy.csv times rho0/E0 of its summary.json: the lattice mass).
  gauge_summary.csv's own `impulse` runs over the whole positive phase up
  to t_end and is not comparable between runs.

Relative values are p/p0 - 1 and I/I0 - 1, with p0, I0 the reference run's
value at the same radius and the same angle (--ref-mode angle, default) or
the mean over its arc (--ref-mode mean).

Writes, with P = --prefix and D = --date:
  OUT/P_D.csv               one row per run, radius and angle
  OUT/P_R<k>_D.png          per radius: polar plots of p/p0 - 1 and I/I0 - 1
  OUT/P_pt_D.csv/.png       with --history: p(t) of the runs at R = k r,
                            --history-theta angles, one plot (CSV on a
                            1 us grid)
and prints a Markdown table of the angles --table-theta at --table-radius.

Usage: gauge_arcs.py OUT --ref RUN --runs RUN [RUN ...] [--labels L ...]
       [--prefix P] [--date D] [--window F] [--ref-mode angle|mean]
       [--table-radius K] [--table-theta DEG ...]
       [--history K] [--history-theta DEG ...] [--history-runs RUN ...]
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import numpy as np
from atomic_out import atomic_open, save_figure

GAUGE = re.compile(r"^R([0-9.]+)_theta([0-9.]+)$")
COLE_THETA_K = 92.5e-6   # s / kg^(1/3), Cole (1948) via blastsph cole (theta_alt)
COLE_THETA_ALPHA = -0.22


def cole_theta(W, R):
    w3 = W ** (1.0 / 3.0)
    return COLE_THETA_K * w3 * (w3 / R) ** COLE_THETA_ALPHA


def read_run(folder):
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    finished = summary.get("status") == "finished"
    if not finished:
        print(f"warning: {folder}: status is {summary.get('status')!r}, not 'finished': "
              "using gauges.csv as far as it goes")
    data = np.genfromtxt(os.path.join(folder, "gauges.csv"), delimiter=",", names=True,
                         deletechars="", invalid_raise=False)
    t = np.asarray(data["time"], dtype=float)
    ok = np.isfinite(t)
    for name in data.dtype.names:
        ok &= np.isfinite(np.asarray(data[name], dtype=float))
    t = t[ok]
    pos = {}
    for name in data.dtype.names:
        m = GAUGE.match(name)
        if m:
            pos[(float(m.group(1)), float(m.group(2)))] = name
    p = {key: np.asarray(data[name], dtype=float)[ok] for key, name in pos.items()}
    # p_ambient = 0 in these decks; the record's first value is the ambient
    p_amb = {key: float(v[0]) for key, v in p.items()}
    # arrival: first time the overpressure reaches 10 % of its peak, linear
    # between the two steps (the definition of gauge_summary.csv, docs/deck.md
    # 17), so that a run stopped after the windows closed can be read too
    arrival = {}
    for key, v in p.items():
        dp = v - p_amb[key]
        arrival[key] = first_crossing(t, dp, 0.1 * np.max(dp))
    gs = os.path.join(folder, "gauge_summary.csv")
    if finished and os.path.exists(gs):
        with open(gs, encoding="utf-8") as f:
            worst = max(abs(float(r["arrival_time"]) - arrival[(float(GAUGE.match(r["gauge"]).group(1)),
                                                               float(GAUGE.match(r["gauge"]).group(2)))])
                        for r in csv.DictReader(f) if GAUGE.match(r["gauge"]))
        if worst > 1e-6:
            print(f"note: {folder}: arrivals differ from gauge_summary.csv arrival_time by up to {1e6 * worst:.2f} us")
    mass = None
    expl = summary.get("explosive")
    if expl:
        with open(os.path.join(folder, "energy.csv"), encoding="utf-8") as f:
            released = max(float(r["released"]) for r in csv.DictReader(f))
        mass = released * expl["rho0"] / expl["E0"]
    return {"t": t, "p": p, "arrival": arrival, "p_amb": p_amb, "mass": mass,
            "t_end": float(t[-1]), "wall": summary.get("wall_seconds"),
            "particles": summary.get("particles"), "steps": summary.get("steps")}


def first_crossing(t, dp, lvl):
    """first time dp reaches lvl, linear between the two steps"""
    i = int(np.argmax(dp >= lvl))
    return float(t[i] if i == 0 else
                 t[i - 1] + (lvl - dp[i - 1]) / (dp[i] - dp[i - 1]) * (t[i] - t[i - 1]))


def window_impulse(t, p, t0, t1):
    """integral of max(p, 0) from t0 to t1, trapezoidal, linear at the ends"""
    q = np.maximum(p, 0.0)
    inside = (t > t0) & (t < t1)
    tt = np.concatenate(([t0], t[inside], [t1]))
    qq = np.concatenate(([np.interp(t0, t, q)], q[inside], [np.interp(t1, t, q)]))
    return float(np.sum(0.5 * (qq[1:] + qq[:-1]) * np.diff(tt)))


def analyse(run, radius_m, W, factor):
    res = {}
    for key, p in run["p"].items():
        k, theta = key
        R = radius_m[k]
        T = factor * cole_theta(W, R)
        t = run["t"]
        dp = p - run["p_amb"][key]
        # the shock's peak: the largest overpressure within one Cole decay
        # constant of the arrival (a later, higher pressure, e.g. the
        # products reaching a gauge near the axis, is not the shock); the
        # arrival is then taken again at 10 % of that peak
        th_c = cole_theta(W, R)
        ta = run["arrival"][key]
        for _ in range(2):
            near = (t >= ta) & (t <= ta + th_c)
            peak = float(np.max(dp[near])) if near.any() else float(np.max(dp))
            ta = first_crossing(t, dp, 0.1 * peak)
        near = (t >= ta) & (t <= ta + th_c)
        peak = float(np.max(dp[near])) if near.any() else peak
        t_peak = float(t[near][np.argmax(dp[near])]) if near.any() else ta
        t1 = ta + T
        # first time after the peak at which the pressure is down to 0.5 % of
        # it: the relief from the free surface (or a cavitated gauge)
        after = (t > t_peak) & (dp <= 0.005 * peak)
        zero = float(t[np.argmax(after)]) if after.any() else math.inf
        res[key] = {"R": R, "arrival": ta, "window": T, "peak": peak, "zero": zero,
                    "peak_time": t_peak, "record_max": float(np.max(dp)),
                    "impulse": window_impulse(t, dp, ta, t1), "complete": t1 <= run["t_end"]}
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--ref", required=True)
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--labels", nargs="+")
    ap.add_argument("--prefix", default="gauge_arcs")
    ap.add_argument("--date", default="2026-12-15")
    ap.add_argument("--window", type=float, default=5.0)
    ap.add_argument("--ref-mode", choices=("angle", "mean"), default="angle")
    ap.add_argument("--r-charge", type=float, default=0.085,
                    help="length unit of the gauge names R<k> [m] (the sphere's radius)")
    ap.add_argument("--table-radius", type=float, default=6.47)
    ap.add_argument("--table-theta", type=float, nargs="+", default=[0.0, 90.0, 180.0])
    ap.add_argument("--history", type=float)
    ap.add_argument("--history-theta", type=float, nargs="+", default=[0.0, 180.0])
    ap.add_argument("--history-runs", nargs="+")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    labels = dict(zip(a.runs, a.labels or a.runs))
    labels.setdefault(a.ref, a.ref)

    runs = {name: read_run(os.path.join(a.out, name)) for name in [a.ref] + a.runs}
    W = runs[a.ref]["mass"]
    if W is None:
        sys.exit("gauge_arcs.py: the reference run has no explosive (no mass for the window)")
    keys = sorted(runs[a.ref]["p"].keys())
    ks = sorted({k for k, _ in keys})
    # gauge radius in m: R<k> means k charge radii; the decks put R6.47 at 0.54995 m
    radius_m = {k: k * a.r_charge for k in ks}
    res = {name: analyse(run, radius_m, W, a.window) for name, run in runs.items()}

    print(f"reference {a.ref}: W = {W:.4f} kg; window T = {a.window:g} x theta_Cole(W, R): "
          + ", ".join(f"R/r = {k:g}: {1e6 * a.window * cole_theta(W, radius_m[k]):.1f} us" for k in ks))
    for name, r in res.items():
        late = [key for key, v in r.items() if not v["complete"]]
        if late:
            print(f"warning: {name}: {len(late)} gauges' window ends after t_end "
                  f"(first {late[0]}); their impulse is truncated")
        zeros = sorted((v["zero"] - v["arrival"] - v["window"], key) for key, v in r.items())
        early = [z for z in zeros if z[0] < 0]
        per_k = {}
        for z, key in zeros:
            per_k.setdefault(key[0], (z, key[1]))
        print(f"{name}: first zero of p (p <= 0.5 % of peak) after the window end, smallest margin per radius: "
              + ", ".join(f"R/r = {k:g}: {1e6 * z:.0f} us (theta {th:g})" for k, (z, th) in sorted(per_k.items()))
              + (f"; {len(early)} gauges reach zero inside their window: "
                 + " ".join(f"R{k[0]:g}/{k[1]:g}" for _, k in early) if early else ""))
    ref = res[a.ref]
    p0, I0 = {}, {}
    for k in ks:
        arc = [key for key in keys if key[0] == k]
        pm = np.mean([ref[key]["peak"] for key in arc])
        im = np.mean([ref[key]["impulse"] for key in arc])
        print(f"reference R/r = {k:g}: mean peak {pm / 1e6:.2f} MPa (spread {100 * (min(ref[x]['peak'] for x in arc) / pm - 1):+.2f} .. "
              f"{100 * (max(ref[x]['peak'] for x in arc) / pm - 1):+.2f} %), mean impulse {im:.1f} Pa s (spread "
              f"{100 * (min(ref[x]['impulse'] for x in arc) / im - 1):+.2f} .. {100 * (max(ref[x]['impulse'] for x in arc) / im - 1):+.2f} %)")
        for key in arc:
            p0[key] = ref[key]["peak"] if a.ref_mode == "angle" else pm
            I0[key] = ref[key]["impulse"] if a.ref_mode == "angle" else im

    csv_path = os.path.join(a.out, f"{a.prefix}_{a.date}.csv")
    with atomic_open(csv_path, "w", encoding="utf-8") as f:
        f.write("run,R_over_r,R_m,theta_deg,arrival_s,peak_Pa,window_s,impulse_Pa_s,"
                "ref_peak_Pa,ref_impulse_Pa_s,p_rel,I_rel,window_complete,first_zero_s,peak_time_s,record_max_Pa\n")
        for name in [a.ref] + a.runs:
            for key in keys:
                v = res[name][key]
                f.write(f"{name},{key[0]:g},{v['R']:.5f},{key[1]:g},{v['arrival']:.6e},{v['peak']:.6e},"
                        f"{v['window']:.6e},{v['impulse']:.6e},{p0[key]:.6e},{I0[key]:.6e},"
                        f"{v['peak'] / p0[key] - 1:.6e},{v['impulse'] / I0[key] - 1:.6e},{int(v['complete'])},"
                        f"{v['zero']:.6e},{v['peak_time']:.6e},{v['record_max']:.6e}\n")
    print(f"wrote {csv_path}")

    # Markdown table at one radius
    kt = min(ks, key=lambda k: abs(k - a.table_radius))
    print(f"\nR/r = {kt:g} (R = {radius_m[kt]:.3f} m), window T = {1e6 * a.window * cole_theta(W, radius_m[kt]):.1f} us:\n")
    print("| run | theta [deg] | peak [MPa] | p/p0 - 1 | impulse [Pa s] | I/I0 - 1 |")
    print("|---|---|---|---|---|---|")
    for name in [a.ref] + a.runs:
        for th in a.table_theta:
            v = res[name][(kt, th)]
            print(f"| {labels[name]} | {th:g} | {v['peak'] / 1e6:.1f} | {100 * (v['peak'] / p0[(kt, th)] - 1):+.1f} % "
                  f"| {v['impulse']:.0f} | {100 * (v['impulse'] / I0[(kt, th)] - 1):+.1f} % |")
    print()
    for name, run in runs.items():
        if run["wall"] is not None:
            print(f"{name}: {run['particles']} particles, {run['steps']} steps, wall {run['wall']:.0f} s")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"warning: no plots ({e})")
        return
    for k in ks:
        arc = [key for key in keys if key[0] == k]
        th = [math.radians(key[1]) for key in arc]
        fig = plt.figure(figsize=(10, 6.5))
        for i, (what, base, name_) in enumerate((("peak", p0, "p/p0 - 1"), ("impulse", I0, "I/I0 - 1"))):
            ax = fig.add_subplot(1, 2, i + 1, projection="polar")
            ax.set_theta_zero_location("S")  # theta = 0 at the lower end of the axis,
            ax.set_theta_direction(1)        # 90 deg to the right (+r): the meridian plane
            ax.set_thetamin(0)
            ax.set_thetamax(180)
            vals = []
            for j, name in enumerate(a.runs):
                # an impulse whose window the end of the run cuts is not drawn
                keep = [key for key in arc if what == "peak" or res[name][key]["complete"]]
                y = [100 * (res[name][key][what] / base[key] - 1) for key in keep]
                vals += y
                lab = labels[name] + ("" if len(keep) == len(arc) else
                                      f" ({len(arc) - len(keep)} impulses cut by the end of the run: not drawn)")
                ax.plot([math.radians(key[1]) for key in keep], y, "o-", ms=3, color=f"C{j}", label=lab)
            full = np.radians(np.arange(0, 181, 2))
            ax.plot(full, np.zeros_like(full), "k-", lw=0.8, label=f"{labels[a.ref]} (0)")
            lo, hi = min(vals + [0.0]), max(vals + [0.0])
            pad = 0.1 * max(hi - lo, 5.0)
            ax.set_rlim(lo - pad, hi + pad)
            ax.set_rlabel_position(180)
            ax.set_title(f"{name_} [%]", pad=12)
            if i == 1:
                handles, names = ax.get_legend_handles_labels()
        T = a.window * cole_theta(W, radius_m[k])
        fig.suptitle(f"{a.title.rstrip(': ')}\nR = {k:g} r = {radius_m[k]:.3f} m; reference: {labels[a.ref]} "
                     f"({'same angle' if a.ref_mode == 'angle' else 'arc mean'}); impulse over arrival + {1e6 * T:.0f} us"
                     "\ntheta = 0 at the lower end of the axis (the initiation end), 180 at the upper end",
                     fontsize=10)
        fig.legend(handles, names, loc="lower center", ncol=min(len(names), 4), fontsize=9)
        fig.tight_layout(rect=(0, 0.06, 1, 0.87))
        png = os.path.join(a.out, f"{a.prefix}_R{k:g}_{a.date}.png")
        save_figure(fig, png, dpi=100)
        plt.close(fig)
        print(f"wrote {png}")

    if a.history is not None:
        kh = min(ks, key=lambda k: abs(k - a.history))
        hr = a.history_runs or ([a.ref] + a.runs)
        base = os.path.join(a.out, f"{a.prefix}_pt_{a.date}")
        cols = [(name, th) for th in a.history_theta for name in hr]
        # on a uniform 1 us grid (linear between the steps), to the shortest run's end
        t = np.arange(0.0, min(runs[name]["t_end"] for name in hr) + 1e-12, 1e-6)
        with atomic_open(base + ".csv", "w", encoding="utf-8") as f:
            f.write("time_s," + ",".join(f"{name}_theta{th:g}_Pa" for name, th in cols) + "\n")
            series = [np.interp(t, runs[name]["t"], runs[name]["p"][(kh, th)]) for name, th in cols]
            for i in range(len(t)):
                f.write(f"{t[i]:.6e}," + ",".join(f"{s[i]:.6e}" for s in series) + "\n")
        fig, ax = plt.subplots(figsize=(9, 5.5))
        styles = ["-", "--", ":", "-."]
        for j, th in enumerate(a.history_theta):
            for i, name in enumerate(hr):
                run = runs[name]
                ax.plot(1e3 * run["t"], run["p"][(kh, th)] / 1e6, styles[i % 4], color=f"C{j}",
                        lw=1.2, label=f"{labels[name]}, theta = {th:g} deg")
        if a.ref not in hr:  # the reference, thin grey, at the first angle
            th0 = a.history_theta[0]
            ax.plot(1e3 * runs[a.ref]["t"], runs[a.ref]["p"][(kh, th0)] / 1e6, "-", color="0.5",
                    lw=0.8, label=f"{labels[a.ref]}, theta = {th0:g} deg (reference)")
        T = a.window * cole_theta(W, radius_m[kh])
        ta = min(res[name][(kh, th)]["arrival"] for name in hr for th in a.history_theta)
        tb = max(res[name][(kh, th)]["arrival"] for name in hr for th in a.history_theta)
        ax.set_xlim(1e3 * (ta - 0.05e-3), 1e3 * (tb + T + 0.05e-3))
        ax.set_xlabel("t [ms]")
        ax.set_ylabel("p [MPa]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(f"{a.title.rstrip(': ')}\npressure at R = {kh:g} r = {radius_m[kh]:.3f} m "
                     f"(impulse window {1e6 * T:.0f} us from each arrival)", fontsize=10)
        fig.tight_layout()
        save_figure(fig, base + ".png", dpi=100)
        plt.close(fig)
        print(f"wrote {base}.csv, {base}.png")


if __name__ == "__main__":
    main()
