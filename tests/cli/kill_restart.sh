#!/usr/bin/env bash
# kill -9 at random moments, then `rheo run --restart`, until the run finishes: its thermo.csv,
# every frame and the .pvd index end byte-identical (cmp) to an uninterrupted run.
#
# The scene writes a frame every 4 steps and a checkpoint every 0.5 time units (7 steps) and
# every 0.1 s of wall time, so a good share of the run is spent writing. Each kill waits for a
# state of the attempt (its log line, a new frame, a temporary file appearing), never for a
# fixed time, so it reproduces on a loaded machine; what it waits for is drawn from a seeded
# generator:
#   - the r-th new frame (r = 1..6) and then 0-5 ms: a random moment of stepping and writing;
#   - a checkpoint's temporary file appearing: inside a checkpoint write;
#   - a frame's temporary file appearing: inside a frame write;
#   - 0-20 ms after the start, without waiting: inside set-up or the restart itself;
#   - none: the attempt dies by itself halfway through writing its r-th new frame, or its r-th
#     checkpoint of those every_time writes (RHEO_TEST_DIE_IN_WRITE, exit 137 as for kill -9),
#     since the windows in which their bytes go to disk (about a millisecond here) are too
#     short for a kill from outside to hit them often.
# After each kill the temporary files left behind say which write it landed in. An attempt
# restarts from the newest checkpoint, or starts over with --force when there is none yet.
# KILLS counts the kill -9s; the hook's deaths come on top.
# Usage: kill_restart.sh RHEO CONFIGS WORKDIR KILLS [SEED]
set -uo pipefail
rheo="$1"; configs="$2"; work="$3"; kills="$4"; seed="${5:-1}"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
RANDOM=$seed
start=$(date +%s.%N)

# Steps enough that every kill lands before the end: an attempt gets at most 6 frames (24 steps)
# plus 5 ms (or one poll of a few ms) past its restart point, and about one attempt in four
# more is a hook's death (a third of the attempts).
steps=$((kills * 60))
opts=(--set time.steps=$steps --set output.every_steps=4 --set output.checkpoint.every_time=0.5
      --set output.checkpoint.every_wall=0.1 --threads 1 -q)
"$rheo" run "$configs/dam_break.yaml" -o ref "${opts[@]}" || fail "reference run"
# The steps of the every_time checkpoints (the every_wall ones depend on the machine's speed).
ck_steps=($(sed -n 's/^checkpoint .*(step \([0-9]*\),.*every_time)$/\1/p' ref/log.txt))
echo "reference: $steps steps, $(ls ref/frames | wc -l) frames, $(grep -c '^checkpoint ' ref/log.txt) checkpoints"

# A 1 ms pause without starting a process (`read` timing out on a pipe nobody writes), so that a
# poll sees a short write's temporary file and the kill follows within about a millisecond.
exec 9<> <(:)
tick() { read -r -t 0.001 -u 9 || true; }
restarts() { grep -c '^restart: from' run/log.txt 2> /dev/null || true; }
have() { compgen -G "$1" > /dev/null; }
ms() { sleep "$(printf '0.%03d' $(($1)))"; }

# wait_attempt PID BEFORE: until this attempt has logged its start (returns 1 if it ended).
wait_attempt() {
  while :; do
    if [ "$2" = fresh ]; then grep -q '^rheo: ' run/log.txt 2> /dev/null && return 0
    else [ "$(restarts)" -gt "$2" ] && return 0; fi
    kill -0 "$1" 2> /dev/null || return 1
    tick
  done
}
frame() { printf 'run/frames/particles_%06d.vtu' $(($1)); }
# wait_for PID GLOB LIMIT: until a file matching GLOB exists, or the file LIMIT does (a write too
# short to be seen is not waited for past it); returns 1 if the run ended.
wait_for() {
  while ! have "$2" && [ ! -e "$3" ]; do
    kill -0 "$1" 2> /dev/null || return 1
    tick
  done
}
first_frame() {  # the number of the attempt's first frame: the restart point's frame count
  if [ "$1" = fresh ]; then echo 0
  else grep '^restart: from' run/log.txt | tail -1 | sed 's/.*, \([0-9]*\) frames so far.*/\1/'; fi
}

