//! The numeric examples of the lecture's chapter 4 (B-splines) as tests.
//! `Lnnn` is the line of seed 000; where the text errs, the corrected value
//! is used and the seed line is quoted.

use casteljau::curve::bspline::{
    CubicEnds, Parametrization, chaikin, cubic_subdivision, interpolate_cubic, knots_by_averaging,
    parametrize,
};
use casteljau::glam::DVec2;
use casteljau::{BSplineCurve, BezierCurve, Interval, KnotVector};
use casteljau_tests::{assert_all_close, assert_close, v2};

fn integers(count: usize) -> Vec<f64> {
    (0..count).map(|i| i as f64).collect()
}

/// The spline with unit de Boor ordinate `i` (so that its control values are
/// the coefficients of a linear combination).
fn unit(knots: &KnotVector, i: usize) -> BSplineCurve<f64> {
    let mut d = vec![0.0; knots.control_count()];
    d[i] = 1.0;
    BSplineCurve::new(knots.clone(), d).unwrap()
}

#[test]
fn l1295_quadratic_basis_on_integer_knots() {
    let t = KnotVector::new(integers(10), 2).unwrap();
    // N_3^2 = ½(u−3)² on [3,4), ½[(u−3)(5−u) + (6−u)(u−4)] on [4,5), ½(6−u)² on [5,6)
    for u in [3.0, 3.25, 3.5, 4.0, 4.3, 4.5, 5.0, 5.7, 5.99] {
        let want = if u < 4.0 {
            0.5 * (u - 3.0) * (u - 3.0)
        } else if u < 5.0 {
            0.5 * ((u - 3.0) * (5.0 - u) + (6.0 - u) * (u - 4.0))
        } else {
            0.5 * (6.0 - u) * (6.0 - u)
        };
        assert_close(t.basis_function(3, 2, u), want, 1e-15);
    }
    let samples: Vec<f64> = [3.5, 4.0, 4.5, 5.0, 5.5]
        .iter()
        .map(|&u| t.basis_function(3, 2, u))
        .collect();
    assert_eq!(samples, vec![0.125, 0.5, 0.75, 0.5, 0.125]);
    // N_3^0 = 1 on [3,4); N_3^1 = u − 3 on [3,4), 5 − u on [4,5)
    assert_eq!(t.basis_function(3, 0, 3.5), 1.0);
    assert_eq!(t.basis_function(3, 0, 4.0), 0.0);
    assert_eq!(t.basis_function(3, 1, 3.25), 0.25);
    assert_eq!(t.basis_function(3, 1, 4.75), 0.25);
    // (4.3): N_3^2'(4.5) = 0, and the derivative is continuous at the knots
    let mut d = [0.0; 6];
    t.basis_derivs(4.5, 1, &mut d).unwrap();
    assert_eq!(d[3 + 1], 0.0);
    let s = unit(&t, 3);
    for k in [4.0, 5.0] {
        assert_close(s.deriv(k - 1e-9, 1), s.deriv(k, 1), 1e-8);
    }
}

#[test]
fn l1329_partition_of_unity_and_support() {
    let t = KnotVector::new(vec![0.0, 0.5, 1.0, 1.0, 2.5, 3.0, 4.0, 4.5, 6.0], 3).unwrap();
    let d = t.domain();
    for k in 0..=40 {
        let u = d.global(k as f64 / 40.0);
        let sum: f64 = (0..t.control_count())
            .map(|i| t.basis_function(i, 3, u))
            .sum();
        assert_close(sum, 1.0, 1e-14);
        for i in 0..t.control_count() {
            let v = t.basis_function(i, 3, u);
            assert!(v >= 0.0);
            let (a, b) = (t.knots()[i], t.knots()[i + 4]);
            if u < a || u > b {
                assert_eq!(v, 0.0, "supp N_{i}^3 = [t_i, t_(i+4)]");
            }
        }
    }
}

