#!/usr/bin/env python3
"""readme_example.py ODEVAL README WORKDIR

The README's example is a real run: runs the command written after the
"<!-- example: ... -->" marker and checks that every row of the table below it
says what the run's convergence_fits.json says (numbers to the digits shown).
Standard library only.
"""
import json
import math
import os
import shlex
import shutil
import subprocess
import sys

BEGIN = "<!-- example: "
END = "<!-- example: end -->"


def fail(message):
    print(f"readme_example: {message}", file=sys.stderr)
    sys.exit(1)


def example(readme):
    text = open(readme, encoding="utf-8").read()
    start = text.find(BEGIN)
    if start < 0 or END not in text:
        fail(f"{readme} has no example block ({BEGIN}...{END})")
    head, rest = text[start + len(BEGIN):].split("-->", 1)
    table = rest.split(END, 1)[0]
    rows = [[c.strip() for c in line.strip().strip("|").split("|")]
            for line in table.splitlines() if line.startswith("|")]
    return shlex.split(head.strip()), rows[0], rows[2:]


def same(shown, value):
    if value is None:
        return shown == "—"
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        try:
            number = float(shown)
        except ValueError:
            return False
        digits = len(shown.split("e")[0].replace("-", "").replace(".", "").lstrip("0")) or 1
        return math.isclose(number, value, rel_tol=0.51 * 10.0 ** (1 - digits), abs_tol=0.0)
    return shown == str(value)


def main():
    binary, readme, work = sys.argv[1:4]
    command, columns, rows = example(readme)
    if command[0] != "odeval":
        fail(f"the example must start with odeval, not {command[0]}")
    shutil.rmtree(work, ignore_errors=True)
    run = subprocess.run([binary, *command[1:], "--out", work, "--quiet", "--no-cache"], capture_output=True,
                         text=True)
    if run.returncode != 0:
        fail(f"the example exited {run.returncode}: {run.stderr}")
    with open(os.path.join(work, "convergence_fits.json"), encoding="utf-8") as f:
        fits = json.load(f)["rows"]
    if len(rows) != len(fits):
        fail(f"the README shows {len(rows)} rows, the run wrote {len(fits)}")
    for shown, row in zip(rows, fits):
        for column, cell in zip(columns, shown):
            if column not in row:
                fail(f"the README shows a column {column!r} that convergence_fits does not have")
            if not same(cell, row[column]):
                fail(f"README: {row['integrator']} {column} = {cell!r}, the run: {row[column]!r}")
    print(f"readme_example: {len(rows)} rows of the README's example agree with the run")


if __name__ == "__main__":
    main()