n=0 deaths=0 restarted=0 in_frame=0 in_checkpoint=0 in_other=0 fresh=0 done=0
declare -A how
while :; do
  if have 'run/checkpoints/*.h5'; then
    before=$(restarts); restarted=$((restarted + 1))
    args=(--restart run -q)
  else
    rm -rf run; before=fresh; fresh=$((fresh + 1))
    args=("$configs/dam_break.yaml" -o run "${opts[@]}" --force)
  fi
  if [ $n -ge "$kills" ]; then
    "$rheo" run "${args[@]}" 2> err.txt || fail "the last attempt failed: $(cat err.txt)"
    break
  fi
  mode=$((RANDOM % 6))
  r=$((RANDOM % 6 + 1))
  die=
  if [ $mode -ge 4 ]; then
    # The restart point is the newest checkpoint's step (0 for a fresh start); its frame count
    # (a frame every 4 steps from 0) is step / 4 + 1.
    s0=0
    [ "$before" = fresh ] || s0=$(( 10#$(ls run/checkpoints/*.h5 | tail -1 | sed 's/.*checkpoint_\([0-9]*\)\.h5/\1/') ))
    if [ $mode = 4 ]; then
      n0=0
      [ "$before" = fresh ] || n0=$((s0 / 4 + 1))
      die=particles_$(printf %06d $((n0 + r))).vtu
    else
      k=0
      for s in "${ck_steps[@]}"; do [ "$s" -gt "$s0" ] && { k=$((k + 1)); [ $k = $(( (r + 1) / 2 )) ] && break; }; done
      die=checkpoint_$(printf %012d "$s").h5
    fi
  fi
  RHEO_TEST_DIE_IN_WRITE=$die "$rheo" run "${args[@]}" 2> err.txt &
  pid=$!
  if [ $mode = 3 ]; then
    ms $((RANDOM % 21))
  elif wait_attempt $pid "$before"; then
    n0=$(first_frame "$before")
    case $mode in
      0) wait_for $pid "$(frame n0 + r)" "$(frame n0 + r)" && ms $((RANDOM % 6)) ;;
      1) wait_for $pid 'run/checkpoints/*.tmp' "$(frame n0 + 6)" ;;
      2) wait_for $pid 'run/frames/*.tmp' "$(frame n0 + 6)" ;;
      4 | 5) while kill -0 $pid 2> /dev/null; do sleep 0.01; done ;;
    esac
  fi
  kill -9 $pid 2> /dev/null
  wait $pid 2> /dev/null
  rc=$?
  if [ $rc = 0 ]; then done=1; break; fi
  [ $rc = 137 ] || fail "attempt $((n + deaths + 1)) ended with exit code $rc before the kill: $(cat err.txt)"
  if [ $mode -ge 4 ]; then deaths=$((deaths + 1)); else n=$((n + 1)); fi
  where="stepping"
  if have 'run/checkpoints/*.tmp'; then where="checkpoint write"; in_checkpoint=$((in_checkpoint + 1))
  elif have 'run/frames/*.tmp'; then where="frame write"; in_frame=$((in_frame + 1))
  elif have 'run/*.tmp'; then where="write of $(cd run && ls *.tmp | head -1)"; in_other=$((in_other + 1)); fi
  how[$mode]=$((${how[$mode]:-0} + 1))
  echo "attempt $((n + deaths)) (mode $mode, $([ $mode -ge 4 ] && echo "death by the hook" || echo "kill -9 $n")): in $where"
done
[ $done = 0 ] || fail "the run finished after $n of $kills kills (make it longer)"
[ "$(cat run/status)" = finished ] || fail "status after the last restart: $(cat run/status)"

for f in ref/frames/*; do
  cmp -s "$f" "run/frames/$(basename "$f")" || fail "$(basename "$f") differs from the uninterrupted run"
done
[ "$(ls ref/frames | wc -l)" = "$(ls run/frames | wc -l)" ] || fail "frame files differ: $(ls run/frames | head)"
cmp -s ref/thermo.csv run/thermo.csv || fail "thermo.csv differs from the uninterrupted run"
cmp -s ref/particles.pvd run/particles.pvd || fail "particles.pvd differs from the uninterrupted run"
echo "identical to the uninterrupted run: $(ls ref/frames | wc -l) frames, thermo.csv ($(wc -l < ref/thermo.csv) lines), particles.pvd"
echo "$n kill -9 and $deaths deaths by the hook (seed $seed): $in_frame during a frame write," \
     "$in_checkpoint during a checkpoint write, $in_other during another write," \
     "$((n + deaths - in_frame - in_checkpoint - in_other)) elsewhere;" \
     "$restarted restarts from a checkpoint, $fresh fresh starts;" \
     "waits: ${how[0]:-0} random moment, ${how[1]:-0} checkpoint .tmp, ${how[2]:-0} frame .tmp, ${how[3]:-0} early," \
     "${how[4]:-0} deaths inside a frame write and ${how[5]:-0} inside a checkpoint write (hook)"
echo "time: $(echo "$(date +%s.%N) - $start" | bc | cut -c1-5) s"
echo PASS
