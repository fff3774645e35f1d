#!/usr/bin/env python3
"""Reference vectors for the Hertz-Mindlin stiffness of elliptical and spherical contacts.

Run once from the repository root:  python3 reference/generate/hm_reference.py
Writes reference/vectors/hm_elliptic.csv and reference/vectors/hm_sphere.csv.

Nothing of the paper's eq. 13-25 is re-typed here. For each case (inputs are IEEE doubles):
1. A, B: half the eigenvalues of the summed curvature tensors
   diag(rho1_i, rho2_i) + R(omega) diag(rho1_j, rho2_j) R(omega)^T (mpmath eigsy).
2. alpha = a/b: exact root of eq. 18 at 60 digits (special_reference.alpha_of_beta).
3. Hertz normal solution by quadrature. On the unit ellipse (minor semi-axis alpha along x,
   major semi-axis 1 along y) with pressure p = sqrt(1 - x^2/alpha^2 - y^2), the Boussinesq
   surface displacement w(P) = (1/pi) * integral p/|P - Q| dQ (E* = 1) is integrated in polar
   coordinates about P (nested tanh-sinh). w(0,0) gives delta', and w at (alpha/2, 0) and
   (0, 1/2) give A', B' from w = delta' - A' x^2 - B' y^2. The ratio A'/B' is checked against
   beta (this verifies eq. 18 independently; worst disagreement in the CSV header). The total
   force of the unit problem is 2*pi*alpha/3. Physical values follow by scaling lengths by
   lam and pressure by s (w ~ s lam / E*, curvature ~ s / (lam E*)):
   lam^2 = delta (A'+B') / (delta' (A+B)), s = delta E* / (lam delta'), E* = 2 G*,
   a = lam alpha, b = lam, Fn = s lam^2 2 pi alpha / 3, Kn = Fn / delta, kn = 3 Fn / (2 delta).
4. Mindlin no-slip tangential stiffness by quadrature. The traction q = (1 - x^2/alpha^2 - y^2)^(-1/2)
   (unit ellipse) and the Cerruti kernel for the pair, ((mu1 - mu2)/r + mu2 x_k^2/r^3)/(2 pi),
   mu1 = 1/Gi + 1/Gj, mu2 = nu_i/Gi + nu_j/Gj, give the centre displacement along x and along y
   (polar quadrature about the centre); the total force is 2 pi alpha. Compliance scales as 1/lam:
   kx = lam * Q' / u_x', ky = lam * Q' / u_y'.
Working precision: 34 digits (outputs written with 22).
"""
import os, sys, random
import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import special_reference as sr

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'vectors')
DPS = 34


def f17(x):
    return repr(float(x))


def theta_points(lo, hi, peaks, width):
    pts = {mp.mpf(lo), mp.mpf(hi)}
    for c in peaks:
        k = -1
        while width * 10 ** k < (hi - lo):
            for sgn in (-1, 1):
                t = c + sgn * width * 10 ** k
                if lo < t < hi:
                    pts.add(t)
            k += 1
        if lo < c < hi:
            pts.add(mp.mpf(c))
    return sorted(pts)


def boussinesq(al, px, py, numeric_inner=False):
    """(1/pi) * integral over the unit ellipse of sqrt(1 - x^2/al^2 - y^2) / |P - Q|.

    Polar coordinates about P: the kernel 1/r cancels the area element r dr. The radial
    integral of sqrt(qa (rmax - r)(r - rmin)) is elementary (area of a circular segment);
    with numeric_inner it is done by quadrature instead (used as a cross-check)."""
    def inner(t):
        c, s = mp.cos(t), mp.sin(t)
        # (px + r c)^2/al^2 + (py + r s)^2 = 1 -> qa r^2 + qb r + qc = 0
        qa = c * c / al ** 2 + s * s
        qb = 2 * (px * c / al ** 2 + py * s)
        qc = px ** 2 / al ** 2 + py ** 2 - 1
        rmax = (-qb + mp.sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)
        # 1 - (...) = -(qa r^2 + qb r + qc) = qa (rmax - r)(r - rmin)
        rmin = (-qb - mp.sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)
        if numeric_inner:
            return mp.quad(lambda r: mp.sqrt(qa * (rmax - r) * (r - rmin)), [0, rmax])
        c0, h = (rmax + rmin) / 2, (rmax - rmin) / 2
        return mp.sqrt(qa) * (h * h * mp.pi / 4 + c0 / 2 * mp.sqrt(h * h - c0 * c0) + h * h / 2 * mp.asin(c0 / h))
    pts = theta_points(0, 2 * mp.pi, [mp.pi / 2, 3 * mp.pi / 2], al)
    return mp.quad(inner, pts) / mp.pi


