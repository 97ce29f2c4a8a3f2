"""The report tests import the package from the source tree (reports/) and the
shared helpers from tests/support/, and write no bytecode there."""

import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.dont_write_bytecode = True
for folder in (os.path.join(REPO, "reports"), os.path.join(REPO, "tests", "support")):
    if folder not in sys.path:
        sys.path.insert(0, folder)

# The tests draw a few frames of each animation, not the report's full count.
os.environ.setdefault("ODEVAL_REPORT_FRAMES", "4")
