//! Tests of Bézier patches: the chapter's and the lecture's examples, the
//! properties of lecture Thm. 7.1, and every refusal.

use super::scheme::{eval_power, evaluation_cost};
use super::*;
use crate::surface::{Direction, surface_normal};
use glam::DVec3;
use proptest::prelude::*;

fn p(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// Chapter Ex. 6.22 (L1233-L1237): the 3 × 4 net of degree 2 × 3.
fn ex622() -> BezierPatch<DVec3> {
    BezierPatch::new(vec![
        vec![p(0., 0., 0.), p(1., 0., 1.), p(2., 0., 1.), p(3., 0., 0.)],
        vec![p(0., 1., 0.), p(1., 1., 1.), p(2., 1., 1.), p(3., 1., 0.)],
        vec![p(0., 2., 0.), p(1., 2., 1.), p(2., 2., 1.), p(3., 2., 0.)],
    ])
    .unwrap()
}

fn close(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).abs().max_element() <= tol
}

#[test]
fn chapter_example_6_22_is_3v_2u_3v_times_1_minus_v() {
    let s = ex622();
    for k in 0..=8 {
        for l in 0..=8 {
            let (u, v) = (f64::from(k) / 8.0, f64::from(l) / 8.0);
            let want = p(3.0 * v, 2.0 * u, 3.0 * v * (1.0 - v));
            assert!(close(s.eval(u, v), want, 1e-15), "{u} {v}");
        }
    }
    assert_eq!(s.eval(0.5, 0.5), p(1.5, 1.0, 0.75));
    assert!(close(
        s.eval(1.0 / 3.0, 2.0 / 3.0),
        p(2.0, 2.0 / 3.0, 2.0 / 3.0),
        1e-15
    ));
    // the index convention: i runs along u (the chapter's worked example
    // of §6.16 swaps them, which would give (3u, 2v, 3u(1 − u)))
    assert_ne!(s.eval(0.25, 0.75).x, 0.75);
    assert_eq!(s.eval(0.25, 0.75).x, 2.25);
}

#[test]
fn corners_boundaries_and_the_corner_tangent_plane() {
    let s = ex622();
    let [a, b, c, d] = s.corners();
    assert_eq!(
        [
            s.eval(0., 0.),
            s.eval(1., 0.),
            s.eval(0., 1.),
            s.eval(1., 1.)
        ],
        [a, b, c, d]
    );
    // lecture Thm. 7.1(c): S_u(0,0) = m (b10 − b00), S_v(0,0) = n (b01 − b00)
    let (m, n) = s.degree();
    let b = |i, j| s.point(i, j).unwrap();
    assert_eq!(s.deriv(0., 0., 1, 0), (b(1, 0) - b(0, 0)) * m as f64);
    assert_eq!(s.deriv(0., 0., 0, 1), (b(0, 1) - b(0, 0)) * n as f64);
    // Thm. 7.1(d): the boundary curves are the curves of the boundary rows and columns
    let [v0, v1, u0, u1] = s.boundary();
    for k in 0..=10 {
        let t = f64::from(k) / 10.0;
        assert!(close(v0.eval(t), s.eval(0.0, t), 1e-15));
        assert!(close(v1.eval(t), s.eval(1.0, t), 1e-15));
        assert!(close(u0.eval(t), s.eval(t, 0.0), 1e-15));
        assert!(close(u1.eval(t), s.eval(t, 1.0), 1e-15));
        assert!(close(s.iso_u(0.3).unwrap().eval(t), s.eval(0.3, t), 1e-15));
        assert!(close(s.iso_v(0.7).unwrap().eval(t), s.eval(t, 0.7), 1e-15));
    }
}

