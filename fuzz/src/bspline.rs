//! Knot vectors and B-spline curves: evaluation, insertion, removal,
//! elevation, splitting and conversion (lecture ch. 4).

use arbitrary::Arbitrary;
use casteljau::curve::bspline::{BasisElement, chaikin, cubic_subdivision, lane_riesenfeld};
use casteljau::glam::DVec2;
use casteljau::{BSplineCurve, Interval, KnotVector};

use crate::{Count, Num, P2, Small, agree, finite, growth, nums, ok, ok_point, points2, scale};

/// How the knot vector is made.
#[derive(Debug, Arbitrary)]
enum Knots {
    Given(Vec<Num>),
    Uniform(Count, Num, Num),
    Periodic(Count, Num, Num),
    Clamped(Count, Num, Num),
    Interior(Vec<Num>, Num, Num),
    Breaks(Vec<Num>),
}

/// A knot vector, a curve on it, and operations.
#[derive(Debug, Arbitrary)]
pub struct Input {
    degree: Count,
    knots: Knots,
    points: Vec<P2>,
    knot_ops: Vec<KnotOp>,
    ops: Vec<Op>,
}

#[derive(Debug, Arbitrary)]
enum KnotOp {
    Span(Num),
    Multiplicity(Num),
    Basis(Num),
    BasisDerivs(Num, Count),
    BasisFunction(Count, Count, Num),
    Support(Count),
    Greville,
    Distinct,
    Active(Num),
    Design(Vec<Num>),
    DesignDerivs(Vec<Num>, Count),
}

#[derive(Debug, Arbitrary)]
enum Op {
    Eval(Num),
    EvalChecked(Num),
    EvalClamped(Num),
    EvalBasis(Num),
    DeBoor(Num),
    EvalMany(Vec<Num>),
    Deriv(Num, Count),
    Derivs(Num, Small),
    DerivativeCurve,
    Blossom(Num, Vec<Num>),
    Insert(Num),
    InsertTimes(Num, Count),
    Boehm(Num),
    Refine(Vec<Num>),
    Remove(Num, Num),
    InsertRemove(Num),
    Elevate,
    Split(Num, bool),
    Reverse,
    WithDomain(Num, Num),
    ToBezier,
    ToBezierByBlossoms,
    SubdivideUniform,
    SetPoint(Count, P2),
    Periodic(Count),
    ClampedUniform(Count),
    Chaikin,
    CubicSubdivision,
    LaneRiesenfeld(Count),
    Element(Vec<Num>, Num, Count),
}

fn knots(k: &Knots, n: usize) -> casteljau::Result<KnotVector> {
    match k {
        Knots::Given(v) => KnotVector::new(nums(v), n),
        Knots::Uniform(m, a, b) => KnotVector::uniform(m.0, n, a.0, b.0),
        Knots::Periodic(m, a, b) => KnotVector::periodic(m.0, n, a.0, b.0),
        Knots::Clamped(m, a, b) => KnotVector::clamped(m.0, n, a.0, b.0),
        Knots::Interior(v, a, b) => KnotVector::clamped_with_interior(&nums(v), n, a.0, b.0),
        Knots::Breaks(v) => KnotVector::from_bezier_breaks(&nums(v), n),
    }
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    let Some(t) = ok(knots(&input.knots, input.degree.0)) else {
        return;
    };
    let ts = t.knots();
    assert!(ts.windows(2).all(|w| w[0] <= w[1]) && ts.iter().all(|v| v.is_finite()));
    for op in input.knot_ops.iter().take(16) {
        knot_op(&t, op);
    }
    // Only as many control points as the input holds: a huge knot vector
    // has no curve.
    let Some(mut c) = ok(BSplineCurve::new(t, points2(&input.points))) else {
        return;
    };
    for op in input.ops.iter().take(24) {
        finite("de Boor points", c.points());
        if let Some(next) = apply(&c, op) {
            c = next;
        }
    }
}

