"""The verdicts of each problem and integrator, read from the tables' machine-readable codes
(convergence_fits.verdict_code and adequacy_code, drift.class, status_code and expected_class,
stability.verdict_code), never from their sentences.

Each verdict has a tone (good, bad, neutral, absent) shown by a colour AND a symbol, so a
greyscale print and a colour-blind reader tell them apart. A table written by an older odeval,
without the code column, gives "—" and a note naming the table and the column."""

from dataclasses import dataclass

from .fig_drift import common_dt
from .float_floor import precision_of
from .tables import finite_number

TONE_SYMBOL = {"good": "✓", "bad": "✗", "neutral": "•", "absent": "—"}
TONE_MEANING = {"good": "as the theory says (or better)", "bad": "against the theory, or unusable",
                "neutral": "no verdict either way (no theory, not measured)", "absent": "no code in the table"}

# code -> (tone, words a reader sees)
ORDER_CODES = {
    "as_theory": ("good", "order as theory"),
    "exact_to_rounding": ("good", "exact to rounding"),
    "differs": ("bad", "order differs"),
    "below_reference": ("neutral", "below the reference's error"),
    "no_asymptotic_range": ("neutral", "no asymptotic range"),
    "not_measured": ("neutral", "not measured"),
}
ADEQUACY_CODES = {"adequate": None, "inadequate": "reference inadequate at some dt",
                  "unmeasured": "reference error unmeasured", "reference_failed": "reference failed"}
STABILITY_CODES = {
    "as_theory": ("good", "limit as theory"),
    "above_theory": ("good", "stable beyond the theory's limit"),
    "below_theory": ("bad", "limit below theory"),
    "no_theory": ("neutral", "no theoretical limit"),
    "unstable": ("bad", "unstable at every dt"),
    "not_bisected": ("neutral", "not bisected"),
    "no_limit_found": ("good", "no limit found"),
}
DRIFT_CLASSES = ("bounded", "secular", "exponential", "diverged")
DRIFT_STATUS = ("ok", "diverged", "failed")

CODE_COLUMNS = {"convergence_fits": ["verdict_code", "adequacy_code"], "stability": ["verdict_code"],
                "drift": ["status_code", "expected_class"]}


@dataclass
class Verdict:
    tone: str          # good | bad | neutral | absent
    text: str          # a few words
    detail: str = ""   # a number: the fitted order, the stable dt, ...
    anchor: str = ""   # the id of the evidence in the problem's section
    short: str = ""    # what fits in a cell of the matrix (the number, or a word)

    @property
    def symbol(self):
        return TONE_SYMBOL[self.tone]


ABSENT = Verdict("absent", "—")


def older_tables(results):
    """(table, [missing code columns]) for each table written before the codes existed."""
    found = []
    for name, columns in CODE_COLUMNS.items():
        table = results.get(name)
        if table is not None:
            missing = [c for c in columns if c not in table.columns]
            if missing:
                found.append((name, missing))
    return found


def anchor(kind, problem, integrator):
    return f"{kind}-{problem}-{integrator}"


def number(value, digits=4):
    """Compact: 0.0811, 2571, 1.3e-4 (no padded exponent: the matrix's cells are narrow)."""
    v = finite_number(value)
    if v is None:
        return ""
    if 1e-3 <= abs(v) < 1e5 or v == 0:
        return f"{v:.{digits}g}"
    mantissa, exponent = f"{v:.{digits - 2}e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def order_verdict(row, has_code=True):
    if row is None:
        return None
    a = anchor("order", row.get("problem"), row.get("integrator"))
    if not has_code or row.get("verdict_code") not in ORDER_CODES:
        return Verdict("absent", "—", anchor=a)
    tone, text = ORDER_CODES[row["verdict_code"]]
    order = finite_number(row.get("order"))
    detail = f"p = {order:.2f}" if order is not None else ""
    # The cell's "p" label says what the number is.
    short = {"as_theory": f"{order:.2f}" if order is not None else "as theory",
             "differs": f"{order:.2f} ≠ {row.get('expected_order')}" if order is not None else "differs",
             "exact_to_rounding": "exact", "below_reference": "below ref.", "no_asymptotic_range": "no range",
             "not_measured": "not measured"}[row["verdict_code"]]
    expected = row.get("expected_order")
    if expected is not None and detail:
        detail += f" (theory {expected})"
    adequacy = ADEQUACY_CODES.get(row.get("adequacy_code"))
    if adequacy:
        detail = (detail + "; " if detail else "") + adequacy
        short += " ⚠"
    return Verdict(tone, text, detail, a, short)


