//! Bézier curves and their operations (lecture ch. 3, chapter §6).

use arbitrary::Arbitrary;
use casteljau::curve::bezier::{Hyperplane, bernstein_roots};
use casteljau::glam::DVec2;
use casteljau::{BezierCurve, CubicBezier, Interval};

use crate::{Count, Num, P2, agree, finite, growth, nums, ok, ok_point, points2, scale};

/// A curve and a sequence of operations on it.
#[derive(Debug, Arbitrary)]
pub struct Input {
    points: Vec<P2>,
    domain: Option<(Num, Num)>,
    ops: Vec<Op>,
}

#[derive(Debug, Arbitrary)]
enum Op {
    Eval(Num),
    EvalChecked(Num),
    Deriv(Num, Count),
    DeCasteljau(Num),
    EvalMany(Vec<Num>),
    Subdivide(Num, bool),
    Restrict(Num, Num),
    RestrictToUnit(Num, Num),
    Reverse,
    Elevate,
    ElevateBy(Count),
    Reduce(bool),
    Hodograph,
    DerivativeCurve(Count),
    Blossom(Vec<Num>),
    ToMonomial,
    SampleUniform(Count),
    SubdivideToDepth(Count),
    SubdivisionPolyline(Count),
    SetPoint(Count, P2),
    InsertPoint(Count, P2),
    RemovePoint(Count),
    WithDomain(Num, Num),
    Compose(Vec<Num>),
    Reparametrize(Vec<Num>),
    SingularParams(Num),
    IsRegular(Num),
    ConvexHull,
    Hyperplane(P2, Num, Num),
    ForwardDifferences(Count),
    Cubic(Num, Count),
    Roots(Vec<Num>, Num),
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    let pts = points2(&input.points);
    let built = match input.domain {
        Some((a, b)) => Interval::new(a.0, b.0).and_then(|d| BezierCurve::with_interval(pts, d)),
        None => BezierCurve::new(pts),
    };
    let Some(mut c) = ok(built) else {
        return;
    };
    for op in input.ops.iter().take(24) {
        finite("control points", c.points());
        if let Some(next) = apply(&c, op) {
            c = next;
        }
    }
}

