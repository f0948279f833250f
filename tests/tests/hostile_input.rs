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
use casteljau::curve::intersect::self_intersections;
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
    // Degree 540 composed with a quadratic, 2.4e8 multiply-adds, took 7 s
    // in the fuzz build: the bound is 2^26 now.
    let f = BezierCurve::new(vec![DVec2::new(-3.125, 0.0); 541]).unwrap();
    let phi = BezierCurve::new(vec![-68.3, -68.27, -68.27]).unwrap();
    assert!(matches!(
        terminates(move || f.compose(&phi)),
        Err(Error::TooLarge { .. })
    ));
    let f = BezierCurve::new(vec![DVec2::new(-3.125, 0.0); 301]).unwrap();
    let phi = BezierCurve::new(vec![0.0, 0.5, 1.0]).unwrap();
    let g = terminates(move || f.compose(&phi)).unwrap();
    assert_eq!(g.degree(), 600);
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

// Found by the fuzz targets (fuzz/), each reduced to its cause.

#[test]
fn de_casteljau_schemes_far_outside_the_domain_overflow_with_an_error() {
    // Once `Ok` holding -inf.
    let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1e300, -1e300), DVec2::X]).unwrap();
    assert!(matches!(
        c.de_casteljau(-1e10),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(c.de_casteljau(0.5).is_ok());
}

#[test]
fn blossoms_far_outside_the_domain_overflow_with_an_error() {
    // Once `Ok` holding -inf.
    let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::splat(1e300), DVec2::X]).unwrap();
    assert!(matches!(
        c.blossom(&[-1e10, 1e10]),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(matches!(
        casteljau::poly::blossom_monomial(&[0.0, 1e300, 1e300], &[1e10, 1e10]),
        Err(Error::NumericOverflow { .. })
    ));
    assert_eq!(c.blossom(&[0.5, 0.5]).unwrap(), c.eval(0.5));
}

#[test]
fn degree_reduction_near_the_overflow_range_reports_an_error_or_a_finite_bound() {
    // Once `Ok` with an error bound of inf.
    let big = 1.7e308;
    let c = BezierCurve::new(vec![
        DVec2::splat(-big),
        DVec2::splat(big),
        DVec2::splat(-big),
        DVec2::splat(big),
    ])
    .unwrap();
    for r in [c.reduce(), c.reduce_keep_ends()] {
        match r {
            Ok(r) => assert!(r.error.is_finite() && r.curve.points().iter().all(|p| p.is_finite())),
            Err(e) => assert!(matches!(e, Error::NumericOverflow { .. }), "{e:?}"),
        }
    }
}

#[test]
fn nested_compositions_terminate() {
    // Once over 10 s for degree 19 composed with 7 and then with 3 (the
    // binomials of every product term were recomputed).
    let c = BezierCurve::new(vec![DVec2::new(-8.125, -4.625); 20]).unwrap();
    let phi = BezierCurve::new(vec![0.0, 0.1, 0.3, 0.2, 0.6, 0.9, 0.8, 1.0]).unwrap();
    let psi = BezierCurve::new(vec![0.0, 0.4, 0.7, 1.0]).unwrap();
    let g = terminates(move || c.compose(&phi).and_then(|g| g.compose(&psi))).unwrap();
    assert_eq!(g.degree(), 19 * 7 * 3);
    assert!((g.eval(0.3) - DVec2::new(-8.125, -4.625)).length() < 1e-9);
}

#[test]
fn rays_cameras_and_basis_elements_are_validated_when_read() {
    // Once read from JSON without the checks of their constructors.
    use casteljau::curve::bspline::BasisElement;
    use casteljau::raytrace::{Camera, Ray};
    assert!(serde_json::from_str::<Ray>(r#"{"origin":[0,0,0],"direction":[0,0,0]}"#).is_err());
    let r = Ray::new(DVec3::ZERO, DVec3::X).unwrap();
    assert_eq!(
        serde_json::from_str::<Ray>(&serde_json::to_string(&r).unwrap()).unwrap(),
        r
    );
    let cam = Camera::new(
        DVec3::new(0.0, 0.0, 5.0),
        DVec3::ZERO,
        DVec3::Y,
        40.0,
        32,
        24,
    )
    .unwrap();
    let json = serde_json::to_string(&cam).unwrap();
    assert_eq!(serde_json::from_str::<Camera>(&json).unwrap(), cam);
    for bad in [
        json.replace("\"width\":32", "\"width\":18446744073709551615"),
        json.replace("\"width\":32", "\"width\":0"),
        json.replace("\"half\":", "\"half\":-"),
    ] {
        assert_ne!(bad, json);
        assert!(serde_json::from_str::<Camera>(&bad).is_err(), "{bad}");
    }
    let flat = r#"{"eye":[0,0,0],"forward":[0,0,0],"right":[1,0,0],"up":[0,1,0],"width":4,"height":4,"half":1}"#;
    assert!(serde_json::from_str::<Camera>(flat).is_err());
    assert!(serde_json::from_str::<BasisElement>("[1, 0]").is_err());
    assert!(serde_json::from_str::<BasisElement>("[0, 1, 2]").is_ok());
}

#[test]
fn renders_with_impossible_options_are_refused() {
    // The camera's size and the options are public fields: once a capacity
    // overflow for a width of usize::MAX, an overflow for a tile of usize::MAX.
    use casteljau::raytrace::{Camera, RenderOptions, Scene, render, render_tile};
    let mut scene = Scene::default();
    scene.build();
    let cam = Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 40.0, 8, 8).unwrap();
    let ok = RenderOptions::default();
    let mut wide = cam;
    wide.width = usize::MAX;
    assert!(matches!(
        render(&scene, &wide, &ok, &|_| true),
        Err(Error::TooLarge { .. })
    ));
    let mut empty = cam;
    empty.height = 0;
    assert!(matches!(
        render(&scene, &empty, &ok, &|_| true),
        Err(Error::TooShort { .. })
    ));
    let deep = RenderOptions {
        reflections: usize::MAX,
        ..ok
    };
    assert!(matches!(
        render(&scene, &cam, &deep, &|_| true),
        Err(Error::TooLarge { .. })
    ));
    let huge_tile = RenderOptions {
        tile: usize::MAX,
        ..ok
    };
    let img = render(&scene, &cam, &huge_tile, &|_| true).unwrap();
    assert!(img.complete && img.rgb.len() == 64);
    let px = render_tile(
        &scene,
        &cam,
        &ok,
        [usize::MAX, usize::MAX, usize::MAX, usize::MAX],
    )
    .unwrap();
    assert!(px.is_empty());
}

#[test]
fn deep_subdivision_and_dense_sampling_of_a_high_degree_are_refused() {
    // Once minutes and gigabytes: depth 17 of degree 1016.
    let c = BezierCurve::new(vec![DVec2::ONE; 1017]).unwrap();
    assert!(matches!(
        c.subdivision_polyline(17),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        c.subdivide_to_depth(17),
        Err(Error::TooLarge { .. })
    ));
    assert_eq!(c.subdivide_to_depth(2).unwrap().len(), 4);
    // Depth 19 of degree 23 stayed under the bound of 2^30 steps, 0.65 s
    // a call in the fuzz build (an input made 23 such calls): it is 2^26.
    let c = BezierCurve::new(vec![DVec2::new(-3.125, -6.5); 24]).unwrap();
    assert!(matches!(
        c.subdivide_to_depth(19),
        Err(Error::TooLarge { .. })
    ));
    let cubic = BezierCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]).unwrap();
    assert_eq!(cubic.subdivide_to_depth(12).unwrap().len(), 4096);
    // Uniform samples by de Casteljau's scheme have the same bound: 65,536
    // samples of degree 4096 would take 5.5e11 steps.
    let high = BezierCurve::new(vec![DVec2::ONE; 4097]).unwrap();
    assert!(matches!(
        terminates(move || high.sample_uniform(1 << 16)),
        Err(Error::TooLarge { .. })
    ));
    let mut out = vec![DVec2::ZERO; 1 << 16];
    let high = BezierCurve::new(vec![DVec2::ONE; 4097]).unwrap();
    assert!(matches!(
        high.sample_uniform_into(&mut out),
        Err(Error::TooLarge { .. })
    ));
    assert_eq!(cubic.sample_uniform(1 << 16).unwrap().len(), 1 << 16);
}

