# The agreement steps of scripts/make_results.sh: SPH against FEM at converged
# resolution (agreement, agreement_plane, agreement_conduction,
# agreement_numerics). Sourced by make_results.sh, which sets B (the csbench
# binary) and DECK (the seed deck) and runs from the repository root.
run_agreement() {   # agreement study: SPH against FEM in RZ without cohesion, resolution ladders
  # The seed case in axisymmetry, 500-1000 m/s: SPH at r = 12, 20, 30 and 40
  # (60 at 500, 700, 900 m/s), FEM at r = 12, 20 and 40; at r = 20 (500,
  # 700, 900 m/s) the perturbation ensemble (velocity +-0.5 %, gap +-1 %) and
  # one-at-a-time variants of the numerical parameters. Two chains side by
  # side, 1 thread a run: SPH then FEM's coarse runs, and FEM at r = 40
  # (about 50 min each on the 2-core machine).
  local o=runs/agreement
  local rz=(--cohesion off --set case.geometry=axisymmetric --threads 1)
  local v3=500,700,900 vpm=497.5,502.5,696.5,703.5,895.5,904.5
  members() {       # $1 = method: the ensemble and the variants at r = 20
    local m=$1
    $B sweep "$DECK" --methods $m "${rz[@]}" --velocities $vpm --resolutions 20 --out $o/ens_${m}_v
    $B sweep "$DECK" --methods $m "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set "impact.gap=0.2475 um" --out $o/ens_${m}_gap-
    $B sweep "$DECK" --methods $m "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set "impact.gap=0.2525 um" --out $o/ens_${m}_gap+
    $B sweep "$DECK" --methods $m "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set "substrate.absorbing_width=0 um" --out $o/var_${m}_reflecting
  }
  sph_chain() {
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500:1000:100 --resolutions 12,20,30 --out $o/rz_sph
    members sph
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set sph.av_alpha=0.5 --set sph.av_beta=1 --out $o/var_sph_av_half
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set sph.contact_stiffness=2 --out $o/var_sph_contact_x2
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set sph.h_over_dx=1.6 --out $o/var_sph_h1.6
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500:1000:100 --resolutions 40 --out $o/rz_sph_r40
  }
  sph_finest() {
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities $v3 --resolutions 60 --out $o/rz_sph_r60
  }
  fem_chain() {
    $B sweep "$DECK" --methods fem "${rz[@]}" --velocities 500:1000:100 --resolutions 12,20 --out $o/rz_fem
    members fem
    $B sweep "$DECK" --methods fem "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set fem.contact_penalty=1.0 --out $o/var_fem_penalty_x2
    $B sweep "$DECK" --methods fem "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set fem.q_quadratic=0.75 --set fem.q_linear=0.03 --out $o/var_fem_q_half
    $B sweep "$DECK" --methods fem "${rz[@]}" --velocities $v3 --resolutions 20 \
       --set fem.experimental.erosion_jacobian_ratio=0.02 --set fem.experimental.erosion_dt_ratio=0.02 --out $o/var_fem_erode_later
  }
  fem_fine() {
    $B sweep "$DECK" --methods fem "${rz[@]}" --velocities 500:1000:100 --resolutions 40 --out $o/rz_fem_r40
  }
  (sph_chain; fem_chain; sph_finest) & local a_pid=$!
  fem_fine & local b_pid=$!
  wait $a_pid
  wait $b_pid
  local args=(--ladder sph=$o/rz_sph --ladder sph=$o/rz_sph_r40 --ladder sph=$o/rz_sph_r60
              --ladder fem=$o/rz_fem --ladder fem=$o/rz_fem_r40)
  local m
  for m in sph fem; do
    args+=(--ensemble "$m v±0.5%=$o/ens_${m}_v" --ensemble "$m gap-1%=$o/ens_${m}_gap-"
           --ensemble "$m gap+1%=$o/ens_${m}_gap+" --variant "$m reflecting=$o/var_${m}_reflecting")
  done
  args+=(--variant "sph α 0.5 β 1=$o/var_sph_av_half" --variant "sph contact ×2=$o/var_sph_contact_x2"
         --variant "sph h/dx 1.6=$o/var_sph_h1.6" --variant "fem penalty ×2=$o/var_fem_penalty_x2"
         --variant "fem bulk viscosity ½=$o/var_fem_q_half" --variant "fem erosion later=$o/var_fem_erode_later")
  /usr/bin/python3 -m benchmarks.analysis.agreement_table "${args[@]}" --out results --name agreement
}
run_agreement_plane() {  # agreement study in plane strain: the same ladders at 500, 700, 900 m/s
  # The seed deck as it is (plane strain), no cohesion: SPH at r = 12, 20, 30, 40,
  # FEM at r = 12, 20, 40. Two chains side by side, 1 thread a run: SPH and FEM's
  # coarse runs, and FEM at r = 40 (about 50 min each on the 2-core machine).
  local o=runs/agreement_plane v3=500,700,900
  local ps=(--cohesion off --threads 1 --velocities $v3)
  ( $B sweep "$DECK" --methods sph "${ps[@]}" --resolutions 40 --out $o/sph_r40
    $B sweep "$DECK" --methods sph "${ps[@]}" --resolutions 12,20,30 --out $o/sph ) & local a_pid=$!
  ( $B sweep "$DECK" --methods fem "${ps[@]}" --resolutions 40 --out $o/fem_r40
    $B sweep "$DECK" --methods fem "${ps[@]}" --resolutions 12,20 --out $o/fem ) & local b_pid=$!
  wait $a_pid
  wait $b_pid
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --ladder sph=$o/sph --ladder sph=$o/sph_r40 \
     --ladder fem=$o/fem --ladder fem=$o/fem_r40 --title "the seed case in plane strain, no cohesion" \
     --out results --name agreement_plane
}

