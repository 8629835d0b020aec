#!/usr/bin/env bash
# Sensitivity studies from the outside (docs/sweep-spec.md "Sensitivity studies"): T = dz/du per point
# in a cube that xarray opens, with string coordinates output and input. References:
#  - an independent path: an open-loop study of the same point with the harmonic signal at u4c = +-h
#    and u3s = +-h (its own runner, its own baseline: with zero control the jets are no actuator, so
#    the baselines are the same case) gives (z+ - z-) / 2h, which must equal T's columns u4c and u3s;
#  - the 2 x 2 block determinants are those of T's blocks, computed here with numpy;
#  - --threads 1 and --threads 2 give the same T.
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"

cat >sens.toml <<'TOML'
[sweep]
study = "sensitivity"
output = "sens.h5"
[base]
flight.mu = 0.3
solver.periodic_tol = 1e-3
solver.trim_tol = 1e-3
actuator.kind = "afc"
control.fd_step = 0.1
[axes]
flight.CW = [0.005]
TOML
"$BIN" plan sens.toml >plan.txt || fail "plan exited $?"
grep -q "16 central-difference runs" plan.txt || fail "plan: $(cat plan.txt)"
"$BIN" run sens.toml --threads 2 >/dev/null 2>run.err || fail "run exited $?: $(cat run.err)"
"$BIN" run sens.toml --threads 1 -o sens1.h5 >/dev/null 2>&1 || fail "run --threads 1 exited $?"

cat >ol.toml <<'TOML'
[sweep]
study = "open_loop"
output = "ol.h5"
[base]
flight.mu = 0.3
flight.CW = 0.005
solver.periodic_tol = 1e-3
solver.trim_tol = 1e-3
actuator.kind = "afc"
actuator.signal = "harmonic"
[sampling]
method = "list"
[axes]
actuator.u4c = [0.1, -0.1, 0, 0]
actuator.u3s = [0, 0, 0.1, -0.1]
TOML
"$BIN" run ol.toml >/dev/null 2>ol.err || fail "open-loop run exited $?: $(cat ol.err)"

$PY - <<'PY' || fail "cube checks"
import numpy as np, xarray as xr
for engine in ("h5netcdf", "netcdf4"):
    ds = xr.open_dataset("sens.h5", engine=engine)
    assert ds.attrs["study"] == "sensitivity" and ds.attrs["fd_stencil"] == "central", ds.attrs
    assert list(ds["output"].values) == ["Fx4c", "Fx4s", "Fy4c", "Fy4s", "Fz4c", "Fz4s",
                                         "Mx4c", "Mx4s", "My4c", "My4s", "Mz4c", "Mz4s"], ds["output"].values
    assert list(ds["input"].values) == ["u2c", "u2s", "u3c", "u3s", "u4c", "u4s", "u5c", "u5s"]
    assert ds["T"].dims == ("CW", "output", "input"), ds["T"].dims
    for v in ("T", "fd_step", "fd_linearity", "T_block_determinant"):
        assert "units" in ds[v].attrs and "long_name" in ds[v].attrs, v
    assert (ds["case_status"].values == 0).all(), ds["error_message"].values
T = ds["T"].isel(CW=0).values
assert np.all(np.isfinite(T)) and np.abs(T).max() > 0
assert np.all(ds["fd_step"].values == 0.1)
ol = xr.open_dataset("ol.h5")
assert (ol["case_status"].values == 0).all(), ol["error_message"].values
z = ol["hub_loads_4p_nd"].values.reshape(4, 12)  # case, component x reim = Fx4c Fx4s ... Mz4s
for col, (plus, minus) in (("u4c", (0, 1)), ("u3s", (2, 3))):
    ref = (z[plus] - z[minus]) / 0.2
    got = ds["T"].isel(CW=0).sel(input=col).values
    assert np.allclose(got, ref, rtol=1e-12, atol=1e-14 * np.abs(ref).max()), (col, got, ref)
# The open-loop baseline is the sensitivity point's own trim: same z0.
assert np.array_equal(ol["baseline_hub_loads_4p_nd"].values[0], ds["hub_loads_4p_nd"].isel(CW=0).values)
det = ds["T_block_determinant"].isel(CW=0).values  # control_harmonic x component
for h in range(4):
    for c in range(6):
        b = T[2 * c:2 * c + 2, 2 * h:2 * h + 2]
        assert np.isclose(det[h, c], np.linalg.det(b), rtol=1e-10, atol=1e-30), (h, c, det[h, c], np.linalg.det(b))
one = xr.open_dataset("sens1.h5")
assert np.array_equal(one["T"].values, ds["T"].values), "threads changed T"
PY

cat >bad.toml <<'TOML'
[sweep]
study = "sensitivity"
output = "bad.h5"
[axes]
harmonic = [4]
TOML
"$BIN" run bad.toml >/dev/null 2>bad.err
rc=$?
[ "$rc" = 2 ] || fail "a named open-loop axis in a sensitivity study exited $rc, expected 2"
grep -q "bad.toml:5:.*unknown key 'harmonic'" bad.err || fail "bad spec message: $(cat bad.err)"
echo "sensitivity sweeps: ok"