#[test]
fn partial_derivatives_match_the_closed_form() {
    // S = (3v, 2u, 3v − 3v²): S_u = (0, 2, 0), S_v = (3, 0, 3 − 6v), S_vv = (0, 0, −6)
    let s = ex622();
    let (u, v) = (0.3, 0.4);
    assert!(close(s.deriv(u, v, 1, 0), p(0., 2., 0.), 1e-14));
    assert!(close(s.deriv(u, v, 0, 1), p(3., 0., 3. - 6. * v), 1e-14));
    assert!(close(s.deriv(u, v, 0, 2), p(0., 0., -6.), 1e-13));
    assert_eq!(s.deriv(u, v, 1, 1), DVec3::ZERO);
    assert_eq!(s.deriv(u, v, 3, 0), DVec3::ZERO); // above the degree in u
    let mut all = [DVec3::ZERO; 6];
    s.derivs(u, v, 2, &mut all).unwrap();
    assert_eq!(all[0], s.eval(u, v));
    assert_eq!([all[1], all[2]], [s.deriv(u, v, 1, 0), s.deriv(u, v, 0, 1)]);
    assert_eq!(
        [all[3], all[4], all[5]],
        [
            s.deriv(u, v, 2, 0),
            s.deriv(u, v, 1, 1),
            s.deriv(u, v, 0, 2)
        ]
    );
    assert!(s.derivs(u, v, 2, &mut [DVec3::ZERO; 5]).is_err());
    // the normal: S_u × S_v normalized
    let n = surface_normal(&s, u, v).unwrap();
    assert!(close(
        n,
        p(0., 2., 0.).cross(p(3., 0., 3. - 6. * v)).normalize(),
        1e-15
    ));
}

#[test]
fn the_normal_has_a_limit_at_a_collapsed_edge() {
    // a cone-like patch: the whole row u = 0 is the apex
    let apex = p(0., 0., 1.);
    let s = BezierPatch::new(vec![
        vec![apex, apex, apex],
        vec![p(1., 0., 0.), p(1., 1., 0.), p(0., 1., 0.)],
    ])
    .unwrap();
    for v in [0.0, 0.3, 1.0] {
        let at_apex = surface_normal(&s, 0.0, v).unwrap();
        let near = surface_normal(&s, 1e-7, v).unwrap();
        assert!(close(at_apex, near, 1e-6), "{v}: {at_apex} vs {near}");
    }
    // a patch collapsed to a point has no normal
    let point = BezierPatch::new(vec![vec![apex, apex], vec![apex, apex]]).unwrap();
    assert!(matches!(
        surface_normal(&point, 0.5, 0.5),
        Err(Error::Degenerate { .. })
    ));
}

#[test]
fn subdivision_at_the_middle_gives_the_chapters_quarter() {
    let s = ex622();
    let [a, b, c, d] = s.split4(0.5, 0.5).unwrap();
    // chapter §6.17 [derived]: the (u low, w low) grid
    let want = [
        [
            p(0., 0., 0.),
            p(0.5, 0., 0.5),
            p(1., 0., 0.75),
            p(1.5, 0., 0.75),
        ],
        [
            p(0., 0.5, 0.),
            p(0.5, 0.5, 0.5),
            p(1., 0.5, 0.75),
            p(1.5, 0.5, 0.75),
        ],
        [
            p(0., 1., 0.),
            p(0.5, 1., 0.5),
            p(1., 1., 0.75),
            p(1.5, 1., 0.75),
        ],
    ];
    assert_eq!(a.net(), want.concat().as_slice());
    // every quarter reproduces S on its quarter
    for k in 0..=4 {
        for l in 0..=4 {
            let (x, y) = (f64::from(k) / 4.0, f64::from(l) / 4.0);
            assert!(close(a.eval(x, y), s.eval(x / 2.0, y / 2.0), 1e-15));
            assert!(close(b.eval(x, y), s.eval(0.5 + x / 2.0, y / 2.0), 1e-15));
            assert!(close(c.eval(x, y), s.eval(x / 2.0, 0.5 + y / 2.0), 1e-15));
            assert!(close(
                d.eval(x, y),
                s.eval(0.5 + x / 2.0, 0.5 + y / 2.0),
                1e-15
            ));
        }
    }
    for bad in [0.0, 1.0, f64::NAN, -0.5] {
        assert!(s.subdivide(Direction::U, bad).is_err());
        assert!(s.split4(0.5, bad).is_err());
    }
}

