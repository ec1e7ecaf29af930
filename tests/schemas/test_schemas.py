# SPDX-License-Identifier: BSD-3-Clause
"""The JSON Schemas in schemas/ against the files they describe (docs/formats.md sections 1, 2 and 4).

Scenarios: every shipped one validates; every file in tests/data/bad/ is refused, either by the YAML reader
below or by the schema at the key it is about, except those listed in PASS_THE_SCHEMA, whose fault no schema
can express (they must pass, so that the list stays true). Plans: the golden plans, the plan-reader fuzz
corpus's accepted plans and plans that `$TWINMCS_CLI plan` and `bench` write validate; broken copies of a
golden plan do not (and allowed changes keep it valid).

Run by ctest as test_schemas (tests/schemas/CMakeLists.txt), from the repository's root.
"""
import json
import math
import os
import pathlib
import re
import subprocess

import jsonschema
import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCHEMAS = ROOT / "schemas"
BAD = ROOT / "tests" / "data" / "bad"
GOLDEN = ROOT / "tests" / "data" / "golden"
FUZZ = ROOT / "tests" / "data" / "fuzz-regressions"


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML with YAML 1.2's core schema (null, true/false, numbers), and unique keys.

    PyYAML's default is YAML 1.1, which reads 1e19 as a string (the twinmcs loader, like YAML 1.2, reads a
    number), 010 as 8 and `yes` as true. Keys must be unique, as YAML requires; PyYAML would keep the last
    value silently.
    """

    yaml_implicit_resolvers = {}

    def construct_mapping(self, node, deep=False):
        mapping = super().construct_mapping(node, deep=deep)
        if len(mapping) != len(node.value):
            raise yaml.constructor.ConstructorError(None, None, "duplicate key in a mapping", node.start_mark)
        return mapping


def _resolver(tag, pattern, first):
    Yaml12Loader.add_implicit_resolver(tag, re.compile(r"(?:" + pattern + r")\Z"), list(first))


_resolver("tag:yaml.org,2002:null", r"~|null|Null|NULL", "~nN")
Yaml12Loader.add_implicit_resolver("tag:yaml.org,2002:null", re.compile(r"\Z"), [""])
_resolver("tag:yaml.org,2002:bool", r"true|True|TRUE|false|False|FALSE", "tTfF")
_resolver("tag:yaml.org,2002:int", r"[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+", "-+0123456789")
_resolver("tag:yaml.org,2002:float",
          r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN)",
          "-+.0123456789")


def _construct_int(loader, node):
    text = loader.construct_scalar(node)
    if text.startswith("0o"):
        return int(text[2:], 8)
    if text.startswith("0x"):
        return int(text[2:], 16)
    return int(text, 10)


def _construct_float(loader, node):
    text = loader.construct_scalar(node).lower()
    if text.endswith(".inf"):
        return -math.inf if text.startswith("-") else math.inf
    if text == ".nan":
        return math.nan
    return float(text)


Yaml12Loader.add_constructor("tag:yaml.org,2002:int", _construct_int)
Yaml12Loader.add_constructor("tag:yaml.org,2002:float", _construct_float)


def load_yaml(path):
    with open(path, "rb") as f:
        return yaml.load(f, Loader=Yaml12Loader)


def _refuse_duplicates(pairs):
    keys = [k for k, _ in pairs]
    if len(set(keys)) != len(keys):
        raise ValueError("duplicate key in an object")
    return dict(pairs)


def _refuse_constant(name):
    raise ValueError("not JSON: " + name)


def load_json(path):
    """Strict JSON, as the plan reader reads it: no NaN or Infinity, no duplicate keys."""
    with open(path, encoding="utf-8") as f:
        return json.load(f, object_pairs_hook=_refuse_duplicates, parse_constant=_refuse_constant)


def validator(name):
    with open(SCHEMAS / name, encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


SCENARIO = validator("scenario.schema.json")
PLAN = validator("plan.schema.json")
BENCH = validator("bench.schema.json")


def where(error):
    return "/".join(map(str, error.absolute_path))


def problems(schema, instance):
    return [f"{where(e) or '(top)'}: {e.message}" for e in schema.iter_errors(instance)]


def relative(paths):
    return sorted(str(p.relative_to(ROOT)) for p in paths)


# --- Scenarios -------------------------------------------------------------------------------------------

VALID_SCENARIOS = relative(
    list((ROOT / "scenarios").rglob("*.yaml"))
    + list((ROOT / "tests" / "data").glob("*.yaml"))
    + list((FUZZ / "fuzz_scenario_loader").glob("accepted-*.yaml")))


def test_the_shipped_scenarios_are_found():
    # scenarios/ (13 top-level, 18 in worlds/) and the four planner fixtures in tests/data/, at least.
    assert len(VALID_SCENARIOS) >= 35, VALID_SCENARIOS


@pytest.mark.parametrize("path", VALID_SCENARIOS)
def test_shipped_scenario_validates(path):
    assert problems(SCENARIO, load_yaml(ROOT / path)) == []


# Every file in tests/data/bad/ (all scenario files; no plan file is there) is in exactly one of the three
# tables below, so that a new fixture has to be classified.

# Refused by the YAML reader before any schema: not YAML, or not JSON's data (a mapping key that is not a
# string, a key twice, more than one document).
NOT_YAML_DATA = {
    "complex-key.yaml", "control-character.yaml", "duplicate-key.yaml", "latin1.yaml", "multi-document.yaml",
    "not-yaml.yaml", "nul-bytes.yaml", "tab-indent.yaml",
}

# Refused by the scenario schema, with an error at this path (the key the fixture is about). Two are refused
# for lack of the required keys only: utf16.yaml (PyYAML reads UTF-16, the twinmcs loader refuses it) and
# the empty documents.
SCHEMA_REFUSES = {
    "bad-pair-name.yaml": "pairs/1/name",
    "bad-scenario-name.yaml": "name",
    "bounds-three-numbers.yaml": "world/bounds",
    "comments-only.yaml": "",
    "cyclic-alias.yaml": "obstacles/0",
    "empty-pairs.yaml": "pairs",
    "empty.yaml": "",
    "huge-number.yaml": "obstacles/1/angle",
    "inf-bounds.yaml": "world/bounds/2",
    "json-quoted-number.json": "robot/radius",
    "missing-bounds.yaml": "world",
    "missing-circle-center.yaml": "obstacles/3",
    "missing-motion-cycle.yaml": "obstacles/4/motion",
    "missing-name.yaml": "",
    "missing-obstacle-type.yaml": "obstacles/0",
    "missing-pair-goal.yaml": "pairs/0",
    "missing-pair-name.yaml": "pairs/1",
    "missing-pairs.yaml": "",
    "missing-robot-radius.yaml": "robot",
    "missing-start-j.yaml": "pairs/0/start",
    "missing-stick-length.yaml": "stick",
    "missing-stick-width.yaml": "stick",
    "missing-world.yaml": "",
    "motion-one-point.yaml": "obstacles/4/motion/points",
    "name-not-string.yaml": "name",
    "nan-radius.yaml": "obstacles/0/radius",
    "negative-max-speed.yaml": "robot/max_speed",
    "negative-obstacle-radius.yaml": "obstacles/3/radius",
    "negative-stick-width.yaml": "stick/width",
    "null-document.yaml": "",
    "number-null.yaml": "robot/radius",
    "number-quoted.yaml": "obstacles/0/radius",
    "obstacles-not-sequence.yaml": "obstacles",
    "pairs-not-sequence.yaml": "pairs",
    "point-as-string.yaml": "obstacles/0/center",
    "point-not-number.yaml": "obstacles/0/center/1",
    "point-three-numbers.yaml": "pairs/1/start/i",
    "polygon-closed.yaml": "obstacles/2/points",
    "polygon-repeated-vertex.yaml": "obstacles/2/points",
    "polygon-two-points.yaml": "obstacles/2/points",
    "polygon-with-center.yaml": "obstacles/2",
    "robot-not-mapping.yaml": "robot",
    "top-level-scalar.yaml": "",
    "top-level-sequence.yaml": "",
    "unknown-cycle.yaml": "obstacles/4/motion/cycle",
    "unknown-motion-key.yaml": "obstacles/3/motion",
    "unknown-motion-type.yaml": "obstacles/3/motion/type",
    "unknown-obstacle-key.yaml": "obstacles/1",
    "unknown-obstacle-type.yaml": "obstacles/2/type",
    "unknown-pair-key.yaml": "pairs/1",
    "unknown-placement-key.yaml": "pairs/1/start",
    "unknown-robot-key.yaml": "robot",
    "unknown-top-key.yaml": "",
    "unknown-world-key.yaml": "world",
    "utf16.yaml": "",
    "zero-goal-tolerance.yaml": "goal_tolerance",
    "zero-motion-speed.yaml": "obstacles/4/motion/speed",
    "zero-rectangle-size.yaml": "obstacles/1/size/1",
    "zero-robot-radius.yaml": "robot/radius",
    "zero-stick-length.yaml": "stick/length",
    "zero-stick-tolerance.yaml": "stick/tolerance",
}

# Refused by the loader for a reason no JSON Schema can express: they pass the schema (asserted, so that the
# list stays true).
PASS_THE_SCHEMA = {
    "bounds-xmin-ge-xmax.yaml": "compares two numbers of one array (xmin < xmax)",
    "bounds-ymin-ge-ymax.yaml": "compares two numbers of one array (ymin < ymax)",
    "duplicate-pair-names.yaml": "uniqueness of one key across the items of an array",
    "goal-not-stick-length.yaml": "geometry: the distance between two points against stick.length",
    "start-not-stick-length.yaml": "geometry: the distance between two points against stick.length",
    "tolerance-too-large.yaml": "compares two keys (stick.tolerance < stick.length)",
    "polygon-collinear.yaml": "geometry: overlapping edges",
    "polygon-self-crossing.yaml": "geometry: crossing edges",
    "polygon-waypoints-mismatch.yaml": "equality of two keys (motion.points[0] and points[0])",
    "waypoints-center-mismatch.yaml": "equality of two keys (motion.points[0] and center)",
    "number-hex.yaml": "spelling: 0x14 is the integer 20 in YAML 1.2, and the schema sees the value",
}

BAD_FILES = sorted(p.name for p in BAD.iterdir())


def test_every_bad_fixture_is_classified_once():
    tables = [NOT_YAML_DATA, set(SCHEMA_REFUSES), set(PASS_THE_SCHEMA)]
    assert sorted(name for table in tables for name in table) == BAD_FILES


@pytest.mark.parametrize("name", BAD_FILES)
def test_bad_fixture(name):
    try:
        data = load_yaml(BAD / name)
    except yaml.YAMLError as e:
        assert name in NOT_YAML_DATA, f"the YAML reader refuses {name}: {e}"
        return
    assert name not in NOT_YAML_DATA, f"{name} reads as YAML data: {data!r}"
    errors = list(SCENARIO.iter_errors(data))
    found = [f"{where(e) or '(top)'}: {e.message}" for e in errors]
    if name in PASS_THE_SCHEMA:
        assert found == [], f"{name} was listed as passing the schema ({PASS_THE_SCHEMA[name]})"
    else:
        assert SCHEMA_REFUSES.get(name) in {where(e) for e in errors}, found


# --- Plans -----------------------------------------------------------------------------------------------

FILE_PLANS = relative(list(GOLDEN.glob("*.json")) + list((FUZZ / "fuzz_plan_reader").glob("accepted-*.json")))


def test_the_golden_plans_are_found():
    assert len(list(GOLDEN.glob("*.json"))) >= 2


@pytest.mark.parametrize("path", FILE_PLANS)
def test_shipped_plan_validates(path):
    assert problems(PLAN, load_json(ROOT / path)) == []


def _small_golden():
    """A golden plan with its pairs' first three waypoints only (the schema is slow on long plans)."""
    plan = load_json(GOLDEN / "paper-static-10.twin-mcs.seed7.json")
    for pair in plan["pairs"]:
        del pair["waypoints"][3:]
    return plan