run_agreement_conduction() {  # agreement study: the RZ ladders with heat conduction on
  # The seed case in axisymmetry, no cohesion, 500, 700, 900 m/s, both methods
  # conducting heat inside each body ([simulation] heat_conduction; k of the
  # library's aluminium, 237 W/(m K)): SPH at r = 12, 20, 30, 40, 60, FEM at
  # r = 12, 20, 40 and at r = 60 for CS_FEM_R60_VELOCITIES (default 500,700:
  # 10-30 min a run by machine; at 900 m/s the r = 40 mesh already tangles), SPH also
  # at r = 80 for CS_SPH_R80_VELOCITIES (default 500,700; at 700 m/s its
  # crater's peak still deepened at r = 60: 7-30 min a run); at r = 20
  # the adiabatic runs beside them (the variant "adiabatic", whose change the
  # sensitivity table shows) and the perturbation ensemble (velocity +-0.5 %,
  # gap +-1 %). Two chains side by side, 1 thread a run: FEM at r = 60, and
  # everything else.
  local o=runs/agreement_conduction v3=500,700,900
  local rz=(--cohesion off --set case.geometry=axisymmetric --threads 1 --velocities $v3)
  local on=(--set simulation.heat_conduction=true)
  local v60=${CS_FEM_R60_VELOCITIES:-500,700} v80=${CS_SPH_R80_VELOCITIES:-500,700}
  ( $B sweep "$DECK" --methods fem --cohesion off --set case.geometry=axisymmetric --threads 1 \
       --velocities "$v60" "${on[@]}" --resolutions 60 --out $o/fem_r60
    $B sweep "$DECK" --methods sph --cohesion off --set case.geometry=axisymmetric --threads 1 \
       --velocities "$v80" "${on[@]}" --resolutions 80 --out $o/sph_r80 ) & local c_pid=$!
  ( $B sweep "$DECK" --methods sph "${rz[@]}" "${on[@]}" --resolutions 12,20,30 --out $o/sph
    $B sweep "$DECK" --methods sph,fem "${rz[@]}" --resolutions 20 --out $o/adiabatic
    # The noise floor at r = 20: velocity +-0.5 %, gap +-1 %, both methods.
    $B sweep "$DECK" --methods sph,fem --cohesion off --set case.geometry=axisymmetric --threads 1 \
       "${on[@]}" --velocities 497.5,502.5,696.5,703.5,895.5,904.5 --resolutions 20 --out $o/ens_v
    $B sweep "$DECK" --methods sph,fem "${rz[@]}" "${on[@]}" --resolutions 20 \
       --set "impact.gap=0.2475 um" --out $o/ens_gap-
    $B sweep "$DECK" --methods sph,fem "${rz[@]}" "${on[@]}" --resolutions 20 \
       --set "impact.gap=0.2525 um" --out $o/ens_gap+
    $B sweep "$DECK" --methods sph "${rz[@]}" "${on[@]}" --resolutions 40 --out $o/sph_r40
    $B sweep "$DECK" --methods fem "${rz[@]}" "${on[@]}" --resolutions 12,20 --out $o/fem
    $B sweep "$DECK" --methods fem "${rz[@]}" "${on[@]}" --resolutions 40 --out $o/fem_r40
    $B sweep "$DECK" --methods sph "${rz[@]}" "${on[@]}" --resolutions 60 --out $o/sph_r60 ) & local a_pid=$!
  wait $a_pid
  wait $c_pid
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --ladder sph=$o/sph --ladder sph=$o/sph_r40 --ladder sph=$o/sph_r60 \
     --ladder sph=$o/sph_r80 --ladder fem=$o/fem --ladder fem=$o/fem_r40 --ladder fem=$o/fem_r60 \
     --variant "adiabatic=$o/adiabatic" \
     --ensemble "v±0.5%=$o/ens_v" --ensemble "gap-1%=$o/ens_gap-" --ensemble "gap+1%=$o/ens_gap+" \
     --title "the seed case in RZ, no cohesion, heat conduction on" \
     --out results --name agreement_conduction
  # Where each run's hottest points are (max T is one point's).
  /usr/bin/python3 -m benchmarks.analysis.hot_spots --runs $o/sph $o/sph_r40 $o/sph_r60 $o/sph_r80 $o/fem $o/fem_r40 $o/fem_r60 $o/adiabatic \
     --title "the RZ ladders of agreement_conduction.md" --out results/hot_spots_conduction.md
  # Whether each FEM run stayed two solid bodies in contact (the table's tangled‡).
  /usr/bin/python3 -m benchmarks.analysis.fem_interpenetration --runs $o/fem $o/fem_r40 $o/fem_r60 \
     --title "the FEM runs of agreement_conduction.md" --out results/fem_interpenetration_conduction.md
  # How thin the FEM's interface elements get against the penalty's depth.
  /usr/bin/python3 -m benchmarks.analysis.fem_interface_sheets --runs $o/fem $o/fem_r40 $o/fem_r60 \
     --title "the FEM runs of agreement_conduction.md" --out results/fem_interface_sheets_conduction.md
}

