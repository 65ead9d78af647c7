#!/usr/bin/python3
"""SIGINT and SIGTERM end a run cleanly: exit 128 + signal, report.json with status
"interrupted", a dump whose frames are all complete (h5py), and a --resume from it that ends in
the state of an uninterrupted run, bit for bit (CPU)."""
import json
import os
import re
import signal
import subprocess
import time

import glasssim_client as gc

ctx = gc.Context()
h5py = gc.import_or_fail("h5py", "python3-h5py")
np = gc.import_or_fail("numpy", "python3-numpy")
ENV = dict(os.environ, OMP_NUM_THREADS="1")
SETTINGS = ["--set", "outputs.dump_every=50", "--set", "outputs.frame_every=0"]


def command(out, *args):
    return [ctx.glasssim, "run", str(ctx.tiny), "--quiet", "--backend", "cpu", "--out", str(out),
            *SETTINGS, *args]


def interrupted_run(out, signum):
    """Starts an endless run, signals it once it has dumped two frames; returns the dump."""
    sidecar = out / "tiny.xdmf"
    run = subprocess.Popen(command(out, "--steps", "100000000"), env=ENV,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 120
    while not sidecar.exists() or sidecar.read_text().count('GridType="Uniform"') < 2:
        gc.check(run.poll() is None, "the run ended before it was signalled")
        gc.check(time.monotonic() < deadline, "no two dump frames after 120 s")
        time.sleep(0.02)
    run.send_signal(signum)
    output = run.communicate(timeout=120)[0]
    gc.check(run.returncode == 128 + signum,
             f"exit {run.returncode} after signal {signum}, expected {128 + signum}:\n{output}")
    report = json.loads((out / "report.json").read_text())
    gc.check(report["status"] == "interrupted", f"report status {report['status']!r}")
    gc.check(re.search(r"interrupted by SIG(INT|TERM) at step \d+", " ".join(report["warnings"])),
             f"report warnings {report['warnings']}")
    return out / "tiny.h5"


def frames_of(dump):
    with h5py.File(dump, "r") as f:
        groups = [f["frames"][k] for k in sorted(f["frames"])]
        gc.check(all(g.attrs["complete"] == 1 for g in groups), "an incomplete frame was left")
        gc.check(f.attrs["frame_count"] == len(groups), "frame_count disagrees with the frames")
        steps = [int(g.attrs["step"]) for g in groups]
        last = {k: groups[-1][k][()] for k in ("position", "velocity", "temperature")}
    gc.check(steps == sorted(set(steps)), f"frame steps not increasing: {steps}")
    return steps, last


sigterm_dump = interrupted_run(ctx.scratch / "term", signal.SIGTERM)
frames_of(sigterm_dump)

dump = interrupted_run(ctx.scratch / "int", signal.SIGINT)
steps, _ = frames_of(dump)
stopped = steps[-1]
end = stopped + 30
resumed = subprocess.run(command(ctx.scratch / "int", "--steps", str(end), "--resume", str(dump)),
                         env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
gc.check(resumed.returncode == 0, f"--resume exited {resumed.returncode}:\n{resumed.stdout}")
steps_after, resumed_state = frames_of(dump)
gc.check(steps_after[:len(steps)] == steps and steps_after[-1] == end,
         f"frames after the resume: {steps_after}")

whole = subprocess.run(command(ctx.scratch / "whole", "--steps", str(end)), env=ENV,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
gc.check(whole.returncode == 0, f"the uninterrupted run exited {whole.returncode}")
_, whole_state = frames_of(ctx.scratch / "whole" / "tiny.h5")
for name in whole_state:
    gc.check(np.array_equal(resumed_state[name], whole_state[name]),
             f"{name} at step {end}: the interrupted and resumed run differs from the whole run")
print(f"interrupted at step {stopped} (SIGINT), resumed to step {end}: bit-identical to a whole run")
