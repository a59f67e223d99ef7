# The FEM contact steps of scripts/make_results.sh (the agreement study: what
# decides the FEM's COR). Sourced by make_results.sh, which sets B (the csbench binary) and
# DECK (the seed deck) and runs from the repository root.

run_conservative_penalty() {  # the FEM's penalty springs as the exact gradient of their energy
  # After agreement_conduction (its ladders are the baseline). The penalty
  # spring's energy is ½ ε g² A with the node's current tributary area A;
  # the default force holds A fixed, so over a contact whose surface
  # stretches the springs give back more than they took. With
  # [fem] conservative_penalty the force is the exact gradient
  # (fem_reference/src/contact.cpp). RZ, no cohesion, conduction on, as in
  # agreement_conduction: FEM at r = 12, 20, 40 (500, 700, 900 m/s), and at
  # r = 60 for CS_CONSERVATIVE_R60_VELOCITIES (default none: a 500 m/s run
  # tangled by 135 ns and runs on to 300 ns, over 40 min); at r = 20 the perturbation
  # ensemble (velocity ±0.5 %, gap ±1 %) and the penalty factor f_s = 1 and 2
  # (0.5 in the ladders). Writes conservative_penalty.md (each run against the
  # agreement_conduction run of its resolution), agreement_conservative.{md,csv,png}
  # (SPH's agreement_conduction ladder against this FEM) and
  # fem_interpenetration_conservative.md. 1-thread runs, one at a time (the
  # r = 60 sweep, if asked for, beside them).
  local c=runs/agreement_conduction o=runs/conservative_penalty
  [[ -d $c/fem_r40 ]] || { echo "conservative_penalty: run agreement_conduction first" >&2; exit 2; }
  local on=(--methods fem --cohesion off --set case.geometry=axisymmetric --threads 1
            --set simulation.heat_conduction=true --set fem.experimental.conservative_penalty=true)
  local v3=500,700,900 v60=${CS_CONSERVATIVE_R60_VELOCITIES:-} fem60=() var60=() runs60=()
  if [[ -n $v60 ]]; then  # r = 60 in the background, beside the rest
    $B sweep "$DECK" "${on[@]}" --velocities "$v60" --resolutions 60 --out $o/fem_r60 &
    fem60=(--ladder fem=$o/fem_r60) var60=(--variant "FEM conservative penalty=$o/fem_r60") runs60=($o/fem_r60)
  fi
  $B sweep "$DECK" "${on[@]}" --velocities $v3 --resolutions 12,20 --out $o/fem
  $B sweep "$DECK" "${on[@]}" --velocities 497.5,502.5,696.5,703.5,895.5,904.5 --resolutions 20 --out $o/ens_v
  $B sweep "$DECK" "${on[@]}" --velocities $v3 --resolutions 20 --set "impact.gap=0.2475 um" --out $o/ens_gap-
  $B sweep "$DECK" "${on[@]}" --velocities $v3 --resolutions 20 --set "impact.gap=0.2525 um" --out $o/ens_gap+
  $B sweep "$DECK" "${on[@]}" --velocities $v3 --resolutions 40 --out $o/fem_r40
  local f
  for f in 1 2; do
    $B sweep "$DECK" "${on[@]}" --velocities $v3 --resolutions 20 --set fem.contact_penalty=$f \
       --out $o/fem_penalty$f
  done
  wait  # the r = 60 sweep, if any
  local sph=(--ladder sph=$c/sph --ladder sph=$c/sph_r40 --ladder sph=$c/sph_r60 --ladder sph=$c/sph_r80)
  local t="the seed case in RZ, no cohesion, heat conduction on"
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --variants-only "${sph[@]}" \
     --ladder fem=$c/fem --ladder fem=$c/fem_r40 --ladder fem=$c/fem_r60 \
     --variant "FEM conservative penalty=$o/fem" --variant "FEM conservative penalty=$o/fem_r40" \
     "${var60[@]}" \
     --title "$t" --step conservative_penalty --out results --name conservative_penalty
  # SPH's spread from its agreement_conduction members, the FEM's from its own.
  /usr/bin/python3 -m benchmarks.analysis.agreement_table "${sph[@]}" \
     --ladder fem=$o/fem --ladder fem=$o/fem_r40 "${fem60[@]}" \
     --variant "FEM conservative penalty, f_s 1=$o/fem_penalty1" \
     --variant "FEM conservative penalty, f_s 2=$o/fem_penalty2" \
     --ensemble "sph v±0.5%=$c/ens_v" --ensemble "sph gap-1%=$c/ens_gap-" --ensemble "sph gap+1%=$c/ens_gap+" \
     --ensemble "fem v±0.5%=$o/ens_v" --ensemble "fem gap-1%=$o/ens_gap-" --ensemble "fem gap+1%=$o/ens_gap+" \
     --title "$t; FEM with the conservative penalty" --step conservative_penalty \
     --out results --name agreement_conservative
  /usr/bin/python3 -m benchmarks.analysis.fem_interpenetration --runs $o/fem $o/fem_r40 "${runs60[@]}" \
     --title "the FEM runs of agreement_conservative.md" --out results/fem_interpenetration_conservative.md
}

run_energy_audit() {  # what the FEM's energy error is made of (results/fem_energy_audit.md)
  # The budget error of single seed impacts split into the re-weighting of the
  # Gauss points' masses, the contact's non-conservation (at erosions and
  # elsewhere) and the rest; with and without [fem] vertex_contact and
  # conservative_penalty, and the contact's part split by what each penalty
  # pair did (benchmarks/audit/fem_energy_audit.cpp --pairs). 30 1-thread
  # runs, two at a time: about 15 min (the r = 60 run alone takes 8).
  # CS_AUDIT names an existing audit binary; else build/release's, built here
  # when CS_BENCH kept make_results.sh from building.
  local audit=${CS_AUDIT:-build/release/benchmarks/fem_energy_audit}
  if [[ -z "${CS_AUDIT:-}" && -n "${CS_BENCH:-}" ]]; then bash scripts/build.sh; fi
  /usr/bin/python3 -m benchmarks.analysis.fem_energy_audit --audit "$audit" --jobs "${CS_JOBS:-$(nproc)}" \
     --out results/fem_energy_audit.md
}
