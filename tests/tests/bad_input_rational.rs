//! Bad input to rational curves, conics and NURBS: typed errors.

use casteljau::curve::conic::{
    ImplicitConic, arc_spline, circle, circular_arc, ellipse, hyperbola_branch,
};
use casteljau::curve::nurbs::NurbsCurve;
use casteljau::curve::rational::ConicType;
use casteljau::curve::rational_spline::{RationalBezierSpline, rational_c1_join_point};
use casteljau::glam::DVec2;
use casteljau::{Error, Interval, KnotVector, RationalBezierCurve};
use casteljau_tests::v2;

fn pts() -> Vec<DVec2> {
    vec![v2(0.0, 0.0), v2(1.0, 1.0), v2(2.0, 0.0)]
}

#[test]
fn weights_that_make_the_denominator_vanish() {
    // 1·(1−u)² − 3·2u(1−u) + 1·u² has two roots in (0, 1)
    assert!(matches!(
        RationalBezierCurve::new(pts(), vec![1.0, -3.0, 1.0]),
        Err(Error::VanishingDenominator { .. })
    ));
    assert!(matches!(
        RationalBezierCurve::new(pts(), vec![0.0, 0.0, 0.0]),
        Err(Error::VanishingDenominator { .. })
    ));
    assert!(matches!(
        RationalBezierCurve::new(pts(), vec![1.0, 0.0, -1.0]),
        Err(Error::VanishingDenominator { .. })
    ));
    // mixed signs whose sum never vanishes are accepted
    assert!(RationalBezierCurve::new(pts(), vec![1.0, -0.2, 1.0]).is_ok());
    assert!(matches!(
        RationalBezierCurve::new(pts(), vec![1.0, f64::NAN, 1.0]),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        RationalBezierCurve::new(pts(), vec![1.0, 1.0]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        RationalBezierCurve::<DVec2>::new(vec![], vec![]),
        Err(Error::TooShort { got: 0, .. })
    ));
    let k = KnotVector::clamped(3, 2, 0.0, 1.0).unwrap();
    assert!(matches!(
        NurbsCurve::new(k.clone(), pts(), vec![1.0, -3.0, 1.0]),
        Err(Error::VanishingDenominator { .. })
    ));
    assert!(matches!(
        NurbsCurve::new(k.clone(), pts(), vec![1.0, f64::INFINITY, 1.0]),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        NurbsCurve::new(k, pts(), vec![1.0, 1.0]),
        Err(Error::LengthMismatch { .. })
    ));
    // outside the interval the denominator may vanish: eval_checked says so
    let c = RationalBezierCurve::new(pts(), vec![1.0, 3.0, 1.0]).unwrap();
    // w(u) = 1 + 4u − 4u² vanishes at u = (1 + √2)/2, beyond the interval
    assert!(c.eval_checked(1.0).is_ok());
    assert!(matches!(
        c.eval_checked(f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        c.restrict(0.0, 5.0),
        Err(Error::VanishingDenominator { .. })
    ));
    assert!(matches!(
        c.scale_weights(0.0),
        Err(Error::Degenerate { .. })
    ));
    // End weights of opposite signs: the denominator has a zero in between,
    // so the curve is refused before a standard form could be asked for.
    let opposite = RationalBezierCurve::new(pts(), vec![1.0, 5.0, -0.5]);
    assert!(matches!(opposite, Err(Error::VanishingDenominator { .. })));
    let mut out = [DVec2::ZERO; 1];
    assert!(matches!(
        c.derivs_checked(0.5, &mut []),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        c.eval_many(&[0.5, 0.6], &mut out),
        Err(Error::LengthMismatch { .. })
    ));
}

#[test]
fn arcs_of_half_a_circle_or_more_in_one_segment() {
    let pi = std::f64::consts::PI;
    for sweep in [pi, -pi, 4.0, 0.0, f64::NAN] {
        assert!(circular_arc(DVec2::ZERO, 1.0, 0.0, sweep).is_err());
    }
    assert!(matches!(
        circular_arc(DVec2::ZERO, -1.0, 0.0, 1.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        circular_arc(v2(f64::NAN, 0.0), 1.0, 0.0, 1.0),
        Err(Error::NonFinite { .. })
    ));
    // several segments handle it
    assert_eq!(arc_spline(DVec2::ZERO, 1.0, 0.0, pi).unwrap().len(), 2);
    assert!(matches!(
        arc_spline(DVec2::ZERO, 1.0, 0.0, 7.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        circle(DVec2::ZERO, 1.0, 2),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        ellipse(DVec2::ZERO, 0.0, 1.0, 0.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        hyperbola_branch(1.0, 1.0, -1.0, 0.5),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        hyperbola_branch(1.0, 1.0, 0.5, 0.2),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        NurbsCurve::circle(DVec2::ZERO, 0.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(NurbsCurve::arc(DVec2::ZERO, 1.0, 0.0, 0.0).is_err());
}

#[test]
fn degenerate_conic_data() {
    assert!(matches!(
        ImplicitConic::new(0.0, 0.0, 0.0, 1.0, 1.0, 0.0),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        ImplicitConic::new(1.0, f64::NAN, 0.0, 0.0, 0.0, 0.0),
        Err(Error::NonFinite { .. })
    ));
    // x² − y² = 0: a pair of lines
    let lines = ImplicitConic::new(1.0, 0.0, -1.0, 0.0, 0.0, 0.0).unwrap();
    assert!(matches!(lines.classify(), Err(Error::Degenerate { .. })));
    let g = ImplicitConic::new(1.0, 0.0, 1.0, 0.0, 0.0, -1.0).unwrap();
    // an end point off the conic; parallel end tangents (half a circle)
    assert!(matches!(
        g.segment(v2(1.0, 0.0), v2(0.0, 2.0)),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        g.segment(v2(1.0, 0.0), v2(-1.0, 0.0)),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        g.segment(v2(f64::NAN, 0.0), v2(0.0, 1.0)),
        Err(Error::NonFinite { .. })
    ));
    // collinear control points or improper weights have no conic type
    let flat = RationalBezierCurve::new(
        vec![v2(0.0, 0.0), v2(1.0, 0.0), v2(2.0, 0.0)],
        vec![1.0, 2.0, 1.0],
    )
    .unwrap();
    assert!(matches!(flat.conic_type(), Err(Error::Degenerate { .. })));
    let cubic = RationalBezierCurve::new(vec![v2(0.0, 0.0); 4], vec![1.0; 4]).unwrap();
    assert!(matches!(
        cubic.conic_type(),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        ConicType::of_weights(1.0, 0.0, 1.0),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        ConicType::of_weights(1.0, 1.0, -1.0),
        Err(Error::Degenerate { .. })
    ));
}

#[test]
fn bad_rational_splines() {
    let a =
        RationalBezierCurve::with_interval(pts(), vec![1.0; 3], Interval::new(0.0, 1.0).unwrap())
            .unwrap();
    let b =
        RationalBezierCurve::with_interval(pts(), vec![1.0; 3], Interval::new(2.0, 3.0).unwrap())
            .unwrap();
    assert!(matches!(
        RationalBezierSpline::new(vec![a.clone(), b]),
        Err(Error::DoesNotChain {
            what: "segment intervals",
            index: 1
        })
    ));
    assert!(matches!(
        RationalBezierSpline::<DVec2>::new(vec![]),
        Err(Error::TooShort { got: 0, .. })
    ));
    let s = RationalBezierSpline::new(vec![a]).unwrap();
    assert!(matches!(
        s.is_c1(0, 1e-9),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        rational_c1_join_point(v2(0.0, 0.0), v2(1.0, 0.0), 1.0, -1.0),
        Err(Error::VanishingDenominator { .. })
    ));
}

#[test]
fn nurbs_batch_reports_a_vanishing_denominator_outside_the_domain() {
    // w(u) = 1 + 2u: zero at u = -1/2, where the curve extrapolates
    let c = NurbsCurve::new(
        KnotVector::clamped(2, 1, 0.0, 1.0).unwrap(),
        vec![DVec2::ZERO, DVec2::X],
        vec![1.0, 3.0],
    )
    .unwrap();
    let mut out = [DVec2::ZERO; 3];
    assert!(matches!(
        c.eval_many(&[0.25, -0.5, 0.75], &mut out),
        Err(Error::VanishingDenominator { at }) if at == -0.5
    ));
    // and beside it the batch extrapolates like single evaluation
    c.eval_many(&[0.25, -0.4, 1.5], &mut out).unwrap();
    for (p, u) in out.iter().zip([0.25, -0.4, 1.5]) {
        assert_eq!(*p, c.eval(u));
    }
}
