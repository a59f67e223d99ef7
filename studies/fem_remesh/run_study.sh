#!/usr/bin/env bash
# Does the FEM's remesh ([fem.experimental] remesh) hold the mesh where
# erosion took elements out? Every run of this study: the RZ seed case, no
# cohesion, the deck's end time and settle rule, 500, 700 and 900 m/s, the
# FEM with its defaults (erosion) and with the remesh (erosion off), on the
# ladder r = 12, 20. Each variant is a sweep directory under
# runs/studies/fem_remesh/ (restartable: a complete run is skipped); then
# benchmarks/analysis/fem_remesh_table.py writes results.md from the records
# and series.
#
# Usage: studies/fem_remesh/run_study.sh        (from the repository root)
#        CSBENCH=/path/to/csbench LADDER=12,20,40 studies/fem_remesh/run_study.sh
# One thread per run, the two variants side by side (a 2-core machine).
set -euo pipefail
B=${CSBENCH:-build/release/benchmarks/csbench}
DECK=benchmarks/cases/al_on_al_seed.toml
O=runs/studies/fem_remesh
LADDER=${LADDER:-12,20}
export OMP_WAIT_POLICY=passive
RUNS=(--methods fem --cohesion off --threads 1 --velocities 500,700,900 --resolutions "$LADDER"
      --set case.geometry=axisymmetric)
"$B" sweep "$DECK" "${RUNS[@]}" --out "$O/erosion" > /dev/null ||
  echo "run_study.sh: erosion: a run failed (its summary says why)" >&2 &
"$B" sweep "$DECK" "${RUNS[@]}" --set fem.erosion=false --set fem.experimental.remesh=true --out "$O/remesh" > /dev/null ||
  echo "run_study.sh: remesh: a run failed (its summary says why)" >&2 &
wait
/usr/bin/python3 -m benchmarks.analysis.fem_remesh_table "$O" > studies/fem_remesh/results.md
