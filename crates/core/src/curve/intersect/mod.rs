//! Intersections of planar curves of any type, written once over their
//! Bézier pieces: Bézier clipping with fat lines (Sederberg & Nishita 1990,
//! "Curve intersection using Bézier clipping", CAD 22(9)) for curve–curve
//! hits, Bernstein root finding for curve–line hits
//! ([`intersect_line`]), and the same clipping between the monotone parts
//! of one curve for its self-intersections ([`self_intersections`]).
//!
//! Each pair of pieces is clipped alternately: the parameter range of one
//! piece that can lie inside the fat line of the other is found from the
//! convex hull of its distance function, and the piece is cut down to it.
//! A step that removes less than a fifth of the range splits the larger
//! piece in two instead (several hits). Rational pieces are clipped by the
//! numerators of their distance functions (with positive weights the hull
//! argument carries over; pieces with other weights are split until their
//! weights are positive). When both ranges are below the accuracy, Newton's
//! method on `A(s) = B(t)` polishes the hit. Hits where the tangents are
//! parallel are reported as [`Contact::Tangential`] (their parameters are
//! only determined to about the square root of the rounding), and pieces
//! that coincide along a stretch as an [`Overlap`], not as a cloud of
//! points. The clipping steps are data on request ([`intersect_recorded`]).

pub(crate) mod clip;
mod line;
mod overlap;
mod selfx;

use alloc::vec::Vec;
use glam::DVec2;

pub use clip::FatLine;
pub use line::intersect_line;
pub use selfx::self_intersections;

use crate::curve::ParamCurveBezier;
use crate::curve::piece::BezierPiece;
use crate::error::{Error, Result};
use crate::interval::Interval;

/// How two curves meet at a hit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Contact {
    /// The tangents are not parallel: the curves cross.
    Transversal,
    /// The tangents are parallel (to about 1e-6 in the sine of their angle):
    /// the curves touch, or cross with a common tangent.
    Tangential,
}

/// One intersection point of two curves.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Hit {
    /// The parameter on the first curve.
    pub s: f64,
    /// The parameter on the second curve.
    pub t: f64,
    /// The point `A(s)`.
    pub point: DVec2,
    /// `‖A(s) − B(t)‖` after polishing.
    pub distance: f64,
    /// Crossing or touching.
    pub contact: Contact,
}

/// A stretch along which two curves coincide: `A` on `s` runs through the
/// same points as `B` from `t.0` to `t.1` (`t.0 > t.1` when they run in
/// opposite directions).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Overlap {
    /// The parameter range on the first curve.
    pub s: Interval,
    /// The parameters on the second curve at `s.start()` and at `s.end()`.
    pub t: (f64, f64),
}

/// The intersections of two curves.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Intersections {
    /// The isolated hits, by increasing `s`.
    pub hits: Vec<Hit>,
    /// The stretches where the curves coincide, by increasing `s`.
    pub overlaps: Vec<Overlap>,
}

/// What one clipping step did.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ClipAction {
    /// The clipped piece was cut down to this range of its local parameter.
    Clipped(f64, f64),
    /// No part of the clipped piece lies in the fat line: no hit here.
    Eliminated,
    /// The step removed too little: the larger piece was split in two.
    Split,
    /// Both ranges are within the accuracy: a hit candidate.
    Converged,
}

/// One step of Bézier clipping, for drawing the construction.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ClipStep {
    /// The current range on the first curve.
    pub s: Interval,
    /// The current range on the second curve.
    pub t: Interval,
    /// Whether the first curve's piece was clipped (against the second's fat line).
    pub clipped_first: bool,
    /// The fat line clipped against (along the other piece's chord).
    pub fat_line: FatLine,
    /// The outcome.
    pub action: ClipAction,
}

