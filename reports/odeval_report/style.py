"""The look of every figure: one fixed style per integrator, fonts, and
byte-reproducible saving.

Each integrator has a colour, a line style AND a marker, so that a figure
printed in greyscale still tells them apart; the mapping is fixed (by name),
so a method looks the same in every figure of every report.
"""

import os

import matplotlib.style

SOFTWARE = "odeval report"
# Fonts, sizes, grid and reproducible SVG ids: applied around each figure, never to the process.
STYLE_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "odeval.mplstyle")

# Okabe-Ito colours (safe for colour-blind readers), paired with distinct dashes and markers.
INTEGRATOR_STYLES = {
    "explicit-euler": dict(color="#D55E00", linestyle="-", marker="o"),
    "symplectic-euler": dict(color="#0072B2", linestyle="--", marker="s"),
    "symplectic-euler-x": dict(color="#56B4E9", linestyle=(0, (1, 1.5)), marker="D"),
    "velocity-verlet": dict(color="#009E73", linestyle="-.", marker="^"),
    "rk4": dict(color="#CC79A7", linestyle=(0, (5, 1.5, 1, 1.5, 1, 1.5)), marker="v"),
    "forest-ruth": dict(color="#E69F00", linestyle=(0, (8, 2)), marker="P"),
    "implicit-euler": dict(color="#7F3C8D", linestyle=(0, (3, 1, 1, 1)), marker="X"),
    "implicit-midpoint": dict(color="#3969AC", linestyle=(0, (1, 3)), marker="h"),
}
# The order integrators are listed in: the course's, simple to strong.
INTEGRATOR_ORDER = list(INTEGRATOR_STYLES)

# Reference solvers: black and grey, so they read as "the yardstick" beside the methods.
REFERENCE_STYLES = [
    dict(color="#000000", linestyle=(0, (2, 1)), marker="*"),
    dict(color="#555555", linestyle=(0, (4, 1, 1, 1, 1, 1)), marker="p"),
    dict(color="#222222", linestyle=(0, (6, 2, 2, 2)), marker="d"),
    dict(color="#777777", linestyle=(0, (1, 1)), marker="8"),
    dict(color="#333333", linestyle=(0, (3, 3)), marker="<"),
    dict(color="#666666", linestyle=(0, (7, 1)), marker=">"),
]
# For integrators the report does not know yet: still distinct and deterministic.
FALLBACK_STYLES = [
    dict(color="#994F00", linestyle=(0, (2, 2, 6, 2)), marker="<"),
    dict(color="#006CD1", linestyle=(0, (1, 2, 4, 2)), marker=">"),
    dict(color="#40B0A6", linestyle=(0, (6, 1, 1, 1)), marker="1"),
    dict(color="#E1BE6A", linestyle=(0, (2, 1, 2, 4)), marker="2"),
    dict(color="#5D3A9B", linestyle=(0, (5, 5)), marker="3"),
]

REFERENCE_TRACE = dict(color="#BBBBBB", linestyle="-", linewidth=4.0, solid_capstyle="round")


def report_style():
    """A context in which figures get the report's look (odeval.mplstyle); it must hold from the
    figure's creation to its saving (the SVG ids are taken from it when saving)."""
    return matplotlib.style.context(STYLE_FILE)


class StyleBook:
    """Hands out the fixed style of each method; unknown ones get the next spare style."""

    def __init__(self):
        self._extra = {}
        self._references = {}

    def integrator(self, name):
        if name in INTEGRATOR_STYLES:
            return dict(INTEGRATOR_STYLES[name])
        if name not in self._extra:
            self._extra[name] = FALLBACK_STYLES[len(self._extra) % len(FALLBACK_STYLES)]
        return dict(self._extra[name])

    def reference(self, name):
        if name not in self._references:
            self._references[name] = REFERENCE_STYLES[len(self._references) % len(REFERENCE_STYLES)]
        return dict(self._references[name])

    def register(self, integrators, references=()):
        """Assigns spare styles in sorted order, so the result never depends on plotting order."""
        for name in sorted(integrators):
            self.integrator(name)
        for name in sorted(references):
            self.reference(name)


def integrator_sort_key(name):
    """Course order for the known integrators, then the others by name."""
    if name in INTEGRATOR_ORDER:
        return (0, INTEGRATOR_ORDER.index(name), name)
    return (1, 0, str(name))


def save_figure(fig, folder, stem):
    """Writes STEM.png and STEM.svg with fixed metadata (no date)."""
    png = stem + ".png"
    svg = stem + ".svg"
    fig.savefig(os.path.join(folder, png), format="png", metadata={"Software": SOFTWARE})
    fig.savefig(os.path.join(folder, svg), format="svg", metadata={"Date": None, "Creator": SOFTWARE})
    return png, svg
