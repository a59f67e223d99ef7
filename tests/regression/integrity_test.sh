#!/usr/bin/env bash
# Nothing of the user's is lost, nothing read back is trusted blindly: one
# reproducer per class of defect a hostile user found, each of which must give
# a one-line error (or the right result) and leave every file as it was.
# Usage: integrity_test.sh CSBENCH SOURCE_DIR WORK_DIR
set -uo pipefail
csbench=$(realpath "$1")
deck=$2/benchmarks/cases/al_on_al_seed.toml
work=$(realpath -m "$3")
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
small=(--set simulation.resolution=8 --set "substrate.width=75 um" --set "substrate.depth=50 um"
       --set output.frames=2 --threads 1)
fail() { echo "FAIL: $*"; exit 1; }
# refuses PATTERN CMD...: the command ends rc 1 (no signal) with one stderr line matching PATTERN.
refuses() {
  local pattern=$1; shift
  timeout 60 "$@" > out.log 2> err.log
  local rc=$?
  [ $rc -eq 1 ] || fail "'$*' ended with status $rc: $(tail -2 err.log)"
  [ "$(wc -l < err.log)" -eq 1 ] || fail "'$*' wrote more than one line: $(cat err.log)"
  grep -qE "^csbench: error: .*$pattern" err.log || fail "'$*': $(cat err.log)"
}

# 1. --out is csbench's alone: a folder with a user's file, or a file, is refused untouched.
mkdir thesis && echo x > thesis/thesis.tex
refuses "thesis: holds files csbench did not write" "$csbench" run "$deck" "${small[@]}" --out thesis
[ "$(ls -A thesis)" = "thesis.tex" ] || fail "run --out touched a user's folder: $(ls -A thesis)"
echo notes > notes.txt
refuses "notes.txt: exists and is not a directory" "$csbench" run "$deck" "${small[@]}" --out notes.txt
[ "$(cat notes.txt)" = notes ] || fail "run --out changed a user's file"
refuses "thesis: holds files csbench did not write" "$csbench" sweep "$deck" "${small[@]}" \
  --velocities 600 --out thesis
# A run directory csbench made is replaced by the next run into it.
"$csbench" run "$deck" "${small[@]}" --out mine > /dev/null 2>&1 || fail "a run into a new --out failed"
"$csbench" run "$deck" "${small[@]}" --out mine > /dev/null 2>&1 || fail "a rerun into its own --out failed"

# 2. "o/" and "o" are one directory: one lock, one staging folder.
"$csbench" run "$deck" "${small[@]}" --out trail/ > /dev/null 2>&1 || fail "run --out trail/ failed"
[ -f trail/summary.json ] && [ ! -e trail/.partial ] || fail "run --out trail/ did not land in trail"
mkdir -p locked
flock .locked.lock "$csbench" sweep "$deck" "${small[@]}" --velocities 600 --out locked/ > /dev/null 2> err.log
grep -q "another csbench is writing" err.log || fail "the lock of 'locked' did not hold for 'locked/'"

# 3. Run names from the exact velocity: 600 and 600.0001 are two runs.
"$csbench" sweep "$deck" "${small[@]}" --velocities 600,600.0001 --out near > out.log 2>&1 \
  || fail "sweep of two near velocities failed"
[ -d near/sph_v600_r8_coh-off ] && [ -d near/sph_v600.0001_r8_coh-off ] || fail "names collide: $(ls near)"
[ "$(grep -c '^sph,' near/sweep.csv)" -eq 2 ] || fail "sweep.csv has not two rows"

# 4. Empty sweeps are errors and leave the table there alone.
before=$(md5sum < near/sweep.csv)
refuses "--methods '' lists no method" "$csbench" sweep "$deck" "${small[@]}" --methods "" --out near
refuses "--cohesion ',' lists neither" "$csbench" sweep "$deck" "${small[@]}" --cohesion "," --out near
refuses "impact.velocities: lists no velocity" "$csbench" sweep "$deck" "${small[@]}" \
  --set "impact.velocities=[]" --out near
[ "$(md5sum < near/sweep.csv)" = "$before" ] || fail "an empty sweep replaced sweep.csv"

# 5. Bounds that cannot be bypassed: refused by check and by run, at once.
for set in 'simulation.end_time="1e-300 s"' 'sph.fixed_time_step="1e-20 s"' 'sph.cfl=1e-300' \
           'fem.cfl=1e-300' 'substrate.depth="1 nm"' 'impact.gap="1e308 m"' \
           'output.frames=2147483647'; do
  method=sph; case $set in fem.*) method=fem ;; esac
  refuses "" "$csbench" check "$deck" --set "$set"
  refuses "" "$csbench" run "$deck" --method $method --set "$set" --out bound
done
refuses "substrate.depth: 1e-15 m is thinner than two lattice spacings" "$csbench" check "$deck" \
  --set 'substrate.width="1000 m"' --set 'substrate.depth="1e-15 m"'

