//! Curve geometry over the capability traits, for every curve type: arc
//! length and its inverse, nearest points, flattening, bounds, frames,
//! curvature and intersections (lecture ch. 6; chapter §6.4).

use arbitrary::Arbitrary;
use casteljau::curve::arclen::{arc_length, param_at_length, sample_by_arc_length};
use casteljau::curve::frame::{
    curvature_comb, geometric_continuity, planar_frame, rotation_minimizing_frames, space_frame,
};
use casteljau::curve::intersect::{
    intersect, intersect_line, intersect_recorded, self_intersections,
};
use casteljau::glam::DVec2;
use casteljau::{
    BSplineCurve, BezierCurve, BezierSpline, Curve, Interval, KnotVector, NurbsCurve,
    RationalBezierCurve, RationalBezierSpline,
};

use crate::{Count, Num, P2, P3, finite, nums, ok, ok_scalar, points2, points3, scale};

/// How a curve is made.
#[derive(Debug, Arbitrary)]
pub enum Shape {
    Bezier(Vec<P2>),
    BSpline(Count, Vec<P2>),
    Rational(Vec<(P2, Num)>),
    Nurbs(Count, Vec<(P2, Num)>),
    Spline(Vec<Vec<P2>>),
    RationalSpline(Vec<Vec<(P2, Num)>>),
}

/// A curve, operations on it, and a second curve for intersections.
#[derive(Debug, Arbitrary)]
pub struct Input {
    shape: Shape,
    ops: Vec<Op>,
    other: Option<Shape>,
}

#[derive(Debug, Arbitrary)]
enum Op {
    Arclen(Num),
    ArclenBetween(Num, Num, Num),
    InvArclen(Num, Num),
    ParamAtLength(Num, Num, Num, Num),
    Sample(Num, Num, Count, Num),
    Nearest(P2, Num),
    Flatten(Num),
    FlattenGeometric(Num),
    Bounds,
    Frame(Num),
    Comb(Count, Num),
    Line(P2, P2, Num),
    SelfIntersections(Num),
    Intersect(Num, bool),
    Space(Vec<P3>, Vec<Num>, P3, Num),
    Continuity([P2; 3], [P2; 3], Num),
}

fn split_weights(v: &[(P2, Num)]) -> (Vec<DVec2>, Vec<f64>) {
    (
        v.iter().map(|(p, _)| p.get()).collect(),
        v.iter().map(|(_, w)| w.0).collect(),
    )
}

/// Builds the curve of a shape (refused shapes are `None`).
pub fn build(s: &Shape) -> Option<Box<dyn Curve<Point = DVec2>>> {
    Some(match s {
        Shape::Bezier(p) => Box::new(ok(BezierCurve::new(points2(p)))?),
        Shape::BSpline(n, p) => {
            let t = ok(KnotVector::clamped(p.len(), n.0, 0.0, 1.0))?;
            Box::new(ok(BSplineCurve::new(t, points2(p)))?)
        }
        Shape::Rational(v) => {
            let (p, w) = split_weights(v);
            Box::new(ok(RationalBezierCurve::new(p, w))?)
        }
        Shape::Nurbs(n, v) => {
            let (p, w) = split_weights(v);
            let t = ok(KnotVector::clamped(p.len(), n.0, 0.0, 1.0))?;
            Box::new(ok(NurbsCurve::new(t, p, w))?)
        }
        Shape::Spline(segs) => {
            let mut out = Vec::new();
            for (i, s) in segs.iter().take(8).enumerate() {
                let d = ok(Interval::new(i as f64, i as f64 + 1.0))?;
                out.push(ok(BezierCurve::with_interval(points2(s), d))?);
            }
            Box::new(ok(BezierSpline::new(out))?)
        }
        Shape::RationalSpline(segs) => {
            let mut out = Vec::new();
            for (i, s) in segs.iter().take(8).enumerate() {
                let d = ok(Interval::new(i as f64, i as f64 + 1.0))?;
                let (p, w) = split_weights(s);
                out.push(ok(RationalBezierCurve::with_interval(p, w, d))?);
            }
            Box::new(ok(RationalBezierSpline::new(out))?)
        }
    })
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    let Some(c) = build(&input.shape) else { return };
    let other = input.other.as_ref().and_then(build);
    for op in input.ops.iter().take(12) {
        apply(c.as_ref(), other.as_deref(), op);
    }
}

