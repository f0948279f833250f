//! Operations on B-spline surfaces, each the curve operation on every lane
//! of one direction (the columns for `u`, the rows for `v`): knot
//! insertion and refinement (lecture §7.5, Boehm and Oslo on rows and
//! columns), knot removal, degree elevation, and the conversion to Bézier
//! patches.

use alloc::vec::Vec;

use super::BSplineSurface;
use crate::curve::bspline::{BSplineCurve, KnotRemoval, KnotVector};
use crate::error::{Error, Result};
use crate::surface::bezier::BezierPatch;
use crate::surface::bezier::ops::Direction;
use crate::vector::Vector;

impl<V: Vector> BSplineSurface<V> {
    /// The curves of the lanes of direction `d`.
    fn lane_curves(&self, d: Direction) -> Vec<BSplineCurve<V>> {
        let (rows, cols) = self.shape();
        match d {
            Direction::U => (0..cols)
                .map(|j| {
                    let col = (0..rows).map(|i| self.net()[i * cols + j]).collect();
                    BSplineCurve::from_parts(self.knots_u().clone(), col)
                })
                .collect(),
            Direction::V => (0..rows)
                .map(|i| {
                    BSplineCurve::from_parts(
                        self.knots_v().clone(),
                        self.net()[i * cols..(i + 1) * cols].to_vec(),
                    )
                })
                .collect(),
        }
    }

    /// The surface whose lanes of direction `d` are `curves` (all on the same
    /// knot vector, which becomes that direction's).
    fn with_lane_curves(&self, d: Direction, curves: Vec<BSplineCurve<V>>) -> Result<Self> {
        let Some(first) = curves.first() else {
            return Err(Error::TooShort {
                what: "lanes",
                needed: 1,
                got: 0,
            });
        };
        let knots = first.knots().clone();
        let len = first.points().len();
        match d {
            Direction::U => {
                let mut net = Vec::with_capacity(len * curves.len());
                for i in 0..len {
                    net.extend(curves.iter().map(|c| c.points()[i]));
                }
                BSplineSurface::new(knots, self.knots_v().clone(), net)
            }
            Direction::V => {
                let net = curves
                    .iter()
                    .flat_map(|c| c.points().iter().copied())
                    .collect();
                BSplineSurface::new(self.knots_u().clone(), knots, net)
            }
        }
    }

    /// Every lane of direction `d` through the curve operation `f`.
    fn map_lanes(
        &self,
        d: Direction,
        f: impl Fn(&BSplineCurve<V>) -> Result<BSplineCurve<V>>,
    ) -> Result<Self> {
        let curves = self
            .lane_curves(d)
            .iter()
            .map(f)
            .collect::<Result<Vec<_>>>()?;
        self.with_lane_curves(d, curves)
    }

    /// The two surfaces before and after `t` in direction `d`, strictly
    /// inside that direction's domain: every lane is split as a curve
    /// ([`BSplineCurve::split`], `t` inserted to full multiplicity, lecture
    /// §4.5.2), so the two parts share the isoparametric curve at `t`.
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// use casteljau::surface::{BSplineSurface, Direction, ParamSurface};
    /// let k = KnotVector::clamped(5, 3, 0.0, 1.0)?;
    /// let s = BSplineSurface::new(k.clone(), k, (0..25).map(|x| ((x * 7) % 11) as f64).collect())?;
    /// let (a, b) = s.split(Direction::V, 0.3)?;
    /// assert_eq!((a.domain().1.end(), b.domain().1.start()), (0.3, 0.3));
    /// assert!((a.eval(0.6, 0.1) - s.eval(0.6, 0.1)).abs() < 1e-13);
    /// assert!((b.eval(0.6, 0.8) - s.eval(0.6, 0.8)).abs() < 1e-13);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::split`]: `t` not strictly inside the domain, not
    /// finite.
    pub fn split(&self, d: Direction, t: f64) -> Result<(Self, Self)> {
        let (mut left, mut right) = (Vec::new(), Vec::new());
        for c in self.lane_curves(d) {
            let (l, r) = c.split(t)?;
            left.push(l);
            right.push(r);
        }
        Ok((
            self.with_lane_curves(d, left)?,
            self.with_lane_curves(d, right)?,
        ))
    }

