//! Regressions from hostile inputs: each test is named for what a
//! random-input driver or the fuzzer once found (a panic, a hang, an
//! allocation abort or a silent wrong answer), and checks the defined answer
//! that replaced it.

use std::sync::mpsc;
use std::time::Duration;

use casteljau::curve::arclen::{arc_length, param_at_length, sample_by_arc_length};
use casteljau::curve::bounds::bounding_box;
use casteljau::curve::bspline::{CubicEnds, Parametrization, interpolate_cubic, parametrize};
use casteljau::curve::conic::ImplicitConic;
use casteljau::curve::interpolate::{interpolating_bezier, interpolating_bezier_uniform};
use casteljau::curve::rational::ConicType;
use casteljau::curve::rational::MAX_DERIVATIVE_ORDER;
use casteljau::glam::{DVec2, DVec3};
use casteljau::{
    BSplineCurve, BezierCurve, BezierSpline, Error, Interval, KnotVector, Matrix, NurbsCurve,
    RationalBezierCurve,
};

/// Runs `f` on its own thread and fails if it has not returned within a
/// minute: a guard against hangs, not a timing claim.
fn terminates<R: Send + 'static>(f: impl FnOnce() -> R + Send + 'static) -> R {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(60))
        .expect("the call did not return within a minute")
}

fn quartic() -> BezierCurve<DVec2> {
    BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 3.0),
        DVec2::new(2.0, -1.0),
        DVec2::new(4.0, 2.0),
        DVec2::new(5.0, 0.0),
    ])
    .unwrap()
}

#[test]
fn knot_vectors_of_a_huge_count_are_refused_before_allocating() {
    // Once "capacity overflow" panics, and an abort on a failed allocation
    // for 2^31 control points.
    for m in [usize::MAX, usize::MAX / 2, 1 << 40, 1 << 31] {
        assert!(matches!(
            KnotVector::uniform(m, 4, 0.0, 1.0),
            Err(Error::TooLarge { .. })
        ));
        assert!(matches!(
            KnotVector::clamped(m, 3, 0.0, 1.0),
            Err(Error::TooLarge { .. })
        ));
        assert!(matches!(
            KnotVector::periodic(m, 2, 0.0, 1.0),
            Err(Error::TooLarge { .. })
        ));
    }
    assert!(matches!(
        KnotVector::clamped_with_interior(&[0.5], usize::MAX / 2, 0.0, 1.0),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        KnotVector::from_bezier_breaks(&[0.0, 1.0, 2.0], usize::MAX / 2),
        Err(Error::TooLarge { .. })
    ));
    // Just inside the limit is a knot vector.
    let t = KnotVector::uniform(1000, 3, 0.0, 1.0).unwrap();
    assert_eq!(t.knots().len(), 1004);
}

