//! The nearest point of a curve to a query point, written once over the
//! Bézier pieces of every curve type ([`crate::curve::ParamCurveNearest`]).
//!
//! Each piece is subdivided (lecture §3.2.1); a sub-piece whose control box
//! is farther than the best point so far is dropped (the convex hull
//! property, lecture Thm. 3.3.1, §5.1.1 for positive weights); a sub-piece
//! that is nearly straight holds at most one local minimum, which a
//! golden-section search and Newton's method on `(F(u) − p)·F'(u) = 0` find.
//! Rational pieces whose weights are not all positive are subdivided until
//! they are (the weights converge to the positive denominator).

use alloc::vec::Vec;

use crate::curve::ParamCurveBezier;
use crate::curve::piece::BezierPiece;
use crate::error::{Error, Result};
use crate::vector::{Vector, check_finite};

/// The result of a nearest-point query.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Nearest<V: Vector> {
    /// The parameter of the nearest point.
    pub param: f64,
    /// The nearest point.
    pub point: V,
    /// Its distance from the query point.
    pub distance: f64,
}

/// The nearest point on a flat leaf `[lo, hi]`: the best of nine samples,
/// a golden-section search around it (the distance is unimodal on a flat
/// leaf), and Newton's method on `(F − p)·F' = 0` to polish, kept inside the
/// leaf and never worse than what the search found. `eval(u)` gives `F`, and
/// `f(u)` gives `F, F', F''` (asked for by Newton's steps only: the search
/// needs points, which cost a third of the three orders).
fn leaf_minimum<V: Vector>(
    p: V,
    lo: f64,
    hi: f64,
    eval: impl Fn(f64) -> V,
    f: impl Fn(f64) -> [V; 3],
) -> Nearest<V> {
    let dist = |u: f64| {
        let q = eval(u);
        Nearest {
            param: u,
            point: q,
            distance: distance(q, p),
        }
    };
    let step = (hi - lo) / 8.0;
    let mut best = dist(lo);
    let mut kb = 0usize;
    for k in 1..=8 {
        let c = dist(if k == 8 { hi } else { lo + step * k as f64 });
        if c.distance < best.distance {
            best = c;
            kb = k;
        }
    }
    // Golden-section search between the neighbours of the best sample (the
    // distance is unimodal on a flat leaf), then Newton to polish.
    let (mut a, mut b) = (
        lo + step * kb.saturating_sub(1) as f64,
        (lo + step * (kb + 1) as f64).min(hi),
    );
    let g = 0.618_033_988_749_894_9; // (√5 − 1)/2
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (dist(x1).distance, dist(x2).distance);
    for _ in 0..80 {
        if b - a <= 1e-15 * (1.0 + a.abs().max(b.abs())) {
            break;
        }
        if f1 <= f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - g * (b - a);
            f1 = dist(x1).distance;
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + g * (b - a);
            f2 = dist(x2).distance;
        }
    }
    let mid = dist(0.5 * (a + b));
    if mid.distance < best.distance {
        best = mid;
    }
    let mut u = best.param;
    for _ in 0..30 {
        let [q, d1, d2] = f(u);
        let e = q - p;
        let (gg, dg) = (e.dot(d1), d1.dot(d1) + e.dot(d2));
        if dg <= 0.0 || !dg.is_finite() {
            break;
        }
        let next = (u - gg / dg).clamp(lo, hi);
        let done = (next - u).abs() <= 1e-16 * (1.0 + u.abs());
        u = next;
        if done {
            break;
        }
    }
    // Near the minimum the distance is flat to rounding: prefer Newton's point
    // (accurate in the parameter) unless it is clearly worse.
    let polished = dist(u);
    if polished.distance <= best.distance * (1.0 + 4.0 * f64::EPSILON) {
        polished
    } else {
        best
    }
}

/// The deepest subdivision of a piece before its leaf is searched as it is.
const MAX_DEPTH: usize = 48;

/// The nearest point of `c` to `p` (see the module docs); `tol` is the
/// accuracy of the parameter search on straight leaves.
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::new(-1.0, 1.0), DVec2::new(0.0, -1.0), DVec2::new(1.0, 1.0)])?;
/// let n = c.nearest(DVec2::new(0.0, 1.0), 1e-12)?; // the parabola y = x² seen from (0, 1)
/// assert!((n.distance - 3f64.sqrt() / 2.0).abs() < 1e-12);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite `p`; [`Error::InvalidTolerance`].
pub fn nearest<C: ParamCurveBezier + ?Sized>(
    c: &C,
    p: C::Point,
    tol: f64,
) -> Result<Nearest<C::Point>> {
    check_finite("query point", core::slice::from_ref(&p))?;
    crate::vector::check_tolerance(tol)?;
    let d = c.domain();
    let at = |u: f64| {
        let q = c.eval(u);
        Nearest {
            param: u,
            point: q,
            distance: distance(q, p),
        }
    };
    let mut best = at(d.start());
    let end = at(d.end());
    if end.distance < best.distance || best.distance.is_nan() {
        best = end;
    }
    let mut stack: Vec<(BezierPiece<'static, C::Point>, usize)> = Vec::new();
    c.for_each_piece(&mut |piece| {
        if piece.has_hull() && piece.box_distance(p) > best.distance {
            return;
        }
        stack.clear();
        stack.push((piece.into_owned(), 0));
        while let Some((piece, depth)) = stack.pop() {
            let hull = piece.has_hull();
            if hull && piece.box_distance(p) > best.distance {
                continue;
            }
            if depth >= MAX_DEPTH || hull && is_flat(&piece, tol) {
                let iv = piece.domain();
                let cand = leaf_minimum(
                    p,
                    iv.start(),
                    iv.end(),
                    |u| c.eval(u),
                    |u| {
                        let mut der = [C::Point::zero(); 3];
                        c.derivs(u, &mut der);
                        der
                    },
                );
                if cand.distance < best.distance || best.distance.is_nan() {
                    best = cand;
                }
                continue;
            }
            let (l, r) = piece.split(0.5);
            // The nearer half first, so that good candidates prune early.
            if l.box_distance(p) <= r.box_distance(p) {
                stack.push((r, depth + 1));
                stack.push((l, depth + 1));
            } else {
                stack.push((l, depth + 1));
                stack.push((r, depth + 1));
            }
        }
    });
    if !best.distance.is_finite() {
        return Err(Error::NumericOverflow {
            what: "nearest-point distance",
        });
    }
    Ok(best)
}

/// `‖a − b‖` without overflow or underflow for coordinates near the ends of
/// the f64 range (scaled by the largest coordinate there).
pub(crate) fn distance<V: Vector>(a: V, b: V) -> f64 {
    let d = a - b;
    let m = d.max_abs();
    if m > 1e150 || (m < 1e-150 && m > 0.0) {
        m * (d / m).norm()
    } else {
        d.norm()
    }
}

/// Whether a piece is straight enough for Newton's method: its deviation
/// from its chord is below `1e-3` of the chord, or below `tol`.
fn is_flat<V: Vector>(piece: &BezierPiece<'_, V>, tol: f64) -> bool {
    let chord = (piece.point(piece.degree()) - piece.point(0)).norm();
    let bound = piece.chord_deviation();
    bound <= 1e-3 * chord || bound <= tol
}
