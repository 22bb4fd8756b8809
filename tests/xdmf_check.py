"""The XDMF sidecar read by an independent reader (Debian's python3-meshio): every frame's
points and fields, equal to the HDF5 frames. Usage: xdmf_check.py RESULT.xdmf RESULT.h5"""
import sys

import h5py
import meshio
import numpy as np

xdmf, h5 = sys.argv[1], sys.argv[2]
with h5py.File(h5, "r") as f, meshio.xdmf.TimeSeriesReader(xdmf) as reader:
    names = sorted(f["frames"])
    assert reader.num_steps == len(names), (reader.num_steps, len(names))
    for k, name in enumerate(names):
        g = f["frames"][name]
        # meshio reads one grid's points; point it at each frame's grid in turn.
        reader.mesh_grid = reader.collection[k]
        points, cells = reader.read_points_cells()
        t, fields, _ = reader.read_data(k)
        assert t == g.attrs["t"], (t, g.attrs["t"])
        assert np.array_equal(points[:, 0], g["x"][()]) and np.array_equal(points[:, 1], g["z"][()]), name
        assert cells[0].type == "vertex" and len(cells[0].data) == len(points)
        # sort_order is the arrays' order for a restart, not a field of particle k.
        expected = sorted(set(g) - {"x", "z", "xz", "sort_order"})
        assert sorted(fields) == expected, (sorted(fields), expected)
        for field in expected:
            assert np.array_equal(fields[field], g[field][()]), (name, field)
print(f"xdmf ok: {len(names)} frames read by meshio")
