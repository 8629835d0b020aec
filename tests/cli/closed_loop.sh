#!/usr/bin/env bash
# `rotorsweep case` with control.hhc (README "Closed-loop HHC (one case)", docs/case-output.md
# "control"): the JSON has the control object with the fields scripts rely on (issue 5 names), the
# final control within the saturation limit, a lower vibration objective than the baseline, and the
# discrete-jet rerun; an HHC case without an actuator is bad input (exit 2). Cheap tolerances as in
# tests/unit/case_closed_loop.cpp, whose numbers (97.4 % continuous, 97.2 % discrete) are the reference.
set -u
source "${2:-.}/tests/support/cli_test.sh"
common=(--set flight.mu=0.3 --set solver.periodic_tol=1e-3 --set solver.trim_tol=1e-3 --set control.hhc=classical)

"$BIN" case --json "${common[@]}" --set actuator.kind=afc --set control.saturation_power_kw=0.1 \
  --set control.fd_step=0.05 >"$TMP/a.json" 2>"$TMP/err" || fail "closed-loop case exited $?: $(cat "$TMP/err")"
python3 - "$TMP/a.json" <<'PY' || fail "control JSON"
import json, math, sys
d = json.load(open(sys.argv[1]))
assert d["converged"] is True, d["reason"]
c = d["control"]
for k in ["ok", "reason", "hhc", "actuator", "converged", "control_updates", "saturated", "limit", "control_input",
          "u", "amplitude", "phase_deg", "history", "vibration_reduction_pct", "vibration_reduction_discrete_pct",
          "jet_power_kw", "power_penalty_drag_pct", "power_penalty_actuation_pct", "baseline", "discrete",
          "sensitivity", "revolutions", "wall_time_s"]:
    assert k in c, k
assert c["ok"] is True and c["reason"] is None and c["hhc"] == "classical" and c["actuator"] == "afc"
assert c["control_input"] == ["u2c", "u2s", "u3c", "u3s", "u4c", "u4s", "u5c", "u5s"]
assert len(c["u"]) == 8 and len(c["amplitude"]) == 4 and len(c["phase_deg"]) == 4
for n in range(4):
    assert abs(c["amplitude"][n] - math.hypot(c["u"][2 * n], c["u"][2 * n + 1])) < 1e-15
u_lim = (0.1 / 3.6) ** (1 / 3)
assert abs(c["limit"]["u_lim"] - u_lim) < 1e-12 and c["limit"]["max_excess"] <= 0
# The final control's peak |u_cont| over a fine grid, from the harmonics in the JSON.
peak = max(abs(sum(c["u"][2 * n] * math.cos((n + 2) * p) + c["u"][2 * n + 1] * math.sin((n + 2) * p)
                   for n in range(4))) for p in (2 * math.pi * i / 7200 for i in range(7200)))
assert peak <= u_lim * (1 + 1e-9), (peak, u_lim)
h = c["history"]
assert len(h["u"]) == c["control_updates"] + 1 == len(h["J_nd"]) and h["u"][0] == [0.0] * 8
assert h["J_nd"][0] == c["baseline"]["vibration_objective_nd"]
assert c["u"] == h["u"][-1]
J0, J = c["baseline"]["vibration_objective_nd"], d["hub"]["vibration_objective_nd"]
assert abs(c["vibration_reduction_pct"] - 100 * (1 - J / J0)) < 1e-9
assert c["vibration_reduction_pct"] > 80, c["vibration_reduction_pct"]
assert c["discrete"] is not None and c["vibration_reduction_discrete_pct"] > 90, c["vibration_reduction_discrete_pct"]
s = c["sensitivity"]
assert len(s["T"]) == 12 and all(len(r) == 8 for r in s["T"]) and s["output"][0] == "Fx4c"
assert len(s["block_determinants"]) == 4 and len(s["block_determinants"][0]) == 6
assert s["stencil"] == "central" and s["evaluations"] == 17 and s["steps"] == [0.05] * 8
assert c["revolutions"] > d["revolutions"] > 0
assert abs(c["power_penalty_actuation_pct"] - 100 * c["jet_power_kw"] / c["baseline"]["power_kw"]) < 1e-9
assert abs(c["power_penalty_drag_pct"] - 100 * (d["power_kw"] / c["baseline"]["power_kw"] - 1)) < 1e-9
PY

# The text form has the control block.
"$BIN" case "${common[@]}" --set actuator.kind=afc --set control.saturation_power_kw=0.1 --set control.fd_step=0.05 \
  --set control.discrete_rerun=false --set control.max_updates=1 >"$TMP/a.txt" 2>&1 || fail "text exited $?"
grep -q "closed-loop HHC (classical, jets)" "$TMP/a.txt" || fail "text block: $(cat "$TMP/a.txt")"
grep -q "vibration reduction" "$TMP/a.txt" || fail "text block: $(cat "$TMP/a.txt")"

# No actuator: bad input.
"$BIN" case "${common[@]}" >/dev/null 2>"$TMP/bad.err"
rc=$?
[ "$rc" = 2 ] || fail "HHC without an actuator exited $rc, expected 2"
grep -q "actuator" "$TMP/bad.err" || fail "message: $(cat "$TMP/bad.err")"
echo "closed-loop case: ok"
