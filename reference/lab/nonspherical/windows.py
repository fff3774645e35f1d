"""Means over strain windows of the shear records of `curvdem triaxial` (critical state).

    python3 windows.py DIR [LO:HI ...] > windows.csv      # default windows 0.30:0.35 0.35:0.40

Per specimen (each `*-compression.csv` in DIR) and window LO <= eps_z < HI: the number of
records, the mean and the standard deviation (one record to the next) of q/p, and the means of
eps_v, e, Z, <fn>, zeta_s, zeta_w, A_c, A_bv, A_f, <Kn> and <ks>/<Kn>. A window the records do
not reach is left out.
"""
import csv, math, sys

from compare import specimens

COLUMNS = ['ev', 'e', 'z', 'mean_fn', 'zeta_s', 'zeta_w', 'a_c', 'a_bv', 'a_f', 'mean_kn']


def main(argv):
    d = argv[0]
    windows = [tuple(float(x) for x in w.split(':')) for w in argv[1:]] or [(0.30, 0.35), (0.35, 0.40)]
    w = csv.writer(sys.stdout)
    w.writerow(['specimen', 'window', 'records', 'qp_mean', 'qp_std'] + [c + '_mean' for c in COLUMNS] + ['ks_over_kn_mean'])
    for spec, rows in specimens(d):
        for lo, hi in windows:
            sel = [r for r in rows if lo <= r['ez'] < hi]
            if not sel or rows[-1]['ez'] < hi - 1e-6:
                continue
            n = len(sel)
            mean = lambda k: sum(r[k] for r in sel) / n
            qp = mean('qp')
            sd = math.sqrt(sum((r['qp'] - qp) ** 2 for r in sel) / max(n - 1, 1))
            w.writerow([spec, f'{lo:g}-{hi:g}', n, f'{qp:.3f}', f'{sd:.3f}']
                       + [f'{mean(c):.4g}' for c in COLUMNS]
                       + [f"{sum(r['mean_ks'] / r['mean_kn'] for r in sel) / n:.3f}"])


if __name__ == '__main__':
    main(sys.argv[1:])