#[test]
fn l1384_local_convex_hull_and_local_control() {
    let t = KnotVector::clamped(7, 3, 0.0, 4.0).unwrap();
    let c = BSplineCurve::new(t.clone(), vec![0.0, 3.0, -1.0, 4.0, 2.0, 5.0, 1.0]).unwrap();
    for k in 0..=40 {
        let u = 4.0 * k as f64 / 40.0;
        let active = t.active_controls(u);
        let pts = &c.points()[active.clone()];
        let (lo, hi) = pts
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(*p), h.max(*p)));
        assert!(c.eval(u) >= lo - 1e-14 && c.eval(u) <= hi + 1e-14);
        assert_eq!(active.count(), 4);
    }
    // moving d_2 changes the curve only on [t_2, t_6]
    let mut moved = c.clone();
    moved.set_point(2, 10.0).unwrap();
    let supp = t.support(2).unwrap();
    for k in 0..=40 {
        let u = 4.0 * k as f64 / 40.0;
        if !supp.contains(u) {
            assert_eq!(moved.eval(u), c.eval(u));
        }
    }
}

#[test]
fn l1422_n_coincident_knots_interpolate_a_control_point() {
    // L1422 says F(t_i) = d_i; with the text's indexing it is d_{i−1}: knots
    // (0,1,2,3,4,4,4,5,6,7,8) give N_i^3(4) = δ_{i,3}, so F(t_4) = d_3.
    let t = KnotVector::new(
        vec![0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 5.0, 6.0, 7.0, 8.0],
        3,
    )
    .unwrap();
    for i in 0..t.control_count() {
        assert_eq!(t.basis_function(i, 3, 4.0), if i == 3 { 1.0 } else { 0.0 });
    }
    let c = BSplineCurve::new(t, vec![0.0, 1.0, 4.0, 9.0, 16.0, 25.0, 36.0]).unwrap();
    assert_eq!(c.eval(4.0), 9.0);
}

#[test]
fn l1484_uniform_cubic_bezier_points_from_polar_forms() {
    // T = (…, −1, 0, 1, 2, 3, …), segment [0, 1]; d_{−3}..d_0 are the four active points.
    let t = KnotVector::new((-3..=4).map(f64::from).collect(), 3).unwrap();
    assert_eq!(t.domain(), Interval::new(0.0, 1.0).unwrap());
    let d = [v2(0.0, 0.0), v2(1.0, 3.0), v2(4.0, 2.0), v2(6.0, -1.0)];
    let c = BSplineCurve::new(t, d.to_vec()).unwrap();
    let b = c.to_bezier_spline().unwrap();
    let want = [
        (d[0] + d[1] * 4.0 + d[2]) / 6.0,
        (d[1] * 2.0 + d[2]) / 3.0,
        (d[1] + d[2] * 2.0) / 3.0,
        (d[1] + d[2] * 4.0 + d[3]) / 6.0,
    ];
    assert_all_close(b.segments()[0].points(), &want, 1e-15);
    let bb = c.to_bezier_spline_by_blossoms().unwrap();
    assert_all_close(bb.segments()[0].points(), &want, 1e-15);
    // d_l = f_0(t_{l+1}, …, t_{l+n})
    assert_close(c.blossom(0.5, &[-2.0, -1.0, 0.0]).unwrap(), d[0], 1e-14);
    assert_close(c.blossom(0.5, &[1.0, 2.0, 3.0]).unwrap(), d[3], 1e-14);
}

#[test]
fn l1547_multiple_knots_recursion() {
    // t0 < t1 < t2 = t3 < t4 < t5: the degree-1 functions of the recursion (held by a
    // quadratic knot vector, where a double knot is allowed): N_1^1 = (u − t1)/(t2 − t1) N_1^0 (eq. 4.10)
    let t = KnotVector::new(vec![0.0, 1.0, 2.0, 2.0, 3.0, 4.0, 5.0, 6.0], 2).unwrap();
    for u in [1.0, 1.25, 1.5, 1.99] {
        assert_close(t.basis_function(1, 1, u), u - 1.0, 1e-15);
    }
    assert_eq!(t.basis_function(1, 1, 2.5), 0.0);
    // N_2^1 = (t4 − u)/(t4 − t3) N_3^0 (eq. 4.9)
    assert_close(t.basis_function(2, 1, 2.25), 0.75, 1e-15);
    // L1562: quadratic over (…, −1, 0, 1, 1, 2, 3, …): the N^0 of the empty interval is 0
    let q = KnotVector::new(vec![-1.0, 0.0, 1.0, 1.0, 2.0, 3.0, 4.0], 2).unwrap();
    for u in [0.5, 1.0, 1.5] {
        assert_eq!(q.basis_function(2, 0, u), 0.0);
    }
}

