//! Property tests (proptest) of the polynomial and Bézier kernel: the
//! invariants of lecture ch. 2-3 and chapter §6.1-6.14.

use casteljau::curve::bezier::{Hyperplane, convex_hull};
use casteljau::curve::interpolate::{CatmullRomEnds, CatmullRomTangents, catmull_rom};
use casteljau::glam::{DVec2, DVec3};
use casteljau::poly::{
    bernstein, bernstein_all, bernstein_to_lagrange, bernstein_to_monomial, lagrange_to_bernstein,
    monomial_to_bernstein,
};
use casteljau::prelude::*;
use casteljau::{BezierCurve, BezierSpline, Interval, LagrangeCurve, Matrix, MonomialCurve};
use casteljau_tests::close;
use proptest::prelude::*;

fn coord() -> impl Strategy<Value = f64> {
    -10.0..10.0f64
}

fn pt2() -> impl Strategy<Value = DVec2> {
    (coord(), coord()).prop_map(|(x, y)| DVec2::new(x, y))
}

fn pt3() -> impl Strategy<Value = DVec3> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn interval() -> impl Strategy<Value = Interval> {
    (-5.0..5.0f64, 0.1..4.0f64).prop_map(|(s, h)| Interval::new(s, s + h).unwrap())
}

fn curve2(max_degree: usize) -> impl Strategy<Value = BezierCurve<DVec2>> {
    (prop::collection::vec(pt2(), 1..=max_degree + 1), interval())
        .prop_map(|(p, d)| BezierCurve::with_interval(p, d).unwrap())
}

fn curve3(max_degree: usize) -> impl Strategy<Value = BezierCurve<DVec3>> {
    (prop::collection::vec(pt3(), 1..=max_degree + 1), interval())
        .prop_map(|(p, d)| BezierCurve::with_interval(p, d).unwrap())
}

/// `k + 1` parameters spread over the curve's interval.
fn params(d: Interval, k: usize) -> Vec<f64> {
    (0..=k).map(|j| d.global(j as f64 / k as f64)).collect()
}

const REL: f64 = 1e-11;