def cerruti_integrals(al, numeric_inner=False):
    """Centre integrals of q = (1 - x^2/al^2 - y^2)^(-1/2): (int q/r, int q x^2/r^3, int q y^2/r^3)."""
    memo = {}

    def radial(t):
        if t in memo:
            return memo[t]
        c, s = mp.cos(t), mp.sin(t)
        smax = 1 / mp.sqrt(c * c / al ** 2 + s * s)
        # q(r) = (1 - r^2/smax^2)^(-1/2); area element r dr dt over r: dr dt
        if numeric_inner:
            v = mp.quad(lambda r: 1 / mp.sqrt((1 - r / smax) * (1 + r / smax)), [0, smax])
        else:
            v = smax * mp.pi / 2
        memo[t] = v
        return v
    pts = theta_points(0, mp.pi / 2, [mp.pi / 2], al)
    i1 = 4 * mp.quad(radial, pts)
    ix = 4 * mp.quad(lambda t: radial(t) * mp.cos(t) ** 2, pts)
    iy = 4 * mp.quad(lambda t: radial(t) * mp.sin(t) ** 2, pts)
    return i1, ix, iy


_cache = {}


def unit_solution(al):
    key = mp.nstr(al, 35)
    if key not in _cache:
        w0 = boussinesq(al, 0, 0)
        wx = boussinesq(al, al / 2, 0)
        wy = boussinesq(al, 0, mp.mpf(1) / 2)
        a_p = (w0 - wx) / (al / 2) ** 2
        b_p = (w0 - wy) / mp.mpf(0.25)
        _cache[key] = (w0, a_p, b_p, cerruti_integrals(al))
    return _cache[key]


def relative_curvatures(r1i, r2i, r1j, r2j, om):
    c, s = mp.cos(om), mp.sin(om)
    R = mp.matrix([[c, -s], [s, c]])
    S = mp.diag([r1i, r2i]) + R * mp.diag([r1j, r2j]) * R.T
    ev = mp.eigsy(S, eigvals_only=True)
    ev = sorted([ev[0], ev[1]])
    return ev[1] / 2, ev[0] / 2


def hm_case(r1i, r2i, r1j, r2j, om, delta, gi, ni, gj, nj, stats):
    A, B = relative_curvatures(*[mp.mpf(x) for x in (r1i, r2i, r1j, r2j, om)])
    beta = A / B
    al = sr.alpha_of_beta(beta) if beta != 1 else mp.mpf(1)
    w0, a_p, b_p, (i1, ix, iy) = unit_solution(al)
    if al < 1:
        stats['eq18'] = max(stats['eq18'], abs((a_p / b_p) / beta - 1))
    stats['sym'] = max(stats['sym'], abs(a_p / b_p - 1) if al == 1 else 0)
    gi, ni, gj, nj, delta = map(mp.mpf, (gi, ni, gj, nj, delta))
    g_star = 1 / ((1 - ni) / gi + (1 - nj) / gj)
    e_star = 2 * g_star
    mu1 = 1 / gi + 1 / gj
    mu2 = ni / gi + nj / gj
    lam = mp.sqrt(delta * (a_p + b_p) / (w0 * (A + B)))
    s = delta * e_star / (lam * w0)
    fn = s * lam ** 2 * 2 * mp.pi * al / 3
    q_unit = 2 * mp.pi * al
    ux = ((mu1 - mu2) * i1 + mu2 * ix) / (2 * mp.pi)
    uy = ((mu1 - mu2) * i1 + mu2 * iy) / (2 * mp.pi)
    kx = lam * q_unit / ux
    ky = lam * q_unit / uy
    return dict(A=A, B=B, alpha=al, a=lam * al, b=lam, Fn=fn, Kn=fn / delta, kn=3 * fn / (2 * delta),
                kx=kx, ky=ky, ks=(kx + ky) / 2)


def elliptic_cases():
    cases = [
        # rho1_i, rho2_i, rho1_j, rho2_j, omega, delta, G_i, nu_i, G_j, nu_j
        (2000.0, 2000.0, 2000.0, 2000.0, 0.0, 1e-6, 29e9, 0.31, 29e9, 0.31),      # spheres, beta = 1
        (4000.0, 1000.0, 0.0, 0.0, 0.0, 1e-6, 29e9, 0.31, 29e9, 0.31),            # on a flat
        (3000.0, 1000.0, 2500.0, 500.0, 0.7, 2e-6, 29e9, 0.31, 70e9, 0.2),        # two materials
        (1000.0, 999.999, 1000.0, 1000.0, 0.3, 1e-7, 29e9, 0.31, 29e9, 0.31),     # near-circular
        (1000.0, 1000.0 - 1e-7, 1000.0, 1000.0, 0.0, 1e-7, 29e9, 0.0, 29e9, 0.5), # beta-1 ~ 2.5e-11
        (5000.0, 10.0, 0.0, 0.0, 0.0, 1e-6, 29e9, 0.31, 29e9, 0.31),              # beta = 500
        (1e4, 1e-2, 0.0, 0.0, 0.0, 1e-7, 29e9, 0.5, 29e9, 0.5),                   # beta = 1e6
        (1e5, 1e-3, 0.0, 0.0, 0.0, 1e-8, 29e9, 0.31, 29e9, 0.31),                 # beta = 1e8
        (800.0, 200.0, 600.0, 100.0, 1.2, 5e-6, 10e9, 0.45, 29e9, 0.0),
        (1500.0, 300.0, 1500.0, 300.0, 1.5707963267948966, 1e-6, 29e9, 0.31, 29e9, 0.31),  # crossed: beta = 1
        (1200.0, 400.0, 900.0, 900.0, 2.5, 3e-6, 29e9, 0.25, 20e9, 0.35),
        (2e3, 5e2, 1e3, 2e2, 0.1, 1e-9, 29e9, 0.31, 29e9, 0.31),                 # tiny overlap
    ]
    rng = random.Random(1949)
    for _ in range(6):
        r1i = 10 ** rng.uniform(2, 4); r2i = r1i * rng.uniform(0.01, 1)
        r1j = 10 ** rng.uniform(2, 4); r2j = r1j * rng.uniform(0.01, 1)
        cases.append((r1i, r2i, r1j, r2j, rng.uniform(0, 3.14159), 10 ** rng.uniform(-8, -5),
                      10 ** rng.uniform(9, 11), rng.uniform(0, 0.5), 10 ** rng.uniform(9, 11), rng.uniform(0, 0.5)))
    return cases


