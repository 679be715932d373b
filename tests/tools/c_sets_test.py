#!/usr/bin/python3
"""`adrc tune --emit c` over random designs: the generated sets are the run-time C designs.

usage: c_sets_test.py ADRC_CLI CC CXX INCLUDE_DIR ADRC_C_SOURCE WORK_DIR [--designs N] [--seed S]
       c_sets_test.py ADRC_CLI DIR --write-only [--designs N] [--seed S]
       c_sets_test.py ADRC_CLI WORK_DIR --compare-with DIR [--designs N] [--seed S]

The second form only writes the sources (the firmware test's, committed
under tests/c_api/build_time_sets); the third fails when DIR differs from
what the script writes now.

Draws random designs (orders 1 and 2, b0 of both signs from 0.1 to 1e4, h
from 1 us to 10 ms, settling times from 30 h to 3000 h, limits off / loose /
tight, Q15 full scales on about half of them), runs `adrc tune ... --emit c`
for each, and builds one C program from every generated NAME.cpp, the
library's C API (ADRC_C_SOURCE, src/adrc_c.cpp, compiled here with the
same compiler) and a C main written here. For every design and every set
the program checks:

- NAME_X_set(NULL) returns ADRC_STATUS_NULL_POINTER;
- the generated set and the set X_design() makes at run time from the same
  numbers give the same init_from_set() status on every controller type that
  takes them (the Q15 standard and extended precisions both), and the two
  controllers, each in a closed loop with the design's model plant
  y^(n) = b0 u (a step of r, measurement noise, the feed-forward input on
  every fourth tick), give bit-identical commands for 400 ticks.

A refused design (the tool exits 2) must write no file. The draw is redone
until N designs are accepted; the refusals are counted and printed.
"""
import math
import os
import random
import subprocess
import sys


def fmt(x):
    """A C double literal that reads back as x (inf as a macro from math.h)."""
    if math.isinf(x):
        return "(-INFINITY)" if x < 0 else "INFINITY"
    s = repr(x)
    return s if any(c in s for c in ".eE") else s + ".0"


def fmt_f(x):
    """A C float literal as the generated source writes it (decimal to float directly)."""
    return fmt(x) if math.isinf(x) else fmt(x) + "f"


def draw(rng):
    order = rng.choice([1, 2])
    h = 10 ** rng.uniform(-6, -2)
    tsettle = h * 10 ** rng.uniform(math.log10(30), math.log10(3000))
    g = rng.choice([3.0, 5.0, 10.0, round(rng.uniform(2, 20), 3)])
    b0 = rng.choice([-1, 1]) * 10 ** rng.uniform(-1, 4)
    d = {"order": order, "tsettle": float("%.6g" % tsettle), "g": g, "b0": float("%.6g" % b0),
         "h": float("%.6g" % h)}
    kind = rng.choice(["off", "loose", "tight"])
    u_scale = 10 ** rng.uniform(-1, 2)
    if kind == "off":
        d["limits"] = None
    else:
        span = u_scale if kind == "loose" else 0.1 * u_scale
        d["limits"] = (float("%.6g" % -span), float("%.6g" % span))
    if rng.random() < 0.5:
        d["scales"] = (float("%.6g" % (10 ** rng.uniform(-1, 2))), float("%.6g" % u_scale))
    else:
        d["scales"] = None
    return d


def tune_args(d, name):
    a = ["tune", "--order", str(d["order"]), "--tsettle", repr(d["tsettle"]), "--g", repr(d["g"]),
         "--b0", repr(d["b0"]), "--h", repr(d["h"])]
    if d["limits"]:
        a += ["--umin", repr(d["limits"][0]), "--umax", repr(d["limits"][1])]
    if d["scales"]:
        a += ["--y-scale", repr(d["scales"][0]), "--u-scale", repr(d["scales"][1])]
    return a + ["--emit", "c", "--name", name]


