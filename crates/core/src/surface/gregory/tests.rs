//! Tests of the Gregory patch: the chapter's derived vectors (§6.26,
//! §6.26.1, with its four sign errors corrected), the bicubic case, the
//! corners, and finite differences.

use super::*;
use glam::DVec3;
use proptest::prelude::*;

fn p(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

fn close(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).abs().max_element() <= tol
}

/// Chapter §6.26.1 [derived]: `P_ij = (i, j, (i·j) mod 3)` with the twins
/// `P110 z=2 / P111 z=−1, P210 z=3 / P211 z=0, P120 z=1 / P121 z=4,
/// P220 z=0 / P221 z=5`.
fn tangent_grid() -> GregoryPatch<DVec3> {
    let net: Vec<DVec3> = (0..16)
        .map(|k| {
            p(
                (k / 4) as f64,
                (k % 4) as f64,
                ((k / 4) * (k % 4) % 3) as f64,
            )
        })
        .collect();
    let mut g = GregoryPatch::from_bicubic(&BezierPatch::from_net(4, 4, net).unwrap()).unwrap();
    for (i, j, z0, z1) in [
        (1, 1, 2.0, -1.0),
        (2, 1, 3.0, 0.0),
        (1, 2, 1.0, 4.0),
        (2, 2, 0.0, 5.0),
    ] {
        let (x, y) = (i as f64, j as f64);
        g.set_twin(i, j, [p(x, y, z0), p(x, y, z1)]).unwrap();
    }
    g
}

#[test]
fn the_chapters_flat_grid_values() {
    let mut g = GregoryPatch::flat_grid();
    g.set_twin(1, 1, [p(1., 1., 1.), p(1., 1., -1.)]).unwrap();
    assert_eq!(g.eval(0.5, 0.5), p(1.5, 1.5, 0.0));
    assert_eq!(g.eval(0.25, 0.25), p(0.75, 0.75, 0.0));
    assert_eq!(g.eval(0.25, 0.75), p(0.75, 2.25, -243.0 / 8192.0));
    assert!(close(
        g.eval(0.1, 0.3),
        p(0.3, 0.9, -107163.0 / 2000000.0),
        1e-15
    ));
}

#[test]
fn the_tangents_with_the_corrected_signs() {
    let g = tangent_grid();
    assert!(close(g.eval(0.5, 0.5), p(1.5, 1.5, 63.0 / 64.0), 1e-15));
    assert!(close(
        g.deriv(0.5, 0.5, 1, 0),
        p(3.0, 0.0, 27.0 / 64.0),
        1e-14
    ));
    assert!(close(
        g.deriv(0.5, 0.5, 0, 1),
        p(0.0, 3.0, -9.0 / 64.0),
        1e-14
    ));
    // at v = 0, ∂G/∂v = (0, 3, 9u(2 − u − u²)): only the "0" twins P110, P210 matter
    for u in [0.1, 0.35, 0.8] {
        assert!(
            close(
                g.deriv(u, 0.0, 0, 1),
                p(0.0, 3.0, 9.0 * u * (2.0 - u - u * u)),
                1e-13
            ),
            "{u}"
        );
        let mut moved = g.clone();
        let [a, _] = g.twin(1, 1).unwrap();
        moved.set_twin(1, 1, [a, p(1., 1., 40.0)]).unwrap(); // the "1" twin
        assert!(close(
            moved.deriv(u, 0.0, 0, 1),
            g.deriv(u, 0.0, 0, 1),
            1e-13
        ));
    }
}

#[test]
fn equal_twins_give_the_bicubic_and_the_corners_are_safe() {
    let net: Vec<DVec3> = (0..16)
        .map(|k| p((k / 4) as f64, (k % 4) as f64, ((k * 7) % 5) as f64))
        .collect();
    let b = BezierPatch::from_net(4, 4, net).unwrap();
    let g = GregoryPatch::from_bicubic(&b).unwrap();
    assert!(g.is_bicubic());
    for (u, v) in [(0.2, 0.9), (0.5, 0.5), (0.0, 0.0), (1.0, 1.0)] {
        for (a, c) in [(0, 0), (1, 0), (0, 1), (1, 1), (2, 1)] {
            assert!(
                close(g.deriv(u, v, a, c), b.deriv(u, v, a, c), 1e-12),
                "{u} {v} {a} {c}"
            );
        }
    }
    // with twins apart, the corners are the boundary corners and finite
    let t = tangent_grid();
    assert!(!t.is_bicubic());
    for (u, v, k) in [(0.0, 0.0, 0), (1.0, 0.0, 12), (0.0, 1.0, 3), (1.0, 1.0, 15)] {
        assert_eq!(t.eval(u, v), t.net()[k]);
        for (a, c) in [(1, 0), (0, 1)] {
            let d = t.deriv(u, v, a, c);
            assert!(d.is_finite());
            // the limit along the diagonal towards the corner
            let (du, dv) = (
                if u == 0.0 { 1e-7 } else { -1e-7 },
                if v == 0.0 { 1e-7 } else { -1e-7 },
            );
            assert!(
                close(d, t.deriv(u + du, v + dv, a, c), 1e-5),
                "{u} {v}: {d}"
            );
        }
    }
}

