#!/usr/bin/env bash
# `rotorsweep case` with inflow.model = "free_wake" at mu = 0.30: the coupled wake and trim converge
# (exit 0), the wake's diagnostics and files are written, the disk-mean inflow is near Glauert's and
# its fore-aft gradient is positive and of Drees' size, the hub loads are converged in the wake's
# azimuth step, docs/case-output.md describes every wake field and file column written, and
# scripts/plot_wake.py draws the files; the time-marched wake agrees with the relaxed one, a
# near-wake sheet of half a chord converges too (a quarter chord with solver.inflow_relaxation), and
# so does a trimmed hover with the far wake's inboard sheet; with the lifting line's near wake it has
# a tip loss and the induced power of momentum theory; the curved tip vortex descends further.
# References: Glauert's momentum relation lambda_i = C_T / (2 sqrt(mu^2 + lambda^2)); Drees'
# kappa_x = 4/3 (1 - cos chi - 1.8 mu^2) / sin chi, tan chi = mu / lambda (Leishman, ch. 3).
# Usage: bash free_wake.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"
# Glauert's induced inflow for a case's C_T, mu and shaft tilt, against the wake's disk mean.
cat >"$TMP/glauert.py" <<'PY'
import math
def induced_over_glauert(d):
    mu, CT = d["mu"], d["CT"]
    lam_c = mu * math.tan(math.radians(d["trim"]["alpha_R_deg"]))
    g = math.sqrt(CT / 2)
    for _ in range(200):
        g = CT / (2 * math.sqrt(mu * mu + (lam_c + g) ** 2))
    return (d["inflow"]["lambda_mean"] - lam_c) / g
PY

"$BIN" case --set inflow.model=uniform --wake "$TMP/w.csv" >/dev/null 2>"$TMP/err"
[ $? -eq 2 ] || fail "--wake without the free wake must be exit 2"
grep -q "inflow.model" "$TMP/err" || fail "the --wake refusal does not name inflow.model: $(cat "$TMP/err")"

# The same case at half the wake's azimuth step, beside it, for the convergence check below.
"$BIN" case --set flight.mu=0.3 --set inflow.model=free_wake --set wake.azimuth_step_deg=5 --json \
  >"$TMP/case5.json" 2>"$TMP/err5" &
half_step=$!
"$BIN" case --set flight.mu=0.3 --set inflow.model=free_wake --json --wake "$TMP/wake.csv" \
  --inflow-map "$TMP/inflow.csv" >"$TMP/case.json" 2>"$TMP/err" \
  || fail "free-wake case at mu = 0.3 exited $?: $(tail -3 "$TMP/err") $(head -c 400 "$TMP/case.json")"
wait $half_step || fail "free-wake case at mu = 0.3, 5 deg steps, exited $?: $(tail -3 "$TMP/err5")"

# Convergence in the wake's azimuth step (issue 10, section 4): the default 10 deg against 5 deg.
# Reference: the finer discretisation of the same equations (seed 4.31-4.34). Measured (README,
# "Resolution" and "A third correction"): the 12 N_b/rev hub-load harmonics z change by 1.9 % of |z|,
# single components by 1-9 % of their amplitude (Mx the most), J by 1.2 %; before the third
# correction 5.3 % (AVX2 kernels), 1-12 % and 9.5 %. The bounds leave room for round-off moving the
# trim, not for a wake that stops converging in its step (the scrambled-station wake of an earlier
# version moved the vertical shear by 2x).
$PY - "$TMP/case.json" "$TMP/case5.json" <<'PY' || fail "the 4/rev hub loads are not converged in the wake step"
import json, math, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for d in (a, b):
    assert d["converged"] and d["inflow"]["model"] == "free_wake", d["reason"]
za, zb = a["hub"]["harmonics_nd"], b["hub"]["harmonics_nd"]
norm = math.sqrt(sum(x * x for x in zb))
dz = math.sqrt(sum((x - y) ** 2 for x, y in zip(za, zb)))
assert dz < 0.10 * norm, ("|dz|/|z|", dz / norm)  # measured 0.019 (AVX-512)
for i, n in enumerate(("Fx", "Fy", "Fz", "Mx", "My", "Mz")):
    amp = math.hypot(zb[2 * i], zb[2 * i + 1])
    d = math.hypot(za[2 * i] - zb[2 * i], za[2 * i + 1] - zb[2 * i + 1])
    assert d < 0.20 * amp, (n, d / amp)  # measured 0.01-0.09
