"""reproducible_tables.py WORKDIR ODEVAL COMMAND [ARGS...]

Runs `ODEVAL COMMAND ARGS` five ways: twice with --jobs 1, once with
--jobs 2, and as two shards (--shard 0/2, --shard 1/2, --jobs 1) merged with
`odeval merge`. Passes when every table (.csv and the rows of .json) is
byte-identical across all five, the wall-time columns aside: they measure
this machine, not the computation. Standard library only.
"""

import csv
import io
import json
import pathlib
import shutil
import subprocess
import sys

TIMING_COLUMNS = {"wall_seconds"}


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
            if json_rows_without_timing(base / f"{name}.json") != json_rows_without_timing(folder / f"{name}.json"):
                failures.append(f"{other}/{name}.json rows differ from jobs1/{name}.json")
    print(f"{len(names)} tables compared across 2 runs, --jobs 1 and 2, and 2 merged shards: {', '.join(names)}")
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
