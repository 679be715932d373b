#!/usr/bin/python3
"""Symbolic derivation of the exact discrete PI of the order-1 discrete ADRC
(docs/theory.md, section 9). Documentation tool: needs python3-sympy.

The ADRC (current observer, control law on the current estimate) is
  x(k) = Acl x(k-1) + L y(k) + N v(k-1),   u(k) = kr r(k) - K x(k),
with Acl = (I - L C) Phi - N K, N = (I - L C) Gam and v(k-1) = u_a(k-1) + K x(k-1)
(= kr r(k-1) while no limit acts). The PI coordinates z = T x are found from
the controllability matrices of the y input, which fixes T uniquely; the
script checks that the PI's state matrix, output row and measurement input
come out as stated and prints the feed of v in PI coordinates.
Run: /usr/bin/python3 sim/experiments/exact_discrete_pidf.py
"""
import sympy as sp

h, b0, KP, beta = sp.symbols("h b0 K_P beta", positive=True)
L = sp.Matrix([1 - beta**2, (1 - beta) ** 2 / h])
Phi = sp.Matrix([[1, h], [0, 1]])
Gam = sp.Matrix([b0 * h, 0])
C = sp.Matrix([[1, 0]])
I2 = sp.eye(2)
M = (I2 - L * C) * Phi
N = (I2 - L * C) * Gam
K = sp.Matrix([[KP, 1]]) / b0
Acl = M - N * K

z = sp.symbols("z")
print("characteristic polynomial:", sp.factor((z * I2 - Acl).det()))

p = beta**2 * (1 - KP * h)
kpd = (1 - beta) * (1 - beta + 2 * beta * KP * h) / (b0 * h * (1 - p))
kid = KP * (1 - beta) ** 2 / (b0 * h * (1 - p))

# Target PI: yf(k) = p yf(k-1) + (1-p) y(k); I(k) = I(k-1) - kid h yf(k); u = kr r - kpd yf + I.
Az = sp.Matrix([[p, 0], [-kid * h * p, 1]])
By = sp.Matrix([1 - p, -kid * h * (1 - p)])
Cz = sp.Matrix([[-kpd, 1]])

T = sp.simplify(sp.Matrix.hstack(By, Az * By) * sp.Matrix.hstack(L, Acl * L).inv())
assert sp.simplify(T * Acl * T.inv() - Az) == sp.zeros(2, 2), "state matrix"
assert sp.simplify(-K * T.inv() - Cz) == sp.zeros(1, 2), "output row"
assert sp.simplify(T * L - By) == sp.zeros(2, 1), "measurement input"
print("T =", sp.simplify(T))

Bv = sp.simplify(T * N)
gf = sp.factor(Bv[0])
gi = sp.factor(Bv[1] + kid * h * Bv[0])  # I(k) = I(k-1) - kid h yf(k) + gi v(k-1)
print("gf =", gf)
print("gi =", gi)
assert sp.simplify(gf - b0 * h * beta**2 * (1 - p) / (1 - beta**2)) == 0
assert sp.simplify(gi - (1 - beta) / (1 + beta)) == 0

# Cy(z) of the ADRC equals -F(z) (kpd + kid h / (1 - 1/z)), F(z) = (1-p) z / (z - p).
Cy_adrc = sp.simplify((-K * z * (z * I2 - Acl).inv() * L)[0])
Cy_pi = sp.simplify(-(1 - p) * z / (z - p) * (kpd + kid * h * z / (z - 1)))
assert sp.simplify(Cy_adrc - Cy_pi) == 0
# Cr(z) = KP (z - beta)^2 / (b0 (z - 1)(z - p)), with v = kr r(k-1) fed back.
Cr_adrc = sp.simplify(KP / b0 - (K * (z * I2 - Acl).inv() * N)[0] * KP / b0)
assert sp.simplify(Cr_adrc - KP * (z - beta) ** 2 / (b0 * (z - 1) * (z - p))) == 0
print("checked: Cy(z), Cr(z), T, gf, gi")
