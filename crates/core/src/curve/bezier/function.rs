//! Non-parametric Bézier curves: graphs of polynomial functions (chapter §6.14).

use alloc::vec::Vec;
use glam::DVec2;

use super::BezierCurve;
use crate::error::Result;
use crate::interval::Interval;

/// A function `c(x) = Σ P_i B_i^{Δ,n}(x)` with real coefficients over
/// `Δ = [a, b]` (chapter §6.14). Its graph is the planar Bézier curve with
/// control points `(a + i(b − a)/n, P_i)`: the abscissae are equally spaced
/// by linear precision `Σ (i/n) B_i^n(t) = t` (chapter eq. 6.30; the book's
/// `((a + i(b − a))/n, P_i)` at L1107 misplaces the division).
///
/// ```
/// use casteljau::curve::bezier::FunctionBezier;
/// use casteljau::Interval;
/// // chapter §6.14: the values 0, 1, 4, 6 give c(t) = -3t³ + 6t² + 3t
/// let f = FunctionBezier::new(vec![0.0, 1.0, 4.0, 6.0], Interval::UNIT)?;
/// assert_eq!(f.eval(0.5), 2.625);
/// let g = f.graph();
/// assert_eq!(g.points()[1].x, 1.0 / 3.0);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FunctionBezier {
    curve: BezierCurve<f64>,
}

impl FunctionBezier {
    /// The function with Bézier ordinates `values` over `interval`.
    ///
    /// # Errors
    /// [`crate::Error::TooShort`], [`crate::Error::NonFinite`].
    pub fn new(values: Vec<f64>, interval: Interval) -> Result<Self> {
        Ok(FunctionBezier {
            curve: BezierCurve::with_interval(values, interval)?,
        })
    }

    /// The ordinates `P_i`.
    pub fn values(&self) -> &[f64] {
        self.curve.points()
    }

    /// The interval `[a, b]`.
    pub fn domain(&self) -> Interval {
        self.curve.domain()
    }

    /// The underlying 1-D Bézier curve.
    pub fn as_curve(&self) -> &BezierCurve<f64> {
        &self.curve
    }

    /// `c(x)` by de Casteljau.
    pub fn eval(&self, x: f64) -> f64 {
        self.curve.eval(x)
    }

    /// The graph as a planar curve over the same interval, with control
    /// points `(a + i(b − a)/n, P_i)`; `graph().eval(x) = (x, c(x))`.
    pub fn graph(&self) -> BezierCurve<DVec2> {
        let d = self.curve.domain();
        let n = self.curve.degree();
        let p = self.curve.points();
        if n == 0 {
            // A constant: its graph is the horizontal segment over [a, b].
            return BezierCurve::from_parts(
                alloc::vec![DVec2::new(d.start(), p[0]), DVec2::new(d.end(), p[0])],
                d,
            );
        }
        let points = p
            .iter()
            .enumerate()
            .map(|(i, &v)| DVec2::new(d.global(i as f64 / n as f64), v))
            .collect();
        BezierCurve::from_parts(points, d)
    }
}
