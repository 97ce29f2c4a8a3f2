"""index.html: one self-contained page (inline CSS, figures beside it by
relative links). Order: verdicts first, then every table, the figures, and
the manifest."""

import os

from .text import TONE_SYMBOL, esc, verdict_tone

MAX_ROWS = 200      # longer tables (time series) show their head and link the full CSV
MAX_COLUMNS = 24    # wide tables (trajectories of a cloth) likewise
KIND_ORDER = ["convergence", "energy", "position", "dissipation", "workprecision", "stability", "trajectory",
              "advice"]
VERDICT_COLUMNS = {"verdict", "class", "status", "result", "pass", "passed", "outcome"}

CSS = """
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;max-width:1200px;margin:0 auto;padding:0 1.5em 3em;
color:#222;line-height:1.45}
h1{margin-bottom:.2em}h2{border-bottom:2px solid #444;padding-bottom:.2em;margin-top:2em}
h3{margin-top:1.6em}nav{background:#f4f4f4;padding:.6em 1em;border-radius:6px;font-size:.95em}
nav a{margin-right:.9em}table{border-collapse:collapse;margin:.6em 0;font-size:.88em}
th,td{border:1px solid #ccc;padding:.25em .55em;text-align:left;vertical-align:top}
th{background:#eee}td.num{text-align:right;font-variant-numeric:tabular-nums}
.scroll{overflow-x:auto;max-width:100%}.good{background:#e3f4e3}.bad{background:#fbe0dc;font-weight:bold}
.neutral{background:#fff6dc}.note{color:#555;font-size:.9em}.missing{border-left:4px solid #c90;
padding:.3em .8em;background:#fff8e6}figure{margin:1.2em 0 2em}figure img{max-width:100%;height:auto;
border:1px solid #ddd}figcaption{font-size:.9em;color:#444;max-width:60em}code{background:#f2f2f2;
padding:0 .25em}dl{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}dt{font-weight:bold}
dd{margin:0}.counts span{display:inline-block;margin-right:1.2em}
@media print{nav{display:none}figure{break-inside:avoid}}
"""


def cell(value, toned):
    tone = verdict_tone(value) if toned and isinstance(value, str) else None
    if tone:
        return f'<td class="{tone}">{TONE_SYMBOL[tone]} {esc(value)}</td>'
    numeric = isinstance(value, (int, float)) and not isinstance(value, bool)
    return f'<td class="num">{esc(value)}</td>' if numeric else f"<td>{esc(value)}</td>"


def html_table(columns, rows, verdict_columns=()):
    head = "".join(f"<th>{esc(c)}</th>" for c in columns)
    toned = [c in VERDICT_COLUMNS or c in verdict_columns for c in columns]
    body = "\n".join("<tr>" + "".join(cell(v, t) for t, v in zip(toned, row)) + "</tr>" for row in rows)
    return f'<div class="scroll"><table>\n<thead><tr>{head}</tr></thead>\n<tbody>\n{body}\n</tbody></table></div>'


def counts_line(counts):
    return '<p class="counts">' + "".join(
        f'<span class="{verdict_tone(k)}">{TONE_SYMBOL[verdict_tone(k)]} {esc(k)}: <b>{n}</b></span>'
        for k, n in counts) + "</p>"


def run_line(run):
    """The run a table comes from, as one line: id, command line, when it was published."""
    if run is None or run.id is None:
        return "Run: not recorded (the table's manifest has no run record)."
    parts = [f"Run <code>{esc(run.id)}</code>", f"<code>{esc(run.command_line)}</code>",
             f"published {esc(run.published)}"]
    if run.record.get("shard"):
        parts.append(f"shard {esc(run.record['shard'])}")
    if run.record.get("merged_from"):
        parts.append(f"merged from {len(run.record['merged_from'])} shards")
    return " · ".join(parts)


def runs_notice(runs):
    parts = [f'<p class="missing">⚠ {esc(w)}</p>' for w in runs.warnings]
    if len(runs.runs) > 1 and not runs.warnings:
        parts.append(f'<p class="note">The tables come from {len(runs.runs)} runs, at one revision and on the same '
                     "problems; each table names its run.</p>")
    return parts


def summary_section(summary, results, runs):
    parts = ['<section id="summary"><h2>Summary of verdicts</h2>']
    parts += runs_notice(runs)
    if summary.missing:
        listed = ", ".join(f"<code>{esc(m)}</code>" for m in summary.missing)
        parts.append(f'<p class="missing">Not in this results folder: {listed}. The figures and summaries that '
                     "need them are skipped.</p>")
    if summary.gates is not None:
        parts.append("<h3>Accuracy gates</h3>")
        if summary.gate_counts:
            parts.append(counts_line(summary.gate_counts))
        gates = summary.gates
        parts.append(html_table(gates.columns, [[r.get(c) for c in gates.columns] for r in gates.rows],
                                verdict_columns={summary.gate_column}))
    if summary.order_rows:
        parts.append("<h3>Observed orders of convergence</h3>")
        parts.append(counts_line(summary.order_counts))
        parts.append(html_table(summary.order_columns, summary.order_rows))
    else:
        parts.append("<p class=\"note\">No fitted orders (no <code>convergence_fits</code> table).</p>")
    if summary.drift_rows:
        parts.append("<h3>Energy drift classes</h3><p class=\"note\">At each problem's common step dt.</p>")
        parts.append(counts_line(summary.drift_counts))
        rows = [[p, dt] + classes for p, dt, classes in summary.drift_rows]
        parts.append(html_table(["problem", "dt"] + summary.drift_integrators, rows,
                                verdict_columns=set(summary.drift_integrators)))
    wall = results.manifest().get("wall_seconds")
    if wall is not None:
        parts.append(f'<p class="note">Study wall time: {esc(wall)} s.</p>')
    parts.append("</section>")
    return "\n".join(parts)


