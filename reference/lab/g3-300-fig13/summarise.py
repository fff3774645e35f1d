"""Fig. 13 quantities from the shear records of `curvdem triaxial --loading extension,constant-b`.

    python3 summarise.py DIR [DIR ...] > fig13.csv

Per record file DIR/G3-*-{compression,extension,constant-b}.csv (the compression records of the
same specimens for comparison): q/p at |eps_z| = 0.02, 0.05, 0.1, 0.5 % (linear
interpolation between records); peak q/p and its |eps_z|; q/p and eps_v averaged over the last
20 % of the strain range; the minimum and final eps_v; the intermediate principal stress ratio
b over |eps_z| >= 0.1 % (after the start-up transient) as mean, standard deviation, min and max,
both from the contact stress (record column b) and from the wall stresses,
b_wall = (s_x - s_y)/(s_z - s_y) for constant-b (x walls are the servo-controlled sigma_2) and
(s_2 - s_3)/(s_1 - s_3) of the sorted wall stresses otherwise.
"""
import csv, glob, os, statistics, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'nonspherical'))
from compare import interp  # noqa: E402

LEVELS = (0.0002, 0.0005, 0.001, 0.005)
B_FROM = 0.001  # |eps_z| from which b is summarised (the servo needs a few records to settle)

def b_wall(r, loading):
    if loading == 'constant-b':
        return (r['sx'] - r['sy']) / (r['sz'] - r['sy']) if r['sz'] != r['sy'] else float('nan')
    s = sorted((r['sx'], r['sy'], r['sz']), reverse=True)
    return (s[1] - s[2]) / (s[0] - s[2]) if s[0] != s[2] else float('nan')

def stats(v):
    if not v:
        return ['', '', '', '']
    return [f"{statistics.fmean(v):.3f}", f"{statistics.pstdev(v):.3f}", f"{min(v):.3f}", f"{max(v):.3f}"]

def main(dirs):
    w = csv.writer(sys.stdout)
    w.writerow(['specimen', 'loading', 'e0'] + [f'qp_at_{x}' for x in LEVELS] +
               ['peak_qp', 'abs_ez_at_peak', 'qp_tail', 'ev_tail', 'ev_min', 'ev_final', 'abs_ez_final',
                'b_mean', 'b_sd', 'b_min', 'b_max', 'b_wall_mean', 'b_wall_sd', 'b_wall_min', 'b_wall_max', 'records'])
    files = []
    for d in dirs:
        files += sorted(glob.glob(os.path.join(d, 'G3-*-*.csv')))
    for f in files:
        base = os.path.basename(f)[:-4]
        parts = base.split('-', 2)
        if len(parts) != 3 or parts[2] not in ('compression', 'extension', 'constant-b'):
            continue
        spec, loading = '-'.join(parts[:2]), parts[2]
        rows = [{k: (float(v) if k != 'phase' and v != '' else v) for k, v in r.items()} for r in csv.DictReader(open(f))]
        if not rows:
            continue
        for r in rows:
            r['aez'] = abs(r['ez'])
        ezf = rows[-1]['aez']
        tail = [r for r in rows if r['aez'] >= 0.8 * ezf]
        peak = max(rows, key=lambda r: r['qp'])
        late = [r for r in rows if r['aez'] >= B_FROM]
        w.writerow([spec, loading, f"{rows[0]['e']:.4f}"] + [f"{interp(rows, x, 'aez'):.3f}" for x in LEVELS] +
                   [f"{peak['qp']:.3f}", f"{peak['aez']:.4f}", f"{statistics.fmean(r['qp'] for r in tail):.3f}",
                    f"{statistics.fmean(r['ev'] for r in tail):.4f}", f"{min(r['ev'] for r in rows):.4f}", f"{rows[-1]['ev']:.4f}", f"{ezf:.4f}"] +
                   stats([r['b'] for r in late]) + stats([b_wall(r, loading) for r in late]) + [len(rows)])

if __name__ == '__main__':
    main(sys.argv[1:])
