#!/usr/bin/env bash
# `rotorsweep case` from the outside: the JSON layout the README documents, exit statuses 0/2/3,
# the loads map (written whole or not at all), the default job, and identical output on a rerun.
set -u
source "${2:-.}/tests/support/cli_test.sh"

"$BIN" case --json --loads-map "$TMP/map.csv" >"$TMP/a.json" 2>"$TMP/err" || fail "case --json exited $?: $(cat "$TMP/err")"
python3 - "$TMP/a.json" <<'PY' || fail "JSON layout"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["converged"] is True, d
for k in ["theta0_deg", "theta1c_deg", "theta1s_deg", "theta0t_deg", "alpha_R_deg", "phi_R_deg"]:
    assert isinstance(d["trim"][k], float), k
assert d["trim"]["residual_norm"] < d["trim"]["tolerance"]
assert len(d["hub"]["harmonics_nd"]) == 12 and len(d["hub"]["harmonics_si"]) == 12
assert d["hub"]["components"][0] == "Fx4c" and d["hub"]["components"][11] == "Mz4s"
J = sum(x * x for x in d["hub"]["harmonics_nd"])
assert abs(d["hub"]["vibration_objective_nd"] - J) <= 1e-12 * J, (J, d["hub"]["vibration_objective_nd"])
assert abs(d["CT"] - 0.005) < 5e-5, d["CT"]      # trimmed to the weight coefficient
assert 100 < d["power_kw"] < 600, d["power_kw"]
assert 0 < d["inflow"]["lambda_mean"] < 0.1
assert d["revolutions"] > 0 and d["periodic"]["change"] < d["periodic"]["tolerance"]
assert len(d["modes"]["flap"]) == 3 and len(d["modes"]["lag"]) == 2 and len(d["modes"]["torsion"]) == 2
PY
head -2 "$TMP/map.csv" | tail -1 | grep -q "^psi_deg,r_over_R,alpha_eff_deg,mach,M2Cn,M2Cm$" || fail "loads map header"
rows=$(grep -vc '^#\|^psi_deg' "$TMP/map.csv")
[ "$rows" -eq $((72 * 19)) ] || fail "loads map has $rows rows, expected 72 x 19"

# The same input gives the same output (all but the wall time).
"$BIN" case --json >"$TMP/b.json" || fail "rerun exited $?"
python3 - "$TMP/a.json" "$TMP/b.json" <<'PY' || fail "rerun differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for d in (a, b):
    d.pop("wall_time_s")
assert a == b
PY

# A case that cannot reach a periodic state in its revolution cap: status 3, converged false, a
# reason, and no loads map.
"$BIN" case --json --set solver.max_revolutions=2 --loads-map "$TMP/none.csv" >"$TMP/c.json" 2>/dev/null
st=$?
[ $st -eq 3 ] || fail "non-converged case exited $st, expected 3"
python3 -c "import json,sys; d=json.load(open('$TMP/c.json')); assert d['converged'] is False and d['reason'], d" \
  || fail "non-converged JSON"
[ ! -e "$TMP/none.csv" ] || fail "a loads map was written for a failed case"

# A case past its wall-clock limit fails the same way, saying so.
"$BIN" case --json --set solver.max_case_seconds=0.1 >"$TMP/d.json" 2>/dev/null
[ $? -eq 3 ] || fail "time-limited case did not exit 3"
grep -q "time limit" "$TMP/d.json" || fail "time-limit reason missing: $(cat "$TMP/d.json")"
# It computed no loads, so it reports none (null), not zeros or uninitialised memory.
python3 - "$TMP/d.json" <<'PY' || fail "a failed case reported loads: $(cat "$TMP/d.json")"
import json, sys
d = json.load(open(sys.argv[1]))
h = d["hub"]
values = h["harmonics_nd"] + h["harmonics_si"] + h["mean_nd"] + h["mean_si"]
values += [h["vibration_objective_nd"], d["CT"], d["thrust_n"], d["power_kw"]]
assert all(v is None for v in values), values
PY

# Bad input: status 2, a message naming the key, nothing on stdout.
"$BIN" case --set rotor.radus=5 >"$TMP/out" 2>"$TMP/err"
st=$?
[ $st -eq 2 ] || fail "unknown key exited $st"
grep -q "did you mean 'rotor.radius'" "$TMP/err" || fail "unknown-key message: $(cat "$TMP/err")"
[ ! -s "$TMP/out" ] || fail "stdout not empty on bad input"
"$BIN" case --set flight.mu=-0.1 >"$TMP/out" 2>"$TMP/err"
[ $? -eq 2 ] && grep -q "flight.mu" "$TMP/err" || fail "negative mu not rejected: $(cat "$TMP/err")"
printf '[flight]\nmu = 0.3\nCW = \n' >"$TMP/bad.toml"
"$BIN" case "$TMP/bad.toml" >"$TMP/out" 2>"$TMP/err"
[ $? -eq 2 ] && grep -q "bad.toml:3:" "$TMP/err" || fail "syntax error not located: $(cat "$TMP/err")"

