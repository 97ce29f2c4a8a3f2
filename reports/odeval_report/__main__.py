"""python3 -m odeval_report DIR: the plots and DIR/report/ from an odeval results folder (cli.py).

Needs matplotlib and numpy (Debian: /usr/bin/python3 with python3-matplotlib);
`odeval report DIR` runs it with the interpreter found at configure time.
"""

import sys

try:
    from .cli import main
except ImportError as error:  # e.g. a python3 without Debian's python3-matplotlib
    sys.exit(f"odeval report: error: {sys.executable} cannot import {error.name or error}; "
             "the report needs matplotlib and numpy (Debian: /usr/bin/python3 with python3-matplotlib)")

sys.exit(main())
