#!/usr/bin/env python3
"""The scaled example: a consolidated 5000-grain G3 specimen sheared to 1 % axial strain in
LIGGGHTS + `model curvdem`, compared with curvdem's own loop from the same state; and the same
deck on 1 and 2 MPI ranks (results and wall clock).

The deck is crosscheck_packing.py's (its functions, with a size argument): the specimen is the
curvdem world WORLD (the campaign's g3-5000-gas035-s1 at 100 kPa), adapted for LIGGGHTS
(eps > 1 → inscribed ellipsoids, near-integer blockiness set to the integer) and
re-consolidated by `curvdem run` at 100 kPa; then the top wall moves inward at constant
velocity, the other five fixed, no damping in either code, friction 0.3 with displacement
history, linear frictionless walls kn = 1e6 N/m, dt = the specimen's curvdem step.

Stages (each writes into OUT; WORK keeps the state and the runs between stages):
  shear   LIGGGHTS + curvdem, 1 rank, STEPS steps to STRAIN, a record every REC steps
          → OUT/shear5000.csv (with `curvdem run` on the same deck unless --no-curvdem);
          exits non-zero if record 0 (the common state) fails the TOL_* below (the same
          contacts, each contact force, <f>, each wall); later records are reported only: over 1 % strain
          the two codes' trajectories separate (different integrators and history rules, see
          the README) and no round-off rerun at this size bounds that separation here;
  mpi     the first MPI_STEPS steps of the same deck on 1 and on 2 ranks, back to back
          → OUT/shear5000_mpi.csv and the wall-clock times (printed; see the README).

Usage: shear_scaled.py LMP CURVDEM OUT --world WORLD.json[.gz] [--work DIR] [--stage shear|mpi]
       [--steps N] [--rec R] [--strain S] [--mpi-steps M] [--no-curvdem] [--settings "curvatureBounds off"]
"""
import argparse
import json
import math
import os
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import crosscheck_packing as cp  # noqa: E402

WALLS = cp.WALLS
# record 0 (the common state) at 5000 grains; measured values (6000-step run, 2026-12-24) in
# brackets. The 300-grain per-contact maximum (cp.TOL_PAIRMAX, 3e-3) is a single sample of
# 536; over 9344 contacts the tail reaches further, so the maximum is bounded separately and
# the 99 % quantile is the size-robust check:
TOL_PAIR90 = cp.TOL_PAIR90  # 2e-4 [3.9e-5]: the contact-definition difference of cross-check (a)
TOL_PAIR99 = 1e-3           # [2.7e-4]
TOL_PAIRMAX = 5e-2          # [2.2e-2: one contact, a blocky face (eps = 0.505) at delta = 9.2e-7 m;
                            # next 3.5e-3, 3 contacts above 3e-3; without the curvature bounds 1.4e-1]
TOL_F0 = cp.TOL_F0          # 3e-4 [3.5e-5]
TOL_W0 = cp.TOL_W0          # 2e-8 [7.5e-9]: linear walls, the same overlaps


def state(args):
    """The re-consolidated specimen, cached in WORK/state.json (curvdem's run is deterministic:
    cross-check (b)'s 300-grain state reproduces byte for byte; delete the file to rebuild)."""
    path = os.path.join(args.work, "state.json")
    if os.path.exists(path):
        s = json.load(open(path))
        return s["state"], s["lo"], s["hi"], s["dt"]
    st, lo, hi, dt = cp.initial_state(args.curvdem, args.work, world=args.world, cons_steps=args.cons_steps)
    json.dump({"state": st, "lo": lo, "hi": hi, "dt": dt}, open(path, "w"))
    return st, lo, hi, dt


def stresses(walls, lo, hi, v_top, t):
    """(σx, σy, σz, p, q) from the six wall forces (N), the box at time t (the top wall moved
    by v_top t)."""
    L = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - v_top * t - lo[2]]
    s = [0.5 * (walls[2 * k] + walls[2 * k + 1]) / (L[(k + 1) % 3] * L[(k + 2) % 3]) for k in range(3)]
    return s + [sum(s) / 3.0, s[2] - 0.5 * (s[0] + s[1])]


