#!/usr/bin/env python3
"""Packing cross-check: ~300 superellipsoids, one initial state, axial compression at a
prescribed wall velocity, in LIGGGHTS + `model curvdem` and in curvdem's own loop
(`curvdem run`), plus the same LIGGGHTS deck with LIGGGHTS' own `model hertz`.

Initial state (made here, deterministic):
  1. `curvdem triaxial --group G3 --particles 300 --model HM --strain 0.0002` (seed 1): the
     consolidated G3 specimen at 100 kPa;
  2. LIGGGHTS refuses blockiness < 2, i.e. eps > 1, and G3 has eps in [0.5, 1.4]: every grain
     with eps > 1 becomes an ellipsoid (eps = 1) scaled by 3^((1-eps)/2), the largest factor
     that keeps it inside the original body (its diagonal extent), so no new overlap appears;
     a blockiness within 1e-2 of an integer is set to that integer (`snap`);
  3. `curvdem run`: 12 000 steps at 100 kPa on all six walls (servo, local damping 0.3) to
     re-consolidate that "G3 with eps <= 1" packing; its checkpoint (positions, orientations,
     shapes, walls) is the common initial state, velocities and contact histories zero.

Segment compared: the top wall (z_hi) moves inward at V_TOP (0.2 % axial strain over N_STEPS
steps), the other five walls fixed; dt = curvdem's step of the specimen; no damping in either
code (curvdem local = normal = 0; LIGGGHTS coefficientRestitution 1, which gives gamma = 0);
particle friction 0.3 with displacement history (curvdem history = "displacement", LIGGGHTS
`tangential history`); walls linear and frictionless, kn = 1e6 N/m (curvdem `law = "linear"`,
LIGGGHTS `hooke/stiffness` with `tangential no_history`, kt = gamma = 0; the glue refuses
`fix wall/gran model curvdem`). Each LIGGGHTS wall is one triangle covering its face: a plate of
two triangles double-counts a superquadric lying on their shared diagonal (three of six walls
were 7-10 % high at the same state). CROSSCHECK_WALLS=hertz instead gives curvdem `law = "hm"`
walls against LIGGGHTS `hertz ... gaussianCurvature yes curvatureLimitFactor 10` (a sphere of
radius 1/sqrt(k1 k2), capped), which differ by up to 27 % per wall at the same state.

Per record (every REC steps): the six wall forces, Z = 2 N_c / N and <f>, the mean contact-force
magnitude |fn n + fs| over particle-particle contacts, for curvdem (A), curvdem's round-off
rerun (B: particle positions scaled by 1 + 1e-12), LIGGGHTS + curvdem (L) and LIGGGHTS + hertz
(H); relative differences B/A - 1, L/A - 1, H/A - 1 in packing.csv. <f> and not <fn>: LIGGGHTS'
`compute pair/gran/local force_normal` projects the force onto the centre line, not the contact
normal, and no other output gives the normal part; at record 0 all fs = 0 and <f> = <fn>.
The same deck on 2 MPI ranks against 1: packing_mpi.csv, and the wall-clock ratio.

Tolerances (measured values in brackets; the script exits non-zero naming each one exceeded):
  TOL_PAIR90  record 0, contact by contact (the same 536 contacts in both): 90 % quantile of
              |f_L/f_A - 1| <= 2e-4 [3.9e-5; median 4.0e-6] -- the contact-definition difference
              of cross-check (a);
  TOL_PAIRMAX record 0, largest |f_L/f_A - 1| <= 3e-3 [6.0e-4]. The glue clamps each body's
              curvatures as curvdem's loop does (curvdem_regularise_curvatures, floor 0.01 /
              L_max); without it (`--variant no_bounds`, `curvatureBounds off`) the largest was
              1.4e-2: the contacts above 2e-3 all had one principal curvature near zero
              (0.02-20 1/m against ~3000 1/m, a blocky grain's face, below the floor ~25 1/m);
  TOL_F0      record 0, |<f>_L/<f>_A - 1| <= 3e-4 [3.7e-5; 2.2e-4 without the bounds];
  TOL_W0      record 0, each wall |F_L/F_A - 1| <= 2e-8 [1.9e-9]: linear walls, the same overlaps;
  TOL_F, TOL_W later records, |L/A - 1| in <f> <= 2e-2 [4.8e-3] and per wall <= 1e-2 [4.9e-3].
              The round-off rerun stays at |B/A - 1| <= 5e-8 over the whole segment, so this
              growth is not chaotic amplification but the two codes' different steps (not
              separated here: the record-0 contact differences above, LIGGGHTS' nve/superquadric
              integrator against curvdem's, LIGGGHTS' history projection against curvdem's
              rotation of it);
  TOL_MPI     2 ranks against 1 (150 / 150 grains), every record, walls and <f>: <= 5e-9 [1.0e-9].
LIGGGHTS' own `hertz` (H) is 100x outside TOL_F0 at record 0 and 5x outside TOL_F later.

Usage: crosscheck_packing.py LMP_BINARY CURVDEM_BINARY OUT_DIR [--variant NAME]
  --variant g_wrong: LIGGGHTS grains with youngsModulus from G * 1.1 (a wrong shear modulus);
  --variant no_bounds: the glue without curvdem's curvature bounds (`curvatureBounds off`);
  each writes OUT_DIR/packing_VARIANT.csv, runs only A and L, and must fail.
Writes OUT_DIR/packing.csv, OUT_DIR/packing_mpi.csv, OUT_DIR/packing_state.csv (the initial state).
"""
import csv
import gzip
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

