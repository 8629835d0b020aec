#!/usr/bin/env bash
# `rotorsweep modes`: frequency targets met, JSON clean on stdout, fan plot, bad targets -> exit 2.
# Usage: bash modes.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"

"$BIN" modes --json >"$TMP/modes.json" 2>"$TMP/err" || fail "modes --json exited $?: $(cat "$TMP/err")"
python3 - "$TMP/modes.json" <<'PY' || fail "modes --json content"
import json, sys
d = json.load(open(sys.argv[1]))  # stdout must be one JSON object and nothing else
for k in ("flap", "lag", "torsion", "flap_rad_s", "lag_rad_s", "torsion_rad_s", "stiffness"):
    assert k in d, k
assert len(d["flap"]) == 3 and len(d["lag"]) == 2 and len(d["torsion"]) == 2
# Defaults (reference/physics-defaults.md): stiffnesses solved for 1.12, 0.73, 3.17 /rev.
for k, t in (("flap", 1.12), ("lag", 0.73), ("torsion", 3.17)):
    assert abs(d[k][0] - t) < 1e-8, (k, d[k][0])
    assert d[k] == sorted(d[k]), k
    for a, b in zip(d[k], d[k + "_rad_s"]):
        assert abs(b - a * 44.4) < 1e-9 * b, (k, a, b)  # rotor.omega default 44.4 rad/s
    assert d["stiffness"][k] > 0
PY

"$BIN" modes >"$TMP/modes.txt" 2>&1 || fail "modes (text) exited $?"
grep -q "flap" "$TMP/modes.txt" && grep -q "1.120000" "$TMP/modes.txt" && grep -q "GJ" "$TMP/modes.txt" \
  || fail "text table: $(cat "$TMP/modes.txt")"

"$BIN" modes --omega-sweep --json >"$TMP/fan.json" 2>"$TMP/err" || fail "fan --json exited: $(cat "$TMP/err")"
python3 - "$TMP/fan.json" <<'PY' || fail "fan plot content"
import json, sys
fan = json.load(open(sys.argv[1]))
assert isinstance(fan, list) and len(fan) == 13, len(fan)
for k, p in enumerate(fan):
    assert abs(p["omega_ratio"] - 0.1 * k) < 1e-12
    for key in ("flap", "lag", "torsion", "flap_rad_s"):
        assert key in p
# Flap and torsion frequencies rise with rotor speed; nominal speed reproduces the targets.
for a, b in zip(fan, fan[1:]):
    assert b["flap"][0] > a["flap"][0] and b["torsion"][0] > a["torsion"][0]
assert abs(fan[10]["flap"][0] - 1.12) < 1e-8 and abs(fan[10]["lag"][0] - 0.73) < 1e-8
PY
"$BIN" modes --omega-sweep >"$TMP/fan.txt" 2>&1 || fail "fan (text) exited $?"
[ "$(grep -c '^[01]\.[0-9]0 ' "$TMP/fan.txt")" -eq 13 ] || fail "fan text rows: $(cat "$TMP/fan.txt")"

# Overrides: hub offset, given stiffness, and a configuration file.
"$BIN" modes --set rotor.root_offset=0.05 --set blade.flap_stiffness=0.0099637964584767 --json \
  >"$TMP/set.json" 2>"$TMP/err" || fail "--set exited: $(cat "$TMP/err")"
cat >"$TMP/case.toml" <<'TOML'
[blade]
flap_frequency = 1.15
TOML
"$BIN" modes "$TMP/case.toml" --json >"$TMP/file.json" 2>"$TMP/err" || fail "FILE exited: $(cat "$TMP/err")"
python3 - "$TMP/set.json" "$TMP/file.json" <<'PY' || fail "overrides"
import json, sys
s = json.load(open(sys.argv[1])); f = json.load(open(sys.argv[2]))
assert abs(s["stiffness"]["flap"] - 0.0099637964584767) < 1e-15
assert s["flap"][0] > 1.12 + 1e-3  # same EI, hub offset stiffens (Southwell grows with e)
assert abs(s["lag"][0] - 0.73) < 1e-8 and s["root_offset"] == 0.05
assert abs(f["flap"][0] - 1.15) < 1e-8
PY