# Jets: a half-strength square wave (seed 6.3) converges and reports its jet power. Reference: the cube
# law of physics-defaults.md, 3.6 kW per blade at full strength, so 4 x 3.6 x 0.5^3 = 1.8 kW with a jet
# always on; the 2 deg switching ramps (8 per revolution at 4/rev) take a few percent off.
"$BIN" case --set actuator.kind=afc --set actuator.harmonic=4 --set actuator.amplitude=0.5 --json >"$TMP/afc.json" \
  || fail "AFC case exited $?"
python3 - "$TMP/afc.json" <<'PY' || fail "AFC case output"
import json, sys
d = json.load(open(sys.argv[1]))
a = d["actuator"]
assert d["converged"], d["reason"]
assert 1.6 < a["jet_power_kw"] < 1.8, a
assert 0.0 < a["cmu_avg"] < 0.005, a
assert "reconstruction" in a["rom_table"], a
PY

# Microflap: the same 4/rev half-strength square wave drives the flap, 0.75 +- 0.375 %c (seed 5.18 with
# our map delta_0 + (delta_max / 2) u). Reference: a signal symmetric about zero averages to delta_0 =
# 0.0075; the flap is electromechanical, its actuation power is not modelled and reported as 0.
"$BIN" case --set actuator.kind=microflap --set actuator.harmonic=4 --set actuator.amplitude=0.5 --json \
  >"$TMP/flap.json" || fail "microflap case exited $?"
python3 - "$TMP/flap.json" <<'PY' || fail "microflap case output"
import json, sys
d = json.load(open(sys.argv[1]))
a = d["actuator"]
assert d["converged"], d["reason"]
assert a["kind"] == "microflap", a
assert a["jet_power_kw"] == 0.0 and "not modelled" in a["power_note"], a
assert abs(a["mean_deflection"] - 0.0075) < 1e-9, a
assert "estimate" in a["increment_table"], a
PY

# A response that grows without bound says so (engine/dynamics/response_growth.hpp): a soft torsion
# mode with dynamic stall (low k_m/c and torsion frequency, nose-down C_m0; README, "Which estimates
# matter") twists the tip by thousands of degrees before CVODE gives up, and the reason names it.
"$BIN" case --json --set blade.radius_of_gyration=0.205 --set aero.cm0=-0.017 --set blade.torsion_frequency=2.9 \
  >"$TMP/u.json" 2>/dev/null
st=$?
[ $st -eq 3 ] || fail "unstable case exited $st, expected 3"
grep -q "elastic tip twist grew from" "$TMP/u.json" || fail "no growth in the reason: $(cat "$TMP/u.json")"
grep -q "unstable" "$TMP/u.json" || fail "the reason does not say unstable: $(cat "$TMP/u.json")"
grep -q "grew from" "$TMP/a.json" && fail "a converged case carries a growth diagnosis"

# --stability: the Floquet analysis of the converged response (README, "Stability"); the default rotor
# is stable, its least damped eigenvalue the lag 1 - torsion 1 exponent (multiplier 0.88 measured).
"$BIN" case --json --stability >"$TMP/s.json" 2>"$TMP/err" || fail "case --stability exited $?: $(cat "$TMP/err")"
python3 - "$TMP/s.json" <<'PY' || fail "stability JSON: $(head -c 600 "$TMP/s.json")"
import json, sys
s = json.load(open(sys.argv[1]))["stability"]
assert s["method"] == "Floquet, frozen inflow" and s["states"] > 14, s
assert 0.5 < s["largest_multiplier"] < 1.0, s
assert s["largest_mode"] in ("lag 1", "torsion 1"), s
m = s["modes"]
assert m[0]["multiplier"] == s["largest_multiplier"]
assert all(a["multiplier"] >= b["multiplier"] for a, b in zip(m, m[1:]))
for k in ("mode", "frequency_per_rev", "damping_ratio", "decay_per_rad", "multiplier", "participation"):
    assert k in m[0], k
PY
"$BIN" case --stability --set control.hhc=classical >/dev/null 2>&1
[ $? -eq 2 ] || fail "--stability with a closed loop is not exit 2"

# The default job (no sub-command) is the default sweep: a cube in the working directory, and where
# it is and how to open it on stdout; run again, it reports the finished cube.
(cd "$TMP" && "$BIN" >default.txt 2>&1) || fail "default job exited $?: $(tail -3 "$TMP/default.txt")"
grep -q "^cube: rotorsweep-default.h5" "$TMP/default.txt" || fail "default job output: $(tail -3 "$TMP/default.txt")"
[ -f "$TMP/rotorsweep-default.h5" ] || fail "no default cube"
(cd "$TMP" && "$BIN" >again.txt 2>&1) || fail "second default job exited $?: $(tail -3 "$TMP/again.txt")"
echo "case.sh: all checks passed"
