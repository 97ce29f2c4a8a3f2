"""Stability: the largest stable dt of each integrator (its marker, on a stem) beside the theoretical
limit (a black bar across), on a logarithmic axis so that limits decades apart all show. Read from
the table's verdict_code: "no limit up to X" (no_limit_found, an implicit method that stayed stable
to the end of the search) is an open arrow from X upwards, never a bar; unstable and not_bisected
are said in words."""

from matplotlib.lines import Line2D

from .figure_common import FigureRecord, figure_legend_below, integrators_of, new_figure, problems_of, slug
from .float_floor import double_rows
from .style import save_figure
from .tables import positive_number

FRAME_TIME = 1.0 / 60.0


def value_text(v):
    return f"{v:.3g}"


def stability_figure(problem, table, scales, styles, folder):
    rows = table.rows_where(problem=problem)
    integrators = integrators_of(rows, styles.integrators)
    if not integrators:
        return None
    coded = "verdict_code" in table.columns
    t_scale, _, time_note = scales.time_axis(problem)
    y_label = "largest stable dt / T" if t_scale != 1.0 else "largest stable dt [s]"
    by_name = {r.get("integrator"): r for r in rows}
    handles = [Line2D([], [], color="#666666", marker="o", linestyle="-", label="measured limit (bisection)"),
               Line2D([], [], color="black", marker="_", markersize=16, markeredgewidth=2.2, linestyle="none",
                      label="theoretical limit"),
               Line2D([], [], color="#666666", marker="^", markerfacecolor="white", linestyle="none",
                      label="no limit up to the search's end (arrow)")]
    labels = [h.get_label() for h in handles]
    fig, (ax,) = new_figure(1, width_per_panel=max(7.5, 1.0 * len(integrators) + 2.5), height=4.6,
                            legend_labels=labels, bottom_inches=1.05)
    values = []
    for row in rows:
        for column in ("largest_stable_dt", "theoretical_dt"):
            v = positive_number(row.get(column))
            if v is not None:
                values.append(v / t_scale)
    if any(r.get("stable_at_frame_time") is not None for r in rows):
        values.append(FRAME_TIME / t_scale)
    low = min(values) / 4 if values else 1e-3
    high = max(values) * 8 if values else 1.0
    for i, name in enumerate(integrators):
        row = by_name[name]
        style = styles.integrator(name)
        code = row.get("verdict_code") if coded else None
        measured = positive_number(row.get("largest_stable_dt"))
        theory = positive_number(row.get("theoretical_dt"))
        if theory is not None:
            ax.plot([i], [theory / t_scale], marker="_", markersize=26, markeredgewidth=2.4, color="black",
                    linestyle="none", zorder=3)
        if code == "no_limit_found" and measured is not None:
            y = measured / t_scale
            ax.annotate("", xy=(i, y * 5), xytext=(i, y), zorder=4,
                        arrowprops=dict(arrowstyle="-|>,head_length=0.8,head_width=0.45", edgecolor=style["color"],
                                        facecolor="white", linewidth=1.8))
            ax.plot([i], [y], marker=style["marker"], markerfacecolor="white", markeredgecolor=style["color"],
                    markeredgewidth=1.6, markersize=8, linestyle="none", zorder=5)
            ax.annotate(f"no limit\nup to {value_text(y)}", (i, y), textcoords="offset points", xytext=(7, -4),
                        fontsize=8, ha="left", va="top")
        elif measured is not None:
            y = measured / t_scale
            ax.plot([i, i], [low, y], color=style["color"], linewidth=2.2, zorder=2)
            ax.plot([i], [y], marker=style["marker"], color=style["color"], markeredgecolor="black", markersize=8,
                    linestyle="none", zorder=5)
            ax.annotate(value_text(y), (i, y), textcoords="offset points", xytext=(16, 0), fontsize=8,
                        ha="left", va="center")
        elif row.get("stable_at_frame_time") is not None:
            stable = row.get("stable_at_frame_time") is True
            y = FRAME_TIME / t_scale
            ax.plot([i], [y], marker=style["marker"], markerfacecolor=style["color"] if stable else "white",
                    markeredgecolor=style["color"], markersize=8, linestyle="none", zorder=5)
            ax.annotate(f"{'stable' if stable else 'unstable'}\nat 1/60 s", (i, y), textcoords="offset points",
                        xytext=(7, 0), fontsize=8, ha="left", va="center")
        else:
            # no stable dt at all (explicit Euler on an undamped spring), or not searched
            text = "unstable at\nevery dt" if code == "unstable" or row.get("largest_stable_dt") == "none" \
                else str(row.get("largest_stable_dt") or "—")
            ax.annotate("✗ " + text if "unstable" in text else text, (i, low), textcoords="offset points",
                        xytext=(0, 6), fontsize=8, ha="center", va="bottom", color="#B00000")
    ax.set_yscale("log")
    ax.set_ylim(low, high)
    ax.set_xlim(-0.6, len(integrators) - 0.2)
    ax.set_xticks(range(len(integrators)))
    ax.set_xticklabels(integrators, rotation=20, ha="right")
    ax.set_ylabel(y_label)
    ax.grid(axis="x", visible=False)
    ax.set_title(f"{problem}: largest stable step")
    figure_legend_below(fig, handles, labels)
    png, svg = save_figure(fig, folder, f"stability_{slug(problem)}")
    caption = ("Largest dt below which every dt stays stable over the stated span (the method's marker on a stem), "
               "on a logarithmic axis, beside the theoretical limit (black bar). Open arrow: no limit found up to "
               "the end of the search (its value; an implicit method). \"unstable at every dt\": no dt > 0 is "
               "stable; \"stable at 1/60 s\": an implicit method on a stiff problem, run at the frame time only. ")
    if not coded:
        caption += ("This table is from an older odeval (no verdict_code): a search's end shows as a measured "
                    "limit. ")
    caption += time_note
    return FigureRecord("stability", problem, f"{problem}: stability", caption.strip(), png, svg)


def problems(results):
    table = results.get("stability")
    return problems_of(table) if table is not None else []


def draw(problem, results, scales, styles, folder):
    # The double runs (a float run's limit is in the stability table).
    record = stability_figure(problem, double_rows(results.get("stability")), scales, styles, folder)
    return [record] if record else []
