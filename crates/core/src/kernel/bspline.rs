//! B-spline lanes: span lookup, the Cox-de Boor basis with derivatives on
//! a span, Boehm's single insertion and Oslo-style refinement of a lane of
//! de Boor points (lecture §4.1, eqs. 4.1-4.3; §4.5, Algorithm 4.2, eq. 4.13).

use alloc::vec::Vec;

use super::lane::{Lane, LaneMut};
use crate::error::{Error, KnotError, Result};
use crate::vector::{Vector, check_scalar, check_scalars};

/// The `n + 1` non-zero `N_{j−n}^n(u) … N_j^n(u)` on span `j` into `out`,
/// by the triangular scheme of the recursion (lecture L1293) written so that
/// no denominator vanishes on a non-empty span. `left`/`right` are scratch
/// of length `n + 1`. O(n²).
#[inline]
pub(crate) fn basis_on_span(
    t: &[f64],
    n: usize,
    j: usize,
    u: f64,
    out: &mut [f64],
    left: &mut [f64],
    right: &mut [f64],
) {
    out[0] = 1.0;
    for k in 1..=n {
        left[k] = u - t[j + 1 - k];
        right[k] = t[j + k] - u;
        let mut saved = 0.0;
        for r in 0..k {
            let tmp = out[r] / (right[r + 1] + left[k - r]);
            out[r] = saved + right[r + 1] * tmp;
            saved = left[k - r] * tmp;
        }
        out[k] = saved;
    }
}

/// The largest scratch table of basis derivatives, `(n + 1)² + 4(n + 1)`
/// values (2^26: degrees up to about 8190).
pub const MAX_BASIS_TABLE: usize = 1 << 26;

/// The most steps one call may spend on basis derivatives: about
/// `(n + 1)((min(d, n) + 1)²/2 + n + 1)` for each parameter (2^28; the
/// derivatives of order 1000 of degree 1000 at one parameter take 2^29).
pub const MAX_BASIS_WORK: usize = 1 << 28;

/// [`Error::TooLarge`] where the derivatives `0..=d` of degree `n` at
/// `count` parameters would take more than [`MAX_BASIS_WORK`] steps.
pub(crate) fn check_basis_work(n: usize, d: usize, count: usize) -> Result<()> {
    let (w, k) = (n.saturating_add(1), d.min(n).saturating_add(1));
    let work = w
        .saturating_mul(k.saturating_mul(k) / 2 + w)
        .saturating_mul(count);
    if work > MAX_BASIS_WORK {
        return Err(Error::TooLarge {
            what: "basis derivative steps",
            requested: work,
        });
    }
    Ok(())
}

/// [`Error::TooLarge`] for a degree whose derivative table exceeds
/// [`MAX_BASIS_TABLE`].
pub(crate) fn check_basis_degree(n: usize) -> Result<()> {
    let w = n.saturating_add(1);
    let len = w.saturating_mul(w).saturating_add(w.saturating_mul(4));
    if len > MAX_BASIS_TABLE {
        return Err(Error::TooLarge {
            what: "basis derivative table (the degree is too high)",
            requested: len,
        });
    }
    Ok(())
}

/// Derivatives `0..=d` of the non-zero basis functions on span `j` into
/// `out` (row-major, `(d + 1) × (n + 1)`): row `k` holds
/// `(N_{j−n+r}^n)^(k)(u)`, from the derivative formula (lecture eq. 4.3)
/// applied to the triangular table. Rows above `n` are zero. O(n² + d n²).
pub(crate) fn basis_derivs_on_span(
    t: &[f64],
    n: usize,
    j: usize,
    u: f64,
    d: usize,
    out: &mut [f64],
) {
    let w = n.saturating_add(1);
    // One scratch buffer, on the stack up to degree 9: the ndu table, left,
    // right and the two rows of a.
    const STACK: usize = 128;
    let len = w.saturating_mul(w).saturating_add(w.saturating_mul(4));
    if len > MAX_BASIS_TABLE {
        // A degree beyond the table's budget: no derivatives (see
        // `check_basis_degree`, which the fallible callers ask first).
        out.iter_mut().for_each(|o| *o = f64::NAN);
        return;
    }
    super::with_zeroed::<f64, STACK, ()>(len, 0.0, |buf| {
        basis_derivs_with(t, n, j, u, d, out, buf)
    });
}