def c_block(i, d):
    """The C checks of design i."""
    n = d["order"]
    name = "design_%d" % i
    lo, hi = d["limits"] if d["limits"] else (-math.inf, math.inf)
    out = ["  { /* %s */" % name,
           "    adrc_design design;",
           "    adrc_limits_f limits_f = adrc_limits_f_none();",
           "    adrc_pidf_options_f options = adrc_pidf_options_default();",
           "    design.order = %d; design.settling_time_s = %s; design.observer_factor = %s; design.b0 = %s;"
           % (n, fmt(d["tsettle"]), fmt(d["g"]), fmt(d["b0"])),
           "    limits_f.u_min = %s; limits_f.u_max = %s;" % (fmt_f(lo), fmt_f(hi)),
           "    options.limits = limits_f;"]
    span = d["scales"][0] if d["scales"] else 1.0
    # The reference: half of y's span, or with limits a step small enough
    # that the command stays mostly within them (u ~ r wc^n / b0), so that
    # every coefficient shows in the commands.
    wc = (4.0 if n == 1 else 6.0) / d["tsettle"]
    r_step = 0.5 * span
    if d["limits"]:
        r_step = min(r_step, 0.05 * min(-lo, hi) * abs(d["b0"]) / wc ** n)
    for fam, extra in (("adrc%df" % n, "&limits_f"), ("pidf%df" % n, "&options")):
        out.append("    FLOAT_SET_CHECK(adrc_%s, %s_%s_set, adrc_%s_design(&made, &design, %s, %s), %d, %s, %s, %s);"
                   % (fam, name, fam, fam, fmt(d["h"]), extra, n, fmt(d["h"]), fmt(d["b0"]), fmt(r_step)))
    if d["scales"]:
        ys, us = d["scales"]
        # The Q15 command is limited to +-u_scale even without limits.
        u_room = min(us, -lo, hi)
        r_q = max(64, round(min(0.5 * ys, 0.05 * u_room * abs(d["b0"]) / wc ** n) / ys * 32768.0))
        out += ["    {",
                "      adrc_q15_scaling scaling;",
                "      adrc_limits_d limits_d = adrc_limits_d_none();",
                "      scaling.y_full_scale = %s; scaling.u_full_scale = %s;" % (fmt(ys), fmt(us)),
                "      limits_d.u_min = %s; limits_d.u_max = %s;" % (fmt(lo), fmt(hi))]
        for fam, extra in (("q15adrc%d" % n, ""), ("q15pidf%d" % n, ", ADRC_ANTI_WINDUP_TRACKING")):
            out.append("      Q15_SET_CHECK(adrc_%s, %s_%s_set, adrc_%s_design(&made, &design, %s, &scaling, &limits_d%s), "
                       "%d, %s, %s, %d, %s, %s, %s);"
                       % (fam, name, fam, fam, fmt(d["h"]), extra, n, fmt(d["h"]), fmt(d["b0"]), r_q,
                          fmt(max(1.0, 1e-3 * r_q)), fmt(ys / 32768.0), fmt(us / 32768.0)))
        out += ["    }"]
    out += ["  }"]
    return out


