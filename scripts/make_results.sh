#!/usr/bin/env bash
# The long validation runs behind results/ (results/README.md lists what each
# step writes). Every step is a sweep into runs/, which restarts where it
# stopped, followed by the tables and figures it feeds. Usage:
#   scripts/make_results.sh [checkpoints|scaling|geometry|taylor|main|all_cases|cor|figures|convergence|sensitivity|threshold|numerics|mixed_mode|mixed_mode_balsara|mixed_mode_plane|mixed_mode_plane_fem|agreement|agreement_plane|agreement_conduction|agreement_numerics|segment_contact|conservative_penalty|energy_audit|fem_rezone|all]
set -euo pipefail
cd "$(dirname "$0")/.."
# CS_BENCH=path/to/csbench uses an existing build instead of building build/release.
if [[ -z "${CS_BENCH:-}" ]]; then bash scripts/build.sh; fi
B=${CS_BENCH:-build/release/benchmarks/csbench}
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
F=benchmarks.analysis.sweep_figures
DECK=benchmarks/cases/al_on_al_seed.toml
RES=${CS_RESULTS_RESOLUTION:-12}
step=${1:-all}

run_checkpoints() { # a seed run killed after a checkpoint and restarted (both methods, r = 20)
  local t=results/checkpoints.md.tmp
  rm -f $t
  for m in sph fem; do
    /usr/bin/python3 tests/regression/restart_test.py --csbench "$B" --method $m --deck "$DECK" \
      --velocity 780 --resolution 20 --cohesion off --every "20 ns" --no-sweep --report $t \
      --work runs/checkpoints_$m
  done
  { echo "# Checkpoints: cost and restart"
    echo
    echo "\`scripts/make_results.sh checkpoints\`: the seed case at 780 m/s, r = 20, no cohesion,"
    echo "each method run to its end without checkpoints, then again with"
    echo "\`--checkpoint-every \"20 ns\"\`, SIGKILLed after its first checkpoint and one"
    echo "more frame, and continued with \`csbench run --restart\`"
    echo "(tests/regression/restart_test.py). \"result\": the restarted run's summary"
    echo "(but wall time and provenance), series and frames against the uninterrupted"
    echo "run's. \"write\": mean time to write one checkpoint; \"checkpoints\": written"
    echo "by the killed run and its restart together. Threads: OpenMP default (2)."
    echo
    cat $t; } > results/checkpoints.md
  rm -f $t
}
run_geometry() {    # the seed case in plane strain and in RZ, both methods, with and without cohesion
  local r=${CS_GEOMETRY_RESOLUTION:-20}
  $B sweep "$DECK" --methods sph,fem --velocities 500:1000:100 --cohesion on,off \
     --resolutions "$r" --out runs/geometry_plane_r$r
  $B sweep "$DECK" --set case.geometry=axisymmetric --methods sph,fem --velocities 500:1000:100 \
     --cohesion on,off --resolutions "$r" --out runs/geometry_rz_r$r
  /usr/bin/python3 -m benchmarks.analysis.geometry_comparison --plane runs/geometry_plane_r$r \
     --axisymmetric runs/geometry_rz_r$r --out results
}
run_taylor() {      # the copper Taylor bar: a resolution ladder in RZ, plane strain for contrast
  local T=benchmarks/cases/taylor_bar_cu.toml
  $B sweep $T --methods sph --velocities 227 --cohesion off --resolutions 16,32,64,128 \
     --out runs/taylor_rz_sph
  $B sweep $T --methods fem --velocities 227 --cohesion off --resolutions 8,16,32 \
     --out runs/taylor_rz_fem
  $B sweep $T --set case.geometry=plane_strain --set simulation.end_time="160 us" \
     --methods sph,fem --velocities 227 --cohesion off \
     --resolutions 16 --out runs/taylor_plane
  # What holds SPH back: its artificial viscosity, halved or switched off in shear.
  $B sweep $T --set sph.av_alpha=0.5 --set sph.av_beta=1.0 --methods sph --velocities 227 \
     --cohesion off --resolutions 32 --out runs/taylor_rz_sph_av_half
  $B sweep $T --set sph.av_balsara=true --methods sph --velocities 227 --cohesion off \
     --resolutions 32,64 --out runs/taylor_rz_sph_balsara
  /usr/bin/python3 -m benchmarks.analysis.taylor_bar_table axisymmetric=runs/taylor_rz_sph \
     axisymmetric=runs/taylor_rz_fem "plane strain=runs/taylor_plane" \
     "axisymmetric, SPH alpha 0.5 beta 1=runs/taylor_rz_sph_av_half" \
     "axisymmetric, SPH Balsara switch=runs/taylor_rz_sph_balsara" --out results
}
run_main() {        # the README's main job: both methods, coarse, compared
  bash scripts/main_job.sh
}
run_all_cases() {   # the finer seed run (r = 20, both methods) and the Cu cases, compared
  $B sweep "$DECK" --methods sph,fem --velocities 500:1000:100 --cohesion off --resolutions 20 \
     --out runs/main_r20
  for d in cu_on_cu cu_on_al; do
    $B sweep benchmarks/cases/$d.toml --methods sph,fem --velocities 400:900:100 --cohesion off \
       --resolutions "$RES" --out runs/$d
  done
  $B compare runs/main runs/main_r20 runs/cu_on_cu runs/cu_on_al --out results/all_cases
}
run_cor() {         # seed Fig. 3: COR vs velocity with and without cohesion (SPH)
  $B sweep "$DECK" --methods sph --velocities 500,550,600,650,700,750,780,800,850,900,950,1000 \
     --cohesion off,on --resolutions "$RES" --out runs/cor_r$RES
  /usr/bin/python3 -m $F cor runs/cor_r$RES --out results
}
run_figures() {     # seed Fig. 2 (780 m/s, no cohesion) and Fig. 4 (cohesion, in and beyond the window)
  /usr/bin/python3 -m $F histories runs/cor_r$RES/sph_v780_r${RES}_coh-off --out results \
     --name histories_sph_780_no_cohesion.png
  # At the deck's 6.1 MPa nothing bonds; 20 MPa (sensitivity step) bonds at
  # 600 and 700 m/s and rebounds at 800 m/s.
  local t=runs/traction_20MPa
  /usr/bin/python3 -m $F snapshots $t/sph_v600_r${RES}_coh-on $t/sph_v700_r${RES}_coh-on \
     $t/sph_v800_r${RES}_coh-on --out results --name snapshots_cohesion_20MPa_600_700_800.png
}
run_convergence() { # critical/maximum velocities by bisection at several resolutions
  # At the deck's 6.1 MPa nothing bonds (no transition to refine). 20 MPa is
  # the lowest traction of the sensitivity table with a deposition window at
  # r = 12; 25 and 30 MPa are the next ones. Series (label = directory prefix):
  #   SPH, particle bond matching (the default): 20 and 25 MPa at r = 12, 16, 20, 30,
  #     30 MPa at r = 12, 16, 20;
  #   SPH, one_to_one bond matching: 25 MPa at r = 12, 16, 20, 30;
  #   FEM: 25 MPa at r = 12, 16, 20; 20 and 30 MPa at r = 12.
  local args=()
  refine() { # METHOD TRACTION_MPA RESOLUTION OUT_DIR LABEL [--set ...]
    local m=$1 t=$2 r=$3 out=$4 label=$5
    shift 5
    $B sweep "$DECK" --methods "$m" --velocities 500:1000:100 --cohesion on --resolutions "$r" \
       --set "cohesion.traction=$t MPa" "$@" --refine --out "$out"
    args+=("$label=$out")
  }
  for r in ${CS_CONVERGENCE_RESOLUTIONS:-12 16 20 30}; do
    refine sph 20 "$r" runs/refine_20MPa_r$r "20 MPa"
    refine sph 25 "$r" runs/refine_25MPa_r$r "25 MPa"
    [[ $r == 30 ]] || refine sph 30 "$r" runs/refine_30MPa_r$r "30 MPa"
    refine sph 25 "$r" runs/refine_o2o_25MPa_r$r "25 MPa one_to_one" --set sph.bond_matching=one_to_one
  done
  for r in 12 16 20; do refine fem 25 "$r" runs/refine_fem_25MPa_r$r "25 MPa"; done
  for t in 20 30; do refine fem "$t" 12 runs/refine_fem_${t}MPa_r12 "$t MPa"; done
  /usr/bin/python3 -m $F convergence "${args[@]}" --out results
  # Without cohesion at r = 30: the fine jet can hold the particle mechanically.
  $B sweep "$DECK" --methods sph --velocities 500:1000:100 --cohesion off --resolutions 30 \
     --out runs/cor_r30
  mkdir -p results/cor_r30
  /usr/bin/python3 -m $F cor runs/cor_r30 --out results/cor_r30
  # ... and whether that holds at r = 40 (900, 1000 m/s: where r = 30 nearly or fully holds;
  # 600 m/s: the rebound energy behind the threshold step's r = 40 run there).
  $B sweep "$DECK" --methods sph --velocities 600,900,1000 --cohesion off --resolutions 40 \
     --out runs/cor_r40
  mkdir -p results/cor_r40
  /usr/bin/python3 -m $F cor runs/cor_r40 --out results/cor_r40
}
run_sensitivity() { # outcome vs cohesive traction (mappings of F = 3 mN); 6.1 MPa is the deck's
  args=("6.1 MPa=runs/cor_r$RES")
  for t in ${CS_TRACTIONS:-15 20 30 60 100}; do
    $B sweep "$DECK" --methods sph --velocities 500:1000:100 --cohesion on \
       --resolutions "$RES" --set "cohesion.traction=$t MPa" --out runs/traction_${t}MPa
    args+=("${t} MPa=runs/traction_${t}MPa")
  done
  /usr/bin/python3 -m $F sensitivity "${args[@]}" --out results
}