def _set(path, value):
    def change(plan):
        *parents, last = path
        target = plan
        for key in parents:
            target = target[key]
        target[last] = value
    return change


def _both(*changes):
    def change(plan):
        for c in changes:
            c(plan)
    return change


def _drop(path):
    def change(plan):
        *parents, last = path
        target = plan
        for key in parents:
            target = target[key]
        del target[last]
    return change


# Each turns the golden plan into one that docs/formats.md section 2 refuses (True) or allows (False).
PLAN_CHANGES = {
    "wrong format": (_set(["format"], "twinmcs-plan/2"), True),
    "unknown status": (_set(["status"], "done"), True),
    "negative seed": (_set(["seed"], -1), True),
    "seed not an integer": (_set(["seed"], 7.5), True),
    "negative planning_time": (_set(["planning_time"], -0.1), True),
    "no metrics": (_drop(["metrics"]), True),
    "metrics without steps": (_drop(["metrics", "pair1", "steps"]), True),
    "fractional turns": (_set(["metrics", "pair1", "turns"], 2.5), True),
    "metric not a number": (_set(["metrics", "pair1", "deviation"], "big"), True),
    "NaN in a waypoint": (_set(["pairs", 0, "waypoints", 1, 2], math.nan), True),
    "infinite metric": (_set(["metrics", "pair1", "path_length"], math.inf), True),
    "waypoint of four numbers": (_set(["pairs", 0, "waypoints", 1], [1.0, 2.0, 3.0, 4.0]), True),
    "no waypoints": (_set(["pairs", 0, "waypoints"], []), True),
    "first time not 0": (_set(["pairs", 0, "waypoints", 0, 0], 0.5), True),
    "pair without name": (_drop(["pairs", 0, "name"]), True),
    "exact without pairs": (_set(["pairs"], []), True),
    "message not a string": (_set(["message"], 3), True),
    "twinmcs_version not a string": (_set(["twinmcs_version"], 1), True),
    "timeout without pairs": (_both(_set(["status"], "timeout"), _set(["pairs"], [])), False),
    "twinmcs_version": (_set(["twinmcs_version"], "0.1.0"), False),
    "unknown top-level key": (_set(["host"], "ci"), False),
    "unknown pair key": (_set(["pairs", 0, "colour"], "red"), False),
    "extra metric": (_set(["metrics", "pair1", "clearance"], 3.5), False),
}


