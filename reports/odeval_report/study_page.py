"""docs/study.md: what the default study shows, generated from its own tables.

The page is replaced, never appended to, each time the study is re-measured;
its header names the run, the revision, the machine and the date, so a
reader can tell which measurement the figures are. Standard library only
(no matplotlib): it reads the tables, never re-runs any physics.
"""

import datetime
import os
import platform

from .float_floor import best_floor, double_rows, float_floors, sci
from .tables import finite_number
from .text import md_cell
from .verdicts import ADEQUACY_CODES, ORDER_CODES, STABILITY_CODES, TONE_SYMBOL, order_verdict

def md_table(columns, rows):
    lines = ["| " + " | ".join(md_cell(c) for c in columns) + " |",
             "|" + "|".join("---" for _ in columns) + "|"]
    lines += ["| " + " | ".join(md_cell(v) for v in row) + " |" for row in rows]
    return "\n".join(lines)


def number(value, digits=3):
    v = finite_number(value)
    if v is None:
        return "—"
    if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e5):
        return f"{v:.{digits - 1}e}"
    return f"{v:.{digits}g}"


def ordered(values):
    """Distinct values in order of first appearance (the study's own order)."""
    seen = []
    for v in values:
        if v is not None and v not in seen:
            seen.append(v)
    return seen


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine_text():
    return f"{cpu_model()}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def matrix(table, cell, problems=None):
    """Problems by integrators: cell(rows of one problem and integrator) -> text."""
    problems = problems or ordered(table.values("problem"))
    integrators = ordered(table.values("integrator"))
    rows = []
    for p in problems:
        row = [p]
        for i in integrators:
            found = table.rows_where(problem=p, integrator=i)
            row.append(cell(found) if found else "")
        rows.append(row)
    return md_table(["problem"] + integrators, rows)


def fit_cell(rows):
    """The fitted order and its verdict's symbol, from the row's verdict_code."""
    r = rows[0]
    verdict = order_verdict(r)
    order = finite_number(r.get("order"))
    if order is None:
        return f"{verdict.symbol} ({verdict.text})"
    text = f"{order:.2f} {verdict.symbol}"
    return text if verdict.tone == "good" else f"**{text}** (expected {r.get('expected_order')})"


def code_counts(table, column, names):
    counts = {}
    for code in table.values(column):
        counts[code] = counts.get(code, 0) + 1
    return ", ".join(f"{names.get(code, code)}: {n}" for code, n in sorted(counts.items(), key=lambda kv: str(kv[0])))


def fits_section(fits):
    order_names = {code: text for code, (_, text) in ORDER_CODES.items()}
    adequacy_names = {code: (text or "adequate") for code, text in ADEQUACY_CODES.items()}
    out = ["## Fitted orders", "",
           "The slope of log(position error) against log(dt) over each ladder's asymptotic range, at most its "
           f"four finest points ([studies.md](studies.md)). {TONE_SYMBOL['good']}: within 0.3 of the order the "
           f"theory gives for the scheme on that problem, or exact to rounding ([integrators.md](integrators.md)); "
           f"{TONE_SYMBOL['bad']}: not; {TONE_SYMBOL['neutral']}: no verdict (no asymptotic range, or not "
           "measured). Each mark is the table's `verdict_code`.", "",
           matrix(fits, fit_cell), "",
           "Verdicts: " + code_counts(fits, "verdict_code", order_names) + ".", "",
           "References: " + code_counts(fits, "adequacy_code", adequacy_names) +
           " (adequate: every fitted error is above 100 times the reference's measured error).", ""]
    inadequate = [r for r in fits.rows if r.get("adequacy_code") == "inadequate"]
    if inadequate:
        out += ["Where a reference could not resolve every point (those points are left out of the fit, "
                "and the `left_out` column of `convergence_fits` says so):", ""]
        out += [f"- {r['problem']}, {r['integrator']}: {r['adequacy'].split(': ', 1)[-1]}" for r in inadequate]
        out.append("")
    return out


def references_section(fits):
    rows = []
    for p in ordered(fits.values("problem")):
        r = fits.rows_where(problem=p)[0]
        rows.append([p, r.get("reference"), number(r.get("reference_error")), r.get("reference_error_method")])
    return ["## References and their measured errors", "",
            "Every error above is judged against the reference below, whose own global position error is "
            "measured, not assumed ([references.md](references.md)).", "",
            md_table(["problem", "reference", "measured error", "measured by"], rows), ""]


def drift_cell(rows):
    return " / ".join(ordered(str(r.get("class")) for r in rows))


def drift_section(drift):
    return ["## Energy drift", "",
            "The class of each run's relative energy error over its span ([drift.md](drift.md)), one entry "
            "per distinct class over the dt the study runs.", "",
            matrix(drift, drift_cell), ""]


def stability_cell(rows):
    r = rows[0]
    measured = r.get("largest_stable_dt")
    theory = finite_number(r.get("theoretical_dt"))
    if theory is None:
        theory = finite_number(r.get("linear_dt"))
    text = number(measured) if finite_number(measured) is not None else str(measured or "—")
    if theory is not None:
        text += f" ({number(theory)})"
    if r.get("islands"):
        text += f"; islands {r['islands']}"
    tone = STABILITY_CODES.get(r.get("verdict_code"), ("absent", ""))[0]
    return f"{text} {TONE_SYMBOL[tone]}"


