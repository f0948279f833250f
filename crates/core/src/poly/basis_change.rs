//! Change of basis between monomial, Bernstein and Lagrange forms
//! (lecture §2.2.4, Thm. 2.4; chapter §6.2, eqs. 6.9-6.10).
//!
//! Every function returns the matrix `M` with `new = M · old` for the
//! coefficient columns, so [`Matrix::apply`] converts a curve.

use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::linalg::Matrix;
use crate::math::powi;
use crate::poly::binomial::{binomial, binomial_exact};
use crate::poly::blossom::elementary_symmetric;

/// The most steps one basis-change matrix may take to build: 2^26 (tens
/// of milliseconds). The matrices between the monomial and the Bernstein
/// or Lagrange forms take about `(n + 1)³` steps for `n + 1` coefficients,
/// so up to degree 405 (406 nodes); the curve conversions [`crate::BezierCurve::to_monomial`]
/// and [`crate::BezierCurve::from_monomial`] build no matrix and take
/// O(n²) at any degree.
pub const MAX_BASIS_CHANGE_WORK: usize = 1 << 26;

/// [`Error::TooLarge`] where a matrix of `size` coefficients would take
/// more than [`MAX_BASIS_CHANGE_WORK`] steps.
fn check_change_work(size: usize) -> Result<()> {
    let work = size.saturating_mul(size).saturating_mul(size);
    if work > MAX_BASIS_CHANGE_WORK {
        return Err(Error::TooLarge {
            what: "basis-change matrix (more than MAX_BASIS_CHANGE_WORK steps)",
            requested: work,
        });
    }
    Ok(())
}

/// `b = M a`: monomial coefficients `a_0..a_n` (ascending) to the Bézier
/// points over `[s, t]`. Row `i` is the blossom `f(s^(n−i), t^i)` of each
/// monomial (lecture Thm. 3.1 with eq. 2.11):
/// `M[i][k] = e_k(s^(n−i), t^i) / C(n, k)`.
///
/// ```
/// use casteljau::{poly::monomial_to_bernstein, Interval};
/// use glam::DVec2;
/// // chapter Ex. 6.3: P(t) = (1 + t + t², t³) has control points (1,0), (4/3,0), (2,0), (3,1)
/// let m = monomial_to_bernstein(3, Interval::UNIT)?;
/// let a = [DVec2::new(1.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0)];
/// let b = m.apply(&a)?;
/// assert_eq!(b[1], DVec2::new(4.0 / 3.0, 0.0));
/// assert_eq!(b[3], DVec2::new(3.0, 1.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooLarge`] past [`MAX_BASIS_CHANGE_WORK`].
pub fn monomial_to_bernstein(n: usize, interval: Interval) -> Result<Matrix> {
    check_change_work(n.saturating_add(1))?;
    let mut m = Matrix::try_zeros(n + 1, n + 1)?;
    let mut args = alloc::vec![0.0; n];
    let mut e = alloc::vec![0.0; n + 1];
    for i in 0..=n {
        for (j, a) in args.iter_mut().enumerate() {
            *a = if j < n - i {
                interval.start()
            } else {
                interval.end()
            };
        }
        elementary_symmetric(&args, &mut e);
        for k in 0..=n {
            m.set(i, k, e[k] / binomial(n, k));
        }
    }
    Ok(m)
}

