//! Stretches where two pieces coincide. Two polynomial or rational pieces
//! that share a stretch run through the same points there, and the ends of
//! the stretch are ends of one piece or the other; so the ends of each
//! piece that lie on the other one bound the candidate stretch, which is
//! then checked at interior samples.

use alloc::vec::Vec;
use glam::DVec2;

use super::Overlap;
use super::clip::size;
use crate::curve::ParamCurve;
use crate::curve::nearest::nearest;
use crate::curve::piece::BezierPiece;
use crate::interval::Interval;

/// How close a point must be to the other piece to count as on it,
/// relative to the pieces' size.
const ON: f64 = 1e-10;

/// The stretch where `p` and `q` coincide, if they share more than a point.
pub(crate) fn find(p: &BezierPiece<'_, DVec2>, q: &BezierPiece<'_, DVec2>) -> Option<Overlap> {
    if !(p.has_hull() && q.has_hull()) {
        return None;
    }
    let eps = ON * (1.0 + size(p).max(size(q)));
    let (ip, iq) = (p.domain(), q.domain());
    let ends_p = [ip.start(), ip.end()];
    let ends_q = [iq.start(), iq.end()];
    // A cheap test first: at least two ends must lie in the other's box.
    let in_box = ends_p
        .iter()
        .filter(|&&s| q.box_distance(p.eval(s)) <= eps)
        .count()
        + ends_q
            .iter()
            .filter(|&&t| p.box_distance(q.eval(t)) <= eps)
            .count();
    if in_box < 2 {
        return None;
    }
    let mut pairs: Vec<(f64, f64)> = Vec::new();
    for &s in &ends_p {
        if let Ok(n) = nearest(q, p.eval(s), 1e-14)
            && n.distance <= eps
        {
            pairs.push((s, n.param));
        }
    }
    for &t in &ends_q {
        if let Ok(n) = nearest(p, q.eval(t), 1e-14)
            && n.distance <= eps
        {
            pairs.push((n.param, t));
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    let (first, last) = (*pairs.first()?, *pairs.last()?);
    if last.0 - first.0 <= 1e-9 * ip.len() || (last.1 - first.1).abs() <= 1e-9 * iq.len() {
        return None; // a single common point
    }
    // Every interior sample on q, its parameters running from first.1 to last.1.
    let (t_lo, t_hi) = (first.1.min(last.1), first.1.max(last.1));
    let mut prev = first.1;
    let increasing = last.1 > first.1;
    for k in 1..16 {
        let s = first.0 + (last.0 - first.0) * k as f64 / 16.0;
        let n = nearest(q, p.eval(s), 1e-14).ok()?;
        let slack = 1e-9 * iq.len();
        if n.distance > 8.0 * eps || n.param < t_lo - slack || n.param > t_hi + slack {
            return None;
        }
        if (n.param > prev) != increasing && n.param != prev {
            return None;
        }
        prev = n.param;
    }
    Some(Overlap {
        s: Interval::new(first.0, last.0).ok()?,
        t: (first.1, last.1),
    })
}

/// The parts of `p` outside the parameter range `s`.
pub(crate) fn outside(p: &BezierPiece<'_, DVec2>, s: Interval) -> Vec<BezierPiece<'static, DVec2>> {
    let iv = p.domain();
    let mut out = Vec::new();
    let (x0, x1) = (iv.local(s.start()), iv.local(s.end()));
    if x0 > 1e-9 {
        out.push(p.split(x0).0);
    }
    if x1 < 1.0 - 1e-9 {
        out.push(p.split(x1).1);
    }
    out
}
