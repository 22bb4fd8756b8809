"""wisp-read: what a wisp result file holds, and a frame or a probe as CSV.

    wisp-read FILE.h5                          # summary: case, scheme, frames, probes, status
    wisp-read FILE.h5 --frame -1 --csv F.csv   # the last frame, one row per particle
    wisp-read FILE.h5 --probe front --csv F.csv
    (or: python3 -m wisp_reader ...; --csv - writes to standard output)
"""
import argparse
import sys

import numpy as np

from . import ReadError, Result

FRAME_COLUMNS = ["id", "kind", "x", "z", "ux", "uz", "rho", "p", "surface"]


def summary(r):
    lines = [f"file:      {r.path}",
             f"wisp:      {r.version}, scheme {r.scheme}",
             f"frames:    {len(r.times)}" + (f" (t = {r.times[0]:g} .. {r.times[-1]:g} s)" if len(r.times) else ""),
             f"steps:     {len(r.series.get('t', []))}"]
    for name, (t, v) in r.probes.items():
        lines.append(f"probe:     {name} ({r.probe_kinds[name]}): {len(t)} values" +
                     (f", last {v[-1]:g} at t = {t[-1]:g} s" if len(t) else ""))
    s = r.summary
    lines.append("summary:   " + (f"{s.get('status')}; t = {s.get('t'):g} s, {s.get('steps')} steps, "
                                  f"wall {s.get('wall_s'):.3g} s" if s else "none (the run did not finish)"))
    return "\n".join(lines)


def write_csv(path, header, columns, fmt):
    out = sys.stdout if path == "-" else open(path, "w")
    try:
        np.savetxt(out, np.column_stack(columns), delimiter=",", header=",".join(header), comments="", fmt=fmt)
    finally:
        if out is not sys.stdout:
            out.close()


def main(argv=None):
    ap = argparse.ArgumentParser(prog="wisp-read", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result", help="a wisp result file (.h5)")
    what = ap.add_mutually_exclusive_group()
    what.add_argument("--frame", type=int, help="frame index to export (0-based; -1 the last)")
    what.add_argument("--probe", help="probe name to export")
    ap.add_argument("--csv", help="where to write the export ('-' for standard output)")
    args = ap.parse_args(argv)
    if (args.frame is not None or args.probe) and not args.csv:
        ap.error("--frame and --probe need --csv FILE")
    if args.csv and args.frame is None and not args.probe:
        ap.error("--csv needs --frame N or --probe NAME")
    try:
        r = Result(args.result)
        if args.frame is not None:
            f = r.frame(args.frame)
            names = [c for c in FRAME_COLUMNS if c in f]
            write_csv(args.csv, names, [f[c] for c in names],
                      ["%d" if f[c].dtype.kind in "ui" else "%.17g" for c in names])
        elif args.probe:
            t, v = r.probe(args.probe)
            write_csv(args.csv, ["t", "value"], [t, v], "%.17g")
        else:
            print(summary(r))
    except BrokenPipeError:   # the reader of standard output stopped early (| head): not an error
        sys.stdout = None
    except (ReadError, OSError) as e:
        print(f"wisp-read: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
