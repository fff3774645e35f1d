//! The sparse symmetric solve of the contact network: a compressed-column matrix of the
//! whole network, and faer's simplicial sparse Cholesky (`sparse::linalg::cholesky`,
//! approximate-minimum-degree ordering) of its free block, with the count of its free modes.
//!
//! **Free modes.** The network's stiffness is a sum of positive semi-definite contact terms,
//! so the free block is positive semi-definite: Cholesky, never LU. It is first scaled to unit
//! diagonal (`D K D`, `D = diag(K_ii^{-1/2})`), so that translations (N/m) and rotations
//! (N m) compare. In exact arithmetic a positive semi-definite matrix's Cholesky meets a zero
//! pivot exactly once per dimension of its null space (the rest of that column vanishes with
//! it); a pivot at or below [`crate::stiffness::FREE_MODE_PIVOT`] of the unit diagonal is
//! counted as a free mode (faer's dynamic regularisation count), and any count > 0 is an
//! error naming it, never a NaN.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::amd;
use faer::sparse::linalg::cholesky::simplicial;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, MatMut, Par};

/// A square sparse matrix in compressed columns, both triangles stored, entries of each
/// column sorted by row.
#[derive(Clone, Debug)]
pub(crate) struct Csc {
    pub n: usize,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
    pub val: Vec<f64>,
}

impl Csc {
    /// From `(row, col, value)` entries; duplicates are summed in the order given
    /// (deterministic).
    pub fn from_entries(n: usize, mut e: Vec<(usize, usize, f64)>) -> Csc {
        // stable: equal (col, row) keep their insertion order, so sums are reproducible
        e.sort_by_key(|&(r, c, _)| (c, r));
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::with_capacity(e.len());
        let mut val: Vec<f64> = Vec::with_capacity(e.len());
        let mut last: Option<(usize, usize)> = None;
        for (r, c, v) in e {
            if last == Some((r, c)) {
                *val.last_mut().expect("an entry precedes") += v;
            } else {
                row_idx.push(r);
                val.push(v);
                col_ptr[c + 1] += 1;
                last = Some((r, c));
            }
        }
        for c in 0..n {
            col_ptr[c + 1] += col_ptr[c];
        }
        Csc { n, col_ptr, row_idx, val }
    }

    /// `K x`.
    pub fn mul(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n];
        for c in 0..self.n {
            let xc = x[c];
            if xc == 0.0 {
                continue;
            }
            for p in self.col_ptr[c]..self.col_ptr[c + 1] {
                y[self.row_idx[p]] += self.val[p] * xc;
            }
        }
        y
    }

    /// The diagonal.
    pub fn diagonal(&self) -> Vec<f64> {
        let mut d = vec![0.0; self.n];
        for c in 0..self.n {
            for p in self.col_ptr[c]..self.col_ptr[c + 1] {
                if self.row_idx[p] == c {
                    d[c] = self.val[p];
                }
            }
        }
        d
    }
}

/// What the factorisation found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SolveInfo {
    /// Pivots at or below the free-mode threshold (the dimension of the null space).
    pub free_modes: usize,
    /// Smallest pivot of the unit-diagonal matrix (a conditioning indicator: ≈ 1/cond).
    pub min_pivot: f64,
    /// `max |K_ff x − b| / max |b|` of the solution.
    pub residual: f64,
    /// Non-zeros of the Cholesky factor.
    pub factor_nnz: usize,
}

