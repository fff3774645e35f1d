"""Independent check of `curvdem::lab::measures::interior_void_ratio` on a saved sphere packing.

Reads a `*.world.json` checkpoint of spheres, takes the sub-box `m` d50 in from every wall and
integrates each straddling sphere's volume inside it by Gauss-Legendre quadrature in x and y of
the z-chord clipped to the sub-box (no lattice, no code shared with the Rust measure).

    python3 check_interior.py WORLD.json [margin_in_d50 ...]
"""
import json, sys
import numpy as np

def main(path, margins):
    w = json.load(open(path))
    pos = np.array([[p['x'], p['y'], p['z']] for p in w['pos']])
    r = np.array(w['radius'])
    off = [wl['plane']['offset'] for wl in w['walls']]
    lo = np.array([off[0], off[2], off[4]]); hi = -np.array([off[1], off[3], off[5]])
    vol = 4.0 / 3.0 * np.pi * r ** 3
    d = 2 * r
    order = np.argsort(d); cum = np.cumsum(vol[order])
    d50 = d[order][np.searchsorted(cum, 0.5 * cum[-1])]
    gx, gw = np.polynomial.legendre.leggauss(400)
    for m in margins:
        a, b = lo + m * d50, hi - m * d50
        vs = 0.0
        for c, ri, vi in zip(pos, r, vol):
            if np.all(c - ri >= a) and np.all(c + ri <= b):
                vs += vi; continue
            if np.any(c + ri <= a) or np.any(c - ri >= b):
                continue
            x0, x1 = max(a[0], c[0] - ri), min(b[0], c[0] + ri)
            y0, y1 = max(a[1], c[1] - ri), min(b[1], c[1] + ri)
            x = 0.5 * (x1 - x0) * gx + 0.5 * (x1 + x0); wx = 0.5 * (x1 - x0) * gw
            y = 0.5 * (y1 - y0) * gx + 0.5 * (y1 + y0); wy = 0.5 * (y1 - y0) * gw
            X, Y = np.meshgrid(x, y, indexing='ij')
            h2 = ri * ri - (X - c[0]) ** 2 - (Y - c[1]) ** 2
            h = np.sqrt(np.clip(h2, 0, None))
            chord = np.clip(np.minimum(b[2], c[2] + h) - np.maximum(a[2], c[2] - h), 0, None)
            vs += wx @ chord @ wy
        sub = np.prod(b - a)
        print(f"{path}: margin {m} d50 = {m * d50 * 1e3:.4f} mm, e_interior = {sub / vs - 1:.5f}")

if __name__ == '__main__':
    main(sys.argv[1], [float(x) for x in sys.argv[2:]] or [1.0])