#[test]
fn l1611_bezier_points_of_a_clamped_cubic() {
    let t = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0], 3).unwrap();
    // the coefficients of d_i in the Bézier points of F4 on [1, 2)
    let want = [
        [0.0, 0.25, 7.0 / 12.0, 1.0 / 6.0, 0.0, 0.0],
        [0.0, 0.0, 2.0 / 3.0, 1.0 / 3.0, 0.0, 0.0],
        [0.0, 0.0, 1.0 / 3.0, 2.0 / 3.0, 0.0, 0.0],
        [0.0, 0.0, 1.0 / 6.0, 7.0 / 12.0, 0.25, 0.0],
    ];
    for i in 0..6 {
        let s = unit(&t, i).to_bezier_spline().unwrap();
        assert_eq!(s.len(), 3);
        for r in 0..4 {
            assert_close(s.segments()[1].points()[r], want[r][i], 1e-15);
        }
    }
    // Thm 4.4: end interpolation and end tangent n/(b − a)(d1 − d0)
    let c = BSplineCurve::new(t, vec![1.0, 2.0, 0.0, 5.0, 3.0, 4.0]).unwrap();
    assert_eq!(c.eval(0.0), 1.0);
    assert_eq!(c.eval(3.0), 4.0);
    assert_close(c.deriv(0.0, 1), 3.0 * (2.0 - 1.0), 1e-14);
}

#[test]
fn l1676_de_boor_example() {
    // L1676 says "m = 5"; ten knots with n = 3 give m = 6 (as at L1611).
    let t = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0], 3).unwrap();
    assert_eq!(t.control_count(), 6);
    let want = [0.0, 1.0 / 32.0, 15.0 / 32.0, 15.0 / 32.0, 1.0 / 32.0, 0.0];
    for i in 0..6 {
        let c = unit(&t, i);
        let s = c.de_boor(1.5).unwrap();
        // the textbook construction is exact here; the fast path agrees to an ulp
        assert_eq!(s.point(), want[i]);
        assert_close(c.eval(1.5), want[i], 1e-15);
        assert_eq!(s.span(), 4);
        assert_eq!(s.alphas(1), &[0.75, 0.5, 0.25]);
        assert_eq!(s.alphas(2), &[0.75, 0.25]);
        assert_eq!(s.alphas(3), &[0.5]);
    }
}

#[test]
fn l1683_special_knot_vector_is_de_casteljau() {
    let t = KnotVector::clamped(4, 3, 0.0, 1.0).unwrap();
    let d = vec![v2(0.0, 0.0), v2(1.0, 2.0), v2(3.0, 2.0), v2(2.0, 0.0)];
    let c = BSplineCurve::new(t, d.clone()).unwrap();
    let b = BezierCurve::new(d).unwrap();
    for u in [0.0, 0.1, 0.5, 0.77, 1.0] {
        assert_close(c.eval(u), b.eval(u), 1e-15);
    }
}

#[test]
fn l1716_blossom_of_a_uniform_cubic() {
    // f(1,1,1) = ⅙ f(−1,0,1) + ⅔ f(0,1,2) + ⅙ f(1,2,3)
    let t = KnotVector::new((-2..=5).map(f64::from).collect(), 3).unwrap();
    let c = BSplineCurve::new(t, vec![2.0, -1.0, 5.0, 3.0]).unwrap();
    let f = |a: [f64; 3]| c.blossom(1.5, &a).unwrap();
    assert_close(
        f([1.0, 1.0, 1.0]),
        f([-1.0, 0.0, 1.0]) / 6.0 + f([0.0, 1.0, 2.0]) * 2.0 / 3.0 + f([1.0, 2.0, 3.0]) / 6.0,
        1e-15,
    );
}

#[test]
fn l1775_boehm_example() {
    // local knots (0,1,2,4,5,6) around [2, 4), t̄ = 3: α = ¼, β = ¾; γ = ½, δ = ½; ε = ¾, ζ = ¼
    let t = KnotVector::new(vec![-1.0, 0.0, 1.0, 2.0, 4.0, 5.0, 6.0, 7.0], 3).unwrap();
    let c = BSplineCurve::new(t, vec![1.0, 2.0, 4.0, 8.0]).unwrap();
    let b = c.boehm(3.0).unwrap();
    assert_eq!(b.span, 3);
    assert_eq!(b.alphas, vec![0.75, 0.5, 0.25]);
    let p = b.curve.points();
    assert_eq!(p[1], 0.25 * 1.0 + 0.75 * 2.0);
    assert_eq!(p[2], 0.5 * 2.0 + 0.5 * 4.0);
    assert_eq!(p[3], 0.75 * 4.0 + 0.25 * 8.0);
    for u in [2.0, 2.5, 3.0, 3.9] {
        assert_close(b.curve.eval(u), c.eval(u), 1e-15);
    }
}

