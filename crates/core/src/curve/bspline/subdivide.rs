//! Subdivision of B-splines by midpoint refinement: Chaikin corner cutting
//! (degree 2), the cubic rules and the Lane-Riesenfeld scheme for any
//! degree (lecture §4.5.5, Examples 1-4).

use alloc::vec::Vec;

use super::curve::BSplineCurve;
use super::knots::KnotVector;
use crate::error::{Error, Result};
use crate::vector::Vector;

impl<V: Vector> BSplineCurve<V> {
    /// One subdivision step (lecture §4.5.5): the midpoint of every
    /// non-empty span of the domain is inserted, and the `n` knots beyond
    /// each end of the domain are respaced the same way (halving the gaps
    /// towards the domain), so that a uniform knot vector stays uniform with
    /// half the spacing. The curve is unchanged on its domain; the control
    /// polygon converges to it. For uniform knots the new points are those of
    /// [`chaikin`], [`cubic_subdivision`] and [`lane_riesenfeld`]; for clamped
    /// knots it is plain midpoint insertion, which for cubics follows the
    /// end rules of lecture L1887-L1889 (corrected). The new control points
    /// are blossom values of the pieces (lecture Thm. 4.2). O(m n³).
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// // lecture L1874-L1878: quadratic, uniform knots 0..7 — Chaikin corner cutting
    /// let t = KnotVector::uniform(5, 2, 0.0, 7.0)?;
    /// let c = BSplineCurve::new(t, vec![0.0, 4.0, 8.0, 0.0, 4.0])?;
    /// let s = c.subdivide_uniform()?;
    /// assert_eq!(s.points(), &[1.0, 3.0, 5.0, 7.0, 6.0, 2.0, 1.0, 3.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NumericOverflow`].
    pub fn subdivide_uniform(&self) -> Result<Self> {
        let n = self.degree();
        let t = self.knots().knots();
        let m = self.points().len();
        let halve = |side: &[f64]| -> Vec<f64> {
            // side runs away from the domain: side[0] is the domain end.
            // (Equal neighbours get no midpoint: that would raise a multiplicity.)
            let mut out = alloc::vec![side[0]];
            for w in side.windows(2) {
                if w[0] != w[1] {
                    out.push(0.5 * (w[0] + w[1]));
                }
                out.push(w[1]);
            }
            out
        };
        // Knots before the domain, from t_n outwards, halved; keep n of them.
        let left: Vec<f64> = t[..=n].iter().rev().copied().collect();
        let mut new: Vec<f64> = halve(&left)[1..=n].iter().rev().copied().collect();
        for w in t[n..=m].windows(2) {
            new.push(w[0]);
            if w[0] < w[1] {
                new.push(0.5 * (w[0] + w[1]));
            }
        }
        new.push(t[m]);
        new.extend_from_slice(&halve(&t[m..])[1..=n]);
        let kv = KnotVector::new(new, n)?;
        // The interior midpoints by refinement (convex combinations only); the
        // respaced exterior knots, if any, then change the first and last n points.
        let mids: Vec<f64> = t[n..=m]
            .windows(2)
            .filter(|w| w[0] < w[1])
            .map(|w| 0.5 * (w[0] + w[1]))
            .collect();
        let refined = self.refine(&mids)?;
        if refined.knots() == &kv {
            return Ok(refined);
        }
        refined.reexpress(kv)
    }
}

/// Chaikin's corner cutting (lecture §4.5.5, Example 2; Chaikin 1974):
/// `d̄_{2i} = ¾ d_i + ¼ d_{i+1}`, `d̄_{2i+1} = ¼ d_i + ¾ d_{i+1}`,
/// i = 0..m−2: the midpoint refinement of a quadratic B-spline on uniform knots.
///
/// ```
/// let p = casteljau::curve::bspline::chaikin(&[0.0, 4.0, 8.0])?;
/// assert_eq!(p, vec![1.0, 3.0, 5.0, 7.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for fewer than 2 points.
pub fn chaikin<V: Vector>(points: &[V]) -> Result<Vec<V>> {
    lane_riesenfeld(points, 2)
}

/// The cubic rules (lecture §4.5.5, Example 4): `d̄_{2i} = (d_i + d_{i+1})/2`,
/// i = 0..m−2, and `d̄_{2i+1} = (d_i + 6 d_{i+1} + d_{i+2})/8`, i = 0..m−3.
///
/// ```
/// let p = casteljau::curve::bspline::cubic_subdivision(&[0.0, 8.0, 0.0, 8.0])?;
/// assert_eq!(p, vec![4.0, 6.0, 4.0, 2.0, 4.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for fewer than 3 points.
pub fn cubic_subdivision<V: Vector>(points: &[V]) -> Result<Vec<V>> {
    lane_riesenfeld(points, 3)
}

/// The Lane-Riesenfeld algorithm: double every point, then average
/// neighbours `degree` times. For a uniform B-spline of that degree this is
/// midpoint refinement of every span of the domain (2m − n points from m);
/// `degree = 2` is Chaikin, `degree = 3` the cubic rules. O(m n).
///
/// ```
/// use casteljau::curve::bspline::lane_riesenfeld;
/// assert_eq!(lane_riesenfeld(&[0.0, 16.0, 0.0, 16.0, 0.0], 4)?, vec![10.0, 10.0, 6.0, 6.0, 10.0, 10.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] unless there are more points than `degree`;
/// [`Error::InvalidDegree`] for degree 0.
pub fn lane_riesenfeld<V: Vector>(points: &[V], degree: usize) -> Result<Vec<V>> {
    if degree == 0 {
        return Err(Error::InvalidDegree {
            degree: 0,
            requested: 1,
        });
    }
    if points.len() <= degree {
        return Err(Error::TooShort {
            what: "control points",
            needed: degree.saturating_add(1),
            got: points.len(),
        });
    }
    let mut w: Vec<V> = Vec::with_capacity(2 * points.len());
    for p in points {
        w.push(*p);
        w.push(*p);
    }
    for _ in 0..degree {
        for i in 0..w.len() - 1 {
            w[i] = (w[i] + w[i + 1]) * 0.5;
        }
        w.pop();
    }
    // Doubling then n averagings leaves 2m − n points; the first corresponds
    // to the refined knot vector's first control point.
    crate::vector::check_result("subdivided points", &w)?;
    Ok(w)
}
