#!/usr/bin/env bash
# A full disk loses no committed case. On small tmpfs file systems (mounted here: as root, or in a
# user namespace through unshare; if neither is possible the test says so and fails), a sweep of
# 20 000 instantly failing points (mu >= 1) writes its cube until the disk is full:
#   - a disk too small for the cube and its reserve: exit 2 "no space left on DIR" at once, nothing left;
#   - a disk that fills during the run: exit 2 "no space left on DIR" (no crash), the cube readable with
#     exactly the committed cases (inspect), and once the disk is larger, --resume completes a cube
#     equal to the same spec run on a roomy disk (the reference: run-to-run identity).
# ctest label: sweep
set -u
source "${2:-.}/tests/support/cli_test.sh"
if [ "${RS_FULL_DISK_INNER:-}" != 1 ]; then
  probe=$(mktemp -d)
  if mount -t tmpfs -o size=1m tmpfs "$probe" 2>/dev/null; then
    umount "$probe"
    rmdir "$probe"
    RS_FULL_DISK_INNER=1 exec bash "$0" "$@"
  fi
  rmdir "$probe"
  if unshare --user --map-root-user --mount true 2>/dev/null; then
    RS_FULL_DISK_INNER=1 exec unshare --user --map-root-user --mount bash "$0" "$@"
  fi
  fail "cannot mount a small tmpfs (not root, and no user namespaces): this test needs one of them"
fi

cleanup() {
  mountpoint -q "$TMP/disk" && umount "$TMP/disk"
  rm -rf "$TMP"
}
trap cleanup EXIT
. "$SRC/tests/support/fast_sweep.sh"
cd "$TMP"
mkdir disk
write_fast_spec fast.toml
"$BIN" run fast.toml -o ref.h5 >/dev/null 2>ref.err || fail "reference run exited $?: $(cat ref.err)"

# Too small for the cube (8 MB allocated at creation) and its 4 MiB reserve.
mount -t tmpfs -o size=2m tmpfs disk || fail "mount tmpfs"
"$BIN" run fast.toml -o disk/c.h5 >/dev/null 2>small.err
st=$?
[ $st -eq 2 ] && grep -q "no space left on disk" small.err || fail "a 2 MB disk: exit $st: $(cat small.err)"
[ -z "$(ls -A disk)" ] || fail "a 2 MB disk: left behind: $(ls -A disk)"
umount disk

# Room for the reserve, not for the cube's 8 MB: the creation fails cleanly (exit 2, no crash while
# HDF5 lets the half-made file go), nothing left.
mount -t tmpfs -o size=6m tmpfs disk || fail "mount tmpfs"
"$BIN" run fast.toml -o disk/c.h5 >/dev/null 2>mid.err
st=$?
[ $st -eq 2 ] && grep -q "no space left on disk" mid.err || fail "a 6 MB disk: exit $st: $(cat mid.err)"
[ -z "$(ls -A disk)" ] || fail "a 6 MB disk: left behind: $(ls -A disk)"
umount disk

# Room for the cube, not for all its error messages: full during the run.
mount -t tmpfs -o size=13m tmpfs disk || fail "mount tmpfs"
"$BIN" run fast.toml -o disk/c.h5 >/dev/null 2>full.err
st=$?
[ $st -eq 2 ] || fail "a full disk: exit $st (expected 2): $(tail -3 full.err)"
grep -q "no space left on disk" full.err || fail "a full disk: no 'no space left on disk': $(tail -3 full.err)"
committed=$(($(wc -l <disk/c.h5.journal) - 1))
[ "$committed" -gt 0 ] && [ "$committed" -lt 20000 ] || fail "the disk was full after $committed cases"
"$BIN" inspect disk/c.h5 >inspect.txt 2>&1 || fail "the cube is unreadable after a full disk: $(cat inspect.txt)"
# Every committed case is in the cube (a few more may be, whole, when the journal was what filled
# the disk), and every case the cube holds equals the reference.
held=$(sed -n 's/.* failed \([0-9]*\) .*/\1/p' inspect.txt)
[ -n "$held" ] && [ "$held" -ge "$committed" ] || fail "the cube holds $held cases, the journal commits $committed: $(cat full.err | tail -4)"
$PY - <<'PY' || fail "the committed cases differ from the reference"
import xarray as xr, numpy as np
a, b = xr.open_dataset("ref.h5", engine="h5netcdf"), xr.open_dataset("disk/c.h5", engine="h5netcdf")
done = b["case_status"].values == 1
assert done.any()
for v in ("error_message", "case_id", "hub_loads_4p_nd", "CT"):
    assert np.array_equal(a[v].values[done], b[v].values[done]) or v != "error_message" and np.array_equal(
        a[v].values[done], b[v].values[done], equal_nan=True), v
PY

# Room again: --resume completes it.
mount -o remount,size=64m disk || fail "remount"
"$BIN" run fast.toml -o disk/c.h5 --resume >/dev/null 2>resume.err || fail "resume after a full disk exited $?: $(tail -3 resume.err)"
same_cube ref.h5 disk/c.h5 || fail "the resumed cube differs from the reference"
left=$(ls -A disk | grep -v '^c.h5$\|^c.h5.journal$')
[ -z "$left" ] || fail "left behind: $left"
exit 0
