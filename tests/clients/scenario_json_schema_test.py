#!/usr/bin/python3
"""docs/scenario.schema.json, as an editor's YAML language server uses it (YAML 1.2, Debian's
python3-jsonschema): a valid draft-07 schema whose defaults satisfy their own keys, which names
every key of docs/scenario.md, accepts every shipped scene that `glasssim validate` accepts, and
rejects, as validate does, scenes with one flaw each (unknown key, wrong type, out of range, bad
choice, a key of the other tool kind, a missing required key)."""
import copy
import re
import subprocess

import glasssim_client as gc

ctx = gc.Context()
yaml = gc.import_or_fail("yaml", "python3-yaml")
jsonschema = gc.import_or_fail("jsonschema", "python3-jsonschema")
import json  # noqa: E402


class Yaml12Loader(yaml.SafeLoader):
    """YAML 1.2 core schema, as yaml-language-server and glasssim read scalars: `off` and `yes`
    are strings, `2e-5` is a number (PyYAML's YAML 1.1 reads them as a bool and a string)."""


Yaml12Loader.yaml_implicit_resolvers = {}
for tag, pattern, first in [
        ("bool", r"^(?:true|True|TRUE|false|False|FALSE)$", "tTfF"),
        ("int", r"^[-+]?[0-9]+$", "-+0123456789"),
        ("float", r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                  r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", "-+0123456789."),
        ("null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""])]:
    Yaml12Loader.add_implicit_resolver(f"tag:yaml.org,2002:{tag}", re.compile(pattern), list(first))
Yaml12Loader.add_constructor("tag:yaml.org,2002:int",
                             lambda loader, node: int(loader.construct_scalar(node), 10))


def load(path):
    with open(path) as f:
        return yaml.load(f, Loader=Yaml12Loader)


schema = json.loads((ctx.source / "docs" / "scenario.schema.json").read_text())
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)


def schema_errors(scene):
    return [f"{'.'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}"
            for e in validator.iter_errors(scene)]


def validate_exit(path):
    done = subprocess.run([ctx.glasssim, "validate", str(path)], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    return done.returncode, done.stdout


# Every default satisfies the schema of its own key.
def check_defaults(node, path):
    if isinstance(node, dict):
        if "default" in node:
            own = {k: v for k, v in node.items() if k != "default"}
            errors = list(jsonschema.Draft7Validator(own).iter_errors(node["default"]))
            gc.check(not errors, f"{path}: default {node['default']!r} fails its own schema: "
                     + "; ".join(e.message for e in errors))
        for key, value in node.items():
            check_defaults(value, f"{path}/{key}")
    elif isinstance(node, list):
        for i, value in enumerate(node):
            check_defaults(value, f"{path}/{i}")


check_defaults(schema, "")

# Every key of docs/scenario.md's top-level tables is a property of the schema.
markdown = (ctx.source / "docs" / "scenario.md").read_text().split("## List entries")[0]
documented = re.findall(r"^\| `([a-z0-9_.]+)` \|", markdown, re.M)
gc.check(len(documented) > 50, f"only {len(documented)} keys found in docs/scenario.md")
for key in documented:
    node = schema
    for part in key.split("."):
        node = node.get("properties", {}).get(part)
        gc.check(node is not None, f"docs/scenario.md key {key} is not in the JSON Schema")

# Every scene under scenarios/ is valid, and every one of those and of tests/ that validate
# accepts, the schema accepts. scenarios/sweeps/ holds sweep files (docs/sweep.md), not scenes.
shipped = sorted(p for p in (ctx.source / "scenarios").rglob("*.yaml")
                 if p.parent != ctx.source / "scenarios" / "sweeps")
gc.check(len(shipped) >= 5, f"only {len(shipped)} scenes under scenarios/")
accepted = 0
for path in shipped + sorted((ctx.source / "tests").rglob("*.yaml")):
    code, output = validate_exit(path)
    gc.check(code == 0 or path not in shipped, f"{path}: validate exited {code}:\n{output}")
    if code != 0:
        continue
    errors = schema_errors(load(path))
    gc.check(not errors, f"{path}: validate accepts it, the JSON Schema does not: {errors}")
    accepted += 1


def tool(scene, kind):
    return next(t for t in scene["tools"] if t.get("kind") == kind)


def set_key(scene, dotted, value):
    node = scene
    *parents, last = dotted.split(".")
    for part in parents:
        node = node.setdefault(part, {})
    node[last] = value


def bodies(scene, entries):
    scene.pop("body")
    scene["bodies"] = entries


# Scenes with one flaw each, made from tests/app/tiny.yaml.
flaws = {
    "unknown top-level key": lambda s: s.update(bdy={"spacing": 1e-3}),
    "unknown nested key": lambda s: set_key(s, "body.holder.lyers", 2),
    "unknown key in a list entry": lambda s: s["tools"][0]["keyframes"][0].update(grp=True),
    "burner key on tweezers": lambda s: tool(s, "tweezers").update(temperature=1500),
    "tweezers keyframe key on a burner": lambda s: tool(s, "burner")["keyframes"][0].update(
        grip=True),
    "text for a number": lambda s: set_key(s, "body.spacing", "thin"),
    "fraction for an integer": lambda s: set_key(s, "solver.steps", 2.5),
    "number for a bool": lambda s: set_key(s, "physics.gravity.enabled", 1),
    "number for a section": lambda s: s.update(physics=3),
    "two numbers for a vector": lambda s: set_key(s, "body.center", [0, 0]),
    "above the maximum": lambda s: set_key(s, "body.spacing", 0.5),
    "at an open minimum": lambda s: set_key(s, "body.spacing", 0),
    "below the minimum": lambda s: set_key(s, "body.temperature", -300),
    "vector component out of range": lambda s: set_key(s, "light.color", [1, 1, 200]),
    "bad choice": lambda s: set_key(s, "solver.backend", "gpu"),
    "bad tool kind": lambda s: s["tools"][0].update(kind="laser"),
    "bad preset": lambda s: set_key(s, "material.preset", "flint"),
    "missing required keyframes": lambda s: tool(s, "tweezers").pop("keyframes"),
    "missing required position": lambda s: tool(s, "burner")["keyframes"][0].pop("position"),
    "empty camera path": lambda s: set_key(s, "camera.keyframes", []),
    "heat pass without from": lambda s: s.update(heat_passes=[{"to": [0, 0, 0.01]}]),
    "bad body shape": lambda s: set_key(s, "body.shape", "torus"),
    "bad wall condition": lambda s: set_key(s, "physics.walls.floor.condition", "sticky"),
    "negative friction": lambda s: set_key(s, "physics.walls.sides.coefficient", -0.1),
    "empty bodies list": lambda s: bodies(s, []),
    "unknown key in a body entry": lambda s: bodies(
        s, [{"shape": "sphere", "radius": 3e-3, "center": [0, 0, 0.01], "colour": "red"}]),
}

tiny = load(ctx.tiny)
gc.check(not schema_errors(tiny), f"tiny.yaml: {schema_errors(tiny)}")
for name, spoil in flaws.items():
    scene = copy.deepcopy(tiny)
    spoil(scene)
    path = ctx.scratch / (re.sub(r"\W+", "-", name) + ".yaml")
    path.write_text(yaml.safe_dump(scene))
    code, output = validate_exit(path)
    gc.check(code == 2, f"{name}: validate exited {code}, not 2:\n{output}")
    gc.check(schema_errors(scene), f"{name}: the JSON Schema accepts it; validate says:\n{output}")
print(f"{accepted} shipped scenes accepted, {len(flaws)} flawed scenes rejected by both")