run_threshold() {   # threshold traction of deposition sigma_c*(v) per resolution, by bisection
  # Seeded with the outcomes of the sensitivity and convergence sweeps at
  # known tractions (absent ones are simply run). Each run uses 1 thread and
  # CS_JOBS (default: the cores) run at once. Brackets: 1.25 MPa at r <= 20,
  # 2.5 MPa where runs are dear (SPH r = 30, 40; FEM).
  local T=benchmarks.analysis.traction_threshold
  local seeds=(--seed "15=runs/traction_15MPa" --seed "20=runs/refine_20MPa_r{r}"
               --seed "25=runs/refine_25MPa_r{r}" --seed "30=runs/refine_30MPa_r{r}"
               --seed "60=runs/traction_60MPa" --seed "100=runs/traction_100MPa")
  local common=(--csbench "$B" --deck "$DECK" --jobs "${CS_JOBS:-$(nproc)}")
  local all_v=500,600,700,800,900,1000
  /usr/bin/python3 -m $T "${common[@]}" --method sph --resolutions 12,16,20 --velocities $all_v \
     --range 10:40 --tolerance 1.25 "${seeds[@]}" --out runs/threshold
  /usr/bin/python3 -m $T "${common[@]}" --method sph --resolutions 30 --velocities $all_v \
     --range 10:40 --tolerance 2.5 "${seeds[@]}" --out runs/threshold
  # r = 40 (~6-10 min a run on one core) where r = 30 departs most from r = 20.
  /usr/bin/python3 -m $T "${common[@]}" --method sph --resolutions 40 --velocities 600,1000 \
     --range 15:40 --tolerance 2.5 --out runs/threshold
  /usr/bin/python3 -m $T "${common[@]}" --method sph --resolutions 40 --velocities 1000 \
     --range 7.5:40 --tolerance 2.5 --out runs/threshold  # bonded at 15 MPa: below it
  # FEM: a wider range (at r = 12 it rebounds at 30 MPa above 672 m/s).
  /usr/bin/python3 -m $T "${common[@]}" --method fem --resolutions 12,16,20 --velocities $all_v \
     --range 10:60 --tolerance 2.5 --seed "20=runs/refine_fem_20MPa_r{r}" \
     --seed "25=runs/refine_fem_25MPa_r{r}" --seed "30=runs/refine_fem_30MPa_r{r}" \
     --out runs/threshold_fem
  # The same impacts without cohesion (rebound energies); r = 16 is not run elsewhere.
  $B sweep "$DECK" --methods sph --velocities 500:1000:100 --cohesion off --resolutions 16 \
     --out runs/cor_r16
  /usr/bin/python3 -m $F threshold runs/threshold runs/threshold_fem --tractions 20,25 \
     --no-cohesion runs/main runs/cor_r$RES runs/cor_r16 runs/main_r20 runs/cor_r30 runs/cor_r40 \
     --out results
}

