#!/usr/bin/env bash
# Sweeps from the outside: a grid sweep into a cube that xarray opens (both engines) and ncdump reads,
# with values equal to what `rotorsweep case` prints for the same point; --threads 1 and 2 give the
# same cube; a SIGKILLed run resumed equals an uninterrupted one; an impossible point is a failed case
# and the rest are done; bad specs exit 2 with file:line and create no cube; resuming another spec is
# refused; cases share the trim of their flight condition (see "Shared prerequisites" below).
# References: the engine's own single-case output and the run-to-run identity.
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"

# Cheap case settings (tests/support/cheap_case.sh) keep this test short: what is tested is the runner,
# and the engine is the same. CHEAP is the [base] table of every spec here and the --set options of
# every `case`.
. "$(dirname "${BASH_SOURCE[0]}")/../support/cheap_case.sh"
cat >"$TMP/spec.toml" <<TOML
[sweep]
name = "test-grid"
study = "baseline"
output = "grid.h5"

[base]
$(cheap_base)

[axes]
"flight.mu" = [0.25, 0.3, 2.0]
"flight.CW" = [0.0045, 0.0055]
TOML
cd "$TMP"
"$BIN" validate spec.toml >/dev/null || fail "validate exited $?"
"$BIN" plan spec.toml >plan.txt || fail "plan exited $?"
grep -q "6" plan.txt || fail "plan does not show 6 cases: $(cat plan.txt)"

"$BIN" run spec.toml --threads 2 -o t2.h5 --events ev.jsonl >run.out 2>run.err || fail "run exited $?: $(cat run.err)"
"$BIN" run spec.toml --threads 1 -o t1.h5 >/dev/null 2>&1 || fail "run --threads 1 exited $?"
"$BIN" case --json --set flight.mu=0.3 --set flight.CW=0.0055 "${cheap_sets[@]}" >case.json || fail "case exited $?"
ncdump -h t2.h5 >ncdump.txt 2>&1 || fail "ncdump -h failed: $(head -5 ncdump.txt)"
grep -q "hub_loads_4p_nd" ncdump.txt || fail "ncdump does not list hub_loads_4p_nd"

$PY - <<'PY' || fail "cube checks"
import json, math
import numpy as np, xarray as xr
for engine in ("h5netcdf", "netcdf4"):
    ds = xr.open_dataset("t2.h5", engine=engine)
    assert ds.sizes["mu"] == 3 and ds.sizes["CW"] == 2 and ds.sizes["component"] == 6 and ds.sizes["reim"] == 2, ds.sizes
    assert list(ds["component"].values) == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"], ds["component"].values
    for v in ("hub_loads_4p_nd", "hub_loads_4p", "vibration_objective_nd", "hub_loads_mean", "CT",
              "rotor_power_kw", "trim", "revolutions", "wall_time_s", "case_status", "case_id", "error_message"):
        assert v in ds.variables, v
        if v != "error_message":
            assert "long_name" in ds[v].attrs and "units" in ds[v].attrs, (v, ds[v].attrs)
    st = ds["case_status"]
    assert "flag_values" in st.attrs and "flag_meanings" in st.attrs, st.attrs
    # mu = 2 is impossible: failed with a message, NaN outputs; the other four are ok.
    bad = ds.sel(mu=2.0)
    assert (bad["case_status"].values == 1).all(), bad["case_status"].values
    assert all("flight.mu" in str(m) for m in bad["error_message"].values), bad["error_message"].values
    assert np.isnan(bad["hub_loads_4p_nd"].values).all()
    ok = ds.sel(mu=[0.25, 0.3])
    assert (ok["case_status"].values == 0).all(), ok["case_status"].values
    # Row-major case ids over the declared axes.
    assert int(ds["case_id"].sel(mu=0.3, CW=0.0055)) == 1 * 2 + 1
    # The value the single-case command prints for the same point.
    c = json.load(open("case.json"))
    got = ds["hub_loads_4p_nd"].sel(mu=0.3, CW=0.0055).values.reshape(-1)
    assert np.array_equal(got, np.array(c["hub"]["harmonics_nd"])), (got, c["hub"]["harmonics_nd"])
    assert float(ds["rotor_power_kw"].sel(mu=0.3, CW=0.0055)) == c["power_kw"]
    ds.close()
