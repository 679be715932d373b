#!/usr/bin/env python3
"""The instruction-kind table of docs/benchmarks.md ("Cortex-M0+: what the
instructions pay for") from the annotated disassembly that bench/profile.py
writes (executions per call of each instruction).

    python3 bench/profile.py m0plus adrc1_q15 adrc1_q15c pidf1_q15 pidf1_q15c pidf2_q15 pidf2_q15c
    python3 bench/profile_kinds.py build/bench/profile-m0plus/bench/firmware/{adrc1_q15,adrc1_q15c,pidf1_q15,pidf1_q15c,pidf2_q15,pidf2_q15c}.profile.txt

Prints one markdown row per kind and the total (the benchmark's figure + 1,
the return). ARMv6-M (Thumb) mnemonics: `add`/`sub` of any register count
as sums, `mov` (the form that reaches r8..r12) as a high-register move,
loads and stores on sp as spills, pc-relative loads as literal-pool loads.
"""
import re
import sys

KINDS = [
    ("shifts", "shifts (`lsls`, `lsrs`, `asrs`)"),
    ("sums", "sums (`adds`, `subs`, `adcs`, `negs`, `add`)"),
    ("muls", "`muls`"),
    ("high", "`mov` to or from r8..r12"),
    ("movs", "`movs` (an offset or a constant in a low register)"),
    ("loads", "loads of gains, shifts, formats, states, limits"),
    ("literal", "literal-pool loads (a compile-time gain)"),
    ("spills", "stack spills (`str`, `ldr` on sp)"),
    ("stores", "stores of states, command, report"),
    ("branches", "compares and branches"),
    ("other", "`push` / `pop`, `eors`, `sxth`"),
]
INSTRUCTION = re.compile(r"^\s+([0-9.]+)\s+[0-9a-f]+:\s+(\S+)\s*(.*)$")


def kind_of(op, operands):
    op = op[:-2] if op.endswith((".n", ".w")) else op
    if op in ("lsls", "lsrs", "asrs", "rors"):
        return "shifts"
    if op in ("adds", "subs", "adcs", "negs", "sbcs", "rsbs", "add", "sub"):
        return "sums"
    if op == "muls":
        return "muls"
    if op == "mov":
        return "high"
    if op == "movs":
        return "movs"
    if op.startswith(("ldr", "ldm")):
        return "spills" if "[sp" in operands else "literal" if "[pc" in operands else "loads"
    if op.startswith(("str", "stm")):
        return "spills" if "[sp" in operands else "stores"
    if op in ("cmp", "cmn", "tst") or (op.startswith("b") and op != "bics"):
        return "branches"
    return "other"


def profile(path):
    counts = dict.fromkeys((k for k, _ in KINDS), 0.0)
    in_listing = False
    with open(path) as f:
        for line in f:
            if line.startswith("annotated disassembly"):
                in_listing = True
                continue
            m = INSTRUCTION.match(line) if in_listing else None
            if m:
                counts[kind_of(m.group(2), m.group(3).split("@")[0])] += float(m.group(1))
    return counts


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    columns = [profile(p) for p in sys.argv[1:]]
    fmt = lambda x: "%g" % x
    for key, label in KINDS:
        print("| %s | %s |" % (label, " | ".join(fmt(c[key]) for c in columns)))
    print("| total (the benchmark's figure + 1) | %s |" % " | ".join(fmt(sum(c.values())) for c in columns))


if __name__ == "__main__":
    main()
