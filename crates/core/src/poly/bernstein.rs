//! Bernstein polynomials (lecture §2.2.2, Defs. 2.3-2.4, Thm. 2.2; chapter §6.2, eq. 6.4).

use alloc::vec::Vec;

use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::math::powi;
use crate::poly::binomial::binomial;
use crate::vector::Vector;

/// `B_i^n(x) = C(n, i) x^i (1 − x)^(n−i)` on `[0, 1]`, with `0^0 = 1`
/// (chapter §6.4, L436-L448) and `B_i^n = 0` for `i > n` (lecture L403).
///
/// Any real `x` is allowed (extrapolation). Cost O(log n).
///
/// ```
/// use casteljau::poly::bernstein;
/// assert_eq!(bernstein(3, 0, 0.0), 1.0); // 0^0 = 1
/// assert_eq!(bernstein(4, 1, 0.25), 27.0 / 64.0); // chapter Ex. 6.5
/// assert_eq!(bernstein(2, 3, 0.5), 0.0);
/// ```
pub fn bernstein(n: usize, i: usize, x: f64) -> f64 {
    if i > n {
        return 0.0;
    }
    binomial(n, i) * powi(x, i) * powi(1.0 - x, n - i)
}

/// The generalized Bernstein polynomial on `Δ = [s, t]` (lecture Def. 2.4):
/// `B_i^{Δ,n}(u) = C(n, i) (u − s)^i (t − u)^(n−i) / (t − s)^n`.
///
/// ```
/// use casteljau::{poly::bernstein_on, Interval};
/// let d = Interval::new(-1.0, 1.0)?;
/// assert_eq!(bernstein_on(2, 1, 0.0, d), 0.5);
/// # Ok::<(), casteljau::Error>(())
/// ```
pub fn bernstein_on(n: usize, i: usize, u: f64, interval: Interval) -> f64 {
    bernstein(n, i, interval.local(u))
}

/// All `B_0^n(x) … B_n^n(x)` at once into `out` (length `n + 1`), by the
/// recursion `B_i^n = x B_{i−1}^{n−1} + (1 − x) B_i^{n−1}` (lecture Thm. 2.2.4).
///
/// Cost O(n²) additions, no allocation. The values sum to 1 up to rounding
/// (partition of unity, lecture Thm. 2.2.2).
///
/// ```
/// let mut b = [0.0; 4];
/// casteljau::poly::bernstein_all(3, 1.0 / 3.0, &mut b)?;
/// let expect = [8.0 / 27.0, 12.0 / 27.0, 6.0 / 27.0, 1.0 / 27.0];
/// for (x, y) in b.iter().zip(expect) { assert!((x - y).abs() < 1e-15); }
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] if `out.len() != n + 1`; [`Error::NonFinite`] if `x` is not finite.
pub fn bernstein_all(n: usize, x: f64, out: &mut [f64]) -> Result<()> {
    if out.len() != n.saturating_add(1) {
        return Err(Error::LengthMismatch {
            what: "Bernstein values",
            expected: n.saturating_add(1),
            got: out.len(),
        });
    }
    crate::vector::check_scalar("parameter", x)?;
    bernstein_all_unchecked(x, out);
    Ok(())
}

/// The recursion of [`bernstein_all`] without checks; `out.len() = n + 1`.
#[inline]
pub(crate) fn bernstein_all_unchecked(x: f64, out: &mut [f64]) {
    out[0] = 1.0;
    for j in 1..out.len() {
        raise_level(x, &mut out[..=j]);
    }
}

/// One level of the recursion `B_i^j = x B_{i−1}^{j−1} + (1 − x) B_i^{j−1}`:
/// `out[..j]` holds the values of degree `j − 1` and receives those of
/// degree `j = out.len() − 1` (right to left, so that `out[i − 1]` is still
/// of the lower degree when it is read).
#[inline]
fn raise_level(x: f64, out: &mut [f64]) {
    let (y, j) = (1.0 - x, out.len() - 1);
    out[j] = x * out[j - 1];
    for i in (1..j).rev() {
        out[i] = x * out[i - 1] + y * out[i];
    }
    out[0] *= y;
}

/// The Bernstein values `B_i^n(x)` into `b` and their first derivatives
/// `n (B_{i−1}^{n−1} − B_i^{n−1})` (lecture Thm. 3.2) into `d`, both of
/// length `n + 1`: the values of degree `n − 1` serve both, so this costs
/// one run of the recursion, not the two of [`bernstein_all`] and
/// [`bernstein_deriv_all`].
pub(crate) fn bernstein_with_deriv_unchecked(x: f64, b: &mut [f64], d: &mut [f64]) {
    let n = b.len() - 1;
    if n == 0 {
        (b[0], d[0]) = (1.0, 0.0);
        return;
    }
    bernstein_all_unchecked(x, &mut b[..n]);
    for i in 0..=n {
        let left = if i > 0 { b[i - 1] } else { 0.0 };
        let right = if i < n { b[i] } else { 0.0 };
        d[i] = n as f64 * (left - right);
    }
    raise_level(x, b);
}