def file_links(results, table):
    """Links to the table's own files beside the report (../NAME.csv ...), only those that exist."""
    links = []
    for ext in ("csv", "md", "json"):
        name = f"{table.name}.{ext}"
        if os.path.isfile(os.path.join(results.folder, name)):
            links.append(f'<a href="../{esc(name)}">{ext.upper()}</a>')
    return " · ".join(links)


def table_section(results, table, runs):
    columns = table.columns[:MAX_COLUMNS]
    rows = table.rows[:MAX_ROWS]
    parts = [f'<section id="table-{esc(table.name)}"><h3>{esc(table.title)} <code>{esc(table.name)}</code></h3>']
    parts.append(f'<p class="note run">{run_line(runs.by_table.get(table.name))}</p>')
    links = file_links(results, table)
    shape = f"{len(table.rows)} rows, {len(table.columns)} columns"
    parts.append(f'<p class="note">{shape}{" — full table: " + links if links else ""}</p>')
    if len(table.rows) > MAX_ROWS or len(table.columns) > MAX_COLUMNS:
        parts.append(f'<p class="note">Showing the first {len(rows)} rows and {len(columns)} columns.</p>')
    for note in table.notes:
        parts.append(f'<p class="note">{esc(note)}</p>')
    rendered = html_table(columns, [[r.get(c) for c in columns] for r in rows])
    if len(table.rows) > 40:  # long tables fold, so the page stays readable
        rendered = f"<details><summary>show the table</summary>{rendered}</details>"
    parts.append(rendered + "</section>")
    return "\n".join(parts)


def tables_section(results, runs):
    parts = ['<section id="tables"><h2>Tables</h2>']
    parts += [table_section(results, results.tables[name], runs) for name in sorted(results.tables)]
    parts.append("</section>")
    return "\n".join(parts)


def figure_block(record):
    return (f'<figure id="fig-{esc(record.png[:-4])}"><img src="{esc(record.png)}" alt="{esc(record.title)}" '
            f'loading="lazy"><figcaption><b>{esc(record.title)}.</b> {esc(record.caption)} '
            f'<a href="{esc(record.png)}">PNG</a> · <a href="{esc(record.svg)}">SVG</a></figcaption></figure>')


def figures_section(records, notes):
    parts = ['<section id="figures"><h2>Figures</h2>']
    parts += [f'<p class="missing">{esc(n)}</p>' for n in notes]
    problems = sorted({r.problem for r in records})
    for problem in problems:
        parts.append(f'<h3 id="figures-{esc(problem)}">{esc(problem)}</h3>')
        mine = sorted((r for r in records if r.problem == problem), key=lambda r: KIND_ORDER.index(r.kind))
        parts += [figure_block(r) for r in mine]
    if not records:
        parts.append('<p class="note">No figures: no table holds plottable data.</p>')
    parts.append("</section>")
    return "\n".join(parts)


def runs_table(runs):
    rows = [[run.id or "not recorded", run.command_line, run.manifest.get("git_revision"), run.published or None,
             run.record.get("shard"), ", ".join(run.tables)] for run in runs.runs]
    return "<h3>Runs</h3>" + html_table(["run", "command line", "revision", "published", "shard", "tables"], rows)


def manifest_section(results, runs):
    m = results.manifest()
    parts = ['<section id="manifest"><h2>Manifest</h2><dl>']
    for key in ("tool", "git_revision", "libraries", "compiler", "command_line", "references", "wall_seconds"):
        if key in m:
            parts.append(f"<dt>{esc(key.replace('_', ' '))}</dt><dd><code>{esc(m[key])}</code></dd>")
    parts.append("</dl>")
    parts.append(runs_table(runs))
    integrators = [i for i in m.get("integrators") or [] if isinstance(i, dict)]
    if integrators:
        columns = sorted({k for i in integrators for k in i}, key=lambda k: (k != "name", k))
        parts.append("<h3>Integrators</h3>" + html_table(columns, [[i.get(c) for c in columns] for i in integrators]))
    problems = [p for p in m.get("problems") or [] if isinstance(p, dict)]
    if problems:
        columns = ["name", "description", "particles", "pinned", "forces", "t0", "scales", "run", "closed_form"]
        columns = [c for c in columns if any(c in p for p in problems)]
        parts.append("<h3>Problems</h3>" + html_table(columns, [[p.get(c) for c in columns] for p in problems]))
    parts.append("</section>")
    return "\n".join(parts)


def header(results):
    m = results.manifest()
    revision = esc(m.get("git_revision", "unknown revision"))
    return (f"<h1>odeval validation report</h1>\n<p class=\"note\">Revision <code>{revision}</code>"
            f"{' · ' + esc(m['libraries']) if m.get('libraries') else ''}</p>")


def navigation(results):
    links = ['<a href="#summary">Summary</a>', '<a href="#tables">Tables</a>']
    links += [f'<a href="#table-{esc(n)}">{esc(n)}</a>' for n in sorted(results.tables)]
    links += ['<a href="#figures">Figures</a>', '<a href="#manifest">Manifest</a>']
    return "<nav>" + " ".join(links) + "</nav>"


def render_html(results, summary, records, notes, runs):
    body = "\n".join([header(results), navigation(results), summary_section(summary, results, runs),
                      tables_section(results, runs), figures_section(records, notes), manifest_section(results, runs)])
    page = ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>odeval report</title>\n<style>{CSS}</style>\n</head>\n<body>\n{body}\n</body>\n</html>\n")
    return page
