#!/usr/bin/python3
"""The measures behind the accuracy figures of docs/evidence.md and
perf/history.md, read from wisp result files:

    perf/measure.py still RESULT.h5 ...   still water 0.3 m deep (cases/hydrostatic.toml):
                                          RMS of P - rho0 g (H - z) more than 3 dr0 below the
                                          surface over rho0 g H, largest speed over sqrt(g H)
    perf/measure.py envelope RESULT.h5 ...  the same RMS at its largest over the frames of
                                          the last 0.25 s (the ringing's envelope; write
                                          frames every 7 ms)
    perf/measure.py front RESULT.h5 ...   dry dam break (cases/dambreak_dry.toml): the front
                                          x / a at T = t sqrt(2 g / a) = 1, 1.5, 2, 2.5, 3
    perf/measure.py noise RESULT.h5 ...   case A (cases/dambreak_wet.toml): the floor probe's
                                          noise (RMS of the signal minus its 5 ms running
                                          mean) and mean, over 0.3 < t <= 1 s
    perf/measure.py front-at RESULT.h5 --t 0.5 ...   the front probe's value at time t, m

Each reads the last frame or the probes of the run. Needs Debian's python3-h5py and numpy.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "io", "python"))
sys.path.insert(0, HERE)
from wisp_reader import Result  # noqa: E402

from measures import front_at, probe_noise, still_envelope, still_water  # noqa: E402


def still(result):
    err, speed = still_water(result)
    return "t = %.3f s: RMS %.4f of rho0 g H, largest speed %.4f sqrt(g H)" % (result.times[-1], err, speed)


def front(result):
    return "x/a at T = 1, 1.5, 2, 2.5, 3: " + " ".join("%.3f" % v for v in front_at(result, np.array([1.0, 1.5, 2.0, 2.5, 3.0])))


def noise(result):
    rms, mean = probe_noise(result)
    return "noise RMS %.1f Pa, mean %.1f Pa over 0.3 < t <= 1 s" % (rms, mean)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["still", "envelope", "front", "noise", "front-at"])
    ap.add_argument("results", nargs="+")
    ap.add_argument("--t", type=float, default=0.5, help="front-at: the time, s")
    args = ap.parse_args()
    for path in args.results:
        r = Result(path)
        if args.what == "still":
            text = still(r)
        elif args.what == "envelope":
            err, frames = still_envelope(r)
            text = "largest RMS %.4f of rho0 g H over the last 0.25 s (%d frames)" % (err, frames)
        elif args.what == "front":
            text = front(r)
        elif args.what == "noise":
            text = noise(r)
        else:
            t, x = r.probes["front"]
            text = "front at t = %g s: %.3f m" % (args.t, np.interp(args.t, t, x))
        print(f"{os.path.basename(path)}: {text}")


if __name__ == "__main__":
    main()
