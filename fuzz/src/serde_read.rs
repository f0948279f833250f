//! Reading every public serializable type from JSON: what is accepted is
//! valid (it evaluates to finite values where the type promises it) and
//! survives a write-read round trip unchanged.

use casteljau::curve::bezier::FunctionBezier;
use casteljau::curve::bspline::BasisElement;
use casteljau::curve::conic::ImplicitConic;
use casteljau::glam::{DVec2, DVec3};
use casteljau::mesh::subdiv::{Creases, Scheme};
use casteljau::raytrace::{Camera, Light, Material, Ray, RenderOptions};
use casteljau::surface::{BSplineSurface, BezierPatch, NurbsSurface, ParamSurface};
use casteljau::{
    BSplineCurve, BezierCurve, BezierSpline, Interval, KnotVector, LagrangeBasis, LagrangeCurve,
    Matrix, MonomialCurve, NurbsCurve, ParamCurve, RationalBezierCurve, RationalBezierSpline,
};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::finite;

/// Reads `text` as `T`; an accepted value is checked by `valid` and must
/// read back equal from its own JSON.
fn check<T, F>(text: &str, valid: F)
where
    T: DeserializeOwned + Serialize + PartialEq + core::fmt::Debug,
    F: Fn(&T),
{
    let Ok(v) = serde_json::from_str::<T>(text) else {
        return;
    };
    valid(&v);
    let json = serde_json::to_string(&v).expect("an accepted value writes");
    let back: T =
        serde_json::from_str(&json).unwrap_or_else(|e| panic!("{json} does not read back: {e}"));
    assert_eq!(back, v, "the round trip changed the value");
}

fn curve<C: ParamCurve>(c: &C) {
    let d = c.domain();
    for i in 0..=4 {
        finite(
            "curve read from JSON",
            &[c.eval(d.global(f64::from(i) / 4.0))],
        );
    }
}

fn surface<S: ParamSurface>(s: &S) {
    let (du, dv) = s.domain();
    for i in 0..=2 {
        for j in 0..=2 {
            let p = s.eval(du.global(f64::from(i) / 2.0), dv.global(f64::from(j) / 2.0));
            finite("surface read from JSON", &[p]);
        }
    }
}

/// Runs one input: the first byte picks the type, the rest is the JSON text.
pub fn run(data: &[u8]) {
    let Some((&tag, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = core::str::from_utf8(rest) else {
        return;
    };
    match tag % 26 {
        0 => check::<BezierCurve<DVec2>, _>(text, curve),
        1 => check::<BezierCurve<DVec3>, _>(text, curve),
        2 => check::<BezierCurve<f64>, _>(text, curve),
        3 => check::<BSplineCurve<DVec2>, _>(text, curve),
        4 => check::<KnotVector, _>(text, |t| {
            assert!(t.knots().windows(2).all(|w| w[0] <= w[1]));
            assert!(t.domain().len() > 0.0);
        }),
        5 => check::<RationalBezierCurve<DVec2>, _>(text, curve),
        6 => check::<NurbsCurve<DVec2>, _>(text, curve),
        7 => check::<BezierSpline<DVec2>, _>(text, curve),
        8 => check::<RationalBezierSpline<DVec2>, _>(text, curve),
        9 => check::<Matrix, _>(text, |m| {
            let x = vec![1.0; m.cols()];
            if m.rows().saturating_mul(m.cols()) < 1 << 20 {
                let _ = m.apply(&x);
                let _ = m.transpose();
            }
        }),
        10 => check::<ImplicitConic, _>(text, |g| {
            let _ = g.classify();
        }),
        11 => check::<Interval, _>(text, |i| {
            assert!(i.start() < i.end() && i.len().is_finite())
        }),
        12 => check::<MonomialCurve<DVec2>, _>(text, |c| finite("monomial", &[c.eval(0.5)])),
        13 => check::<LagrangeCurve<DVec2>, _>(text, |c| finite("Lagrange", &[c.eval(0.5)])),
        14 => check::<LagrangeBasis, _>(text, |b| {
            let mut out = vec![0.0; b.nodes().len()];
            if let Ok(()) = b.eval_all(0.5, &mut out) {
                assert!(out.iter().all(|v| v.is_finite()));
            }
        }),
        15 => check::<BasisElement, _>(text, |e| {
            let s = e.support();
            assert!(e.eval(s.global(0.5)).is_finite());
        }),
        16 => check::<FunctionBezier, _>(text, |f| {
            assert!(f.eval(f.domain().global(0.5)).is_finite())
        }),
        17 => check::<BezierPatch<DVec3>, _>(text, surface),
        18 => check::<BSplineSurface<DVec3>, _>(text, surface),
        19 => check::<NurbsSurface<DVec3>, _>(text, surface),
        20 => check::<Ray, _>(text, |r| {
            assert!(r.origin().is_finite() && r.direction().length_squared() > 0.0);
        }),
        21 => check::<Camera, _>(text, |c| {
            let ray = c.ray(c.width as f64 / 2.0, c.height as f64 / 2.0);
            assert!(ray.is_ok(), "{ray:?}");
        }),
        22 => check::<Material, _>(text, |_| {}),
        23 => check::<Light, _>(text, |_| {}),
        24 => check::<RenderOptions, _>(text, |_| {}),
        _ => {
            check::<Creases, _>(text, |_| {});
            check::<Scheme, _>(text, |_| {});
        }
    }
}
