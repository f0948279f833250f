//! The numeric examples of the lecture (seed 000), chapters 2 and 3, as
//! tests. `Lnnn` is the line of the seed text; where the text errs, the
//! corrected value is used and the seed line is quoted.

use casteljau::curve::interpolate::{CatmullRomEnds, CatmullRomTangents, catmull_rom};
use casteljau::glam::DVec2;
use casteljau::poly::{
    bernstein_all, bernstein_to_monomial, blossom_monomial, lagrange_to_monomial,
    monomial_to_bernstein,
};
use casteljau::prelude::*;
use casteljau::{BezierCurve, BezierSpline, Interval, LagrangeBasis, MonomialCurve};
use casteljau_tests::{assert_all_close, assert_close, v2, v3};

fn parabola() -> BezierCurve<DVec2> {
    // lecture L665 / L805: F = (u, u²) over [-1, 1]
    BezierCurve::with_interval(
        vec![v2(-1.0, 1.0), v2(0.0, -1.0), v2(1.0, 1.0)],
        Interval::new(-1.0, 1.0).unwrap(),
    )
    .unwrap()
}

#[test]
fn l328_polynomial_curve() {
    // a0 = (0,2,1), a1 = (-1,0,3), a2 = (1,-2,1), a3 = (7,1,5)
    let p = MonomialCurve::new(vec![
        v3(0.0, 2.0, 1.0),
        v3(-1.0, 0.0, 3.0),
        v3(1.0, -2.0, 1.0),
        v3(7.0, 1.0, 5.0),
    ])
    .unwrap();
    // P(u) = (-u + u² + 7u³, 2 - 2u² + u³, 1 + 3u + u² + 5u³)
    for u in [-1.5, -0.25, 0.0, 0.5, 3.0] {
        let want = v3(
            -u + u * u + 7.0 * u * u * u,
            2.0 - 2.0 * u * u + u * u * u,
            1.0 + 3.0 * u + u * u + 5.0 * u * u * u,
        );
        assert_close(p.eval(u), want, 1e-15);
    }
    assert_eq!(p.eval(1.0), v3(7.0, 1.0, 10.0));
    assert_eq!(p.eval(2.0), v3(58.0, 2.0, 51.0));
}

#[test]
fn l377_lagrange_basis() {
    let l = LagrangeBasis::new(vec![0.0, 0.5, 1.0]).unwrap();
    let mut v = [0.0; 3];
    l.eval_all(0.25, &mut v).unwrap();
    assert_eq!(v, [0.375, 0.75, -0.125]);
    l.eval_all(2.0, &mut v).unwrap();
    assert_eq!(v, [3.0, -8.0, 6.0]);
    // L_0 = 2(u - 1/2)(u - 1) = 1 - 3u + 2u², L_1 = 4u - 4u², L_2 = -u + 2u²
    let m = lagrange_to_monomial(&[0.0, 0.5, 1.0]).unwrap();
    assert_eq!(
        m.as_slice(),
        &[1.0, 0.0, 0.0, -3.0, 4.0, -1.0, 2.0, -4.0, 2.0]
    );
    // L_i(t_j) = δ_ij (Thm. 2.1)
    for (j, &t) in l.nodes().iter().enumerate() {
        l.eval_all(t, &mut v).unwrap();
        for (i, x) in v.iter().enumerate() {
            assert_eq!(*x, if i == j { 1.0 } else { 0.0 });
        }
    }
}

#[test]
fn l440_bernstein_examples() {
    let mut b = [0.0; 3];
    for u in [0.0, 0.3, 0.5, 1.0] {
        bernstein_all(2, u, &mut b).unwrap();
        assert_close(b[0], (1.0 - u) * (1.0 - u), 1e-16);
        assert_close(b[1], 2.0 * u * (1.0 - u), 1e-16);
        assert_close(b[2], u * u, 1e-16);
    }
    let mut b3 = [0.0; 4];
    bernstein_all(3, 1.0 / 3.0, &mut b3).unwrap();
    assert_all_close(
        &b3,
        &[8.0 / 27.0, 12.0 / 27.0, 6.0 / 27.0, 1.0 / 27.0],
        1e-15,
    );
}

