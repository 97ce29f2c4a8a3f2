"""Tests of the report package (reports/odeval_report, run as python3 -m odeval_report).

Two kinds of input, same checks:
- "synthetic": a small results folder written by write_synthetic_results()
  below (so the tests mean something without a build);
- "study": the folder of a small study: the one a ctest fixture ran, passed as
  ODEVAL_RESULTS_DIR, or else one these tests run themselves
  (tests/support/study_results.py). It is copied to a temporary folder
  so that tests never race each other on one report/.

Run: /usr/bin/python3 -m pytest -q tests/report
"""

import html
import html.parser
import json
import math
import os
import re
import shutil
import subprocess
import sys

import pytest

from conftest import REPO
from odeval_report import cli as report_cli
from study_results import study_results

REPORT_COMMAND = [sys.executable, "-m", "odeval_report"]

INTEGRATORS = [("explicit-euler", 1, False), ("symplectic-euler", 1, True), ("velocity-verlet", 2, True),
               ("rk4", 4, False), ("forest-ruth", 4, True)]
PROBLEMS = {"spring": 2 * math.pi, "kepler-circular": 2 * math.pi, "cloth": 1.2}


# ---------------------------------------------------------------- synthetic results

def manifest():
    return {
        "tool": "odeval", "git_revision": "0123abc", "libraries": "SUNDIALS 6.4.1, GSL 2.7.1, Eigen 3.4.0",
        "compiler": "13.2.0", "command_line": "/opt/odeval/build/odeval study --out /tmp/somewhere/results",
        "problems": [{"name": name, "description": f"the {name} problem", "particles": 2, "pinned": 1,
                      "forces": ["spring k=1"], "t0": 0.0,
                      "scales": {"length": 1.0, "velocity": 1.0, "time": period, "energy": 0.5, "momentum": 1.0,
                                 "angular_momentum": 1.0},
                      "run": {"t_end": 1.37 * period}, "closed_form": True}
                     for name, period in sorted(PROBLEMS.items())],
        "integrators": [{"name": n, "order": p, "order_velocity_dependent": p, "symplectic": s}
                        for n, p, s in INTEGRATORS],
        "references": "analytic, cvode-adams, gsl-rk8pd",
        "wall_seconds": 3.5,
    }


def write_table(folder, name, columns, rows, title=None, notes=()):
    document = {"schema_version": 1, "table": name, "title": title or name.replace("_", " "), "columns": columns,
                "rows": [dict(zip(columns, r)) for r in rows], "notes": list(notes), "manifest": manifest()}
    with open(os.path.join(folder, name + ".json"), "w") as f:
        json.dump(document, f, indent=2, sort_keys=True)
    with open(os.path.join(folder, name + ".csv"), "w") as f:
        f.write(",".join(columns) + "\n" + "".join(",".join("" if v is None else str(v) for v in r) + "\n"
                                                    for r in rows))


def convergence_tables(folder):
    rows, fits = [], []
    for problem in ("spring", "kepler-circular"):
        for name, order, _ in INTEGRATORS:
            for k in range(2, 9):
                dt = 2.0 ** -k
                error = 0.3 * dt ** order
                diverged = name == "explicit-euler" and k == 2
                floor = error < 1e-13
                rows.append([problem, name, dt, int(1 / dt), 4 * int(1 / dt), None if diverged else max(error, 1e-14),
                             None if diverged else 2 * max(error, 1e-14), float(order), not (diverged or floor or k == 2),
                             "diverged at t = 3.2" if diverged else "ok", 0.001, 1e-15, None])
            fits.append([problem, name, order + 0.01, order, order - 0.02, 5, "dt = 0.25 (pre-asymptotic)",
                         "closed-form", 1e-15, "closed form in double against long double",
                         "adequate: every error is above 100 x the reference's", "as theory", "as_theory",
                         "adequate"])
    fits[-1][-3] = "DIFFERS from theory"
    fits[-1][-2] = "differs"
    write_table(folder, "convergence", ["problem", "integrator", "dt", "steps", "force_evaluations",
                                        "error_position", "error_velocity", "local_order", "in_fit", "status",
                                        "wall_seconds", "reference_error", "error_position_long_double"], rows,
                notes=["errors / L over 10 output times"])
    write_table(folder, "convergence_fits", ["problem", "integrator", "order", "expected_order", "order_velocity",
                                             "points_used", "left_out", "reference", "reference_error",
                                             "reference_error_method", "adequacy", "verdict", "verdict_code",
                                             "adequacy_code"], fits)