run_mixed_mode() {  # the threshold study: sigma_c*(v) with a mixed-mode law in RZ, both methods
  # The exponential law (Xu & Needleman) with shear weight 1 and measured SPH
  # bond areas, in axisymmetry; 500-1000 m/s in steps of 100 at r = 12 and 20,
  # 500, 700, 900 m/s at SPH's finest (r = 30, 40); brackets
  # <= 12.5 MPa, first run at 100 MPa, x1.5 steps within 15-500 MPa until
  # bracketed, then bisection (about 6 runs a point; the threshold in RZ is
  # several times the plane-strain one).
  # max_end_time 450 ns: a particle bouncing on its bonds near the threshold
  # needs the time to resolve. Then the noise floor at r = 12, 700 m/s: the
  # velocity +-0.5 % and the gap (0.25 um) +-1 %, with and without cohesion.
  # Each run 1 thread, CS_JOBS at once.
  local T=benchmarks.analysis.traction_threshold
  local law=(--set case.geometry=axisymmetric --set cohesion.law=exponential
             --set cohesion.shear_weight=1 --set sph.bond_area=tributary
             --set "simulation.max_end_time=450 ns")
  local common=(--csbench "$B" --deck "$DECK" --jobs "${CS_JOBS:-$(nproc)}" --range 15:500
                --start 100 --tolerance 12.5 "${law[@]}")
  local m o v6=500,600,700,800,900,1000
  for m in sph fem; do
    o=runs/mixed_mode_rz; [[ $m == fem ]] && o=runs/mixed_mode_rz_fem
    /usr/bin/python3 -m $T "${common[@]}" --method $m --resolutions 12,20 --velocities $v6 --out $o
    # SPH r = 30 and 40 (1-5 min a run by machine): the two finest resolutions
    # the 5 % convergence target is judged on.
    [[ $m == sph ]] && /usr/bin/python3 -m $T "${common[@]}" --method sph --resolutions 30,40 \
       --velocities 500,700,900 --out $o
    /usr/bin/python3 -m $T "${common[@]}" --method $m --resolutions 12 --velocities 696.5 --out $o.v-
    /usr/bin/python3 -m $T "${common[@]}" --method $m --resolutions 12 --velocities 703.5 --out $o.v+
    /usr/bin/python3 -m $T "${common[@]}" --method $m --resolutions 12 --velocities 700 \
       --set "impact.gap=0.2475 um" --out $o.gap-
    /usr/bin/python3 -m $T "${common[@]}" --method $m --resolutions 12 --velocities 700 \
       --set "impact.gap=0.2525 um" --out $o.gap+
  done
  # The seed's law beside it (Dugdale-Barenblatt, no shear, SPH bond length
  # dx): its threshold is higher (Gc = sigma_c delta_c, not e sigma_c delta_c).
  local seed_law=(--csbench "$B" --deck "$DECK" --jobs "${CS_JOBS:-$(nproc)}" --range 30:800
                  --start 200 --tolerance 25 --set case.geometry=axisymmetric
                  --set "simulation.max_end_time=450 ns" --resolutions 12,20 --velocities 500,700,900)
  /usr/bin/python3 -m $T "${seed_law[@]}" --method sph --out runs/seed_law_rz
  /usr/bin/python3 -m $T "${seed_law[@]}" --method fem --out runs/seed_law_rz_fem
  local nc=(--methods sph,fem --cohesion off --set case.geometry=axisymmetric)
  $B sweep "$DECK" "${nc[@]}" --velocities $v6 --resolutions 12,20 --out runs/mixed_mode_rz_off
  $B sweep "$DECK" --methods sph --cohesion off --set case.geometry=axisymmetric --velocities 500,700,900 \
     --resolutions 30,40 --out runs/mixed_mode_rz_off.r30
  # The same impacts with SPH's Balsara switch and segment backstop (results/README.md
  # item 16): does less viscosity in shear stop the rebound moving with resolution?
  $B sweep "$DECK" --methods sph --cohesion off --set case.geometry=axisymmetric --set sph.av_balsara=true \
     --set sph.segment_contact=true --threads 1 --velocities 500,700,900 --resolutions 20,30,40 \
     --out runs/mixed_mode_rz_off_balsara
  $B sweep "$DECK" "${nc[@]}" --velocities 696.5,703.5 --resolutions 12 --out runs/mixed_mode_rz_off.v
  $B sweep "$DECK" "${nc[@]}" --velocities 700 --resolutions 12 --set "impact.gap=0.2475 um" \
     --out runs/mixed_mode_rz_off.gap-
  $B sweep "$DECK" "${nc[@]}" --velocities 700 --resolutions 12 --set "impact.gap=0.2525 um" \
     --out runs/mixed_mode_rz_off.gap+
  local ens=()
  for m in sph fem; do
    o=runs/mixed_mode_rz; [[ $m == fem ]] && o=runs/mixed_mode_rz_fem
    ens+=(--ensemble "$m:v-0.5%=$o.v-" --ensemble "$m:v+0.5%=$o.v+"
          --ensemble "$m:gap-1%=$o.gap-" --ensemble "$m:gap+1%=$o.gap+")
  done
  /usr/bin/python3 -m benchmarks.analysis.mixed_mode_table --ladder sph=runs/mixed_mode_rz \
     --ladder fem=runs/mixed_mode_rz_fem "${ens[@]}" --contrast sph=runs/seed_law_rz \
     --contrast fem=runs/seed_law_rz_fem --no-cohesion deck=runs/mixed_mode_rz_off \
     deck=runs/mixed_mode_rz_off.r30 \
     "v±0.5%=runs/mixed_mode_rz_off.v" "gap-1%=runs/mixed_mode_rz_off.gap-" \
     "gap+1%=runs/mixed_mode_rz_off.gap+" \
     --no-cohesion-variant "Balsara, backstop=runs/mixed_mode_rz_off_balsara" --out results
}