run_agreement_numerics() {  # agreement study: the numerical parameters that hold the methods apart
  # After agreement_conduction (its ladders are the baseline): RZ, no cohesion,
  # conduction on, 500, 700, 900 m/s, one parameter changed at a time:
  #  - SPH at r = 20, 30, 40, 60 with the Balsara (1995) switch, and with half
  #    the artificial viscosity (alpha = 0.5, beta = 1): does the viscosity,
  #    21 % of E0 at r = 60, hold SPH's crater and COR apart from the FEM's?
  #  - FEM with the contact penalty factor f_s = 1 and 2 (0.5 in the ladders)
  #    at r = 20, and at r = 40 at 500 m/s (where the ladder's FEM resolves its
  #    rebound) and 900 m/s (where its mesh tangles at 0.5);
  #  - the crater (SPH 6-9 % shallower where both ladders converge): FEM at
  #    r = 40 eroding earlier and later (Jacobian and step ratios 0.1 and 0.02,
  #    0.05 in the ladders), SPH at r = 40 and 60 with h/dx = 1.6 (1.3), 700
  #    and 500 m/s, and at r = 60 and 80 with the contact distance 1.25 dx
  #    (1), 700 m/s.
  # Writes agreement_numerics.md (each variant against the baseline run of its
  # resolution), with each SPH variant as SPH's ladder against the same FEM
  # agreement_balsara.* and agreement_av_half.*, and crater_conduction.md (the
  # crater in time, its floor, what the FEM's erosion removed, points through
  # the surface). Two chains side by side, 1 thread a run (about 1.3 h on the
  # 2-core machine).
  local c=runs/agreement_conduction o=runs/agreement_numerics
  [[ -d $c/fem_r40 ]] || { echo "agreement_numerics: run agreement_conduction first" >&2; exit 2; }
  local rz=(--cohesion off --set case.geometry=axisymmetric --threads 1 --velocities 500,700,900
            --set simulation.heat_conduction=true)
  penalty() {  # $1 = f_s: FEM at r = 20, and at r = 40 where the ladder's FEM resolves its
    # rebound (500 m/s) and where its mesh tangles (900 m/s)
    local f=$1 on=(--cohesion off --set case.geometry=axisymmetric --threads 1
                   --set simulation.heat_conduction=true --set fem.contact_penalty=$1)
    $B sweep "$DECK" --methods fem "${on[@]}" --velocities 500,700,900 --resolutions 20 \
       --out $o/fem_penalty$f
    $B sweep "$DECK" --methods fem "${on[@]}" --velocities 500,900 --resolutions 40 \
       --out $o/fem_penalty${f}_r40
  }
  local crater=(--cohesion off --set case.geometry=axisymmetric --threads 1
                --set simulation.heat_conduction=true)
  erosion() {  # $1 = the Jacobian and stable-step ratios of the FEM's erosion (0.05 in the ladders)
    $B sweep "$DECK" --methods fem "${crater[@]}" --velocities 700,500 --set fem.experimental.erosion_jacobian_ratio=$1 \
       --set fem.experimental.erosion_dt_ratio=$1 --resolutions 40 --out $o/fem_erosion${1}_r40
  }
  ( $B sweep "$DECK" --methods sph "${rz[@]}" --set sph.av_balsara=true --resolutions 20,30,40,60 \
       --out $o/balsara
    penalty 2
    erosion 0.02
    $B sweep "$DECK" --methods sph "${crater[@]}" --velocities 700,500 --set sph.h_over_dx=1.6 --resolutions 60 \
       --out $o/sph_h1.6_r60
  ) & local a_pid=$!
  ( $B sweep "$DECK" --methods sph "${rz[@]}" --set sph.av_alpha=0.5 --set sph.av_beta=1 \
       --resolutions 20,30,40,60 --out $o/av_half
    penalty 1
    erosion 0.1
    $B sweep "$DECK" --methods sph "${crater[@]}" --velocities 700,500 --set sph.h_over_dx=1.6 --resolutions 40 \
       --out $o/sph_h1.6_r40
    $B sweep "$DECK" --methods sph "${crater[@]}" --velocities 700 --set sph.contact_distance=1.25 \
       --resolutions 60 --out $o/sph_cd1.25_r60
    $B sweep "$DECK" --methods sph "${crater[@]}" --velocities 700 --set sph.contact_distance=1.25 \
       --resolutions 80 --out $o/sph_cd1.25_r80
  ) & local b_pid=$!
  wait $a_pid
  wait $b_pid
  local fem=(--ladder fem=$c/fem --ladder fem=$c/fem_r40 --ladder fem=$c/fem_r60)
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --variants-only --ladder sph=$c/sph --ladder sph=$c/sph_r40 \
     --ladder sph=$c/sph_r60 --ladder sph=$c/sph_r80 "${fem[@]}" --variant "SPH Balsara switch=$o/balsara" \
     --variant "SPH α 0.5, β 1=$o/av_half" --variant "FEM contact penalty 1=$o/fem_penalty1" \
     --variant "FEM contact penalty 1=$o/fem_penalty1_r40" --variant "FEM contact penalty 2=$o/fem_penalty2" \
     --variant "FEM contact penalty 2=$o/fem_penalty2_r40" --variant "FEM erosion 0.02=$o/fem_erosion0.02_r40" \
     --variant "FEM erosion 0.1=$o/fem_erosion0.1_r40" --variant "SPH h/dx 1.6=$o/sph_h1.6_r40" \
     --variant "SPH h/dx 1.6=$o/sph_h1.6_r60" --variant "SPH contact distance 1.25=$o/sph_cd1.25_r60" \
     --variant "SPH contact distance 1.25=$o/sph_cd1.25_r80" \
     --title "the seed case in RZ, no cohesion, heat conduction on" --out results --name agreement_numerics
  # Where the craters part: each ladder and variant's crater in time (csbench
  # measure), its floor, what the FEM's erosion removed, points through the surface.
  local cr=(--csbench "$B" --deck "$DECK" --set case.geometry=axisymmetric)
  /usr/bin/python3 -m benchmarks.analysis.crater_study "${cr[@]}" --run SPH=$c/sph --run SPH=$c/sph_r40 --run SPH=$c/sph_r60 \
     --run SPH=$c/sph_r80 \
     --run FEM=$c/fem --run FEM=$c/fem_r40 --run FEM=$c/fem_r60 --run "SPH Balsara switch=$o/balsara" \
     --run "SPH α 0.5, β 1=$o/av_half" --run "SPH h/dx 1.6=$o/sph_h1.6_r40" --run "SPH h/dx 1.6=$o/sph_h1.6_r60" \
     --run "SPH contact distance 1.25=$o/sph_cd1.25_r60" --run "SPH contact distance 1.25=$o/sph_cd1.25_r80" \
     --run "FEM contact penalty 1=$o/fem_penalty1_r40" \
     --run "FEM contact penalty 2=$o/fem_penalty2_r40" --run "FEM erosion 0.02=$o/fem_erosion0.02_r40" \
     --run "FEM erosion 0.1=$o/fem_erosion0.1_r40" \
     --title "the RZ runs of agreement_conduction.md and agreement_numerics.md" --out results/crater_conduction.md
  # Each SPH variant as SPH's ladder: its order, Richardson estimate and its
  # difference from the (unchanged) FEM. No ensemble: its SPH members ran
  # without the variant, so they are no noise floor of it (and the variants'
  # table uses none).
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --ladder sph=$o/balsara "${fem[@]}" \
     --title "the seed case in RZ, no cohesion, heat conduction on, SPH with the Balsara switch" \
     --out results --name agreement_balsara --step agreement_numerics
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --ladder sph=$o/av_half "${fem[@]}" \
     --title "the seed case in RZ, no cohesion, heat conduction on, SPH with α = 0.5, β = 1" \
     --out results --name agreement_av_half --step agreement_numerics
}

