//! Trimmed surfaces (lecture §7.7): a surface with closed contours in its
//! parameter domain, an outer one `Γ0` and inner ones `Γ1 … Γr`; a
//! parameter point belongs to the trimmed surface if it lies inside `Γ0`
//! and outside every `Γi` (L3032-L3035), decided by the parity of the
//! crossings of a ray (Thm. 7.4). The contours are closed polylines or any
//! planar curve of the core; the crossings of a spline contour are its
//! exact intersections with the ray (Bernstein roots of its pieces), and a
//! crossing is counted where the contour passes from one side of the ray
//! to the other, so that rays through vertices, along edges or tangent to
//! a contour count right.

use alloc::vec::Vec;
use glam::DVec2;

use super::traits::ParamSurface;
use crate::curve::Curve;
use crate::curve::bezier_spline::BezierSpline;
use crate::curve::bspline::BSplineCurve;
use crate::curve::intersect::{intersect, intersect_line, self_intersections};
use crate::curve::nurbs::NurbsCurve;
use crate::error::{Error, Result};
use crate::vector::check_finite;

/// A closed contour in the parameter domain.
#[derive(Clone, Debug, PartialEq)]
pub enum Contour {
    /// A closed polyline: its last point equals its first.
    Polyline(Vec<DVec2>),
    /// A closed B-spline curve.
    BSpline(BSplineCurve<DVec2>),
    /// A closed NURBS curve.
    Nurbs(NurbsCurve<DVec2>),
    /// A closed Bézier spline.
    Bezier(BezierSpline<DVec2>),
}

/// The accuracy of the contours' intersections, in parameter units.
const ACCURACY: f64 = 1e-12;

impl Contour {
    /// The contour as a curve of the core (`None` for a polyline).
    pub fn curve(&self) -> Option<&dyn Curve<Point = DVec2>> {
        match self {
            Contour::Polyline(_) => None,
            Contour::BSpline(c) => Some(c),
            Contour::Nurbs(c) => Some(c),
            Contour::Bezier(c) => Some(c),
        }
    }

    /// The contour as a polyline: itself, or the curve flattened to `tol`.
    ///
    /// # Errors
    /// As [`crate::curve::ParamCurveFlatten::flatten`].
    pub fn polyline(&self, tol: f64) -> Result<Vec<DVec2>> {
        match (self, self.curve()) {
            (Contour::Polyline(p), _) => Ok(p.clone()),
            (_, Some(c)) => c.flatten(tol),
            _ => Ok(Vec::new()),
        }
    }

    /// Twice the signed area (positive when counter-clockwise), of the
    /// contour flattened finely.
    fn signed_area2(&self) -> Result<f64> {
        let p = self.polyline(1e-6)?;
        Ok(p.windows(2).map(|w| w[0].perp_dot(w[1])).sum())
    }

    /// The same contour run the other way.
    fn reversed(&self) -> Result<Contour> {
        use crate::curve::ParamCurveSplit;
        Ok(match self {
            Contour::Polyline(p) => Contour::Polyline(p.iter().rev().copied().collect()),
            Contour::BSpline(c) => Contour::BSpline(c.reverse()?),
            Contour::Nurbs(c) => Contour::Nurbs(c.reverse()?),
            Contour::Bezier(c) => Contour::Bezier(c.reverse()?),
        })
    }

