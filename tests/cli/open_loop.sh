#!/usr/bin/env bash
# Open-loop studies from the outside (docs/sweep-spec.md "Open-loop studies"): actuated cases against
# the trimmed baseline of their configuration, in a cube that xarray opens. References:
#  - amplitude 0 is no actuator, so that case is its baseline bit for bit: every change exactly 0;
#  - a held case keeps its baseline's controls exactly (the trim variable);
#  - jet power at half strength: 0.45 kW per blade (seed §6.3), times 4 blades, less the switching
#    ramps (2 x 2 deg per switch, 8 switches per revolution at 4/rev);
#  - a re-trimmed case meets the trim target C_T = C_W again, as its baseline does;
#  - the cube of --threads 1 equals that of --threads 2.
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"

cat >hold.toml <<'TOML'
[sweep]
study = "open_loop"
output = "hold.h5"
[base]
flight.mu = 0.3
solver.periodic_tol = 1e-3
solver.trim_tol = 1e-3
actuator.kind = "afc"
[axes]
harmonic = [4]
phase_offset_deg = [0, 180]
amplitude = [0, 0.5]
TOML
"$BIN" plan hold.toml >plan.txt || fail "plan exited $?"
grep -q "open_loop" plan.txt || fail "plan does not name the study: $(cat plan.txt)"
"$BIN" run hold.toml --threads 2 >run.out 2>run.err || fail "run exited $?: $(cat run.err)"
"$BIN" run hold.toml --threads 1 -o hold1.h5 >/dev/null 2>&1 || fail "run --threads 1 exited $?"

cat >retrim.toml <<'TOML'
[sweep]
study = "open_loop"
output = "retrim.h5"
retrim = true
[base]
flight.mu = 0.3
solver.periodic_tol = 1e-3
solver.trim_tol = 1e-3
actuator.kind = "afc"
actuator.amplitude = 0.5
[axes]
harmonic = [4]
TOML
"$BIN" run retrim.toml >/dev/null 2>retrim.err || fail "retrim run exited $?: $(cat retrim.err)"

$PY - <<'PY' || fail "cube checks"
import numpy as np, xarray as xr
for engine in ("h5netcdf", "netcdf4"):
    ds = xr.open_dataset("hold.h5", engine=engine)
    assert ds.attrs["study"] == "open_loop", ds.attrs
    assert "RECONSTRUCTION" in ds.attrs["actuator_tables"], ds.attrs["actuator_tables"]
    for v in ("vibration_objective_change_pct", "rotor_power_change_pct", "CT_change_pct", "jet_power_kw",
              "cmu_avg", "baseline_hub_loads_4p_nd", "baseline_vibration_objective_nd",
              "hub_loads_4p_change_nd", "total_power_change_pct", "actuation_signal"):
        assert v in ds.variables, v
        assert "long_name" in ds[v].attrs and (v == "actuation_signal" or "units" in ds[v].attrs), (v, ds[v].attrs)
    assert (ds["case_status"].values == 0).all(), ds["error_message"].values
    off = ds.sel(amplitude=0.0)
    on = ds.sel(amplitude=0.5)
    # amplitude 0: the case is its baseline (case_start 1), every change exactly zero.
    assert (off["case_start"].values == 1).all(), off["case_start"].values
    assert (off["vibration_objective_change_pct"].values == 0).all()
    assert (off["hub_loads_4p_change_nd"].values == 0).all()
    assert (off["jet_power_kw"].values == 0).all()
    assert (on["case_start"].values == 2).all(), on["case_start"].values
    # One baseline for all four cases.
    b = ds["baseline_vibration_objective_nd"].values
    assert np.all(b == b.flat[0]) and b.flat[0] > 0, b
    assert np.array_equal(ds["baseline_hub_loads_4p_nd"].values[0, 0, 0], off["hub_loads_4p_nd"].values[0, 0])
    # Held trim: the actuated cases fly the baseline's controls exactly; their residual is not zero.
    assert np.array_equal(on["trim"].values, off["trim"].values), (on["trim"].values, off["trim"].values)
    assert (on["trim_residual_nd"].values > 0).all()
    assert (np.abs(on["vibration_objective_change_pct"].values) > 1).all(), on["vibration_objective_change_pct"].values
    # Jet power: 4 blades x 0.45 kW, the jets off over the switching ramps (at most 8 x 4 deg of 360).
    p = on["jet_power_kw"].values
    assert np.all((p <= 1.8) & (p >= 1.8 * (1 - 32 / 360))), p
    assert (on["cmu_avg"].values > 0).all()
    assert "u = 0.5 sgn(cos(4 psi - 180.0 deg))" in str(on["actuation_signal"].sel(phase_offset_deg=180).values), on["actuation_signal"].values
