"""What the figures draw, read from the matplotlib objects before they are saved: stability on a
logarithmic axis with "no limit up to X" as an open arrow (never a bar), the energy error as an
envelope on log-log axes, meshes as springs (lines), animations that update their artists."""

import os

import pytest
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.patches import Rectangle
from matplotlib.text import Annotation

from odeval_report import fig_animation, fig_drift, fig_stability
from odeval_report.figure_common import Scales
from odeval_report.integrators import Integrators
from odeval_report.style import StyleBook, report_style
from odeval_report.tables import load_results

from test_report import ANIMATION_FRAMES, write_synthetic_results


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    return load_results(write_synthetic_results(str(tmp_path_factory.mktemp("figures") / "results")))


@pytest.fixture
def captured(monkeypatch):
    """The figures the modules save, instead of files."""
    figures = {}

    def keep(fig, folder, stem):
        figures[stem] = fig
        return stem + ".png", stem + ".svg"
    for module in (fig_stability, fig_drift, fig_animation):
        monkeypatch.setattr(module, "save_figure", keep)
    return figures


def context(results):
    return Scales(results.manifest()), StyleBook(Integrators.from_results(results))


def test_stability_is_logarithmic_and_no_limit_found_is_an_open_arrow(results, captured, tmp_path):
    scales, styles = context(results)
    with report_style():
        fig_stability.draw("spring", results, scales, styles, str(tmp_path))
    ax = captured["stability_spring"].axes[0]
    assert ax.get_yscale() == "log"
    assert not [p for p in ax.patches if isinstance(p, Rectangle)], "bars drawn"
    arrows = [a for a in ax.texts if isinstance(a, Annotation) and a.arrow_patch is not None]
    assert len(arrows) == 1, "one arrow: implicit-euler's no limit found"
    assert arrows[0].arrow_patch.get_facecolor()[:3] == (1.0, 1.0, 1.0), "the arrow's head is open"
    texts = " ".join(a.get_text() for a in ax.texts)
    assert "no limit\nup to" in texts and "unstable at\nevery dt" in texts
    # every limit that was measured shows: the axis spans the smallest and the search's end
    low, high = ax.get_ylim()
    assert low < 0.2 * 2 * 3.14159 / (2 * 3.14159) and high > 1000 / (2 * 3.14159)


def test_energy_drift_is_an_envelope_on_log_log_axes_with_guides(results, captured, tmp_path):
    scales, styles = context(results)
    with report_style():
        fig_drift.draw("spring", results, scales, styles, str(tmp_path))
    ax = captured["energy_spring"].axes[0]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert len([c for c in ax.collections if isinstance(c, PolyCollection)]) == 5, "one faint band per method"
    assert {"t^1", "t^2"} <= {t.get_text() for t in ax.texts}


def test_envelope_is_the_maximum_over_windows():
    points = [(t, 1.0 + (t % 2), None) for t in range(1, 1001)]
    edge = fig_drift.envelope(points)
    assert len(edge) <= fig_drift.WINDOWS
    late = [e for e in edge if e[0] > 10]  # windows wide enough to hold an odd and an even t
    assert late and all(top == 2.0 and bottom == 1.0 for _, top, bottom in late)
    assert [t for t, _, _ in edge] == sorted(t for t, _, _ in edge)


def test_mesh_frames_draw_the_springs_over_the_reference(results, captured, tmp_path):
    scales, styles = context(results)
    with report_style():
        records = fig_animation.draw("rope", results, scales, styles, str(tmp_path))
    assert [r.kind for r in records] == ["trajectory", "animation"]
    fig = captured["trajectory_rope"]
    panels = [ax for ax in fig.axes if ax.get_visible()]
    assert [ax.get_title() for ax in panels] == ["explicit-euler", "symplectic-euler", "velocity-verlet", "rk4",
                                                 "forest-ruth"]
    verlet = panels[2]
    lines = [c for c in verlet.collections if isinstance(c, LineCollection)]
    assert len(lines) == 6, "three instants, each the reference's ghost and the method's mesh"
    assert all(len(c.get_segments()) == 4 for c in lines), "four springs each"
    assert "diverged" in " ".join(t.get_text() for t in panels[0].texts)
    gif = os.path.join(str(tmp_path), records[1].png)
    assert os.path.getsize(gif) > 1000