fn apply(c: &dyn Curve<Point = DVec2>, other: Option<&dyn Curve<Point = DVec2>>, op: &Op) {
    let d = c.domain();
    let ends = [c.eval(d.start()), c.eval(d.end())];
    let s = ends
        .iter()
        .fold(1.0f64, |m, p| m.max(p.abs().max_element()));
    match op {
        Op::Arclen(acc) => {
            if let Some(l) = ok_scalar("arclen", c.arclen(acc.0)) {
                let chord = (ends[1] - ends[0]).length();
                assert!(l >= 0.0, "negative length {l}");
                if chord.is_finite() {
                    assert!(
                        l >= chord * (1.0 - 1e-9) - acc.0 - 1e-12 * s,
                        "length {l} below the chord {chord}"
                    );
                }
            }
        }
        Op::ArclenBetween(a, b, acc) => {
            ok_scalar("arclen_between", c.arclen_between(a.0, b.0, acc.0));
        }
        Op::InvArclen(len, acc) => {
            if let Some(u) = ok_scalar("inv_arclen", c.inv_arclen(len.0, acc.0)) {
                assert!(d.contains(u), "inverse arc length {u} outside {d:?}");
            }
        }
        Op::ParamAtLength(a, b, len, acc) => {
            if let Some(u) = ok_scalar(
                "param_at_length",
                param_at_length(c, a.0, b.0, len.0, acc.0),
            ) {
                assert!(
                    u >= a.0.min(b.0) && u <= a.0.max(b.0),
                    "{u} outside [{}, {}]",
                    a.0,
                    b.0
                );
            }
        }
        Op::Sample(a, b, n, acc) => {
            if let Some(v) = ok(sample_by_arc_length(c, a.0, b.0, n.0, acc.0)) {
                assert_eq!(v.len(), n.0);
                assert!(v.iter().all(|u| u.is_finite()));
            }
            ok_scalar("arc_length", arc_length(c, a.0, b.0, acc.0));
        }
        Op::Nearest(p, acc) => {
            if let Some(n) = ok(c.nearest(p.get(), acc.0)) {
                assert!(
                    d.contains(n.param),
                    "nearest parameter {} outside {d:?}",
                    n.param
                );
                assert!(
                    n.distance.is_finite() && n.distance >= 0.0,
                    "distance {}",
                    n.distance
                );
                finite("nearest point", &[n.point]);
                let to_ends = ends
                    .iter()
                    .map(|e| (*e - p.get()).length())
                    .fold(f64::INFINITY, f64::min);
                if to_ends.is_finite() && acc.0 < 1e-3 {
                    assert!(
                        n.distance <= to_ends * (1.0 + 1e-9) + acc.0 + 1e-9 * s,
                        "nearest {} farther than an end point {to_ends}",
                        n.distance
                    );
                }
            }
        }
        Op::Flatten(tol) | Op::FlattenGeometric(tol) => {
            let r = if matches!(op, Op::Flatten(_)) {
                c.flatten(tol.0)
            } else {
                c.flatten_geometric(tol.0)
            };
            if let Some(v) = ok(r) {
                assert!(v.len() >= 2, "a polyline of {} points", v.len());
                finite("flattened polyline", &v);
                assert_eq!(v[0], ends[0], "the polyline does not start at the curve");
                assert_eq!(
                    v[v.len() - 1],
                    ends[1],
                    "the polyline does not end at the curve"
                );
            }
        }
        Op::Bounds => {
            // (The control box need not hold the curve: weights may be
            // negative.)
            finite("control box", &{
                let cb = c.control_box();
                [cb.min, cb.max]
            });
            if let Some(b) = ok(c.bounding_box()) {
                finite("bounding box", &[b.min, b.max]);
                let slack = 1e-9 * scale(&[b.min, b.max]);
                for i in 0..=16 {
                    let p = c.eval(d.global(f64::from(i) / 16.0));
                    assert!(
                        (p - b.min).min_element() >= -slack && (b.max - p).min_element() >= -slack,
                        "{p:?} outside the tight box {b:?}"
                    );
                }
            }
        }
        Op::Frame(u) => {
            if let Some(f) = ok(planar_frame(c, u.0)) {
                finite("frame", &[f.point, f.tangent, f.normal]);
                assert!(f.curvature.is_finite());
                if let Some((centre, r)) = f.osculating_circle() {
                    assert!(centre.is_finite() && r.is_finite() && r > 0.0);
                }
            }
        }
        Op::Comb(n, k) => {
            if let Some(v) = ok(curvature_comb(c, n.0, k.0)) {
                assert!(v.iter().all(|(a, b)| a.is_finite() && b.is_finite()));
            }
        }
        Op::Line(p0, p1, acc) => {
            if let Some(x) = ok(intersect_line(c, p0.get(), p1.get(), acc.0)) {
                for h in &x.hits {
                    assert!(d.contains(h.s), "hit at {} outside {d:?}", h.s);
                    assert!(h.point.is_finite() && h.t.is_finite());
                }
            }
        }
        Op::SelfIntersections(acc) => {
            if let Some(x) = ok(self_intersections(c, acc.0)) {
                let (a, b) = (c.eval(d.start()), c.eval(d.end()));
                let closed = (a - b).length() <= 1e-9 * (1.0 + a.abs().max_element());
                for h in &x.hits {
                    assert!(d.contains(h.s) && d.contains(h.t) && h.point.is_finite());
                    assert!(h.s < h.t && h.distance.is_finite(), "{h:?}");
                    // where nothing moved the parameters after polishing
                    // (the end of a closed curve becomes its start)
                    if !closed {
                        let gap = (c.eval(h.s) - c.eval(h.t)).length();
                        assert!(gap <= 2.0 * h.distance + 1e-300, "{h:?}: {gap} apart");
                    }
                }
            }
        }
        Op::Intersect(acc, recorded) => {
            let Some(o) = other else { return };
            let r = if *recorded {
                intersect_recorded(c, o, acc.0).map(|(x, steps)| {
                    assert!(
                        steps
                            .iter()
                            .all(|s| s.s.start().is_finite() && s.t.end().is_finite())
                    );
                    x
                })
            } else {
                intersect(c, o, acc.0)
            };
            if let Some(x) = ok(r) {
                for h in &x.hits {
                    assert!(d.contains(h.s) && o.domain().contains(h.t), "{h:?}");
                    assert!(h.point.is_finite() && h.distance.is_finite());
                    let gap = (c.eval(h.s) - o.eval(h.t)).length();
                    assert!(gap <= 2.0 * h.distance + 1e-300, "{h:?}: {gap} apart");
                }
            }
        }
        Op::Space(pts, params, n0, u) => {
            let Some(q) = ok(BezierCurve::new(points3(pts))) else {
                return;
            };
            if let Some(f) = ok(space_frame(&q, u.0)) {
                finite("space frame", &[f.point, f.tangent, f.normal, f.binormal]);
                assert!(f.curvature.is_finite() && f.torsion.is_finite());
            }
            if let Some(v) = ok(rotation_minimizing_frames(&q, &nums(params), n0.get())) {
                for f in &v {
                    finite("rotation-minimizing frame", &[f.point, f.tangent, f.normal]);
                }
            }
        }
        Op::Continuity(l, r, tol) => {
            let l = [l[0].get(), l[1].get(), l[2].get()];
            let r = [r[0].get(), r[1].get(), r[2].get()];
            ok(geometric_continuity(&l, &r, tol.0));
        }
    }
}
