"""dt advice: every run of the advisor as error against cost (force
evaluations), one line per integrator and precision (float faded, as in the
convergence figure), the recommended dt ringed and the target as a
horizontal line; one figure per problem."""

from matplotlib.lines import Line2D

from .fig_convergence import series_alpha, series_handle, series_name, series_of
from .figure_common import FigureRecord, figure_legend_below, integrators_of, log_limits, new_figure, problems_of, slug
from .float_floor import precision_of
from .style import save_figure
from .tables import positive_number

# What the error is, by the advisor's target text ("position <= 0.001 L", ...).
Y_LABELS = {"position": "max position error / L", "velocity": "max velocity error / V",
            "energy": "max relative energy error (|E + W - E0| / E_s)"}


def y_label(target_text):
    kind = (target_text or "").split(" ")[0]
    return Y_LABELS.get(kind, "error (scaled)")


def advice_figure(problem, points_table, advice_table, styles, folder):
    rows = points_table.rows_where(problem=problem)
    series = series_of(rows, integrators_of(rows, styles.integrators))
    target_text = (advice_table.manifest if advice_table is not None else points_table.manifest).get(
        "advice_target") or ""
    handles = [series_handle(styles, n, p, series_name(n, p)) for n, p in series]
    labels = [h.get_label() for h in handles]
    fig, (ax,) = new_figure(1, width_per_panel=7.5, height=4.8, legend_labels=labels + ["", ""])
    xs, ys, targets = [], [], set()
    for name, precision in series:
        style = styles.integrator(name)
        ours = [r for r in rows if r.get("integrator") == name and precision_of(r) == precision]
        mine = sorted(((positive_number(r.get("force_evaluations")), positive_number(r.get("error")), r)
                       for r in ours), key=lambda p: p[0] or 0)
        mine = [(x, y, r) for x, y, r in mine if x is not None and y is not None]
        if not mine:
            continue
        ax.plot([p[0] for p in mine], [p[1] for p in mine], color=style["color"], linestyle=style["linestyle"],
                marker=style["marker"], markeredgecolor="black", markeredgewidth=0.4, markersize=5,
                alpha=series_alpha(precision))
        for x, y, r in mine:
            if r.get("recommended") is True:
                ax.plot([x], [y], marker="o", markersize=14, markerfacecolor="none", markeredgecolor="black",
                        markeredgewidth=1.6, linestyle="none", zorder=5)
        xs += [p[0] for p in mine]
        ys += [p[1] for p in mine]
        targets |= {positive_number(r.get("target")) for r in ours}
    targets.discard(None)
    if not xs:
        return None
    for target in targets:
        ax.axhline(target, color="black", linestyle=(0, (6, 3)), linewidth=1.2, zorder=4)
        ys.append(target)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(*log_limits(xs, pad=1.5))
    ax.set_ylim(*log_limits(ys, pad=3.0))
    ax.set_xlabel("force evaluations over the span")
    ax.set_ylabel(y_label(target_text))
    ax.set_title(f"{problem}: error against cost, target {target_text}".strip().rstrip(","))
    ring = Line2D([], [], marker="o", markersize=11, markerfacecolor="none", markeredgecolor="black",
                      linestyle="none", label="recommended dt (verified)")
    line = Line2D([], [], color="black", linestyle=(0, (6, 3)), label="target")
    figure_legend_below(fig, handles + [ring, line], labels + [ring.get_label(), line.get_label()])
    png, svg = save_figure(fig, folder, f"advice_{slug(problem)}")
    caption = ("Every run of the dt advisor: error against force evaluations, one line per integrator (the ladder, "
               "the verification at the fit's dt and any bisection). The ring marks the recommended dt: the "
               "largest run that met the target (dashed) within the stability limit. The leftmost ring below the "
               "line is the cheapest integrator for the target; implicit methods also solve linear systems, "
               "which the count leaves out.")
    return FigureRecord("advice", problem, f"{problem}: dt advice", caption, png, svg)


def problems(results):
    table = results.get("advice_points")
    return problems_of(table) if table is not None else []


def draw(problem, results, scales, styles, folder):
    record = advice_figure(problem, results.get("advice_points"), results.get("advice"), styles, folder)
    return [record] if record else []