#[test]
fn elevation_gives_the_chapters_figure_6_24_b() {
    let s = BezierPatch::new(vec![
        vec![p(0., 0., 0.), p(1., 0., 1.), p(2., 0., 0.)],
        vec![p(0., 1., 0.), p(1., 1., 0.5), p(2., 1., 0.)],
    ])
    .unwrap();
    let q = s.elevate_both().unwrap();
    assert_eq!(q.degree(), (2, 3));
    let (t, th) = (1.0 / 3.0, 2.0 / 3.0);
    let want = [
        [
            p(0., 0., 0.),
            p(th, 0., th),
            p(2. * th, 0., th),
            p(2., 0., 0.),
        ],
        [
            p(0., 0.5, 0.),
            p(th, 0.5, 0.5),
            p(2. * th, 0.5, 0.5),
            p(2., 0.5, 0.),
        ],
        [
            p(0., 1., 0.),
            p(th, 1., t),
            p(2. * th, 1., t),
            p(2., 1., 0.),
        ],
    ];
    for (got, want) in q.net().iter().zip(want.concat()) {
        assert!(close(*got, want, 1e-15), "{got} vs {want}");
    }
    assert!(close(q.eval(0.5, 0.5), p(1.0, 0.5, 0.375), 1e-15));
    assert!(close(s.eval(0.5, 0.5), p(1.0, 0.5, 0.375), 1e-15));
    // one direction at a time
    assert_eq!(s.elevate(Direction::U).unwrap().degree(), (2, 2));
    assert_eq!(s.elevate(Direction::V).unwrap().degree(), (1, 3));
}

#[test]
fn the_interpolating_patch_recovers_the_net_of_example_6_22() {
    // chapter §6.21 [derived]: sample at u_k = k/2, v_l = l/3 and solve
    let s = ex622();
    let (us, vs) = ([0.0, 0.5, 1.0], [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0]);
    let q: Vec<Vec<DVec3>> = us
        .iter()
        .map(|&u| vs.iter().map(|&v| s.eval(u, v)).collect())
        .collect();
    let back = BezierPatch::interpolate(q.clone(), &us, &vs).unwrap();
    for (a, b) in back.net().iter().zip(s.net()) {
        assert!(close(*a, *b, 1e-14), "{a} vs {b}");
    }
    // the text's five u values for four rows is refused, as are decreasing ones
    assert!(matches!(
        BezierPatch::interpolate(q.clone(), &[0.0, 0.25, 0.5, 0.75, 1.0], &vs),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        BezierPatch::interpolate(q.clone(), &[0.0, 0.5, 0.5], &vs),
        Err(Error::NotIncreasing { .. })
    ));
    assert!(BezierPatch::interpolate(q, &[0.0, f64::NAN, 1.0], &vs).is_err());
}

#[test]
fn transposition_and_uniform_interpolation() {
    let s = ex622();
    let t = s.transposed();
    assert_eq!(t.degree(), (3, 2));
    assert_eq!(t.eval(0.3, 0.8), s.eval(0.8, 0.3));
    assert_eq!(t.transposed(), s);
    // joins across u through the transposes
    let next = s.transposed().joined_c1(&t).unwrap().transposed();
    assert!(close(s.eval(1.0, 0.4), next.eval(0.0, 0.4), 1e-14));
    let q: Vec<Vec<DVec3>> = (0..3)
        .map(|k| {
            (0..4)
                .map(|l| s.eval(k as f64 / 2.0, l as f64 / 3.0))
                .collect()
        })
        .collect();
    let back = BezierPatch::interpolate_uniform(q).unwrap();
    for (a, b) in back.net().iter().zip(s.net()) {
        assert!(close(*a, *b, 1e-14));
    }
}

#[test]
fn restriction_reparametrizes_and_extrapolates() {
    let s = ex622();
    let r = s.restrict(0.25, 0.75, 0.5, 1.0).unwrap();
    let e = s.restrict(1.0, 2.0, -1.0, 0.0).unwrap();
    for k in 0..=4 {
        let t = f64::from(k) / 4.0;
        assert!(close(
            r.eval(t, 1.0 - t),
            s.eval(0.25 + 0.5 * t, 0.5 + 0.5 * (1.0 - t)),
            1e-14
        ));
        assert!(close(e.eval(t, t), s.eval(1.0 + t, t - 1.0), 1e-13));
    }
    assert!(s.restrict(0.5, 0.5, 0.0, 1.0).is_err());
    assert!(s.restrict(0.0, 1.0, f64::NAN, 1.0).is_err());
}

