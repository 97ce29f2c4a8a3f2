"""Convergence: global error against dt on log-log axes, per problem, with
guide slopes of order 1, 2 and 4 and the fitted order in the legend. Points
the fit left out (roundoff floor, pre-asymptotic) are drawn hollow. A float case
(the `precision` column) is its own line, in its method's style but faded,
beside the double one, with a star at its floor: the smallest error, where a
finer dt measured more (convergence_fits.error_turns_up)."""

from matplotlib.lines import Line2D

from .float_floor import float_floors, precision_of, sci
from .figure_common import (FigureRecord, draw_power_guides, figure_legend_below, integrators_of, log_limits,
                            method_handle, new_figure, plottable_points, problems_of, slug)
from .style import save_figure
from .tables import finite_number

# A float case's line and markers: its method's style (the style names the
# method), faded.
FLOAT_ALPHA = 0.45

PANELS = [("error_position", "max position error / L", "position"),
          ("error_velocity", "max velocity error / V", "velocity")]


def series_of(rows, integrators):
    """(integrator, precision) of every case, each method's double case before its float one."""
    present = {(r.get("integrator"), precision_of(r)) for r in rows}
    return [(n, p) for n in integrators for p in ("double", "float") if (n, p) in present]


def series_name(name, precision):
    return name if precision == "double" else f"{name} (float)"


def series_alpha(precision):
    return None if precision == "double" else FLOAT_ALPHA


def series_handle(styles, name, precision, label):
    handle = method_handle(styles.integrator(name), label=label)
    handle.set_alpha(series_alpha(precision))
    return handle


def fitted_orders(fits_table, problem):
    """(integrator, precision) -> fit row of convergence_fits, for the legend."""
    if fits_table is None:
        return {}
    return {(r.get("integrator"), precision_of(r)): r for r in fits_table.rows_where(problem=problem)}


def legend_label(name, fit, floor=None):
    """"rk4: p = 4.01 (v 3.99), theory 4": the fitted orders beside the expected one; a float case's
    floor after them."""
    if fit is None:
        return name
    if floor is not None and floor.turns_up:
        return f"{legend_label(name, fit)}, floor {sci(floor.error)}"
    order = finite_number(fit.get("order"))
    order_v = finite_number(fit.get("order_velocity"))
    expected = finite_number(fit.get("expected_order"))
    theory = f", theory {expected:g}" if expected is not None else ""
    if order is None:
        return f"{name}: no fit{theory}"
    velocity = f" (v {order_v:.2f})" if order_v is not None else ""
    return f"{name}: p = {order:.2f}{velocity}{theory}"


def draw_floors(ax, floors, styles, x_scale):
    """A star at each float case's floor (position panel)."""
    for name, floor in floors.items():
        if floor.turns_up:
            ax.plot([floor.dt / x_scale], [floor.error], linestyle="none", marker="*", markersize=15,
                    color=styles.integrator(name)["color"], markeredgecolor="black", markeredgewidth=0.7, zorder=4)


def draw_panel(ax, rows, series, styles, column, y_label, x_scale, x_label):
    all_x, all_y = [], []
    for name, precision in series:
        style = styles.integrator(name)
        alpha = series_alpha(precision)
        points = plottable_points([r for r in rows if r.get("integrator") == name and precision_of(r) == precision],
                                  "dt", column, x_scale)
        if not points:
            continue
        xs = [p[0] for p in points]
        ys = [p[1] for p in points]
        all_x += xs
        all_y += ys
        ax.plot(xs, ys, color=style["color"], linestyle=style["linestyle"], linewidth=1.3, alpha=alpha, zorder=2)
        in_fit = [p for p in points if p[2].get("in_fit") is True]
        left_out = [p for p in points if p[2].get("in_fit") is not True]
        ax.plot([p[0] for p in in_fit], [p[1] for p in in_fit], linestyle="none", marker=style["marker"],
                color=style["color"], markeredgecolor="black", markeredgewidth=0.5, alpha=alpha, zorder=3)
        ax.plot([p[0] for p in left_out], [p[1] for p in left_out], linestyle="none", marker=style["marker"],
                color=style["color"], markerfacecolor="white", markeredgewidth=1.3, alpha=alpha, zorder=3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    x_lim, y_lim = log_limits(all_x, pad=1.3), log_limits(all_y, pad=3.0)
    if x_lim and y_lim:
        draw_power_guides(ax, x_lim, y_lim, [1, 2, 4], "order ")
        ax.set_xlim(*x_lim)
        ax.set_ylim(*y_lim)
    return bool(all_x)


def convergence_figure(problem, table, fits_table, scales, styles, folder):
    rows = table.rows_where(problem=problem)
    series = series_of(rows, integrators_of(rows, styles.integrators))
    fits = fitted_orders(fits_table, problem)
    floors = float_floors(fits_table).get(problem, {})
    x_scale, x_label, time_note = scales.time_axis(problem, "dt")
    handles = [series_handle(styles, n, p, legend_label(series_name(n, p), fits.get((n, p)),
                                                        floors.get(n) if p == "float" else None))
               for n, p in series]
    handles.append(Line2D([], [], linestyle="none", marker="o", color="black", markerfacecolor="white",
                          label="hollow marker: left out of the fit"))
    if any(f.turns_up for f in floors.values()):
        handles.append(Line2D([], [], linestyle="none", marker="*", markersize=11, color="grey",
                              markeredgecolor="black", label="star: float's floor (finer dt measure more)"))
    labels = [h.get_label() for h in handles]
    fig, axes = new_figure(len(PANELS), legend_labels=labels, suptitle=True)
    drawn = False
    for ax, (column, y_label, title) in zip(axes, PANELS):
        drawn |= draw_panel(ax, rows, series, styles, column, y_label, x_scale, x_label)
        if column == "error_position":
            draw_floors(ax, floors, styles, x_scale)
        ax.set_title(title)
    if not drawn:  # every run diverged or failed: nothing a log axis can show
        return None
    figure_legend_below(fig, handles, labels)
    fig.suptitle(f"{problem}: global error against the step", fontsize=13, fontweight="bold")
    png, svg = save_figure(fig, folder, f"convergence_{slug(problem)}")
    failed = [r for r in rows if finite_number(r.get("error_position")) is None]
    caption = ("Maximum error over the output times against dt, log-log. Grey dashed lines: slopes of order 1, 2 "
               "and 4. Legend: the order fitted over the asymptotic range (position) and the theory. ")
    if any(p != "double" for _, p in series):
        caption += ("Faded, \"(float)\": the method stepped in float, against the same double reference; a star "
                    "marks its floor, the smallest error, where finer steps measure more (rounding overtaking "
                    "truncation). ")
    if failed:
        caption += f"{len(failed)} run(s) without an error (diverged or failed) are not drawn. "
    caption += time_note
    return FigureRecord("convergence", problem, f"{problem}: convergence", caption.strip(), png, svg)


def problems(results):
    table = results.get("convergence")
    return problems_of(table) if table is not None else []


def draw(problem, results, scales, styles, folder):
    record = convergence_figure(problem, results.get("convergence"), results.get("convergence_fits"), scales,
                                styles, folder)
    return [record] if record else []
