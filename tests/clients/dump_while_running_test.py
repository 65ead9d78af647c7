#!/usr/bin/python3
"""A dump opens while a run writes it: h5py (Debian's python3-h5py, default file locking) and
meshio read it from this second process mid-run, and a reader holding the file open does not stop
the run from adding frames."""
import os
import re
import subprocess
import time

import glasssim_client as gc

ctx = gc.Context()
h5py = gc.import_or_fail("h5py", "python3-h5py")
meshio = gc.import_or_fail("meshio", "python3-meshio")

dump = ctx.scratch / "tiny.h5"
sidecar = dump.with_suffix(".xdmf")
log = ctx.scratch / "run.log"
run = subprocess.Popen(ctx.command("--steps", "100000000", "--set", "outputs.dump_every=20",
                                   "--set", "outputs.frame_every=0"),
                       stdout=log.open("w"), stderr=subprocess.STDOUT,
                       env=dict(os.environ, OMP_NUM_THREADS="1"))


def sidecar_frames():
    try:
        return len(re.findall(r'GridType="Uniform"', sidecar.read_text()))
    except FileNotFoundError:
        return 0


def wait_for_frames(count):
    deadline = time.monotonic() + 120
    while sidecar_frames() < count:
        if run.poll() is not None:
            gc.fail(f"the run ended early:\n{log.read_text()}")
        gc.check(time.monotonic() < deadline, f"no {count} frames after 120 s")
        time.sleep(0.05)


def mid_run(read):
    """Runs read() as a reader does mid-run: without SWMR a frame being flushed can make an open or
    a read fail (docs/dump-format.md, "Reading during a run"); such a reader tries again, and so
    does this test, a bounded number of times."""
    for _ in range(50):
        try:
            return read()
        except (OSError, KeyError) as e:
            last = e
            time.sleep(0.05)
    gc.fail(f"the running dump could not be read in 50 tries: {last}")


def open_complete_frames():
    f = h5py.File(dump, "r")
    try:
        return f, [k for k in sorted(f["frames"]) if f["frames"][k].attrs.get("complete") == 1]
    except (OSError, KeyError):
        f.close()
        raise


def meshio_last_step():
    with meshio.xdmf.TimeSeriesReader(str(sidecar)) as reader:
        points, _ = reader.read_points_cells()
        _, point_data, _ = reader.read_data(reader.num_steps - 1)
        return points, point_data


try:
    wait_for_frames(2)
    f, frames = mid_run(open_complete_frames)
    with f:
        gc.check(len(frames) >= 2, f"h5py sees {len(frames)} complete frames")
        n = f["frames"][frames[0]].attrs["count"]
        gc.check(f["frames"][frames[0]]["position"].shape == (n, 3), "frame 0 position shape")
        held = sidecar_frames()
        wait_for_frames(held + 3)  # the run goes on while this reader holds the file open
        gc.check(f["frames"][frames[0]]["temperature"][()].min() > 0, "frame 0 temperature")
    points, point_data = mid_run(meshio_last_step)
    gc.check(len(points) == n and "temperature" in point_data, "meshio read of a running dump")
    gc.check(run.poll() is None, "the run finished before the reads: nothing was shown mid-run")
    print(f"read {held} frames mid-run (h5py and meshio); the run went on to {sidecar_frames()}")
finally:
    run.terminate()
    run.wait(timeout=60)
