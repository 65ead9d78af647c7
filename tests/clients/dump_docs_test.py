#!/usr/bin/python3
"""docs/dump-format.md lists what a dump holds: its Layout block names exactly the root
attributes, frame attributes and frame datasets of real dumps with every physics module on."""
import re

import glasssim_client as gc

ctx = gc.Context()
h5py = gc.import_or_fail("h5py", "python3-h5py")


def documented_layout(markdown):
    """(root attributes, root groups, frame attributes, frame datasets) of the Layout block."""
    block = markdown.split("## Layout", 1)[1].split("```", 2)[1]
    root_attrs, root_groups, frame_attrs, frame_sets = set(), set(), set(), set()
    section = None
    for line in block.splitlines():
        m = re.match(r"^( *)(\S+)", line)
        if not m:
            continue
        indent, word = len(m.group(1)), m.group(2)
        if indent == 2 and word.startswith("@"):
            root_attrs.add(word[1:])
        elif indent == 2 and word.startswith("/"):
            root_groups.add(word[1:])
            section = word[1:]
        elif indent == 4 and section == "frames":
            section = "frame" if word == "/000000" else "other"
        elif indent == 6 and section == "frame":
            (frame_attrs if word.startswith("@") else frame_sets).add(word.lstrip("@"))
    return root_attrs, root_groups, frame_attrs, frame_sets


doc = documented_layout((ctx.source / "docs" / "dump-format.md").read_text())
# Each surface tension model writes its own field (color, normal): the union of both dumps.
real = (set(), set(), set(), set())
for model in ("morris2000", "akinci2013"):
    dump = ctx.run("--set", "physics.heat.enabled=true", "--set", "physics.viscosity.enabled=true",
                   "--set", "physics.surface_tension.enabled=true",
                   "--set", f"physics.surface_tension.model={model}")
    with h5py.File(dump, "r") as f:
        frame = f["frames"]["000000"]
        for got, more in zip(real, (set(f.attrs), set(f), set(frame.attrs), set(frame))):
            got |= more
names = ("root attributes", "root groups", "frame attributes", "frame datasets")
for name, documented, written in zip(names, doc, real):
    gc.check(documented == written,
             f"{name}: documented only {sorted(documented - written)}, "
             f"written only {sorted(written - documented)}")
    print(f"{name}: {sorted(written)}")
