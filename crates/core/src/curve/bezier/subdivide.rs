//! Subdivision, restriction (with extrapolation), reversal and affine maps
//! (lecture §3.2.2, Thm. 3.4; chapter §6.8, §6.10).

use alloc::vec::Vec;

use super::BezierCurve;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::split_points;
use crate::vector::{Vector, check_result, check_scalar};

impl<V: Vector> BezierCurve<V> {
    /// Splits at a global parameter `u` strictly inside the interval into
    /// the curves over `[s, u]` and `[u, t]`; together they trace the same
    /// curve (lecture Thm. 3.4; chapter §6.8, eq. 6.17). O(n²).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec3;
    /// // chapter Ex. 6.12: split at t = 1/3
    /// let c = BezierCurve::new(vec![
    ///     DVec3::new(0.0, 1.0, 1.0), DVec3::new(1.0, 1.0, 0.0),
    ///     DVec3::new(4.0, 2.0, 0.0), DVec3::new(6.0, 1.0, 1.0),
    /// ])?;
    /// let (l, r) = c.subdivide(0.5)?;
    /// assert_eq!(l.points()[3], DVec3::new(21.0 / 8.0, 11.0 / 8.0, 0.25));
    /// assert_eq!(r.points()[1], DVec3::new(15.0 / 4.0, 1.5, 0.25));
    /// assert_eq!(l.domain().end(), 0.5);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `u`; [`Error::ParameterOutOfRange`]
    /// unless `s < u < t`.
    pub fn subdivide(&self, u: f64) -> Result<(Self, Self)> {
        check_scalar("split parameter", u)?;
        let (s, t) = (self.interval.start(), self.interval.end());
        if !(s < u && u < t) {
            return Err(Error::ParameterOutOfRange {
                what: "split parameter",
                value: u,
            });
        }
        let (left, right) = split_points(&self.points, self.interval.local(u));
        Ok((
            BezierCurve::from_parts(left, Interval::new(s, u)?),
            BezierCurve::from_parts(right, Interval::new(u, t)?),
        ))
    }

    /// The same polynomial over `[a, b]`: control points
    /// `f(a^(n−r), b^r)` (chapter §6.10, eq. 6.22 and L871; lecture Thm. 3.1).
    /// `[a, b]` may lie partly or wholly outside the interval
    /// (extrapolation). The result keeps the domain `[a, b]`; see
    /// [`BezierCurve::restrict_to_unit`] for the chapter's `Q(t) = P((b−a)t + a)` over `[0, 1]`.
    /// O(n²).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// // chapter §6.10 table: [1, 2] gives (2,0), (1,-2), (-3,-6), (-14,-12)
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let q = c.restrict_to_unit(1.0, 2.0)?;
    /// assert_eq!(q.points()[3], DVec2::new(-14.0, -12.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidInterval`] unless `a < b` are finite;
    /// [`Error::NumericOverflow`] if far extrapolation overflows.
    pub fn restrict(&self, a: f64, b: f64) -> Result<Self> {
        let target = Interval::new(a, b)?;
        let points = self.blossom_points(a, b);
        check_result("restricted control points", &points)?;
        Ok(BezierCurve::from_parts(points, target))
    }

    /// [`BezierCurve::restrict`] followed by reparametrization to `[0, 1]`:
    /// `Q(x) = F(a + x (b − a))` (chapter §6.10, L871-L873).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let q = c.restrict_to_unit(0.0, 0.5)?;
    /// assert_eq!(q.points()[3], DVec2::new(1.75, 1.5)); // chapter §6.10 table
    /// assert_eq!(q.domain(), casteljau::Interval::UNIT);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::restrict`].
    pub fn restrict_to_unit(&self, a: f64, b: f64) -> Result<Self> {
        Ok(self.restrict(a, b)?.with_domain(Interval::UNIT))
    }

    /// `f(a^(n−r), b^r)` for r = 0..n in O(n²) by two splits: either the
    /// right part at `a` followed by the left part of that at `b`, or the left
    /// part at `b` followed by the right part at `a`. Of the two, the order
    /// whose affine ratios amplify rounding least is used: a de Casteljau step
    /// at ratio `x` magnifies errors by up to `|x| + |1 − x|` (1 inside `[0, 1]`).
    fn blossom_points(&self, a: f64, b: f64) -> Vec<V> {
        let (s, t) = (self.interval.start(), self.interval.end());
        let growth = |x: f64| x.abs() + (1.0 - x).abs();
        // Order A needs a != t, order B needs b != s; a < b rules out both failing.
        let order_a = (a != t).then(|| {
            let (x1, x2) = (self.interval.local(a), (b - a) / (t - a));
            (growth(x1) * growth(x2), x1, x2)
        });
        let order_b = (b != s).then(|| {
            let (x1, x2) = (self.interval.local(b), (a - s) / (b - s));
            (growth(x1) * growth(x2), x1, x2)
        });
        let use_a = match (order_a, order_b) {
            (Some(oa), Some(ob)) => oa.0 <= ob.0,
            (a_ok, _) => a_ok.is_some(),
        };
        match (order_a, order_b) {
            (Some((_, x1, x2)), _) if use_a => {
                let (_, right) = split_points(&self.points, x1);
                split_points(&right, x2).0
            }
            (_, Some((_, x1, x2))) => {
                let (left, _) = split_points(&self.points, x1);
                split_points(&left, x2).1
            }
            // Unreachable for a < b; the points themselves are the honest answer.
            _ => self.points.clone(),
        }
    }

    /// The reversed curve `G(u) = F(s + t − u)`: the same point set traced
    /// backwards, with the control points in reverse order (chapter §6.2,
    /// requirement 4; lecture Thm. 2.2.5). O(n).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let r = c.reverse();
    /// assert_eq!(r.eval(0.25), c.eval(0.75));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn reverse(&self) -> Self {
        let mut points = self.points.clone();
        points.reverse();
        BezierCurve::from_parts(points, self.interval)
    }

    /// The image under an affine map `φ`, applied to the control points
    /// (affine invariance, lecture Thm. 3.3.4; chapter §6.4.10). A map that
    /// is not affine gives a curve that is not `φ ∘ F` (e.g. a perspective).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::{DMat2, DVec2};
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::ONE])?;
    /// let rot = DMat2::from_angle(0.3);
    /// let m = c.map(|p| rot * p + DVec2::new(2.0, 0.0))?;
    /// assert!((m.eval(0.4) - (rot * c.eval(0.4) + DVec2::new(2.0, 0.0))).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`] if the map yields a non-finite point.
    pub fn map<W: Vector>(&self, phi: impl Fn(V) -> W) -> Result<BezierCurve<W>> {
        BezierCurve::with_interval(self.points.iter().map(|p| phi(*p)).collect(), self.interval)
    }
}
