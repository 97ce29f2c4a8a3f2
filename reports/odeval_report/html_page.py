"""The HTML report: index.html opens on the answer (a matrix of problems by integrators, each cell
the verdicts that matter, each verdict a link to its evidence), then one section per problem with
its verdict rows beside its figures and animations; tables.html holds every raw table (with links
to its CSV, Markdown and JSON) and the manifest. Inline CSS, figures beside the pages by relative
links, no scripts."""

import html
import os

from .float_floor import best_floor, float_drift_classes, float_floors, sci
from .text import esc
from .verdicts import TONE_MEANING, TONE_SYMBOL, older_tables, tone_counts

TABLES_PAGE = "tables.html"
MAX_ROWS = 200      # longer tables (time series) show their head and link the full CSV
MAX_COLUMNS = 24    # wide tables (trajectories of a cloth) likewise
KIND_ORDER = ["animation", "trajectory", "convergence", "energy", "position", "dissipation", "stability",
              "workprecision", "advice"]
# Gates say pass or fail as a code of their own.
GATE_CODES = {"pass": "good", "passed": "good", "fail": "bad", "failed": "bad"}
VERDICT_KINDS = [("order", "p", "fitted order of convergence against the scheme's"),
                 ("drift", "E", "energy drift class at the common dt, against the class theory expects"),
                 ("stability", "dt", "largest stable dt against the linear theory's limit")]

CSS = """
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;max-width:1400px;margin:0 auto;padding:0 1.2em 3em;
color:#222;line-height:1.4}
h1{margin:.4em 0 .1em;font-size:1.6em}h2{border-bottom:2px solid #444;padding-bottom:.15em;margin-top:1.8em}
h3{margin-top:1.3em}nav{background:#f4f4f4;padding:.45em .9em;border-radius:6px;font-size:.92em}
nav a{margin-right:.7em}table{border-collapse:collapse;margin:.5em 0;font-size:.86em}
th,td{border:1px solid #ccc;padding:.2em .45em;text-align:left;vertical-align:top}
th{background:#eee}td.num{text-align:right;font-variant-numeric:tabular-nums}
.scroll{overflow-x:auto;max-width:100%}
.good{background:#dff2df}.bad{background:#fbd9d3;font-weight:bold}.neutral{background:#fff3cf}
.absent{background:#f3f3f3;color:#777}
.note{color:#555;font-size:.9em}.missing{border-left:4px solid #c90;padding:.3em .8em;background:#fff8e6}
table.glance{font-size:.68em;line-height:1.25}table.glance td{padding:0}table.glance th{padding:.15em .3em}
table.glance thead th{font-size:.92em;max-width:7em;word-break:break-word}table.glance th.problem{max-width:8em}table.glance th.problem a{white-space:normal}
table.glance a{display:block;padding:0 .3em;color:#111;text-decoration:none;white-space:nowrap}
table.glance a:hover{text-decoration:underline}.kind{color:#555;font-size:.85em;margin-right:.25em}
.legend span{display:inline-block;margin-right:1em;padding:0 .4em}
.problem-body{display:flex;flex-wrap:wrap;gap:1.2em;align-items:flex-start}
.verdicts{flex:0 1 30em;position:sticky;top:.5em}.evidence{flex:1 1 44em;min-width:0}
.verdicts td{font-size:.95em}.verdicts tbody th{max-width:8em}
figure{margin:0 0 1.6em}figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.88em;color:#444;max-width:60em}code{background:#f2f2f2;padding:0 .25em}
dl{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}dt{font-weight:bold}dd{margin:0}
.counts span{display:inline-block;margin-right:1.2em}
@media print{nav{display:none}figure{break-inside:avoid}.verdicts{position:static}}
"""


def page(title, body):
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            f"<title>{esc(title)}</title>\n<style>{CSS}</style>\n</head>\n<body>\n{body}\n</body>\n</html>\n")


def attr(text):
    return html.escape(str(text), quote=True)


def cell(value, tone=None):
    if tone:
        return f'<td class="{tone}">{TONE_SYMBOL[tone]} {esc(value)}</td>'
    numeric = isinstance(value, (int, float)) and not isinstance(value, bool)
    return f'<td class="num">{esc(value)}</td>' if numeric else f"<td>{esc(value)}</td>"


def html_table(columns, rows, tones=None):
    """tones(column, value) -> a tone or None, for cells that carry a code."""
    head = "".join(f"<th>{esc(c)}</th>" for c in columns)
    body = "\n".join("<tr>" + "".join(cell(v, tones(c, v) if tones else None) for c, v in zip(columns, row))
                     + "</tr>" for row in rows)
    return f'<div class="scroll"><table>\n<thead><tr>{head}</tr></thead>\n<tbody>\n{body}\n</tbody></table></div>'


