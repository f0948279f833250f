//! One B-spline basis function on its own local knots (scipy's
//! `BSpline.basis_element`), with derivatives.

use alloc::vec::Vec;

use crate::curve::{ParamCurve, ParamCurveDeriv};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::check_scalars;

/// The B-spline `N(u)` of degree `k` on the local knots `t_0 ≤ … ≤ t_{k+1}`
/// (lecture eqs. 4.1-4.2, with 0/0 := 0): positive on `(t_0, t_{k+1})`,
/// zero outside `[t_0, t_{k+1}]`; at the right end the value is the limit
/// from the left, as scipy's `BSpline.basis_element(t)(t[-1])` gives.
///
/// ```
/// use casteljau::curve::bspline::BasisElement;
/// let b = BasisElement::new(&[0.0, 1.0, 2.0, 3.0])?; // the quadratic hat
/// assert_eq!(b.degree(), 2);
/// assert_eq!(b.eval(1.5), 0.75);
/// assert_eq!(b.deriv(0.5, 1), 0.5);
/// assert_eq!(b.eval(4.0), 0.0);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "Vec<f64>", into = "Vec<f64>"))]
pub struct BasisElement {
    knots: Vec<f64>,
}

impl TryFrom<Vec<f64>> for BasisElement {
    type Error = Error;
    fn try_from(knots: Vec<f64>) -> Result<Self> {
        BasisElement::new(&knots)
    }
}

impl From<BasisElement> for Vec<f64> {
    fn from(e: BasisElement) -> Self {
        e.knots
    }
}