#[test]
fn a_g1_join_across_a_shared_boundary_with_unequal_degrees() {
    let s = ex622(); // 3 rows, 4 columns
    let other = BezierPatch::new(vec![
        vec![p(9., 0., 0.), p(9., 0., 5.), p(4., 0., 0.)],
        vec![p(9., 1., 0.), p(9., 1., 5.), p(4., 1., 0.)],
        vec![p(9., 2., 0.), p(9., 2., 5.), p(4., 2., 0.)],
    ])
    .unwrap();
    assert!(matches!(
        s.g1_factor(&other, 1e-12),
        Err(Error::Degenerate { .. })
    ));
    let joined = s.joined_g1(&other, 2.0).unwrap();
    assert_eq!(s.g1_factor(&joined, 1e-12).unwrap(), Some(2.0));
    // C0 without a common α
    let mut kinked = joined.clone();
    kinked.set_point(1, 1, p(3., 1., 9.)).unwrap();
    assert_eq!(s.g1_factor(&kinked, 1e-12).unwrap(), None);
    // the surfaces meet along the boundary, and their tangents across it agree up to α
    for k in 0..=4 {
        let u = f64::from(k) / 4.0;
        assert!(close(s.eval(u, 1.0), joined.eval(u, 0.0), 1e-14));
        let (a, b) = (s.deriv(u, 1.0, 0, 1), joined.deriv(u, 0.0, 0, 1));
        assert!(close(a / 3.0, b, 1e-13), "{a} {b}");
    }
    // C1 across unequal degrees (3 columns of degree 3 against degree 2):
    // the cross derivatives are equal
    let c1 = s.joined_c1(&other).unwrap();
    assert_eq!(
        s.join_continuity(&c1, 1e-12).unwrap(),
        super::ops::JoinContinuity::C1
    );
    for k in 0..=4 {
        let u = f64::from(k) / 4.0;
        assert!(close(s.deriv(u, 1.0, 0, 1), c1.deriv(u, 0.0, 0, 1), 1e-13));
    }
    assert_eq!(
        s.join_continuity(&joined, 1e-12).unwrap(),
        super::ops::JoinContinuity::G1 { alpha: 2.0 }
    );
    assert_eq!(
        s.join_continuity(&kinked, 1e-12).unwrap(),
        super::ops::JoinContinuity::C0
    );
    let short = BezierPatch::new(vec![vec![p(0., 0., 0.)], vec![p(0., 1., 0.)]]).unwrap();
    assert!(s.g1_factor(&short, 1e-12).is_err());
    assert!(s.joined_g1(&other, 0.0).is_err());
    assert!(s.joined_g1(&other, f64::INFINITY).is_err());
}