run_mixed_mode_balsara() {  # the threshold study: does SPH's threshold converge where its rebound does?
  # RZ, the exponential law as in mixed_mode, with heat conduction, the Balsara
  # switch and the segment backstop: the settings under which SPH's no-cohesion
  # COR at 500 m/s stops moving with resolution (results/README.md item 16:
  # 0.0477-0.0479 at r = 20-60), and 700 m/s, where it does not. r = 12, 20, 30,
  # 40; brackets <= 2 MPa, and <= 0.5 MPa at r = 30 and 40 (1-3 % of the RZ
  # thresholds), so that the 5 % target can be judged; then the same impacts
  # without cohesion. 1 thread a run,
  # CS_JOBS at once.
  local o=runs/mixed_mode_rz_balsara
  local numerics=(--set case.geometry=axisymmetric --set simulation.heat_conduction=true
                  --set sph.av_balsara=true --set sph.segment_contact=true)
  local bisect=(--csbench "$B" --deck "$DECK" --method sph --jobs "${CS_JOBS:-$(nproc)}" --range 15:500
                --start 60 "${numerics[@]}" --set cohesion.law=exponential --set cohesion.shear_weight=1
                --set sph.bond_area=tributary --set "simulation.max_end_time=450 ns" --velocities 500,700 --out $o)
  /usr/bin/python3 -m benchmarks.analysis.traction_threshold "${bisect[@]}" --tolerance 2 --resolutions 12,20,30,40
  # The two finest to brackets <= 0.5 MPa: at 2 MPa the r = 30 and 40 brackets touched.
  /usr/bin/python3 -m benchmarks.analysis.traction_threshold "${bisect[@]}" --tolerance 0.5 --resolutions 30,40
  $B sweep "$DECK" --methods sph --cohesion off "${numerics[@]}" --threads 1 --velocities 500,700 \
     --resolutions 12,20,30,40 --out $o.off
  /usr/bin/python3 -m benchmarks.analysis.mixed_mode_table --ladder "sph Balsara, backstop, conduction=$o" \
     --no-cohesion deck=$o.off --name mixed_mode_balsara --out results
}

