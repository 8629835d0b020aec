#!/usr/bin/env bash
# The tables a configuration names are part of what it means. References: the documented behaviour
# (exit 2 with the key and the line that set it) and the run-to-run identity of the plan fingerprint.
#   - a [base] table that does not exist, or does not parse, fails `validate` and `run` at once, with
#     the spec's file:line:col and the key; `case` names the key and the line (file or --set);
#   - editing a table, or the list file, between a run and its resume changes the plan: the resume is
#     refused instead of mixing two models in one cube; the same bytes resume.
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"
cp "$SRC/data/afc_rom_reconstructed.csv" rom.csv

cat >missing.toml <<'TOML'
[sweep]
name = "t"
[base]
actuator.afc_table = "no_such.csv"
[axes]
"flight.mu" = [1.5, 1.6]
TOML
for cmd in validate run plan; do
  "$BIN" $cmd missing.toml >out.txt 2>err.txt
  st=$?
  [ $st -eq 2 ] || fail "$cmd with a missing table: exit $st: $(cat err.txt)"
  grep -q "missing.toml:4:[0-9]*: actuator.afc_table = 'no_such.csv': cannot read AFC table" err.txt ||
    fail "$cmd with a missing table: $(cat err.txt)"
done
ls t.h5* 2>/dev/null && fail "a missing table left a cube"

printf 'mach,alpha_deg\n0.3,2\n' >broken.csv
sed 's/no_such.csv/broken.csv/' missing.toml >broken.toml
"$BIN" validate broken.toml >out.txt 2>err.txt
[ $? -eq 2 ] && grep -q "broken.toml:4:[0-9]*: actuator.afc_table = 'broken.csv': broken.csv:1:" err.txt ||
  fail "a malformed table: $(cat err.txt)"

printf '[actuator]\nafc_table = "broken.csv"\n' >case.toml
"$BIN" case case.toml --json >out.txt 2>err.txt
[ $? -eq 2 ] && grep -q "case.toml:2:[0-9]*: actuator.afc_table = 'broken.csv': broken.csv:1:" err.txt ||
  fail "case with a malformed table: $(cat err.txt)"
[ -s out.txt ] && fail "case with a malformed table printed: $(head -c 200 out.txt)"
"$BIN" case --set actuator.afc_table=no_such.csv >out.txt 2>err.txt
[ $? -eq 2 ] && grep -q -- "--set actuator.afc_table=no_such.csv: actuator.afc_table = 'no_such.csv'" err.txt ||
  fail "case --set with a missing table: $(cat err.txt)"

# The table's bytes are in the plan: an edit between run and resume is refused, the same bytes resume.
cat >fp.toml <<'TOML'
[sweep]
name = "fp"
[base]
actuator.afc_table = "rom.csv"
[axes]
"flight.mu" = [1.5, 1.6, 1.7]
TOML
"$BIN" plan fp.toml | grep fingerprint >fp.before || fail "plan"
"$BIN" run fp.toml -o fp.h5 >/dev/null 2>&1 || fail "run with a table"
echo "# an edit" >>rom.csv
"$BIN" plan fp.toml | grep fingerprint >fp.after
cmp -s fp.before fp.after && fail "editing the table did not change the plan fingerprint"
"$BIN" run fp.toml -o fp.h5 --resume >/dev/null 2>err.txt
[ $? -eq 2 ] && grep -q "belongs to another plan" err.txt && grep -q "actuator.afc_table 'rom.csv'" err.txt ||
  fail "resume after editing the table: $(cat err.txt)"
cp "$SRC/data/afc_rom_reconstructed.csv" rom.csv
"$BIN" run fp.toml -o fp.h5 --resume >/dev/null 2>err.txt || fail "resume with the same table: $(cat err.txt)"

# The list file too.
printf 'flight.mu\n1.5\n1.6\n' >points.csv
printf '[sweep]\nname = "l"\n[sampling]\nmethod = "list"\nfile = "points.csv"\n' >list.toml
"$BIN" run list.toml -o l.h5 >/dev/null 2>&1 || fail "list run"
printf 'flight.mu\n1.5\n1.65\n' >points.csv
"$BIN" run list.toml -o l.h5 --resume >/dev/null 2>err.txt
[ $? -eq 2 ] && grep -q "belongs to another plan" err.txt || fail "resume after editing the list: $(cat err.txt)"
exit 0
