//! The numeric examples of lecture ch. 6 (differential geometry of curves)
//! as tests, with the corrected values where the text errs.

use casteljau::curve::arclen::{arc_length, param_at_length, sample_by_arc_length};
use casteljau::curve::conic::ellipse;
use casteljau::curve::frame::{
    curvature_comb, g2_a_frame, geometric_continuity, planar_frame, rotation_minimizing_frames,
    space_frame,
};
use casteljau::curve::nurbs::NurbsCurve;
use casteljau::glam::{DVec2, DVec3};
use casteljau::prelude::*;
use casteljau::{BezierCurve, BezierSpline, Error, Interval};
use casteljau_tests::{assert_close, v2, v3};

/// The helix (r cos u, r sin u, Z u) with exact derivatives (lecture L2622-L2643).
struct Helix {
    r: f64,
    z: f64,
}

impl ParamCurve for Helix {
    type Point = DVec3;
    fn domain(&self) -> Interval {
        Interval::new(0.0, 10.0).unwrap()
    }
    fn eval(&self, u: f64) -> DVec3 {
        v3(self.r * u.cos(), self.r * u.sin(), self.z * u)
    }
}

impl ParamCurveDeriv for Helix {
    fn deriv(&self, u: f64, k: usize) -> DVec3 {
        let (s, c) = u.sin_cos();
        match k % 4 {
            _ if k == 0 => self.eval(u),
            1 => v3(-self.r * s, self.r * c, if k == 1 { self.z } else { 0.0 }),
            2 => v3(-self.r * c, -self.r * s, 0.0),
            3 => v3(self.r * s, -self.r * c, 0.0),
            _ => v3(self.r * c, self.r * s, 0.0),
        }
    }
}

#[test]
fn l2622_helix_curvature_and_torsion() {
    // r = 2, Z = ½: κ = r/(r² + Z²) = 8/17, τ = Z/(r² + Z²) = 2/17; e2 = (−cos u, −sin u, 0)
    // (L2639 writes e2 = e1 × e3; by the definition it is e3 × e1)
    let h = Helix { r: 2.0, z: 0.5 };
    for u in [0.0, 0.7, 2.0, 5.5] {
        let f = space_frame(&h, u).unwrap();
        assert_close(f.curvature, 8.0 / 17.0, 1e-15);
        assert_close(f.torsion, 2.0 / 17.0, 1e-15);
        let n = (4.0f64 + 0.25).sqrt();
        assert_close(f.tangent, v3(-2.0 * u.sin(), 2.0 * u.cos(), 0.5) / n, 1e-15);
        assert_close(
            f.binormal,
            v3(0.5 * u.sin(), -0.5 * u.cos(), 2.0) / n,
            1e-15,
        );
        assert_close(f.normal, v3(-u.cos(), -u.sin(), 0.0), 1e-15);
    }
}

#[test]
fn l2543_ellipse_curvature() {
    // κ = ab/(a² sin²u + b² cos²u)^{3/2}; a = 3, b = 2, u = 0.7 → 0.400703391821629 (derived)
    let e = ellipse(DVec2::ZERO, 3.0, 2.0, 0.0).unwrap();
    let target = v2(3.0 * 0.7f64.cos(), 2.0 * 0.7f64.sin());
    // the rational ellipse is parametrized differently: find the parameter of that point
    let angle = |t: f64| {
        let p = e.eval(t);
        (p.y / 2.0).atan2(p.x / 3.0)
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if angle(m) < 0.7 { lo = m } else { hi = m }
    }
    let t = 0.5 * (lo + hi);
    assert_close(e.eval(t), target, 1e-14);
    let f = planar_frame(&e, t).unwrap();
    assert_close(f.curvature, 0.400703391821629, 1e-13);
    let s = (9.0 * 0.7f64.sin().powi(2) + 4.0 * 0.7f64.cos().powi(2)).powf(1.5);
    assert_close(f.curvature, 6.0 / s, 1e-13);
}

#[test]
fn l2472_arc_length_of_a_circle() {
    // ℓ = 2πr to the accuracy asked (lecture L2472-L2477)
    let c = NurbsCurve::circle(v2(1.0, 1.0), 3.0).unwrap();
    for tol in [1e-4, 1e-8, 1e-12] {
        let l = arc_length(&c, 0.0, 1.0, tol).unwrap();
        assert!(
            (l - 6.0 * std::f64::consts::PI).abs() <= tol,
            "{l} at {tol}"
        );
    }
    // arc-length parametrization: equal steps of length
    let u = sample_by_arc_length(&c, 0.0, 1.0, 9, 1e-12).unwrap();
    for w in u.windows(2) {
        let piece = arc_length(&c, w[0], w[1], 1e-12).unwrap();
        assert_close(piece, 6.0 * std::f64::consts::PI / 8.0, 1e-10);
    }
    let h = param_at_length(&c, 0.0, 1.0, 3.0 * std::f64::consts::PI, 1e-12).unwrap();
    assert_close(c.eval(h), v2(-2.0, 1.0), 1e-10);
}

