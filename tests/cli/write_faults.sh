#!/usr/bin/env bash
# Faults while writing, and the folder lock, end to end:
#   1. the disk fills up during a frame write (VTK and HDF5) and during a checkpoint write: the run ends with
#      exit code 1 and "error: cannot write FILE: <reason>" naming the file; the checkpoints
#      already there are untouched and no temporary file is left; once there is space again
#      `rheo run --restart` ends byte-identical to an uninterrupted run. The disk is a small
#      tmpfs where this process may mount one (root); elsewhere a file-size limit set on the
#      running process (prlimit; rheo ignores SIGXFSZ, so the write fails with EFBIG);
#   2. a death halfway through a frame write (RHEO_TEST_DIE_IN_WRITE) leaves only a .tmp file;
#      the restart removes it (and a torn last line of thermo.csv) and ends byte-identical;
#   3. while a run is in progress, a second `rheo run` into its folder (with --force too) and a
#      `rheo run --restart` of it are refused with exit code 2 and a message naming the folder
#      and the holder's pid, and the running run's files are untouched; after kill -9 of that
#      run the restart is accepted at once.
# The run stops itself at a chosen file (RHEO_TEST_STOP_BEFORE, SIGSTOP) so that each fault
# lands at a known state; the script waits for states, never for a fixed time.
# Usage: write_faults.sh RHEO CONFIGS WORKDIR
set -uo pipefail
rheo="$1"; configs="$2"; work="$3"
source "$(cd "$(dirname "$0")" && pwd)/common.sh"
cleanup() { mountpoint -q "$work/disk" 2> /dev/null && umount "$work/disk"; }
cleanup
rm -rf "$work"; mkdir -p "$work/disk"; cd "$work"
trap cleanup EXIT

# WRITE_FAULTS_DISK=fsize forces the fallback (to test it where a mount would work).
if [ "${WRITE_FAULTS_DISK:-}" != fsize ] && mount -t tmpfs -o size=16m rheo-write-faults disk 2> /dev/null; then
  mode=tmpfs
  echo "full disk: a 16 MB tmpfs"
elif command -v prlimit > /dev/null; then
  mode=fsize
  echo "full disk: cannot mount a tmpfs here; a file-size limit (prlimit --fsize) instead"
else
  echo "SKIP: neither a tmpfs mount nor prlimit is available"; exit 77
fi

digest() { (cd "$1" && find . -type f ! -name .lock -print0 | sort -z | xargs -0 md5sum); }

# 200 dam-break steps, a frame every 20 (11 frames), a checkpoint every 3 time units (steps 41,
# 82, 123, 164), one thread.
opts=(--set time.steps=200 --set output.every_steps=20 --set output.checkpoint.every_time=3
      --set output.checkpoint.every_wall=0 --threads 1 -q)
"$rheo" run "$configs/dam_break.yaml" -o ref "${opts[@]}" || fail "reference run"
h5=(--set 'output.formats=[vtu,hdf5]')
"$rheo" run "$configs/dam_break.yaml" -o ref.h5 "${opts[@]}" "${h5[@]}" || fail "reference run with HDF5 frames"

