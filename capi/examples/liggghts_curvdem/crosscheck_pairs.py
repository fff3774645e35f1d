#!/usr/bin/env python3
"""Single-pair cross-check: LIGGGHTS (built by scripts/liggghts_from_source.sh) with
`model curvdem` against curvdem's own `eval contact` / `eval hm`, and against LIGGGHTS'
`model hertz` (volume-equivalent radius).

For each case a superellipsoid pair is placed so that curvdem's common-normal overlap is
delta_target (secant iteration on the centre distance, `curvdem eval contact`), then

  run 0  (no velocities, no integrator): LIGGGHTS' normal force |F| on atom 1, its direction
         en_L, the overlap delta_L = a1 + a2 and the contact point;
  run 1  with atom 2 moving at v_t perpendicular to en_L (no integrator, so positions stay):
         the tangential stiffness ks_L = |F_t| / (n_incr * v_t * dt).

Compared quantities (columns of the CSV):
  Fn_L      LIGGGHTS + curvdem, LIGGGHTS' contact geometry
  Fn_CL     curvdem eval hm with curvdem's curvatures and LIGGGHTS' delta_L
  Fn_C      curvdem eval hm at curvdem's own delta_C (full curvdem pipeline)
  Fn_H      LIGGGHTS `model hertz` (R* from volume-equivalent radii)
  ks_L, ks_CL  tangential stiffness, LIGGGHTS + curvdem vs eval hm at delta_L
plus the angle between en_L and curvdem's normal and delta_L/delta_C.

Also a sphere pair in atom_style sphere: `model curvdem` vs `model hertz`, force and
tangential force, expected equal to round-off.

Usage: crosscheck_pairs.py LMP_BINARY CURVDEM_BINARY OUT_DIR
Writes OUT_DIR/pairs.csv, OUT_DIR/spheres.csv and prints a summary. Deterministic: fixed
cases, serial runs; rerunning gives identical files.
"""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile

E = 1.0e8       # Young's modulus, Pa (LIGGGHTS' SI sanity range is 5e6..1e9)
NU = 0.3
G = E / (2.0 * (1.0 + NU))
RHO = 2500.0
DT = 1.0e-8
VT = 1.0        # tangential test speed, m/s (shear v_t dt = 1e-8 m: Ft/Fn ~ 1e-2, below the Coulomb limit 0.5)

# (name, semi-axes i, blockiness i (n1, n2), quaternion i, semi-axes j, blockiness j,
#  quaternion j, direction of j's centre from i's, delta_target/size)
def qaxis(ax, ay, az, deg):
    n = math.sqrt(ax * ax + ay * ay + az * az)
    h = math.radians(deg) / 2.0
    s = math.sin(h) / n
    return (math.cos(h), ax * s, ay * s, az * s)

Q0 = (1.0, 0.0, 0.0, 0.0)
CASES = [
    ("ellipsoid_tip_side", (1e-3, 1e-3, 2e-3), (2, 2), Q0, (1e-3, 1e-3, 2e-3), (2, 2), qaxis(1, 0, 0, 90), (0, 0, 1), 1e-3),
    ("ellipsoid_oblique", (1e-3, 1.5e-3, 2e-3), (2, 2), qaxis(1, 1, 0, 30), (1.2e-3, 1e-3, 1.8e-3), (2, 2), qaxis(0, 1, 1, 50), (1, 0.5, 0.3), 1e-3),
    # (a face-face contact of blocky bodies, qaxis(0, 0, 1, 10) vs qaxis(0, 0, 1, 35) along
    #  (1, 0.1, 0), has A/B ~ 3e23 and is refused by curvdem_hm_elliptic: 1 <= A/B <= 1e8)
    ("blocky4_face_edge", (1e-3, 1e-3, 1e-3), (4, 4), qaxis(0, 0, 1, 10), (1e-3, 1e-3, 1e-3), (4, 4), qaxis(1, 1, 0, 35), (1, 0.1, 0), 1e-3),
    ("blocky4_oblique", (1e-3, 1.2e-3, 1.6e-3), (4, 4), qaxis(1, 2, 3, 40), (1e-3, 1.2e-3, 1.6e-3), (4, 4), qaxis(3, -1, 2, 70), (0.3, 1, 0.6), 1e-3),
    ("mixed_3_6", (1e-3, 1e-3, 2e-3), (3, 6), qaxis(1, 0, 0, 20), (1.5e-3, 1e-3, 1e-3), (6, 3), qaxis(0, 1, 0, 60), (0.2, 0.4, 1), 1e-3),
    ("blocky8_small_overlap", (1e-3, 1e-3, 1.5e-3), (8, 8), qaxis(1, 1, 1, 25), (1e-3, 1e-3, 1.5e-3), (8, 8), qaxis(1, -1, 0, 45), (1, 1, 0.2), 2e-4),
    ("g3_like_eta1.5_n3", (1e-3, 1e-3, 1.5e-3), (3, 3), qaxis(2, 1, 0, 15), (1e-3, 1e-3, 1.5e-3), (3, 3), qaxis(0, 1, 2, 80), (0.5, 0.2, 1), 5e-3),
]


