#!/usr/bin/env bash
# The SPH step against what this machine can do: the seed case at
# r = 40 (80 497 particles, 780 m/s, 40 ns, no frames) through csbench, and the
# minimal 2D solid SPH step of ../shared/tools/sph_speed_of_light (its `half`
# variant on 80 089 particles, h = 1.3 dx, the seed's h/dx) built from there
# into the build tree, both in this one script on the same thread counts. It
# prints particle-steps per second of each and their ratio. The reference is a
# measurement tool outside this repository: where it is absent (a clone
# without ../shared) the script says so and exits 0.
# It also prints the ratio per pair interaction: the particle-steps weighted by
# the Verlet-list entries (our velocity-gradient pass, skin included) and by
# the neighbours inside 2h (our momentum pass), against the reference's
# neighbours in 2h (all its passes).
#   benchmarks/peer/sph_speed_of_light/run_ratio.sh BUILD_DIR [THREADS="1 2"] [RESOLUTION=40]
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=$(cd "${1:?build directory (with benchmarks/csbench)}" && pwd)
threads=${2:-1 2}
res=${3:-40}
ref_src=${CS_SPEED_OF_LIGHT:-$root/../shared/tools/sph_speed_of_light}
if [[ ! -f "$ref_src/sph_sol.cpp" ]]; then
  echo "no reference step at $ref_src (it is not part of this repository): nothing to compare"
  exit 0
fi
export OMP_WAIT_POLICY=passive  # a spinning runtime steals the other code's core
ref_build=$build/peer/sph_speed_of_light
# The reference's fullbuf copy and fullvec variant call AVX-512 intrinsics; on a
# CPU without AVX-512 (this project's CI machines have been Zen 3 and Zen 5)
# avx512_shim.h maps them onto generic vectors so that it compiles unmodified.
# The timed `half` variant calls none of them.
shim=()
grep -qw avx512f /proc/cpuinfo || shim=(-DCMAKE_CXX_FLAGS="-include $root/benchmarks/peer/sph_speed_of_light/avx512_shim.h -Wno-psabi")
cmake -S "$ref_src" -B "$ref_build" -DCMAKE_BUILD_TYPE=Release "${shim[@]}" >/dev/null
cmake --build "$ref_build" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for t in $threads; do
  OMP_NUM_THREADS=$t "$ref_build/sph_sol" 80089 "$t" half 200 > "$work/ref$t.txt"
  OMP_NUM_THREADS=$t "$build/benchmarks/csbench" run "$root/benchmarks/cases/al_on_al_seed.toml" \
    --method sph --velocity 780 --resolution "$res" --threads "$t" \
    --set "simulation.end_time=40 ns" --set output.frames=0 --out "$work/r$t" --json \
    > "$work/r$t.json" 2> "$work/r$t.log" || true  # 40 ns ends "unresolved": the rate is what counts
  [[ -s "$work/r$t.json" ]] || { tail -3 "$work/r$t.log" >&2; exit 1; }
  /usr/bin/python3 - "$work/r$t.json" "$work/ref$t.txt" "$work/r$t.log" "$t" <<'PY'
import json, re, sys
r, t = json.load(open(sys.argv[1])), int(sys.argv[4])
ref_out, log = open(sys.argv[2]).read(), open(sys.argv[3]).read()
ref = float(re.search(r"=> ([0-9.e+]+) particle-steps/s", ref_out).group(1))
# The reference counts its neighbours with the particle itself; its pair terms are the others.
ref_nb = float(re.search(r"avg neighbours \(r<2h, incl. self\) ([0-9.]+)", ref_out).group(1)) - 1.0
m = re.search(r"([0-9.]+) Verlet-list entries, ([0-9.]+) neighbours inside", log)
ours = r["point_steps_per_s"]
print(f"{t} thread(s): coldspraybench {ours:.3g} particle-steps/s ({r['n_points']} particles, "
      f"{r['n_steps']} steps), reference half {ref:.3g}: ratio {ours / ref:.2f}")
if m:
    listed, inside = float(m.group(1)), float(m.group(2))
    print(f"  per pair: {listed:.1f} list entries and {inside:.1f} neighbours in 2h per particle "
          f"(reference {ref_nb:.1f}): ratio {ours * listed / (ref * ref_nb):.2f} per list entry, "
          f"{ours * inside / (ref * ref_nb):.2f} per neighbour")
PY
done