#[test]
fn a_gregory_patch_from_its_twenty_points() {
    let t = tangent_grid();
    let twins = [
        t.twin(1, 1).unwrap(),
        t.twin(2, 1).unwrap(),
        t.twin(1, 2).unwrap(),
        t.twin(2, 2).unwrap(),
    ];
    let mut net = *t.net();
    net[5] = DVec3::splat(99.0); // an inner point of the net is ignored
    let g = GregoryPatch::new(net, twins).unwrap();
    assert_eq!(g, t);
    let mut bad = twins;
    bad[2][1].y = f64::NAN;
    assert!(GregoryPatch::new(*t.net(), bad).is_err());
}

#[test]
fn the_blended_net_reproduces_the_patch() {
    let g = tangent_grid();
    for (u, v) in [(0.3, 0.6), (0.9, 0.1), (0.5, 0.5), (0.0, 0.0), (1.0, 0.25)] {
        let net = g.blended_net(u, v);
        // the boundary is kept and each blend lies between its twins
        for k in [0, 1, 2, 3, 4, 7, 8, 11, 12, 13, 14, 15] {
            assert_eq!(net[k], g.net()[k]);
        }
        for (i, j) in [(1, 1), (2, 1), (1, 2), (2, 2)] {
            let [a, b] = g.twin(i, j).unwrap();
            let q = net[i * 4 + j];
            assert!((q - a).length() + (q - b).length() <= (a - b).length() + 1e-12);
        }
        let bicubic = BezierPatch::from_net(4, 4, net.to_vec()).unwrap();
        assert!(close(bicubic.eval(u, v), g.eval(u, v), 1e-13));
    }
    // Q11 at (u, v) = (0.3, 0.6): (0.3 P110 + 0.6 P111)/0.9, z = (0.6 − 0.6)/0.9
    assert!(close(g.blended_net(0.3, 0.6)[5], p(1.0, 1.0, 0.0), 1e-15));
}

#[test]
fn bad_indices_and_nets_are_refused() {
    let mut g = GregoryPatch::flat_grid();
    assert!(g.twin(0, 1).is_err() && g.twin(1, 3).is_err());
    assert!(g.set_twin(0, 0, [DVec3::ZERO; 2]).is_err());
    assert!(g.set_twin(1, 1, [DVec3::NAN, DVec3::ZERO]).is_err());
    assert!(g.set_boundary(1, 1, DVec3::ZERO).is_err());
    assert!(g.set_boundary(4, 0, DVec3::ZERO).is_err());
    assert!(g.set_boundary(0, 0, DVec3::INFINITY).is_err());
    assert_eq!(g, GregoryPatch::flat_grid());
    g.set_boundary(0, 3, p(0., 3., 1.)).unwrap();
    assert_eq!(g.eval(0.0, 1.0), p(0., 3., 1.));
    let q = BezierPatch::from_net(3, 4, vec![DVec3::ZERO; 12]).unwrap();
    assert!(matches!(
        GregoryPatch::from_bicubic(&q),
        Err(Error::InvalidDegree { .. })
    ));
}

proptest! {
    #[test]
    fn partials_match_finite_differences(
        z in proptest::collection::vec(-2.0f64..2.0, 8),
        u in 0.05f64..0.95, v in 0.05f64..0.95,
    ) {
        let mut g = tangent_grid();
        for (k, (i, j)) in [(1, 1), (2, 1), (1, 2), (2, 2)].into_iter().enumerate() {
            let (x, y) = (i as f64, j as f64);
            g.set_twin(i, j, [p(x, y, z[2 * k]), p(x, y, z[2 * k + 1])]).unwrap();
        }
        let h = 1e-5;
        for (a, b) in [(1, 0), (0, 1), (1, 1), (2, 0), (0, 2), (2, 1)] {
            // a central difference of the partial one order lower
            let (lower, du, dv) = if b > 0 { ((a, b - 1), 0.0, h) } else { ((a - 1, b), h, 0.0) };
            let fd = (g.deriv(u + du, v + dv, lower.0, lower.1) - g.deriv(u - du, v - dv, lower.0, lower.1)) / (2.0 * h);
            let d = g.deriv(u, v, a, b);
            prop_assert!(close(d, fd, 1e-4 * (1.0 + d.abs().max_element())), "({a}, {b}): {d} vs {fd}");
        }
    }
}