Ja, Jb = a["hub"]["vibration_objective_nd"], b["hub"]["vibration_objective_nd"]
assert abs(Ja / Jb - 1) < 0.20, ("J", Ja, Jb)  # measured 1.2 %
PY

$PY - "$TMP/case.json" "$TMP/wake.csv" "$TMP/inflow.csv" "$SRC/docs/case-output.md" "$TMP" <<'PY' || fail "free-wake results"
import csv, json, math, sys
d = json.load(open(sys.argv[1]))
doc = open(sys.argv[4]).read()
# Every wake field and file column the case writes is described in docs/case-output.md.
for k in d["inflow"]["wake"]:
    assert "`" + k + "`" in doc or "`inflow.wake." + k + "`" in doc, "docs/case-output.md lacks inflow.wake." + k
for f in sys.argv[2:4]:
    for col in next(l for l in open(f) if not l.startswith("#")).strip().split(","):
        assert "| `" + col + "`" in doc or ", `" + col + "`" in doc, "docs/case-output.md lacks the column " + col
assert d["converged"], d["reason"]
inf = d["inflow"]
assert inf["model"] == "free_wake", inf
w = inf["wake"]
for k in ("geometry_iterations", "last_change_over_R", "tolerance_over_R", "tip_gamma_min_m2_s",
          "tip_gamma_max_m2_s", "dual_peak_steps", "miss_distance_m", "miss_psi_deg", "miss_r_over_R", "segments"):
    assert k in w, k
assert w["geometry_iterations"] >= 1 and w["last_change_over_R"] < w["tolerance_over_R"], w
assert w["segments"] > 1000 and w["miss_distance_m"] >= 0.0, w
assert 0.0 < w["tip_gamma_min_m2_s"] <= w["tip_gamma_max_m2_s"] < 100.0, w  # single peak at mu = 0.3

# Glauert: measured +7 % at mu = 0.30 (+7 % at 0.20, -11 % at 0.35: README); tolerance 15 %.
sys.path.insert(0, sys.argv[5])
from glauert import induced_over_glauert
assert abs(induced_over_glauert(d) - 1) < 0.15, induced_over_glauert(d)
mu = d["mu"]
lam_c = mu * math.tan(math.radians(d["trim"]["alpha_R_deg"]))
li = inf["lambda_mean"] - lam_c

rows = [r for r in csv.reader(l for l in open(sys.argv[2]) if not l.startswith("#"))]
assert rows[0] == ["psi_deg", "age_deg", "x_m", "y_m", "z_m", "x_over_R", "y_over_R", "z_over_R",
                   "gamma_m2_s", "core_radius_m"], rows[0]
assert len(rows) - 1 == 36 * (4 * 36 + 1), len(rows)  # 10 deg steps, 4 turns
age0 = [r for r in rows[1:] if float(r[1]) == 0.0]
for r in age0:  # released at the blade, inside the disk (4.33)
    rr = math.hypot(float(r[5]), float(r[6]))
    assert 0.2 <= rr <= 1.0 + 1e-12, r

rows = [r for r in csv.reader(l for l in open(sys.argv[3]) if not l.startswith("#"))]
assert rows[0] == ["psi_deg", "r_over_R", "lambda_i", "ux_i", "uy_i", "w_down_m_s"], rows[0]
# Least-squares first-harmonic fit lambda_i = l0 (1 + kx r cos psi + ky r sin psi).
S = [[0.0] * 3 for _ in range(3)]
b = [0.0] * 3
for r in rows[1:]:
    psi, rr, lam = math.radians(float(r[0])), float(r[1]), float(r[2])
    a = [1.0, rr * math.cos(psi), rr * math.sin(psi)]
    for i in range(3):
        b[i] += a[i] * lam
        for j in range(3):
            S[i][j] += a[i] * a[j]
