#!/usr/bin/env bash
# Bounded on hostile input, clear on bad input, and nothing left behind. Each check is a case that
# once hung, ran out of memory, echoed megabytes or exited 0 on nonsense; the reference is the
# documented behaviour: exit 2, a message that names the file, line and key, in bounded time and size.
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"
# Runs "$@" with a time limit; sets st (exit status) and keeps stderr in err.txt, stdout in out.txt.
bounded() {
  local limit=$1
  shift
  timeout "$limit" "$@" >out.txt 2>err.txt
  st=$?
  [ $st -ne 124 ] || fail "'$*' took more than $limit s"
}
expect2() {  # $1: what, $2: pattern the message must hold
  [ $st -eq 2 ] || fail "$1: exit $st, expected 2: $(head -c 300 err.txt)"
  grep -q -- "$2" err.txt || fail "$1: message lacks '$2': $(head -c 300 err.txt)"
  [ ! -s out.txt ] || fail "$1: printed on stdout: $(head -c 200 out.txt)"
  [ "$(wc -c <err.txt)" -lt 2000 ] || fail "$1: a message of $(wc -c <err.txt) bytes"
}

# An axis of 10^6 values is checked in O(n log n), and a duplicate among them is found.
$PY -c "
v = ','.join(repr(round(0.1 + i * 1e-7, 10)) for i in range(1000000))
open('million.toml', 'w').write('[sweep]\nname = \"m\"\n[axes]\n\"flight.mu\" = [' + v + ']\n')
open('million_dup.toml', 'w').write('[sweep]\nname = \"m\"\n[axes]\n\"flight.mu\" = [' + v + ',0.1]\n')"
bounded 60 "$BIN" validate million.toml
[ $st -eq 0 ] && grep -q "1000000 cases" out.txt || fail "a 10^6-value axis: exit $st: $(head -c 300 err.txt)"
bounded 60 "$BIN" validate million_dup.toml
expect2 "a repeated value among 10^6" "million_dup.toml:4:.*value 0.1 appears twice"

# A 3 MB unknown key: no quadratic "did you mean" search, and the key is not echoed whole.
$PY -c "open('longkey.toml', 'w').write('[rotor]\n' + 'x' * 3000000 + ' = 1\n')"
bounded 20 "$BIN" case longkey.toml --json
expect2 "a 3 MB key" "longkey.toml:2:1: unknown key 'rotor.xxxx.*(3000006 characters)"
$PY -c "open('longkey_spec.toml', 'w').write('[sweep]\nname = \"k\"\n[axes]\n\"' + 'y' * 3000000 + '\" = [1]\n')"
bounded 20 "$BIN" validate longkey_spec.toml
expect2 "a 3 MB axis key" "longkey_spec.toml:4:1: unknown key"

# A 10 MB string value is quoted in a few dozen characters.
$PY -c "open('longstr.toml', 'w').write('[flight]\nmu = \"' + 'z' * 10000000 + '\"\n')"
bounded 20 "$BIN" case longstr.toml
expect2 "a 10 MB string" "longstr.toml:2:6: flight.mu: expected a number.*(10000000 characters)"

# Axes and sweeps too large to hold: a clear error, not an allocation failure (exit 1).
printf '[sweep]\nname = "b"\n[axes]\n"flight.mu" = {start = 0.1, stop = 0.3, num = 10000000000}\n' >num.toml
bounded 20 "$BIN" validate num.toml
expect2 "num = 10^10" "num.toml:4:15: flight.mu: 10000000000 values, more than the 10^7"
printf '[sweep]\nname = "b"\n[axes]\n"flight.mu" = {start = 0.1, stop = 0.3, step = 1e-12}\n' >step.toml
bounded 20 "$BIN" validate step.toml
expect2 "step = 1e-12" "more than the 10^7 an axis may have"
printf '[sweep]\nname = "b"\n[axes]\n"flight.mu" = {start = 0.1, stop = 0.3, num = 5000}\n"flight.CW" = {start = 0.004, stop = 0.006, num = 5000}\n' >grid.toml
bounded 20 "$BIN" validate grid.toml
expect2 "a grid of 2.5 10^7 cases" "more than the 10^7 a sweep may have"

# Files that are not files, or never end.
bounded 20 "$BIN" validate /dev/zero
expect2 "validate /dev/zero" "'/dev/zero' is longer than the 16 MiB"
mkdir adir
for cmd in "case adir" "keys --check adir" "modes adir" "validate adir" "run adir"; do
  bounded 20 "$BIN" $cmd
  expect2 "$cmd" "'adir' is a folder, not a file"