/// The `k`-th derivatives of all `B_i^{Δ,n}` at `u` into `out` (length `n + 1`):
/// `(B_i^n)^(k) = n!/((n−k)! (t−s)^k) Σ_j (−1)^(k−j) C(k, j) B_{i−j}^{n−k}`
/// (lecture Thm. 3.2, eq. L680, and the proof of Thm. 3.7, L1135).
///
/// For `k > n` every derivative is 0. Cost O(n² + nk).
///
/// ```
/// use casteljau::{poly::bernstein_deriv_all, Interval};
/// let mut d = [0.0; 3];
/// // (B_0^2)' = -2(1-u), (B_1^2)' = 2 - 4u, (B_2^2)' = 2u at u = 1/4
/// bernstein_deriv_all(2, 1, 0.25, Interval::UNIT, &mut d)?;
/// assert_eq!(d, [-1.5, 1.0, 0.5]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] if `out.len() != n + 1`; [`Error::NonFinite`] if `u` is not finite.
pub fn bernstein_deriv_all(
    n: usize,
    k: usize,
    u: f64,
    interval: Interval,
    out: &mut [f64],
) -> Result<()> {
    if out.len() != n.saturating_add(1) {
        return Err(Error::LengthMismatch {
            what: "Bernstein derivatives",
            expected: n.saturating_add(1),
            got: out.len(),
        });
    }
    crate::vector::check_scalar("parameter", u)?;
    out.iter_mut().for_each(|v| *v = 0.0);
    if k > n {
        return Ok(());
    }
    let m = n - k;
    bernstein_all_unchecked(interval.local(u), &mut out[..=m]);
    // Apply the difference operator k times: c_i <- c_{i-1} - c_i, growing the support by one.
    for level in 0..k {
        let len = m + level + 1;
        out[len] = out[len - 1];
        for i in (1..len).rev() {
            out[i] = out[i - 1] - out[i];
        }
        out[0] = -out[0];
    }
    let mut scale = 1.0;
    for j in 0..k {
        scale *= (n - j) as f64 / interval.len();
    }
    out.iter_mut().for_each(|v| *v *= scale);
    Ok(())
}

/// The product of a Bernstein polynomial with vector coefficients `a`
/// (degree p) and one with scalar coefficients `c` (degree q), in Bernstein
/// form of degree p + q: `e_k = Σ_{i+j=k} C(p,i) C(q,j)/C(p+q,k) a_i c_j`.
pub(crate) fn bernstein_product<V: Vector>(a: &[V], c: &[f64]) -> Vec<V> {
    bernstein_product_rows(a, c, &ProductRows::new(a.len() - 1, c.len() - 1))
}

/// The binomial rows `C(p, ·)`, `C(q, ·)` and `C(p + q, ·)` of a product of
/// Bernstein polynomials of degrees `p` and `q` (the values of
/// [`binomial`]), made once for many products of the same degrees.
pub(crate) struct ProductRows {
    bp: Vec<f64>,
    bq: Vec<f64>,
    bpq: Vec<f64>,
}

impl ProductRows {
    pub(crate) fn new(p: usize, q: usize) -> Self {
        let row = |n: usize| (0..=n).map(|k| binomial(n, k)).collect::<Vec<f64>>();
        ProductRows {
            bp: row(p),
            bq: row(q),
            bpq: row(p + q),
        }
    }
}

/// [`bernstein_product`] with the rows made beforehand (degrees `p` and `q`
/// of `rows`).
pub(crate) fn bernstein_product_rows<V: Vector>(a: &[V], c: &[f64], rows: &ProductRows) -> Vec<V> {
    let (p, q) = (a.len() - 1, c.len() - 1);
    debug_assert!(rows.bp.len() == p + 1 && rows.bq.len() == q + 1);
    let (bp, bq, bpq) = (&rows.bp, &rows.bq, &rows.bpq);
    let mut out = alloc::vec![V::zero(); p + q + 1];
    for (i, ai) in a.iter().enumerate() {
        for (j, cj) in c.iter().enumerate() {
            out[i + j] += *ai * (bp[i] * bq[j] * cj / bpq[i + j]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_with_derivatives_agree_with_the_separate_recursions() {
        for n in 0..14 {
            for x in [0.0, 0.125, 0.3, 0.5, 0.9, 1.0, -0.5, 1.75] {
                let (mut b, mut d) = (vec![0.0; n + 1], vec![0.0; n + 1]);
                bernstein_with_deriv_unchecked(x, &mut b, &mut d);
                let (mut b0, mut d0) = (vec![0.0; n + 1], vec![0.0; n + 1]);
                bernstein_all(n, x, &mut b0).unwrap();
                bernstein_deriv_all(n, 1, x, Interval::UNIT, &mut d0).unwrap();
                for i in 0..=n {
                    assert!((b[i] - b0[i]).abs() <= 1e-14, "n = {n}, x = {x}: B_{i}");
                    let scale = 1.0 + d0[i].abs();
                    assert!(
                        (d[i] - d0[i]).abs() <= 1e-13 * scale,
                        "n = {n}, x = {x}: B'_{i}"
                    );
                }
            }
        }
    }
}
