"""Fig. 8 quantities from the contact snapshots of `curvdem triaxial`.

    python3 fn_fractions.py DIR > fn_fractions.csv

Per snapshot DIR/G<i>-<model>-<loading>_{start,end}_contacts.csv: the number of contacts carrying
a normal force, the mean normal force <fn>, the fractions of weak (fn < 0.1 <fn>) and strong
(fn > 2 <fn>) contacts, and max fn / <fn>. The paper's Fig. 8 reading: LS1 follows HM except
for fn < 0.1 <fn> at the start of shear.
"""
import csv, glob, os, statistics, sys

def main(d):
    w = csv.writer(sys.stdout)
    w.writerow(['snapshot', 'contacts', 'mean_fn_N', 'weak_fraction', 'strong_fraction', 'max_over_mean'])
    for f in sorted(glob.glob(os.path.join(d, 'G[123]-*_contacts.csv'))):
        fn = [float(r['fn']) for r in csv.DictReader(open(f)) if float(r['fn']) > 0.0]
        if not fn:
            continue
        m = statistics.fmean(fn)
        w.writerow([os.path.basename(f)[:-len('_contacts.csv')], len(fn), f"{m:.4f}",
                    f"{sum(x < 0.1 * m for x in fn) / len(fn):.3f}",
                    f"{sum(x > 2.0 * m for x in fn) / len(fn):.3f}", f"{max(fn) / m:.2f}"])

if __name__ == '__main__':
    main(sys.argv[1])