# What theory expects of each method's energy error (rk4: none stated, so its secular class is no verdict).
EXPECTED_CLASS = {"explicit-euler": "exponential", "symplectic-euler": "bounded", "velocity-verlet": "bounded",
                  "rk4": "", "forest-ruth": "secular"}


def drift_tables(folder):
    summary, series = [], []
    classes = {"explicit-euler": "exponential", "symplectic-euler": "bounded", "velocity-verlet": "bounded",
               "rk4": "secular", "forest-ruth": "bounded"}
    for problem in ("spring", "kepler-circular"):
        period = PROBLEMS[problem]
        for name, order, _ in INTEGRATORS:
            dt = 0.01
            for i in range(0, 301):
                t = i * period
                energy = {"exponential": 1e-4 * math.exp(t / 200), "bounded": 1e-5 * (1.5 + math.sin(i)),
                          "secular": 1e-10 * (t + 1)}[classes[name]]
                series.append([problem, name, dt, t, energy if i else 0.0, 1e-6 * (t + 1) ** (1 + (not _))])
            summary.append([problem, name, dt, 300 * period, "energy", 1e-3, 1e-4, classes[name], 1.0, 0.1, 1e-2,
                            1e-12, 1e-12, "ok", 0.1, "ok", EXPECTED_CLASS[name]])
    write_table(folder, "drift", ["problem", "integrator", "dt", "t_end", "measure", "max_rel_energy_error",
                                  "final_rel_energy_error", "class", "growth_exponent", "growth_rate",
                                  "max_position_error", "max_momentum_drift", "max_angular_momentum_drift",
                                  "status", "wall_seconds", "status_code", "expected_class"], summary)
    write_table(folder, "drift_series", ["problem", "integrator", "dt", "t", "rel_energy_error", "position_error"],
                series)


def other_tables(folder):
    limits = {"explicit-euler": None, "symplectic-euler": 2.0, "velocity-verlet": 2.0, "rk4": 2.828,
              "forest-ruth": 1.5735}
    stability = [["spring", n, "none" if limits[n] is None else 0.99 * limits[n], limits[n],
                  None if limits[n] is None else 0.99, "h w < limit", 40, None,
                  "unstable" if limits[n] is None else "as_theory"] for n, _, _ in INTEGRATORS]
    # An implicit method that stayed stable to the search's end: "no limit up to 1000".
    stability.append(["spring", "implicit-euler", 1000.0, None, None, "A-stable", 12, None, "no_limit_found"])
    write_table(folder, "stability", ["problem", "integrator", "span", "largest_stable_dt", "theoretical_dt",
                                      "ratio", "theory_note", "runs", "stable_at_frame_time", "verdict_code"],
                [[r[0], r[1], "100 periods"] + r[2:] for r in stability])
    work = []
    for name, order, _ in INTEGRATORS:
        for k in range(2, 8):
            dt = 2.0 ** -k
            work.append(["spring", name, "integrator", dt, None, int(order * 10 / dt), 0.3 * dt ** order,
                         1e-5 / dt, "ok"])
    for tol in (1e-6, 1e-8, 1e-10):
        work.append(["spring", "cvode-adams", "reference", None, tol, int(50 / tol ** 0.2), tol * 10, 2e-4, "ok"])
    write_table(folder, "workprecision", ["problem", "method", "kind", "dt", "tolerance", "force_evaluations",
                                          "error_position", "wall_seconds", "status"], work)
    write_table(folder, "gates", ["gate", "problem", "integrator", "measured", "threshold", "verdict"],
                [["order", "spring", "rk4", 4.01, 3.8, "pass"], ["order", "spring", "forest-ruth", 3.1, 3.8, "fail"]])