run_segment_contact() {  # agreement study: SPH's ladders with the segment backstop behind its pair contact
  # After agreement_conduction (its ladders are the baseline and its FEM the
  # reference): RZ, no cohesion, conduction on, [sph] segment_contact on, SPH at
  # r = 12, 20, 30, 40, 60 (500, 700, 900 m/s) and r = 80 (CS_SPH_R80_VELOCITIES,
  # default 500,700), as agreement_conduction's SPH ladder. Where the pairs
  # let powder particles through the stretched surface (results/README.md
  # item 14), the backstop holds them. Writes agreement_segment.{md,csv,png}
  # (the backstop's ladder as SPH's, against the same FEM), segment_contact.md
  # (each run against the baseline run of its resolution) and
  # segment_contact_crater.md (the crater in time, the peak along the ladders,
  # the points through the surface), contact_tail.md (how much of each contact
  # time is a tail of a few pairs); at r = 60 the Balsara switch and half
  # the viscosity without and with the backstop; and the Balsara switch with
  # the backstop as a ladder of its own (r = 20, 30, 40, 60 and 80 for
  # CS_SPH_R80_VELOCITIES) against the same FEM, agreement_balsara_segment.*
  # (results/README.md item 16). Two chains side by side, 1 thread a run.
  local c=runs/agreement_conduction o=runs/segment_contact v80=${CS_SPH_R80_VELOCITIES:-500,700}
  [[ -d $c/fem_r40 ]] || { echo "segment_contact: run agreement_conduction first" >&2; exit 2; }
  local rz=(--cohesion off --set case.geometry=axisymmetric --threads 1 --set simulation.heat_conduction=true
            --set sph.segment_contact=true)
  ( $B sweep "$DECK" --methods sph "${rz[@]}" --velocities "$v80" --resolutions 80 --out $o/sph_r80
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500,700,900 --resolutions 12,20,30 --out $o/sph
  ) & local a_pid=$!
  ( $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500,700,900 --resolutions 60 --out $o/sph_r60
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500,700,900 --resolutions 40 --out $o/sph_r40
  ) & local b_pid=$!
  wait $a_pid
  wait $b_pid
  # Less viscosity with the surface held: agreement_numerics' Balsara and
  # half-viscosity runs at r = 60 (the same sweeps into the same directories)
  # beside the same with the backstop. Item 14 found them passing 5-57
  # particles through the surface.
  local n=runs/agreement_numerics
  local nv=(--cohesion off --set case.geometry=axisymmetric --threads 1 --velocities 500,700,900
            --set simulation.heat_conduction=true)
  ( $B sweep "$DECK" --methods sph "${nv[@]}" --set sph.av_balsara=true --resolutions 60 --out $n/balsara
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities "$v80" --set sph.av_balsara=true \
       --resolutions 80 --out $o/balsara_r80 ) & a_pid=$!
  ( $B sweep "$DECK" --methods sph "${nv[@]}" --set sph.av_alpha=0.5 --set sph.av_beta=1 --resolutions 60 \
       --out $n/av_half
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500,700,900 --set sph.av_alpha=0.5 --set sph.av_beta=1 \
       --resolutions 60 --out $o/av_half_r60
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500,700,900 --set sph.av_balsara=true \
       --resolutions 60 --out $o/balsara_r60
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500,700,900 --set sph.av_balsara=true \
       --resolutions 20,30,40 --out $o/balsara ) & b_pid=$!
  wait $a_pid
  wait $b_pid
  # Without the artificial stress (Gray et al. 2001), whose work the viscous
  # column holds and which turns negative with the Balsara switch: with the
  # full viscosity at 700 m/s, with the switch at 500 and 700 m/s (r = 40, 60, 80).
  ( $B sweep "$DECK" --methods sph "${rz[@]}" --set sph.artificial_stress=false --velocities 700 \
       --resolutions 20,40,60 --out $o/no_as ) & a_pid=$!
  ( $B sweep "$DECK" --methods sph "${rz[@]}" --velocities 500,700 --set sph.av_balsara=true \
       --set sph.artificial_stress=false --resolutions 40,60 --out $o/balsara_no_as
    $B sweep "$DECK" --methods sph "${rz[@]}" --velocities "$v80" --set sph.av_balsara=true \
       --set sph.artificial_stress=false --resolutions 80 --out $o/balsara_no_as_r80 ) & b_pid=$!
  wait $a_pid
  wait $b_pid
  # The backstop's ladders, with the full viscosity and with the Balsara switch.
  local seg=(--ladder sph=$o/sph --ladder sph=$o/sph_r40 --ladder sph=$o/sph_r60 --ladder sph=$o/sph_r80)
  local bal=(--ladder sph=$o/balsara --ladder sph=$o/balsara_r60 --ladder sph=$o/balsara_r80)
  local fem=(--ladder fem=$c/fem --ladder fem=$c/fem_r40 --ladder fem=$c/fem_r60)
  local t="the seed case in RZ, no cohesion, heat conduction on"
  /usr/bin/python3 -m benchmarks.analysis.agreement_table "${seg[@]}" "${fem[@]}" --title "$t, SPH with the segment backstop" \
     --out results --name agreement_segment --step segment_contact
  /usr/bin/python3 -m benchmarks.analysis.agreement_table "${bal[@]}" "${fem[@]}" \
     --title "$t, SPH with the Balsara switch and the segment backstop" \
     --out results --name agreement_balsara_segment --step segment_contact
  local variants=()
  for d in sph sph_r40 sph_r60 sph_r80; do variants+=(--variant "SPH segment contact=$o/$d"); done
  variants+=(--variant "SPH Balsara switch=$n/balsara")
  for d in balsara_r60 balsara balsara_r80; do variants+=(--variant "SPH Balsara switch, segment contact=$o/$d"); done
  variants+=(--variant "SPH α 0.5, β 1=$n/av_half" --variant "SPH α 0.5, β 1, segment contact=$o/av_half_r60")
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --variants-only --ladder sph=$c/sph --ladder sph=$c/sph_r40 \
     --ladder sph=$c/sph_r60 --ladder sph=$c/sph_r80 "${variants[@]}" \
     --title "$t, SPH with the segment backstop" --out results --name segment_contact
  # The artificial stress against the backstop's ladders with and without the switch.
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --variants-only "${seg[@]}" \
     --variant "SPH no artificial stress=$o/no_as" \
     --title "$t, SPH with the segment backstop, without artificial stress" \
     --out results --name artificial_stress --step segment_contact
  /usr/bin/python3 -m benchmarks.analysis.agreement_table --variants-only "${bal[@]}" \
     --variant "SPH Balsara switch, no artificial stress=$o/balsara_no_as" \
     --variant "SPH Balsara switch, no artificial stress=$o/balsara_no_as_r80" \
     --title "$t, SPH with the Balsara switch and the segment backstop, without artificial stress" \
     --out results --name artificial_stress_balsara --step segment_contact
  local runs=()
  for d in sph sph_r40 sph_r60 sph_r80; do runs+=(--run "SPH=$o/$d" --run "SPH pairs only=$c/$d"); done
  runs+=(--run "SPH Balsara switch=$n/balsara" --run "SPH Balsara switch, segment contact=$o/balsara"
         --run "SPH Balsara switch, segment contact=$o/balsara_r60"
         --run "SPH Balsara switch, segment contact=$o/balsara_r80"
         --run "SPH α 0.5, β 1=$n/av_half" --run "SPH α 0.5, β 1, segment contact=$o/av_half_r60")
  /usr/bin/python3 -m benchmarks.analysis.crater_study --csbench "$B" --deck "$DECK" --set case.geometry=axisymmetric \
     "${runs[@]}" --run FEM=$c/fem --run FEM=$c/fem_r40 --run FEM=$c/fem_r60 \
     --title "SPH with the segment backstop (SPH) and without it (SPH pairs only)" \
     --out results/segment_contact_crater.md
  # How much of each contact time is a tail of a few lingering pairs.
  /usr/bin/python3 -m benchmarks.analysis.contact_tail --runs $o/sph $o/sph_r40 $o/sph_r60 $o/sph_r80 $c/sph $c/sph_r40 \
     $c/sph_r60 $c/sph_r80 $o/balsara $o/balsara_r60 $o/balsara_r80 $c/fem $c/fem_r40 $c/fem_r60 \
     --title "SPH with the backstop (segment_contact/), SPH pairs only and FEM (agreement_conduction/)" \
     --out results/contact_tail.md
}