#[test]
fn matrices_read_with_the_wrong_number_of_entries_are_refused() {
    // Once a panic in get, row, apply, mul, transpose, solve and inverse.
    for json in [
        r#"{"rows":1,"cols":3,"data":[]}"#,
        r#"{"rows":2,"cols":2,"data":[1,2,3,4,5]}"#,
        r#"{"rows":18446744073709551615,"cols":2,"data":[]}"#,
    ] {
        assert!(serde_json::from_str::<Matrix>(json).is_err(), "{json}");
    }
    assert!(matches!(
        Matrix::from_rows(usize::MAX, 2, vec![]),
        Err(Error::TooLarge { .. })
    ));
    let m: Matrix = serde_json::from_str(r#"{"rows":1,"cols":2,"data":[1,2]}"#).unwrap();
    assert_eq!(m.apply(&[1.0, 1.0]).unwrap(), vec![3.0]);
}

#[test]
fn arc_length_on_a_tiny_interval_with_a_tiny_tolerance_terminates() {
    // Once over a minute.
    let c = quartic();
    let (a, b) = (0.3, 0.3 + 1e-8);
    let s = terminates(move || arc_length(&quartic(), a, b, 1e-15)).unwrap();
    // Never shorter than the chord, up to the rounding of the two points.
    let chord = (c.eval(b) - c.eval(a)).length();
    let rounding = 8.0 * f64::EPSILON * c.eval(a).length().max(c.eval(b).length());
    assert!(s >= chord - rounding, "{s} < {chord}");
    let u = terminates(move || param_at_length(&quartic(), a, b, s / 2.0, 1e-15)).unwrap();
    assert!(u > a && u < b);
    let us = terminates(move || sample_by_arc_length(&quartic(), a, b, 10, 1e-15)).unwrap();
    assert_eq!(us.len(), 10);
    assert!(us.windows(2).all(|w| w[0] <= w[1]));
}

#[test]
fn compositions_beyond_the_degree_or_work_limit_are_refused() {
    // Once a hang: degree 29 composed with degree 199.
    let f = BezierCurve::new(vec![DVec2::ZERO; 30]).unwrap();
    let phi = BezierCurve::new((0..200).map(|i| i as f64 / 199.0).collect()).unwrap();
    assert!(matches!(
        terminates(move || f.compose(&phi)),
        Err(Error::TooLarge { .. })
    ));
    let f = BezierCurve::new(vec![DVec2::ONE; 4001]).unwrap();
    let phi = BezierCurve::new(vec![0.0, 1.0]).unwrap();
    assert!(matches!(
        terminates(move || f.compose(&phi)),
        Err(Error::TooLarge { .. })
    ));
    // A composition within the limits is exact.
    let q = quartic();
    let phi = BezierCurve::new(vec![0.0, 0.3, 1.0]).unwrap();
    let g = q.compose(&phi).unwrap();
    assert_eq!(g.degree(), 8);
    for u in [0.0, 0.25, 0.7, 1.0] {
        assert!((g.eval(u) - q.eval(phi.eval(u))).length() < 1e-13);
    }
}

#[test]
fn continuity_of_any_order_at_a_smooth_join_terminates() {
    // Once a loop over 0..=usize::MAX: both sides are pieces of one cubic.
    let c = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(2.0, 0.0),
    ])
    .unwrap();
    let (l, r) = c.subdivide(0.5).unwrap();
    let s = BezierSpline::new(vec![l, r]).unwrap();
    assert!(terminates(move || s.is_ck(0, usize::MAX, 1e-12)).unwrap());
}

#[test]
fn periodic_knot_insertion_past_the_degree_is_refused() {
    // Once a hang: 50 insertions into a periodic curve.
    let c = BSplineCurve::periodic(
        vec![
            DVec2::ZERO,
            DVec2::X,
            DVec2::ONE,
            DVec2::Y,
            DVec2::new(-1.0, 0.5),
        ],
        3,
    )
    .unwrap();
    let r = terminates(move || c.insert_knot_times(0.37, 50));
    assert!(matches!(r, Err(Error::Knots(_))), "{r:?}");
}

