//! Bad input to the B-spline kernel: typed errors, never panics or NaN.

use casteljau::curve::bspline::{
    CubicEnds, Parametrization, check_schoenberg_whitney, fit_least_squares, fit_to_tolerance,
    interpolate, interpolate_cubic, knots_by_averaging, lane_riesenfeld, parametrize,
};
use casteljau::glam::DVec2;
use casteljau::{BSplineCurve, Error, Interval, KnotVector};
use casteljau_tests::v2;
use proptest::prelude::*;

fn cubic() -> BSplineCurve<f64> {
    BSplineCurve::new(
        KnotVector::clamped(6, 3, 0.0, 3.0).unwrap(),
        vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0],
    )
    .unwrap()
}

#[test]
fn bad_knot_vectors() {
    assert!(matches!(
        KnotVector::new(vec![0.0, 1.0, 0.5, 2.0], 1),
        Err(Error::Knots(casteljau::KnotError::Decreasing { index: 2 }))
    ));
    assert!(matches!(
        KnotVector::new(vec![0.0, f64::NAN, 1.0, 2.0], 1),
        Err(Error::NonFinite { index: Some(1), .. })
    ));
    assert!(matches!(
        KnotVector::new(vec![0.0, 1.0, f64::INFINITY, 2.0], 1),
        Err(Error::NonFinite { .. })
    ));
    // interior multiplicity above the degree, end multiplicity above degree + 1
    assert!(matches!(
        KnotVector::new(vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0], 2),
        Err(Error::Knots(casteljau::KnotError::MultiplicityTooHigh {
            index: 3,
            multiplicity: 3,
            max: 2
        }))
    ));
    assert!(matches!(
        KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0], 2),
        Err(Error::Knots(casteljau::KnotError::MultiplicityTooHigh {
            index: 0,
            multiplicity: 4,
            max: 3
        }))
    ));
    // too few knots for the degree: fewer control points than n + 1
    assert!(matches!(
        KnotVector::new(vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0], 3),
        Err(Error::TooShort { needed: 8, .. })
    ));
    // an empty domain t_n = t_m
    assert!(matches!(
        KnotVector::new(vec![0.0, 1.0, 2.0, 2.0, 3.0, 4.0], 2),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        KnotVector::uniform(3, 3, 0.0, 1.0),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        KnotVector::clamped(5, 2, 1.0, 1.0),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        KnotVector::clamped_with_interior(&[0.5, 1.5], 2, 0.0, 1.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        KnotVector::from_bezier_breaks(&[0.0, 0.0], 3),
        Err(Error::NotIncreasing { .. })
    ));
    assert!(matches!(
        KnotVector::from_bezier_breaks(&[0.0, 1.0], 0),
        Err(Error::InvalidDegree { .. })
    ));
    let t = KnotVector::clamped(4, 3, 0.0, 1.0).unwrap();
    assert!(matches!(t.support(4), Err(Error::IndexOutOfRange { .. })));
    assert!(serde_json::from_str::<KnotVector>(r#"{"degree":1,"knots":[0,2,1,3]}"#).is_err());
}

#[test]
fn knots_that_f64_cannot_tell_apart_and_points_that_overflow() {
    // distinct, but closer than the range times the machine epsilon
    assert_eq!(
        KnotVector::new(vec![0.0, 0.0, 1e-320, 1.0, 1.0], 1).unwrap_err(),
        Error::Knots(casteljau::KnotError::TooClose { index: 2 })
    );
    let near = 1.0 + 2.0 * f64::EPSILON; // a gap of 2ε in a range of 4
    assert!(matches!(
        KnotVector::new(vec![0.0, 0.0, 1.0, near, 4.0, 4.0], 1),
        Err(Error::Knots(casteljau::KnotError::TooClose { index: 3 }))
    ));
    // just apart enough is fine, and so are multiple knots
    assert!(KnotVector::new(vec![0.0, 0.0, 1.0, 1.0 + 8.0 * f64::EPSILON, 2.0, 2.0], 1).is_ok());
    assert!(KnotVector::new(vec![0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0], 2).is_ok());
    // a knot range that overflows
    assert!(matches!(
        KnotVector::new(vec![-1e308, -1e308, 1e308, 1e308], 1),
        Err(Error::NumericOverflow { .. })
    ));
    // de Boor points near the end of the range (they were refused while
    // the kept Bézier pieces could overflow): finite everywhere inside,
    // one by one and in batches
    let t = KnotVector::clamped(4, 3, 0.0, 1.0).unwrap();
    let us: Vec<f64> = (0..=20).map(|k| f64::from(k) / 20.0).collect();
    let c = BSplineCurve::new(t, vec![0.0, 1.5e308, -1.5e308, 0.0]).unwrap();
    let mut out = vec![0.0; us.len()];
    c.eval_many(&us, &mut out).unwrap();
    assert!(
        us.iter()
            .zip(&out)
            .all(|(&u, v)| c.eval(u).is_finite() && v.is_finite())
    );
    // and a NURBS weight that takes its homogeneous points there
    let circle = casteljau::NurbsCurve::circle(DVec2::new(-3.5, -4.0), 2.0).unwrap();
    let mut w = circle.weights().to_vec();
    w[3] = 1.9e307;
    let c =
        casteljau::NurbsCurve::new(circle.knots().clone(), circle.points().to_vec(), w).unwrap();
    let mut out = vec![DVec2::ZERO; us.len()];
    c.eval_many(&us, &mut out).unwrap();
    assert!(out.iter().all(|p| p.is_finite()), "{out:?}");
    // a homogeneous point that does overflow
    let mut w = circle.weights().to_vec();
    w[3] = 1.7e308;
    assert!(matches!(
        casteljau::NurbsCurve::new(circle.knots().clone(), circle.points().to_vec(), w),
        Err(Error::NumericOverflow { .. })
    ));
}

#[test]
fn bad_curves_and_parameters() {
    let t = KnotVector::clamped(4, 3, 0.0, 1.0).unwrap();
    assert!(matches!(
        BSplineCurve::new(t.clone(), vec![0.0; 3]),
        Err(Error::LengthMismatch {
            expected: 4,
            got: 3,
            ..
        })
    ));
    assert!(matches!(
        BSplineCurve::new(t.clone(), vec![0.0, f64::NAN, 0.0, 0.0]),
        Err(Error::NonFinite { index: Some(1), .. })
    ));
    assert!(matches!(
        BSplineCurve::clamped_uniform(vec![0.0, 1.0], 2),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        BSplineCurve::<f64>::periodic(vec![0.0, 1.0], 2),
        Err(Error::TooShort { .. })
    ));
    let c = cubic();
    // outside the domain: eval_checked refuses, eval_clamped clamps, eval extrapolates
    for u in [-0.1, 3.1, f64::NAN] {
        assert!(matches!(
            c.eval_checked(u),
            Err(Error::ParameterOutOfRange { .. })
        ));
        assert!(matches!(
            c.de_boor(u),
            Err(Error::ParameterOutOfRange { .. })
        ));
        assert!(matches!(
            c.eval_basis(u),
            Err(Error::ParameterOutOfRange { .. })
        ));
        assert!(matches!(
            c.knots().span(u),
            Err(Error::ParameterOutOfRange { .. })
        ));
        assert!(c.eval_clamped(u).is_finite());
    }
    assert_eq!(c.eval_clamped(5.0), c.eval(3.0));
    let mut out = [0.0; 2];
    assert!(matches!(
        c.eval_many(&[0.0, f64::NAN], &mut out),
        Err(Error::NonFinite { index: Some(1), .. })
    ));
    assert!(matches!(
        c.eval_many(&[0.0], &mut out),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        c.derivs_checked(0.5, &mut []),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        c.blossom(0.5, &[0.0, 1.0]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        c.blossom(0.5, &[0.0, 1.0, f64::NAN]),
        Err(Error::NonFinite { .. })
    ));
    let mut b = [0.0; 3];
    assert!(matches!(
        c.knots().basis(0.5, &mut b),
        Err(Error::LengthMismatch { .. })
    ));
    let mut m = c.clone();
    assert!(matches!(
        m.set_point(6, 0.0),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        m.set_point(1, f64::INFINITY),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(m, c, "refused edits leave the curve as it was");
    // a C0 join: the derivative curve does not exist as a B-spline of degree n − 1
    let c0 = BSplineCurve::new(
        KnotVector::new(
            vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0, 2.0],
            3,
        )
        .unwrap(),
        vec![0.0, 1.0, 2.0, 3.0, 2.0, 1.0, 0.0],
    )
    .unwrap();
    assert!(matches!(
        c0.derivative_curve(),
        Err(Error::Knots(
            casteljau::KnotError::MultiplicityTooHigh { .. }
        ))
    ));
    assert!(c0.deriv(1.0, 1).is_finite());
}

#[test]
fn bad_insertions_and_removals() {
    let c = cubic();
    assert!(matches!(
        c.insert_knot(f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        c.insert_knot(3.5),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        c.insert_knot_times(1.0, 3),
        Err(Error::Knots(
            casteljau::KnotError::MultiplicityTooHigh { .. }
        ))
    ));
    assert!(matches!(
        c.insert_knot(0.0),
        Err(Error::Knots(
            casteljau::KnotError::MultiplicityTooHigh { .. }
        ))
    ));
    assert!(matches!(
        c.refine(&[0.5, 0.2]),
        Err(Error::Knots(casteljau::KnotError::Decreasing { .. }))
    ));
    assert!(matches!(
        c.refine(&[0.5, 9.0]),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        c.refine(&[1.0, 1.0, 1.0]),
        Err(Error::Knots(
            casteljau::KnotError::MultiplicityTooHigh { .. }
        ))
    ));
    assert!(matches!(
        c.refine(&[f64::NAN]),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(c.refine(&[]).unwrap(), c);
    assert!(matches!(
        c.remove_knot(0.5, 1.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        c.remove_knot(0.0, 1.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        c.remove_knot(1.0, -1.0),
        Err(Error::InvalidTolerance { .. })
    ));
    assert!(matches!(
        c.remove_knot(1.0, f64::NAN),
        Err(Error::InvalidTolerance { .. })
    ));
    // removing a knot the curve needs: the bound exceeds the tolerance
    assert!(matches!(
        c.remove_knot(1.0, 1e-9),
        Err(Error::ToleranceNotMet { .. })
    ));
    let r = c.remove_knot(1.0, 1e9).unwrap();
    assert!(r.error > 0.0 && r.error.is_finite());
    assert!(matches!(
        lane_riesenfeld(&[0.0, 1.0], 2),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        lane_riesenfeld(&[0.0, 1.0], 0),
        Err(Error::InvalidDegree { .. })
    ));
}

#[test]
fn bad_bezier_conversions() {
    use casteljau::{BezierCurve, BezierSpline};
    let a = BezierCurve::with_interval(
        vec![v2(0.0, 0.0), v2(1.0, 0.0)],
        Interval::new(0.0, 1.0).unwrap(),
    )
    .unwrap();
    let b = BezierCurve::with_interval(
        vec![v2(2.0, 0.0), v2(3.0, 0.0)],
        Interval::new(1.0, 2.0).unwrap(),
    )
    .unwrap();
    let s = BezierSpline::new(vec![a, b]).unwrap();
    assert!(matches!(
        BSplineCurve::from_bezier_spline(&s),
        Err(Error::DoesNotChain {
            what: "segment points",
            index: 1
        })
    ));
    let p = BezierSpline::new(vec![BezierCurve::new(vec![v2(0.0, 0.0)]).unwrap()]).unwrap();
    assert!(matches!(
        BSplineCurve::from_bezier_spline(&p),
        Err(Error::InvalidDegree { .. })
    ));
    let d0 = BSplineCurve::new(
        KnotVector::new(vec![0.0, 1.0, 2.0], 0).unwrap(),
        vec![1.0, 2.0],
    )
    .unwrap();
    assert!(matches!(
        d0.to_bezier_spline(),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        d0.to_bezier_spline_by_blossoms(),
        Err(Error::InvalidDegree { .. })
    ));
}

#[test]
fn bad_parametrizations() {
    let c = [v2(0.0, 0.0), v2(1.0, 1.0), v2(1.0, 1.0), v2(2.0, 0.0)];
    assert!(matches!(
        parametrize(&c, Parametrization::Chordal, Interval::UNIT),
        Err(Error::Coincident {
            what: "data points",
            index: 2
        })
    ));
    assert!(matches!(
        parametrize(&c, Parametrization::Centripetal, Interval::UNIT),
        Err(Error::Coincident {
            what: "data points",
            index: 2
        })
    ));
    assert!(parametrize(&c, Parametrization::Uniform, Interval::UNIT).is_ok());
    assert!(matches!(
        parametrize(&c, Parametrization::Exponent(-1.0), Interval::UNIT),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        parametrize(&c, Parametrization::Exponent(f64::NAN), Interval::UNIT),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        parametrize(&c[..1], Parametrization::Chordal, Interval::UNIT),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        parametrize(
            &[v2(0.0, f64::NAN), v2(1.0, 1.0)],
            Parametrization::Chordal,
            Interval::UNIT
        ),
        Err(Error::NonFinite { .. })
    ));
    let far = [v2(0.0, 0.0), v2(f64::MAX, 0.0), v2(-f64::MAX, 0.0)];
    assert!(matches!(
        parametrize(&far, Parametrization::Chordal, Interval::UNIT),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(matches!(
        knots_by_averaging(&[0.0, 1.0, 1.0, 2.0], 2),
        Err(Error::NotIncreasing { .. })
    ));
    assert!(matches!(
        knots_by_averaging(&[0.0, 1.0], 2),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        knots_by_averaging(&[0.0, 1.0, 2.0], 0),
        Err(Error::InvalidDegree { .. })
    ));
}

#[test]
fn schoenberg_whitney_and_singular_systems() {
    let t = KnotVector::clamped(5, 3, 0.0, 1.0).unwrap(); // interior knot 0.5
    // every parameter in the second half: N_0 (support [0, 0.5]) vanishes at x_0
    let x = [0.6, 0.7, 0.8, 0.9, 1.0];
    assert!(matches!(
        check_schoenberg_whitney(&t, &x),
        Err(Error::SchoenbergWhitney { index: 0 })
    ));
    assert!(matches!(
        interpolate(&[0.0, 1.0, 2.0, 3.0, 4.0], &x, 3, Some(t.clone())),
        Err(Error::SchoenbergWhitney { index: 0 })
    ));
    assert!(matches!(
        check_schoenberg_whitney(&t, &x[..4]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        interpolate(&[0.0, 1.0], &[0.0, 1.0, 2.0], 1, None),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        interpolate(&[0.0, 1.0, 2.0], &[0.0, 1.0, 1.0], 1, None),
        Err(Error::NotIncreasing { .. })
    ));
    assert!(matches!(
        interpolate(&[0.0, 1.0, 2.0], &[0.0, 1.0, 2.0], 2, Some(t.clone())),
        Err(Error::LengthMismatch { .. })
    ));
    // least squares with no data in the support of some basis functions
    let y: Vec<f64> = (0..20).map(|i| i as f64).collect();
    let xs: Vec<f64> = (0..20).map(|i| i as f64 / 40.0).collect(); // all in [0, 0.5)
    assert!(matches!(
        fit_least_squares(&y, &xs, None, t.clone()),
        Err(Error::Singular { .. })
    ));
    assert!(matches!(
        fit_least_squares(&y, &xs, Some(&[1.0; 19]), t.clone()),
        Err(Error::LengthMismatch { .. })
    ));
    let mut w = [1.0; 20];
    w[3] = -1.0;
    assert!(matches!(
        fit_least_squares(&y, &xs, Some(&w), t.clone()),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        fit_least_squares(&y, &[2.0; 20], None, t),
        Err(Error::ParameterOutOfRange { .. })
    ));
    // fitting to a tolerance below the noise: refused once the spans run out of data
    // (pairs of samples at one parameter with different values cannot be fitted exactly)
    let noisy: Vec<f64> = (0..12)
        .map(|i| if i % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let xn: Vec<f64> = (0..12).map(|i| (i / 2) as f64).collect();
    assert!(matches!(
        fit_to_tolerance(&noisy, &xn, 3, 1e-12),
        Err(Error::ToleranceNotMet { .. })
    ));
    assert!(matches!(
        fit_to_tolerance(&noisy, &xn, 3, -1.0),
        Err(Error::InvalidTolerance { .. })
    ));
    assert!(matches!(
        fit_to_tolerance(&noisy, &[1.0; 12], 3, 1.0),
        Err(Error::InvalidInterval { .. })
    ));
    let mut back = xn.clone();
    back.reverse();
    assert!(matches!(
        fit_to_tolerance(&noisy, &back, 3, 1.0),
        Err(Error::Knots(casteljau::KnotError::Decreasing { .. }))
    ));
}

#[test]
fn bad_cubic_end_conditions() {
    let x = [0.0, 1.0, 2.0];
    let c = [v2(0.0, 0.0), v2(1.0, 1.0), v2(2.0, 0.0)];
    assert!(matches!(
        interpolate_cubic(&c, &x, CubicEnds::NotAKnot),
        Err(Error::TooShort { needed: 4, .. })
    ));
    assert!(matches!(
        interpolate_cubic(&c[..1], &x[..1], CubicEnds::Natural),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        interpolate_cubic(&c, &x, CubicEnds::Periodic),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        interpolate_cubic(&c, &x, CubicEnds::Tangents(v2(f64::NAN, 0.0), DVec2::ZERO)),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        interpolate_cubic(&c, &[0.0, 2.0, 1.0], CubicEnds::Natural),
        Err(Error::NotIncreasing { .. })
    ));
    assert!(matches!(
        interpolate_cubic(&c, &[0.0, 1.0], CubicEnds::Natural),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        interpolate_cubic(&[] as &[DVec2], &[], CubicEnds::Natural),
        Err(Error::TooShort { got: 0, .. })
    ));
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![6 => -100.0..100.0f64, 1 => prop::num::f64::ANY, 1 => Just(f64::NAN), 1 => Just(f64::INFINITY), 1 => Just(0.0)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Arbitrary floats as knots, points and parameters never panic, and what
    /// succeeds is finite.
    #[test]
    fn no_panics_and_no_silent_nan(
        knots in prop::collection::vec(any_f64(), 0..14),
        pts in prop::collection::vec(any_f64(), 0..10),
        n in 0usize..5,
        u in any_f64(),
        v in any_f64(),
    ) {
        let mut k = knots.clone();
        k.sort_by(f64::total_cmp);
        for kv in [KnotVector::new(knots.clone(), n), KnotVector::new(k, n)].into_iter().flatten() {
            let _ = kv.span(u);
            let _ = kv.greville();
            let _ = kv.basis_function(0, n, u);
            let _ = kv.design_matrix(&[u, v]);
            if let Ok(c) = BSplineCurve::new(kv.clone(), pts.iter().take(kv.control_count()).copied().collect()) {
                if let Ok(p) = c.eval_checked(u) { prop_assert!(p.is_finite()); }
                let _ = c.eval(u);
                let _ = c.eval_clamped(u);
                if let Ok(r) = c.insert_knot(u) { prop_assert!(r.points().iter().all(|p| p.is_finite())); }
                if let Ok(r) = c.refine(&[u]) { prop_assert!(r.points().iter().all(|p| p.is_finite())); }
                if let Ok(r) = c.remove_knot(u, 1.0) { prop_assert!(r.error.is_finite()); }
                if let Ok(e) = c.elevate() { prop_assert!(e.points().iter().all(|p| p.is_finite())); }
                if let Ok(s) = c.subdivide_uniform() { prop_assert!(s.points().iter().all(|p| p.is_finite())); }
                let _ = c.to_bezier_spline();
                let _ = c.derivative_curve();
                let _ = c.deriv(u, n);
                let mut out = vec![0.0; 2];
                let _ = c.eval_many(&[u, v], &mut out);
            }
        }
        let xs: Vec<f64> = (0..pts.len()).map(|i| i as f64 * u.abs().max(1e-6)).collect();
        if let Ok(s) = interpolate(&pts, &xs, n.max(1), None) { prop_assert!(s.points().iter().all(|p| p.is_finite())); }
        for e in [CubicEnds::Natural, CubicEnds::NotAKnot, CubicEnds::Bessel, CubicEnds::Periodic, CubicEnds::Tangents(u, v)] {
            if let Ok(s) = interpolate_cubic(&pts, &xs, e) { prop_assert!(s.points().iter().all(|p| p.is_finite())); }
        }
    }
}
