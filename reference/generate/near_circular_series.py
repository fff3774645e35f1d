"""Series of the contact-ellipse solution near the circle (beta -> 1), exact rationals.

beta(m) = -D2 / ((1 - m) D1) (paper eq. 18 rewritten), with K, E from their Maclaurin series
(K = pi/2 sum c_n^2 m^n, E = pi/2 sum c_n^2 m^n/(1 - 2n), c_n = (2n-1)!!/(2n)!!), is expanded in
m and reverted to m(eps), eps = beta - 1. Prints the coefficients used by
kernels/src/special/ellipse_ratio.rs (NEAR_CIRCLE_M) and checks the reverted series against
mpmath.findroot on eq. 18 at 40 digits (an independent route: the elliptic integrals by
mpmath.ellipk/ellipe, not by the series). Run: python3 reference/generate/near_circular_series.py
"""
import sympy as sp
import mpmath as mp

N = 8
m, e = sp.symbols("m e")
c = [sp.Integer(1)]
for n in range(1, N + 3):
    c.append(c[-1] * sp.Rational(2 * n - 1, 2 * n))
K = sum(c[n] ** 2 * m ** n for n in range(N + 3))            # times pi/2
E = sum(c[n] ** 2 * m ** n / (1 - 2 * n) for n in range(N + 3))
D1 = sp.expand((K - E) / m)
D2 = D1 - K
beta = sp.series(-D2 / ((1 - m) * D1), m, 0, N + 1).removeO()
# revert: m = sum a_k e^k with beta(m) - 1 = e
a = []
for k in range(1, N + 1):
    ak = sp.Symbol("a%d" % k)
    mser = sum(a[i] * e ** (i + 1) for i in range(len(a))) + ak * e ** k
    lhs = sp.series(beta.subs(m, mser) - 1 - e, e, 0, k + 1).removeO()
    sol = sp.solve(sp.Eq(lhs.coeff(e, k), 0), ak)[0]
    a.append(sp.nsimplify(sol))
print("m(eps) coefficients of eps^1..eps^%d:" % N)
for k, ak in enumerate(a, 1):
    print("  %d: %s = %r" % (k, ak, float(ak)))

mp.mp.dps = 40
def m_exact(eps):
    f = lambda mm: (mp.ellipe(mm) / (1 - mm) - mp.ellipk(mm)) / (mp.ellipk(mm) - mp.ellipe(mm)) - 1 - eps
    return mp.findroot(f, mp.mpf(4) / 3 * eps)
for eps in ["1e-3", "1e-4", "1e-6"]:
    eps = mp.mpf(eps)
    ms = sum(mp.mpf(sp.Rational(ak).p) / sp.Rational(ak).q * eps ** (k + 1) for k, ak in enumerate(a))
    for terms in (5, 6, 7, 8):
        mt = sum(mp.mpf(sp.Rational(ak).p) / sp.Rational(ak).q * eps ** (k + 1) for k, ak in enumerate(a[:terms]))
        print("eps %s: %d terms rel err %s" % (mp.nstr(eps, 3), terms, mp.nstr(abs(mt / m_exact(eps) - 1), 3)))
