"""Long runs: the relative energy error against time (log scale) and the
position error against time, one line per integrator at a common dt, so that
bounded, secular and exponential behaviour show at a glance; and, where a
method visibly damps, the signed energy change (backward Euler loses the
energy of every oscillation, the midpoint rule keeps it)."""

from collections import Counter


from .figure_common import (FigureRecord, draw_power_guides, figure_legend_below, integrators_of, log_limits,
                            marker_spacing, method_handle, new_figure, plottable_points, problems_of, slug)
from .float_floor import double_rows
from .style import save_figure
from .tables import finite_number


def common_dt(rows):
    """The dt run by the most integrators (ties: the smallest), so one figure compares like with like."""
    per_dt = Counter()
    for dt in sorted({r.get("dt") for r in rows if finite_number(r.get("dt")) is not None}):
        per_dt[dt] = len({r.get("integrator") for r in rows if r.get("dt") == dt})
    if not per_dt:
        return None
    return sorted(per_dt, key=lambda dt: (-per_dt[dt], dt))[0]


def drift_classes(drift_table, problem, dt):
    """integrator -> drift row at that dt (class, growth exponent), for the legend."""
    if drift_table is None:
        return {}
    return {r.get("integrator"): r for r in drift_table.rows_where(problem=problem) if r.get("dt") == dt}


def class_label(name, row):
    if row is None or row.get("class") is None:
        return name
    label = f"{name}: {row['class']}"
    exponent = finite_number(row.get("growth_exponent"))
    if row.get("class") == "secular" and exponent is not None:
        label += f" (t^{exponent:.2f})"
    return label


def series_points(rows, integrators, column, t_scale, positive_t):
    """(integrator, points) for the integrators with anything a log axis can show."""
    out = []
    for name in integrators:
        points = plottable_points([r for r in rows if r.get("integrator") == name], "t", column, t_scale,
                                  positive_x=positive_t)
        if points:
            out.append((name, points))
    return out


def draw_series(ax, series, styles, log=True):
    for index, (name, points) in enumerate(series):
        style = styles.integrator(name)
        ax.plot([p[0] for p in points], [p[1] for p in points], color=style["color"], linestyle=style["linestyle"],
                marker=style["marker"], markevery=marker_spacing(len(points), index), markersize=5,
                markeredgecolor="black", markeredgewidth=0.4)
    if log:
        ax.set_yscale("log")


def series_figure(drawn, labels_of, styles, folder, stem, x_label, y_label, title, log=True):
    """One panel of time series with the legend below; returns the saved (png, svg)."""
    handles = [method_handle(styles.integrator(n), label=labels_of(n)) for n, _ in drawn]
    labels = [h.get_label() for h in handles]
    fig, (ax,) = new_figure(1, width_per_panel=8.0, height=4.4, legend_labels=labels)
    draw_series(ax, drawn, styles, log=log)
    if not log:
        ax.axhline(0, color="black", linewidth=0.8)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(title)
    figure_legend_below(fig, handles, labels)
    return save_figure(fig, folder, stem)


def series_rows(series_table, problem):
    rows = series_table.rows_where(problem=problem)
    dt = common_dt(rows)
    return dt, [r for r in rows if r.get("dt") == dt]


WINDOWS = 28  # logarithmically spaced windows over the run for the envelope
BAND_DECADES = 1.5


def envelope(points):
    """(t, max, min) over logarithmically spaced windows of t > 0: the error's envelope (what grows)
    and the lower edge of the band the raw oscillating curve fills."""
    points = [(t, e) for t, e, _ in points if t > 0]
    if not points:
        return []
    lo, hi = points[0][0], points[-1][0]
    if hi <= lo:
        return [(hi, max(e for _, e in points), min(e for _, e in points))]
    edges = [lo * (hi / lo) ** (k / WINDOWS) for k in range(WINDOWS + 1)]
    out, k = [], 0
    for a, b in zip(edges, edges[1:]):
        window = []
        while k < len(points) and points[k][0] <= b * (1 + 1e-12):
            if points[k][0] >= a:
                window.append(points[k][1])
            k += 1
        if window:
            out.append((b, max(window), min(window)))
    return out