def curvdem_eval(binary, kernel, rows, header):
    text = ",".join(header) + "\n" + "\n".join(",".join(repr(float(v)) for v in r) for r in rows) + "\n"
    p = subprocess.run([binary, "eval", kernel], input=text, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"curvdem eval {kernel} failed: {p.stderr.strip()}")
    return list(csv.DictReader(io.StringIO(p.stdout)))


def eps_of(block):
    # LIGGGHTS (|x/a|^n2 + |y/b|^n2)^(n1/n2) + |z/c|^n1 = 1  ->  eps1 = 2/n2, eps2 = 2/n1
    n1, n2 = block
    return 2.0 / n2, 2.0 / n1


CONTACT_HDR = ["rx_i", "ry_i", "rz_i", "eps1_i", "eps2_i", "x_i", "y_i", "z_i", "qw_i", "qx_i", "qy_i", "qz_i",
               "rx_j", "ry_j", "rz_j", "eps1_j", "eps2_j", "x_j", "y_j", "z_j", "qw_j", "qx_j", "qy_j", "qz_j"]


def contact_rows(cases, dists):
    rows = []
    for c, d in zip(cases, dists):
        _, si, bi, qi, sj, bj, qj, u, _ = c
        n = math.sqrt(sum(x * x for x in u))
        xj = [d * x / n for x in u]
        rows.append(list(si) + list(eps_of(bi)) + [0.0, 0.0, 0.0] + list(qi)
                    + list(sj) + list(eps_of(bj)) + xj + list(qj))
    return rows


def place(curvdem):
    """Centre distance giving curvdem's delta = target: bisection (60 halvings of a bracket of
    ~3 mm, i.e. to ~1e-21 m, far below delta's round-off), all cases in one `eval` per step."""
    targets = [c[8] * min(min(c[1]), min(c[4])) for c in CASES]
    lo = [0.5 * (min(c[1]) + min(c[4])) for c in CASES]     # deep overlap: delta > target
    hi = [1.2 * (max(c[1]) + max(c[4])) for c in CASES]     # apart: delta = 0 < target
    def delta(ds):
        out = curvdem_eval(curvdem, "contact", contact_rows(CASES, ds), CONTACT_HDR)
        return [float(r["delta"]) if float(r["touching"]) != 0.0 else 0.0 for r in out]
    if not all(f > t for f, t in zip(delta(lo), targets)) or any(f > 0.0 for f in delta(hi)):
        sys.exit("placement: bracket does not hold the target overlap")
    for _ in range(60):
        mid = [0.5 * (a + b) for a, b in zip(lo, hi)]
        fm = delta(mid)
        lo = [m if f > t else a for m, f, t, a in zip(mid, fm, targets, lo)]
        hi = [b if f > t else m for m, f, t, b in zip(mid, fm, targets, hi)]
    return lo