/// [`basis_derivs_on_span`] with a zeroed scratch buffer of `(n+1)² + 4(n+1)` values.
fn basis_derivs_with(
    t: &[f64],
    n: usize,
    j: usize,
    u: f64,
    d: usize,
    out: &mut [f64],
    scratch: &mut [f64],
) {
    let w = n + 1;
    // ndu[r][k]: basis functions (upper triangle incl. diagonal) and knot differences (lower).
    let (ndu, rest) = scratch.split_at_mut(w * w);
    let (left, rest) = rest.split_at_mut(w);
    let (right, a) = rest.split_at_mut(w);
    ndu[0] = 1.0;
    for k in 1..=n {
        left[k] = u - t[j + 1 - k];
        right[k] = t[j + k] - u;
        let mut saved = 0.0;
        for r in 0..k {
            // lower triangle: knot differences
            ndu[k * w + r] = right[r + 1] + left[k - r];
            let tmp = ndu[r * w + k - 1] / ndu[k * w + r];
            ndu[r * w + k] = saved + right[r + 1] * tmp;
            saved = left[k - r] * tmp;
        }
        ndu[k * w + k] = saved;
    }
    out.iter_mut().for_each(|v| *v = 0.0);
    for r in 0..=n {
        out[r] = ndu[r * w + n];
    }
    for r in 0..=n {
        let (mut s1, mut s2) = (0usize, 1usize);
        a.iter_mut().for_each(|v| *v = 0.0);
        a[0] = 1.0;
        for k in 1..=d.min(n) {
            let mut dk = 0.0;
            let rk = r as isize - k as isize;
            let pk = n - k;
            if r >= k {
                let rk = rk as usize;
                a[s2 * w] = a[s1 * w] / ndu[(pk + 1) * w + rk];
                dk = a[s2 * w] * ndu[rk * w + pk];
            }
            let j1 = if rk >= -1 { 1 } else { (-rk) as usize };
            let j2 = if (r as isize - 1) <= pk as isize {
                k - 1
            } else {
                n - r
            };
            for jj in j1..=j2 {
                let idx = (rk + jj as isize) as usize;
                a[s2 * w + jj] = (a[s1 * w + jj] - a[s1 * w + jj - 1]) / ndu[(pk + 1) * w + idx];
                dk += a[s2 * w + jj] * ndu[idx * w + pk];
            }
            if r <= pk {
                a[s2 * w + k] = -a[s1 * w + k - 1] / ndu[(pk + 1) * w + r];
                dk += a[s2 * w + k] * ndu[r * w + pk];
            }
            out[k * w + r] = dk;
            core::mem::swap(&mut s1, &mut s2);
        }
    }
    // multiply by n!/(n-k)!
    let mut f = n as f64;
    for k in 1..=d.min(n) {
        for r in 0..=n {
            out[k * w + r] *= f;
        }
        f *= (n - k) as f64;
    }
}

/// Checks a raw knot slice for degree `n`: finite, non-decreasing, at least
/// `2(n + 1)` knots. Returns the number of basis functions `m`.
fn check_knots(knots: &[f64], n: usize) -> Result<usize> {
    let need = 2 * (n + 1);
    if knots.len() < need {
        return Err(Error::TooShort {
            what: "knots",
            needed: need,
            got: knots.len(),
        });
    }
    check_scalars("knots", knots)?;
    if let Some(i) = knots.windows(2).position(|w| w[1] < w[0]) {
        return Err(Error::Knots(KnotError::Decreasing { index: i + 1 }));
    }
    if knots[n] >= knots[knots.len() - n - 1] {
        return Err(Error::InvalidInterval {
            start: knots[n],
            end: knots[knots.len() - n - 1],
        });
    }
    Ok(knots.len() - n - 1)
}

/// The span `j` with `t_j ≤ u < t_{j+1}`, `n ≤ j < m`, by binary search
/// (the last non-empty span at the right end of the domain `[t_n, t_m]`).
/// [`crate::KnotVector::span`] is the O(1) version of a validated vector.
///
/// ```
/// use casteljau::kernel::find_span;
/// let t = [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0];
/// assert_eq!(find_span(&t, 2, 1.5)?, 3);
/// assert_eq!(find_span(&t, 2, 3.0)?, 4);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As the knot checks (too few, non-finite, decreasing, an empty domain);
/// [`Error::ParameterOutOfRange`] outside the domain.
pub fn find_span(knots: &[f64], n: usize, u: f64) -> Result<usize> {
    let m = check_knots(knots, n)?;
    check_scalar("parameter", u)?;
    if !(u >= knots[n] && u <= knots[m]) {
        return Err(Error::ParameterOutOfRange {
            what: "parameter",
            value: u,
        });
    }
    // The largest j in n..m with t_j ≤ u and t_j < t_{j+1}.
    let j = knots[n..m].partition_point(|&t| t <= u) + n - 1;
    let mut j = j.min(m - 1);
    while knots[j] >= knots[j + 1] && j > n {
        j -= 1;
    }
    Ok(j)
}