G, NU, RHO, MU = 29e9, 0.31, 2650e6, 0.3
E = 2.0 * G * (1.0 + NU)
N_STEPS, REC = 2000, 100
STRAIN = 0.002
TOL_PAIR90, TOL_PAIRMAX, TOL_F0, TOL_W0, TOL_F, TOL_W, TOL_MPI = 2e-4, 3e-3, 3e-4, 2e-8, 2e-2, 1e-2, 5e-9
WALLS = ["xlo", "xhi", "ylo", "yhi", "zlo", "zhi"]
WALL_KN = 1e6        # N/m, the paper's wall stiffness (linear walls)
NICE = os.environ.get("CROSSCHECK_NICE", "15")   # the runs' niceness
WALL_LAW = os.environ.get("CROSSCHECK_WALLS", "linear")   # or "hertz" (see the header)
if WALL_LAW not in ("linear", "hertz"):
    sys.exit(f"CROSSCHECK_WALLS: `{WALL_LAW}` is not linear or hertz")


def wall_spec():
    if WALL_LAW == "linear":
        return f"kn = {WALL_KN!r}"
    return f'law = "hm"\nshear_modulus = {G!r}\npoisson = {NU!r}\nfriction = 0.0'


def sh(cmd, cwd):
    p = subprocess.run(["nice", "-n", NICE] + cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return p.stdout


def snap(eps):
    """LIGGGHTS' superquadric code treats a blockiness n within 1e-2 of an integer k as k
    (`Superquadric`: `isEllipsoid`, `isInteger`, `floor(n + 1e-2)`), so such a grain is another
    body there: n is set to k exactly, eps = 2/k, in both codes."""
    n = 2.0 / eps
    k = round(n)
    return 2.0 / k if abs(n - k) < 1.1e-2 else eps


def adapt(rows):
    """Rows (x, y, z, rx, ry, rz, eps1, eps2, qw, qx, qy, qz) of a curvdem specimen → rows LIGGGHTS
    accepts: eps > 1 → the inscribed ellipsoid (eps = 1, semi-axes × 3^((1-eps)/2)), then `snap`."""
    out = []
    for r in rows:
        e1, e2 = r[6], r[7]
        s = 3.0 ** ((1.0 - max(e1, e2)) / 2.0) if max(e1, e2) > 1.0 else 1.0
        out.append(r[:3] + [r[3] * s, r[4] * s, r[5] * s, snap(min(e1, 1.0)), snap(min(e2, 1.0))] + r[8:12])
    return out


def world_rows(w):
    """(rows, lo, hi) of a curvdem world (JSON `world` object): particles and the six wall planes."""
    rows = []
    for pos, q, s in zip(w["pos"], w["orient"], w["shape"]):
        s = s["Superellipsoid"]
        rows.append([pos["x"], pos["y"], pos["z"], s["rx"], s["ry"], s["rz"], s["eps1"], s["eps2"],
                     q["w"], q["x"], q["y"], q["z"]])
    off = [wl["plane"]["offset"] for wl in w["walls"]]
    return rows, [off[0], off[2], off[4]], [-off[1], -off[3], -off[5]]


def initial_state(curvdem, work, particles=300, world=None, cons_steps=12000):
    """The common initial state: the consolidated G3 specimen (`curvdem triaxial --particles
    PARTICLES`, or the curvdem world JSON file WORLD, gzip allowed), adapted (`adapt`) and
    re-consolidated by `curvdem run` (CONS_STEPS steps at 100 kPa on all six walls, servo, local
    damping 0.3). Returns (rows, lo, hi, dt)."""
    if world is None:
        sh([curvdem, "triaxial", "--group", "G3", "--particles", str(particles), "--model", "HM", "--strain", "0.0002",
            "--out", "prep"], work)
        w = json.load(open(os.path.join(work, "prep", "G3-HM.world.json")))["world"]
        rows = [[float(p[k]) for k in ("x", "y", "z", "rx", "ry", "rz", "eps1", "eps2", "qw", "qx", "qy", "qz")]
                for p in csv.DictReader(open(os.path.join(work, "prep", "G3-HM-compression_start_particles.csv")))]
        _, lo, hi = world_rows(w)
    else:
        opener = gzip.open if world.endswith(".gz") else open
        w = json.load(opener(world, "rt"))["world"]
        rows, lo, hi = world_rows(w)
    with open(os.path.join(work, "clamped.csv"), "w") as f:
        f.write("x,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz\n")
        for r in adapt(rows):
            f.write(",".join(repr(v) for v in r) + "\n")
    with open(os.path.join(work, "cons.toml"), "w") as f:
        f.write(f"""[box]\nlo = {lo!r}\nhi = {hi!r}\n[particles]\ncsv = "clamped.csv"\ndensity = {RHO!r}
[model]\nkind = "hm"\nshear_modulus = {G!r}\npoisson = {NU!r}\nfriction = {MU!r}
[damping]\nlocal = 0.3\nnormal = 0.0
[walls]\nkn = 1e6\ncontrol = {['stress:1e5'] * 6!r}\nservo_alpha = 0.5\nservo_max_velocity = 0.002\nservo_integral = 0.002
[run]\nsteps = {cons_steps}\ndt = {w['dt']!r}\ncheckpoint = "cons.ckpt.json"\ncheckpoint_every = {cons_steps}\n""".replace("'", '"'))
    sh([curvdem, "run", "--quiet", "--force", "cons.toml"], work)
    c = json.load(open(os.path.join(work, "cons.ckpt.json")))["world"]
    state, lo, hi = world_rows(c)
    return state, lo, hi, w["dt"]


def curvdem_segment(curvdem, work, name, state, lo, hi, dt, v_top, scale, n_steps=N_STEPS, rec=REC):
    d = os.path.join(work, name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "p.csv"), "w") as f:
        f.write("x,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz\n")
        for r in state:
            f.write(",".join(repr(v) for v in [r[0] * scale, r[1] * scale, r[2] * scale] + r[3:]) + "\n")
    ctrl = ["fixed"] * 5 + [f"velocity:{v_top!r}"]
    recs = []
    # record 0: `curvdem run` checkpoints only after a step, so the initial forces come from
    # one step of 1e-12 s (positions move by ~a dt^2 ~ 1e-25 m) in a scene of its own
    for k in range(n_steps // rec + 1):
        scene = "s0.toml" if k == 0 else "s.toml"
        steps, h, every = (1, 1e-12, 1) if k == 0 else (k * rec, dt, rec)
        with open(os.path.join(d, scene), "w") as f:
            f.write(f"""[box]\nlo = {lo!r}\nhi = {hi!r}\n[particles]\ncsv = "p.csv"\ndensity = {RHO!r}
[model]\nkind = "hm"\nshear_modulus = {G!r}\npoisson = {NU!r}\nfriction = {MU!r}\nhistory = "displacement"
[damping]\nlocal = 0.0\nnormal = 0.0
[walls]\n{wall_spec()}\ncontrol = {ctrl!r}
[run]\nsteps = {steps}\ndt = {h!r}\ncheckpoint = "ck{0 if k == 0 else ''}.json"\ncheckpoint_every = {every}\n""".replace("'", '"'))
        sh([curvdem, "run", "--quiet"] + (["--resume"] if k > 1 else ["--force"]) + [scene], d)
        w = json.load(open(os.path.join(d, "ck0.json" if k == 0 else "ck.json")))["world"]
        f = {(min(c["i"], c["j"]), max(c["i"], c["j"])): math.hypot(c["fn_"], *[c["fs"][a] for a in "xyz"])
             for c in w["contacts"] if c["fn_"] > 0.0}
        recs.append((k * rec, [wl["force"] for wl in w["walls"]], 2.0 * len(f) / len(state),
                     sum(f.values()) / len(f), f))
    return recs


def triangle(axis, c, lo, hi):
    """One triangle in the plane x_axis = c covering the box face with margin: a plate of two
    triangles double-counts a superquadric touching both at their shared diagonal (measured:
    three of six walls 7-10 % high at the same state). In-plane axes a < b: the base runs along b
    at a = lo_a - m, symmetric about the face centre, the apex at a = lo_a - m + 2 (L_a + 2 m);
    the x and y walls (b = z) thus extend equally above and below the specimen, so the
    simulation box (which must contain the mesh) is centred on the specimen in z and a
    1 x 1 x NP processor grid cuts the specimen, not the empty box (a box from lo - L to lo + 5 L,
    as before, put every grain on rank 0 of 2)."""
    a, b = [k for k in range(3) if k != axis]
    m = 0.25 * max(hi[k] - lo[k] for k in range(3))
    la, lb, bc = hi[a] - lo[a], hi[b] - lo[b], 0.5 * (lo[b] + hi[b])
    def v(u, w):
        p = [0.0] * 3
        p[axis], p[a], p[b] = c, u, w
        return p
    a0, h = lo[a] - m, lb + 2.0 * m
    return [v(a0, bc - h), v(a0, bc + h), v(a0 + 2.0 * (la + 2.0 * m), bc)]


def stl(tri):
    return ("solid plate\n facet normal 0 0 0\n  outer loop\n"
            + "".join("   vertex " + " ".join(repr(x) for x in p) + "\n" for p in tri)
            + "  endloop\n endfacet\nendsolid plate\n")


def liggghts_segment(lmp, work, name, state, lo, hi, dt, v_top, model, e_grain, np_=1, n_steps=N_STEPS, rec=REC, settings=""):
    d = os.path.join(work, name)
    os.makedirs(d, exist_ok=True)
    wc = [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]
    tris = [triangle(k // 2, wc[k], lo, hi) for k in range(6)]
    for wn, t in zip(WALLS, tris):
        open(os.path.join(d, f"{wn}.stl"), "w").write(stl(t))
    # the box: the mesh's extent and a margin of 5 % of it (centred on the specimen in z)
    blo = [min(p[k] for t in tris for p in t) for k in range(3)]
    bhi = [max(p[k] for t in tris for p in t) for k in range(3)]
    mg = [0.05 * (bhi[k] - blo[k]) for k in range(3)]
    s = ["atom_style superquadric", "atom_modify map array", "boundary f f f", "newton off",
         "communicate single vel yes", "units si", "hard_particles yes",
         f"processors 1 1 {np_}",
         "region reg block " + " ".join(f"{blo[k] - mg[k]!r} {bhi[k] + mg[k]!r}" for k in range(3)) + " units box",
         "create_box 2 reg", "neighbor 1e-4 bin", "neigh_modify delay 0",
         f"fix m1 all property/global youngsModulus peratomtype {e_grain!r} {E!r}",
         f"fix m2 all property/global poissonsRatio peratomtype {NU!r} {NU!r}",
         "fix m3 all property/global coefficientRestitution peratomtypepair 2 1.0 1.0 1.0 1.0",
         f"fix m4 all property/global coefficientFriction peratomtypepair 2 {MU!r} 0.0 0.0 0.0",
         f"pair_style gran model {model} tangential history surface superquadric {settings}".rstrip(), "pair_coeff * *",
         "timestep 1e-12"]
    for i, r in enumerate(state, start=1):
        s.append(f"create_atoms 1 single {r[0]!r} {r[1]!r} {r[2]!r}")
        # eps1 = 2/n2, eps2 = 2/n1
        s.append(f"set atom {i} type 1 shape {r[3]!r} {r[4]!r} {r[5]!r} blockiness {2.0 / r[7]!r} {2.0 / r[6]!r} "
                 f"density {RHO!r} quat_direct {r[8]!r} {r[9]!r} {r[10]!r} {r[11]!r}")
    for wn in WALLS:
        s.append(f"fix {wn} all mesh/surface/stress file {wn}.stl type 2")
    s.append(f"fix mz all move/mesh mesh zhi linear 0.0 0.0 {-v_top!r}")
    # the surface model's keywords after the mesh list (before it, `mesh` is refused)
    if WALL_LAW == "linear":
        s += [f"fix k1 all property/global kn peratomtypepair 2 0.0 {WALL_KN!r} {WALL_KN!r} 0.0",
              "fix k2 all property/global kt peratomtypepair 2 0.0 0.0 0.0 0.0",
              "fix k3 all property/global gamman peratomtypepair 2 0.0 0.0 0.0 0.0",
              "fix k4 all property/global gammat peratomtypepair 2 0.0 0.0 0.0 0.0",
              "fix walls all wall/gran model hooke/stiffness tangential no_history surface superquadric "
              "mesh n_meshes 6 meshes " + " ".join(WALLS)]
    else:
        s.append("fix walls all wall/gran model hertz tangential history surface superquadric mesh n_meshes 6 meshes "
                 + " ".join(WALLS) + " curvatureLimitFactor 10 gaussianCurvature yes")
    s.append("fix integr all nve/superquadric integration_scheme 1")
    s.append("variable st equal step")
    for k, wn in enumerate(WALLS):
        comp = k // 2 + 1
        s.append(f"variable F{k} equal {'-' if k % 2 == 0 else ''}f_{wn}[{comp}]")
    # ids i, j, periodic flag; the contact force (3). Not `force_normal`: it projects onto the
    # centre line (compute_pair_gran_local.cpp), which is not the contact normal of a superquadric
    s.append("compute pgl all pair/gran/local id force")
    s.append(f"dump dl all local {rec} pairs.local c_pgl[1] c_pgl[2] c_pgl[3] c_pgl[4] c_pgl[5] c_pgl[6]")
    s.append("dump_modify dl format \"%.17g %.17g %.17g %.17g %.17g %.17g\"")
    s.append("thermo_style custom step v_F0 v_F1 v_F2 v_F3 v_F4 v_F5")
    s.append("thermo_modify format float %.17g")
    # LIGGGHTS' mesh forces read 0 at a run's setup: record 0 is one step of 1e-12 s, as in
    # curvdem_segment, then the clock restarts
    s += ["thermo 1", "run 1", f"timestep {dt!r}", "reset_timestep 0", f"thermo {rec}", f"run {n_steps}"]
    open(os.path.join(d, "in.deck"), "w").write("\n".join(s) + "\n")
    cmd = ["stdbuf", "-o0", lmp, "-in", "in.deck", "-log", "log", "-echo", "none"]
    if np_ > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np_)] + cmd
    t0 = time.time()
    p = subprocess.run(["nice", "-n", NICE] + cmd, cwd=d, capture_output=True, text=True, errors="replace")
    wall = time.time() - t0
    log = open(os.path.join(d, "log")).read() if os.path.exists(os.path.join(d, "log")) else ""
    if p.returncode != 0 or "ERROR" in log:
        sys.exit(f"LIGGGHTS failed ({d}):\n{log[-1500:]}\n{p.stdout[-1500:]}\n{p.stderr[-800:]}")
    walls, block = {}, -1
    for line in log.splitlines():
        v = line.split()
        if v[:2] == ["Step", "F0"]:
            block += 1
        elif block >= 0 and len(v) == 7 and v[0].isdigit():
            st = int(v[0])
            if (block == 0 and st == 1) or (block == 1 and st > 0):
                walls[0 if block == 0 else st] = [float(x) for x in v[1:7]]
    pairs, step, mode = {}, None, None
    for line in open(os.path.join(d, "pairs.local")):
        if line.startswith("ITEM: TIMESTEP"):
            mode = "step"
            continue
        if mode == "step":
            step, mode = int(line), None
            pairs[step] = []
            continue
        if line.startswith("ITEM: ENTRIES"):
            mode = "rows"
            continue
        if line.startswith("ITEM"):
            mode = None
            continue
        if mode == "rows":
            v = [float(x) for x in line.split()]
            f = math.sqrt(v[3] ** 2 + v[4] ** 2 + v[5] ** 2)
            if f > 0.0:
                i, j = int(v[0]) - 1, int(v[1]) - 1
                pairs[step].append(((min(i, j), max(i, j)), f))
    recs = []
    for k in range(n_steps // rec + 1):
        st = k * rec
        f = dict(pairs.get(st, []))
        recs.append((st, walls[st], 2.0 * len(f) / len(state), sum(f.values()) / len(f) if f else float("nan"), f))
    return recs, wall, log


def rel(a, b):
    return a / b - 1.0 if b != 0.0 else float("nan")


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    variant = sys.argv[sys.argv.index("--variant") + 1] if "--variant" in sys.argv else None
    if variant:
        args = [a for a in args if a != variant]
    lmp, curvdem, out = [os.path.abspath(a) for a in args[:3]]
    os.makedirs(out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="packing_")
    state, lo, hi, dt = initial_state(curvdem, work)
    v_top = STRAIN * (hi[2] - lo[2]) / (N_STEPS * dt)
    with open(os.path.join(out, "packing_state.csv"), "w") as f:
        f.write("# walls lo " + " ".join(repr(x) for x in lo) + " hi " + " ".join(repr(x) for x in hi)
                + f" dt {dt!r} v_top {v_top!r}\nx,y,z,rx,ry,rz,eps1,eps2,qw,qx,qy,qz\n")
        for r in state:
            f.write(",".join(repr(v) for v in r) + "\n")
    if variant not in (None, "g_wrong", "no_bounds"):
        sys.exit(f"--variant: `{variant}` is not g_wrong or no_bounds")
    e_grain = E * 1.1 if variant == "g_wrong" else E
    settings = "curvatureBounds off" if variant == "no_bounds" else ""
    A = curvdem_segment(curvdem, work, "cA", state, lo, hi, dt, v_top, 1.0)
    Lr, tL, _ = liggghts_segment(lmp, work, "lC", state, lo, hi, dt, v_top, "curvdem", e_grain, settings=settings)
    if variant is None:
        B = curvdem_segment(curvdem, work, "cB", state, lo, hi, dt, v_top, 1.0 + 1e-12)
        Hr, tH, _ = liggghts_segment(lmp, work, "lH", state, lo, hi, dt, v_top, "hertz", e_grain)
    else:
        # a wrong variant is judged on L against A only: B and H are not run (their columns
        # repeat A and L)
        B, Hr, tH = A, Lr, 0.0
    hdr = ["step"] + [f"F_{w}_{c}" for c in "ABLH" for w in WALLS] + [f"Z_{c}" for c in "ABLH"] + [f"f_{c}" for c in "ABLH"]
    hdr += [f"d{c}_{q}" for c in "BLH" for q in WALLS + ["Z", "f"]]
    fails = []
    # record 0, contact by contact: the same contacts, and each force
    pair0 = {}
    for c, r in zip("BLH", (B[0], Lr[0], Hr[0])):
        fa, fc = A[0][4], r[4]
        if set(fa) != set(fc):
            fails.append(f"record 0 contacts of {c}: {len(set(fa) ^ set(fc))} differ from curvdem's")
        d = sorted(abs(fc[k] / fa[k] - 1.0) for k in set(fa) & set(fc))
        pair0[c] = (d[len(d) // 2], d[9 * len(d) // 10], d[-1])
        print(f"record 0, {len(d)} contacts, |f_{c}/f_A - 1|: median {d[len(d) // 2]:.2e}, 90 % {d[9 * len(d) // 10]:.2e}, max {d[-1]:.2e}")
    if pair0["L"][1] > TOL_PAIR90:
        fails.append(f"record 0 contact force, 90 % quantile over contacts: {pair0['L'][1]:.3e} > {TOL_PAIR90}")
    if pair0["L"][2] > TOL_PAIRMAX:
        fails.append(f"record 0 contact force, max over contacts: {pair0['L'][2]:.3e} > {TOL_PAIRMAX}")
    with open(os.path.join(out, "packing.csv" if not variant else f"packing_{variant}.csv"), "w") as f:
        f.write(",".join(hdr) + "\n")
        for k, (a, b, l, h) in enumerate(zip(A, B, Lr, Hr)):
            row = [a[0]] + a[1] + b[1] + l[1] + h[1] + [a[2], b[2], l[2], h[2], a[3], b[3], l[3], h[3]]
            d = {}
            for c, r in zip("BLH", (b, l, h)):
                d[c] = [rel(r[1][i], a[1][i]) for i in range(6)] + [r[2] - a[2], rel(r[3], a[3])]
                row += d[c]
            f.write(",".join(f"{v:.10g}" for v in row) + "\n")
            wl = max(abs(x) for x in d["L"][:6])
            if k == 0:
                if abs(d["L"][7]) > TOL_F0:
                    fails.append(f"record 0 <f>: {d['L'][7]:.3e} > {TOL_F0}")
                if wl > TOL_W0:
                    fails.append(f"record 0 wall force: {wl:.3e} > {TOL_W0}")
            else:
                if abs(d["L"][7]) > TOL_F:
                    fails.append(f"step {a[0]} <f>: {d['L'][7]:.3e} > {TOL_F}")
                if wl > TOL_W:
                    fails.append(f"step {a[0]} walls: {wl:.3e} > {TOL_W}")
            print(f"step {a[0]:5d}  Z {a[2]:.3f} L {l[2]:.3f}  <f> A {a[3]:.5e} L/A-1 {d['L'][7]:+.2e} B/A-1 {d['B'][7]:+.2e} "
                  f"H/A-1 {d['H'][7]:+.2e}  walls max|L/A-1| {wl:.2e} max|B/A-1| {max(abs(x) for x in d['B'][:6]):.2e} "
                  f"max|H/A-1| {max(abs(x) for x in d['H'][:6]):.2e}")
    print(f"LIGGGHTS wall time: curvdem model {tL:.1f} s, hertz {tH:.1f} s; work dir {work}")
    # the LIGGGHTS + curvdem deck on 2 MPI ranks against 1: records, and wall-clock time of
    # interleaved runs (1, 2, 1, 2 ranks)
    if variant is None:
        times = {1: [tL], 2: []}
        M = None
        for np_ in (2, 1, 2):
            r, t, _ = liggghts_segment(lmp, work, f"lM{np_}", state, lo, hi, dt, v_top, "curvdem", e_grain, np_)
            times[np_].append(t)
            if np_ == 2:
                M = r
        with open(os.path.join(out, "packing_mpi.csv"), "w") as f:
            f.write("step," + ",".join(f"dM_{w}" for w in WALLS) + ",Z_1,Z_2,dM_f\n")
            worst = 0.0
            for a, b in zip(Lr, M):
                d = [rel(b[1][i], a[1][i]) for i in range(6)] + [rel(b[3], a[3])]
                worst = max(worst, max(abs(x) for x in d))
                f.write(f"{a[0]}," + ",".join(f"{x:.6g}" for x in d[:6]) + f",{a[2]:.6g},{b[2]:.6g},{d[6]:.6g}\n")
        t1, t2 = sum(times[1]) / len(times[1]), sum(times[2]) / len(times[2])
        print(f"MPI 2 vs 1 rank: max |2/1 - 1| over records {worst:.2e}; wall clock 1 rank {t1:.1f} s, 2 ranks {t2:.1f} s "
              f"(runs {times}); speed-up {t1 / t2:.2f}, parallel efficiency {t1 / t2 / 2:.2f}")
        if worst > TOL_MPI:
            fails.append(f"2 ranks vs 1: {worst:.3e} > {TOL_MPI}")
    if fails:
        print("FAIL:\n  " + "\n  ".join(fails))
        sys.exit(1)
    shutil.rmtree(work)
    print("OK")


if __name__ == "__main__":
    main()
