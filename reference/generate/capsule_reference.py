#!/usr/bin/env python3
"""Reference support points, principal curvatures and mass properties of capsules
(spherocylinders: the points within r of the body-z segment from (0,0,-h) to (0,0,h)).

Independent routes (no closed form of the kernel is typed in):
- support point for a direction d (d_z != 0): the maximiser of d.X over the parametrised
  cap X(theta, phi) = (r cos(phi) cos(theta), r cos(phi) sin(theta), s h + r sin(phi)),
  s = +-1, found by mpmath.findroot on the numerical gradient (mpmath.diff) of d.X, started
  from the best point of a coarse grid over both caps and the flank;
- principal curvatures at surface points: the first and second fundamental forms of the
  parametrisations (flank X(theta, z) = (r cos(theta), r sin(theta), z), caps as above),
  differentiated numerically by mpmath.diff, and the shape operator diagonalised;
- volume and moments of inertia per unit density: mpmath.quad over z of the circular
  cross-sections of radius a(z).
Working precision 50 digits; values written to 30.

Output: reference/vectors/capsule.csv, one row per case, `kind` = support | curvature | mass:
kind,h,r,x,y,z,out1,...,out6 with
- support: (x,y,z) = d (exact doubles), outputs p_x,p_y,p_z;
- curvature: (x,y,z) = surface point (doubles, on the surface to < 1e-16 r), outputs
  rho1, rho2, d1x, d1y, d1z (d1 = unit rho1 direction, sign: largest-magnitude component
  positive; zeros where umbilic);
- mass: outputs volume, Ixx, Izz (per unit density).
Run: python3 reference/generate/capsule_reference.py (a few seconds). Seeded
(random.Random(20261219)).
"""
import random
from pathlib import Path

import mpmath as mp

mp.mp.dps = 50
OUT = Path(__file__).resolve().parents[1] / "vectors" / "capsule.csv"
rng = random.Random(20261219)
SHAPES = [(1.0, 0.5), (0.3, 1.0), (2.5, 0.2), (1e-3, 2e-4), (0.05, 1.0)]


def cap(h, r, s, th, ph):
    return [r * mp.cos(ph) * mp.cos(th), r * mp.cos(ph) * mp.sin(th), s * h + r * mp.sin(ph)]


def flank(h, r, th, z):
    return [r * mp.cos(th), r * mp.sin(th), z]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def support(h, r, d):
    h, r = mp.mpf(h), mp.mpf(r)
    d = [mp.mpf(x) for x in d]
    if d[0] == 0 and d[1] == 0:  # the pole (theta undefined there)
        return [mp.mpf(0), mp.mpf(0), mp.sign(d[2]) * (h + r)]
    best = None
    for s in (1, -1):
        for i in range(24):
            for j in range(1, 12):
                th, ph = 2 * mp.pi * i / 24, s * mp.pi / 2 * j / 12
                v = dot(d, cap(h, r, s, th, ph))
                if best is None or v > best[0]:
                    best = (v, s, th, ph)
    _, s, th0, ph0 = best
    f = lambda th, ph: dot(d, cap(h, r, s, th, ph))
    g = lambda th, ph: [mp.diff(lambda t: f(t, ph), th), mp.diff(lambda p: f(th, p), ph)]
    th, ph = mp.findroot(g, (th0, ph0))
    p = cap(h, r, s, th, ph)
    # The maximum over the flank lies on its rim (d_z != 0), a cap point: check it is not larger.
    for i in range(360):
        t = 2 * mp.pi * i / 360
        assert dot(d, flank(h, r, t, s * h)) <= dot(d, p) + mp.mpf(10) ** -40
    return p