/// The intersections of two planar curves of any types (see the module
/// docs), with the parameters of each hit found to `accuracy` relative to
/// the length of its piece's interval before polishing (transversal hits
/// are then exact to rounding).
///
/// ```
/// use casteljau::curve::intersect::{intersect, Contact};
/// use casteljau::{BezierCurve, NurbsCurve};
/// use glam::DVec2;
/// let circle = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
/// let wave = BezierCurve::new(vec![DVec2::new(-2.0, 0.0), DVec2::new(-1.0, 2.0), DVec2::new(1.0, -2.0), DVec2::new(2.0, 0.0)])?;
/// let x = intersect(&wave, &circle, 1e-12)?;
/// assert_eq!(x.hits.len(), 2);
/// for h in &x.hits {
///     assert!((h.point.length() - 1.0).abs() < 1e-13);
///     assert_eq!(h.contact, Contact::Transversal);
/// }
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidTolerance`] unless `accuracy` is positive and finite;
/// [`Error::ToleranceTooSmall`] if the clipping needs more than a million
/// steps (curves that nearly coincide over a stretch without meeting the
/// overlap test).
pub fn intersect<A, B>(a: &A, b: &B, accuracy: f64) -> Result<Intersections>
where
    A: ParamCurveBezier<Point = DVec2> + ?Sized,
    B: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    intersect_impl(a, b, accuracy, None)
}

/// [`intersect`] with every clipping step returned as data.
///
/// ```
/// use casteljau::curve::intersect::{intersect_recorded, ClipAction};
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let a = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
/// let b = BezierCurve::new(vec![DVec2::new(0.0, 0.5), DVec2::new(2.0, 0.5)])?;
/// let (x, steps) = intersect_recorded(&a, &b, 1e-12)?;
/// assert_eq!(x.hits.len(), 2);
/// assert!(steps.iter().any(|s| matches!(s.action, ClipAction::Clipped(..))));
/// assert!(steps.iter().filter(|s| s.action == ClipAction::Converged).count() >= 2);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`intersect`].
pub fn intersect_recorded<A, B>(
    a: &A,
    b: &B,
    accuracy: f64,
) -> Result<(Intersections, Vec<ClipStep>)>
where
    A: ParamCurveBezier<Point = DVec2> + ?Sized,
    B: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    let mut steps = Vec::new();
    let x = intersect_impl(a, b, accuracy, Some(&mut steps))?;
    Ok((x, steps))
}

/// The relative size below which a box with parallel tangents is a
/// tangential hit (about the square root of the rounding).
const TANGENT_BOX: f64 = 1e-7;

/// Whether the tangents of two pieces at their middles are parallel (to
/// 1e-4 in the sine of their angle).
fn parallel(p: &BezierPiece<'_, DVec2>, q: &BezierPiece<'_, DVec2>) -> bool {
    let (mut dp, mut dq) = ([DVec2::ZERO; 2], [DVec2::ZERO; 2]);
    p.derivs_local(0.5, &mut dp);
    q.derivs_local(0.5, &mut dq);
    let sine = dp[1].perp_dot(dq[1]).abs() / (dp[1].length() * dq[1].length());
    sine.is_nan() || sine < 1e-4
}

/// The most clipping steps one call takes.
const MAX_STEPS: usize = 1_000_000;
/// The deepest splitting of a pair of pieces.
const MAX_DEPTH: usize = 80;

pub(crate) fn check_accuracy(accuracy: f64) -> Result<f64> {
    crate::vector::check_tolerance(accuracy)?;
    Ok(accuracy.max(4.0 * f64::EPSILON))
}

fn intersect_impl<A, B>(
    a: &A,
    b: &B,
    accuracy: f64,
    record: Option<&mut Vec<ClipStep>>,
) -> Result<Intersections>
where
    A: ParamCurveBezier<Point = DVec2> + ?Sized,
    B: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    let tol = check_accuracy(accuracy)?;
    let (pa, pb) = (a.pieces(), b.pieces());
    let mut clipper = Clipper {
        tol,
        steps: 0,
        record,
        candidates: Vec::new(),
    };
    let mut overlaps = Vec::new();
    for p in &pa {
        for q in &pb {
            if !may_meet(p, q) {
                continue;
            }
            match overlap::find(p, q) {
                Some(ov) => {
                    // The rest of p may still cross q (at the ends of the stretch,
                    // which the filter below drops, or elsewhere on a loop).
                    for part in overlap::outside(p, ov.s) {
                        clipper.pair(part, q.clone())?;
                    }
                    overlaps.push(ov);
                }
                None => clipper.pair(p.clone(), q.clone())?,
            }
        }
    }
    let candidates = core::mem::take(&mut clipper.candidates);
    let mut hits = polish_all(a, b, &pa, &pb, candidates);
    overlaps.sort_by(|x: &Overlap, y| x.s.start().total_cmp(&y.s.start()));
    hits.retain(|h| {
        !overlaps
            .iter()
            .any(|o| on_overlap(h, o, a.domain(), b.domain()))
    });
    Ok(Intersections { hits, overlaps })
}

/// Whether a hit lies on (or at an end of) an overlap.
fn on_overlap(h: &Hit, o: &Overlap, da: Interval, db: Interval) -> bool {
    let slack_s = 1e-9 * da.len();
    let slack_t = 1e-9 * db.len();
    let (t0, t1) = (o.t.0.min(o.t.1), o.t.0.max(o.t.1));
    (h.s >= o.s.start() - slack_s && h.s <= o.s.end() + slack_s)
        || (h.t >= t0 - slack_t && h.t <= t1 + slack_t)
}