#[test]
fn absurd_counts_and_orders_are_refused_without_overflow() {
    // Once panics in a debug build: "capacity overflow" for a circle of 2^40
    // arcs, "attempt to add with overflow" for orders and indices near
    // usize::MAX, and a comb of usize::MAX teeth that ran for ever.
    use casteljau::curve::bspline::{BasisElement, not_a_knot_knots, periodic_knots};
    use casteljau::curve::conic::circle;
    use casteljau::curve::frame::curvature_comb;
    assert!(matches!(
        circle(DVec2::ZERO, 1.0, 1 << 40),
        Err(Error::TooLarge { .. })
    ));
    assert_eq!(circle(DVec2::ZERO, 1.0, 5).unwrap().len(), 5);
    let e = BasisElement::new(&[0.0, 1.0, 2.0]).unwrap();
    assert_eq!(e.deriv(0.5, usize::MAX), 0.0);
    assert!(e.deriv(f64::NAN, usize::MAX).is_nan());
    let t = KnotVector::clamped(21, 14, -5.125, -3.0).unwrap();
    assert_eq!(t.basis_function(usize::MAX, 9, 0.5), 0.0);
    assert!(not_a_knot_knots(&[], usize::MAX).is_err());
    let x = [0.0, 0.25, 0.5, 0.75, 1.0];
    assert!(matches!(
        periodic_knots(&x, usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    let c = quartic();
    assert!(matches!(
        curvature_comb(&c, usize::MAX, 1.0),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        c.sample_uniform(1 << 40),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        sample_by_arc_length(&c, 0.0, 1.0, 1 << 40, 1e-9),
        Err(Error::TooLarge { .. })
    ));
}

#[test]
fn arc_length_of_a_rational_line_with_extreme_weights_is_not_lost() {
    // Once 1.6e-15 for a segment of length 3.4: all the speed lay between
    // two quadrature nodes near the end.
    let q = RationalBezierCurve::new(
        vec![DVec2::new(5.0, 1e-300), DVec2::new(5.375, 3.375)],
        vec![8.75, 1e-300],
    )
    .unwrap();
    let chord = (q.eval(1.0) - q.eval(0.0)).length();
    match arc_length(&q, 0.0, 1.0, 0.16) {
        Ok(l) => assert!(l >= chord - 0.16, "{l} below the chord {chord}"),
        Err(e) => assert!(matches!(e, Error::ToleranceTooSmall { .. }), "{e:?}"),
    }
}

#[test]
fn basis_elements_on_knots_too_close_to_tell_apart_are_refused() {
    // Once NaN inside the support: knots 2.9e-309 apart.
    use casteljau::curve::bspline::BasisElement;
    let mut k = vec![0.0; 10];
    k.extend([2.89e-309, 2e-31, 111.0]);
    assert!(matches!(BasisElement::new(&k), Err(Error::Knots(_))));
    let e = BasisElement::new(&[0.0, 0.0, 1.0, 3.0]).unwrap();
    assert!(e.eval(0.5).is_finite());
}

#[test]
fn greville_abscissae_of_knots_near_the_overflow_range_are_finite() {
    // Once inf: the sum of eleven knots of 1e308 overflowed.
    let t = KnotVector::clamped_with_interior(&[], 11, -5.0, 1e308).unwrap();
    let g = t.greville();
    assert!(g.iter().all(|v| v.is_finite()), "{g:?}");
    assert!(g.windows(2).all(|w| w[0] <= w[1]));
    assert_eq!((g[0], g[g.len() - 1]), (-5.0, 1e308));
}

#[test]
fn greville_abscissae_of_a_huge_degree_take_linear_time() {
    // Each abscissa once summed its n knots afresh: O(n m), 2^40 additions
    // for this degree. The Bernstein knots of [a, b] have the abscissae
    // a + (b − a) i/n.
    let n = 1 << 20;
    let g = terminates(move || {
        KnotVector::clamped_with_interior(&[], n, 3.125, 38.5)
            .unwrap()
            .greville()
    });
    assert_eq!(g.len(), n + 1);
    for (i, gi) in g.iter().enumerate().step_by(997) {
        let want = 3.125 + 35.375 * i as f64 / n as f64;
        assert!(
            (gi - want).abs() <= 1e-13 * 38.5,
            "abscissa {i}: {gi} against {want}"
        );
    }
    assert_eq!((g[0], g[n]), (3.125, 38.5));
}

/// A periodic spline of degree 19 through 4096 wandering points.
fn long_spline_of_degree_19() -> BSplineCurve<DVec2> {
    let pts: Vec<DVec2> = (0..4096)
        .map(|i| {
            let a = i as f64 * 0.37;
            DVec2::new(a.cos() * (1.0 + 0.1 * i as f64), (2.0 * a).sin())
        })
        .collect();
    BSplineCurve::periodic(pts, 19).unwrap()
}

#[test]
fn elevation_of_a_long_high_degree_spline_shares_its_blossoms() {
    // Each elevated point once took n + 1 separate blossoms, O(m n³): a
    // periodic spline of degree 19 with 65536 points took over ten seconds
    // in the fuzz build. The blossoms share their de Boor steps now; the
    // elevated curve must still be the curve.
    let c = long_spline_of_degree_19();
    let e = terminates({
        let c = c.clone();
        move || c.elevate().unwrap()
    });
    assert_eq!(e.degree(), 20);
    let d = c.domain();
    for k in 0..=200 {
        let u = d.global(k as f64 / 200.0);
        let (p, q) = (c.eval(u), e.eval(u));
        assert!(
            (p - q).length() <= 1e-10 * (1.0 + p.length()),
            "u = {u}: {p} against {q}"
        );
    }
}

#[test]
fn bezier_pieces_by_blossoms_of_a_long_high_degree_spline_share_their_steps() {
    // O(L n³) once, like elevation; the pieces must be those of knot
    // insertion.
    let c = long_spline_of_degree_19();
    let by_blossoms = terminates({
        let c = c.clone();
        move || c.to_bezier_spline_by_blossoms().unwrap()
    });
    let by_insertion = c.to_bezier_spline().unwrap();
    assert_eq!(by_blossoms.segments().len(), by_insertion.segments().len());
    for (s, t) in by_blossoms.segments().iter().zip(by_insertion.segments()) {
        for (p, q) in s.points().iter().zip(t.points()) {
            assert!(
                (p - q).length() <= 1e-10 * (1.0 + q.length()),
                "{p} against {q}"
            );
        }
    }
}

#[test]
fn splines_near_the_end_of_the_range_evaluate_finite_inside_their_domain() {
    // The piece table scaled Bézier points by binomials for Horner's
    // scheme: C(8, 4) times 1e306 overflowed, and eval, eval_many and the
    // Bézier pieces came back infinite inside the domain (a NURBS circle
    // at y = 1.4e306, elevated to degree 14, was the fuzzer's find). Such
    // pieces are kept unscaled now, for de Casteljau's scheme.
    let close = |p: DVec2, q: DVec2| (p - q).length() <= 1e-13 * q.length();
    let big: Vec<DVec2> = (0..12)
        .map(|i| {
            DVec2::new(
                1e306 * (1.0 + i as f64 / 7.0),
                -1.5e306 * ((i % 3) as f64 - 1.0),
            )
        })
        .collect();
    let us: Vec<f64> = (0..=64).map(|k| k as f64 / 64.0).collect();
    for n in [2, 3, 5, 8] {
        let c = BSplineCurve::clamped_uniform(big.clone(), n).unwrap();
        let mut out = vec![DVec2::ZERO; us.len()];
        c.eval_many(&us, &mut out).unwrap();
        for (&u, p) in us.iter().zip(&out) {
            let truth = c.de_boor(u).unwrap().point();
            assert!(
                close(c.eval(u), truth) && close(*p, truth),
                "degree {n} at {u}: {p}"
            );
        }
        for b in c.to_bezier_spline().unwrap().segments() {
            assert!(b.points().iter().all(|p| p.is_finite()), "degree {n}");
        }
    }
    // a cubic with knot spans longer than 1 (its table's steps once scaled
    // the points by the spans before dividing, and overflowed)
    let mut pts: Vec<DVec2> = (0..7).map(|i| DVec2::new(i as f64, 1.0)).collect();
    pts[2] = DVec2::new(1e308, 0.0);
    let c = BSplineCurve::new(KnotVector::clamped(7, 3, 0.0, 4.0).unwrap(), pts).unwrap();
    for k in 0..=32 {
        let u = 4.0 * k as f64 / 32.0;
        let truth = c.de_boor(u).unwrap().point();
        assert!(
            c.eval(u).is_finite() && close(c.eval(u), truth),
            "at {u}: {}",
            c.eval(u)
        );
    }
    // the fuzzer's circle, elevated
    let mut c = NurbsCurve::circle(DVec2::new(-4.75, 1.371_616_401_727_434e306), 4.875).unwrap();
    for _ in 0..6 {
        c = c.elevate().unwrap();
    }
    let mut out = vec![DVec2::ZERO; us.len()];
    let d = c.domain();
    let params: Vec<f64> = us.iter().map(|&x| d.global(x)).collect();
    c.eval_many(&params, &mut out).unwrap();
    assert!(out.iter().all(|p| p.is_finite()), "{out:?}");
    // a circle that reaches past the range: its top is an error where
    // asked for with a check
    let c = NurbsCurve::circle(DVec2::new(93.09375, f64::MAX), 0.875).unwrap();
    let top = (0..=64)
        .map(|k| c.eval_checked(c.domain().global(f64::from(k) / 64.0)))
        .filter(|p| matches!(p, Err(Error::NumericOverflow { .. })))
        .count();
    assert!(top > 0);
    // a derivative curve beyond the range is an error (it came back with
    // an infinite point once such points were taken)
    let mut pts = vec![DVec2::new(-2.625, 3.75); 12];
    pts[11] = DVec2::new(-6.75, 1e308);
    let c = BSplineCurve::new(KnotVector::uniform(12, 5, -6.0, -5.5).unwrap(), pts).unwrap();
    assert!(c.eval(c.domain().global(0.5)).is_finite());
    assert!(matches!(
        c.derivative_curve(),
        Err(Error::NumericOverflow { .. })
    ));
    // degrees whose binomials overflow
    let pts: Vec<DVec2> = (0..1100)
        .map(|i| DVec2::new(i as f64, (i % 7) as f64))
        .collect();
    let c = BSplineCurve::clamped_uniform(pts, 1099).unwrap();
    for u in [0.25, 0.5, 0.9] {
        let truth = c.de_boor(u).unwrap().point();
        assert!(
            (c.eval(u) - truth).length() <= 1e-9 * (1.0 + truth.length()),
            "at {u}"
        );
    }
}

#[test]
fn one_evaluation_of_a_long_spline_of_high_degree_builds_no_table() {
    // The first evaluation built the Bézier pieces of every span, O(m n³)
    // steps and (n + 1) m points: 1 GB and over ten seconds for a degree-23
    // spline of 2.6 million points. Beyond MAX_PIECE_TABLE entries (or
    // MAX_PIECE_TABLE_WORK steps) the curve is evaluated by de Boor's
    // scheme at each parameter; points, batches and pieces must agree
    // with the scheme's record and with a curve small enough for a table.
    use casteljau::curve::bspline::MAX_PIECE_TABLE;
    let n = 23;
    let m = MAX_PIECE_TABLE / (n + 1) + 64;
    let pts: Vec<DVec2> = (0..m)
        .map(|i| DVec2::new((i as f64 * 0.37).cos(), (i as f64 * 0.11).sin()))
        .collect();
    let c = BSplineCurve::periodic(pts.clone(), n).unwrap();
    let d = c.domain();
    let us: Vec<f64> = (0..=50).map(|k| d.global(k as f64 / 50.0)).collect();
    let got = terminates({
        let (c, us) = (c.clone(), us.clone());
        move || us.iter().map(|&u| c.eval(u)).collect::<Vec<_>>()
    });
    let mut batch = vec![DVec2::ZERO; us.len()];
    c.eval_many(&us, &mut batch).unwrap();
    for ((&u, p), q) in us.iter().zip(&got).zip(&batch) {
        let truth = c.de_boor(u).unwrap().point();
        assert!(
            (*p - truth).length() <= 1e-13 && p == q,
            "at {u}: {p} against {truth}"
        );
    }
    // the first pieces, made when asked for, against those of a short
    // curve with the same first points (and so the same first spans)
    let short = BSplineCurve::periodic(pts[..400].to_vec(), n).unwrap();
    use casteljau::curve::ParamCurveBezier;
    let (a, b) = (
        ParamCurveBezier::pieces(&c),
        ParamCurveBezier::pieces(&short),
    );
    for (p, q) in a.iter().zip(&b).take(100) {
        assert_eq!(p.domain(), q.domain());
        for (x, y) in p.weighted_points().iter().zip(q.weighted_points()) {
            assert!((*x - *y).length() <= 1e-12, "{x} against {y}");
        }
    }
}

#[test]
fn basis_derivatives_beyond_their_work_bound_are_refused_at_once() {
    // All 1001 derivatives of degree 1000 at three parameters took over ten
    // seconds in the fuzz build; MAX_BASIS_WORK bounds a call.
    use casteljau::kernel::MAX_BASIS_WORK;
    let t = KnotVector::clamped_with_interior(&[], 1000, -5.5, 1.625).unwrap();
    let r = terminates(move || t.design_matrix_derivs(&[-5.125; 3], 1000).map(|_| ()));
    assert!(matches!(r, Err(Error::TooLarge { requested, .. }) if requested > MAX_BASIS_WORK));
    let t = KnotVector::clamped_with_interior(&[], 1000, -5.5, 1.625).unwrap();
    let mut out = vec![0.0; 1001 * 1001];
    assert!(matches!(
        t.basis_derivs(0.0, 1000, &mut out),
        Err(Error::TooLarge { .. })
    ));
    // low orders of the same degree are fine, and right: the first
    // derivatives of the Bernstein basis sum to zero
    let m = t.design_matrix_derivs(&[-5.125, 0.0], 1).unwrap();
    let d = m.dense(1).unwrap();
    for r in 0..2 {
        let sum: f64 = (0..d.cols()).map(|c| d.get(r, c)).sum();
        assert!(sum.abs() < 1e-6, "row {r}: {sum}");
    }
}

#[test]
fn subnormal_weights_are_refused() {
    // Once NaN inside the domain: with weights of 5e-324 the denominator
    // underflowed to zero.
    let pts = vec![DVec2::new(3.5, 0.0), DVec2::new(0.0, 1.25)];
    assert!(matches!(
        RationalBezierCurve::new(pts.clone(), vec![5e-324, 5e-324]),
        Err(Error::ParameterOutOfRange { .. })
    ));
    let mut c = RationalBezierCurve::new(pts.clone(), vec![1.0, 1.0]).unwrap();
    assert!(c.set_weight(0, 1e-310).is_err());
    assert_eq!(c.weights(), &[1.0, 1.0]);
    let knots = KnotVector::clamped(2, 1, 0.0, 1.0).unwrap();
    assert!(NurbsCurve::new(knots, pts, vec![1.0, 2e-320]).is_err());
    // The smallest normal weight is a curve, finite everywhere inside.
    let q = RationalBezierCurve::new(
        vec![DVec2::new(3.5, 0.0), DVec2::new(0.0, 1.25)],
        vec![f64::MIN_POSITIVE, f64::MIN_POSITIVE],
    )
    .unwrap();
    assert!((0..=8).all(|i| q.eval(f64::from(i) / 8.0).is_finite()));
}

#[test]
fn interpolants_that_miss_their_data_are_refused() {
    // Once a cubic (Bessel ends) that missed a point by 3.5e-4 with no error:
    // parameters from chord lengths to the power 5.875, some 1e13 times
    // closer together than others.
    let pts = [
        DVec2::new(-0.00390625, 96.99609375),
        DVec2::new(-0.82421875, -82.00390625),
        DVec2::new(-0.00390625, -82.00390625),
        DVec2::new(1.0000000000000002, -5.375),
        DVec2::new(-0.00390625, -0.00390625),
        DVec2::new(96.99609375, 122.99609375),
    ];
    let x = parametrize(&pts, Parametrization::Exponent(5.875), Interval::UNIT).unwrap();
    let scale = pts.iter().fold(0.0f64, |m, p| m.max(p.length()));
    for ends in [CubicEnds::Bessel, CubicEnds::Natural, CubicEnds::NotAKnot] {
        match interpolate_cubic(&pts, &x, ends) {
            Ok(c) => {
                for (p, u) in pts.iter().zip(&x) {
                    assert!((c.eval(*u) - *p).length() <= 1e-9 * scale);
                }
            }
            Err(e) => assert!(matches!(e, Error::Singular { .. }), "{e:?}"),
        }
    }
    // Chordal parameters of the same points are fine.
    let x = parametrize(&pts, Parametrization::Chordal, Interval::UNIT).unwrap();
    assert!(interpolate_cubic(&pts, &x, CubicEnds::Bessel).is_ok());
}

#[test]
fn tight_boxes_of_rational_curves_with_extreme_weights_hold_the_curve() {
    // Once a box that missed the points near b_1: weights 3.375, 3.375, 1e-300.
    let q = RationalBezierCurve::new(
        vec![
            DVec2::splat(-6.125),
            DVec2::new(-5.875, 1e-300),
            DVec2::splat(-5.875),
        ],
        vec![3.375, 3.375, 1e-300],
    )
    .unwrap();
    let b = bounding_box(&q).unwrap();
    for i in 0..=1000 {
        let p = q.eval(f64::from(i) / 1000.0);
        let slack = 1e-12;
        assert!(
            p.x >= b.min.x - slack
                && p.y >= b.min.y - slack
                && p.x <= b.max.x + slack
                && p.y <= b.max.y + slack,
            "{p:?} outside {b:?}"
        );
    }
}

#[test]
fn lagrange_values_that_overflow_are_an_error() {
    // Once `Ok` holding infinities: nodes 2e-311 apart.
    let l = casteljau::LagrangeBasis::new(vec![5.0, 1.0, 2e-311, 71.0, 0.0]).unwrap();
    let mut out = [0.0; 5];
    assert!(matches!(
        l.eval_all(0.5, &mut out),
        Err(Error::NumericOverflow { .. })
    ));
    let l = casteljau::LagrangeBasis::new(vec![0.0, 0.5, 1.0]).unwrap();
    let mut out = [0.0; 3];
    l.eval_all(0.25, &mut out).unwrap();
    assert!((out.iter().sum::<f64>() - 1.0).abs() < 1e-15);
}

#[test]
fn skinning_with_an_absurd_degree_is_refused() {
    // Once "attempt to add with overflow" in a debug build.
    use casteljau::surface::BSplineSurface;
    let s: Vec<BSplineCurve<DVec3>> = vec![];
    assert!(matches!(
        BSplineSurface::skin(&s, usize::MAX),
        Err(Error::TooShort { .. })
    ));
}

#[test]
fn design_matrices_of_absurd_orders_are_refused() {
    // Once a timeout: derivatives up to order 2^26 + 1 for one parameter.
    let t = KnotVector::clamped(13, 8, -5.125, 6.125).unwrap();
    assert!(matches!(
        t.design_matrix_derivs(&[-2.25], (1 << 26) + 1),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        t.design_matrix_derivs(&[-2.25], usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    assert_eq!(t.design_matrix_derivs(&[-2.25, 0.0], 2).unwrap().rows(), 2);
}

#[test]
fn rational_de_casteljau_far_outside_overflows_with_an_error() {
    // Once `Ok` holding NaN at u = 3.5e199.
    let q = RationalBezierCurve::with_interval(
        vec![
            DVec2::new(2.125, -4.75),
            DVec2::new(1e-300, 0.625),
            DVec2::new(-6.5, 2.125),
        ],
        vec![5.875, 2.125, 1.125],
        Interval::new(-4.875, 2.125).unwrap(),
    )
    .unwrap();
    assert!(
        q.eval_rational_de_casteljau(3.4731859892388778e199)
            .is_err()
    );
    assert!(q.eval_rational_de_casteljau(-4.875).is_ok());
}

#[test]
fn periodic_interpolation_of_an_absurd_degree_is_refused() {
    // Once a timeout: degree 65536 through three points.
    use casteljau::curve::bspline::interpolate_periodic;
    let pts = [
        DVec2::splat(7.4e-309),
        DVec2::splat(-0.00390625),
        DVec2::splat(7.4e-309),
    ];
    let x = [0.0, 0.5, 1.0];
    assert!(matches!(
        terminates(move || interpolate_periodic(&pts, &x, 65536)),
        Err(Error::TooLarge { .. })
    ));
}

#[test]
fn surface_derivatives_of_absurd_orders_are_nan_not_a_panic() {
    // Once "attempt to add with overflow" in NurbsSurface::deriv.
    use casteljau::surface::{NurbsSurface, ParamSurfaceDeriv};
    let s = NurbsSurface::sphere(0.875).unwrap();
    assert!(
        !s.deriv(f64::NAN, f64::NAN, usize::MAX, usize::MAX)
            .is_finite()
    );
    assert!(!s.deriv(0.3, 0.3, 1 << 20, 1 << 20).is_finite());
    assert!(s.deriv(0.3, 0.3, 1, 0).is_finite());
    let mut out = vec![DVec3::ZERO; 3];
    assert!(s.derivs(0.3, 0.3, usize::MAX, &mut out).is_err());
}

#[test]
fn tessellation_grids_of_absurd_size_are_refused() {
    // Once "capacity overflow".
    use casteljau::surface::NurbsSurface;
    use casteljau::surface::tessellate::tessellate_grid;
    let s = NurbsSurface::sphere(0.40625).unwrap();
    assert!(matches!(
        tessellate_grid(&s, usize::MAX, usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        tessellate_grid(&s, 1 << 20, 1 << 20),
        Err(Error::TooLarge { .. })
    ));
    assert_eq!(tessellate_grid(&s, 4, 4).unwrap().positions.len(), 25);
}

#[test]
fn barycentric_coordinates_that_overflow_are_an_error() {
    // Once `Ok` holding infinities for a point at y = f64::MAX.
    use casteljau::triangle::DomainTriangle;
    let d = DomainTriangle::new(
        DVec2::new(127.859375, 4.875),
        DVec2::new(2.0, -8.625),
        DVec2::new(-5.75, 2.125),
    )
    .unwrap();
    assert!(matches!(
        d.barycentric(DVec2::new(4.875, f64::MAX)),
        Err(Error::NumericOverflow { .. })
    ));
    let b = d.barycentric(DVec2::new(4.875, 4.875)).unwrap();
    assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-12);
}

#[test]
fn inverse_arc_length_of_a_rational_line_with_extreme_weights_terminates() {
    // Once a timeout: an accuracy of 1e-300 on a segment whose weights are
    // 116 and 1e-300.
    let q = RationalBezierCurve::new(
        vec![DVec2::new(-5.75, -1.75), DVec2::new(115.16015625, -5.875)],
        vec![115.99609375, 1e-300],
    )
    .unwrap();
    let r = terminates(move || casteljau::ParamCurveArclen::inv_arclen(&q, 3.375, 1e-300));
    match r {
        Ok(u) => assert!((0.0..=1.0).contains(&u), "{u}"),
        Err(e) => assert!(matches!(e, Error::ToleranceTooSmall { .. }), "{e:?}"),
    }
}

#[test]
fn glb_files_with_a_header_shorter_than_itself_are_refused() {
    // Once "attempt to subtract with overflow" inside the gltf crate: a GLB
    // header declaring a length of 2 bytes.
    use casteljau::mesh::io::{read_gltf, read_mesh};
    let mut bytes = b"glTF".to_vec();
    bytes.extend(2u32.to_le_bytes());
    bytes.extend(0u32.to_le_bytes());
    bytes.extend([0u8; 64]);
    assert!(read_gltf(&bytes).is_err());
    assert!(read_mesh(&bytes).is_err());
    bytes[8..12].copy_from_slice(&(1u32 << 30).to_le_bytes());
    assert!(read_gltf(&bytes).is_err());
    assert!(read_gltf(b"glTF\x02\0\0").is_err());
}

#[test]
fn basis_derivatives_of_a_degree_beyond_their_table_are_refused() {
    // Once an abort: degree 65536 asked for a table of 2^32 values.
    let t = KnotVector::clamped_with_interior(&[], 65536, -2.25, 54.12109375).unwrap();
    let mut out = vec![0.0; 16 * 65537];
    assert!(matches!(
        t.basis_derivs(0.5, 15, &mut out),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        t.design_matrix_derivs(&[0.5], 15),
        Err(Error::TooLarge { .. })
    ));
    let t = KnotVector::clamped(8, 3, 0.0, 1.0).unwrap();
    let mut out = vec![0.0; 3 * 4];
    t.basis_derivs(0.5, 2, &mut out).unwrap();
    assert!((out[..4].iter().sum::<f64>() - 1.0).abs() < 1e-15);
}

#[test]
fn frames_of_long_derivatives_have_a_finite_curvature() {
    // Once a NaN curvature: ‖F'‖³ overflowed while F' and F'' were finite.
    let c = BezierCurve::new(vec![
        DVec2::splat(7.125),
        DVec2::splat(7.125),
        DVec2::new(7.375, -110.003_906_25),
        DVec2::new(-5.375, 8.625),
        DVec2::new(1.0, 1e300),
    ])
    .unwrap();
    for u in [7.125, -110.386_718_75, 0.5] {
        match casteljau::curve::frame::planar_frame(&c, u) {
            Ok(f) => {
                assert!(f.curvature.is_finite(), "κ({u}) = {}", f.curvature);
                if let Some((m, r)) = f.osculating_circle() {
                    assert!(m.is_finite() && r.is_finite() && r > 0.0);
                }
            }
            Err(e) => assert!(matches!(e, Error::NumericOverflow { .. }), "{e:?}"),
        }
    }
    let f = casteljau::curve::frame::planar_frame(&c, 7.125).unwrap();
    assert!(f.curvature.abs() < 1e-200);
    // A curvature near the underflow range has no representable circle.
    assert_eq!(
        casteljau::curve::frame::PlanarFrame {
            curvature: 1e-320,
            ..f
        }
        .osculating_circle(),
        None
    );

    let s = BezierCurve::new(vec![
        DVec3::ZERO,
        DVec3::new(1e200, 0.0, 0.0),
        DVec3::new(1e200, 1e200, 0.0),
        DVec3::new(0.0, 1e200, 1e200),
    ])
    .unwrap();
    let f = casteljau::curve::frame::space_frame(&s, 0.5).unwrap();
    let unit = |c: BezierCurve<DVec3>| casteljau::curve::frame::space_frame(&c, 0.5).unwrap();
    let g = unit(BezierCurve::new(s.points().iter().map(|p| *p * 1e-200).collect()).unwrap());
    assert!((f.curvature * 1e200 / g.curvature - 1.0).abs() < 1e-12);
    assert!((f.torsion * 1e200 / g.torsion - 1.0).abs() < 1e-12);
    assert!((f.binormal - g.binormal).length() < 1e-14);
}

#[test]
fn rotation_minimizing_frames_far_outside_the_domain_are_an_overflow() {
    // Once a frame at u = -1e308 with an infinite point and a NaN normal.
    let q = BezierCurve::new(vec![
        DVec3::new(-0.003_906_25, -31.125, -0.125),
        DVec3::new(-30.003_906_25, 33.144_531_25, -8.921_875),
    ])
    .unwrap();
    let n0 = DVec3::new(-5.375, -31.125, -0.003_906_25);
    let r = casteljau::curve::frame::rotation_minimizing_frames(
        &q,
        &[-4.375, -5.625, -1e308, -5.375],
        n0,
    );
    assert!(matches!(r, Err(Error::NumericOverflow { .. })), "{r:?}");
    // Two finite points whose chord overflows.
    let wide = BezierCurve::new(vec![DVec3::splat(-1e308), DVec3::splat(1e308)]).unwrap();
    let r = casteljau::curve::frame::rotation_minimizing_frames(&wide, &[0.0, 1.0], DVec3::X);
    assert!(matches!(r, Err(Error::NumericOverflow { .. })), "{r:?}");
    // Far but representable: finite unit frames.
    let f = casteljau::curve::frame::rotation_minimizing_frames(&q, &[-4.375, 1e300], n0).unwrap();
    for x in &f {
        assert!(x.point.is_finite() && (x.normal.length() - 1.0).abs() < 1e-15);
        assert!(x.normal.dot(x.tangent).abs() < 1e-15);
    }
}

#[test]
fn line_intersections_near_the_overflow_range_are_finite_or_an_overflow() {
    // Once a hit with an infinite line parameter: (p − p0)·d overflowed.
    let c = BezierCurve::new(vec![
        DVec2::splat(1e308),
        DVec2::new(1.0, -6.875),
        DVec2::new(1e308, -85.335_937_5),
    ])
    .unwrap();
    let lines = [
        (DVec2::new(-2.625, -1.0), DVec2::new(3.0, -0.75)),
        (DVec2::new(6.5, 1.0), DVec2::new(6.375, 6.5)),
        (DVec2::new(-1e308, 0.0), DVec2::new(1e308, 1.0)),
    ];
    for (p0, p1) in lines {
        match casteljau::curve::intersect::intersect_line(&c, p0, p1, 1e-12) {
            Ok(x) => {
                for h in &x.hits {
                    assert!(h.point.is_finite() && h.t.is_finite() && h.distance.is_finite());
                }
            }
            Err(e) => assert!(matches!(e, Error::NumericOverflow { .. }), "{e:?}"),
        }
    }
    // The first line crosses the curve once, near its far end, at a line
    // parameter near 1.8e307: representable.
    let x = casteljau::curve::intersect::intersect_line(&c, lines[0].0, lines[0].1, 1e-12).unwrap();
    assert_eq!(x.hits.len(), 1, "{x:?}");
    assert!(x.hits[0].t > 1e306 && x.hits[0].t.is_finite(), "{x:?}");
}

#[test]
fn flattening_to_a_tolerance_past_the_chord_budget_is_refused_quickly() {
    // Once over 10 s: a rational quadratic flattened to 1e-15.
    let r = casteljau::RationalBezierCurve::new(
        vec![
            DVec2::new(8.875, -5.125),
            DVec2::new(3.375, -2.625),
            DVec2::new(-4.5, -6.375),
        ],
        vec![3.375, 6.5, 2.5],
    )
    .unwrap();
    let c = quartic();
    use casteljau::prelude::*;
    let (a, b, g) = terminates(move || {
        (
            r.flatten(1e-15),
            c.flatten(1e-15),
            c.flatten_geometric(1e-15),
        )
    });
    for x in [a, b, g] {
        match x {
            Ok(v) => assert!(v.len() <= casteljau::curve::MAX_FLATTEN_CHORDS + 1),
            Err(e) => assert!(matches!(e, Error::ToleranceTooSmall { .. }), "{e:?}"),
        }
    }
}

#[test]
fn adaptive_grids_for_a_subnormal_tolerance_are_refused_quickly() {
    // Once over 10 s: every pass re-examined the whole grid, up to 2^24
    // points, for a tolerance no grid can meet.
    use casteljau::surface::NurbsSurface;
    use casteljau::surface::tessellate::{MAX_ADAPTIVE_VERTICES, adaptive_grid};
    let r = terminates(|| {
        let s = NurbsSurface::sphere(0.011_718_75).unwrap();
        adaptive_grid(&s, 7.416_912_861_690_67e-309, 4)
    });
    assert!(
        matches!(r, Err(Error::TooLarge { requested, .. }) if requested > MAX_ADAPTIVE_VERTICES)
            || matches!(r, Err(Error::ToleranceTooSmall { .. })),
        "{r:?}"
    );
    // A start grid past the budget is refused before it is built.
    let r = adaptive_grid(&NurbsSurface::sphere(1.0).unwrap(), 1e-3, usize::MAX);
    assert!(matches!(r, Err(Error::TooLarge { .. })), "{r:?}");
}

#[test]
fn thin_surfaces_keep_their_normals_in_a_tessellation() {
    // Once 30 s for a million vertices and +z normals: the squares of the
    // partials' cross product underflowed on a cylinder of height 1e-300,
    // and every vertex took the slow fallback.
    use casteljau::surface::NurbsSurface;
    use casteljau::surface::tessellate::tessellate_grid;
    for h in [1e-300, 7.416_912_861_690_67e-309] {
        let s = NurbsSurface::cylinder(120.746_093_75, h).unwrap();
        let m = terminates(move || tessellate_grid(&s, 64, 3).unwrap());
        for (p, n) in m.positions.iter().zip(&m.normals) {
            let radial = DVec3::new(p.x, p.y, 0.0).normalize();
            assert!(n.dot(radial).abs() > 1.0 - 1e-12, "{p} {n}");
        }
    }
    // Height 5e-324: the v partial itself underflows; every vertex takes
    // the limit-normal fallback, which evaluates one table of partials per
    // try (once ten single partials with allocation: 60 s for 4M vertices).
    let s = NurbsSurface::cylinder(4.875, 5e-324).unwrap();
    let m = terminates(move || tessellate_grid(&s, 64, 64).unwrap());
    assert!(m.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-12));
}

#[test]
fn global_gradient_sweeps_have_a_work_limit() {
    // Once endless: `max_sweeps: usize::MAX` with a subnormal tolerance no
    // sweep can meet.
    use casteljau::triangle::scattered::{CloughTocher, CrossDirection, Gradients};
    let pts = vec![
        DVec2::new(-6.125, -3.125),
        DVec2::new(-120.644_531_25, 5.875),
        DVec2::new(5.875, 0.375),
        DVec2::new(-3.625, -3.75),
    ];
    let values = vec![5.875, 5.875, 5.875, -3.75];
    let g = Gradients::Global {
        tol: 3.997_433_3e-317,
        max_sweeps: usize::MAX,
    };
    let r = terminates(move || CloughTocher::new(&pts, &values, g, CrossDirection::Centroids));
    assert!(matches!(r, Err(Error::ToleranceNotMet { .. })), "{r:?}");
}

#[test]
fn triangular_elevation_near_the_overflow_range_stays_finite() {
    // Once −inf: the elevation summed i·b before dividing by n + 1.
    use casteljau::triangle::TriangularPatch;
    let mut p = TriangularPatch::new(0, vec![DVec3::new(-3.5, -1e308, -3.625)]).unwrap();
    for _ in 0..3 {
        p = p.elevate();
        let c = DVec3::new(-3.5, -1e308, -3.625);
        assert!(
            p.net()
                .iter()
                .all(|q| ((*q - c) / c).abs().max_element() < 1e-15),
            "{:?}",
            p.net()
        );
    }
    let wide = TriangularPatch::new(
        1,
        vec![
            DVec3::splat(1.7e308),
            DVec3::splat(1.7e308),
            DVec3::splat(-1.7e308),
        ],
    )
    .unwrap()
    .elevate();
    assert!(wide.net().iter().all(|q| q.is_finite()), "{:?}", wide.net());
}

#[test]
fn rays_hit_patches_of_degree_sixteen_and_more() {
    // Once an index out of bounds: Newton's polish kept its Bernstein
    // values in arrays of 16.
    use casteljau::raytrace::{Ray, RayIntersect};
    use casteljau::surface::BezierPatch;
    for m in [15usize, 16, 20] {
        let row = |y: f64| -> Vec<DVec3> {
            (0..=m)
                .map(|j| DVec3::new(j as f64 / m as f64, y, 0.0))
                .collect()
        };
        let p = BezierPatch::new(vec![row(0.0), row(1.0)]).unwrap();
        let ray = Ray::new(DVec3::new(0.3, 0.6, 1.0), DVec3::NEG_Z).unwrap();
        let hits = p.intersect_ray(&ray, 1e-12).unwrap();
        assert_eq!(hits.len(), 1, "degree {m}: {hits:?}");
        let h = &hits[0];
        assert!(
            (h.t - 1.0).abs() < 1e-12 && (h.point - DVec3::new(0.3, 0.6, 0.0)).length() < 1e-12
        );
        assert!((h.uv - DVec2::new(0.6, 0.3)).length() < 1e-12, "{:?}", h.uv);
    }
}

#[test]
fn end_tangents_that_overflow_are_an_error() {
    // Once Ok((inf, 0)): (b1 − b0)·n·w1/w0 left the range of f64.
    let r = RationalBezierCurve::new(
        vec![DVec2::splat(0.875), DVec2::new(f64::MAX, 0.875)],
        vec![0.625, 0.875],
    )
    .unwrap();
    assert!(matches!(
        r.end_tangents(),
        Err(Error::NumericOverflow { .. })
    ));
    let c = BezierCurve::new(vec![DVec2::splat(-f64::MAX), DVec2::splat(f64::MAX)]).unwrap();
    assert!(matches!(
        c.end_tangents(),
        Err(Error::NumericOverflow { .. })
    ));
    // In range: the tangents of lecture Thm. 3.3.3.
    let (a, b) = quartic().end_tangents().unwrap();
    assert_eq!((a, b), (DVec2::new(4.0, 12.0), DVec2::new(4.0, -8.0)));
}

#[test]
fn clamped_b_splines_of_any_degree_flatten_to_their_end_points_exactly() {
    // Once off by 1e-15: the piece table's ratios and the evaluation's
    // local parameter were formed with a reciprocal, and (b − t)·(1/(b − t))
    // is not always 1.
    use casteljau::prelude::*;
    let pts: Vec<DVec2> = (0..24)
        .map(|i| {
            let x = i as f64;
            DVec2::new(
                (1.7 * x).sin() * 50.0 + 0.125,
                (0.9 * x).cos() * 7.0 - 0.375,
            )
        })
        .chain([DVec2::new(-0.453_125, 6.375)])
        .collect();
    for degree in 1..=9 {
        let k = KnotVector::clamped(pts.len(), degree, 0.0, 1.0).unwrap();
        let c = BSplineCurve::new(k, pts.clone()).unwrap();
        // and evaluation at the ends gives the end points themselves
        assert_eq!(c.eval(0.0), pts[0], "degree {degree}");
        assert_eq!(c.eval(1.0), pts[pts.len() - 1], "degree {degree}");
        for tol in [3.125, 1.0, 1e-3] {
            let v = c.flatten(tol).unwrap();
            assert_eq!(v[0], pts[0], "degree {degree}");
            assert_eq!(
                *v.last().unwrap(),
                pts[pts.len() - 1],
                "degree {degree}, tol {tol}"
            );
        }
    }
}

#[test]
fn rational_surface_partials_of_high_order_are_quick() {
    // Once 14 s: the quotient rule recomputed every binomial C(l, j) for a
    // partial of order 4097, and orders near 1000 in both directions were
    // allowed an O(a²b²) rule.
    use casteljau::surface::NurbsSurface;
    let s = NurbsSurface::cylinder(6.625, 6.625).unwrap();
    let (d, e, f) = terminates(move || {
        (
            s.deriv(1.996_093_75, -0.5, 0, 4097),
            s.deriv(0.3, 0.2, 1023, 1023),
            s.deriv(0.3, 0.2, 1, 2),
        )
    });
    // Past the degree in v, a NURBS cylinder's v-partials vanish: its
    // weights do not depend on v (terms with a vanishing partial of the
    // weight are skipped, whose binomials overflow here).
    assert!(d.is_finite() && d.length() < 1e-9, "{d}");
    assert!(e.is_nan(), "{e}");
    assert!(f.is_finite());
}

#[test]
fn subdivision_that_overflows_is_an_error() {
    // Once Ok with infinite positions: a butterfly tension of 8.8e223.
    use casteljau::mesh::subdiv::{Options, Scheme, split4, subdivide};
    use casteljau::mesh::{HalfEdgeMesh, IndexedMesh};
    let m = IndexedMesh::new(
        vec![
            DVec3::splat(7.875),
            DVec3::new(-105.0, 7.875, 8.875),
            DVec3::new(0.0, 0.0, -5.75),
            DVec3::new(0.0, 7.875, 7.875),
        ],
        vec![[3, 1, 0], [2, 3, 0]],
    )
    .unwrap();
    let h = HalfEdgeMesh::new(&m).unwrap();
    let o = Options {
        scheme: Scheme::Butterfly {
            tension: 8.800_114_776_174_644e223,
        },
        levels: 3,
        ..Options::default()
    };
    let r = subdivide(&h, None, &o);
    assert!(matches!(r, Err(Error::NumericOverflow { .. })), "{r:?}");
    // Midpoints of points near the overflow range stay finite.
    let wide = IndexedMesh::new(
        vec![
            DVec3::splat(1.7e308),
            DVec3::new(1.7e308, -1.7e308, 0.0),
            DVec3::new(-1.0, 1.7e308, 1.7e308),
        ],
        vec![[0, 1, 2]],
    )
    .unwrap();
    let s = split4(&HalfEdgeMesh::new(&wide).unwrap()).unwrap();
    assert!(
        s.positions().iter().all(|p| p.is_finite()),
        "{:?}",
        s.positions()
    );
}

#[test]
fn curvature_of_a_steep_surface_is_finite_and_right() {
    use casteljau::surface::curvature::curvature;
    use casteljau::surface::{BezierPatch, ParamSurfaceDeriv};
    // Far outside its domain this height field is so steep that
    // `EG − F²` cancelled to nothing and the curvatures came out infinite.
    let p = BezierPatch::height_field(vec![
        vec![-8.125, 85.230_468_75],
        vec![-8.125, -8.125],
        vec![-8.125, 1.0],
        vec![-8.125, -8.125],
        vec![3.625, -0.375],
    ])
    .unwrap();
    for (u, v) in [(-83.328_125, -0.625), (0.3, 0.6)] {
        let c = curvature(&p, u, v).unwrap();
        assert!(
            [c.gaussian, c.mean, c.principal[0], c.principal[1]]
                .iter()
                .all(|x| x.is_finite()),
            "{c:?}"
        );
        // a graph z = h(u, v): K and H in closed form, with 1 + |∇h|²
        // summed directly
        let mut d = [DVec3::ZERO; 6];
        p.derivs(u, v, 2, &mut d).unwrap();
        let (hu, hv, huu, huv, hvv) = (d[1].z, d[2].z, d[3].z, d[4].z, d[5].z);
        let w = 1.0 + hu * hu + hv * hv;
        let k = (huu * hvv - huv * huv) / (w * w);
        let h = ((1.0 + hv * hv) * huu - 2.0 * hu * hv * huv + (1.0 + hu * hu) * hvv)
            / (2.0 * w * w.sqrt());
        let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-9 * scale;
        assert!(
            close(c.gaussian, k, k.abs().max(c.principal[0].powi(2))),
            "{c:?} vs {k}"
        );
        assert!(
            close(c.mean, h, h.abs().max(c.principal[0].abs())),
            "{c:?} vs {h}"
        );
        assert!(close(
            c.principal[0] * c.principal[1],
            k,
            c.principal[0].powi(2)
        ));
        assert!(c.directions[0].dot(c.directions[1]).abs() < 1e-12);
    }
}

#[test]
fn curve_intersections_out_of_range_are_an_error() {
    use casteljau::curve::intersect::intersect;
    // A degree-ten rational curve with weights of both signs and a
    // coordinate of −1e308 once gave a hit at a NaN point: its derivatives
    // overflow where its points do not.
    let pw = [
        ((-0.875, -0.75), -1e308),
        ((-64.808_593_75, -0.75), -2.875),
        ((101.996_093_75, -1e308), -0.003_906_25),
        ((0.375, 0.375), 0.375),
        ((0.375, 0.375), 0.375),
        ((0.375, 3.875), 0.375),
        ((3.875, 3.875), 3.875),
        ((3.875, 3.875), 3.875),
        ((3.875, 3.875), 3.875),
        ((3.875, 3.875), 0.375),
        ((0.375, 1.625), -6.875),
    ];
    let a = RationalBezierCurve::new(
        pw.iter().map(|((x, y), _)| DVec2::new(*x, *y)).collect(),
        pw.iter().map(|(_, w)| *w).collect(),
    )
    .unwrap();
    let b = RationalBezierCurve::new(
        vec![
            DVec2::splat(4.375),
            DVec2::splat(0.375),
            DVec2::splat(0.375),
        ],
        vec![4.375, 0.375, 0.375],
    )
    .unwrap();
    match terminates(move || intersect(&a, &b, 0.375)) {
        Ok(x) => {
            for h in &x.hits {
                assert!(h.point.is_finite() && h.distance.is_finite(), "{h:?}");
            }
        }
        Err(e) => assert!(matches!(e, Error::NumericOverflow { .. }), "{e:?}"),
    }
}

#[test]
fn gregory_partials_of_huge_order_are_nan_at_once() {
    use casteljau::surface::{BezierPatch, GregoryPatch};
    // Orders near usize::MAX overflowed `a + b` (and would have looped
    // that many times in the blend's partials).
    let net: Vec<Vec<DVec3>> = (0..4)
        .map(|i| {
            (0..4)
                .map(|j| DVec3::new(i as f64, j as f64, ((i * j) % 3) as f64))
                .collect()
        })
        .collect();
    let g = GregoryPatch::from_bicubic(&BezierPatch::new(net).unwrap()).unwrap();
    let d = terminates(move || {
        [
            g.deriv(-79.9375, 0.5, usize::MAX / 2, usize::MAX),
            g.deriv(0.3, 0.6, 1 << 17, 0),
            g.deriv(0.3, 0.6, 1, 1),
        ]
    });
    assert!(d[0].is_nan() && d[1].is_nan(), "{d:?}");
    assert!(d[2].is_finite(), "{d:?}");
}

#[test]
fn trimmed_tessellation_of_a_steep_high_degree_patch_refuses() {
    use casteljau::glam::DVec2;
    use casteljau::surface::BezierPatch;
    use casteljau::surface::trim::{Contour, TrimmedSurface};
    // A 2 × 19 net with a coordinate of 5e120 and subnormal ones: the
    // tolerance cannot be met within the vertex budget. Each sample of the
    // adaptive grid was a de Casteljau run of degree 18, which took
    // seconds to reach the refusal; the grid is now sampled a batch of
    // lines at a time.
    let tiny = 5e-324;
    let mut r0 = vec![
        DVec3::new(-0.519_531_25, 33.0, -64.011_718_75),
        DVec3::new(7.4e-309, -8.625, -8.625),
        DVec3::new(1.8e-284, tiny, tiny),
    ];
    r0.extend(std::iter::repeat_n(DVec3::splat(tiny), 16));
    let r1: Vec<DVec3> = (0..19)
        .map(|k| {
            let z = if k == 15 { 5.16e120 } else { -8.6 };
            DVec3::new(k as f64 * 0.3, (k * k % 7) as f64, z)
        })
        .collect();
    let p = BezierPatch::new(vec![r0, r1]).unwrap();
    let t =
        TrimmedSurface::new(p, Contour::Polyline(vec![DVec2::splat(0.125); 4]), vec![]).unwrap();
    let r = terminates(move || t.tessellate(0.05));
    assert!(matches!(r, Err(Error::TooLarge { .. })), "{r:?}");
}

#[test]
fn inverse_arc_length_integrates_each_step_from_the_nearer_known_end() {
    use casteljau::ParamCurveArclen;
    // A degree-six B-spline whose last points are at 1e300: every step of
    // the search for a length integrated from the start again, each to the
    // panel budget, and the three calls took over ten seconds.
    let mut p = vec![DVec2::splat(-0.003_906_25); 7];
    p.extend([
        DVec2::new(-0.003_906_25, -4.625),
        DVec2::new(-5.0, 7.125),
        DVec2::new(7.125, 1e300),
        DVec2::splat(1e300),
    ]);
    let t = KnotVector::clamped(p.len(), 6, 0.0, 1.0).unwrap();
    let c = BSplineCurve::new(t, p).unwrap();
    let d = c.domain();
    let (u, w, x) = terminates(move || {
        (
            param_at_length(&c, 110.796_875, 100.429_687_5, 2.75, 11.042_968_75),
            c.inv_arclen(7.125, 0.625),
            c.inv_arclen(7.125, 7.125),
        )
    });
    assert!(u.is_err() || u.is_ok_and(|u| (100.429_687_5..=110.796_875).contains(&u)));
    for r in [w, x] {
        let u = r.unwrap();
        assert!(d.contains(u), "{u}");
    }
}

#[test]
fn arc_length_samples_far_outside_a_high_degree_curve_are_quick_to_refuse() {
    // Far outside its domain a degree-17 B-spline is rounding noise of
    // size 1e9 on lengths of 1e17: no panel of the quadrature converges.
    // Each integral took 2^16 panels to give up, and the sampling ran one
    // search per sample from the start; now an integral gives up after
    // 2^12 panels and the samples share one chain and one budget.
    let h = DVec2::splat(0.125);
    let (a, b) = (DVec2::new(1.0, -6.875), DVec2::new(1.0, 8.375));
    let mut p = vec![h; 7];
    p.extend([a, b, h, h, h, a, b, DVec2::new(89.347_656_25, 1.0), h]);
    p.extend([
        DVec2::new(-0.003_906_25, 0.125),
        h,
        DVec2::new(0.125, -5.375),
    ]);
    p.push(DVec2::new(25.160_156_25, 3.125));
    let t = KnotVector::clamped(p.len(), 17, 0.0, 1.0).unwrap();
    let c = BSplineCurve::new(t, p).unwrap();
    let r = terminates(move || sample_by_arc_length(&c, -0.996_093_75, 7.875, 20, 6.375));
    match r {
        Ok(us) => assert!(us.windows(2).all(|w| w[0] <= w[1]), "{us:?}"),
        Err(e) => assert!(matches!(e, Error::ToleranceTooSmall { .. }), "{e:?}"),
    }
}

#[test]
fn arc_length_near_an_almost_vanishing_speed_meets_its_tolerance() {
    // The speed of this quadratic almost vanishes near t = 0.48 (a complex
    // zero 0.02 away): the Gauss estimates of a panel and of its halves
    // agreed by chance while both were 2.9e-9 off, and the length came back
    // that far from the truth for tolerances down to 1e-10. A random
    // proptest case found it; the quarters must now agree too.
    let c = BezierCurve::new(vec![
        DVec2::new(3.715_069_492_658_786_4, 4.105_361_375_337_42),
        DVec2::new(-1.715_769_495_376_898, 1.264_065_267_180_421_3),
        DVec2::new(4.355_718_911_757_23, 3.820_475_476_260_156),
    ])
    .unwrap();
    let truth = arc_length(&c, 0.0, 1.0, 1e-14).unwrap();
    for tol in [1e-6, 1e-8, 1e-10] {
        let l = arc_length(&c, 0.0, 1.0, tol).unwrap();
        assert!((l - truth).abs() <= tol, "{tol:e}: {l} vs {truth}");
        let parts = arc_length(&c, 0.0, 0.1, tol / 2.0).unwrap()
            + arc_length(&c, 0.1, 1.0, tol / 2.0).unwrap();
        assert!((parts - truth).abs() <= tol, "{tol:e}: {parts} vs {truth}");
    }
}

#[test]
fn a_grid_on_a_surface_degenerate_everywhere_is_quick_and_has_unit_normals() {
    use casteljau::surface::NurbsSurface;
    use casteljau::surface::tessellate::tessellate_grid;
    // A cylinder of subnormal radius: its partials around vanish in the
    // quotient rule everywhere, and every vertex of a 22 × 65536 grid
    // looked for a limit normal (two second-order evaluations, which fail
    // too): over ten seconds. The limits are now sought for at most two
    // rows, two columns and 64 points' worth of vertices.
    let s = NurbsSurface::cylinder(7.416_912_861_690_67e-309, -1.25).unwrap();
    let m = terminates(move || tessellate_grid(&s, 22, 4096)).unwrap();
    assert_eq!(m.positions.len(), 23 * 4097);
    assert!(m.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-12));
}

/// A degree-32 rational curve whose first twelve control points coincide
/// (the first with a weight 23,000 times the others'), so that it stands on
/// one point, to rounding, over its first hundredth, then runs through
/// clusters of equal points.
fn curve_that_dwells_on_a_point() -> casteljau::RationalBezierSpline<DVec2> {
    let (a, f, t) = (-0.00390625, -5.875, -0.375);
    let mut pw = vec![(DVec2::new(a, a), -90.00390625)];
    pw.extend([(DVec2::new(a, a), a); 11]);
    pw.push((DVec2::new(a, -0.45703125), a));
    pw.push((DVec2::new(a, f), f));
    pw.extend([(DVec2::new(f, f), f); 5]);
    pw.push((DVec2::new(41.16015625, f), f));
    pw.extend([(DVec2::new(t, t), t); 2]);
    pw.extend([(DVec2::new(f, f), f); 7]);
    pw.push((DVec2::new(f, 45.17578125), a));
    pw.push((DVec2::new(58.54296875, -100.00390625), t));
    pw.push((DVec2::new(-0.5, -8.375), t));
    pw.push((DVec2::new(1.0, -6.875), -5.375));
    let (p, w): (Vec<_>, Vec<_>) = pw.into_iter().unzip();
    let c = RationalBezierCurve::new(p, w).unwrap();
    casteljau::RationalBezierSpline::new(vec![c]).unwrap()
}

#[test]
fn self_intersections_of_a_curve_that_dwells_on_a_point_are_few_and_real() {
    // The stretch where the curve stands still used to be cut into 640
    // parts of width 2^-16, whose 200,000 pairs took two minutes in a
    // release build and gave 647 hits; it is one part now. Every hit must
    // be a point where the curve meets itself.
    for accuracy in [0.60546875, 1e-9] {
        let c = curve_that_dwells_on_a_point();
        let x = terminates(move || self_intersections(&c, accuracy).unwrap());
        assert!(x.hits.len() <= 4, "{} hits", x.hits.len());
        let c = curve_that_dwells_on_a_point();
        for h in &x.hits {
            let gap = (c.eval(h.s) - c.eval(h.t)).length();
            assert!(h.s < h.t && (0.0..=1.0).contains(&h.s) && (0.0..=1.0).contains(&h.t));
            assert!(
                gap <= 1e-9 && gap <= 2.0 * h.distance + 1e-15,
                "{h:?}: the curves are {gap} apart"
            );
        }
        for o in &x.overlaps {
            assert!(o.s.start() >= 0.0 && o.s.end() <= 1.0);
        }
    }
}

#[test]
fn monomial_form_of_a_degree_1061_curve_takes_quadratic_time() {
    // A chain of elevations gave a curve of degree 1061 whose monomial
    // form was built through the (n + 1)³ matrix: 20 s in the fuzz build.
    // The conversions take O(n²) now, and the matrix has a work bound.
    let n = 3000;
    let p = DVec2::new(-5.125, -6.5);
    let c = BezierCurve::new(vec![p; n + 1])
        .unwrap()
        .with_domain(Interval::new(2.0, 5.0).unwrap());
    let m = terminates(move || c.to_monomial().unwrap());
    assert_eq!(m.coeffs()[0], p);
    assert!(m.coeffs()[1..].iter().all(|a| *a == DVec2::ZERO));
    let back = terminates(move || {
        BezierCurve::from_monomial(&m, Interval::new(2.0, 5.0).unwrap()).unwrap()
    });
    assert_eq!(back.degree(), n);
    assert!(back.points().iter().all(|q| *q == p));
    // a line of degree 30 keeps its two coefficients, and its values
    let line: Vec<f64> = (0..=30).map(|i| i as f64 / 30.0).collect();
    let m = terminates(move || BezierCurve::new(line).unwrap().to_monomial().unwrap());
    assert!((m.coeffs()[1] - 1.0).abs() < 1e-9 && m.coeffs()[0] == 0.0);
    for u in [0.25, 0.5, 0.75] {
        assert!((m.eval(u) - u).abs() < 1e-9, "{u}: {}", m.eval(u));
    }
    for big in [406, 5000, usize::MAX] {
        let e = casteljau::poly::bernstein_to_monomial(big, Interval::UNIT).unwrap_err();
        assert!(matches!(e, Error::TooLarge { .. }), "{e:?}");
        let e = casteljau::poly::monomial_to_bernstein(big, Interval::UNIT).unwrap_err();
        assert!(matches!(e, Error::TooLarge { .. }), "{e:?}");
    }
    let nodes: Vec<f64> = (0..407).map(|i| i as f64).collect();
    let e = casteljau::poly::lagrange_to_monomial(&nodes).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. }), "{e:?}");
    let e = casteljau::poly::lagrange_to_bernstein(&nodes, Interval::UNIT).unwrap_err();
    assert!(matches!(e, Error::TooLarge { .. }), "{e:?}");
    assert!(casteljau::poly::bernstein_to_monomial(40, Interval::UNIT).is_ok());
}

#[test]
fn fit_to_a_zero_tolerance_of_a_thousand_points_takes_few_rounds() {
    // 1009 points of degree 15 at tolerance 0 inserted one knot per round,
    // each round two least-squares fits: about two thousand fits, 14 s in
    // the fuzz build. Every span holding a point off the curve is split in
    // one round now, so the spans double each round.
    let x: Vec<f64> = (0..1009).map(|i| i as f64 / 1008.0).collect();
    let y: Vec<DVec2> = (0..1009)
        .map(|i| DVec2::new((0.037 * i as f64).sin(), (i % 7) as f64))
        .collect();
    let r = terminates(move || casteljau::curve::bspline::fit_to_tolerance(&y, &x, 15, 0.0));
    match r {
        Ok(f) => assert_eq!(f.max_residual, 0.0),
        Err(Error::ToleranceNotMet { achieved }) => assert!(achieved.is_finite() && achieved > 0.0),
        Err(e) => panic!("{e:?}"),
    }
}

#[test]
fn shapes_with_bad_radii_or_huge_counts_are_refused() {
    // Once a panic (a torus of NaN radius failed the mesh's own check) and
    // an allocation without end (a disc of usize::MAX rings).
    use casteljau::mesh::shapes;
    for (big, small) in [
        (f64::NAN, 0.5),
        (2.0, f64::INFINITY),
        (1.0, 2.0),
        (2.0, 0.0),
        (1.5e308, 1e308),
    ] {
        let e = shapes::torus(8, 8, big, small).unwrap_err();
        assert!(
            matches!(e, Error::ParameterOutOfRange { .. }),
            "{big} {small}: {e:?}"
        );
    }
    let huge = [
        shapes::torus(usize::MAX, 8, 2.0, 0.5),
        shapes::torus(1 << 13, 1 << 12, 2.0, 0.5),
        shapes::disc(usize::MAX, 3),
        shapes::cylinder(usize::MAX, usize::MAX),
        shapes::mobius(usize::MAX),
    ];
    for r in huge {
        assert!(matches!(r, Err(Error::TooLarge { .. })), "{r:?}");
    }
    assert_eq!(shapes::mobius(0).unwrap().triangles().len(), 6);
}

#[test]
fn a_matrix_of_many_rows_and_no_columns_is_applied_without_an_abort() {
    // {"rows":1500150990,"cols":0,"data":[]} was a valid empty matrix, and
    // `apply` collected its 1.5e9 results: an allocation failure that
    // aborted the process. Sides are at most MAX_MATRIX_SIDE now, and the
    // results are reserved fallibly; `inverse` returned a matrix for a
    // matrix that is not square.
    for rows in [
        1_500_150_990,
        usize::MAX / 8,
        casteljau::MAX_MATRIX_SIDE + 1,
    ] {
        let json = format!(r#"{{"rows":{rows},"cols":0,"data":[]}}"#);
        assert!(serde_json::from_str::<Matrix>(&json).is_err(), "{json}");
        assert!(matches!(
            Matrix::from_rows(rows, 0, vec![]),
            Err(Error::TooLarge { .. })
        ));
    }
    let m: Matrix = serde_json::from_str(r#"{"rows":3,"cols":0,"data":[]}"#).unwrap();
    assert!(matches!(m.inverse(), Err(Error::LengthMismatch { .. })));
    assert_eq!(m.apply::<f64>(&[]).unwrap(), vec![0.0; 3]);
    // the inverse is one elimination, O(n³): a 300 × 300 matrix at once
    let n = 300;
    let data: Vec<f64> = (0..n * n)
        .map(|k| {
            if k % (n + 1) == 0 {
                4.0
            } else {
                ((k * 7919) % 13) as f64 / 13.0 - 0.5
            }
        })
        .collect();
    let a = Matrix::from_rows(n, n, data).unwrap();
    let inv = terminates(move || a.inverse()).unwrap();
    let a = Matrix::from_rows(
        n,
        n,
        (0..n * n)
            .map(|k| {
                if k % (n + 1) == 0 {
                    4.0
                } else {
                    ((k * 7919) % 13) as f64 / 13.0 - 0.5
                }
            })
            .collect(),
    )
    .unwrap();
    let id = a.mul(&inv).unwrap();
    for r in 0..n {
        for c in 0..n {
            let want = if r == c { 1.0 } else { 0.0 };
            assert!(
                (id.get(r, c) - want).abs() < 1e-12,
                "({r}, {c}): {}",
                id.get(r, c)
            );
        }
    }
}

/// An OBJ texture coordinate of 4e70 (finite in f64) was written to GLB
/// as an `f32` infinity, a file that its own reader refuses; normals
/// likewise. Writing now refuses every value beyond `f32`.
#[test]
fn glb_of_texture_coordinates_beyond_f32_is_refused_on_writing() {
    use casteljau::mesh::io::{read_gltf, read_obj, write_glb};
    let tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (rest, what) in [
        ("vt 51 4e70\nvt 0 0\nvt 1 1\nf 1/1 2/2 3/3\n", "texture"),
        ("vn 51 4e70 0\nf 1//1 2//1 3//1\n", "normals"),
    ] {
        let m = read_obj(format!("{tri}{rest}").as_bytes()).unwrap().mesh;
        assert!(matches!(
            write_glb(&m),
            Err(casteljau::Error::NumericOverflow { what: w }) if w.contains(what)
        ));
    }
    // at the edge of f32 the file is written and reads back
    let obj = format!("{tri}vt 3.4e38 0\nvt 0 0\nvt 1 1\nf 1/1 2/2 3/3\n");
    let m = read_obj(obj.as_bytes()).unwrap().mesh;
    assert!(m.uvs().is_some());
    let back = read_gltf(&write_glb(&m).unwrap()).unwrap().mesh;
    assert_eq!(back.triangles().len(), 1);
}

/// The blossom of a B-spline whose points are near the end of the f64
/// range, at an argument of 1.8e308, returned `Ok(NaN)`; it is an
/// overflow error now, and a blossom in range stays exact.
#[test]
fn bspline_blossom_that_overflows_is_an_error() {
    let c = BSplineCurve::new(
        KnotVector::clamped(2, 1, 0.0, 1.0).unwrap(),
        vec![DVec2::new(f64::MAX, -1e308), DVec2::new(-1e308, f64::MAX)],
    )
    .unwrap();
    assert!(matches!(
        c.blossom(0.5, &[f64::MAX]),
        Err(casteljau::Error::NumericOverflow { .. })
    ));
    let c = BSplineCurve::new(
        KnotVector::clamped(2, 1, 0.0, 1.0).unwrap(),
        vec![DVec2::ZERO, DVec2::new(2.0, 4.0)],
    )
    .unwrap();
    assert_eq!(c.blossom(0.5, &[0.25]).unwrap(), DVec2::new(0.5, 1.0));
}
