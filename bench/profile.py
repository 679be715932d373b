#!/usr/bin/env python3
"""Where the instructions of each step path go: an execution profile per
instruction and per source line, from a QEMU trace of the benchmark firmware.

    python3 bench/profile.py m4f            # or m0plus; all 8 step paths
    python3 bench/profile.py m0plus adrc1_q15 pidf1_q15

Builds the benchmark firmware in build/bench/profile-<core> with the
benchmark's flags plus -g (which does not change the generated code; the
step functions' sizes are compared with build/bench's image when it exists),
with ADRC_BENCH_MAX_TICKS ticks (default 250) and one replay per chunk, runs
it under QEMU with one instruction per translation block
(-singlestep -d exec,nochain: one trace line per executed instruction) and
counts, for each step path, the executions of every instruction from the
step function's entry until control leaves the path's functions (so the
plant's calls of the same libgcc routines are not counted). Writes
<step>.profile.txt next to the image: instructions per call, the source lines
that cost most, and the annotated disassembly. Instructions per call minus 1
(the return) is what the benchmark reports as insn_per_step, over the
shorter scenario.
"""
import argparse
import bisect
import collections
import os
import re
import subprocess
import sys
import tempfile
import threading

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STEPS = ["adrc1_float", "adrc2_float", "pidf1_float", "pidf2_float",
         "adrc1_q15", "adrc2_q15", "pidf1_q15", "pidf2_q15"]
CORES = {"m4f": ("stm32f4", "netduinoplus2"), "m0plus": ("microbit", "microbit")}


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, text=True, **kw)


def build(core, ticks, jobs, extra_flags):
    board, _ = CORES[core]
    build_dir = os.path.join(ROOT, "build", "bench", "profile-" + core)
    flags = "-O2 -g -DNDEBUG -DADRC_BENCH_MAX_TICKS=%d -DADRC_BENCH_REPEATS=1 %s" % (ticks, extra_flags)
    run(["cmake", "-S", ROOT, "-B", build_dir,
         "-DCMAKE_TOOLCHAIN_FILE=%s/toolchains/cortex-%s.cmake" % (ROOT, core),
         "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_FLAGS_RELEASE=" + flags,
         "-DADRC_BUILD_BENCH=ON", "-DADRC_BUILD_TESTS=OFF", "-DADRC_INSTALL=OFF"],
        stdout=subprocess.DEVNULL)
    run(["cmake", "--build", build_dir, "-j", str(jobs), "--target", "adrc_bench_" + board],
        stdout=subprocess.DEVNULL)
    return os.path.join(build_dir, "bench", "firmware")


def symbols(elf):
    """Function symbols: name -> (start, size), start without the Thumb bit."""
    out = run(["arm-none-eabi-nm", "-S", "--defined-only", elf], capture_output=True).stdout
    syms = {}
    for line in out.splitlines():
        m = re.match(r"^([0-9a-f]+) ([0-9a-f]+) [TtWw] (\S+)$", line)
        if m:
            syms[m.group(3)] = (int(m.group(1), 16) & ~1, int(m.group(2), 16))
    return syms


def path_functions(disasm_dir, step):
    """The functions of a step path, as step_footprint.cmake listed them."""
    fns = []
    with open(os.path.join(disasm_dir, step + ".s")) as f:
        for line in f:
            m = re.match(r"^@ (\S+): \d+ bytes", line)
            if m:
                fns.append(m.group(1))
    return fns


