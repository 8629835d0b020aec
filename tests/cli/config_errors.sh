#!/usr/bin/env bash
# The configuration loader through the real binary (`rotorsweep keys`): the generated example and docs are
# current, resolved output reloads unchanged, and bad input exits 2 with file:line:col and the key on
# stderr and nothing on stdout.
# Usage: bash config_errors.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"

# ---- listings and generated files ----------------------------------------------------------------
"$BIN" keys >"$TMP/list" 2>"$TMP/err" || fail "keys exited $?: $(cat "$TMP/err")"
for k in rotor.blades rotor.radius flight.mu flight.CW flight.trim inflow.model aero.indicial \
         blade.flap_stiffness tail_rotor.omega fuselage.z_cg solver.rtol; do
  grep -q "^$k " "$TMP/list" || fail "keys does not list $k"
done
grep -q "propulsive, windtunnel" "$TMP/list" || fail "keys does not list the trim choices"

"$BIN" keys --toml >"$TMP/default.toml" || fail "keys --toml exited $?"
cmp -s "$TMP/default.toml" "$SRC/sweeps/examples/bo105.toml" \
  || fail "sweeps/examples/bo105.toml is stale: regenerate with 'rotorsweep keys --toml'"
"$BIN" keys --markdown >"$TMP/keys.md" || fail "keys --markdown exited $?"
sed -n '/<!-- BEGIN rotorsweep keys --markdown -->/,/<!-- END rotorsweep keys --markdown -->/p' \
  "$SRC/docs/configuration.md" | sed '1d;$d' >"$TMP/doc_keys.md"
cmp -s "$TMP/keys.md" "$TMP/doc_keys.md" \
  || fail "docs/configuration.md key tables are stale: regenerate with 'rotorsweep keys --markdown'"

# ---- loading and reloading -----------------------------------------------------------------------
"$BIN" keys --check "" >"$TMP/defaults.resolved" || fail "keys --check '' exited $?"
"$BIN" keys --check "$TMP/default.toml" >"$TMP/example.resolved" || fail "the --toml output does not load"
cmp -s "$TMP/defaults.resolved" "$TMP/example.resolved" || fail "the --toml output does not reload to the defaults"

cat >"$TMP/case.toml" <<'EOF'
[flight]
mu = 0.35
trim = "windtunnel"
shaft_angle_deg = -4.0
[blade]
flap_stiffness = 0.0106
EOF
"$BIN" keys --check "$TMP/case.toml" --set rotor.radius=5.1 --set flight.CW=0.0061 --set inflow.model=linear \
  >"$TMP/a.toml" || fail "a valid file with --set does not load"
grep -qx "mu = 0.35" "$TMP/a.toml" && grep -qx "radius = 5.1" "$TMP/a.toml" && grep -qx 'model = "linear"' "$TMP/a.toml" \
  && grep -qx "flap_stiffness = 0.0106" "$TMP/a.toml" || fail "resolved output lacks the overrides: $(cat "$TMP/a.toml")"
"$BIN" keys --check "$TMP/a.toml" >"$TMP/b.toml" || fail "resolved output does not reload"
cmp -s "$TMP/a.toml" "$TMP/b.toml" || fail "resolved output changes on reload"
"$BIN" keys --check "$TMP/case.toml" --set flight.mu=0.2 --set flight.mu=0.25 | grep -qx "mu = 0.25" \
  || fail "--set does not apply in order"

# ---- errors: exit 2, message fragments on stderr, nothing on stdout ----------------------------------
# expect_error NAME FILE_CONTENT_OR_EMPTY [--set ...] -- FRAGMENT...
expect_error() {
  local name=$1 content=$2
  shift 2
  local args=()
  while [ "$1" != "--" ]; do args+=("$1"); shift; done
  shift
  local file=""
  if [ -n "$content" ]; then file="$TMP/$name.toml"; printf '%s' "$content" >"$file"; fi
  "$BIN" keys --check "$file" "${args[@]}" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit status $rc, expected 2 (stderr: $(cat "$TMP/err"))"
  [ ! -s "$TMP/out" ] || fail "$name: wrote to stdout: $(cat "$TMP/out")"
  for frag in "$@"; do
    frag=${frag//@FILE@/$file}
    grep -qF -- "$frag" "$TMP/err" || fail "$name: stderr lacks '$frag': $(cat "$TMP/err")"
  done
}

expect_error syntax $'[rotor]\nradius = 4.91\nchord = = 0.3\n' -- "@FILE@:3:9: " "rotorsweep: "
expect_error unterminated $'[flight]\ntrim = "windtunnel\n' -- "@FILE@:2:"
expect_error unknown_key $'[rotor]\nradus = 5.0\n' -- \
  "@FILE@:2:1: unknown key 'rotor.radus' (did you mean 'rotor.radius'?)"
expect_error unknown_table $'[rotr]\nradius = 5.0\n' -- "@FILE@:1:2: unknown table [rotr] (did you mean [rotor]?)"
expect_error mu_negative $'[flight]\nmu = -0.1\n' -- \
  "@FILE@:2:6: flight.mu = -0.1 is out of range: must be >= 0 and < 1"
expect_error mu_set "" --set flight.mu=-0.1 -- "--set flight.mu=-0.1: flight.mu = -0.1 is out of range: must be >= 0"
expect_error cw_zero $'[flight]\nCW = 0\n' -- "@FILE@:2:6: flight.CW = 0 is out of range: must be >= 1e-04 and < 0.05"
expect_error radius_negative "" --set rotor.radius=-1 -- \
  "--set rotor.radius=-1: rotor.radius = -1 is out of range: must be > 0 and <= 50 (m)"
expect_error radius_file $'[rotor]\nradius = -4.91\n' -- "@FILE@:2:10: rotor.radius = -4.91 is out of range"
expect_error nan_file $'[rotor]\nomega = nan\n' -- "@FILE@:2:9: rotor.omega = nan is out of range: must be finite"
expect_error nan_set "" --set flight.CW=nan -- "--set flight.CW=nan: flight.CW = nan is out of range"
expect_error integer $'[rotor]\nblades = 4.5\n' -- "@FILE@:2:10: rotor.blades: expected an integer"
expect_error enum "" --set flight.trim=hover -- "flight.trim = \"hover\" is not allowed: must be one of"
expect_error cross "" --set rotor.blades=5 -- "solver.steps_per_rev = 72 must be a multiple of rotor.blades = 5"
# A bad override after a good file: the whole load fails.
expect_error late_set $'[flight]\nmu = 0.2\n' --set flight.mu=0.2 --set aero.stations=2 -- "aero.stations = 2 is out of range"

"$BIN" keys --check /nonexistent/case.toml >/dev/null 2>"$TMP/err"
[ $? -eq 2 ] && grep -qF "'/nonexistent/case.toml'" "$TMP/err" || fail "a missing file: $(cat "$TMP/err")"

echo "config_errors: all passed"
