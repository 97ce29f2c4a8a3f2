"""The verdicts a reader wants first, gathered once for the HTML page and the
Markdown summary: fitted orders against theory, drift classes, gates."""

from collections import Counter
from dataclasses import dataclass, field

from .fig_drift import common_dt
from .figure_common import integrators_of, problems_of

GATE_VERDICT_COLUMNS = ("verdict", "status", "result", "pass", "passed", "outcome")


@dataclass
class Summary:
    order_columns: list = field(default_factory=list)
    order_rows: list = field(default_factory=list)      # list of lists of cells
    order_counts: list = field(default_factory=list)    # (verdict, count)
    drift_integrators: list = field(default_factory=list)
    drift_rows: list = field(default_factory=list)      # (problem, dt, [class or None per integrator])
    drift_counts: list = field(default_factory=list)
    gates: object = None                                # the gates Table, when present
    gate_column: str = None
    gate_counts: list = field(default_factory=list)
    missing: list = field(default_factory=list)


def order_summary(summary, fits, integrators):
    wanted = ["problem", "integrator", "precision", "order", "order_velocity", "expected_order", "verdict_code", "adequacy_code",
              "verdict", "adequacy"]
    summary.order_columns = [c for c in wanted if c in fits.columns]
    rows = sorted(fits.rows, key=lambda r: (str(r.get("problem")), integrators.sort_key(r.get("integrator"))))
    summary.order_rows = [[r.get(c) for c in summary.order_columns] for r in rows]
    # Counted by the machine-readable code; a table without one (an older odeval) counts as "—".
    coded = "verdict_code" in fits.columns
    summary.order_counts = sorted(Counter(str(r.get("verdict_code")) if coded else "—" for r in rows).items())


def drift_summary(summary, drift, integrators):
    summary.drift_integrators = integrators_of(drift.rows, integrators)
    counts = Counter()
    for problem in problems_of(drift):
        rows = drift.rows_where(problem=problem)
        dt = common_dt(rows)
        at_dt = {r.get("integrator"): r.get("class") for r in rows if r.get("dt") == dt}
        summary.drift_rows.append((problem, dt, [at_dt.get(n) for n in summary.drift_integrators]))
        counts.update(str(c) for c in at_dt.values() if c is not None)
    summary.drift_counts = sorted(counts.items())


def gate_summary(summary, gates):
    summary.gates = gates
    summary.gate_column = next((c for c in GATE_VERDICT_COLUMNS if c in gates.columns), None)
    if summary.gate_column:
        summary.gate_counts = sorted(Counter(str(r.get(summary.gate_column)) for r in gates.rows).items())


def build_summary(results, integrators):
    summary = Summary(missing=results.missing())
    if results.get("convergence_fits"):
        order_summary(summary, results.get("convergence_fits"), integrators)
    if results.get("drift"):
        drift_summary(summary, results.get("drift"), integrators)
    if results.get("gates"):
        gate_summary(summary, results.get("gates"))
    return summary
