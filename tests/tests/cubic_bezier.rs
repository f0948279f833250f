//! The fixed-size cubic against the any-degree Bézier curve: the same
//! curve, the same capabilities, the same refusals.

use casteljau::glam::DVec2;
use casteljau::prelude::*;
use casteljau::{BezierCurve, CubicBezier, Error};
use proptest::prelude::*;

fn point() -> impl Strategy<Value = DVec2> {
    (-10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}

fn close(a: DVec2, b: DVec2, scale: f64) -> bool {
    (a - b).length() <= 1e-13 * (1.0 + scale)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn agrees_with_the_any_degree_curve(
        p in [point(), point(), point(), point()],
        ts in prop::collection::vec(-0.5..1.5f64, 1..40),
        k in 0usize..6,
    ) {
        let fixed = CubicBezier::new(p).unwrap();
        let general = BezierCurve::new(p.to_vec()).unwrap();
        let scale = p.iter().map(|q| q.length()).fold(0.0, f64::max);
        // the batches are the same Bernstein sum: the same bits
        let (mut a, mut b) = (vec![DVec2::ZERO; ts.len()], vec![DVec2::ZERO; ts.len()]);
        fixed.eval_many(&ts, &mut a).unwrap();
        general.eval_many(&ts, &mut b).unwrap();
        prop_assert_eq!(&a, &b);
        for &t in &ts {
            prop_assert_eq!(fixed.eval(t), a[ts.iter().position(|&s| s == t).unwrap()]);
            // de Casteljau agrees to rounding (scaled by the extrapolation)
            let grow = (1.0 + t.abs()).powi(3);
            prop_assert!(close(fixed.eval(t), general.eval(t), scale * grow));
            prop_assert!(close(fixed.deriv(t, k), general.deriv(t, k), 8.0 * scale * grow));
        }
        prop_assert_eq!(fixed.eval(0.0), p[0]);
        prop_assert_eq!(fixed.eval(1.0), p[3]);
    }

    #[test]
    fn subdivision_is_de_casteljau(p in [point(), point(), point(), point()], t in 0.01..0.99f64) {
        let fixed = CubicBezier::new(p).unwrap();
        let (l, r) = fixed.subdivide(t).unwrap();
        let (gl, gr) = BezierCurve::new(p.to_vec()).unwrap().subdivide(t).unwrap();
        prop_assert_eq!(&l.points()[..], gl.points());
        prop_assert_eq!(&r.points()[..], gr.points());
        prop_assert_eq!(l.points()[3], r.points()[0]);
        prop_assert_eq!(*fixed.reverse().points(), [p[3], p[2], p[1], p[0]]);
    }

    #[test]
    fn capabilities_match_the_any_degree_curve(p in [point(), point(), point(), point()]) {
        let fixed = CubicBezier::new(p).unwrap();
        let general = BezierCurve::new(p.to_vec()).unwrap();
        let scale = p.iter().map(|q| q.length()).fold(0.0, f64::max);
        let (la, lb) = (fixed.arclen(1e-10).unwrap(), general.arclen(1e-10).unwrap());
        prop_assert!((la - lb).abs() <= 1e-12 * (1.0 + lb));
        prop_assert_eq!(fixed.flatten(1e-3).unwrap(), general.flatten(1e-3).unwrap());
        let (ba, bb) = (fixed.bounding_box().unwrap(), general.bounding_box().unwrap());
        prop_assert!(close(ba.min, bb.min, scale) && close(ba.max, bb.max, scale));
        let q = DVec2::new(0.5, -0.25);
        let (na, nb) = (fixed.nearest(q, 1e-12).unwrap(), general.nearest(q, 1e-12).unwrap());
        prop_assert!((na.distance - nb.distance).abs() <= 1e-9 * (1.0 + scale));
    }
}

#[test]
fn conversions_keep_the_points() {
    let p = [
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(2.0, 0.0),
    ];
    let c = CubicBezier::new(p).unwrap();
    let g: BezierCurve<DVec2> = c.into();
    assert_eq!(g.points(), &p);
    assert_eq!(CubicBezier::try_from(&g).unwrap(), c);
    assert_eq!(<[DVec2; 4]>::from(c), p);
    assert_eq!(CubicBezier::try_from(p).unwrap(), c);
    assert_eq!(ParamCurve::domain(&c), casteljau::Interval::UNIT);
}

#[test]
fn bad_input_is_refused() {
    let ok = [DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ONE];
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut p = ok;
        p[2].y = bad;
        assert!(matches!(CubicBezier::new(p), Err(Error::NonFinite { .. })));
        assert!(CubicBezier::try_from(p).is_err());
    }
    let c = CubicBezier::new(ok).unwrap();
    let quadratic = BezierCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap();
    assert!(matches!(
        CubicBezier::try_from(&quadratic),
        Err(Error::LengthMismatch {
            expected: 4,
            got: 3,
            ..
        })
    ));
    let mut out = [DVec2::ZERO; 2];
    assert!(matches!(
        c.eval_many(&[0.5], &mut out),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        c.eval_many(&[0.5, f64::NAN], &mut out),
        Err(Error::NonFinite { index: Some(1), .. })
    ));
    assert!(c.eval_checked(f64::NAN).is_err());
    assert!(matches!(
        c.eval_checked(1e300),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(c.eval(f64::NAN).is_nan());
    for t in [0.0, 1.0, -0.5, 2.0, f64::NAN] {
        assert!(c.subdivide(t).is_err(), "t = {t}");
    }
    // extrapolation is allowed in the batch and reported only on overflow
    assert!(c.eval_many(&[-1.0, 2.0], &mut out).is_ok());
    assert!(matches!(
        c.eval_many(&[0.0, 1e300], &mut out),
        Err(Error::NumericOverflow { .. })
    ));
    // degenerate: all points equal
    let dot = CubicBezier::new([DVec2::ONE; 4]).unwrap();
    assert!((dot.eval(0.3) - DVec2::ONE).length() <= 4.0 * f64::EPSILON); // weights sum to 1 to rounding
    assert_eq!(dot.deriv(0.3, 1), DVec2::ZERO);
    assert_eq!(dot.flatten(1e-3).unwrap().first(), Some(&DVec2::ONE));
    assert_eq!(
        dot.flatten_geometric(1e-3).unwrap(),
        vec![DVec2::ONE, DVec2::ONE]
    );
}

#[test]
fn huge_coordinates_do_not_overflow_inside_the_interval() {
    let big = 1.7e308;
    let c = CubicBezier::new([big, -big, big, -big]).unwrap();
    let ts: Vec<f64> = (0..=10).map(|k| f64::from(k) / 10.0).collect();
    let mut out = vec![0.0; ts.len()];
    c.eval_many(&ts, &mut out).unwrap();
    assert!(out.iter().all(|v| v.is_finite()));
}
