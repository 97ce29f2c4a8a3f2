"""Formatting values for people, and keeping machine paths out of the report."""

import html
import math
import re

# An absolute path: a "/" that does not follow a word character, a dot, a
# colon or a slash (so "m/s", "1/2", "t / T" and URLs' "//" are left alone),
# followed by at least two path components. "…" too: shortening twice changes nothing.
ABSOLUTE_PATH = re.compile(r"(?<![\w.:/~…-])/(?:[\w.+@-]+/)+[\w.+@-]*")


def without_absolute_paths(text):
    """/home/me/odeval/build/odeval -> …/build/odeval: the report is attached to reviews and
    moved between machines, so it must not carry (or depend on) one machine's folder layout."""
    def shorten(match):
        parts = [p for p in match.group(0).split("/") if p]
        return "…/" + "/".join(parts[-2:]) if parts else match.group(0)
    return ABSOLUTE_PATH.sub(shorten, str(text))


def format_value(value):
    """A table cell as text: 4 significant digits, null as an em dash."""
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return "—"
        if value != 0 and (abs(value) < 1e-3 or abs(value) >= 1e6):
            return f"{value:.3e}"
        return f"{value:.4g}"
    if isinstance(value, (list, dict)):
        return without_absolute_paths(", ".join(format_value(v) for v in value) if isinstance(value, list)
                                      else ", ".join(f"{k} {format_value(v)}" for k, v in sorted(value.items())))
    return without_absolute_paths(value)


def esc(value):
    return html.escape(format_value(value) if not isinstance(value, str) else without_absolute_paths(value))


def md_cell(value):
    return format_value(value).replace("|", "\\|").replace("\n", " ")
