"""The results folder of a small study, for the Python tests that read one.

ctest passes the folder its study fixture wrote (ODEVAL_RESULTS_DIR). Run
outside ctest (`pytest tests/report tests/studies`), the tests run the same
small study themselves with the odeval binary named by ODEVAL_BINARY or found
in build/*/studies/cli/, and fail, saying how to give them one, when there is
none: they never pass having checked nothing.
"""
import glob
import os
import subprocess

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# The ctest fixture's study (tests/studies/CMakeLists.txt, study.small).
SMALL_STUDY = ["study", "-p", "spring", "-p", "spring-damped-under", "-p", "kepler-eccentric", "-p", "cloth",
               "--size", "6", "--no-report", "-q", "--no-cache"]


def odeval_binary():
    named = os.environ.get("ODEVAL_BINARY")
    if named:
        return named if os.access(named, os.X_OK) else None
    found = [p for p in glob.glob(os.path.join(REPO, "build", "*", "studies", "cli", "odeval")) if os.access(p, os.X_OK)]
    return max(found, key=os.path.getmtime) if found else None


def study_results(scratch):
    """A folder holding the small study's tables: ctest's, or one written into scratch.
    Returns (folder, None) or (None, the reason there is none)."""
    given = os.environ.get("ODEVAL_RESULTS_DIR")
    if given:
        return (given, None) if os.path.isdir(given) else (None, f"ODEVAL_RESULTS_DIR={given} is not a folder")
    binary = odeval_binary()
    if binary is None:
        return None, ("no study results: set ODEVAL_RESULTS_DIR to a study's folder, or ODEVAL_BINARY to an odeval "
                      "binary, or build one (scripts/test) so that build/*/studies/cli/odeval exists")
    folder = os.path.join(str(scratch), "small-study")
    done = subprocess.run([binary, *SMALL_STUDY, "--out", folder], capture_output=True, text=True, check=False)
    if done.returncode != 0:
        return None, f"{binary} {' '.join(SMALL_STUDY)} exited {done.returncode}: {done.stderr.strip()}"
    return folder, None
