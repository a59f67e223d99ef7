#!/usr/bin/env bash
# Why SPH's resolution ladders converge slowly: every run of this study.
#
# The seed case as results/agreement_conduction.md ran it (RZ, no cohesion,
# heat conduction on, the deck's end time and settle rule), at 500 m/s only,
# on a short ladder r = 12, 20, 30, 40, 60: the defaults, then one [sph]
# switch changed at a time, and r = 80 for the Balsara switch with the
# segment backstop. Each variant is a sweep directory under
# runs/studies/sph_convergence/ (restartable: a complete run is skipped).
# After the runs, `csbench measure` reads every run's frames back
# (measure/<variant>_r<r>.csv) and benchmarks/analysis/sph_convergence_table.py
# writes diagnosis.md.
#
# Usage: studies/sph_convergence/run_study.sh        (from the repository root)
#        CSBENCH=/path/to/csbench studies/sph_convergence/run_study.sh
#        ONLY="base balsara" studies/sph_convergence/run_study.sh   (a subset)
# One thread, one run at a time, niced: it ran beside a build on the other core.
set -euo pipefail
B=${CSBENCH:-build/release/benchmarks/csbench}
DECK=benchmarks/cases/al_on_al_seed.toml
O=runs/studies/sph_convergence
export OMP_WAIT_POLICY=passive
CASE=(--set case.geometry=axisymmetric --set simulation.heat_conduction=true)
RUNS=(--methods sph --cohesion off --threads 1 --velocities 500)
LADDER=${LADDER:-12,20,30,40,60}

# name | the --set overrides of the variant ("" = the defaults) [| its own ladder], in the order run
VARIANTS=(
  "base|"
  "av_half|--set sph.av_alpha=0.5 --set sph.av_beta=1"
  "balsara|--set sph.av_balsara=true"
  "av_off|--set sph.artificial_viscosity=false"
  "contact_1.25|--set sph.contact_distance=1.25"
  "contact_0.75|--set sph.contact_distance=0.75"
  "no_kernel_correction|--set sph.kernel_correction=false"
  "skin_0.6|--set sph.neighbor_skin=0.6|12,20,30,40"   # bitwise the defaults' to r = 40: no r = 60
  "square_lattice|--set sph.disc_lattice=square"
  "segment|--set sph.segment_contact=true"
  "balsara_segment|--set sph.av_balsara=true --set sph.segment_contact=true"
  "h1.6|--set sph.h_over_dx=1.6"
  "no_art_stress|--set sph.artificial_stress=false"
  "cfl_half|--set sph.cfl=0.15"
  "limiter|--set sph.experimental.av_limiter=true"
  # What is left of the limiter's flattening drift: the artificial stress, the contact.
  "limiter_no_as|--set sph.experimental.av_limiter=true --set sph.artificial_stress=false|20,40,60,80"
  "limiter_segment|--set sph.experimental.av_limiter=true --set sph.segment_contact=true|20,40,60,80"
)
# agreement_conduction's noise ensemble changed the gap by 1 %: for SPH it is
# inert (below 2e-6 in flattening and 1e-7 in COR at r = 20, 30, 40), so the
# noise floor sph_convergence_table.py uses is the scatter of the defaults'
# ladder about a smooth fit; the gap run is kept to show it.
ENSEMBLE=(
  "gap-|--set impact.gap=2.475e-7"
)
ENSEMBLE_LADDER=${ENSEMBLE_LADDER:-20,30,40}
# A finer rung for the Balsara switch with the backstop (the defaults' r = 80
# is agreement_conduction's: 1.243, 3.289 um, COR 0.0540).
FINE=${FINE:-80}
FINE_VARIANTS=${FINE_VARIANTS:-"balsara_segment limiter"}

sweep() {  # $1 name, $2 overrides, $3 resolutions
  local name=$1 sets=$2 res=$3
  [[ -n ${ONLY:-} && " $ONLY " != *" $name "* ]] && return 0
  # shellcheck disable=SC2086  # $sets is a list of words
  nice -n 5 "$B" sweep "$DECK" "${RUNS[@]}" "${CASE[@]}" $sets --resolutions "$res" --out "$O/$name" ||
    echo "run_study.sh: $name: a run failed (its summary says why)" >&2
  mkdir -p "$O/measure"
  local d r
  for d in "$O/$name"/sph_v500_r*_coh-off; do
    [[ -f $d/summary.json && -f $d/frames.h5 ]] || continue
    r=${d##*_r}; r=${r%%_*}
    # shellcheck disable=SC2086
    nice -n 5 "$B" measure "$d" "$DECK" "${CASE[@]}" $sets > "$O/measure/${name}_r$r.csv" ||
      rm -f "$O/measure/${name}_r$r.csv"
  done
}

sweep base "" "$LADDER"
for v in "${ENSEMBLE[@]}"; do sweep "${v%%|*}" "${v#*|}" "$ENSEMBLE_LADDER"; done
for v in "${VARIANTS[@]:1}"; do
  IFS='|' read -r name sets ladder <<< "$v"
  sweep "$name" "$sets" "${ladder:-$LADDER}"
done
for v in "${VARIANTS[@]}"; do
  IFS='|' read -r name sets ladder <<< "$v"
  if [[ " $FINE_VARIANTS " == *" $name "* ]]; then sweep "$name" "$sets" "$LADDER,$FINE"; fi
done
/usr/bin/python3 -m benchmarks.analysis.sph_convergence_table --runs "$O" --out studies/sph_convergence/diagnosis.md