/// `a = M b`: Bézier points over `[s, t]` to monomial coefficients
/// (ascending). Column `i` holds the coefficients of
/// `B_i^{Δ,n}(u) = C(n, i) (u − s)^i (t − u)^(n−i) / (t − s)^n` (lecture Def. 2.4).
///
/// ```
/// use casteljau::{poly::bernstein_to_monomial, Interval};
/// // lecture L504: (a0,a1,a2) = [[1,0,0],[-2,2,0],[1,-2,1]] (b0,b1,b2)
/// let m = bernstein_to_monomial(2, Interval::UNIT)?;
/// assert_eq!(m.as_slice(), &[1.0, 0.0, 0.0, -2.0, 2.0, 0.0, 1.0, -2.0, 1.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NumericOverflow`] if the entries overflow (very high degree on a tiny interval);
/// [`Error::TooLarge`] past [`MAX_BASIS_CHANGE_WORK`].
pub fn bernstein_to_monomial(n: usize, interval: Interval) -> Result<Matrix> {
    check_change_work(n.saturating_add(1))?;
    let (s, t) = (interval.start(), interval.end());
    let h = powi(interval.len(), n);
    let mut m = Matrix::try_zeros(n + 1, n + 1)?;
    let mut poly = alloc::vec![0.0; n + 1];
    for i in 0..=n {
        // poly = (u - s)^i (t - u)^(n-i), built factor by factor.
        poly.iter_mut().for_each(|c| *c = 0.0);
        poly[0] = 1.0;
        for f in 0..n {
            // multiply by (c0 + c1 u)
            let (c0, c1) = if f < i { (-s, 1.0) } else { (t, -1.0) };
            for k in (0..=f + 1).rev() {
                let lower = if k > 0 { poly[k - 1] * c1 } else { 0.0 };
                poly[k] = poly[k] * c0 + lower;
            }
        }
        let scale = binomial(n, i) / h;
        for k in 0..=n {
            m.set(k, i, poly[k] * scale);
        }
    }
    if m.as_slice().iter().all(|v| v.is_finite()) {
        Ok(m)
    } else {
        Err(Error::NumericOverflow {
            what: "Bernstein to monomial matrix",
        })
    }
}

/// `p = M a`: monomial coefficients to the values at `nodes` (the
/// Vandermonde matrix `M[i][k] = t_i^k`), i.e. Lagrange coefficients.
///
/// ```
/// use casteljau::poly::monomial_to_lagrange;
/// // u² at the nodes 0, 1, 2
/// let m = monomial_to_lagrange(&[0.0, 1.0, 2.0])?;
/// assert_eq!(m.apply(&[0.0, 0.0, 1.0])?, vec![0.0, 1.0, 4.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`]/[`Error::NonFinite`] for bad nodes.
pub fn monomial_to_lagrange(nodes: &[f64]) -> Result<Matrix> {
    check_nodes(nodes)?;
    let n = nodes.len();
    let mut m = Matrix::try_zeros(n, n)?;
    for (i, &t) in nodes.iter().enumerate() {
        for k in 0..n {
            m.set(i, k, powi(t, k));
        }
    }
    Ok(m)
}

/// `a = M p`: Lagrange coefficients (values at `nodes`) to monomial
/// coefficients. Column `j` holds the expanded `L_j` (lecture Def. 2.2).
///
/// ```
/// use casteljau::poly::lagrange_to_monomial;
/// // lecture L377-L385: L_1 = -4u(u-1) = 4u - 4u²
/// let m = lagrange_to_monomial(&[0.0, 0.5, 1.0])?;
/// assert_eq!([m.get(0, 1), m.get(1, 1), m.get(2, 1)], [0.0, 4.0, -4.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`], [`Error::NonFinite`], [`Error::Coincident`];
/// [`Error::TooLarge`] past [`MAX_BASIS_CHANGE_WORK`].
pub fn lagrange_to_monomial(nodes: &[f64]) -> Result<Matrix> {
    check_nodes(nodes)?;
    check_change_work(nodes.len())?;
    let n = nodes.len();
    let mut m = Matrix::try_zeros(n, n)?;
    let mut poly = alloc::vec![0.0; n];
    for j in 0..n {
        poly.iter_mut().for_each(|c| *c = 0.0);
        poly[0] = 1.0;
        let mut deg = 0;
        for (l, &tl) in nodes.iter().enumerate() {
            if l == j {
                continue;
            }
            let d = nodes[j] - tl;
            // multiply by (u - tl)/d
            for k in (0..=deg + 1).rev() {
                let lower = if k > 0 { poly[k - 1] } else { 0.0 };
                poly[k] = (lower - tl * poly[k]) / d;
            }
            deg += 1;
        }
        for k in 0..n {
            m.set(k, j, poly[k]);
        }
    }
    if m.as_slice().iter().all(|v| v.is_finite()) {
        Ok(m)
    } else {
        Err(Error::NumericOverflow {
            what: "Lagrange to monomial matrix",
        })
    }
}