#[test]
fn l2450_equivalent_parametrizations() {
    // F̃(u) = (4u, 2u) on [0, ½] and F(v) = (2v, v) on [0, 1], φ = 2u
    let f = BezierCurve::new(vec![v2(0.0, 0.0), v2(2.0, 1.0)]).unwrap();
    let ft = BezierCurve::with_interval(
        vec![v2(0.0, 0.0), v2(2.0, 1.0)],
        Interval::new(0.0, 0.5).unwrap(),
    )
    .unwrap();
    assert!(ft.is_equivalent_to(&f, 1e-15).unwrap());
    assert_eq!(ft.eval(0.25), v2(1.0, 0.5));
    // a non-affine monotone φ gives the same point set, higher degree
    let phi = BezierCurve::new(vec![0.0, 0.1, 1.0]).unwrap();
    let c = BezierCurve::new(vec![v2(0.0, 0.0), v2(1.0, 2.0), v2(3.0, 2.0), v2(4.0, 0.0)]).unwrap();
    let g = c.compose(&phi).unwrap();
    assert_eq!(g.degree(), 6);
    for u in [0.0, 0.2, 0.5, 0.9, 1.0] {
        assert_close(g.eval(u), c.eval(phi.eval(u)), 1e-14);
    }
    assert!(!g.is_equivalent_to(&c, 1e-9).unwrap());
    assert!(!c.is_equivalent_to(&c.reverse(), 1e-9).unwrap());
}

#[test]
fn l2438_regularity() {
    let cusp =
        BezierCurve::new(vec![v2(0.0, 0.0), v2(1.0, 1.0), v2(0.0, 1.0), v2(1.0, 0.0)]).unwrap();
    assert!(!cusp.is_regular(1e-12).unwrap());
    assert!(matches!(
        planar_frame(&cusp, 0.5),
        Err(Error::Degenerate { .. })
    ));
    let ok =
        BezierCurve::new(vec![v2(0.0, 0.0), v2(1.0, 1.0), v2(2.0, 1.0), v2(3.0, 0.0)]).unwrap();
    assert!(ok.is_regular(1e-12).unwrap());
    let point = BezierCurve::new(vec![v2(1.0, 1.0), v2(1.0, 1.0)]).unwrap();
    assert!(!point.is_regular(1e-12).unwrap());
}

#[test]
fn l2645_straight_pieces_have_no_frenet_frame_but_a_rotation_minimizing_one() {
    let line = BezierCurve::new(vec![
        v3(0.0, 0.0, 0.0),
        v3(1.0, 1.0, 1.0),
        v3(2.0, 2.0, 2.0),
    ])
    .unwrap();
    assert!(matches!(
        space_frame(&line, 0.5),
        Err(Error::Degenerate { .. })
    ));
    let params: Vec<f64> = (0..=10).map(|k| k as f64 / 10.0).collect();
    let frames = rotation_minimizing_frames(&line, &params, v3(1.0, -1.0, 0.0)).unwrap();
    for f in &frames {
        assert_close(f.normal, v3(1.0, -1.0, 0.0).normalize(), 1e-15);
        assert!(f.normal.dot(f.tangent).abs() < 1e-15);
    }
    // on a planar curve the RMF normal stays the plane normal (no twist)
    let arc = BezierCurve::new(vec![
        v3(0.0, 0.0, 0.0),
        v3(1.0, 2.0, 0.0),
        v3(3.0, 2.0, 0.0),
        v3(4.0, 0.0, 0.0),
    ])
    .unwrap();
    let rmf = rotation_minimizing_frames(&arc, &params, DVec3::Z).unwrap();
    for f in &rmf {
        assert_close(f.normal, DVec3::Z, 1e-14);
    }
}

