#!/usr/bin/python3
"""Draws the pictures of `adrc check --plot`, `adrc identify --plot` and
`adrc sim --plot` from the JSON data the tool writes beside the PNG.

Usage: plot_adrc.py DATA.json OUT.png

check: Bode diagram of the loop gain L = -Cy P with the gain and phase
margins marked, the Nyquist curve with the unit circle and the Ms circle
(centre -1, radius 1/Ms), and the gang of four |S|, |T|, |PS|, |CS|.
identify: the data y with the fitted model's response, u, and the residuals.
sim: y and r, and u, against time. The size in pixels comes from the data.
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 100


def figure(data, rows, cols):
    fig, axes = plt.subplots(rows, cols, figsize=(data["width_px"] / DPI, data["height_px"] / DPI), dpi=DPI)
    fig.suptitle(data["title"], fontsize=10)
    return fig, axes


def check(data, out):
    w = np.array(data["w"])
    loop = np.array(data["l_re"]) + 1j * np.array(data["l_im"])
    fig, ax = figure(data, 2, 2)
    mag, phase = ax[0][0], ax[1][0]
    mag.loglog(w, np.abs(loop), label="|L|")
    mag.axhline(1.0, color="gray", lw=0.8)
    phase_deg = np.degrees(np.unwrap(np.angle(loop)))
    # Shift the unwrapped phase so that it starts in (-360, 0].
    phase_deg -= 360.0 * math.ceil(phase_deg[0] / 360.0)
    phase.semilogx(w, phase_deg, label="arg L")
    for k in range(-5, 1):
        phase.axhline(-180.0 + 360.0 * k, color="gray", lw=0.8)
    gm, pm = data["gain_margin"], data["phase_margin_deg"]
    if gm is not None and data["gain_margin_rad_s"] > 0:
        wg = data["gain_margin_rad_s"]
        mag.plot([wg, wg], [1.0 / gm, 1.0], "r-", lw=2, label=f"gain margin {gm:.3g}")
    if pm is not None and data["crossover_rad_s"] > 0:
        wx = data["crossover_rad_s"]
        i = int(np.argmin(np.abs(w - wx)))
        base = -180.0 + 360.0 * round((phase_deg[i] + 180.0 - pm) / 360.0)
        phase.plot([wx, wx], [base, base + pm], "g-", lw=2, label=f"phase margin {pm:.3g} deg")
    state = "stable" if data["stable"] else "UNSTABLE"
    mag.set_title(f"Bode diagram of L = -Cy P ({state})", fontsize=9)
    mag.set_ylabel("|L|")
    phase.set_ylabel("arg L, deg")
    phase.set_xlabel("w, rad/s")
    mag.legend(fontsize=8)
    phase.legend(fontsize=8)
    lo = max(-720.0, float(np.min(phase_deg)) - 20.0)
    phase.set_ylim(lo, float(np.max(phase_deg)) + 20.0)
    ny = ax[0][1]
    ny.plot(loop.real, loop.imag, label="L(e^jwh), w > 0")
    ny.plot(loop.real, -loop.imag, "--", color="C0", lw=0.8, label="w < 0")
    theta = np.linspace(0, 2 * np.pi, 200)
    ny.plot(np.cos(theta), np.sin(theta), color="gray", lw=0.8, label="unit circle")
    ms = data["ms"]
    ny.plot(-1 + np.cos(theta) / ms, np.sin(theta) / ms, "r", label=f"Ms circle (Ms = {ms:.3g})")
    ny.plot([-1], [0], "kx")
    ny.set_xlim(-3, 2)
    ny.set_ylim(-2.5, 2.5)
    ny.set_aspect("equal")
    ny.set_title("Nyquist curve", fontsize=9)
    ny.legend(fontsize=7, loc="lower right")
    gang = ax[1][1]
    for key, label in (("s", "|S|"), ("t", "|T|"), ("ps", "|PS|"), ("cs", "|CS|")):
        gang.loglog(w, data[key], label=label)
    gang.axhline(ms, color="r", lw=0.8, ls=":")
    gang.set_title("gang of four", fontsize=9)
    gang.set_xlabel("w, rad/s")
    gang.legend(fontsize=8)
    for a in (mag, phase, gang):
        a.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)


def identify(data, out):
    t = np.array(data["t"])
    fig, ax = figure(data, 3, 1)
    ax[0].plot(t, data["y"], ".", ms=2, label="y (data)")
    ax[0].plot(t, data["fitted"], "r", label="fitted model")
    ax[0].set_ylabel("y")
    ax[0].legend(fontsize=8)
    ax[1].plot(t, data["u"], "k", label="u")
    ax[1].set_ylabel("u")
    ax[2].plot(t, data["residual"], ".", ms=2)
    ax[2].axhline(0.0, color="gray", lw=0.8)
    ax[2].set_ylabel("y - model")
    ax[2].set_xlabel("t, s")
    if data["refusals"]:
        ax[0].set_title("no design suggested: " + data["refusals"][0][:110], fontsize=8, color="r")
    for a in ax:
        a.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)


def sim(data, out):
    t = np.array(data["t"])
    fig, ax = figure(data, 2, 1)
    ax[0].plot(t, data["r"], "k--", label="r")
    ax[0].plot(t, data["y"], label="y")
    ax[0].set_ylabel("y, r")
    ax[0].legend(fontsize=8)
    ax[1].plot(t, data["u"], "C1", label="u")
    ax[1].set_ylabel("u")
    ax[1].set_xlabel("t, s")
    for a in ax:
        a.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)


def main():
    with open(sys.argv[1]) as f:
        data = json.load(f)
    {"check": check, "identify": identify, "sim": sim}[data["kind"]](data, sys.argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