def gate_tones(column, value):
    return GATE_CODES.get(value) if column in ("verdict", "status", "result", "outcome") else None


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


def header(results, subtitle=""):
    m = results.manifest()
    revision = esc(m.get("git_revision", "unknown revision"))
    return (f"<h1>odeval validation report{esc(subtitle)}</h1>\n<p class=\"note\">Revision <code>{revision}</code>"
            f"{' · ' + esc(m['libraries']) if m.get('libraries') else ''}</p>")


# ---------------------------------------------------------------- index.html: the answer first

def problem_id(problem):
    return f"problem-{problem}"


def glance_link(kind_label, verdict):
    title = verdict.text + (f": {verdict.detail}" if verdict.detail else "")
    return (f'<a class="{verdict.tone}" href="#{attr(verdict.anchor)}" title="{attr(title)}">'
            f'<span class="kind">{kind_label}</span>{verdict.symbol}{" " + esc(short_text(verdict)) if short_text(verdict) != verdict.symbol else ""}</a>')


def short_text(verdict):
    """What fits in a matrix cell: the number where there is one, else the verdict's words."""
    return verdict.short or verdict.text


def glance_cell(cell):
    if cell is None:
        return '<td class="absent"></td>'
    lines = [glance_link(label, getattr(cell, kind)) for kind, label, _ in VERDICT_KINDS
             if getattr(cell, kind) is not None]
    return "<td>" + "".join(lines) + "</td>"


def tone_legend():
    return ('<p class="legend note">' + "".join(f'<span class="{t}">{TONE_SYMBOL[t]} {esc(m)}</span>'
                                                 for t, m in TONE_MEANING.items()) + "</p>")


def counts_line(counts):
    parts = []
    for kind, label, _ in VERDICT_KINDS:
        tones = counts.get(kind)
        if tones:
            text = ", ".join(f"{TONE_SYMBOL[t]} {tones[t]}" for t in TONE_SYMBOL if t in tones)
            parts.append(f"<span><b>{label}</b>: {text}</span>")
    return '<p class="counts">' + "".join(parts) + "</p>" if parts else ""


def glance_section(results, matrix, integrators, notes, runs, summary):
    parts = ['<section id="glance"><h2>At a glance</h2>']
    parts += runs_notice(runs)
    older = older_tables(results)
    if older:
        said = "; ".join(f"the table <code>{esc(name)}</code> is from an older odeval: it has no "
                         + ", ".join(f"<code>{esc(c)}</code>" for c in columns) for name, columns in older)
        parts.append(f'<p class="missing">⚠ {said[0].upper()}{said[1:]}. Their verdicts show as “—”.</p>')
    if summary.missing:
        listed = ", ".join(f"<code>{esc(m)}</code>" for m in summary.missing)
        parts.append(f'<p class="missing">Not in this results folder: {listed}. The figures and verdicts that '
                     "need them are skipped.</p>")
    parts += [f'<p class="missing">{esc(n)}</p>' for n in notes]
    if matrix:
        names = sorted({n for cells in matrix.values() for n in cells}, key=integrators.sort_key)
        kinds = "; ".join(f"<b>{label}</b>: {what}" for _, label, what in VERDICT_KINDS)
        parts.append(f'<p class="note">Each cell: {kinds}. Each verdict links to its evidence.</p>')
        parts.append(tone_legend())
        parts.append(counts_line(tone_counts(matrix)))
        head = '<th>problem</th>' + "".join(f"<th>{breakable(n)}</th>" for n in names)
        rows = []
        for problem, cells in matrix.items():
            rows.append(f'<tr><th class="problem"><a href="#{attr(problem_id(problem))}">{esc(problem)}</a></th>'
                        + "".join(glance_cell(cells.get(n)) for n in names) + "</tr>")
        parts.append(f'<div class="scroll"><table class="glance"><thead><tr>{head}</tr></thead>\n<tbody>\n'
                     + "\n".join(rows) + "\n</tbody></table></div>")
    else:
        parts.append('<p class="note">No verdicts: the folder has none of convergence_fits, drift, stability.</p>')
    parts += float_section(results, integrators)
    if summary.gates is not None:
        gates = summary.gates
        column = next((c for c in ("verdict", "status", "result", "outcome") if c in gates.columns), None)
        passed = sum(1 for r in gates.rows if GATE_CODES.get(r.get(column)) == "good")
        failed = sum(1 for r in gates.rows if GATE_CODES.get(r.get(column)) == "bad")
        parts.append(f'<h3 id="gates">Accuracy gates</h3><p class="counts"><span class="good">✓ pass: <b>{passed}'
                     f'</b></span><span class="bad">✗ fail: <b>{failed}</b></span></p>')
        parts.append(html_table(gates.columns, [[r.get(c) for c in gates.columns] for r in gates.rows], gate_tones))
    wall = results.manifest().get("wall_seconds")
    if wall is not None:
        parts.append(f'<p class="note">Study wall time: {esc(wall)} s.</p>')
    parts.append("</section>")
    return "\n".join(parts)


