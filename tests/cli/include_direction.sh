#!/usr/bin/env bash
# The direction of dependencies of DESIGN.md section 2 holds on every #include of the sources
# (tests/support/include_direction.py says what each folder may use), and the check finds an upward
# include: one planted in a copy of the tree, in kernels/ and between two engine modules, fails it and
# is named by file and line.
# Usage: bash include_direction.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"
CHECK="$SRC/tests/support/include_direction.py"

$PY "$CHECK" "$SRC" >"$TMP/out" || fail "upward includes: $(cat "$TMP/out")"

# The check can fail: the same tree with two upward includes.
mkdir -p "$TMP/tree"
cp -r "$SRC/kernels" "$SRC/engine" "$SRC/results_schema" "$SRC/sweeps" "$TMP/tree/"
printf '#include "engine/config/case_config.hpp"\n' >>"$TMP/tree/kernels/biot_savart.hpp"
printf '#include "engine/dynamics/rotor_model.hpp"\n' >>"$TMP/tree/engine/inflow/free_wake.hpp"
$PY "$CHECK" "$TMP/tree" >"$TMP/bad" && fail "an upward include was not found"
n=$(wc -l <"$TMP/bad")
[ "$n" -eq 2 ] || fail "expected 2 upward includes, found $n: $(cat "$TMP/bad")"
grep -q "^kernels/biot_savart.hpp:[0-9]*: includes 'engine/config/case_config.hpp': kernels/ may use nothing of ours" "$TMP/bad" ||
  fail "the kernels/ include is not named: $(cat "$TMP/bad")"
grep -q "^engine/inflow/free_wake.hpp:[0-9]*: includes 'engine/dynamics/rotor_model.hpp': engine/inflow may use only the modules listed before it" "$TMP/bad" ||
  fail "the engine module include is not named: $(cat "$TMP/bad")"
echo "include_direction: ok"