#[test]
fn l1786_reinsertion_and_full_multiplicity() {
    let t = KnotVector::clamped(7, 3, 0.0, 4.0).unwrap();
    let c = BSplineCurve::new(t, vec![0.0, 3.0, -1.0, 4.0, 2.0, 5.0, 1.0]).unwrap();
    // re-inserting the existing knot 2 (μ̄ = 2) creates n − μ̄ + 1 = 2 new points
    let once = c.insert_knot(2.0).unwrap();
    let new_points = once
        .points()
        .iter()
        .filter(|p| !c.points().contains(p))
        .count();
    assert_eq!(new_points, 2);
    // at multiplicity n the curve passes through a control point
    let full = c.insert_knot_times(2.0, 2).unwrap();
    assert!(
        full.points()
            .iter()
            .any(|p| (*p - c.eval(2.0)).abs() < 1e-15)
    );
    assert!(c.insert_knot_times(2.0, 3).is_err());
}

#[test]
fn l1842_quadratic_midpoint_insertion() {
    // T = (0,0,0,1,2,3,4,5,6,7,7,7), insert 5/2, 7/2, 9/2 (global indices, derived)
    let t = KnotVector::new(
        vec![0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 7.0, 7.0],
        2,
    )
    .unwrap();
    let d: Vec<f64> = (0..9).map(|i| (i * i) as f64).collect();
    let c = BSplineCurve::new(t, d.clone()).unwrap();
    let r = c.refine(&[2.5, 3.5, 4.5]).unwrap();
    let p = r.points();
    assert_eq!(p.len(), 12);
    assert_eq!(&p[..3], &d[..3]);
    assert_eq!(p[3], 0.25 * d[2] + 0.75 * d[3]);
    assert_eq!(p[4], 0.75 * d[3] + 0.25 * d[4]);
    assert_eq!(p[5], 0.25 * d[3] + 0.75 * d[4]);
    assert_eq!(p[6], 0.75 * d[4] + 0.25 * d[5]);
    assert_eq!(p[7], 0.25 * d[4] + 0.75 * d[5]);
    assert_eq!(p[8], 0.75 * d[5] + 0.25 * d[6]);
    assert_eq!(&p[9..], &d[6..]);
}

#[test]
fn l1874_chaikin_and_l1891_cubic_rules() {
    // open uniform knots: the midpoint refinement equals the stencils
    let d = vec![
        v2(0.0, 0.0),
        v2(2.0, 3.0),
        v2(5.0, 3.0),
        v2(6.0, 0.0),
        v2(9.0, 1.0),
        v2(10.0, 4.0),
    ];
    let q = BSplineCurve::new(KnotVector::uniform(6, 2, 0.0, 8.0).unwrap(), d.clone()).unwrap();
    let ch = chaikin(&d).unwrap();
    assert_eq!(ch.len(), 2 * d.len() - 2);
    assert_eq!(ch[0], d[0] * 0.75 + d[1] * 0.25);
    assert_eq!(ch[1], d[0] * 0.25 + d[1] * 0.75);
    assert_all_close(q.subdivide_uniform().unwrap().points(), &ch, 1e-15);
    let c = BSplineCurve::new(KnotVector::uniform(6, 3, 0.0, 9.0).unwrap(), d.clone()).unwrap();
    let cs = cubic_subdivision(&d).unwrap();
    assert_eq!(cs[0], (d[0] + d[1]) * 0.5);
    assert_eq!(cs[1], (d[0] + d[1] * 6.0 + d[2]) / 8.0);
    assert_all_close(c.subdivide_uniform().unwrap().points(), &cs, 1e-15);
}

