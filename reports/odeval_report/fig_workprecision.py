"""Work-precision: error against work and against wall time, fixed-step
integrators (one point per dt) and reference solvers (one point per
tolerance) on the same axes. Work is in force evaluations, the implicit
methods' linear algebra included at its measured cost (the table's `work`
column; a table without it is drawn against its force evaluations)."""

from .figure_common import (FigureRecord, figure_legend_below, log_limits, method_handle, new_figure, problems_of,
                            slug)
from .float_floor import double_rows
from .style import save_figure
from .tables import positive_number

PANELS = [("work", "work [force evaluations, linear algebra included]"), ("wall_seconds", "wall time [s]")]


def work_of(row):
    """The row's work, or its force evaluations in a table written before work was a column."""
    work = positive_number(row.get("work"))
    return work if work is not None else positive_number(row.get("force_evaluations"))


def x_of(row, column):
    return work_of(row) if column == "work" else positive_number(row.get(column))


def methods_of(rows, integrators):
    """(kind, method) pairs: the integrators in the runs' order, then the references by name."""
    pairs = {(r.get("kind") or "integrator", r.get("method")) for r in rows if r.get("method") is not None}
    integrators = sorted((p for p in pairs if p[0] != "reference"), key=lambda p: integrators.sort_key(p[1]))
    references = sorted((p for p in pairs if p[0] == "reference"), key=lambda p: str(p[1]))
    return integrators + references


def method_style(styles, kind, method):
    return styles.reference(method) if kind == "reference" else styles.integrator(method)


def method_points(rows, kind, method, x_column):
    points = []
    for r in rows:
        if r.get("method") != method or (r.get("kind") or "integrator") != kind:
            continue
        x, y = x_of(r, x_column), positive_number(r.get("error_position"))
        if x is not None and y is not None:
            points.append((work_of(r) or x, x, y))
    points.sort()  # by work, so a line joins the points in order of cost
    return [(x, y) for _, x, y in points]


def workprecision_figure(problem, table, styles, folder):
    rows = table.rows_where(problem=problem)
    methods = methods_of(rows, styles.integrators)
    handles = [method_handle(method_style(styles, k, m), label=f"{m} (reference)" if k == "reference" else m)
               for k, m in methods]
    labels = [h.get_label() for h in handles]
    fig, axes = new_figure(len(PANELS), legend_labels=labels, suptitle=True)
    shown = []
    for ax, (x_column, x_label) in zip(axes, PANELS):
        xs, ys = [], []
        for kind, method in methods:
            points = method_points(rows, kind, method, x_column)
            if not points:
                continue
            style = method_style(styles, kind, method)
            ax.plot([p[0] for p in points], [p[1] for p in points], color=style["color"],
                    linestyle=style["linestyle"], marker=style["marker"], markeredgecolor="black",
                    markeredgewidth=0.4)
            xs += [p[0] for p in points]
            ys += [p[1] for p in points]
            if (kind, method) not in shown:
                shown.append((kind, method))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(x_label)
        ax.set_ylabel("max position error / L")
        ax.set_title(f"error against {x_label.split(' [')[0]}")
        if xs:
            ax.set_xlim(*log_limits(xs, pad=1.4))
            ax.set_ylim(*log_limits(ys, pad=2.5))
    if not shown:
        return None
    figure_legend_below(fig, [h for h, km in zip(handles, methods) if km in shown],
                        [l for l, km in zip(labels, methods) if km in shown])
    fig.suptitle(f"{problem}: work against precision", fontsize=13, fontweight="bold")
    png, svg = save_figure(fig, folder, f"workprecision_{slug(problem)}")
    caption = ("Error against cost: lower-left is better. Fixed-step integrators: one point per dt; reference "
               "solvers (black/grey): one point per tolerance. Work: force evaluations plus the implicit methods' "
               "Jacobian evaluations, factorisations and linear solves, each weighted by its cost in force "
               "evaluations as measured in the same run. Wall times are single runs and noisy.")
    return FigureRecord("workprecision", problem, f"{problem}: work-precision", caption, png, svg)


def problems(results):
    table = results.get("workprecision")
    return problems_of(table) if table is not None else []


def draw(problem, results, scales, styles, folder):
    # The double runs: a float case's smallest error is in the convergence figure and on the first page.
    record = workprecision_figure(problem, double_rows(results.get("workprecision")), styles, folder)
    return [record] if record else []
