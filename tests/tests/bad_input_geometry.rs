//! Bad input to the differential-geometry functions: typed errors.

use casteljau::curve::arclen::{arc_length, param_at_length, sample_by_arc_length};
use casteljau::curve::frame::{
    curvature_comb, g2_a_frame, geometric_continuity, planar_frame, rotation_minimizing_frames,
    space_frame,
};
use casteljau::glam::{DVec2, DVec3};
use casteljau::prelude::*;
use casteljau::{BSplineCurve, BezierCurve, BezierSpline, Error};
use casteljau_tests::{v2, v3};
use proptest::prelude::*;

fn cubic() -> BezierCurve<DVec2> {
    BezierCurve::new(vec![v2(0.0, 0.0), v2(1.0, 2.0), v2(3.0, 2.0), v2(4.0, 0.0)]).unwrap()
}

#[test]
fn arc_length_inputs() {
    let c = cubic();
    for tol in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            arc_length(&c, 0.0, 1.0, tol),
            Err(Error::InvalidTolerance { .. })
        ));
    }
    assert!(matches!(
        arc_length(&c, f64::NAN, 1.0, 1e-9),
        Err(Error::NonFinite { .. })
    ));
    // a tolerance below f64 resolution is met as well as rounding allows
    let fine = arc_length(&c, 0.0, 1.0, 1e-300).unwrap();
    assert!((fine - arc_length(&c, 0.0, 1.0, 1e-12).unwrap()).abs() < 1e-12);
    assert_eq!(arc_length(&c, 0.5, 0.5, 1e-9).unwrap(), 0.0);
    assert!(arc_length(&c, 1.0, 0.0, 1e-9).unwrap() < 0.0);
    assert!(matches!(
        param_at_length(&c, 0.0, 1.0, 1e9, 1e-9),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        param_at_length(&c, 0.0, 1.0, f64::NAN, 1e-9),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        sample_by_arc_length(&c, 0.0, 1.0, 1, 1e-9),
        Err(Error::TooShort { .. })
    ));
    let huge = BezierCurve::new(vec![v2(0.0, 0.0), v2(f64::MAX, 0.0), v2(-f64::MAX, 0.0)]).unwrap();
    assert!(matches!(
        arc_length(&huge, 0.0, 1.0, 1.0),
        Err(Error::NumericOverflow { .. })
    ));
}

