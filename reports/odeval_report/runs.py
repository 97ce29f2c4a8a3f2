"""Which run wrote each table, and whether the folder's tables are whole runs.

Every table's manifest carries the record of the run that published it:
{"id", "command", "started", "published", "sweep", "tables", "shard"?,
"merged_from"?}; its JSON also records the SHA-256 of its .csv and .md
("files"). A run publishes all its tables at once, JSON files last, so:

- a run's table that is missing, or held by a run published earlier (or by a
  table without a run record), and
- a .csv or .md whose SHA-256 is not the one its JSON recorded

mean that a publication was cut short between its renames (the process was
killed or the machine stopped): the report refuses the folder (ReportError).
Whole runs are shown side by side, each table with its run; runs that differ
in revision or problem set, a shard's tables and tables without a run record
are worth a warning, which goes to stderr and to the top of the report.
"""

import hashlib
import json
import os
from dataclasses import dataclass, field

from .tables import ReportError
from .text import without_absolute_paths


@dataclass
class Run:
    id: str               # None for a table without a run record
    record: dict          # the run record (empty without one)
    manifest: dict        # the manifest of its first table
    tables: list = field(default_factory=list)  # names of the folder's tables it holds, sorted

    @property
    def published(self):
        return self.record.get("published") or ""

    @property
    def command_line(self):
        return without_absolute_paths(self.manifest.get("command_line") or "")

    def problems(self):
        return sorted(p.get("name") for p in self.manifest.get("problems") or [] if isinstance(p, dict))

    def label(self):
        return f"run {self.id}" if self.id else f"table {self.tables[0]} (no run record)"


@dataclass
class RunCheck:
    runs: list                                     # Run, in order of publication (unrecorded ones first)
    by_table: dict = field(default_factory=dict)   # table name -> Run
    warnings: list = field(default_factory=list)   # one line each


def run_record(table):
    run = table.manifest.get("run")
    return run if isinstance(run, dict) and isinstance(run.get("id"), str) else None


def sha256_of(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def sibling_problems(results):
    """The .csv and .md files that are not the ones their table's JSON recorded."""
    problems = []
    for name in sorted(results.tables):
        table = results.tables[name]
        for file, digest in sorted(table.files.items()):
            path = os.path.join(results.folder, file)
            if os.path.basename(file) != file or not os.path.isfile(path):
                continue
            if sha256_of(path) != digest:
                problems.append(f"{path} is not the file {table.filename} was published with (its SHA-256 differs)")
    return problems


def group_runs(results):
    runs = {}
    for name in sorted(results.tables):
        table = results.tables[name]
        record = run_record(table)
        key = record["id"] if record else ("", name)
        if key not in runs:
            runs[key] = Run(id=record["id"] if record else None, record=record or {}, manifest=table.manifest)
        runs[key].tables.append(name)
    return sorted(runs.values(), key=lambda r: (r.id is not None, r.published, r.id or "", r.tables))


def torn_problems(results, runs, by_table):
    """Each run's listed tables must be here, held by itself or by a run published later."""
    problems = []
    for run in runs:
        if run.id is None:
            continue
        what = f"run {run.id} (odeval {run.record.get('command', '?')}, published {run.published})"
        for name in run.record.get("tables") or []:
            holder = by_table.get(name)
            if holder is None:
                problems.append(f"{os.path.join(results.folder, name + '.json')} is missing: {what} wrote it")
            elif holder is not run and not (holder.id and holder.published > run.published):
                held = f"run {holder.id} (published {holder.published})" if holder.id else "a table without a run record"
                problems.append(f"{os.path.join(results.folder, name + '.json')} is from {held}, earlier than {what}, "
                                "which wrote it too")
    return problems


def describe(run):
    return f"run {run.id} ({', '.join(run.tables)})" if run.id else f"{run.tables[0]} (no run record)"


def mixture_warnings(runs):
    warnings = []
    if len(runs) > 1:
        revisions = {}
        for run in runs:
            revisions.setdefault(run.manifest.get("git_revision", "unknown"), []).append(run)
        if len(revisions) > 1:
            warnings.append("tables of runs at different revisions: " + "; ".join(
                f"{describe(r)} at {revision}" for revision, group in sorted(revisions.items()) for r in group))
        problem_sets = {}
        for run in runs:
            key = json.dumps(run.manifest.get("problems"), sort_keys=True)
            problem_sets.setdefault(key, []).append(run)
        if len(problem_sets) > 1:
            warnings.append("tables of runs on different problems (or problem parameters): " + "; ".join(
                f"{describe(r)} on {', '.join(r.problems()) or 'no problems recorded'}"
                for group in problem_sets.values() for r in group))
        unrecorded = [name for r in runs if r.id is None for name in r.tables]
        if unrecorded and any(r.id for r in runs):
            warnings.append("which run wrote " + ", ".join(unrecorded) + " cannot be told: no run record "
                            "(written by an older odeval, or by hand)")
    for run in runs:
        if run.record.get("shard"):
            warnings.append(f"{describe(run)} is shard {run.record['shard']} of a sweep: only that shard's cases; "
                            "merge the shards' folders with `odeval merge` for the whole sweep")
    return warnings


def check_runs(results):
    """The folder's runs; raises ReportError when its tables are not whole runs."""
    runs = group_runs(results)
    by_table = {name: run for run in runs for name in run.tables}
    problems = sibling_problems(results) + torn_problems(results, runs, by_table)
    if problems:
        raise ReportError("the tables in " + results.folder + " are not whole runs: a publication was cut short "
                          "between its renames, or files were changed by hand; run the command again: "
                          + "; ".join(problems))
    return RunCheck(runs=runs, by_table=by_table, warnings=mixture_warnings(runs))