fn knot_op(t: &KnotVector, op: &KnotOp) {
    let n = t.degree();
    match op {
        KnotOp::Span(u) => {
            if let Some(j) = ok(t.span(u.0)) {
                assert!(j >= n && j < t.control_count(), "span {j}");
            }
            let _ = t.span_clamped(u.0);
        }
        KnotOp::Multiplicity(u) => {
            assert!(t.multiplicity(u.0) <= n + 1);
        }
        KnotOp::Basis(u) => {
            let mut out = vec![0.0; n.min(64) + 1];
            if n <= 64 && ok(t.basis(u.0, &mut out)).is_some() {
                let sum: f64 = out.iter().sum();
                assert!(out.iter().all(|b| *b >= -1e-12), "negative basis {out:?}");
                assert!((sum - 1.0).abs() < 1e-9, "partition of unity: {sum}");
            }
        }
        KnotOp::BasisDerivs(u, d) => {
            let rows = d.0.min(8) + 1;
            let mut out = vec![0.0; rows * (n.min(64) + 1)];
            if n <= 64 {
                if let Some(_j) = ok(t.basis_derivs(u.0, d.0.min(8), &mut out)) {
                    assert!(
                        out.iter().all(|v| v.is_finite()),
                        "basis derivatives {out:?}"
                    );
                }
            }
        }
        KnotOp::BasisFunction(i, k, u) => {
            let _ = t.basis_function(i.0, k.0, u.0);
        }
        KnotOp::Support(i) => {
            ok(t.support(i.0));
        }
        KnotOp::Greville => {
            if t.control_count() < 1 << 20 {
                let g = t.greville();
                assert!(g.iter().all(|v| v.is_finite()));
            }
        }
        KnotOp::Distinct => {
            if t.knots().len() < 1 << 20 {
                let d = t.distinct();
                assert_eq!(d.iter().map(|(_, m)| m).sum::<usize>(), t.knots().len());
            }
        }
        KnotOp::Active(u) => {
            let _ = t.active_controls(u.0);
        }
        KnotOp::Design(x) => {
            if let Some(m) = ok(t.design_matrix(&nums(x))) {
                let _ = m.rows();
            }
        }
        KnotOp::DesignDerivs(x, order) => {
            if let Some(m) = ok(t.design_matrix_derivs(&nums(x), order.0)) {
                let _ = ok(m.dense(0));
            }
        }
    }
}