/// Solves `K_ff x = b` for the degrees of freedom `free` (indices into `k`) and each load `b`
/// of `bs` (given on `free` in the same order), with one factorisation. Returns the `x` on
/// `free` and the factorisation's findings (the residual: the largest over the loads), or a
/// message from the solver.
///
/// A free-mode pivot is replaced by 1 (faer's dynamic regularisation): the factor is then of
/// `K + Σ c_k e_k e_kᵀ`, and for a load `b` orthogonal to the null space (`vᵀ b = 0`) its
/// solution has `x_k = 0` and solves `K x = b` exactly (multiply by `vᵀ`); a load that
/// excites a free mode shows as a residual of the order of `b`.
pub(crate) fn solve_free(k: &Csc, free: &[usize], bs: &[Vec<f64>], pivot_tol: f64) -> Result<(Vec<Vec<f64>>, SolveInfo), String> {
    let m = free.len();
    let mut local = vec![usize::MAX; k.n];
    for (l, &g) in free.iter().enumerate() {
        local[g] = l;
    }
    let diag = k.diagonal();
    // D = diag(K_ii^{-1/2}); every free DOF has K_ii > 0 (the caller drops the others)
    let s: Vec<f64> = free.iter().map(|&g| 1.0 / diag[g].sqrt()).collect();
    // the upper triangle of D K_ff D, in local indices
    let mut upper: Vec<(usize, usize, f64)> = Vec::new();
    for (lc, &gc) in free.iter().enumerate() {
        for p in k.col_ptr[gc]..k.col_ptr[gc + 1] {
            let lr = local[k.row_idx[p]];
            if lr != usize::MAX && lr <= lc {
                upper.push((lr, lc, s[lr] * k.val[p] * s[lc]));
            }
        }
    }
    let err = |e: &dyn std::fmt::Debug| format!("sparse Cholesky: {e:?}");
    let trip = |v: &[(usize, usize, f64)]| v.iter().map(|&(r, c, x)| Triplet::new(r, c, x)).collect::<Vec<_>>();
    let a = match SparseColMat::<usize, f64>::try_new_from_triplets(m, m, &trip(&upper)) {
        Ok(a) => a,
        Err(e) => return Err(err(&e)),
    };
    let nnz = a.compute_nnz();
    // fill-reducing ordering: perm[new] = old, perm_inv[old] = new
    let mut perm = vec![0usize; m];
    let mut perm_inv = vec![0usize; m];
    {
        let mut mem = match MemBuffer::try_new(amd::order_scratch::<usize>(m, nnz)) { Ok(x) => x, Err(e) => return Err(err(&e)) };
        if let Err(e) = amd::order(&mut perm, &mut perm_inv, a.symbolic(), amd::Control::default(), MemStack::new(&mut mem)) {
            return Err(err(&e));
        }
    }
    let permuted: Vec<(usize, usize, f64)> = upper
        .iter()
        .map(|&(r, c, x)| {
            let (r, c) = (perm_inv[r], perm_inv[c]);
            (r.min(c), r.max(c), x)
        })
        .collect();
    let ap = match SparseColMat::<usize, f64>::try_new_from_triplets(m, m, &trip(&permuted)) {
        Ok(a) => a,
        Err(e) => return Err(err(&e)),
    };
    let symbolic = {
        let req = StackReq::any_of(&[simplicial::prefactorize_symbolic_cholesky_scratch::<usize>(m, nnz), simplicial::factorize_simplicial_symbolic_cholesky_scratch::<usize>(m)]);
        let mut mem = match MemBuffer::try_new(req) { Ok(x) => x, Err(e) => return Err(err(&e)) };
        let stack = MemStack::new(&mut mem);
        let mut etree = vec![0isize; m];
        let mut col_counts = vec![0usize; m];
        simplicial::prefactorize_symbolic_cholesky(&mut etree, &mut col_counts, ap.symbolic(), stack);
        // SAFETY: `etree` was filled by `prefactorize_symbolic_cholesky` just above.
        match simplicial::factorize_simplicial_symbolic_cholesky(ap.symbolic(), unsafe { simplicial::EliminationTreeRef::from_inner(&etree) }, &col_counts, stack) {
            Ok(s) => s,
            Err(e) => return Err(err(&e)),
        }
    };
    let req = StackReq::all_of(&[simplicial::factorize_simplicial_numeric_llt_scratch::<usize, f64>(m), symbolic.solve_in_place_scratch::<f64>(1)]);
    let mut mem = match MemBuffer::try_new(req) { Ok(x) => x, Err(e) => return Err(err(&e)) };
    let stack = MemStack::new(&mut mem);
    let mut l_values = vec![0.0f64; symbolic.len_val()];
    let reg = LltRegularization { dynamic_regularization_delta: 1.0, dynamic_regularization_epsilon: pivot_tol };
    let info = match simplicial::factorize_simplicial_numeric_llt::<usize, f64>(&mut l_values, ap.as_ref(), reg, &symbolic, stack) {
        Ok(i) => i,
        Err(e) => return Err(err(&e)),
    };
    // the first entry of each column of the simplicial factor is its diagonal, sqrt(pivot)
    let cp = symbolic.col_ptr();
    let min_pivot = (0..m).map(|c| l_values[cp[c]] * l_values[cp[c]]).fold(f64::INFINITY, f64::min);
    let mut found = SolveInfo { free_modes: info.dynamic_regularization_count, min_pivot, residual: f64::NAN, factor_nnz: l_values.len() };
    let llt = simplicial::SimplicialLltRef::<'_, usize, f64>::new(&symbolic, &l_values);
    let mut xs = Vec::with_capacity(bs.len());
    let mut residual = 0.0f64;
    for b in bs {
        let mut y = vec![0.0f64; m];
        for l in 0..m {
            y[perm_inv[l]] = s[l] * b[l];
        }
        llt.solve_in_place_with_conj(Conj::No, MatMut::from_column_major_slice_mut(&mut y, m, 1), Par::Seq, stack);
        let x: Vec<f64> = (0..m).map(|l| s[l] * y[perm_inv[l]]).collect();
        // residual on the unscaled system
        let mut xf = vec![0.0; k.n];
        for (l, &g) in free.iter().enumerate() {
            xf[g] = x[l];
        }
        let kx = k.mul(&xf);
        let bmax = b.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let rmax = free.iter().enumerate().fold(0.0f64, |a, (l, &g)| a.max((kx[g] - b[l]).abs()));
        residual = residual.max(if bmax > 0.0 { rmax / bmax } else { rmax });
        xs.push(x);
    }
    found.residual = residual;
    Ok((xs, found))
}
