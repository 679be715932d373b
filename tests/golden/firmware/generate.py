#!/usr/bin/python3
"""Golden data for typical firmware designs: a current loop, a
speed loop at the PWM rate and a position loop, computed here from the
definitions only, independently of the project's C++ code:

- bandwidth tuning: order 1 KP = wc, order 2 KP = wc^2, KD = 2 wc, wo = g wc;
- the discrete model: exact ZOH of the integrator chain with the extended
  state (matrix exponential of the augmented continuous model);
- the current observer xh(k) = (I - L C)(Phi xh(k-1) + Gam u(k-1)) + L y(k),
  with L placed numerically (Ackermann's formula on the pair (Phi^T,
  (C Phi)^T)) so that every eigenvalue of (I - L C) Phi is exp(-wo h);
- the plant discretised by exact ZOH; the command clamped to the limits and
  the clamped command held over the tick and fed to the observer.

Writes cases.json and NAME_step.csv (k, t, r, y, u) beside this script.
Usage: /usr/bin/python3 tests/golden/firmware/generate.py [OUTPUT_DIR]
"""
import json
import os
import sys

import numpy as np
from scipy.linalg import expm

CASES = [
    # name, order, wc, g, b0, h, plant (order, K, T, D), r, duration, limits
    dict(name="current_loop_50us", order=1, wc=2000.0, g=5.0, b0=1000.0, h=50e-6,
         plant_order=1, K=1.0, T=1e-3, D=1.0, r=20.0, duration=0.01, umin=-24.0, umax=24.0),
    dict(name="current_loop_20us", order=1, wc=2000.0, g=5.0, b0=1000.0, h=20e-6,
         plant_order=1, K=1.0, T=1e-3, D=1.0, r=20.0, duration=0.01, umin=-24.0, umax=24.0),
    dict(name="speed_loop_50us", order=1, wc=50.0, g=10.0, b0=20.0, h=50e-6,
         plant_order=1, K=2.0, T=0.1, D=1.0, r=100.0, duration=0.3, umin=-80.0, umax=80.0),
    dict(name="position_loop_100us", order=2, wc=20.0, g=10.0, b0=400.0, h=100e-6,
         plant_order=2, K=1.0, T=0.05, D=1.0, r=1.0, duration=1.0),
]


def zoh(a, b, h):
    """Exact ZOH of x' = a x + b u: (Phi, Gam) from one matrix exponential."""
    n = a.shape[0]
    m = np.zeros((n + 1, n + 1))
    m[:n, :n] = a
    m[:n, n] = b
    e = expm(m * h)
    return e[:n, :n], e[:n, n]


def observer_gain(phi, c, beta):
    """L with every eigenvalue of (I - L C) Phi at beta (Ackermann)."""
    n = phi.shape[0]
    # (I - L C) Phi = Phi - L (C Phi): the dual of placing Phi^T - (C Phi)^T L^T.
    a = phi.T
    b = (c @ phi).reshape(n, 1)
    ctrb = np.hstack([np.linalg.matrix_power(a, i) @ b for i in range(n)])
    coeffs = np.poly(np.full(n, beta))  # (z - beta)^n
    p_a = sum(coeffs[i] * np.linalg.matrix_power(a, n - i) for i in range(n + 1))
    e_last = np.zeros((1, n))
    e_last[0, -1] = 1.0
    k = e_last @ np.linalg.solve(ctrb, p_a)
    return k.ravel()


def plant_model(case):
    k, t, d = case["K"], case["T"], case["D"]
    if case["plant_order"] == 1:
        return np.array([[-1.0 / t]]), np.array([k / t]), np.array([1.0])
    return (np.array([[0.0, 1.0], [-1.0 / t**2, -2.0 * d / t]]), np.array([0.0, k / t**2]),
            np.array([1.0, 0.0]))


def run(case):
    n, h, b0, wc = case["order"], case["h"], case["b0"], case["wc"]
    wo = case["g"] * wc
    kp, kd = (wc, 0.0) if n == 1 else (wc * wc, 2.0 * wc)
    # The observer's model: y^(n) = f + b0 u, f constant; states [y, (y'), f].
    a = np.diag(np.ones(n), 1)
    b = np.zeros(n + 1)
    b[n - 1] = b0
    phi, gam = zoh(a, b, h)
    c = np.zeros(n + 1)
    c[0] = 1.0
    beta = np.exp(-wo * h)
    gain = observer_gain(phi, c, beta)
    closed = (np.eye(n + 1) - np.outer(gain, c)) @ phi
    assert np.allclose(np.linalg.eigvals(closed), beta, atol=1e-4 * (1 - beta)), "observer poles misplaced"
    pa, pb, pc = plant_model(case)
    pphi, pgam = zoh(pa, pb, h)
    ticks = int(round(case["duration"] / h)) + 1
    umin, umax = case.get("umin", -np.inf), case.get("umax", np.inf)
    x = np.zeros(len(pb))
    xh = np.zeros(n + 1)
    u_prev = 0.0
    rows = []
    r = case["r"]
    for k in range(ticks):
        y = float(pc @ x)
        xh = (np.eye(n + 1) - np.outer(gain, c)) @ (phi @ xh + gam * u_prev) + gain * y
        u0 = kp * (r - xh[0]) - (kd * xh[1] if n == 2 else 0.0) - xh[n]
        u = min(max(u0 / b0, umin), umax)
        rows.append((k, k * h, r, y, u))
        x = pphi @ x + pgam * u
        u_prev = u
    out = dict(case)
    out.update(tset=(4.0 if n == 1 else 6.0) / wc, wo=wo, KP=kp, KD=kd, beta=beta, L_discrete=list(gain))
    ys = max(abs(r), max(abs(row[3]) for row in rows))
    us = max(abs(row[4]) for row in rows)
    fs_u = max(2.0 * us, abs(case.get("umin", 0.0)), abs(case.get("umax", 0.0)))
    out.update(y_full_scale=2.0 * ys, u_full_scale=fs_u)  # the docs' Q15 scaling rule
    return out, rows


def main():
    here = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    cases = []
    for case in CASES:
        meta, rows = run(case)
        cases.append(meta)
        with open(os.path.join(here, case["name"] + "_step.csv"), "w") as f:
            f.write("k,t,r,y,u\n")
            for k, t, r, y, u in rows:
                f.write(f"{k},{t!r},{r!r},{y!r},{u!r}\n")
    with open(os.path.join(here, "cases.json"), "w") as f:
        json.dump(cases, f, indent=1)
        f.write("\n")
    print(f"wrote {len(cases)} cases to {here}")


if __name__ == "__main__":
    main()
