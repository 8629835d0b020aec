#!/usr/bin/env bash
# `mpirun -n P rotorsweep run SPEC --mpi` (sweeps/cli/mpi_session.hpp): with 2 ranks, and 3 on these 2
# cores (oversubscribed), the merged cube equals the one-machine cube value for value; a rank killed
# with SIGKILL mid-run takes the job down, and the same command with --resume completes it to the same
# values; --mpi with --shard, a merged cube that already exists and a merged cube that is the spec
# are exit 2 naming the cause.
# References: the run-to-run identity of a case (a pure function of its configuration and its
# prerequisite) and the one-machine run of the same spec.
# Not in the sanitizer builds (they are built without MPI: sweeps/CMakeLists.txt).
set -u
source "${2:-.}/tests/support/cli_test.sh"
source "$SRC/tests/support/cheap_case.sh"
cd "$TMP"
command -v mpirun >/dev/null || fail "mpirun is missing (scripts/setup installs openmpi-bin and libopenmpi-dev)"
"$BIN" run --help | grep -q -- "--mpi" || fail "rotorsweep has no --mpi"
# As root (CI) OpenMPI needs to be told; oversubscribed: 3 ranks on 2 cores.
MPIRUN=(mpirun --allow-run-as-root --oversubscribe)

. "$SRC/tests/support/long_sweep.sh"
long_spec test-mpi >long.toml
"$BIN" run long.toml --threads 2 -o one.h5 >/dev/null 2>&1 || fail "one-machine run exited $?"
same() {
  same_values one.h5 "$1"
  $PY -c "import sys, h5py; assert 'merged_shards' in h5py.File(sys.argv[1]).attrs" "$1" ||
    fail "$1 does not list the shards it was merged from"
}

for P in 2 3; do
  "${MPIRUN[@]}" -n $P "$BIN" run long.toml --mpi --threads 1 -o p$P.h5 >p$P.out 2>p$P.err ||
    fail "mpirun -n $P exited $?: $(tail -5 p$P.err)"
  [ -f p$P.shard-$((P - 1))-of-$P.h5 ] || fail "no shard cube of rank $((P - 1)) of $P: $(ls)"
  grep -q "^cube: .*p$P.h5$" p$P.out || fail "rank 0 does not name the merged cube: $(cat p$P.out)"
  same p$P.h5
done

# A rank killed mid-run (SIGKILL, at the lowest priority so that the kill lands before the end), then
# --resume.
for attempt in 1 2 3 4 5; do
  rm -f killed.*
  nice -n 19 "${MPIRUN[@]}" -n 2 "$BIN" run long.toml --mpi --threads 1 -o killed.h5 >/dev/null 2>&1 &
  job=$!
  for _ in $(seq 1 2000); do
    n=$(cat killed.shard-*-of-2.h5.journal 2>/dev/null | wc -l)
    [ "$n" -ge 4 ] && break
    sleep 0.005
  done
  rank=$(pgrep -f "run long.toml --mpi --threads 1 -o killed.h5" | grep -v "^$job$" | tail -1)
  [ -n "$rank" ] && kill -9 "$rank" 2>/dev/null
  wait $job
  st=$?
  [ $st -ne 0 ] && [ ! -f killed.h5 ] && break
  [ $attempt -eq 5 ] && fail "the job finished before a rank could be killed (5 tries)"
done
"${MPIRUN[@]}" -n 2 "$BIN" run long.toml --mpi --threads 1 -o killed.h5 --resume >resume.out 2>resume.err ||
  fail "--resume after a killed rank exited $?: $(tail -5 resume.err)"
same killed.h5

"${MPIRUN[@]}" -n 2 "$BIN" run long.toml --mpi -o p2.h5 >again.out 2>again.err
[ $? -eq 2 ] || fail "a second --mpi run onto a merged cube must be exit 2"
grep -q "p2.h5' exists" again.err || fail "the refusal does not name the cube: $(cat again.err)"
"${MPIRUN[@]}" -n 2 "$BIN" run long.toml --mpi -o long.toml >/dev/null 2>input.err
[ $? -eq 2 ] || fail "--mpi merging into the spec itself must be exit 2"
grep -q "is the spec of this run" input.err || fail "the refusal does not name the spec: $(cat input.err)"
"$BIN" run long.toml --mpi --shard 0/2 >/dev/null 2>shard.err
[ $? -eq 2 ] || fail "--mpi with --shard must be exit 2"
grep -q -- "--mpi and --shard" shard.err || fail "the refusal does not say why: $(cat shard.err)"
echo "mpi: ok"