# --threads 1 and --threads 2: the same values (wall time aside).
a, b = xr.open_dataset("t1.h5", engine="h5netcdf"), xr.open_dataset("t2.h5", engine="h5netcdf")
for v in a.data_vars:
    if v == "wall_time_s":
        continue
    assert a[v].equals(b[v]), v
PY
grep -q '"event": "failed"' ev.jsonl || fail "no failed event in the events file"
grep -q '"event": "finished"' ev.jsonl || fail "no finished event in the events file"

# --rerun-failed recomputes only the failed cases (the two mu = 2 points): two cases started.
"$BIN" run spec.toml -o t1.h5 --rerun-failed --events rf.jsonl >/dev/null 2>&1 || fail "--rerun-failed exited $?"
[ "$(grep -c '"event": "started"' rf.jsonl)" -eq 2 ] || fail "--rerun-failed did not recompute exactly the 2 failed cases"

# A sampled design: a `case` dimension with the inputs as coordinates.
cat >lhs.toml <<TOML
[sweep]
name = "test-lhs"
study = "baseline"
[base]
$(cheap_base)
[axes]
"flight.mu" = [0.2, 0.3]
[sampling]
method = "lhs"
samples = 2
seed = 7
TOML
"$BIN" run lhs.toml -o lhs.h5 >/dev/null 2>&1 || fail "lhs run exited $?"
$PY - <<'PY' || fail "sampled cube"
import xarray as xr
ds = xr.open_dataset("lhs.h5", engine="netcdf4")
assert ds.sizes["case"] == 2, ds.sizes
assert "mu" in ds.coords and ds["mu"].dims == ("case",), ds
mu = sorted(float(m) for m in ds["mu"].values)
assert 0.2 <= mu[0] < 0.25 <= mu[1] < 0.3, mu   # one point per stratum
assert (ds["case_status"].values == 0).all()
PY

