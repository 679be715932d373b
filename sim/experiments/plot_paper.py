#!/usr/bin/python3
"""Draws the paper's figures from the CSV data of paper_data.

Usage: /usr/bin/python3 sim/experiments/plot_paper.py <data-dir> <figure-dir> [--dpi N]

Writes <figure-dir>/<name>.png and .svg for every figure and prints their
paths. Needs matplotlib and numpy (Debian python3-matplotlib, python3-numpy).
What each figure shows: docs/paper-reproduction.md.
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

PAPER = {
    1: {"design": "Tset = 1 s, g = 10, b0 = 1", "suggested": "suggested PI 3.85 (1 + 1/s)",
        "equivalent": "equivalent PI (kp, ki, Tf, b)"},
    2: {"design": "Tset = 5 s, g = 10, b0 = 1", "suggested": "suggested PID 0.6 (1 + s)^2 / (s (1 + 0.2 s))",
        "equivalent": "equivalent PID (kp, ki, kd, Tf, d, b)"},
}
CONTROLLERS = ["adrc", "suggested", "pidf"]  # the paper's panel order
COLOURS = {"adrc": "tab:blue", "suggested": "tab:orange", "pidf": "tab:green"}  # the paper's colours
H_S = 1e-3
# ADRC drawn wide and pale under the PIDF: where their responses are identical
# (the measurement path) both stay visible.
LINE = {"adrc": dict(lw=3.2, alpha=0.55), "pidf": dict(lw=1.3), "suggested": dict(lw=1.3)}


def log_grid(ax):
    ax.grid(True, which="major", lw=0.4)
    ax.grid(True, which="minor", lw=0.2, alpha=0.5)
    ax.tick_params(labelsize=8)


def title_of(controller, order):
    if controller == "adrc":
        return "ADRC (order %d)" % order
    return PAPER[order]["suggested" if controller == "suggested" else "equivalent"]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def grouped(path, keys, columns):
    """Rows grouped by the key columns; each group a dict of float arrays."""
    groups = defaultdict(lambda: defaultdict(list))
    for row in read_rows(path):
        g = groups[tuple(row[k] for k in keys)]
        for c in columns:
            g[c].append(float(row[c]))
    return {k: {c: np.array(v) for c, v in g.items()} for k, g in groups.items()}


def save(fig, out_dir, name, dpi, written):
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, "%s.%s" % (name, ext))
        fig.savefig(path, dpi=dpi)
        if ext == "png":
            shrink_png(path)
        written.append(path)
    plt.close(fig)


def shrink_png(path):
    """Re-saves a PNG with a 256-colour palette (a third of the size, same look), if Pillow is there."""
    try:
        from PIL import Image
    except ImportError:
        return
    quantize = getattr(getattr(Image, "Quantize", Image), "MEDIANCUT", 0)
    with Image.open(path) as im:
        small = im.convert("RGB").quantize(colors=256, method=quantize)
    small.save(path, optimize=True)


def sweep_plant_text(name):
    order = int(name[1])
    param = name[3]
    scripts = name.endswith("_scripts")
    if scripts:
        return ("K/(s + 1)" if param == "K" else "1/(s + T)") + ", the paper's scripts' plant"
    if order == 1:
        return "K/(s + 1)" if param == "K" else "1/(T s + 1)"
    return "K/(s^2 + 2 s + 1)" if param == "K" else "1/(T^2 s^2 + 2 T s + 1)"


def plot_sweep(data_dir, out_dir, name, dpi, written):
    order = int(name[1])
    param = name[3]
    steps = grouped(os.path.join(data_dir, "step_%s.csv" % name), ["controller", "source", "value"], ["t", "y", "u"])
    stability = {(r["controller"], float(r["value"])): float(r["max_real_part"])
                 for r in read_rows(os.path.join(data_dir, "stability_%s.csv" % name))}
    values = sorted({float(k[2]) for k in steps})
    cmap = plt.get_cmap("viridis")
    colour = {v: cmap(i / max(1, len(values) - 1) * 0.93) for i, v in enumerate(values)}
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.8), sharex=True)
    any_unstable = False
    for col, c in enumerate(CONTROLLERS):
        runtime = "double" if c == "suggested" else "float"
        stable_y, stable_u = [], []
        for v in values:
            run = steps.get((c, runtime, "%g" % v))
            if stability[(c, v)] < 0.0 and run is not None:
                stable_y.append(run["y"])
                stable_u.append(run["u"])
        # Axis limits from the stable loops; unstable curves leave the axes.
        ylo = min(0.0, min(a.min() for a in stable_y)) if stable_y else -0.1
        yhi = max(a.max() for a in stable_y) if stable_y else 1.5
        ylim = (ylo - 0.05 * (yhi - ylo), yhi + 0.08 * (yhi - ylo))
        ulo = min(a.min() for a in stable_u) if stable_u else -1.0
        uhi = max(a.max() for a in stable_u) if stable_u else 1.0
        ulim = (ulo - 0.08 * (uhi - ulo), uhi + 0.08 * (uhi - ulo))
        for v in values:
            unstable = stability[(c, v)] >= 0.0
            any_unstable = any_unstable or unstable
            style = dict(color=colour[v], lw=1.4, ls="--" if unstable else "-")
            sources = [(runtime, style)]
            if not unstable:
                sources.append(("continuous", dict(color="black", lw=0.7, ls=":")))
            for source, line in sources:
                d = steps.get((c, source, "%g" % v))
                if d is None:
                    continue
                end = len(d["t"])
                if unstable:  # clipped: drawn until y leaves the axes, marked with an x
                    out = np.nonzero((d["y"] > ylim[1]) | (d["y"] < ylim[0]))[0]
                    end = int(out[0]) + 1 if len(out) else end
                for row, key in ((0, "y"), (1, "u")):
                    axes[row][col].plot(d["t"][:end], d[key][:end], **line)
                    if unstable and source == runtime:
                        lim = ylim if key == "y" else ulim
                        axes[row][col].plot([d["t"][end - 1]], [np.clip(d[key][end - 1], *lim)], marker="x",
                                            color=colour[v], ms=6, clip_on=False)
        axes[0][col].set_ylim(*ylim)
        axes[1][col].set_ylim(*ulim)
        axes[0][col].set_title(title_of(c, order), fontsize=10)
        axes[0][col].axhline(1.0, color="grey", lw=0.5)
        axes[1][col].set_xlabel("time t (s)")
    axes[0][0].set_ylabel("plant output y (-), step r = 1")
    axes[1][0].set_ylabel("command u (-)")
    for ax in axes.flat:
        ax.grid(True, lw=0.3)
        ax.tick_params(labelsize=8)
    handles = []
    for v in values:
        unstable = any(stability[(c, v)] >= 0.0 for c in CONTROLLERS)
        label = "%s = %g" % (param, v)
        if unstable:
            which = [c for c in CONTROLLERS if stability[(c, v)] >= 0.0]
            label += "\n(unstable: %s;\n dashed, clipped at x)" % ", ".join("ADRC" if c == "adrc" else
                                                                       ("sugg." if c == "suggested" else "equiv.")
                                                                       for c in which)
        handles.append(Line2D([], [], color=colour[v], lw=1.4, ls="--" if unstable else "-", label=label))
    handles.append(Line2D([], [], color="grey", lw=1.4, label="runtime, h = 1 ms\n(float; sugg.: ZOH, double)"))
    handles.append(Line2D([], [], color="black", lw=0.7, ls=":", label="continuous model\n(adrc_sim)"))
    fig.legend(handles=handles, loc="center right", fontsize=8, frameon=False)
    fig.suptitle("Order %d, %s sweep: plant %s; controllers tuned for the nominal plant (ADRC %s)"
                 % (order, param, sweep_plant_text(name), PAPER[order]["design"]), fontsize=11)
    fig.tight_layout(rect=(0, 0, 0.84, 0.95))
    save(fig, out_dir, "%s_sweep%s" % (name[:4], "_scripts" if name.endswith("_scripts") else ""), dpi, written)
    return any_unstable


def plot_bode(data_dir, out_dir, order, dpi, written):
    bode = grouped(os.path.join(data_dir, "bode_o%d.csv" % order), ["controller", "source"],
                   ["w", "cr_mag", "cr_phase_deg", "c_mag", "c_phase_deg"])
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    w_nyquist = math.pi / H_S
    for c in CONTROLLERS:
        for source in ("continuous", "double" if c == "suggested" else "float"):
            d = bode.get((c, source))
            if d is None:
                continue
            discrete = source != "continuous"
            label = title_of(c, order).split(" (")[0] if not discrete else None
            style = dict(color=COLOURS[c], ls="--" if discrete else "-", label=label)
            style.update(dict(lw=0.9) if discrete else LINE[c])
            for col, (mag, ph) in enumerate((("cr_mag", "cr_phase_deg"), ("c_mag", "c_phase_deg"))):
                axes[0][col].loglog(d["w"], d[mag], **style)
                phase = np.degrees(np.unwrap(np.radians(d[ph])))
                axes[1][col].semilogx(d["w"], phase, **style)
    for col, name in enumerate(("reference path Cr (r -> u)", "feedback path C = -Cy (y -> -u)")):
        axes[0][col].set_title(name, fontsize=10)
        axes[0][col].set_ylabel("|%s| (-)" % ("Cr" if col == 0 else "C"))
        axes[1][col].set_ylabel("phase (deg)")
        axes[1][col].set_xlabel("angular frequency w (rad/s)")
        for row in range(2):
            axes[row][col].axvline(w_nyquist, color="grey", lw=0.6, ls="-.")
            log_grid(axes[row][col])
    handles, labels = axes[0][0].get_legend_handles_labels()
    handles += [Line2D([], [], color="grey", lw=1.6, label="continuous model (adrc_sim)"),
                Line2D([], [], color="grey", lw=0.9, ls="--",
                       label="runtime, float, h = 1 ms (measured; sugg.: ZOH)"),
                Line2D([], [], color="grey", lw=0.6, ls="-.", label="Nyquist frequency pi/h")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle("Order %d: Bode plots of the three controllers (ADRC %s), u = Cr r + Cy y"
                 % (order, PAPER[order]["design"]), fontsize=11)
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    save(fig, out_dir, "o%d_bode" % order, dpi, written)


# The paper's grid: the gang of four, each with its reference response
# (post-multiplied by F = Cr / C, dashed) where there is one.
GANG = [  # (panel, gang-of-four key, its F version, title)
    (0, "S", "SF", "S = 1/(1 + PC) (solid), SF (dashed): r -> e = F r - y"),
    (1, "PS", None, "PS = P/(1 + PC): load at the plant input -> y"),
    (2, "CS", "CSF", "CS = C/(1 + PC): noise -> u (solid), CSF: r -> u (dashed)"),
    (3, "T", "TF", "T = PC/(1 + PC) (solid), TF: r -> y (dashed)"),
]


def plot_gang(data_dir, out_dir, order, dpi, written):
    keys = ["S", "PS", "CS", "T", "SF", "CSF", "TF"]
    gang = grouped(os.path.join(data_dir, "gang_o%d.csv" % order), ["controller"], ["w"] + keys)
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), sharex=True)
    for panel, key, with_f, title in GANG:
        ax = axes.flat[panel]
        for c in CONTROLLERS:
            d = gang[(c,)]
            ax.loglog(d["w"], d[key], color=COLOURS[c], **LINE[c])
            if with_f:
                ax.loglog(d["w"], d[with_f], color=COLOURS[c], ls="--", **LINE[c])
        ax.set_title(title, fontsize=9)
        ax.set_ylabel("magnitude (-)", fontsize=9)
        log_grid(ax)
    for ax in axes[1]:
        ax.set_xlabel("angular frequency w (rad/s)", fontsize=9)
    handles = [Line2D([], [], color=COLOURS[c], label=title_of(c, order), **LINE[c]) for c in CONTROLLERS]
    handles += [Line2D([], [], color="grey", lw=1.3, label="gang of four (feedback: C = -Cy)"),
                Line2D([], [], color="grey", lw=1.3, ls="--", label="times F = Cr / C (reference; F = 1 for sugg.)")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
    plant = "1/(s + 1)" if order == 1 else "1/(s^2 + 2 s + 1)"
    fig.suptitle("Order %d: gang of seven, continuous models with the nominal plant P = %s (ADRC %s)"
                 % (order, plant, PAPER[order]["design"]), fontsize=11)
    fig.tight_layout(rect=(0, 0.07, 1, 0.95))
    save(fig, out_dir, "o%d_gang_of_seven" % order, dpi, written)


def plot_arithmetic(data_dir, out_dir, order, dpi, written):
    data = grouped(os.path.join(data_dir, "arith_o%d.csv" % order), ["controller"],
                   ["t", "y_continuous", "y_double", "y_float", "y_q15", "u_double", "u_float", "u_q15",
                    "y_lsb", "u_lsb"])
    fig, axes = plt.subplots(3, 2, figsize=(12, 8.5), sharex=True)
    for col, c in enumerate(("adrc", "pidf")):
        d = data[(c,)]
        ylsb, ulsb = d["y_lsb"][0], d["u_lsb"][0]
        ax = axes[0][col]
        ax.plot(d["t"], d["y_continuous"], color="black", lw=2.2, alpha=0.35, label="continuous model")
        ax.plot(d["t"], d["y_float"], color="tab:blue", lw=1.0, label="runtime float")
        ax.plot(d["t"], d["y_q15"], color="tab:red", lw=1.0, ls="--", label="runtime Q15")
        ax.set_ylabel("plant output y (-)")
        ax.set_title("%s, nominal plant (Y = %.3g, U = %.3g)" % (title_of(c, order), ylsb * 32768, ulsb * 32768),
                     fontsize=10)
        ax = axes[1][col]
        ax.plot(d["t"], (d["y_q15"] - d["y_double"]) / ylsb, color="tab:red", lw=0.8, label="Q15 - double")
        ax.plot(d["t"], (d["y_float"] - d["y_double"]) / ylsb, color="tab:blue", lw=0.8, label="float - double")
        ax.set_ylabel("deviation of y (LSB of Y)")
        ax.legend(fontsize=8, loc="upper left")
        # The discretisation error is larger than the arithmetic's: own axis.
        twin = ax.twinx()
        twin.plot(d["t"], (d["y_double"] - d["y_continuous"]) / ylsb, color="black", lw=0.8, ls="--",
                  label="double (h = 1 ms) - continuous model (right axis)")
        twin.set_ylabel("discretisation: double - continuous (LSB of Y)", fontsize=8)
        twin.tick_params(labelsize=8)
        twin.legend(fontsize=8, loc="lower right")
        ax = axes[2][col]
        ax.plot(d["t"], (d["u_q15"] - d["u_double"]) / ulsb, color="tab:red", lw=0.6, label="Q15 - double")
        ax.plot(d["t"], (d["u_float"] - d["u_double"]) / ulsb, color="tab:blue", lw=0.6, label="float - double")
        ax.set_ylabel("deviation of u (LSB of U)")
        ax.set_xlabel("time t (s)")
        for row, ax in enumerate(axes[:, col]):
            ax.grid(True, lw=0.3)
            ax.tick_params(labelsize=8)
            if row != 1:
                ax.legend(fontsize=8, loc="best")
    fig.suptitle("Order %d: arithmetic of the runtime (h = 1 ms; Q15 full scales 2x the largest signal of the "
                 "double run)" % order, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    save(fig, out_dir, "o%d_arithmetic" % order, dpi, written)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data_dir")
    parser.add_argument("figure_dir")
    parser.add_argument("--dpi", type=int, default=100)
    args = parser.parse_args()
    os.makedirs(args.figure_dir, exist_ok=True)
    plt.rcParams.update({"font.size": 9, "svg.hashsalt": "adrc", "path.simplify": True})
    written = []
    names = sorted(f[len("step_"):-len(".csv")] for f in os.listdir(args.data_dir)
                   if f.startswith("step_") and f.endswith(".csv"))
    if not names:
        sys.exit("plot_paper: no step_*.csv in %s (run paper_data first)" % args.data_dir)
    for name in names:
        plot_sweep(args.data_dir, args.figure_dir, name, args.dpi, written)
    for order in (1, 2):
        plot_bode(args.data_dir, args.figure_dir, order, args.dpi, written)
        plot_gang(args.data_dir, args.figure_dir, order, args.dpi, written)
        plot_arithmetic(args.data_dir, args.figure_dir, order, args.dpi, written)
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
