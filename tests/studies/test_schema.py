"""Every JSON table a small C++ study wrote (ctest's ODEVAL_RESULTS_DIR, else one run
here: tests/support/study_results.py) validates against
the committed schema, and the schema rejects what it must."""
import copy
import json
import os
import pathlib

import sys

import jsonschema
import pytest

sys.path.insert(0, str(pathlib.Path(__file__).parents[1] / "support"))
from study_results import study_results  # noqa: E402

SCHEMA = json.loads((pathlib.Path(__file__).parents[2] / "studies" / "schema" / "table.schema.json").read_text())


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    folder, why_not = study_results(tmp_path_factory.mktemp("study-run"))
    if folder is None:
        pytest.fail(why_not)
    return folder


def tables(results):
    files = sorted(pathlib.Path(results).glob("*.json"))
    assert files, f"no JSON tables in {results}"
    return files


def test_the_schema_itself_is_valid():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)


def test_every_table_validates(results):
    names = set()
    for path in tables(results):
        doc = json.loads(path.read_text())
        jsonschema.validate(doc, SCHEMA, cls=jsonschema.Draft202012Validator)
        names.add(doc["table"])
    assert {"convergence", "convergence_fits", "drift"} <= names


def test_the_schema_rejects_a_bad_drift_class_and_a_missing_error(results):
    drift = next(p for p in tables(results) if p.name == "drift.json")
    doc = json.loads(drift.read_text())
    bad = copy.deepcopy(doc)
    bad["rows"][0]["class"] = "wobbly"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, SCHEMA, cls=jsonschema.Draft202012Validator)
    conv = json.loads(next(p for p in tables(results) if p.name == "convergence.json").read_text())
    del conv["rows"][0]["error_position"]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(conv, SCHEMA, cls=jsonschema.Draft202012Validator)
    wrong_version = dict(doc, schema_version=2)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(wrong_version, SCHEMA, cls=jsonschema.Draft202012Validator)


def test_a_study_is_one_run_that_names_its_tables_and_their_files(results):
    """odeval study publishes all its tables as one run: one run record on every table, listing
    them all, and each JSON records the SHA-256 of its .csv and .md as they are on disk."""
    import hashlib
    documents = {p.stem: json.loads(p.read_text()) for p in tables(results)}
    runs = [d["manifest"].get("run") for d in documents.values()]
    assert all(runs), "a table without a run record"
    assert len({json.dumps(r, sort_keys=True) for r in runs}) == 1, "the tables' run records differ"
    assert runs[0]["command"] == "study"
    assert sorted(runs[0]["tables"]) == sorted(documents)
    for name, d in documents.items():
        # the animation tables are CSV and JSON only (docs/studies.md)
        for ext in ("csv",) if name.startswith("animation_") else ("csv", "md"):
            file = pathlib.Path(results) / f"{name}.{ext}"
            assert d["files"][file.name] == hashlib.sha256(file.read_bytes()).hexdigest(), file.name
        assert sorted(d["files"]) == sorted(f"{name}.{ext}" for ext in ("csv", "md") if f"{name}.{ext}" in d["files"])
    for bad in ({"id": "not hex"}, {}):
        doc = copy.deepcopy(next(iter(documents.values())))
        doc["manifest"]["run"] = dict(doc["manifest"]["run"], **bad) if bad else {"id": runs[0]["id"]}
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(doc, SCHEMA, cls=jsonschema.Draft202012Validator)


def test_the_verdict_codes_are_in_every_row_and_the_schema_rejects_an_unknown_one(results):
    """The codes beside the sentences (docs/outputs.md): present in every row of the study's
    tables, each one of its column's values, and a value outside them is refused."""
    documents = {p.stem: json.loads(p.read_text()) for p in tables(results)}
    codes = {"convergence_fits": ["verdict_code", "adequacy_code"], "stability": ["verdict_code"],
             "drift": ["status_code", "expected_class"]}
    assert set(codes) <= set(documents)
    for table, columns in codes.items():
        doc = documents[table]
        assert doc["columns"][-len(columns) - 1:-1] == columns or doc["columns"][-len(columns):] == columns, table
        for column in columns:
            assert all(column in row for row in doc["rows"]), (table, column)
            bad = copy.deepcopy(doc)
            bad["rows"][0][column] = "as theory"
            with pytest.raises(jsonschema.ValidationError):
                jsonschema.validate(bad, SCHEMA, cls=jsonschema.Draft202012Validator)
