#!/usr/bin/env python3
"""Reference contacts between superellipsoids (and spheres), by a route independent of the
kernels' support-map Newton solver.

Route:
 1. Brute force (numpy, float64): each body's surface is sampled densely on a parametric
    (theta, phi) grid; the support function h(n) is the maximum of n.x over the samples; the
    overlap g(n) = h_i(n) + h_j(-n) is minimised over a Fibonacci sphere of directions and then
    over finer local direction grids. This gives delta, n, and the two deepest points to ~1e-4.
 2. Polishing (mpmath, 40 digits): the common-normal conditions written on the *implicit*
    surfaces, 8 equations in 8 unknowns (body-frame points x_i, x_j and scalars mu, nu):
        f_i(x_i) = 1, f_j(x_j) = 1,
        R_i grad f_i(x_i) + mu R_j grad f_j(x_j) = 0        (opposite normals, mu > 0)
        (c_i + R_i x_i) - (c_j + R_j x_j) - nu R_i grad f_i(x_i) = 0   (common normal)
    solved by mpmath.findroot (multidimensional Newton) from the brute-force guess; then
    delta = nu |R_i grad f_i|, n = R_i grad f_i / |R_i grad f_i|. The case is kept only if
    the residual is < 1e-25 and delta agrees with the brute force to its grid accuracy
    (which also rules out a non-global stationary point).

Implicit function (paper eq. 5 with ERRATA 2):
    f(x) = (|x/rx|^(2/e1) + |y/ry|^(2/e1))^(e1/e2) + |z/rz|^(2/e2).

Run: python3 reference/generate/contact_reference.py > reference/vectors/contact_reference.csv
(seeded; about a few minutes).
"""
import math
import sys

import mpmath as mp
import numpy as np

mp.mp.dps = 40
RNG = np.random.default_rng(20180601)


