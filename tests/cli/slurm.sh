#!/usr/bin/env bash
# `rotorsweep slurm`: the array and merge scripts it writes are valid bash with the #SBATCH lines a
# job array needs; run as Slurm would run them (one task per SLURM_ARRAY_TASK_ID, then the merge)
# they give the cube of the whole plan, bit for bit; a task sent USR1 (Slurm's --signal=B:USR1) stops
# with exit 10 and its rerun completes its shard; --submit without sbatch is exit 2. (A real Slurm
# run of these scripts, single-node, is in the README; CI has no Slurm.)
# References: the one-machine run of the same spec.
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"
. "$(dirname "${BASH_SOURCE[0]}")/../support/cheap_case.sh"
cat >"$TMP/spec.toml" <<TOML
[sweep]
name = "test-slurm"
study = "baseline"
output = "farm.h5"

[base]
$(cheap_base)

[axes]
"flight.mu" = [0.25, 0.3]
"flight.CW" = [0.0045, 0.005, 0.0055]
TOML
cd "$TMP"
"$BIN" slurm spec.toml --shards 3 --max-running 2 --cpus-per-task 1 --time 01:00:00 --signal-seconds 90 \
  --partition debug >slurm.out 2>slurm.err || fail "slurm exited $?: $(cat slurm.err)"
bash -n farm.sbatch && bash -n farm.merge.sbatch || fail "the scripts are not valid bash"
for line in "#SBATCH --array=0-2%2" "#SBATCH --cpus-per-task=1" "#SBATCH --time=01:00:00" \
  "#SBATCH --signal=B:USR1@90" "#SBATCH --partition=debug" "#SBATCH --requeue" "-%A_%a.out"; do
  grep -qF -- "$line" farm.sbatch || fail "farm.sbatch lacks '$line': $(cat farm.sbatch)"
done
grep -q -- '--shard "$k/3"' farm.sbatch || fail "the task does not run shard \$SLURM_ARRAY_TASK_ID of 3"
grep -q "merge --json 'farm.h5' 'farm.shard-0-of-3.h5' 'farm.shard-1-of-3.h5' 'farm.shard-2-of-3.h5'" \
  farm.merge.sbatch || fail "farm.merge.sbatch: $(cat farm.merge.sbatch)"

"$BIN" run spec.toml -o whole.h5 --threads 2 >/dev/null 2>&1 || fail "whole run exited $?"
for k in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=1 bash farm.sbatch >task$k.out 2>&1 || fail "task $k exited $?: $(tail -3 task$k.out)"
done
bash farm.merge.sbatch >merge.out 2>&1 || fail "the merge job exited $?: $(cat merge.out)"
$PY - <<'PY' || fail "the farmed cube differs from the one-machine run"
import json
import xarray as xr
r = json.load(open("farm.merge.json"))
assert r["ok"] == 6 and r["written"], r
a, b = xr.open_dataset("whole.h5", engine="h5netcdf"), xr.open_dataset("farm.h5", engine="h5netcdf")
for v in a.data_vars:
    if v != "wall_time_s":
        assert a[v].values.tobytes() == b[v].values.tobytes() if a[v].dtype.kind in "fiu" else (a[v] == b[v]).all(), v
PY

# USR1 to the batch shell, as Slurm sends it before the walltime: forwarded, exit 10, and the task
# run again (a requeue) completes its shard. Up to 10 tries to catch it mid-run.
stopped=0
for try in 1 2 3 4 5 6 7 8 9 10; do
  rm -f farm.shard-1-of-3.h5*
  SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=1 bash farm.sbatch >usr1.out 2>&1 &
  pid=$!
  for i in $(seq 1 200); do
    grep -q '"started"' farm.shard-1-of-3.h5.events.jsonl 2>/dev/null && break
    sleep 0.02
  done
  kill -USR1 $pid 2>/dev/null
  wait $pid
  st=$?
  [ $st -eq 10 ] && { stopped=1; break; }
  [ $st -eq 0 ] || fail "task 1 after USR1 exited $st: $(tail -3 usr1.out)"
done
[ $stopped -eq 1 ] || fail "task 1 finished before USR1 could stop it (10 tries)"
SLURM_ARRAY_TASK_ID=1 SLURM_CPUS_PER_TASK=1 bash farm.sbatch >rerun.out 2>&1 || fail "the rerun exited $?: $(tail -3 rerun.out)"
"$BIN" inspect farm.shard-1-of-3.h5 | grep -q "pending 4" || fail "shard 1 after its rerun: $("$BIN" inspect farm.shard-1-of-3.h5)"

mkdir nobin
PATH="$TMP/nobin" "$BIN" slurm spec.toml --shards 2 --submit >/dev/null 2>submit.err
[ $? -eq 2 ] && grep -q "sbatch" submit.err || fail "--submit without sbatch: $(cat submit.err)"
echo "slurm: ok"
