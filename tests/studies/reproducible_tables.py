"""reproducible_tables.py WORKDIR ODEVAL COMMAND [ARGS...]

Runs `ODEVAL COMMAND ARGS` five ways: twice with --jobs 1, once with
--jobs 2, and as two shards (--shard 0/2, --shard 1/2, --jobs 1) merged with
`odeval merge`. Passes when every table (.csv, .md, and the .json's title,
notes, columns and rows) is byte-identical across all five, the wall-time
columns aside: they measure this machine, not the computation (a note on a
shard's own cases, which the merge keeps per shard, aside too); and when the
manifests agree but for what tells one run from another (timings, the
command line, the run record), the shards' reference counts aside (each shard
solves the references its cases need).

The run records must tell the runs apart: one run id per folder, on every
table, naming exactly the folder's tables, a new id for every run, one sweep
for all five (and for the merge), the shards' K/N, the runs the merge was
made from, and the SHA-256 of each table's .csv and .md as they are on disk.
Standard library only.
"""

import csv
import hashlib
import io
import json
import pathlib
import re
import shutil
import subprocess
import sys

TIMING_COLUMNS = {"wall_seconds"}
# Manifest entries that differ from run to run by design.
RUN_SPECIFIC = {"wall_seconds", "phase_seconds", "command_line", "run", "merged_by"}
# ... and, in a merge, the shards' reference work added up.
SHARD_COUNTS = {"reference_solves", "reference_cache_hits"}


def run(args, log):
    done = subprocess.run(args, capture_output=True, text=True)
    log.write_text(done.stdout + done.stderr)
    if done.returncode != 0:
        sys.exit(f"{' '.join(map(str, args))}: exit {done.returncode}\n{done.stderr}")


def csv_without_timing(path):
    rows = list(csv.reader(io.StringIO(path.read_text())))
    if not rows:
        return rows
    keep = [i for i, name in enumerate(rows[0]) if name not in TIMING_COLUMNS]
    return [[row[i] for i in keep if i < len(row)] for row in rows]


def json_rows_without_timing(path):
    rows = json.loads(path.read_text())["rows"]
    return [{k: v for k, v in row.items() if k not in TIMING_COLUMNS} for row in rows]


def markdown_without_timing(path):
    """(title and table, notes): the table's rows without the timing columns ('|' inside a cell is
    escaped), and the note lines after it."""
    lines, notes, drop, in_table = [], [], set(), False
    for line in path.read_text().splitlines():
        if line.startswith("- ") and not in_table:
            notes.append(line[2:])
            continue
        if not line.startswith("|"):
            lines.append(line)
            in_table = False
            continue
        cells = re.split(r"(?<!\\)\|", line)[1:-1]
        if not in_table:  # the header row
            drop = {i for i, c in enumerate(cells) if c.strip() in TIMING_COLUMNS}
            in_table = True
        lines.append([c for i, c in enumerate(cells) if i not in drop])
    return lines, notes


def expected_merged_notes(work, name, unsharded):
    """A note both shards have in one place is the unsharded run's; where they differ (a note on the
    shard's own cases), the merge keeps each shard's, as "shard K/2: ..."."""
    shards = [document(work / f"shard{k}" / f"{name}.json")["notes"] for k in (0, 1)]
    if len(unsharded) != max(len(n) for n in shards):
        return None
    out = []
    for i, note in enumerate(unsharded):
        if all(i < len(n) and n[i] == shards[0][i] for n in shards):
            out.append(note)
        else:
            out += [f"shard {k}/2: {n[i]}" for k, n in enumerate(shards) if i < len(n)]
    return out


def document(path):
    return json.loads(path.read_text())


def json_header(path):
    d = document(path)
    return {k: d.get(k) for k in ("schema_version", "table", "title", "columns")}


