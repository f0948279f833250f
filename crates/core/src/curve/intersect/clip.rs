//! Fat lines and the clipping step of Bézier clipping (Sederberg & Nishita
//! 1990): the parameter range of one piece that can lie within the fat
//! line of the other, from the convex hull of its explicit distance
//! function.

use glam::DVec2;

use crate::curve::piece::BezierPiece;

/// A fat line: the points `x` with `dmin ≤ n·(x − p) ≤ dmax`, `n` a unit
/// normal. It holds the piece it was made from (convex hull property).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct FatLine {
    /// A point of the centre line (the first control point of the piece).
    pub point: DVec2,
    /// The unit normal of the centre line.
    pub normal: DVec2,
    /// The smallest signed distance of a control point (≤ 0).
    pub dmin: f64,
    /// The largest signed distance of a control point (≥ 0).
    pub dmax: f64,
}

/// The size of a piece's control data, for absolute slacks.
pub(crate) fn size(p: &BezierPiece<'_, DVec2>) -> f64 {
    (0..=p.degree()).fold(0.0f64, |m, i| m.max(p.point(i).abs().max_element()))
}

/// The fat line of `p` along its chord (`across = false`) or across it
/// (`across = true`: the normal is the chord direction). A piece whose ends
/// coincide takes the direction to its farthest control point; a piece that
/// is a single point has no chord and gets the axes (`x` along, `y` across).
/// The distances are widened by a few ulps of the piece's size so that a
/// crossing on the boundary is never lost to rounding.
pub(crate) fn fat_line(p: &BezierPiece<'_, DVec2>, across: bool) -> FatLine {
    let n = p.degree();
    let a = p.point(0);
    let mut dir = p.point(n) - a;
    let scale = size(p).max(f64::MIN_POSITIVE);
    if dir.length() <= 1e-12 * scale {
        dir = (1..=n)
            .map(|i| p.point(i) - a)
            .fold(DVec2::ZERO, |best, v| {
                if v.length_squared() > best.length_squared() {
                    v
                } else {
                    best
                }
            });
    }
    let dir = dir.try_normalize().unwrap_or(DVec2::X);
    let normal = if across { dir } else { dir.perp() };
    let (mut dmin, mut dmax) = (0.0f64, 0.0f64);
    for i in 0..=n {
        let d = normal.dot(p.point(i) - a);
        dmin = dmin.min(d);
        dmax = dmax.max(d);
    }
    let slack = 16.0 * f64::EPSILON * scale;
    FatLine {
        point: a,
        normal,
        dmin: dmin - slack,
        dmax: dmax + slack,
    }
}

/// The local parameter range of `p` (with positive weights) that can lie in
/// the fat line `f`: `d(x) = n·(P(x) − p)` is a rational function whose
/// numerator against each bound, `Σ w_i (d_i − dmin) B_i^n` and
/// `Σ w_i (dmax − d_i) B_i^n`, must be `≥ 0`; the convex hull of the points
/// `(i/n, w_i (d_i − dmin))` bounds where that can happen. `None` if nowhere.
pub(crate) fn clip_range(p: &BezierPiece<'_, DVec2>, f: &FatLine) -> Option<(f64, f64)> {
    let n = p.degree();
    let pts = p.weighted_points();
    let w = |i: usize| p.weights().map_or(1.0, |w| w[i]);
    // weighted distances: n·(w_i b_i) − w_i n·p
    let wd = |i: usize| f.normal.dot(pts[i]) - w(i) * f.normal.dot(f.point);
    let (lo, hi) = if n == 0 {
        let d = wd(0);
        return (d >= w(0) * f.dmin && d <= w(0) * f.dmax).then_some((0.0, 1.0));
    } else {
        (
            nonnegative_range(n, |i| wd(i) - w(i) * f.dmin)?,
            nonnegative_range(n, |i| w(i) * f.dmax - wd(i))?,
        )
    };
    let (a, b) = (lo.0.max(hi.0), lo.1.min(hi.1));
    (a <= b).then_some((a, b))
}

/// The extent in `x` of the convex hull of the points `(i/n, e_i)` cut by
/// `e ≥ 0`: the abscissae of the points with `e_i ≥ 0` and of the zeros of
/// every segment between a point above and one below (the hull's edges are
/// among them). O(n²).
pub(crate) fn nonnegative_range(n: usize, e: impl Fn(usize) -> f64) -> Option<(f64, f64)> {
    let x = |i: usize| i as f64 / n as f64;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=n {
        let ei = e(i);
        if ei.is_nan() {
            return Some((0.0, 1.0)); // nothing can be excluded
        }
        if ei >= 0.0 {
            lo = lo.min(x(i));
            hi = hi.max(x(i));
            for j in 0..=n {
                let ej = e(j);
                if ej < 0.0 {
                    let z = x(i) + (x(j) - x(i)) * (ei / (ei - ej));
                    lo = lo.min(z);
                    hi = hi.max(z);
                }
            }
        }
    }
    (lo <= hi).then_some((lo.max(0.0), hi.min(1.0)))
}
