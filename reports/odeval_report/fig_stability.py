"""Stability: the largest stable dt found by bisection beside the theoretical
limit, per integrator, one bar chart per problem."""

from matplotlib.patches import Patch

from .figure_common import FigureRecord, figure_legend_below, integrators_of, new_figure, problems_of, slug
from .style import save_figure
from .tables import finite_number, positive_number

BAR = 0.38


def bar_label(ax, x, text, height):
    ax.annotate(text, (x, height), textcoords="offset points", xytext=(0, 3), ha="center", va="bottom",
                fontsize=8.5)


def stability_figure(problem, table, scales, styles, folder):
    rows = table.rows_where(problem=problem)
    integrators = integrators_of(rows, styles.integrators)
    if not integrators:
        return None
    t_scale, _, time_note = scales.time_axis(problem)
    y_label = "largest stable dt / T" if t_scale != 1.0 else "largest stable dt [s]"
    by_name = {r.get("integrator"): r for r in rows}
    handles = [Patch(facecolor="#999999", edgecolor="black", label="measured (bisection); label: measured / theory"),
               Patch(facecolor="white", edgecolor="black", hatch="///", label="theoretical limit")]
    labels = [h.get_label() for h in handles]
    fig, (ax,) = new_figure(1, width_per_panel=max(7.0, 1.25 * len(integrators) + 2), height=4.4,
                            legend_labels=labels, bottom_inches=1.25)
    top = max([v / t_scale for r in rows for v in (positive_number(r.get("largest_stable_dt")),
                                                  positive_number(r.get("theoretical_dt"))) if v] or [1.0])
    for i, name in enumerate(integrators):
        row = by_name[name]
        style = styles.integrator(name)
        measured = positive_number(row.get("largest_stable_dt"))
        theory = positive_number(row.get("theoretical_dt"))
        if measured is not None:
            ax.bar(i - BAR / 2, measured / t_scale, BAR, color=style["color"], edgecolor="black", linewidth=0.8)
            ratio = finite_number(row.get("ratio"))
            bar_label(ax, i - BAR / 2, f"×{ratio:.3g}" if ratio is not None else f"{measured / t_scale:.3g}",
                      measured / t_scale)
        elif row.get("largest_stable_dt") == "not bisected":
            # An implicit method on a stiff problem, run at the frame time only.
            frame = row.get("stable_at_frame_time")
            text = {True: "stable at 1/60 s", False: "unstable at 1/60 s"}.get(frame, "not bisected")
            bar_label(ax, i, text, 0)
            continue
        else:
            # "none": no dt > 0 is stable (explicit Euler on an undamped spring).
            bar_label(ax, i - BAR / 2, str(row.get("largest_stable_dt") or "none"), 0)
        if theory is not None:
            ax.bar(i + BAR / 2, theory / t_scale, BAR, color="white", edgecolor="black", hatch="///", linewidth=0.8)
        else:
            bar_label(ax, i + BAR / 2, "n/a", 0)
    ax.set_xlim(-0.6, len(integrators) - 0.4)  # room for a "none" where no bar is drawn
    ax.set_xticks(range(len(integrators)))
    ax.set_xticklabels(integrators, rotation=20, ha="right")
    ax.set_ylim(0, top * 1.18)
    ax.set_ylabel(y_label)
    ax.grid(axis="x", visible=False)
    ax.set_title(f"{problem}: largest stable step")
    figure_legend_below(fig, handles, labels)
    png, svg = save_figure(fig, folder, f"stability_{slug(problem)}")
    caption = ("Largest dt that stays stable over the stated span (solid, the integrator's colour) beside the "
               "theoretical limit (hatched). \"none\": no dt > 0 is stable; \"n/a\": no theoretical limit known; "
               "\"stable at 1/60 s\": an implicit method on a stiff problem, run at the frame time only (A-stable: "
               "no linear limit). "
               + time_note)
    return FigureRecord("stability", problem, f"{problem}: stability", caption.strip(), png, svg)


def problems(results):
    table = results.get("stability")
    return problems_of(table) if table is not None else []


def draw(problem, results, scales, styles, folder):
    record = stability_figure(problem, results.get("stability"), scales, styles, folder)
    return [record] if record else []
