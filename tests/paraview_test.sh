#!/usr/bin/env bash
# ParaView opens a run's .xdmf and renders its last frame coloured by pressure, offscreen
# (under Xvfb where there is no display): the PNG must show particles in more than one
# colour on the white background. Skipped (CTest's code 77) where ParaView is not installed
# (bash .ci/install-deps --viewers installs it). Writes only under SCRATCH.
set -eu
wisp=$1
src=$2
dir=$(mktemp -d -p "$3")
trap 'rm -rf "$dir"' EXIT
if ! command -v pvbatch > /dev/null; then
    echo "paraview: pvbatch is not installed: skipped (apt-get install paraview python3-paraview xvfb xauth)"
    exit 77
fi
"$wisp" run "$src/cases/dambreak.toml" --set domain.dr0=0.01 --set time.t_end=0.04 --set output.every=0.02 \
    --out "$dir/short.h5" --quiet > /dev/null
render=(pvbatch "$src/tests/paraview_render.py" "$dir/short.xdmf" "$dir/short.png")
if [ -z "${DISPLAY:-}" ]; then
    command -v xvfb-run > /dev/null || { echo "paraview: no display and no xvfb-run (apt-get install xvfb xauth)"; exit 1; }
    render=(xvfb-run -a "${render[@]}")
fi
"${render[@]}" > "$dir/pv.txt" 2>&1 || { echo "paraview: pvbatch failed:"; tail -20 "$dir/pv.txt"; exit 1; }
grep -q "^paraview: fields id,kind,p,rho,surface,ux,uz steps 3$" "$dir/pv.txt" ||
    { echo "paraview: not the run's fields and 3 frames:"; cat "$dir/pv.txt"; exit 1; }
/usr/bin/python3 - "$dir/short.png" <<'PY'
import sys
import numpy as np
from PIL import Image
rgb = np.asarray(Image.open(sys.argv[1]).convert("RGB")).astype(int)
drawn = (np.abs(rgb - 255).sum(axis=2) > 30)
share = drawn.mean()
colours = len(np.unique(rgb[drawn].reshape(-1, 3) // 16, axis=0))
print(f"paraview: {100 * share:.1f} % of the image drawn, {colours} colours")
assert 0.02 < share < 0.9, "the view is empty or all one colour"
assert colours > 10, "the points are not coloured by pressure"
PY
