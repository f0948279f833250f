//! Self-intersections: each piece is cut into parts whose tangent
//! directions lie in an open half-plane (such a part cannot meet itself),
//! and every pair of parts is clipped as two curves (see [`super`]);
//! the common end of neighbouring parts is not a hit.

use alloc::vec::Vec;
use glam::DVec2;

use super::{Clipper, Intersections, check_accuracy, may_meet, overlap, polish_all};
use crate::curve::ParamCurveBezier;
use crate::curve::piece::BezierPiece;
use crate::error::Result;
use crate::poly::bernstein_product;

/// The deepest split of a piece into parts without self-intersections.
const MAX_DEPTH: usize = 16;

/// The points where a planar curve crosses or touches itself: hits with
/// `s < t` and `A(s) = A(t)`, and overlaps where it runs over itself again.
/// The start and end of a closed curve are not a hit.
///
/// ```
/// use casteljau::curve::intersect::self_intersections;
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// // a cubic with a loop: it crosses itself once
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(3.0, 2.0), DVec2::new(-1.0, 2.0), DVec2::new(2.0, 0.0)])?;
/// let x = self_intersections(&c, 1e-12)?;
/// assert_eq!(x.hits.len(), 1);
/// let h = x.hits[0];
/// assert!(h.s < h.t && (c.eval(h.s) - c.eval(h.t)).length() < 1e-13);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`super::intersect`].
pub fn self_intersections<C>(c: &C, accuracy: f64) -> Result<Intersections>
where
    C: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    let tol = check_accuracy(accuracy)?;
    let pieces = c.pieces();
    let mut parts: Vec<BezierPiece<'static, DVec2>> = Vec::new();
    for p in &pieces {
        simple_parts(p.clone(), 0, &mut parts);
    }
    let mut clipper = Clipper::new(tol);
    let mut overlaps = Vec::new();
    for i in 0..parts.len() {
        for j in i + 1..parts.len() {
            let (p, q) = (&parts[i], &parts[j]);
            if !may_meet(p, q) {
                continue;
            }
            match overlap::find(p, q) {
                Some(ov) => overlaps.push(ov),
                None => clipper.pair(p.clone(), q.clone())?,
            }
        }
    }
    let d = c.domain();
    let closed = (c.eval(d.start()) - c.eval(d.end())).length()
        <= 1e-12 * (1.0 + c.eval(d.start()).abs().max_element());
    let mut hits = polish_all(
        c,
        c,
        &pieces,
        &pieces,
        core::mem::take(&mut clipper.candidates),
    );
    let same = 1e-7 * d.len();
    for h in &mut hits {
        // On a closed curve the end is the start.
        if closed && d.end() - h.t <= same {
            h.t = d.start();
        }
        if closed && d.end() - h.s <= same {
            h.s = d.start();
        }
        if h.s > h.t {
            core::mem::swap(&mut h.s, &mut h.t);
        }
        h.point = c.eval(h.s);
    }
    hits.sort_by(|x, y| x.s.total_cmp(&y.s).then(x.t.total_cmp(&y.t)));
    hits.dedup_by(|x, y| (x.s - y.s).abs() <= same && (x.t - y.t).abs() <= same);
    // The start of a closed curve meeting its end is no crossing (it became s = t).
    hits.retain(|h| h.t - h.s > same);
    // Overlaps between neighbouring parts that share only an end are not overlaps.
    overlaps.retain(|o: &super::Overlap| o.s.len() > same);
    hits.sort_by(|x, y| x.s.total_cmp(&y.s));
    Ok(Intersections { hits, overlaps })
}

/// Splits `p` until the Bernstein coefficients of its tangent direction
/// (`Δb_i`, or those of `X'W − XW'` for a rational piece) lie in an open
/// half-plane: then the tangent turns by less than π and the part has no
/// self-intersection. A part whose control points agree to rounding is a
/// point and is not split: its directions are rounding noise, and a curve
/// that dwells on a point (many equal control points) would otherwise be cut
/// into tens of thousands of parts, all meeting all.
fn simple_parts(
    p: BezierPiece<'static, DVec2>,
    depth: usize,
    out: &mut Vec<BezierPiece<'static, DVec2>>,
) {
    if depth >= MAX_DEPTH || (p.has_hull() && (is_point(&p) || directions_in_half_plane(&p))) {
        out.push(p);
        return;
    }
    let (l, r) = p.split(0.5);
    simple_parts(l, depth + 1, out);
    simple_parts(r, depth + 1, out);
}

/// Whether the (projected) control points of `p` agree to a few ulps of its
/// size: then the part, inside their box, is one point to rounding.
fn is_point(p: &BezierPiece<'_, DVec2>) -> bool {
    let b = p.control_box();
    let spread = (b.max - b.min).max_element();
    spread <= 16.0 * f64::EPSILON * b.min.abs().max(b.max.abs()).max_element()
}

fn directions_in_half_plane(p: &BezierPiece<'_, DVec2>) -> bool {
    let x = p.weighted_points();
    if x.len() < 2 {
        return true;
    }
    let dx: Vec<DVec2> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let dirs: Vec<DVec2> = match p.weights() {
        None => dx,
        Some(w) => {
            let dw: Vec<f64> = w.windows(2).map(|v| v[1] - v[0]).collect();
            let a = bernstein_product(&dx, w);
            let b = bernstein_product(x, &dw);
            a.iter().zip(&b).map(|(a, b)| *a - *b).collect()
        }
    };
    let mut angles: Vec<f64> = dirs
        .iter()
        .filter(|d| d.length_squared() > 0.0)
        .map(|d| crate::math::atan2(d.y, d.x))
        .collect();
    if angles.len() < 2 {
        return true;
    }
    angles.sort_by(f64::total_cmp);
    // The largest gap between consecutive directions (around the circle).
    let mut gap = angles[0] + core::f64::consts::TAU - angles[angles.len() - 1];
    for w in angles.windows(2) {
        gap = gap.max(w[1] - w[0]);
    }
    gap > core::f64::consts::PI
}