def without_timings(value):
    """The value with every "*_seconds" entry left out, at any depth: the
    time a solve took (a reference's solve_seconds, error_seconds) measures
    the machine, like wall_seconds."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if not k.endswith("_seconds")}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def manifest_without_run(path, merged):
    ignored = RUN_SPECIFIC | (SHARD_COUNTS if merged else set())
    return without_timings({k: v for k, v in document(path)["manifest"].items() if k not in ignored})


def run_of(path):
    return document(path)["manifest"].get("run")


def sha256(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def check_run_records(work, folders, names, failures):
    """One run per folder, naming the folder's tables; a new run id each time; one sweep."""
    ids, sweeps = {}, {}
    for folder in folders:
        runs = {name: run_of(work / folder / f"{name}.json") for name in names}
        unrecorded = [name for name, run in runs.items() if not isinstance(run, dict)]
        if unrecorded:
            failures.append(f"{folder}: no run record in the manifest of {unrecorded}")
            continue
        distinct = {r["id"] for r in runs.values()}
        if len(distinct) != 1:
            failures.append(f"{folder}: its tables carry {len(distinct)} run ids: {sorted(distinct)}")
            continue
        run = runs[names[0]]
        if any(r != run for r in runs.values()):
            failures.append(f"{folder}: the run records of its tables differ")
        if sorted(run["tables"]) != names:
            failures.append(f"{folder}: its run lists the tables {run['tables']}, the folder holds {names}")
        ids[folder], sweeps[folder] = run["id"], run["sweep"]
        expected_shard = {"shard0": "0/2", "shard1": "1/2"}.get(folder)
        if run.get("shard") != expected_shard:
            failures.append(f"{folder}: shard {run.get('shard')!r}, expected {expected_shard!r}")
        for name in names:
            files = document(work / folder / f"{name}.json").get("files", {})
            for ext in ("csv", "md"):
                file = work / folder / f"{name}.{ext}"
                if files.get(file.name) != sha256(file):
                    failures.append(f"{folder}/{name}.json records {files.get(file.name)} for {file.name}, "
                                    f"whose SHA-256 is {sha256(file)}")
    if len(set(ids.values())) != len(ids):
        failures.append(f"run ids repeat across runs: {ids}")
    if len(set(sweeps.values())) != 1:
        failures.append(f"the runs are not of one sweep: {sweeps}")
    if "merged" in ids:
        merged_from = run_of(work / "merged" / f"{names[0]}.json").get("merged_from", [])
        got = [(m.get("run"), m.get("shard")) for m in merged_from]
        expected = [(ids.get("shard0"), "0/2"), (ids.get("shard1"), "1/2")]
        if got != expected:
            failures.append(f"merged: merged from {got}, expected {expected}")


def tables(folder):
    return sorted(p.stem for p in folder.glob("*.csv"))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    work, odeval, command = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3:]
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    common = [odeval, *command, "-q"]
    runs = {
        "jobs1": ["--jobs", "1"],
        "jobs1-again": ["--jobs", "1"],
        "jobs2": ["--jobs", "2"],
        "shard0": ["--jobs", "1", "--shard", "0/2"],
        "shard1": ["--jobs", "1", "--shard", "1/2"],
    }
    for name, extra in runs.items():
        run([*common, *extra, "--out", work / name], work / f"{name}.log")
    run([odeval, "merge", work / "shard0", work / "shard1", "--out", work / "merged"], work / "merge.log")

    base = work / "jobs1"
    names = tables(base)
    if not names:
        sys.exit(f"{base}: no tables written")
    failures = []
    for other in ["jobs1-again", "jobs2", "merged"]:
        folder = work / other
        if tables(folder) != names:
            failures.append(f"{other}: tables {tables(folder)} against {names}")
            continue
        for name in names:
            if csv_without_timing(base / f"{name}.csv") != csv_without_timing(folder / f"{name}.csv"):
                failures.append(f"{other}/{name}.csv differs from jobs1/{name}.csv")
            base_md, base_notes = markdown_without_timing(base / f"{name}.md")
            md, md_notes = markdown_without_timing(folder / f"{name}.md")
            if base_md != md:
                failures.append(f"{other}/{name}.md differs from jobs1/{name}.md")
            if json_rows_without_timing(base / f"{name}.json") != json_rows_without_timing(folder / f"{name}.json"):
                failures.append(f"{other}/{name}.json rows differ from jobs1/{name}.json")
            if json_header(base / f"{name}.json") != json_header(folder / f"{name}.json"):
                failures.append(f"{other}/{name}.json title or columns differ from jobs1/{name}.json")
            notes = document(folder / f"{name}.json")["notes"]
            base_json_notes = document(base / f"{name}.json")["notes"]
            expected = (expected_merged_notes(work, name, base_json_notes) if other == "merged" else base_json_notes)
            if notes != expected:
                failures.append(f"{other}/{name}.json notes {notes} differ from the expected {expected}")
            if md_notes != notes or base_notes != base_json_notes:
                failures.append(f"{other}/{name}.md: its notes are not its JSON's")
            merged = other == "merged"
            if manifest_without_run(base / f"{name}.json", merged) != manifest_without_run(folder / f"{name}.json",
                                                                                          merged):
                failures.append(f"{other}/{name}.json manifest differs from jobs1/{name}.json's")
    if not failures:
        check_run_records(work, [*runs, "merged"], names, failures)
    print(f"{len(names)} tables compared across 2 runs, --jobs 1 and 2, and 2 merged shards: {', '.join(names)}")
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
