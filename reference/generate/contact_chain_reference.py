#!/usr/bin/env python3
"""Reference vectors for the whole Hertz-Mindlin chain of a superellipsoid contact:
geometry -> curvatures at the contact points -> omega -> stiffness.

Run once from the repository root (after contact_reference.py):
    python3 reference/generate/contact_chain_reference.py
Reads reference/vectors/contact_reference.csv (contact points polished at 40 digits on the
implicit surfaces, written with 25) and writes reference/vectors/contact_chain.csv.

The double inputs (shapes, centres, quaternions) are taken as the exact binary values the
polish used (mpf(float(text)), not the decimal text); the *_ref columns as written (20 digits).
For each case, at 40 digits, independent of the kernels' routes:
 1. The body-frame contact point x = R^-1 (p - c) of each body (the reference point, not the
    kernel's; R from the quaternion as written, as in the polish).
 2. The gradient and Hessian of the implicit function f (paper eq. 5 with ERRATA 2) in closed
    form (every case has e1 = e2, where f = sum |x_k/r_k|^(2/e) is separable; mpmath.diff
    otherwise): n = grad f/|grad f|, and the shape operator on an
    orthonormal tangent basis (t1, t2), S_ab = t_a.H.t_b / |grad f|; its eigenvalues are the
    principal curvatures rhoI >= rhoII, its leading eigenvector the rhoI direction (world
    frame: R d).
 3. omega = atan2(|(d_i x d_j).n|, |d_i.d_j|) in [0, pi/2] (directions as lines); 0 when a
    body is umbilic there (rhoI - rhoII <= 1e-10 rhoI), the kernel's convention.
 Cases whose contact point sits on a ridge (rhoI > 1e6/size) are left out (see RIDGE).
 4. The Hertz-Mindlin stiffness at the reference overlap for two quartz bodies (G = 29 GPa,
    nu = 0.31) by hm_reference.hm_case: Boussinesq and Cerruti quadrature on the contact
    ellipse, alpha from eq. 18 by findroot.
"""
import csv, math, os, sys
import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hm_reference as hr

mp.mp.dps = 40
HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, '..', 'vectors', 'contact_reference.csv')
OUT = os.path.join(HERE, '..', 'vectors', 'contact_chain.csv')
G, NU = 29e9, 0.31
# A contact point whose rhoI exceeds this many inverse sizes sits on a ridge of a sharp body
# (e = 1.9: rhoI up to 1e15/m): its curvature is not determined by a 20-digit point, and the
# kernels' stiffness there stands on the curvature floors, not on geometry. Such cases are
# listed in the header and left out.
RIDGE = 1e6


