//! The numeric examples of the chapter on Bézier methods (seed 001),
//! §6.1-6.14, as tests. `Lnnn` is the line of the seed text; where the
//! book errs, the corrected value is used and the seed line is quoted.

use casteljau::curve::bezier::{FunctionBezier, tension_matrix};
use casteljau::curve::bezier_spline::{c1_join_point, c1_previous_point};
use casteljau::curve::interpolate::{chapter_interpolant, interpolating_bezier};
use casteljau::glam::{DVec2, DVec3};
use casteljau::poly::{
    bernstein, bernstein_to_lagrange, bernstein_to_monomial, binomial_u64, chapter_basis_matrix,
    monomial_to_bernstein, pascal_row,
};
use casteljau::{BezierCurve, Interval, MonomialCurve};
use casteljau_tests::{assert_all_close, assert_close, v2, v3};

const EX_6_10: [[f64; 3]; 4] = [
    [0.0, 1.0, 1.0],
    [1.0, 1.0, 0.0],
    [4.0, 2.0, 0.0],
    [6.0, 1.0, 1.0],
];
const EX_6_14: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [2.0, 0.0]];

fn ex_6_10() -> BezierCurve<DVec3> {
    BezierCurve::new(EX_6_10.iter().map(|p| v3(p[0], p[1], p[2])).collect()).unwrap()
}

fn ex_6_14() -> BezierCurve<DVec2> {
    BezierCurve::new(EX_6_14.iter().map(|p| v2(p[0], p[1])).collect()).unwrap()
}

/// The matrix of a linear map of control values, column by column.
fn matrix_of(n: usize, op: impl Fn(BezierCurve<f64>) -> Vec<f64>) -> Vec<Vec<f64>> {
    let cols: Vec<Vec<f64>> = (0..=n)
        .map(|j| {
            let mut e = vec![0.0; n + 1];
            e[j] = 1.0;
            op(BezierCurve::new(e).unwrap())
        })
        .collect();
    (0..cols[0].len())
        .map(|i| cols.iter().map(|c| c[i]).collect())
        .collect()
}

#[test]
fn l28_pascal_triangle() {
    // L28 flattens and truncates the triangle; rows 0-5 are standard.
    let rows: [&[f64]; 6] = [
        &[1.0],
        &[1.0, 1.0],
        &[1.0, 2.0, 1.0],
        &[1.0, 3.0, 3.0, 1.0],
        &[1.0, 4.0, 6.0, 4.0, 1.0],
        &[1.0, 5.0, 10.0, 10.0, 5.0, 1.0],
    ];
    for (n, want) in rows.iter().enumerate() {
        let mut r = vec![0.0; n + 1];
        pascal_row(n, &mut r).unwrap();
        assert_eq!(&r[..], *want);
    }
    assert_eq!(binomial_u64(67, 33).unwrap(), 14226520737620288370);
    assert!(binomial_u64(68, 34).is_err());
}

