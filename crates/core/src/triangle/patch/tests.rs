//! Tests of the triangular patch: the chapter's and the lecture's vectors
//! (§6.23 n = 2, Fig. 6.30 / Ex. 6.26 with every level, Ex. 6.27, the
//! elevation listing of §6.23.3, the split bookkeeping of §6.23.2 with the
//! corrected count 85, the lecture's 1-to-4 blossoms for n = 2), and
//! properties.

use super::*;
use crate::triangle::DomainTriangle;
use crate::triangle::index::position;
use glam::{DVec2, DVec3};
use proptest::prelude::*;

fn p(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

fn close(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).abs().max_element() <= tol
}

/// A net given by a function of the indices.
fn net_of(n: usize, f: impl Fn([usize; 3]) -> DVec3) -> TriangularPatch<DVec3> {
    TriangularPatch::new(n, indices(n).map(f).collect()).unwrap()
}

/// Chapter §6.23 (L1516): P020 = (1,3,1), P011 = (0.5,1,0), P110 =
/// (1.5,1,0), P002 = 0, P101 = (1,0,−1), P200 = (2,0,0).
fn chapter_quadratic() -> TriangularPatch<DVec3> {
    net_of(2, |ijk| match ijk {
        [0, 2, 0] => p(1.0, 3.0, 1.0),
        [0, 1, 1] => p(0.5, 1.0, 0.0),
        [1, 1, 0] => p(1.5, 1.0, 0.0),
        [0, 0, 2] => p(0.0, 0.0, 0.0),
        [1, 0, 1] => p(1.0, 0.0, -1.0),
        _ => p(2.0, 0.0, 0.0),
    })
}

/// Chapter Fig. 6.30 (L1550): the listed points are P_ijk = (2i + j, j, i).
fn fig_6_30() -> TriangularPatch<DVec3> {
    net_of(3, |[i, j, _]| p((2 * i + j) as f64, j as f64, i as f64))
}

/// A patch of degree n with points that are no polynomial of low degree.
fn wavy(n: usize) -> TriangularPatch<DVec3> {
    net_of(n, |[i, j, k]| {
        let (a, b, c) = (i as f64, j as f64, k as f64);
        p(
            a + 0.3 * b,
            b - 0.2 * c,
            (a * 1.7 + b * 0.9 - c * 1.3).sin(),
        )
    })
}

#[test]
fn the_chapters_quadratic_follows_its_closed_form() {
    let s = chapter_quadratic();
    let closed = |u: f64, v: f64, w: f64| {
        p(
            2.0 * u * w + 2.0 * u * u + v * w + 3.0 * u * v + v * v,
            2.0 * v * w + 2.0 * u * v + 3.0 * v * v,
            -2.0 * u * w + v * v,
        )
    };
    for [u, v] in [[0.2, 0.3], [0.5, 0.5], [0.0, 0.0], [1.0, 0.0], [0.1, 0.7]] {
        let w = 1.0 - u - v;
        assert!(close(s.eval([u, v, w]).unwrap(), closed(u, v, w), 1e-15));
    }
    // the corners (book) and the centroid [derived]
    assert_eq!(s.eval([0.0, 0.0, 1.0]).unwrap(), p(0.0, 0.0, 0.0));
    assert_eq!(s.eval([0.0, 1.0, 0.0]).unwrap(), p(1.0, 3.0, 1.0));
    assert_eq!(s.eval([1.0, 0.0, 0.0]).unwrap(), p(2.0, 0.0, 0.0));
    let third = 1.0 / 3.0;
    let c = s.eval([third, third, 1.0 - 2.0 * third]).unwrap();
    assert!(close(c, p(1.0, 7.0 / 9.0, -1.0 / 9.0), 1e-15));
}

