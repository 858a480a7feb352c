# Shell helpers of the command-line tests (sourced by restart.sh and write_faults.sh).

fail() { echo "FAIL: $*"; exit 1; }

# same A B: every frame, thermo.csv and the index identical, nothing else in frames/. HDF5
# frames are only checked to exist: HDF5 stamps each dataset with its creation time.
same() {
  local a="$1" b="$2" n=0
  for f in "$a"/frames/*; do
    [ -f "$b/frames/$(basename "$f")" ] || fail "$(basename "$f") missing in $b"
    [ "${f%.h5}" != "$f" ] || cmp -s "$f" "$b/frames/$(basename "$f")" || fail "$(basename "$f") differs between $a and $b"
    n=$((n + 1))
  done
  [ "$(ls "$a/frames" | wc -l)" = "$(ls "$b/frames" | wc -l)" ] || fail "frame files differ: $(ls "$b/frames")"
  cmp -s "$a/thermo.csv" "$b/thermo.csv" || fail "thermo.csv differs between $a and $b"
  cmp -s "$a/particles.pvd" "$b/particles.pvd" || fail "particles.pvd differs between $a and $b"
  echo "  identical: $n frames, thermo.csv ($(wc -l < "$a/thermo.csv") lines), particles.pvd"
}

state() { awk '{print $3}' "/proc/$1/stat" 2> /dev/null; }
wait_stopped() {  # wait_stopped PID: until the run has stopped itself at its hook
  while [ "$(state "$1")" != T ]; do
    kill -0 "$1" 2> /dev/null || return 1
    sleep 0.02
  done
}
