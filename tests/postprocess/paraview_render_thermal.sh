#!/usr/bin/env bash
# Renders a short melt run (configs/ice_drop.yaml) with ParaView's pvbatch, coloured by temperature
# and by phase in one render_frames.py call (--last 2 of 3 frames), and checks that exactly the
# expected PNGs appear and are not blank. Exit 77 (skipped) only when ParaView cannot be unpacked.
set -euo pipefail
rheo="$1"; src="$2"; work="$3"
rm -rf "$work"
"$rheo" run "$src/configs/ice_drop.yaml" -o "$work/run" -q --threads 1 \
    --set time.steps=400 --set output.every_steps=200
"$src/scripts/paraview.sh" setup || exit $?
"$src/scripts/paraview.sh" pvbatch "$src/postprocess/render_frames.py" "$work/run" \
    --color-by temperature,phase --last 2
expected="phase_000001.png phase_000002.png temperature_000001.png temperature_000002.png"
got="$(cd "$work/run/png" && ls *.png | sort | paste -sd' ')"
if [ "$got" != "$expected" ]; then
  echo "FAIL: expected PNGs $expected, got $got" >&2
  exit 1
fi
/usr/bin/python3 "$src/postprocess/check_png.py" --min-fraction 0.05 "$work"/run/png/*.png
# The phase legend is categorical: fluid blue (tab10 #1f77b4) and solid grey (#7f7f7f) both appear.
/usr/bin/python3 - "$work"/run/png/phase_000002.png <<'PY'
import sys
import numpy as np
import matplotlib.image as mpimg
img = np.round(mpimg.imread(sys.argv[1])[:, :, :3] * 255).astype(int)
for name, rgb in (("fluid blue", (31, 119, 180)), ("solid grey", (127, 127, 127))):
    n = int(np.all(np.abs(img - rgb) <= 2, axis=2).sum())
    print("%s pixels: %d" % (name, n))
    if n < 1000:
        sys.exit("FAIL: too few %s pixels in %s" % (name, sys.argv[1]))
PY
