"""Read a wisp result file (HDF5; layout in docs/design.md, "Result files") into numpy arrays.

    from wisp_reader import Result
    r = Result("dambreak_wet.h5")
    r.times                      # frame times, s
    f = r.frame_at(0.3)          # dict of arrays in particle-id order: x, z, ux, uz, rho, p, kind, id, surface
    t, p = r.probe("floor_x0.4") # a probe's time series
    s = r.series                 # dict of per-step arrays: t, dt, mean_density_error, ...
    r.summary, r.case_toml, r.scheme

As a command: `wisp-read FILE.h5` (or `python3 -m wisp_reader FILE.h5`) prints a summary
and exports a frame or a probe to CSV; `wisp-read --help` says how.
Needs Debian's python3-h5py and python3-numpy.
"""
import os

import h5py
import numpy as np

FLUID, WALL, DUMMY, SPILLED = 0, 1, 2, 3   # SPILLED: went over a side wall top, out of the run


class ReadError(Exception):
    """A file that is missing or is not a wisp result: the message is one line for the user."""


class Result:
    def __init__(self, path):
        self.path = path
        if not os.path.isfile(path):
            raise ReadError(f"{path}: no such file")
        if not h5py.is_hdf5(path):
            raise ReadError(f"{path}: not an HDF5 file")
        with h5py.File(path, "r") as f:
            if "wisp_version" not in f.attrs:
                raise ReadError(f"{path}: not a wisp result file (no wisp_version attribute)")
            self.scheme = _text(f.attrs["scheme"])
            self.case_toml = _text(f.attrs["case_toml"])
            self.version = _text(f.attrs["wisp_version"])
            # A frame gets its t and step last: one without them was cut short by a kill.
            self.frame_names = sorted(n for n in f["frames"] if "t" in f["frames"][n].attrs)
            self.times = np.array([f["frames"][n].attrs["t"] for n in self.frame_names])
            self.series = {k: f["series"][k][()] for k in f["series"]}
            self.probes = {n: (f["probes"][n]["t"][()], f["probes"][n]["value"][()]) for n in f["probes"]}
            self.probe_kinds = {n: _text(f["probes"][n].attrs["kind"]) for n in f["probes"]}
            self.summary = {k: _value(v) for k, v in f["summary"].attrs.items()} if "summary" in f else {}

    def frame(self, index):
        """Frame `index` (0-based; negative counts from the last) as a dict of arrays, with t and step.
        `xz` (the XDMF's view of x and z) and `sort_order` (the engine's array order, for a
        restart) are left out (docs/design.md)."""
        if not -len(self.frame_names) <= index < len(self.frame_names):
            raise ReadError(f"{self.path}: no frame {index} (it has {len(self.frame_names)})")
        with h5py.File(self.path, "r") as f:
            g = f["frames"][self.frame_names[index]]
            out = {k: g[k][()] for k in g if k not in ("xz", "sort_order")}
            out["t"] = float(g.attrs["t"])
            out["step"] = int(g.attrs["step"])
            return out

    def frame_at(self, t):
        """The frame nearest to time t."""
        return self.frame(int(np.argmin(np.abs(self.times - t))))

    def probe(self, name):
        if name not in self.probes:
            raise ReadError(f"{self.path}: no probe {name!r} (probes: {', '.join(self.probes) or 'none'})")
        return self.probes[name]


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def _value(v):
    if isinstance(v, bytes):
        return v.decode()
    return v.item() if hasattr(v, "item") else v
