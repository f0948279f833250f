//! Tests of rational patches: the denominator check, the quotient rule,
//! and the exact surfaces of revolution against their implicit equations.

use super::*;
use crate::surface::{BezierPatch, surface_normal};
use glam::DVec3;
use proptest::prelude::*;

fn p(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// Points of every patch on a grid of `k × k` parameters.
fn sample(patches: &[RationalBezierPatch<DVec3>], k: usize) -> Vec<(usize, f64, f64, DVec3)> {
    let mut out = Vec::new();
    for (n, s) in patches.iter().enumerate() {
        for a in 0..=k {
            for b in 0..=k {
                let (u, v) = (a as f64 / k as f64, b as f64 / k as f64);
                out.push((n, u, v, s.eval(u, v)));
            }
        }
    }
    out
}

#[test]
fn the_surfaces_of_revolution_satisfy_their_implicit_equations() {
    for (_, _, _, q) in sample(&sphere().unwrap(), 12) {
        assert!((q.length() - 1.0).abs() < 1e-15, "{q}");
    }
    let (big, small) = (3.0, 1.25);
    for (_, _, _, q) in sample(&torus(big, small).unwrap(), 12) {
        let r = (q.x * q.x + q.y * q.y).sqrt();
        assert!(
            ((r - big).powi(2) + q.z * q.z - small * small).abs() < 1e-13,
            "{q}"
        );
    }
    for (_, _, v, q) in sample(&cylinder(2.0, 5.0).unwrap(), 12) {
        assert!(((q.x * q.x + q.y * q.y).sqrt() - 2.0).abs() < 1e-15);
        assert!((q.z - 5.0 * v).abs() < 1e-15);
    }
    // the pieces close up: each quarter turn ends where the next begins
    let s = sphere().unwrap();
    for k in 0..4 {
        for v in [0.0, 0.3, 1.0] {
            assert!((s[k].eval(1.0, v) - s[(k + 1) % 4].eval(0.0, v)).length() < 1e-15);
        }
    }
    assert!(torus(1.0, 2.0).is_err() && torus(2.0, 0.0).is_err() && cylinder(-1.0, 1.0).is_err());
    assert!(revolution(&[], &[]).is_err() && revolution(&[(1.0, 0.0)], &[1.0, 2.0]).is_err());
}

#[test]
fn the_normals_of_the_sphere_point_outward_even_at_the_poles() {
    let s = sphere().unwrap();
    for (n, u, v, q) in sample(&s, 6) {
        let nrm = surface_normal(&s[n], u, v).unwrap();
        // parallel to the position
        assert!(
            nrm.cross(q).length() < 1e-9,
            "patch {n} at ({u}, {v}): {nrm} vs {q}"
        );
        // outward at the poles too: the limit is taken from inside the domain
        assert!(nrm.dot(q) > 0.0, "patch {n} at ({u}, {v}) points inward");
    }
}

#[test]
fn the_quotient_rule_matches_finite_differences() {
    let t = torus(3.0, 1.0).unwrap();
    let s = &t[5];
    let (u, v, h) = (0.37, 0.61, 1e-5);
    let mut d = [DVec3::ZERO; 9];
    s.partials(u, v, 2, 2, &mut d).unwrap();
    assert_eq!(d[0], s.eval(u, v));
    let fu = (s.eval(u + h, v) - s.eval(u - h, v)) / (2.0 * h);
    let fv = (s.eval(u, v + h) - s.eval(u, v - h)) / (2.0 * h);
    let fuu = (s.eval(u + h, v) - 2.0 * s.eval(u, v) + s.eval(u - h, v)) / (h * h);
    let fuv = (s.deriv(u, v + h, 1, 0) - s.deriv(u, v - h, 1, 0)) / (2.0 * h);
    assert!((d[3] - fu).length() < 1e-8, "{} {fu}", d[3]);
    assert!((d[1] - fv).length() < 1e-8);
    assert!((d[6] - fuu).length() < 1e-4);
    assert!((d[4] - fuv).length() < 1e-8);
    assert_eq!(s.deriv(u, v, 1, 1), d[4]);
    assert!(s.partials(u, v, 2, 2, &mut [DVec3::ZERO; 8]).is_err());
}

#[test]
fn unit_weights_give_the_polynomial_patch_and_splits_keep_the_surface() {
    let net = vec![
        vec![p(0., 0., 0.), p(1., 0., 2.)],
        vec![p(0., 1., 1.), p(1., 1., 0.)],
    ];
    let poly = BezierPatch::new(net.clone()).unwrap();
    let rat = RationalBezierPatch::new(net, vec![vec![1.0, 1.0], vec![1.0, 1.0]]).unwrap();
    assert_eq!(rat.eval(0.3, 0.8), poly.eval(0.3, 0.8));
    let s = &sphere().unwrap()[1];
    let (a, b) = s.subdivide(Direction::U, 0.25).unwrap();
    assert!((a.eval(1.0, 0.5) - s.eval(0.25, 0.5)).length() < 1e-15);
    assert!((b.eval(0.5, 0.5) - s.eval(0.625, 0.5)).length() < 1e-15);
    let e = s.elevate(Direction::V).unwrap();
    assert_eq!(e.degree(), (2, 3));
    assert!((e.eval(0.2, 0.9) - s.eval(0.2, 0.9)).length() < 1e-15);
}

#[test]
fn zero_and_negative_weights_are_allowed_while_the_denominator_keeps_its_sign() {
    let net = || {
        vec![
            vec![p(0., 0., 0.), p(0., 1., 0.), p(0., 2., 0.)],
            vec![p(1., 0., 0.), p(1., 1., 1.), p(1., 2., 0.)],
        ]
    };
    // a zero and a negative inner weight, the denominator still positive
    let ok =
        RationalBezierPatch::new(net(), vec![vec![1.0, 0.0, 1.0], vec![1.0, -0.5, 1.0]]).unwrap();
    assert!(ok.eval(0.5, 0.5).is_finite());
    // all negative: the same surface as all positive
    let neg = RationalBezierPatch::new(net(), vec![vec![-1.0, -2.0, -1.0], vec![-1.0, -2.0, -1.0]])
        .unwrap();
    let pos =
        RationalBezierPatch::new(net(), vec![vec![1.0, 2.0, 1.0], vec![1.0, 2.0, 1.0]]).unwrap();
    assert!((neg.eval(0.3, 0.4) - pos.eval(0.3, 0.4)).length() < 1e-15);
    // a denominator that changes sign inside: refused, with where
    let bad = RationalBezierPatch::new(net(), vec![vec![1.0, -3.0, 1.0], vec![1.0, -3.0, 1.0]]);
    match bad {
        Err(Error::VanishingDenominatorAt { u, v }) => {
            assert!((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v))
        }
        other => panic!("{other:?}"),
    }
    // a zero corner weight is a zero of the denominator at that corner
    assert_eq!(
        RationalBezierPatch::new(net(), vec![vec![1.0, 1.0, 1.0], vec![1.0, 1.0, 0.0]])
            .unwrap_err(),
        Error::VanishingDenominatorAt { u: 1.0, v: 1.0 }
    );
    assert!(RationalBezierPatch::new(net(), vec![vec![0.0; 3], vec![0.0; 3]]).is_err());
    // shapes, NaN
    assert!(matches!(
        RationalBezierPatch::new(net(), vec![vec![1.0; 3]]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(RationalBezierPatch::new(net(), vec![vec![1.0, f64::NAN, 1.0], vec![1.0; 3]]).is_err());
    let mut nan = net();
    nan[0][0].x = f64::INFINITY;
    assert!(RationalBezierPatch::new(nan, vec![vec![1.0; 3], vec![1.0; 3]]).is_err());
}

#[test]
fn a_closed_patch_from_a_two_by_four_grid() {
    // chapter Ex. 6.23: a 2 × 4 grid whose first and last columns coincide
    // closes up in v (a band whose cross-section is a closed rational cubic)
    let ring = [
        p(1., 0., 0.),
        p(-1., 2., 0.),
        p(-1., -2., 0.),
        p(1., 0., 0.),
    ];
    let top: Vec<DVec3> = ring.iter().map(|q| *q + DVec3::Z).collect();
    let s = RationalBezierPatch::new(vec![ring.to_vec(), top], vec![vec![1.0, 0.5, 0.5, 1.0]; 2])
        .unwrap();
    for u in [0.0, 0.4, 1.0] {
        assert!((s.eval(u, 0.0) - s.eval(u, 1.0)).length() < 1e-15);
    }
    // each cross-section is the rational cubic of the ring with these weights
    let section = crate::RationalBezierCurve::new(ring.to_vec(), vec![1.0, 0.5, 0.5, 1.0]).unwrap();
    for v in [0.2, 0.5, 0.9] {
        assert!((s.eval(0.5, v) - (section.eval(v) + DVec3::Z * 0.5)).length() < 1e-15);
    }
}

proptest! {
    #[test]
    fn any_positive_weights_pass_and_the_surface_stays_in_the_hull(
        w in proptest::collection::vec(0.05f64..5.0, 6),
        u in 0.0f64..1.0, v in 0.0f64..1.0,
    ) {
        let pts = vec![p(0., 0., 0.), p(0., 1., 1.), p(0., 2., 0.), p(1., 0., 2.), p(1., 1., -1.), p(1., 2., 0.)];
        let s = RationalBezierPatch::from_nets(2, 3, pts.clone(), w).unwrap();
        let q = s.eval(u, v);
        let lo = pts.iter().fold(DVec3::splat(f64::MAX), |a, b| a.min(*b));
        let hi = pts.iter().fold(DVec3::splat(f64::MIN), |a, b| a.max(*b));
        prop_assert!(q.cmpge(lo - 1e-12).all() && q.cmple(hi + 1e-12).all());
    }
}