def deck(model, surface, atom_style, bodies, vel2, nrun, outdir):
    lines = [
        f"atom_style {atom_style}", "atom_modify map array", "boundary f f f", "newton off",
        "communicate single vel yes", "units si",
        "region reg block -0.02 0.02 -0.02 0.02 -0.02 0.02 units box", "create_box 1 reg",
        "neighbor 0.0005 bin", "neigh_modify delay 0",
        f"fix m1 all property/global youngsModulus peratomtype {E!r}",
        f"fix m2 all property/global poissonsRatio peratomtype {NU!r}",
        "fix m3 all property/global coefficientRestitution peratomtypepair 1 1.0",
        "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5",
        f"pair_style gran model {model} tangential history" + (f" surface {surface}" if surface else ""),
        "pair_coeff * *", f"timestep {DT!r}",
    ]
    for k, b in enumerate(bodies, start=1):
        x = b["x"]
        lines.append(f"create_atoms 1 single {x[0]!r} {x[1]!r} {x[2]!r}")
        if atom_style == "superquadric":
            s, (n1, n2), q = b["shape"], b["block"], b["q"]
            lines.append(f"set atom {k} type 1 shape {s[0]!r} {s[1]!r} {s[2]!r} blockiness {n1!r} {n2!r} "
                         f"density {RHO!r} quat_direct {q[0]!r} {q[1]!r} {q[2]!r} {q[3]!r}")
        else:
            lines.append(f"set atom {k} type 1 diameter {2 * b['r']!r} density {RHO!r}")
    if vel2 is not None:
        lines.append(f"set atom 2 vx {vel2[0]!r} vy {vel2[1]!r} vz {vel2[2]!r}")
    lines += [
        "compute pgl all pair/gran/local id force delta contactPoint",
        f"dump dl all local 1 {outdir}/pairs.local c_pgl[1] c_pgl[2] c_pgl[3] c_pgl[4] c_pgl[5] c_pgl[6] c_pgl[7] c_pgl[8] c_pgl[9] c_pgl[10]",
        "dump_modify dl format \"%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"",
        f"run {nrun}",
    ]
    return "\n".join(lines) + "\n"


def run_lmp(lmp, text):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "in.deck")
        with open(path, "w") as f:
            f.write(text.replace("OUTDIR", d))
        # stdbuf: an error->one (MPI_Abort) would otherwise lose LIGGGHTS' buffered message
        p = subprocess.run(["stdbuf", "-o0", lmp, "-in", path, "-log", os.path.join(d, "log"), "-echo", "none"],
                           capture_output=True, text=True, cwd=d)
        log = open(os.path.join(d, "log")).read() if os.path.exists(os.path.join(d, "log")) else ""
        if p.returncode != 0 or "ERROR" in log:
            with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "failed_deck.in"), "w") as f:
                f.write(text)
            sys.exit(f"LIGGGHTS failed:\n{log[-1500:]}\n{p.stdout[-1500:]}\n{p.stderr[-800:]}")
        rows = []
        cur_step, in_items = None, False
        for line in open(os.path.join(d, "pairs.local")):
            if line.startswith("ITEM: TIMESTEP"):
                in_items, cur_step = False, "next"
                continue
            if cur_step == "next":
                cur_step = int(line)
                continue
            if line.startswith("ITEM: ENTRIES"):
                in_items = True
                continue
            if line.startswith("ITEM"):
                in_items = False
                continue
            if in_items:
                rows.append((cur_step, [float(v) for v in line.split()]))
        return rows


