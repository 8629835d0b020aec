#!/usr/bin/env bash
# One writer per cube on any file system, and a cube that can be watched while it is written. With
# HDF5's own file locking off (HDF5_USE_FILE_LOCKING=FALSE, as on Lustre and NFS sites):
#   - a second `run --resume` (or a plain run) of a cube being written is refused, exit 2, with the
#     holder's pid and host;
#   - `inspect` of that cube reports the progress from its journal and reads its latest snapshot,
#     which xarray opens too;
#   - the writer finishes untouched, and leaves no lock, snapshot or reserve behind;
#   - a writer killed by SIGKILL leaves no lock that blocks a resume.
# References: the holder's own pid and host; the cases its journal commits.
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"
trap 'kill -9 $(jobs -p) 2>/dev/null; rm -rf "$TMP"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../support/cheap_case.sh"
export HDF5_USE_FILE_LOCKING=FALSE
cd "$TMP"
cat >spec.toml <<'TOML'
[sweep]
name = "watched"
[base]
solver.periodic_tol = 1e-3
solver.trim_tol = 1e-3
[axes]
"flight.mu" = [0.2, 0.25, 0.3, 0.35]
"flight.CW" = [0.0045, 0.005]
TOML
committed() {  # cases the journal of cube $1 commits (its first line is the header)
  if [ -f "$1.journal" ]; then echo $(($(wc -l <"$1.journal") - 1)); else echo 0; fi
}
has_committed() { [ "$(committed "$1")" -ge 1 ]; }
wait_for() {  # $1: seconds, $2...: a command that must succeed
  local limit=$1
  shift
  for _ in $(seq 1 $((limit * 20))); do
    "$@" && return 0
    sleep 0.05
  done
  return 1
}

"$BIN" run spec.toml -o w.h5 --threads 1 --snapshot-every 0.3 >w.out 2>w.err &
pid=$!
wait_for 60 has_committed w.h5 || fail "the first run committed nothing: $(cat w.err)"

"$BIN" run spec.toml -o w.h5 --resume >second.out 2>second.err
st=$?
[ $st -eq 2 ] || fail "a second writer: exit $st, expected 2: $(cat second.err)"
grep -q "in use by pid $pid on host $(hostname)" second.err || fail "a second writer: $(cat second.err)"
"$BIN" run spec.toml -o w.h5 >plain.out 2>plain.err
[ $? -eq 2 ] && grep -q "in use by pid $pid" plain.err || fail "a plain second run: $(cat plain.err)"

# The same cube under another name (a symbolic link), and with its lock file deleted by a cleanup:
# still refused.
ln -s w.h5 alias.h5
"$BIN" run spec.toml -o alias.h5 --resume >alias.out 2>alias.err
[ $? -eq 2 ] && grep -q "in use by pid $pid" alias.err || fail "a second writer through a symlink: $(cat alias.err)"
[ -e alias.h5.lock ] && fail "the symlink got a lock file of its own"
mv w.h5.lock moved.lock
"$BIN" run spec.toml -o w.h5 --resume >nolock.out 2>nolock.err
st=$?
mv moved.lock w.h5.lock
[ $st -eq 2 ] && grep -q "holds its journal" nolock.err || fail "a second writer without the lock file: $(cat nolock.err)"

"$BIN" inspect w.h5 >busy.txt 2>&1 || fail "inspect of a cube being written exited $?: $(cat busy.txt)"
grep -q "is being written by pid $pid" busy.txt || fail "inspect does not name the writer: $(cat busy.txt)"
grep -q "progress (from its journal): [1-8] of 8 cases committed" busy.txt || fail "inspect progress: $(cat busy.txt)"
wait_for 60 test -f w.h5.snapshot || fail "no snapshot while the run goes on"
$PY - <<'PY' || fail "the snapshot cannot be read"
import xarray as xr
ds = xr.open_dataset("w.h5.snapshot", engine="h5netcdf")
assert (ds["case_status"].values == 0).sum() >= 1, ds["case_status"].values
PY
wait $pid || fail "the first run exited $? after a second writer was refused: $(cat w.err)"
for f in w.h5.lock w.h5.snapshot w.h5.reserve; do [ -e $f ] && fail "$f left behind"; done
"$BIN" inspect w.h5 >done.txt || fail "inspect after the run"
grep -q "ok 8" done.txt || fail "the run did not complete: $(cat done.txt)"

# SIGKILL: the kernel drops the lock with the process; the lock file left behind does not block.
# This needs only a run that has committed a case and has one left: four cases at the resolution of
# tests/support/cheap_case.sh, each trimmed from its own guess (~0.15 s a case in Release on a fast
# machine: with two, the second was done before the kill), ~3 s under TSan.
cat >kill.toml <<TOML
[sweep]
name = "killed"
[base]
$(cheap_base)
[axes]
"flight.mu" = [0.2, 0.25, 0.3, 0.35]
TOML
"$BIN" run kill.toml -o k.h5 --threads 1 >/dev/null 2>&1 &
pid=$!
wait_for 60 has_committed k.h5 || fail "the run to kill committed nothing"
kill -9 $pid
wait $pid 2>/dev/null
[ -e k.h5.lock ] || fail "expected the killed run's lock file to be left behind"
"$BIN" run kill.toml -o k.h5 --resume >/dev/null 2>k.err || fail "resume after a SIGKILL exited $?: $(cat k.err)"
"$BIN" inspect k.h5 >k.txt || fail "inspect after the resume"
grep -q "ok 4" k.txt || fail "the resume did not complete the killed run: $(cat k.txt)"
exit 0
