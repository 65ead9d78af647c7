"""What the client tests share: running glasssim on the tiny scene and failing with a reason."""
import os
import pathlib
import shutil
import subprocess
import sys


class Context:
    def __init__(self):
        if len(sys.argv) != 4:
            sys.exit(f"usage: {sys.argv[0]} GLASSSIM SOURCE_DIR SCRATCH_DIR")
        self.glasssim = sys.argv[1]
        self.source = pathlib.Path(sys.argv[2])
        self.scratch = pathlib.Path(sys.argv[3])
        shutil.rmtree(self.scratch, ignore_errors=True)
        self.scratch.mkdir(parents=True)
        self.tiny = self.source / "tests" / "app" / "tiny.yaml"

    def command(self, *args):
        return [self.glasssim, "run", str(self.tiny), "--quiet", "--backend", "cpu",
                "--out", str(self.scratch), *args]

    def run(self, *args):
        """Runs the tiny scene to the end; returns the dump path."""
        done = subprocess.run(self.command(*args), stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True,
                              env=dict(os.environ, OMP_NUM_THREADS="1"))
        if done.returncode != 0:
            fail(f"glasssim run exited {done.returncode}:\n{done.stdout}")
        return self.scratch / "tiny.h5"


def fail(message):
    print("FAIL:", message, file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def import_or_fail(module, package):
    try:
        return __import__(module)
    except ImportError:
        fail(f"python module {module} missing: install Debian's {package} (tools/install-deps)")
