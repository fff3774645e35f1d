#!/usr/bin/env python3
"""Starting guess of the accurate ellipse-ratio solver (kernels/src/special/ellipse_ratio.rs).

v = ln(alpha^2), alpha solving eq. 18 exactly (mpmath findroot, 30 digits, via
special_reference.alpha_of_beta), is fitted as v = t * P_k(u) with t = log10(beta) in [0, 8],
k = floor(t) (8 unit intervals), u = 2 (t - k) - 1, and P_k a degree-9 polynomial (Chebyshev
least squares on 16 nodes per interval, converted to powers of u; cheap Horner evaluation).
This is only the Newton iteration's starting point: the solver's accuracy is verified against
reference/vectors/ellipse_ratio.csv, not by this script. Prints the coefficients (rows k,
ascending powers) and the max error of v on a 25-point grid per interval.
Run: python3 reference/generate/special_fit_correction.py
"""
import math, os, sys
import numpy as np
import mpmath as mp
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import special_reference as sr

DEG, NODES, INTERVALS = 9, 16, 8


def v_exact(t):
    return float(2 * mp.log(sr.alpha_of_beta(mp.power(10, mp.mpf(t)))))


def main():
    mp.mp.dps = 30
    rows, worst = [], 0.0
    for k in range(INTERVALS):
        us = [math.cos(math.pi * (i + 0.5) / NODES) for i in range(NODES)]
        ts = [k + (u + 1) / 2 for u in us]
        c = np.polynomial.chebyshev.chebfit(us, [v_exact(t) / t for t in ts], DEG)
        p = np.polynomial.chebyshev.cheb2poly(c)
        for j in range(1, 26):
            u = -1 + 2 * j / 26
            t = k + (u + 1) / 2
            worst = max(worst, abs(v_exact(t) - t * np.polynomial.polynomial.polyval(u, p)))
        rows.append(p)
    print('// degree %d on %d unit intervals of log10(beta); max |v - v_fit| = %.3g' % (DEG, INTERVALS, worst))
    print('const START_POLY: [[f64; %d]; %d] = [' % (DEG + 1, INTERVALS))
    for p in rows:
        print('    [%s],' % ', '.join(repr(float(x)) for x in p))
    print('];')


if __name__ == '__main__':
    main()
