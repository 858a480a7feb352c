#!/usr/bin/env bash
# Failures on 2 ranks end every rank with the serial build's exit code and message, never a
# hang (every run has a time limit): an input error (exit 2) and a numerical failure (exit 3,
# with the last good state written as in a serial run); SIGTERM checkpoints and exits 1.
# Usage: failures.sh SERIAL_RHEO MPI_RHEO CONFIGS WORKDIR
set -uo pipefail
serial="$1"; mpi="$2"; configs="$3"; work="$4"
source "$(cd "$(dirname "$0")/../cli" && pwd)/common.sh"
export OMP_WAIT_POLICY=PASSIVE
rm -rf "$work"; mkdir -p "$work"; cd "$work"
# check NAME CODE ARGS...: the same exit code from both builds, and the serial build's message
# (its stderr, or the error lines of its log.txt) once in the MPI run's (mpirun adds its own
# notice to stderr).
check() {
  local name=$1 code=$2; shift 2
  "$serial" "$@" -o "$name.serial" > /dev/null 2> "$name.serial.err"
  local rc=$?
  [ $rc = "$code" ] || fail "$name: the serial build exited $rc, expected $code"
  timeout 300 mpirun --oversubscribe --allow-run-as-root --bind-to none -np 2 "$mpi" "$@" -o "$name.mpi" \
    > /dev/null 2> "$name.mpi.err"
  rc=$?
  [ $rc != 124 ] || fail "$name: 2 ranks did not end within 300 s"
  [ $rc = "$code" ] || fail "$name: 2 ranks exited $rc, expected $code: $(head -5 "$name.mpi.err")"
  local a="$name.serial.err" b="$name.mpi.err"
  if [ ! -s "$a" ]; then
    grep "error:" "$name.serial/log.txt" > "$name.serial.log"; a="$name.serial.log"
    grep "error:" "$name.mpi/log.txt" > "$name.mpi.log"; b="$name.mpi.log"
  fi
  local message; message=$(cat "$a")
  [ -n "$message" ] || fail "$name: the serial build printed no message"
  [ "$(grep -cxF -- "$(head -1 "$a")" "$b")" = 1 ] || fail "$name: the serial message is not printed once on 2 ranks: $(cat "$b")"
  grep -qF -- "$message" "$b" || fail "$name: messages differ: $message --- $(cat "$b")"
  echo "  $name: exit $code on 1 and 2 ranks, same message: $(head -1 "$a")"
}
check input_error 2 run "$configs/dam_break.yaml" -q --set time.dt=-1
check numerical_failure 3 run "$configs/dam_break.yaml" -q --set time.dt=3.0 --set time.steps=300 \
  --set output.every_steps=1
for f in status frames/last_good.vtu; do
  cmp -s "numerical_failure.serial/$f" "numerical_failure.mpi/$f" || fail "numerical failure: $f differs"
done
echo "  numerical failure: status 'failed' and the last good state identical on 1 and 2 ranks"

# SIGTERM to mpirun (which passes it to the ranks): a checkpoint at the next step boundary,
# exit code 1, status 'interrupted'; the run then finishes from it on 1 rank. Waits for the log
# to show progress, not for a time.
mpirun --oversubscribe --allow-run-as-root --bind-to none -np 2 "$mpi" run "$configs/dam_break.yaml" \
  -o term -q --threads 1 --set time.steps=200000 --set output.every_steps=500 --set output.log_every=50 \
  > /dev/null 2>&1 &
pid=$!
( sleep 600; kill -9 $pid ) > /dev/null 2>&1 &  # the time limit (the signal goes to mpirun itself)
guard=$!
until grep -qE "^step +[0-9]+ +t = " term/log.txt 2> /dev/null; do
  kill -0 $pid 2> /dev/null || fail "SIGTERM: the run ended before it was signalled"
  sleep 0.1
done
kill -TERM $pid
wait $pid
rc=$?
kill $guard 2> /dev/null
[ $rc = 1 ] || fail "SIGTERM: 2 ranks exited $rc, expected 1"
[ "$(cat term/status)" = interrupted ] || fail "SIGTERM: status $(cat term/status)"
grep -q "(step [0-9]*, t = .*; SIGTERM)" term/log.txt || fail "SIGTERM: no checkpoint in the log"
step=$(sed -n 's/^stopped by SIGTERM at step \([0-9]*\);.*/\1/p' term/log.txt)
[ -n "$step" ] || fail "SIGTERM: the log does not say where the run stopped"
"$serial" run --restart term -q --threads 1 --set time.steps=$((step + 100)) || fail "SIGTERM: restart on 1 rank"
[ "$(cat term/status)" = finished ] || fail "SIGTERM: status after the restart: $(cat term/status)"
echo "  SIGTERM on 2 ranks: checkpoint at step $step, exit 1, status interrupted; finished on 1 rank from it"
