//! One polynomial or rational Bézier piece of a curve: the common form on
//! which flattening, nearest points, tight boxes and intersections are
//! written once for every curve type (see [`crate::curve::ParamCurveBezier`]).
//!
//! A rational piece `R(x) = Σ w_i b_i B_i^n(x) / Σ w_i B_i^n(x)` is stored as
//! its weighted points `w_i b_i` and its weights `w_i` (lecture §5.1: the
//! homogeneous control points), so that de Casteljau's algorithm runs on
//! both without the projective machinery and any [`Vector`] type works.

use alloc::borrow::Cow;

use crate::curve::bezier::BoundingBox;
use crate::curve::bezier::split_points;
use crate::interval::Interval;
use crate::vector::Vector;

/// A Bézier piece over a global parameter interval, polynomial or rational.
///
/// ```
/// use casteljau::curve::{BezierPiece, ParamCurveBezier};
/// use casteljau::BSplineCurve;
/// use glam::DVec2;
/// let c = BSplineCurve::clamped_uniform(vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y], 2)?;
/// let mut spans = Vec::new();
/// c.for_each_piece(&mut |p: BezierPiece<'_, DVec2>| spans.push((p.domain(), p.point(1))));
/// assert_eq!(spans.len(), 2);
/// assert_eq!(spans[0].1, DVec2::X); // the middle Bézier point of the first span
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BezierPiece<'a, V: Vector> {
    interval: Interval,
    /// The control points, weighted by `weights` when there are weights.
    points: Cow<'a, [V]>,
    weights: Option<Cow<'a, [f64]>>,
}

impl<'a, V: Vector> BezierPiece<'a, V> {
    /// A polynomial piece with control points `points` over `interval`
    /// (at least one point).
    pub fn polynomial(points: Cow<'a, [V]>, interval: Interval) -> Self {
        debug_assert!(!points.is_empty());
        BezierPiece {
            interval,
            points,
            weights: None,
        }
    }

    /// A rational piece with weighted control points `w_i b_i` and weights
    /// `w_i` (of the same length) over `interval`. Weights that are all
    /// negative are negated with their points (the same curve), so that a
    /// piece with a positive denominator has positive weights after enough
    /// subdivision.
    pub fn rational(weighted: Cow<'a, [V]>, weights: Cow<'a, [f64]>, interval: Interval) -> Self {
        debug_assert_eq!(weighted.len(), weights.len());
        if weights.iter().all(|w| *w < 0.0) {
            return BezierPiece {
                interval,
                points: Cow::Owned(weighted.iter().map(|p| -*p).collect()),
                weights: Some(Cow::Owned(weights.iter().map(|w| -w).collect())),
            };
        }
        BezierPiece {
            interval,
            points: weighted,
            weights: Some(weights),
        }
    }

    /// The global parameter interval of the piece.
    pub fn domain(&self) -> Interval {
        self.interval
    }

    /// The degree `n` (one less than the number of control points).
    pub fn degree(&self) -> usize {
        self.points.len() - 1
    }

    /// The weights of a rational piece (`None` for a polynomial one).
    pub fn weights(&self) -> Option<&[f64]> {
        self.weights.as_deref()
    }

    /// The control points as stored: `b_i`, or `w_i b_i` for a rational piece.
    pub fn weighted_points(&self) -> &[V] {
        &self.points
    }

    /// Control point `i`, projected (`w_i b_i / w_i`; for a zero weight the
    /// point is not finite). Panics-free: `i` is clamped to the last point.
    pub fn point(&self, i: usize) -> V {
        let i = i.min(self.points.len() - 1);
        match &self.weights {
            None => self.points[i],
            Some(w) => self.points[i] / w[i],
        }
    }

    /// Whether every weight is positive (always true for polynomial pieces):
    /// then the piece lies in the convex hull of its projected control points
    /// (lecture Thm. 3.3.1, §5.1.1).
    pub fn has_hull(&self) -> bool {
        self.weights
            .as_ref()
            .is_none_or(|w| w.iter().all(|x| *x > 0.0))
    }

    /// The point at the local parameter `x ∈ [0, 1]` by de Casteljau's
    /// algorithm (on the weighted points and the weights for a rational piece).
    pub fn eval_local(&self, x: f64) -> V {
        use crate::kernel::{de_casteljau_in_place, with_scratch};
        let p = with_scratch(&self.points, |w| de_casteljau_in_place(w, x));
        match &self.weights {
            None => p,
            Some(w) => p / with_scratch(w, |w| de_casteljau_in_place(w, x)),
        }
    }

