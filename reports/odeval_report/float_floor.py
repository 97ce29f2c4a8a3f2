"""What float can reach: per problem and method stepped in float, the smallest position error its
convergence ladder measured and the dt of it (convergence_fits.smallest_error, dt_of_smallest_error),
and whether a finer dt measured more (error_turns_up: the floor, where rounding overtakes truncation);
and per problem the best of them."""

from dataclasses import dataclass, replace

from .tables import finite_number


@dataclass
class Floor:
    integrator: str
    error: float
    dt: float
    turns_up: bool  # a finer dt measured more: `error` is the floor, not only the finest point


def precision_of(row):
    """The scalar a row's case stepped in; tables without the column are double's."""
    return row.get("precision") or "double"


def double_rows(table):
    """The table with its double rows only (the verdicts judge the methods in double), or None."""
    if table is None:
        return None
    return replace(table, rows=[r for r in table.rows if precision_of(r) == "double"])


def float_floors(fits):
    """{problem: {integrator: Floor}} of the float rows with a measured smallest error, problems sorted."""
    floors = {}
    if fits is None or "smallest_error" not in fits.columns:
        return floors
    for r in fits.rows:
        error, dt = finite_number(r.get("smallest_error")), finite_number(r.get("dt_of_smallest_error"))
        if precision_of(r) != "float" or error is None or dt is None:
            continue
        floors.setdefault(r.get("problem"), {})[r.get("integrator")] = Floor(
            r.get("integrator"), error, dt, r.get("error_turns_up") is True)
    return {p: floors[p] for p in sorted(floors, key=str)}


def best_floor(by_integrator):
    """The smallest error float reached on a problem, over its methods."""
    return min(by_integrator.values(), key=lambda f: f.error) if by_integrator else None


def sci(value):
    """2.7e-5: two significant digits, the exponent unpadded (the cells are narrow)."""
    mantissa, exponent = f"{value:.1e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def float_drift_classes(drift):
    """{problem: {integrator: class}} of the float drift runs (at each problem's one drift dt)."""
    classes = {}
    if drift is None:
        return classes
    for r in drift.rows:
        if precision_of(r) == "float" and r.get("class") is not None:
            classes.setdefault(r.get("problem"), {})[r.get("integrator")] = r.get("class")
    return classes