#[test]
fn ex_6_26_every_level_of_the_scaffolding() {
    let b = [1.0 / 6.0, 2.0 / 6.0, 3.0 / 6.0];
    let s = fig_6_30().scaffold(b).unwrap();
    let level1 = [
        ([0, 0, 2], p(2.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0)),
        ([0, 1, 1], p(5.0 / 3.0, 4.0 / 3.0, 1.0 / 6.0)),
        ([0, 2, 0], p(8.0 / 3.0, 7.0 / 3.0, 1.0 / 6.0)),
        ([1, 0, 1], p(8.0 / 3.0, 1.0 / 3.0, 7.0 / 6.0)),
        ([1, 1, 0], p(11.0 / 3.0, 4.0 / 3.0, 7.0 / 6.0)),
        ([2, 0, 0], p(14.0 / 3.0, 1.0 / 3.0, 13.0 / 6.0)),
    ];
    for (ijk, want) in level1 {
        assert!(close(s.at(1, ijk).unwrap(), want, 1e-14), "{ijk:?}");
    }
    let level2 = [
        ([0, 0, 1], p(4.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0)),
        ([0, 1, 0], p(7.0 / 3.0, 5.0 / 3.0, 1.0 / 3.0)),
        ([1, 0, 0], p(10.0 / 3.0, 2.0 / 3.0, 4.0 / 3.0)),
    ];
    for (ijk, want) in level2 {
        assert!(close(s.at(2, ijk).unwrap(), want, 1e-14), "{ijk:?}");
    }
    // level 3, the point: the chapter's result (2, 1, 1/2), also by the
    // direct sum
    assert!(close(s.point(), p(2.0, 1.0, 0.5), 1e-15));
    assert!(close(
        fig_6_30().eval_bernstein(b).unwrap(),
        p(2.0, 1.0, 0.5),
        1e-15
    ));
    // the non-planar variant [derived]: P111 = (3, 1, 5) gives (2, 1, 7/6)
    let mut net = fig_6_30().net().to_vec();
    net[position([1, 1, 1])] = p(3.0, 1.0, 5.0);
    let bent = TriangularPatch::new(3, net).unwrap();
    assert!(close(bent.eval(b).unwrap(), p(2.0, 1.0, 7.0 / 6.0), 1e-15));
    assert!(close(
        bent.eval_bernstein(b).unwrap(),
        p(2.0, 1.0, 7.0 / 6.0),
        1e-15
    ));
    // the chapter's direct formula for P^1_002 and P^2_001 (L1624, L1628)
    let q = bent.scaffold(b).unwrap();
    for (r, ijk) in [(1, [0, 0, 2]), (2, [0, 0, 1]), (1, [1, 1, 0])] {
        assert!(close(
            bent.intermediate(r, ijk, b).unwrap(),
            q.at(r, ijk).unwrap(),
            1e-15
        ));
    }
}

#[test]
fn ex_6_27_the_direct_formula_on_a_quartic() {
    let s = wavy(4);
    let b = [0.2, 0.35, 0.45];
    let [u, v, w] = b;
    let sc = s.scaffold(b).unwrap();
    let pt = |ijk| s.point(ijk).unwrap();
    // P^3_001, the chapter's ten terms [derived]
    let p3 = pt([0, 0, 4]) * w.powi(3)
        + pt([0, 1, 3]) * (3.0 * v * w * w)
        + pt([0, 2, 2]) * (3.0 * v * v * w)
        + pt([0, 3, 1]) * v.powi(3)
        + pt([1, 0, 3]) * (3.0 * u * w * w)
        + pt([1, 1, 2]) * (6.0 * u * v * w)
        + pt([1, 2, 1]) * (3.0 * u * v * v)
        + pt([2, 0, 2]) * (3.0 * u * u * w)
        + pt([2, 1, 1]) * (3.0 * u * u * v)
        + pt([3, 0, 1]) * u.powi(3);
    assert!(close(sc.at(3, [0, 0, 1]).unwrap(), p3, 1e-14));
    assert!(close(s.intermediate(3, [0, 0, 1], b).unwrap(), p3, 1e-14));
    // P^1_111 = u P211 + v P121 + w P112
    let p1 = pt([2, 1, 1]) * u + pt([1, 2, 1]) * v + pt([1, 1, 2]) * w;
    assert!(close(sc.at(1, [1, 1, 1]).unwrap(), p1, 1e-15));
}

#[test]
fn elevation_2_to_3_follows_the_chapters_listing() {
    let s = chapter_quadratic();
    let e = s.elevate();
    assert_eq!(e.degree(), 3);
    // chapter §6.23.3 [derived] on the §6.23 example
    let want = [
        ([0, 0, 3], p(0.0, 0.0, 0.0)),
        ([0, 1, 2], p(1.0 / 3.0, 2.0 / 3.0, 0.0)),
        ([0, 2, 1], p(2.0 / 3.0, 5.0 / 3.0, 1.0 / 3.0)),
        ([0, 3, 0], p(1.0, 3.0, 1.0)),
        ([1, 0, 2], p(2.0 / 3.0, 0.0, -2.0 / 3.0)),
        ([1, 1, 1], p(1.0, 2.0 / 3.0, -1.0 / 3.0)),
        ([1, 2, 0], p(4.0 / 3.0, 5.0 / 3.0, 1.0 / 3.0)),
        ([2, 0, 1], p(4.0 / 3.0, 0.0, -2.0 / 3.0)),
        ([2, 1, 0], p(5.0 / 3.0, 2.0 / 3.0, 0.0)),
        ([3, 0, 0], p(2.0, 0.0, 0.0)),
    ];
    for (ijk, q) in want {
        assert!(close(e.point(ijk).unwrap(), q, 1e-15), "{ijk:?}");
    }
    // the shape is identical
    for b in [[0.2, 0.3, 0.5], [0.6, 0.1, 0.3], [1.0, 0.0, 0.0]] {
        assert!(close(e.eval(b).unwrap(), s.eval(b).unwrap(), 1e-15));
    }
}

