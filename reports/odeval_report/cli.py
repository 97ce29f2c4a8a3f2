"""The command line: python3 -m odeval_report DIR writes DIR/report/ (figures, index.html, summary.md).

Exit status: 0 when the report is written, 2 when an input is missing or
corrupt, or the folder's tables are not whole runs (one line on stderr naming
the files; runs.py), 1 for anything unexpected."""

import argparse
import multiprocessing
import os
import sys
import time

from . import fig_animation, fig_advice, fig_convergence, fig_drift, fig_stability, fig_trajectories, fig_workprecision
from .figure_common import Scales
from .html_page import TABLES_PAGE, render_index, render_tables
from .integrators import Integrators
from .runs import check_runs
from .style import StyleBook, report_style
from .summary import build_summary
from .summary_md import render_summary_md
from .verdicts import verdict_matrix
from .tables import REPORT_SUBDIR, ReportError, load_results

EXIT_INPUT_ERROR = 2

# Each family module offers problems(results) and draw(problem, results, scales, styles, folder).
FIGURE_FAMILIES = [fig_animation, fig_convergence, fig_drift, fig_workprecision, fig_stability, fig_trajectories, fig_advice]
JOBS_VARIABLE = "ODEVAL_REPORT_JOBS"  # worker processes for the figures; 1 draws them in this process

# What the workers draw from: set before the pool forks, so the tables are not pickled per job.
_context = None

# Which figures are skipped when a table is missing: told to the reader, not silently dropped.
SKIPPED_WITHOUT = {
    "convergence": "convergence plots",
    "drift_series": "energy and position error against time",
    "workprecision": "work-precision plots",
    "stability": "stability bar charts",
    "trajectories": "phase portraits and orbits",
    "animation_frames": "animations of the light problems (rope, orbits)",
    "animation_cloth": "the cloth's meshes and animation",
}


def prepare_report_folder(folder):
    """Creates DIR/report and removes figures of an earlier run (a problem may have gone)."""
    os.makedirs(folder, exist_ok=True)
    for name in sorted(os.listdir(folder)):
        if name.endswith((".png", ".svg", ".gif", ".mp4")) or name in ("index.html", TABLES_PAGE, "summary.md"):
            os.remove(os.path.join(folder, name))


def skipped_notes(results):
    return [f"No {name}.json: {what} skipped." for name, what in SKIPPED_WITHOUT.items()
            if results.get(name) is None]


def known_methods(results, listed):
    """Every integrator and reference name, so palette slots are handed out in sorted order."""
    integrators, references = set(listed.names), set()
    for table in results.tables.values():
        for row in table.rows:
            if isinstance(row.get("integrator"), str):
                integrators.add(row["integrator"])
            if isinstance(row.get("method"), str):
                (references if row.get("kind") == "reference" else integrators).add(row["method"])
    return integrators, references


def write_text(path, text):
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def figure_jobs(results):
    """(family index, problem) for every figure to draw, in a fixed order."""
    return [(i, problem) for i, family in enumerate(FIGURE_FAMILIES) for problem in family.problems(results)]


def draw_job(job):
    family, problem = job
    results, scales, styles, folder = _context
    with report_style():
        return FIGURE_FAMILIES[family].draw(problem, results, scales, styles, folder)


def worker_count(jobs):
    configured = os.environ.get(JOBS_VARIABLE, "")
    wanted = int(configured) if configured.isdigit() and int(configured) > 0 else (os.cpu_count() or 1)
    # fork keeps the loaded tables and the style book without pickling; elsewhere draw serially
    if "fork" not in multiprocessing.get_all_start_methods():
        return 1
    return max(1, min(wanted, 8, len(jobs)))


class Progress:
    """The studies' progress line (label, bar, done/total, elapsed and ETA) on stderr, one job at a time."""

    WIDTH = 30

    def __init__(self, label, total, enabled):
        self.label, self.total, self.enabled = label, total, enabled
        self.done, self.start = 0, time.monotonic()
        self.draw()

    def advance(self):
        self.done += 1
        self.draw()

    def draw(self):
        if not self.enabled:
            return
        elapsed = time.monotonic() - self.start
        eta = elapsed * (self.total - self.done) / self.done if self.done else 0.0
        filled = self.WIDTH * self.done // self.total if self.total else self.WIDTH
        bar = ("#" * filled).ljust(self.WIDTH, ".")
        sys.stderr.write(f"\r{self.label:<14} [{bar}] {self.done}/{self.total}  {elapsed:.1f}s elapsed, ETA {eta:.1f}s ")
        sys.stderr.flush()

    def close(self):
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()


def draw_figures(results, scales, styles, folder, progress=False):
    """Draws every figure, in worker processes when there are several (each figure is independent,
    so the files are the same either way); returns the records in job order."""
    global _context
    _context = (results, scales, styles, folder)
    jobs = figure_jobs(results)
    workers = worker_count(jobs)
    shown = Progress("report", len(jobs), progress)
    drawn = []
    try:
        if workers == 1:
            for job in jobs:
                drawn.append(draw_job(job))
                shown.advance()
        else:
            with multiprocessing.get_context("fork").Pool(workers) as pool:
                for records in pool.imap(draw_job, jobs, chunksize=1):
                    drawn.append(records)
                    shown.advance()
    finally:
        _context = None
        shown.close()
    return [record for records in drawn for record in records]


def make_report(results_folder, progress=False):
    """Builds the report; returns (report folder, figure records). Refuses (ReportError) a folder whose
    tables are not whole runs; says on stderr what is worth knowing about a mixture of runs."""
    results = load_results(results_folder)
    runs = check_runs(results)
    for warning in runs.warnings:
        print(f"odeval report: warning: {warning}", file=sys.stderr)
    integrators = Integrators.from_results(results)
    report_folder = os.path.join(results_folder, REPORT_SUBDIR)
    prepare_report_folder(report_folder)
    styles = StyleBook(integrators)
    styles.register(*known_methods(results, integrators))
    scales = Scales(results.manifest())
    records = draw_figures(results, scales, styles, report_folder, progress)
    notes = skipped_notes(results)
    summary = build_summary(results, integrators)
    matrix = verdict_matrix(results, integrators)
    write_text(os.path.join(report_folder, "index.html"),
               render_index(results, matrix, integrators, summary, records, notes, runs, scales))
    write_text(os.path.join(report_folder, TABLES_PAGE), render_tables(results, runs))
    write_text(os.path.join(report_folder, "summary.md"),
               render_summary_md(results, summary, records, notes, runs, matrix, integrators))
    return report_folder, records


def parse_arguments(argv):
    parser = argparse.ArgumentParser(prog="python3 -m odeval_report",
                                     description="Plots and an HTML report from an odeval results folder.")
    parser.add_argument("results", nargs="?", default="results", help="results folder written by a study")
    parser.add_argument("--progress", action="store_true",
                        help="a progress line on stderr as the figures are drawn (odeval passes it unless --quiet)")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_arguments(sys.argv[1:] if argv is None else argv)
    try:
        report_folder, records = make_report(args.results, args.progress and sys.stderr.isatty())
    except ReportError as e:
        print(f"odeval report: error: {e}", file=sys.stderr)
        return EXIT_INPUT_ERROR
    print(f"odeval report: {len(records)} figures, {os.path.join(report_folder, 'index.html')}")
    return 0
