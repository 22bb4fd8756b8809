#!/usr/bin/python3
"""The source tree's wisp-plot (io/python/wisp_reader/plot.py): `perf/plot_result.py RESULT.h5
[--times ...] [--outdir DIR]`. Installed, the same command is `wisp-plot`."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "io", "python"))
from wisp_reader.plot import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