#[test]
fn the_lectures_1_to_4_blossoms_for_n_2() {
    let s = wavy(2);
    let b = |ijk| s.point(ijk).unwrap();
    let split = s.split4();
    assert_eq!(split.patches.len(), 4);
    // the corner triangle (R, Q1, Q2), Q1 = (R + S)/2, Q2 = (R + T)/2
    let corner = &split.patches[0];
    let sub = |ijk| corner.point(ijk).unwrap();
    let want = [
        ([2, 0, 0], b([2, 0, 0])),
        (
            [0, 0, 2],
            b([2, 0, 0]) * 0.25 + b([1, 0, 1]) * 0.5 + b([0, 0, 2]) * 0.25,
        ),
        (
            [0, 2, 0],
            b([2, 0, 0]) * 0.25 + b([1, 1, 0]) * 0.5 + b([0, 2, 0]) * 0.25,
        ),
        ([1, 1, 0], b([2, 0, 0]) * 0.5 + b([1, 1, 0]) * 0.5),
        ([1, 0, 1], b([2, 0, 0]) * 0.5 + b([1, 0, 1]) * 0.5),
        (
            [0, 1, 1],
            (b([2, 0, 0]) + b([1, 1, 0]) + b([1, 0, 1]) + b([0, 1, 1])) * 0.25,
        ),
    ];
    for (ijk, q) in want {
        assert!(close(sub(ijk), q, 1e-15), "{ijk:?}");
    }
}

/// The point of the original domain at sub-coordinates `b` of a piece.
fn mapped(corners: &[[f64; 3]; 3], b: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|x| (0..3).map(|c| corners[c][x] * b[c]).sum())
}

#[test]
fn splits_reproduce_the_patch_and_count_the_chapters_points() {
    for n in 1..=7 {
        let s = wavy(n);
        let at = [0.2, 0.5, 0.3];
        let split = s.split_at(at).unwrap();
        assert_eq!(split.patches.len(), 3);
        for (piece, corners) in split.patches.iter().zip(&split.corners) {
            for b in [[0.1, 0.2, 0.7], [1.0, 0.0, 0.0], [0.3, 0.3, 0.4]] {
                let here = s.eval(mapped(corners, b)).unwrap();
                assert!(close(piece.eval(b).unwrap(), here, 1e-13), "n = {n}");
            }
        }
        // chapter §6.23.2: the three nets share 3n(n + 1)/2 + 1 distinct
        // points (19, 31, 46, 64, 85 for n = 3..7; the chapter prints 84
        // for 7); counted on the nets the split returns
        let distinct: alloc::collections::BTreeSet<[u64; 3]> = split
            .patches
            .iter()
            .flat_map(|piece| piece.net().iter().map(|p| p.to_array().map(f64::to_bits)))
            .collect();
        assert_eq!(distinct.len(), 3 * n * (n + 1) / 2 + 1, "n = {n}");
        if n == 7 {
            assert_eq!(distinct.len(), 85);
        }
    }
    // on an edge: two patches, over (U, p, W) and (U, V, p)
    let s = wavy(4);
    let edge = s.split_at([0.0, 0.4, 0.6]).unwrap();
    assert_eq!(edge.patches.len(), 2);
    for (piece, corners) in edge.patches.iter().zip(&edge.corners) {
        let b = [0.25, 0.25, 0.5];
        assert!(close(
            piece.eval(b).unwrap(),
            s.eval(mapped(corners, b)).unwrap(),
            1e-13
        ));
    }
    // 1-to-4 at the midpoints, by blossoms and by four splits
    for n in 1..=7 {
        let t = wavy(n);
        let (a, b) = (t.split4(), t.split4_by_splits());
        let (h, o) = (0.5, 0.0);
        let want = [
            [[1.0, o, o], [h, h, o], [h, o, h]],
            [[h, h, o], [o, 1.0, o], [o, h, h]],
            [[h, o, h], [o, h, h], [o, o, 1.0]],
            [[o, h, h], [h, o, h], [h, h, o]],
        ];
        assert_eq!(a.corners, want);
        assert_eq!(b.corners, want);
        for (x, y) in a.patches.iter().zip(&b.patches) {
            assert!(
                x.net()
                    .iter()
                    .zip(y.net())
                    .all(|(p, q)| close(*p, *q, 1e-12)),
                "n = {n}"
            );
        }
    }
    let four = s.split4();
    for (piece, corners) in four.patches.iter().zip(&four.corners) {
        for b in [[0.2, 0.2, 0.6], [0.0, 1.0, 0.0]] {
            assert!(close(
                piece.eval(b).unwrap(),
                s.eval(mapped(corners, b)).unwrap(),
                1e-13
            ));
        }
    }
}

