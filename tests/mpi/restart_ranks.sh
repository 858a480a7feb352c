#!/usr/bin/env bash
# A run continued from a checkpoint on another number of ranks ends bit-identical (every frame,
# thermo.csv, the frame index) to an uninterrupted serial run: 4 ranks, then 2, then 1 (the
# serial build), and 1 (the serial build) then 3, on a scene with walls (dam_break) and one
# with heat, phase change and bonds (melt_bar, heated 10 times faster, so that bonded particles
# melt within the run).
# Usage: restart_ranks.sh SERIAL_RHEO MPI_RHEO CONFIGS WORKDIR
set -uo pipefail
serial="$1"; mpi="$2"; configs="$3"; work="$4"
source "$(cd "$(dirname "$0")/../cli" && pwd)/common.sh"
export OMP_WAIT_POLICY=PASSIVE
on() { local n=$1; shift; timeout 600 mpirun --oversubscribe --allow-run-as-root --bind-to none -np "$n" "$mpi" "$@"; }
rm -rf "$work"; mkdir -p "$work"; cd "$work"
for c in dam_break:300 melt_bar:300:effects.heating.rate=0.2; do
  IFS=: read -r scene steps set <<< "$c"
  third=$((steps / 3)); half=$((steps / 2))
  echo "== $scene ($steps steps${set:+, $set})"
  opts=(--set output.every_steps=$((steps / 6)) --set output.checkpoint.every_time=-1
        --set output.checkpoint.every_wall=0 -q --threads 1)
  [ -n "$set" ] && opts+=(--set "$set")
  "$serial" run "$configs/$scene.yaml" -o ref --force --set time.steps=$steps "${opts[@]}" || fail "$scene: serial run"
  on 4 run "$configs/$scene.yaml" -o a --force --set time.steps=$third "${opts[@]}" || fail "$scene: 4 ranks"
  on 2 run --restart a --set time.steps=$((2 * third)) -q --threads 1 || fail "$scene: restart on 2 ranks"
  "$serial" run --restart a --set time.steps=$steps -q --threads 1 || fail "$scene: restart on 1 rank"
  grep -c "^restart: from" a/log.txt | grep -q 2 || fail "$scene: the log does not show two restarts"
  echo -n "  4 -> 2 -> 1 ranks:"; same ref a
  "$serial" run "$configs/$scene.yaml" -o b --force --set time.steps=$half "${opts[@]}" || fail "$scene: 1 rank"
  on 3 run --restart b --set time.steps=$steps -q --threads 1 || fail "$scene: restart on 3 ranks"
  echo -n "  1 -> 3 ranks:"; same ref b
done
melted=$(awk -F, 'NR == 1 { for (k = 1; k <= NF; ++k) if ($k == "melted_total") c = k } END { print $c }' ref/thermo.csv)
[ "${melted:-0}" -gt 0 ] || fail "melt_bar: no particle melted in the run (melted_total = $melted): the case tests too little"
echo "restarts across rank counts identical to the serial run ($melted particles melted)"