fn apply(c: &BSplineCurve<DVec2>, op: &Op) -> Option<BSplineCurve<DVec2>> {
    let d = c.domain();
    let s = scale(c.points());
    match op {
        Op::Eval(u) => {
            let p = c.eval(u.0);
            if d.contains(u.0) && crate::sane(s) {
                finite("eval inside the domain", &[p]);
                assert!(
                    p.abs().max_element() <= s * (1.0 + 1e-9),
                    "{p:?} outside the hull box"
                );
            }
        }
        Op::EvalChecked(u) => {
            ok_point("eval_checked", c.eval_checked(u.0));
        }
        Op::EvalClamped(u) => {
            if !u.0.is_nan() {
                finite("eval_clamped", &[c.eval_clamped(u.0)]);
            }
        }
        Op::EvalBasis(u) => {
            if let Some(p) = ok_point("eval_basis", c.eval_basis(u.0)) {
                let q = c.eval(u.0);
                assert!(
                    (p - q).abs().max_element() <= 1e-9 * s,
                    "eval_basis {p:?} vs eval {q:?}"
                );
            }
        }
        Op::DeBoor(u) => {
            if let Some(sch) = ok(c.de_boor(u.0)) {
                finite("de Boor point", &[sch.point()]);
            }
        }
        Op::EvalMany(us) => {
            let us = nums(us);
            let mut out = vec![DVec2::ZERO; us.len()];
            if ok(c.eval_many(&us, &mut out)).is_some() {
                for (u, p) in us.iter().zip(&out) {
                    let q = c.eval(*u);
                    assert!(
                        agree(*p, q, s * growth(*u, d, c.degree())),
                        "batch {p:?} and single {q:?} evaluation differ at {u}"
                    );
                }
            }
        }
        Op::Deriv(u, k) => {
            let _ = c.deriv(u.0, k.0);
        }
        Op::Derivs(u, k) => {
            let mut out = vec![DVec2::ZERO; k.0];
            ok(c.derivs_checked(u.0, &mut out));
        }
        Op::DerivativeCurve => return ok(c.derivative_curve()),
        Op::Blossom(r, args) => {
            ok_point("blossom", c.blossom(r.0, &nums(args)));
        }
        Op::Insert(u) => return ok(c.insert_knot(u.0)),
        Op::InsertTimes(u, k) => return ok(c.insert_knot_times(u.0, k.0)),
        Op::Boehm(u) => {
            let b = ok(c.boehm(u.0))?;
            let _ = b;
        }
        Op::Refine(v) => return ok(c.refine(&nums(v))),
        Op::Remove(u, tol) => {
            let r = ok(c.remove_knot(u.0, tol.0))?;
            assert!(r.error.is_finite() && r.error >= 0.0);
            return Some(r.curve);
        }
        Op::InsertRemove(u) => {
            // Insert then remove: the same curve (the removal is exact).
            let e = ok(c.insert_knot(u.0))?;
            let r = ok(e.remove_knot(u.0, 1e-6 * s))?;
            for i in 0..=8 {
                let x = d.global(i as f64 / 8.0);
                let (p, q) = (c.eval(x), r.curve.eval(x));
                assert!(
                    (p - q).abs().max_element() <= 1e-6 * s,
                    "insert-remove moved {p:?} to {q:?}"
                );
            }
        }
        // elevation and the blossoms of the Bézier pieces take O(n²) de
        // Boor steps a point: not beyond 2^24 (0.1 s in a release build,
        // over 10 s in this one after a chain of subdivisions)
        Op::Elevate | Op::ToBezierByBlossoms if blossom_work(c) > 1 << 24 => {}
        Op::Elevate => return ok(c.elevate()),
        Op::Split(u, left) => {
            let (l, r) = ok(c.split(u.0))?;
            finite("left part", l.points());
            finite("right part", r.points());
            return Some(if *left { l } else { r });
        }
        Op::Reverse => return ok(c.reverse()),
        Op::WithDomain(a, b) => {
            let to = ok(Interval::new(a.0, b.0))?;
            return ok(c.with_domain(to));
        }
        Op::ToBezier | Op::ToBezierByBlossoms => {
            let sp = ok(if matches!(op, Op::ToBezier) {
                c.to_bezier_spline()
            } else {
                c.to_bezier_spline_by_blossoms()
            })?;
            sp.segments()
                .iter()
                .for_each(|b| finite("Bézier pieces", b.points()));
            return ok(BSplineCurve::from_bezier_spline(&sp));
        }
        // each doubles the points: a chain of them grows past any time
        // bound, so not beyond 2^16 points (as the mesh target bounds faces)
        Op::SubdivideUniform if c.points().len() <= 1 << 16 => return ok(c.subdivide_uniform()),
        Op::SubdivideUniform => {}
        Op::SetPoint(i, p) => {
            let mut e = c.clone();
            if ok(e.set_point(i.0, p.get())).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        Op::Periodic(n) => return ok(BSplineCurve::periodic(c.points().to_vec(), n.0)),
        Op::ClampedUniform(n) => {
            return ok(BSplineCurve::clamped_uniform(c.points().to_vec(), n.0));
        }
        Op::Chaikin => {
            finite("chaikin", &ok(chaikin(c.points()))?);
        }
        Op::CubicSubdivision => {
            finite("cubic subdivision", &ok(cubic_subdivision(c.points()))?);
        }
        Op::LaneRiesenfeld(n) => {
            finite("Lane-Riesenfeld", &ok(lane_riesenfeld(c.points(), n.0))?);
        }
        Op::Element(k, u, nu) => {
            let e = ok(BasisElement::new(&nums(k)))?;
            let v = e.eval(u.0);
            if e.support().contains(u.0) {
                assert!(v.is_finite() && v >= -1e-12, "basis element {v}");
            }
            let _ = e.deriv(u.0, nu.0);
        }
    }
    None
}

/// The de Boor steps of elevating `c` or of its Bézier pieces by
/// blossoms, about `(n + 1)²` a control point.
fn blossom_work(c: &BSplineCurve<DVec2>) -> usize {
    c.points()
        .len()
        .saturating_mul((c.degree() + 1).saturating_mul(c.degree() + 1))
}