def mat(q):
    """The rotation matrix of contact_reference.py's polish (the quaternion as written, not
    renormalised: its body frame is the one the reference points were polished in)."""
    w, x, y, z = [mp.mpf(float(v)) for v in q]
    return mp.matrix([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def implicit(shape):
    rx, ry, rz, e1, e2 = [mp.mpf(float(v)) for v in shape]
    def f(x, y, z):
        u = abs(x / rx) ** (2 / e1) + abs(y / ry) ** (2 / e1)
        return u ** (e1 / e2) + abs(z / rz) ** (2 / e2)
    return f


def grad_hess(shape, x):
    """Gradient and Hessian of f at x: in closed form for e1 = e2 (f = sum |x_k/r_k|^p,
    p = 2/e, separable), else by mpmath.diff."""
    rx, ry, rz, e1, e2 = [mp.mpf(float(v)) for v in shape]
    if e1 == e2:
        p = 2 / e1
        g, H = [], mp.matrix(3, 3)
        for k, r in enumerate((rx, ry, rz)):
            t = abs(x[k] / r)
            g.append(p * mp.sign(x[k]) * t ** (p - 1) / r)
            H[k, k] = p * (p - 1) * t ** (p - 2) / r ** 2
        return g, H
    f = implicit(shape)
    g = [mp.diff(f, x, tuple(1 if k == i else 0 for k in range(3))) for i in range(3)]
    H = mp.matrix(3, 3)
    for i in range(3):
        for j in range(3):
            o = [0, 0, 0]
            o[i] += 1
            o[j] += 1
            H[i, j] = mp.diff(f, x, tuple(o))
    return g, H


def curvature(shape, x):
    g, H = grad_hess(shape, x)
    gn = mp.sqrt(sum(c * c for c in g))
    n = mp.matrix([c / gn for c in g])
    a = mp.matrix([1, 0, 0]) if abs(n[0]) < 0.9 else mp.matrix([0, 1, 0])
    t1 = a - n * (n.T * a)[0]
    t1 = t1 / mp.norm(t1)
    t2 = mp.matrix([n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]])
    T = [t1, t2]
    S = mp.matrix(2, 2)
    for p in range(2):
        for q in range(2):
            S[p, q] = (T[p].T * H * T[q])[0] / gn
    ev, vec = mp.eigsy(S)
    k = 0 if ev[0] >= ev[1] else 1
    d = T[0] * vec[0, k] + T[1] * vec[1, k]
    return max(ev[0], ev[1]), min(ev[0], ev[1]), d, n


def main():
    rows = list(csv.DictReader(line for line in open(SRC) if not line.startswith('#')))
    out, ridges = [], []
    for r in rows:
        res = {}
        for side in ('i', 'j'):
            shape = [r[k + '_' + side] for k in ('rx', 'ry', 'rz', 'eps1', 'eps2')]
            c = mp.matrix([mp.mpf(float(r[k + '_' + side])) for k in ('x', 'y', 'z')])
            R = mat([r[k + '_' + side] for k in ('qw', 'qx', 'qy', 'qz')])
            p = mp.matrix([mp.mpf(r['p%s%s_ref' % (side, k)]) for k in 'xyz'])
            xb = mp.lu_solve(R, p - c)
            k1, k2, d, nb = curvature(shape, [xb[0], xb[1], xb[2]])
            nw = R * nb
            res[side] = (k1, k2, R * d, nw / mp.norm(nw))
        n = mp.matrix([mp.mpf(r['n%s_ref' % k]) for k in 'xyz'])
        (k1i, k2i, di, ni), (k1j, k2j, dj, nj) = res['i'], res['j']
        size = min(mp.mpf(float(r[k + '_' + sd])) for k in ('rx', 'ry', 'rz') for sd in 'ij')
        if max(k1i, k1j) * size > RIDGE:
            ridges.append(r['case'])
            print('case', r['case'], 'on a ridge: rhoI =', mp.nstr(max(k1i, k1j), 4), file=sys.stderr)
            continue
        # the outward normals must be n and -n (a check on the reference points; their 20 digits
        # leave 7e-15 at the sharp tip of case 4, ε = 1.9, ρI = 5.8e5/m)
        assert mp.norm(ni - n) < mp.mpf('1e-12') and mp.norm(nj + n) < mp.mpf('1e-12'), r['case']
        umbilic = (k1i - k2i) <= mp.mpf('1e-10') * k1i or (k1j - k2j) <= mp.mpf('1e-10') * k1j
        if umbilic:
            om = mp.mpf(0)
        else:
            cr = mp.matrix([di[1] * dj[2] - di[2] * dj[1], di[2] * dj[0] - di[0] * dj[2], di[0] * dj[1] - di[1] * dj[0]])
            om = mp.atan2(abs((cr.T * n)[0]), abs((di.T * dj)[0]))
        stats = {'eq18': mp.mpf(0), 'sym': mp.mpf(0)}
        mp.mp.dps = hr.DPS
        hm = hr.hm_case(k1i, k2i, k1j, k2j, om, mp.mpf(r['delta_ref']), G, NU, G, NU, stats)
        mp.mp.dps = 40
        out.append((r['case'], k1i, k2i, k1j, k2j, om, mp.mpf(r['delta_ref']), hm['kn'], hm['ks']))
        print('case', r['case'], 'done', file=sys.stderr)
    with open(OUT, 'w') as f:
        f.write('# The HM chain of each case of contact_reference.csv at its reference contact points: principal\n')
        f.write('# curvatures of both bodies (1/m), omega (rad), and kn, ks (N/m) for quartz (G = 29 GPa, nu = 0.31)\n')
        f.write('# at delta_ref; generated by reference/generate/contact_chain_reference.py (mpmath %s, 40 digits;\n' % mp.__version__)
        f.write('# stiffness by hm_reference.hm_case at %d digits). Left out, contact on a ridge (rhoI > 1e6/size):\n' % hr.DPS)
        f.write('# cases %s.\n' % ' '.join(ridges))
        f.write('case,rho1_i,rho2_i,rho1_j,rho2_j,omega,delta,kn,ks\n')
        for row in out:
            f.write(','.join([row[0]] + [mp.nstr(v, 22, min_fixed=-5, max_fixed=5) if v != 0 else '0' for v in row[1:]]) + '\n')
    print('wrote', len(out), 'rows to', OUT)


if __name__ == '__main__':
    main()