#[test]
fn l232_basis_matrices_n1_to_n7() {
    // Fig. 6.3 at L232 garbles N5-N7 (rows repeated, lost, N7 row 4 starting "-35"); the
    // values below follow eq. 6.10 and are checked against the matrices the chapter prints.
    let want: [&[&[f64]]; 7] = [
        &[&[-1.0, 1.0], &[1.0, 0.0]],
        &[&[1.0, -2.0, 1.0], &[-2.0, 2.0, 0.0], &[1.0, 0.0, 0.0]],
        &[
            &[-1.0, 3.0, -3.0, 1.0],
            &[3.0, -6.0, 3.0, 0.0],
            &[-3.0, 3.0, 0.0, 0.0],
            &[1.0, 0.0, 0.0, 0.0],
        ],
        &[
            &[1.0, -4.0, 6.0, -4.0, 1.0],
            &[-4.0, 12.0, -12.0, 4.0, 0.0],
            &[6.0, -12.0, 6.0, 0.0, 0.0],
            &[-4.0, 4.0, 0.0, 0.0, 0.0],
            &[1.0, 0.0, 0.0, 0.0, 0.0],
        ],
        &[
            &[-1.0, 5.0, -10.0, 10.0, -5.0, 1.0],
            &[5.0, -20.0, 30.0, -20.0, 5.0, 0.0],
            &[-10.0, 30.0, -30.0, 10.0, 0.0, 0.0],
            &[10.0, -20.0, 10.0, 0.0, 0.0, 0.0],
            &[-5.0, 5.0, 0.0, 0.0, 0.0, 0.0],
            &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        ],
        &[
            &[1.0, -6.0, 15.0, -20.0, 15.0, -6.0, 1.0],
            &[-6.0, 30.0, -60.0, 60.0, -30.0, 6.0, 0.0],
            &[15.0, -60.0, 90.0, -60.0, 15.0, 0.0, 0.0],
            &[-20.0, 60.0, -60.0, 20.0, 0.0, 0.0, 0.0],
            &[15.0, -30.0, 15.0, 0.0, 0.0, 0.0, 0.0],
            &[-6.0, 6.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        ],
        &[
            &[-1.0, 7.0, -21.0, 35.0, -35.0, 21.0, -7.0, 1.0],
            &[7.0, -42.0, 105.0, -140.0, 105.0, -42.0, 7.0, 0.0],
            &[-21.0, 105.0, -210.0, 210.0, -105.0, 21.0, 0.0, 0.0],
            &[35.0, -140.0, 210.0, -140.0, 35.0, 0.0, 0.0, 0.0],
            &[-35.0, 105.0, -105.0, 35.0, 0.0, 0.0, 0.0, 0.0],
            &[21.0, -42.0, 21.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            &[-7.0, 7.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        ],
    ];
    for (k, rows) in want.iter().enumerate() {
        let n = k + 1;
        let m = chapter_basis_matrix(n).unwrap();
        for (r, row) in rows.iter().enumerate() {
            assert_eq!(m.row(r), *row, "N{n} row {r}");
        }
        // symmetric, zero below the anti-diagonal, and P(t) = T(t)·N·P (eq. 6.9)
        assert_eq!(m, m.transpose());
        let c = BezierCurve::new((0..=n).map(|i| (i * i) as f64 - 2.0).collect()).unwrap();
        let coeffs = m.apply(c.points()).unwrap();
        for t in [0.0f64, 0.3, 1.0] {
            let tt: f64 = coeffs
                .iter()
                .enumerate()
                .map(|(r, a)| a * t.powi((n - r) as i32))
                .sum();
            assert_close(tt, c.eval(t), 1e-13);
        }
    }
    // N = A·B with B = diag(C(n, c)) and A[r][c] = C(n-c, n-r-c)(-1)^(n-r-c) (L220 corrected)
    let n4 = chapter_basis_matrix(4).unwrap();
    assert_eq!(n4.get(1, 1) / 4.0, 3.0); // A[1][1] = C(3, 2)(-1)^2 = 3
}

#[test]
fn ex_6_3_power_to_bezier() {
    // P(t) = (1 + t + t², t³) -> (1,0), (4/3,0), (2,0), (3,1)
    let p =
        MonomialCurve::new(vec![v2(1.0, 0.0), v2(1.0, 0.0), v2(1.0, 0.0), v2(0.0, 1.0)]).unwrap();
    let b = BezierCurve::from_monomial(&p, Interval::UNIT).unwrap();
    assert_all_close(
        b.points(),
        &[v2(1.0, 0.0), v2(4.0 / 3.0, 0.0), v2(2.0, 0.0), v2(3.0, 1.0)],
        1e-16,
    );
    // Ex. 6.4: over [-1, 1] the same polynomial in u = 2t - 1 ... round trip through both forms
    let back = b.to_monomial().unwrap();
    assert_all_close(back.coeffs(), p.coeffs(), 1e-15);
}

#[test]
fn ex_6_5_quartic_bernstein() {
    // B_{4,i} in power form, from the inverse basis change
    let m = bernstein_to_monomial(4, Interval::UNIT).unwrap();
    let want = [
        [1.0, -4.0, 6.0, -4.0, 1.0],
        [0.0, 4.0, -12.0, 12.0, -4.0],
        [0.0, 0.0, 6.0, -12.0, 6.0],
        [0.0, 0.0, 0.0, 4.0, -4.0],
        [0.0, 0.0, 0.0, 0.0, 1.0],
    ];
    for (i, coeffs) in want.iter().enumerate() {
        for (k, c) in coeffs.iter().enumerate() {
            assert_eq!(m.get(k, i), *c, "B_4,{i} coefficient of t^{k}");
        }
    }
    assert_eq!(bernstein(4, 1, 0.25), 27.0 / 64.0);
    assert_eq!(bernstein(4, 2, 0.5), 3.0 / 8.0);
    // the maximum of B_{n,i} is at i/n (§6.4.5)
    for i in 0..=4 {
        let peak = bernstein(4, i, i as f64 / 4.0);
        for k in 0..=100 {
            assert!(bernstein(4, i, k as f64 / 100.0) <= peak + 1e-16);
        }
    }
}

#[test]
fn l112_mathematica_cubic() {
    let c = BezierCurve::new(vec![v2(0.0, 0.0), v2(0.7, 1.0), v2(0.3, 1.0), v2(1.0, 0.0)]).unwrap();
    assert_eq!(c.eval(0.0), v2(0.0, 0.0));
    assert_close(c.eval(0.25), v2(113.0 / 320.0, 9.0 / 16.0), 1e-15);
    assert_close(c.eval(0.5), v2(0.5, 0.75), 1e-15);
    assert_close(c.eval(0.75), v2(207.0 / 320.0, 9.0 / 16.0), 1e-15);
    assert_eq!(c.eval(1.0), v2(1.0, 0.0));
    // P'(t) = (33t²/5 - 33t/5 + 21/10, 3 - 6t)
    for t in [0.0, 0.2, 0.5, 0.9, 1.0] {
        let want = v2(33.0 * t * t / 5.0 - 33.0 * t / 5.0 + 2.1, 3.0 - 6.0 * t);
        assert_close(c.deriv(t, 1), want, 1e-14);
    }
    // mirror symmetry x(1 - t) = 1 - x(t)
    for t in [0.1, 0.3, 0.45] {
        assert_close(c.eval(1.0 - t).x, 1.0 - c.eval(t).x, 1e-15);
    }
}

#[test]
fn l126_mathematica_space_curve() {
    let pts = [
        v3(1.0, 0.0, 0.0),
        v3(0.0, -3.0, 0.5),
        v3(-3.0, 0.0, 0.75),
        v3(0.0, 3.0, 1.0),
        v3(3.0, 0.0, 1.5),
        v3(0.0, -3.0, 1.75),
        v3(-1.0, 0.0, 2.0),
    ];
    let c = BezierCurve::new(pts.to_vec()).unwrap();
    assert_close(
        c.eval(0.25),
        v3(-157.0 / 256.0, -351.0 / 512.0, 9665.0 / 16384.0),
        1e-15,
    );
    assert_eq!(c.eval(0.5), v3(0.0, 3.0 / 8.0, 277.0 / 256.0));
    assert_close(
        c.eval(0.75),
        v3(157.0 / 256.0, -351.0 / 512.0, 25929.0 / 16384.0),
        1e-15,
    );
    assert_eq!(c.eval(1.0), v3(-1.0, 0.0, 2.0));
}

fn teardrop() -> BezierCurve<DVec2> {
    BezierCurve::new(vec![v2(0.0, 1.0), v2(5.0, 0.5), v2(0.0, 0.5), v2(0.0, 1.0)]).unwrap()
}

#[test]
fn fig_6_4_forward_differences() {
    // L408-L415 with dt = 0.01; L378 labels the last quantity "ddB", it is dddB.
    let fd = teardrop().forward_differences(100).unwrap();
    let t = fd.table().to_vec();
    assert_eq!(t[0], v2(0.0, 1.0));
    assert_close(t[1], v2(29403.0 / 200000.0, -297.0 / 20000.0), 1e-14);
    assert_close(t[2], v2(-591.0 / 100000.0, 3.0 / 10000.0), 1e-14);
    assert_close(t[3], v2(9.0 / 100000.0, 0.0), 1e-14);
    let pts: Vec<DVec2> = fd.collect();
    assert_eq!(pts.len(), 101); // Do[…, {t, 0, 1, dt}]
    assert_close(pts[1], v2(29403.0 / 200000.0, 19703.0 / 20000.0), 1e-15);
    assert_close(pts[50], v2(15.0 / 8.0, 5.0 / 8.0), 1e-13);
    assert!((pts[100] - v2(0.0, 1.0)).length() < 1e-12);
    let c = teardrop();
    for (j, p) in pts.iter().enumerate() {
        assert!((*p - c.eval(j as f64 / 100.0)).length() < 1e-12);
    }
}

#[test]
fn fig_6_4_forward_difference_drift_and_resync() {
    let c = teardrop();
    let steps = 100_000;
    let drift = |fd: casteljau::curve::bezier::ForwardDifferences<DVec2>| {
        fd.enumerate()
            .map(|(j, p)| (p - c.eval(j as f64 / steps as f64)).length())
            .fold(0.0, f64::max)
    };
    let plain = drift(c.forward_differences(steps).unwrap());
    let synced = drift(c.forward_differences(steps).unwrap().resync_every(256));
    // The chapter's float64 drift after 10^5 steps is about 2e-11.
    assert!(plain > 0.0 && plain < 1e-9, "drift {plain}");
    assert!(synced < plain, "resync {synced} vs plain {plain}");
    assert!(synced < 1e-12);
}

#[test]
fn l517_c1_join_erratum() {
    // P4 = Q0 = (6,-1), Q1 = (7,0), m = 5, n = 4. L521 prints P3 = (21/4, -9/4); the
    // correct value is (19/4, -9/4): 4(P4 - P3) = (5,5) = 5(Q1 - Q0).
    let p3 = c1_previous_point(v2(6.0, -1.0), v2(7.0, 0.0), 4, 5, 1.0, 1.0).unwrap();
    assert_eq!(p3, v2(19.0 / 4.0, -9.0 / 4.0));
    assert_ne!(p3, v2(21.0 / 4.0, -9.0 / 4.0));
    assert_eq!(
        (v2(6.0, -1.0) - p3) * 4.0,
        (v2(7.0, 0.0) - v2(6.0, -1.0)) * 5.0
    );
    // eq. 6.15: P4 = 5/9 Q1 + 4/9 P3
    let p4 = c1_join_point(p3, v2(7.0, 0.0), 4, 5, 1.0, 1.0).unwrap();
    assert_close(p4, v2(6.0, -1.0), 1e-15);
}

#[test]
fn ex_6_10_blossoms() {
    let c = ex_6_10();
    // P(t) = (-3t³+6t²+3t, -3t³+3t²+1, 3t²-3t+1)
    let m = c.to_monomial().unwrap();
    assert_eq!(
        m.coeffs(),
        &[
            v3(0.0, 1.0, 1.0),
            v3(3.0, 0.0, -3.0),
            v3(6.0, 3.0, 3.0),
            v3(-3.0, -3.0, 0.0)
        ]
    );
    // blossoms: f_x = -3uvw + 2(uv+uw+vw) + (u+v+w) etc.
    let (u, v, w) = (0.2, -1.3, 2.5);
    let (e1, e2, e3) = (u + v + w, u * v + u * w + v * w, u * v * w);
    let want = v3(
        -3.0 * e3 + 2.0 * e2 + e1,
        -3.0 * e3 + e2 + 1.0,
        e2 - e1 + 1.0,
    );
    assert_close(c.blossom(&[u, v, w]).unwrap(), want, 1e-14);
    assert_close(m.blossom(&[u, v, w]).unwrap(), want, 1e-14);
    // control points are blossom values f(0^(n-k) 1^k)
    for k in 0..=3 {
        let mut args = vec![0.0; 3 - k];
        args.extend(vec![1.0; k]);
        assert_eq!(m.blossom(&args).unwrap(), c.points()[k]);
    }
    assert_eq!(c.eval(0.5), v3(21.0 / 8.0, 11.0 / 8.0, 0.25));
    assert_close(
        c.eval(1.0 / 3.0),
        v3(14.0 / 9.0, 11.0 / 9.0, 1.0 / 3.0),
        1e-15,
    );
    // L837: the a1 term of (6.20) must be (a1/3)(u1+u2+u3); the diagonal checks it
    assert_close(m.blossom(&[0.4, 0.4, 0.4]).unwrap(), c.eval(0.4), 1e-15);
}

#[test]
fn ex_6_11_subdivision_matrices() {
    let left = matrix_of(3, |c| c.subdivide(0.5).unwrap().0.points().to_vec());
    let right = matrix_of(3, |c| c.subdivide(0.5).unwrap().1.points().to_vec());
    let l = [
        [1.0, 0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0, 0.0],
        [0.25, 0.5, 0.25, 0.0],
        [0.125, 0.375, 0.375, 0.125],
    ];
    let r = [
        [0.125, 0.375, 0.375, 0.125],
        [0.0, 0.25, 0.5, 0.25],
        [0.0, 0.0, 0.5, 0.5],
        [0.0, 0.0, 0.0, 1.0],
    ];
    for i in 0..4 {
        assert_eq!(left[i], l[i]);
        assert_eq!(right[i], r[i]);
    }
}

#[test]
fn ex_6_12_split_at_one_third() {
    let c = ex_6_10();
    let (l, r) = c.subdivide(1.0 / 3.0).unwrap();
    let tol = 1e-15;
    assert_all_close(
        l.points(),
        &[
            v3(0.0, 1.0, 1.0),
            v3(1.0 / 3.0, 1.0, 2.0 / 3.0),
            v3(8.0 / 9.0, 10.0 / 9.0, 4.0 / 9.0),
            v3(14.0 / 9.0, 11.0 / 9.0, 1.0 / 3.0),
        ],
        tol,
    );
    assert_all_close(
        r.points(),
        &[
            v3(14.0 / 9.0, 11.0 / 9.0, 1.0 / 3.0),
            v3(26.0 / 9.0, 13.0 / 9.0, 1.0 / 9.0),
            v3(14.0 / 3.0, 5.0 / 3.0, 1.0 / 3.0),
            v3(6.0, 1.0, 1.0),
        ],
        tol,
    );
    let s = c.de_casteljau(1.0 / 3.0).unwrap();
    assert_all_close(
        s.level(1),
        &[
            v3(1.0 / 3.0, 1.0, 2.0 / 3.0),
            v3(2.0, 4.0 / 3.0, 0.0),
            v3(14.0 / 3.0, 5.0 / 3.0, 1.0 / 3.0),
        ],
        tol,
    );
    assert_all_close(
        s.level(2),
        &[
            v3(8.0 / 9.0, 10.0 / 9.0, 4.0 / 9.0),
            v3(26.0 / 9.0, 13.0 / 9.0, 1.0 / 9.0),
        ],
        tol,
    );
    assert_eq!(s.left(), l.points());
    assert_eq!(s.right(), r.points());
    // L733 lists the left segment as "P0, P0123"; it is P0, P01, P012, P0123.
    assert_eq!(l.points().len(), 4);
    // (6.17a) with k = 2: P_012 = Σ B_{2,j}(t) P_j
    let t = 1.0 / 3.0;
    let p012 = c.points()[0] * bernstein(2, 0, t)
        + c.points()[1] * bernstein(2, 1, t)
        + c.points()[2] * bernstein(2, 2, t);
    assert_close(p012, l.points()[2], 1e-15);
}

#[test]
fn split_at_one_half() {
    let (l, r) = ex_6_10().subdivide(0.5).unwrap();
    assert_eq!(
        l.points(),
        &[
            v3(0.0, 1.0, 1.0),
            v3(0.5, 1.0, 0.5),
            v3(1.5, 1.25, 0.25),
            v3(21.0 / 8.0, 11.0 / 8.0, 0.25)
        ]
    );
    assert_eq!(
        r.points(),
        &[
            v3(21.0 / 8.0, 11.0 / 8.0, 0.25),
            v3(3.75, 1.5, 0.25),
            v3(5.0, 1.5, 0.5),
            v3(6.0, 1.0, 1.0)
        ]
    );
}

#[test]
fn ex_6_13_quadratic_elevated_twice() {
    let (p0, p1, p2) = (v2(0.0, 0.0), v2(3.0, 6.0), v2(6.0, 0.0));
    let c = BezierCurve::new(vec![p0, p1, p2]).unwrap();
    let once = c.elevate().unwrap();
    assert_eq!(
        once.points(),
        &[p0, (p0 + p1 * 2.0) / 3.0, (p1 * 2.0 + p2) / 3.0, p2]
    );
    let twice = c.elevate_by(2).unwrap();
    assert_eq!(
        twice.points(),
        &[
            p0,
            (p0 + p1) / 2.0,
            (p0 + p1 * 4.0 + p2) / 6.0,
            (p1 + p2) / 2.0,
            p2
        ]
    );
}

#[test]
fn ex_6_14_elevation() {
    let e = ex_6_14().elevate().unwrap();
    assert_eq!(
        e.points(),
        &[
            v2(0.0, 0.0),
            v2(0.75, 1.5),
            v2(2.0, 2.0),
            v2(2.75, 1.5),
            v2(2.0, 0.0)
        ]
    );
    let e2 = e.elevate().unwrap();
    assert_all_close(
        e2.points(),
        &[
            v2(0.0, 0.0),
            v2(0.6, 1.2),
            v2(1.5, 1.8),
            v2(2.3, 1.8),
            v2(2.6, 1.2),
            v2(2.0, 0.0),
        ],
        1e-15,
    );
    for t in [0.0, 0.2, 0.5, 0.8, 1.0] {
        assert_close(e.eval(t), ex_6_14().eval(t), 1e-15);
    }
}

#[test]
fn section_6_10_reparametrization_matrices() {
    let cases: [(f64, f64, [[f64; 4]; 4]); 6] = [
        (
            1.0,
            2.0,
            [
                [0.0, 0.0, 0.0, 1.0],
                [0.0, 0.0, -1.0, 2.0],
                [0.0, 1.0, -4.0, 4.0],
                [-1.0, 6.0, -12.0, 8.0],
            ],
        ),
        (
            0.0,
            2.0,
            [
                [1.0, 0.0, 0.0, 0.0],
                [-1.0, 2.0, 0.0, 0.0],
                [1.0, -4.0, 4.0, 0.0],
                [-1.0, 6.0, -12.0, 8.0],
            ],
        ),
        // Ex. 6.16 with x = 3/4
        (
            1.0,
            1.75,
            [
                [0.0, 0.0, 0.0, 1.0],
                [0.0, 0.0, -0.75, 1.75],
                [0.0, 9.0 / 16.0, -21.0 / 8.0, 49.0 / 16.0],
                [-27.0 / 64.0, 189.0 / 64.0, -441.0 / 64.0, 343.0 / 64.0],
            ],
        ),
        // Ex. 6.17
        (
            0.0,
            0.5,
            [
                [1.0, 0.0, 0.0, 0.0],
                [0.5, 0.5, 0.0, 0.0],
                [0.25, 0.5, 0.25, 0.0],
                [0.125, 0.375, 0.375, 0.125],
            ],
        ),
        (
            0.5,
            1.0,
            [
                [0.125, 0.375, 0.375, 0.125],
                [0.0, 0.25, 0.5, 0.25],
                [0.0, 0.0, 0.5, 0.5],
                [0.0, 0.0, 0.0, 1.0],
            ],
        ),
        (
            0.9,
            1.5,
            [
                [0.001, 0.027, 0.243, 0.729],
                [-0.005, -0.075, -0.135, 1.215],
                [0.025, 0.075, -1.125, 2.025],
                [-0.125, 1.125, -3.375, 3.375],
            ],
        ),
    ];
    for (a, b, want) in cases {
        let m = matrix_of(3, |c| c.restrict_to_unit(a, b).unwrap().points().to_vec());
        for i in 0..4 {
            assert_all_close(&m[i], &want[i], 1e-14);
        }
    }
    let m = matrix_of(3, |c| {
        c.restrict_to_unit(0.2, 1.1).unwrap().points().to_vec()
    });
    let want = [
        [64.0 / 125.0, 48.0 / 125.0, 12.0 / 125.0, 1.0 / 125.0],
        [-8.0 / 125.0, 84.0 / 125.0, 87.0 / 250.0, 11.0 / 250.0],
        [1.0 / 125.0, -87.0 / 500.0, 231.0 / 250.0, 121.0 / 500.0],
        [
            -1.0 / 1000.0,
            33.0 / 1000.0,
            -363.0 / 1000.0,
            1331.0 / 1000.0,
        ],
    ];
    for i in 0..4 {
        assert_all_close(&m[i], &want[i], 1e-14);
    }
}

#[test]
fn section_6_10_table_on_ex_6_14_points() {
    let c = ex_6_14();
    let table: [(f64, f64, [DVec2; 4]); 4] = [
        (
            0.0,
            0.5,
            [v2(0.0, 0.0), v2(0.5, 1.0), v2(1.25, 1.5), v2(1.75, 1.5)],
        ),
        (
            1.0,
            2.0,
            [
                v2(2.0, 0.0),
                v2(1.0, -2.0),
                v2(-3.0, -6.0),
                v2(-14.0, -12.0),
            ],
        ),
        (
            0.0,
            2.0,
            [v2(0.0, 0.0), v2(2.0, 4.0), v2(8.0, 0.0), v2(-14.0, -12.0)],
        ),
        (
            1.0,
            1.75,
            [
                v2(2.0, 0.0),
                v2(1.25, -1.5),
                v2(-19.0 / 16.0, -33.0 / 8.0),
                v2(-7.0, -63.0 / 8.0),
            ],
        ),
    ];
    for (a, b, want) in table {
        let q = c.restrict_to_unit(a, b).unwrap();
        assert_all_close(q.points(), &want, 1e-15);
        // Q(x) = P(a + x(b - a))
        for x in [0.0, 0.3, 1.0] {
            assert_close(q.eval(x), c.eval(a + x * (b - a)), 1e-14);
        }
    }
}

#[test]
fn section_6_11_tension() {
    let p: Vec<DVec2> = EX_6_14.iter().map(|q| v2(q[0], q[1])).collect();
    let table = [
        (0.0, v2(1.0, 0.0), v2(0.0, 0.0)),
        (1.0, v2(1.25, 0.5), v2(1.0, 2.0)),
        (3.0, v2(1.75, 1.5), v2(3.0, 6.0)),
        (6.0, v2(2.5, 3.0), v2(6.0, 12.0)),
    ];
    for (s, mid, d0) in table {
        let c = BezierCurve::cubic_with_tension(p[0], p[1], p[2], p[3], s).unwrap();
        assert_close(c.eval(0.5), mid, 1e-15);
        assert_close(c.deriv(0.0, 1), d0, 1e-15);
        // eq. 6.24 gives the same curve
        let m = tension_matrix(s).unwrap();
        let coeffs = m.apply(&p).unwrap();
        for t in [0.0f64, 0.25, 0.6, 1.0] {
            let via = coeffs[0] * t.powi(3) + coeffs[1] * t * t + coeffs[2] * t + coeffs[3];
            assert_close(via, c.eval(t), 1e-14);
        }
    }
    let c1 = BezierCurve::cubic_with_tension(p[0], p[1], p[2], p[3], 1.0).unwrap();
    assert_all_close(
        &c1.points()[1..3],
        &[v2(1.0 / 3.0, 2.0 / 3.0), v2(7.0 / 3.0, 2.0 / 3.0)],
        1e-15,
    );
    // s = 0: P'(t) = 6(t - t²)(P3 - P0), a constant direction (eq. 6.26)
    let c0 = BezierCurve::cubic_with_tension(p[0], p[1], p[2], p[3], 0.0).unwrap();
    for t in [0.1, 0.5, 0.7] {
        assert_close(c0.deriv(t, 1), (p[3] - p[0]) * (6.0 * (t - t * t)), 1e-15);
    }
}

#[test]
fn section_6_12_interpolant() {
    let p: Vec<DVec2> = [
        (0.5, 0.0),
        (0.5, 0.5),
        (0.0, 1.0),
        (1.0, 1.5),
        (1.5, 1.0),
        (1.0, 0.5),
    ]
    .iter()
    .map(|&(x, y)| v2(x, y))
    .collect();
    let s = chapter_interpolant(&p).unwrap();
    let seg = |k: usize| s.segments()[k].points().to_vec();
    let tol = 1e-15;
    assert_all_close(
        &seg(1)[1..3],
        &[v2(5.0 / 12.0, 2.0 / 3.0), v2(-1.0 / 12.0, 5.0 / 6.0)],
        tol,
    );
    assert_all_close(
        &seg(2)[1..3],
        &[v2(1.0 / 12.0, 7.0 / 6.0), v2(0.75, 1.5)],
        tol,
    );
    assert_all_close(&seg(3)[1..3], &[v2(1.25, 1.5), v2(1.5, 7.0 / 6.0)], tol);
    // end segment P0 -> P1 by the step-4 rule: X = (1/2, 1/12), Y = (7/12, 1/3)
    assert_all_close(
        &seg(0)[1..3],
        &[v2(0.5, 1.0 / 12.0), v2(7.0 / 12.0, 1.0 / 3.0)],
        tol,
    );
    // the printed segment polynomials, each in its local t
    let polys: [fn(f64) -> DVec2; 3] = [
        |t| {
            v2(
                (2.0 - t - 5.0 * t * t + 4.0 * t * t * t) / 4.0,
                (1.0 + t) / 2.0,
            )
        },
        |t| {
            v2(
                (t + 7.0 * t * t - 4.0 * t * t * t) / 4.0,
                (2.0 + t + t * t - t * t * t) / 2.0,
            )
        },
        |t| {
            v2(
                (4.0 + 3.0 * t - t * t * t) / 4.0,
                (3.0 - 2.0 * t * t + t * t * t) / 2.0,
            )
        },
    ];
    for (k, f) in polys.iter().enumerate() {
        for t in [0.0, 0.25, 0.5, 1.0] {
            assert_close(s.eval(k as f64 + 1.0 + t), f(t), 1e-15);
        }
    }
    assert_close(s.eval(1.5), v2(3.0 / 16.0, 0.75), tol);
    assert_close(s.eval(2.5), v2(7.0 / 16.0, 21.0 / 16.0), tol);
    assert_close(s.eval(3.5), v2(43.0 / 32.0, 21.0 / 16.0), tol);
    // C1 at every join: Y, P and the next X collinear with P the midpoint
    for j in 0..s.len() - 1 {
        assert!(s.is_ck(j, 1, 1e-14).unwrap());
    }
}

#[test]
fn section_6_13_global_interpolation() {
    let q = [v2(0.0, 0.0), v2(1.0, 1.0), v2(2.0, 1.0), v2(3.0, 0.0)];
    let c = interpolating_bezier(&q, &[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0]).unwrap();
    assert_all_close(
        c.points(),
        &[v2(0.0, 0.0), v2(1.0, 1.5), v2(2.0, 1.5), v2(3.0, 0.0)],
        1e-14,
    );
    let m3 = bernstein_to_lagrange(&[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0], Interval::UNIT).unwrap();
    let want = [
        1.0,
        0.0,
        0.0,
        0.0,
        8.0 / 27.0,
        4.0 / 9.0,
        2.0 / 9.0,
        1.0 / 27.0,
        1.0 / 27.0,
        2.0 / 9.0,
        4.0 / 9.0,
        8.0 / 27.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    assert_all_close(m3.as_slice(), &want, 1e-15);
    let inv = m3.inverse().unwrap();
    let want_inv = [
        1.0,
        0.0,
        0.0,
        0.0,
        -5.0 / 6.0,
        3.0,
        -1.5,
        1.0 / 3.0,
        1.0 / 3.0,
        -1.5,
        3.0,
        -5.0 / 6.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ];
    assert_all_close(inv.as_slice(), &want_inv, 1e-14);
    let m4 = bernstein_to_lagrange(&[0.0, 0.25, 0.5, 0.75, 1.0], Interval::UNIT).unwrap();
    assert_all_close(
        m4.row(1),
        &[
            81.0 / 256.0,
            27.0 / 64.0,
            27.0 / 128.0,
            3.0 / 64.0,
            1.0 / 256.0,
        ],
        1e-16,
    );
    assert_all_close(
        m4.row(2),
        &[1.0 / 16.0, 0.25, 3.0 / 8.0, 0.25, 1.0 / 16.0],
        1e-16,
    );
}

#[test]
fn section_6_14_function_graph() {
    let f = FunctionBezier::new(vec![0.0, 1.0, 4.0, 6.0], Interval::UNIT).unwrap();
    let g = f.graph();
    for t in [0.0, 0.3, 0.5, 1.0] {
        let want = -3.0 * t * t * t + 6.0 * t * t + 3.0 * t;
        assert_close(f.eval(t), want, 1e-15);
        assert_close(g.eval(t), v2(t, want), 1e-15);
    }
    // over [a, b] the abscissae are a + i(b - a)/n (L1107 misplaces the division)
    let h = FunctionBezier::new(vec![1.0, 2.0, 0.0], Interval::new(2.0, 6.0).unwrap()).unwrap();
    let xs: Vec<f64> = h.graph().points().iter().map(|p| p.x).collect();
    assert_eq!(xs, vec![2.0, 4.0, 6.0]);
    // linear precision (6.30) for n = 5
    let lin = BezierCurve::new((0..=5).map(|i| i as f64 / 5.0).collect()).unwrap();
    for t in [0.0, 0.17, 0.5, 0.93] {
        assert_close(lin.eval(t), t, 1e-15);
    }
}

#[test]
fn l252_shift_operator_form() {
    // P(t) = (1 - t + tE)^n P0; for n = 2 it is (1-t)²P0 + 2t(1-t)P1 + t²P2 (L252 prints (1+t)²)
    let c = BezierCurve::new(vec![1.0, -2.0, 5.0]).unwrap();
    for t in [0.0, 0.3, 0.8] {
        let want = (1.0 - t) * (1.0 - t) * 1.0 + 2.0 * t * (1.0 - t) * -2.0 + t * t * 5.0;
        assert_close(c.eval(t), want, 1e-15);
        assert_close(c.eval_bernstein(t), want, 1e-15);
    }
    let m = monomial_to_bernstein(2, Interval::UNIT).unwrap();
    assert_eq!(m.apply(&[0.0, 0.0, 1.0]).unwrap(), vec![0.0, 0.0, 1.0]); // t² = B_2
}