#[test]
fn l504_basis_change() {
    // (a0,a1,a2) = [[1,0,0],[-2,2,0],[1,-2,1]] (b0,b1,b2)
    let m = bernstein_to_monomial(2, Interval::UNIT).unwrap();
    assert_eq!(
        m.as_slice(),
        &[1.0, 0.0, 0.0, -2.0, 2.0, 0.0, 1.0, -2.0, 1.0]
    );
    // and back
    let inv = monomial_to_bernstein(2, Interval::UNIT).unwrap();
    assert_eq!(
        inv.mul(&m).unwrap(),
        casteljau::Matrix::identity(3).unwrap()
    );
}

#[test]
fn l577_blossom_table() {
    let (u1, u2, u3) = (0.3, -1.5, 2.0);
    // n = 2: u -> (u1+u2)/2, u² -> u1u2
    assert_eq!(
        blossom_monomial(&[0.0, 1.0, 0.0], &[u1, u2]).unwrap(),
        (u1 + u2) / 2.0
    );
    assert_eq!(
        blossom_monomial(&[0.0, 0.0, 1.0], &[u1, u2]).unwrap(),
        u1 * u2
    );
    // n = 3: u -> (u1+u2+u3)/3, u² -> (u1u2+u1u3+u2u3)/3, u³ -> u1u2u3
    let args = [u1, u2, u3];
    assert_close(
        blossom_monomial(&[0.0, 1.0, 0.0, 0.0], &args).unwrap(),
        (u1 + u2 + u3) / 3.0,
        1e-15,
    );
    assert_close(
        blossom_monomial(&[0.0, 0.0, 1.0, 0.0], &args).unwrap(),
        (u1 * u2 + u1 * u3 + u2 * u3) / 3.0,
        1e-15,
    );
    assert_close(
        blossom_monomial(&[0.0, 0.0, 0.0, 1.0], &args).unwrap(),
        u1 * u2 * u3,
        1e-15,
    );
}

#[test]
fn l594_blossom_of_the_parabola() {
    // F = (u, u²): f(u1, u2) = ((u1+u2)/2, u1u2)
    let f = MonomialCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap();
    assert_eq!(f.blossom(&[0.0, 0.0]).unwrap(), v2(0.0, 0.0));
    assert_eq!(f.blossom(&[0.0, 1.0]).unwrap(), v2(0.5, 0.0));
    assert_eq!(f.blossom(&[1.0, 0.0]).unwrap(), v2(0.5, 0.0));
    assert_eq!(f.blossom(&[1.0, 1.0]).unwrap(), v2(1.0, 1.0));
    // Corollary 2.1: the Bernstein coefficients over [0,1] are f(0^(n-k), 1^k)
    let b = BezierCurve::from_monomial(&f, Interval::UNIT).unwrap();
    assert_eq!(b.points(), &[v2(0.0, 0.0), v2(0.5, 0.0), v2(1.0, 1.0)]);
}

#[test]
fn l665_control_points_over_minus_one_one() {
    // L665 prints b0 = f(-1,1); the correct value (L805) is f(-1,-1) = (-1, 1).
    let f = MonomialCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap();
    let b = BezierCurve::from_monomial(&f, Interval::new(-1.0, 1.0).unwrap()).unwrap();
    assert_eq!(b.points(), parabola().points());
    assert_eq!(f.blossom(&[-1.0, -1.0]).unwrap(), v2(-1.0, 1.0));
    assert_eq!(f.blossom(&[-1.0, 1.0]).unwrap(), v2(0.0, -1.0));
}

#[test]
fn l799_de_casteljau_of_the_parabola_at_zero() {
    let s = parabola().de_casteljau(0.0).unwrap();
    assert_eq!(s.level(1), &[v2(-0.5, 0.0), v2(0.5, 0.0)]);
    assert_eq!(s.level(2), &[v2(0.0, 0.0)]);
    // intermediate points are blossom values f(u^j, s^(n-j-i), t^i) (L790)
    assert_eq!(parabola().blossom(&[0.0, -1.0]).unwrap(), s.level(1)[0]);
    assert_eq!(parabola().blossom(&[0.0, 1.0]).unwrap(), s.level(1)[1]);
}