impl BasisElement {
    /// The basis function on `knots` (at least 2, non-decreasing, finite,
    /// not all equal); its degree is `knots.len() − 2`.
    ///
    /// # Errors
    /// [`Error::TooShort`]; [`Error::NonFinite`]; [`Error::Knots`] for
    /// decreasing knots or two that differ by less than the range times
    /// `f64::EPSILON`; [`Error::Degenerate`] if every knot is the same (the
    /// function is zero); [`Error::NumericOverflow`] if the range overflows.
    pub fn new(knots: &[f64]) -> Result<Self> {
        if knots.len() < 2 {
            return Err(Error::TooShort {
                what: "local knots",
                needed: 2,
                got: knots.len(),
            });
        }
        check_scalars("local knots", knots)?;
        if let Some(i) = knots.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::Knots(crate::error::KnotError::Decreasing {
                index: i + 1,
            }));
        }
        let range = knots[knots.len() - 1] - knots[0];
        if range == 0.0 {
            return Err(Error::Degenerate {
                what: "all local knots are equal",
            });
        }
        if !range.is_finite() {
            return Err(Error::NumericOverflow {
                what: "the knot range",
            });
        }
        // As for knot vectors: a gap below the range's rounding is noise that
        // the recursion would divide by.
        if let Some(i) = knots
            .windows(2)
            .position(|w| w[1] > w[0] && w[1] - w[0] < range * f64::EPSILON)
        {
            return Err(Error::Knots(crate::error::KnotError::TooClose {
                index: i + 1,
            }));
        }
        Ok(BasisElement {
            knots: knots.to_vec(),
        })
    }

    /// The local knots.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The degree `k`.
    pub fn degree(&self) -> usize {
        self.knots.len() - 2
    }

    /// The support `[t_0, t_{k+1}]`.
    pub fn support(&self) -> Interval {
        Interval::new(self.knots[0], self.knots[self.knots.len() - 1]).unwrap_or(Interval::UNIT)
    }

    /// `N(u)`.
    pub fn eval(&self, u: f64) -> f64 {
        let mut d = [0.0];
        self.derivs(u, &mut d);
        d[0]
    }

    /// The `nu`-th derivative `N^(ν)(u)` (zero above the degree).
    pub fn deriv(&self, u: f64, nu: usize) -> f64 {
        if nu > self.degree() {
            return if u.is_finite() { 0.0 } else { f64::NAN };
        }
        let mut d = alloc::vec![0.0; nu + 1];
        self.derivs(u, &mut d);
        d[nu]
    }

    /// The derivatives of orders `0..out.len()` at `u`: the lower-degree
    /// functions on the sub-knot sets (a triangle of Cox-de Boor steps),
    /// then `N^(d) = k!/(k−d)! Σ_j a_{d,j} N_{j,k−d}` with the coefficients
    /// of the derivative formula (lecture eq. 4.3) applied `d` times. O(k²).
    /// A non-finite `u` gives NaN.
    pub fn derivs(&self, u: f64, out: &mut [f64]) {
        if !u.is_finite() {
            out.iter_mut().for_each(|o| *o = f64::NAN);
            return;
        }
        let t = &self.knots;
        let k = self.degree();
        out.iter_mut().for_each(|o| *o = 0.0);
        if u < t[0] || u > t[k + 1] {
            return;
        }
        // Scratch on the stack up to degree 15: the table of lower-degree
        // functions and the coefficients of the derivative formula.
        let w = k + 1;
        const STACK: usize = 16 * 16 + 17;
        let len = w * w + w + 1;
        crate::kernel::with_zeroed::<f64, STACK, ()>(len, 0.0, |buf| self.derivs_with(u, out, buf));
    }

    /// [`BasisElement::derivs`] for `u` in the support, with a zeroed scratch
    /// of `(k + 1)² + k + 2` values.
    fn derivs_with(&self, u: f64, out: &mut [f64], scratch: &mut [f64]) {
        let t = &self.knots;
        let k = self.degree();
        let w = k + 1;
        // n[p][j]: N_{j,p}(u) on the knots t_j … t_{j+p+1}, for j ≤ k − p.
        let (n, a) = scratch.split_at_mut(w * w);
        // Degree 0: the indicator of [t_j, t_{j+1}); at the right end the last
        // non-empty interval is closed.
        let last = (0..=k).rev().find(|&j| t[j] < t[j + 1]).unwrap_or(0);
        for j in 0..=k {
            let on = if u == t[k + 1] {
                j == last
            } else {
                t[j] <= u && u < t[j + 1]
            };
            n[j] = f64::from(u8::from(on));
        }
        for p in 1..=k {
            for j in 0..=k - p {
                let d1 = t[j + p] - t[j];
                let d2 = t[j + p + 1] - t[j + 1];
                let l = if d1 > 0.0 {
                    (u - t[j]) / d1 * n[(p - 1) * w + j]
                } else {
                    0.0
                };
                let r = if d2 > 0.0 {
                    (t[j + p + 1] - u) / d2 * n[(p - 1) * w + j + 1]
                } else {
                    0.0
                };
                n[p * w + j] = l + r;
            }
        }
        if let Some(o) = out.first_mut() {
            *o = n[k * w];
        }
        // a_{d, j} for j = 0..=d from a_{d−1, ·}, in place (from the top down,
        // so that a_{d−1, j−1} is still there when a_{d, j} needs it).
        a[0] = 1.0;
        let mut factor = 1.0;
        for (d, o) in out.iter_mut().enumerate().skip(1) {
            if d > k {
                break;
            }
            let p = k - d; // the degree of the functions combined
            for j in (0..=d).rev() {
                let up = if j < d { a[j] } else { 0.0 };
                let down = if j > 0 { a[j - 1] } else { 0.0 };
                let h = t[j + p + 1] - t[j];
                a[j] = if h > 0.0 { (up - down) / h } else { 0.0 };
            }
            factor *= (p + 1) as f64;
            *o = factor * (0..=d).map(|j| a[j] * n[p * w + j]).sum::<f64>();
        }
    }
}

impl ParamCurve for BasisElement {
    type Point = f64;
    fn domain(&self) -> Interval {
        self.support()
    }
    fn eval(&self, t: f64) -> f64 {
        BasisElement::eval(self, t)
    }
}

impl ParamCurveDeriv for BasisElement {
    fn deriv(&self, t: f64, k: usize) -> f64 {
        BasisElement::deriv(self, t, k)
    }
    fn derivs(&self, t: f64, out: &mut [f64]) {
        BasisElement::derivs(self, t, out)
    }
}