# full NAME FILE KB REF [ARGS]: stops the run before it writes FILE, leaves KB kilobytes for it,
# lets it go on, then restarts it and compares it with REF.
full() {
  local name="$1" file="$2" kb="$3" ref="$4" dir="disk/$1"
  shift 4
  echo "== the disk fills up while writing $file"
  RHEO_TEST_STOP_BEFORE="$file" "$rheo" run "$configs/dam_break.yaml" -o "$dir" "${opts[@]}" "$@" 2> "$name.err" &
  local pid=$!
  wait_stopped $pid || fail "$name: the run ended before the hook: $(cat "$name.err")"
  local before
  before=$(cd "$dir/checkpoints" && md5sum *.h5)
  if [ $mode = tmpfs ]; then
    local avail
    avail=$(df -k --output=avail disk | tail -1)
    head -c $(((avail - kb) * 1024)) /dev/zero > disk/fill || fail "cannot fill the tmpfs"
  else
    prlimit --pid $pid --fsize=$((kb * 1024)): || fail "prlimit"
  fi
  kill -CONT $pid
  wait $pid
  local rc=$?
  [ $rc = 1 ] || fail "$name: expected exit code 1, got $rc: $(cat "$name.err")"
  grep -Eq "^error: cannot write $dir/$file: (No space left on device|File too large)" "$name.err" \
    || fail "$name: message: $(cat "$name.err")"
  echo "  exit $rc: $(cat "$name.err")"
  [ "$(cd "$dir/checkpoints" && md5sum *.h5)" = "$before" ] || fail "$name: the checkpoints changed"
  [ -z "$(find "$dir" -name '*.tmp')" ] || fail "$name: temporary files left: $(find "$dir" -name '*.tmp')"
  rm -f disk/fill
  "$rheo" run --restart "$dir" -q 2> "$name.restart.err" || fail "$name: restart: $(cat "$name.restart.err")"
  [ "$(cat "$dir/status")" = finished ] || fail "$name: status after the restart"
  echo "  $(grep '^restart: from' "$dir/log.txt")"
  same "$ref" "$dir"
  [ "$ref" = ref ] || cmp -s "$ref/particles.xmf" "$dir/particles.xmf" || fail "$name: particles.xmf differs"
}
full frame frames/particles_000005.vtu 32 ref                   # a frame is about 100 kB
full checkpoint checkpoints/checkpoint_000000000123.h5 256 ref  # a checkpoint is about 790 kB
full hdf5 frames/particles_000005.h5 40 ref.h5 "${h5[@]}"       # an HDF5 frame is about 190 kB

echo "== death halfway through a frame write"
RHEO_TEST_DIE_IN_WRITE=particles_000007.vtu "$rheo" run "$configs/dam_break.yaml" -o die "${opts[@]}"
rc=$?
[ $rc = 137 ] || fail "expected the test hook to die with 137, got $rc"
[ -f die/frames/particles_000007.vtu.tmp ] || fail "no partial frame left by the dying write"
[ ! -e die/frames/particles_000007.vtu ] || fail "the partial frame took the frame's name"
grep -q 'particles_000006.vtu' die/particles.pvd && ! grep -q 'particles_000007' die/particles.pvd \
  || fail "the index should end at frame 6"
# A torn last row (what a short write without the cut-back would leave) is dropped on restart.
printf '19' >> die/thermo.csv
"$rheo" run --restart die -q || fail "restart after a death in a frame write"
same ref die

echo "== a folder a run holds is refused"
RHEO_TEST_STOP_BEFORE=particles_000004.vtu "$rheo" run "$configs/dam_break.yaml" -o held "${opts[@]}" &
pid=$!
wait_stopped $pid || fail "the held run ended before its hook"
before=$(digest held)
for args in "$configs/dam_break.yaml -o held" "$configs/dam_break.yaml -o held --force" "--restart held"; do
  # shellcheck disable=SC2086
  "$rheo" run $args -q 2> second.err
  rc=$?
  [ $rc = 2 ] || fail "rheo run $args: expected exit code 2, got $rc"
  grep -q "^held: error: a run is in progress in this folder (pid $pid holds held/.lock)" second.err \
    || fail "rheo run $args: message: $(cat second.err)"
  echo "  rheo run $args: exit $rc: $(cat second.err)"
done
[ "$(digest held)" = "$before" ] || fail "the refused runs changed the held run's files"
kill -9 $pid
wait $pid 2> /dev/null
"$rheo" run --restart held -q 2> held.err || fail "restart after kill -9 of the holder: $(cat held.err)"
same ref held
echo "  after kill -9 the restart was accepted and finished"
echo PASS
