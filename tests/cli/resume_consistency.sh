#!/usr/bin/env bash
# A resume starts from what is really on disk. A sweep of 10 000 instantly failing points (mu >= 1)
# writes and commits fast enough to be killed, replaced and resumed many times in a few seconds; the
# reference for every check is the same spec run once without interruption (the run-to-run identity:
# a case is a pure function of its configuration).
#   - kill -9 at random moments from the first millisecond on, each followed by --resume: every resume
#     exits 0 and the cube equals the reference (a kill while the cube is being created included);
#   - SIGTERM in the first 0.1 s: exit 10 (or 0 if it finished), and --resume completes it;
#   - the cube deleted, or replaced by an older copy of itself: --resume recomputes what it lacks;
#   - a cube of another run of the same spec: refused; a cube without its journal: refused;
#   - a journal cut mid-line is read up to the cut; a corrupt line is an error naming file:line;
#   - --resume with nothing there starts a new run; the resolved base configuration is in every cube;
#   - --retry and --threads out of range: exit 2 and nothing created.
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"
. "$SRC/tests/support/fast_sweep.sh"
cd "$TMP"

# 10 000 points take ~1.1 s in Release (this 2-core VM), nearly three times the longest kill delay
# below (0.4 s). The sanitizer builds run a point ~4x (ASan) to ~8x (TSan) slower, so scripts/test
# gives them 5000 (RS_RESUME_TEST_POINTS): a run still outlasts that delay several times over.
points=${RS_RESUME_TEST_POINTS:-10000}
write_fast_spec fast.toml "$points"
"$BIN" run fast.toml -o ref.h5 >/dev/null 2>ref.err || fail "reference run exited $?: $(cat ref.err)"
same_as_ref() { same_cube ref.h5 "$1"; }
leftovers() {  # $1: cube; prints what a finished run must not leave beside it
  ls -d "$1".creating "$1".reserve "$1".lock "$1".snapshot "$1".journal.rewrite 2>/dev/null
}
# Runs the spec into cube $1 and kills it (-9) once the cube exists and its journal holds a
# committed case, or when the run ends, or after 60 s. A fixed delay does not do: a sanitizer build
# can take longer than 0.3 s to create the cube.
kill_once_committed() {
  "$BIN" run fast.toml -o "$1" >/dev/null 2>&1 &
  local pid=$! i
  for i in $(seq 600); do
    [ -f "$1" ] && [ "$(wc -l <"$1.journal" 2>/dev/null || echo 0)" -ge 2 ] && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.1
  done
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
}

# Options out of range: exit 2, nothing created.
for opt in "--retry -1" "--retry 101" "--threads 0" "--threads -1" "--threads 2147483647" \
  "--snapshot-every nan" "--snapshot-every 1e-320" "--snapshot-every -1"; do
  "$BIN" run fast.toml -o opt.h5 $opt >/dev/null 2>opt.err
  st=$?
  [ $st -eq 2 ] || fail "run $opt: exit $st, expected 2: $(cat opt.err)"
  ls opt.h5* >/dev/null 2>&1 && fail "run $opt left files: $(ls opt.h5*)"
done

# kill -9 at random moments, then --resume; the last resume completes the cube.
for delay in 0.001 0.01 0.03 0.06 0.1 0.15 0.25 0.4; do
  "$BIN" run fast.toml -o k.h5 --resume >/dev/null 2>&1 &
  pid=$!
  sleep $delay
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
done
"$BIN" run fast.toml -o k.h5 --resume >/dev/null 2>k.err || fail "resume after kills exited $?: $(cat k.err)"
same_as_ref k.h5 || fail "the cube after kills and resumes differs from the uninterrupted run"
[ -z "$(leftovers k.h5)" ] || fail "left behind: $(leftovers k.h5)"

# A kill while the cube is being created: the leftovers of each such moment, then a plain --resume.
rm -f c.h5*
"$BIN" run fast.toml -o c.h5 >/dev/null 2>&1 &
pid=$!
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
touch c.h5.creating  # as if killed while building it
"$BIN" run fast.toml -o c.h5 --resume >/dev/null 2>c.err || fail "resume after a kill at start exited $?: $(cat c.err)"
same_as_ref c.h5 || fail "resume after a kill at start"
rm -f c.h5*
head -c 30 ref.h5.journal >c.h5.journal  # a journal cut inside its first line, no cube yet
"$BIN" run fast.toml -o c.h5 --resume >/dev/null 2>c.err || fail "resume of a cut journal exited $?: $(cat c.err)"
same_as_ref c.h5 || fail "resume of a cut journal"
# An unreadable cube (an older version's cut creation) whose journal committed nothing: started over.
rm -f c.h5*
head -1 ref.h5.journal >c.h5.journal
head -c 3000 ref.h5 >c.h5
"$BIN" run fast.toml -o c.h5 --resume >/dev/null 2>c.err || fail "resume of a never-committed cube exited $?: $(cat c.err)"
grep -q "never committed a case" c.err || fail "no word of starting over: $(cat c.err)"
same_as_ref c.h5 || fail "resume of a never-committed cube"