# interrupt SIGNAL SPEC CUBE AT DONE: runs SPEC into CUBE on one thread and sends SIGNAL once the
# journal has AT lines (its header and AT - 1 commits); a run that was done first (DONE lines) is
# tried again from scratch, at most ten times (a cheap case takes 0.04-0.11 s on a fast machine, and
# the last commits can come ~40 ms apart; under a parallel ctest five tries were once not enough). The journal is read with bash builtins every 5 ms. Sets st to
# the run's exit status; fails when every try finished first.
interrupt() {
  local attempt pid lines
  for attempt in 1 2 3 4 5 6 7 8 9 10; do
    rm -f "$3" "$3".*
    # At the lowest priority: these cases take ~0.1 s each, and under a loaded parallel ctest the
    # polling below was descheduled for longer than the rest of the run (10 tries in a row).
    nice -n 19 "$BIN" run "$2" --threads 1 -o "$3" >/dev/null 2>&1 &
    pid=$!
    for _ in $(seq 1 2000); do
      if [ -f "$3.journal" ]; then
        mapfile -t lines <"$3.journal"
        [ ${#lines[@]} -ge "$4" ] && break
      fi
      sleep 0.005
    done
    kill -"$1" $pid 2>/dev/null
    wait $pid 2>/dev/null
    st=$?
    mapfile -t lines <"$3.journal"
    [ ${#lines[@]} -lt "$5" ] && return 0
  done
  fail "$3: the run finished before $1 could stop it (10 tries)"
}

# The interrupted runs take a longer sweep than spec.toml (tests/support/long_sweep.sh says why).
. "$SRC/tests/support/long_sweep.sh"
long_spec test-long >long.toml
"$BIN" run long.toml --threads 2 -o long.h5 >/dev/null 2>&1 || fail "run long.toml exited $?"

# Kill -9 in the middle (inside a prerequisite's cases), resume, compare with the uninterrupted run.
interrupt KILL long.toml killed.h5 3 31
"$BIN" run long.toml --threads 2 -o killed.h5 --resume >/dev/null 2>&1 || fail "resume exited $?"
same_values long.h5 killed.h5

# A walltime warning (SIGUSR1, as Slurm's --signal sends) stops the intake: in-flight cases are
# committed, the exit status is 10, and --resume completes the cube, its failed cases included.
interrupt USR1 long.toml term.h5 2 31
[ $st -eq 10 ] || fail "SIGUSR1: exit $st, expected 10"
"$BIN" run long.toml -o term.h5 --resume >/dev/null 2>&1 || fail "resume after SIGUSR1 exited $?"
"$BIN" inspect term.h5 >inspect.txt || fail "inspect exited $?"
grep -q "ok 24 *failed 6" inspect.txt || fail "inspect: $(cat inspect.txt)"
same_values long.h5 term.h5

# Shared prerequisites: a non-flight axis at two mu trims once per mu (two "prerequisite" events of
# two cases each); the cases at the base torsion frequency are their prerequisite, bit for bit what the
# single-case command prints; the others start from it (fewer revolutions than the same point run
# alone, and the same trim within the trim tolerance). --threads 1 and 2 and kill -9 + --resume give
# the same cube. References: independent `rotorsweep case` runs, the run-to-run identity.
cat >prereq.toml <<TOML
[sweep]
name = "test-prereq"
study = "baseline"
[base]
$(cheap_base)
[axes]
"flight.mu" = [0.25, 0.3]
"blade.torsion_frequency" = [3.17, 3.5]
TOML
"$BIN" plan prereq.toml >pplan.txt || fail "plan prereq exited $?"
grep -q "shared prerequisites: 2 of 2 distinct flight conditions" pplan.txt &&
  grep -q "2 cases start from one" pplan.txt || fail "plan: $(cat pplan.txt)"
"$BIN" run prereq.toml --threads 2 -o p2.h5 --events pev.jsonl >/dev/null 2>prun.err || fail "prereq run exited $?"
grep -q "shared prerequisites: 2 computed this run (0 failed or impossible); cases committed: 2 were one, 2 started from one, 0 from the default guess as theirs failed, 0 shared none" prun.err ||
  fail "prereq summary: $(cat prun.err)"
"$BIN" run prereq.toml --threads 1 -o p1.h5 >/dev/null 2>&1 || fail "prereq run --threads 1 exited $?"
"$BIN" case --json --set flight.mu=0.3 "${cheap_sets[@]}" >pown.json ||
  fail "case exited $?"
"$BIN" case --json --set flight.mu=0.3 --set blade.torsion_frequency=3.5 "${cheap_sets[@]}" >palone.json || fail "case exited $?"
$PY - <<'PY' || fail "shared prerequisites"
import json
import numpy as np, xarray as xr
ev = [json.loads(l) for l in open("pev.jsonl")]
pre = [e for e in ev if e["event"] == "prerequisite"]
assert sorted(e["prerequisite"] for e in pre) == ["flight.mu=0.25", "flight.mu=0.3"], pre
assert all(e["cases"] == 2 and e["ok"] for e in pre), pre
starts = sorted((e["case_id"], e["start"]) for e in ev if e["event"] == "finished")
# Row-major ids: (mu, torsion) = (0.25, 3.17), (0.25, 3.5), (0.3, 3.17), (0.3, 3.5).
assert starts == [(0, "is_its_prerequisite"), (1, "from_prerequisite"), (2, "is_its_prerequisite"),
                  (3, "from_prerequisite")], starts
ds = xr.open_dataset("p2.h5", engine="h5netcdf")
assert (ds["case_status"].values == 0).all()
own, alone = json.load(open("pown.json")), json.load(open("palone.json"))
c = ds.sel(mu=0.3, torsion_frequency=3.17)
assert int(c["case_start"]) == 1 and c["case_start"].attrs["flag_meanings"].split()[1] == "is_its_prerequisite"
assert np.array_equal(c["hub_loads_4p_nd"].values.reshape(-1), np.array(own["hub"]["harmonics_nd"]))
assert float(c["rotor_power_kw"]) == own["power_kw"] and int(c["revolutions"]) == own["revolutions"]
d = ds.sel(mu=0.3, torsion_frequency=3.5)
assert int(d["case_start"]) == 2
assert int(d["revolutions"]) < alone["revolutions"], (int(d["revolutions"]), alone["revolutions"])
names = ["theta0", "theta1c", "theta1s", "theta0t", "alpha_R", "phi_R"]
ref = np.array([alone["trim"][n + "_deg"] for n in names])
# Both trims hold the residual (forces / W) to 1e-3: the angles agree to about a tenth of a degree.
assert np.abs(d["trim"].values - ref).max() < 0.1, (d["trim"].values, ref)
b = xr.open_dataset("p1.h5", engine="h5netcdf")
for v in ds.data_vars:
    if v != "wall_time_s":
        assert ds[v].equals(b[v]), v
PY

# A prerequisite that fails (3 revolutions are too few) fails the case that is it and leaves the other
# to start from the default guess, which says so; that case is then exactly the single case run alone.
cat >pfail.toml <<TOML
[sweep]
name = "test-prereq-fails"
study = "baseline"
[base]
$(cheap_base)
solver.max_revolutions = 3
[axes]
"flight.mu" = [0.3]
"solver.max_revolutions" = [3, 40]
TOML
"$BIN" run pfail.toml -o pfail.h5 --events pfev.jsonl >/dev/null 2>&1 || fail "pfail run exited $?"
$PY - <<'PY' || fail "failed prerequisite"
import json
import numpy as np, xarray as xr
ev = [json.loads(l) for l in open("pfev.jsonl")]
pre = [e for e in ev if e["event"] == "prerequisite"]
assert len(pre) == 1 and not pre[0]["ok"] and "revolutions" in pre[0]["error"], pre
fin = [e for e in ev if e["event"] in ("finished", "failed")]
assert sorted((e["case_id"], e["event"], e["start"]) for e in fin) == [
    (0, "failed", "is_its_prerequisite"), (1, "finished", "prerequisite_failed")], fin
assert "its prerequisite (flight.mu=0.3) failed" in [e for e in fin if e["case_id"] == 1][0]["note"], fin
ds = xr.open_dataset("pfail.h5", engine="h5netcdf").sel(mu=0.3)
assert list(ds["case_start"].values) == [1, 3] and list(ds["case_status"].values) == [1, 0]
assert "revolutions" in str(ds["error_message"].values[0])
got = ds["hub_loads_4p_nd"].sel(max_revolutions=40).values.reshape(-1)
assert np.array_equal(got, np.array(json.load(open("pown.json"))["hub"]["harmonics_nd"]))
PY

# Bad specs: status 2, file:line in the message, no cube.
bad() {  # name, expected message fragment, spec body
  printf '%s\n' "$3" >"$1.toml"
  "$BIN" run "$1.toml" -o "$1.h5" >/dev/null 2>"$1.err"
  st=$?
  [ $st -eq 2 ] || fail "$1: exit $st, expected 2"
  grep -q "$1.toml:" "$1.err" || fail "$1: message lacks file:line: $(cat "$1.err")"
  grep -q "$2" "$1.err" || fail "$1: message lacks '$2': $(cat "$1.err")"
  [ ! -e "$1.h5" ] || fail "$1: a cube was created"
}
bad syntax "" $'[sweep]\nname = "x\n'
bad unknown_axis "flight.muu" $'[sweep]\nname = "x"\nstudy = "baseline"\n[axes]\n"flight.muu" = [0.1]'
bad empty_axis "flight.mu" $'[sweep]\nname = "x"\nstudy = "baseline"\n[axes]\n"flight.mu" = []'
bad wrong_step "step" $'[sweep]\nname = "x"\nstudy = "baseline"\n[axes]\n"flight.mu" = {start = 0.3, stop = 0.2, step = 0.05}'
bad sampling "method" $'[sweep]\nname = "x"\nstudy = "baseline"\n[axes]\n"flight.mu" = [0.2]\n[sampling]\nmethod = "magic"'

# Resuming with another spec is refused.
sed 's/0.25, 0.3, 2.0/0.25, 0.3/' spec.toml >other.toml
"$BIN" run other.toml -o t1.h5 --resume >/dev/null 2>other.err
[ $? -eq 2 ] && grep -q "another plan" other.err || fail "resume with another spec: $(cat other.err)"
echo "sweep.sh: all checks passed"