for i in range(3):  # Gauss elimination, 3 x 3
    for k in range(i + 1, 3):
        f = S[k][i] / S[i][i]
        for j in range(3):
            S[k][j] -= f * S[i][j]
        b[k] -= f * b[i]
c = [0.0] * 3
for i in (2, 1, 0):
    c[i] = (b[i] - sum(S[i][j] * c[j] for j in range(i + 1, 3))) / S[i][i]
kx = c[1] / c[0]
chi = math.atan2(mu, lam_c + li)
drees = 4 / 3 * (1 - math.cos(chi) - 1.8 * mu * mu) / math.sin(chi)
# Measured kx = 1.51, 1.6 x Drees (README): positive and within 0.5-2.5 x Drees.
assert kx > 0 and 0.5 * drees < kx < 2.5 * drees, (kx, drees)
PY

# An open-loop sweep: its actuated cases start from the baseline's converged wake (shared
# prerequisite), the cube records the inflow model and the wake's diagnostics per case, and one thread
# gives the same bits as two (a coarse wake keeps it short).
for th in 1 2; do
  cat >"$TMP/fw$th.toml" <<TOML
[sweep]
name = "fw"
study = "open_loop"
output = "$TMP/fw$th.h5"
threads = $th
[base]
preset = "bo105"
flight.mu = 0.3
inflow.model = "free_wake"
wake.azimuth_step_deg = 15
wake.turns = 2
actuator.kind = "afc"
actuator.signal = "square"
actuator.amplitude = 0.5
[axes]
harmonic = [4]
phase_offset_deg = [0, 180]
TOML
  "$BIN" run "$TMP/fw$th.toml" >"$TMP/run$th.out" 2>&1 \
    || fail "free-wake sweep ($th threads) exited $?: $(tail -3 "$TMP/run$th.out")"
done
$PY -c "import xarray" 2>/dev/null || fail "python3-xarray is needed to read the free-wake cube (scripts/setup installs it)"
{
  $PY - "$TMP/fw1.h5" "$TMP/fw2.h5" <<'PY' || fail "free-wake cube"
import sys
import numpy as np, xarray as xr
ds, two = xr.open_dataset(sys.argv[1]), xr.open_dataset(sys.argv[2])
assert ds.attrs["inflow_model"] == "free_wake", ds.attrs
for v, u in (("wake_iterations", "1"), ("wake_last_change", "R"), ("wake_tip_gamma_min", "m^2/s"),
             ("wake_tip_gamma_max", "m^2/s"), ("wake_dual_peak_steps", "1"), ("wake_miss_distance", "m"),
             ("wake_miss_psi", "deg"), ("wake_miss_r", "R")):
    assert ds[v].attrs["units"] == u and ds[v].attrs["long_name"], v
    assert np.all(np.isfinite(ds[v].values)), (v, ds[v].values)
assert np.all(ds["case_status"].values == 0)
assert np.all(ds["wake_last_change"].values < 5e-3)
# Started from the baseline's wake, an actuated case needs few relaxations of its own.
assert np.all(ds["wake_iterations"].values <= 8), ds["wake_iterations"].values
for v in ds.data_vars:
    if v == "wall_time_s":
        continue
    a, b = ds[v].values, two[v].values
    same = np.array_equal(a.view(np.uint8), b.view(np.uint8)) if a.dtype.kind == "f" else np.array_equal(a, b)
    assert same, v + " differs between 1 and 2 threads"
PY
}

# wake.geometry = "time_marching" (README, "Free wake: time marching"). At mu = 0.30 it solves the
# same periodic wake as the relaxation by another scheme: reference, the relaxed case above (an
# independent discretisation of seed 4.32). Measured: J 3.28e-6 against 3.46e-6 (5 %), the 12
# harmonics 3.5 % of |z| apart. At mu = 0.15, where the relaxation cycles at 10 deg (exit 3 after 60
# relaxations, 29 s), the marched wake converges (12 relaxations, ~3 s).
"$BIN" case --set flight.mu=0.3 --set inflow.model=free_wake --set wake.geometry=time_marching --json \
  >"$TMP/march30.json" 2>"$TMP/errm" || fail "marched free wake at mu = 0.3 exited $?: $(tail -3 "$TMP/errm")"