def quat_to_mat(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def mquat_to_mat(q):
    w, x, y, z = [mp.mpf(v) for v in q]
    return mp.matrix([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def spow(t, e):
    return np.sign(t) * np.abs(t) ** e


def surface_samples(shape, nt, nphi):
    rx, ry, rz, e1, e2 = shape
    th = np.linspace(-math.pi, math.pi, nt, endpoint=False)
    # cluster phi samples near the poles a little less than uniform; uniform is fine here
    ph = np.linspace(-math.pi / 2, math.pi / 2, nphi)
    T, P = np.meshgrid(th, ph)
    cf = spow(np.cos(P), e2)
    x = rx * spow(np.cos(T), e1) * cf
    y = ry * spow(np.sin(T), e1) * cf
    z = rz * spow(np.sin(P), e2)
    return np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)


def fibonacci(count):
    k = np.arange(count)
    z = 1 - (2 * k + 1) / count
    rho = np.sqrt(np.maximum(0, 1 - z * z))
    ga = math.pi * (3 - math.sqrt(5))
    return np.stack([rho * np.cos(ga * k), rho * np.sin(ga * k), z], axis=1)


def brute_force(si, ci, Ri, sj, cj, Rj):
    pi = surface_samples(si, 360, 181) @ Ri.T + ci
    pj = surface_samples(sj, 360, 181) @ Rj.T + cj

    def g_of(dirs):
        hi = dirs @ pi.T  # (nd, np)
        hj = -(dirs @ pj.T)
        ai = hi.argmax(axis=1)
        aj = hj.argmax(axis=1)
        g = hi[np.arange(len(dirs)), ai] + hj[np.arange(len(dirs)), aj]
        return g, ai, aj

    dirs = fibonacci(3000)
    best = None
    for chunk in np.array_split(dirs, 30):
        g, ai, aj = g_of(chunk)
        k = g.argmin()
        if best is None or g[k] < best[0]:
            best = (g[k], chunk[k])
    n = best[1]
    step = 0.06
    for _ in range(14):
        t1 = np.cross(n, [1, 0, 0] if abs(n[0]) < 0.9 else [0, 1, 0]); t1 /= np.linalg.norm(t1)
        t2 = np.cross(n, t1)
        a = np.linspace(-step, step, 9)
        A, B = np.meshgrid(a, a)
        cand = n + A.ravel()[:, None] * t1 + B.ravel()[:, None] * t2
        cand /= np.linalg.norm(cand, axis=1)[:, None]
        g, ai, aj = g_of(cand)
        k = g.argmin()
        n = cand[k]
        step *= 0.5
    g, ai, aj = g_of(n[None, :])
    return g[0], n, pi[ai[0]], pj[aj[0]]


def m_grad(shape, x):
    rx, ry, rz, e1, e2 = [mp.mpf(v) for v in shape]
    X, Y, Z = x[0] / rx, x[1] / ry, x[2] / rz
    p1, p2, e = 2 / e1, 2 / e2, e1 / e2
    u = abs(X) ** p1 + abs(Y) ** p1
    k = e * u ** (e - 1) * p1 if u > 0 else mp.mpf(0)
    sp = lambda t, a: mp.sign(t) * abs(t) ** a
    f = u ** e + abs(Z) ** p2
    g = mp.matrix([k * sp(X, p1 - 1) / rx, k * sp(Y, p1 - 1) / ry, p2 * sp(Z, p2 - 1) / rz])
    return f, g


def polish(si, ci, qi, sj, cj, qj, guess):
    Ri, Rj = mquat_to_mat(qi), mquat_to_mat(qj)
    Ci = mp.matrix([mp.mpf(v) for v in ci]); Cj = mp.matrix([mp.mpf(v) for v in cj])

    def F(*v):
        xi = mp.matrix(v[0:3]); xj = mp.matrix(v[3:6]); mu, nu = v[6], v[7]
        fi, gi = m_grad(si, xi)
        fj, gj = m_grad(sj, xj)
        Gi, Gj = Ri * gi, Rj * gj
        r1 = Gi + mu * Gj
        r2 = (Ci + Ri * xi) - (Cj + Rj * xj) - nu * Gi
        return [fi - 1, fj - 1, r1[0], r1[1], r1[2], r2[0], r2[1], r2[2]]

    sol = mp.findroot(F, guess, tol=mp.mpf(10) ** -34, maxsteps=60)
    res = max(abs(r) for r in F(*sol))
    xi = mp.matrix(sol[0:3]); xj = mp.matrix(sol[3:6])
    _, gi = m_grad(si, xi)
    Gi = Ri * gi
    ng = mp.sqrt(sum(Gi[k] ** 2 for k in range(3)))
    delta = sol[7] * ng
    n = [Gi[k] / ng for k in range(3)]
    Pi = Ci + Ri * xi; Pj = Cj + Rj * xj
    return delta, n, [Pi[k] for k in range(3)], [Pj[k] for k in range(3)], res, sol[6]


def random_quat():
    q = RNG.normal(size=4)
    q /= np.linalg.norm(q)
    return q if q[0] >= 0 else -q


def body_frame_guess(p, c, R):
    return R.T @ (p - c)


def main():
    cases = []
    eps_list = [1.0, 0.5, 1.4, 0.8, 1.2, 0.3, 1.9]
    for k in range(70):
        kind = k % 10
        e_i = eps_list[k % len(eps_list)] if k < 35 else float(RNG.uniform(0.3, 1.9))
        e_j = eps_list[(k * 3 + 1) % len(eps_list)] if k < 35 else float(RNG.uniform(0.3, 1.9))
        eta_i = float(RNG.uniform(1, 3)); eta_j = float(RNG.uniform(1, 3))
        r_i = 1.0; r_j = float(RNG.uniform(0.5, 1.5))
        si = (r_i, r_i, eta_i * r_i, e_i, e_i)
        sj = (r_j, r_j, eta_j * r_j, e_j, e_j)
        if kind == 7:  # general superellipsoid with distinct exponents and axes
            si = (1.0, float(RNG.uniform(0.6, 1.4)), float(RNG.uniform(0.6, 2.0)), e_i, float(RNG.uniform(0.4, 1.8)))
        if kind == 9:  # a sphere as body i
            si = (1.0, 1.0, 1.0, 1.0, 1.0)
        qi, qj = random_quat(), random_quat()
        Ri, Rj = quat_to_mat(qi), quat_to_mat(qj)
        u = RNG.normal(size=3); u /= np.linalg.norm(u)
        target = [1e-3, 1e-2, 3e-2, 0.1][k % 4] * min(si[0], sj[0])
        # place j so that its deepest point along -u sits at target depth below i's point
        # with normal u (approximately a common-normal configuration with overlap = target)
        ps_i = surface_samples(si, 400, 201) @ Ri.T
        ps_j = surface_samples(sj, 400, 201) @ Rj.T
        ci = np.array([float(RNG.uniform(-2, 2)) for _ in range(3)])
        cj = ci + ps_i[(ps_i @ u).argmax()] - ps_j[(-(ps_j @ u)).argmax()] - target * u
        g, n, pi, pj = brute_force(si, ci, Ri, sj, cj, Rj)
        if not g > 0:
            continue
        xi0 = body_frame_guess(pi, ci, Ri); xj0 = body_frame_guess(pj, cj, Rj)
        _, gi = m_grad(si, mp.matrix(list(xi0))); _, gj = m_grad(sj, mp.matrix(list(xj0)))
        ngi = float(mp.sqrt(sum(v ** 2 for v in gi))); ngj = float(mp.sqrt(sum(v ** 2 for v in gj)))
        guess = list(xi0) + list(xj0) + [ngi / ngj, g / ngi]
        try:
            delta, nn, Pi, Pj, res, mu = polish(si, ci, qi, sj, cj, qj, guess)
        except Exception as ex:  # noqa: BLE001
            print(f"# case {k}: polishing failed ({ex.__class__.__name__})", file=sys.stderr)
            continue
        agree = abs(float(delta) - g) <= 2e-3 * min(si[0], sj[0]) + 0.02 * g
        if not (res < mp.mpf(10) ** -25 and mu > 0 and delta > 0 and agree):
            print(f"# case {k}: rejected res={mp.nstr(res, 3)} mu={mp.nstr(mu, 3)} delta={mp.nstr(delta, 8)} brute={g:.6g}", file=sys.stderr)
            continue
        cases.append((k, si, ci, qi, sj, cj, qj, delta, nn, Pi, Pj, res, g))
        print(f"# case {k}: delta={mp.nstr(delta, 12)} brute={g:.6g} res={mp.nstr(res, 3)}", file=sys.stderr)

    f17 = lambda v: repr(float(v))
    cols = ["case"]
    for s in ("i", "j"):
        cols += [f"{c}_{s}" for c in ("rx", "ry", "rz", "eps1", "eps2", "x", "y", "z", "qw", "qx", "qy", "qz")]
    cols += ["delta_ref", "nx_ref", "ny_ref", "nz_ref", "pix_ref", "piy_ref", "piz_ref", "pjx_ref", "pjy_ref", "pjz_ref", "delta_brute", "residual"]
    print("# Reference contacts: brute-force support sampling + 40-digit implicit common-normal polish.")
    print("# Generated by reference/generate/contact_reference.py (seed 20180601); columns *_ref are")
    print("# rounded from 40-digit values; delta_brute is the float64 dense-sampling estimate.")
    print(",".join(cols))
    for (k, si, ci, qi, sj, cj, qj, delta, nn, Pi, Pj, res, g) in cases:
        row = [str(k)]
        for (s, c, q) in ((si, ci, qi), (sj, cj, qj)):
            row += [f17(v) for v in s] + [f17(v) for v in c] + [f17(v) for v in q]
        row += [mp.nstr(delta, 20)] + [mp.nstr(v, 20) for v in nn] + [mp.nstr(v, 20) for v in Pi] + [mp.nstr(v, 20) for v in Pj]
        row += [repr(float(g)), mp.nstr(res, 3)]
        print(",".join(row))


if __name__ == "__main__":
    main()