def trajectory_table(folder):
    particles = 4
    columns = ["problem", "integrator", "dt", "t"] + [f"{a}{i}" for i in range(particles)
                                                      for a in ("x", "y", "z", "vx", "vy", "vz")]
    rows = []
    for problem in ("spring", "kepler-circular", "cloth"):
        for name in ["reference"] + [n for n, _, _ in INTEGRATORS]:
            drift = 1.0 if name == "reference" else 1.03
            for i in range(60):
                t = 0.1 * i
                state = []
                for p in range(particles):
                    if problem == "cloth":
                        state += [p % 2 * 1.0, -(p // 2) - 0.01 * t * t * drift, 0.0, 0.0, -0.02 * t, 0.0]
                    elif problem == "spring" and p == 0:
                        state += [0.0] * 6  # the pinned anchor
                    else:
                        a = t * drift + p
                        state += [math.cos(a) * drift ** i, math.sin(a), 0.0, -math.sin(a), math.cos(a), 0.0]
                rows.append([problem, name, None if name == "reference" else 0.1, t] + state)
    write_table(folder, "trajectories", columns, rows)


ANIMATION_FRAMES = 8


def animation_tables(folder):
    """A rope of 5 particles swinging down (springs i, i+1) and two bodies on a circle, each method
    drifting off the reference a little; explicit Euler's rope diverges half way (empty positions)."""
    particles = 5
    columns = ["problem", "integrator", "dt", "frame", "t"] + [f"{a}{i}" for i in range(particles) for a in "xyz"]
    rows = []
    for problem in ("rope", "kepler-circular"):
        for name in ["reference"] + [n for n, _, _ in INTEGRATORS]:
            off = 0.0 if name == "reference" else 0.02 * (1 + [n for n, _, _ in INTEGRATORS].index(name))
            for k in range(ANIMATION_FRAMES + 1):
                t = 0.25 * k
                state = []
                for p in range(particles):
                    if problem == "rope":
                        angle = (1 + off) * 0.8 * math.sin(t) - math.pi / 2
                        state += [p * 0.2 * math.cos(angle), p * 0.2 * math.sin(angle), 0.0]
                    elif p < 2:
                        a = (1 + off) * t + math.pi * p
                        state += [math.cos(a), math.sin(a), 0.0]
                    else:
                        state += [None] * 3
                if name == "explicit-euler" and problem == "rope" and k > ANIMATION_FRAMES // 2:
                    state = [None] * len(state)
                rows.append([problem, name, None if name == "reference" else 0.05, k, t] + state)
    write_table(folder, "animation_frames", columns, rows)
    write_table(folder, "animation_frames_springs", ["problem", "i", "j"],
                [["rope", i, i + 1] for i in range(particles - 1)])


def write_synthetic_results(folder):
    os.makedirs(folder, exist_ok=True)
    convergence_tables(folder)
    drift_tables(folder)
    other_tables(folder)
    trajectory_table(folder)
    animation_tables(folder)
    return folder


# ---------------------------------------------------------------- fixtures and helpers

@pytest.fixture(scope="module", params=["synthetic", "study"])
def results_dir(request, tmp_path_factory):
    """A results folder of one kind in a fresh temporary folder (one per module: building a
    report takes seconds, and the checks below only read it)."""
    target = tmp_path_factory.mktemp(request.param) / "results"
    if request.param == "synthetic":
        return str(write_synthetic_results(str(target)))
    source, why_not = study_results(tmp_path_factory.mktemp("study-run"))
    if source is None:
        pytest.fail(why_not)
    shutil.copytree(source, target, ignore=shutil.ignore_patterns("report"))
    return str(target)


@pytest.fixture(scope="module")
def built(results_dir):
    """(results folder, report folder, index.html text) after one run of the report."""
    assert report_cli.main([results_dir]) == 0
    report = os.path.join(results_dir, "report")
    with open(os.path.join(report, "index.html"), encoding="utf-8") as f:
        return results_dir, report, f.read()


def tables_text(report):
    """tables.html: every raw table and the manifest."""
    with open(os.path.join(report, "tables.html"), encoding="utf-8") as f:
        return f.read()


def load(results_dir, name):
    path = os.path.join(results_dir, name + ".json")
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        return json.load(f)


def positive(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) and value > 0


def problems_with(results_dir, table, column):
    """Problems of a table with at least one value a log axis can show: each must have its figure."""
    document = load(results_dir, table)
    if document is None:
        return set()
    return {r["problem"] for r in document["rows"] if positive(r.get(column))}


def expected_figures(results_dir):
    """Figure stems that the tables call for, derived here from the tables (not from the report's code)."""
    stems = {f"convergence_{p}" for p in problems_with(results_dir, "convergence", "error_position")}
    stems |= {f"energy_{p}" for p in problems_with(results_dir, "drift_series", "rel_energy_error")}
    stems |= {f"position_{p}" for p in problems_with(results_dir, "drift_series", "position_error")}
    stems |= {f"workprecision_{p}" for p in problems_with(results_dir, "workprecision", "error_position")}
    drift = load(results_dir, "drift")
    # A visible energy loss (of 1% of the energy scale) calls for the signed plot.
    stems |= {f"dissipation_{r['problem']}" for r in (drift or {"rows": []})["rows"]
              if r.get("energy_trend") == "loss" and (r.get("max_rel_energy_error") or 0) >= 0.01}
    stability = load(results_dir, "stability")
    stems |= {f"stability_{r['problem']}" for r in (stability or {"rows": []})["rows"]}
    trajectories = load(results_dir, "trajectories")
    stems |= {f"trajectory_{r['problem']}" for r in (trajectories or {"rows": []})["rows"]}
    return stems


class LinkCollector(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links = []

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if key in ("href", "src") and value is not None:
                self.links.append(value)


def report_environment(**extra):
    """This environment with the source tree's package first on PYTHONPATH, as odeval runs it."""
    path = [os.path.join(REPO, "reports")] + ([os.environ["PYTHONPATH"]] if os.environ.get("PYTHONPATH") else [])
    return dict(os.environ, PYTHONPATH=os.pathsep.join(path), PYTHONDONTWRITEBYTECODE="1", **extra)


def run_script(*args, jobs=None):
    """python3 -m odeval_report ARGS in a fresh interpreter."""
    env = report_environment(**({"ODEVAL_REPORT_JOBS": str(jobs)} if jobs is not None else {}))
    return subprocess.run([*REPORT_COMMAND, *args], capture_output=True, text=True, timeout=300, env=env)


def report_bytes(report):
    return {name: open(os.path.join(report, name), "rb").read() for name in sorted(os.listdir(report))
            if name.endswith((".png", ".svg", ".gif"))}


# ---------------------------------------------------------------- the report on good inputs

def test_every_expected_figure_is_written_and_not_empty(built):
    results_dir, report, _ = built
    expected = expected_figures(results_dir)
    assert expected, "the tables call for no figure at all"
    for stem in sorted(expected):
        for ext in ("png", "svg"):
            path = os.path.join(report, f"{stem}.{ext}")
            assert os.path.isfile(path), f"missing figure {stem}.{ext}"
            assert os.path.getsize(path) > 1000, f"figure {stem}.{ext} is (nearly) empty"
    with open(os.path.join(report, next(iter(sorted(expected))) + ".png"), "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_every_json_table_appears_in_the_html(built):
    results_dir, report, _ = built
    page = tables_text(report)
    tables = [n[:-5] for n in sorted(os.listdir(results_dir)) if n.endswith(".json")]
    assert tables
    for name in tables:
        assert f'id="table-{name}"' in page, f"table {name} has no section in index.html"
        title = load(results_dir, name)["title"]
        assert html.escape(title) in page, f"the title of {name} is not in index.html"


def test_index_opens_on_the_matrix_then_the_problems_and_tables_have_a_page(built):
    results_dir, report, page = built
    glance = page.index('<section id="glance">')
    problems = [m.start() for m in re.finditer(r'<section id="problem-', page)]
    assert problems and glance < min(problems)
    assert '<section id="tables">' not in page
    tables = tables_text(report)
    assert tables.index('<section id="tables">') < tables.index('<section id="manifest">')


def page_ids(text):
    return set(re.findall(r'\bid="([^"]+)"', text))


def test_html_has_no_absolute_paths_and_no_missing_links(built):
    results_dir, report, index = built
    pages = {"index.html": index, "tables.html": tables_text(report)}
    for name, page in pages.items():
        assert results_dir not in page and os.path.realpath(results_dir) not in page
        assert REPO not in page
        assert not re.search(r"(?<![\w.:/~<-])/(?:home|root|tmp|usr|opt|work|var|mnt|Users)/", page)
        collector = LinkCollector()
        collector.feed(page)
        assert collector.links
        for link in collector.links:
            target, _, fragment = html.unescape(link).partition("#")
            assert not re.match(r"^(/|file:|[A-Za-z]:\\|[a-z]+://)", target), f"non-relative link {link}"
            if target:
                assert os.path.isfile(os.path.normpath(os.path.join(report, target))), f"link to a missing file: {link}"
            if fragment:
                assert fragment in page_ids(pages[target or name]), f"{name}: dangling anchor {link}"


def test_summary_md_lists_the_verdicts(built):
    results_dir, report, _ = built
    with open(os.path.join(report, "summary.md"), encoding="utf-8") as f:
        text = f.read()
    assert text.startswith("# odeval validation report")
    if load(results_dir, "convergence_fits"):
        assert "## Observed orders of convergence" in text
    assert results_dir not in text


def test_two_runs_give_identical_figures(built):
    """The second run is the package as a program (as `odeval report` runs it), in a fresh process,
    drawing every figure itself: the worker processes of the first run must not change a byte."""
    results_dir, report, page = built
    first = report_bytes(report)
    done = run_script(results_dir, jobs=1)
    assert done.returncode == 0, done.stderr
    second = report_bytes(report)
    assert sorted(first) == sorted(second)
    for name in sorted(first):
        assert first[name] == second[name], f"{name} differs between two runs"
    with open(os.path.join(report, "index.html"), encoding="utf-8") as f:
        assert f.read() == page, "index.html differs between two runs"


def test_every_table_names_the_run_it_comes_from(built):
    results_dir, report, _ = built
    page = tables_text(report)
    with open(os.path.join(report, "summary.md"), encoding="utf-8") as f:
        summary = f.read()
    for name in sorted(n[:-5] for n in os.listdir(results_dir) if n.endswith(".json")):
        section = page[page.index(f'<section id="table-{name}">'):]
        section = section[:section.index("</section>")]
        run = load(results_dir, name)["manifest"].get("run")
        if run:
            assert f"Run <code>{run['id']}</code>" in section, f"{name}: its run is not next to it"
            assert f"- `{name}`: " in summary and f"run `{run['id']}`" in summary
        else:
            assert "Run: not recorded" in section, f"{name}: no word that its run is unknown"


# ---------------------------------------------------------------- synthetic-only checks of content

@pytest.fixture(scope="module")
def synthetic_built(tmp_path_factory):
    """(results folder, report folder, index.html text) of the synthetic results alone: the checks
    below know what those tables say."""
    results_dir = write_synthetic_results(str(tmp_path_factory.mktemp("synthetic-only") / "results"))
    assert report_cli.main([results_dir]) == 0
    report = os.path.join(results_dir, "report")
    with open(os.path.join(report, "index.html"), encoding="utf-8") as f:
        return results_dir, report, f.read()


def test_synthetic_matrix_shows_orders_drift_classes_stability_and_gates(synthetic_built):
    results_dir, report, page = synthetic_built
    glance = page[page.index('<section id="glance">'):page.index('<section id="problem-')]
    assert "Accuracy gates" in glance and "✗ fail" in glance and "✓ pass" in glance
    assert 'href="#order-kepler-circular-forest-ruth"' in glance and "4.01 ≠ 4" in glance
    assert "exponential" in glance and "• secular" in glance
    assert 'href="#drift-kepler-circular-forest-ruth" title="bounded: theory: secular"><span class="kind">E</span>✗ bounded' \
        in glance
    assert "✗ unstable" in glance and "≥ 1000" in glance
    assert '<th class="problem"><a href="#problem-spring">spring</a></th>' in glance
    with open(os.path.join(results_dir, "report", "summary.md"), encoding="utf-8") as f:
        summary = f.read()
    assert "## At a glance" in summary and "| kepler-circular | o✓ d✓ |" in summary and "| o✗ d✗ |" in summary
    assert "…/build/odeval" in tables_text(report)  # the command line, without the machine's folders


def keep_only(folder, *names):
    for name in sorted(os.listdir(folder)):
        if name.endswith(".json") and name[:-5] not in names:
            os.remove(os.path.join(folder, name))


def test_missing_tables_are_named_and_the_rest_is_still_plotted(tmp_path):
    folder = write_synthetic_results(str(tmp_path / "results"))
    keep_only(folder, "convergence", "stability")
    assert report_cli.main([folder]) == 0
    report = os.path.join(folder, "report")
    page = open(os.path.join(report, "index.html"), encoding="utf-8").read()
    assert "No trajectories.json" in page and "<code>drift_series</code>" in page
    assert os.path.isfile(os.path.join(report, "convergence_spring.svg"))
    assert not any(n.startswith(("trajectory_", "energy_")) for n in os.listdir(report))


def test_stale_figures_of_an_earlier_run_are_removed(tmp_path):
    folder = write_synthetic_results(str(tmp_path / "results"))
    keep_only(folder, "stability")
    os.makedirs(os.path.join(folder, "report"))
    stale = os.path.join(folder, "report", "convergence_gone.png")
    open(stale, "wb").write(b"old")
    assert report_cli.main([folder]) == 0
    assert not os.path.exists(stale)


# ---------------------------------------------------------------- clear errors on bad inputs

def assert_clear_error(done, *names):
    assert done.returncode == 2, (done.returncode, done.stderr)
    assert "Traceback" not in done.stderr
    assert done.stderr.count("\n") == 1, f"expected one line: {done.stderr}"
    for name in names:
        assert name in done.stderr, f"{name!r} not in: {done.stderr}"


def run_main(capsys, folder):
    """main() in this process (cheaper than a new interpreter); same code, same status and message."""
    capsys.readouterr()
    status = report_cli.main([folder])
    captured = capsys.readouterr()
    return subprocess.CompletedProcess([*REPORT_COMMAND, folder], status, captured.out, captured.err)


def test_missing_results_folder(tmp_path):
    missing = str(tmp_path / "no-such-results")
    assert_clear_error(run_script(missing), missing, "does not exist")


def test_folder_without_tables(tmp_path, capsys):
    assert_clear_error(run_main(capsys, str(tmp_path)), str(tmp_path), "no study tables")


def test_invalid_json_names_the_file(tmp_path, capsys):
    folder = write_synthetic_results(str(tmp_path / "results"))
    with open(os.path.join(folder, "drift.json"), "w") as f:
        f.write('{"schema_version": 1, "table": "drift", "rows": [')
    assert_clear_error(run_main(capsys, folder), "drift.json", "not valid JSON")


def rewrite(folder, name, change):
    path = os.path.join(folder, name + ".json")
    with open(path) as f:
        document = json.load(f)
    change(document)
    with open(path, "w") as f:
        json.dump(document, f)


def test_wrong_schema_version_names_the_file(tmp_path, capsys):
    folder = write_synthetic_results(str(tmp_path / "results"))
    rewrite(folder, "stability", lambda d: d.update(schema_version=2))
    assert_clear_error(run_main(capsys, folder), "stability.json", "schema_version")


def test_missing_column_names_the_file_and_the_column(tmp_path, capsys):
    folder = write_synthetic_results(str(tmp_path / "results"))

    def drop_dt(document):
        document["columns"].remove("dt")
        for row in document["rows"]:
            del row["dt"]
    rewrite(folder, "convergence", drop_dt)
    assert_clear_error(run_main(capsys, folder), "convergence.json", "dt")


def test_row_without_a_column_names_the_file(tmp_path, capsys):
    folder = write_synthetic_results(str(tmp_path / "results"))
    rewrite(folder, "gates", lambda d: d["rows"][1].pop("verdict"))
    assert_clear_error(run_main(capsys, folder), "gates.json", "row 2")


def test_missing_results_folder_in_process(tmp_path, capsys):
    missing = str(tmp_path / "absent")
    assert_clear_error(run_main(capsys, missing), missing, "does not exist")


# ---------------------------------------------------------------- which run wrote each table

RUN_A, RUN_B = "a0a0a0a0a0a0a0a0", "b1b1b1b1b1b1b1b1"
EARLIER, LATER = "2025-01-01T10:00:00.000000Z", "2025-01-02T10:00:00.000000Z"


def sha256_file(path):
    import hashlib
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def as_run(folder, names, run_id, published, listed=None, shard=None, **manifest):
    """Rewrites the tables `names` as published by one run (which wrote `listed`, by default `names`),
    each recording the SHA-256 of its .csv, as odeval writes them."""
    for name in names:
        def change(document):
            record = {"id": run_id, "command": "study", "started": published, "published": published,
                      "sweep": "5e5e5e5e5e5e5e5e", "tables": sorted(listed or names)}
            if shard:
                record["shard"] = shard
            document["manifest"]["run"] = record
            document["manifest"].update(manifest)
            csv = os.path.join(folder, name + ".csv")
            document["files"] = {name + ".csv": sha256_file(csv)} if os.path.isfile(csv) else {}
        rewrite(folder, name, change)


def table_names(folder):
    return sorted(n[:-5] for n in os.listdir(folder) if n.endswith(".json"))


def small_results(tmp_path):
    """The synthetic results without the tables that call for most figures: these tests read the page."""
    folder = write_synthetic_results(str(tmp_path / "results"))
    keep_only(folder, "convergence", "convergence_fits", "drift", "stability", "gates")
    return folder


def report_page(folder):
    """index.html and tables.html, one after the other."""
    pages = []
    for name in ("index.html", "tables.html"):
        with open(os.path.join(folder, "report", name), encoding="utf-8") as f:
            pages.append(f.read())
    return "\n".join(pages)


def test_one_run_is_one_result_without_a_warning(tmp_path, capsys):
    folder = small_results(tmp_path)
    as_run(folder, table_names(folder), RUN_A, EARLIER)
    done = run_main(capsys, folder)
    assert done.returncode == 0, done.stderr
    assert "warning" not in done.stderr
    page = report_page(folder)
    assert page.count(f"Run <code>{RUN_A}</code>") == len(table_names(folder))
    assert "⚠" not in page and "runs, at one revision" not in page


def test_runs_at_one_revision_on_the_same_problems_are_shown_side_by_side(tmp_path, capsys):
    folder = small_results(tmp_path)
    convergence = ["convergence", "convergence_fits"]
    as_run(folder, convergence, RUN_A, EARLIER)
    as_run(folder, [n for n in table_names(folder) if n not in convergence], RUN_B, LATER)
    done = run_main(capsys, folder)
    assert done.returncode == 0, done.stderr
    assert "warning" not in done.stderr
    page = report_page(folder)
    assert "The tables come from 2 runs, at one revision and on the same problems" in page
    for name in table_names(folder):
        section = page[page.index(f'<section id="table-{name}">'):]
        assert f"Run <code>{RUN_A if name in convergence else RUN_B}</code>" in section[:section.index("</section>")]


def test_runs_at_different_revisions_are_shown_with_a_warning_naming_them(tmp_path, capsys):
    folder = small_results(tmp_path)
    drift = ["drift"]
    as_run(folder, [n for n in table_names(folder) if n not in drift], RUN_A, EARLIER)
    as_run(folder, drift, RUN_B, LATER, git_revision="fedcba9")
    done = run_main(capsys, folder)
    assert done.returncode == 0, done.stderr
    warning = next(line for line in done.stderr.splitlines() if "different revisions" in line)
    assert f"run {RUN_B} (drift) at fedcba9" in warning
    assert f"run {RUN_A} (convergence, convergence_fits, gates, stability) at 0123abc" in warning
    assert "⚠ tables of runs at different revisions" in report_page(folder)


def test_a_shard_is_shown_as_part_of_a_sweep(tmp_path, capsys):
    folder = small_results(tmp_path)
    as_run(folder, table_names(folder), RUN_A, EARLIER, shard="1/4")
    done = run_main(capsys, folder)
    assert done.returncode == 0, done.stderr
    assert "is shard 1/4 of a sweep" in done.stderr and "odeval merge" in done.stderr
    assert "shard 1/4" in report_page(folder)


def test_a_publication_cut_short_between_its_tables_is_refused(tmp_path, capsys):
    """Run B wrote the convergence tables over run A's and was killed between the two: its
    convergence is in place, its convergence_fits is still A's."""
    folder = small_results(tmp_path)
    as_run(folder, table_names(folder), RUN_A, EARLIER)
    as_run(folder, ["convergence"], RUN_B, LATER, listed=["convergence", "convergence_fits"])
    done = run_main(capsys, folder)
    assert_clear_error(done, "convergence_fits.json", f"is from run {RUN_A}", f"earlier than run {RUN_B}",
                       "not whole runs")
    assert not os.path.exists(os.path.join(folder, "report", "index.html"))


def test_a_missing_table_of_a_run_is_refused(tmp_path, capsys):
    folder = small_results(tmp_path)
    as_run(folder, table_names(folder), RUN_A, EARLIER)
    os.remove(os.path.join(folder, "drift.json"))
    assert_clear_error(run_main(capsys, folder), "drift.json is missing", f"run {RUN_A}")


def test_a_csv_of_another_run_is_refused(tmp_path, capsys):
    """Cut short within one table: its .csv renamed into place, its .json not yet."""
    folder = small_results(tmp_path)
    as_run(folder, table_names(folder), RUN_A, EARLIER)
    with open(os.path.join(folder, "stability.csv"), "a") as f:
        f.write("another run's row\n")
    assert_clear_error(run_main(capsys, folder), "stability.csv is not the file stability.json was published with")


def test_tables_without_a_run_record_beside_recorded_ones_are_named(tmp_path, capsys):
    folder = small_results(tmp_path)
    as_run(folder, [n for n in table_names(folder) if n != "gates"], RUN_A, EARLIER)
    done = run_main(capsys, folder)
    assert done.returncode == 0, done.stderr
    assert "which run wrote gates cannot be told" in done.stderr
    page = report_page(folder)
    section = page[page.index('<section id="table-gates">'):]
    assert "Run: not recorded" in section[:section.index("</section>")]


def _workprecision_points(rows, method, column):
    from odeval_report import fig_workprecision
    return fig_workprecision.method_points(rows, "integrator", method, column)


def test_workprecision_points_take_work_not_force_evaluations():
    """The figure's work axis is the table's work (the implicit methods' linear algebra included); a table
    without that column is drawn against its force evaluations."""
    from odeval_report import fig_workprecision
    assert fig_workprecision.PANELS[0][0] == "work"
    rows = [{"method": "implicit-euler", "kind": "integrator", "force_evaluations": 100, "work": 900.0,
             "error_position": 1e-3, "wall_seconds": 0.1},
            {"method": "implicit-euler", "kind": "integrator", "force_evaluations": 200, "work": 1800.0,
             "error_position": 5e-4, "wall_seconds": 0.2},
            {"method": "rk4", "kind": "integrator", "force_evaluations": 400, "error_position": 1e-6,
             "wall_seconds": 0.05}]
    assert _workprecision_points(rows, "implicit-euler", "work") == [(900.0, 1e-3), (1800.0, 5e-4)]
    assert _workprecision_points(rows, "rk4", "work") == [(400, 1e-6)]  # no work column: its force evaluations
    assert _workprecision_points(rows, "implicit-euler", "wall_seconds") == [(0.1, 1e-3), (0.2, 5e-4)]
