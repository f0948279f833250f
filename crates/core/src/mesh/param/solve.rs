//! Sparse linear systems of the parametrization: a row-compressed matrix,
//! BiCGSTAB with a Jacobi preconditioner (no_std, any matrix the spring
//! model makes), and, with the `sparse` feature, faer's sparse Cholesky
//! and LU factorizations.

use alloc::vec;
use alloc::vec::Vec;
use glam::DVec3;

use crate::error::{Error, Result};

/// How the sparse systems are solved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Solver {
    /// A sparse direct factorization (faer: Cholesky for a symmetric
    /// system, falling back to LU; LU otherwise). Needs the `sparse`
    /// feature.
    Direct,
    /// BiCGSTAB with a Jacobi preconditioner, until the residual is below
    /// `tol` times the right-hand side (or `max_iterations`).
    Iterative {
        /// The relative residual to reach.
        tol: f64,
        /// The most iterations.
        max_iterations: usize,
    },
}

impl Default for Solver {
    /// [`Solver::Direct`] with the `sparse` feature, otherwise
    /// [`Solver::Iterative`] to `1e-12` in at most 20,000 iterations.
    fn default() -> Self {
        if cfg!(feature = "sparse") {
            Solver::Direct
        } else {
            Solver::Iterative {
                tol: 1e-12,
                max_iterations: 20_000,
            }
        }
    }
}

/// A square matrix in compressed rows.
#[derive(Clone, Debug, Default)]
pub(crate) struct Csr {
    pub(crate) n: usize,
    pub(crate) start: Vec<usize>,
    pub(crate) col: Vec<u32>,
    pub(crate) val: Vec<f64>,
    pub(crate) diag: Vec<f64>,
}