def stability_section(stability):
    return ["## Largest stable dt", "",
            "The largest dt below which every dt is stable, in the problem's time unit, with the linear "
            "theory's limit in brackets where there is one, and the stable stretches above it "
            f"([stability.md](stability.md)); the mark is the table's `verdict_code` ({TONE_SYMBOL['good']}: "
            f"as the theory or stable to the search's end, {TONE_SYMBOL['bad']}: below it or unstable, "
            f"{TONE_SYMBOL['neutral']}: no theory or not bisected).", "",
            matrix(stability, stability_cell), ""]


FRAME_TIME = 1 / 60
# The methods a game developer weighs at the frame time on a stiff cloth.
FRAME_TIME_METHODS = ("xpbd", "xpbd:substeps=10,iterations=1", "implicit-euler", "implicit-euler-linear",
                      "implicit-euler-linear-full")


def frame_time_section(workprecision, stability, problem="cloth-stiff"):
    """The stiff cloth at dt = 1/60 s: each method's error, whether it stays stable there, and its
    work, beside CVODE BDF at its tolerances (from the work-precision and stability tables)."""
    rows = [r for r in workprecision.rows_where(problem=problem)]
    if not rows:
        return []
    stable = {}
    if stability:
        stable = {r.get("integrator"): r.get("stable_at_frame_time") for r in stability.rows_where(problem=problem)}
    at_frame = [r for r in rows if r.get("kind") == "integrator" and finite_number(r.get("dt")) is not None
                and abs(r["dt"] - FRAME_TIME) <= 1e-12 and r.get("method") in FRAME_TIME_METHODS]
    at_frame.sort(key=lambda r: FRAME_TIME_METHODS.index(r["method"]))
    table = [[r["method"], "dt = 1/60 s", number(r.get("error_position")), r.get("force_evaluations"),
              r.get("linear_solves"), number(r.get("work")),
              {True: "yes", False: "no"}.get(stable.get(r["method"]), "—"), r.get("status")] for r in at_frame]
    table += [[r["method"], f"tolerance {number(r.get('tolerance'))}", number(r.get("error_position")),
               r.get("force_evaluations"), r.get("linear_solves"), number(r.get("work")), "—", r.get("status")]
              for r in rows if r.get("kind") == "reference" and str(r.get("method", "")).startswith("cvode-bdf")]
    return ["## The stiff cloth at the frame time", "",
            f"`{problem}` stepped at the frame time of a 60 Hz game: each method's largest position error "
            "over the span (of the length scale), its force evaluations and linear solves, its work (force "
            "evaluations plus the measured cost of its linear algebra, [metrics.md](metrics.md#cost)), and "
            "whether a run at dt = 1/60 s stays stable; CVODE BDF at each tolerance of the work-precision "
            "sweep beside them ([xpbd.md](xpbd.md)). xpbd's work counts each constraint sweep as one force "
            "evaluation, unmeasured: a sweep takes longer than a spring-force evaluation "
            "([performance.md](performance.md#xpbd) measures by how much), so its work is a lower bound.", "",
            md_table(["method", "step", "error", "force evaluations", "linear solves", "work",
                      "stable at 1/60 s", "status"], table), ""]


def header(results, generated_at):
    m = results.manifest()
    fits = results.get("convergence_fits")
    run = (fits.manifest.get("run") or {}) if fits else {}
    phases = m.get("phase_seconds") or {}
    phase_text = ", ".join(f"{k} {number(v)} s" for k, v in phases.items() if finite_number(v) is not None)
    lines = ["# What the default study shows", "",
             "<!-- Generated by scripts/study-page from the tables of `odeval study`; replaced when re-measured. "
             "Do not edit by hand. -->", "",
             f"Measured {generated_at:%Y-%m-%d %H:%M} UTC on {machine_text()}; revision "
             f"`{m.get('git_revision', 'unknown')}`, run `{run.get('id', 'not recorded')}`."]
    if finite_number(m.get("wall_seconds")) is not None:
        lines.append(f"The studies took {number(m['wall_seconds'])} s" + (f" ({phase_text})." if phase_text else "."))
    return lines + [""]


def float_section(fits):
    """Each problem's smallest float error per method (the float runs of the study)."""
    floors = float_floors(fits)
    if not floors:
        return []
    names = ordered(n for f in floors.values() for n in f)
    rows = []
    for problem, by_integrator in floors.items():
        best = best_floor(by_integrator)
        cells = [(f"{sci(f.error)} at {sci(f.dt)}" + (" ↑" if f.turns_up else "")) if f else ""
                 for f in (by_integrator.get(n) for n in names)]
        rows.append([problem, f"**{sci(best.error)}** ({best.integrator})"] + cells)
    return ["## In float", "",
            "The smallest position error / L each method reached stepping in float, and the dt of it; ↑: a finer "
            "dt measured more, so it is float's floor ([precision.md](precision.md)). The float ladder goes on "
            "halving past the problem's until the error turns upward.", "",
            md_table(["problem", "best in float"] + names, rows), ""]


def render_study_page(results, generated_at=None):
    generated_at = generated_at or datetime.datetime.now(datetime.timezone.utc)
    out = header(results, generated_at)
    fits = double_rows(results.get("convergence_fits"))
    if fits:
        out += fits_section(fits) + float_section(results.get("convergence_fits")) + references_section(fits)
    drift = double_rows(results.get("drift"))
    if drift:
        out += drift_section(drift)
    stability = double_rows(results.get("stability"))
    if stability:
        out += stability_section(stability)
    workprecision = double_rows(results.get("workprecision"))
    if workprecision:
        out += frame_time_section(workprecision, stability)
    return "\n".join(out).rstrip() + "\n"