#[test]
fn schemes_power_form_and_grids_agree_with_eval() {
    let s = ex622();
    let (u, v) = (0.3, 0.8);
    for u_first in [None, Some(true), Some(false)] {
        let t = s.tensor_scheme(u, v, u_first).unwrap();
        assert!(close(t.last.point(), s.eval(u, v), 1e-15));
    }
    assert!(s.tensor_scheme(u, v, None).unwrap().u_first); // degree 2 in u < 3 in v
    let d = s.direct_scheme(u, v).unwrap();
    // 3 × 4: two bilinear levels (2 × 3, 1 × 2), then one step in v
    let shapes: Vec<(usize, usize)> = d.levels().iter().map(|(r, c, _)| (*r, *c)).collect();
    assert_eq!(shapes, [(3, 4), (2, 3), (1, 2), (1, 1)]);
    assert!(close(d.point(), s.eval(u, v), 1e-15));
    let a = s.power_coefficients().unwrap();
    assert!(close(
        eval_power(&a, 3, 4, u, v).unwrap(),
        s.eval(u, v),
        1e-14
    ));
    // S = (3v, 2u, 3v − 3v²) in the power basis
    assert_eq!(a[1], p(3., 0., 3.)); // v
    assert_eq!(a[4], p(0., 2., 0.)); // u
    assert_eq!(a[2], p(0., 0., -3.)); // v²
    let (us, vs) = ([0.0, 0.4, 1.0], [0.1, 0.9]);
    let mut g = [DVec3::ZERO; 6];
    s.eval_grid(&us, &vs, &mut g).unwrap();
    for (k, &u) in us.iter().enumerate() {
        for (l, &v) in vs.iter().enumerate() {
            assert!(close(g[k * 2 + l], s.eval(u, v), 1e-15));
        }
    }
    assert!(s.eval_grid(&us, &vs, &mut [DVec3::ZERO; 5]).is_err());
    assert!(
        s.eval_grid(&[f64::NAN], &vs, &mut [DVec3::ZERO; 2])
            .is_err()
    );
    assert!(s.tensor_scheme(f64::NAN, 0.5, None).is_err());
    assert!(s.direct_scheme(0.5, f64::INFINITY).is_err());
    // the lecture's counts (L2926-L2930), against the combinations the
    // schemes actually make
    assert_eq!(evaluation_cost(3, 3).tensor_cheaper, 4 * 6 + 6);
    assert_eq!(evaluation_cost(3, 3).direct, 14 * 3);
    assert_eq!(evaluation_cost(5, 5).direct, 55 * 3);
    assert!(eval_power(&a, 3, 3, u, v).is_err());
    for (m, n) in [(3, 3), (1, 3), (2, 5), (4, 1)] {
        let net = BezierPatch::from_net(m + 1, n + 1, vec![DVec3::ONE; (m + 1) * (n + 1)]).unwrap();
        let tri = |d: usize| d * (d + 1) / 2;
        let t = net.tensor_scheme(0.3, 0.6, None).unwrap();
        let made = t.lanes.iter().map(|l| tri(l.degree())).sum::<usize>() + tri(t.last.degree());
        assert_eq!(made, evaluation_cost(m, n).tensor_cheaper, "{m} {n}");
        let other = net.tensor_scheme(0.3, 0.6, Some(!t.u_first)).unwrap();
        let made =
            other.lanes.iter().map(|l| tri(l.degree())).sum::<usize>() + tri(other.last.degree());
        assert_eq!(made, evaluation_cost(m, n).tensor_other, "{m} {n}");
        // the direct scheme: three per bilinear point, one per univariate step
        let d = net.direct_scheme(0.3, 0.6).unwrap();
        let made: usize = d
            .levels()
            .windows(2)
            .map(|w| {
                let ((r0, c0, _), (r1, c1, p)) = (&w[0], &w[1]);
                p.len() * if r1 < r0 && c1 < c0 { 3 } else { 1 }
            })
            .sum();
        assert_eq!(made, evaluation_cost(m, n).direct, "{m} {n}");
    }
}

#[test]
fn a_height_field_lies_over_its_grid() {
    let s = BezierPatch::height_field(vec![vec![0.0, 2.0, 1.0, 0.5], vec![1.0, 1.0, 1.0, 1.0]])
        .unwrap();
    // control points (i/m, j/n, h): m = 1 along u, n = 3 along v
    assert_eq!(s.point(1, 2).unwrap(), p(1.0, 2.0 / 3.0, 1.0));
    for k in 0..=5 {
        let (u, v) = (f64::from(k) / 5.0, 1.0 - f64::from(k) / 5.0);
        let q = s.eval(u, v);
        assert!((q.x - u).abs() < 1e-15 && (q.y - v).abs() < 1e-15);
    }
    assert!(BezierPatch::height_field(vec![vec![0.0], vec![1.0, 2.0]]).is_err());
    assert!(BezierPatch::height_field(vec![vec![f64::NAN]]).is_err());
}

