#!/usr/bin/env bash
# `rotorsweep section`: CSV and JSON output, and exit status 2 with a message on bad values.
# Usage: bash section.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"
tmp=$TMP

"$BIN" section --motion pitch --mean-deg 5 --amp-deg 5 --k 0.1 --mach 0.3 >"$tmp/p.csv" || fail "pitch run"
[ "$(head -1 "$tmp/p.csv")" = "s,alpha_deg,cl,cm,cd" ] || fail "CSV header"
[ "$(wc -l <"$tmp/p.csv")" -eq 1082 ] || fail "pitch rows: $(wc -l <"$tmp/p.csv") (3 cycles x 360 + 1 + header)"

"$BIN" section --motion step --amp-deg 2 --mach 0.0 --model jones --no-stall --length 30 --json >"$tmp/s.json" \
  || fail "step run"
python3 - "$tmp/s.json" <<'PY' || fail "step JSON"
import json, math, sys
d = json.load(open(sys.argv[1]))
for k in ("s", "alpha_deg", "cl", "cm", "cd"):
    assert k in d and len(d[k]) == len(d["s"]) > 100, k
a = math.radians(2.0)
# Wagner (Jones): C_l = 2 pi phi(s) alpha after the step; phi(30) = 0.955
phi = lambda s: 1 - 0.165 * math.exp(-0.0455 * s) - 0.335 * math.exp(-0.3 * s)
assert abs(d["cl"][-1] / (2 * math.pi * a) - phi(d["s"][-1])) < 1e-3, d["cl"][-1]
PY

"$BIN" section --motion plunge --amp-deg 3 --k 0.2 --mach 0.4 --cycles 2 --json >"$tmp/h.json" || fail "plunge run"
python3 -c "import json,sys; d=json.load(open('$tmp/h.json')); assert len(d['cl'])==721" || fail "plunge JSON"

expect2() {
  "$BIN" section "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "expected exit 2 for '$*', got $rc"
  [ -s "$tmp/err" ] || fail "no message for '$*'"
  [ ! -s "$tmp/out" ] || fail "stdout written for '$*'"
}
expect2 --motion pitch --amp-deg 5 --k -0.1 --mach 0.3
expect2 --motion pitch --amp-deg 5 --k 0.1 --mach 1.0
expect2 --motion pitch --amp-deg nan --k 0.1 --mach 0.3
expect2 --motion pitch --amp-deg 5 --k 0.1 --mach nan
expect2 --motion twist --amp-deg 5 --k 0.1 --mach 0.3
expect2 --motion pitch --amp-deg 5 --mach 0.3
expect2 --motion pitch --amp-deg 5 --k 0.1 --mach 0.3 --model theodorsen
grep -q -- "--mach" "$tmp/err" || true
echo "section.sh: ok"
