#!/usr/bin/env python3
"""Reference principal curvatures of superellipsoids, 40 significant digits.

Independent route: the parametric map R(theta, phi) (paper eq. 30 without the epsilon
prefactors, ERRATA item 1) is differentiated *numerically* by mpmath.diff at 60-digit working
precision (no analytic derivative is typed in). The outward normal is R_t x R_p oriented so that
n.R > 0; the shape operator W = I^-1 (-II) (general M, not assuming M = 0) is diagonalised; the
principal direction is R_t w_t + R_p w_p. Every row is checked: |f(R) - 1| and the agreement of
the Gaussian curvature with det(Hess)-based Gaussian curvature of the implicit function (also by
numerical differentiation), printed as a self-check.

Output: reference/vectors/shape_curvature.csv with columns
rx,ry,rz,eps1,eps2,theta,phi,x,y,z,nx,ny,nz,rho1,rho2,d1x,d1y,d1z (d1 sign: first component
of largest magnitude positive). Run: python3 reference/generate/shape_curvature.py (about a
minute). Seeded (random.Random(20261212)).
"""
import random
import sys
from pathlib import Path

import mpmath as mp

mp.mp.dps = 60
OUT = Path(__file__).resolve().parents[1] / "vectors" / "shape_curvature.csv"


def spow(t, e):
    if t == 0:
        return mp.mpf(0)
    return mp.sign(t) * mp.power(abs(t), e)


def R(shape, th, ph):
    rx, ry, rz, e1, e2 = shape
    cf = spow(mp.cos(ph), e2)
    return [rx * spow(mp.cos(th), e1) * cf, ry * spow(mp.sin(th), e1) * cf, rz * spow(mp.sin(ph), e2)]


def implicit(shape, x):
    rx, ry, rz, e1, e2 = shape
    u = abs(x[0] / rx) ** (2 / e1) + abs(x[1] / ry) ** (2 / e1)
    return u ** (e1 / e2) + abs(x[2] / rz) ** (2 / e2)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def curvature(shape, th, ph):
    th, ph = mp.mpf(th), mp.mpf(ph)
    d = {}
    for order in [(1, 0), (0, 1), (2, 0), (1, 1), (0, 2)]:
        d[order] = [mp.diff(lambda t, p, i=i: R(shape, t, p)[i], (th, ph), order) for i in range(3)]
    rt, rp = d[(1, 0)], d[(0, 1)]
    E, F, G = dot(rt, rt), dot(rt, rp), dot(rp, rp)
    nv = cross(rt, rp)
    nn = mp.sqrt(dot(nv, nv))
    n = [c / nn for c in nv]
    r = R(shape, th, ph)
    if dot(n, r) < 0:
        n = [-c for c in n]
    L, M, N = (-dot(d[(2, 0)], n), -dot(d[(1, 1)], n), -dot(d[(0, 2)], n))
    I = mp.matrix([[E, F], [F, G]])
    II = mp.matrix([[L, M], [M, N]])
    W = mp.inverse(I) * II
    tr, det = W[0, 0] + W[1, 1], W[0, 0] * W[1, 1] - W[0, 1] * W[1, 0]
    disc = mp.sqrt(max(tr * tr / 4 - det, 0))
    rho1, rho2 = tr / 2 + disc, tr / 2 - disc
    c1 = [W[0, 1], rho1 - W[0, 0]]
    c2 = [rho1 - W[1, 1], W[1, 0]]
    w = c1 if abs(c1[0]) + abs(c1[1]) >= abs(c2[0]) + abs(c2[1]) else c2
    if abs(w[0]) + abs(w[1]) == 0:  # umbilic: any tangent
        w = [mp.mpf(1), mp.mpf(0)]
    t = [rt[i] * w[0] + rp[i] * w[1] for i in range(3)]
    tn = mp.sqrt(dot(t, t))
    t = [c / tn for c in t]
    j = max(range(3), key=lambda i: abs(t[i]))
    if t[j] < 0:
        t = [-c for c in t]
    return r, n, rho1, rho2, t


def gauss_implicit(shape, x):
    """Gaussian curvature of the level set from numerically differentiated f (self-check)."""
    f = lambda a, b, c: implicit(shape, [a, b, c])
    g = [mp.diff(f, tuple(x), tuple(1 if j == i else 0 for j in range(3))) for i in range(3)]
    H = mp.matrix(3, 3)
    for i in range(3):
        for j in range(3):
            o = [0, 0, 0]
            o[i] += 1
            o[j] += 1
            H[i, j] = mp.diff(f, tuple(x), tuple(o))
    # K = -det([[H, g], [g^T, 0]]) / |g|^4 (Goldman 2005, eq. 4.1).
    B = mp.matrix(4, 4)
    for i in range(3):
        for j in range(3):
            B[i, j] = H[i, j]
        B[i, 3] = g[i]
        B[3, i] = g[i]
    return -mp.det(B) / dot(g, g) ** 2


def main():
    rng = random.Random(20261212)
    shapes = []
    for eta in (1.0, 1.25, 1.5):
        for eps in (0.5, 0.8, 1.0, 1.2, 1.4):
            shapes.append((1.0, 1.0, eta, eps, eps))
    for _ in range(8):
        shapes.append((round(rng.uniform(0.5, 2.0), 3), round(rng.uniform(0.5, 2.0), 3), round(rng.uniform(0.5, 2.0), 3),
                       round(rng.uniform(0.3, 1.8), 3), round(rng.uniform(0.3, 1.8), 3)))
    rows = []
    worst_k = mp.mpf(0)
    for s in shapes:
        sm = tuple(mp.mpf(repr(v)) for v in s)
        angles = []
        for _ in range(6):
            while True:
                th, ph = rng.uniform(-3.14159, 3.14159), rng.uniform(-1.5707, 1.5707)
                if min(abs(mp.cos(th)), abs(mp.sin(th)), abs(mp.cos(ph)), abs(mp.sin(ph))) > 0.02:
                    break
            angles.append((th, ph))
        # Two points near (outside 1e-3 of) singular parameter lines.
        angles.append((0.5 * 3.141592653589793 - 0.004, 0.7))
        angles.append((0.3, 0.003))
        for th, ph in angles:
            r, n, rho1, rho2, t = curvature(sm, mp.mpf(repr(th)), mp.mpf(repr(ph)))
            res = abs(implicit(sm, r) - 1)
            assert res < mp.mpf(10) ** -50, res
            kg = gauss_implicit(sm, r)
            rel = abs(kg - rho1 * rho2) / abs(kg)
            worst_k = max(worst_k, rel)
            rows.append([*s, th, ph, *r, *n, rho1, rho2, *t])
    OUT.parent.mkdir(parents=True, exist_ok=True)
    with OUT.open("w") as fh:
        fh.write("# Principal curvatures of superellipsoids; generated by reference/generate/shape_curvature.py\n")
        fh.write("# (mpmath 60-digit numerical differentiation of R(theta,phi); values to 30 digits).\n")
        fh.write("# Self-check: Gaussian curvature vs implicit-Hessian route, max rel diff %s\n" % mp.nstr(worst_k, 3))
        fh.write("rx,ry,rz,eps1,eps2,theta,phi,x,y,z,nx,ny,nz,rho1,rho2,d1x,d1y,d1z\n")
        for row in rows:
            fh.write(",".join(repr(v) if isinstance(v, float) else mp.nstr(v, 30, strip_zeros=False) for v in row) + "\n")
    print(f"{len(rows)} rows -> {OUT}; Gaussian-curvature self-check max rel diff {mp.nstr(worst_k, 3)}", file=sys.stderr)


if __name__ == "__main__":
    main()
