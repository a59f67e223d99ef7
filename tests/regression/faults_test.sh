#!/usr/bin/env bash
# Faults a sweep must survive: a disk that fills up, and a second
# csbench writing the same --out. A file-size limit (ulimit -f, with SIGXFSZ
# ignored so that writes fail with EFBIG as on a full disk) stands in for a
# full disk without root; flock(1) holds the lock a running sweep would.
# Usage: faults_test.sh CSBENCH SOURCE_DIR WORK_DIR
set -uo pipefail
csbench=$1
deck=$2/benchmarks/cases/al_on_al_seed.toml
work=$3
rm -rf "$work" && mkdir -p "$work"
small=(--set simulation.resolution=8 --set "substrate.width=75 um" --set "substrate.depth=50 um"
       --threads 1 --force)
fail() { echo "FAIL: $*"; exit 1; }

# 1. The disk fills while frames are written (400 kB allowed, a run writes
#    1.1 MB): each run is a clean failed record, the sweep finishes, no signal.
# (The log goes through a pipe: the limit would apply to a log file too.)
( trap '' XFSZ; ulimit -f 400
  "$csbench" sweep "$deck" --velocities 600,800 --out "$work/full" "${small[@]}" ) 2>&1 \
  | cat > "$work/full.log"
rc=${PIPESTATUS[0]}
[ $rc -eq 0 ] || fail "sweep on a full disk ended with status $rc: $(tail -1 "$work/full.log")"
for v in 600 800; do
  s="$work/full/sph_v${v}_r8_coh-off/summary.json"
  [ -f "$s" ] || fail "no record for $v m/s on a full disk"
  grep -q '"status": "failed: HDF5 cannot .*disk full' "$s" || fail "record for $v m/s: $(grep status "$s")"
done
grep -q "2 runs (2 run now, 0 already complete, 2 failed)" "$work/full.log" || fail "summary line: $(tail -1 "$work/full.log")"

# 2. Nothing can be written any more: the sweep says so in one line, and the
#    sweep.csv already there is untouched.
before=$(md5sum < "$work/full/sweep.csv")
( trap '' XFSZ; ulimit -f 0
  "$csbench" sweep "$deck" --velocities 600,800,700 --out "$work/full" "${small[@]}" ) 2>&1 \
  | cat > "$work/nospace.log"
rc=${PIPESTATUS[0]}
[ $rc -eq 1 ] || fail "sweep on a disk with no space ended with status $rc"
grep -q "^csbench: error: cannot write .*sweep.csv (disk full or not writable?)$" "$work/nospace.log" \
  || fail "no one-line error: $(tail -1 "$work/nospace.log")"
[ "$(md5sum < "$work/full/sweep.csv")" = "$before" ] || fail "sweep.csv changed"

# 3. A second sweep into an --out another csbench holds stops before running anything.
mkdir -p "$work/locked"
flock "$work/.locked.lock" "$csbench" sweep "$deck" --velocities 600 --out "$work/locked" "${small[@]}" \
  > "$work/locked.log" 2>&1
rc=$?
[ $rc -eq 1 ] || fail "a sweep into a locked --out ended with status $rc"
grep -q "^csbench: error: another csbench is writing .*locked" "$work/locked.log" \
  || fail "no lock error: $(tail -1 "$work/locked.log")"
[ -z "$(ls -A "$work/locked")" ] || fail "the refused sweep wrote into the locked --out"

# 4. The same for a single run into a run directory a sweep is writing.
flock "$work/.one.lock" "$csbench" run "$deck" --velocity 600 --out "$work/one" "${small[@]}" \
  > "$work/one.log" 2>&1
rc=$?
[ $rc -eq 1 ] || fail "a run into a locked directory ended with status $rc"
grep -q "another csbench is writing .*one" "$work/one.log" || fail "no lock error: $(tail -1 "$work/one.log")"
[ ! -e "$work/one" ] && [ ! -e "$work/one.partial" ] || fail "the refused run wrote its directory"
echo "faults_test: full disk, no space and locked --out all handled"
