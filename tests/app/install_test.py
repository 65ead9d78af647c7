#!/usr/bin/python3
"""`cmake --install` into a scratch DESTDIR with a prefix of its own: the binary runs, every man page
(one per subcommand) renders through man(1) without a groff warning and documents what --help
lists, the JSON Schema is installed, and the installed bash completion, sourced into bash and
called as bash calls it (COMP_WORDS, COMP_CWORD), completes subcommands, exactly the options of
each --help, choices, scenario keys and files by kind.
Usage: install_test.py CMAKE BUILD_DIR SOURCE_DIR SCRATCH_DIR"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

if len(sys.argv) != 5:
    sys.exit(__doc__)
cmake, build, source, scratch = sys.argv[1], *map(pathlib.Path, sys.argv[2:])
shutil.rmtree(scratch, ignore_errors=True)
scratch.mkdir(parents=True)
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def run(*command, **kwargs):
    return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          **kwargs)


destdir, prefix = scratch / "root", "/opt/glasssim-test"
done = run(cmake, "--install", str(build), "--prefix", prefix,
           env=dict(os.environ, DESTDIR=str(destdir)))
if done.returncode != 0:
    sys.exit(f"FAIL: cmake --install exited {done.returncode}:\n{done.stdout}{done.stderr}")
root = destdir / prefix.lstrip("/")

glasssim = root / "bin" / "glasssim"
version = run(str(glasssim), "--version")
check(version.returncode == 0 and version.stdout.startswith("glasssim "),
      f"installed glasssim --version: {version.returncode} {version.stdout!r}")
main_help = run(str(glasssim), "--help").stdout
subcommands = re.findall(r"^  ([a-z]+) ", main_help.split("Subcommands:")[1], re.M)
check(len(subcommands) >= 7, f"subcommands in --help: {subcommands}")


def options_of(help_text):
    """Option names of a --help: the first column of its Options: block ("-h,--help")."""
    block = help_text.split("\nOptions:\n")[1].split("\n\n")[0]
    return {name for first in re.findall(r"^  (-\S+)", block, re.M) for name in first.split(",")}


# Man pages: glasssim.1 names every subcommand's page, each page every option of its --help.
man_dir = root / "share" / "man" / "man1"
for page, help_text in [("glasssim", main_help)] + [
        (f"glasssim-{sub}", run(str(glasssim), sub, "--help").stdout) for sub in subcommands]:
    path = man_dir / f"{page}.1"
    if not check(path.is_file(), f"{path} not installed"):
        continue
    shown = run("man", "--warnings", "--nh", "--nj", "-l", str(path),
                env=dict(os.environ, MANWIDTH="200", MANPAGER="cat", PAGER="cat", LC_ALL="C.UTF-8"))
    check(shown.returncode == 0 and not shown.stderr.strip(),
          f"man -l {page}.1: exit {shown.returncode}, stderr {shown.stderr!r}")
    text = shown.stdout
    check(page.upper() + "(1)" in text, f"{page}.1 has no {page.upper()}(1) title")
    for option in options_of(help_text):
        check(re.search(re.escape(option) + r"\b", text), f"{page}.1 does not document {option}")
    for sub in subcommands:
        if page == "glasssim":
            check(re.search(rf"^\s+{sub}\b", text, re.M), f"glasssim.1 does not list {sub}")
        if page != f"glasssim-{sub}":
            check(f"glasssim-{sub}(1)" in re.sub(r"\s+", "", text),
                  f"{page}.1 does not refer to glasssim-{sub}(1)")
    check("GLASSSIM_GL" in text, f"{page}.1 does not list GLASSSIM_GL")

schema = root / "share" / "glasssim" / "scenario.schema.json"
check(schema.is_file() and schema.read_bytes() == (source / "docs/scenario.schema.json").read_bytes(),
      f"{schema} missing or not docs/scenario.schema.json")

# Bash completion, as bash calls it: COMP_WORDS split at '=' as COMP_WORDBREAKS does.
completion = root / "share" / "bash-completion" / "completions" / "glasssim"
check(completion.is_file(), f"{completion} not installed")
files = scratch / "files"
(files / "scenes").mkdir(parents=True)
for name in ["a.yaml", "b.h5", "c.csv", "notes.txt"]:
    (files / name).write_text("")


def complete(*words):
    """COMPREPLY of _glasssim with the cursor at the end of the last word."""
    script = ('source "$1"; shift; COMP_CWORD=$(($# - 1)); COMP_WORDS=("$@"); _glasssim; '
              'printf "%s\\n" "${COMPREPLY[@]}"')
    done = run("bash", "--norc", "--noprofile", "-c", script, "bash", str(completion), *words,
               cwd=files)
    check(done.returncode == 0 and not done.stderr, f"{words}: {done.returncode} {done.stderr}")
    return set(filter(None, done.stdout.split("\n")))


cases = [
    (["glasssim", "r"], {"replay", "render", "run"}),
    (["glasssim", ""], set(subcommands)),
    (["glasssim", "-"], options_of(main_help)),
    (["glasssim", "run", "--backend", ""], {"auto", "cpu", "cuda"}),
    (["glasssim", "run", "--backend", "=", ""], {"auto", "cpu", "cuda"}),
    (["glasssim", "run", "--backend", "=", "c"], {"cpu", "cuda"}),
    (["glasssim", "run", "--backend=c"], {"cpu", "cuda"}),
    (["glasssim", "replay", "c.csv", "--gl", ""], {"auto", "egl", "osmesa"}),
    (["glasssim", "live", "--device", ""], {"simulated", "usb"}),
    (["glasssim", "bench", "--backend", "c"], {"cpu", "cuda"}),
    (["glasssim", "run", ""], {"a.yaml", "scenes"}),
    (["glasssim", "run", "--backend", "cpu", ""], {"a.yaml", "scenes"}),
    (["glasssim", "run", "--backend", "=", "cpu", "--quiet", ""], {"a.yaml", "scenes"}),
    (["glasssim", "run", "--set", "solver.steps=3", "a.yaml", "--gl"], {"--gl"}),
    (["glasssim", "validate", "a"], {"a.yaml"}),
    (["glasssim", "render", ""], {"b.h5", "scenes"}),
    (["glasssim", "replay", ""], {"c.csv", "scenes"}),
    (["glasssim", "run", "a.yaml", "--resume", ""], {"b.h5", "scenes"}),
    (["glasssim", "run", "a.yaml", "--out", ""], {"scenes"}),
    (["glasssim", "live", "--scenario", ""], {"a.yaml", "scenes"}),
    (["glasssim", "live", "--firmware", "n"], {"notes.txt"}),
    (["glasssim", "run", "a.yaml", "--set", "body.spac"], {"body.spacing="}),
    (["glasssim", "run", "a.yaml", "--set", "body.spacing", "=", ""], set()),
    (["glasssim", "run", "a.yaml", "--steps", ""], set()),
    (["glasssim", "bench", "--particles", ""], set()),
] + [(["glasssim", sub, "-"], options_of(run(str(glasssim), sub, "--help").stdout))
     for sub in subcommands] + [
    (["glasssim", "run", "a.yaml", ""], options_of(run(str(glasssim), "run", "--help").stdout))]
for words, expected in cases:
    got = complete(*words)
    check(got == expected, f"complete {' '.join(words)!r}<TAB>: {sorted(got)}, not {sorted(expected)}")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures), file=sys.stderr)
    sys.exit(1)
print(f"installed under {root}: {len(subcommands) + 1} man pages, {len(cases)} completions checked")