# SIGTERM in the first 0.1 s: exit 10 (0 if it was done already), then --resume completes.
for delay in 0.005 0.05 0.1; do
  rm -f t.h5*
  "$BIN" run fast.toml -o t.h5 >/dev/null 2>&1 &
  pid=$!
  sleep $delay
  kill -TERM $pid 2>/dev/null
  wait $pid
  st=$?
  # 143: the signal came before main() could install its handlers, and nothing was created then.
  if [ $st -eq 143 ]; then
    ls t.h5* >/dev/null 2>&1 && fail "SIGTERM after $delay s killed the process and left $(ls t.h5*)"
  else
    [ $st -eq 10 ] || [ $st -eq 0 ] || fail "SIGTERM after $delay s: exit $st, expected 10"
  fi
  "$BIN" run fast.toml -o t.h5 --resume >/dev/null 2>t.err || fail "resume after SIGTERM exited $?: $(cat t.err)"
  same_as_ref t.h5 || fail "resume after SIGTERM at $delay s"
done

# --resume with nothing there starts a new run (the same command serves a job and its requeue).
rm -f n.h5*
"$BIN" run fast.toml -o n.h5 --resume >/dev/null 2>n.err || fail "resume of nothing exited $?"
grep -q "starting a new run" n.err || fail "no word of a new run: $(cat n.err)"

# The cube deleted: every case is computed again.
rm n.h5
"$BIN" run fast.toml -o n.h5 --resume --events del.jsonl >/dev/null 2>n.err || fail "resume of a deleted cube exited $?"
[ "$(grep -c '"event": "started"' del.jsonl)" -eq "$points" ] || fail "a deleted cube: not every case recomputed"
same_as_ref n.h5 || fail "resume of a deleted cube"

# An older copy of the cube: the cases it lacks are recomputed, and only those.
rm -f o.h5* old.h5
kill_once_committed o.h5
cp o.h5 old.h5
"$BIN" run fast.toml -o o.h5 --resume >/dev/null 2>&1 || fail "first resume exited $?"
cp old.h5 o.h5
lacking=$($PY -c "
import h5py, numpy as np
print(int((h5py.File('old.h5', 'r')['case_status'][:] == 2).sum()))")
"$BIN" run fast.toml -o o.h5 --resume --events old.jsonl >/dev/null 2>o.err || fail "resume of an older copy exited $?"
[ "$(grep -c '"event": "started"' old.jsonl)" -eq "$lacking" ] ||
  fail "an older copy lacking $lacking cases: $(grep -c '"event": "started"' old.jsonl) recomputed"
same_as_ref o.h5 || fail "resume of an older copy"

# Another run's cube of the same spec: refused, and left as it was.
cp ref.h5 o.h5
"$BIN" run fast.toml -o o.h5 --resume >/dev/null 2>o.err
[ $? -eq 2 ] && grep -q "is not the cube of" o.err || fail "another run's cube: $(cat o.err)"
cmp -s ref.h5 o.h5 || fail "another run's cube was changed"

# A cube without its journal: refused (nothing in it counts as committed).
cp ref.h5 nj.h5
"$BIN" run fast.toml -o nj.h5 --resume >/dev/null 2>nj.err
[ $? -eq 2 ] && grep -q "journal .* is missing" nj.err || fail "a cube without journal: $(cat nj.err)"

# A journal cut mid-line is read up to the cut; a corrupt whole line names the file and line.
rm -f j.h5*
kill_once_committed j.h5
printf '{"case_id": 19' >>j.h5.journal
"$BIN" run fast.toml -o j.h5 --resume >/dev/null 2>j.err || fail "resume of a cut journal line exited $?: $(cat j.err)"
same_as_ref j.h5 || fail "resume of a cut journal line"
lines=$(wc -l <j.h5.journal)
printf 'garbage\n' >>j.h5.journal
"$BIN" run fast.toml -o j.h5 --resume >/dev/null 2>j.err
[ $? -eq 2 ] && grep -q "j.h5.journal:$((lines + 1)): not a journal record" j.err || fail "a corrupt journal: $(cat j.err)"
grep -q "stoull\|stoi" j.err && fail "a corrupt journal: bare conversion error: $(cat j.err)"
exit 0