def last_entry(rows):
    if not rows:
        sys.exit("LIGGGHTS reported no contact")
    step = max(s for s, _ in rows)
    e = [r for s, r in rows if s == step]
    if len(e) != 1:
        sys.exit(f"expected one contact, got {len(e)}")
    return e[0]


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def main():
    lmp, curvdem, out = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    dists = place(curvdem)
    cont = curvdem_eval(curvdem, "contact", contact_rows(CASES, dists), CONTACT_HDR)
    # LIGGGHTS passes: run 0 for Fn, en, delta; run 1 for ks
    res = []
    for c, d, cc in zip(CASES, dists, cont):
        name, si, bi, qi, sj, bj, qj, u, _ = c
        n = math.sqrt(sum(x * x for x in u))
        bodies = [dict(x=(0.0, 0.0, 0.0), shape=si, block=bi, q=qi),
                  dict(x=tuple(d * x / n for x in u), shape=sj, block=bj, q=qj)]
        r0 = last_entry(run_lmp(lmp, deck("curvdem", "superquadric", "superquadric", bodies, None, 0, "OUTDIR")))
        F = r0[3:6]
        Fn_L = norm(F)
        en = [x / Fn_L for x in F]               # force on atom 1: from j to i
        delta_L = r0[6]
        rh = last_entry(run_lmp(lmp, deck("hertz", "superquadric", "superquadric", bodies, None, 0, "OUTDIR")))
        Fn_H = norm(rh[3:6])
        # tangential: v_t perpendicular to en_L
        a = [1.0, 0.0, 0.0] if abs(en[0]) < 0.9 else [0.0, 1.0, 0.0]
        dot = sum(x * y for x, y in zip(a, en))
        t = [x - dot * y for x, y in zip(a, en)]
        tn = norm(t)
        t = [x / tn for x in t]
        r1 = last_entry(run_lmp(lmp, deck("curvdem", "superquadric", "superquadric", bodies, [VT * x for x in t], 1, "OUTDIR")))
        F1 = r1[3:6]
        Fn1 = sum(x * y for x, y in zip(F1, en))
        Ft = norm([x - Fn1 * y for x, y in zip(F1, en)])
        res.append(dict(case=name, cc=cc, Fn_L=Fn_L, en=en, delta_L=delta_L, Fn_H=Fn_H, Ft=Ft,
                        cp=r0[7:10]))
    hm_hdr = ["rho1_i", "rho2_i", "rho1_j", "rho2_j", "omega", "delta", "G_i", "nu_i", "G_j", "nu_j"]
    def hm(delta_key):
        rows = []
        for r in res:
            cc = r["cc"]
            dl = r["delta_L"] if delta_key == "L" else float(cc["delta"])
            rows.append([float(cc[k]) for k in hm_hdr[:5]] + [dl, G, NU, G, NU])
        return curvdem_eval(curvdem, "hm", rows, hm_hdr)
    hmL, hmC = hm("L"), hm("C")
    fields = ["case", "delta_C", "delta_L", "delta_ratio", "normal_angle_deg", "Fn_L", "Fn_CL", "Fn_C", "Fn_H",
              "rel_L_vs_CL", "rel_L_vs_C", "rel_H_vs_C", "ks_L", "ks_CL", "rel_ks", "ft_increments"]
    table = []
    for r, a, b in zip(res, hmL, hmC):
        cc = r["cc"]
        nC = [float(cc["nx"]), float(cc["ny"]), float(cc["nz"])]   # i -> j
        cosang = -sum(x * y for x, y in zip(nC, r["en"]))
        ang = math.degrees(math.acos(max(-1.0, min(1.0, cosang))))
        ks_CL = float(a["ks"])
        # shear history after `run 1` holds n increments v_t dt; n is read off the ratio
        ratio = r["Ft"] / (ks_CL * VT * DT)
        nincr = max(1, round(ratio))
        ks_L = r["Ft"] / (nincr * VT * DT)
        row = dict(case=r["case"], delta_C=float(cc["delta"]), delta_L=r["delta_L"],
                   delta_ratio=r["delta_L"] / float(cc["delta"]), normal_angle_deg=ang,
                   Fn_L=r["Fn_L"], Fn_CL=float(a["Fn"]), Fn_C=float(b["Fn"]), Fn_H=r["Fn_H"],
                   rel_L_vs_CL=r["Fn_L"] / float(a["Fn"]) - 1.0, rel_L_vs_C=r["Fn_L"] / float(b["Fn"]) - 1.0,
                   rel_H_vs_C=r["Fn_H"] / float(b["Fn"]) - 1.0, ks_L=ks_L, ks_CL=ks_CL,
                   rel_ks=ks_L / ks_CL - 1.0, ft_increments=nincr)
        table.append(row)
    with open(os.path.join(out, "pairs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for row in table:
            w.writerow({k: (f"{v:.10e}" if isinstance(v, float) else v) for k, v in row.items()})

    # spheres: model curvdem vs model hertz, atom_style sphere, surface default
    srows = []
    for name, ri, rj, dd in [("equal", 1e-3, 1e-3, 1e-6), ("unequal", 1e-3, 2.5e-3, 3e-6), ("deep", 1.5e-3, 0.7e-3, 2e-5)]:
        u = (0.6, 0.0, 0.8)
        dist = ri + rj - dd
        bodies = [dict(x=(0.0, 0.0, 0.0), r=ri), dict(x=(dist * u[0], 0.0, dist * u[2]), r=rj)]
        vt = (-VT * 0.8, 0.0, VT * 0.6)
        out_s = {}
        for model in ("curvdem", "hertz"):
            f0 = last_entry(run_lmp(lmp, deck(model, None, "sphere", bodies, None, 0, "OUTDIR")))
            f1 = last_entry(run_lmp(lmp, deck(model, None, "sphere", bodies, vt, 1, "OUTDIR")))
            F1 = f1[3:6]
            fn1 = sum(x * y for x, y in zip(F1, u))
            out_s[model] = (norm(f0[3:6]), norm([x - fn1 * y for x, y in zip(F1, u)]))
        fc, fh = out_s["curvdem"], out_s["hertz"]
        srows.append(dict(case=name, R_i=ri, R_j=rj, delta=dd, Fn_curvdem=fc[0], Fn_hertz=fh[0],
                          rel_Fn=fc[0] / fh[0] - 1.0, Ft_curvdem=fc[1], Ft_hertz=fh[1], rel_Ft=fc[1] / fh[1] - 1.0))
    with open(os.path.join(out, "spheres.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(srows[0].keys()))
        w.writeheader()
        for row in srows:
            w.writerow({k: (f"{v:.17e}" if isinstance(v, float) else v) for k, v in row.items()})

    print("superellipsoid pairs:")
    for row in table:
        print(f"  {row['case']:24s} dL/dC-1={row['delta_ratio'] - 1:+.3e} angle={row['normal_angle_deg']:.2e} deg "
              f"L/CL-1={row['rel_L_vs_CL']:+.3e} L/C-1={row['rel_L_vs_C']:+.3e} H/C-1={row['rel_H_vs_C']:+.3e} "
              f"ks L/CL-1={row['rel_ks']:+.3e} (n={row['ft_increments']})")
    print("spheres (curvdem / hertz - 1):")
    for row in srows:
        print(f"  {row['case']:8s} Fn {row['rel_Fn']:+.3e}  Ft {row['rel_Ft']:+.3e}")


    # Tolerances (measured here: Fn 3.3e-4, ks 1.3e-3, spheres 2.2e-15): the LIGGGHTS contact
    # definition (line-intersection overlap, not the common normal) moves Fn by O(1e-4) at
    # delta/size <= 5e-3. A swapped exponent mapping (eps1 = 2/n1) changes mixed_3_6 by 4e2x.
    FN_REL, KS_REL, SPHERE_REL = 1e-3, 5e-3, 1e-14
    bad = [f"{r['case']}: Fn {r['rel_L_vs_C']:+.3e}" for r in table if abs(r["rel_L_vs_C"]) > FN_REL]
    bad += [f"{r['case']}: ks {r['rel_ks']:+.3e}" for r in table if abs(r["rel_ks"]) > KS_REL]
    bad += [f"sphere {r['case']}: Fn {r['rel_Fn']:+.3e} Ft {r['rel_Ft']:+.3e}" for r in srows
            if abs(r["rel_Fn"]) > SPHERE_REL or abs(r["rel_Ft"]) > SPHERE_REL]
    if bad:
        sys.exit("outside tolerance (Fn 1e-3, ks 5e-3, spheres 1e-14): " + "; ".join(bad))
    print("all within tolerance (Fn 1e-3, ks 5e-3 vs curvdem; spheres 1e-14 vs hertz)")


if __name__ == "__main__":
    main()
