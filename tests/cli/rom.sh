#!/usr/bin/env bash
# `rotorsweep rom prml|fit|eval`: the training signal, a round trip signal -> ROM response -> fit that
# gives the table's parameters back, a step response against K (1 - e^{-s/tau}) / U (seed 3.4-3.9,
# analytic), and exit status 2 with file:line:col and nothing half-written on bad input.
# Usage: bash rom.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"
tmp=$TMP

# --- prml: 3 stages, period 26 clocks (seed app. A), 9 x (+1), 9 x (-1), 8 x 0 per period.
"$BIN" rom prml >"$tmp/p.csv" || fail "prml"
[ "$(head -1 "$tmp/p.csv")" = "psi_deg,level" ] || fail "prml header: $(head -1 "$tmp/p.csv")"
python3 - "$tmp/p.csv" <<'PY' || fail "prml content"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 749, len(rows)  # one period, 26 / 12.5 rev, 360 samples per rev, both ends
lv = [int(r["level"]) for r in rows]
# clock values: sample i holds clock floor(i * 12.5 / 360)
clocks = {}
for i, l in enumerate(lv):
    clocks.setdefault(int(i * 12.5 / 360 + 1e-9), set()).add(l)
assert all(len(v) == 1 for v in clocks.values()), "level changed inside a clock period"
seq = [clocks[k].pop() for k in range(26)]
assert seq.count(1) == 9 and seq.count(-1) == 9 and seq.count(0) == 8, seq
assert len(clocks) == 26  # 748 samples of 28.8 each: the last one is still in clock 25
PY
"$BIN" rom prml --stages 4 --revs 13 --samples-per-rev 50 --omega 44.4 -o "$tmp/p4.csv" >"$tmp/out" || fail "prml 4"
[ ! -s "$tmp/out" ] || fail "prml -o wrote to stdout"
python3 - "$tmp/p4.csv" <<'PY' || fail "prml 4 stages"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert list(rows[0].keys()) == ["psi_deg", "time", "level"]
assert len(rows) == 13 * 50 + 1
lv = [int(r["level"]) for r in rows]
seq = [lv[int(math.ceil(k * 50 / 12.5))] for k in range(160)]  # first sample of each clock (exactly 4 per clock)
assert seq[:80] == seq[80:], "period 80 = 3^4 - 1"
assert min(p for p in range(1, 81) if seq[p:p + 80] == seq[:80]) == 80
assert abs(float(rows[50]["time"]) - 2 * math.pi / 44.4) < 1e-9
PY

# --- eval: unit step of the PS jet against the analytic response, built-in table.
"$BIN" rom eval --mach 0.5 --alpha-deg 2 --step ps --length 40 --ds 0.1 >"$tmp/step.csv" || fail "eval --step"
python3 - "$tmp/step.csv" <<'PY' || fail "step response"
import math, sys
lines = open(sys.argv[1]).read().splitlines()
par = {l[2:].split(" = ")[0]: l[2:].split(" = ")[1] for l in lines if l.startswith("# ") and " = " in l}
rows = [l for l in lines if not l.startswith("#")]
assert rows[0] == "reduced_time,u_ss,u_ps,U,dcl,dcm,dcd", rows[0]
data = [list(map(float, r.split(","))) for r in rows[1:]]
assert len(data) == 401
for load, col in (("l", 4), ("m", 5), ("d", 6)):
    K, tau = float(par["K_%s_ps" % load]), float(par["tau_%s_ps" % load])
    for s, *_ in data:
        pass
    for r in data:
        s, U = r[0], r[3]
        exact = K * (1 - math.exp(-s / tau)) / U
        assert abs(r[col] - exact) <= 1e-8 * abs(K / U), (load, s, r[col], exact)
assert abs(data[0][3] - 0.5 * 340.3) < 1e-9
PY