run_mixed_mode_plane() {  # the threshold study: sigma_c*(v) in plane strain, SPH, two softening laws
  # The exponential (Xu & Needleman) and the bilinear law, shear weight 1,
  # measured (tributary) bond areas; brackets <= 1 MPa
  # (exponential; its threshold is lowest, Gc = e sigma delta) and <= 2 MPa
  # (bilinear, Gc = sigma delta / 2), first run at 20 MPa, x1.5 steps within
  # 2-200 MPa until bracketed; max_end_time 450 ns as in RZ. The exponential
  # ladder runs 500-1000 m/s in steps of 100 at r = 12 and 20 and 500, 700,
  # 900 m/s at r = 30 (CS_PLANE_FINEST, default 30), the bilinear
  # one 500, 700, 900 m/s at r = 12 and 20. Then the same impacts without
  # cohesion (COR, energy error over rebound energy). Each run 1 thread,
  # CS_JOBS at once.
  local T=benchmarks.analysis.traction_threshold finest=${CS_PLANE_FINEST:-30}
  local base=(--csbench "$B" --deck "$DECK" --jobs "${CS_JOBS:-$(nproc)}" --method sph
              --range 2:200 --start 20 --set cohesion.shear_weight=1 --set sph.bond_area=tributary
              --set "simulation.max_end_time=450 ns" --velocities 500,700,900)
  /usr/bin/python3 -m $T "${base[@]}" --tolerance 1 --set cohesion.law=exponential \
     --resolutions 12,20 --velocities 500,600,700,800,900,1000 --out runs/mixed_mode_plane_exp
  /usr/bin/python3 -m $T "${base[@]}" --tolerance 2 --set cohesion.law=bilinear \
     --resolutions 12,20 --out runs/mixed_mode_plane_bilinear
  $B sweep "$DECK" --methods sph --cohesion off --velocities 500,600,700,800,900,1000 --resolutions 12,20 \
     --threads 1 --out runs/mixed_mode_plane_off
  $B sweep "$DECK" --methods sph --cohesion off --velocities 500,700,900 --resolutions "$finest" \
     --threads 1 --out runs/mixed_mode_plane_off.r$finest
  /usr/bin/python3 -m $T "${base[@]}" --tolerance 1 --set cohesion.law=exponential \
     --resolutions "$finest" --velocities "${CS_PLANE_FINEST_VELOCITIES:-500,700,900}" \
     --out runs/mixed_mode_plane_exp
  # The noise floor of the exponential threshold at r = 20, 700 m/s (where r = 12 -> 20
  # moves it by -30 %): the velocity +-0.5 % and the gap (0.25 um) +-1 %, with and
  # without cohesion; two members at a time, one run each.
  local e=runs/mixed_mode_plane_exp exp=(--tolerance 1 --set cohesion.law=exponential --resolutions 20 --jobs 1)
  ( /usr/bin/python3 -m $T "${base[@]}" "${exp[@]}" --velocities 696.5 --out $e.v-
    /usr/bin/python3 -m $T "${base[@]}" "${exp[@]}" --velocities 703.5 --out $e.v+ ) &
  local chain=$!
  /usr/bin/python3 -m $T "${base[@]}" "${exp[@]}" --velocities 700 --set "impact.gap=0.2475 um" --out $e.gap-
  /usr/bin/python3 -m $T "${base[@]}" "${exp[@]}" --velocities 700 --set "impact.gap=0.2525 um" --out $e.gap+
  wait $chain
  local o=runs/mixed_mode_plane_off
  $B sweep "$DECK" --methods sph --cohesion off --velocities 696.5,703.5 --resolutions 20 --out $o.v
  $B sweep "$DECK" --methods sph --cohesion off --velocities 700 --resolutions 20 \
     --set "impact.gap=0.2475 um" --out $o.gap-
  $B sweep "$DECK" --methods sph --cohesion off --velocities 700 --resolutions 20 \
     --set "impact.gap=0.2525 um" --out $o.gap+
  local L="sph exponential"
  /usr/bin/python3 -m benchmarks.analysis.mixed_mode_table --ladder "$L=$e" \
     --ladder "sph bilinear=runs/mixed_mode_plane_bilinear" \
     --ensemble "$L:v-0.5%=$e.v-" --ensemble "$L:v+0.5%=$e.v+" \
     --ensemble "$L:gap-1%=$e.gap-" --ensemble "$L:gap+1%=$e.gap+" --ensemble-velocity 700 \
     --no-cohesion deck=$o "deck=$o.r$finest" "v±0.5%=$o.v" "gap-1%=$o.gap-" "gap+1%=$o.gap+" \
     --name mixed_mode_plane --out results
}

