#!/usr/bin/python3
"""meshio (Debian's python3-meshio) reads the XDMF sidecar as a time series of particles: one
vertex cell per particle, the first frame's points, and each frame's time and fields as the dump
holds them."""
import glasssim_client as gc

ctx = gc.Context()
meshio = gc.import_or_fail("meshio", "python3-meshio")
h5py = gc.import_or_fail("h5py", "python3-h5py")
np = gc.import_or_fail("numpy", "python3-numpy")

dump = ctx.run()
with h5py.File(dump, "r") as f:
    groups = [f["frames"][k] for k in sorted(f["frames"])]
    expected = [(g.attrs["time"], {k: g[k][()] for k in g if k not in ("position", "tool_state")})
                for g in groups]
    first_position = groups[0]["position"][()]
gc.check(len(expected) == 5, f"the tiny run should dump 5 frames, the file has {len(expected)}")

with meshio.xdmf.TimeSeriesReader(str(dump.with_suffix(".xdmf"))) as reader:
    points, cells = reader.read_points_cells()
    n = len(first_position)
    gc.check(np.array_equal(points, first_position), "points differ from frame 0's positions")
    gc.check(len(cells) == 1 and cells[0].type == "vertex",
             f"expected one block of vertex cells, got {cells}")
    gc.check(np.array_equal(np.ravel(cells[0].data), np.arange(n)),
             "the vertex cells are not 0..n-1")
    gc.check(reader.num_steps == len(expected), f"meshio sees {reader.num_steps} time steps")
    for k, (time, fields) in enumerate(expected):
        t, point_data, _ = reader.read_data(k)
        gc.check(t == time, f"step {k}: time {t}, the dump says {time}")
        gc.check(set(point_data) == set(fields),
                 f"step {k}: fields {sorted(point_data)}, the dump has {sorted(fields)}")
        for name, values in fields.items():
            gc.check(np.array_equal(point_data[name], values), f"step {k}: {name} differs")
print(f"meshio read {len(expected)} frames of {n} particles with fields {sorted(expected[0][1])}")