/// The `n + 1` basis functions `N_{j−n}^n(u) … N_j^n(u)` that are non-zero
/// on span `j` (from [`find_span`]), into `out`. O(n²).
///
/// ```
/// use casteljau::kernel::basis_funs;
/// let t = [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0];
/// let mut n = [0.0; 3];
/// basis_funs(&t, 2, 3, 1.5, &mut n)?;
/// assert_eq!(n, [0.125, 0.75, 0.125]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`find_span`]; [`Error::IndexOutOfRange`] for a span outside `n..m`
/// or an empty one; [`Error::LengthMismatch`] unless `out` has `n + 1` entries.
pub fn basis_funs(knots: &[f64], n: usize, span: usize, u: f64, out: &mut [f64]) -> Result<()> {
    check_span(knots, n, span, u)?;
    if out.len() != n.saturating_add(1) {
        return Err(Error::LengthMismatch {
            what: "basis values",
            expected: n.saturating_add(1),
            got: out.len(),
        });
    }
    let mut left = alloc::vec![0.0; n + 1];
    let mut right = alloc::vec![0.0; n + 1];
    basis_on_span(knots, n, span, u, out, &mut left, &mut right);
    Ok(())
}

/// The derivatives of order `0..=d` of the non-zero basis functions on span
/// `j` into `out` (`(d + 1) × (n + 1)`, row `k` for order `k`; lecture eq. 4.3).
///
/// ```
/// use casteljau::kernel::basis_derivs;
/// let t = [0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0];
/// let mut d = [0.0; 6];
/// basis_derivs(&t, 2, 3, 1.5, 1, &mut d)?;
/// assert_eq!(&d[3..], &[-0.5, 0.0, 0.5]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`basis_funs`]; [`Error::LengthMismatch`] unless `out` has
/// `(d + 1)(n + 1)` entries; [`Error::TooLarge`] for a degree whose table
/// exceeds [`MAX_BASIS_TABLE`], or orders and a degree beyond
/// [`MAX_BASIS_WORK`].
pub fn basis_derivs(
    knots: &[f64],
    n: usize,
    span: usize,
    u: f64,
    d: usize,
    out: &mut [f64],
) -> Result<()> {
    check_span(knots, n, span, u)?;
    check_basis_degree(n)?;
    check_basis_work(n, d, 1)?;
    let len = d.saturating_add(1).saturating_mul(n.saturating_add(1));
    if out.len() != len {
        return Err(Error::LengthMismatch {
            what: "basis derivatives",
            expected: len,
            got: out.len(),
        });
    }
    basis_derivs_on_span(knots, n, span, u, d, out);
    Ok(())
}

fn check_span(knots: &[f64], n: usize, span: usize, u: f64) -> Result<()> {
    let m = check_knots(knots, n)?;
    check_scalar("parameter", u)?;
    if span < n || span >= m || knots[span] >= knots[span + 1] {
        return Err(Error::IndexOutOfRange {
            what: "non-empty span",
            index: span,
            len: m,
        });
    }
    Ok(())
}

/// The ratio `α_i = (u − t_i)/(t_{i+n} − t_i)` of Boehm's insertion of `u`
/// (lecture eq. 4.13) for the new point `i`.
#[inline]
pub(crate) fn boehm_ratio(knots: &[f64], n: usize, i: usize, u: f64) -> f64 {
    (u - knots[i]) / (knots[i + n] - knots[i])
}

/// Boehm's algorithm (lecture Algorithm 4.2, eq. 4.13): inserting `u` once
/// into the knots of a lane of de Boor points gives `m + 1` points, written
/// to `out`: `d̄_i = d_i` for `i ≤ j − n`, `d̄_i = (1 − α_i) d_{i−1} + α_i d_i`
/// for `j − n < i ≤ j`, `d̄_i = d_{i−1}` after. Returns the span `j` of `u`.
///
/// ```
/// use casteljau::kernel::boehm;
/// let t = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0];
/// let mut out = [0.0; 5];
/// let j = boehm(&t, 2, &[0.0, 3.0, 3.0, 0.0][..], 0.5, &mut out[..])?;
/// assert_eq!((j, out), (2, [0.0, 1.5, 3.0, 3.0, 0.0]));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`find_span`]; [`Error::LengthMismatch`] unless there are `m` points
/// and `out` has `m + 1`.
pub fn boehm<V, L, M>(knots: &[f64], n: usize, points: &L, u: f64, out: &mut M) -> Result<usize>
where
    V: Vector,
    L: Lane<V> + ?Sized,
    M: LaneMut<V> + ?Sized,
{
    let j = find_span(knots, n, u)?;
    let m = knots.len() - n - 1;
    if points.len() != m {
        return Err(Error::LengthMismatch {
            what: "de Boor points",
            expected: m,
            got: points.len(),
        });
    }
    if out.len() != m.saturating_add(1) {
        return Err(Error::LengthMismatch {
            what: "inserted de Boor points",
            expected: m.saturating_add(1),
            got: out.len(),
        });
    }
    let first = (j + 1).saturating_sub(n);
    for i in 0..first {
        out.set(i, points.at(i));
    }
    for i in first..=j {
        let a = boehm_ratio(knots, n, i, u);
        out.set(i, V::lerp(points.at(i - 1), points.at(i), a));
    }
    for i in j..m {
        out.set(i + 1, points.at(i));
    }
    Ok(j)
}

