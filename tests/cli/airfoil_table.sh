#!/usr/bin/env bash
# aero.airfoil_table: a C81 table of the seed's closed-form static data (scripts/make_c81_table.py, an
# independent implementation of seed 4.24-4.27, the 2 pi / beta slope and the polar) gives what the
# engine's closed forms give, and bad tables are exit 2 with the file, line and key.
#   - the section pitching 0-20 deg through stall at M = 0.3, a Mach number of the table: C_l, C_m, C_d
#     within 1e-3 of the closed forms with the 7-character C81 file (fields of 4 decimals, 5e-5, and PCHIP
#     on 0.5-deg nodes rounding the closed forms' slope break at alpha_cr; measured 2e-4); between Mach
#     numbers (0.57) within the change of the closed forms over the interval (below);
#   - the trimmed rotor at mu = 0.30 with the 12-digit file: trim within 0.01 deg, J within 1 %, C_P
#     within 0.1 % (the trim stops at solver.trim_tol = 1e-4; measured 0.004 deg, 0.1 %, 0.04 %) with
#     the default fit window [-2, 2] deg, inside the closed forms' linear range (alpha_cr = 15 (1 - M^2)
#     deg, 2.9 deg at M = 0.9) at every Mach number the rotor reaches.
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"

$PY "$SRC/scripts/make_c81_table.py" cf.c81 || fail "make_c81_table.py"
$PY "$SRC/scripts/make_c81_table.py" cfp.c81 --precise || fail "make_c81_table.py --precise"
head -1 cf.c81 | grep -q "^ONERA closed forms acr 15     209120912091$" || fail "C81 header: $(head -1 cf.c81)"

args="--motion pitch --mean-deg 10 --amp-deg 10 --k 0.1 --mach 0.3 --json"
"$BIN" section $args >closed.json || fail "section, closed forms"
"$BIN" section $args --airfoil-table cf.c81 >table.json || fail "section, table"
$PY - closed.json table.json <<'PY' || fail "section: table against closed forms"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert max(a["alpha_deg"]) > 19.9  # the loop goes through stall (alpha_cr = 13.65 deg at M = 0.3)
for k in ("cl", "cm", "cd"):
    d = max(abs(x - y) for x, y in zip(a[k], b[k]))
    assert d < 1e-3, (k, d)
PY

# Between the table's Mach numbers the closed forms' static curve moves fast near the onset (alpha_cr =
# 15 (1 - M^2)); shape-preserving PCHIP along Mach stays within the two columns' values, so its error is
# bounded by how much the curve changes over the interval 0.55-0.60 (computed from the closed forms; the
# ONERA states filter it further). Measured at M = 0.57: 2.2e-2 in C_l against a bound of 7.3e-2.
args="--motion pitch --mean-deg 10 --amp-deg 10 --k 0.1 --mach 0.57 --json"
"$BIN" section $args >closed57.json || fail "section, closed forms, M = 0.57"
"$BIN" section $args --airfoil-table cf.c81 >table57.json || fail "section, table, M = 0.57"
$PY - closed57.json table57.json "$SRC/scripts/make_c81_table.py" <<'PY' || fail "section at M = 0.57: table against closed forms"
import importlib.util, json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
spec = importlib.util.spec_from_file_location("c81", sys.argv[3])
c81 = importlib.util.module_from_spec(spec)
spec.loader.exec_module(c81)
f = lambda al, m, k: c81.static_coefficients(al, m, 15.0, 0.0074, 0.00961, 0.29395, 0.0)[k]
for k, name in enumerate(("cl", "cd", "cm")):
    bound = max(abs(f(al / 10, 0.60, k) - f(al / 10, 0.55, k)) for al in range(0, 201))
    d = max(abs(x - y) for x, y in zip(a[name], b[name]))
    assert d < bound, (name, d, bound)
PY

"$BIN" case --json --set flight.mu=0.30 >closed_case.json || fail "case, closed forms"
"$BIN" case --json --set flight.mu=0.30 --set aero.airfoil_table=cfp.c81 >table_case.json || fail "case, table"
$PY - closed_case.json table_case.json <<'PY' || fail "case: table against closed forms"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert a["converged"] and b["converged"]
for k, v in a["trim"].items():
    if k.endswith("_deg"):
        assert abs(v - b["trim"][k]) < 0.01, (k, v, b["trim"][k])
ja, jb = a["hub"]["vibration_objective_nd"], b["hub"]["vibration_objective_nd"]
assert abs(jb / ja - 1) < 0.01, (ja, jb)
assert abs(b["CP"] / a["CP"] - 1) < 1e-3, (a["CP"], b["CP"])
PY

# Bad input: exit 2, the file and line, the key and where it was set; nothing on stdout.
expect2() {
  local want="$1"
  shift
  "$BIN" "$@" >out.txt 2>err.txt
  local st=$?
  [ $st -eq 2 ] || fail "'$*': exit $st, expected 2: $(cat err.txt)"
  [ ! -s out.txt ] || fail "'$*': wrote to stdout"
  grep -qF -- "$want" err.txt || fail "'$*': message: $(cat err.txt)"
}
sed '5s/^\(.......\)......./\1    abc/' cf.c81 >bad.c81
expect2 "aero.airfoil_table = 'bad.c81': bad.c81:5: lift (C_l) table row 1 of 91: field 2 (columns 8-14) '    abc' is not a finite number" \
  case --set aero.airfoil_table=bad.c81
head -100 cf.c81 >short.c81
expect2 "short.c81:100: the file ends where lift (C_l) table row 33 of 91 should follow" \
  case --set aero.airfoil_table=short.c81
expect2 "has 1 alpha nodes in the fit window [0.1, 0.6] deg (aero.airfoil_fit_min_deg, aero.airfoil_fit_max_deg); 2 are needed" \
  case --set aero.airfoil_table=cf.c81 --set aero.airfoil_fit_min_deg=0.1 --set aero.airfoil_fit_max_deg=0.6
expect2 "aero.airfoil_fit_min_deg = 2.0 must be below aero.airfoil_fit_max_deg = 1.0" \
  case --set aero.airfoil_table=cf.c81 --set aero.airfoil_fit_min_deg=2 --set aero.airfoil_fit_max_deg=1
expect2 "no_such.c81" case --set aero.airfoil_table=no_such.c81
expect2 "bad.c81:5" section --motion pitch --amp-deg 5 --k 0.1 --mach 0.3 --airfoil-table bad.c81
expect2 "has 1 alpha nodes in the fit window [0.1, 0.6] deg" section --motion pitch --amp-deg 5 --k 0.1 --mach 0.3 \
  --airfoil-table cf.c81 --airfoil-fit-min-deg 0.1 --airfoil-fit-max-deg 0.6

# The closed forms' own keys are unused with a table, and say so.
"$BIN" case --json --set flight.mu=0.30 --set aero.airfoil_table=cf.c81 --set aero.cd0=0.009 >w.json 2>w.txt ||
  fail "case with an unused key: $(cat w.txt)"
grep -q "aero.cd0 = 0.009 is unused: aero.airfoil_table is set" w.txt || fail "no warning: $(cat w.txt)"
echo "airfoil_table: ok"
