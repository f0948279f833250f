//! The numeric examples of lecture ch. 5 and chapter §6.15 (rational
//! curves, conics, NURBS) as tests, with the corrected values where the
//! texts err.

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

use casteljau::curve::conic::{ImplicitConic, circle, circular_arc};
use casteljau::curve::nurbs::NurbsCurve;
use casteljau::curve::rational::ConicType;
use casteljau::curve::rational_spline::rational_c1_join_point;
use casteljau::glam::DVec2;
use casteljau::{BezierCurve, RationalBezierCurve};
use casteljau_tests::{assert_all_close, assert_close, v2};

fn quarter(w1: f64) -> RationalBezierCurve<DVec2> {
    RationalBezierCurve::new(
        vec![v2(1.0, 0.0), v2(1.0, 1.0), v2(0.0, 1.0)],
        vec![1.0, w1, 1.0],
    )
    .unwrap()
}

#[test]
fn l2338_conic_segment_of_the_unit_circle() {
    let g = ImplicitConic::new(1.0, 0.0, 1.0, 0.0, 0.0, -1.0).unwrap();
    let q = g.segment(v2(1.0, 0.0), v2(0.0, 1.0)).unwrap();
    assert_eq!(q.points()[1], v2(1.0, 1.0));
    assert_close(q.weights()[1], FRAC_1_SQRT_2, 1e-15);
    for u in [0.1, 0.25, 0.5, 0.9] {
        assert_close(q.eval(u).length(), 1.0, 1e-15);
    }
    assert_close(q.eval(0.5), v2(FRAC_1_SQRT_2, FRAC_1_SQRT_2), 1e-15);
}

#[test]
fn l2362_arc_weight_is_cos_half_the_central_angle() {
    // 120° arc: w1 = cos 60° = ½. The chapter's cos(α/2) with α the angle at b1 (60°)
    // gives cos 30° and misses the circle (L1129): x² + y² = 43 − 24√3 at t = ½.
    let q = circular_arc(DVec2::ZERO, 1.0, 0.0, 2.0 * PI / 3.0).unwrap();
    assert_close(q.weights()[1], 0.5, 1e-15);
    assert_close(q.points()[1], v2(1.0, (PI / 3.0).tan()), 1e-15);
    for k in 0..=16 {
        assert_close(q.eval(k as f64 / 16.0).length(), 1.0, 1e-15);
    }
    let wrong =
        RationalBezierCurve::new(q.points().to_vec(), vec![1.0, (PI / 6.0).cos(), 1.0]).unwrap();
    assert_close(
        wrong.eval(0.5).length_squared(),
        43.0 - 24.0 * 3f64.sqrt(),
        1e-13,
    );
}

#[test]
fn l2296_corrected_determinant_classifies_the_quadratic() {
    // (5.6) in (ζ, η): ζ² + η² + (2 − 4w1²)ζη − 2ζ − 2η + 1 = 0, quadratic part
    // determinant 1 − (1 − 2w1²)² = 4w1²(1 − w1²) (L2296 prints 4w1²(1 − w1)²).
    for (w1, det, kind) in [
        (0.5, 0.75, ConicType::Ellipse),
        (1.0, 0.0, ConicType::Parabola),
        (2.0, -48.0, ConicType::Hyperbola),
    ] {
        let b = 2.0 - 4.0 * w1 * w1;
        assert_close(1.0 - b * b / 4.0, det, 1e-15);
        assert_close(4.0 * w1 * w1 * (1.0 - w1 * w1), det, 1e-15);
        let g = ImplicitConic::new(1.0, b, 1.0, -2.0, -2.0, 1.0).unwrap();
        assert_eq!(g.classify().unwrap(), kind);
        assert_eq!(ConicType::of_weights(1.0, w1, 1.0).unwrap(), kind);
        // the rational quadratic on b0 = (1,0), b1 = (0,0), b2 = (0,1) satisfies (5.6)
        let q = RationalBezierCurve::new(
            vec![v2(1.0, 0.0), v2(0.0, 0.0), v2(0.0, 1.0)],
            vec![1.0, w1, 1.0],
        )
        .unwrap();
        assert_eq!(q.conic_type().unwrap(), kind);
        for u in [0.1, 0.4, 0.8] {
            assert!(g.value(q.eval(u)).abs() < 1e-14);
        }
    }
}

#[test]
fn l2366_full_circle_from_four_quadratics() {
    // L2368 lists 11 garbled entries; the 9 points are these, weights 1 and 1/√2.
    let c = circle(DVec2::ZERO, 1.0, 4).unwrap();
    let mut pts = Vec::new();
    for (i, s) in c.segments().iter().enumerate() {
        pts.extend_from_slice(&s.points()[usize::from(i > 0)..]);
        assert_close(s.weights()[1], FRAC_1_SQRT_2, 1e-15);
    }
    let want = [
        (1.0, 0.0),
        (1.0, 1.0),
        (0.0, 1.0),
        (-1.0, 1.0),
        (-1.0, 0.0),
        (-1.0, -1.0),
        (0.0, -1.0),
        (1.0, -1.0),
        (1.0, 0.0),
    ];
    assert_all_close(&pts, &want.map(|(x, y)| v2(x, y)), 1e-15);
    for j in 0..3 {
        assert!(c.is_c1(j, 1e-13).unwrap());
    }
    // Thm 5.4 (5.7): the join (1,0) divides (1,−1)(1,1) in the ratio v1 : w_{n−1}
    let p =
        rational_c1_join_point(v2(1.0, -1.0), v2(1.0, 1.0), FRAC_1_SQRT_2, FRAC_1_SQRT_2).unwrap();
    assert_eq!(p, v2(1.0, 0.0));
    // the same circle as one NURBS
    let n = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    for k in 0..=40 {
        assert_close(n.eval(k as f64 / 40.0).length(), 1.0, 1e-15);
    }
}

