#!/usr/bin/env python3
"""Plots and an HTML report from an odeval results folder.

    /usr/bin/python3 reports/make_report.py results     # writes results/report/

Needs matplotlib and numpy (Debian: python3-matplotlib). Reads only the
tables the studies wrote (NAME.json); never re-runs any physics.
Importable: make_report.main(["results"]) returns the exit status.
"""

import os
import sys

# Keep the source tree clean of __pycache__ when run by the build or ctest.
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    from odeval_report.cli import main, make_report  # noqa: E402
except ImportError as error:  # e.g. a python3 without Debian's python3-matplotlib
    if __name__ != "__main__":
        raise
    sys.exit(f"odeval report: error: {sys.executable} cannot import {error.name or error}; "
             "the report needs matplotlib and numpy (Debian: /usr/bin/python3 with python3-matplotlib)")

__all__ = ["main", "make_report"]

if __name__ == "__main__":
    sys.exit(main())