@pytest.mark.parametrize("change", sorted(PLAN_CHANGES))
def test_changed_golden_plan(change):
    edit, refused = PLAN_CHANGES[change]
    plan = _small_golden()
    assert problems(PLAN, plan) == []
    edit(plan)
    found = problems(PLAN, plan)
    assert bool(found) == refused, found


# --- Plans the command-line tool writes ------------------------------------------------------------------

# Exit status of `twinmcs plan` by the plan's status (docs/formats.md section 3).
EXIT_OF = {"exact": 0, "approximate": 3, "timeout": 3, "invalid_start": 4, "invalid_goal": 4, "error": 1}

CLI_PLANS = [
    # (scenario, planner, extra arguments, the statuses expected)
    ("scenarios/paper-static-10.yaml", "rrtconnect", [], {"exact"}),
    ("scenarios/paper-static-10.yaml", "twin-mcs", [], {"exact"}),
    ("scenarios/paper-dynamic-8.yaml", "rrtconnect", [], {"exact", "approximate"}),
    ("scenarios/paper-dynamic-8.yaml", "twin-mcs", [], {"exact", "approximate"}),
    ("scenarios/two-pairs-opening.yaml", "rrtconnect", [], {"exact", "approximate"}),
    ("scenarios/two-pairs-opening.yaml", "twin-mcs", [], {"exact", "approximate"}),
    ("tests/data/invalid-start.yaml", "rrtconnect", [], {"invalid_start"}),
    ("tests/data/invalid-goal.yaml", "twin-mcs", [], {"invalid_goal"}),
    ("scenarios/worlds/sealed-goal.yaml", "rrtconnect", ["--time-limit", "0.01"], {"approximate", "timeout"}),
]


