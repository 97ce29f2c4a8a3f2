#!/usr/bin/env python3
"""doc_links.py SOURCE_DIR

The repository carries its own docs: every relative link of README.md and
docs/*.md leads to a file that exists (and, with #anchor, to a heading of that
page), every "docs/NAME.md" named in code, tests, gates files or scripts
exists, and nothing points to a design file outside the repository.
Standard library only.
"""
import os
import re
import sys

LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
DOC_NAME = re.compile(r"\bdocs/[A-Za-z0-9_-]+\.md\b")
# The design notes the project was started from, which are not in the
# repository: nothing may send a reader there.
OUTSIDE_DESIGN = "DESIGN" + ".md"
SKIP_DIRS = {".git", "build", "results", "__pycache__", ".cache"}
TEXT_ENDINGS = (".md", ".cpp", ".hpp", ".h", ".c", ".py", ".json", ".txt", ".cmake", ".in", ".sh")


def slug(heading):
    """GitHub's anchor of a Markdown heading."""
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    with open(path, encoding="utf-8") as f:
        return {slug(line.lstrip("#")) for line in f if line.startswith("#")}


def files(root):
    for folder, dirs, names in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS]
        for name in names:
            if name.endswith(TEXT_ENDINGS) or name in ("CMakeLists.txt",) or os.access(os.path.join(folder, name), os.X_OK):
                yield os.path.join(folder, name)


def main():
    root = os.path.abspath(sys.argv[1])
    problems = []
    pages = [os.path.join(root, "README.md")] + sorted(
        os.path.join(root, "docs", n) for n in os.listdir(os.path.join(root, "docs")) if n.endswith(".md"))
    for page in pages:
        text = open(page, encoding="utf-8").read()
        for target in LINK.findall(text):
            if re.match(r"^[a-z]+:", target):
                continue
            path, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
            where = os.path.relpath(page, root)
            if not os.path.exists(resolved):
                problems.append(f"{where}: link to {target}: no such file")
            elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                problems.append(f"{where}: link to {target}: no heading with that anchor")
    for path in files(root):
        try:
            text = open(path, encoding="utf-8").read()
        except (UnicodeDecodeError, OSError):
            continue
        where = os.path.relpath(path, root)
        if where == os.path.join("tests", "studies", "doc_links.py"):
            continue
        for name in set(DOC_NAME.findall(text)):
            if not os.path.exists(os.path.join(root, name)):
                problems.append(f"{where}: names {name}, which does not exist")
        if OUTSIDE_DESIGN in text:
            problems.append(f"{where}: points to {OUTSIDE_DESIGN}, a file outside the repository")
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"doc_links: {len(problems)} broken pointers", file=sys.stderr)
        return 1
    print(f"doc_links: every pointer of {len(pages)} pages and the sources leads somewhere")
    return 0


if __name__ == "__main__":
    sys.exit(main())