#[test]
fn chapter_l1123_rational_circle_and_the_parabola_erratum() {
    let c = RationalBezierCurve::new(
        vec![v2(1.0, 0.0), v2(1.0, 1.0), v2(0.0, 1.0)],
        vec![1.0, 1.0, 2.0],
    )
    .unwrap();
    for t in [0.0, 0.2, 0.5, 0.75, 1.0] {
        let want = v2((1.0 - t * t) / (1.0 + t * t), 2.0 * t / (1.0 + t * t));
        assert_close(c.eval(t), want, 1e-15);
    }
    assert_close(c.eval(0.5), v2(0.6, 0.8), 1e-15);
    assert_eq!(c.eval(1.0), v2(0.0, 1.0));
    // all weights 1: the polynomial parabola (1 − t², 2t − t²); L1123 prints (1 − t², 2t(1 − t))
    let p = quarter(1.0);
    let b = BezierCurve::new(p.points().to_vec()).unwrap();
    for t in [0.3, 0.6] {
        assert_close(p.eval(t), v2(1.0 - t * t, 2.0 * t - t * t), 1e-15);
        assert_close(p.eval(t), b.eval(t), 1e-15);
        assert!((p.eval(t).y - 2.0 * t * (1.0 - t)).abs() > 1e-3);
    }
}

#[test]
fn chapter_l1140_weight_sweep_pulls_towards_p1() {
    // P(½) = ((1 + 2w1)/(2(1 + w1)), same); the limit w1 → ∞ is P1 (lecture Thm 5.1.5)
    for (w1, v) in [(0.5, 2.0 / 3.0), (1.0, 0.75), (2.0, 5.0 / 6.0), (4.0, 0.9)] {
        assert_close(quarter(w1).eval(0.5), v2(v, v), 1e-15);
    }
    let far = quarter(1e12).eval(0.5);
    assert!((far - v2(1.0, 1.0)).length() < 1e-11);
    // the quarter circle: w1 = √2/2, P(½) = (√2/2, √2/2)
    assert_close(
        quarter(FRAC_1_SQRT_2).eval(0.5),
        v2(FRAC_1_SQRT_2, FRAC_1_SQRT_2),
        1e-15,
    );
    let arc = circular_arc(DVec2::ZERO, 1.0, 0.0, FRAC_PI_2).unwrap();
    assert_close(arc.eval(0.5), v2(FRAC_1_SQRT_2, FRAC_1_SQRT_2), 1e-15);
}

#[test]
fn l2176_weight_theorem() {
    let c = RationalBezierCurve::new(
        vec![v2(0.0, 0.0), v2(1.0, 2.0), v2(3.0, 2.0), v2(4.0, 0.0)],
        vec![1.0, 3.0, 0.5, 2.0],
    )
    .unwrap();
    // (2) a common factor does not change the curve
    let s = c.scale_weights(-7.5).unwrap();
    // (3) w_i → c^i w_i keeps the point set: the standard form traces the same curve
    let f = c.standard_form().unwrap();
    assert_close(f.weights()[0], 1.0, 1e-15);
    assert_close(f.weights()[3], 1.0, 1e-15);
    for k in 0..=10 {
        let u = k as f64 / 10.0;
        assert_close(s.eval(u), c.eval(u), 1e-14);
        // each point of the standard form lies on the original curve: find it by its x
        let p = f.eval(u);
        let hits = c.hyperplane_crossing_params(p.x);
        assert!(
            hits.iter().any(|&t| (c.eval(t) - p).length() < 1e-9),
            "{p:?}"
        );
    }
    // (4) raising w1 pulls the curve towards b1
    let mut w = c.weights().to_vec();
    w[1] = 10.0;
    let pulled = RationalBezierCurve::new(c.points().to_vec(), w).unwrap();
    assert!((pulled.eval(0.4) - c.points()[1]).length() < (c.eval(0.4) - c.points()[1]).length());
}

/// Parameters where the curve's x equals `x` (a helper for the point-set test).
trait Crossing {
    fn hyperplane_crossing_params(&self, x: f64) -> Vec<f64>;
}

impl Crossing for RationalBezierCurve<DVec2> {
    fn hyperplane_crossing_params(&self, x: f64) -> Vec<f64> {
        // x(u) = x  ⇔  Σ w_i (x_i − x) B_i = 0
        let coeffs: Vec<f64> = self
            .points()
            .iter()
            .zip(self.weights())
            .map(|(p, w)| w * (p.x - x))
            .collect();
        casteljau::curve::bezier::bernstein_roots(&coeffs, 1e-14).unwrap_or_default()
    }
}