def drift_verdict(row, has_code=True):
    if row is None:
        return None
    a = anchor("drift", row.get("problem"), row.get("integrator"))
    status = row.get("status_code") if has_code else None
    cls = row.get("class")
    if status in ("diverged", "failed"):
        return Verdict("bad", f"run {status}", "", a, status)
    if cls not in DRIFT_CLASSES:
        return Verdict("absent", "—", anchor=a)
    if not has_code:
        return Verdict("absent", cls, "no expected class in this table", a)
    expected = row.get("expected_class") or None
    if expected is None:
        tone = "bad" if cls in ("exponential", "diverged") else "neutral"
        return Verdict(tone, cls, "no expected class", a)
    if cls == expected:
        return Verdict("good", cls, "as theory", a)
    return Verdict("bad", cls, f"theory: {expected}", a)


def stability_verdict(row, has_code=True):
    if row is None:
        return None
    a = anchor("stability", row.get("problem"), row.get("integrator"))
    code = row.get("verdict_code") if has_code else None
    if code not in STABILITY_CODES:
        return Verdict("absent", "—", anchor=a)
    tone, text = STABILITY_CODES[code]
    measured = number(row.get("largest_stable_dt"))
    theory = number(row.get("theoretical_dt"))
    short = text
    if code == "no_limit_found":
        detail = f"stable up to dt = {measured}, the search's end" if measured else ""
        # Stable up to the search's end: the limit is at least that.
        short = f"≥ {measured}" if measured else "no limit"
    elif code == "not_bisected":
        frame = row.get("stable_at_frame_time")
        detail = {True: "stable at 1/60 s", False: "unstable at 1/60 s"}.get(frame, "")
        short = {True: "ok at 1/60", False: "✗ at 1/60"}.get(frame, "not bisected")
    elif code == "unstable":
        detail, short = "no dt > 0 is stable", "unstable"
    else:
        detail = f"dt ≤ {measured}" if measured else ""
        short = f"≤ {number(row.get('largest_stable_dt'), 3)}" if measured else text
        if theory and detail:
            detail += f" (theory {theory})"
    return Verdict(tone, text, detail, a, short)


def drift_rows_at_common_dt(drift, problem):
    """(dt, {integrator: row}) of the problem's double runs at the dt they share."""
    rows = [r for r in drift.rows_where(problem=problem) if precision_of(r) == "double"]
    dt = common_dt(rows)
    return dt, {r.get("integrator"): r for r in rows if r.get("dt") == dt}


@dataclass
class Cell:
    order: Verdict = None
    drift: Verdict = None
    stability: Verdict = None

    def verdicts(self):
        return [(k, v) for k, v in (("order", self.order), ("drift", self.drift), ("stability", self.stability))
                if v is not None]

    def worst(self):
        tones = [v.tone for _, v in self.verdicts()]
        for tone in ("bad", "neutral", "good", "absent"):
            if tone in tones:
                return tone
        return "absent"


def verdict_matrix(results, integrators):
    """{problem: {integrator: Cell}} from the codes; the problems in sorted order, the integrators
    in the runs' order (integrators.Integrators)."""
    matrix = {}
    fits = results.get("convergence_fits")
    if fits is not None:
        coded = "verdict_code" in fits.columns
        for r in fits.rows:
            # The matrix judges the methods as the other studies run them, in double; a float case's fit
            # (odeval convergence --precision) is in the table and the figure.
            if precision_of(r) != "double":
                continue
            cell = matrix.setdefault(r.get("problem"), {}).setdefault(r.get("integrator"), Cell())
            cell.order = order_verdict(r, coded)
    drift = results.get("drift")
    if drift is not None:
        coded = "status_code" in drift.columns and "expected_class" in drift.columns
        for problem in sorted({r.get("problem") for r in drift.rows if r.get("problem") is not None}, key=str):
            _, rows = drift_rows_at_common_dt(drift, problem)
            for name, r in rows.items():
                matrix.setdefault(problem, {}).setdefault(name, Cell()).drift = drift_verdict(r, coded)
    stability = results.get("stability")
    if stability is not None:
        coded = "verdict_code" in stability.columns
        for r in stability.rows:
            if precision_of(r) != "double":
                continue
            cell = matrix.setdefault(r.get("problem"), {}).setdefault(r.get("integrator"), Cell())
            cell.stability = stability_verdict(r, coded)
    matrix.pop(None, None)
    ordered = {}
    for problem in sorted(matrix, key=str):
        cells = matrix[problem]
        ordered[problem] = {n: cells[n] for n in sorted((n for n in cells if n is not None),
                                                         key=integrators.sort_key)}
    return ordered


def tone_counts(matrix):
    counts = {}
    for cells in matrix.values():
        for cell in cells.values():
            for kind, v in cell.verdicts():
                counts.setdefault(kind, {}).setdefault(v.tone, 0)
                counts[kind][v.tone] += 1
    return counts
