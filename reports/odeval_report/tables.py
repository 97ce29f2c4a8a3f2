"""Loading and validating the study tables (NAME.json in a results folder).

Every problem with an input is a ReportError whose message names the file, so
that the command line can print one clear line and exit 2 instead of a
traceback.
"""

import json
import math
import os
from dataclasses import dataclass, field

SCHEMA_VERSION = 1

# The columns each known table must have for the figures and the summary.
# Unknown tables (gates, future ones) are still shown in the HTML as they are.
REQUIRED_COLUMNS = {
    "convergence": ["problem", "integrator", "dt", "error_position", "error_velocity", "in_fit", "status"],
    "convergence_fits": ["problem", "integrator", "order", "expected_order", "verdict"],
    "drift": ["problem", "integrator", "dt", "class", "max_rel_energy_error"],
    "drift_series": ["problem", "integrator", "dt", "t", "rel_energy_error", "position_error"],
    "stability": ["problem", "integrator", "largest_stable_dt", "theoretical_dt"],
    "workprecision": ["problem", "method", "kind", "force_evaluations", "error_position", "wall_seconds"],
    "crosscheck": ["problem", "reference", "against", "error_position", "verdict"],
    "trajectories": ["problem", "integrator", "dt", "t"],
    "cloth_frames": ["problem", "integrator", "dt", "t"],
    "advice": ["problem", "integrator", "target", "dt", "force_evaluations", "achieved_error", "status"],
    "advice_points": ["problem", "integrator", "dt", "force_evaluations", "error", "target", "recommended"],
}

# The tables a full study writes, in reading order; used to say what is missing.
EXPECTED_TABLES = ["convergence", "convergence_fits", "drift", "drift_series", "stability", "workprecision",
                   "trajectories"]

REPORT_SUBDIR = "report"


class ReportError(Exception):
    """An input problem the user must fix; the message names the file."""


@dataclass
class Table:
    name: str
    title: str
    columns: list
    rows: list
    notes: list
    manifest: dict
    filename: str  # the JSON file's name inside the results folder (relative)
    files: dict = field(default_factory=dict)  # NAME.csv and NAME.md -> the SHA-256 they were published with

    def values(self, column):
        return [row.get(column) for row in self.rows]

    def rows_where(self, **equal):
        return [r for r in self.rows if all(r.get(k) == v for k, v in equal.items())]

    def distinct(self, column):
        """Distinct non-null values of a column, sorted (strings and numbers apart)."""
        return sorted({v for v in self.values(column) if v is not None}, key=sort_key)


@dataclass
class Results:
    folder: str
    tables: dict = field(default_factory=dict)  # name -> Table, every JSON table found

    def get(self, name):
        return self.tables.get(name)

    def missing(self):
        return [name for name in EXPECTED_TABLES if name not in self.tables]

    def manifest(self):
        """The manifest of the most informative table: the full study's, when there is one."""
        for name in sorted(self.tables):
            if "wall_seconds" in self.tables[name].manifest:
                return self.tables[name].manifest
        for name in sorted(self.tables):
            if self.tables[name].manifest:
                return self.tables[name].manifest
        return {}


def sort_key(value):
    """Orders mixed values deterministically: numbers first (by value), then text."""
    if isinstance(value, bool):
        return (0, float(value), "")
    if isinstance(value, (int, float)):
        return (0, float(value), "")
    return (1, 0.0, str(value))


def finite_number(value):
    """The value as a float when it is a finite number, else None (null, text, inf, nan)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def positive_number(value):
    """A finite number > 0 (what a log axis can show), else None."""
    value = finite_number(value)
    return value if value is not None and value > 0 else None


def load_results(folder):
    """Reads every NAME.json table of a results folder (not its report/ subfolder)."""
    if not os.path.exists(folder):
        raise ReportError(f"results folder {folder} does not exist (run a study first, e.g. `odeval study`)")
    if not os.path.isdir(folder):
        raise ReportError(f"results folder {folder} is not a folder")
    names = sorted(f for f in os.listdir(folder) if f.endswith(".json") and os.path.isfile(os.path.join(folder, f)))
    if not names:
        raise ReportError(f"results folder {folder} holds no study tables (*.json); run a study first")
    results = Results(folder=folder)
    for filename in names:
        table = load_table(os.path.join(folder, filename), filename)
        results.tables[table.name] = table
    return results


def load_table(path, filename):
    try:
        with open(path, "r", encoding="utf-8") as f:
            document = json.load(f)
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: not valid JSON ({e.msg} at line {e.lineno}, column {e.colno})") from None
    except UnicodeDecodeError as e:
        raise ReportError(f"{path}: not UTF-8 text ({e.reason})") from None
    except OSError as e:
        raise ReportError(f"{path}: cannot read it ({e.strerror})") from None
    return validate_table(document, path, filename)


def validate_table(document, path, filename):
    if not isinstance(document, dict):
        raise ReportError(f"{path}: expected a JSON object with schema_version, table, columns and rows")
    version = document.get("schema_version")
    if version != SCHEMA_VERSION:
        raise ReportError(f"{path}: schema_version is {json.dumps(version)}, this report reads version {SCHEMA_VERSION}")
    stem = filename[:-len(".json")]
    name = document.get("table")
    if name != stem:
        raise ReportError(f"{path}: its \"table\" field is {json.dumps(name)}, expected \"{stem}\" (the file name)")
    columns = document.get("columns")
    rows = document.get("rows")
    if not isinstance(columns, list) or not all(isinstance(c, str) for c in columns):
        raise ReportError(f"{path}: \"columns\" must be a list of column names")
    if not isinstance(rows, list):
        raise ReportError(f"{path}: \"rows\" must be a list of objects")
    missing = [c for c in REQUIRED_COLUMNS.get(name, []) if c not in columns]
    if missing:
        raise ReportError(f"{path}: table {name} lacks the column(s) {', '.join(missing)}")
    for index, row in enumerate(rows):
        if not isinstance(row, dict):
            raise ReportError(f"{path}: row {index + 1} is not an object")
        absent = [c for c in columns if c not in row]
        if absent:
            raise ReportError(f"{path}: row {index + 1} lacks the column(s) {', '.join(absent)}")
    notes = document.get("notes") or []
    manifest = document.get("manifest") or {}
    if not isinstance(notes, list) or not isinstance(manifest, dict):
        raise ReportError(f"{path}: \"notes\" must be a list and \"manifest\" an object")
    files = document.get("files") or {}
    if not isinstance(files, dict) or not all(isinstance(v, str) for v in files.values()):
        raise ReportError(f"{path}: \"files\" must map file names to SHA-256 digests")
    title = document.get("title") or name
    return Table(name=name, title=str(title), columns=columns, rows=rows, notes=[str(n) for n in notes],
                 manifest=manifest, filename=filename, files=files)