def float_section(results, integrators):
    """Per problem, the best error float can reach, and each method's smallest error in float."""
    floors = float_floors(results.get("convergence_fits"))
    if not floors:
        return []
    drift = float_drift_classes(results.get("drift"))
    names = sorted({n for f in floors.values() for n in f}, key=integrators.sort_key)
    head = "<th>problem</th><th>best in float</th>" + "".join(f"<th>{breakable(n)}</th>" for n in names)
    rows = []
    for problem, by_integrator in floors.items():
        best = best_floor(by_integrator)
        cells = []
        for n in names:
            f = by_integrator.get(n)
            if f is None:
                cells.append('<td class="absent"></td>')
                continue
            mark = " ↑" if f.turns_up else ""
            energy = drift.get(problem, {}).get(n)
            energy = f'<br><span class="note">E {esc(energy)}</span>' if energy else ""
            cells.append(f'<td title="smallest error {f.error:.3g} at dt = {f.dt:.3g}">{sci(f.error)}'
                         f'<br><span class="note">dt {sci(f.dt)}{mark}</span>{energy}</td>')
        rows.append(f'<tr><th class="problem"><a href="#{attr(problem_id(problem))}">{esc(problem)}</a></th>'
                    f'<td><b>{sci(best.error)}</b><br><span class="note">{esc(best.integrator)}, dt {sci(best.dt)}'
                    f'</span></td>' + "".join(cells) + "</tr>")
    return ['<h3 id="float">In float, as game engines step</h3>',
            '<p class="note">The smallest position error / L each method reaches stepping in float (the problem '
            "rounded to float, measured against the same double reference), at the dt given. ↑: a finer dt "
            "measured more, so this is float's floor, where rounding overtakes truncation; without ↑ the floor "
            "lies below the finest dt run. E: the energy drift's class in float, at the drift study's dt, judged "
            "at float's rounding level.</p>",
            f'<div class="scroll"><table class="glance float"><thead><tr>{head}</tr></thead>\n<tbody>\n'
            + "\n".join(rows) + "\n</tbody></table></div>"]


def verdict_cell(verdict):
    if verdict is None:
        return "<td></td>"
    detail = f"<br><span class=\"note\">{esc(verdict.detail)}</span>" if verdict.detail else ""
    return f'<td id="{attr(verdict.anchor)}" class="{verdict.tone}">{verdict.symbol} {esc(verdict.text)}{detail}</td>'


def breakable(name):
    """A name that may break after its '-', ':' and ',' (xpbd:substeps=10,iterations=1) in a narrow column."""
    return esc(name).replace("-", "-<wbr>").replace(":", ":<wbr>").replace(",", ",<wbr>")


def verdict_rows(cells):
    head = "<th>integrator</th>" + "".join(f"<th>{label}</th>" for _, label, _ in VERDICT_KINDS)
    rows = ["<tr><th>" + breakable(name) + "</th>" + "".join(verdict_cell(getattr(c, kind)) for kind, _, _ in VERDICT_KINDS)
            + "</tr>" for name, c in cells.items()]
    return f'<table><thead><tr>{head}</tr></thead><tbody>' + "\n".join(rows) + "</tbody></table>"


def figure_block(record):
    rid = attr(f"fig-{os.path.splitext(record.png)[0]}")
    if record.kind == "animation":
        links = f'<a href="{attr(record.png)}">GIF</a>' + (f' · <a href="{attr(record.mp4)}">MP4</a>'
                                                            if record.mp4 else "")
    else:
        links = f'<a href="{attr(record.png)}">PNG</a> · <a href="{attr(record.svg)}">SVG</a>'
    return (f'<figure id="{rid}"><img src="{attr(record.png)}" alt="{attr(record.title)}">'
            f'<figcaption><b>{esc(record.title)}.</b> {esc(record.caption)} {links}</figcaption></figure>')


