#!/usr/bin/python3
"""The resolved scenario stored in a dump is YAML that PyYAML (Debian's python3-yaml, YAML 1.1)
reads with every number a number, and what PyYAML writes back runs to the same scenario."""
import glasssim_client as gc

ctx = gc.Context()
h5py = gc.import_or_fail("h5py", "python3-h5py")
yaml = gc.import_or_fail("yaml", "python3-yaml")


def stored_scenario(dump):
    with h5py.File(dump, "r") as f:
        return yaml.safe_load(f.attrs["scenario"])


def strings_that_are_numbers(node, path=""):
    if isinstance(node, dict):
        for key, value in node.items():
            yield from strings_that_are_numbers(value, f"{path}.{key}" if path else key)
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from strings_that_are_numbers(value, f"{path}[{i}]")
    elif isinstance(node, str):
        try:
            float(node)
            yield f"{path}: {node!r}"
        except ValueError:
            pass


first = stored_scenario(ctx.run())
numbers_as_text = list(strings_that_are_numbers(first))
gc.check(not numbers_as_text, "PyYAML reads these numbers as strings: " + ", ".join(numbers_as_text))
gc.check(isinstance(first["solver"]["dt"], float), f"solver.dt is {first['solver']['dt']!r}")

again = ctx.scratch / "again.yaml"
again.write_text(yaml.safe_dump(first))
ctx.tiny = again
second = stored_scenario(ctx.run())
gc.check(first == second, "the scenario PyYAML wrote back resolved to another scenario")
print(f"PyYAML round trip of the stored scenario: {len(yaml.safe_dump(first))} bytes, dt = "
      f"{first['solver']['dt']!r}")
