"""HM against LS1 and LS2 from the shear records of `curvdem triaxial` (one directory per group).

    python3 compare.py DIR_G2 DIR_G3 ... > models.csv

Per specimen: e0, e0_interior, Z0, <fn>0, <Kn>0, <ks>0/<Kn>0 (first record); q/p at
eps_z = 0.0002, 0.0005, 0.001, 0.002, 0.005 (Fig. 5, linear interpolation between records); peak q/p and its
eps_z; q/p, eps_v, Z, zeta_s, zeta_w averaged over the last 20 % of the strain range; the
minimum eps_v (largest contraction); the final eps_z.
"""
import csv, glob, os, sys

def interp(rows, x, key='ez'):
    """q/p at rows[i][key] = x, linear between records; NaN outside the records."""
    for a, b in zip(rows, rows[1:]):
        if a[key] <= x <= b[key]:
            t = 0.0 if b[key] == a[key] else (x - a[key]) / (b[key] - a[key])
            return a['qp'] + t * (b['qp'] - a['qp'])
    return float('nan')

def specimens(d):
    """(specimen, records) of each `*-compression.csv` in DIR d, in name order: every field a
    float but `phase` and blanks, kept as text; files without records left out."""
    for f in sorted(glob.glob(os.path.join(d, '*-compression.csv'))):
        rows = [{k: (float(v) if k != 'phase' and v != '' else v) for k, v in r.items()} for r in csv.DictReader(open(f))]
        if rows:
            yield os.path.basename(f).replace('-compression.csv', ''), rows

def main(dirs):
    w = csv.writer(sys.stdout)
    w.writerow(['specimen', 'e0', 'e0_interior', 'z0', 'fn0_N', 'kn0_N_per_m', 'ks0_over_kn0', 'qp_at_0.0002', 'qp_at_0.0005', 'qp_at_0.001', 'qp_at_0.002', 'qp_at_0.005',
                'peak_qp', 'ez_at_peak', 'qp_tail', 'ev_tail', 'ev_min', 'z_tail', 'zeta_s_tail', 'zeta_w_tail', 'ez_final', 'records'])
    for d in dirs:
        for spec, rows in specimens(d):
            r0 = rows[0]
            ezf = rows[-1]['ez']
            tail = [r for r in rows if r['ez'] >= 0.8 * ezf]
            mean = lambda k: sum(r[k] for r in tail) / len(tail)
            peak = max(rows, key=lambda r: r['qp'])
            w.writerow([spec, f"{r0['e']:.4f}", f"{r0['e_interior']:.4f}" if r0.get('e_interior', '') != '' else '', f"{r0['z']:.3f}", f"{r0['mean_fn']:.4f}",
                        f"{r0['mean_kn']:.3e}", f"{r0['mean_ks'] / r0['mean_kn']:.3f}",
                        f"{interp(rows, 0.0002):.3f}", f"{interp(rows, 0.0005):.3f}", f"{interp(rows, 0.001):.3f}", f"{interp(rows, 0.002):.3f}", f"{interp(rows, 0.005):.3f}",
                        f"{peak['qp']:.3f}", f"{peak['ez']:.4f}", f"{mean('qp'):.3f}", f"{mean('ev'):.4f}", f"{min(r['ev'] for r in rows):.4f}",
                        f"{mean('z'):.3f}", f"{mean('zeta_s'):.3f}", f"{mean('zeta_w'):.3f}", f"{ezf:.4f}", len(rows)])

if __name__ == '__main__':
    main(sys.argv[1:])