def stage_shear(args, st, lo, hi, dt):
    v_top = args.strain * (hi[2] - lo[2]) / (args.steps * dt)
    # curvdem's loop beside LIGGGHTS (a thread waiting on its own processes)
    A, tA = [], []
    def run_curvdem():
        t0 = time.time()
        A.extend(cp.curvdem_segment(args.curvdem, args.work, "cA", st, lo, hi, dt, v_top, 1.0, n_steps=args.steps, rec=args.rec))
        tA.append(time.time() - t0)
    th = threading.Thread(target=run_curvdem)
    if not args.no_curvdem:
        th.start()
    Lr, tL, log = cp.liggghts_segment(args.lmp, args.work, "lC", st, lo, hi, dt, v_top, "curvdem", cp.E,
                                      n_steps=args.steps, rec=args.rec, settings=args.settings)
    print(f"LIGGGHTS + curvdem, 1 rank, {args.steps} steps: {tL:.0f} s wall")
    if not args.no_curvdem:
        th.join()
        if len(A) != len(Lr):
            sys.exit("curvdem run failed")
        print(f"curvdem run, {args.steps} steps: {tA[0]:.0f} s wall")
    hdr = ["step", "ez"] + [f"F_{w}_L" for w in WALLS] + ["p_L", "q_L", "qp_L", "Z_L", "f_L"]
    if A:
        hdr += [f"F_{w}_A" for w in WALLS] + ["p_A", "q_A", "qp_A", "Z_A", "f_A", "dqp", "dp_rel", "dZ", "df_rel", "dwall_max"]
    rows = []
    with open(os.path.join(args.out, "shear5000.csv"), "w") as f:
        f.write(",".join(hdr) + "\n")
        for k, l in enumerate(Lr):
            t = l[0] * dt
            sl = stresses(l[1], lo, hi, v_top, t)
            row = [l[0], v_top * t / (hi[2] - lo[2])] + l[1] + [sl[3], sl[4], sl[4] / sl[3], l[2], l[3]]
            if A:
                a = A[k]
                sa = stresses(a[1], lo, hi, v_top, t)
                row += a[1] + [sa[3], sa[4], sa[4] / sa[3], a[2], a[3],
                               sl[4] / sl[3] - sa[4] / sa[3], sl[3] / sa[3] - 1.0, l[2] - a[2], l[3] / a[3] - 1.0,
                               max(abs(l[1][i] / a[1][i] - 1.0) for i in range(6))]
            rows.append(row)
            f.write(",".join(f"{v:.10g}" for v in row) + "\n")
            print(" ".join(f"{h}={v:.4g}" for h, v in zip(hdr, row) if not h.startswith("F_")))
    fails = []
    if A:
        # record 0 is the common state: the checks of cross-check (b), with its tolerances (they
        # do not depend on the size); later records are reported, not checked (see the README)
        fa, fl = A[0][4], Lr[0][4]
        common = set(fa) & set(fl)
        d = sorted(abs(fl[c] / fa[c] - 1.0) for c in common)
        print(f"record 0: {len(fa)} contacts in curvdem, {len(fl)} in LIGGGHTS, {len(common)} common; "
              f"|f_L/f_A - 1| median {d[len(d) // 2]:.2e}, 90 % {d[9 * len(d) // 10]:.2e}, 99 % {d[99 * len(d) // 100]:.2e}, max {d[-1]:.2e}")
        if set(fa) != set(fl):
            fails.append(f"record 0: {len(set(fa) ^ set(fl))} contacts differ")
        if d[9 * len(d) // 10] > TOL_PAIR90:
            fails.append(f"record 0 per-contact 90 % quantile {d[9 * len(d) // 10]:.3e} > {TOL_PAIR90}")
        if d[99 * len(d) // 100] > TOL_PAIR99:
            fails.append(f"record 0 per-contact 99 % quantile {d[99 * len(d) // 100]:.3e} > {TOL_PAIR99}")
        if d[-1] > TOL_PAIRMAX:
            fails.append(f"record 0 per-contact max {d[-1]:.3e} > {TOL_PAIRMAX}")
        if abs(rows[0][-2]) > TOL_F0:
            fails.append(f"record 0 <f> {rows[0][-2]:.3e} > {TOL_F0}")
        if rows[0][-1] > TOL_W0:
            fails.append(f"record 0 walls {rows[0][-1]:.3e} > {TOL_W0}")
    # inertial number I = ε̇ d sqrt(ρ / p), d the mean equivalent diameter
    d50 = sum(2.0 * (r[3] * r[4] * r[5]) ** (1.0 / 3.0) for r in st) / len(st)
    rate = v_top / (hi[2] - lo[2])
    print(f"v_top {v_top:.4e} m/s, strain rate {rate:.4e} 1/s, mean d {d50:.4e} m, "
          f"inertial number at p = 1e5 Pa: {rate * d50 * math.sqrt(cp.RHO / 1e5):.2e}")
    if fails:
        print("FAIL:\n  " + "\n  ".join(fails))
        sys.exit(1)
    return rows


def stage_mpi(args, st, lo, hi, dt):
    v_top = args.strain * (hi[2] - lo[2]) / (args.steps * dt)
    res, times = {}, {}
    for np_ in (1, 2):
        r, t, log = cp.liggghts_segment(args.lmp, args.work, f"lM{np_}", st, lo, hi, dt, v_top, "curvdem", cp.E,
                                        np_=np_, n_steps=args.mpi_steps, rec=args.rec)
        res[np_], times[np_] = r, t
        loop = [ln for ln in log.splitlines() if ln.startswith("Loop time")]
        nloc = [ln for ln in log.splitlines() if ln.startswith("Nlocal")]
        print(f"{np_} rank(s): {t:.1f} s wall; {loop[-1] if loop else ''}; {nloc[-1] if nloc else ''}")
    worst = 0.0
    with open(os.path.join(args.out, "shear5000_mpi.csv"), "w") as f:
        f.write("step," + ",".join(f"dM_{w}" for w in WALLS) + ",Z_1,Z_2,dM_f\n")
        for a, b in zip(res[1], res[2]):
            d = [b[1][i] / a[1][i] - 1.0 for i in range(6)] + [b[3] / a[3] - 1.0]
            worst = max(worst, max(abs(x) for x in d))
            f.write(f"{a[0]}," + ",".join(f"{x:.6g}" for x in d[:6]) + f",{a[2]:.6g},{b[2]:.6g},{d[6]:.6g}\n")
    print(f"2 vs 1 rank over {args.mpi_steps} steps: max |2/1 - 1| (walls, <f>) {worst:.2e}; "
          f"speed-up {times[1] / times[2]:.2f}, parallel efficiency {times[1] / times[2] / 2:.2f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("lmp")
    ap.add_argument("curvdem")
    ap.add_argument("out")
    ap.add_argument("--world", required=True)
    ap.add_argument("--work", default=None)
    ap.add_argument("--stage", choices=["shear", "mpi"], default="shear")
    ap.add_argument("--steps", type=int, default=10000)
    ap.add_argument("--rec", type=int, default=500)
    ap.add_argument("--strain", type=float, default=0.01)
    ap.add_argument("--mpi-steps", type=int, default=500)
    ap.add_argument("--cons-steps", type=int, default=12000)
    ap.add_argument("--no-curvdem", action="store_true")
    # extra `pair_style gran model curvdem` settings, e.g. "curvatureBounds off" (a wrong variant)
    ap.add_argument("--settings", default="")
    args = ap.parse_args()
    args.lmp, args.curvdem, args.out = [os.path.abspath(a) for a in (args.lmp, args.curvdem, args.out)]
    args.world = os.path.abspath(args.world)
    args.work = os.path.abspath(args.work or os.path.join(args.out, "work"))
    for d in (args.out, args.work):
        os.makedirs(d, exist_ok=True)
    st, lo, hi, dt = state(args)
    print(f"{len(st)} grains, box {[hi[k] - lo[k] for k in range(3)]}, dt {dt!r}")
    if args.stage == "shear":
        stage_shear(args, st, lo, hi, dt)
    else:
        stage_mpi(args, st, lo, hi, dt)


if __name__ == "__main__":
    main()