done

# A value that passes "> 0" but means nothing, named with its key.
bounded 20 "$BIN" case --set flight.CW=4.9e-324
expect2 "flight.CW = 4.9e-324" "flight.CW = .* is out of range"
bounded 20 "$BIN" case --set rotor.radius=4.9e-324
expect2 "rotor.radius = 4.9e-324" "rotor.radius = .* is too small to mean anything"

# A list file written by a spreadsheet (UTF-8 byte order mark): the BOM is not part of the key.
printf '\xef\xbb\xbfflight.mu\n1.5\n' >bom.csv
printf '[sweep]\nname = "bom"\n[sampling]\nmethod = "list"\nfile = "bom.csv"\n' >bom.toml
bounded 20 "$BIN" validate bom.toml
[ $st -eq 0 ] || fail "a list file with a BOM: exit $st: $(cat err.txt)"

# Outputs that cannot be written are found before anything is created.
printf '[sweep]\nname = "o"\n[axes]\n"flight.mu" = [1.5, 1.6]\n' >o.toml
bounded 20 "$BIN" run o.toml -o o.h5 --events nodir/ev.jsonl
expect2 "--events in a missing folder" "events file 'nodir/ev.jsonl': the folder 'nodir' does not exist"
ln -s nowhere/cube.h5 dangling.h5
bounded 20 "$BIN" run o.toml -o dangling.h5
expect2 "a dangling symlink as the cube" "'dangling.h5' is a symbolic link to 'nowhere/cube.h5', which does not exist"
bounded 20 "$BIN" run o.toml -o nodir/o.h5
expect2 "a cube in a missing folder" "the folder 'nodir' does not exist"
ls o.h5* dangling.h5.* nodir 2>/dev/null && fail "a failed start left: $(ls o.h5* dangling.h5.* nodir 2>/dev/null)"
bounded 20 "$BIN" run o.toml -o o.h5 --events ev.jsonl
[ $st -eq 0 ] || fail "the same run with good paths: exit $st: $(cat err.txt)"
bounded 60 "$BIN" case --loads-map nodir/map.csv --json
expect2 "--loads-map in a missing folder" "--loads-map 'nodir/map.csv': the folder 'nodir' does not exist"

# An output that is an input of the run: refused before anything is written.
cp o.toml o.toml.before
bounded 20 "$BIN" run o.toml -o o2.h5 --events o.toml
expect2 "--events on the spec" "'o.toml' is the spec of this run"
cmp -s o.toml o.toml.before || fail "--events on the spec changed the spec"

# A cube damaged on disk (a flipped bit): a resume does not call it finished.
cp o.h5 flip.h5
cp o.h5.journal flip.h5.journal
$PY - <<'PY'
import h5py
with h5py.File("flip.h5", "r") as f:
    info = f["CT"].id.get_chunk_info(0)
b = bytearray(open("flip.h5", "rb").read())
b[info.byte_offset + 3] ^= 0x10
open("flip.h5", "wb").write(b)
PY
bounded 20 "$BIN" run o.toml -o flip.h5 --resume
[ $st -eq 2 ] && grep -q "does not read back after the run.*checksum does not match" err.txt ||
  fail "a resume of a damaged cube: exit $st: $(cat err.txt)"

# A failed resume leaves the journal as it was (no blank line appended).
cp o.h5.journal journal.before
printf '[sweep]\nname = "o"\n[axes]\n"flight.mu" = [1.5, 1.7]\n' >other.toml
bounded 20 "$BIN" run other.toml -o o.h5 --resume
expect2 "a resume with another spec" "belongs to another plan"
cmp -s journal.before o.h5.journal || fail "a failed resume changed the journal"

# Hand-altered cubes are refused by inspect, not miscounted.
cp o.h5 short.h5
cp o.h5 bad.h5
$PY - <<'PY'
import h5py, numpy as np
with h5py.File("short.h5", "a") as f:
    del f["case_status"]
    f["case_status"] = np.zeros(3, dtype="i1")
with h5py.File("bad.h5", "a") as f:
    f["case_status"][1] = 99
PY
bounded 20 "$BIN" inspect short.h5
expect2 "a 3-element case_status" "variable case_status has shape (3), its schema says (2)"
bounded 20 "$BIN" inspect bad.h5
expect2 "case_status = 99" "case_status holds 99 at position 1: not a status"
exit 0
