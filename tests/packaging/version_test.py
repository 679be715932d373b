#!/usr/bin/env python3
"""One version everywhere: include/adrc/version.h against every other place.

Usage: version_test.py <repo> --cmake-version <PROJECT_VERSION>
                       [--config-version <adrcConfigVersion.cmake>] [--cli <adrc executable>]

Checks, against ADRC_VERSION_MAJOR / MINOR / PATCH / STRING of the header:
the STRING is MAJOR.MINOR.PATCH; ADRC_VERSION_NUMBER's formula; CMake's
project() version (passed in by CMake); the package version file CMake
writes for find_package (PACKAGE_VERSION); the version of every package
manifest (library.json, packaging/esp-idf/adrc/idf_component.yml,
packaging/vcpkg/ports/adrc/vcpkg.json); a `## [x.y.z]` heading in
CHANGELOG.md; and what `adrc --version` prints. Prints one line per check
and exits 1 if any disagrees.
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys

import yaml

parser = argparse.ArgumentParser()
parser.add_argument("repo", type=pathlib.Path)
parser.add_argument("--cmake-version", required=True)
parser.add_argument("--config-version", type=pathlib.Path)
parser.add_argument("--cli", type=pathlib.Path)
args = parser.parse_args()
repo = args.repo

failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1


header = (repo / "include" / "adrc" / "version.h").read_text()
parts = {}
for part in ("MAJOR", "MINOR", "PATCH"):
    m = re.search(rf"^#define ADRC_VERSION_{part} (\d+)$", header, re.M)
    check(m is not None, f"version.h defines ADRC_VERSION_{part}")
    parts[part] = int(m.group(1)) if m else -1
version = f"{parts['MAJOR']}.{parts['MINOR']}.{parts['PATCH']}"
m = re.search(r'^#define ADRC_VERSION_STRING "([^"]*)"$', header, re.M)
check(m is not None and m.group(1) == version,
      f"ADRC_VERSION_STRING {m.group(1) if m else None!r} is MAJOR.MINOR.PATCH {version}")
check(re.search(r"^#define ADRC_VERSION_NUMBER \(ADRC_VERSION_MAJOR \* 10000 \+ ADRC_VERSION_MINOR \* 100 "
                r"\+ ADRC_VERSION_PATCH\)$", header, re.M) is not None,
      "ADRC_VERSION_NUMBER is major * 10000 + minor * 100 + patch")

check(args.cmake_version == version, f"CMake project() version {args.cmake_version} is {version}")

if args.config_version:
    text = args.config_version.read_text()
    m = re.search(r'set\(PACKAGE_VERSION "([^"]*)"\)', text)
    check(m is not None and m.group(1) == version,
          f"{args.config_version.name}: PACKAGE_VERSION {m.group(1) if m else None!r} is {version}")

manifests = {
    "library.json": lambda p: json.loads(p.read_text())["version"],
    "packaging/esp-idf/adrc/idf_component.yml": lambda p: yaml.safe_load(p.read_text())["version"],
    "packaging/vcpkg/ports/adrc/vcpkg.json": lambda p: json.loads(p.read_text())["version"],
}
for path, read in manifests.items():
    try:
        got = read(repo / path)
    except (OSError, KeyError, ValueError, yaml.YAMLError) as e:
        got = f"unreadable: {e}"
    check(got == version, f"{path}: version {got!r} is {version}")

changelog = (repo / "CHANGELOG.md").read_text()
headings = re.findall(r"^## \[(\d+\.\d+\.\d+)\]", changelog, re.M)
check(version in headings, f"CHANGELOG.md has a '## [{version}]' heading (released: {', '.join(headings) or 'none'})")
check(not headings or headings[0] == version,
      f"the newest released CHANGELOG.md heading is {version}, not a later one")

if args.cli:
    result = subprocess.run([str(args.cli), "--version"], capture_output=True, text=True)
    check(result.returncode == 0 and result.stdout == f"adrc {version}\n",
          f"`adrc --version` prints 'adrc {version}' (got {result.stdout!r}, exit {result.returncode})")

print(f"version {version}: {failures} failed")
sys.exit(1 if failures else 0)
