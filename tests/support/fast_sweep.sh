# Sourced by command-line tests of the sweep runner's files (resume, full disk): a sweep whose 20 000
# points (mu = 1 ... 2) all fail at once as impossible configurations, so that a run writes and
# commits a whole cube in about a second, and the comparison of a cube with its uninterrupted
# reference. Needs BIN and PY.

# Writes the spec to $1, with $2 points (default 20 000).
write_fast_spec() {
  cat >"$1" <<TOML
[sweep]
name = "fast"
[axes]
"flight.mu" = {start = 1.0, stop = 2.0, num = ${2:-20000}}
TOML
}

# Succeeds when cube $2 holds the values of cube $1 (wall times aside) and its resolved base
# configuration.
same_cube() {
  $PY - "$1" "$2" <<'PY'
import sys, xarray as xr
a, b = xr.open_dataset(sys.argv[1], engine="h5netcdf"), xr.open_dataset(sys.argv[2], engine="h5netcdf")
for v in a.data_vars:
    if v != "wall_time_s":
        assert a[v].equals(b[v]), v
assert "resolved_base_toml" in b.attrs, "no resolved_base_toml"
PY
}