"$BIN" case --set flight.mu=0.15 --set inflow.model=free_wake --set wake.geometry=time_marching --json \
  >"$TMP/march15.json" 2>"$TMP/errm" || fail "marched free wake at mu = 0.15 exited $?: $(tail -3 "$TMP/errm")"
$PY - "$TMP/case.json" "$TMP/march30.json" "$TMP/march15.json" <<'PY' || fail "marched free wake"
import json, math, sys
relaxed, marched, low = (json.load(open(f)) for f in sys.argv[1:4])
for d in (marched, low):
    assert d["converged"], d["reason"]
    assert d["inflow"]["wake"]["last_change_over_R"] < d["inflow"]["wake"]["tolerance_over_R"]
za, zb = relaxed["hub"]["harmonics_nd"], marched["hub"]["harmonics_nd"]
norm = math.sqrt(sum(x * x for x in za))
dz = math.sqrt(sum((x - y) ** 2 for x, y in zip(za, zb)))
assert dz < 0.15 * norm, ("|dz|/|z|", dz / norm)
Ja, Jb = relaxed["hub"]["vibration_objective_nd"], marched["hub"]["vibration_objective_nd"]
assert abs(Jb / Ja - 1) < 0.15, ("J", Ja, Jb)
# The disk-mean inflow: the same flight condition, so the same momentum balance (measured 0.1 %).
la, lb = relaxed["inflow"]["lambda_mean"], marched["inflow"]["lambda_mean"]
assert abs(lb / la - 1) < 0.01, ("lambda", la, lb)
PY

# A near-wake sheet of half a chord converges too. The wake takes the circulation of the circulatory
# lift only (Kutta-Joukowski; aero/section_model.hpp): when it also took the apparent-mass lift,
# which grows as b^2 (dW/dt) / U where U is small, this case diverged within its first periodic
# response (the tip twist 2.5 -> 3,200 deg in 7 revolutions). Reference for its inflow: Glauert, as
# above (measured +1.4 %; the 1-chord sheet: +7 %).
"$BIN" case --set flight.mu=0.3 --set inflow.model=free_wake --set wake.sheet_core_chords=0.5 --json \
  >"$TMP/sheet05.json" 2>"$TMP/errs" || fail "free wake with a 0.5-chord sheet exited $?: $(tail -3 "$TMP/errs")"
$PY - "$TMP/sheet05.json" "$TMP" <<'PY' || fail "free wake with a 0.5-chord sheet"
import json, sys
sys.path.insert(0, sys.argv[2])
from glauert import induced_over_glauert
d = json.load(open(sys.argv[1]))
assert d["converged"], d["reason"]
assert abs(induced_over_glauert(d) - 1) < 0.15, induced_over_glauert(d)
PY

# solver.inflow_relaxation under-relaxes the circulation from one revolution to the next. Reference:
# the periodic response does not depend on it, so at the defaults 0.5 reaches the case above by
# another path (measured: J 0.3 % apart; bound 2 %). With it a near-wake sheet of a quarter chord
# converges (it diverges within a periodic response without: the tip twist to 383 deg in 12
# revolutions); its inflow against Glauert as above.
"$BIN" case --set flight.mu=0.3 --set inflow.model=free_wake --set solver.inflow_relaxation=0.5 --json \
  >"$TMP/beta.json" 2>"$TMP/errb" || fail "free wake with solver.inflow_relaxation = 0.5 exited $?: $(tail -3 "$TMP/errb")"
"$BIN" case --set flight.mu=0.3 --set inflow.model=free_wake --set solver.inflow_relaxation=0.5 \
  --set wake.sheet_core_chords=0.25 --json >"$TMP/sheet025.json" 2>"$TMP/errq" \
  || fail "free wake with a 0.25-chord sheet and solver.inflow_relaxation = 0.5 exited $?: $(tail -3 "$TMP/errq")"