def energy_figure(problem, series_table, drift_table, scales, styles, folder):
    dt, rows = series_rows(series_table, problem)
    integrators = integrators_of(rows, styles.integrators)
    t_scale, t_label, time_note = scales.time_axis(problem)
    drawn = series_points(rows, integrators, "rel_energy_error", t_scale, positive_t=True)
    if not drawn:
        return None
    classes = drift_classes(drift_table, problem, dt)
    measure = next((r.get("measure") for r in classes.values() if r.get("measure")), None)
    handles = [method_handle(styles.integrator(n), label=class_label(n, classes.get(n))) for n, _ in drawn]
    labels = [h.get_label() for h in handles]
    fig, (ax,) = new_figure(1, width_per_panel=8.0, height=4.6, legend_labels=labels)
    xs, ys = [], []
    for index, (name, points) in enumerate(drawn):
        style = styles.integrator(name)
        edge = envelope(points)
        if not edge:
            continue
        ts = [p[0] for p in edge]
        # The band's lower edge no further than BAND_DECADES below the envelope: an oscillation through
        # zero would otherwise draw spikes down the whole axis.
        floor = [max(p[2], p[1] * 10.0 ** -BAND_DECADES) for p in edge]
        ax.fill_between(ts, floor, [p[1] for p in edge], color=style["color"], alpha=0.1, linewidth=0, zorder=1)
        ax.plot(ts, [p[1] for p in edge], color=style["color"], linestyle=style["linestyle"], marker=style["marker"],
                markevery=marker_spacing(len(edge), index, markers=6), markersize=5, markeredgecolor="black",
                markeredgewidth=0.4, zorder=2)
        xs += ts
        ys += [p[1] for p in edge] + floor
    ax.set_xscale("log")
    ax.set_yscale("log")
    x_lim = log_limits(xs, pad=1.2)
    y_lim = log_limits(ys, pad=2.0)
    if x_lim and y_lim:
        draw_power_guides(ax, x_lim, y_lim, [1, 2], "t^")
        ax.set_xlim(*x_lim)
        ax.set_ylim(*y_lim)
    ax.set_xlabel(t_label)
    ax.set_ylabel("relative energy error |ΔE| / E_s")
    ax.set_title(f"{problem}: energy error envelope, dt = {dt:.4g}")
    figure_legend_below(fig, handles, labels)
    png, svg = save_figure(fig, folder, f"energy_{slug(problem)}")
    caption = (f"Relative energy error at the common step dt = {dt:.4g}, log-log: the line is its maximum over "
               f"{WINDOWS} logarithmically spaced windows of time (the envelope), the faint band the range the raw "
               f"curve sweeps in each window (down to {BAND_DECADES:g} decades below the envelope); grey guides: growth as t and t^2. A bounded error keeps a flat "
               "envelope, a secular one climbs along a guide, an exponential one bends up. Legend: the drift class "
               "(bounded, secular with its power of t, exponential, diverged). ")
    if measure:
        caption += f"Measure: {measure}. "
    caption += time_note
    return FigureRecord("energy", problem, f"{problem}: energy error", caption.strip(), png, svg)


def position_figure(problem, series_table, scales, styles, folder):
    dt, rows = series_rows(series_table, problem)
    integrators = integrators_of(rows, styles.integrators)
    t_scale, t_label, time_note = scales.time_axis(problem)
    drawn = series_points(rows, integrators, "position_error", t_scale, positive_t=True)
    if not drawn:
        return None
    labels = [n for n, _ in drawn]
    fig, (ax,) = new_figure(1, width_per_panel=8.0, height=4.4, legend_labels=labels)
    draw_series(ax, drawn, styles)
    ax.set_xscale("log")
    x_lim = log_limits([p[0] for _, pts in drawn for p in pts], pad=1.2)
    y_lim = log_limits([p[1] for _, pts in drawn for p in pts], pad=2.0)
    draw_power_guides(ax, x_lim, y_lim, [1, 2], "t^")
    ax.set_xlim(*x_lim)
    ax.set_ylim(*y_lim)
    ax.set_xlabel(t_label)
    ax.set_ylabel("position error / L")
    ax.set_title(f"{problem}: position error, dt = {dt:.4g}")
    figure_legend_below(fig, [method_handle(styles.integrator(n), label=n) for n in labels], labels)
    png, svg = save_figure(fig, folder, f"position_{slug(problem)}")
    caption = (f"Position error (max over particles, / L) against time at dt = {dt:.4g}, log-log; grey guides: "
               "growth as t (typical of symplectic methods on orbits) and t^2 (the others). " + time_note)
    return FigureRecord("position", problem, f"{problem}: position error", caption.strip(), png, svg)


# A loss this large (of the energy scale) shows on a linear axis.
VISIBLE_LOSS = 0.01


def dissipates(drift_table, problem):
    """Whether some method on the problem loses a visible share of the energy."""
    if drift_table is None:
        return False
    return any(r.get("energy_trend") == "loss" and (finite_number(r.get("max_rel_energy_error")) or 0) >= VISIBLE_LOSS
               for r in drift_table.rows_where(problem=problem))


def dissipation_figure(problem, series_table, drift_table, scales, styles, folder):
    if not dissipates(drift_table, problem):
        return None
    dt, rows = series_rows(series_table, problem)
    t_scale, t_label, time_note = scales.time_axis(problem)
    classes = drift_classes(drift_table, problem, dt)
    drawn = []
    for name in integrators_of(rows, styles.integrators):
        points = sorted((finite_number(r.get("t")), finite_number(r.get("energy_change")))
                        for r in rows if r.get("integrator") == name)
        points = [(t / t_scale, e) for t, e in points if t is not None and e is not None]
        if points:
            drawn.append((name, points))
    if not drawn:
        return None
    def label(name):
        trend = (classes.get(name) or {}).get("energy_trend")
        return f"{name}: {trend}" if trend else name
    png, svg = series_figure(drawn, label, styles, folder, f"dissipation_{slug(problem)}", t_label,
                             "energy change (E + W - E0) / E_s", f"{problem}: energy gained or lost, dt = {dt:.4g}",
                             log=False)
    caption = (f"Signed energy change against time at dt = {dt:.4g} (linear scale); legend: the sign over the run "
               "(loss: below E0 at every sample, the method damps; mixed: it oscillates about E0; rounding: "
               "never beyond 1e-11). Backward Euler and its linearised form remove the energy of every "
               "oscillation they cannot resolve; the midpoint rule and the symplectic methods do not. " + time_note)
    return FigureRecord("dissipation", problem, f"{problem}: energy lost", caption.strip(), png, svg)


def problems(results):
    series = results.get("drift_series")
    return problems_of(series) if series is not None else []


def draw(problem, results, scales, styles, folder):
    # The double runs: a float case's class is on the first page and in the tables.
    series, drift = double_rows(results.get("drift_series")), double_rows(results.get("drift"))
    records = [energy_figure(problem, series, drift, scales, styles, folder),
               position_figure(problem, series, scales, styles, folder),
               dissipation_figure(problem, series, drift, scales, styles, folder)]
    return [r for r in records if r]