    /// The derivatives of orders `0..out.len()` at the local parameter `x`
    /// with respect to the global parameter: the differences of the
    /// (weighted) points give those of the numerator `A = Σ w_i b_i B_i^n`
    /// and the denominator `W = Σ w_i B_i^n`, and the Leibniz rule
    /// `R^(k) = (A^(k) − Σ_{i≥1} C(k, i) W^(i) R^(k−i)) / W` those of the
    /// piece (lecture §5.1.3). O(k n²).
    pub fn derivs_local(&self, x: f64, out: &mut [V]) {
        let len = self.points.len();
        const STACK: usize = 16;
        use crate::kernel::with_zeroed;
        let k = out.len();
        with_zeroed::<V, STACK, ()>(len, V::zero(), |pts| {
            with_zeroed::<f64, STACK, ()>(len, 0.0, |wts| {
                with_zeroed::<V, STACK, ()>(k, V::zero(), |a| {
                    with_zeroed::<f64, STACK, ()>(k, 0.0, |w| {
                        self.derivs_with(x, out, pts, wts, a, w);
                    });
                });
            });
        });
    }

    /// [`BezierPiece::derivs_local`] with scratch: `pts`, `wts` of the
    /// piece's length, `a`, `w` of at least `out.len()`.
    fn derivs_with(
        &self,
        x: f64,
        out: &mut [V],
        pts: &mut [V],
        wts: &mut [f64],
        a: &mut [V],
        w: &mut [f64],
    ) {
        let n = self.points.len() - 1;
        let h = self.interval.len();
        pts.copy_from_slice(&self.points);
        match &self.weights {
            Some(ws) => wts.copy_from_slice(ws),
            None => wts.iter_mut().for_each(|v| *v = 1.0),
        }
        let mut work_p = alloc::vec::Vec::new();
        let mut work_w = alloc::vec::Vec::new();
        // Order k: the k-th differences (times n!/(n−k)!/h^k) evaluated by de Casteljau.
        let mut factor = 1.0;
        for k in 0..out.len() {
            if k > n {
                a[k] = V::zero();
                w[k] = 0.0;
                continue;
            }
            let m = n - k;
            work_p.clear();
            work_p.extend_from_slice(&pts[..=m]);
            work_w.clear();
            work_w.extend_from_slice(&wts[..=m]);
            for level in 1..=m {
                for i in 0..=m - level {
                    work_p[i] = V::lerp(work_p[i], work_p[i + 1], x);
                    work_w[i] = <f64 as Vector>::lerp(work_w[i], work_w[i + 1], x);
                }
            }
            a[k] = work_p[0] * factor;
            w[k] = work_w[0] * factor;
            for i in 0..m {
                pts[i] = pts[i + 1] - pts[i];
                wts[i] = wts[i + 1] - wts[i];
            }
            factor *= m as f64 / h;
        }
        if w[0] == 0.0 {
            out.iter_mut().for_each(|o| *o = crate::vector::nan());
            return;
        }
        for k in 0..out.len() {
            let mut v = a[k];
            for i in 1..=k {
                v -= out[k - i] * (crate::poly::binomial(k, i) * w[i]);
            }
            out[k] = v / w[0];
        }
    }

    /// The two halves at the local parameter `x` (de Casteljau subdivision,
    /// lecture §3.2.1; for rational pieces on the homogeneous points).
    pub fn split(&self, x: f64) -> (BezierPiece<'static, V>, BezierPiece<'static, V>) {
        let (l, r) = split_points(&self.points, x);
        let m = self.interval.global(x);
        let (a, b) = (self.interval.start(), self.interval.end());
        // The halves of a non-empty interval stay non-empty unless `m`
        // rounds onto an end; then the half keeps the parent's interval.
        let left_iv = Interval::new(a, m).unwrap_or(self.interval);
        let right_iv = Interval::new(m, b).unwrap_or(self.interval);
        let weights = self.weights.as_ref().map(|w| split_points(w, x));
        match weights {
            None => (
                BezierPiece::polynomial(Cow::Owned(l), left_iv),
                BezierPiece::polynomial(Cow::Owned(r), right_iv),
            ),
            Some((wl, wr)) => (
                BezierPiece::rational(Cow::Owned(l), Cow::Owned(wl), left_iv),
                BezierPiece::rational(Cow::Owned(r), Cow::Owned(wr), right_iv),
            ),
        }
    }