$PY - "$TMP/case.json" "$TMP/beta.json" "$TMP/sheet025.json" "$TMP" <<'PY' || fail "solver.inflow_relaxation"
import json, sys
sys.path.insert(0, sys.argv[4])
from glauert import induced_over_glauert
full, half, sheet = (json.load(open(f)) for f in sys.argv[1:4])
for d in (half, sheet):
    assert d["converged"], d["reason"]
Ja, Jb = full["hub"]["vibration_objective_nd"], half["hub"]["vibration_objective_nd"]
assert abs(Jb / Ja - 1) < 0.02, ("J", Ja, Jb)
assert abs(induced_over_glauert(sheet) - 1) < 0.15, induced_over_glauert(sheet)
PY

# A trimmed hover converges with the far wake's inboard sheet (wake.far_wake_trailers = 8; with the
# rolled-up far wake, 0, it fails after three relaxations: README, "Free wake: the far wake's inboard
# sheet"). Reference for its inflow: the annulus momentum theory of its own loads,
# lambda(r) = sqrt(N_b dT/dr / (4 pi rho r)) / (Omega R). Measured: 0.76 of it at 0.41 R rising to 1.01
# at 0.73 R (the lumped far wake's first trim: above 2 inboard); bounds 0.6-1.2.
"$BIN" case --set flight.mu=0 --set inflow.model=free_wake --set wake.far_wake_trailers=8 --json \
  --loads-map "$TMP/hover_loads.csv" --inflow-map "$TMP/hover_inflow.csv" >"$TMP/hover.json" 2>"$TMP/errh" \
  || fail "trimmed hover with the far wake's inboard sheet exited $?: $(tail -3 "$TMP/errh")"
$PY - "$TMP/hover.json" "$TMP/hover_loads.csv" "$TMP/hover_inflow.csv" <<'PY' || fail "hover inflow"
import csv, json, math, sys
d = json.load(open(sys.argv[1]))
assert d["converged"], d["reason"]
def rows(f):
    return list(csv.DictReader(l for l in open(f) if not l.startswith("#")))
R, chord, rho, a, omega, blades = 4.91, 0.27, 1.225, 340.3, 44.4, 4  # the built-in rotor and air
load, lam = {}, {}
for r in rows(sys.argv[2]):  # M^2 C_n over azimuth: the section's normal force per span
    load.setdefault(round(float(r["r_over_R"]), 4), []).append(0.5 * rho * a * a * chord * float(r["M2Cn"]))
for r in rows(sys.argv[3]):
    lam.setdefault(round(float(r["r_over_R"]), 4), []).append(float(r["lambda_i"]))
checked = 0
for x in sorted(load):
    if not 0.4 <= x <= 0.75:
        continue
    dTdr = sum(load[x]) / len(load[x])
    annulus = math.sqrt(blades * dTdr / (4 * math.pi * rho * x * R)) / (omega * R)
    ratio = (sum(lam[x]) / len(lam[x])) / annulus
    assert 0.6 < ratio < 1.2, (x, ratio)
    checked += 1
assert checked >= 5, checked
PY

# The tip loss (wake.lifting_line_core_chords with wake.circulation_update = "newton": README, "Free
# wake: the tip loss"). References: ideal momentum theory's induced power T sqrt(T / (2 rho A)), the
# lower bound of any rotor's (kappa >= 1; measured 0.98 here, 0.78 with the seed's rolled-up near
# wake, run above); and Prandtl's tip-loss factor F = (2/pi) arccos(exp(-N_b (1 - r) / (2 lambda)))
# at lambda = 0.05, whose ratio between the last station (0.997 R) and 0.961 R is 0.35 (measured
# 0.43; rolled up the load peaks at the last station, ratio 1). Bounds: kappa 0.93-1.3 (below 0.85
# for the rolled-up one), the last station's load below 0.6 of the largest.
"$BIN" case --set flight.mu=0 --set inflow.model=free_wake --set wake.far_wake_trailers=8 \
  --set wake.lifting_line_core_chords=0.01 --set wake.circulation_update=newton --json \
  --loads-map "$TMP/tip_loads.csv" --inflow-map "$TMP/tip_inflow.csv" >"$TMP/tip.json" 2>"$TMP/errt" \
  || fail "trimmed hover with the lifting line's near wake exited $?: $(tail -3 "$TMP/errt")"
