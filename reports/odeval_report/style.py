"""The look of every figure: one fixed style per integrator, fonts, and
byte-reproducible saving.

Each integrator has a colour, a line style AND a marker, so that a figure
printed in greyscale still tells them apart. The mapping depends on the name
alone: the integrators odeval has long had keep fixed styles, any other name
(a newer integrator, a plugin, `xpbd:substeps=8`) gets a slot of a palette
chosen by a hash of the name, so a method looks the same in every figure of
every report.
"""

import hashlib
import os

import matplotlib.style

from .integrators import Integrators

SOFTWARE = "odeval report"
# Fonts, sizes, grid and reproducible SVG ids: applied around each figure, never to the process.
STYLE_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "odeval.mplstyle")

# Okabe-Ito colours (safe for colour-blind readers), paired with distinct dashes and markers.
KNOWN_STYLES = {
    "explicit-euler": dict(color="#D55E00", linestyle="-", marker="o"),
    "symplectic-euler": dict(color="#0072B2", linestyle="--", marker="s"),
    "symplectic-euler-x": dict(color="#56B4E9", linestyle=(0, (1, 1.5)), marker="D"),
    "velocity-verlet": dict(color="#009E73", linestyle="-.", marker="^"),
    "rk4": dict(color="#CC79A7", linestyle=(0, (5, 1.5, 1, 1.5, 1, 1.5)), marker="v"),
    "forest-ruth": dict(color="#E69F00", linestyle=(0, (8, 2)), marker="P"),
    "implicit-euler": dict(color="#7F3C8D", linestyle=(0, (3, 1, 1, 1)), marker="X"),
    "implicit-midpoint": dict(color="#3969AC", linestyle=(0, (1, 3)), marker="h"),
}

# Reference solvers: black and grey, so they read as "the yardstick" beside the methods.
REFERENCE_STYLES = [
    dict(color="#000000", linestyle=(0, (2, 1)), marker="*"),
    dict(color="#555555", linestyle=(0, (4, 1, 1, 1, 1, 1)), marker="p"),
    dict(color="#222222", linestyle=(0, (6, 2, 2, 2)), marker="d"),
    dict(color="#777777", linestyle=(0, (1, 1)), marker="8"),
    dict(color="#333333", linestyle=(0, (3, 3)), marker="<"),
    dict(color="#666666", linestyle=(0, (7, 1)), marker=">"),
]
# Every other integrator: slot k of the palette has colour k mod 7, marker k mod 5 and dashes
# k mod 6 (pairwise coprime counts), so the 210 slots differ from each other in at least one of them
# and neighbouring slots in all three. The colours (from Tol's, IBM's and Wong's colour-blind-safe sets) are kept apart
# in hue or lightness from the fixed styles' and the references' greys.
PALETTE_COLORS = ["#994F00", "#882255", "#999933", "#40B0A6", "#DC267F", "#332288", "#E1BE6A"]
PALETTE_MARKERS = ["<", ">", "H", "d", "8"]
PALETTE_DASHES = [(0, (2, 2, 6, 2)), (0, (1, 2, 4, 2)), (0, (6, 1, 1, 1)), (0, (2, 1, 2, 4)), (0, (5, 5)),
                  (0, (3, 1, 3, 1, 1, 1))]
PALETTE_SLOTS = len(PALETTE_COLORS) * len(PALETTE_MARKERS) * len(PALETTE_DASHES)


def palette_style(slot):
    return dict(color=PALETTE_COLORS[slot % len(PALETTE_COLORS)], linestyle=PALETTE_DASHES[slot % len(PALETTE_DASHES)],
                marker=PALETTE_MARKERS[slot % len(PALETTE_MARKERS)])


def preferred_slot(name):
    """The palette slot a name asks for: a hash of the name (not Python's hash(), which varies per process)."""
    return int.from_bytes(hashlib.sha256(name.encode("utf-8")).digest()[:8], "big") % PALETTE_SLOTS


REFERENCE_TRACE = dict(color="#BBBBBB", linestyle="-", linewidth=4.0, solid_capstyle="round")


def report_style():
    """A context in which figures get the report's look (odeval.mplstyle); it must hold from the
    figure's creation to its saving (the SVG ids are taken from it when saving)."""
    return matplotlib.style.context(STYLE_FILE)


class StyleBook:
    """The style of each method, and the order methods are listed in (the runs', from `integrators`).

    A name outside KNOWN_STYLES takes its preferred palette slot, or, when a method registered before
    it in the same report (names in sorted order) has that slot's colour, marker or dashes, the next
    slot with all three free: two of them share a colour only beyond 7 of them, a marker beyond 5,
    dashes beyond 6 (each still differs from the others in at least one)."""

    def __init__(self, integrators=None):
        self.integrators = integrators if integrators is not None else Integrators()
        self._extra = {}
        self._references = {}

    def sort_key(self, name):
        return self.integrators.sort_key(name)

    def integrator(self, name):
        if name in KNOWN_STYLES:
            return dict(KNOWN_STYLES[name])
        if name not in self._extra:
            self._extra[name] = self._free_slot(str(name))
        return palette_style(self._extra[name])

    def _free_slot(self, name):
        """The first slot from the preferred one on whose colour, marker and dashes no other method
        of this report has (each while the palette has one left)."""
        taken = set(self._extra.values())
        parts = [(len(PALETTE_COLORS), {slot % len(PALETTE_COLORS) for slot in taken}),
                 (len(PALETTE_MARKERS), {slot % len(PALETTE_MARKERS) for slot in taken}),
                 (len(PALETTE_DASHES), {slot % len(PALETTE_DASHES) for slot in taken})]
        start = preferred_slot(name)
        for step in range(PALETTE_SLOTS):
            slot = (start + step) % PALETTE_SLOTS
            if slot not in taken and all(slot % size not in used or len(used) == size for size, used in parts):
                return slot
        return start  # more than PALETTE_SLOTS methods: styles repeat

    def reference(self, name):
        if name not in self._references:
            self._references[name] = REFERENCE_STYLES[len(self._references) % len(REFERENCE_STYLES)]
        return dict(self._references[name])

    def register(self, integrators, references=()):
        """Assigns palette slots in sorted order, so the result never depends on plotting order."""
        for name in sorted(integrators, key=str):
            self.integrator(name)
        for name in sorted(references, key=str):
            self.reference(name)


def save_figure(fig, folder, stem):
    """Writes STEM.png and STEM.svg with fixed metadata (no date)."""
    png = stem + ".png"
    svg = stem + ".svg"
    fig.savefig(os.path.join(folder, png), format="png", metadata={"Software": SOFTWARE})
    fig.savefig(os.path.join(folder, svg), format="svg", metadata={"Date": None, "Creator": SOFTWARE})
    return png, svg