/// `p = M b`: Bézier points over `interval` to the values at `nodes`,
/// `M[i][j] = B_j^{Δ,n}(t_i)` with `n = nodes.len() − 1` (chapter eq. 6.28).
///
/// ```
/// use casteljau::{poly::bernstein_to_lagrange, Interval};
/// // chapter §6.13: row i of M(n = 3) is B_j^3(i/3)
/// let m = bernstein_to_lagrange(&[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0], Interval::UNIT)?;
/// assert!((m.get(1, 0) - 8.0 / 27.0).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`], [`Error::NonFinite`], [`Error::Coincident`].
pub fn bernstein_to_lagrange(nodes: &[f64], interval: Interval) -> Result<Matrix> {
    check_nodes(nodes)?;
    let n = nodes.len() - 1;
    let mut m = Matrix::try_zeros(n + 1, n + 1)?;
    let mut row = alloc::vec![0.0; n + 1];
    for (i, &t) in nodes.iter().enumerate() {
        crate::poly::bernstein::bernstein_all_unchecked(interval.local(t), &mut row);
        for (j, v) in row.iter().enumerate() {
            m.set(i, j, *v);
        }
    }
    Ok(m)
}

/// `b = M p`: values at `nodes` to Bézier points over `interval`, the
/// inverse of [`bernstein_to_lagrange`] (chapter §6.13).
///
/// ```
/// use casteljau::{poly::lagrange_to_bernstein, Interval};
/// let m = lagrange_to_bernstein(&[0.0, 0.5, 1.0], Interval::UNIT)?;
/// // values 0, 1/4, 1 of u² give the Bézier ordinates 0, 0, 1
/// let b = m.apply(&[0.0, 0.25, 1.0])?;
/// assert!(b[1].abs() < 1e-15 && (b[2] - 1.0).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`bernstein_to_lagrange`]; [`Error::Singular`] if the system is
/// numerically singular; [`Error::TooLarge`] past
/// [`MAX_BASIS_CHANGE_WORK`] (the inverse takes O(n³)).
pub fn lagrange_to_bernstein(nodes: &[f64], interval: Interval) -> Result<Matrix> {
    check_change_work(nodes.len())?;
    bernstein_to_lagrange(nodes, interval)?.inverse()
}

/// The chapter's basis matrix `N_n` with `P(t) = T(t)·N_n·P`, where
/// `T(t) = (t^n, …, t, 1)` (highest power first, chapter eq. 6.9):
/// row `r` (power `t^(n−r)`), column `c`:
/// `C(n, c)·C(n−c, n−r−c)·(−1)^(n−r−c)` for `r + c ≤ n`, else 0 (eq. 6.10).
///
/// The extraction garbles `N5`..`N7` (chapter L232); this is the corrected form.
///
/// ```
/// let n3 = casteljau::poly::chapter_basis_matrix(3)?;
/// assert_eq!(n3.row(0), &[-1.0, 3.0, -3.0, 1.0]);
/// assert_eq!(n3.row(3), &[1.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NumericOverflow`] when an entry exceeds 2^53 and so cannot be held
/// exactly in an `f64` (from `n = 37` on).
pub fn chapter_basis_matrix(n: usize) -> Result<Matrix> {
    // Row 0 holds C(n, c): if its middle entry passes 2^53 the matrix cannot be
    // exact, so refuse before allocating. (Other entries, trinomial coefficients,
    // pass 2^53 earlier, at n = 37; the loop below reports those.)
    if binomial_exact(n, n / 2).is_none_or(|v| v > 1u128 << 53) {
        return Err(Error::NumericOverflow {
            what: "basis matrix entry",
        });
    }
    let mut m = Matrix::try_zeros(n + 1, n + 1)?;
    for r in 0..=n {
        for c in 0..=n - r {
            let k = n - r - c;
            let v = binomial_exact(n, c)
                .zip(binomial_exact(n - c, k))
                .and_then(|(a, b)| a.checked_mul(b))
                .filter(|v| *v <= 1u128 << 53)
                .ok_or(Error::NumericOverflow {
                    what: "basis matrix entry",
                })?;
            let sign = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
            m.set(r, c, sign * v as f64);
        }
    }
    Ok(m)
}

fn check_nodes(nodes: &[f64]) -> Result<()> {
    if nodes.is_empty() {
        return Err(Error::TooShort {
            what: "nodes",
            needed: 1,
            got: 0,
        });
    }
    crate::vector::check_scalars("nodes", nodes)?;
    for i in 1..nodes.len() {
        if nodes[..i].contains(&nodes[i]) {
            return Err(Error::Coincident {
                what: "nodes",
                index: i,
            });
        }
    }
    Ok(())
}
