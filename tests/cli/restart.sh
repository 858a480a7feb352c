#!/usr/bin/env bash
# Checkpoint and restart, end to end (issue 4, acceptance 1). For four scenes that exercise
# walls, periodic images with reordering, heat, phase change, bonds and oxide skins (forming
# and formed bonds at the checkpoint):
#   1. a run killed with kill -9 and continued with --restart ends bit-identical (every frame,
#      thermo.csv, the .pvd index) to an uninterrupted run with the same thread count;
#   2. a run that dies while writing a checkpoint (RHEO_TEST_DIE_IN_CHECKPOINT) leaves only a
#      .tmp file; the last good checkpoint is untouched and the restart is still bit-identical;
#   3. SIGTERM writes a checkpoint at the next step boundary, exits 1 with status
#      'interrupted', and the restart is bit-identical; SIGUSR1 checkpoints and goes on;
#   4. an uninterrupted run refuses to overwrite a finished one without --force.
# The moments are states, not times: the run stops itself before writing a chosen frame
# (RHEO_TEST_STOP_BEFORE, SIGSTOP), the script acts (a signal, kill -9) and continues it
# (SIGCONT), and it waits for log lines, so nothing depends on the machine's speed or load.
# Usage: restart.sh RHEO CONFIGS WORKDIR
set -uo pipefail
rheo="$1"; configs="$2"; work="$3"
source "$(cd "$(dirname "$0")" && pwd)/common.sh"
# Two OpenMP threads that spin while they wait for each other take many times longer on cores
# shared with other jobs (dam break, 300 steps, load 9 on 2 cores: 9.6 s spinning, 0.9 s
# passive); the results do not depend on it.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
rm -rf "$work"; mkdir -p "$work"; cd "$work"

wait_log() {  # wait_log DIR PID REGEX: until DIR/log.txt has a line matching REGEX
  until grep -q "$3" "$1/log.txt" 2> /dev/null; do
    kill -0 "$2" 2> /dev/null || return 1
    sleep 0.02
  done
}

for scene in dam_break taylor_green ice_drop oxidised_drop; do
  echo "== $scene"
  case $scene in dam_break) steps=1000 ;; taylor_green) steps=600 ;; oxidised_drop) steps=600 ;; *) steps=200 ;; esac
  opts=(--set time.steps=$steps --set output.every_steps=$((steps / 10)) --set output.checkpoint.every_time=-1
        --set output.checkpoint.every_wall=0 --threads 2 -q)
  # A scene given by end time and frame time: those replaced by the steps above.
  [ $scene = oxidised_drop ] && opts+=(--unset time.end_time --unset output.every_time)
  "$rheo" run "$configs/$scene.yaml" -o "$scene.ref" "${opts[@]}" || fail "$scene reference run"

  # 1. a checkpoint at frame 3 (SIGUSR1 while stopped there), kill -9 before frame 6, restart:
  #    frames 4 and 5, written after the checkpoint, are removed and written again.
  RHEO_TEST_STOP_BEFORE=particles_000003.vtu,particles_000006.vtu \
    "$rheo" run "$configs/$scene.yaml" -o "$scene.kill" "${opts[@]}" &
  pid=$!
  wait_stopped $pid || fail "$scene: the run ended before frame 3"
  kill -USR1 $pid
  kill -CONT $pid
  wait_log "$scene.kill" $pid "SIGUSR1)" || fail "$scene: no checkpoint after SIGUSR1"
  wait_stopped $pid || fail "$scene: the run ended before frame 6"
  kill -9 $pid
  wait $pid 2> /dev/null
  [ "$(cat "$scene.kill/status")" = running ] || fail "$scene: status $(cat "$scene.kill/status") after kill -9"
  [ -f "$scene.kill/frames/particles_000005.vtu" ] || fail "$scene: no frame after the checkpoint to rewrite"
  "$rheo" run --restart "$scene.kill" -q || fail "$scene: restart after kill -9"
  grep -q "^restart: from" "$scene.kill/log.txt" || fail "$scene: the log does not show the restart"
  [ "$(cat "$scene.kill/status")" = finished ] || fail "$scene: status after restart"
  same "$scene.ref" "$scene.kill"
done

echo "== death while writing a checkpoint"
opts=(--set time.steps=300 --set output.every_steps=30 --set output.checkpoint.every_time=5
      --set output.checkpoint.every_wall=0 --threads 2 -q)
"$rheo" run "$configs/dam_break.yaml" -o die.ref "${opts[@]}" || fail "reference run"
RHEO_TEST_DIE_IN_CHECKPOINT=3 "$rheo" run "$configs/dam_break.yaml" -o die "${opts[@]}"
rc=$?
[ $rc = 137 ] || fail "expected the test hook to die with 137, got $rc"
ls die/checkpoints/*.h5.tmp > /dev/null 2>&1 || fail "no partial .tmp file left by the dying write"
[ "$(ls die/checkpoints/*.h5 | wc -l)" = 2 ] || fail "expected the 2 complete checkpoints to survive"
second=$(ls die/checkpoints/*.h5 | tail -1)
"$rheo" run --restart die -q || fail "restart after a death in a checkpoint"
grep -q "restart: from $second" die/log.txt || fail "did not restart from the last complete checkpoint $second"
same die.ref die
echo "  the partial write left $(basename "$second") in place and the restart used it"

echo "== SIGTERM and SIGUSR1"
# SIGUSR1 while stopped before frame 3 (a checkpoint, and the run goes on), SIGTERM while stopped
# before frame 6 (a checkpoint, exit code 1, status 'interrupted').
opts=(--set time.steps=1000 --set output.every_steps=100 --set output.checkpoint.every_time=-1
      --set output.checkpoint.every_wall=0 --threads 2 -q)
"$rheo" run "$configs/dam_break.yaml" -o term.ref "${opts[@]}" || fail "reference run"
RHEO_TEST_STOP_BEFORE=particles_000003.vtu,particles_000006.vtu "$rheo" run "$configs/dam_break.yaml" -o term "${opts[@]}" &
pid=$!
wait_stopped $pid || fail "the run ended before frame 3"
kill -USR1 $pid
kill -CONT $pid
wait_log term $pid "SIGUSR1)" || fail "SIGUSR1 wrote no checkpoint"
wait_stopped $pid || fail "SIGUSR1 stopped the run"
kill -TERM $pid
kill -CONT $pid
wait $pid
rc=$?
[ $rc = 1 ] || fail "SIGTERM: expected exit code 1, got $rc"
[ "$(cat term/status)" = interrupted ] || fail "SIGTERM: status $(cat term/status)"
grep -q "SIGUSR1)" term/log.txt || fail "SIGUSR1 wrote no checkpoint"
grep -q "SIGTERM)" term/log.txt || fail "SIGTERM wrote no checkpoint"
grep -q "stopped by SIGTERM" term/log.txt || fail "the log does not say SIGTERM stopped the run"
"$rheo" run --restart term -q || fail "restart after SIGTERM"
same term.ref term

echo "== a finished run is not overwritten without --force"
"$rheo" run "$configs/dam_break.yaml" -o term.ref "${opts[@]}" 2> err.txt
rc=$?
[ $rc = 2 ] || fail "expected exit code 2 for a finished output folder, got $rc"
grep -q "holds a finished run; overwrite it with --force" err.txt || fail "message: $(cat err.txt)"
same term.ref term
"$rheo" run "$configs/dam_break.yaml" -o term.ref "${opts[@]}" --force || fail "--force"
echo "PASS"
