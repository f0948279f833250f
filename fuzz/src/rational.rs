//! Rational Bézier curves, conics and NURBS (lecture ch. 5).

use arbitrary::Arbitrary;
use casteljau::curve::conic::{
    ImplicitConic, arc_spline, circle, circular_arc, ellipse, hyperbola_branch,
};
use casteljau::curve::rational::ConicType;
use casteljau::glam::DVec2;
use casteljau::{Interval, KnotVector, NurbsCurve, RationalBezierCurve};

use crate::{Count, Num, P2, Small, agree, finite, growth, nums, ok, ok_point, scale};

/// One rational curve, NURBS curve or conic construction, and operations.
#[derive(Debug, Arbitrary)]
pub enum Input {
    Rational(Vec<(P2, Num)>, Option<(Num, Num)>, Vec<ROp>),
    Nurbs(Count, Vec<Num>, Vec<(P2, Num)>, Vec<NOp>),
    Conic([Num; 6], P2, P2),
    Circle(P2, Num, Count),
    Arc(P2, Num, Num, Num, bool),
    Ellipse(P2, Num, Num, Num),
    Hyperbola(Num, Num, Num, Num),
    Weights(Num, Num, Num),
    NurbsCircle(P2, Num, Num, Num, Vec<NOp>),
}

#[derive(Debug, Arbitrary)]
pub enum ROp {
    Eval(Num),
    EvalChecked(Num),
    RationalDeCasteljau(Num),
    EvalMany(Vec<Num>),
    SetPoint(Count, P2),
    SetWeight(Count, Num),
    Derivs(Num, Small),
    Deriv(Num, Count),
    DerivChecked(Num, Count),
    EndTangents,
    Subdivide(Num, bool),
    Restrict(Num, Num),
    Elevate,
    Reverse,
    ScaleWeights(Num),
    StandardForm,
    ConicType,
}

#[derive(Debug, Arbitrary)]
pub enum NOp {
    Eval(Num),
    EvalChecked(Num),
    EvalMany(Vec<Num>),
    SetPoint(Count, P2),
    SetWeight(Count, Num),
    Derivs(Num, Small),
    Deriv(Num, Count),
    DerivChecked(Num, Count),
    Insert(Num),
    Refine(Vec<Num>),
    Remove(Num, Num),
    Elevate,
    ToBezier,
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    match input {
        Input::Rational(pw, dom, ops) => {
            let pts = pw.iter().map(|(p, _)| p.get()).collect();
            let w = pw.iter().map(|(_, w)| w.0).collect();
            let built = match dom {
                Some((a, b)) => Interval::new(a.0, b.0)
                    .and_then(|d| RationalBezierCurve::with_interval(pts, w, d)),
                None => RationalBezierCurve::new(pts, w),
            };
            let Some(mut c) = ok(built) else { return };
            for op in ops.iter().take(24) {
                check_rational(&c);
                if let Some(next) = rational_op(&c, op) {
                    c = next;
                }
            }
        }
        Input::Nurbs(n, knots, pw, ops) => {
            let Some(t) = ok(KnotVector::new(nums(&knots), n.0)) else {
                return;
            };
            let pts = pw.iter().map(|(p, _)| p.get()).collect();
            let w = pw.iter().map(|(_, w)| w.0).collect();
            let Some(c) = ok(NurbsCurve::new(t, pts, w)) else {
                return;
            };
            nurbs_ops(c, &ops);
        }
        Input::NurbsCircle(c, r, start, sweep, ops) => {
            let built = if sweep.0 == 0.0 {
                NurbsCurve::circle(c.get(), r.0)
            } else {
                NurbsCurve::arc(c.get(), r.0, start.0, sweep.0)
            };
            if let Some(n) = ok(built) {
                nurbs_ops(n, &ops);
            }
        }
        Input::Conic(k, p0, p2) => {
            let Some(g) = ok(ImplicitConic::new(
                k[0].0, k[1].0, k[2].0, k[3].0, k[4].0, k[5].0,
            )) else {
                return;
            };
            ok(g.classify());
            let _ = g.value(p0.get());
            let _ = g.gradient(p0.get());
            if let Some(q) = ok(g.segment(p0.get(), p2.get())) {
                check_rational(&q);
                // The arc's end points are the given ones.
                assert_eq!(q.points()[0], p0.get());
                assert_eq!(q.points()[2], p2.get());
            }
        }
        Input::Circle(c, r, n) => {
            if let Some(s) = ok(circle(c.get(), r.0, n.0)) {
                s.segments().iter().for_each(check_rational);
            }
        }
        Input::Arc(c, r, start, sweep, spline) => {
            if spline {
                if let Some(s) = ok(arc_spline(c.get(), r.0, start.0, sweep.0)) {
                    s.segments().iter().for_each(check_rational);
                }
            } else if let Some(q) = ok(circular_arc(c.get(), r.0, start.0, sweep.0)) {
                check_rational(&q);
            }
        }
        Input::Ellipse(c, a, b, rot) => {
            if let Some(s) = ok(ellipse(c.get(), a.0, b.0, rot.0)) {
                s.segments().iter().for_each(check_rational);
            }
        }
        Input::Hyperbola(a, b, t0, t1) => {
            if let Some(q) = ok(hyperbola_branch(a.0, b.0, t0.0, t1.0)) {
                check_rational(&q);
            }
        }
        Input::Weights(a, b, c) => {
            ok(ConicType::of_weights(a.0, b.0, c.0));
        }
    }
}

