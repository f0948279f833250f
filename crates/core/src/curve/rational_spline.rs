//! Piecewise rational Bézier curves and their C1 joins (lecture §5.1.6,
//! Thm. 5.4, eq. 5.7).

use alloc::vec::Vec;

use crate::curve::rational::RationalBezierCurve;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Projective, Vector, check_finite, check_scalars};

/// A spline of rational Bézier segments whose intervals chain.
///
/// ```
/// use casteljau::curve::conic::circle;
/// use glam::DVec2;
/// let c = circle(DVec2::ZERO, 2.0, 4)?; // lecture L2366-L2370: four quarter arcs
/// assert_eq!(c.len(), 4);
/// assert!((c.eval(0.37).length() - 2.0).abs() < 1e-14);
/// assert!(c.is_c1(1, 1e-12)?);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RationalBezierSpline<V: Projective> {
    segments: Vec<RationalBezierCurve<V>>,
}

impl<V: Projective> RationalBezierSpline<V> {
    /// A spline from segments whose intervals chain exactly.
    ///
    /// # Errors
    /// [`Error::Empty`]; [`Error::IntervalsDoNotChain`].
    pub fn new(segments: Vec<RationalBezierCurve<V>>) -> Result<Self> {
        if segments.is_empty() {
            return Err(Error::Empty { what: "segments" });
        }
        for (i, w) in segments.windows(2).enumerate() {
            if w[0].interval().end() != w[1].interval().start() {
                return Err(Error::IntervalsDoNotChain { index: i + 1 });
            }
        }
        Ok(RationalBezierSpline { segments })
    }

    /// The segments.
    pub fn segments(&self) -> &[RationalBezierCurve<V>] {
        &self.segments
    }

    /// The number of segments.
    pub fn len(&self) -> usize {
        self.segments.len()
    }

    /// Always false: a spline has a segment.
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The whole domain.
    pub fn domain(&self) -> Interval {
        let a = self.segments[0].interval().start();
        let b = self.segments[self.segments.len() - 1].interval().end();
        Interval::new(a, b).unwrap_or(Interval::UNIT)
    }

    fn index(&self, u: f64) -> usize {
        self.segments
            .partition_point(|s| s.interval().start() <= u)
            .saturating_sub(1)
    }

    /// `F(u)` from the segment whose half-open interval holds `u` (the last
    /// one at the end).
    pub fn eval(&self, u: f64) -> V {
        self.segments[self.index(u)].eval(u)
    }

    /// The `k`-th derivative at `u` (from the right at a join).
    ///
    /// ```
    /// use casteljau::curve::conic::circle;
    /// use glam::DVec2;
    /// let c = circle(DVec2::ZERO, 1.0, 4)?;
    /// assert!(c.deriv(0.5, 1)?.dot(c.eval(0.5)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`RationalBezierCurve::deriv`].
    pub fn deriv(&self, u: f64, k: usize) -> Result<V> {
        self.segments[self.index(u)].deriv(u, k)
    }

    /// Whether join `join` is C1: equal points and equal first derivatives
    /// within `tol` relative (lecture Thm. 5.4 in derivative form).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::InvalidTolerance`].
    pub fn is_c1(&self, join: usize, tol: f64) -> Result<bool> {
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(Error::InvalidTolerance { value: tol });
        }
        if join + 1 >= self.segments.len() {
            return Err(Error::IndexOutOfRange {
                what: "join",
                index: join,
                len: self.segments.len().saturating_sub(1),
            });
        }
        let (f, g) = (&self.segments[join], &self.segments[join + 1]);
        let u = g.interval().start();
        let mut df = [V::zero(); 2];
        let mut dg = [V::zero(); 2];
        f.derivs(u, &mut df)?;
        g.derivs(u, &mut dg)?;
        Ok(df
            .iter()
            .zip(&dg)
            .all(|(a, b)| (*a - *b).norm() <= tol * 1.0f64.max(a.norm()).max(b.norm())))
    }
}

/// The join point of a C1 join of two rational Bézier curves in standard
/// form over intervals of equal length: `b_n = c_0 = (w_{n−1} b_{n−1} + v_1 c_1)/(w_{n−1} + v_1)`,
/// dividing `b_{n−1} c_1` in the ratio `v_1 : w_{n−1}` (lecture Thm. 5.4, eq. 5.7).
///
/// ```
/// use casteljau::curve::rational_spline::rational_c1_join_point;
/// use glam::DVec2;
/// // lecture §5.1.6 (derived): the join (1, 0) of the circle spline
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// let p = rational_c1_join_point(DVec2::new(1.0, -1.0), DVec2::new(1.0, 1.0), s, s)?;
/// assert_eq!(p, DVec2::new(1.0, 0.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`]; [`Error::VanishingDenominator`] if `w_{n−1} + v_1 = 0`.
pub fn rational_c1_join_point<V: Vector>(prev: V, next: V, w_prev: f64, v_next: f64) -> Result<V> {
    check_finite("neighbour points", &[prev, next])?;
    check_scalars("weights", &[w_prev, v_next])?;
    let s = w_prev + v_next;
    if s == 0.0 {
        return Err(Error::VanishingDenominator { at: 0.0 });
    }
    Ok((prev * w_prev + next * v_next) / s)
}
