#!/usr/bin/env bash
# Command-line input that a user can type and must be refused with exit 2 and a clear message:
#   1. thread and job counts below 1 (run and sweep);
#   2. --unset of a key that is not there (run, check, sweep), while --unset of one that is
#      removes it (the effect leaves the listed effects);
#   3. a lattice that does not fit in the memory this process may use (ulimit -v), refused at
#      the spacing before anything is allocated, naming the particle count and both sizes;
#   4. a body left without a material: reported, and the effects' rules pass over it.
# Usage: user_input.sh RHEO CONFIGS WORKDIR
set -uo pipefail
rheo="$1"; configs="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

expect_2() {  # expect_2 PATTERN COMMAND...: exit code 2, stderr matching PATTERN, no output folder
  local pattern="$1"; shift
  "$@" > out.txt 2> err.txt
  local rc=$?
  [ $rc = 2 ] || fail "$*: expected exit code 2, got $rc ($(cat err.txt))"
  grep -qE -e "$pattern" err.txt || fail "$*: message '$(cat err.txt)' does not match '$pattern'"
  [ ! -e never ] || fail "$*: wrote its output folder"
  echo "  refused: $* -> $(head -1 err.txt)"
}

for n in 0 -1; do
  expect_2 "--threads: Value $n not in range 1" "$rheo" run "$configs/taylor_green.yaml" -o never --threads "$n"
  expect_2 "--threads: Value $n not in range 1" "$rheo" sweep "$configs/taylor_green.yaml" --sweep time.steps=1,2 -o never --threads "$n"
  expect_2 "--jobs: Value $n not in range 1" "$rheo" sweep "$configs/taylor_green.yaml" --sweep time.steps=1,2 -o never -j "$n"
done

for cmd in "run $configs/melt.yaml -o never" "check $configs/melt.yaml" "sweep $configs/melt.yaml --sweep time.end_time=1,2 -o never"; do
  # shellcheck disable=SC2086
  expect_2 "melt.yaml: error: --unset effects.buoyancy.beta: there is no key 'buoyancy'|--unset effects.buoyancy.beta: there is no key 'beta' to remove" \
    "$rheo" $cmd --unset effects.buoyancy.beta
done
"$rheo" check "$configs/melt.yaml" --unset effects.buoyancy > check.txt || fail "check --unset effects.buoyancy"
grep -q "^effects .*heat_conduction" check.txt || fail "check printed no effects line"
! grep -q "^effects .*buoyancy" check.txt || fail "--unset effects.buoyancy left buoyancy on: $(grep ^effects check.txt)"
"$rheo" check "$configs/melt.yaml" | grep -q "^effects .*buoyancy" || fail "melt.yaml without --unset has no buoyancy"
echo "  --unset effects.buoyancy switches the effect off"

# A body whose material is gone (materials replaced by a string, the body by a number) is an
# error, and the effects' rules that look up bodies' materials pass over it (the long fuzz run,
# seed 2, case 11698, once crashed here in surface_heat's rule).
expect_2 "cooling_rod.yaml: error: --set materials: expected a map of materials by name" \
  "$rheo" check "$configs/cooling_rod.yaml" --set bodies.0=99999999999999999999 --set 'materials="'
echo "  a body without a material is reported, not looked up"

# 4e6 particles need about 3.6 GB; under a 2 GB address-space limit they are refused.
( ulimit -v 2000000
  expect_2 "taylor_green.yaml: error: --set bodies\[0\]\.lattice\.spacing: the bodies' lattices would make up to 4\.0[0-9]*e\+06 particles, needing about 3\.[0-9]+ GB of memory; this process.s address space is limited to \(ulimit -v\) 2\.05 GB" \
    "$rheo" check "$configs/taylor_green.yaml" --set bodies.0.lattice.spacing=0.02 --set bodies.0.lattice.jitter=0 --set kernel.support_radius=0.06
) || exit 1
echo PASS