/// A valid rational curve: finite points and weights, finite inside its
/// domain while its homogeneous coordinates stay below `1e300`.
fn check_rational(c: &RationalBezierCurve<DVec2>) {
    finite("control points", c.points());
    finite("weights", c.weights());
    if !crate::sane(scale(c.homogeneous().points())) {
        return;
    }
    let d = c.domain();
    for i in 0..=4 {
        let p = c.eval(d.global(f64::from(i) / 4.0));
        finite("rational eval inside the domain", &[p]);
    }
}

fn rational_op(c: &RationalBezierCurve<DVec2>, op: &ROp) -> Option<RationalBezierCurve<DVec2>> {
    let d = c.domain();
    match op {
        ROp::Eval(u) => {
            let p = c.eval(u.0);
            if d.contains(u.0) && crate::sane(scale(c.homogeneous().points())) {
                finite("eval inside the domain", &[p]);
            }
        }
        ROp::EvalChecked(u) => {
            ok_point("eval_checked", c.eval_checked(u.0));
        }
        ROp::RationalDeCasteljau(u) => {
            if let Some(p) = ok_point("rational de Casteljau", c.eval_rational_de_casteljau(u.0)) {
                if d.contains(u.0) {
                    let q = c.eval(u.0);
                    let w = weight_ratio(c.weights())
                        * denominator_condition(c.weights(), d.local(u.0));
                    assert!(agree(p, q, scale(c.points()) * w), "{p:?} vs {q:?}");
                }
            }
        }
        ROp::EvalMany(us) => {
            let us = nums(us);
            let mut out = vec![DVec2::ZERO; us.len()];
            if ok(c.eval_many(&us, &mut out)).is_some() {
                finite("eval_many", &out);
                let ratio = weight_ratio(c.weights());
                for (u, p) in us.iter().zip(&out) {
                    let q = c.eval(*u);
                    // and the condition of the denominator at u,
                    // Σ|w_i B_i| / |Σ w_i B_i| (weights of both signs cancel)
                    let w = ratio * denominator_condition(c.weights(), d.local(*u));
                    let s = scale(c.points()) * w * growth(*u, d, c.degree());
                    assert!(
                        agree(*p, q, s),
                        "batch {p:?} and single {q:?} differ at {u}"
                    );
                }
            }
        }
        ROp::SetPoint(i, p) => {
            let mut e = c.clone();
            if ok(e.set_point(i.0, p.get())).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        ROp::SetWeight(i, w) => {
            let mut e = c.clone();
            if ok(e.set_weight(i.0, w.0)).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        ROp::Derivs(u, k) => {
            let mut out = vec![DVec2::ZERO; k.0];
            if ok(c.derivs_checked(u.0, &mut out)).is_some() {
                finite("derivs_checked", &out);
            }
        }
        ROp::Deriv(u, k) => {
            let _ = c.deriv(u.0, k.0);
        }
        ROp::DerivChecked(u, k) => {
            ok_point("deriv_checked", c.deriv_checked(u.0, k.0));
        }
        ROp::EndTangents => {
            if let Some((a, b)) = ok(c.end_tangents()) {
                finite("end tangents", &[a, b]);
            }
        }
        ROp::Subdivide(u, left) => {
            let (l, r) = ok(c.subdivide(u.0))?;
            return Some(if *left { l } else { r });
        }
        ROp::Restrict(a, b) => return ok(c.restrict(a.0, b.0)),
        ROp::Elevate => return ok(c.elevate()),
        ROp::Reverse => return Some(c.reverse()),
        ROp::ScaleWeights(f) => return ok(c.scale_weights(f.0)),
        ROp::StandardForm => return ok(c.standard_form()),
        ROp::ConicType => {
            ok(c.conic_type());
        }
    }
    None
}

fn nurbs_ops(mut c: NurbsCurve<DVec2>, ops: &[NOp]) {
    for op in ops.iter().take(24) {
        finite("NURBS points", c.points());
        finite("NURBS weights", c.weights());
        if let Some(next) = nurbs_op(&c, op) {
            c = next;
        }
    }
}

fn nurbs_op(c: &NurbsCurve<DVec2>, op: &NOp) -> Option<NurbsCurve<DVec2>> {
    let d = c.domain();
    match op {
        NOp::Eval(u) => {
            let p = c.eval(u.0);
            if d.contains(u.0) && crate::sane(scale(c.homogeneous().points())) {
                finite("NURBS eval inside the domain", &[p]);
            }
        }
        NOp::EvalChecked(u) => {
            ok_point("NURBS eval_checked", c.eval_checked(u.0));
        }
        NOp::EvalMany(us) => {
            let us = nums(us);
            let mut out = vec![DVec2::ZERO; us.len()];
            if ok(c.eval_many(&us, &mut out)).is_some() {
                finite("NURBS eval_many", &out);
            }
        }
        NOp::SetPoint(i, p) => {
            let mut e = c.clone();
            if ok(e.set_point(i.0, p.get())).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        NOp::SetWeight(i, w) => {
            let mut e = c.clone();
            if ok(e.set_weight(i.0, w.0)).is_some() {
                return Some(e);
            }
            assert_eq!(&e, c, "a refused edit changed the curve");
        }
        NOp::Derivs(u, k) => {
            let mut out = vec![DVec2::ZERO; k.0];
            if ok(c.derivs_checked(u.0, &mut out)).is_some() {
                finite("NURBS derivs_checked", &out);
            }
        }
        NOp::Deriv(u, k) => {
            let _ = c.deriv(u.0, k.0);
        }
        NOp::DerivChecked(u, k) => {
            ok_point("NURBS deriv_checked", c.deriv_checked(u.0, k.0));
        }
        NOp::Insert(u) => return ok(c.insert_knot(u.0)),
        NOp::Refine(v) => return ok(c.refine(&nums(v))),
        NOp::Remove(u, tol) => {
            let r = ok(c.remove_knot(u.0, tol.0))?;
            assert!(
                r.error.is_finite() && r.error >= 0.0,
                "removal error {}",
                r.error
            );
            return Some(r.curve);
        }
        NOp::Elevate => return ok(c.elevate()),
        NOp::ToBezier => {
            let s = ok(c.to_rational_bezier_spline())?;
            s.segments().iter().for_each(check_rational);
        }
    }
    None
}

/// `max|w_i| / min|w_i|`: how far apart the weights' scales are.
fn weight_ratio(w: &[f64]) -> f64 {
    scale(w) / w.iter().fold(f64::INFINITY, |m, w| m.min(w.abs()))
}

/// `Σ|w_i B_i(x)| / |Σ w_i B_i(x)|`, how much rounding in the weights'
/// sum at the local parameter `x` is magnified (infinite where it vanishes).
fn denominator_condition(w: &[f64], x: f64) -> f64 {
    let mut b = vec![0.0; w.len()];
    if casteljau::poly::bernstein_all(w.len() - 1, x, &mut b).is_err() {
        return f64::INFINITY;
    }
    let (abs, sum) = w
        .iter()
        .zip(&b)
        .fold((0.0, 0.0), |(a, s), (w, b)| (a + (w * b).abs(), s + w * b));
    abs / sum.abs()
}
