"""Read a wisp result file (HDF5, DESIGN.md "Result files") into numpy arrays.

    from wisp_reader import Result
    r = Result("dambreak_wet.h5")
    r.times                      # frame times, s
    f = r.frame_at(0.3)          # dict of arrays in particle-id order: x, z, ux, uz, rho, p, kind, id, surface
    t, p = r.probe("floor_x0.4") # a probe's time series
    s = r.series                 # dict of per-step arrays: t, dt, mean_density_error, ...
    r.summary, r.case_toml, r.scheme

Needs Debian's python3-h5py and python3-numpy.
"""
import h5py
import numpy as np

FLUID, WALL, DUMMY, SPILLED = 0, 1, 2, 3   # SPILLED: went over a side wall top, out of the run


class Result:
    def __init__(self, path):
        self.path = path
        with h5py.File(path, "r") as f:
            if "wisp_version" not in f.attrs:
                raise ValueError(f"{path}: not a wisp result file")
            self.scheme = _text(f.attrs["scheme"])
            self.case_toml = _text(f.attrs["case_toml"])
            self.version = _text(f.attrs["wisp_version"])
            self.frame_names = sorted(f["frames"])
            self.times = np.array([f["frames"][n].attrs["t"] for n in self.frame_names])
            self.series = {k: f["series"][k][()] for k in f["series"]}
            self.probes = {n: (f["probes"][n]["t"][()], f["probes"][n]["value"][()]) for n in f["probes"]}
            self.probe_kinds = {n: _text(f["probes"][n].attrs["kind"]) for n in f["probes"]}
            self.summary = {k: _value(v) for k, v in f["summary"].attrs.items()} if "summary" in f else {}

    def frame(self, index):
        with h5py.File(self.path, "r") as f:
            g = f["frames"][self.frame_names[index]]
            out = {k: g[k][()] for k in g}
            out["t"] = float(g.attrs["t"])
            out["step"] = int(g.attrs["step"])
            return out

    def frame_at(self, t):
        """The frame nearest to time t."""
        return self.frame(int(np.argmin(np.abs(self.times - t))))

    def probe(self, name):
        return self.probes[name]


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def _value(v):
    if isinstance(v, bytes):
        return v.decode()
    return v.item() if hasattr(v, "item") else v
