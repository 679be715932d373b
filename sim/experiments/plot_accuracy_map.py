#!/usr/bin/python3
"""Draws the accuracy map (docs/fixed-point.md) from the CSV of accuracy_map.

Usage: /usr/bin/python3 sim/experiments/plot_accuracy_map.py <map.csv> <figure.png>

Three panels against wo h, one curve per controller family and order, the
worst over the stable points: float (max |y_float - y_double| / |r|), Q15
(max |y_q15 - y_double| in LSB of y), and Q15 less twice what the Q15
interfaces' rounding alone does to the same loop (the test's bound is 2 LSB
on this); wo h below the Q15 floor (designs the Q15 design functions refuse)
shaded. Needs matplotlib (python3-matplotlib).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

Q15_FLOOR = 1e-3  # adrc::kQ15MinObserverStep


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    worst_float = defaultdict(dict)
    worst_q15 = defaultdict(dict)
    worst_own = defaultdict(dict)
    with open(sys.argv[1]) as f:
        for row in csv.DictReader(f):
            if row["stable"] != "1":
                continue
            key = f"{row['family']} order {row['order']}"
            x = float(row["wo_h"])
            worst_float[key][x] = max(worst_float[key].get(x, 0.0), float(row["float_error_r"]))
            if row["q15_status"] == "ok":
                e = float(row["q15_error_lsb"])
                own = e - 2.0 * float(row["interface_lsb"])
                worst_q15[key][x] = max(worst_q15[key].get(x, 0.0), e)
                worst_own[key][x] = max(worst_own[key].get(x, -1e9), own)
    fig, (ax_f, ax_q, ax_o) = plt.subplots(1, 3, figsize=(15, 4.4))
    for key in sorted(worst_float):
        xs = sorted(worst_float[key])
        style = "-" if "order 1" in key else "--"
        ax_f.loglog(xs, [worst_float[key][x] for x in xs], style, marker="o", ms=3, label=key)
        xq = sorted(worst_q15[key])
        if xq:
            ax_q.semilogx(xq, [worst_q15[key][x] for x in xq], style, marker="o", ms=3, label=key)
            ax_o.semilogx(xq, [worst_own[key][x] for x in xq], style, marker="o", ms=3, label=key)
    ax_f.axhline(1e-5, color="k", lw=0.8, ls=":")
    ax_f.text(1.2e-5, 1.2e-5, "1e-5 |r|", fontsize=8)
    ax_f.set_title("float: worst max |y_float - y_double| / |r|")
    for ax in (ax_q, ax_o):
        ax.axhline(2.0, color="k", lw=0.8, ls=":")
        ax.text(1.2e-3, 2.05, "2 LSB", fontsize=8)
        ax.axvspan(1e-5, Q15_FLOOR, color="0.85")
        ax.text(1.3e-5, 1.0, "refused\n(kQ15Sample-\nRateTooHigh)", fontsize=8)
        ax.set_xlim(1e-5, 1.0)
    ax_q.set_title("Q15: worst max |y_q15 - y_double| (LSB of y)")
    ax_o.set_title("Q15 less twice the interfaces' effect (LSB)")
    for ax in (ax_f, ax_q, ax_o):
        ax.set_xlabel("wo h")
        ax.grid(True, which="both", lw=0.3)
    ax_f.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    print(sys.argv[2])


if __name__ == "__main__":
    main()