    /// Checks that the contour is closed, finite and does not cross itself.
    fn validate(&self) -> Result<()> {
        match (self, self.curve()) {
            (Contour::Polyline(p), _) => {
                if p.len() < 4 {
                    return Err(Error::TooShort {
                        what: "closed contour points (the last repeats the first)",
                        needed: 4,
                        got: p.len(),
                    });
                }
                check_finite("contour points", p)?;
                if p[0] != p[p.len() - 1] {
                    return Err(Error::Degenerate {
                        what: "contour: not closed",
                    });
                }
                let n = p.len() - 1;
                // two consecutive edges that double back on each other
                for i in 0..n {
                    let (a, b, c) = (p[i], p[i + 1], p[(i + 2) % n]);
                    let (e, f) = (b - a, c - b);
                    if e.perp_dot(f) == 0.0 && e.dot(f) < 0.0 {
                        return Err(Error::Degenerate {
                            what: "contour: crosses itself",
                        });
                    }
                }
                for i in 0..n {
                    for j in i + 1..n {
                        let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                        if !adjacent && segments_meet(p[i], p[i + 1], p[j], p[j + 1]) {
                            return Err(Error::Degenerate {
                                what: "contour: crosses itself",
                            });
                        }
                    }
                }
            }
            (_, Some(c)) => {
                let d = c.domain();
                if (c.eval(d.start()) - c.eval(d.end())).length()
                    > 1e-12 * (1.0 + c.eval(d.start()).length())
                {
                    return Err(Error::Degenerate {
                        what: "contour: not closed",
                    });
                }
                if !self_intersections(c, ACCURACY)?.hits.is_empty() {
                    return Err(Error::Degenerate {
                        what: "contour: crosses itself",
                    });
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// The number of times the contour passes from one side of the ray
    /// `{p + t (1, 0), t > 0}` to the other.
    fn crossings(&self, p: DVec2) -> Result<usize> {
        Ok(self.ray_crossings(p)?.len())
    }

    /// Where the contour passes from one side of the ray
    /// `{p + t (1, 0), t > 0}` to the other (lecture Thm. 7.4, Fig. 7.10):
    /// `p` lies inside the contour if their number is odd. A vertex on the
    /// ray belongs to the edge that leaves it upwards, a stretch along the
    /// ray or a touching point counts only if the contour changes sides
    /// there (the crossing is reported at the stretch's start).
    ///
    /// ```
    /// use casteljau::surface::trim::Contour;
    /// use glam::DVec2;
    /// let square = Contour::Polyline(vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y, DVec2::ZERO]);
    /// assert_eq!(square.ray_crossings(DVec2::new(0.5, 0.5))?, vec![DVec2::new(1.0, 0.5)]);
    /// assert!(square.ray_crossings(DVec2::new(1.5, 0.5))?.is_empty());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `p`; as
    /// [`crate::curve::intersect::intersect_line`] for a curve.
    pub fn ray_crossings(&self, p: DVec2) -> Result<Vec<DVec2>> {
        check_finite("ray origin", &[p])?;
        match (self, self.curve()) {
            (Contour::Polyline(pts), _) => Ok(pts
                .windows(2)
                .filter_map(|w| {
                    // the half-open rule: a vertex on the ray belongs to the
                    // edge that leaves the ray upwards
                    let (a, b) = (w[0], w[1]);
                    if (a.y > p.y) == (b.y > p.y) {
                        return None;
                    }
                    let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                    (x > p.x).then_some(DVec2::new(x, p.y))
                })
                .collect()),
            (_, Some(c)) => {
                let hit = intersect_line(c, p, p + DVec2::X, ACCURACY)?;
                let d = c.domain();
                let h = 1e-7 * d.len();
                // the side of the ray the contour is on at s (wrapping round)
                let side = |s: f64| {
                    let s = if s < d.start() {
                        s + d.len()
                    } else if s > d.end() {
                        s - d.len()
                    } else {
                        s
                    };
                    c.eval(s).y > p.y
                };
                let mut events: Vec<(f64, f64)> = hit
                    .hits
                    .iter()
                    .filter(|x| x.point.x > p.x)
                    .map(|x| (x.s, x.s))
                    .chain(
                        hit.overlaps
                            .iter()
                            .filter(|o| c.eval(o.s.start()).x > p.x || c.eval(o.s.end()).x > p.x)
                            .map(|o| (o.s.start(), o.s.end())),
                    )
                    .collect();
                events.sort_by(|a, b| a.0.total_cmp(&b.0));
                // a hit at the closing point appears at both ends of the domain
                events.dedup_by(|b, a| (b.0 - a.1).abs() <= h);
                if events.len() > 1
                    && events[0].0 - d.start() <= h
                    && d.end() - events[events.len() - 1].1 <= h
                {
                    events.pop();
                }
                Ok(events
                    .iter()
                    .filter(|(s0, s1)| side(s0 - h) != side(s1 + h))
                    .map(|(s0, _)| c.eval(*s0))
                    .collect())
            }
            _ => Ok(Vec::new()),
        }
    }

    /// A point on the contour.
    fn some_point(&self) -> Result<DVec2> {
        Ok(self.polyline(1e-3)?[0])
    }
}

pub(crate) fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let t = if d.length_squared() > 0.0 {
        ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + d * t - p).length()
}

/// Whether the closed segments `ab` and `cd` have a point in common.
fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: DVec2, q: DVec2, r: DVec2| distance_to_segment(r, p, q) == 0.0;
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

/// Whether two contours meet.
fn contours_meet(a: &Contour, b: &Contour) -> Result<bool> {
    match (a.curve(), b.curve()) {
        (Some(x), Some(y)) => {
            let i = intersect(x, y, ACCURACY)?;
            Ok(!i.hits.is_empty() || !i.overlaps.is_empty())
        }
        _ => {
            // a polyline against anything: the other flattened finely
            let (p, q) = (a.polyline(1e-9)?, b.polyline(1e-9)?);
            Ok(p.windows(2)
                .any(|s| q.windows(2).any(|t| segments_meet(s[0], s[1], t[0], t[1]))))
        }
    }
}

/// A surface trimmed by contours in its parameter domain.
///
/// ```
/// use casteljau::surface::trim::{Contour, TrimmedSurface};
/// use casteljau::surface::BezierPatch;
/// use glam::DVec2;
/// let patch = BezierPatch::new(vec![vec![0.0, 1.0], vec![2.0, 3.0]])?;
/// let square = |a: f64, b: f64| Contour::Polyline(vec![
///     DVec2::new(a, a), DVec2::new(b, a), DVec2::new(b, b), DVec2::new(a, b), DVec2::new(a, a)]);
/// let t = TrimmedSurface::new(patch, square(0.1, 0.9), vec![square(0.4, 0.6)])?;
/// assert!(t.contains(DVec2::new(0.2, 0.5))?);
/// assert!(!t.contains(DVec2::new(0.5, 0.5))?); // in the hole
/// assert!(!t.contains(DVec2::new(0.95, 0.5))?); // outside the outer contour
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct TrimmedSurface<S> {
    surface: S,
    outer: Contour,
    inner: Vec<Contour>,
    /// Every contour (the outer first) flattened to `1e-9`, for the
    /// boundary test.
    fine: Vec<Vec<DVec2>>,
}

impl<S: ParamSurface> TrimmedSurface<S> {
    /// The surface trimmed by `outer` and the holes `inner`, validated: every
    /// contour closed, finite, not crossing itself and inside the domain;
    /// the inner contours inside the outer one, apart from it and from each
    /// other and not nested; the orientation normalized (the outer contour
    /// counter-clockwise, the inner ones clockwise).
    ///
    /// # Errors
    /// [`Error::TooShort`] for a polyline of fewer than 4 points;
    /// [`Error::NonFinite`]; [`Error::Degenerate`] naming what is wrong: a
    /// contour not closed, crossing itself, two contours meeting, an inner
    /// contour outside the outer one or inside another;
    /// [`Error::ParameterOutOfRange`] for a contour leaving the domain.
    pub fn new(surface: S, outer: Contour, inner: Vec<Contour>) -> Result<Self> {
        let (du, dv) = surface.domain();
        for c in core::iter::once(&outer).chain(&inner) {
            c.validate()?;
            if let Some(p) = c
                .polyline(1e-6)?
                .into_iter()
                .find(|p| !(du.contains(p.x) && dv.contains(p.y)))
            {
                return Err(Error::ParameterOutOfRange {
                    what: "contour point (outside the surface's domain)",
                    value: if du.contains(p.x) { p.y } else { p.x },
                });
            }
        }
        for (k, a) in inner.iter().enumerate() {
            if contours_meet(&outer, a)? {
                return Err(Error::Degenerate {
                    what: "trimming: an inner contour meets the outer one",
                });
            }
            if outer.crossings(a.some_point()?)? % 2 == 0 {
                return Err(Error::Degenerate {
                    what: "trimming: an inner contour lies outside the outer one",
                });
            }
            for b in &inner[k + 1..] {
                if contours_meet(a, b)? {
                    return Err(Error::Degenerate {
                        what: "trimming: two inner contours meet",
                    });
                }
                if a.crossings(b.some_point()?)? % 2 == 1 || b.crossings(a.some_point()?)? % 2 == 1
                {
                    return Err(Error::Degenerate {
                        what: "trimming: an inner contour lies inside another",
                    });
                }
            }
        }
        let outer = if outer.signed_area2()? < 0.0 {
            outer.reversed()?
        } else {
            outer
        };
        let inner = inner
            .into_iter()
            .map(|c| {
                if c.signed_area2()? > 0.0 {
                    c.reversed()
                } else {
                    Ok(c)
                }
            })
            .collect::<Result<Vec<_>>>()?;
        let fine = core::iter::once(&outer)
            .chain(&inner)
            .map(|c| c.polyline(1e-9))
            .collect::<Result<Vec<_>>>()?;
        Ok(TrimmedSurface {
            surface,
            outer,
            inner,
            fine,
        })
    }

    /// The distance from `p` to the nearest contour (flattened to `1e-9`).
    pub fn distance_to_contours(&self, p: DVec2) -> f64 {
        self.fine
            .iter()
            .flat_map(|pts| pts.windows(2).map(|w| distance_to_segment(p, w[0], w[1])))
            .fold(f64::INFINITY, f64::min)
    }

    /// The untrimmed surface.
    pub fn surface(&self) -> &S {
        &self.surface
    }

    /// The outer contour (counter-clockwise).
    pub fn outer(&self) -> &Contour {
        &self.outer
    }

    /// The inner contours (clockwise).
    pub fn inner(&self) -> &[Contour] {
        &self.inner
    }

    /// Whether the parameter point `p` belongs to the trimmed surface: an
    /// odd number of crossings of the outer contour by the ray from `p`,
    /// and an even number for every inner one (lecture Thm. 7.4). A point
    /// on a contour belongs to it (the trimmed surface is closed).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `p`.
    pub fn contains(&self, p: DVec2) -> Result<bool> {
        check_finite("parameter point", &[p])?;
        if self.distance_to_contours(p) <= 1e-12 * (1.0 + p.length()) {
            return Ok(true);
        }
        if self.outer.crossings(p)? % 2 == 0 {
            return Ok(false);
        }
        for c in &self.inner {
            if c.crossings(p)? % 2 == 1 {
                return Ok(false);
            }
        }
        Ok(true)
    }
}

/// A trimmed surface evaluates as its surface (the contours decide which
/// parameters belong to it: [`TrimmedSurface::contains`]).
impl<S: ParamSurface> ParamSurface for TrimmedSurface<S> {
    type Point = S::Point;
    fn domain(&self) -> (crate::interval::Interval, crate::interval::Interval) {
        self.surface.domain()
    }
    fn eval(&self, u: f64, v: f64) -> S::Point {
        self.surface.eval(u, v)
    }
}

impl<S: super::traits::ParamSurfaceDeriv> super::traits::ParamSurfaceDeriv for TrimmedSurface<S> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> S::Point {
        self.surface.deriv(u, v, ku, kv)
    }
}

#[cfg(test)]
mod tests;
