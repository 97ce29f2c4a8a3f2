"""Which integrators a report lists, in which order and how they look, all from the
results' manifests ("integrators": name, order, order_velocity_dependent, symplectic):
a new built-in integrator or a plugin is listed in the order the run names it and
gets a style of its own, the same for its name in every report."""

import json
import os
import subprocess
import sys

import pytest

from odeval_report.integrators import Integrator, Integrators, manifest_integrators
from odeval_report.style import KNOWN_STYLES, PALETTE_COLORS, PALETTE_DASHES, PALETTE_MARKERS, StyleBook
from odeval_report.tables import ReportError
from test_report import assert_clear_error, keep_only, report_environment, rewrite, run_main, write_synthetic_results

# In the order a run listed them: two the report has no fixed style for, between two it has.
LISTED = [("rk4", 4, 4, False), ("xpbd:substeps=8,iterations=1", 1, 1, False),
          ("implicit-euler-linear", 1, 1, False), ("explicit-euler", 1, 1, False)]


def relist(folder, listed):
    """Rewrites every table's manifest and rows to the integrators `listed` (in its order)."""
    names = [n for n, _, _, _ in listed]
    old = sorted({r["integrator"] for r in _rows(folder, "convergence_fits")})

    def change(document):
        document["manifest"]["integrators"] = [{"name": n, "order": p, "order_velocity_dependent": pv,
                                                "symplectic": s} for n, p, pv, s in listed]
        rows = [r for r in document["rows"] if r.get("integrator") in old[:len(names)]]
        for row in rows:
            row["integrator"] = names[old.index(row["integrator"])]
        document["rows"] = rows
    for name in sorted(n[:-5] for n in os.listdir(folder) if n.endswith(".json")):
        rewrite(folder, name, change)


def _rows(folder, name):
    with open(os.path.join(folder, name + ".json")) as f:
        return json.load(f)["rows"]


def fitted_order_rows(folder):
    """(problem, integrator) of the fitted-orders table in summary.md, in its order."""
    with open(os.path.join(folder, "report", "summary.md"), encoding="utf-8") as f:
        text = f.read()
    section = text[text.index("## Observed orders of convergence"):]
    section = section[:section.index("\n## ")] if "\n## " in section else section
    cells = [line.split("|")[1:3] for line in section.splitlines() if line.startswith("| ") and "---" not in line]
    return [(p.strip(), i.strip()) for p, i in cells[1:]]


def test_methods_are_listed_in_the_order_the_run_lists_them(tmp_path, capsys):
    folder = write_synthetic_results(str(tmp_path / "results"))
    keep_only(folder, "convergence", "convergence_fits", "stability")
    relist(folder, LISTED)
    done = run_main(capsys, folder)
    assert done.returncode == 0, done.stderr
    names = [n for n, _, _, _ in LISTED]
    rows = fitted_order_rows(folder)
    assert sorted({p for p, _ in rows}) == ["kepler-circular", "spring"]
    for problem in ("kepler-circular", "spring"):
        assert [i for p, i in rows if p == problem] == names


def test_a_malformed_integrators_entry_is_refused_naming_the_file(tmp_path, capsys):
    folder = write_synthetic_results(str(tmp_path / "results"))
    keep_only(folder, "stability")
    rewrite(folder, "stability", lambda d: d["manifest"]["integrators"].append({"name": "rk4", "order": "four"}))
    assert_clear_error(run_main(capsys, folder), "stability.json", "manifest \"integrators\" entry 6")


def test_manifest_integrators_read_every_field():
    manifest = {"integrators": [{"name": "forest-ruth", "order": 4, "order_velocity_dependent": 1,
                                 "symplectic": True}, {"name": "plugin-method"}]}
    assert manifest_integrators(manifest, "t.json") == [Integrator("forest-ruth", 4, 1, True),
                                                        Integrator("plugin-method", None, None, None)]
    assert manifest_integrators({}, "t.json") == []
    for bad in ({"integrators": {"name": "rk4"}}, {"integrators": [{"order": 2}]},
                {"integrators": [{"name": "rk4", "symplectic": "no"}]}, {"integrators": [{"name": "a", "order": 0}]}):
        with pytest.raises(ReportError, match="t.json: manifest \"integrators\""):
            manifest_integrators(bad, "t.json")


def test_each_name_is_listed_once_where_it_first_appears():
    listed = Integrators([Integrator("b"), Integrator("a", 2), Integrator("b", 3), Integrator("c")])
    assert listed.names == ["b", "a", "c"]
    assert listed.get("b") == Integrator("b")
    assert sorted(["zz-unlisted", "c", "a", "b", "aa-unlisted"], key=listed.sort_key) == \
        ["b", "a", "c", "aa-unlisted", "zz-unlisted"]


STYLE_OF = r"""
import sys
from odeval_report.style import StyleBook
book = StyleBook()
book.register(sys.argv[2:])
print(book.integrator(sys.argv[1]))
"""


def style_in_fresh_interpreter(name, *others):
    done = subprocess.run([sys.executable, "-c", STYLE_OF, name, name, *others], capture_output=True, text=True,
                          timeout=60, env=report_environment(PYTHONHASHSEED="random"))
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_a_name_has_the_same_style_in_every_process_and_beside_other_names():
    name = "xpbd:substeps=8,iterations=1"
    alone = style_in_fresh_interpreter(name)
    assert style_in_fresh_interpreter(name) == alone
    # Beside a name sorted before it that asks for another colour, marker and dashes, it keeps its style
    # (one that asks for the same would push it to the next free slot).
    book = StyleBook()
    book.register([name])
    mine = book.integrator(name)
    other = next(n for n in (f"aaa-plugin-{i}" for i in range(40)) if _clash_free(n, mine))
    assert style_in_fresh_interpreter(name, other) == alone


def _clash_free(other, style):
    book = StyleBook()
    book.register([other])
    theirs = book.integrator(other)
    return all(theirs[k] != style[k] for k in ("color", "marker", "linestyle"))


def test_known_integrators_keep_their_fixed_styles():
    book = StyleBook()
    book.register(list(KNOWN_STYLES) + ["implicit-euler-linear", "implicit-euler-linear-full"])
    for name, style in KNOWN_STYLES.items():
        assert book.integrator(name) == style


def test_the_methods_of_one_report_differ_in_colour_marker_and_dashes_while_the_palette_lasts():
    names = [f"plugin-{i}" for i in range(40)]
    book = StyleBook()
    book.register(names)
    styles = [book.integrator(n) for n in sorted(names)]
    for key, size in (("color", len(PALETTE_COLORS)), ("marker", len(PALETTE_MARKERS)),
                      ("linestyle", len(PALETTE_DASHES))):
        first = [s[key] for s in styles[:size]]
        assert len(set(map(str, first))) == size, f"{key} repeats among the first {size} methods"
    assert len({str(sorted(s.items())) for s in styles}) == len(styles), "two methods share a whole style"
    for s in styles:
        assert s["color"] not in {k["color"] for k in KNOWN_STYLES.values()}