def problem_section(problem, cells, records, scales):
    parts = [f'<section id="{attr(problem_id(problem))}" class="problem"><h2>{esc(problem)}</h2>']
    if scales.description(problem):
        parts.append(f'<p class="note">{esc(scales.description(problem))}</p>')
    parts.append('<div class="problem-body">')
    if cells:
        parts.append('<div class="verdicts"><h3>Verdicts</h3>' + verdict_rows(cells)
                     + '<p class="note"><a href="#glance">back to the matrix</a> · '
                     f'<a href="{TABLES_PAGE}">the tables</a></p></div>')
    mine = sorted((r for r in records if r.problem == problem), key=lambda r: KIND_ORDER.index(r.kind)
                  if r.kind in KIND_ORDER else len(KIND_ORDER))
    parts.append('<div class="evidence">' + ("\n".join(figure_block(r) for r in mine) or
                                             '<p class="note">No figures for this problem.</p>') + "</div>")
    parts.append("</div></section>")
    return "\n".join(parts)


def navigation_index(problems):
    links = ['<a href="#glance">At a glance</a>', '<a href="#problems">Problems</a>']
    links += [f'<a href="{TABLES_PAGE}">Tables</a>', f'<a href="{TABLES_PAGE}#manifest">Manifest</a>']
    return "<nav>" + " ".join(links) + "</nav>"


def render_index(results, matrix, integrators, summary, records, notes, runs, scales):
    problems = sorted(set(matrix) | {r.problem for r in records}, key=str)
    body = [header(results), navigation_index(problems),
            glance_section(results, matrix, integrators, notes, runs, summary)]
    body.append('<section id="problems"><h2>Problems</h2><p class="note">'
                + " · ".join(f'<a href="#{attr(problem_id(p))}">{esc(p)}</a>' for p in problems) + "</p></section>")
    body += [problem_section(p, matrix.get(p, {}), records, scales) for p in problems]
    return page("odeval report", "\n".join(body))


# ---------------------------------------------------------------- tables.html: the raw tables

def file_links(results, table):
    """Links to the table's own files beside the report (../NAME.csv ...), only those that exist."""
    links = []
    for ext in ("csv", "md", "json"):
        name = f"{table.name}.{ext}"
        path = os.path.join(results.folder, name)
        if os.path.isfile(path):
            links.append(f'<a href="../{attr(name)}">{ext.upper()}</a> ({size_text(os.path.getsize(path))})')
    return " · ".join(links)


def size_text(size):
    for unit, scale in (("MB", 1 << 20), ("kB", 1 << 10)):
        if size >= scale:
            return f"{size / scale:.3g} {unit}"
    return f"{size} B"


def table_section(results, table, runs):
    columns = table.columns[:MAX_COLUMNS]
    rows = table.rows[:MAX_ROWS]
    parts = [f'<section id="table-{attr(table.name)}"><h3>{esc(table.title)} <code>{esc(table.name)}</code></h3>']
    parts.append(f'<p class="note run">{run_line(runs.by_table.get(table.name))}</p>')
    links = file_links(results, table)
    shape = f"{len(table.rows)} rows, {len(table.columns)} columns"
    parts.append(f'<p class="note">{shape}{" — full table: " + links if links else ""}</p>')
    if len(table.rows) > MAX_ROWS or len(table.columns) > MAX_COLUMNS:
        parts.append(f'<p class="note">Showing the first {len(rows)} rows and {len(columns)} columns.</p>')
    for note in table.notes:
        parts.append(f'<p class="note">{esc(note)}</p>')
    rendered = html_table(columns, [[r.get(c) for c in columns] for r in rows],
                          gate_tones if table.name == "gates" else None)
    if len(table.rows) > 40:  # long tables fold, so the page stays readable
        rendered = f"<details><summary>show the table</summary>{rendered}</details>"
    parts.append(rendered + "</section>")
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


def render_tables(results, runs):
    links = ['<a href="index.html">At a glance</a>']
    links += [f'<a href="#table-{attr(n)}">{esc(n)}</a>' for n in sorted(results.tables)]
    links.append('<a href="#manifest">Manifest</a>')
    body = [header(results, ": tables"), "<nav>" + " ".join(links) + "</nav>", '<section id="tables"><h2>Tables</h2>']
    body += runs_notice(runs)
    body += [table_section(results, results.tables[name], runs) for name in sorted(results.tables)]
    body += ["</section>", manifest_section(results, runs)]
    return page("odeval report: tables", "\n".join(body))