    /// The same surface with `knot` inserted once in direction `d` (Boehm's
    /// algorithm on every lane, lecture Alg. 4.2).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// use casteljau::surface::{BSplineSurface, Direction, ParamSurface};
    /// let k = KnotVector::clamped(4, 3, 0.0, 1.0)?;
    /// let s = BSplineSurface::new(k.clone(), k, (0..16).map(|x| x as f64).collect())?;
    /// let r = s.insert_knot(Direction::U, 0.3)?;
    /// assert_eq!(r.shape(), (5, 4));
    /// assert!((r.eval(0.2, 0.7) - s.eval(0.2, 0.7)).abs() < 1e-13);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::insert_knot`]: outside the domain, a multiplicity
    /// above the degree.
    pub fn insert_knot(&self, d: Direction, knot: f64) -> Result<Self> {
        self.map_lanes(d, |c| c.insert_knot(knot))
    }

    /// The same surface with the knots `new` (non-decreasing) inserted in
    /// direction `d` (knot refinement, the Oslo algorithm on every lane).
    ///
    /// # Errors
    /// As [`BSplineCurve::refine`].
    pub fn refine(&self, d: Direction, new: &[f64]) -> Result<Self> {
        self.map_lanes(d, |c| c.refine(new))
    }

    /// The same surface with the degree in direction `d` raised by one.
    ///
    /// # Errors
    /// As [`BSplineCurve::elevate`].
    pub fn elevate(&self, d: Direction) -> Result<Self> {
        self.map_lanes(d, BSplineCurve::elevate)
    }

    /// Removes one copy of `knot` in direction `d` if no lane moves by more
    /// than `tol` (the removal of lecture §4.5.4 on every lane; the error is
    /// the largest of the lanes' bounds).
    ///
    /// # Errors
    /// As [`BSplineCurve::remove_knot`], the first lane that refuses.
    pub fn remove_knot(&self, d: Direction, knot: f64, tol: f64) -> Result<KnotRemoval<Self>> {
        let mut error = 0.0f64;
        let mut curves = Vec::new();
        for c in self.lane_curves(d) {
            let r = c.remove_knot(knot, tol)?;
            error = error.max(r.error);
            curves.push(r.curve);
        }
        Ok(KnotRemoval {
            curve: self.with_lane_curves(d, curves)?,
            error,
        })
    }

    /// The Bézier patches of the surface, one per pair of non-empty spans,
    /// as `(span in u, span in v, patch)` with the spans counted from 0: the
    /// Bézier form of every column (lecture §4.5.2), then of every row of
    /// the result.
    ///
    /// # Errors
    /// As [`BSplineCurve::to_bezier_spline`].
    pub fn to_bezier_patches(&self) -> Result<Vec<(usize, usize, BezierPatch<V>)>> {
        let (n, m) = self.degree();
        // along u: each column becomes its segments of n + 1 points
        let cols: Vec<Vec<Vec<V>>> = self
            .lane_curves(Direction::U)
            .iter()
            .map(|c| {
                Ok(c.to_bezier_spline()?
                    .segments()
                    .iter()
                    .map(|s| s.points().to_vec())
                    .collect())
            })
            .collect::<Result<_>>()?;
        let su = cols.first().map_or(0, Vec::len);
        let mut out = Vec::new();
        for a in 0..su {
            // the rows of segment a: point r of every column's segment a is a
            // B-spline in v on the v knots
            let rows: Vec<Vec<Vec<V>>> = (0..=n)
                .map(|r| {
                    let pts = cols.iter().map(|c| c[a][r]).collect();
                    let seg = BSplineCurve::new(self.knots_v().clone(), pts)?.to_bezier_spline()?;
                    Ok(seg.segments().iter().map(|s| s.points().to_vec()).collect())
                })
                .collect::<Result<_>>()?;
            let sv = rows.first().map_or(0, Vec::len);
            for b in 0..sv {
                let net: Vec<V> = (0..=n).flat_map(|r| rows[r][b].iter().copied()).collect();
                out.push((a, b, BezierPatch::from_net(n + 1, m + 1, net)?));
            }
        }
        Ok(out)
    }
}

/// The knots that `b` has beyond `a` (with multiplicity), for merging two
/// knot vectors of the same degree and domain.
pub(crate) fn missing_knots(a: &KnotVector, b: &KnotVector) -> Vec<f64> {
    let mut out = Vec::new();
    for (x, mb) in b.distinct() {
        let ma = a.multiplicity(x);
        for _ in ma..mb {
            out.push(x);
        }
    }
    out
}
