//! Capability traits of parametric curves, in the style of small traits
//! that say what a curve can do.

use crate::interval::Interval;
use crate::vector::Vector;

/// A parametric curve `F: [s, t] → R^d`.
///
/// ```
/// use casteljau::{BezierCurve, ParamCurve};
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::X])?;
/// assert_eq!(c.domain().end(), 1.0);
/// assert_eq!(ParamCurve::eval(&c, 0.5), DVec2::new(0.5, 0.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurve {
    /// The point type.
    type Point: Vector;

    /// The parameter domain.
    fn domain(&self) -> Interval;

    /// The point at parameter `t`. Parameters outside the domain extrapolate
    /// where the curve type allows it; a non-finite `t` gives a non-finite point.
    fn eval(&self, t: f64) -> Self::Point;
}

/// A parametric curve with derivatives of any order.
pub trait ParamCurveDeriv: ParamCurve {
    /// The `k`-th derivative with respect to the global parameter at `t`
    /// (`k = 0` is the point itself).
    fn deriv(&self, t: f64, k: usize) -> Self::Point;
}
