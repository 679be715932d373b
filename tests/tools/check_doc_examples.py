#!/usr/bin/python3
"""Runs the commands of a doc page and compares their output with the page.

Usage: check_doc_examples.py <page.md> <build-dir> <work-dir> [--skip NAME ...]

Each ```sh block is run line by line (a trailing backslash continues the
line) in <work-dir>, with "build/host/" replaced by <build-dir>/. When the
block is followed directly by a ```text or ```cpp block, the standard output
of its last command must equal that block; every line a command prints that
starts with "| " (a markdown table row) must appear in the page. Commands
naming a --skip program are not run (long experiments). Exit 0 when all
agree; else the differences and exit 1.
"""
import difflib
import re
import subprocess
import sys


def blocks(text):
    """(language, body) of every fenced block, in order."""
    return [(m.group(1), m.group(2)) for m in re.finditer(r"```(\w*)\n(.*?)```", text, re.S)]


def commands(body):
    out, current = [], ""
    for line in body.splitlines():
        current += line.rstrip("\\").rstrip() + " " if line.endswith("\\") else line
        if not line.endswith("\\"):
            if current.strip():
                out.append(current.strip())
            current = ""
    return out


def main():
    page, build, work = sys.argv[1], sys.argv[2].rstrip("/"), sys.argv[3]
    skip = sys.argv[5:] if len(sys.argv) > 4 and sys.argv[4] == "--skip" else []
    text = open(page).read()
    found = blocks(text)
    failures = 0
    ran = 0
    for i, (lang, body) in enumerate(found):
        if lang != "sh":
            continue
        last = ""
        for cmd in commands(body):
            if any(name in cmd for name in skip):
                continue
            run = cmd.replace("build/host/", build + "/")
            result = subprocess.run(run, shell=True, cwd=work, capture_output=True, text=True)
            ran += 1
            if result.returncode != 0:
                print(f"FAILED ({result.returncode}): {cmd}\n{result.stderr}")
                failures += 1
                continue
            last = result.stdout
            for row in last.splitlines():
                if row.startswith("| ") and row not in text:
                    print(f"table row not in {page}: {row}\n  from: {cmd}")
                    failures += 1
        if i + 1 < len(found) and found[i + 1][0] in ("text", "cpp") and last:
            expected = found[i + 1][1]
            if last != expected:
                print(f"output differs from the page after: {commands(body)[-1]}")
                sys.stdout.writelines(difflib.unified_diff(expected.splitlines(True), last.splitlines(True),
                                                           "page", "output"))
                failures += 1
    print(f"{ran} commands run, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
