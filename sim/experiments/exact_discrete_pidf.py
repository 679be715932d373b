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

# ---- Order 2 -----------------------------------------------------------------
# The first two rows of the closed-loop matrix do not involve the disturbance
# estimate: [xh1, xh2] is a second-order filter of y (plus the feed of v). The
# shifted disturbance estimate -(xh3 + c1 xh1 + c2 xh2)/b0 is a
# backward-rectangle integrator of xh1 when c and kappa solve
#   a3 + c^T (Af - I) = kappa e1^T Af,   L3 + c^T L12 = kappa L1.
wc = sp.symbols("omega_c", positive=True)
KP2, KD2 = wc**2, 2 * wc
L3v = sp.Matrix([1 - beta**3, 3 * (1 - beta) ** 2 * (1 + beta) / (2 * h), (1 - beta) ** 3 / h**2])
Phi3 = sp.Matrix([[1, h, h**2 / 2], [0, 1, h], [0, 0, 1]])
Gam3 = sp.Matrix([b0 * h**2 / 2, b0 * h, 0])
C3 = sp.Matrix([[1, 0, 0]])
I3 = sp.eye(3)
N3 = (I3 - L3v * C3) * Gam3
K3 = sp.Matrix([[KP2, KD2, 1]]) / b0
Acl3 = sp.simplify((I3 - L3v * C3) * Phi3 - N3 * K3)
assert sp.simplify(Acl3[0, 2]) == 0 and sp.simplify(Acl3[1, 2]) == 0 and sp.simplify(Acl3[2, 2] - 1) == 0
Af = Acl3[:2, :2]
c1, c2, kap = sp.symbols("c1 c2 kappa")
cv = sp.Matrix([c1, c2])
eqs = list(Acl3[2, :2] + cv.T * (Af - sp.eye(2)) - kap * Af[0, :]) + [L3v[2] + (cv.T * L3v[:2, 0])[0] - kap * L3v[0]]
sol = sp.solve(eqs, [c1, c2, kap], dict=True)[0]
dc = sp.factor(sp.simplify(((sp.eye(2) - Af).inv() * L3v[:2, 0])[0]))
kp2 = sp.factor(sp.simplify((KP2 - sol[c1]) * dc / b0))
kd2 = sp.factor(sp.simplify((KD2 - sol[c2]) * dc / b0))
ki2 = sp.factor(sp.simplify(sol[kap] * dc / (b0 * h)))
print("order 2: c1 =", sp.factor(sol[c1]))
print("order 2: c2 =", sp.factor(sol[c2]))
print("order 2: kappa =", sp.factor(sol[kap]))
print("order 2: dc =", dc)
print("order 2: kp =", kp2)
print("order 2: kd =", kd2)
print("order 2: ki =", ki2)
# Check Cy(z) of the ADRC against the PID form at random numbers (exact rationals).
vals = {h: sp.Rational(1, 250), b0: sp.Rational(3, 2), wc: sp.Rational(6, 5), beta: sp.Rational(19, 20)}
Afv = Af.subs(vals)
bfv = (L3v[:2, 0] / dc).subs(vals)
for zz in [sp.Rational(3, 2), sp.Rational(-7, 3), 2 + sp.I]:
    xf = (sp.eye(2) - Afv / zz).inv() * bfv  # [yf, yf'] per unit y
    cy_pid = -(kp2.subs(vals) * xf[0] + kd2.subs(vals) * xf[1]) - ki2.subs(vals) * vals[h] * zz / (zz - 1) * xf[0]
    cy_adrc = (-K3 * zz * (zz * I3 - Acl3).inv() * L3v)[0].subs(vals)
    assert sp.simplify(cy_pid - cy_adrc) == 0, "order-2 Cy"
# The filter has one numerator zero: yf/y = (n0 + n1 z^-1) / (1 + a1 z^-1 + a2 z^-2).
zi = sp.symbols("zi")
F = sp.factor(sp.simplify(((sp.eye(2) - Af * zi).inv() * L3v[:2, 0])[0] / dc))
num, den = sp.fraction(sp.together(F))
print("order 2: filter numerator degree in z^-1:", sp.degree(sp.expand(num), zi), " denominator degree:", sp.degree(sp.expand(den), zi))
print("checked: order 2 Cy(z) and filter structure")
