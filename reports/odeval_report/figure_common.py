"""What every figure module shares: the record of a written figure, the
problem's scales from the manifest, axis labels and small plotting helpers."""

import re
from dataclasses import dataclass

from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .tables import finite_number, positive_number


@dataclass
class FigureRecord:
    kind: str      # "convergence", "energy", ... (the figure family)
    problem: str
    title: str
    caption: str
    png: str       # file names inside the report folder (relative links); an animation's GIF
    svg: str       # "" for an animation
    mp4: str = ""  # an animation's MP4, where ffmpeg wrote one


def slug(text):
    """A file-name-safe form of a problem name (they are already kebab-case; this is a guard)."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", str(text)).strip("_") or "unnamed"


class Scales:
    """The problem scales from the manifest, for dimensionless axes (t / T, dt / T)."""

    def __init__(self, manifest):
        self._problems = {}
        for p in manifest.get("problems") or []:
            if isinstance(p, dict) and "name" in p:
                self._problems[p["name"]] = p

    def time(self, problem):
        scales = (self._problems.get(problem) or {}).get("scales") or {}
        return positive_number(scales.get("time"))

    def scale(self, problem, name):
        """A stated scale (length, velocity, ...) or None."""
        scales = (self._problems.get(problem) or {}).get("scales") or {}
        return positive_number(scales.get(name))

    def description(self, problem):
        return (self._problems.get(problem) or {}).get("description") or ""

    def time_axis(self, problem, symbol="t"):
        """(divisor, label, note): t / T when the problem states a time scale T, else seconds."""
        period = self.time(problem)
        if period is None:
            return 1.0, f"{symbol} [s]", ""
        return period, f"{symbol} / T", f"T = {period:.4g} is the problem's time scale (its period where it has one)."


def integrators_of(rows, integrators, column="integrator"):
    """The methods of the rows, in the order `integrators` (integrators.Integrators) lists them."""
    return sorted({r.get(column) for r in rows if r.get(column) is not None}, key=integrators.sort_key)


def problems_of(table):
    return sorted({r.get("problem") for r in table.rows if r.get("problem") is not None}, key=str)


def plottable_points(rows, x_column, y_column, x_scale=1.0, positive_x=True):
    """(x, y, row) for rows whose y is a finite positive number (log axes) and x is finite."""
    points = []
    for row in rows:
        x = positive_number(row.get(x_column)) if positive_x else finite_number(row.get(x_column))
        y = positive_number(row.get(y_column))
        if x is None or y is None:
            continue
        points.append((x / x_scale, y, row))
    points.sort(key=lambda p: p[0])
    return points


def marker_spacing(count, index, markers=8):
    """markevery for a dense line: about `markers` markers, offset per method so they do not stack."""
    if count <= markers * 2:
        return None
    step = max(1, count // markers)
    return (min(step - 1, (index * step) // 5), step)


def draw_power_guides(ax, x_range, y_range, powers, symbol):
    """Thin grey lines of slope p through the lower-left corner of the data, labelled where they leave it.

    They are drawn before the limits are frozen, so they never stretch the axes."""
    (x_lo, x_hi), (y_lo, y_hi) = x_range, y_range
    if not (x_lo < x_hi and y_lo < y_hi):
        return
    for p in powers:
        # The line from (x_lo, y_lo) rises as (x / x_lo)^p; stop it at the top or right edge.
        x_end = min(x_hi, x_lo * (y_hi / y_lo) ** (1.0 / p))
        y_end = y_lo * (x_end / x_lo) ** p
        ax.plot([x_lo, x_end], [y_lo, y_end], color="#999999", linewidth=0.9, linestyle=(0, (4, 3)), zorder=0.5)
        # Labelled inside the axes, just left of where the line ends, so nothing is clipped.
        ax.annotate(f"{symbol}{p}", (x_end, y_end), textcoords="offset points", xytext=(-3, 3), fontsize=8.5,
                    color="#555555", ha="right", va="bottom")


def log_limits(values, pad=1.6):
    values = [v for v in values if v is not None and v > 0]
    if not values:
        return None
    lo, hi = min(values), max(values)
    if lo == hi:
        return lo / 3, hi * 3
    return lo / pad, hi * pad


LEGEND_ROW_INCHES = 0.23
CHAR_INCHES = 0.072      # average width of a legend character at the legend font size
HANDLE_INCHES = 0.95     # line sample, padding and gap of one legend entry


def legend_columns(labels, width):
    """As many columns as the longest label allows within the figure width."""
    entry = HANDLE_INCHES + CHAR_INCHES * max((len(l) for l in labels), default=1)
    return max(1, min(len(labels), int(width // entry)))


def figure_legend_below(fig, handles, labels, ncol=None):
    """One legend in the strip new_figure() kept under the panels: the plotting area stays free."""
    if not handles:
        return
    ncol = ncol or legend_columns(labels, fig.get_figwidth())
    fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 0.02), ncol=ncol, frameon=False,
               handlelength=3.2, borderaxespad=0.2)


def method_handle(style, hollow=False, label=None):
    face = "white" if hollow else style.get("color")
    return Line2D([], [], color=style.get("color"), linestyle=style.get("linestyle", "-"),
                  marker=style.get("marker"), markerfacecolor=face, label=label)


def new_figure(panels, width_per_panel=5.2, height=4.0, columns=None, legend_labels=(), suptitle=False,
               bottom_inches=0.62, left_inches=0.95):
    """A grid of panels laid out with fixed margins in inches, and a strip under them for the legend.

    Fixed margins instead of tight_layout / bbox_inches="tight": those measure every tick label
    again and cost more than drawing the figure (the report must stay fast on a full study)."""
    columns = columns or panels
    rows = (panels + columns - 1) // columns
    width = width_per_panel * columns
    legend_rows = 0
    if legend_labels:
        legend_rows = -(-len(legend_labels) // legend_columns(legend_labels, width))
    legend_inches = legend_rows * LEGEND_ROW_INCHES + (0.15 if legend_rows else 0.0)
    top_inches = 0.45 + (0.4 if suptitle else 0.0)
    total_height = height * rows + legend_inches
    # A Figure of its own, outside pyplot: nothing global to close, and savefig picks the canvas by format.
    fig = Figure(figsize=(width, total_height))
    axes = fig.subplots(rows, columns, squeeze=False)
    panel_height = (total_height - top_inches - bottom_inches - legend_inches) / rows
    panel_width = (width - left_inches - 0.3) / columns
    fig.subplots_adjust(left=left_inches / width, right=1 - 0.3 / width,
                        bottom=(bottom_inches + legend_inches) / total_height, top=1 - top_inches / total_height,
                        wspace=(left_inches + 0.1) / max(panel_width - left_inches - 0.1, 0.5),
                        hspace=(bottom_inches + 0.45) / max(panel_height - bottom_inches - 0.45, 0.5))
    flat = [ax for row in axes for ax in row]
    for ax in flat[panels:]:
        ax.set_visible(False)
    return fig, flat[:panels]
