#!/usr/bin/env bash
# Shards (`run --shard K/N`) and `merge`: four shards of a plan whose two prerequisite groups are split
# (each shard computes its group's prerequisite again), merged, give the cube of the whole plan run
# on one machine, bit for bit (every variable but the wall times); a merge with a shard missing
# reports its cases (text and --json) and exits 3, writing nothing unless --allow-missing, which
# leaves them pending; a shard given twice, a whole-plan cube, shards of another N, a shard a run
# still holds and a resume of another shard's cube are refused (exit 2). `plan --shards N` prints the split.
# References: the one-machine run of the same spec; the partition's definition (each case once).
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"
. "$(dirname "${BASH_SOURCE[0]}")/../support/cheap_case.sh"
cat >"$TMP/spec.toml" <<TOML
[sweep]
name = "test-shards"
study = "baseline"
output = "shards.h5"

[base]
$(cheap_base)

[axes]
"flight.mu" = [0.25, 0.3]
"blade.torsion_frequency" = [3.8, 4.0, 4.2]
TOML
cd "$TMP"
"$BIN" plan spec.toml --shards 4 >plan.txt || fail "plan --shards exited $?"
grep -q "shard 3: " plan.txt && grep -q "2 groups split" plan.txt || fail "plan --shards: $(cat plan.txt)"

"$BIN" run spec.toml -o whole.h5 --threads 2 >/dev/null 2>&1 || fail "whole run exited $?"
for k in 0 1 2 3; do
  "$BIN" run spec.toml --shard $k/4 --threads 1 >run$k.out 2>run$k.err || fail "shard $k exited $?: $(tail -3 run$k.err)"
  [ -f "shards.shard-$k-of-4.h5" ] || fail "shard $k wrote no shards.shard-$k-of-4.h5: $(ls)"
done
# Each shard holds its own cases only; together every case once.
$PY - <<'PY' || fail "the shards do not partition the plan"
import h5py, numpy as np
held = sum((h5py.File(f"shards.shard-{k}-of-4.h5", "r")["case_status"][...] != 2).astype(int) for k in range(4))
assert (held == 1).all(), held
PY
"$BIN" run spec.toml --shard 1/4 -o shards.shard-0-of-4.h5 --resume >/dev/null 2>resume.err \
  && fail "resuming shard 0's cube as shard 1 was accepted"
grep -q "another plan" resume.err || fail "resume of another shard: $(cat resume.err)"

"$BIN" merge merged.h5 shards.shard-{0,1,2,3}-of-4.h5 >merge.out 2>merge.err || fail "merge exited $?: $(cat merge.err)"
grep -q "cases: 6 (ok 6, failed 0, missing 0, duplicated 0)" merge.out || fail "merge report: $(cat merge.out)"
$PY - <<'PY' || fail "the merged cube differs from the one-machine run"
import numpy as np
import xarray as xr
a, b = xr.open_dataset("whole.h5", engine="h5netcdf"), xr.open_dataset("merged.h5", engine="h5netcdf")
assert set(a.data_vars) == set(b.data_vars)
for v in a.data_vars:
    if v == "wall_time_s":
        continue
    x, y = a[v].values, b[v].values
    if x.dtype.kind in "fiu":
        assert x.dtype == y.dtype and x.tobytes() == y.tobytes(), v  # bit for bit, NaNs included
    else:
        assert (x == y).all(), v
assert a.attrs["plan_fingerprint"] == b.attrs["plan_fingerprint"]
assert b.attrs["merged_shard_count"] == "4" and b.attrs["merged_shards"].count("shards.shard-") == 4
PY

# Shard 1 missing: reported, exit 3, nothing written; --allow-missing writes its cases pending.
"$BIN" merge --json partial.h5 shards.shard-{0,2,3}-of-4.h5 >partial.json 2>/dev/null
st=$?
[ $st -eq 3 ] || fail "merge without shard 1 exited $st, expected 3"
[ -e partial.h5 ] && fail "merge with cases missing wrote partial.h5 without --allow-missing"
$PY - <<'PY' || fail "merge --json: $(cat partial.json)"
import h5py, json
r = json.load(open("partial.json"))
mine = (h5py.File("shards.shard-1-of-4.h5", "r")["case_status"][...].ravel() != 2).nonzero()[0].tolist()
assert r["shards_missing"] == [1] and r["missing"] == mine and r["written"] is False, r
assert r["ok"] + len(r["missing"]) == 6, r
PY
"$BIN" merge --allow-missing partial.h5 shards.shard-{0,2,3}-of-4.h5 >/dev/null 2>&1
[ $? -eq 3 ] || fail "merge --allow-missing exited $?, expected 3"
"$BIN" inspect partial.h5 | grep -q "pending [1-9]" || fail "partial cube: $("$BIN" inspect partial.h5)"

# Refused, nothing written.
"$BIN" merge twice.h5 shards.shard-0-of-4.h5 shards.shard-0-of-4.h5 >/dev/null 2>twice.err
[ $? -eq 2 ] && grep -q "given twice" twice.err || fail "a shard given twice: $(cat twice.err)"
"$BIN" merge whole2.h5 whole.h5 >/dev/null 2>whole.err
[ $? -eq 2 ] && grep -q "not a shard's cube" whole.err || fail "a whole-plan cube: $(cat whole.err)"
"$BIN" run spec.toml --shard 0/2 --threads 1 >/dev/null 2>&1 || fail "shard 0/2 exited $?"
"$BIN" merge mixed.h5 shards.shard-0-of-2.h5 shards.shard-1-of-4.h5 >/dev/null 2>mixed.err
[ $? -eq 2 ] && grep -q "one of 2" mixed.err || fail "shards of another N: $(cat mixed.err)"
"$BIN" run spec.toml --shard 4/4 >/dev/null 2>bad.err
[ $? -eq 2 ] && grep -q "expected K/N" bad.err || fail "--shard 4/4: $(cat bad.err)"
# A shard that a run still holds (its lock, as output_lock.hpp takes it) is not read.
$PY - <<'PY' &
import fcntl, time
f = open("shards.shard-2-of-4.h5.lock", "a")
fcntl.lockf(f, fcntl.LOCK_EX)
open("locked", "w").close()
time.sleep(2)
PY
holder=$!
for i in $(seq 1 100); do [ -e locked ] && break; sleep 0.02; done
"$BIN" merge busy.h5 shards.shard-{0,1,2,3}-of-4.h5 >/dev/null 2>busy.err
st=$?
wait $holder
[ $st -eq 2 ] && grep -q "is being written by a run" busy.err || fail "a shard being written: exit $st, $(cat busy.err)"
for f in twice.h5 whole2.h5 mixed.h5 busy.h5; do [ -e $f ] && fail "$f written"; done
echo "shards: ok"
