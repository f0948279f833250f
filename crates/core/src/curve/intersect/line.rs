//! Curve–line intersections: the signed distance of a piece from the line
//! is a polynomial (the numerator, for a rational piece) in Bernstein
//! form, `Σ w_i n·(b_i − p) B_i^n`, whose roots are found by subdivision
//! (lecture Thm. 3.3.5, variation diminution).

use alloc::vec::Vec;
use glam::DVec2;

use super::{Contact, Hit, Intersections, Overlap, check_accuracy};
use crate::curve::ParamCurveBezier;
use crate::curve::bezier::bernstein_roots;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Vector, check_finite};

/// The points where a planar curve meets the infinite line through `p0`
/// and `p1`: each hit's `s` is the curve parameter (to `accuracy` in the
/// local parameter of its piece), `t` the line parameter (`p0 + t (p1 − p0)`);
/// a piece that lies on the line is an [`Overlap`] (with `t` at its ends).
/// A root where the curve touches the line is [`Contact::Tangential`].
///
/// ```
/// use casteljau::curve::intersect::intersect_line;
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
/// let x = intersect_line(&c, DVec2::new(0.0, 0.5), DVec2::new(1.0, 0.5), 1e-14)?;
/// assert_eq!(x.hits.len(), 2);
/// assert!((x.hits[0].point.y - 0.5).abs() < 1e-15);
/// assert!((x.hits[1].t - x.hits[1].point.x).abs() < 1e-15); // t runs with x here
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`] for non-finite points; [`Error::Degenerate`] if
/// `p0 = p1`; [`Error::InvalidTolerance`]; [`Error::NumericOverflow`] when
/// a distance to the line or a hit's `t` is out of the range of `f64`
/// (points near `±1.8e308`).
pub fn intersect_line<C>(c: &C, p0: DVec2, p1: DVec2, accuracy: f64) -> Result<Intersections>
where
    C: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    check_finite("line points", &[p0, p1])?;
    let tol = check_accuracy(accuracy)?;
    let d = p1 - p0;
    if !d.is_finite() {
        return Err(Error::NumericOverflow {
            what: "the line's direction p1 − p0",
        });
    }
    let len = d.norm();
    if len == 0.0 {
        return Err(Error::Degenerate {
            what: "the line's two points coincide",
        });
    }
    let normal = d.perp() / len;
    // The line parameter of a point: `(p − p0)·d / ‖d‖²`, and where that
    // overflows (a far point, a long or very short line) the same with `d`
    // scaled to unit length first.
    let ls = d.length_squared();
    let unit = d / len;
    let along = |p: DVec2| {
        let q = p - p0;
        let x = q.dot(d);
        if ls.is_finite() && ls >= f64::MIN_POSITIVE && x.is_finite() {
            x / ls
        } else {
            q.dot(unit) / len
        }
    };
    let mut hits: Vec<Hit> = Vec::new();
    let mut overlaps: Vec<Overlap> = Vec::new();
    let mut result = Ok(());
    c.for_each_piece(&mut |piece| {
        if result.is_err() {
            return;
        }
        let pts = piece.weighted_points();
        let e: Vec<f64> = (0..pts.len())
            .map(|i| {
                let w = piece.weights().map_or(1.0, |w| w[i]);
                normal.dot(pts[i]) - w * normal.dot(p0)
            })
            .collect();
        if let Err(e) = crate::vector::check_result("distances of control points to the line", &e) {
            result = Err(e);
            return;
        }
        let iv = piece.domain();
        match bernstein_roots(&e, tol) {
            Ok(roots) => {
                for x in roots {
                    let s = iv.global(x);
                    let mut f = [DVec2::ZERO; 2];
                    c.derivs(s, &mut f);
                    let point = piece.eval_local(x);
                    let slope = normal.dot(f[1]).abs();
                    let contact = if slope <= 1e-8 * f[1].length() {
                        Contact::Tangential
                    } else {
                        Contact::Transversal
                    };
                    hits.push(Hit {
                        s,
                        t: along(point),
                        point,
                        distance: normal.dot(point - p0).abs(),
                        contact,
                    });
                }
            }
            // Every coefficient zero: the piece lies on the line.
            Err(Error::Degenerate { .. }) => overlaps.push(Overlap {
                s: iv,
                t: (along(piece.point(0)), along(piece.point(piece.degree()))),
            }),
            Err(e) => result = Err(e),
        }
    });
    result?;
    // Points near the overflow range can put a hit's line parameter or
    // distance out of the range of `f64`.
    let finite = hits
        .iter()
        .all(|h| h.point.is_finite() && h.t.is_finite() && h.distance.is_finite())
        && overlaps
            .iter()
            .all(|o| o.t.0.is_finite() && o.t.1.is_finite());
    if !finite {
        return Err(Error::NumericOverflow {
            what: "curve-line intersection",
        });
    }
    merge_overlaps(&mut overlaps);
    hits.sort_by(|x, y| x.s.total_cmp(&y.s));
    // A root at a break is found by both pieces; roots on an overlap belong to it.
    let span = c.domain().len();
    hits.dedup_by(|x, y| (x.s - y.s).abs() <= 1e-12 * span);
    hits.retain(|h| {
        !overlaps
            .iter()
            .any(|o| h.s >= o.s.start() - 1e-12 * span && h.s <= o.s.end() + 1e-12 * span)
    });
    Ok(Intersections { hits, overlaps })
}

/// Joins overlaps of consecutive pieces into one stretch.
fn merge_overlaps(o: &mut Vec<Overlap>) {
    let mut out: Vec<Overlap> = Vec::with_capacity(o.len());
    for x in o.drain(..) {
        if let Some(last) = out.last_mut()
            && last.s.end() == x.s.start()
            && let Ok(s) = Interval::new(last.s.start(), x.s.end())
        {
            *last = Overlap {
                s,
                t: (last.t.0, x.t.1),
            };
            continue;
        }
        out.push(x);
    }
    *o = out;
}