def trace(elf, machine, entries, ranges):
    """Runs QEMU and returns {step: (calls, Counter(pc -> executions))}."""
    starts = sorted(ranges)
    bounds = [ranges[s] for s in starts]
    counts = {step: collections.Counter() for step in entries.values()}
    calls = collections.Counter()
    tmp = tempfile.mkdtemp()
    fifo = os.path.join(tmp, "trace")
    os.mkfifo(fifo)
    qemu = subprocess.Popen(
        ["qemu-system-arm", "-M", machine, "-nographic", "-monitor", "none", "-serial", "null",
         "-semihosting-config", "enable=on,target=native", "-icount", "shift=0,sleep=off",
         "-singlestep", "-d", "exec,nochain", "-D", fifo, "-kernel", elf],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    output = []
    reader = threading.Thread(target=lambda: output.extend(qemu.stdout))
    reader.start()
    pc_re = re.compile(rb"\[[0-9a-f]+/([0-9a-f]+)/")
    current = None  # the step path being executed, if any
    with open(fifo, "rb") as log:
        for line in log:
            m = pc_re.search(line)
            if not m:
                continue
            pc = int(m.group(1), 16)
            step = entries.get(pc)
            if step is not None:
                current = step
                calls[step] += 1
            elif current is not None:
                i = bisect.bisect_right(starts, pc) - 1
                if i < 0 or pc >= bounds[i][0] or current not in bounds[i][1]:
                    current = None  # returned: the pc is outside the path's functions
            if current is not None:
                counts[current][pc] += 1
    qemu.wait()
    reader.join()
    os.remove(fifo)
    os.rmdir(tmp)
    if qemu.returncode != 0:
        sys.exit("profile: the firmware failed:\n" + "".join(output))
    return {step: (calls[step], counts[step]) for step in counts}, "".join(output)


def annotate(elf, fns, calls, counts):
    """Annotated disassembly and per-source-line totals (instructions per call)."""
    lines_out = []
    per_source = collections.Counter()
    source_text = {}
    for fn in fns:
        dis = run(["arm-none-eabi-objdump", "-d", "-l", "--no-show-raw-insn", "--disassemble=" + fn, elf],
                  capture_output=True).stdout
        location = "?"
        started = False
        for line in dis.splitlines():
            if re.match(r"^[0-9a-f]+ <", line):
                started = True
            if not started:
                continue
            m = re.match(r"^(/\S+):(\d+)", line)
            if m:
                location = "%s:%s" % (os.path.relpath(m.group(1), ROOT), m.group(2))
                if location not in source_text:
                    try:
                        with open(m.group(1)) as src:
                            source_text[location] = src.read().splitlines()[int(m.group(2)) - 1].strip()
                    except (OSError, IndexError):
                        source_text[location] = ""
                lines_out.append("                      @ " + location + "  " + source_text[location][:90])
                continue
            m = re.match(r"^\s+([0-9a-f]+):\s+(.*)$", line)
            if m:
                n = counts.get(int(m.group(1), 16), 0) / calls if calls else 0.0
                per_source[location] += n
                lines_out.append("%8.2f  %s" % (n, line.strip()))
            elif line.strip():
                lines_out.append(line)
    return lines_out, per_source, source_text


def line_text(key):
    m = re.match(r"^(\S+):(\d+)", key)
    if not m:
        return ""
    try:
        with open(os.path.join(ROOT, m.group(1))) as src:
            return src.read().splitlines()[int(m.group(2)) - 1].strip()[:90]
    except (OSError, IndexError):
        return ""


def by_step_line(elf, syms, calls, counts):
    """Instructions per call grouped by the line of the controller's step()
    (or the wrapper) that the inlined code came from; code outside both (library
    routines) grouped by function."""
    pcs = sorted(counts)
    chains = {}
    if pcs:
        out = run(["arm-none-eabi-addr2line", "-a", "-i", "-f", "-C", "-e", elf] + ["0x%x" % pc for pc in pcs],
                  capture_output=True).stdout.splitlines()
        pc = None
        for line in out:
            if re.match(r"^0x[0-9a-f]+$", line):
                pc = int(line, 16)
                chains[pc] = []
            elif pc is not None:
                chains[pc].append(line)
    starts = sorted((start, name) for name, (start, _) in syms.items())
    groups = collections.Counter()
    for pc in pcs:
        pairs = list(zip(chains.get(pc, [])[0::2], chains.get(pc, [])[1::2]))
        key = None
        for fn, loc in reversed(pairs):  # outermost first: the wrapper, then step()
            if "::step(" in fn:
                key = "%s  (%s)" % (os.path.relpath(loc.split(" ")[0], ROOT) if loc.startswith("/") else loc,
                                    fn.split("(")[0])
                break
        if key is None:
            if pairs and pairs[-1][1].startswith(ROOT + "/"):
                key = "%s  (%s)" % (os.path.relpath(pairs[-1][1].split(" ")[0], ROOT), pairs[-1][0].split("(")[0])
            else:
                i = bisect.bisect_right(starts, (pc, "\xff")) - 1
                start, name = starts[i] if i >= 0 else (0, "?")
                key = "library routine %s, %.2f calls" % (name, counts.get(start, 0) / calls)
        groups[key] += counts[pc] / calls
    return groups


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("core", choices=sorted(CORES))
    parser.add_argument("steps", nargs="*", default=STEPS)
    parser.add_argument("--ticks", type=int, default=250, help="ticks per scenario (a multiple of 250)")
    parser.add_argument("--jobs", type=int, default=int(os.environ.get("JOBS", "1")))
    parser.add_argument("--cxx-flags", default="", help="added to the firmware's flags (e.g. -DFOO to try a variant)")
    args = parser.parse_args()
    board, machine = CORES[args.core]
    fw_dir = build(args.core, args.ticks, args.jobs, args.cxx_flags)
    elf = os.path.join(fw_dir, "adrc_bench_%s.elf" % board)
    syms = symbols(elf)

    bench_elf = os.path.join(ROOT, "build", "bench", "bench", "firmware-" + args.core, "bench", "firmware",
                             "adrc_bench_%s.elf" % board)
    bench_syms = symbols(bench_elf) if os.path.exists(bench_elf) else {}
    entries, ranges = {}, {}
    for step in args.steps:
        fns = path_functions(os.path.join(fw_dir, "disassembly"), step)
        entries[syms[fns[0]][0]] = step
        for fn in fns:
            start, size = syms[fn]
            ranges.setdefault(start, [start + size, set()])[1].add(step)
            if bench_syms and bench_syms.get(fn, (0, size))[1] != size:
                print("profile: warning: %s is %d bytes here, %d in build/bench" % (fn, size, bench_syms[fn][1]))
    result, output = trace(elf, machine, entries, {k: (v[0], v[1]) for k, v in ranges.items()})
    for step in args.steps:
        calls, counts = result[step]
        total = sum(counts.values()) / calls if calls else 0.0
        fns = path_functions(os.path.join(fw_dir, "disassembly"), step)
        lines, per_source, text = annotate(elf, fns, calls, counts)
        groups = by_step_line(elf, syms, calls, counts) if calls else {}
        report = os.path.join(fw_dir, step + ".profile.txt")
        with open(report, "w") as f:
            f.write("%s on %s: %d calls, %.2f instructions per call (insn_per_step %.2f)\n\n"
                    % (step, args.core, calls, total, total - 1.0))
            f.write("instructions per call by line of step() (everything inlined from that line):\n")
            for key, n in sorted(groups.items(), key=lambda kv: -kv[1]):
                f.write("%8.2f  %s  %s\n" % (n, key, line_text(key)))
            f.write("\ninstructions per call by source line (innermost inlined line):\n")
            for location, n in per_source.most_common():
                if n > 0:
                    f.write("%8.2f  %-45s %s\n" % (n, location, text.get(location, "")[:80]))
            f.write("\nannotated disassembly (executions per call):\n")
            f.write("\n".join(lines) + "\n")
        print("%-12s %8.2f instructions per call (insn_per_step %.2f), %d calls -> %s"
              % (step, total, total - 1.0, calls, os.path.relpath(report, ROOT)))
    bench_lines = [l for l in output.splitlines() if l.startswith("BENCH ")]
    print("(the profile image's own BENCH lines, %d ticks per scenario:)" % args.ticks)
    print("\n".join(bench_lines))


if __name__ == "__main__":
    main()