#[test]
fn l2723_g1_and_l2737_g2_joins_of_bezier_curves() {
    let unit = |a: f64, b: f64| Interval::new(a, b).unwrap();
    let f = BezierCurve::with_interval(
        vec![v2(0.0, 0.0), v2(1.0, 1.0), v2(2.0, 1.0), v2(3.0, 0.0)],
        unit(0.0, 1.0),
    )
    .unwrap();
    // collinear b2, b3 = c0, c1 with another ratio: G1, not C1
    let g = BezierCurve::with_interval(
        vec![v2(3.0, 0.0), v2(5.0, -2.0), v2(6.0, 0.0), v2(7.0, 1.0)],
        unit(1.0, 2.0),
    )
    .unwrap();
    let mut s = BezierSpline::new(vec![f, g]).unwrap();
    let c = s.geometric_continuity(0, 1e-12).unwrap().unwrap();
    assert_eq!(c.order, 1);
    assert_close(c.beta1.unwrap(), 2.0, 1e-15);
    assert_eq!(s.continuity(0, 1e-12).unwrap(), Some(0));
    // beta constraints β1 = 3/2, β2 = 1/3 (n = 3, unit intervals): G2 with γ = (135/94, 47/30)
    s.make_g2(0, 1.5, 1.0 / 3.0).unwrap();
    let c = s.geometric_continuity(0, 1e-12).unwrap().unwrap();
    assert_eq!(c.order, 2);
    assert_close(c.beta1.unwrap(), 1.5, 1e-14);
    assert_close(c.beta2.unwrap(), 1.0 / 3.0, 1e-13);
    let (g1, g2) = g2_a_frame(3, 1.5, 1.0 / 3.0, 1.0, 1.0).unwrap();
    assert_close(g1, 135.0 / 94.0, 1e-15);
    assert_close(g2, 47.0 / 30.0, 1e-15);
    let (b, cc) = (s.segments()[0].points(), s.segments()[1].points());
    // c1 = c0 + β̂1 (b3 − b2) and the apex seen from both sides
    assert_close(cc[1], cc[0] + (b[3] - b[2]) * 1.5, 1e-14);
    let left = b[2] + (b[2] - b[1]) * g1;
    let right = cc[1] + (cc[1] - cc[2]) / g2;
    assert_close(left, right, 1e-13);
    // β = (1, 0) is C2 with the ordinary A-frame γ = (1, 1)
    s.make_g2(0, 1.0, 0.0).unwrap();
    assert!(s.is_ck(0, 2, 1e-12).unwrap());
    assert_eq!(g2_a_frame(3, 1.0, 0.0, 1.0, 1.0).unwrap(), (1.0, 1.0));
}

#[test]
fn g2_a_frame_for_other_degrees_and_intervals() {
    // verified exactly for n = 2..5 with β̂2 → 2β̂2/(n − 1)
    for n in 2..=5usize {
        let (dl, dr) = (1.0, 2.0);
        let f = BezierCurve::with_interval(
            (0..=n)
                .map(|i| v2(i as f64, ((i * i) % 3) as f64))
                .collect(),
            Interval::new(0.0, dl).unwrap(),
        )
        .unwrap();
        let g = BezierCurve::with_interval(
            vec![v2(0.0, 0.0); n + 1],
            Interval::new(dl, dl + dr).unwrap(),
        )
        .unwrap();
        let mut s = BezierSpline::new(vec![f, g]).unwrap();
        let (beta1, beta2) = (0.8, 0.3);
        s.make_g2(0, beta1, beta2).unwrap();
        let (g1, g2) = g2_a_frame(n, beta1, beta2, dl, dr).unwrap();
        let (b, c) = (s.segments()[0].points(), s.segments()[1].points());
        let b1h = beta1 * dr / dl;
        assert_close(c[1], c[0] + (b[n] - b[n - 1]) * b1h, 1e-13);
        assert_close(
            b[n - 1] + (b[n - 1] - b[n - 2]) * g1,
            c[1] + (c[1] - c[2]) / g2,
            1e-12,
        );
        let gc = geometric_continuity(
            &[
                b[n],
                s.segments()[0].deriv(dl, 1),
                s.segments()[0].deriv(dl, 2),
            ],
            &[
                c[0],
                s.segments()[1].deriv(dl, 1),
                s.segments()[1].deriv(dl, 2),
            ],
            1e-12,
        )
        .unwrap()
        .unwrap();
        assert_eq!(gc.order, 2);
    }
}

#[test]
fn nurbs_joins_and_curvature_comb() {
    let c = NurbsCurve::circle(DVec2::ZERO, 2.0).unwrap();
    let s = c.to_rational_bezier_spline().unwrap();
    for j in 0..s.len() - 1 {
        assert_eq!(s.geometric_continuity(j, 1e-12).unwrap().unwrap().order, 2);
    }
    // a circle's comb: every tooth has length scale/r, pointing outwards
    let comb = curvature_comb(&c, 17, 1.0).unwrap();
    for (p, tip) in comb {
        assert_close((tip - p).length(), 0.5, 1e-13);
        assert!((tip.length() - 2.5).abs() < 1e-13);
    }
}
