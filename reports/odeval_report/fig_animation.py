"""Animations and mesh frames from the study's animation tables (animation_frames, animation_cloth:
positions of every particle at evenly spaced instants; NAME_springs: the particle pairs joined by
springs).

Every integrator has a panel of its own, drawn at the same instants over the reference's ghost
(grey), its springs as lines; orbits draw each body's trail. Spring networks also get a still
figure: three instants of each integrator overlaid, light to dark. A GIF (Pillow) per problem, and
an MP4 when ffmpeg is on PATH; the artists are updated frame by frame, never redrawn, and the
frames depend on the tables only, so two runs write the same files."""

import os
import shutil

import numpy as np
from matplotlib.animation import FFMpegWriter, FuncAnimation, PillowWriter
from matplotlib.collections import LineCollection

from .figure_common import FigureRecord, integrators_of, new_figure, problems_of, slug
from .style import SOFTWARE, save_figure

ANIMATION_TABLES = ("animation_frames", "animation_cloth", "animation_cloth_stiff")
REFERENCE = "reference"
FRAMES_VARIABLE = "ODEVAL_REPORT_FRAMES"  # at most this many frames per animation (tests: a few)
MAX_FRAMES = 60
FPS = 10
DPI = 64
GHOST = dict(color="#B8B8B8", linewidth=2.2, alpha=0.9)            # an orbit's or a rope's ghost
MESH_GHOST = dict(color="#BDBDBD", linewidth=0.6)                   # a cloth's: thin, so it reads as a mesh
LOST = 4.0  # a frame with a particle this many view widths off the view's centre has left it (diverging)
WIDEN = 1.0  # the view holds the reference and the methods' frames within this many of its widths
TRAIL = 12  # frames of an orbit's trail


def frame_limit():
    configured = os.environ.get(FRAMES_VARIABLE, "")
    return int(configured) if configured.isdigit() and int(configured) > 0 else MAX_FRAMES


def table_of(problem, results):
    for name in ANIMATION_TABLES:
        table = results.get(name)
        if table is not None and problem in problems_of(table):
            return name, table
    return None, None


def springs_of(problem, results, name):
    table = results.get(f"{name}_springs")
    if table is None:
        return np.zeros((0, 2), dtype=int)
    pairs = [(r.get("i"), r.get("j")) for r in table.rows_where(problem=problem)]
    pairs = [(i, j) for i, j in pairs if isinstance(i, int) and isinstance(j, int)]
    return np.array(pairs, dtype=int).reshape(-1, 2)


def positions(rows, particles):
    """(times, array frames x particles x 3, NaN where the run had diverged), in frame order."""
    rows = sorted(rows, key=lambda r: r.get("frame") or 0)
    out = np.full((len(rows), particles, 3), np.nan)
    for k, row in enumerate(rows):
        for i in range(particles):
            for a, axis in enumerate("xyz"):
                v = row.get(f"{axis}{i}")
                if isinstance(v, (int, float)) and not isinstance(v, bool):
                    out[k, i, a] = v
    return [r.get("t") for r in rows], out


def particle_count(table, rows):
    count = 0
    while f"x{count}" in table.columns and any(r.get(f"x{count}") is not None for r in rows):
        count += 1
    return count


class View:
    """Projects 3-D positions onto the page: a perspective-like oblique view for a cloth (its drape
    shows), the x-y plane for the rest (a rope swinging in it, orbits)."""

    def __init__(self, kind):
        self.kind = kind
        if kind == "cloth":
            az, el = np.radians(35.0), np.radians(22.0)
            self.matrix = np.array([[np.cos(az), 0.0, np.sin(az)],
                                    [np.sin(az) * np.sin(el), np.cos(el), -np.cos(az) * np.sin(el)]])
        else:
            self.matrix = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])

    def __call__(self, points):
        return points @ self.matrix.T

    def labels(self):
        return ("", "") if self.kind == "cloth" else ("x", "y")


def view_kind(problem, springs):
    if len(springs) == 0:
        return "orbit"
    return "cloth" if problem.startswith("cloth") else "rope"