#[test]
fn l816_blossom_in_both_orders() {
    let c = parabola();
    // order (0, then 1/2)
    assert_eq!(c.blossom(&[-1.0, 0.0]).unwrap(), v2(-0.5, 0.0));
    assert_eq!(c.blossom(&[0.0, 1.0]).unwrap(), v2(0.5, 0.0));
    assert_eq!(c.blossom(&[0.0, 0.5]).unwrap(), v2(0.25, 0.0));
    // order (1/2, then 0)
    assert_eq!(c.blossom(&[-1.0, 0.5]).unwrap(), v2(-0.25, -0.5));
    assert_eq!(c.blossom(&[0.5, 1.0]).unwrap(), v2(0.75, 0.5));
    assert_eq!(c.blossom(&[0.5, 0.0]).unwrap(), v2(0.25, 0.0));
}

#[test]
fn l714_end_tangents() {
    // F'(s) = n/(t-s)(b1 - b0), F'(t) = n/(t-s)(b_n - b_{n-1}) (minus signs lost at L714)
    let c = parabola();
    let (d0, d1) = c.end_tangents().unwrap();
    assert_eq!(d0, v2(1.0, -2.0)); // F'(u) = (1, 2u) at u = -1
    assert_eq!(d1, v2(1.0, 2.0));
    assert_eq!(c.deriv(-1.0, 1), d0);
    assert_eq!(c.deriv(0.25, 2), v2(0.0, 2.0));
}

#[test]
fn l966_elevation_three_to_four() {
    // rows [1,0,0,0], [1/4,3/4,0,0], [0,1/2,1/2,0], [0,0,3/4,1/4], [0,0,0,1] (L1044)
    let want = [
        [1.0, 0.0, 0.0, 0.0],
        [0.25, 0.75, 0.0, 0.0],
        [0.0, 0.5, 0.5, 0.0],
        [0.0, 0.0, 0.75, 0.25],
        [0.0, 0.0, 0.0, 1.0],
    ];
    for j in 0..4 {
        let mut e = vec![0.0; 4];
        e[j] = 1.0;
        let col = BezierCurve::new(e).unwrap().elevate().unwrap();
        for (i, row) in want.iter().enumerate() {
            assert_eq!(col.points()[i], row[j], "row {i}, column {j}");
        }
    }
}

#[test]
fn l1008_degree_reduction_is_exact() {
    let c = BezierCurve::new(vec![
        v2(0.0, 0.0),
        v2(0.0, 20.0),
        v2(40.0, 20.0),
        v2(40.0, 0.0),
    ])
    .unwrap();
    let r = c.reduce().unwrap();
    assert_eq!(
        r.curve.points(),
        &[v2(-4.0, 0.0), v2(20.0, 30.0), v2(44.0, 0.0)]
    );
    // the end points are not kept (L1031)
    assert_ne!(r.curve.start_point(), c.start_point());
    // (AᵀA)⁻¹Aᵀ = (1/20)[[19,3,-3,1],[-5,15,15,-5],[1,-3,3,19]] (L1082)
    let pinv = [
        [19.0, 3.0, -3.0, 1.0],
        [-5.0, 15.0, 15.0, -5.0],
        [1.0, -3.0, 3.0, 19.0],
    ];
    for j in 0..4 {
        let mut e = vec![0.0; 4];
        e[j] = 1.0;
        let col = BezierCurve::new(e).unwrap().reduce().unwrap().curve;
        for i in 0..3 {
            assert_eq!(col.points()[i], pinv[i][j] / 20.0, "entry ({i},{j})");
        }
    }
    // the reported error bounds the distance of the curves
    let worst = (0..=200)
        .map(|k| k as f64 / 200.0)
        .map(|u| (c.eval(u) - r.curve.eval(u)).length())
        .fold(0.0, f64::max);
    assert!(worst <= r.error + 1e-12);
    assert!(r.error > 0.0);
}