/// Whether two pieces can meet: their control boxes overlap (with a slack),
/// or one of them has no hull yet.
pub(crate) fn may_meet(p: &BezierPiece<'_, DVec2>, q: &BezierPiece<'_, DVec2>) -> bool {
    if !(p.has_hull() && q.has_hull()) {
        return true;
    }
    let (bp, bq) = (p.control_box(), q.control_box());
    let slack = 16.0 * f64::EPSILON * (1.0 + clip::size(p).max(clip::size(q)));
    bp.min.x <= bq.max.x + slack
        && bq.min.x <= bp.max.x + slack
        && bp.min.y <= bq.max.y + slack
        && bq.min.y <= bp.max.y + slack
}

/// The clipping of pairs of pieces, with its candidates and record.
pub(crate) struct Clipper<'r> {
    pub(crate) tol: f64,
    steps: usize,
    record: Option<&'r mut Vec<ClipStep>>,
    /// `(s, t)` where both ranges fell below the accuracy.
    pub(crate) candidates: Vec<(f64, f64)>,
}

impl<'r> Clipper<'r> {
    pub(crate) fn new(tol: f64) -> Self {
        Clipper {
            tol,
            steps: 0,
            record: None,
            candidates: Vec::new(),
        }
    }

    /// Clips one pair of pieces to their hit candidates.
    pub(crate) fn pair(
        &mut self,
        p: BezierPiece<'static, DVec2>,
        q: BezierPiece<'static, DVec2>,
    ) -> Result<()> {
        let (la, lb) = (p.domain().len(), q.domain().len());
        // No parameter range narrower than the rounding of its ends.
        let floor =
            |iv: Interval| 8.0 * f64::EPSILON * iv.start().abs().max(iv.end().abs()) / iv.len();
        let (ta, tb) = (
            self.tol.max(floor(p.domain())),
            self.tol.max(floor(q.domain())),
        );
        // A range has converged when it is narrow in the parameter or its
        // piece has shrunk to a point (where the curve stands still).
        let tiny = 4.0 * f64::EPSILON * (1.0 + clip::size(&p).max(clip::size(&q)));
        let diag = |x: &BezierPiece<'_, DVec2>| {
            let b = x.control_box();
            (b.max - b.min).length()
        };
        let mut stack = alloc::vec![(p, q, 0usize, true)];
        while let Some((p, q, depth, clip_p)) = stack.pop() {
            self.steps += 1;
            if self.steps > MAX_STEPS {
                return Err(Error::ToleranceTooSmall { value: self.tol });
            }
            let (wa, wb) = (p.domain().len() / la, q.domain().len() / lb);
            let (da, db) = (diag(&p), diag(&q));
            let done_a = wa <= ta || da <= tiny;
            let done_b = wb <= tb || db <= tiny;
            let converged = done_a && done_b;
            if converged || depth >= MAX_DEPTH {
                self.note(
                    &p,
                    &q,
                    true,
                    || clip::fat_line(&q, false),
                    ClipAction::Converged,
                );
                self.candidate(&p, &q);
                continue;
            }
            // Pieces without a hull are split until their weights are positive.
            if !p.has_hull() || !q.has_hull() {
                push_halves(&mut stack, p.has_hull(), p, q, depth, clip_p);
                continue;
            }
            // Clip the subject (alternating; never one that has converged).
            let clip_p = if done_a {
                false
            } else if done_b {
                true
            } else {
                clip_p
            };
            let (subject, other) = if clip_p { (&p, &q) } else { (&q, &p) };
            let along = clip::fat_line(other, false);
            let range = clip::clip_range(subject, &along).and_then(|(x0, x1)| {
                let across = clip::fat_line(other, true);
                let (y0, y1) = clip::clip_range(subject, &across)?;
                let (z0, z1) = (x0.max(y0), x1.min(y1));
                (z0 <= z1).then_some((z0, z1))
            });
            let Some((x0, x1)) = range else {
                self.note(&p, &q, clip_p, || along, ClipAction::Eliminated);
                continue;
            };
            if x1 - x0 > 0.8 {
                // Near a tangential contact the curves stay within the fat
                // lines along a stretch of about √ε: clipping cannot separate
                // the boxes there, and the contact is only defined to that
                // accuracy, so a small box with parallel tangents is a hit.
                if wa <= TANGENT_BOX && wb <= TANGENT_BOX && parallel(&p, &q) {
                    self.note(&p, &q, clip_p, || along, ClipAction::Converged);
                    self.candidate(&p, &q);
                    continue;
                }
                self.note(&p, &q, clip_p, || along, ClipAction::Split);
                // Split the larger piece (a piece that stands still never).
                let split_p = !done_a && (done_b || da >= db);
                push_halves(&mut stack, !split_p, p, q, depth, !clip_p);
                continue;
            }
            self.note(&p, &q, clip_p, || along, ClipAction::Clipped(x0, x1));
            // Never narrower than a quarter of the accuracy (in the local parameter).
            let (w_sub, t_sub) = if clip_p { (wa, ta) } else { (wb, tb) };
            let sub = restrict(subject, x0, x1, 0.25 * t_sub / w_sub);
            if clip_p {
                stack.push((sub, q, depth, false));
            } else {
                stack.push((p, sub, depth, true));
            }
        }
        Ok(())
    }

    /// A hit candidate at the middles of the two ranges.
    fn candidate(&mut self, p: &BezierPiece<'_, DVec2>, q: &BezierPiece<'_, DVec2>) {
        self.candidates
            .push((p.domain().global(0.5), q.domain().global(0.5)));
    }

    /// Records a step (the fat line is made only when there is a record).
    fn note(
        &mut self,
        p: &BezierPiece<'_, DVec2>,
        q: &BezierPiece<'_, DVec2>,
        clipped_first: bool,
        fat_line: impl FnOnce() -> FatLine,
        action: ClipAction,
    ) {
        if let Some(r) = self.record.as_deref_mut() {
            r.push(ClipStep {
                s: p.domain(),
                t: q.domain(),
                clipped_first,
                fat_line: fat_line(),
                action,
            });
        }
    }
}