def view_limits(ghost, projected):
    """The box that holds the reference and every frame of a method that has not left it (a diverging
    run would stretch it to nothing)."""
    box = limits(ghost if ghost is not None else next(iter(projected.values())))
    kept = [ghost] if ghost is not None else []
    kept += [frame[None] for frames in projected.values() for frame in frames if not lost(frame, box, WIDEN)]
    return limits(np.concatenate(kept, axis=0)) if kept else box


def limits(projected, pad=0.08):
    finite = projected[np.isfinite(projected).all(axis=-1)]
    lo, hi = finite.min(axis=0), finite.max(axis=0)
    span = max(float((hi - lo).max()), 1e-12)
    centre = (lo + hi) / 2
    half = span / 2 * (1 + pad)
    return (centre[0] - half, centre[0] + half), (centre[1] - half, centre[1] + half)


def frame_panel(ax):
    """A panel without axes: equal scales, a light box."""
    ax.set_aspect("equal", adjustable="box")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.grid(False)
    for side in ("top", "right", "bottom", "left"):
        ax.spines[side].set_visible(True)
        ax.spines[side].set_color("#CCCCCC")


def segments(frame, springs):
    return np.stack([frame[springs[:, 0]], frame[springs[:, 1]]], axis=1) if len(springs) else np.zeros((0, 2, 2))


class Panel:
    """One integrator's panel: the reference's ghost and the method, updated in place."""

    def __init__(self, ax, name, style, springs, kind, bodies):
        self.ax, self.springs, self.kind = ax, springs, kind
        ax.set_title(name, fontsize=13, color="black")
        if len(springs):
            self.ghost = LineCollection([], **(MESH_GHOST if kind == "cloth" else GHOST), zorder=1)
            self.mesh = LineCollection([], color=style["color"], linewidth=1.0, zorder=2)
            ax.add_collection(self.ghost)
            ax.add_collection(self.mesh)
        else:
            self.ghost_lines = [ax.plot([], [], **GHOST, zorder=1)[0] for _ in range(bodies)]
            self.lines = [ax.plot([], [], color=style["color"], linewidth=1.3, zorder=2)[0] for _ in range(bodies)]
        self.points = ax.plot([], [], linestyle="none", marker=style["marker"], color=style["color"],
                              markeredgecolor="black", markeredgewidth=0.4, markersize=5 if kind != "cloth" else 0,
                              zorder=3)[0]
        self.status = ax.text(0.5, 0.06, "", transform=ax.transAxes, ha="center", va="bottom", fontsize=13,
                              color="#B00000", fontweight="bold", zorder=4,
                              bbox=dict(facecolor="white", edgecolor="none", alpha=0.85, pad=1.5))

    def update(self, k, ghost, mine, diverged_text, gone):
        if len(self.springs):
            self.ghost.set_segments(segments(ghost[k], self.springs) if ghost is not None else [])
            self.mesh.set_segments([] if gone else segments(mine[k], self.springs))
            ends = mine[k][[0, -1]] if self.kind == "rope" else mine[k][:0]
            self.points.set_data(ends[:, 0], ends[:, 1])
        else:
            start = max(0, k - TRAIL)
            for b, (g, line) in enumerate(zip(self.ghost_lines, self.lines)):
                if ghost is not None:
                    g.set_data(ghost[start:k + 1, b, 0], ghost[start:k + 1, b, 1])
                line.set_data(([], []) if gone else (mine[start:k + 1, b, 0], mine[start:k + 1, b, 1]))
            self.points.set_data(([], []) if gone else (mine[k, :, 0], mine[k, :, 1]))
        self.status.set_text(diverged_text if gone else "")


def load(problem, results, integrators):
    name, table = table_of(problem, results)
    rows = table.rows_where(problem=problem)
    particles = particle_count(table, rows)
    springs = springs_of(problem, results, name)
    springs = springs[(springs < particles).all(axis=1)] if len(springs) else springs
    methods = [m for m in integrators_of(rows, integrators) if m != REFERENCE]
    runs = {}
    for method in methods + [REFERENCE]:
        mine = [r for r in rows if r.get("integrator") == method]
        if mine:
            runs[method] = positions(mine, particles)
    dt = next((r.get("dt") for r in rows if r.get("integrator") != REFERENCE), None)
    return methods, runs, springs, particles, dt


