"""The animation tables a study writes (studies/runs/src/animation_frames.cpp), checked on the small
study's folder: the schema, CSV and JSON without Markdown, every run at the same instants from the
same initial state, and the cloth's springs those of its grid (structural and shear)."""

import json
import os
import re

import jsonschema
import pytest

from conftest import REPO
from study_results import study_results

SCHEMA = os.path.join(REPO, "studies", "schema")


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    source, why_not = study_results(tmp_path_factory.mktemp("study-run"))
    if source is None:
        pytest.fail(why_not)
    return source


def load(folder, name):
    with open(os.path.join(folder, name + ".json"), encoding="utf-8") as f:
        return json.load(f)


def schema(part=None):
    with open(os.path.join(SCHEMA, "table.schema.json"), encoding="utf-8") as f:
        table = json.load(f)
    with open(os.path.join(SCHEMA, "animation_frames.schema.json"), encoding="utf-8") as f:
        frames = json.load(f)
    chosen = frames["$defs"][part] if part else dict(frames)
    chosen = dict(chosen, allOf=[table])  # the table schema inlined: no resolver needed
    chosen.pop("$defs", None)
    return chosen


def test_the_cloth_frames_follow_their_schema_in_csv_and_json_only(folder):
    document = load(folder, "animation_cloth")
    jsonschema.validate(document, schema())
    jsonschema.validate(load(folder, "animation_cloth_springs"), schema("springs"))
    for name in ("animation_cloth", "animation_cloth_springs"):
        assert os.path.isfile(os.path.join(folder, name + ".csv"))
        assert not os.path.exists(os.path.join(folder, name + ".md")), f"{name}.md written"
        assert sorted(load(folder, name)["files"]) == [name + ".csv"]
    assert not any(re.fullmatch(r"v[xyz]\d+", c) for c in document["columns"]), "velocities in the frames"


def test_every_run_has_the_same_instants_from_the_same_start(folder):
    document = load(folder, "animation_cloth")
    rows = document["rows"]
    runs = {}
    for row in rows:
        runs.setdefault(row["integrator"], []).append(row)
    manifest = [i["name"] for i in document["manifest"]["integrators"]]
    assert sorted(runs) == sorted(manifest + ["reference"])
    times = {name: [r["t"] for r in sorted(mine, key=lambda r: r["frame"])] for name, mine in runs.items()}
    reference = times["reference"]
    assert len(reference) > 2 and reference == sorted(reference)
    for name, mine in times.items():
        assert len(mine) == len(reference), name
        assert all(abs(a - b) <= 1e-9 * max(1.0, abs(b)) for a, b in zip(mine, reference)), name
    positions = [c for c in document["columns"] if re.fullmatch(r"[xyz]\d+", c)]
    starts = {name: tuple(r[c] for c in positions) for name, mine in runs.items() for r in mine if r["frame"] == 0}
    assert len(set(starts.values())) == 1, "frame 0 differs between runs"


def test_the_cloth_springs_are_its_grid(folder):
    """An n x n grid (n from the particle count) has 2 n (n - 1) structural and 2 (n - 1)^2 shear springs."""
    document = load(folder, "animation_cloth")
    particles = len([c for c in document["columns"] if re.fullmatch(r"x\d+", c)])
    n = round(particles ** 0.5)
    assert n * n == particles
    pairs = {(r["i"], r["j"]) for r in load(folder, "animation_cloth_springs")["rows"] if r["problem"] == "cloth"}
    assert len(pairs) == 2 * n * (n - 1) + 2 * (n - 1) ** 2
    assert (0, 1) in pairs and (0, n) in pairs and (0, n + 1) in pairs and (1, n) in pairs
    assert all(i < j < particles for i, j in pairs)