/// A job of the clipping stack: the two pieces, the depth of splitting and
/// whether the first piece is clipped next.
type Job = (
    BezierPiece<'static, DVec2>,
    BezierPiece<'static, DVec2>,
    usize,
    bool,
);

/// Pushes the two jobs of splitting `q` (if `split_q`) or `p` in half, the
/// left half on top.
fn push_halves(
    stack: &mut Vec<Job>,
    split_q: bool,
    p: BezierPiece<'static, DVec2>,
    q: BezierPiece<'static, DVec2>,
    depth: usize,
    clip_p: bool,
) {
    if split_q {
        let (l, r) = q.split(0.5);
        stack.push((p.clone(), r, depth + 1, clip_p));
        stack.push((p, l, depth + 1, clip_p));
    } else {
        let (l, r) = p.split(0.5);
        stack.push((r, q.clone(), depth + 1, clip_p));
        stack.push((l, q, depth + 1, clip_p));
    }
}

/// The part of `p` on the local range `[x0, x1]`, widened to at least
/// `min_width` (local) so that a range that shrank to a point keeps a piece.
fn restrict(
    p: &BezierPiece<'_, DVec2>,
    x0: f64,
    x1: f64,
    min_width: f64,
) -> BezierPiece<'static, DVec2> {
    let (mut x0, mut x1) = (x0, x1);
    if x1 - x0 < min_width {
        let m = 0.5 * (x0 + x1);
        x0 = (m - 0.5 * min_width).max(0.0);
        x1 = (m + 0.5 * min_width).min(1.0);
    }
    let right = if x0 > 0.0 {
        p.split(x0).1
    } else {
        p.clone().into_owned()
    };
    if x1 < 1.0 {
        let y = (x1 - x0) / (1.0 - x0);
        if y < 1.0 && y > 0.0 {
            return right.split(y).0;
        }
    }
    right
}

