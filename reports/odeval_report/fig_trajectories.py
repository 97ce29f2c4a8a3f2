"""Trajectories: each integrator drawn over the reference (a wide grey
trace), one small panel per integrator. The spring gets its phase portrait
(x against v of the particle that moves most), orbits their paths in the
x-y plane, the cloth a few frames as point clouds."""

import re


from . import fig_animation
from .figure_common import FigureRecord, integrators_of, new_figure, problems_of, slug
from .fig_drift import common_dt
from .style import REFERENCE_TRACE, save_figure
from .tables import finite_number

REFERENCE = "reference"
FRAME_MARKERS = ["o", "s", "^"]
MESH_PROBLEMS = ("cloth", "rope")


def particle_count(columns):
    indices = [int(m.group(1)) for c in columns for m in [re.fullmatch(r"x(\d+)", c)] if m]
    return max(indices) + 1 if indices else 0


def kind_of(problem):
    if problem.startswith(MESH_PROBLEMS):
        return "frames"
    if problem.startswith("spring"):
        return "phase"
    return "orbit"


def column(rows, name, scale=1.0):
    values = [finite_number(r.get(name)) for r in rows]
    return [v / scale if v is not None else None for v in values]


def most_moving_particle(rows, particles):
    """The particle whose position ranges most (the pinned anchor does not move at all)."""
    def motion(i):
        extent = 0.0
        for axis in "xyz":
            values = [v for v in column(rows, f"{axis}{i}") if v is not None]
            if values:
                extent = max(extent, max(values) - min(values))
        return extent
    return max(range(particles), key=lambda i: (motion(i), -i))


def curve(rows, x_name, y_name, x_scale, y_scale):
    """Points with both coordinates finite; a diverged run just ends where it left the finite numbers."""
    pairs = [(x, y) for x, y in zip(column(rows, x_name, x_scale), column(rows, y_name, y_scale))
             if x is not None and y is not None]
    return [p[0] for p in pairs], [p[1] for p in pairs]


def rows_for(rows, integrator, dt):
    mine = [r for r in rows if r.get("integrator") == integrator]
    if integrator != REFERENCE:
        at_dt = [r for r in mine if r.get("dt") == dt]
        if at_dt:
            mine = at_dt
        else:  # this integrator ran another step: take its first one
            dts = sorted({r.get("dt") for r in mine if finite_number(r.get("dt")) is not None})
            mine = [r for r in mine if dts and r.get("dt") == dts[0]]
    return sorted(mine, key=lambda r: finite_number(r.get("t")) or 0.0)


def draw_lines(ax, rows, reference_rows, style, pairs, scales):
    for x_name, y_name in pairs:
        if reference_rows:
            ax.plot(*curve(reference_rows, x_name, y_name, *scales), zorder=1, **REFERENCE_TRACE)
        if rows is not None:
            xs, ys = curve(rows, x_name, y_name, *scales)
            ax.plot(xs, ys, color=style["color"], linestyle=style["linestyle"], linewidth=1.2, zorder=2)
            if xs:  # mark the end point: where the method got to
                ax.plot(xs[-1:], ys[-1:], marker=style["marker"], color=style["color"], markeredgecolor="black",
                        linestyle="none", zorder=3)