def principal(X, u, v):
    Xu = [mp.diff(lambda a: X(a, v)[k], u) for k in range(3)]
    Xv = [mp.diff(lambda b: X(u, b)[k], v) for k in range(3)]
    Xuu = [mp.diff(lambda a: X(a, v)[k], u, 2) for k in range(3)]
    Xvv = [mp.diff(lambda b: X(u, b)[k], v, 2) for k in range(3)]
    Xuv = [mp.diff(lambda a, b: X(a, b)[k], (u, v), (1, 1)) for k in range(3)]
    n = cross(Xu, Xv)
    nn = mp.sqrt(dot(n, n))
    n = [x / nn for x in n]
    p = X(u, v)
    if dot(n, p) < 0:
        n = [-x for x in n]
    E, F, G = dot(Xu, Xu), dot(Xu, Xv), dot(Xv, Xv)
    L, M, N = -dot(Xuu, n), -dot(Xuv, n), -dot(Xvv, n)  # convex: positive curvature
    I = mp.matrix([[E, F], [F, G]])
    II = mp.matrix([[L, M], [M, N]])
    W = mp.inverse(I) * II
    a, b, c, e = W[0, 0], W[0, 1], W[1, 0], W[1, 1]
    m, q = (a + e) / 2, mp.sqrt(((a - e) / 2) ** 2 + b * c)
    k1, k2 = m + q, m - q
    # Eigenvector of k1: (b, k1 - a) or (k1 - e, c), whichever is larger.
    w = [b, k1 - a] if abs(b) + abs(k1 - a) >= abs(k1 - e) + abs(c) else [k1 - e, c]
    if abs(w[0]) + abs(w[1]) == 0:
        return p, k1, k2, [mp.mpf(0)] * 3
    d1 = [Xu[c] * w[0] + Xv[c] * w[1] for c in range(3)]
    dn = mp.sqrt(dot(d1, d1))
    d1 = [x / dn for x in d1]
    big = max(range(3), key=lambda c: abs(d1[c]))
    if d1[big] < 0:
        d1 = [-x for x in d1]
    return p, k1, k2, d1


def mass(h, r):
    h, r = mp.mpf(h), mp.mpf(r)
    a2 = lambda z: r * r if abs(z) <= h else r * r - (abs(z) - h) ** 2
    pts = [-h - r, -h, h, h + r]
    vol = mp.quad(lambda z: mp.pi * a2(z), pts)
    izz = mp.quad(lambda z: mp.pi * a2(z) ** 2 / 2, pts)
    ixx = mp.quad(lambda z: mp.pi * a2(z) ** 2 / 4 + mp.pi * a2(z) * z * z, pts)
    return vol, ixx, izz


def s30(x):
    return mp.nstr(x, 30, min_fixed=-1, max_fixed=-1) if x != 0 else "0"


rows = []
for h, r in SHAPES:
    for _ in range(12):
        while True:
            d = [rng.uniform(-1, 1) for _ in range(3)]
            if abs(d[2]) > 1e-3 and sum(x * x for x in d) > 1e-2:
                break
        p = support(h, r, d)
        rows.append(["support", repr(h), repr(r)] + [repr(x) for x in d] + [s30(x) for x in p])
    for d in ([0.0, 0.0, 1.0], [0.3, -0.2, -1.0], [1.0, 2.0, 1e-2]):
        p = support(h, r, d)
        rows.append(["support", repr(h), repr(r)] + [repr(x) for x in d] + [s30(x) for x in p])
    hm, rm = mp.mpf(h), mp.mpf(r)
    for _ in range(8):
        th, z = rng.uniform(-3.1, 3.1), rng.uniform(-0.95, 0.95) * h
        p, k1, k2, d1 = principal(lambda a, b: flank(hm, rm, a, b), mp.mpf(th), mp.mpf(z))
        pd = [float(x) for x in p]
        rows.append(["curvature", repr(h), repr(r)] + [repr(x) for x in pd] + [s30(k1), s30(k2)] + [s30(x) for x in d1])
    for _ in range(8):
        s = rng.choice((1, -1))
        th, ph = rng.uniform(-3.1, 3.1), s * rng.uniform(0.05, 1.5)
        p, k1, k2, d1 = principal(lambda a, b: cap(hm, rm, s, a, b), mp.mpf(th), mp.mpf(ph))
        assert abs(k1 - k2) < mp.mpf(10) ** -30 * k1
        pd = [float(x) for x in p]
        rows.append(["curvature", repr(h), repr(r)] + [repr(x) for x in pd] + [s30(k1), s30(k2), "0", "0", "0"])
    vol, ixx, izz = mass(h, r)
    rows.append(["mass", repr(h), repr(r), "0", "0", "0", s30(vol), s30(ixx), s30(izz)])

width = max(len(x) for x in rows)
with open(OUT, "w") as f:
    f.write("# Capsule support points, principal curvatures and mass properties; generated by\n")
    f.write("# reference/generate/capsule_reference.py (mpmath, 50-digit working precision; values to 30 digits).\n")
    f.write("kind,h,r,x,y,z,out1,out2,out3,out4,out5\n")
    for row in rows:
        row = row + [""] * (11 - len(row))
        f.write(",".join(row) + "\n")
print(f"{len(rows)} rows -> {OUT}")