# The stiffness estimate of data/bo105_stiffness_estimate.csv places the second and third flap modes
# where the sourced Bo-105 data have them (USAAMRDL TR-75-50, Y-71 blade: 2.78 and 5.007/rev; README
# "Sourced Bo-105 data") within 2 %, and keeps the lag modes (0.732, 4.518/rev) within 1.5 %.
"$BIN" modes --json --set blade.stiffness_table="$SRC/data/bo105_stiffness_estimate.csv" >"$TMP/st.json" ||
  fail "modes with the stiffness estimate"
python3 - "$TMP/st.json" <<'PY' || fail "stiffness estimate against the sourced frequencies"
import json, sys
d = json.load(open(sys.argv[1]))
for got, want in ((d["flap"][0], 1.125), (d["flap"][1], 2.78), (d["flap"][2], 5.007)):
    assert abs(got / want - 1) < 0.02, (got, want)
for got, want in ((d["lag"][0], 0.732), (d["lag"][1], 4.518)):
    assert abs(got / want - 1) < 0.015, (got, want)
PY
# And data/bo105_stiffness_measured_estimate.csv with the measured first lag frequency: NASA TM-103867's
# 1.12, 2.78, 5.02 and 0.66, 4.33/rev, within 2 %.
"$BIN" modes --json --set blade.stiffness_table="$SRC/data/bo105_stiffness_measured_estimate.csv" \
  --set blade.lag_frequency=0.66 >"$TMP/stm.json" || fail "modes with the measured-frequency estimate"
python3 - "$TMP/stm.json" <<'PY' || fail "measured-frequency estimate against TM-103867"
import json, sys
d = json.load(open(sys.argv[1]))
for got, want in zip(d["flap"] + d["lag"], (1.12, 2.78, 5.02, 0.66, 4.33)):
    assert abs(got / want - 1) < 0.02, (got, want)
PY
printf 'r_over_R,flap,lag,torsion\n0.1,1,1,1\n1,1,1,1\n' >"$TMP/short.csv"
"$BIN" modes --json --set blade.stiffness_table="$TMP/short.csv" >"$TMP/out" 2>"$TMP/err"
[ $? -eq 2 ] || fail "a stiffness table not covering the blade: not exit 2"
grep -q "short.csv:2: column 'r_over_R': the stations must cover the blade" "$TMP/err" || fail "message: $(cat "$TMP/err")"

# A mass table (docs/blade_mass_table.md): the first modes stay on their targets (the stiffness level
# follows), a heavy root and tip raise the second flap mode (more mass where it moves little); a bad
# table is exit 2 naming the file, line and column, from `case` too.
printf 'r_over_R,mass\n0,3\n0.2,3\n0.22,1\n0.9,1\n0.92,2\n1.0,2\n' >"$TMP/mass.csv"
"$BIN" modes --json --set blade.mass_table="$TMP/mass.csv" >"$TMP/m.json" || fail "modes with a mass table"
python3 - "$TMP/m.json" <<'PY' || fail "mass table modes: $(cat "$TMP/m.json")"
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["flap"][0] - 1.12) < 1e-8 and abs(d["lag"][0] - 0.73) < 1e-8, d
assert d["flap"][1] > 3.4, d  # uniform blade: 3.36
PY
"$BIN" modes --set blade.mass_table="$TMP/mass.csv" | grep -q "blade mass 1.19" || fail "modes does not print the blade mass"
printf 'r_over_R,mass\n0,1\n0.5,-1\n1,1\n' >"$TMP/badmass.csv"
"$BIN" case --set blade.mass_table="$TMP/badmass.csv" >"$TMP/out" 2>"$TMP/err"
[ $? -eq 2 ] || fail "a negative mass: not exit 2"
grep -q "blade.mass_table.*badmass.csv:3: column 'mass': mass per length must be > 0" "$TMP/err" ||
  fail "message: $(cat "$TMP/err")"

# Unreachable target: exit 2 with a message naming the direction, nothing on stdout.
"$BIN" modes --set blade.lag_frequency=0.01 --json >"$TMP/out" 2>"$TMP/err"
rc=$?
[ $rc -eq 2 ] || fail "unreachable lag target: exit $rc"
grep -q "lag" "$TMP/err" || fail "message: $(cat "$TMP/err")"
[ ! -s "$TMP/out" ] || fail "stdout not empty on error"
echo "modes.sh: ok"
