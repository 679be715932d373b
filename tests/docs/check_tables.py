#!/usr/bin/env python3
"""Every Markdown table of README.md and docs/*.md has, in every row, as many
cells as its header (GitHub's rule: an unescaped '|' splits cells, also
inside a code span; '\\|' does not). A row with more cells than the header
loses them on GitHub; one with fewer shifts the columns a reader sees.

usage: check_tables.py ROOT   (checks ROOT/README.md and ROOT/docs/*.md)
"""
import pathlib
import re
import sys


def cells(line):
    body = line.strip()
    if body.startswith("|"):
        body = body[1:]
    if body.endswith("|") and not body.endswith("\\|"):
        body = body[:-1]
    return len(re.split(r"(?<!\\)\|", body))


def check(path, root):
    failures = []
    lines = path.read_text(encoding="utf-8").splitlines()
    in_fence = False
    header = None
    for number, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            in_fence = not in_fence
            header = None
            continue
        if in_fence or not line.lstrip().startswith("|"):
            header = None
            continue
        if header is None:
            header = (number, cells(line))
            continue
        if cells(line) != header[1]:
            failures.append(f"{path.relative_to(root)}:{number}: {cells(line)} cells, "
                            f"the header (line {header[0]}) has {header[1]}")
    return failures


def main():
    root = pathlib.Path(sys.argv[1])
    files = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    files = [f for f in files if f.exists()]
    failures = [f for path in files for f in check(path, root)]
    for failure in failures:
        print("FAIL", failure)
    print(f"{len(files)} files, {len(failures)} malformed table rows")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
