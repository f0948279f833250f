//! Tests of B-spline and NURBS surfaces: the lecture's properties (Thm.
//! 7.3), the lane operations keep the surface, the Bézier patches, the
//! constructions, and the refusals.

use super::*;
use crate::curve::nurbs::NurbsCurve;
use crate::surface::{Direction, NurbsSurface, surface_normal};
use glam::{DVec2, DVec3};
use proptest::prelude::*;

fn wave(rows: usize, cols: usize) -> Vec<DVec3> {
    (0..rows)
        .flat_map(|i| {
            (0..cols).map(move |j| {
                let (x, y) = (i as f64, j as f64);
                DVec3::new(x, y, (0.7 * x).sin() * (0.5 * y).cos())
            })
        })
        .collect()
}

/// A bicubic surface on clamped non-uniform knots, 6 × 5 net.
fn surface() -> BSplineSurface<DVec3> {
    let ku = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 0.3, 0.5, 1.0, 1.0, 1.0, 1.0], 3).unwrap();
    let kv = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 0.6, 1.0, 1.0, 1.0, 1.0], 3).unwrap();
    BSplineSurface::new(ku, kv, wave(6, 5)).unwrap()
}

fn close(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).abs().max_element() <= tol
}

#[test]
fn clamped_knots_interpolate_the_corners_and_the_corner_tangent_plane() {
    let s = surface();
    let (rows, cols) = s.shape();
    let d = |i, j| s.point(i, j).unwrap();
    assert_eq!(s.eval(0.0, 0.0), d(0, 0));
    assert_eq!(s.eval(1.0, 0.0), d(rows - 1, 0));
    assert_eq!(s.eval(0.0, 1.0), d(0, cols - 1));
    assert_eq!(s.eval(1.0, 1.0), d(rows - 1, cols - 1));
    // lecture Thm. 7.3(c): the tangent plane at d00 is spanned by d10 − d00, d01 − d00
    let n = surface_normal(&s, 0.0, 0.0).unwrap();
    let want = (d(1, 0) - d(0, 0)).cross(d(0, 1) - d(0, 0)).normalize();
    assert!(close(n, want, 1e-14), "{n} {want}");
}

#[test]
fn the_surface_is_the_tensor_product_of_its_curves() {
    // F(u, v) = Σ_i N_i(u) (Σ_j N_j(v) d_ij): the iso curves agree with eval
    let s = surface();
    for (u, v) in [(0.1, 0.2), (0.45, 0.7), (0.99, 0.05)] {
        assert!(close(s.iso_u(u).unwrap().eval(v), s.eval(u, v), 1e-14));
        assert!(close(s.iso_v(v).unwrap().eval(u), s.eval(u, v), 1e-14));
        // derivatives against the iso curves' derivatives
        assert!(close(
            s.iso_u(u).unwrap().deriv(v, 1),
            s.deriv(u, v, 0, 1),
            1e-12
        ));
        assert!(close(
            s.iso_v(v).unwrap().deriv(u, 2),
            s.deriv(u, v, 2, 0),
            1e-10
        ));
    }
    let mut g = vec![DVec3::ZERO; 6];
    s.eval_grid(&[0.0, 0.5, 1.0], &[0.25, 0.75], &mut g)
        .unwrap();
    assert!(close(g[3], s.eval(0.5, 0.75), 1e-14));
    assert!(s.eval_grid(&[0.0], &[0.0], &mut g).is_err());
    assert_eq!(s.deriv(0.3, 0.3, 4, 0), DVec3::ZERO);
}