#[test]
fn l1887_clamped_cubic_subdivision_rules() {
    // L1887-L1889 prints wrong index ranges and end rules; these are the corrected ones (m = 8).
    let t = KnotVector::clamped(8, 3, 0.0, 5.0).unwrap();
    let d: Vec<DVec2> = (0..8).map(|i| v2(i as f64, ((i * 7) % 5) as f64)).collect();
    let c = BSplineCurve::new(t, d.clone()).unwrap();
    let s = c.subdivide_uniform().unwrap();
    let want = [
        d[0],
        (d[0] + d[1]) / 2.0,
        (d[1] * 3.0 + d[2]) / 4.0,
        (d[1] * 3.0 + d[2] * 11.0 + d[3] * 2.0) / 16.0,
        (d[2] + d[3]) / 2.0,
        (d[2] + d[3] * 6.0 + d[4]) / 8.0,
        (d[3] + d[4]) / 2.0,
        (d[3] + d[4] * 6.0 + d[5]) / 8.0,
        (d[4] + d[5]) / 2.0,
        (d[4] * 2.0 + d[5] * 11.0 + d[6] * 3.0) / 16.0,
        (d[5] + d[6] * 3.0) / 4.0,
        (d[6] + d[7]) / 2.0,
        d[7],
    ];
    assert_all_close(s.points(), &want, 1e-15);
}

#[test]
fn l1957_greville_abscissae() {
    let t = KnotVector::clamped(8, 3, 0.0, 5.0).unwrap();
    assert_all_close(
        &t.greville(),
        &[0.0, 1.0 / 3.0, 1.0, 2.0, 3.0, 4.0, 14.0 / 3.0, 5.0],
        1e-15,
    );
    // linear precision Σ N_i t*_i = u
    let c = BSplineCurve::new(t.clone(), t.greville()).unwrap();
    for u in [0.0, 0.7, 2.2, 4.9, 5.0] {
        assert_close(c.eval(u), u, 1e-14);
    }
}

#[test]
fn l1988_natural_end_condition_coefficients() {
    // F''(t3) = a0 d0 + a1 d1 + a2 d2 on arbitrary knots
    let t = vec![0.0, 0.0, 0.0, 0.0, 0.7, 1.9, 2.4, 3.0, 3.0, 3.0, 3.0];
    let kv = KnotVector::new(t.clone(), 3).unwrap();
    let d = vec![1.0, -2.0, 0.5, 3.0, 2.0, -1.0, 0.0];
    let c = BSplineCurve::new(kv, d.clone()).unwrap();
    let a0 = 6.0 / ((t[4] - t[2]) * (t[4] - t[1]));
    let a1 = -6.0 / (t[4] - t[2]) * (1.0 / (t[5] - t[2]) + 1.0 / (t[4] - t[1]));
    let a2 = 6.0 / ((t[4] - t[2]) * (t[5] - t[2]));
    assert_close(c.deriv(t[3], 2), a0 * d[0] + a1 * d[1] + a2 * d[2], 1e-13);
    // clamped knots with a natural end: d0 = c0 and d_{m−1} = c_{m−3} (the text prints c_{m−1})
    let x = [0.0, 0.7, 1.9, 2.4, 3.0];
    let cs = [1.0, 0.0, 2.0, -1.0, 0.5];
    let s = interpolate_cubic(&cs, &x, CubicEnds::Natural).unwrap();
    assert_eq!(s.points().len(), cs.len() + 2);
    assert_eq!(s.points()[0], cs[0]);
    assert_eq!(s.points()[s.points().len() - 1], cs[cs.len() - 1]);
    assert!(s.deriv(0.0, 2).abs() < 1e-12 && s.deriv(3.0, 2).abs() < 1e-12);
}

#[test]
fn l2029_clamped_uniform_interpolation_rows() {
    // N(t4 = 1) = (1/4, 7/12, 1/6), interior (1/6, 2/3, 1/6), N(t_{m−1}) = (1/6, 7/12, 1/4)
    // (L2033 prints the last two rows un-mirrored)
    let t = KnotVector::clamped(8, 3, 0.0, 5.0).unwrap();
    let mut b = [0.0; 4];
    // at a simple knot t_j the non-zero functions are N_{j−3}, N_{j−2}, N_{j−1}
    let j = t.basis(1.0, &mut b).unwrap();
    assert_eq!(j, 4);
    assert_all_close(&b, &[0.25, 7.0 / 12.0, 1.0 / 6.0, 0.0], 1e-15);
    t.basis(2.0, &mut b).unwrap();
    assert_all_close(&b[..3], &[1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0], 1e-15);
    t.basis(4.0, &mut b).unwrap();
    assert_all_close(&b[..3], &[1.0 / 6.0, 7.0 / 12.0, 0.25], 1e-15);
    // a'1 = 3/2, a'2 = −1/2 from −a1/a0, −a2/a0 on these knots
    let k = t.knots();
    let (a0, a1, a2) = (
        6.0 / ((k[4] - k[2]) * (k[4] - k[1])),
        -6.0 / (k[4] - k[2]) * (1.0 / (k[5] - k[2]) + 1.0 / (k[4] - k[1])),
        6.0 / ((k[4] - k[2]) * (k[5] - k[2])),
    );
    assert_close(-a1 / a0, 1.5, 1e-15);
    assert_close(-a2 / a0, -0.5, 1e-15);
}

