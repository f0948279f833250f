//! Property tests of rational Bézier curves, conics and NURBS.

use casteljau::curve::conic::{arc_spline, circular_arc};
use casteljau::curve::nurbs::NurbsCurve;
use casteljau::glam::{DMat3, DVec2, DVec3};
use casteljau::prelude::*;
use casteljau::{BSplineCurve, BezierCurve, Error, KnotVector, Projective, RationalBezierCurve};
use proptest::prelude::*;

fn pt() -> impl Strategy<Value = DVec2> {
    (-10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}

fn rational() -> impl Strategy<Value = RationalBezierCurve<DVec2>> {
    prop::collection::vec((pt(), 0.1..5.0f64), 2..8).prop_map(|v| {
        let (p, w): (Vec<_>, Vec<_>) = v.into_iter().unzip();
        RationalBezierCurve::new(p, w).unwrap()
    })
}

fn nurbs() -> impl Strategy<Value = NurbsCurve<DVec2>> {
    (1usize..5, prop::collection::vec((pt(), 0.1..5.0f64), 8)).prop_flat_map(|(n, v)| {
        let m = v.len().max(n + 1);
        let (p, w): (Vec<_>, Vec<_>) = v.into_iter().unzip();
        (
            Just(n),
            Just(p),
            Just(w),
            prop::collection::vec(0.05..1.0f64, m - n - 1),
        )
            .prop_map(move |(n, p, w, gaps)| {
                let mut interior = Vec::new();
                let mut x = 0.0;
                let total: f64 = gaps.iter().sum::<f64>() + 0.5;
                for g in &gaps {
                    x += g / total;
                    interior.push(x);
                }
                let knots = KnotVector::clamped_with_interior(&interior, n, 0.0, 1.0).unwrap();
                NurbsCurve::new(knots, p.clone(), w.clone()).unwrap()
            })
    })
}

fn us() -> Vec<f64> {
    (0..=24).map(|k| k as f64 / 24.0).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn equal_weights_give_the_polynomial_curve(p in prop::collection::vec(pt(), 1..9), w in 0.1..10.0f64) {
        let r = RationalBezierCurve::new(p.clone(), vec![w; p.len()]).unwrap();
        let b = BezierCurve::new(p).unwrap();
        for u in us() {
            prop_assert!((r.eval(u) - b.eval(u)).length() <= 1e-12 * (1.0 + b.eval(u).length()));
        }
    }

    #[test]
    fn evaluators_and_operations_agree(c in rational(), x in 0.05..0.95f64) {
        for u in us() {
            let p = c.eval(u);
            let q = c.eval_rational_de_casteljau(u).unwrap();
            prop_assert!((p - q).length() <= 1e-11 * (1.0 + p.length()));
        }
        let (l, r) = c.subdivide(x).unwrap();
        let e = c.elevate().unwrap();
        // (extrapolating a rational curve may meet a zero of its denominator: refused)
        let s = c.restrict(-0.2, 1.3).or_else(|_| c.restrict(0.1, 0.8)).unwrap();
        let f = c.scale_weights(3.0).unwrap();
        for u in us() {
            let p = c.eval(u);
            let tol = 1e-10 * (1.0 + p.length());
            prop_assert!((e.eval(u) - p).length() <= tol);
            prop_assert!((f.eval(u) - p).length() <= tol);
            if s.domain().contains(u) || s.domain().len() > 1.0 {
                prop_assert!((s.eval(u) - p).length() <= tol);
            }
            let piece = if u <= x { &l } else { &r };
            prop_assert!((piece.eval(u) - p).length() <= tol);
        }
        prop_assert!((c.reverse().eval(0.3) - c.eval(0.7)).length() <= 1e-12 * (1.0 + c.eval(0.7).length()));
    }

    #[test]
    fn rational_derivatives_match_finite_differences(c in rational(), u in 0.05..0.95f64) {
        let h = 1e-6;
        let fd = (c.eval(u + h) - c.eval(u - h)) / (2.0 * h);
        let mut d = [DVec2::ZERO; 3];
        c.derivs_checked(u, &mut d).unwrap();
        prop_assert!((fd - d[1]).length() <= 1e-5 * (1.0 + d[1].length() + d[2].length()));
        let fd2 = (c.deriv_checked(u + h, 1).unwrap() - c.deriv_checked(u - h, 1).unwrap()) / (2.0 * h);
        prop_assert!((fd2 - d[2]).length() <= 1e-4 * (1.0 + d[2].length()));
        let (t0, t1) = c.end_tangents().unwrap();
        prop_assert!((t0 - c.deriv_checked(0.0, 1).unwrap()).length() <= 1e-10 * (1.0 + t0.length()));
        prop_assert!((t1 - c.deriv_checked(1.0, 1).unwrap()).length() <= 1e-10 * (1.0 + t1.length()));
    }

    #[test]
    fn projective_invariance(c in rational(), m in prop::array::uniform9(-2.0..2.0f64)) {
        // A projective map of the plane, applied to the homogeneous control
        // points, maps every curve point (where the image is finite).
        let mut a = DMat3::from_cols_array(&m);
        a.z_axis.z += 4.0; // keep the map away from sending points to infinity
        let ph: Vec<DVec3> = c.homogeneous().points().iter().map(|h| a * *h).collect();
        // The image is a valid rational curve unless its weights vanish or change sign.
        let img = RationalBezierCurve::<DVec2>::from_homogeneous(BezierCurve::new(ph).unwrap());
        prop_assume!(!matches!(img, Err(Error::VanishingDenominator { .. }) | Err(Error::ParameterOutOfRange { .. })));
        let img = img.unwrap();
        for u in us() {
            let q = a * c.eval(u).extend(1.0);
            if q.z.abs() > 1e-3 {
                let want = DVec2::project(q);
                prop_assert!((img.eval(u) - want).length() <= 1e-9 * (1.0 + want.length()));
            }
        }
    }

    #[test]
    fn arcs_lie_on_their_circle(cx in -5.0..5.0f64, cy in -5.0..5.0f64, r in 0.1..10.0f64, start in -7.0..7.0f64, sweep in -std::f64::consts::TAU..std::f64::consts::TAU) {
        prop_assume!(sweep.abs() > 1e-3);
        let c = DVec2::new(cx, cy);
        let s = arc_spline(c, r, start, sweep).unwrap();
        for seg in s.segments() {
            for k in 0..=32 {
                let u = seg.domain().global(k as f64 / 32.0);
                prop_assert!(((seg.eval(u) - c).length() - r).abs() <= 1e-14 * (r + c.length()) * 4.0);
            }
        }
        for j in 0..s.len() - 1 {
            prop_assert!(s.is_c1(j, 1e-10).unwrap());
        }
        if sweep.abs() < std::f64::consts::PI - 1e-3 {
            let q = circular_arc(c, r, start, sweep).unwrap();
            // curvature of a circle is 1/r: |x'y'' − x''y'| / |F'|³
            let mut d = [DVec2::ZERO; 3];
            q.derivs_checked(0.37, &mut d).unwrap();
            let k = d[1].perp_dot(d[2]).abs() / d[1].length().powi(3);
            // F'' of a short arc is about r·sweep², while its rounding is
            // that of the points, about ε·(|c| + r): the curvature's
            // error grows as 1/sweep²
            let conditioning = (c.length() + r) / (r * sweep * sweep);
            prop_assert!((k - 1.0 / r).abs() <= (1e-9 + 64.0 * f64::EPSILON * conditioning) / r, "{}", k * r - 1.0);
        }
        let n = NurbsCurve::arc(c, r, start, sweep).unwrap();
        for k in 0..=40 {
            let p = n.eval(k as f64 / 40.0);
            prop_assert!(((p - c).length() - r).abs() <= 1e-14 * (r + c.length()) * 4.0);
        }
    }

    #[test]
    fn nurbs_operations_keep_the_curve(c in nurbs(), x in 0.05..0.95f64) {
        let ins = c.insert_knot(x).unwrap();
        let refd = c.refine(&[0.3 * x, x, x]).unwrap_or_else(|_| c.clone());
        let el = c.elevate().unwrap();
        let bez = c.to_rational_bezier_spline().unwrap();
        let removal = ins.remove_knot(x, 1e-9).unwrap();
        let (rm, err) = (removal.curve, removal.error);
        prop_assert!(err <= 1e-9);
        for u in us() {
            let p = c.eval(u);
            let tol = 1e-9 * (1.0 + p.length());
            prop_assert!((ins.eval(u) - p).length() <= tol);
            prop_assert!((refd.eval(u) - p).length() <= tol);
            prop_assert!((el.eval(u) - p).length() <= tol);
            prop_assert!((bez.eval(u) - p).length() <= tol);
            prop_assert!((rm.eval(u) - p).length() <= tol);
        }
        let mut out = vec![DVec2::ZERO; 25];
        c.eval_many(&us(), &mut out).unwrap();
        for (o, u) in out.iter().zip(us()) {
            prop_assert!((*o - c.eval(u)).length() <= 1e-12 * (1.0 + o.length()));
        }
    }

    #[test]
    fn unit_weights_give_the_b_spline(c in nurbs()) {
        let b = BSplineCurve::new(c.knots().clone(), c.points().to_vec()).unwrap();
        let unit = NurbsCurve::new(c.knots().clone(), c.points().to_vec(), vec![1.0; c.points().len()]).unwrap();
        for u in us() {
            prop_assert!((unit.eval(u) - b.eval(u)).length() <= 1e-12 * (1.0 + b.eval(u).length()));
        }
    }

    #[test]
    fn nearest_points_of_rational_curves(c in rational(), q in (-12.0..12.0f64, -12.0..12.0f64)) {
        let q = DVec2::new(q.0, q.1);
        let n = c.nearest(q, 1e-12).unwrap();
        for k in 0..=400 {
            let d = (c.eval(k as f64 / 400.0) - q).length();
            prop_assert!(n.distance <= d + 1e-9, "{} > {}", n.distance, d);
        }
        prop_assert!((c.eval(n.param) - n.point).length() <= 1e-12 * (1.0 + n.point.length()));
    }
}