def lost(frame, box, widths=None):
    """Whether a projected frame is no drape any more: not finite, or a particle more than LOST (or
    `widths`) view widths from the box's centre."""
    if not np.isfinite(frame).all():
        return True
    (x0, x1), (y0, y1) = box
    centre, width = np.array([(x0 + x1) / 2, (y0 + y1) / 2]), max(x1 - x0, y1 - y0)
    return bool((np.abs(frame - centre) > (LOST if widths is None else widths) * width).any())


def first_lost(times, projected, box):
    """The time of the first frame that is lost, or None."""
    bad = [t for t, f in zip(times, projected) if lost(f, box)]
    return bad[0] if bad else None


def grid(methods):
    if len(methods) <= 4:
        return max(1, len(methods))
    return 3 if len(methods) <= 9 else 4


def chosen_frames(count, limit):
    if count <= limit:
        return list(range(count))
    return sorted({round(i * (count - 1) / (limit - 1)) for i in range(limit)})


def animation(problem, results, scales, styles, folder):
    methods, runs, springs, particles, dt = load(problem, results, styles.integrators)
    if not methods or REFERENCE not in runs and not runs:
        return None
    kind = view_kind(problem, springs)
    view = View(kind)
    times = runs[methods[0]][0]
    ghost = view(runs[REFERENCE][1]) if REFERENCE in runs else None
    projected = {m: view(runs[m][1]) for m in methods}
    x_lim, y_lim = view_limits(ghost, projected)
    columns = grid(methods)
    lost_at = {m: first_lost(runs[m][0], projected[m], (x_lim, y_lim)) for m in methods}
    fig, axes = new_figure(len(methods), width_per_panel=3.3, height=3.0, columns=columns, suptitle=True,
                           left_inches=0.25, bottom_inches=0.2)
    panels = []
    for ax, method in zip(axes, methods):
        ax.set_xlim(*x_lim)
        ax.set_ylim(*y_lim)
        frame_panel(ax)
        panels.append(Panel(ax, method, styles.integrator(method), springs, kind, particles))
    t_scale, _, _ = scales.time_axis(problem)
    unit = "T" if t_scale != 1.0 else "s"
    step = f", dt = {dt:.4g}" if isinstance(dt, (int, float)) else ""
    title = fig.suptitle("", fontsize=15, fontweight="bold")

    def lost_text(t):
        return f"diverged (t ≈ {t / t_scale:.3g} {unit})" if t is not None else ""
    frames = chosen_frames(len(times), frame_limit())

    def show(k):
        for panel, method in zip(panels, methods):
            mine = projected[method]
            g = ghost if ghost is not None and k < len(ghost) else None
            j = min(k, len(mine) - 1)
            gone = lost_at[method] is not None and times[j] is not None and times[j] >= lost_at[method]
            panel.update(j, g, mine, lost_text(lost_at[method]), gone)
        t = times[k] if k < len(times) and times[k] is not None else 0.0
        title.set_text(f"{problem}{step}: t = {t / t_scale:.3g} {unit}")
        return []

    stem = f"animation_{slug(problem)}"
    gif = stem + ".gif"
    movie = FuncAnimation(fig, show, frames=frames, blit=False, cache_frame_data=False)
    movie.save(os.path.join(folder, gif), writer=PillowWriter(fps=FPS, metadata={"Software": SOFTWARE}), dpi=DPI)
    mp4 = ""
    if shutil.which("ffmpeg"):
        mp4 = stem + ".mp4"
        movie.save(os.path.join(folder, mp4), writer=FFMpegWriter(fps=FPS, metadata={"comment": SOFTWARE},
                                                                  extra_args=["-pix_fmt", "yuv420p"]), dpi=DPI)
    what = {"cloth": "seen from above and aside", "rope": "in the x-y plane",
            "orbit": f"in the x-y plane, each body's last {TRAIL} frames as a trail"}[kind]
    caption = (f"Each integrator in its own panel at the same {len(frames)} instants, {what}; grey: the reference's "
               "ghost. A panel whose positions stopped being finite says when.")
    if len(springs):
        caption += " Lines: the springs."
    gone = [m for m in methods if lost_at[m] is not None]
    if gone:
        caption += (" Diverged (positions not finite, or the mesh more than 4 views away): "
                    + ", ".join(f"{m} (t ≈ {lost_at[m] / t_scale:.3g} {unit})" for m in gone) + ".")
    return FigureRecord("animation", problem, f"{problem}: animation", caption, gif, "", mp4)


