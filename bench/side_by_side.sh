#!/usr/bin/env bash
# Side-by-side throughput of several blastsph_bench builds (issue 13,
# bench/RESULTS.md): for each of REPEATS rounds and each configuration
# (97,336 particles on 2 threads, 10 steps; 1e6 on 2 and on 1 thread, 4
# steps; 2 warm-up steps), every build in turn, so that a change of machine
# load hits all builds alike. One CSV per build: PREFIX-LABEL.csv.
#
# Usage: bench/side_by_side.sh [--repeats 3] PREFIX LABEL=EXE[,ARG...] ...
#   e.g. bench/side_by_side.sh bench/sbs-$(date +%F) \
#          base=/tmp/base-wt/build/bench/blastsph_bench \
#          portable=build/bench/blastsph_bench \
#          portable-scalar=build/bench/blastsph_bench,--scalar
set -euo pipefail
REPEATS=3
if [[ "${1:-}" == "--repeats" ]]; then REPEATS="$2"; shift 2; fi
if (( $# < 2 )); then sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 2; fi
PREFIX="$1"; shift
for spec in "$@"; do rm -f "$PREFIX-${spec%%=*}.csv"; done
echo "load before: $(uptime)"
for ((rep = 1; rep <= REPEATS; ++rep)); do
  for cfg in "97336 2 10" "1e6 2 4" "1e6 1 4"; do
    read -r n t s <<<"$cfg"
    for spec in "$@"; do
      label="${spec%%=*}"; IFS=',' read -r -a cmd <<<"${spec#*=}"
      "${cmd[@]}" --particles "$n" --threads "$t" --steps "$s" --warmup 2 --quiet --csv "$PREFIX-$label.csv"
    done
  done
done
echo "load after:  $(uptime)"
