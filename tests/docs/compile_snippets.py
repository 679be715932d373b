#!/usr/bin/env python3
"""Compiles every C++ and C code block of README.md and docs/*.md.

Usage: compile_snippets.py <repo> <out-dir> <c++ compiler> <c compiler>

Each ```cpp block is one translation unit (C++17, the project's warnings as
errors), each ```c block one C99 unit; the public headers and the stub
headers of tests/docs/stubs (the STM32 HAL and pico-sdk names the board
snippets call, declared only) and the CubeMX example's generated sets
(examples/stm32cube_c/Core/Src/loop_sets.h) are on the include path. A block is compiled
as written: it must be complete at namespace scope (declare what it uses).
Prints one line per block and exits 1 if any fails to compile.
"""
import pathlib
import re
import subprocess
import sys

repo, out_dir, cxx, cc = (pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3], sys.argv[4])
out_dir.mkdir(parents=True, exist_ok=True)
sources = [repo / "README.md"] + sorted((repo / "docs").glob("*.md"))  # docs/ may be absent (fixture)
fence = re.compile(r"^```(cpp|c)\s*$")
warnings = ["-Wall", "-Wextra", "-Wpedantic", "-Werror", "-Wno-unused-function", "-Wno-unused-variable"]
includes = ["-I", str(repo / "include"), "-I", str(repo / "tests" / "docs" / "stubs"),
            "-I", str(repo / "examples" / "stm32cube_c" / "Core" / "Src")]
failed = 0
count = 0
for md in sources:
    lines = md.read_text().splitlines()
    k = 0
    while k < len(lines):
        m = fence.match(lines[k])
        if not m:
            k += 1
            continue
        lang, start = m.group(1), k + 1
        k += 1
        while k < len(lines) and lines[k].strip() != "```":
            k += 1
        count += 1
        name = f"{md.stem}_{start}.{'cpp' if lang == 'cpp' else 'c'}"
        src = out_dir / name
        src.write_text("\n".join(lines[start:k]) + "\n")
        if lang == "cpp":
            cmd = [cxx, "-std=c++17", *warnings, *includes, "-fsyntax-only", str(src)]
        else:
            cmd = [cc, "-std=c99", *warnings, *includes, "-fsyntax-only", str(src)]
        result = subprocess.run(cmd, capture_output=True, text=True)
        where = f"{md.relative_to(repo)}:{start}"
        if result.returncode == 0:
            print(f"ok   {where} ({lang})")
        else:
            failed += 1
            print(f"FAIL {where} ({lang}): {' '.join(cmd)}\n{result.stderr}")
        k += 1
print(f"{count} code blocks, {failed} failed")
sys.exit(1 if failed or count == 0 else 0)