run_mixed_mode_plane_fem() {  # the threshold study: the FEM's sigma_c*(v) in plane strain, exponential law
  # As mixed_mode_plane's exponential ladder (shear weight 1, bracket <= 1 MPa,
  # first run at 20 MPa, max_end_time 450 ns) with the FEM at r = 12 and 20,
  # 500-1000 m/s in steps of 100, then the same impacts without cohesion; each
  # run 1 thread, CS_JOBS at once.
  local T=benchmarks.analysis.traction_threshold
  /usr/bin/python3 -m $T --csbench "$B" --deck "$DECK" --jobs "${CS_JOBS:-$(nproc)}" --method fem --range 2:200 \
     --start 20 --set cohesion.shear_weight=1 --set sph.bond_area=tributary \
     --set "simulation.max_end_time=450 ns" --velocities 500,600,700,800,900,1000 --tolerance 1 \
     --set cohesion.law=exponential --resolutions 12,20 --out runs/mixed_mode_plane_fem_exp
  $B sweep "$DECK" --methods fem --cohesion off --velocities 500,600,700,800,900,1000 --resolutions 12,20 \
     --threads 1 --out runs/mixed_mode_plane_fem_off
  /usr/bin/python3 -m benchmarks.analysis.mixed_mode_table --ladder "fem exponential=runs/mixed_mode_plane_fem_exp" \
     --no-cohesion deck=runs/mixed_mode_plane_fem_off --name mixed_mode_plane_fem --out results
}

