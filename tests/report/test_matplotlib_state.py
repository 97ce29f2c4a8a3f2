"""The report package leaves matplotlib as it found it: no pyplot (no global
figures, no backend chosen for the process), and rcParams unchanged after a
report is drawn, so that a program importing it keeps its own settings; and
those settings do not reach the figures, whose look is odeval.mplstyle's.

Checked in fresh interpreters: the test process may have imported pyplot.
"""

import os
import subprocess
import sys

from test_report import keep_only, report_bytes, report_environment, write_synthetic_results

PROBE = r"""
import sys
import matplotlib
if sys.argv[2] == "caller-settings":
    matplotlib.rcParams.update({"font.size": 7.25, "lines.linewidth": 4.0, "axes.grid": False})
before = {k: matplotlib.rcParams[k] for k in matplotlib.rcParams if k != "backend"}
from odeval_report.cli import make_report
make_report(sys.argv[1])
after = {k: matplotlib.rcParams[k] for k in matplotlib.rcParams if k != "backend"}
changed = sorted(k for k in before if before[k] != after[k])
print("pyplot imported" if "matplotlib.pyplot" in sys.modules else "no pyplot")
print("rcParams changed: " + ", ".join(changed) if changed else "rcParams unchanged")
"""


def draw_in_fresh_interpreter(folder, settings):
    done = subprocess.run([sys.executable, "-c", PROBE, folder, settings], capture_output=True, text=True,
                          timeout=300, env=report_environment(ODEVAL_REPORT_JOBS="1"))
    assert done.returncode == 0, done.stderr
    return done.stdout.splitlines()


def test_drawing_a_report_leaves_pyplot_and_rcparams_alone_and_ignores_the_callers_settings(tmp_path):
    folder = write_synthetic_results(str(tmp_path / "results"))
    keep_only(folder, "convergence", "stability")
    assert draw_in_fresh_interpreter(folder, "defaults") == ["no pyplot", "rcParams unchanged"]
    plain = report_bytes(os.path.join(folder, "report"))
    assert "convergence_spring.png" in plain and "stability_spring.svg" in plain
    assert draw_in_fresh_interpreter(folder, "caller-settings") == ["no pyplot", "rcParams unchanged"]
    assert report_bytes(os.path.join(folder, "report")) == plain, "the caller's rcParams changed a figure"