#[test]
fn rational_derivatives_of_a_huge_order_fail_fast() {
    // Once 9 s before an error for order 4096.
    let circle = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    let c = circle.clone();
    assert!(matches!(
        terminates(move || c.deriv_checked(0.3, 4096)),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(!circle.deriv(0.3, 4096).is_finite());
    assert!(!circle.deriv(0.3, usize::MAX).is_finite());
    assert!(matches!(
        circle.deriv_checked(0.3, MAX_DERIVATIVE_ORDER + 1),
        Err(Error::TooLarge { .. })
    ));
    let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, 0.5, 1.0])
        .unwrap();
    assert!(matches!(
        q.deriv_checked(0.3, usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    assert!(!q.deriv(0.3, usize::MAX).is_finite());
    // Equal weights: a polynomial, whose high derivatives are exactly zero.
    let knots = KnotVector::clamped(5, 2, 0.0, 1.0).unwrap();
    let pts = vec![
        DVec2::ZERO,
        DVec2::X,
        DVec2::ONE,
        DVec2::Y,
        DVec2::new(2.0, 1.0),
    ];
    let n = NurbsCurve::new(knots, pts, vec![2.0; 5]).unwrap();
    assert_eq!(n.deriv_checked(0.4, 1000).unwrap(), DVec2::ZERO);
}

#[test]
fn cubic_interpolation_at_parameters_one_ulp_apart_is_refused() {
    // Once a curve that missed a data point by 0.36, with no error.
    let pts = [
        DVec2::ZERO,
        DVec2::new(1.0, 1.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 0.0),
        DVec2::new(4.0, 1.0),
    ];
    let x = 0.5f64;
    let params = [0.0, x, f64::from_bits(x.to_bits() + 1), 0.8, 1.0];
    for ends in [CubicEnds::Natural, CubicEnds::NotAKnot, CubicEnds::Bessel] {
        assert!(interpolate_cubic(&pts, &params, ends).is_err());
    }
}

#[test]
fn bezier_interpolation_that_would_miss_its_data_is_refused() {
    // Once curves that missed data points at high degree, with no error.
    for n in [10usize, 20, 30, 40, 60] {
        let pts: Vec<DVec2> = (0..=n)
            .map(|i| {
                if i % 3 == 0 {
                    DVec2::ONE
                } else {
                    DVec2::new(i as f64, (i * i) as f64)
                }
            })
            .collect();
        match interpolating_bezier_uniform(&pts) {
            Ok(c) => {
                let scale = pts.iter().fold(0.0f64, |m, p| m.max(p.length()));
                for (i, p) in pts.iter().enumerate() {
                    let miss = (c.eval(i as f64 / n as f64) - *p).length();
                    assert!(miss <= 1e-9 * scale, "degree {n}, point {i}: {miss}");
                }
            }
            Err(e) => assert!(matches!(e, Error::Singular { .. }), "degree {n}: {e:?}"),
        }
    }
    // Low degrees with repeated points are well posed and interpolate.
    let pts = [DVec2::ZERO, DVec2::X, DVec2::X, DVec2::ONE];
    let c = interpolating_bezier(&pts, &[0.0, 0.3, 0.6, 1.0]).unwrap();
    assert!((c.eval(0.3) - DVec2::X).length() < 1e-12 && (c.eval(0.6) - DVec2::X).length() < 1e-12);
}

#[test]
fn chordal_parameters_are_strictly_increasing_or_refused() {
    // Once parameters that repeated: a chord tiny against the whole polygon.
    let pts = [DVec2::ZERO, DVec2::new(1e-150, 0.0), DVec2::new(1e300, 0.0)];
    for m in [Parametrization::Chordal, Parametrization::Centripetal] {
        match parametrize(&pts, m, Interval::UNIT) {
            Ok(x) => assert!(x.windows(2).all(|w| w[0] < w[1]), "{m:?}: {x:?}"),
            Err(e) => assert!(matches!(e, Error::Coincident { index: 1, .. }), "{e:?}"),
        }
    }
    assert!(matches!(
        parametrize(&pts, Parametrization::Chordal, Interval::UNIT),
        Err(Error::Coincident { .. })
    ));
}

#[test]
fn bounding_boxes_near_the_overflow_range_hold_the_curve() {
    // Once a box that missed curve points when coordinates overflowed.
    let big = 1.7e308;
    let c = BezierCurve::new(vec![
        DVec2::new(-big, 0.0),
        DVec2::new(big, big),
        DVec2::new(big, -big),
        DVec2::new(-big, 0.0),
    ])
    .unwrap();
    let b = bounding_box(&c).unwrap();
    for i in 0..=1000 {
        let p = c.eval(i as f64 / 1000.0);
        assert!(p.is_finite());
        assert!(
            p.cmpge(b.min).all() && p.cmple(b.max).all(),
            "{p:?} outside {b:?}"
        );
    }
}

#[test]
fn conics_without_a_quadratic_part_are_refused_when_read() {
    // Once accepted from JSON though `new` refuses them.
    let json = r#"{"a":0,"b":0,"c":0,"d":1,"e":1,"f":1}"#;
    assert!(serde_json::from_str::<ImplicitConic>(json).is_err());
    let g = ImplicitConic::new(1.0, 0.0, 1.0, 0.0, 0.0, -1.0).unwrap();
    let back: ImplicitConic = serde_json::from_str(&serde_json::to_string(&g).unwrap()).unwrap();
    assert_eq!(back, g);
}

#[test]
fn conics_with_extreme_coefficients_are_classified() {
    // Once "degenerate" for an ellipse whose coefficients span 1e-200..1e200.
    let g = ImplicitConic::new(1e200, 0.0, 1e-200, 0.0, 0.0, -1.0).unwrap();
    assert_eq!(g.classify().unwrap(), ConicType::Ellipse);
    let h = ImplicitConic::new(1e200, 0.0, -1e-200, 0.0, 0.0, -1.0).unwrap();
    assert_eq!(h.classify().unwrap(), ConicType::Hyperbola);
    let p = ImplicitConic::new(1e200, 0.0, 0.0, 0.0, -1e-200, 0.0).unwrap();
    assert_eq!(p.classify().unwrap(), ConicType::Parabola);
    // A pair of lines stays degenerate at any scale: x² − y² = 0.
    let l = ImplicitConic::new(1e150, 0.0, -1e150, 0.0, 0.0, 0.0).unwrap();
    assert!(matches!(l.classify(), Err(Error::Degenerate { .. })));
}

#[test]
fn homogeneous_points_with_infinite_projections_are_refused() {
    // Once accepted: weights so small that b_i = (w b_i)/w_i overflows.
    let h = BezierCurve::new(vec![
        DVec3::new(1.0, 1.0, 1e-320),
        DVec3::new(1e308, 0.0, 1e-310),
    ])
    .unwrap();
    assert!(matches!(
        RationalBezierCurve::<DVec2>::from_homogeneous(h),
        Err(Error::NumericOverflow { .. })
    ));
    let knots = KnotVector::clamped(2, 1, 0.0, 1.0).unwrap();
    let h = BSplineCurve::new(
        knots,
        vec![DVec3::new(1.0, 1.0, 1e-320), DVec3::new(1.0, 0.0, 1.0)],
    )
    .unwrap();
    assert!(matches!(
        NurbsCurve::<DVec2>::from_homogeneous(h),
        Err(Error::NumericOverflow { .. })
    ));
}

#[test]
fn derivative_curves_that_overflow_are_refused() {
    // Once curves holding infinities, never validated.
    let c = BezierCurve::new(vec![DVec2::splat(-1.7e308), DVec2::splat(1.7e308)]).unwrap();
    assert!(matches!(c.hodograph(), Err(Error::NumericOverflow { .. })));
    let tiny = BezierCurve::new(vec![DVec2::ZERO, DVec2::splat(1e300)])
        .unwrap()
        .with_domain(Interval::new(0.0, 1e-300).unwrap());
    assert!(matches!(
        tiny.hodograph(),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(matches!(
        tiny.derivative_curve(2),
        Ok(ref d) if d.points() == [DVec2::ZERO]
    ));
}

#[test]
fn set_point_refuses_what_the_constructor_refuses() {
    let mut c = BSplineCurve::clamped_uniform(vec![DVec2::ZERO, DVec2::X, DVec2::ONE], 2).unwrap();
    for p in [DVec2::NAN, DVec2::new(f64::INFINITY, 0.0)] {
        assert!(BSplineCurve::clamped_uniform(vec![DVec2::ZERO, p, DVec2::ONE], 2).is_err());
        assert!(matches!(c.set_point(1, p), Err(Error::NonFinite { .. })));
    }
    assert_eq!(c.points()[1], DVec2::X);
}

#[test]
fn elevation_by_zero_is_the_curve_at_any_degree() {
    // Once `InvalidDegree` at degree 5000.
    let c = BezierCurve::new((0..=5000).map(|i| DVec2::splat(i as f64)).collect()).unwrap();
    assert_eq!(c.elevate_by(0).unwrap(), c);
    assert!(matches!(c.elevate_by(1), Err(Error::InvalidDegree { .. })));
}

#[test]
fn arc_length_answers_on_valid_input_it_once_refused() {
    // A C0 polyline once gave `ToleranceTooSmall`; a constant curve `NonFinite`.
    let a = BezierCurve::new(vec![DVec2::ZERO, DVec2::X]).unwrap();
    let b =
        BezierCurve::with_interval(vec![DVec2::X, DVec2::ONE], Interval::new(1.0, 2.0).unwrap())
            .unwrap();
    let poly = BezierSpline::new(vec![a, b]).unwrap();
    assert!((arc_length(&poly, 0.0, 2.0, 1e-12).unwrap() - 2.0).abs() < 1e-12);
    let constant = BezierCurve::new(vec![DVec2::ONE; 3]).unwrap();
    assert_eq!(arc_length(&constant, 0.0, 1.0, 1e-12).unwrap(), 0.0);
    let u = param_at_length(&constant, 0.0, 1.0, 0.0, 1e-12).unwrap();
    assert!((0.0..=1.0).contains(&u));
    let us = sample_by_arc_length(&constant, 0.0, 1.0, 5, 1e-12).unwrap();
    assert_eq!(us.len(), 5);
    assert!(us.iter().all(|u| (0.0..=1.0).contains(u)) && us.windows(2).all(|w| w[0] <= w[1]));
}