# 6. Special files as decks; every CLI error in one line.
refuses "/dev/zero: \(file\): the deck is not a regular file" "$csbench" check /dev/zero
mkfifo fifo.toml
refuses "fifo.toml: \(file\): the deck is not a regular file" "$csbench" check fifo.toml
refuses "--set a.b: expected section.key=value" "$csbench" check "$deck" --set a.b
refuses "File is actually a directory" "$csbench" check "$work"
refuses "--threads: Value -5 not in range" "$csbench" run "$deck" --threads -5

# 7. A failed restart keeps its checkpoint; --restart works from any directory
#    and refuses another method.
# killed_after_checkpoint METHOD DIR: a run killed once its first checkpoint is on disk.
killed_after_checkpoint() {
  "$csbench" run "$deck" --method "$1" "${small[@]}" --set simulation.resolution=12 \
    --set simulation.settle_time=0 --velocity 700 --checkpoint-every "10 ns" --out "$2" > /dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 600); do [ -f "$2.partial/checkpoint.h5" ] && break; sleep 0.05; done
  kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
  [ -f "$2.partial/checkpoint.h5" ] || fail "no $1 checkpoint to restart from"
}
killed_after_checkpoint sph long
cp -r long.partial pristine.partial
refuses "the checkpoint is of a sph run, not fem" "$csbench" run --restart long --method fem
rm long.partial/frames.h5
"$csbench" run --restart long > /dev/null 2> err.log && fail "a restart without its frames succeeded"
[ -f long.partial/checkpoint.h5 ] || fail "a failed restart destroyed the checkpoint"
grep -q '"status": "failed' long/summary.json || fail "the failed restart left no failed record"
rm -rf long.partial && cp -r pristine.partial long.partial
(cd / && "$csbench" run --restart "$work/long" > /dev/null 2> "$work/err.log") \
  || fail "restart from another directory: $(tail -1 err.log)"
grep -q '"status": "ok"' long/summary.json || fail "the restarted run is not ok"

# 8. A checkpoint edited or damaged is refused in one line, and stays.
for edit in "f['run.threads'][0] = 100000" "f['loop.every'][0] = 0" \
            "f['sph.neighbors.count'][0] = -7" "f['run.deck_file'][...] = 0"; do
  rm -rf edited edited.partial && cp -r pristine.partial edited.partial
  /usr/bin/python3 -c "import h5py
with h5py.File('edited.partial/checkpoint.h5', 'r+') as f: $edit" || fail "h5py could not edit"
  refuses "does not match its checksum" "$csbench" run --restart edited
  [ -f edited.partial/checkpoint.h5 ] || fail "a refused checkpoint was removed"
done

# 8b. One crafted with its checksum recomputed must still fit the run.
killed_after_checkpoint fem fem_long
mv fem_long.partial fem_pristine.partial
for edit in "pristine:sph.neighbors.list:0:1000000000" "pristine:sph.neighbors.count:0:-7" \
            "pristine:sph.contact.pairs.a:0:1000000000" "fem_pristine:fem.adjacency.item:3:255" \
            "fem_pristine:fem.contact.segments.1:3:255"; do
  rm -rf crafted crafted.partial && cp -r "${edit%%:*}.partial" crafted.partial
  crafted=$(/usr/bin/python3 - "${edit#*:}" << 'EOF'
import hashlib, sys
import h5py, numpy as np
name, index, value = sys.argv[1].split(":")
with h5py.File("crafted.partial/checkpoint.h5", "r+") as f:
    d = f[name]
    data = d[()]
    if data.size:
        data[int(index)] = int(value)
        d[...] = data
        d.attrs.modify("sha256", np.bytes_(hashlib.sha256(data.tobytes()).hexdigest()))
    print("crafted" if data.size else "empty")
EOF
)
  [ "$crafted" = crafted ] || fail "could not craft $edit ($crafted)"
  refuses "checkpoint\.h5: (sph|fem)\.[a-z_.]+ (names no|has a count outside)" \
    "$csbench" run --restart crafted
done

# 9. Records read back strictly; a status with '|' and a newline stays one cell.
for v in 700 800; do
  mkdir -p recs/sph_v${v}_r8_coh-off && cp mine/summary.json recs/sph_v${v}_r8_coh-off/
done
/usr/bin/python3 - << 'EOF' || fail "could not edit the records"
import json
for v, edit in ((700, {"resolution": 8.9}), (800, {"velocity_m_s": 800.0, "status": "failed: a | b\nc"})):
    p = f"recs/sph_v{v}_r8_coh-off/summary.json"
    r = json.load(open(p))
    r.update(edit)
    json.dump(r, open(p, "w"))
EOF
"$csbench" compare recs --out cmp > /dev/null 2> err.log || fail "compare failed: $(tail -1 err.log)"
grep -q "resolution is not a whole number" cmp/comparison.md || fail "resolution 8.9 was read as a record"
grep -qF '| failed: a \| b c |' cmp/comparison.md || fail "the status broke the table: $(grep 'a ' cmp/comparison.md)"
"$csbench" measure mine "$deck" "${small[@]:0:4}" > /dev/null 2> err.log \
  && fail "measure accepted a deck of another --set than the run's"
grep -q "the run was made with another deck or --set" err.log || fail "measure: $(cat err.log)"

echo "integrity_test: every reproducer refused in one line, nothing of the user's touched"
