#!/usr/bin/python3
"""Draws docs/figures/tuning_tradeoff.png from the CSV of tuning_tradeoff.

Usage: /usr/bin/python3 sim/experiments/plot_tuning.py <tuning_tradeoff.csv> <figure.png>

Settling time, delay margin and noise gain against the observer factor g,
both orders (the paper's nominal plants, h = 1 ms). Needs matplotlib.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for order, style, label in ((1, "o-", "order 1, Tset 1 s"), (2, "s--", "order 2, Tset 5 s")):
        r = [x for x in rows if int(x["order"]) == order]
        g = [float(x["g"]) for x in r]
        tset = 1.0 if order == 1 else 5.0
        axes[0].plot(g, [float(x["settling_s"]) / tset for x in r], style, label=label)
        axes[1].plot(g, [float(x["delay_margin_s"]) / tset for x in r], style, label=label)
        axes[2].plot(g, [float(x["noise_gain"]) for x in r], style, label=label)
    axes[1].plot([1, 50], [1 / 2, 1 / 100], ":", color="grey", label="Tset / (2 g)")
    for ax, title in zip(axes, ("settling time / Tset", "delay margin / Tset", "noise gain max |Cy|")):
        ax.set_xscale("log")
        ax.set_xlabel("observer factor g")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes[1].set_yscale("log")
    axes[2].set_yscale("log")
    axes[0].legend()
    axes[1].legend()
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    print(sys.argv[2])


if __name__ == "__main__":
    main()
