//! B-spline basis functions by the Cox-de Boor recursion, with derivatives
//! (lecture §4.1, Def. 4.1, eqs. 4.1-4.3; §4.4, eqs. 4.9-4.11, 0/0 := 0).

use alloc::vec::Vec;

use super::knots::KnotVector;
use crate::error::{Error, Result};
use crate::kernel::{basis_derivs_on_span, basis_on_span};
use crate::linalg::Matrix;

impl KnotVector {
    /// The non-zero basis functions at `u`: fills `out` (length `n + 1`) with
    /// `N_{j−n}^n(u) … N_j^n(u)` and returns the span `j` (lecture Def. 4.1).
    /// They are non-negative and sum to 1 (lecture §4.1, properties 3-4).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// // lecture L1295-L1315: uniform knots t_i = i, N_3^2 on [3, 6]
    /// let t = KnotVector::new((0..10).map(f64::from).collect(), 2)?;
    /// let mut n = [0.0; 3];
    /// let j = t.basis(4.5, &mut n)?;
    /// assert_eq!(j, 4);
    /// assert_eq!(n, [0.125, 0.75, 0.125]); // N_2^2, N_3^2, N_4^2 at 4.5
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `out.len() != n + 1`;
    /// [`Error::ParameterOutOfRange`] outside the domain.
    pub fn basis(&self, u: f64, out: &mut [f64]) -> Result<usize> {
        let n = self.degree();
        if out.len() != n.saturating_add(1) {
            return Err(Error::LengthMismatch {
                what: "basis values",
                expected: n.saturating_add(1),
                got: out.len(),
            });
        }
        let j = self.span(u)?;
        if n < 16 {
            let (mut left, mut right) = ([0.0; 16], [0.0; 16]);
            basis_on_span(self.knots(), n, j, u, out, &mut left, &mut right);
        } else {
            let mut left = alloc::vec![0.0; n + 1];
            let mut right = alloc::vec![0.0; n + 1];
            basis_on_span(self.knots(), n, j, u, out, &mut left, &mut right);
        }
        Ok(j)
    }

    /// The derivatives of order `0..=d` of the non-zero basis functions at
    /// `u` into `out` (`(d + 1) × (n + 1)`, row `k` for order `k`); returns
    /// the span (lecture eq. 4.3, applied repeatedly).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::new((0..10).map(f64::from).collect(), 2)?;
    /// let mut d = [0.0; 6];
    /// t.basis_derivs(4.5, 1, &mut d)?;
    /// assert_eq!(d[4], 0.0); // N_3^2'(4.5) = 0 (lecture §4.1)
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`]; [`Error::ParameterOutOfRange`];
    /// [`Error::TooLarge`] for a degree whose table exceeds
    /// [`MAX_BASIS_TABLE`](crate::kernel::MAX_BASIS_TABLE), or orders and a
    /// degree beyond [`MAX_BASIS_WORK`](crate::kernel::MAX_BASIS_WORK).
    pub fn basis_derivs(&self, u: f64, d: usize, out: &mut [f64]) -> Result<usize> {
        let n = self.degree();
        let len = d
            .checked_add(1)
            .and_then(|r| r.checked_mul(n + 1))
            .ok_or(Error::TooLarge {
                what: "basis derivatives",
                requested: usize::MAX,
            })?;
        if out.len() != len {
            return Err(Error::LengthMismatch {
                what: "basis derivatives",
                expected: len,
                got: out.len(),
            });
        }
        let j = self.span(u)?;
        crate::kernel::check_basis_degree(n)?;
        crate::kernel::check_basis_work(n, d, 1)?;
        basis_derivs_on_span(self.knots(), n, j, u, d, out);
        Ok(j)
    }

    /// One basis function `N_i^k(u)` of any degree `k ≤ n` over these knots
    /// by the Cox-de Boor recursion (lecture eqs. 4.1-4.2) with 0/0 := 0
    /// (lecture eqs. 4.9-4.11): for plotting a single function. `N_i^0` is
    /// the indicator of `[t_i, t_{i+1})`, closed at the end of the domain for
    /// the last non-empty span. 0 for indices out of range. O(k²).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::new((0..10).map(f64::from).collect(), 2)?;
    /// assert_eq!(t.basis_function(3, 1, 4.5), 0.5); // N_3^1 = 5 - u on [4, 5)
    /// assert_eq!(t.basis_function(3, 2, 4.0), 0.5);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn basis_function(&self, i: usize, k: usize, u: f64) -> f64 {
        let t = self.knots();
        if k > self.degree() || i.saturating_add(k).saturating_add(1) >= t.len() || !u.is_finite() {
            return 0.0;
        }
        // At the right end of the domain only the last non-empty span counts.
        let at_end = u == self.domain().end();
        let last = self.span_clamped(u);
        let mut v: Vec<f64> = (i..=i + k)
            .map(|q| {
                let on = if at_end {
                    q == last
                } else {
                    t[q] <= u && u < t[q + 1]
                };
                if on { 1.0 } else { 0.0 }
            })
            .collect();
        for level in 1..=k {
            for q in 0..=k - level {
                let a = i + q;
                let d1 = t[a + level] - t[a];
                let d2 = t[a + level + 1] - t[a + 1];
                let l = if d1 > 0.0 {
                    (u - t[a]) / d1 * v[q]
                } else {
                    0.0
                };
                let r = if d2 > 0.0 {
                    (t[a + level + 1] - u) / d2 * v[q + 1]
                } else {
                    0.0
                };
                v[q] = l + r;
            }
        }
        v[0]
    }

    /// The collocation (design) matrix `A_{ki} = N_i^n(x_k)` (lecture eq.
    /// 4.16), dense (see [`KnotVector::design_matrix_derivs`] for the band
    /// form with derivative rows). O(#x · m).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::clamped(4, 3, 0.0, 1.0)?; // a Bézier cubic
    /// let a = t.design_matrix(&[0.5])?;
    /// assert_eq!(a.row(0), &[0.125, 0.375, 0.375, 0.125]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::ParameterOutOfRange`]; [`Error::TooLarge`].
    pub fn design_matrix(&self, x: &[f64]) -> Result<Matrix> {
        self.design_matrix_derivs(x, 0)?.dense(0)
    }
}