/// `Σ_k |a_k| max(1, |u|)^k · 16(n + 1)`: the size of the terms that Horner
/// and the monomial blossom add, which bounds their rounding.
fn monomial_scale<V: casteljau::Vector>(m: &MonomialCurve<V>, args: &[f64]) -> f64 {
    let r = args.iter().fold(1.0f64, |r, u| r.max(u.abs()));
    let n = m.coeffs().len() as f64;
    m.coeffs()
        .iter()
        .enumerate()
        .map(|(k, a)| a.max_abs() * r.powi(k as i32))
        .sum::<f64>()
        * 16.0
        * n
        + 1.0
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn partition_of_unity_and_symmetry(n in 0usize..25, x in 0.0..1.0f64) {
        let mut b = vec![0.0; n + 1];
        bernstein_all(n, x, &mut b).unwrap();
        prop_assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        prop_assert!(b.iter().all(|v| *v >= 0.0));
        for i in 0..=n {
            prop_assert!((b[i] - bernstein(n, n - i, 1.0 - x)).abs() < 1e-14);
            prop_assert!((b[i] - bernstein(n, i, x)).abs() < 1e-14);
        }
    }

    #[test]
    fn end_points_are_interpolated(c in curve3(12)) {
        let d = c.domain();
        prop_assert_eq!(c.eval(d.start()), c.start_point());
        prop_assert_eq!(c.eval(d.end()), c.end_point());
        let mut out = [DVec3::ZERO; 2];
        c.eval_many(&[d.start(), d.end()], &mut out).unwrap();
        prop_assert_eq!(out, [c.start_point(), c.end_point()]);
    }

    #[test]
    fn evaluators_agree(c in curve3(12), x in -0.5..1.5f64) {
        let u = c.domain().global(x);
        let p = c.eval(u);
        let scale = c.points().iter().fold(1.0f64, |m, q| m.max(q.abs().max_element())) * 10f64.powi(c.degree() as i32 / 2);
        prop_assert!((c.eval_bernstein(u) - p).length() <= 1e-12 * scale);
        let mut out = [DVec3::ZERO];
        c.eval_many(&[u], &mut out).unwrap();
        prop_assert!((out[0] - p).length() <= 1e-12 * scale);
        prop_assert!((c.de_casteljau(u).unwrap().point() - p).length() == 0.0);
        // Horner on the monomial form in the global parameter: its rounding grows with
        // Σ |a_k| |u|^k (the conditioning of the monomial basis).
        let mono = c.to_monomial().unwrap();
        prop_assert!((mono.eval(u) - p).length() <= 1e-12 * monomial_scale(&mono, &[u]));
    }

    #[test]
    fn reversal_traces_the_curve_backwards(c in curve2(10), x in 0.0..1.0f64) {
        let d = c.domain();
        let u = d.global(x);
        prop_assert!(close(c.reverse().eval(d.start() + d.end() - u), c.eval(u), REL));
    }

    #[test]
    fn subdivision_leaves_the_curve_unchanged(c in curve2(10), x in 0.05..0.95f64) {
        let d = c.domain();
        let m = d.global(x);
        let (l, r) = c.subdivide(m).unwrap();
        prop_assert_eq!(l.end_point(), r.start_point());
        for u in params(l.domain(), 16) {
            prop_assert!(close(l.eval(u), c.eval(u), REL));
        }
        for u in params(r.domain(), 16) {
            prop_assert!(close(r.eval(u), c.eval(u), REL));
        }
    }

    #[test]
    fn elevation_leaves_the_curve_unchanged(c in curve3(10), k in 1usize..4) {
        let e = c.elevate_by(k).unwrap();
        prop_assert_eq!(e.degree(), c.degree() + k);
        for u in params(c.domain(), 20) {
            prop_assert!(close(e.eval(u), c.eval(u), REL));
        }
    }

    #[test]
    fn restriction_leaves_the_curve_unchanged(c in curve2(8), a in -1.0..1.5f64, h in 0.05..1.0f64) {
        let d = c.domain();
        let (a, b) = (d.global(a), d.global(a + h));
        let r = c.restrict(a, b).unwrap();
        // extrapolation magnifies rounding; compare relative to the values reached
        let scale = params(r.domain(), 16).iter().fold(1.0f64, |m, &u| m.max(c.eval(u).abs().max_element()));
        for u in params(r.domain(), 16) {
            prop_assert!((r.eval(u) - c.eval(u)).abs().max_element() <= 1e-10 * scale);
        }
    }

    #[test]
    fn blossom_is_symmetric_diagonal_and_multiaffine(
        c in curve2(7),
        args in prop::collection::vec(-2.0..2.0f64, 7),
        alpha in -1.0..2.0f64,
        other in -2.0..2.0f64,
    ) {
        let n = c.degree();
        let a: Vec<f64> = args.iter().take(n).map(|x| c.domain().global(*x)).collect();
        let f = c.blossom(&a).unwrap();
        let mut rev = a.clone();
        rev.reverse();
        let scale = 1e-10 * (1.0 + f.abs().max_element());
        prop_assert!((c.blossom(&rev).unwrap() - f).length() <= scale * 10.0);
        let mono = c.to_monomial().unwrap();
        prop_assert!((mono.blossom(&a).unwrap() - f).length() <= 1e-12 * monomial_scale(&mono, &a));
        if n >= 1 {
            // affine in the first argument
            let (x, y) = (a[0], c.domain().global(other));
            let mut ax = a.clone();
            ax[0] = alpha * x + (1.0 - alpha) * y;
            let mut ay = a.clone();
            ay[0] = y;
            let lhs = c.blossom(&ax).unwrap();
            let rhs = f * alpha + c.blossom(&ay).unwrap() * (1.0 - alpha);
            prop_assert!((lhs - rhs).length() <= 1e-9 * (1.0 + lhs.abs().max_element() + rhs.abs().max_element()));
        }
        // diagonal
        let u = a.first().copied().unwrap_or(0.0);
        let diag = c.blossom(&vec![u; n]).unwrap();
        prop_assert!(close(diag, c.eval(u), 1e-10));
        // control points are f(s^(n-i), t^i)
        for i in 0..=n {
            let mut st = vec![c.domain().start(); n - i];
            st.extend(vec![c.domain().end(); i]);
            prop_assert!(close(c.blossom(&st).unwrap(), c.points()[i], 1e-12));
        }
    }

    #[test]
    fn reduction_is_exact_on_an_elevated_curve(c in curve2(9)) {
        let e = c.elevate().unwrap();
        let r = e.reduce().unwrap();
        for (p, q) in r.curve.points().iter().zip(c.points()) {
            prop_assert!(close(*p, *q, 1e-10), "{:?} vs {:?}", p, q);
        }
        prop_assert!(r.error <= 1e-10 * (1.0 + c.control_box().max.abs().max_element().max(c.control_box().min.abs().max_element())));
        if c.degree() >= 1 {
            let k = e.reduce_keep_ends().unwrap();
            for (p, q) in k.curve.points().iter().zip(c.points()) {
                prop_assert!(close(*p, *q, 1e-10));
            }
        }
    }

    #[test]
    fn reduction_error_bounds_the_distance(
        c in (prop::collection::vec(pt2(), 3..=9), interval())
            .prop_map(|(p, d)| BezierCurve::with_interval(p, d).unwrap()),
    ) {
        for r in [c.reduce().unwrap(), c.reduce_keep_ends().unwrap()] {
            for u in params(c.domain(), 40) {
                prop_assert!((r.curve.eval(u) - c.eval(u)).length() <= r.error * (1.0 + 1e-12) + 1e-12);
            }
        }
        let k = c.reduce_keep_ends().unwrap();
        prop_assert_eq!(k.curve.start_point(), c.start_point());
        prop_assert_eq!(k.curve.end_point(), c.end_point());
    }

    #[test]
    fn derivative_matches_finite_differences(c in curve2(8), x in 0.1..0.9f64) {
        let u = c.domain().global(x);
        let h = 1e-6 * c.domain().len();
        let fd = (c.eval(u + h) - c.eval(u - h)) / (2.0 * h);
        let d = c.deriv(u, 1);
        prop_assert!((fd - d).length() <= 1e-5 * (1.0 + d.length()));
        let hod = c.hodograph().unwrap();
        prop_assert!(close(hod.eval(u), d, 1e-11));
        // second derivative of the hodograph equals the third of the curve
        prop_assert!(close(hod.deriv(u, 2), c.deriv(u, 3), 1e-9));
    }

    #[test]
    fn convex_hull_and_boxes_hold_the_curve(c in curve2(8)) {
        let hull = convex_hull(c.points());
        let cbox = c.control_box();
        let tbox = c.bounding_box().unwrap();
        prop_assert!(cbox.contains(tbox.min, 1e-12) && cbox.contains(tbox.max, 1e-12));
        for u in params(c.domain(), 50) {
            let p = c.eval(u);
            prop_assert!(tbox.contains(p, 1e-9));
            if hull.len() >= 3 {
                for i in 0..hull.len() {
                    let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
                    let side = (b - a).perp_dot(p - a);
                    prop_assert!(side >= -1e-9 * (1.0 + (b - a).length() * (p - a).length()));
                }
            }
        }
    }

    #[test]
    fn variation_diminishing(c in curve2(8), q in pt2(), angle in 0.0..std::f64::consts::PI) {
        let line = Hyperplane::through(q, DVec2::new(angle.cos(), angle.sin())).unwrap();
        let hits = c.hyperplane_intersections(&line, 1e-13);
        // A random curve never lies in a random line.
        prop_assert!(hits.is_ok(), "{:?}", hits);
        let hits = hits.unwrap();
        // Sign changes of the curve's signed distance along fine samples are
        // crossings of the line: never more than the polygon's (lecture Thm. 3.3.5).
        let d = c.domain();
        let us = params(d, 2000);
        let values: Vec<f64> = us.iter().map(|&u| line.signed_value(c.eval(u))).collect();
        let mut changes = 0;
        for i in 1..values.len() {
            if values[i - 1] * values[i] < 0.0 {
                changes += 1;
                // and every crossing is reported
                prop_assert!(
                    hits.iter().any(|&u| u >= us[i - 1] - 1e-9 && u <= us[i] + 1e-9),
                    "no hit between {} and {}", us[i - 1], us[i]
                );
            }
        }
        prop_assert!(changes <= c.polygon_crossings(&line), "{} > {}", changes, c.polygon_crossings(&line));
        let scale = 1.0 + c.control_box().max.length() + c.control_box().min.length();
        for u in &hits {
            let v = line.signed_value(c.eval(*u));
            prop_assert!(v.abs() <= 1e-8 * scale, "{}", v);
        }
    }

    #[test]
    fn affine_invariance(c in curve3(8), angle in -3.0..3.0f64, shift in pt3(), s in 0.5..2.0f64) {
        let m = casteljau::glam::DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), angle) * s;
        let phi = |p: DVec3| m * p + shift;
        let mc = c.map(phi).unwrap();
        for u in params(c.domain(), 10) {
            prop_assert!((mc.eval(u) - phi(c.eval(u))).length() <= 1e-12 * (1.0 + mc.eval(u).length()));
        }
    }

    #[test]
    fn flattening_meets_its_tolerance(c in curve2(6), e in -5.0..-1.0f64) {
        let tol = 10f64.powf(e);
        let mut v = Vec::new();
        c.flatten_with(tol, &mut |u, p| v.push((u, p))).unwrap();
        prop_assert_eq!(v[0].1, c.start_point());
        prop_assert_eq!(v[v.len() - 1].1, c.end_point());
        for w in v.windows(2) {
            let ((u0, a), (u1, b)) = (w[0], w[1]);
            prop_assert!(u1 > u0);
            for k in 1..8 {
                let x = k as f64 / 8.0;
                let dev = (c.eval(u0 + x * (u1 - u0)) - (a + (b - a) * x)).length();
                prop_assert!(dev <= tol * (1.0 + 1e-6) + 1e-12);
            }
        }
    }

    #[test]
    fn forward_differences_match_evaluation(c in curve2(7), steps in 1usize..300) {
        let scale = 1.0 + c.control_box().max.abs().max_element().max(c.control_box().min.abs().max_element());
        for (j, p) in c.forward_differences(steps).unwrap().enumerate() {
            let u = c.domain().global(j as f64 / steps as f64);
            prop_assert!((p - c.eval(u)).length() <= 1e-9 * scale * (1u64 << c.degree().min(10)) as f64);
        }
    }

    #[test]
    fn basis_changes_are_inverse(n in 0usize..9, d in interval()) {
        let a = monomial_to_bernstein(n, d).unwrap();
        let b = bernstein_to_monomial(n, d).unwrap();
        let id = a.mul(&b).unwrap();
        let eye = Matrix::identity(n + 1).unwrap();
        let scale = b.as_slice().iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for (x, y) in id.as_slice().iter().zip(eye.as_slice()) {
            prop_assert!((x - y).abs() <= 1e-12 * scale);
        }
        let nodes: Vec<f64> = (0..=n).map(|i| d.global((i as f64 + 0.5) / (n as f64 + 1.0))).collect();
        let l = bernstein_to_lagrange(&nodes, d).unwrap();
        let li = lagrange_to_bernstein(&nodes, d).unwrap();
        let id = l.mul(&li).unwrap();
        for (x, y) in id.as_slice().iter().zip(eye.as_slice()) {
            prop_assert!((x - y).abs() <= 1e-9);
        }
    }

    #[test]
    fn monomial_forms_agree_with_the_basis_change_matrices(c in curve2(9), x in 0.0..1.0f64) {
        // The curve conversions build no matrix; they must agree with it.
        let n = c.degree();
        let d = c.domain();
        let mono = c.to_monomial().unwrap();
        let by_matrix = bernstein_to_monomial(n, d).unwrap().apply(c.points()).unwrap();
        let scale = monomial_scale(&mono, &[d.start(), d.end()]);
        for (a, b) in mono.coeffs().iter().zip(&by_matrix) {
            prop_assert!((*a - *b).length() <= 1e-12 * scale, "{a} against {b}");
        }
        let back = BezierCurve::from_monomial(&mono, d).unwrap();
        let by_matrix = monomial_to_bernstein(n, d).unwrap().apply(mono.coeffs()).unwrap();
        for (a, b) in back.points().iter().zip(&by_matrix) {
            prop_assert!((*a - *b).length() <= 1e-12 * scale, "{a} against {b}");
        }
        let u = d.global(x);
        prop_assert!((back.eval(u) - mono.eval(u)).length() <= 1e-12 * scale);
    }

    #[test]
    fn lagrange_interpolates_and_reproduces_polynomials(coeffs in prop::collection::vec(pt2(), 1..8)) {
        let p = MonomialCurve::new(coeffs.clone()).unwrap();
        let n = coeffs.len();
        let nodes: Vec<f64> = (0..n).map(|i| -1.0 + 2.0 * i as f64 / n.max(2) as f64).collect();
        let values: Vec<DVec2> = nodes.iter().map(|&t| p.eval(t)).collect();
        let l = LagrangeCurve::new(nodes.clone(), values.clone()).unwrap();
        for (t, v) in nodes.iter().zip(&values) {
            prop_assert_eq!(l.eval(*t), *v);
        }
        for u in [-0.9, -0.33, 0.1, 0.77] {
            prop_assert!((l.eval(u) - p.eval(u)).length() <= 1e-9 * (1.0 + p.eval(u).length()));
        }
    }

    #[test]
    fn catmull_rom_interpolates_and_is_c1(
        pts in prop::collection::vec(pt2(), 2..9),
        gaps in prop::collection::vec(0.1..3.0f64, 9),
        closed in any::<bool>(),
        secant in any::<bool>(),
    ) {
        let ends = if closed { CatmullRomEnds::Closed } else { CatmullRomEnds::Natural };
        let tangents = if secant { CatmullRomTangents::Secant } else { CatmullRomTangents::Lecture };
        let count = pts.len() + usize::from(closed);
        let mut ts = vec![0.0];
        for g in gaps.iter().take(count - 1) {
            ts.push(ts[ts.len() - 1] + g);
        }
        let s = catmull_rom(&pts, &ts, ends, tangents).unwrap();
        for (i, t) in ts.iter().enumerate() {
            let want = pts[i % pts.len()];
            prop_assert!((s.eval(*t) - want).length() <= 1e-12 * (1.0 + want.length()));
        }
        for j in 0..s.len() - 1 {
            prop_assert!(s.is_ck(j, 1, 1e-9).unwrap());
        }
    }

    #[test]
    fn c2_spline_from_de_boor_points(
        d in prop::collection::vec(pt2(), 4..10),
        gaps in prop::collection::vec(0.2..3.0f64, 10),
    ) {
        let l = d.len() - 3;
        let mut breaks = vec![0.0];
        for g in gaps.iter().take(l) {
            breaks.push(breaks[breaks.len() - 1] + g);
        }
        let s = BezierSpline::cubic_c2_from_de_boor(&d, &breaks).unwrap();
        prop_assert_eq!(s.len(), l);
        for j in 0..l - 1 {
            prop_assert!(s.is_ck(j, 2, 1e-9).unwrap());
            let f = s.a_frame(j).unwrap();
            prop_assert!((f.left_apex - f.right_apex).length() <= 1e-9 * (1.0 + f.left_apex.length()));
            // the apex is the de Boor point d_{j+1}
            prop_assert!((f.left_apex - d[j + 2]).length() <= 1e-9 * (1.0 + d[j + 2].length()));
        }
    }

    #[test]
    fn make_ck_gives_ck(a in curve2(5), b in prop::collection::vec(pt2(), 2..7), h in 0.2..3.0f64, k in 0usize..6) {
        let d = a.domain();
        let next = BezierCurve::with_interval(b, Interval::new(d.end(), d.end() + h).unwrap()).unwrap();
        let mut s = BezierSpline::new(vec![a.clone(), next.clone()]).unwrap();
        if k <= next.degree() {
            s.make_ck(0, k).unwrap();
            prop_assert!(s.is_ck(0, k, 1e-7).unwrap());
            if k == a.degree() && k == next.degree() {
                // Thm 3.7: the same polynomial, by extrapolated de Casteljau
                let c = a.ck_continuation(d.end() + h, k).unwrap();
                for (p, q) in c.iter().zip(s.segments()[1].points()) {
                    prop_assert!((*p - *q).length() <= 1e-7 * (1.0 + p.length()));
                }
            }
        } else {
            prop_assert!(s.make_ck(0, k).is_err());
        }
    }
}
