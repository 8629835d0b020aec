#!/usr/bin/env bash
# ctest label: sweep
# sweep.stability = true (docs/sweep-spec.md): every case's Floquet analysis goes into the cube, with
# units and long names; the same bits for 1 and 2 threads; each value is the one `rotorsweep case
# --stability` reports for the same configuration (reference: the single-case command, the path the
# Floquet tests check against closed forms, tests/unit/dynamics_floquet.cpp); the plan says it; a
# study the analysis does not belong to is refused at the key.
# Dynamic stall off keeps it fast (90 states: 180 revolutions per analysis, ~2 s per case).
# Usage: bash stability_sweep.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"
printf '[sweep]\nstudy = "baseline"\nstability = true\n[base]\naero.dynamic_stall = false\n[axes]\nflight.mu = [0.25, 0.35]\n' >st.toml
"$BIN" plan st.toml >plan.txt 2>&1 || fail "plan exited $?: $(cat plan.txt)"
grep -q "Floquet stability of every case" plan.txt || fail "the plan does not say the analysis runs: $(cat plan.txt)"
"$BIN" run st.toml --threads 1 --output one.h5 >/dev/null 2>run1.err || fail "run (1 thread) exited $?: $(cat run1.err)"
"$BIN" run st.toml --threads 2 --output two.h5 >/dev/null 2>run2.err || fail "run (2 threads) exited $?: $(cat run2.err)"
for mu in 0.25 0.35; do
  "$BIN" case --stability --json --set aero.dynamic_stall=false --set flight.mu=$mu >case_$mu.json 2>/dev/null \
    || fail "case --stability at mu = $mu exited $?"
done
$PY - <<'PY' || fail "stability in the cube"
import json
import numpy as np, xarray as xr
one, two = (xr.open_dataset(f, engine="h5netcdf") for f in ("one.h5", "two.h5"))
assert (one["case_status"].values == 0).all(), one["error_message"].values
names = ("floquet_largest_multiplier", "floquet_largest_mode", "floquet_least_damped_mode",
         "floquet_least_damping_ratio", "floquet_least_damped_frequency", "floquet_error")
for v in names:
    assert one[v].attrs["long_name"], v
    a, b = one[v].values, two[v].values
    same = np.array_equal(a.view(np.uint8), b.view(np.uint8)) if a.dtype.kind == "f" else np.array_equal(a, b)
    assert same, v + " differs between 1 and 2 threads"
assert one["floquet_largest_multiplier"].attrs["units"] == "1"
assert one["floquet_least_damped_frequency"].attrs["units"] == "1/rev"
for k, mu in enumerate((0.25, 0.35)):
    s = json.load(open("case_%s.json" % mu))["stability"]
    sel = one.isel(mu=k)
    assert abs(float(sel["mu"]) - mu) < 1e-12
    assert float(sel["floquet_largest_multiplier"]) == s["largest_multiplier"], (mu, float(sel["floquet_largest_multiplier"]), s["largest_multiplier"])
    assert str(sel["floquet_largest_mode"].values) == s["largest_mode"]
    blade = [m for m in s["modes"] if m["mode"] != "aero"]
    least = min(blade, key=lambda m: m["damping_ratio"])
    assert str(sel["floquet_least_damped_mode"].values) == least["mode"], (mu, least)
    assert float(sel["floquet_least_damping_ratio"]) == least["damping_ratio"]
    assert float(sel["floquet_least_damped_frequency"]) == least["frequency_per_rev"]
    assert str(sel["floquet_error"].values) == ""
    assert 0 < s["largest_multiplier"] < 1  # the default rotor is stable (README, "Stability")
PY
printf '[sweep]\nstudy = "sensitivity"\nstability = true\n[base]\nactuator.kind = "afc"\n[axes]\nflight.mu = [0.3]\n' >bad.toml
"$BIN" plan bad.toml >/dev/null 2>bad.err
st=$?
[ $st -eq 2 ] || fail "stability in a sensitivity study: exit $st, expected 2"
grep -q "bad.toml:3:.*sweep.stability belongs to study" bad.err || fail "the refusal does not name the key and line: $(cat bad.err)"
echo "stability sweep: ok"
