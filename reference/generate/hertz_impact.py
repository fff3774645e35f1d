#!/usr/bin/env python3
"""Reference values of elastic Hertz impacts (Chung & Ooi 2011, tests 1 and 2) at 30 digits.

Independent of the closed forms used by curvdem-harness (harness/src/cases/impact/):
  * delta_max by root-finding the energy balance 1/2 m* v0^2 = integral_0^dmax Fn(d) dd,
    with the integral done by quadrature (not by its closed form 8/15 E* sqrt(R*) d^{5/2});
  * the contact duration as 2 * integral_0^dmax dd / v(d), v(d) from the energy balance,
    by tanh-sinh quadrature (the endpoint singularity is integrable);
  * F_max = Fn(delta_max).
Also the dimensionless duration factor t_c v0/delta_max = 2 * int_0^1 (1 - x^{5/2})^{-1/2} dx,
by quadrature and by the Beta function (two routes).

Run: python3 reference/generate/hertz_impact.py > reference/vectors/hertz_impact.csv
"""
import mpmath as mp

mp.mp.dps = 30

# name, kind, E, nu, rho, r, v0 (relative approach speed), E_wall, nu_wall
CASES = [
    ("T1_glass", "sphere-sphere", "4.8e10", "0.20", "2800", "0.010", "20", None, None),
    ("T1_limestone", "sphere-sphere", "2.0e10", "0.25", "2500", "0.010", "20", None, None),
    ("T2_al_alloy", "sphere-wall", "7.0e10", "0.33", "2699", "0.10", "0.2", "7.0e13", "0.33"),
    ("T2_mg_alloy", "sphere-wall", "4.5e10", "0.35", "1800", "0.10", "0.2", "4.5e13", "0.35"),
]


def main():
    f_quad = 2 * mp.quad(lambda x: 1 / mp.sqrt(1 - x ** mp.mpf("2.5")), [0, 1])
    f_beta = 2 * mp.mpf(2) / 5 * mp.beta(mp.mpf(2) / 5, mp.mpf(1) / 2)
    print("# Elastic Hertz impacts, 30-digit mpmath; generator reference/generate/hertz_impact.py")
    print(f"# duration factor t_c v0/delta_max: quadrature {mp.nstr(f_quad, 30)}, beta function {mp.nstr(f_beta, 30)}")
    print("name,kind,delta_max,f_max,t_c")
    for name, kind, E, nu, rho, r, v0, Ew, nuw in CASES:
        E, nu, rho, r, v0 = map(mp.mpf, (E, nu, rho, r, v0))
        m = 4 * mp.pi * r ** 3 * rho / 3
        if kind == "sphere-sphere":
            m_eff, r_eff = m / 2, r / 2
            e_eff = 1 / (2 * (1 - nu ** 2) / E)
        else:
            Ew, nuw = mp.mpf(Ew), mp.mpf(nuw)
            m_eff, r_eff = m, r
            e_eff = 1 / ((1 - nu ** 2) / E + (1 - nuw ** 2) / Ew)
        force = lambda d: mp.mpf(4) / 3 * e_eff * mp.sqrt(r_eff) * d ** mp.mpf("1.5")
        work = lambda d: mp.quad(force, [0, d])
        kin = m_eff * v0 ** 2 / 2
        # initial guess from the force at a trial scale; findroot on the quadrature
        guess = (kin / (e_eff * mp.sqrt(r_eff))) ** mp.mpf("0.4")
        dmax = mp.findroot(lambda d: work(d) - kin, guess)
        # v(d)^2 m*/2 = integral_d^dmax Fn (no cancellation near d = dmax); substitute
        # d = dmax (1 - s^2) to remove the 1/sqrt singularity there.
        def integrand(s):
            # integral_d^dmax Fn = dmax s^2 * integral_0^1 Fn(dmax - dmax s^2 t) dt, so the
            # s in numerator and denominator cancel analytically (finite at s = 0)
            w = mp.quad(lambda t: force(dmax - dmax * s ** 2 * t), [0, 1])
            return 2 * dmax / mp.sqrt(2 * dmax * w / m_eff)
        tc = 2 * mp.quad(integrand, [0, 1])
        print(f"{name},{kind},{mp.nstr(dmax, 25)},{mp.nstr(force(dmax), 25)},{mp.nstr(tc, 25)}")


if __name__ == "__main__":
    main()