#[test]
fn local_support_and_the_local_hull() {
    let s = surface();
    let (su, sv) = s.support(2, 1).unwrap();
    assert_eq!(
        (su.start(), su.end(), sv.start(), sv.end()),
        (0.0, 1.0, 0.0, 1.0)
    );
    let mut moved = s.clone();
    moved.set_point(0, 0, DVec3::new(0.0, 0.0, 9.0)).unwrap();
    // d_00 has support [0, 0.3] × [0, 0.6]: outside it nothing moves
    let (su, sv) = s.support(0, 0).unwrap();
    assert_eq!((su.end(), sv.end()), (0.3, 0.6));
    assert_eq!(moved.eval(0.5, 0.2), s.eval(0.5, 0.2));
    assert_eq!(moved.eval(0.1, 0.8), s.eval(0.1, 0.8));
    assert_ne!(moved.eval(0.1, 0.2), s.eval(0.1, 0.2));
    // the local convex hull (lecture Thm. 7.3(a)): the box of the active points
    let (ri, rj) = s.local_hull(0.4, 0.3);
    let pts: Vec<DVec3> = ri
        .flat_map(|i| rj.clone().map(move |j| (i, j)))
        .map(|(i, j)| s.point(i, j).unwrap())
        .collect();
    let lo = pts.iter().fold(DVec3::splat(f64::MAX), |a, b| a.min(*b));
    let hi = pts.iter().fold(DVec3::splat(f64::MIN), |a, b| a.max(*b));
    let e = s.eval(0.4, 0.3);
    assert!(e.cmpge(lo - 1e-14).all() && e.cmple(hi + 1e-14).all());
}

#[test]
fn lane_operations_keep_the_surface() {
    let s = surface();
    let checks = [
        s.insert_knot(Direction::U, 0.4).unwrap(),
        s.insert_knot(Direction::V, 0.6).unwrap(),
        s.refine(Direction::V, &[0.2, 0.2, 0.8]).unwrap(),
        s.elevate(Direction::U).unwrap(),
        s.elevate(Direction::V).unwrap(),
    ];
    for r in &checks {
        for (u, v) in [(0.0, 0.0), (0.33, 0.71), (0.5, 0.5), (1.0, 0.9)] {
            assert!(close(r.eval(u, v), s.eval(u, v), 1e-13), "{:?}", r.shape());
        }
    }
    assert_eq!(checks[0].shape(), (7, 5));
    assert_eq!(checks[3].degree(), (4, 3));
    // an inserted knot comes out again within rounding
    let back = checks[0].remove_knot(Direction::U, 0.4, 1e-12).unwrap();
    assert!(back.error < 1e-12);
    assert_eq!(back.curve.shape(), s.shape());
    // a knot that shapes the surface does not
    assert!(s.remove_knot(Direction::U, 0.3, 1e-9).is_err());
    assert!(s.insert_knot(Direction::U, 2.0).is_err());
    // and in v: outside the domain, decreasing new knots, a multiplicity above the degree
    assert!(s.insert_knot(Direction::V, -0.5).is_err());
    assert!(s.refine(Direction::V, &[0.5, 0.4]).is_err());
    assert!(s.refine(Direction::V, &[0.6, 0.6, 0.6, 0.6]).is_err());
    assert!(s.remove_knot(Direction::V, 0.7, 1.0).is_err());
}

#[test]
fn the_bezier_patches_reproduce_the_surface_span_by_span() {
    let s = surface();
    let patches = s.to_bezier_patches().unwrap();
    // three spans in u (0.3, 0.5 interior), two in v (0.6 interior)
    assert_eq!(patches.len(), 6);
    let (bu, bv) = ([0.0, 0.3, 0.5, 1.0], [0.0, 0.6, 1.0]);
    for (a, b, p) in &patches {
        for (x, y) in [(0.0, 0.0), (0.25, 0.5), (1.0, 1.0)] {
            let (u, v) = (
                bu[*a] + x * (bu[a + 1] - bu[*a]),
                bv[*b] + y * (bv[b + 1] - bv[*b]),
            );
            assert!(close(p.eval(x, y), s.eval(u, v), 1e-13), "{a} {b}");
        }
    }
}

