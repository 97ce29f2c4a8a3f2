"""summary.md: the verdicts and the list of figures, for a terminal, a pull
request or a commit message."""

from .text import md_cell, without_absolute_paths


def md_table(columns, rows):
    lines = ["| " + " | ".join(md_cell(c) for c in columns) + " |",
             "|" + "|".join("---" for _ in columns) + "|"]
    lines += ["| " + " | ".join(md_cell(v) for v in row) + " |" for row in rows]
    return "\n".join(lines)


def counts_text(counts):
    return ", ".join(f"{k}: {n}" for k, n in counts)


def run_text(run):
    if run is None or run.id is None:
        return "run not recorded"
    shard = f", shard {run.record['shard']}" if run.record.get("shard") else ""
    return f"run `{run.id}`{shard}"


MATRIX_LABEL = {"order": "o", "drift": "d", "stability": "dt"}


def matrix_md(matrix, integrators):
    """The at-a-glance matrix: per cell the symbols of order, drift and stability, in that order."""
    names = sorted({n for cells in matrix.values() for n in cells}, key=integrators.sort_key)
    rows = []
    for problem, cells in matrix.items():
        row = [problem]
        for name in names:
            cell = cells.get(name)
            row.append(" ".join(f"{MATRIX_LABEL[kind]}{v.symbol}" for kind, v in cell.verdicts()) if cell else "")
        rows.append(row)
    return md_table(["problem"] + names, rows)


def render_summary_md(results, summary, records, notes, runs, matrix=None, integrators=None):
    m = results.manifest()
    out = ["# odeval validation report", ""]
    if m.get("git_revision") or m.get("libraries"):
        out += [f"Revision `{m.get('git_revision', 'unknown')}` · {m.get('libraries', '')}".rstrip(" ·"), ""]
    if m.get("command_line"):
        out += [f"Command: `{without_absolute_paths(m['command_line'])}`", ""]
    out += [f"**Warning:** {w}" for w in runs.warnings] + ([""] if runs.warnings else [])
    if summary.missing:
        out += ["Not in this results folder: " + ", ".join(f"`{n}`" for n in summary.missing) + ".", ""]
    if matrix:
        out += ["## At a glance", "",
                "o: fitted order against theory, d: drift class against the expected one, dt: stable dt against "
                "the linear limit; ✓ as theory (or better), ✗ against it, • no verdict, — no code in the table.", "",
                matrix_md(matrix, integrators), ""]
    if summary.gates is not None:
        out += ["## Accuracy gates", ""]
        if summary.gate_counts:
            out += [counts_text(summary.gate_counts), ""]
        g = summary.gates
        out += [md_table(g.columns, [[r.get(c) for c in g.columns] for r in g.rows]), ""]
    if summary.order_rows:
        out += ["## Observed orders of convergence", "", counts_text(summary.order_counts), "",
                md_table(summary.order_columns, summary.order_rows), ""]
    if summary.drift_rows:
        out += ["## Energy drift classes (at each problem's common dt)", "", counts_text(summary.drift_counts), "",
                md_table(["problem", "dt"] + summary.drift_integrators,
                         [[p, dt] + c for p, dt, c in summary.drift_rows]), ""]
    out += ["## Tables", ""]
    out += [f"- `{name}`: {results.tables[name].title} ({len(results.tables[name].rows)} rows; "
            f"{run_text(runs.by_table.get(name))})" for name in sorted(results.tables)]
    out += ["", "## Runs", ""]
    out += [f"- {run_text(run)}: `{run.command_line}`" + (f", published {run.published}" if run.published else "")
            + f" ({', '.join(f'`{t}`' for t in run.tables)})" for run in runs.runs]
    out += ["", "## Figures", ""]
    out += [f"- {n}" for n in notes]
    out += [f"- {r.title}: [{r.png}]({r.png}), [{r.svg}]({r.svg})" for r in records]
    if not records:
        out += ["- none"]
    out += ["", "The full report: [index.html](index.html).", ""]
    return without_absolute_paths("\n".join(out))
