#!/usr/bin/env bash
# MPI parallel efficiency of the 3D Sedov benchmark (docs/parallel.md):
# alternates, REPEATS times, one process on one thread, `mpirun -np 2` with
# one thread per rank, and one process on two OpenMP threads, at N particles;
# prints each rate, the medians, the efficiency
#   E = rate(2 ranks) / (2 rate(1 rank))
# and the OpenMP speedup rate(2 threads) / rate(1 thread), with the load
# average before and after. Rows are appended to CSV (default
# bench/mpi-<date>.csv).
#
# Usage: bench/mpi_efficiency.sh [--bin build/bench/blastsph_bench] [--particles 1e6]
#                                [--steps 4] [--repeats 3] [--csv FILE]
# As root, Open MPI needs OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="$ROOT/build/bench/blastsph_bench"
N=1e6
STEPS=4
REPEATS=3
CSV="$ROOT/bench/mpi-$(date +%Y-%m-%d).csv"
while (( $# )); do
  case "$1" in
    --bin) BIN="$2"; shift 2 ;;
    --particles) N="$2"; shift 2 ;;
    --steps) STEPS="$2"; shift 2 ;;
    --repeats) REPEATS="$2"; shift 2 ;;
    --csv) CSV="$2"; shift 2 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "mpi_efficiency: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -x "$BIN" ]] || { echo "mpi_efficiency: $BIN not built (make blastsph_bench)" >&2; exit 1; }
command -v mpirun >/dev/null || { echo "mpi_efficiency: mpirun not found (openmpi-bin)" >&2; exit 1; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
echo "commit $(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown); $(nproc) cores; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
COMMON=(--particles "$N" --steps "$STEPS" --warmup 2 --quiet)
for ((k = 1; k <= REPEATS; k++)); do
  "$BIN" "${COMMON[@]}" --threads 1 --csv "$TMP/one.csv"
  mpirun -np 2 --oversubscribe "$BIN" "${COMMON[@]}" --threads 1 --csv "$TMP/two.csv"
  "$BIN" "${COMMON[@]}" --threads 2 --csv "$TMP/omp.csv"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
for f in one two omp; do
  if [[ -f "$CSV" ]]; then tail -n +2 "$TMP/$f.csv" >> "$CSV"; else cp "$TMP/$f.csv" "$CSV"; fi
done
/usr/bin/python3 - "$TMP" <<'PY'
import csv, statistics, sys
d = sys.argv[1]
def rates(f):
    return [float(r["particle_steps_per_s"]) for r in csv.DictReader(open(f"{d}/{f}.csv"))]
one, two, omp = rates("one"), rates("two"), rates("omp")
for name, r in (("1 rank, 1 thread ", one), ("2 ranks, 1 thread", two), ("1 rank, 2 threads", omp)):
    print(f"{name}: " + ", ".join(f"{x:.3e}" for x in r) + f"  median {statistics.median(r):.3e} particle-steps/s")
m1, m2, mo = statistics.median(one), statistics.median(two), statistics.median(omp)
print(f"MPI efficiency 2 ranks: {m2 / (2 * m1):.3f}; OpenMP speedup 1 -> 2 threads: {mo / m1:.3f}")
PY