#[test]
fn extrusion_ruled_surfaces_and_skinning() {
    let c = BSplineCurve::clamped_uniform(
        vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(3.0, 0.0, 1.0),
        ],
        2,
    )
    .unwrap();
    let e = BSplineSurface::extrusion(&c, DVec3::Z * 2.0).unwrap();
    assert!(close(e.eval(0.4, 0.5), c.eval(0.4) + DVec3::Z, 1e-15));
    // a ruled surface between curves of different degrees and knots
    let d = BSplineCurve::clamped_uniform(
        vec![
            DVec3::new(0.0, 3.0, 0.0),
            DVec3::new(1.0, 4.0, 0.0),
            DVec3::new(2.0, 3.0, 1.0),
            DVec3::new(2.5, 3.0, 0.0),
            DVec3::new(3.0, 3.0, 0.0),
        ],
        3,
    )
    .unwrap();
    let r = BSplineSurface::ruled(&c, &d).unwrap();
    for u in [0.0, 0.3, 0.8, 1.0] {
        assert!(close(r.eval(u, 0.0), c.eval(u), 1e-13));
        assert!(close(r.eval(u, 1.0), d.eval(u), 1e-13));
        assert!(close(
            r.eval(u, 0.25),
            c.eval(u) * 0.75 + d.eval(u) * 0.25,
            1e-13
        ));
    }
    // skinning through four sections: each section is an iso curve
    let sections: Vec<BSplineCurve<DVec3>> = (0..4)
        .map(|k| {
            let z = k as f64;
            BSplineCurve::clamped_uniform(
                (0..5)
                    .map(|i| DVec3::new(i as f64, (i as f64 + z).sin(), z * (1.0 + 0.1 * i as f64)))
                    .collect(),
                3,
            )
            .unwrap()
        })
        .collect();
    let s = BSplineSurface::skin(&sections, 2).unwrap();
    assert_eq!(s.degree(), (3, 2));
    // F(·, v_0) and F(·, v_3) are the end sections (v = 0 and 1)
    for u in [0.0, 0.37, 1.0] {
        assert!(close(s.eval(u, 0.0), sections[0].eval(u), 1e-13));
        assert!(close(s.eval(u, 1.0), sections[3].eval(u), 1e-12));
    }
    assert!(BSplineSurface::skin(&sections[..2], 2).is_err());
    // two equal sections, alone or among others, are refused
    for same in [
        vec![sections[1].clone(), sections[1].clone()],
        vec![
            sections[0].clone(),
            sections[2].clone(),
            sections[2].clone(),
        ],
    ] {
        assert!(matches!(
            BSplineSurface::skin(&same, 1),
            Err(Error::Coincident {
                what: "sections",
                ..
            })
        ));
    }
    assert!(
        BSplineSurface::skin(
            &[
                sections[0].clone(),
                sections[0].clone(),
                sections[1].clone()
            ],
            2
        )
        .is_err()
    );
    let other = BSplineCurve::new(
        KnotVector::clamped(4, 3, 0.0, 2.0).unwrap(),
        sections[0].points()[..4].to_vec(),
    )
    .unwrap();
    assert!(matches!(
        BSplineSurface::ruled(&c, &other),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(BSplineSurface::extrusion(&c, DVec3::NAN).is_err());
}

#[test]
fn nurbs_surfaces_of_revolution_lie_on_their_surfaces() {
    let grid: Vec<(f64, f64)> = (0..=10)
        .flat_map(|a| (0..=10).map(move |b| (a as f64 / 10.0, b as f64 / 10.0)))
        .collect();
    let sphere = NurbsSurface::sphere(2.0).unwrap();
    let torus = NurbsSurface::torus(3.0, 1.0).unwrap();
    let cyl = NurbsSurface::cylinder(1.5, 4.0).unwrap();
    for &(u, v) in &grid {
        assert!((sphere.eval(u, v).length() - 2.0).abs() < 1e-14);
        let q = torus.eval(u, v);
        let r = (q.x * q.x + q.y * q.y).sqrt();
        assert!(((r - 3.0).powi(2) + q.z * q.z - 1.0).abs() < 1e-13);
        let c = cyl.eval(u, v);
        assert!(
            ((c.x * c.x + c.y * c.y).sqrt() - 1.5).abs() < 1e-14 && (c.z - 4.0 * v).abs() < 1e-14
        );
        // the sphere's normal is radial, at the poles too
        let n = surface_normal(&sphere, u, v).unwrap();
        assert!(n.cross(sphere.eval(u, v)).length() < 1e-9, "({u}, {v})");
        assert!(n.dot(sphere.eval(u, v)) > 0.0, "inward at ({u}, {v})");
    }
    // its rational Bézier patches: 4 quarter turns × 2 quarter arcs
    let patches = sphere.to_bezier_patches().unwrap();
    assert_eq!(patches.len(), 8);
    for (_, _, p) in &patches {
        assert!((p.eval(0.3, 0.6).length() - 2.0).abs() < 1e-14);
    }
    // refinement keeps the surface, and the inserted knot comes out again
    let r = torus.refine(Direction::U, &[0.1, 0.6]).unwrap();
    let back = r.remove_knot(Direction::U, 0.6, 1e-12).unwrap();
    assert!(
        back.error < 1e-12 && (back.curve.eval(0.7, 0.2) - torus.eval(0.7, 0.2)).length() < 1e-13
    );
    assert!(torus.remove_knot(Direction::U, 0.25, 1e-9).is_err());
    let (su, _) = torus.support(0, 0).unwrap();
    assert_eq!((su.start(), su.end()), (0.0, 0.25));
    assert_eq!(torus.local_hull(0.1, 0.1).0, 0..=2);
    use crate::surface::ParamSurface;
    assert!(torus.eval_checked(f64::NAN, 0.5).is_err());
    assert!(torus.eval_checked(0.5, 0.5).is_ok());
    assert!((r.eval(0.37, 0.42) - torus.eval(0.37, 0.42)).length() < 1e-13);
    let e = sphere.elevate(Direction::V).unwrap();
    assert!((e.eval(0.2, 0.8) - sphere.eval(0.2, 0.8)).length() < 1e-13);
}

#[test]
fn the_nurbs_quotient_rule_matches_finite_differences() {
    let t = NurbsSurface::torus(3.0, 1.0).unwrap();
    let (u, v, h) = (0.31, 0.57, 1e-6);
    let mut d = [DVec3::ZERO; 4];
    t.partials(u, v, 1, 1, &mut d).unwrap();
    let fu = (t.eval(u + h, v) - t.eval(u - h, v)) / (2.0 * h);
    let fv = (t.eval(u, v + h) - t.eval(u, v - h)) / (2.0 * h);
    let fuv = (t.deriv(u, v + h, 1, 0) - t.deriv(u, v - h, 1, 0)) / (2.0 * h);
    assert!((d[2] - fu).length() < 1e-7 && (d[1] - fv).length() < 1e-7);
    assert!((d[3] - fuv).length() < 1e-6);
}

#[cfg(feature = "serde")]
#[test]
fn serde_round_trips_and_validates_surfaces() {
    let s = surface();
    let back: BSplineSurface<DVec3> =
        serde_json::from_str(&serde_json::to_string(&s).unwrap()).unwrap();
    assert_eq!(back, s);
    let t = NurbsSurface::torus(3.0, 1.0).unwrap();
    let text = serde_json::to_string(&t).unwrap();
    let back: NurbsSurface<DVec3> = serde_json::from_str(&text).unwrap();
    assert!((back.eval(0.3, 0.4) - t.eval(0.3, 0.4)).length() < 1e-14);
    // a net of the wrong size and a weight of zero are refused when read
    let bad = text.replacen("\"weights\":[1.0", "\"weights\":[0.0", 1);
    assert!(serde_json::from_str::<NurbsSurface<DVec3>>(&bad).is_err());
    let mut v: serde_json::Value = serde_json::to_value(&s).unwrap();
    v["net"].as_array_mut().unwrap().pop();
    assert!(serde_json::from_value::<BSplineSurface<DVec3>>(v).is_err());
}

#[test]
fn bad_surfaces_are_refused() {
    let k = KnotVector::clamped(4, 3, 0.0, 1.0).unwrap();
    assert!(matches!(
        BSplineSurface::new(k.clone(), k.clone(), vec![0.0; 15]),
        Err(Error::LengthMismatch { .. })
    ));
    let mut net = vec![0.0; 16];
    net[5] = f64::NAN;
    assert!(matches!(
        BSplineSurface::new(k.clone(), k.clone(), net),
        Err(Error::NonFinite { index: Some(5), .. })
    ));
    let pts = vec![DVec3::ZERO; 16];
    for w in [0.0, -1.0, f64::NAN] {
        let mut ws = vec![1.0; 16];
        ws[3] = w;
        assert!(
            NurbsSurface::new(k.clone(), k.clone(), pts.clone(), ws).is_err(),
            "{w}"
        );
    }
    assert!(NurbsSurface::new(k.clone(), k.clone(), pts, vec![1.0; 15]).is_err());
    let s = surface();
    assert!(s.point(6, 0).is_err() && s.support(0, 5).is_err());
    assert!(NurbsSurface::sphere(0.0).is_err() && NurbsSurface::torus(1.0, 1.0).is_err());
    assert!(NurbsSurface::cylinder(1.0, 0.0).is_err());
    let left = NurbsCurve::new(
        KnotVector::clamped(2, 1, 0.0, 1.0).unwrap(),
        vec![DVec2::new(-1.0, 0.0), DVec2::new(1.0, 1.0)],
        vec![1.0, 1.0],
    )
    .unwrap();
    assert!(NurbsSurface::revolution(&left).is_err());
}

proptest! {
    #[test]
    fn derivatives_match_finite_differences(
        z in proptest::collection::vec(-3.0f64..3.0, 30),
        u in 0.05f64..0.95, v in 0.05f64..0.95,
    ) {
        let s0 = surface();
        let net: Vec<DVec3> = s0.net().iter().zip(&z).map(|(p, z)| DVec3::new(p.x, p.y, *z)).collect();
        let s = BSplineSurface::new(s0.knots_u().clone(), s0.knots_v().clone(), net).unwrap();
        let h = 1e-6;
        let fu = (s.eval(u + h, v) - s.eval(u - h, v)) / (2.0 * h);
        let fv = (s.eval(u, v + h) - s.eval(u, v - h)) / (2.0 * h);
        prop_assert!(close(s.deriv(u, v, 1, 0), fu, 1e-5));
        prop_assert!(close(s.deriv(u, v, 0, 1), fv, 1e-5));
        // partition of unity: translating the net translates the surface
        let shift = DVec3::new(1.0, -2.0, 0.5);
        let moved = BSplineSurface::new(s.knots_u().clone(), s.knots_v().clone(), s.net().iter().map(|p| *p + shift).collect()).unwrap();
        prop_assert!(close(moved.eval(u, v), s.eval(u, v) + shift, 1e-12));
    }
}

mod fitting {
    use super::*;
    use crate::curve::bspline::Parametrization;

    fn grid() -> Vec<Vec<DVec3>> {
        (0..7)
            .map(|k| {
                (0..6)
                    .map(|l| {
                        let (x, y) = (k as f64 * 0.8 + 0.1 * (l as f64).powi(2), l as f64);
                        DVec3::new(x, y, (x * 0.6).sin() + (y * 0.4).cos())
                    })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn grid_interpolation_passes_through_every_point_with_every_parametrization() {
        let data = grid();
        for method in [
            Parametrization::Uniform,
            Parametrization::Chordal,
            Parametrization::Centripetal,
        ] {
            let (s, us, vs) = BSplineSurface::interpolate_grid(&data, 3, 2, method).unwrap();
            assert_eq!(s.degree(), (3, 2));
            assert_eq!(s.shape(), (7, 6));
            for (k, row) in data.iter().enumerate() {
                for (l, d) in row.iter().enumerate() {
                    assert!(close(s.eval(us[k], vs[l]), *d, 1e-12), "{method:?} {k} {l}");
                }
            }
        }
        // refusals: too few rows for the degree, ragged rows, NaN, equal points
        assert!(
            BSplineSurface::interpolate_grid(&data[..3], 3, 2, Parametrization::Uniform).is_err()
        );
        let mut ragged = data.clone();
        ragged[2].pop();
        assert!(matches!(
            BSplineSurface::interpolate_grid(&ragged, 3, 2, Parametrization::Uniform),
            Err(Error::LengthMismatch { .. })
        ));
        let mut nan = data.clone();
        nan[1][1].z = f64::NAN;
        assert!(BSplineSurface::interpolate_grid(&nan, 3, 2, Parametrization::Uniform).is_err());
        // degrees far beyond the data are refused without overflowing
        for (p, q) in [(usize::MAX, 2), (3, usize::MAX), (usize::MAX, usize::MAX)] {
            assert!(matches!(
                BSplineSurface::interpolate_grid(&data, p, q, Parametrization::Uniform),
                Err(Error::TooShort { .. })
            ));
        }
        let mut twin = data.clone();
        twin[1] = twin[0].clone();
        assert!(BSplineSurface::interpolate_grid(&twin, 3, 2, Parametrization::Chordal).is_err());
    }

    #[test]
    fn scattered_least_squares_recovers_a_surface_and_detects_missing_data() {
        let s = surface();
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let data: Vec<(f64, f64, DVec3)> = (0..400)
            .map(|_| {
                let (u, v) = (rnd(), rnd());
                (u, v, s.eval(u, v))
            })
            .collect();
        let fit =
            BSplineSurface::fit_scattered(&data, s.knots_u().clone(), s.knots_v().clone()).unwrap();
        for (a, b) in fit.net().iter().zip(s.net()) {
            assert!(close(*a, *b, 1e-10), "{a} vs {b}");
        }
        // no data where d_00 acts alone: u < 0.3 and v < 0.6 left empty
        let holes: Vec<(f64, f64, DVec3)> = data
            .iter()
            .copied()
            .filter(|(u, v, _)| *u > 0.3 || *v > 0.6)
            .collect();
        assert!(matches!(
            BSplineSurface::fit_scattered(&holes, s.knots_u().clone(), s.knots_v().clone()),
            Err(Error::Singular { .. })
        ));
        // fewer data than control points, a parameter outside, NaN
        assert!(
            BSplineSurface::fit_scattered(&data[..10], s.knots_u().clone(), s.knots_v().clone())
                .is_err()
        );
        let mut out = data.clone();
        out[3].0 = 1.5;
        assert!(matches!(
            BSplineSurface::fit_scattered(&out, s.knots_u().clone(), s.knots_v().clone()),
            Err(Error::ParameterOutOfRange { .. })
        ));
        // a system too large to solve densely is refused, not attempted
        let big = KnotVector::clamped(100, 3, 0.0, 1.0).unwrap();
        assert!(matches!(
            BSplineSurface::fit_scattered(&data, big.clone(), big),
            Err(Error::TooLarge { .. })
        ));
        out[3] = (0.5, 0.5, DVec3::NAN);
        assert!(
            BSplineSurface::fit_scattered(&out, s.knots_u().clone(), s.knots_v().clone()).is_err()
        );
    }
}

mod hierarchy {
    use super::*;
    use crate::surface::bspline::hierarchical::HierarchicalSurface;

    fn h() -> HierarchicalSurface<DVec3> {
        HierarchicalSurface::new(surface())
    }

    #[test]
    fn levels_add_local_detail_and_flatten_to_one_surface() {
        let mut s = h();
        let before = s.clone();
        let l1 = s
            .refine(
                Interval::new(0.2, 0.8).unwrap(),
                Interval::new(0.1, 0.9).unwrap(),
            )
            .unwrap();
        assert_eq!((l1, s.levels()), (1, 2));
        // a new level changes nothing
        for (u, v) in [(0.3, 0.4), (0.9, 0.9)] {
            assert_eq!(s.eval(u, v), before.eval(u, v));
        }
        let free = s.editable(l1).unwrap();
        assert!(!free.is_empty());
        let (i, j) = free[free.len() / 2];
        s.set_offset(l1, i, j, DVec3::Z).unwrap();
        let (su, sv) = s.overlays()[0].detail.support(i, j).unwrap();
        // the bump: inside the offset's support the surface moved, outside it did not
        let (um, vm) = (su.global(0.5), sv.global(0.5));
        assert!((s.eval(um, vm) - before.eval(um, vm)).z > 0.0);
        for (u, v) in [(0.1, 0.5), (0.9, 0.5), (0.5, 0.05), (0.5, 0.95)] {
            assert_eq!(s.eval(u, v), before.eval(u, v), "({u}, {v})");
        }
        // a second level inside the first, then the single equivalent surface
        let l2 = s
            .refine(
                Interval::new(0.4, 0.6).unwrap(),
                Interval::new(0.4, 0.6).unwrap(),
            )
            .unwrap();
        let (a, b) = s.editable(l2).unwrap()[0];
        s.set_offset(l2, a, b, DVec3::new(0.0, 0.1, -0.3)).unwrap();
        let flat = s.flatten().unwrap();
        for (u, v) in [
            (0.0, 0.0),
            (0.45, 0.52),
            (0.5, 0.5),
            (0.77, 0.31),
            (1.0, 1.0),
        ] {
            assert!(close(flat.eval(u, v), s.eval(u, v), 1e-13));
            assert!(close(flat.deriv(u, v, 1, 1), s.deriv(u, v, 1, 1), 1e-10));
        }
        // the shape at each level: the coarser levels on its knots plus its
        // offsets; level 0 is the base, the finest is the flat surface
        assert_eq!(s.up_to(0).unwrap(), *s.base());
        assert_eq!(s.up_to(2).unwrap(), flat);
        let at1 = s.up_to(1).unwrap();
        assert_eq!(at1.knots_u(), s.overlays()[0].detail.knots_u());
        for (u, v) in [(0.3, 0.3), (0.5, 0.45), (0.9, 0.1)] {
            let both = s.base().eval(u, v) + s.overlays()[0].detail.eval(u, v);
            assert!(close(at1.eval(u, v), both, 1e-13));
        }
        assert!(s.up_to(3).is_err());
        // a level with room for 3 × 3 offsets at least, in a region where
        // the first halving that fits one function fits one only
        let mut t = h();
        let r = Interval::new(0.15, 0.85).unwrap();
        let mut single = t.clone();
        single.refine(r, r).unwrap();
        let l = t.refine_to(r, r, 3).unwrap();
        let (n1, n3) = (
            single.editable(1).unwrap().len(),
            t.editable(l).unwrap().len(),
        );
        assert!(n3 >= 9 && n3 > n1, "{n1} then {n3}");
        assert!(matches!(
            t.refine_to(r, r, 100_000),
            Err(Error::TooLarge { .. })
        ));
        // the editable offsets of a level lie in its region
        for (i, j) in s.editable(l2).unwrap() {
            let (a, b) = s.overlays()[1].detail.support(i, j).unwrap();
            assert!(a.start() >= 0.4 && a.end() <= 0.6 && b.start() >= 0.4 && b.end() <= 0.6);
        }
    }

    #[test]
    fn hierarchical_refusals() {
        let mut s = h();
        assert!(
            s.refine(
                Interval::new(-0.5, 0.5).unwrap(),
                Interval::new(0.0, 1.0).unwrap()
            )
            .is_err()
        );
        assert!(matches!(
            s.refine(
                Interval::new(0.4, 0.4 + 1e-6).unwrap(),
                Interval::new(0.4, 0.41).unwrap()
            ),
            Err(Error::Degenerate { .. })
        ));
        assert_eq!(s.levels(), 1);
        assert!(s.editable(0).is_err() && s.editable(1).is_err());
        let l = s
            .refine(
                Interval::new(0.2, 0.8).unwrap(),
                Interval::new(0.2, 0.8).unwrap(),
            )
            .unwrap();
        // an offset whose support leaves the region is locked
        assert!(matches!(
            s.set_offset(l, 0, 0, DVec3::Z),
            Err(Error::Degenerate { .. })
        ));
        assert!(s.set_offset(l, 999, 0, DVec3::Z).is_err());
        let (i, j) = s.editable(l).unwrap()[0];
        assert!(s.set_offset(l, i, j, DVec3::NAN).is_err());
        s.set_base_point(0, 0, DVec3::new(0.0, 0.0, 5.0)).unwrap();
        assert_eq!(s.eval(0.0, 0.0), DVec3::new(0.0, 0.0, 5.0));
    }
}

#[test]
fn grid_partials_agree_with_the_pointwise_partials_at_knots_and_ends() {
    // multiple interior knots, unequal degrees, the domain's ends
    let ku = KnotVector::new(vec![0.0, 0.0, 0.0, 0.3, 0.3, 0.7, 1.0, 1.0, 1.0], 2).unwrap();
    let kv = KnotVector::clamped(5, 3, -1.0, 2.0).unwrap();
    let (rows, cols) = (6, 5);
    let net: Vec<DVec3> = (0..rows * cols)
        .map(|k| DVec3::new(k as f64, ((k * 7) % 5) as f64, ((k * 3) % 4) as f64 * 0.5))
        .collect();
    let b = BSplineSurface::new(ku.clone(), kv.clone(), net.clone()).unwrap();
    let w: Vec<f64> = (0..rows * cols)
        .map(|k| 0.5 + ((k * 5) % 7) as f64 * 0.2)
        .collect();
    let r = crate::surface::NurbsSurface::new(ku, kv, net, w).unwrap();
    let us = [0.0, 0.1, 0.3, 0.5, 0.7, 0.99, 1.0];
    let vs = [-1.0, -0.2, 0.5, 1.7, 2.0];
    let close = |a: DVec3, b: DVec3| (a - b).length() <= 1e-11 * (1.0 + b.length());
    let mut out = vec![[DVec3::ZERO; 3]; us.len() * vs.len()];
    for s in [&b as &dyn ParamSurfaceDerivDyn, &r] {
        s.grid(&us, &vs, &mut out);
        for (k, &u) in us.iter().enumerate() {
            for (l, &v) in vs.iter().enumerate() {
                let [f, fu, fv] = out[k * vs.len() + l];
                assert!(close(f, s.d(u, v, 0, 0)), "{u} {v}");
                assert!(
                    close(fu, s.d(u, v, 1, 0)),
                    "{u} {v}: {fu} vs {}",
                    s.d(u, v, 1, 0)
                );
                assert!(close(fv, s.d(u, v, 0, 1)), "{u} {v}");
            }
        }
    }
    let mut short = vec![[DVec3::ZERO; 3]; 3];
    assert!(b.eval_grid_partials(&us, &vs, &mut short).is_err());
    assert!(
        r.eval_grid_partials(&[f64::NAN], &[0.0], &mut short[..1])
            .is_err()
    );
}

/// The two surface types behind one object, for the test above.
trait ParamSurfaceDerivDyn {
    fn grid(&self, us: &[f64], vs: &[f64], out: &mut [[DVec3; 3]]);
    fn d(&self, u: f64, v: f64, a: usize, b: usize) -> DVec3;
}

impl<S: crate::surface::ParamSurfaceDeriv<Point = DVec3>> ParamSurfaceDerivDyn for S {
    fn grid(&self, us: &[f64], vs: &[f64], out: &mut [[DVec3; 3]]) {
        self.eval_grid_partials(us, vs, out).unwrap();
    }
    fn d(&self, u: f64, v: f64, a: usize, b: usize) -> DVec3 {
        self.deriv(u, v, a, b)
    }
}

proptest! {
    /// One table of partials (and the `derivs` built on it) agrees with
    /// the partials taken one by one, for B-spline and NURBS surfaces, in
    /// and outside the domain, past the degree included.
    #[test]
    fn a_table_of_partials_agrees_with_single_partials(
        u in -0.05f64..1.05,
        v in -0.05f64..1.05,
        a in 0usize..5,
        b in 0usize..5,
        wi in prop::collection::vec(0.3f64..3.0, 42),
    ) {
        let s = surface();
        let (du, dv) = s.domain();
        let (u, v) = (du.global(u), dv.global(v));
        let (rows, cols) = s.shape();
        let weights: Vec<f64> = wi.iter().cycle().take(rows * cols).copied().collect();
        let r = NurbsSurface::new(
            s.knots_u().clone(),
            s.knots_v().clone(),
            s.net().to_vec(),
            weights,
        )
        .unwrap();
        let close = |x: DVec3, y: DVec3| (x - y).length() <= 1e-11 * (1.0 + y.length());
        let mut t = vec![DVec3::ZERO; (a + 1) * (b + 1)];
        s.partial_table(u, v, a, b, &mut t).unwrap();
        let mut q = vec![DVec3::ZERO; (a + 1) * (b + 1)];
        ParamSurfaceDeriv::partial_table(&r, u, v, a, b, &mut q).unwrap();
        for i in 0..=a {
            for j in 0..=b {
                prop_assert!(close(t[i * (b + 1) + j], s.deriv(u, v, i, j)), "B-spline ({i}, {j})");
                prop_assert!(close(q[i * (b + 1) + j], r.deriv(u, v, i, j)), "NURBS ({i}, {j})");
            }
        }
        let order = a.min(3);
        let n = (order + 1) * (order + 2) / 2;
        let (mut d, mut e) = (vec![DVec3::ZERO; n], vec![DVec3::ZERO; n]);
        s.derivs(u, v, order, &mut d).unwrap();
        ParamSurfaceDeriv::derivs(&r, u, v, order, &mut e).unwrap();
        for k in 0..=order {
            for kv in 0..=k {
                let idx = k * (k + 1) / 2 + kv;
                prop_assert!(close(d[idx], s.deriv(u, v, k - kv, kv)));
                prop_assert!(close(e[idx], r.deriv(u, v, k - kv, kv)));
            }
        }
        prop_assert!(s.partial_table(u, v, a, b, &mut t[1..]).is_err());
        prop_assert!(s.derivs(u, v, order, &mut d[1..]).is_err());
    }
}
