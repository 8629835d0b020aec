# Sourced, after cli_test.sh and cheap_case.sh, by the command-line tests that interrupt a sweep and
# resume it (sweep.sh, mpi.sh):
#   long_spec NAME    prints a 30-case baseline spec named NAME: cheap cases of ~0.05 s, each mu one
#                     shared prerequisite of 6 cases, an impossible mu among them. A signal sent after
#                     the first commits lands before the last (with 4-6 cases, under a loaded parallel
#                     ctest, the run finished first, 10 tries in a row).
#   same_values A B   fails unless cubes A and B hold the same values in every variable but
#                     wall_time_s (the run-to-run identity of a case).
long_spec() {
  cat <<TOML
[sweep]
name = "$1"
study = "baseline"
[base]
$(cheap_base)
[axes]
"flight.mu" = [0.15, 0.2, 0.25, 0.3, 2.0]
"blade.torsion_frequency" = [3.17, 3.3, 3.5, 3.7, 3.9, 4.1]
TOML
}
same_values() {
  $PY - "$1" "$2" <<'PY' || fail "$2 differs from $1"
import sys
import xarray as xr
a, b = (xr.open_dataset(f, engine="h5netcdf") for f in sys.argv[1:3])
assert dict(a.sizes) == dict(b.sizes), (a.sizes, b.sizes)
for v in a.data_vars:
    if v != "wall_time_s":
        assert a[v].equals(b[v]), v
PY
}
