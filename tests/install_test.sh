#!/usr/bin/env bash
# cmake --install into a fresh prefix: wisp, wisp-read and wisp-plot run from there, and the
# package imports with the one variable docs/guide.md names. Writes only under SCRATCH.
set -eu
build=$1
src=$2
python_dir=$3
dir=$(mktemp -d -p "$4")
trap 'rm -rf "$dir"' EXIT
cmake --install "$build" --prefix "$dir/prefix" > /dev/null
cd "$dir"
prefix/bin/wisp run prefix/share/wisp/cases/dambreak_box.toml --set domain.dr0=0.01 --set time.t_end=0.01 --out run.h5 --quiet > /dev/null
prefix/bin/wisp-read run.h5 | grep -q "^summary:   completed" || { echo "wisp-read failed"; exit 1; }
mkdir png
prefix/bin/wisp-plot run.h5 --times 0.01 --outdir png | grep -q "run_front_front.png" || { echo "wisp-plot failed"; exit 1; }
PYTHONPATH="$dir/prefix/$python_dir" /usr/bin/python3 -c "import wisp_reader, sys; sys.exit(0 if wisp_reader.Result('run.h5').summary['status'] == 'completed' else 1)"
echo "install ok"