def sphere_cases():
    cases = [
        (0.3e-3, 0.3e-3, 1e-6, 29e9, 0.31, 29e9, 0.31),
        (0.3e-3, 0.5e-3, 2e-6, 29e9, 0.31, 70e9, 0.2),
        (1e-3, 1e-2, 1e-8, 10e9, 0.0, 10e9, 0.5),
        (2e-4, 3e-4, 1e-6, 29e9, 0.5, 29e9, 0.5),
    ]
    return cases


def main():
    mp.mp.dps = DPS
    sr.mp.mp.dps = DPS  # same mpmath module
    stats = {'eq18': mp.mpf(0), 'sym': mp.mpf(0)}
    # cross-check of the elementary radial integrals against nested quadrature
    al = mp.mpf('0.3')
    inner_err = max(abs(boussinesq(al, al / 2, 0) / boussinesq(al, al / 2, 0, True) - 1),
                    abs(cerruti_integrals(al)[1] / cerruti_integrals(al, True)[1] - 1))
    # nested tanh-sinh is itself only good to ~1e-22 here; the closed form reproduces the
    # circular Hertz solution w = (pi/4)(2 - r^2) exactly (checked below)
    assert inner_err < mp.mpf(10) ** -20, inner_err
    circ = abs(boussinesq(mp.mpf(1), mp.mpf(0.5), 0) / (mp.pi / 4 * mp.mpf(1.75)) - 1)
    assert circ < mp.mpf(10) ** -(DPS - 4), circ
    print('radial closed form vs nested quadrature', mp.nstr(inner_err, 3), flush=True)
    out_cols = ['alpha', 'a', 'b', 'Fn', 'Kn', 'kn', 'kx', 'ky', 'ks']
    rows = []
    for c in elliptic_cases():
        r = hm_case(*c, stats)
        rows.append((c, r))
        print('case', c[:5], 'alpha', mp.nstr(r['alpha'], 10), flush=True)
    srows = []
    for (ri, rj, d, gi, ni, gj, nj) in sphere_cases():
        rho_i, rho_j = 1 / mp.mpf(ri), 1 / mp.mpf(rj)
        r = hm_case(rho_i, rho_i, rho_j, rho_j, 0, d, gi, ni, gj, nj, stats)
        srows.append(((ri, rj, d, gi, ni, gj, nj), r))
    hdr = ('# generated by reference/generate/hm_reference.py (mpmath %s, %d digits): Boussinesq and Cerruti\n'
           '# quadrature of the Hertz and Mindlin solutions on the contact ellipse, alpha from eq. 18 by findroot.\n'
           '# Worst |(A\'/B\' from Boussinesq) / beta - 1| = %s (independent check of eq. 18);\n'
           '# radial integrals in closed form, agreeing with nested quadrature to %s.\n') % (
               mp.__version__, DPS, mp.nstr(stats['eq18'], 3), mp.nstr(inner_err, 3))
    with open(os.path.join(OUT, 'hm_elliptic.csv'), 'w') as fh:
        fh.write(hdr)
        fh.write('rho1_i,rho2_i,rho1_j,rho2_j,omega,delta,G_i,nu_i,G_j,nu_j,A,B,' + ','.join(out_cols) + '\n')
        for c, r in rows:
            fh.write(','.join(f17(x) for x in c) + ',' + ','.join(mp.nstr(r[k], 22) for k in ['A', 'B'] + out_cols) + '\n')
    with open(os.path.join(OUT, 'hm_sphere.csv'), 'w') as fh:
        fh.write(hdr)
        fh.write('R_i,R_j,delta,G_i,nu_i,G_j,nu_j,Fn,Kn,kn,ks\n')
        for c, r in srows:
            fh.write(','.join(f17(x) for x in c) + ',' + ','.join(mp.nstr(r[k], 22) for k in ['Fn', 'Kn', 'kn', 'ks']) + '\n')
    print('eq18 check', mp.nstr(stats['eq18'], 3))


if __name__ == '__main__':
    main()
