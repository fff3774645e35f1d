#!/usr/bin/env python3
"""Reference contacts and their whole Hertz-Mindlin chain for ellipsoid and superellipsoid
pairs of the paper's shape range (aspect ratio eta 1-1.5, blockiness eps 0.5-1.4) at DEM
grain size (r ~ 0.35 mm) and DEM overlaps (delta/r 3e-4 - 1e-2): ellipsoids, near-spherical
bodies with near-circular contacts (beta - 1 from ~5e-17 to 4e-2, both branches of the
kernels' ellipse ratio), blocky and pointed superellipsoids, a sphere against each kind.
Complements contact_reference.csv / contact_chain.csv (bodies of size 1 m, eps 0.3-1.9,
eta 1-3), which have no near-circular contact and no ellipsoid with three distinct axes.

Run once from the repository root:
    python3 reference/generate/curved_chain_reference.py
Writes reference/vectors/curved_chain.csv (about half a minute; needs numpy for the imported
polish module).

Route, independent of the kernels (no support-map solver, no curvature routine of theirs):
 1. Construction (40 digits). Body i: a seeded random pose and a random body-frame outward
    normal m_i; its surface point x_i by the inverse Gauss map of
    f = sum |x_k/r_k|^p, p = 2/eps (e1 = e2): x_k = r_k sign(m_k) (lam |m_k| r_k)^(1/(p-1)),
    lam fixed by f = 1. World normal n = R_i m_i. Body j: a random orientation (or, for the
    crossed cases, R_j = Rot(n, psi) Rot(d_i, pi) R_i, which puts j's rhoI direction at psi
    from i's), its point x_j with outward normal -n by the same map, and its centre such that
    p_j = p_i - delta n: the two points then satisfy the common-normal conditions with overlap
    delta exactly.
 2. The centres and quaternions are rounded to doubles (what the kernels get), and the
    contact of the rounded bodies is polished at 40 digits on the implicit common-normal
    equations (contact_reference.polish, from the construction as the guess; residual
    < 1e-25 asserted). The overlap of a convex pair at a small overlap has one such
    stationary point near the construction, the global minimum of the support overlap.
 3. Principal curvatures, rhoI direction and normal of each body at its polished point from
    the closed-form gradient and Hessian of f (contact_chain_reference.curvature), omega
    between the rhoI directions as lines (0 when a body is umbilic, rhoI - rhoII <= 1e-10
    rhoI, the kernels' convention), beta = A/B of the summed tensors.
 4. alpha, Fn, kn, ks at delta for quartz (G = 29 GPa, nu = 0.31) by hm_reference.hm_case
    (Boussinesq and Cerruti quadrature on the contact ellipse, alpha from eq. 18 by findroot,
    34 digits).
 A point is redrawn when a curvature lies outside [2 x 0.01/r_max, 100/r_min / 2] (the
 kernels' curvature floor and ceiling then act, which the reference does not model).
"""
import csv, math, os, random, sys

import mpmath as mp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import contact_reference as cr  # noqa: E402  (polish, quaternion matrix)
import contact_chain_reference as cc  # noqa: E402  (curvature at a point)
import hm_reference as hr  # noqa: E402  (stiffness by quadrature)

mp.mp.dps = 40
OUT = os.path.join(HERE, '..', 'vectors', 'curved_chain.csv')
G, NU = 29e9, 0.31
R0 = 0.35e-3
RNG = random.Random(20180602)
OVERLAPS = [3e-4, 1e-3, 3e-3, 1e-2]
FLOOR, CEILING = 0.01, 100.0
# every configuration of CASES twice: new poses, points and overlap
REPEATS = 2

