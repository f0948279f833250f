//! Bounding boxes, the convex hull of the control polygon and crossings
//! with a hyperplane (lecture Thm. 3.3.1, 3.3.5; chapter §6.4.8-6.4.9).

use alloc::vec::Vec;
use glam::DVec2;

use super::{BezierCurve, roots::bernstein_roots};
use crate::error::{Error, Result};
use crate::vector::{Vector, check_finite, check_scalar};

/// An axis-aligned box `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BoundingBox<V: Vector> {
    /// The lower corner.
    pub min: V,
    /// The upper corner.
    pub max: V,
}

impl<V: Vector> BoundingBox<V> {
    /// The smallest box holding every point (`None` for no points).
    pub fn of_points(points: &[V]) -> Option<Self> {
        let first = *points.first()?;
        Some(points.iter().fold(
            BoundingBox {
                min: first,
                max: first,
            },
            |b, p| b.including(*p),
        ))
    }

    /// The box grown to hold `p`.
    pub fn including(self, p: V) -> Self {
        BoundingBox {
            min: self.min.min_vec(p),
            max: self.max.max_vec(p),
        }
    }

    /// Whether `p` lies in the box, with a slack of `eps` per coordinate.
    pub fn contains(&self, p: V, eps: f64) -> bool {
        (0..V::DIM)
            .all(|i| self.min.coord(i) - eps <= p.coord(i) && p.coord(i) <= self.max.coord(i) + eps)
    }
}

/// A hyperplane `{x : n·x = c}` (a line in the plane), the test object of
/// the variation-diminishing property (lecture Thm. 3.3.5; chapter §6.4.9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hyperplane<V: Vector> {
    normal: V,
    offset: f64,
}

impl<V: Vector> Hyperplane<V> {
    /// The hyperplane `n·x = c`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite data; [`Error::Degenerate`] for a zero normal.
    pub fn new(normal: V, offset: f64) -> Result<Self> {
        check_finite("normal", core::slice::from_ref(&normal))?;
        check_scalar("offset", offset)?;
        if normal.norm_squared() == 0.0 {
            return Err(Error::Degenerate {
                what: "zero normal",
            });
        }
        Ok(Hyperplane { normal, offset })
    }

    /// The hyperplane through `point` with normal `normal`.
    ///
    /// # Errors
    /// As [`Hyperplane::new`].
    pub fn through(point: V, normal: V) -> Result<Self> {
        check_finite("point", core::slice::from_ref(&point))?;
        Hyperplane::new(normal, normal.dot(point))
    }

    /// `n·x − c`: positive on one side, negative on the other.
    #[inline]
    pub fn signed_value(&self, x: V) -> f64 {
        self.normal.dot(x) - self.offset
    }
}

impl Hyperplane<DVec2> {
    /// The line through two distinct points of the plane.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Degenerate`] if `a == b`.
    pub fn line_through(a: DVec2, b: DVec2) -> Result<Self> {
        check_finite("line points", &[a, b])?;
        Hyperplane::through(a, (b - a).perp())
    }
}

/// The convex hull of planar points, counter-clockwise without repeated
/// or collinear points (Andrew's monotone chain). O(m log m).
///
/// ```
/// use casteljau::curve::bezier::convex_hull;
/// use glam::DVec2;
/// let h = convex_hull(&[DVec2::ZERO, DVec2::new(1.0, 0.5), DVec2::X, DVec2::Y, DVec2::ONE]);
/// assert_eq!(h, vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]);
/// ```
pub fn convex_hull(points: &[DVec2]) -> Vec<DVec2> {
    let mut p: Vec<DVec2> = points.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: DVec2, a: DVec2, b: DVec2| (a - o).perp_dot(b - o);
    let mut hull: Vec<DVec2> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: &mut dyn Iterator<Item = &DVec2> = if pass == 0 {
            &mut p.iter()
        } else {
            &mut p.iter().rev()
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

impl<V: Vector> BezierCurve<V> {
    /// The number of sign changes of `h(b_i)` along the control polygon
    /// (zeros skipped): an upper bound of the number of times the curve
    /// crosses the hyperplane (variation diminution, lecture Thm. 3.3.5).
    pub fn polygon_crossings(&self, h: &Hyperplane<V>) -> usize {
        let mut last = 0.0f64;
        let mut count = 0;
        for p in &self.points {
            let v = h.signed_value(*p);
            if v != 0.0 {
                if last != 0.0 && (v > 0.0) != (last > 0.0) {
                    count += 1;
                }
                last = v;
            }
        }
        count
    }

    /// The global parameters in the interval where the curve meets the
    /// hyperplane, to within `tol` in the local parameter.
    ///
    /// ```
    /// use casteljau::{BezierCurve, curve::bezier::Hyperplane};
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let line = Hyperplane::line_through(DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5))?;
    /// let t = c.hyperplane_intersections(&line, 1e-14)?;
    /// assert_eq!(t.len(), 2);
    /// assert!(t.len() <= c.polygon_crossings(&line));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidTolerance`]; [`Error::Degenerate`] if the curve lies in the hyperplane.
    pub fn hyperplane_intersections(&self, h: &Hyperplane<V>, tol: f64) -> Result<Vec<f64>> {
        let coeffs: Vec<f64> = self.points.iter().map(|p| h.signed_value(*p)).collect();
        let roots = bernstein_roots(&coeffs, tol).map_err(|e| match e {
            Error::Degenerate { .. } => Error::Degenerate {
                what: "the curve lies in the hyperplane",
            },
            e => e,
        })?;
        Ok(roots.into_iter().map(|x| self.interval.global(x)).collect())
    }
}

impl BezierCurve<DVec2> {
    /// The convex hull of the control polygon, counter-clockwise; it holds
    /// the curve over its interval (lecture Thm. 3.3.1; chapter eq. 6.14).
    pub fn convex_hull(&self) -> Vec<DVec2> {
        convex_hull(&self.points)
    }
}
