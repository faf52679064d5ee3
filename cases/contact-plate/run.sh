#!/usr/bin/env bash
# Runs the four variants of the underwater contact explosion on a steel plate
# (issue 10, README.md) one after the other, each on one thread unless
# blastsph run options say otherwise, then tools/contact_plate.py writes into
# OUT: contact_plate_{deflection,fragment_displacement,fragment_velocity,water_in_plate}.csv
# and .png (the four variants on one plot each) and contact_plate_table.csv
# / .md (crevasse radius, final deflection, ...), and prints the table.
# Usage: cases/contact-plate/run.sh [OUT] [blastsph run options, e.g. --scale 0.5]
# Finished runs of the same deck and options are reused (REUSE=0 forces all
# runs; cases/charge-shape/run_variant.sh).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
OUT="${1:-runs/contact-plate}"; shift || true
EXE="${BLASTSPH:-$ROOT/build/blastsph}"
mkdir -p "$OUT"
source "$ROOT/cases/charge-shape/run_variant.sh"
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
VARIANTS=(2to1-point-top 2to1-point-bottom 2to1-plane-bottom 1to1-plane-bottom)
for v in "${VARIANTS[@]}"; do
  run_variant "$v" "$HERE/$v.toml" -q "$@"
done
/usr/bin/python3 "$ROOT/tools/contact_plate.py" "${VARIANTS[@]/#/$OUT/}" --out "$OUT"