#[test]
fn l2060_parametrizations_and_averaged_knots() {
    let c = [v2(0.0, 0.0), v2(3.0, 4.0), v2(3.0, 5.0), v2(9.0, 13.0)];
    let chordal = parametrize(
        &c,
        Parametrization::Chordal,
        Interval::new(0.0, 16.0).unwrap(),
    )
    .unwrap();
    assert_eq!(chordal, vec![0.0, 5.0, 6.0, 16.0]);
    let cen = parametrize(&c, Parametrization::Centripetal, Interval::UNIT).unwrap();
    let s = [5f64.sqrt(), 1.0, 10f64.sqrt()];
    let total: f64 = s.iter().sum();
    assert_all_close(
        &cen,
        &[0.0, s[0] / total, (s[0] + s[1]) / total, 1.0],
        1e-15,
    );
    let uni = parametrize(
        &c,
        Parametrization::Uniform,
        Interval::new(2.0, 5.0).unwrap(),
    )
    .unwrap();
    assert_eq!(uni, vec![2.0, 3.0, 4.0, 5.0]);
    let p = parametrize(&c, Parametrization::Exponent(1.0), Interval::UNIT).unwrap();
    assert_eq!(p[1], 5.0 / 16.0);
    // L2079: t_i = (x_{i−3} + x_{i−2} + x_{i−1})/3
    let x = [0.0, 1.0, 3.0, 4.0, 7.0, 8.0];
    let t = knots_by_averaging(&x, 3).unwrap();
    assert_all_close(&t.knots()[4..6], &[8.0 / 3.0, 14.0 / 3.0], 1e-15);
}

#[test]
fn end_conditions_reproduce_what_they_should() {
    // Bessel tangents are exact for quadratic data, so the C2 cubic through a
    // parabola with them is the parabola; exact tangents reproduce cubics.
    let x = [0.0, 0.4, 1.1, 1.5, 2.6, 3.0];
    let q: Vec<f64> = x.iter().map(|u| 1.0 - 2.0 * u + 0.5 * u * u).collect();
    let s = interpolate_cubic(&q, &x, CubicEnds::Bessel).unwrap();
    let cu = |u: f64| u * u * u - u;
    let c: Vec<f64> = x.iter().map(|&u| cu(u)).collect();
    let t = interpolate_cubic(&c, &x, CubicEnds::Tangents(-1.0, 3.0 * 9.0 - 1.0)).unwrap();
    let nak = interpolate_cubic(&c, &x, CubicEnds::NotAKnot).unwrap();
    for k in 0..=30 {
        let u = 3.0 * k as f64 / 30.0;
        assert_close(s.eval(u), 1.0 - 2.0 * u + 0.5 * u * u, 1e-13);
        assert_close(t.eval(u), cu(u), 1e-13);
        assert_close(nak.eval(u), cu(u), 1e-13);
    }
}

#[test]
fn closed_curves() {
    let sq = vec![v2(0.0, 0.0), v2(1.0, 0.0), v2(1.0, 1.0), v2(0.0, 1.0)];
    for n in 1..=3 {
        let c = BSplineCurve::periodic(sq.clone(), n).unwrap();
        assert_eq!(c.domain(), Interval::new(0.0, 4.0).unwrap());
        for k in 0..n {
            assert_close(c.deriv(0.0, k), c.deriv(4.0, k), 1e-13);
        }
        // the symmetric square gives a curve symmetric about its centre
        assert_close(c.eval(0.3) + c.eval(2.3), v2(1.0, 1.0), 1e-14);
    }
}