run_fem_rezone() {  # the FEM at the jet: the FEM's RZ ladder with its rezone ([fem] rezone)
  # agreement_conduction's FEM runs again with [fem] rezone = true (interval 10
  # steps, quality 0.3): r = 20 and 40 at 500, 700, 900 m/s, r = 60 at
  # CS_FEM_R60_VELOCITIES (default 500). Then the table against the default
  # runs (run agreement_conduction first), and the interface sheets and
  # interpenetration of the rezoned runs. 1 thread a run, one after another.
  local o=runs/rezone d=runs/agreement_conduction
  local c=(--methods fem --cohesion off --set case.geometry=axisymmetric --threads 1
           --set simulation.heat_conduction=true --set fem.experimental.rezone=true)
  $B sweep "$DECK" "${c[@]}" --velocities 500,700,900 --resolutions 20,40 --out $o/fem
  $B sweep "$DECK" "${c[@]}" --velocities "${CS_FEM_R60_VELOCITIES:-500}" --resolutions 60 --out $o/fem_r60
  /usr/bin/python3 -m benchmarks.analysis.fem_rezone_table --default $d/fem $d/fem_r40 $d/fem_r60 \
     --rezone $o/fem $o/fem_r60 --out results/fem_rezone.md
  /usr/bin/python3 -m benchmarks.analysis.fem_interface_sheets --runs $o/fem $o/fem_r60 \
     --title "with the rezone" --out results/fem_interface_sheets_rezone.md
  /usr/bin/python3 -m benchmarks.analysis.fem_interpenetration --runs $o/fem $o/fem_r60 \
     --title "with the rezone" --out results/fem_interpenetration_rezone.md
}