/// Refinement by a sorted list of new knots inside the domain (all at once,
/// Piegl & Tiller's Algorithm A5.4, equivalent to repeated Boehm steps): the
/// `m + r` de Boor points on the merged knots into `out`.
///
/// ```
/// use casteljau::kernel::refine;
/// let t = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0];
/// let mut out = [0.0; 6];
/// refine(&t, 2, &[0.0, 3.0, 3.0, 0.0][..], &[0.5, 1.5], &mut out[..])?;
/// assert_eq!(out, [0.0, 1.5, 3.0, 3.0, 1.5, 0.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`find_span`] for the knots and each new knot; [`Error::Knots`] for
/// new knots that decrease; [`Error::LengthMismatch`].
pub fn refine<V, L, M>(knots: &[f64], n: usize, points: &L, new: &[f64], out: &mut M) -> Result<()>
where
    V: Vector,
    L: Lane<V> + ?Sized,
    M: LaneMut<V> + ?Sized,
{
    let m = check_knots(knots, n)?;
    check_scalars("new knots", new)?;
    if let Some(i) = new.windows(2).position(|w| w[1] < w[0]) {
        return Err(Error::Knots(KnotError::Decreasing { index: i + 1 }));
    }
    if let Some(&v) = new.iter().find(|&&v| !(v >= knots[n] && v <= knots[m])) {
        return Err(Error::ParameterOutOfRange {
            what: "new knot",
            value: v,
        });
    }
    if points.len() != m || out.len() != m + new.len() {
        return Err(Error::LengthMismatch {
            what: "de Boor points",
            expected: m,
            got: points.len(),
        });
    }
    let pw: Vec<V> = (0..m).map(|i| points.at(i)).collect();
    let q = refine_points(knots, n, &pw, new);
    for (i, p) in q.into_iter().enumerate() {
        out.set(i, p);
    }
    Ok(())
}

/// The de Boor points on the knots `u` merged with the sorted new knots `x`
/// inside the domain (Piegl & Tiller's Algorithm A5.4, in their notation).
pub(crate) fn refine_points<V: Vector>(u: &[f64], p: usize, pw: &[V], new: &[f64]) -> Vec<V> {
    let find = |v: f64| {
        let m = u.len() - p - 1;
        let j = (u[p..m].partition_point(|&t| t <= v) + p - 1).min(m - 1);
        let mut j = j;
        while u[j] >= u[j + 1] && j > p {
            j -= 1;
        }
        j
    };
    let nn = pw.len() - 1; // Piegl's n
    let mm = nn + p + 1; // last knot index
    let r = new.len() - 1;
    let x = new;
    let ka = find(x[0]);
    let kb = find(x[r]) + 1;
    let mut q = alloc::vec![V::zero(); pw.len() + new.len()];
    let mut ub = alloc::vec![0.0; u.len() + new.len()];
    q[..=(ka - p)].copy_from_slice(&pw[..=(ka - p)]);
    for j in kb - 1..=nn {
        q[j + r + 1] = pw[j];
    }
    ub[..=ka].copy_from_slice(&u[..=ka]);
    for j in kb + p..=mm {
        ub[j + r + 1] = u[j];
    }
    let mut i = kb + p - 1;
    let mut k = kb + p + r;
    for j in (0..=r).rev() {
        while x[j] <= u[i] && i > ka {
            q[k - p - 1] = pw[i - p - 1];
            ub[k] = u[i];
            k -= 1;
            i -= 1;
        }
        q[k - p - 1] = q[k - p];
        for l in 1..=p {
            let ind = k - p + l;
            let alfa = ub[k + l] - x[j];
            if alfa == 0.0 {
                q[ind - 1] = q[ind];
            } else {
                let alfa = alfa / (ub[k + l] - u[i + l - p]);
                q[ind - 1] = q[ind - 1] * alfa + q[ind] * (1.0 - alfa);
            }
        }
        ub[k] = x[j];
        k -= 1;
    }
    q
}