/// Applies one operation; returns the curve to go on with, if it changes.
fn apply(c: &BezierCurve<DVec2>, op: &Op) -> Option<BezierCurve<DVec2>> {
    let d = c.domain();
    match op {
        Op::Eval(t) => {
            let p = c.eval(t.0);
            if d.contains(t.0) && crate::sane(scale(c.points())) {
                // A convex combination of finite points.
                finite("eval inside the domain", &[p]);
                let s = scale(c.points());
                assert!(
                    p.abs().max_element() <= s * (1.0 + 1e-12),
                    "{p:?} outside the hull box"
                );
            }
        }
        Op::EvalChecked(t) => {
            ok_point("eval_checked", c.eval_checked(t.0));
        }
        Op::Deriv(t, k) => {
            let _ = c.deriv(t.0, k.0);
        }
        Op::DeCasteljau(t) => {
            if let Some(s) = ok(c.de_casteljau(t.0)) {
                finite("de Casteljau point", &[s.point()]);
                assert_eq!(s.point(), c.eval(t.0), "scheme and eval disagree");
            }
        }
        Op::EvalMany(ts) => {
            let ts = nums(ts);
            let mut out = vec![DVec2::ZERO; ts.len()];
            if ok(c.eval_many(&ts, &mut out)).is_some() {
                for (t, p) in ts.iter().zip(&out) {
                    let q = c.eval(*t);
                    assert!(
                        agree(*p, q, scale(c.points()) * growth(*t, d, c.degree())),
                        "batch {p:?} and single {q:?} evaluation differ at {t}"
                    );
                }
            }
        }
        Op::Subdivide(t, keep_left) => {
            let (l, r) = ok(c.subdivide(t.0))?;
            finite("left half", l.points());
            finite("right half", r.points());
            assert_eq!(l.points().last(), r.points().first(), "halves do not meet");
            return Some(if *keep_left { l } else { r });
        }
        Op::Restrict(a, b) => return ok(c.restrict(a.0, b.0)),
        Op::RestrictToUnit(a, b) => return ok(c.restrict_to_unit(a.0, b.0)),
        Op::Reverse => {
            let r = c.reverse();
            let mid = d.global(0.5);
            let (p, q) = (c.eval(mid), r.eval(mid));
            assert!(
                (p - q).abs().max_element() <= 1e-9 * scale(c.points()),
                "reverse moved the midpoint"
            );
            return Some(r);
        }
        Op::Elevate => return ok(c.elevate()),
        Op::ElevateBy(k) => return ok(c.elevate_by(k.0)),
        Op::Reduce(keep_ends) => {
            let r = ok(if *keep_ends {
                c.reduce_keep_ends()
            } else {
                c.reduce()
            })?;
            assert!(
                r.error.is_finite() && r.error >= 0.0,
                "reduction error {}",
                r.error
            );
            return Some(r.curve);
        }
        Op::Hodograph => return ok(c.hodograph()),
        Op::DerivativeCurve(k) => return ok(c.derivative_curve(k.0)),
        Op::Blossom(args) => {
            ok_point("blossom", c.blossom(&nums(args)));
        }
        Op::ToMonomial => {
            if let Some(m) = ok(c.to_monomial()) {
                let back = ok(BezierCurve::from_monomial(&m, d))?;
                finite("from_monomial", back.points());
            }
        }
        Op::SampleUniform(n) => {
            if let Some(v) = ok(c.sample_uniform(n.0)) {
                finite("sample_uniform", &v);
                assert_eq!(v.len(), n.0);
            }
        }
        Op::SubdivideToDepth(n) => {
            if let Some(v) = ok(c.subdivide_to_depth(n.0)) {
                assert!(!v.is_empty());
                v.iter().for_each(|s| finite("subdivision", s.points()));
            }
        }
        Op::SubdivisionPolyline(n) => {
            if let Some(v) = ok(c.subdivision_polyline(n.0)) {
                finite("subdivision polyline", &v);
            }
        }
        Op::SetPoint(i, p) => {
            let mut e = c.clone();
            if ok(e.set_point(i.0, p.get())).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        Op::InsertPoint(i, p) => {
            let mut e = c.clone();
            if ok(e.insert_point(i.0, p.get())).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        Op::RemovePoint(i) => {
            let mut e = c.clone();
            if ok(e.remove_point(i.0)).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        Op::WithDomain(a, b) => {
            let to = ok(Interval::new(a.0, b.0))?;
            return Some(c.with_domain(to));
        }
        Op::Compose(phi) | Op::Reparametrize(phi) => {
            let phi = ok(BezierCurve::new(nums(phi)))?;
            let r = if matches!(op, Op::Compose(_)) {
                c.compose(&phi)
            } else {
                c.reparametrize(&phi)
            };
            return ok(r);
        }
        Op::SingularParams(tol) => {
            if let Some(v) = ok(c.singular_params(tol.0)) {
                assert!(
                    v.iter().all(|u| d.contains(*u)),
                    "singular parameters outside {d:?}: {v:?}"
                );
            }
        }
        Op::IsRegular(tol) => {
            ok(c.is_regular(tol.0));
        }
        Op::ConvexHull => {
            let h = c.convex_hull();
            finite("convex hull", &h);
        }
        Op::Hyperplane(n, offset, tol) => {
            let h = ok(Hyperplane::new(n.get(), offset.0))?;
            let _ = c.polygon_crossings(&h);
            if let Some(v) = ok(c.hyperplane_intersections(&h, tol.0)) {
                assert!(v.iter().all(|u| u.is_finite()), "{v:?}");
            }
        }
        Op::ForwardDifferences(n) => {
            if let Some(mut f) = ok(c.forward_differences(n.0)) {
                for _ in 0..n.0.min(64) {
                    let _ = f.next();
                }
            }
        }
        Op::Cubic(t, k) => {
            let p: [DVec2; 4] = c.points().get(..4)?.try_into().ok()?;
            let q = ok(CubicBezier::new(p))?;
            let _ = q.deriv(t.0, k.0);
            if (0.0..=1.0).contains(&t.0) {
                finite("cubic eval", &[q.eval(t.0)]);
            }
            ok_point("cubic eval_checked", q.eval_checked(t.0));
            if let Some((l, r)) = ok(q.subdivide(t.0)) {
                assert_eq!(l.points()[3], r.points()[0]);
            }
        }
        Op::Roots(coef, tol) => {
            if let Some(r) = ok(bernstein_roots(&nums(coef), tol.0)) {
                assert!(
                    r.iter().all(|x| (0.0..=1.0).contains(x)),
                    "roots outside [0, 1]: {r:?}"
                );
            }
        }
    }
    None
}