def generate(cli, work, count, seed):
    """Writes design_<i>.h/.cpp (by adrc tune) and c_sets_check.c into work."""
    os.makedirs(work, exist_ok=True)
    for f in os.listdir(work):
        os.remove(os.path.join(work, f))
    rng = random.Random(seed)
    designs, refused = [], 0
    while len(designs) < count:
        d = draw(rng)
        name = "design_%d" % len(designs)
        p = subprocess.run([cli] + tune_args(d, name) + ["--out-dir", work], capture_output=True, text=True)
        if p.returncode == 2:
            refused += 1
            leftover = [f for f in os.listdir(work) if f.startswith(name + ".")]
            if leftover:
                sys.exit("a refused design wrote %s: %s" % (leftover, p.stderr))
            continue
        if p.returncode != 0:
            sys.exit("adrc %s failed (%d): %s" % (" ".join(tune_args(d, name)), p.returncode, p.stderr))
        designs.append(d)
    lines = ["/* c_sets_check.c: written by tests/tools/c_sets_test.py (%d designs, seed %d); do not edit." % (count, seed),
             " * adrc_c_sets_check() compares the sets of design_<i>.h, made at build time by",
             " * `adrc tune --emit c`, with the sets the C API designs at run time. */",
             "#include <math.h>", "#include <stdint.h>", "#include <string.h>", "", '#include "adrc/adrc.h"']
    lines += ['#include "design_%d.h"' % i for i in range(count)]
    lines += ["",
              "unsigned adrc_c_sets_check(unsigned* sets_checked, unsigned* first_failed_line);",
              "static unsigned failures, first_failure;",
              "#define CHECK(c) do { if (!(c)) { if (failures++ == 0) first_failure = __LINE__; } } while (0)",
              "static uint32_t lcg = 12345u;",
              "static double next_unit(void) { lcg = lcg * 1664525u + 1013904223u; return (double)(lcg >> 8) / 8388608.0 - 1.0; }",
              "/* The design's own model plant y^(n) = b0 u, explicit Euler per tick. */",
              "typedef struct { double y, v; } plant;",
              "static plant pa, pb;",
              "static void plant_reset(plant* p) { p->y = 0.0; p->v = 0.0; }",
              "static void plant_tick(plant* p, int order, double h, double b0, double u) {",
              "  if (order == 1) { p->y += h * b0 * u; } else { p->y += h * p->v; p->v += h * b0 * u; }",
              "}",
              "static int16_t to_q15(double x) { return (int16_t)(x > 32767.0 ? 32767.0 : x < -32767.0 ? -32767.0 : x); }",
              "",
              "/* One float set: `built` by the generated function, `made` by design_call (which",
              " * fills `made`); controllers a and b of type X, each in a closed loop with the",
              " * model plant (order, h, b0) for 400 ticks from a step of r_step, with noise and",
              " * the feed-forward input on every fourth tick: bit-identical commands. */",
              "#define FLOAT_SET_CHECK(X, generated, design_call, order, h, b0, r_step)                         \\",
              "  do {                                                                                         \\",
              "    X##_set built, made;                                                                       \\",
              "    X a, b;                                                                                    \\",
              "    CHECK(generated(NULL) == ADRC_STATUS_NULL_POINTER);                                        \\",
              "    CHECK(generated(&built) == ADRC_STATUS_OK);                                                \\",
              "    CHECK(design_call == ADRC_STATUS_OK);                                                      \\",
              "    CHECK(X##_init_from_set(&a, &built) == ADRC_STATUS_OK);                                    \\",
              "    CHECK(X##_init_from_set(&b, &made) == ADRC_STATUS_OK);                                     \\",
              "    plant_reset(&pa);                                                                          \\",
              "    plant_reset(&pb);                                                                          \\",
              "    for (k = 0; k < 400; ++k) {                                                                \\",
              "      float r = (float)(r_step), noise = (float)((r_step) * 1e-3 * next_unit()), ua, ub;       \\",
              "      float ya = (float)pa.y + noise, yb = (float)pb.y + noise;                                \\",
              "      if (k % 4 == 3) {                                                                        \\",
              "        float ff = (float)next_unit();                                                         \\",
              "        ua = X##_step_ff(&a, r, ya, ff);                                                       \\",
              "        ub = X##_step_ff(&b, r, yb, ff);                                                       \\",
              "      } else {                                                                                 \\",
              "        ua = X##_step(&a, r, ya);                                                              \\",
              "        ub = X##_step(&b, r, yb);                                                              \\",
              "      }                                                                                        \\",
              "      CHECK(memcmp(&ua, &ub, sizeof ua) == 0);                                                 \\",
              "      plant_tick(&pa, order, h, b0, ua);                                                       \\",
              "      plant_tick(&pb, order, h, b0, ub);                                                       \\",
              "    }                                                                                          \\",
              "    ++checked;                                                                                 \\",
              "  } while (0)",
              "",
              "/* One Q15 set, the same way: the standard-precision type X gives the same",
              " * init_from_set status from both sets, and the extended type X##x steps them;",
              " * r_q and noise_lsb in Q15 LSB, y_lsb and u_lsb the full scales / 32768. */",
              "#define Q15_SET_CHECK(X, generated, design_call, order, h, b0, r_q, noise_lsb, y_lsb, u_lsb)     \\",
              "  do {                                                                                         \\",
              "    X##_set built, made;                                                                       \\",
              "    X sa, sb;                                                                                  \\",
              "    X##x a, b;                                                                                 \\",
              "    CHECK(generated(NULL) == ADRC_STATUS_NULL_POINTER);                                        \\",
              "    CHECK(generated(&built) == ADRC_STATUS_OK);                                                \\",
              "    CHECK(design_call == ADRC_STATUS_OK);                                                      \\",
              "    CHECK(X##_init_from_set(&sa, &built) == X##_init_from_set(&sb, &made));                    \\",
              "    CHECK(X##x_init_from_set(&a, &built) == ADRC_STATUS_OK);                                   \\",
              "    CHECK(X##x_init_from_set(&b, &made) == ADRC_STATUS_OK);                                    \\",
              "    plant_reset(&pa);                                                                          \\",
              "    plant_reset(&pb);                                                                          \\",
              "    for (k = 0; k < 400; ++k) {                                                                \\",
              "      double noise = (noise_lsb) * next_unit();                                                \\",
              "      int16_t r = (r_q), ya = to_q15(pa.y / (y_lsb) + noise), yb = to_q15(pb.y / (y_lsb) + noise), ua, ub; \\",
              "      if (k % 4 == 3) {                                                                        \\",
              "        int16_t ff = (int16_t)(next_unit() * 1024.0);                                          \\",
              "        ua = X##x_step_ff(&a, r, ya, ff);                                                      \\",
              "        ub = X##x_step_ff(&b, r, yb, ff);                                                      \\",
              "      } else {                                                                                 \\",
              "        ua = X##x_step(&a, r, ya);                                                             \\",
              "        ub = X##x_step(&b, r, yb);                                                             \\",
              "      }                                                                                        \\",
              "      CHECK(ua == ub);                                                                         \\",
              "      plant_tick(&pa, order, h, b0, ua * (u_lsb));                                             \\",
              "      plant_tick(&pb, order, h, b0, ub * (u_lsb));                                             \\",
              "    }                                                                                          \\",
              "    ++checked;                                                                                 \\",
              "  } while (0)",
              "",
              "unsigned adrc_c_sets_check(unsigned* sets_checked, unsigned* first_failed_line) {",
              "  int k;", "  unsigned checked = 0;",
              "  failures = 0;", "  first_failure = 0;"]
    for i, d in enumerate(designs):
        lines += c_block(i, d)
    lines += ["  *sets_checked = checked;", "  *first_failed_line = first_failure;", "  return failures;", "}"]
    with open(os.path.join(work, "c_sets_check.c"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return refused


def run_on_host(cc, cxx, include_dir, c_api_source, work, count):
    """Builds c_sets_check.c, the design sources and the C API with a C main; runs it."""
    with open(os.path.join(work, "main.c"), "w") as f:
        f.write("#include <stdio.h>\n"
                "unsigned adrc_c_sets_check(unsigned* sets_checked, unsigned* first_failed_line);\n"
                "int main(void) {\n"
                "  unsigned checked = 0, line = 0;\n"
                "  const unsigned failures = adrc_c_sets_check(&checked, &line);\n"
                "  printf(\"%%u sets of %d designs checked, %%u failures (first at c_sets_check.c:%%u)\\n\", checked, failures, line);\n"
                "  return failures == 0 && checked > 0 ? 0 : 1;\n"
                "}\n" % count)
    flags = ["-O1", "-Wall", "-Wextra", "-Wconversion", "-Wshadow", "-Wdouble-promotion", "-Werror", "-I" + include_dir,
             "-I" + work]
    objects = []
    for i in range(count):
        src = os.path.join(work, "design_%d.cpp" % i)
        subprocess.run([cxx, "-std=c++17", "-c", src, "-o", src + ".o"] + flags + ["-Wpedantic"],
                       check=True)
        objects.append(src + ".o")
    library = os.path.join(work, "adrc_c.o")
    subprocess.run([cxx, "-std=c++17", "-c", c_api_source, "-o", library] + flags, check=True)
    for c in ("c_sets_check.c", "main.c"):
        subprocess.run([cc, "-std=c99", "-c", os.path.join(work, c), "-o", os.path.join(work, c + ".o")] + flags,
                       check=True)
        objects.append(os.path.join(work, c + ".o"))
    exe = os.path.join(work, "c_sets_check")
    subprocess.run([cxx] + objects + [library, "-o", exe, "-lm"], check=True)
    p = subprocess.run([exe], capture_output=True, text=True)
    sys.stdout.write(p.stdout)
    return p.returncode


def option(args, name, default):
    if name in args:
        k = args.index(name)
        value = args[k + 1]
        del args[k:k + 2]
        return value
    return default


def main():
    args = sys.argv[1:]
    count = int(option(args, "--designs", "24"))
    seed = int(option(args, "--seed", "20261224"))
    compare_with = option(args, "--compare-with", None)
    if compare_with is not None:
        # The committed sources of the firmware test are what this script writes now.
        cli, work = args
        generate(cli, work, count, seed)
        names = sorted(f for f in os.listdir(work))
        committed = sorted(f for f in os.listdir(compare_with) if f.startswith("design_") or f == "c_sets_check.c")
        stale = [f for f in names if f not in committed or
                 open(os.path.join(work, f)).read() != open(os.path.join(compare_with, f)).read()]
        stale += [f for f in committed if f not in names]
        if stale:
            sys.exit("%s is stale (%s): regenerate it with\n  %s %s --designs %d --seed %d --write-only %s"
                     % (compare_with, ", ".join(stale), sys.argv[0], cli, count, seed, compare_with))
        print("%s: %d files as generated now" % (compare_with, len(names)))
        return
    if "--write-only" in args:
        args.remove("--write-only")
        cli, work = args
        generate(cli, work, count, seed)
        return
    cli, cc, cxx, include_dir, c_api_source, work = args
    refused = generate(cli, work, count, seed)
    print("designs: %d accepted, %d refused by adrc tune (no file written)" % (count, refused))
    sys.exit(run_on_host(cc, cxx, include_dir, c_api_source, work, count))


if __name__ == "__main__":
    main()