impl Csr {
    fn mul(&self, x: &[f64], y: &mut [f64]) {
        for (r, yr) in y.iter_mut().enumerate() {
            let mut s = 0.0;
            for k in self.start[r]..self.start[r + 1] {
                s += self.val[k] * x[self.col[k] as usize];
            }
            *yr = s;
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    crate::math::sqrt(dot(a, a))
}

/// BiCGSTAB on `a x = b` with the Jacobi preconditioner, from `x = 0`.
fn bicgstab(a: &Csr, b: &[f64], tol: f64, max_iterations: usize) -> Result<Vec<f64>> {
    let n = a.n;
    let mut x = vec![0.0; n];
    let bn = norm(b);
    if bn == 0.0 {
        return Ok(x);
    }
    let inv: Vec<f64> = a.diag.iter().map(|d| 1.0 / d).collect();
    let mut r = b.to_vec();
    let r0 = r.clone();
    let (mut rho, mut alpha, mut omega) = (1.0, 1.0, 1.0);
    let mut v = vec![0.0; n];
    let mut p = vec![0.0; n];
    let (mut y, mut s, mut z, mut t) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut best = f64::INFINITY;
    for _ in 0..max_iterations {
        let rho1 = dot(&r0, &r);
        if rho1 == 0.0 || !rho1.is_finite() {
            break;
        }
        let beta = (rho1 / rho) * (alpha / omega);
        rho = rho1;
        for k in 0..n {
            p[k] = r[k] + beta * (p[k] - omega * v[k]);
            y[k] = p[k] * inv[k];
        }
        a.mul(&y, &mut v);
        alpha = rho / dot(&r0, &v);
        for k in 0..n {
            s[k] = r[k] - alpha * v[k];
        }
        if norm(&s) <= tol * bn {
            for k in 0..n {
                x[k] += alpha * y[k];
            }
            return Ok(x);
        }
        for k in 0..n {
            z[k] = s[k] * inv[k];
        }
        a.mul(&z, &mut t);
        omega = dot(&t, &s) / dot(&t, &t);
        for k in 0..n {
            x[k] += alpha * y[k] + omega * z[k];
            r[k] = s[k] - omega * t[k];
        }
        let rn = norm(&r);
        best = best.min(rn / bn);
        if rn <= tol * bn {
            return Ok(x);
        }
        if !rn.is_finite() || omega == 0.0 {
            break;
        }
    }
    Err(Error::ToleranceNotMet { achieved: best })
}

/// `a x = b` for each right-hand side, by `solver`; `symmetric` says `a`
/// is; `at` holds the positions of the unknowns (for the direct solver's
/// ordering).
pub(crate) fn solve(
    a: &Csr,
    rhs: &[Vec<f64>],
    symmetric: bool,
    solver: Solver,
    at: &[DVec3],
) -> Result<Vec<Vec<f64>>> {
    if a.diag.iter().any(|d| !(*d > 0.0 && d.is_finite())) {
        return Err(Error::Singular {
            what: "parametrization (an inner vertex whose weights do not sum to a positive number)",
        });
    }
    let out = match solver {
        Solver::Iterative {
            tol,
            max_iterations,
        } => {
            crate::vector::check_tolerance(tol)?;
            rhs.iter()
                .map(|b| bicgstab(a, b, tol, max_iterations))
                .collect::<Result<Vec<_>>>()?
        }
        Solver::Direct => direct(a, rhs, symmetric, at)?,
    };
    if out.iter().flatten().any(|x| !x.is_finite()) {
        return Err(Error::Singular {
            what: "parametrization",
        });
    }
    Ok(out)
}

#[cfg(feature = "sparse")]
fn direct(a: &Csr, rhs: &[Vec<f64>], symmetric: bool, at: &[DVec3]) -> Result<Vec<Vec<f64>>> {
    use faer::linalg::solvers::Solve;
    use faer::sparse::{SparseColMat, Triplet};
    let b = faer::Mat::<f64>::from_fn(a.n, rhs.len(), |i, j| rhs[j][i]);
    let singular = Error::Singular {
        what: "parametrization",
    };
    let too_large = Error::TooLarge {
        what: "sparse parametrization system",
        requested: a.val.len(),
    };
    let x = if symmetric {
        match cholesky(a, at, b.as_ref())? {
            Some(x) => x,
            // not positive definite after all: LU below
            None => return direct(a, rhs, false, at),
        }
    } else {
        let mut t = Vec::with_capacity(a.val.len());
        for r in 0..a.n {
            for k in a.start[r]..a.start[r + 1] {
                t.push(Triplet::new(r, a.col[k] as usize, a.val[k]));
            }
        }
        let m = SparseColMat::<usize, f64>::try_new_from_triplets(a.n, a.n, &t)
            .map_err(|_| too_large.clone())?;
        m.sp_lu().map_err(|_| singular.clone())?.solve(&b)
    };
    Ok((0..rhs.len())
        .map(|j| (0..a.n).map(|i| x[(i, j)]).collect())
        .collect())
}

/// The sparse Cholesky solution of the symmetric system `a` (compressed
/// rows, which are its compressed columns) for the columns of `b`, in a
/// nested-dissection order of the unknowns by their positions `at`;
/// `Ok(None)` where `a` is not positive definite.
///
/// # Errors
/// [`Error::TooLarge`] where the factor or its scratch cannot be allocated
/// (or indexed).
#[cfg(feature = "sparse")]
fn cholesky(a: &Csr, at: &[DVec3], b: faer::MatRef<'_, f64>) -> Result<Option<faer::Mat<f64>>> {
    use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
    use faer::perm::PermRef;
    use faer::sparse::linalg::cholesky::{
        CholeskySymbolicParams, SymmetricOrdering, factorize_symbolic_cholesky,
    };
    use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
    let too_large = |requested: usize| Error::TooLarge {
        what: "sparse Cholesky factor",
        requested,
    };
    let scratch = |req: StackReq| MemBuffer::try_new(req).map_err(|_| too_large(req.size_bytes()));
    let col: Vec<usize> = a.col.iter().map(|&c| c as usize).collect();
    let sym = SymbolicSparseColMatRef::new_unsorted_checked(a.n, a.n, &a.start, None, &col);
    let m = SparseColMatRef::new(sym, &a.val);
    let fwd = super::order::nested_dissection(a, at);
    let mut inv = alloc::vec![0usize; a.n];
    for (k, &v) in fwd.iter().enumerate() {
        inv[v] = k;
    }
    let perm = PermRef::new_checked(&fwd, &inv, a.n);
    // faer's symbolic errors are index overflow and allocation failure
    let symbolic = factorize_symbolic_cholesky(
        sym,
        faer::Side::Lower,
        SymmetricOrdering::Custom(perm),
        CholeskySymbolicParams::default(),
    )
    .map_err(|_| too_large(usize::MAX))?;
    let par = faer::get_global_parallelism();
    let len = symbolic.len_val();
    let mut values = Vec::new();
    values.try_reserve_exact(len).map_err(|_| too_large(len))?;
    values.resize(len, 0.0);
    let mut work = scratch(symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()))?;
    let Ok(llt) = symbolic.factorize_numeric_llt::<f64>(
        &mut values,
        m,
        faer::Side::Lower,
        Default::default(),
        par,
        MemStack::new(&mut work),
        Default::default(),
    ) else {
        return Ok(None); // a pivot that is not positive
    };
    let mut x = b.to_owned();
    let mut work = scratch(symbolic.solve_in_place_scratch::<f64>(b.ncols(), par))?;
    llt.solve_in_place_with_conj(faer::Conj::No, x.as_mut(), par, MemStack::new(&mut work));
    Ok(Some(x))
}

#[cfg(not(feature = "sparse"))]
fn direct(a: &Csr, rhs: &[Vec<f64>], symmetric: bool, at: &[DVec3]) -> Result<Vec<Vec<f64>>> {
    let _ = (a, rhs, symmetric, at);
    Err(Error::Degenerate {
        what: "direct solver (it needs the `sparse` feature; use Solver::Iterative)",
    })
}
