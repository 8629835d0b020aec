#!/usr/bin/env bash
# Closed-loop studies from the outside (docs/sweep-spec.md "Closed-loop studies"): HHC per point from
# one shared baseline and T, into a cube that xarray opens. References:
#  - the saturation limit (seed 5.26, P_jet ~ u^3 with 3.6 kW per blade at full strength): the final
#    control's peak |u_cont| on a 0.01 deg grid is at most (P_lim / 3.6)^(1/3);
#  - a loop that lowers J: every point below its baseline (the seed reduces J at every mu, Fig. 6.19);
#  - points that differ only in control settings share one baseline (the same bits);
#  - --threads 1 and --threads 2 give the same cube values.
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"

cat >cl.toml <<'TOML'
[sweep]
study = "closed_loop"
output = "cl.h5"
[base]
flight.mu = 0.3
solver.periodic_tol = 1e-3
solver.trim_tol = 1e-3
actuator.kind = "afc"
control.hhc = "classical"
control.fd_step = 0.05
control.discrete_rerun = false
[axes]
saturation_power_kw = [0.05, 0.1]
hhc = ["classical", "adaptive"]
TOML
"$BIN" plan cl.toml >plan.txt || fail "plan exited $?"
grep -q "baselines and T: 1" plan.txt || fail "plan: $(cat plan.txt)"
"$BIN" run cl.toml --threads 2 >/dev/null 2>run.err || fail "run exited $?: $(cat run.err)"
"$BIN" run cl.toml --threads 1 -o cl1.h5 >/dev/null 2>&1 || fail "run --threads 1 exited $?"

$PY - <<'PY' || fail "cube checks"
import numpy as np, xarray as xr
for engine in ("h5netcdf", "netcdf4"):
    ds = xr.open_dataset("cl.h5", engine=engine)
    for v in ("vibration_reduction_pct", "vibration_reduction_discrete_pct", "control", "jet_power_kw",
              "power_penalty_drag_pct", "power_penalty_actuation_pct", "control_updates",
              "baseline_hub_loads_4p_nd", "control_amplitude", "control_phase_deg", "rom_sd_max", "rom_sd_mean"):
        assert v in ds.variables and "long_name" in ds[v].attrs and "units" in ds[v].attrs, v
    assert list(ds["control_input"].values) == ["u2c", "u2s", "u3c", "u3s", "u4c", "u4s", "u5c", "u5s"]
    assert list(ds["hhc"].values) == ["classical", "adaptive"], ds["hhc"].values
assert (ds["case_status"].values == 0).all(), ds["error_message"].values
# The ROM schedule's standard error (by its definition: a largest value and a weighted mean of
# values in [0, ~1]; jets on in every case, so the largest is above 0).
sd_max, sd_mean = ds["rom_sd_max"].values, ds["rom_sd_mean"].values
assert np.all(sd_max > 0) and np.all(sd_max < 1.5) and np.all(sd_mean <= sd_max) and np.all(sd_mean >= 0), (sd_max, sd_mean)
b = ds["baseline_vibration_objective_nd"].values
assert np.all(b == b.flat[0]), b
J, J0 = ds["vibration_objective_nd"].values, b
assert np.all(J < J0) and np.all(ds["vibration_reduction_pct"].values > 0), ds["vibration_reduction_pct"].values
assert np.allclose(ds["vibration_reduction_pct"].values, 100 * (1 - J / J0), rtol=1e-9)
psi = np.linspace(0, 2 * np.pi, 36000, endpoint=False)
for p_lim in ds["saturation_power_kw"].values:
    u_lim = (p_lim / 3.6) ** (1 / 3)
    for h in ds["hhc"].values:
        u = ds["control"].sel(saturation_power_kw=p_lim, hhc=h).values
        sig = sum(u[2 * k] * np.cos((k + 2) * psi) + u[2 * k + 1] * np.sin((k + 2) * psi) for k in range(4))
        assert np.abs(sig).max() <= u_lim * (1 + 1e-3), (p_lim, h, np.abs(sig).max(), u_lim)
assert np.all(np.isnan(ds["vibration_reduction_discrete_pct"].values))  # control.discrete_rerun = false
assert np.all(np.isnan(ds["control_signal_discrete"].values))
# The stored command over the revolution is seed 5.23 of the stored harmonics.
k = np.radians(ds["azimuth_deg"].values)
for p_lim in ds["saturation_power_kw"].values:
    for h in ds["hhc"].values:
        u = ds["control"].sel(saturation_power_kw=p_lim, hhc=h).values
        ref = np.clip(sum(u[2 * n] * np.cos((n + 2) * k) + u[2 * n + 1] * np.sin((n + 2) * k) for n in range(4)), -1, 1)
        got = ds["control_signal"].sel(saturation_power_kw=p_lim, hhc=h).values
        assert np.allclose(got, ref, rtol=0, atol=1e-12), (p_lim, h)
one = xr.open_dataset("cl1.h5")
for v in ("control", "vibration_objective_nd", "trim"):
    assert np.array_equal(one[v].values, ds[v].values), v
PY

$PY "$SRC/scripts/plot_closed_loop.py" cl.h5 --select hhc=classical -o cl >plot.out 2>plot.err ||
  fail "plot_closed_loop exited $?: $(cat plot.err)"
for f in cl_saturation.png cl_signals.png; do
  [ "$(head -c 4 "$f" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "$f is not a PNG"
done

# Without control.hhc the study runs classical HHC (the plan says so, the cube records it); written
# out as "none" it is exit 2 naming the line, and no cube.
sed -e '/^control.hhc/d' -e '/^hhc = /d' -e 's/^saturation_power_kw = .*/saturation_power_kw = [0.1]/' \
  -e 's/^output = .*/output = "def.h5"/' cl.toml >def.toml
"$BIN" plan def.toml | grep -q 'control.hhc="classical" (the closed-loop default)' || fail "plan: no default hhc"
"$BIN" run def.toml --threads 2 >/dev/null 2>def.err || fail "run without control.hhc exited $?: $(cat def.err)"
sed -e 's/^output = .*/output = "none.h5"/' -e 's/^\[base\]/[base]\ncontrol.hhc = "none"/' def.toml >none.toml
"$BIN" run none.toml --threads 2 >/dev/null 2>none.err
rc=$?
[ "$rc" = 2 ] || fail "control.hhc = none exited $rc, expected 2"
grep -q 'none.toml:5:.*control.hhc = "none": a closed-loop study' none.err || fail "hhc none: $(cat none.err)"
[ ! -e none.h5 ] || fail "control.hhc = none wrote a cube"
$PY - <<'PY' || fail "the default HHC"
import xarray as xr
d = xr.open_dataset("def.h5", engine="h5netcdf")
assert (d["case_status"].values == 0).all(), d["error_message"].values
assert 'hhc = "classical"' in d.attrs["resolved_base_toml"], d.attrs["resolved_base_toml"]
assert float(d["vibration_reduction_pct"].max()) > 0
PY

cat >bad.toml <<'TOML'
[sweep]
study = "closed_loop"
output = "bad.h5"
[axes]
hhc = ["classic"]
TOML
"$BIN" run bad.toml >/dev/null 2>bad.err
rc=$?
[ "$rc" = 2 ] || fail "a bad hhc axis exited $rc, expected 2"
grep -q "bad.toml:5:.*unknown choice 'classic' (did you mean 'classical'?)" bad.err || fail "bad spec message: $(cat bad.err)"
echo "closed-loop sweeps: ok"