#[test]
fn corners_boundaries_and_tangent_planes() {
    let s = wavy(3);
    let n = 3;
    assert_eq!(
        s.eval([1.0, 0.0, 0.0]).unwrap(),
        s.point([n, 0, 0]).unwrap()
    );
    for (edge, at) in [
        (
            Edge::U0,
            (|t: f64| [0.0, t, 1.0 - t]) as fn(f64) -> [f64; 3],
        ),
        (Edge::V0, |t: f64| [1.0 - t, 0.0, t]),
        (Edge::W0, |t: f64| [t, 1.0 - t, 0.0]),
    ] {
        let c = s.boundary(edge);
        for t in [0.0, 0.3, 1.0] {
            assert!(close(c.eval(t), s.eval(at(t)).unwrap(), 1e-14), "{edge:?}");
        }
    }
    // the tangents at P_n00 are the derivatives towards V and W, over n
    let [a, b] = s.corner_tangents(0).unwrap();
    let d_v = s.derivative([1.0, 0.0, 0.0], &[[-1.0, 1.0, 0.0]]).unwrap();
    let d_w = s.derivative([1.0, 0.0, 0.0], &[[-1.0, 0.0, 1.0]]).unwrap();
    assert!(close(a * 3.0, d_v, 1e-13) && close(b * 3.0, d_w, 1e-13));
    assert!(s.corner_tangents(3).is_err());
    let n0 = s.normal([1.0, 0.0, 0.0]).unwrap();
    assert!(
        (n0.length() - 1.0).abs() < 1e-14 && n0.dot(a).abs() < 1e-12 && n0.dot(b).abs() < 1e-12
    );
}

#[test]
fn cartesian_partials_match_finite_differences() {
    let s = wavy(4);
    let d = DomainTriangle::new(
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 0.5),
        DVec2::new(0.5, 1.5),
    )
    .unwrap();
    let at = DVec2::new(0.8, 0.6);
    let f = |q: DVec2| s.eval(d.barycentric(q).unwrap()).unwrap();
    let b = d.barycentric(at).unwrap();
    let h = 1e-5;
    for e in [DVec2::X, DVec2::Y] {
        let fd = (f(at + e * h) - f(at - e * h)) / (2.0 * h);
        let exact = s.derivative(b, &[d.direction(e).unwrap()]).unwrap();
        assert!(close(exact, fd, 1e-8), "{exact} vs {fd}");
        let fd2 = (f(at + e * h) - f(at) * 2.0 + f(at - e * h)) / (h * h);
        let de = d.direction(e).unwrap();
        let exact2 = s.derivative(b, &[de, de]).unwrap();
        assert!(close(exact2, fd2, 1e-3), "{exact2} vs {fd2}");
    }
    // the Jacobian's columns are the two partials
    let [jx, jy] = s.jacobian(&d, b).unwrap();
    let fd = |e: DVec2| (f(at + e * h) - f(at - e * h)) / (2.0 * h);
    assert!(close(jx, fd(DVec2::X), 1e-8) && close(jy, fd(DVec2::Y), 1e-8));
    // beyond the degree every derivative vanishes
    let dir = d.direction(DVec2::X).unwrap();
    assert_eq!(s.derivative(b, &[dir; 5]).unwrap(), DVec3::ZERO);
}