#[test]
fn frames_where_they_do_not_exist() {
    let c = cubic();
    assert!(matches!(
        planar_frame(&c, f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    let stop = BezierCurve::new(vec![v2(0.0, 0.0), v2(0.0, 0.0), v2(1.0, 1.0)]).unwrap();
    assert!(matches!(
        planar_frame(&stop, 0.0),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        curvature_comb(&c, 1, 1.0),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        curvature_comb(&c, 5, f64::INFINITY),
        Err(Error::NonFinite { .. })
    ));
    // torsion where κ = 0: the Frenet frame is refused
    let line = BSplineCurve::clamped_uniform(
        vec![
            v3(0.0, 0.0, 0.0),
            v3(1.0, 0.0, 0.0),
            v3(2.0, 0.0, 0.0),
            v3(3.0, 0.0, 0.0),
        ],
        2,
    )
    .unwrap();
    assert!(matches!(
        space_frame(&line, 0.5),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        rotation_minimizing_frames(&line, &[], DVec3::Y),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        rotation_minimizing_frames(&line, &[0.2], DVec3::X),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        rotation_minimizing_frames(&line, &[f64::NAN], DVec3::Y),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn continuity_inputs() {
    let f = [v2(0.0, 0.0), v2(1.0, 0.0), v2(0.0, 1.0)];
    assert!(matches!(
        geometric_continuity(&f, &f, 0.0),
        Err(Error::InvalidTolerance { .. })
    ));
    assert!(matches!(
        geometric_continuity(&[v2(0.0, 0.0), DVec2::ZERO, DVec2::ZERO], &f, 1e-9),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        geometric_continuity(&[v2(f64::NAN, 0.0), f[1], f[2]], &f, 1e-9),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(
        geometric_continuity(&f, &[v2(1.0, 0.0), f[1], f[2]], 1e-9).unwrap(),
        None
    );
    // opposite tangents: G0 only
    let back = [f[0], v2(-1.0, 0.0), f[2]];
    assert_eq!(
        geometric_continuity(&f, &back, 1e-9)
            .unwrap()
            .unwrap()
            .order,
        0
    );
    assert!(matches!(
        g2_a_frame(1, 1.0, 0.0, 1.0, 1.0),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        g2_a_frame(3, 0.0, 0.0, 1.0, 1.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        g2_a_frame(3, 1.0, f64::NAN, 1.0, 1.0),
        Err(Error::NonFinite { .. })
    ));
    let mut s = BezierSpline::from_joined_points(
        &[v2(0.0, 0.0), v2(1.0, 0.0), v2(2.0, 1.0)],
        1,
        &[0.0, 1.0, 2.0],
    )
    .unwrap();
    assert!(matches!(
        s.make_g2(0, 1.0, 0.0),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        s.make_g2(0, -1.0, 0.0),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        s.make_g2(5, 1.0, 0.0),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        s.geometric_continuity(1, 1e-9),
        Err(Error::IndexOutOfRange { .. })
    ));
}

#[test]
fn reparametrization_and_nearest_inputs() {
    let c = cubic();
    assert!(matches!(
        c.is_equivalent_to(&c, 0.0),
        Err(Error::InvalidTolerance { .. })
    ));
    assert!(matches!(
        c.singular_params(-1.0),
        Err(Error::InvalidTolerance { .. })
    ));
    assert!(matches!(
        BezierCurve::new(vec![v2(1.0, 1.0)])
            .unwrap()
            .singular_params(1e-9),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        c.nearest(v2(f64::NAN, 0.0), 1e-9),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        c.nearest(v2(0.0, 0.0), 0.0),
        Err(Error::InvalidTolerance { .. })
    ));
    // a degenerate polygon: every point the same
    let dot = BezierCurve::new(vec![v2(2.0, 2.0); 4]).unwrap();
    let n = dot.nearest(v2(0.0, 0.0), 1e-12).unwrap();
    assert_eq!(n.point, v2(2.0, 2.0));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    /// The nearest point is at least as near as every sample, and the
    /// arc length is additive and above the chord.
    #[test]
    fn nearest_points_and_arc_lengths(
        pts in prop::collection::vec((-5.0..5.0f64, -5.0..5.0f64), 2..7),
        q in (-8.0..8.0f64, -8.0..8.0f64),
        m in 0.1..0.9f64,
    ) {
        let c = BezierCurve::new(pts.into_iter().map(|(x, y)| v2(x, y)).collect()).unwrap();
        let q = v2(q.0, q.1);
        let n = c.nearest(q, 1e-12).unwrap();
        for k in 0..=400 {
            let d = (c.eval(k as f64 / 400.0) - q).length();
            prop_assert!(n.distance <= d + 1e-9);
        }
        let whole = arc_length(&c, 0.0, 1.0, 1e-10).unwrap();
        let parts = arc_length(&c, 0.0, m, 1e-11).unwrap() + arc_length(&c, m, 1.0, 1e-11).unwrap();
        prop_assert!((whole - parts).abs() <= 1e-9);
        prop_assert!(whole + 1e-12 >= (c.end_point() - c.start_point()).length());
        let b = BSplineCurve::from_bezier_spline(&BezierSpline::new(vec![c.clone()]).unwrap()).unwrap();
        let nb = b.nearest(q, 1e-12).unwrap();
        prop_assert!((nb.distance - n.distance).abs() <= 1e-9);
    }
}
