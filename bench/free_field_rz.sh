#!/usr/bin/env bash
# RZ throughput of the free-field underwater explosion (cases/free-field-8kg,
# issue 9): runs the shipped deck at its default resolution (251,326 rings)
# from t = 0 to T_END (default 1e-4 s: the detonation and the first 85 us of
# the water shock, some 200 steps), REPEATS times (default 3) on each thread
# count, and prints per thread count the median particle-steps/s and wall
# time of the runs (summary.json), with the load average before and after.
# Writes bench/free-field-rz-<date>.csv (one row per run).
# --pairs viscosity runs the water with the Monaghan-viscosity pairs instead
# of the deck's Riemann pairs (docs/theory/sph.md 16), the workload of the
# figures recorded before 2026-12-25.
#
# Usage: bench/free_field_rz.sh [--threads "1 2"] [--repeats 3] [--t-end 1e-4] [--pairs riemann|viscosity]
#                               [--exe build/blastsph]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
THREADS="1 2"; REPEATS=3; T_END=1e-4; PAIRS=riemann; EXE="$ROOT/build/blastsph"
while (( $# )); do
  case "$1" in
    --threads) THREADS="$2"; shift 2 ;;
    --repeats) REPEATS="$2"; shift 2 ;;
    --t-end) T_END="$2"; shift 2 ;;
    --exe) EXE="$2"; shift 2 ;;
    --pairs) PAIRS="$2"; shift 2
      [[ "$PAIRS" == riemann || "$PAIRS" == viscosity ]] || { echo "free_field_rz: --pairs riemann|viscosity, got '$PAIRS'" >&2; exit 2; } ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "free_field_rz: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
TMP="$(mktemp -d)"; trap 'rm -rf "$TMP"' EXIT
# the deck with t_end, the snapshot interval and the pictures cut to the window
sed -e "s/^t_end = .*/t_end = $T_END/" -e "s/^interval = .*/interval = $T_END/" \
    -e "s/^pair_model = .*/pair_model = \"$PAIRS\"/" \
    -e '/^\[\[images\]\]/,$d' "$ROOT/cases/free-field-8kg/case.toml" > "$TMP/deck.toml"
grep -q "^pair_model = \"$PAIRS\"" "$TMP/deck.toml" || { echo "free_field_rz: the deck has no pair_model line" >&2; exit 2; }
CSV="$ROOT/bench/free-field-rz-$(date -u +%F)-$PAIRS.csv"
echo "threads,repeat,particles,steps,wall_seconds,particle_steps_per_second,load_before,load_after" > "$CSV"
echo "blastsph $("$EXE" version | head -1); deck cases/free-field-8kg/case.toml (water pairs: $PAIRS), t_end = $T_END s; $(nproc) cores"
for t in $THREADS; do
  for r in $(seq 1 "$REPEATS"); do
    lb=$(cut -d' ' -f1 /proc/loadavg)
    "$EXE" run "$TMP/deck.toml" -o "$TMP/run" --threads "$t" --force -q > /dev/null
    la=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/python3 - "$TMP/run/summary.json" "$t" "$r" "$lb" "$la" >> "$CSV" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{sys.argv[3]},{s['particles']},{s['steps']},{s['wall_seconds']:.3f},"
      f"{s['particle_steps_per_second']:.4e},{sys.argv[4]},{sys.argv[5]}")
PY
    tail -n 1 "$CSV"
  done
done
/usr/bin/python3 - "$CSV" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("threads  median particle-steps/s  median wall [s]  load before..after")
for t in sorted({r["threads"] for r in rows}, key=int):
    rs = [r for r in rows if r["threads"] == t]
    print(f"{t:>7}  {statistics.median(float(r['particle_steps_per_second']) for r in rs):>23.3e}  "
          f"{statistics.median(float(r['wall_seconds']) for r in rs):>15.1f}  "
          f"{min(float(r['load_before']) for r in rs):.2f}..{max(float(r['load_after']) for r in rs):.2f}")
PY
echo "rows in $CSV"