run_numerics() {    # COR and energy shares vs viscosity, switches and resolution (no cohesion)
  local v=600,780,950 args=()
  while read -r name sets; do
    eval "set_args=($sets)"
    $B sweep "$DECK" --methods sph --velocities $v --cohesion off --resolutions 12 \
       "${set_args[@]}" --out runs/numerics_$name
    args+=("$name=runs/numerics_$name")
  done <<'VARIANTS'
baseline
av_half --set sph.av_alpha=0.5 --set sph.av_beta=1
av_low --set sph.av_alpha=0.2 --set sph.av_beta=0
balsara --set sph.av_balsara=true
reflecting --set "substrate.absorbing_width=0 um"
no_artificial_stress --set sph.artificial_stress=false
VARIANTS
  $B sweep "$DECK" --methods sph --velocities 780 --cohesion off \
     --resolutions ${CS_NUMERICS_RESOLUTIONS:-12,20,30} --out runs/numerics_resolution
  args+=("resolution=runs/numerics_resolution")
  /usr/bin/python3 -m $F numerics "${args[@]}" --out results
}

# The agreement steps (SPH against FEM) live in their own file.
source scripts/agreement_steps.sh
source scripts/fem_contact_steps.sh

case "$step" in
  checkpoints) run_checkpoints ;;
  scaling) /usr/bin/python3 -m benchmarks.analysis.thread_scaling --csbench "$B" --out results/thread_scaling.md ;;
  main) run_main ;;
  geometry) run_geometry ;;
  taylor) run_taylor ;;
  all_cases) run_all_cases ;;
  cor) run_cor ;;
  figures) run_figures ;;
  convergence) run_convergence ;;
  sensitivity) run_sensitivity ;;
  threshold) run_threshold ;;
  numerics) run_numerics ;;
  mixed_mode) run_mixed_mode ;;
  mixed_mode_balsara) run_mixed_mode_balsara ;;
  mixed_mode_plane) run_mixed_mode_plane ;;
  mixed_mode_plane_fem) run_mixed_mode_plane_fem ;;
  agreement) run_agreement ;;
  agreement_plane) run_agreement_plane ;;
  agreement_conduction) run_agreement_conduction ;;
  agreement_numerics) run_agreement_numerics ;;
  segment_contact) run_segment_contact ;;
  conservative_penalty) run_conservative_penalty ;;
  energy_audit) run_energy_audit ;;
  fem_rezone) run_fem_rezone ;;
  all)  # every step, each after the ones it reads (many hours on two cores)
    run_main; run_all_cases; run_cor; run_sensitivity; run_figures; run_convergence; run_threshold
    run_numerics; run_checkpoints; /usr/bin/python3 -m benchmarks.analysis.thread_scaling --csbench "$B" --out results/thread_scaling.md
    run_geometry; run_taylor; run_mixed_mode; run_mixed_mode_balsara; run_mixed_mode_plane; run_mixed_mode_plane_fem
    run_agreement; run_agreement_plane; run_agreement_conduction; run_agreement_numerics; run_segment_contact
    run_conservative_penalty; run_energy_audit; run_fem_rezone ;;
  *) echo "usage: $0 [checkpoints|scaling|geometry|taylor|main|all_cases|cor|figures|convergence|sensitivity|threshold|numerics|mixed_mode|mixed_mode_plane|mixed_mode_plane_fem|agreement|agreement_plane|agreement_conduction|agreement_numerics|segment_contact|conservative_penalty|energy_audit|fem_rezone|all]" >&2; exit 2 ;;
esac