STILL_SHADES = (0.3, 0.6, 1.0)


def still(problem, results, scales, styles, folder):
    """Three instants of each integrator's mesh overlaid (light to dark) over the reference's."""
    methods, runs, springs, particles, dt = load(problem, results, styles.integrators)
    if not methods or not len(springs):
        return None
    kind = view_kind(problem, springs)
    view = View(kind)
    count = len(runs[methods[0]][0])
    instants = sorted({count // 3, (2 * count) // 3, count - 1})
    ghost = view(runs[REFERENCE][1]) if REFERENCE in runs else None
    x_lim, y_lim = view_limits(ghost, {m: view(runs[m][1]) for m in methods})
    fig, axes = new_figure(len(methods), width_per_panel=3.6, height=3.3, columns=grid(methods), suptitle=True,
                           left_inches=0.3, bottom_inches=0.25)
    times = runs[methods[0]][0]
    t_scale, _, _ = scales.time_axis(problem)
    unit = "T" if t_scale != 1.0 else "s"
    for ax, method in zip(axes, methods):
        style = styles.integrator(method)
        mine = view(runs[method][1])
        gone = first_lost(times, mine, (x_lim, y_lim))
        for shade, k in zip(STILL_SHADES, instants):
            if ghost is not None and k < len(ghost):
                ax.add_collection(LineCollection(segments(ghost[k], springs), zorder=1,
                                                 **(MESH_GHOST if kind == "cloth" else GHOST)))
            if k < len(mine) and (gone is None or times[k] < gone):
                ax.add_collection(LineCollection(segments(mine[k], springs), color=style["color"], alpha=shade,
                                                 linewidth=0.8 if kind == "cloth" else 1.4, zorder=2))
        if gone is not None:
            ax.text(0.5, 0.06, f"diverged (t ≈ {gone / t_scale:.3g} {unit})", transform=ax.transAxes, ha="center",
                    va="bottom",
                    fontsize=11, color="#B00000", fontweight="bold")
        ax.set_xlim(*x_lim)
        ax.set_ylim(*y_lim)
        frame_panel(ax)
        ax.set_title(method, fontsize=11)
    at = ", ".join(f"{times[k] / t_scale:.3g}" for k in instants if times[k] is not None)
    step = f", dt = {dt:.4g}" if isinstance(dt, (int, float)) else ""
    fig.suptitle(f"{problem}{step}: the mesh at t = {at} {unit}", fontsize=13, fontweight="bold")
    png, svg = save_figure(fig, folder, f"trajectory_{slug(problem)}")
    caption = (f"The springs of each integrator's mesh at t = {at} {unit} (light to dark), "
               f"{'seen from above and aside' if kind == 'cloth' else 'in the x-y plane'}, over the reference's "
               "at the same instants (grey).")
    return FigureRecord("trajectory", problem, f"{problem}: mesh frames", caption, png, svg)


def mesh_problems(results):
    """The problems these tables draw as meshes (the trajectory figures leave them alone)."""
    return [p for p in problems(results) if len(springs_of(p, results, table_of(p, results)[0]))]


def problems(results):
    found = []
    for name in ANIMATION_TABLES:
        table = results.get(name)
        if table is not None:
            found += [p for p in problems_of(table) if p not in found]
    return found


def draw(problem, results, scales, styles, folder):
    records = [still(problem, results, scales, styles, folder), animation(problem, results, scales, styles, folder)]
    return [r for r in records if r]