/// Merges the candidates of one stretch, polishes each hit and classifies it.
fn polish_all<A, B>(
    a: &A,
    b: &B,
    pa: &[BezierPiece<'static, DVec2>],
    pb: &[BezierPiece<'static, DVec2>],
    mut cands: Vec<(f64, f64)>,
) -> Vec<Hit>
where
    A: ParamCurveBezier<Point = DVec2> + ?Sized,
    B: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    let scale = 1.0
        + pa.iter()
            .chain(pb)
            .fold(0.0f64, |m, p| m.max(clip::size(p)));
    let near = 1e-9 * scale;
    let (da, db) = (a.domain(), b.domain());
    cands.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)));
    let mut hits: Vec<Hit> = Vec::new();
    let mut cluster: Vec<(f64, f64)> = Vec::new();
    let flush = |cluster: &mut Vec<(f64, f64)>, hits: &mut Vec<Hit>| {
        if cluster.is_empty() {
            return;
        }
        let many = cluster.len() > 1;
        let best = cluster
            .iter()
            .copied()
            .min_by(|x, y| gap(a, b, *x).total_cmp(&gap(a, b, *y)))
            .unwrap_or(cluster[0]);
        cluster.clear();
        let h = polish(a, b, best, da, db, many);
        if h.distance <= 1e-6 * scale {
            hits.push(h);
        }
    };
    for c in cands {
        let joins = cluster.last().is_some_and(|last: &(f64, f64)| {
            let close =
                (c.0 - last.0).abs() <= 1e-4 * da.len() && (c.1 - last.1).abs() <= 1e-4 * db.len();
            let mid = (0.5 * (c.0 + last.0), 0.5 * (c.1 + last.1));
            close && gap(a, b, mid) <= near
        });
        if !joins {
            flush(&mut cluster, &mut hits);
        }
        cluster.push(c);
    }
    flush(&mut cluster, &mut hits);
    // The same hit found from two pairs of pieces (at a break, or at the
    // start and the end of a closed curve).
    hits.sort_by(|x, y| x.s.total_cmp(&y.s));
    let closed =
        |c: &dyn Fn(f64) -> DVec2, d: Interval| (c(d.start()) - c(d.end())).length() <= near;
    let (ca, cb) = (closed(&|u| a.eval(u), da), closed(&|u| b.eval(u), db));
    let mut out: Vec<Hit> = Vec::new();
    for h in hits {
        let dup = out.iter().any(|o| {
            (o.point - h.point).length() <= near
                && same_param(o.s, h.s, da, ca)
                && same_param(o.t, h.t, db, cb)
        });
        if !dup {
            out.push(h);
        }
    }
    out
}

/// Whether two parameters name the same point: equal to 1e-7 of the
/// domain, or the two ends of a closed curve.
fn same_param(x: f64, y: f64, d: Interval, closed: bool) -> bool {
    let e = 1e-7 * d.len();
    let at_ends = |u: f64, v: f64| u - d.start() <= e && d.end() - v <= e;
    (x - y).abs() <= e || closed && (at_ends(x, y) || at_ends(y, x))
}

/// `‖A(s) − B(t)‖`.
fn gap<A, B>(a: &A, b: &B, (s, t): (f64, f64)) -> f64
where
    A: ParamCurveBezier<Point = DVec2> + ?Sized,
    B: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    (a.eval(s) - b.eval(t)).length()
}

/// Newton's method on `A(s) − B(t) = 0` from a candidate, kept in the
/// domains and accepted only where it improves the gap; then the contact.
fn polish<A, B>(
    a: &A,
    b: &B,
    (s0, t0): (f64, f64),
    da: Interval,
    db: Interval,
    clustered: bool,
) -> Hit
where
    A: ParamCurveBezier<Point = DVec2> + ?Sized,
    B: ParamCurveBezier<Point = DVec2> + ?Sized,
{
    let (mut s, mut t) = (s0, t0);
    let mut best = gap(a, b, (s, t));
    let (mut fa, mut fb) = ([DVec2::ZERO; 2], [DVec2::ZERO; 2]);
    for _ in 0..32 {
        a.derivs(s, &mut fa);
        b.derivs(t, &mut fb);
        let r = fa[0] - fb[0];
        let det = fa[1].perp_dot(-fb[1]);
        if det == 0.0 || !det.is_finite() {
            break;
        }
        // [A' −B'] (ds, dt) = −r, by Cramer's rule.
        let ds = (-r).perp_dot(-fb[1]) / det;
        let dt = fa[1].perp_dot(-r) / det;
        // `Interval::clamp`, not `f64::clamp`: with the latter, LLVM 22's
        // codegen preparation once returned t = 0 from this loop in
        // optimized builds (the tests run in the bench profile too).
        let (ns, nt) = (da.clamp(s + ds), db.clamp(t + dt));
        let g = gap(a, b, (ns, nt));
        if g.is_nan() || g >= best {
            if g == best {
                (s, t) = (ns, nt);
            }
            break;
        }
        (s, t, best) = (ns, nt, g);
    }
    a.derivs(s, &mut fa);
    b.derivs(t, &mut fb);
    let sine = fa[1].perp_dot(fb[1]).abs() / (fa[1].length() * fb[1].length());
    let contact = if sine.is_nan() || sine < 1e-6 || (clustered && sine < 1e-4) {
        Contact::Tangential
    } else {
        Contact::Transversal
    };
    // the point from an evaluation, as the gap was: `derivs` gives up on
    // every order where one of them overflows
    Hit {
        s,
        t,
        point: a.eval(s),
        distance: best,
        contact,
    }
}
