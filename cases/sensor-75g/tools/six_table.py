#!/usr/bin/python3
"""The RESULTS.md table of the six orientations (tools/six_orientations.sh):
    /usr/bin/python3 cases/sensor-75g/tools/six_table.py OUT
one row per wall model and (Phi, theta), from each run's summary.json."""
import json
import os
import sys


def main():
    out = sys.argv[1]
    print("| wall model | Phi | theta | status | particles | steps | wall s | particle-steps/s | max R_total [MN] "
          "| max M_total [kN m] | max abs M_x [kN m] | max abs M_y [kN m] | max P [GPa] | impulse [N s] "
          "| impulse balance |")
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for model in ("mirror", "boundary_particles"):
        if not any(d.startswith(model + "_p") for d in os.listdir(out)):
            continue  # a model that was not run (MODELS=...): no rows
        for phi, theta in ((0, 0), (15, 0), (22, 0), (27, 64), (45, 0), (45, 90)):
            path = os.path.join(out, f"{model}_p{phi}_t{theta}", "summary.json")
            if not os.path.isfile(path):
                print(f"| {model} | {phi} | {theta} | missing | | | | | | | | | | | |")
                continue
            with open(path, encoding="utf-8") as f:
                s = json.load(f)
            w = s.get("sensor", {})
            g = lambda k, d=1.0: w.get(k, float("nan")) / d  # noqa: E731
            print(f"| {model} | {phi} | {theta} | {s.get('status')} | {s.get('particles')} | {s.get('steps')} "
                  f"| {s.get('wall_seconds', 0):.1f} | {s.get('particle_steps_per_second', 0):.3g} "
                  f"| {g('max_R_total', 1e6):.4f} | {g('max_M_total', 1e3):.3f} | {g('max_abs_M_x', 1e3):.3f} "
                  f"| {g('max_abs_M_y', 1e3):.3f} | {g('max_P', 1e9):.3f} | {g('total_impulse'):.3f} "
                  f"| {g('impulse_balance'):.1e} |")


if __name__ == "__main__":
    main()
