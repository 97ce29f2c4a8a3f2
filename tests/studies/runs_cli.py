#!/usr/bin/env python3
"""runs_cli.py ODEVAL WORKDIR

Which run wrote each table, from the command line:
  merge   shards of two sweeps, or an incomplete set of shards, are refused
          (exit 2, naming the tables and shards), writing nothing;
  report  tables of two whole runs are reported side by side, each with its
          run, with a warning when the runs are on different problems; a
          folder where a later run replaced one of its tables but not the
          other (a publication cut short) is refused (exit 2), naming the
          table and both runs.
Standard library only; `report` needs the report's Python (ODEVAL_PYTHON).
"""
import json
import os
import shutil
import subprocess
import sys


def odeval(binary, *args):
    return subprocess.run([binary, *args], capture_output=True, text=True)


def run_id(folder, table):
    with open(os.path.join(folder, table + ".json")) as f:
        return (json.load(f)["manifest"].get("run") or {}).get("id")


def main():
    binary, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    path = lambda *p: os.path.join(work, *p)  # noqa: E731
    failures = []

    def expect(done, status, *texts, what):
        if done.returncode != status or any(t not in done.stderr for t in texts):
            failures.append(f"{what}: exit {done.returncode} (expected {status}), stderr: {done.stderr.strip()}")

    def make(*args):
        done = odeval(binary, *args, "--no-cache", "-q")
        if done.returncode != 0:
            failures.append(f"{' '.join(args)}: exit {done.returncode}: {done.stderr.strip()}")

    # merge: shards of two sweeps (another integrator), and one shard of two.
    make("convergence", "-p", "spring", "-i", "rk4", "--shard", "0/2", "--out", path("rk4-0"))
    make("convergence", "-p", "spring", "-i", "velocity-verlet", "--shard", "1/2", "--out", path("vv-1"))
    done = odeval(binary, "merge", path("rk4-0"), path("vv-1"), "--out", path("merged"))
    expect(done, 2, "not shards of one sweep", path("rk4-0", "convergence.json"), path("vv-1", "convergence.json"),
           what="merging two sweeps")
    done = odeval(binary, "merge", path("rk4-0"), "--out", path("merged"))
    expect(done, 2, "shard 1/2 of sweep", "(1 of 2)", what="merging one shard of two")
    if os.path.exists(path("merged")):
        failures.append(f"a refused merge wrote {sorted(os.listdir(path('merged')))}")

    if sys.argv[3:] == ["report"]:
        # Two whole runs of two commands in one folder, on the same problem.
        make("convergence", "-p", "spring", "-i", "rk4", "--out", path("results"))
        make("drift", "-p", "spring", "-i", "rk4", "--out", path("results"))
        done = odeval(binary, "report", path("results"))
        expect(done, 0, what="report on two whole runs")
        if "warning" in done.stderr:
            failures.append(f"report on two runs of one revision and problem: {done.stderr.strip()}")
        with open(path("results", "report", "tables.html"), encoding="utf-8") as f:  # the tables' page
            page = f.read()
        for table in ("convergence", "drift"):
            if f"Run <code>{run_id(path('results'), table)}</code>" not in page:
                failures.append(f"the report does not name the run of {table}")
        # ... on different problems: shown with a warning.
        make("drift", "-p", "kepler-eccentric", "-i", "rk4", "--out", path("results"))
        done = odeval(binary, "report", path("results"))
        expect(done, 0, "warning: tables of runs on different problems", what="report on two problem sets")
        # A later convergence run whose convergence_fits never landed.
        make("convergence", "-p", "spring", "-i", "velocity-verlet", "--out", path("later"))
        for ext in ("csv", "md", "json"):
            shutil.copy(path("later", f"convergence.{ext}"), path("results", f"convergence.{ext}"))
        done = odeval(binary, "report", path("results"))
        expect(done, 2, path("results", "convergence_fits.json") + " is from run",
               f"earlier than run {run_id(path('later'), 'convergence')}", what="report on a torn folder")
    for f in failures:
        print("FAIL:", f)
    if not failures:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