# --- round trip: the 3-stage signal in time (omega 44.4 rad/s) -> eval -> fit gives the table's K, tau.
"$BIN" rom prml --omega 44.4 --samples-per-rev 720 -o "$tmp/sig.csv" || fail "prml for eval"
"$BIN" rom eval --mach 0.45 --alpha-deg 3 --input "$tmp/sig.csv" -o "$tmp/hist.csv" || fail "eval --input"
head -30 "$tmp/hist.csv" | grep -q "^time,reduced_time,u_ss,u_ps,U,dcl,dcm,dcd$" || fail "eval header"
"$BIN" rom fit "$tmp/hist.csv" -o "$tmp/table.csv" >"$tmp/summary" || fail "fit"
grep -q "hist.csv: mach 0.45, alpha_deg 3" "$tmp/summary" || fail "fit summary: $(cat "$tmp/summary")"
python3 - "$tmp/hist.csv" "$tmp/table.csv" <<'PY' || fail "fit does not give the parameters back"
import sys
par = {l[2:].split(" = ")[0]: l[2:].split(" = ")[1] for l in open(sys.argv[1]) if l.startswith("# ") and " = " in l}
rows = [l.strip() for l in open(sys.argv[2]) if not l.startswith("#")]
assert rows[0] == ("mach,alpha_deg,K_l_ss,K_l_ps,K_m_ss,K_m_ps,K_d_ss,K_d_ps,"
                   "tau_l_ss,tau_l_ps,tau_m_ss,tau_m_ps,tau_d_ss,tau_d_ps"), rows[0]
assert len(rows) == 2
got = dict(zip(rows[0].split(","), map(float, rows[1].split(","))))
assert got["mach"] == 0.45 and got["alpha_deg"] == 3
for k, v in got.items():
    if k in ("mach", "alpha_deg"):
        continue
    want = float(par[k])
    assert abs(v - want) <= 1e-6 * abs(want), (k, v, want)
PY
# --mach / --alpha-deg override the file's comments; several files give several rows.
"$BIN" rom fit "$tmp/hist.csv" "$tmp/hist.csv" --mach 0.3 --alpha-deg -1 >"$tmp/t2.csv" || fail "fit to stdout"
[ "$(grep -vc '^#' "$tmp/t2.csv")" -eq 3 ] || fail "two rows expected"
grep -q "^0.3,-1," "$tmp/t2.csv" || fail "override of mach/alpha"

# --- bad input: exit 2, a message naming file:line:col, nothing on stdout, no file half-written.
expect2() {  # expect2 PATTERN ARGS...: stderr must contain PATTERN
  local pat="$1"; shift
  "$BIN" rom "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "expected exit 2 for 'rom $*', got $rc: $(cat "$tmp/err")"
  grep -qF -- "$pat" "$tmp/err" || fail "message for 'rom $*' lacks '$pat': $(cat "$tmp/err")"
  [ ! -s "$tmp/out" ] || fail "stdout written for 'rom $*'"
}
sed '40s/^\([^,]*,[^,]*,[^,]*,[^,]*,[^,]*,\)[^,]*/\1oops/' "$tmp/hist.csv" >"$tmp/bad.csv"
line=$(grep -n oops "$tmp/bad.csv" | cut -d: -f1)
col=$(( $(sed -n "${line}p" "$tmp/bad.csv" | cut -d, -f1-5 | wc -c) + 1 ))
echo "old table" >"$tmp/keep.csv"
expect2 "$tmp/bad.csv:$line:$col: column 'dcl': 'oops' is not a finite number" fit "$tmp/hist.csv" "$tmp/bad.csv" -o "$tmp/keep.csv"
[ "$(cat "$tmp/keep.csv")" = "old table" ] || fail "the output file was overwritten on failure"
[ ! -e "$tmp/keep.csv.tmp" ] || fail "temporary file left behind"
expect2 "$tmp/bad.csv:$line:$col" fit "$tmp/bad.csv" -o "$tmp/new.csv"
[ ! -e "$tmp/new.csv" ] || fail "output written on failure"
grep -v '^# mach' "$tmp/hist.csv" >"$tmp/nomach.csv"
expect2 "nomach.csv: no Mach number" fit "$tmp/nomach.csv"
expect2 "missing.csv: cannot open" fit "$tmp/missing.csv"
expect2 "--stages must be 2 to 8" prml --stages 9
expect2 "--clock-per-rev must be > 0" prml --clock-per-rev 0
expect2 "one of --input CSV and --step" eval --mach 0.5 --alpha-deg 0
expect2 "--step must be ss or ps" eval --mach 0.5 --alpha-deg 0 --step both
expect2 "--mach must be > 0 and < 1" eval --mach 1.5 --alpha-deg 0 --step ss
printf 'time,level\n0,0\n0.01,2\n' >"$tmp/lv.csv"
expect2 "lv.csv:3:6: column 'level': 2 is outside [-1, 1]" eval --mach 0.5 --alpha-deg 0 --input "$tmp/lv.csv"
printf 'time,u\n0,0\n' >"$tmp/nojet.csv"
expect2 "nojet.csv:1: needs the columns 'u_ss' and 'u_ps'" eval --mach 0.5 --alpha-deg 0 --input "$tmp/nojet.csv"
echo "rom.sh: ok"