# label, shape i (rx, ry, rz, eps) in units of R0, shape j, crossing angle psi (None: random j)
CASES = [
    ('ellipsoids, three axes, eta 1.5', (1.0, 1.25, 1.5, 1.0), (1.1, 1.3, 1.6, 1.0), None),
    ('ellipsoid (eta 1.5) and sphere', (1.0, 1.2, 1.5, 1.0), (0.9, 0.9, 0.9, 1.0), None),
    ('prolate and oblate spheroids', (1.0, 1.0, 1.5, 1.0), (1.2, 1.2, 0.85, 1.0), None),
    ('near-spherical ellipsoids, beta - 1 < 1e-3', (1.0, 1.0004, 0.9997, 1.0), (1.0003, 1.0, 1.0002, 1.0), None),
    ('near-spherical ellipsoids, beta - 1 ~ 1e-2', (1.0, 1.0, 1.02, 1.0), (1.0, 1.015, 1.0, 1.0), None),
    ('crossed identical spheroids, omega = pi/2 - 1e-3', (1.0, 1.0, 1.5, 1.0), (1.0, 1.0, 1.5, 1.0), math.pi / 2 - 1e-3),
    ('crossed identical ellipsoids, omega = pi/2 (beta = 1 to rounding)', (1.0, 1.2, 1.4, 1.0), (1.0, 1.2, 1.4, 1.0), math.pi / 2),
    ('near-spherical superellipsoids, eps 0.98 and 1.02', (1.0, 1.0, 1.0, 0.98), (1.0, 1.0, 1.0, 1.02), None),
    ('blocky, eps 0.5, eta 1', (1.0, 1.0, 1.0, 0.5), (1.0, 1.0, 1.0, 0.5), None),
    ('blocky, eps 0.5 eta 1.5 and eps 0.8 eta 1.2', (1.0, 1.0, 1.5, 0.5), (1.0, 1.0, 1.2, 0.8), None),
    ('blocky eps 0.6 eta 1.3 and pointed eps 1.4 eta 1.5', (1.0, 1.0, 1.3, 0.6), (0.9, 0.9, 1.35, 1.4), None),
    ('pointed, eps 1.4 eta 1 and eps 1.2 eta 1.5', (1.0, 1.0, 1.0, 1.4), (1.0, 1.0, 1.5, 1.2), None),
    ('blocky eps 0.7, three axes, and sphere', (1.0, 1.2, 1.45, 0.7), (1.1, 1.1, 1.1, 1.0), None),
    ('eps 0.8 eta 1.1 and eps 0.5 eta 1', (1.0, 1.0, 1.1, 0.8), (1.05, 1.05, 1.05, 0.5), None),
    ('eps 1.2 eta 1.3 and eps 0.9 eta 1.4', (1.0, 1.0, 1.3, 1.2), (0.95, 0.95, 1.33, 0.9), None),
    ('crossed blocky, eps 0.6 eta 1.4, omega = pi/2 - 0.3', (1.0, 1.0, 1.4, 0.6), (1.0, 1.0, 1.4, 0.6), math.pi / 2 - 0.3),
]


def shape_tuple(s):
    """(rx, ry, rz, e1, e2) in metres, as doubles."""
    return (s[0] * R0, s[1] * R0, s[2] * R0, s[3], s[3])


def inverse_gauss(shape, m):
    """Body-frame surface point with outward normal along m (e1 = e2 = eps)."""
    rx, ry, rz, e, _ = [mp.mpf(v) for v in shape]
    p = 2 / e
    q = p / (p - 1)
    r = (rx, ry, rz)
    lam = (1 / sum((abs(m[k]) * r[k]) ** q for k in range(3))) ** ((p - 1) / p)
    return mp.matrix([r[k] * mp.sign(m[k]) * (lam * abs(m[k]) * r[k]) ** (1 / (p - 1)) for k in range(3)])


def random_unit():
    v = mp.matrix([mp.mpf(RNG.gauss(0, 1)) for _ in range(3)])
    return v / mp.norm(v)


def random_quat():
    q = [RNG.gauss(0, 1) for _ in range(4)]
    s = math.sqrt(sum(v * v for v in q))
    q = [v / s for v in q]
    return q if q[0] >= 0 else [-v for v in q]