    /// The box of the projected control points; it holds the piece when
    /// [`BezierPiece::has_hull`].
    pub fn control_box(&self) -> BoundingBox<V> {
        let first = self.point(0);
        (1..self.points.len()).fold(
            BoundingBox {
                min: first,
                max: first,
            },
            |b, i| b.including(self.point(i)),
        )
    }

    /// The distance from `p` to [`BezierPiece::control_box`] (a lower bound
    /// of the distance from `p` to the piece when it has a hull).
    pub fn box_distance(&self, p: V) -> f64 {
        let b = self.control_box();
        let mut gap = [0.0; 4];
        for (axis, g) in gap.iter_mut().enumerate().take(V::DIM) {
            let x = p.coord(axis);
            let (lo, hi) = (b.min.coord(axis), b.max.coord(axis));
            *g = if x < lo {
                lo - x
            } else if x > hi {
                x - hi
            } else {
                0.0
            };
        }
        crate::curve::nearest::distance(V::from_coords(&gap[..V::DIM]), V::zero())
    }

    /// An upper bound of the distance from the piece to its chord (the
    /// segment from its first to its last point), or infinity when there is
    /// none. Polynomial pieces take the smaller of Lemma 3.1's bound
    /// `n(n−1)/8 · max‖Δ²b_i‖` (lecture §3.2.3) and the largest distance of a
    /// control point from the chord (the hull holds the piece); rational
    /// pieces with positive weights the latter.
    pub fn chord_deviation(&self) -> f64 {
        if !self.has_hull() {
            return f64::INFINITY;
        }
        let n = self.points.len();
        let (a, b) = (self.point(0), self.point(n - 1));
        let hull = (1..n - 1).fold(0.0f64, |m, i| {
            m.max(distance_to_segment(self.point(i), a, b))
        });
        match self.weights {
            None => hull.min(crate::curve::bezier::flatness_bound_of(&self.points)),
            Some(_) => hull,
        }
    }

    /// The piece with owned data (no borrow of the curve).
    pub fn into_owned(self) -> BezierPiece<'static, V> {
        BezierPiece {
            interval: self.interval,
            points: Cow::Owned(self.points.into_owned()),
            weights: self.weights.map(|w| Cow::Owned(w.into_owned())),
        }
    }
}

/// The distance from `p` to the segment `[a, b]`.
pub(crate) fn distance_to_segment<V: Vector>(p: V, a: V, b: V) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
    if len2.is_nan() || len2 <= 0.0 {
        return (p - a).norm();
    }
    let s = ((p - a).dot(d) / len2).clamp(0.0, 1.0);
    (p - (a + d * s)).norm()
}

/// A piece is a curve of its own over its global interval, with every
/// capability (the nearest point on one piece, its length, its box, …).
impl<V: Vector> crate::curve::ParamCurve for BezierPiece<'_, V> {
    type Point = V;
    fn domain(&self) -> Interval {
        self.interval
    }
    fn eval(&self, t: f64) -> V {
        self.eval_local(self.interval.local(t))
    }
}

impl<V: Vector> crate::curve::ParamCurveDeriv for BezierPiece<'_, V> {
    fn deriv(&self, t: f64, k: usize) -> V {
        let mut out = alloc::vec![V::zero(); k + 1];
        self.derivs_local(self.interval.local(t), &mut out);
        out[k]
    }
    fn derivs(&self, t: f64, out: &mut [V]) {
        self.derivs_local(self.interval.local(t), out);
    }
}

impl<V: Vector> crate::curve::ParamCurveBezier for BezierPiece<'_, V> {
    fn for_each_piece(&self, visit: &mut dyn FnMut(BezierPiece<'_, V>)) {
        visit(BezierPiece {
            interval: self.interval,
            points: Cow::Borrowed(&self.points),
            weights: self.weights.as_deref().map(Cow::Borrowed),
        });
    }
}

impl<V: Vector> crate::curve::ParamCurveArclen for BezierPiece<'_, V> {}
impl<V: Vector> crate::curve::ParamCurveNearest for BezierPiece<'_, V> {}
impl<V: Vector> crate::curve::ParamCurveFlatten for BezierPiece<'_, V> {}
impl<V: Vector> crate::curve::ParamCurveBounds for BezierPiece<'_, V> {}