#[test]
fn l1176_c2_continuation_of_the_parabola() {
    // [r, s] = [-1, 1] continued onto [1, 3]: c = (1,1), (2,3), (3,9) = f(1,1), f(1,3), f(3,3)
    let c = parabola().ck_continuation(3.0, 2).unwrap();
    assert_eq!(c, vec![v2(1.0, 1.0), v2(2.0, 3.0), v2(3.0, 9.0)]);
    let next = BezierCurve::with_interval(c, Interval::new(1.0, 3.0).unwrap()).unwrap();
    let s = BezierSpline::new(vec![parabola(), next.clone()]).unwrap();
    assert_eq!(s.continuity(0, 1e-12).unwrap(), Some(2)); // one polynomial
    // the continuation is the parabola itself
    for u in [1.0, 1.5, 2.0, 3.0] {
        assert_close(next.eval(u), v2(u, u * u), 1e-15);
    }
    // C1 only: the extrapolation factor is 2 (t = 2s - r)
    let c1 = parabola().ck_continuation(3.0, 1).unwrap();
    assert_eq!(c1[1], v2(1.0, 1.0) + (v2(1.0, 1.0) - v2(0.0, -1.0)) * 1.0);
}

#[test]
fn l1205_catmull_rom_lecture_check() {
    // h = 2, p_{i-1} = (0,0), p_i = (1,2), p_{i+1} = (3,3): b1 = (2,3) and (3/h)(b1 - b0) = ½(p_{i+1} - p_{i-1})
    let p = [v2(0.0, 0.0), v2(1.0, 2.0), v2(3.0, 3.0), v2(4.0, 0.0)];
    let s = catmull_rom(
        &p,
        &[0.0, 1.0, 3.0, 4.0],
        CatmullRomEnds::Natural,
        CatmullRomTangents::Lecture,
    )
    .unwrap();
    let seg = &s.segments()[1];
    assert_eq!(seg.points()[1], v2(2.0, 3.0));
    assert_eq!(
        (seg.points()[1] - seg.points()[0]) * 1.5,
        (p[2] - p[0]) * 0.5
    );
    // natural ends: F''(t_0) = F''(t_k) = 0 (L1245-L1247)
    assert!(s.deriv(0.0, 2).length() < 1e-14);
    assert!(s.segments()[2].deriv(4.0, 2).length() < 1e-14);
    // C1 at interior joins
    assert!(s.is_ck(0, 1, 1e-14).unwrap() && s.is_ck(1, 1, 1e-14).unwrap());
}

#[test]
fn l882_lemma_3_1_bound_holds_for_flattening() {
    let c = BezierCurve::new(vec![
        v3(0.0, 0.0, 0.0),
        v3(1.0, 3.0, -1.0),
        v3(2.0, -3.0, 2.0),
        v3(3.0, 0.0, 0.0),
    ])
    .unwrap();
    for tol in [1e-1, 1e-3, 1e-6] {
        let mut params = Vec::new();
        c.flatten_with(tol, &mut |u, _| params.push(u)).unwrap();
        for w in params.windows(2) {
            let (a, b) = (c.eval(w[0]), c.eval(w[1]));
            for k in 1..32 {
                let x = k as f64 / 32.0;
                let u = w[0] + x * (w[1] - w[0]);
                let dev = (c.eval(u) - (a + (b - a) * x)).length();
                assert!(dev <= tol * (1.0 + 1e-9), "deviation {dev} > {tol}");
            }
        }
    }
}

#[test]
fn l906_uniform_drawing() {
    let c = BezierCurve::new(vec![v2(0.0, 0.0), v2(1.0, 2.0), v2(3.0, 2.0), v2(2.0, 0.0)]).unwrap();
    let s = c.sample_uniform(5).unwrap();
    let want: Vec<DVec2> = [0.0, 0.25, 0.5, 0.75, 1.0]
        .iter()
        .map(|&u| c.eval(u))
        .collect();
    assert_eq!(s, want);
}