$PY - "$TMP" <<'PY' || fail "hover tip loss"
import csv, json, math, sys
tmp = sys.argv[1]
R, chord, rho, a, omega, blades = 4.91, 0.27, 1.225, 340.3, 44.4, 4  # the built-in rotor and air
def rows(f):
    return list(csv.DictReader(l for l in open(f) if not l.startswith("#")))
def hover(name):
    d = json.load(open(f"{tmp}/{name}.json"))
    assert d["converged"], d["reason"]
    load, lam = {}, {}
    for r in rows(f"{tmp}/{name}_loads.csv"):
        load.setdefault(float(r["r_over_R"]), []).append(0.5 * rho * a * a * chord * float(r["M2Cn"]))
    for r in rows(f"{tmp}/{name}_inflow.csv"):
        lam.setdefault(round(float(r["r_over_R"]), 4), []).append(float(r["lambda_i"]))
    x = sorted(load)
    edges = [0.2] + [(p + q) / 2 for p, q in zip(x, x[1:])] + [1.0]
    dT = [sum(load[s]) / len(load[s]) * (edges[i + 1] - edges[i]) for i, s in enumerate(x)]
    lam_T = sum(t * sum(lam[round(s, 4)]) / len(lam[round(s, 4)]) for t, s in zip(dT, x)) / sum(dT)
    kappa = lam_T / math.sqrt(d["CT"] / 2)  # induced power over ideal momentum theory's
    tip_ratio = (dT[-1] / (edges[-1] - edges[-2])) / max(t / (e1 - e0) for t, e0, e1 in zip(dT, edges, edges[1:]))
    return kappa, tip_ratio
k_rolled, t_rolled = hover("hover")
k_line, t_line = hover("tip")
assert k_rolled < 0.85 and t_rolled > 0.99, ("rolled-up near wake", k_rolled, t_rolled)
assert 0.93 < k_line < 1.3, ("lifting line: induced power over ideal", k_line)
assert t_line < 0.6, ("lifting line: last station's load over the largest", t_line)
PY

if $PY -c "import matplotlib" 2>/dev/null; then
  $PY "$SRC/scripts/plot_wake.py" "$TMP/wake.csv" "$TMP/inflow.csv" -o "$TMP/fw" >/dev/null \
    || fail "plot_wake.py exited $?"
  [ -s "$TMP/fw_wake.png" ] && [ -s "$TMP/fw_inflow.png" ] || fail "plot_wake.py wrote no PNGs"
else
  echo "note: matplotlib missing, plot_wake.py not run"
fi
# The curved tip vortex (wake.self_induction = "curved", README "Free wake: the curved tip vortex"):
# the case converges, and its tip vortex one revolution old lies lower than the straight segments'
# (reference: the local induction of a curved filament runs along its binormal, downward for a
# positive tip circulation turning clockwise from above; the segments miss 36-59 % of it,
# tests/unit/inflow_filament_curvature.cpp). Measured 0.012 R lower (0.261 R against 0.249 R below
# the release point); bound: lower by 0.002-0.05 R.
"$BIN" case --set flight.mu=0.3 --set inflow.model=free_wake --set wake.self_induction=curved --json \
  --wake "$TMP/wake_curved.csv" >"$TMP/curved.json" 2>"$TMP/errc" \
  || fail "free-wake case with the curved tip vortex exited $?: $(tail -3 "$TMP/errc")"
$PY - "$TMP/wake.csv" "$TMP/wake_curved.csv" <<'PY' || fail "the curved tip vortex"
import csv, sys
def drop(f, age=360.0):
    rows = [r for r in csv.DictReader(l for l in open(f) if not l.startswith("#"))]
    z = lambda a: [float(r["z_over_R"]) for r in rows if abs(float(r["age_deg"]) - a) < 1e-6]
    return sum(z(age)) / len(z(age)) - sum(z(0.0)) / len(z(0.0))
d = drop(sys.argv[2]) - drop(sys.argv[1])
assert -0.05 < d < -0.002, ("curved minus segments, z at one revolution / R", d)
PY

echo "free_wake: ok"
