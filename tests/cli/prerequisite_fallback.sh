#!/usr/bin/env bash
# ctest label: sweep
# A case that fails from its shared prerequisite's start trims again from the default guess
# (docs/sweep-spec.md, "Shared prerequisites"). The point below (a random sample of the estimates'
# ranges, data/estimate_ranges.toml: precone 1.13 deg, lag 0.73/rev, damping 0.027, ...) finds no trim
# from the base case's start (the line search stalls) and converges from the default guess.
# Reference: `rotorsweep case` of the same configuration, which starts from the default guess: the
# same bits. The cube says case_start = default_guess and the events file says why.
# Usage: bash prerequisite_fallback.sh /path/to/rotorsweep /path/to/repo
set -u
source "${2:-.}/tests/support/cli_test.sh"
cd "$TMP"
keys=(rotor.precone_deg rotor.root_offset rotor.lock_number blade.flap_frequency blade.lag_frequency
      blade.torsion_frequency blade.radius_of_gyration blade.damping_ratio aero.cm0 aero.onera_e2
      aero.onera_a2 aero.alpha_critical_deg fuselage.drag_coefficient)
vals=(1.1332047780695835 0.015379788137169692 5.571913302174332 1.0987417132014055
      0.7349780096303987 3.250027201249123 0.24164453820751097 0.026606159353007117
      0.019864814222520597 -1.845049963682188 0.11972015901709432 15.912126791625424 0.007036671708672301)
base=(2.5 0.0 5.5 1.12 0.73 3.17 0.25 0.01 0.0 -2.86 0.2 15.0 0.01)
(IFS=,; echo "${keys[*]}"; echo "${base[*]}"; echo "${vals[*]}") >points.csv
printf '[sweep]\nstudy = "baseline"\noutput = "fb.h5"\n[base]\nflight.mu = 0.3\n[sampling]\nmethod = "list"\nfile = "points.csv"\n' >fb.toml
"$BIN" run fb.toml --threads 2 --events fb.events >/dev/null 2>run.err || fail "run exited $?: $(cat run.err)"
sets=()
for i in "${!keys[@]}"; do sets+=(--set "${keys[$i]}=${vals[$i]}"); done
"$BIN" case --json --set flight.mu=0.3 "${sets[@]}" >case.json 2>/dev/null || fail "case exited $?"
$PY - <<'PY' || fail "the fallback"
import json
import xarray as xr
d = xr.open_dataset("fb.h5", engine="h5netcdf")
flags = dict(zip(d["case_start"].attrs["flag_meanings"].split(), d["case_start"].attrs["flag_values"]))
assert (d["case_status"].values == 0).all(), d["error_message"].values
assert int(d["case_start"][0]) == flags["is_its_prerequisite"], d["case_start"].values
assert int(d["case_start"][1]) == flags["default_guess"], ("the fallback was not needed (or not taken)", d["case_start"].values)
c = json.load(open("case.json"))
assert float(d["vibration_objective_nd"][1]) == c["hub"]["vibration_objective_nd"]
assert [float(x) for x in d["hub_loads_4p_nd"][1].values.ravel()] == c["hub"]["harmonics_nd"]
notes = [json.loads(l).get("note", "") for l in open("fb.events")]
assert any(n.startswith("started from the default guess: from its prerequisite") for n in notes), notes
PY
echo "prerequisite fallback: ok"
