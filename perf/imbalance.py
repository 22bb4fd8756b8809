#!/usr/bin/python3
"""Slabs of cell columns for P ranks, measured on a run's frames: docs/multinode.md's design
(halos and migration, not built) asked of a real flow. For each P the cut is made at the
first frame (equal particles a slab, whole cell columns of 2h) and then either kept or made
again at every frame. Per P it prints the imbalance (the fullest slab over the mean) at its
worst over the frames for both, how many frames moved the re-made cut, the narrowest slab
in cell columns (a slab narrower than its halo, one column, could not be cut), and the halo:
the particles within one cell column beyond a slab's edges, the largest of any rank over the
frames, and its bytes
a WCSPH step (114 B a halo particle: x, z, ux, uz, rho after each of the two stages and p,
P/rho^2 and the surface flag after each of the two density passes).

    perf/imbalance.py RESULT.h5 [--ranks 2,16,128]

Needs Debian's python3-h5py and numpy (and a run with frames: output.every > 0).
"""
import argparse
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "io", "python"))
from wisp_reader import SPILLED, Result  # noqa: E402

HALO_BYTES = 2 * 40 + 2 * 17   # a halo particle's fields a WCSPH predictor-corrector step


def cut(counts, ranks):
    """Column index where each slab after the first begins: equal shares of the particles."""
    edges = np.cumsum(counts)
    return np.searchsorted(edges, edges[-1] * np.arange(1, ranks) / ranks, side="left") + 1


def slab_counts(counts, starts):
    bounds = np.concatenate([[0], starts, [len(counts)]])
    return np.array([counts[a:b].sum() for a, b in zip(bounds[:-1], bounds[1:])]), np.diff(bounds)


def halo_counts(counts, starts):
    """Particles a rank receives: the one column beyond each of its edges."""
    bounds = np.concatenate([[0], starts, [len(counts)]])
    out = []
    for a, b in zip(bounds[:-1], bounds[1:]):
        out.append((counts[a - 1] if a > 0 else 0) + (counts[b] if b < len(counts) else 0))
    return np.array(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--ranks", default="2,16,128", help="rank counts, comma-separated")
    args = ap.parse_args(argv)
    r = Result(args.result)
    case = tomllib.loads(r.case_toml)
    dr0 = case["domain"]["dr0"]
    width = 2 * case["method"]["h_factor"] * dr0   # a cell column: 2h (the skin is about 0.01 h)
    frames = [r.frame(k) for k in range(len(r.times))]
    if len(frames) < 2:
        sys.exit("imbalance.py: the run needs frames (output.every > 0)")
    x_min = min(f["x"].min() for f in frames)
    columns = int(np.ceil((max(f["x"].max() for f in frames) - x_min) / width)) + 1
    per_frame = []
    for f in frames:
        held = f["kind"] != SPILLED
        per_frame.append(np.bincount(((f["x"][held] - x_min) // width).astype(int), minlength=columns))
    particles = per_frame[0].sum()
    print(f"# {args.result}: {particles} particles, {columns} cell columns of {width:.4g} m, "
          f"{len(frames)} frames over t = {r.times[0]:g} .. {r.times[-1]:g} s")
    print("ranks  imbalance kept  imbalance re-cut  cut moved  narrowest slab  halo particles  halo kB/step  halo/slab")
    for ranks in (int(p) for p in args.ranks.split(",")):
        fixed = cut(per_frame[0], ranks)
        kept, recut, moved, narrowest, halo_max, share = 1.0, 1.0, 0, columns, 0, 0.0
        previous = fixed
        for counts in per_frame:
            n, _ = slab_counts(counts, fixed)
            kept = max(kept, n.max() * ranks / counts.sum())
            starts = cut(counts, ranks)
            n, widths = slab_counts(counts, starts)
            recut = max(recut, n.max() * ranks / counts.sum())
            moved += int(not np.array_equal(starts, previous))
            previous = starts
            narrowest = min(narrowest, widths.min())
            halo = halo_counts(counts, starts)
            halo_max = max(halo_max, halo.max())
            share = max(share, (halo / np.maximum(n, 1)).max())
        print(f"{ranks:5d}  {kept:14.3f}  {recut:16.3f}  {moved:3d} of {len(frames) - 1:3d}  {narrowest:8d} columns  "
              f"{halo_max:14d}  {halo_max * HALO_BYTES / 1000:12.1f}  {share:9.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