def cli():
    path = os.environ.get("TWINMCS_CLI")
    assert path, "TWINMCS_CLI is not set (ctest sets it to the built twinmcs)"
    assert os.access(path, os.X_OK), f"TWINMCS_CLI={path} is not an executable"
    return path


@pytest.mark.parametrize("scenario,planner,extra,statuses", CLI_PLANS,
                         ids=[f"{pathlib.Path(s).stem}-{p}{'-short' if e else ''}" for s, p, e, _ in CLI_PLANS])
def test_cli_plan_validates(tmp_path, scenario, planner, extra, statuses):
    out = tmp_path / "plan.json"
    run = subprocess.run([cli(), "plan", scenario, "--planner", planner, "--seed", "7", "--out", str(out)] + extra,
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.exists(), f"no plan written (exit {run.returncode}): {run.stderr}"
    plan = load_json(out)
    assert problems(PLAN, plan) == []
    assert plan["status"] in statuses, plan.get("message")
    assert run.returncode == EXIT_OF[plan["status"]], run.stderr


def test_cli_bench_plans_validate(tmp_path):
    run = subprocess.run([cli(), "bench", "--scenarios", "scenarios/paper-static-8.yaml",
                          "scenarios/paper-dynamic-8.yaml", "--planners", "rrtconnect", "--seeds", "1",
                          "--time-limit", "5", "--jobs", "1", "--out", str(tmp_path / "bench")],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    plans = sorted((tmp_path / "bench" / "plans").glob("*.json"))
    assert len(plans) == 2, plans
    for path in plans:
        assert problems(PLAN, load_json(path)) == [], path.name
    assert problems(BENCH, load_json(tmp_path / "bench" / "bench.json")) == []


def test_cli_bench_shards_and_merge_manifests_validate(tmp_path):
    common = [cli(), "bench", "--scenarios", "scenarios/open.yaml", "--planners", "rrtconnect", "--seeds", "2",
              "--seed-offset", "4", "--param", "rrtconnect:range=50", "--time-limit", "5"]
    shards = []
    for k in (1, 2):
        shards.append(str(tmp_path / f"shard-{k}"))
        run = subprocess.run(common + ["--shard", f"{k}/2", "--out", shards[-1]], cwd=ROOT, capture_output=True,
                             text=True, timeout=300)
        assert run.returncode == 0, run.stderr
    run = subprocess.run([cli(), "bench-merge", *shards, "--out", str(tmp_path / "merged")], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    for folder in shards + [str(tmp_path / "merged")]:
        manifest = load_json(pathlib.Path(folder) / "bench.json")
        assert problems(BENCH, manifest) == [], folder
    merged = load_json(tmp_path / "merged" / "bench.json")
    assert merged["merged_from"] == shards
    assert merged["runs"] == ["open__rrtconnect__seed5", "open__rrtconnect__seed6"]
    # A broken manifest is refused by the schema.
    broken = dict(merged, shard={"index": 0, "count": 2})
    assert problems(BENCH, broken) != []