def frame_times(rows):
    times = sorted({finite_number(r.get("t")) for r in rows} - {None})
    if len(times) <= 3:
        return times
    return [times[0], times[len(times) // 2], times[-1]]


def draw_frames(ax, rows, reference_rows, style, particles, times, length):
    for marker, t in zip(FRAME_MARKERS, times):
        for source, colour, size in ((reference_rows, "#BBBBBB", 30), (rows, style["color"], 10)):
            frame = [r for r in source or [] if finite_number(r.get("t")) == t]
            if not frame:
                continue
            xs = [finite_number(frame[0].get(f"x{i}")) for i in range(particles)]
            ys = [finite_number(frame[0].get(f"y{i}")) for i in range(particles)]
            keep = [(x / length, y / length) for x, y in zip(xs, ys) if x is not None and y is not None]
            ax.scatter([p[0] for p in keep], [p[1] for p in keep], s=size, marker=marker, color=colour,
                       edgecolors="none", zorder=2 if source is rows else 1)


def trajectory_figure(problem, table, scales, styles, folder):
    rows = table.rows_where(problem=problem)
    particles = particle_count(table.columns)
    if particles == 0 or not rows:
        return None
    methods = [m for m in integrators_of(rows, styles.integrators) if m != REFERENCE]
    dt = common_dt([r for r in rows if r.get("integrator") != REFERENCE])
    reference_rows = rows_for(rows, REFERENCE, dt)
    kind = kind_of(problem)
    panels = methods or [REFERENCE]
    columns = min(3, len(panels))
    fig, axes = new_figure(len(panels), width_per_panel=4.4, height=4.0, columns=columns, suptitle=True,
                           left_inches=1.0)
    # Scaled units, as everywhere in the report: positions / L and velocities / V.
    length = scales.scale(problem, "length")
    velocity = scales.scale(problem, "velocity")
    x_unit = " / L" if length else ""
    if kind == "phase":
        moving = most_moving_particle(reference_rows or rows, particles)
        pairs = [(f"x{moving}", f"vx{moving}")]
        axis_scales = (length or 1.0, velocity or 1.0)
        x_label = f"x{x_unit} (particle {moving})"
        y_label = f"v_x{' / V' if velocity else ''} (particle {moving})"
    else:
        pairs = [(f"x{i}", f"y{i}") for i in range(particles)]
        axis_scales = (length or 1.0, length or 1.0)
        x_label, y_label = f"x{x_unit}", f"y{x_unit}"
    times = frame_times(reference_rows or rows)
    for ax, method in zip(axes, panels):
        style = styles.integrator(method) if method != REFERENCE else dict(color="black", linestyle="-", marker="o")
        mine = rows_for(rows, method, dt) if method != REFERENCE else None
        if kind == "frames":
            draw_frames(ax, mine, reference_rows, style, particles, times, length or 1.0)
        else:
            draw_lines(ax, mine, reference_rows, style, pairs, axis_scales)
        if kind != "phase":
            ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(method, fontsize=11)
        ax.set_xlabel(x_label)
        ax.set_ylabel(y_label)
    what = {"phase": "phase portrait", "orbit": "orbits in the x-y plane", "frames": "frames"}[kind]
    step = f", dt = {dt:.4g}" if dt is not None else ""
    fig.suptitle(f"{problem}: {what}{step}", fontsize=13, fontweight="bold")
    png, svg = save_figure(fig, folder, f"trajectory_{slug(problem)}")
    caption = {"phase": "Position against velocity of the particle that moves most; ",
               "orbit": "Paths of every body in the x-y plane; ",
               "frames": "Particle positions (x, y) at the start, middle and end (circle, square, triangle); "}[kind]
    caption += "wide grey: the reference, the method in its style on top"
    caption += ", its final position marked." if kind != "frames" else "."
    if scales.description(problem):
        caption += f" Problem: {scales.description(problem)}."
    return FigureRecord("trajectory", problem, f"{problem}: {what}", caption, png, svg)


# The study writes the light problems' paths to "trajectories" and the
# cloth's few frames (hundreds of particles) to a table of their own.
TRAJECTORY_TABLES = ("trajectories", "cloth_frames")


def table_of(problem, results):
    for name in TRAJECTORY_TABLES:
        table = results.get(name)
        if table is not None and problem in problems_of(table):
            return table
    return None


def problems(results):
    drawn_as_meshes = set(fig_animation.mesh_problems(results))
    found = []
    for name in TRAJECTORY_TABLES:
        table = results.get(name)
        if table is not None:
            found += [p for p in problems_of(table) if p not in found and p not in drawn_as_meshes]
    return found


def draw(problem, results, scales, styles, folder):
    record = trajectory_figure(problem, table_of(problem, results), scales, styles, folder)
    return [record] if record else []
