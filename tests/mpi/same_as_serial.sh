#!/usr/bin/env bash
# Runs on several ranks give the serial build's results bit for bit: thermo.csv, every frame and
# the frame index of `mpirun -np P rheo-mpi run SCENE` against `rheo run SCENE` (the serial
# build), for P = 1, 2, 3, 4 ranks and 1 and 2 threads per rank. The scenes cover walls
# (dam_break), periodic axes split between ranks (taylor_green: RK1 kernel, shifting), a periodic channel with a
# body force (poiseuille), heat, phase change, bonds and contact (ice_drop, ice_cubes), and 3D
# (dam_break_3d), particles melting while bonded (melt_bar, heated 10 times faster than the
# scene's rate), and heat through free surfaces (cooling_rod; radiating_splash: a splashing melt
# radiating, with surface detection), buoyancy (rayleigh_benard), and an anchored solid melting
# with an Arrhenius viscosity and a mushy zone (melting_wall), the main scene (melt: anchored ice
# melting into a buoyant bath with the density maximum, a freezing floor); 3 ranks split a domain unevenly, and one case per scene places the bricks anew
# at every neighbour build (numerics.rebalance_tolerance = 0).
# Usage: same_as_serial.sh SERIAL_RHEO MPI_RHEO CONFIGS WORKDIR [SCENE:STEPS[:KEY=VALUE] ...]
set -uo pipefail
serial="$1"; mpi="$2"; configs="$3"; work="$4"; shift 4
source "$(cd "$(dirname "$0")/../cli" && pwd)/common.sh"
# More ranks x threads than cores: threads that wait must not spin (tests/cli/restart.sh).
export OMP_WAIT_POLICY=PASSIVE
mpirun=(mpirun --oversubscribe --allow-run-as-root --bind-to none)
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(dam_break:300 taylor_green:200 poiseuille:200 ice_drop:200 ice_cubes:200 dam_break_3d:60
                                  melt_bar:300:effects.heating.rate=0.2 cooling_rod:300 stability/radiating_splash:300
                                  stability/rayleigh_benard:300 stability/melting_wall:1500 melt:300 film_flow:200)
rm -rf "$work"; mkdir -p "$work"; cd "$work"
for c in "${cases[@]}"; do
  IFS=: read -r scene steps set <<< "$c"
  echo "== $scene ($steps steps${set:+, $set})"
  opts=(--set time.steps=$steps --set output.every_steps=$((steps / 4)) --set output.checkpoint.every_time=-1
        --set output.checkpoint.every_wall=0 -q)
  [ -n "$set" ] && opts+=(--set "$set")
  # A scene that ends at a time and writes frames by time is cut by steps instead.
  grep -qE '^  end_time:' "$configs/$scene.yaml" && opts+=(--unset time.end_time)
  grep -qE '^  every_time:' "$configs/$scene.yaml" && opts+=(--unset output.every_time)
  "$serial" run "$configs/$scene.yaml" -o "$scene.serial" --threads 1 "${opts[@]}" || fail "$scene: serial run"
  for ranks in 1 2 3 4; do
    for threads in 1 2; do
      extra=()
      # The last case of each scene rebalances at every neighbour build.
      [ $ranks = 4 ] && [ $threads = 2 ] && extra=(--set numerics.rebalance_tolerance=0)
      run="$scene.np$ranks.t$threads"
      timeout 600 "${mpirun[@]}" -np $ranks "$mpi" run "$configs/$scene.yaml" -o "$run" --threads $threads \
        "${opts[@]}" "${extra[@]}" || fail "$scene: $ranks ranks x $threads threads exited $?"
      echo -n "  $ranks ranks x $threads threads${extra:+ (rebalance every build)}:"
      same "$scene.serial" "$run"
    done
  done
done
echo "all runs identical to the serial build"