#[test]
fn bad_nets_points_and_directions_are_refused() {
    assert!(matches!(
        TriangularPatch::new(2, alloc::vec![DVec3::ZERO; 5]),
        Err(Error::LengthMismatch {
            expected: 6,
            got: 5,
            ..
        })
    ));
    let mut net = alloc::vec![DVec3::ZERO; 6];
    net[3] = DVec3::NAN;
    assert!(TriangularPatch::new(2, net).is_err());
    let s = wavy(3);
    assert!(s.eval([0.5, 0.5, 0.5]).is_err());
    assert!(s.eval([f64::NAN, 0.5, 0.5]).is_err());
    assert!(s.blossom(&[[1.0, 0.0, 0.0]; 2]).is_err());
    assert!(s.derivative([0.2, 0.3, 0.5], &[[1.0, 0.0, 0.0]]).is_err());
    assert!(s.split_at([-0.1, 0.6, 0.5]).is_err());
    assert!(s.split_at([1.0, 0.0, 0.0]).is_err());
    assert!(s.point([1, 1, 0]).is_err());
    assert!(s.intermediate(1, [2, 1, 0], [0.2, 0.3, 0.5]).is_err());
    assert!(
        s.restrict([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2.0]])
            .is_err()
    );
    let mut out = [DVec3::ZERO; 2];
    assert!(s.eval_many(&[[0.2, 0.3, 0.5]], &mut out).is_err());
    assert!(
        s.eval_many(&[[0.2, 0.3, 0.5], [0.2, 0.3, 0.6]], &mut out)
            .is_err()
    );
    s.eval_many(&[[0.2, 0.3, 0.5], [1.0, 0.0, 0.0]], &mut out)
        .unwrap();
    assert_eq!(
        out,
        [
            s.eval([0.2, 0.3, 0.5]).unwrap(),
            s.point([3, 0, 0]).unwrap()
        ]
    );
    // degree 9 takes the heap path
    let big = wavy(9);
    assert!(close(
        big.eval([0.2, 0.3, 0.5]).unwrap(),
        big.eval_bernstein([0.2, 0.3, 0.5]).unwrap(),
        1e-12
    ));
    // huge degrees, wrapping index sums and overflowing extrapolation
    assert!(TriangularPatch::<DVec3>::new(usize::MAX, alloc::vec![]).is_err());
    assert!(s.point([usize::MAX, 4, 0]).is_err());
    assert!(matches!(
        s.restrict([[1e200, -1e200, 1.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(s.eval([1e110, -1e110, 1.0]).is_err());
    // a point a rounding error off an edge splits in two
    assert_eq!(
        s.split_at([-1e-17, 0.4, 0.6 + 1e-17])
            .unwrap()
            .patches
            .len(),
        2
    );
    let sc = s.scaffold([0.2, 0.3, 0.5]).unwrap();
    assert!(sc.at(4, [0, 0, 0]).is_err() && sc.at(1, [1, 1, 1]).is_err());
}

proptest! {
    #[test]
    fn de_casteljau_bernstein_and_blossom_agree(
        n in 0usize..8, u in -0.5..1.5f64, v in -0.5..1.5f64,
        a in 0.0..1.0f64, b in 0.0..1.0f64,
    ) {
        let s = wavy(n);
        let x = [u, v, 1.0 - u - v];
        let e = s.eval(x).unwrap();
        // outside the triangle the values grow: compare relative to them
        let tol = 1e-12 * (1.0 + e.abs().max_element());
        prop_assert!(close(e, s.eval_bernstein(x).unwrap(), 10.0 * tol));
        prop_assert!(close(e, s.blossom(&alloc::vec![x; n]).unwrap(), tol));
        // the blossom is symmetric and gives the control points at the corners
        let y = [a, b, 1.0 - a - b];
        let mut args = alloc::vec![x; n];
        if n >= 2 {
            args[0] = y;
            let first = s.blossom(&args).unwrap();
            args.swap(0, n - 1);
            let scale = 1e-12 * (1.0 + first.abs().max_element());
            prop_assert!(close(first, s.blossom(&args).unwrap(), scale));
        }
        for ijk in indices(n) {
            let mut corners = alloc::vec![[1.0, 0.0, 0.0]; ijk[0]];
            corners.extend(core::iter::repeat_n([0.0, 1.0, 0.0], ijk[1]));
            corners.extend(core::iter::repeat_n([0.0, 0.0, 1.0], ijk[2]));
            prop_assert!(close(s.blossom(&corners).unwrap(), s.point(ijk).unwrap(), 1e-14));
        }
        // elevation keeps the surface
        prop_assert!(close(s.elevate().eval(x).unwrap(), e, 10.0 * tol));
    }
}