def test_animation_frames_update_the_same_artists(results, tmp_path, monkeypatch):
    """Every frame draws the same artists (updated, not added): the figure's artist count is the same
    after each frame."""
    counts = []
    original = fig_animation.FuncAnimation

    def counting(fig, show, frames, **options):
        def counted(k):
            result = show(k)
            counts.append(sum(len(ax.get_children()) for ax in fig.axes))
            return result
        return original(fig, counted, frames=frames, **options)
    monkeypatch.setattr(fig_animation, "FuncAnimation", counting)
    monkeypatch.setenv(fig_animation.FRAMES_VARIABLE, "3")
    scales, styles = context(results)
    with report_style():
        record = fig_animation.animation("kepler-circular", results, scales, styles, str(tmp_path))
    assert record.kind == "animation" and record.png == "animation_kepler-circular.gif"
    assert len(counts) >= 3 and len(set(counts)) == 1
    assert fig_animation.chosen_frames(ANIMATION_FRAMES + 1, 3) == [0, ANIMATION_FRAMES // 2, ANIMATION_FRAMES]


def test_a_float_case_is_its_own_dotted_line_with_its_own_fit(results, monkeypatch):
    """A float case (precision column) beside the double one of the same method: two lines in the method's
    style, the float one faded, each labelled with its own fitted order; rows without the column are double's."""
    from dataclasses import replace
    from odeval_report import fig_convergence
    figures = {}
    monkeypatch.setattr(fig_convergence, "save_figure", lambda fig, folder, stem: (figures.setdefault(stem, fig),
                                                                                   (stem + ".png", stem + ".svg"))[1])
    table, fits = results.get("convergence"), results.get("convergence_fits")
    rows = [r for r in table.rows if r.get("problem") == "spring" and r.get("integrator") == "rk4"]
    floats = [dict(r, precision="float", error_position=(r.get("error_position") or 0) * 3 + 1e-6) for r in rows]
    fit = next(r for r in fits.rows if r.get("problem") == "spring" and r.get("integrator") == "rk4")
    float_fit = dict(fit, precision="float", order=2.5)
    table = replace(table, rows=rows + floats)
    fits = replace(fits, rows=[fit, float_fit])
    scales, styles = context(results)
    record = fig_convergence.convergence_figure("spring", table, fits, scales, styles, "unused")
    assert record is not None and "float" in record.caption
    ax = figures["convergence_spring"].axes[0]
    lines = [line for line in ax.get_lines() if len(line.get_xdata()) == len(rows) and line.get_linestyle() != "None"]
    assert len(lines) == 2 and lines[0].get_linestyle() == lines[1].get_linestyle()
    assert sorted(str(line.get_alpha()) for line in lines) == [str(fig_convergence.FLOAT_ALPHA), "None"]
    labels = [t.get_text() for t in figures["convergence_spring"].legends[0].get_texts()]
    assert any(label.startswith("rk4: p = 4.01") for label in labels), labels
    assert any(label.startswith("rk4 (float): p = 2.50") for label in labels), labels


def test_a_float_floor_is_a_star_in_the_figure_and_a_cell_at_a_glance(results, monkeypatch):
    """A float case whose error turns upward (convergence_fits.error_turns_up) gets a star at
    (dt_of_smallest_error, smallest_error) in the position panel and its floor in the legend; one that
    does not turn gets neither. The at-a-glance page gives each problem's best float error."""
    from dataclasses import replace
    from odeval_report import fig_convergence, html_page
    from odeval_report.float_floor import best_floor, float_floors
    figures = {}
    monkeypatch.setattr(fig_convergence, "save_figure", lambda fig, folder, stem: (figures.setdefault(stem, fig),
                                                                                   (stem + ".png", stem + ".svg"))[1])
    table, fits = results.get("convergence"), results.get("convergence_fits")
    fit = {c: None for c in fits.columns}
    fit.update(problem="spring", expected_order=4, order=3.9, precision="float")
    columns = fits.columns + [c for c in ("precision", "smallest_error", "dt_of_smallest_error", "error_turns_up")
                              if c not in fits.columns]
    turning = dict(fit, integrator="rk4", smallest_error=2.5e-6, dt_of_smallest_error=0.054, error_turns_up=True)
    falling = dict(fit, integrator="velocity-verlet", smallest_error=4e-5, dt_of_smallest_error=1e-3,
                   error_turns_up=False)
    fits = replace(fits, columns=columns, rows=[turning, falling])
    floors = float_floors(fits)["spring"]
    assert floors["rk4"].turns_up and not floors["velocity-verlet"].turns_up
    assert best_floor(floors).integrator == "rk4"
    rows = [r for r in table.rows if r.get("problem") == "spring" and r.get("integrator") in ("rk4", "velocity-verlet")]
    floats = [dict(r, precision="float") for r in rows]
    scales, styles = context(results)
    fig_convergence.convergence_figure("spring", replace(table, rows=rows + floats), fits, scales, styles, "unused")
    ax = figures["convergence_spring"].axes[0]
    stars = [line for line in ax.get_lines() if line.get_marker() == "*"]
    period = scales.time("spring") or 1.0
    assert len(stars) == 1
    assert stars[0].get_xdata()[0] == pytest.approx(0.054 / period) and stars[0].get_ydata()[0] == 2.5e-6
    labels = [t.get_text() for t in figures["convergence_spring"].legends[0].get_texts()]
    assert any(label.startswith("rk4 (float)") and label.endswith("floor 2.5e-6") for label in labels), labels
    assert not any("velocity-verlet (float)" in label and "floor" in label for label in labels), labels

    class Folder:
        def get(self, name):
            return fits if name == "convergence_fits" else None
    section = "\n".join(html_page.float_section(Folder(), styles.integrators))
    assert "In float" in section and "<b>2.5e-6</b>" in section and "dt 5.4e-2 ↑" in section
    assert "dt 1.0e-3 ↑" not in section and "dt 1.0e-3" in section
