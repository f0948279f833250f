//! Splitting, reversing and reparametrizing B-spline curves (lecture
//! §4.5.2: a knot of full multiplicity `n` puts a control point on the
//! curve and cuts it into two B-splines).

use alloc::vec::Vec;

use super::curve::BSplineCurve;
use super::knots::KnotVector;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Vector, check_scalar};

impl<V: Vector> BSplineCurve<V> {
    /// The two B-splines of the curve before and after `u`, strictly inside
    /// the domain: `u` is inserted up to multiplicity `n` (Boehm, lecture
    /// Algorithm 4.2), which puts a control point `d_{r−1} = F(u)` on the
    /// curve; the left part keeps the knots before `u` and ends with `n + 1`
    /// copies of it, the right part starts with `n + 1` copies. O(n² + m).
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// use glam::DVec2;
    /// let c = BSplineCurve::clamped_uniform(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0), DVec2::new(5.0, 1.0)], 3)?;
    /// let (l, r) = c.split(0.4)?;
    /// assert_eq!((l.domain().end(), r.domain().start()), (0.4, 0.4));
    /// assert!((l.eval(0.2) - c.eval(0.2)).length() < 1e-14);
    /// assert!((r.eval(0.7) - c.eval(0.7)).length() < 1e-14);
    /// assert_eq!(l.eval(0.4), r.eval(0.4)); // the shared control point
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] unless `u` lies
    /// strictly inside the domain; [`Error::InvalidDegree`] for degree 0.
    pub fn split(&self, u: f64) -> Result<(Self, Self)> {
        check_scalar("split parameter", u)?;
        let d = self.domain();
        if !(u > d.start() && u < d.end()) {
            return Err(Error::ParameterOutOfRange {
                what: "split parameter (strictly inside the domain)",
                value: u,
            });
        }
        let n = self.degree();
        if n == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 1,
            });
        }
        let have = self.knots().multiplicity(u);
        let full = if have < n {
            self.insert_knot_times(u, n - have)?
        } else {
            self.clone()
        };
        let t = full.knots().knots();
        let p = full.points();
        let r = t.partition_point(|&x| x < u);
        let mut lk: Vec<f64> = t[..r].to_vec();
        lk.extend(core::iter::repeat_n(u, n + 1));
        let mut rk: Vec<f64> = alloc::vec![u; n + 1];
        rk.extend_from_slice(&t[r + n..]);
        let left = BSplineCurve::new(KnotVector::new(lk, n)?, p[..r].to_vec())?;
        let right = BSplineCurve::new(KnotVector::new(rk, n)?, p[r - 1..].to_vec())?;
        Ok((left, right))
    }

    /// The curve traversed backwards over the same domain:
    /// `G(u) = F(s + e − u)`, with the knots reflected in the domain and the
    /// control points in reverse order.
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 1.0, 3.0, 2.0, 5.0], 3)?;
    /// let r = c.reverse()?;
    /// assert!((r.eval(0.25) - c.eval(0.75)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Knots`] if the reflection rounds two knots together
    /// (knots near the limits of `f64`).
    pub fn reverse(&self) -> Result<Self> {
        let d = self.domain();
        let knots: Vec<f64> = self
            .knots()
            .knots()
            .iter()
            .rev()
            .map(|&t| d.reflect(t))
            .collect();
        let points: Vec<V> = self.points().iter().rev().copied().collect();
        BSplineCurve::new(KnotVector::new(knots, self.degree())?, points)
    }

    /// The same curve over the domain `to`: every knot mapped by the affine
    /// map of the domain onto `to` (the control points stay).
    ///
    /// ```
    /// use casteljau::{BSplineCurve, Interval};
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 1.0, 3.0, 2.0, 5.0], 3)?;
    /// let m = c.with_domain(Interval::new(2.0, 6.0)?)?;
    /// assert!((m.eval(3.0) - c.eval(0.25)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`KnotVector::new`] for the mapped knots.
    pub fn with_domain(&self, to: Interval) -> Result<Self> {
        let d = self.domain();
        let knots: Vec<f64> = self
            .knots()
            .knots()
            .iter()
            .map(|&t| to.global(d.local(t)))
            .collect();
        BSplineCurve::new(
            KnotVector::new(knots, self.degree())?,
            self.points().to_vec(),
        )
    }
}