def axis_angle(u, a):
    u = u / mp.norm(u)
    c, s = mp.cos(a), mp.sin(a)
    x, y, z = u[0], u[1], u[2]
    return mp.matrix([
        [c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
        [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
        [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)],
    ])


def mat_to_quat(R):
    """Unit quaternion (w >= 0) of a rotation matrix, rounded to doubles and renormalised."""
    t = R[0, 0] + R[1, 1] + R[2, 2]
    cands = [(1 + t, 'w'), (1 + R[0, 0] - R[1, 1] - R[2, 2], 'x'), (1 - R[0, 0] + R[1, 1] - R[2, 2], 'y'), (1 - R[0, 0] - R[1, 1] + R[2, 2], 'z')]
    v, k = max(cands, key=lambda c: c[0])
    s = 2 * mp.sqrt(v)
    if k == 'w':
        q = [s / 4, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif k == 'x':
        q = [(R[2, 1] - R[1, 2]) / s, s / 4, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif k == 'y':
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, s / 4, (R[1, 2] + R[2, 1]) / s]
    else:
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, s / 4]
    if q[0] < 0:
        q = [-v for v in q]
    q = [float(v) for v in q]
    n = math.sqrt(sum(v * v for v in q))
    return [v / n for v in q]


def in_limits(shape, k1, k2):
    rmax, rmin = max(shape[:3]), min(shape[:3])
    return k2 >= 2 * FLOOR / rmax and k1 <= CEILING / rmin / 2


def build(label, s_i, s_j, psi, delta):
    si, sj = shape_tuple(s_i), shape_tuple(s_j)
    for _attempt in range(50):
        qi = random_quat()
        Ri = cr.mquat_to_mat(qi)
        ci = [RNG.uniform(-2, 2) * R0 for _ in range(3)]
        mi = random_unit()
        xi = inverse_gauss(si, mi)
        k1i, k2i, di_b, _ = cc.curvature(si, [xi[0], xi[1], xi[2]])
        if not in_limits(si, k1i, k2i):
            continue
        n = Ri * mi
        if psi is None:
            qj = random_quat()
            Rj = cr.mquat_to_mat(qj)
        else:
            Rj = axis_angle(n, mp.mpf(psi)) * axis_angle(Ri * di_b, mp.pi) * Ri
            qj = mat_to_quat(Rj)
            Rj = cr.mquat_to_mat(qj)
        mj = Rj.T * (-n)
        xj = inverse_gauss(sj, mj / mp.norm(mj))
        k1j, k2j, _, _ = cc.curvature(sj, [xj[0], xj[1], xj[2]])
        if not in_limits(sj, k1j, k2j):
            continue
        Ci = mp.matrix([mp.mpf(v) for v in ci])
        pi = Ci + Ri * xi
        cj = [float(v) for v in (pi - n * delta - Rj * xj)]
        # guess for the polish of the rounded bodies: the construction
        _, gi = cr.m_grad(si, xi)
        _, gj = cr.m_grad(sj, xj)
        ngi, ngj = mp.norm(Ri * gi), mp.norm(Rj * gj)
        guess = [xi[0], xi[1], xi[2], xj[0], xj[1], xj[2], ngi / ngj, delta / ngi]
        d, nn, Pi, Pj, res, mu = cr.polish(si, ci, qi, sj, cj, qj, guess)
        assert res < mp.mpf(10) ** -25 and mu > 0 and d > 0, (label, res, mu, d)
        assert abs(d / delta - 1) < mp.mpf('1e-6'), (label, d, delta)
        return si, ci, qi, sj, cj, qj, d, nn, Pi, Pj
    raise RuntimeError('no admissible point for ' + label)


def chain(si, ci, qi, sj, cj, qj, d, nn, Pi, Pj):
    res = {}
    for side, shape, c, q, p in (('i', si, ci, qi, Pi), ('j', sj, cj, qj, Pj)):
        R = cr.mquat_to_mat(q)
        C = mp.matrix([mp.mpf(v) for v in c])
        xb = mp.lu_solve(R, mp.matrix(p) - C)
        k1, k2, dd, nb = cc.curvature(shape, [xb[0], xb[1], xb[2]])
        nw = R * nb
        res[side] = (k1, k2, R * dd, nw / mp.norm(nw))
    n = mp.matrix(nn)
    (k1i, k2i, di, ni), (k1j, k2j, dj, nj) = res['i'], res['j']
    assert mp.norm(ni - n) < mp.mpf('1e-25') and mp.norm(nj + n) < mp.mpf('1e-25')
    umbilic = (k1i - k2i) <= mp.mpf('1e-10') * k1i or (k1j - k2j) <= mp.mpf('1e-10') * k1j
    if umbilic:
        om = mp.mpf(0)
    else:
        cr_ = mp.matrix([di[1] * dj[2] - di[2] * dj[1], di[2] * dj[0] - di[0] * dj[2], di[0] * dj[1] - di[1] * dj[0]])
        om = mp.atan2(abs((cr_.T * n)[0]), abs((di.T * dj)[0]))
    mp.mp.dps = hr.DPS
    hm = hr.hm_case(k1i, k2i, k1j, k2j, om, d, G, NU, G, NU, {'eq18': mp.mpf(0), 'sym': mp.mpf(0)})
    mp.mp.dps = 40
    return k1i, k2i, k1j, k2j, om, hm


def main():
    rows = []
    for k in range(REPEATS * len(CASES)):
        label, s_i, s_j, psi = CASES[k % len(CASES)]
        delta = mp.mpf(OVERLAPS[(k + k // len(CASES)) % len(OVERLAPS)]) * R0
        si, ci, qi, sj, cj, qj, d, nn, Pi, Pj = build(label, s_i, s_j, psi, delta)
        k1i, k2i, k1j, k2j, om, hm = chain(si, ci, qi, sj, cj, qj, d, nn, Pi, Pj)
        beta = hm['A'] / hm['B']
        rows.append((k, label, si, ci, qi, sj, cj, qj, d, nn, Pi, Pj, k1i, k2i, k1j, k2j, om, beta, hm))
        print('case', k, label, 'beta - 1 =', mp.nstr(beta - 1, 4), 'omega', mp.nstr(om, 6), file=sys.stderr, flush=True)
    f17 = lambda v: repr(float(v))
    g = lambda v: mp.nstr(v, 22, min_fixed=-5, max_fixed=5) if v != 0 else '0'
    with open(OUT, 'w') as fh:
        fh.write('# Reference contacts of ellipsoid and superellipsoid pairs (paper range eta 1-1.5, eps 0.5-1.4; r ~ 0.35 mm)\n')
        fh.write('# and their Hertz-Mindlin chain: contact (delta, normal i->j, surface points), principal curvatures (1/m),\n')
        fh.write('# omega (rad), beta = A/B, alpha, Fn (N), kn, ks (N/m) for quartz (G = 29 GPa, nu = 0.31) at delta.\n')
        fh.write('# Generated by reference/generate/curved_chain_reference.py (mpmath %s; contact and curvatures at 40 digits,\n' % mp.__version__)
        fh.write('# stiffness by hm_reference.hm_case at %d digits); shapes, centres and quaternions are the doubles given.\n' % hr.DPS)
        cols = ['case', 'label']
        for s in ('i', 'j'):
            cols += [f'{c}_{s}' for c in ('rx', 'ry', 'rz', 'eps1', 'eps2', 'x', 'y', 'z', 'qw', 'qx', 'qy', 'qz')]
        cols += ['delta', 'nx', 'ny', 'nz', 'pix', 'piy', 'piz', 'pjx', 'pjy', 'pjz', 'rho1_i', 'rho2_i', 'rho1_j', 'rho2_j', 'omega', 'beta_minus_1', 'alpha', 'Fn', 'kn', 'ks']
        fh.write(','.join(cols) + '\n')
        for (k, label, si, ci, qi, sj, cj, qj, d, nn, Pi, Pj, k1i, k2i, k1j, k2j, om, beta, hm) in rows:
            row = [str(k), label.replace(',', ';')]
            for (s, c, q) in ((si, ci, qi), (sj, cj, qj)):
                row += [f17(v) for v in s] + [f17(v) for v in c] + [f17(v) for v in q]
            row += [g(d)] + [g(v) for v in nn] + [g(v) for v in Pi] + [g(v) for v in Pj]
            row += [g(v) for v in (k1i, k2i, k1j, k2j, om, beta - 1, hm['alpha'], hm['Fn'], hm['kn'], hm['ks'])]
            fh.write(','.join(row) + '\n')
    print('wrote', len(rows), 'rows to', OUT, file=sys.stderr)


if __name__ == '__main__':
    main()