#[test]
fn bad_nets_and_indices_are_refused() {
    assert!(matches!(
        BezierPatch::<f64>::new(vec![]),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        BezierPatch::<f64>::new(vec![vec![]]),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        BezierPatch::new(vec![vec![1.0, 2.0], vec![3.0]]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        BezierPatch::new(vec![vec![1.0, f64::INFINITY]]),
        Err(Error::NonFinite { index: Some(1), .. })
    ));
    assert!(matches!(
        BezierPatch::from_net(2, 2, vec![0.0; 3]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(BezierPatch::from_net(0, 2, Vec::<f64>::new()).is_err());
    let mut s = ex622();
    assert!(s.point(3, 0).is_err() && s.point(0, 4).is_err());
    assert!(s.set_point(0, 0, p(f64::NAN, 0., 0.)).is_err());
    assert!(s.set_point(5, 0, DVec3::ZERO).is_err());
    assert!(s.column(4).is_err() && s.row(3).is_err());
    assert_eq!(s.row(1).unwrap()[3], p(3., 1., 0.));
    assert_eq!(s.column(2).unwrap()[2], p(2., 2., 1.));
    assert_eq!(s, ex622());
    assert!(s.iso_u(f64::NAN).is_err() && s.iso_v(f64::INFINITY).is_err());
}

#[cfg(feature = "serde")]
#[test]
fn serde_keeps_the_rows_and_validates_them() {
    let s = ex622();
    let text = serde_json::to_string(&s).unwrap();
    assert!(text.starts_with("{\"rows\":[["), "{text}");
    assert_eq!(
        serde_json::from_str::<BezierPatch<DVec3>>(&text).unwrap(),
        s
    );
    for bad in [r#"{"rows":[[1.0,2.0],[3.0]]}"#, r#"{"rows":[]}"#] {
        assert!(
            serde_json::from_str::<BezierPatch<f64>>(bad).is_err(),
            "{bad}"
        );
    }
}

fn net() -> impl Strategy<Value = BezierPatch<DVec3>> {
    (1usize..5, 1usize..5).prop_flat_map(|(r, c)| {
        proptest::collection::vec((-5.0f64..5.0, -5.0f64..5.0, -5.0f64..5.0), r * c).prop_map(
            move |pts| {
                BezierPatch::from_net(r, c, pts.into_iter().map(|(x, y, z)| p(x, y, z)).collect())
                    .unwrap()
            },
        )
    })
}

proptest! {
    #[test]
    fn both_tensor_orders_the_direct_scheme_and_the_power_form_agree(
        s in net(), u in -0.5f64..1.5, v in -0.5f64..1.5,
    ) {
        let e = s.eval(u, v);
        let tol = 1e-12 * (1.0 + e.abs().max_element());
        for u_first in [Some(true), Some(false)] {
            prop_assert!(close(s.tensor_scheme(u, v, u_first).unwrap().last.point(), e, tol));
        }
        prop_assert!(close(s.direct_scheme(u, v).unwrap().point(), e, tol));
        let (r, c) = s.shape();
        prop_assert!(close(eval_power(&s.power_coefficients().unwrap(), r, c, u, v).unwrap(), e, 1e-10));
    }

    #[test]
    fn subdivision_and_elevation_keep_the_surface(s in net(), u in 0.05f64..0.95, v in 0.05f64..0.95) {
        let [a, _, _, d] = s.split4(u, v).unwrap();
        let e = s.elevate_both().unwrap();
        for (x, y) in [(0.0, 0.0), (0.3, 0.7), (1.0, 1.0)] {
            prop_assert!(close(a.eval(x, y), s.eval(x * u, y * v), 1e-12));
            prop_assert!(close(d.eval(x, y), s.eval(u + x * (1.0 - u), v + y * (1.0 - v)), 1e-12));
            prop_assert!(close(e.eval(x, y), s.eval(x, y), 1e-12));
        }
    }

    #[test]
    fn the_weights_sum_to_one_so_the_patch_is_affine_invariant(s in net(), u in 0.0f64..1.0, v in 0.0f64..1.0) {
        // lecture Thm. 7.1(e): translating the net translates the surface
        let shift = p(1.5, -2.0, 0.25);
        let (r, c) = s.shape();
        let moved = BezierPatch::from_net(r, c, s.net().iter().map(|q| *q + shift).collect()).unwrap();
        prop_assert!(close(moved.eval(u, v), s.eval(u, v) + shift, 1e-12));
        // (a) the convex hull: inside the box of the net for (u, v) in [0, 1]²
        let lo = s.net().iter().fold(DVec3::splat(f64::MAX), |a, q| a.min(*q));
        let hi = s.net().iter().fold(DVec3::splat(f64::MIN), |a, q| a.max(*q));
        let e = s.eval(u, v);
        prop_assert!(e.cmpge(lo - 1e-12).all() && e.cmple(hi + 1e-12).all());
    }

    #[test]
    fn derivatives_match_finite_differences(s in net(), u in 0.1f64..0.9, v in 0.1f64..0.9) {
        let h = 1e-6;
        let fu = (s.eval(u + h, v) - s.eval(u - h, v)) / (2.0 * h);
        let fv = (s.eval(u, v + h) - s.eval(u, v - h)) / (2.0 * h);
        prop_assert!(close(s.deriv(u, v, 1, 0), fu, 1e-6));
        prop_assert!(close(s.deriv(u, v, 0, 1), fv, 1e-6));
        let fuv = (s.deriv(u, v + h, 1, 0) - s.deriv(u, v - h, 1, 0)) / (2.0 * h);
        prop_assert!(close(s.deriv(u, v, 1, 1), fuv, 1e-5));
    }
}

#[test]
fn the_half_patch_of_chapter_6_25_in_natural_row_order() {
    // chapter §6.25 [derived]: [0, 1/2] in u of a bicubic patch gives
    // Q0j = P0j, Q1j = (P0j + P1j)/2, Q2j = (P0j + 2P1j + P2j)/4,
    // Q3j = (P0j + 3P1j + 3P2j + P3j)/8 (the book's printed matrix is
    // garbled and its display order flips the half)
    let net: Vec<DVec3> = (0..16)
        .map(|k| p((k / 4) as f64, (k % 4) as f64, ((k * 5) % 7) as f64))
        .collect();
    let s = BezierPatch::from_net(4, 4, net).unwrap();
    let q = s.restrict(0.0, 0.5, 0.0, 1.0).unwrap();
    let b = |i: usize, j: usize| s.point(i, j).unwrap();
    for j in 0..4 {
        assert_eq!(q.point(0, j).unwrap(), b(0, j));
        assert_eq!(q.point(1, j).unwrap(), (b(0, j) + b(1, j)) / 2.0);
        assert_eq!(
            q.point(2, j).unwrap(),
            (b(0, j) + b(1, j) * 2.0 + b(2, j)) / 4.0
        );
        assert_eq!(
            q.point(3, j).unwrap(),
            (b(0, j) + b(1, j) * 3.0 + b(2, j) * 3.0 + b(3, j)) / 8.0
        );
    }
}

proptest! {
    #[test]
    fn grid_partials_are_the_pointwise_partials(
        rows in 1usize..7,
        cols in 1usize..7,
        seed in proptest::collection::vec(-3.0f64..3.0, 3 * 36),
        us in proptest::collection::vec(-0.5f64..1.5, 0..5),
        vs in proptest::collection::vec(-0.5f64..1.5, 0..5),
    ) {
        let net: Vec<Vec<DVec3>> = (0..rows)
            .map(|i| (0..cols).map(|j| {
                let k = 3 * (i * 6 + j);
                p(seed[k], seed[k + 1], seed[k + 2])
            }).collect())
            .collect();
        let s = BezierPatch::new(net).unwrap();
        let mut out = vec![[DVec3::ZERO; 3]; us.len() * vs.len()];
        s.eval_grid_partials(&us, &vs, &mut out).unwrap();
        for (k, &u) in us.iter().enumerate() {
            for (l, &v) in vs.iter().enumerate() {
                let want = [s.deriv(u, v, 0, 0), s.deriv(u, v, 1, 0), s.deriv(u, v, 0, 1)];
                for (a, b) in out[k * vs.len() + l].iter().zip(want) {
                    prop_assert!(close(*a, b, 1e-11 * (1.0 + b.length())), "{a} vs {b}");
                }
            }
        }
    }
}