a, b = xr.open_dataset("hold.h5"), xr.open_dataset("hold1.h5")
for v in ("hub_loads_4p_nd", "vibration_objective_change_pct", "trim", "CT"):
    assert np.array_equal(a[v].values, b[v].values, equal_nan=True), v
r = xr.open_dataset("retrim.h5")
assert r.attrs["trim_policy"].startswith("retrim"), r.attrs
assert (r["case_status"].values == 0).all(), r["error_message"].values
# Re-trimmed: C_T back at its baseline's (both at C_W within the trim tolerance 1e-3 of the residual).
assert np.all(np.abs(r["CT_change_pct"].values) < 0.5), r["CT_change_pct"].values
assert np.all(r["trim_residual_nd"].values < 1e-3), r["trim_residual_nd"].values
PY

# The seed's Fig. 6.3 plots from the cube (PNG files, PNG signature).
$PY "$SRC/scripts/plot_open_loop.py" hold.h5 --select amplitude=0.5 -o hold >plot.out 2>plot.err ||
  fail "plot_open_loop exited $?: $(cat plot.err)"
for f in hold_hub_planes.png hold_objective_power.png; do
  [ "$(head -c 4 "$f" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "$f is not a PNG"
done
$PY "$SRC/scripts/plot_open_loop.py" hold.h5 >/dev/null 2>plot2.err && fail "plot_open_loop with a free axis succeeded"
grep -q "amplitude=" plot2.err || fail "plot_open_loop message: $(cat plot2.err)"

# The device as an axis: one baseline (no actuator) for both; the flap uses no jet power.
cat >device.toml <<'TOML'
[sweep]
study = "open_loop"
output = "device.h5"
[base]
flight.mu = 0.3
solver.periodic_tol = 1e-3
solver.trim_tol = 1e-3
actuator.amplitude = 0.5
[axes]
actuator = ["afc", "microflap"]
phase_offset_deg = [0, 180]
TOML
"$BIN" run device.toml >/dev/null 2>device.err || fail "device run exited $?: $(cat device.err)"
$PY - <<'PY' || fail "device cube checks"
import numpy as np, xarray as xr
ds = xr.open_dataset("device.h5")
assert list(ds["actuator"].values) == ["afc", "microflap"], ds["actuator"].values
assert (ds["case_status"].values == 0).all(), ds["error_message"].values
b = ds["baseline_vibration_objective_nd"].values
assert np.all(b == b.flat[0]), b
assert (ds["jet_power_kw"].sel(actuator="microflap").values == 0).all()
assert (ds["jet_power_kw"].sel(actuator="afc").values > 0).all()
assert all(str(s).startswith("microflap") for s in ds["actuation_signal"].sel(actuator="microflap").values)
assert (np.abs(ds["vibration_objective_change_pct"].values) > 1).all()
PY

# Bad specs: exit 2, file:line, no cube.
cat >bad.toml <<'TOML'
[sweep]
study = "open_loop"
output = "bad.h5"
[axes]
actuator = ["afx"]
TOML
"$BIN" run bad.toml >/dev/null 2>bad.err
rc=$?
[ "$rc" = 2 ] || fail "bad spec exited $rc, expected 2"
grep -q "bad.toml:5:.*unknown choice 'afx'" bad.err || fail "bad spec message: $(cat bad.err)"
[ ! -e bad.h5 ] || fail "a bad spec wrote a cube"
echo "open-loop sweeps: ok"
