use super::*;
use crate::Error;
use crate::surface::Direction;
use crate::surface::trim::Contour;

fn bilinear() -> BezierPatch<DVec3> {
    BezierPatch::new(vec![
        vec![DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.0, 1.0, 0.0)],
        vec![DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 0.0)],
    ])
    .unwrap()
}

fn down(x: f64, y: f64) -> Ray {
    Ray::new(DVec3::new(x, y, 1.0), DVec3::new(0.0, 0.0, -1.0)).unwrap()
}

#[test]
fn the_inventorys_vectors() {
    // lecture ch. 8 [derived]: F(u, v) = (u, v, 0); the ray from (0.3,
    // 0.6, 1) down hits at (u, v) = (0.3, 0.6), t = 1; the same for the
    // patch raised to 3 × 3 points
    let p = bilinear();
    for patch in [p.clone(), p.elevate_both().unwrap()] {
        let hits = patch.intersect_ray(&down(0.3, 0.6), 1e-12).unwrap();
        assert_eq!(hits.len(), 1);
        let h = hits[0];
        assert!((h.t - 1.0).abs() < 1e-15, "{h:?}");
        assert!((h.uv - DVec2::new(0.3, 0.6)).length() < 1e-15);
        assert!((h.normal - DVec3::Z).length() < 1e-15);
        assert!(h.residual < 1e-15);
    }
    // a ray with q_y = 0 (the text's planes are parallel): along x onto
    // the patch stood up in the plane x = 2
    let wall = BezierPatch::new(vec![
        vec![DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 1.0)],
        vec![DVec3::new(2.0, 1.0, 0.0), DVec3::new(2.0, 1.0, 1.0)],
    ])
    .unwrap();
    let r = Ray::new(DVec3::new(0.0, 0.25, 0.75), DVec3::X).unwrap();
    let h = wall.intersect_ray(&r, 1e-12).unwrap();
    assert_eq!(h.len(), 1);
    assert!((h[0].t - 2.0).abs() < 1e-14 && (h[0].uv - DVec2::new(0.25, 0.75)).length() < 1e-14);
    // behind the origin: no hit (t ≥ 0 only), beside the patch: none
    let away = Ray::new(DVec3::new(0.3, 0.6, 1.0), DVec3::Z).unwrap();
    assert!(p.intersect_ray(&away, 1e-12).unwrap().is_empty());
    assert!(p.intersect_ray(&down(1.5, 0.5), 1e-12).unwrap().is_empty());
}

#[test]
fn a_collapsed_corner_has_the_limit_normal() {
    // the edge u = 0 collapses to the apex: F_u × F_v vanishes there
    let apex = DVec3::ZERO;
    let p = BezierPatch::new(vec![
        vec![apex, apex],
        vec![DVec3::X, DVec3::new(1.0, 1.0, 0.0)],
    ])
    .unwrap();
    let h = p.intersect_ray(&down(0.0, 0.0), 1e-12).unwrap();
    assert_eq!(h.len(), 1);
    assert!(h[0].uv.x < 1e-9, "{h:?}");
    let want = crate::surface::surface_normal(&p, h[0].uv.x, h[0].uv.y).unwrap();
    assert!(
        (h[0].normal - want).length() < 1e-9 && want.z.abs() > 0.999,
        "{h:?}"
    );
}

#[test]
fn corners_and_shared_edges_are_hit_once() {
    let p = bilinear();
    for (x, y) in [(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.5, 0.0), (0.0, 0.7)] {
        let h = p.intersect_ray(&down(x, y), 1e-12).unwrap();
        assert_eq!(h.len(), 1, "({x}, {y})");
        assert!((h[0].uv - DVec2::new(x, y)).length() < 1e-12);
    }
    // two patches in one B-spline surface (two spans in u): a ray down the
    // shared edge u = 1 hits once, at the global parameter
    let k = crate::curve::bspline::KnotVector::new(vec![0.0, 0.0, 1.0, 2.0, 2.0], 1).unwrap();
    let kv = crate::curve::bspline::KnotVector::new(vec![0.0, 0.0, 1.0, 1.0], 1).unwrap();
    let net = (0..3)
        .flat_map(|i| (0..2).map(move |j| DVec3::new(i as f64, j as f64, 0.1 * (i * i) as f64)))
        .collect();
    let s = BSplineSurface::new(k, kv, net).unwrap();
    let h = s.intersect_ray(&down(1.0, 0.5), 1e-12).unwrap();
    assert_eq!(h.len(), 1, "{h:?}");
    assert!((h[0].uv - DVec2::new(1.0, 0.5)).length() < 1e-12);
    let h = s.intersect_ray(&down(1.5, 0.25), 1e-12).unwrap();
    assert!(
        (h[0].point - DVec3::new(1.5, 0.25, 0.1 * 2.5)).length() < 1e-12,
        "{h:?}"
    );
}

/// A cubic patch whose `u` curves cross `z = 0` three times: `z(u) = Σ z_i
/// B_i(u)` with `z = (1, −3, 3, −1)`.
fn wave() -> BezierPatch<DVec3> {
    let z = [1.0, -3.0, 3.0, -1.0];
    BezierPatch::new(
        (0..4)
            .map(|i| {
                (0..4)
                    .map(|j| DVec3::new(i as f64 / 3.0, j as f64 / 3.0, z[i]))
                    .collect()
            })
            .collect(),
    )
    .unwrap()
}

#[test]
fn several_hits_on_one_patch() {
    let p = wave();
    let r = Ray::new(DVec3::new(-1.0, 0.5, 0.0), DVec3::X).unwrap();
    let hits = p.intersect_ray(&r, 1e-12).unwrap();
    assert_eq!(hits.len(), 3, "{hits:?}");
    for w in hits.windows(2) {
        assert!(w[0].t < w[1].t);
    }
    for h in &hits {
        assert!(p.eval(h.uv.x, h.uv.y).z.abs() < 1e-14);
        assert!((h.point - r.at(h.t)).length() < 1e-14);
    }
    // the middle one at u = ½ by symmetry
    assert!((hits[1].uv.x - 0.5).abs() < 1e-14);
    // a ray near the plane's tangent: grazing rays end, with at most two
    // hits each within the accuracy
    for dz in [0.0, 1e-9, 1e-4] {
        let g = Ray::new(DVec3::new(-1.0, 0.5, 0.37 + dz), DVec3::X).unwrap();
        let h = p.intersect_ray(&g, 1e-10).unwrap();
        assert!(h.len() <= 4, "{h:?}");
        assert!(h.iter().all(|x| x.residual <= 1e-10));
    }
}

#[test]
fn a_ray_from_inside_the_sphere_leaves_once() {
    let patches = crate::surface::rational::sphere().unwrap();
    for dir in [
        DVec3::new(0.3, 0.4, 0.5),
        DVec3::new(-0.7, 0.1, -0.2),
        DVec3::new(0.05, -0.9, 0.31),
    ] {
        let r = Ray::new(DVec3::new(0.1, -0.05, 0.02), dir).unwrap();
        let hits: Vec<Hit> = patches
            .iter()
            .flat_map(|p| p.intersect_ray(&r, 1e-12).unwrap())
            .collect();
        assert_eq!(hits.len(), 1, "{dir}: {hits:?}");
        let h = hits[0];
        assert!((h.point.length() - 1.0).abs() < 1e-13);
        assert!(
            h.normal.cross(h.point).length() < 1e-10,
            "the normal is radial"
        );
        assert!((h.point - r.at(h.t)).length() < 1e-13);
    }
}

#[test]
fn a_grazing_ray_on_a_cylinder_ends() {
    // tangent to the unit cylinder along x = 1, and just off it
    let patches = crate::surface::rational::cylinder(1.0, 2.0).unwrap();
    for x in [1.0, 1.0 - 1e-12, 1.0 + 1e-12, 1.0 - 1e-6] {
        let r = Ray::new(DVec3::new(x, -3.0, 1.0), DVec3::Y).unwrap();
        let mut hits = Vec::new();
        for p in &patches {
            hits.extend(p.intersect_ray(&r, 1e-9).unwrap());
        }
        assert!(hits.len() <= 4, "{x}: {hits:?}");
        for h in &hits {
            assert!(h.residual <= 1e-9);
            assert!(((h.point.x * h.point.x + h.point.y * h.point.y).sqrt() - 1.0).abs() < 1e-9);
        }
        if x < 1.0 - 1e-9 {
            assert!(hits.len() >= 2, "a secant meets twice: {hits:?}");
        }
    }
}

#[test]
fn nurbs_and_trimmed_surfaces() {
    // the NURBS sphere of revolution, from outside: two hits, the nearer first
    let s = NurbsSurface::sphere(1.0).unwrap();
    let r = Ray::new(DVec3::new(0.2, 0.1, 3.0), DVec3::new(0.0, 0.0, -1.0)).unwrap();
    let h = s.intersect_ray(&r, 1e-12).unwrap();
    assert_eq!(h.len(), 2, "{h:?}");
    assert!(h[0].point.z > 0.0 && h[1].point.z < 0.0);
    for x in &h {
        let p = crate::surface::ParamSurface::eval(&s, x.uv.x, x.uv.y);
        assert!((p - x.point).length() < 1e-12);
        assert!((x.point.length() - 1.0).abs() < 1e-13);
    }
    // a square hole round the hit: the ray goes through
    let p = bilinear();
    let square = |a: f64, b: f64| {
        Contour::Polyline(vec![
            DVec2::new(a, a),
            DVec2::new(b, a),
            DVec2::new(b, b),
            DVec2::new(a, b),
            DVec2::new(a, a),
        ])
    };
    let t = TrimmedSurface::new(p.clone(), square(0.0, 1.0), vec![square(0.2, 0.8)]).unwrap();
    assert!(t.intersect_ray(&down(0.5, 0.5), 1e-12).unwrap().is_empty());
    assert_eq!(t.intersect_ray(&down(0.1, 0.5), 1e-12).unwrap().len(), 1);
    // a point on the hole's edge belongs to the surface
    assert_eq!(t.intersect_ray(&down(0.2, 0.5), 1e-12).unwrap().len(), 1);
}

#[test]
fn the_record_has_every_step() {
    let p = RationalBezierPatch::from_nets(2, 2, bilinear().net().to_vec(), vec![1.0; 4]).unwrap();
    let (hits, rec) = intersect_recorded(&p, &down(0.3, 0.6), 1e-12).unwrap();
    assert_eq!(hits.len(), 1);
    assert!(!rec.steps.is_empty() && !rec.converged.is_empty() && !rec.capped);
    let first = &rec.steps[0];
    assert_eq!(first.domain, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(first.direction, Direction::U);
    assert_eq!(first.shape, (2, 2));
    assert_eq!(first.diagram.len(), 4);
    // the diagram of a flat patch seen straight on is two points a column
    assert_eq!(first.hull.len(), 2);
    let (a, b) = first.interval.unwrap();
    assert!(a <= 0.3 + 1e-12 && b >= 0.3 - 1e-12);
    // the boxes shrink onto the hit
    let last = rec.converged[0];
    assert!(last[0] <= 0.3 && 0.3 <= last[1] && last[2] <= 0.6 && 0.6 <= last[3]);
    // a wavy patch needs splits
    let w = RationalBezierPatch::from_nets(4, 4, wave().net().to_vec(), vec![1.0; 16]).unwrap();
    let r = Ray::new(DVec3::new(-1.0, 0.5, 0.0), DVec3::X).unwrap();
    let (hits, rec) = intersect_recorded(&w, &r, 1e-12).unwrap();
    assert_eq!(hits.len(), 3);
    assert!(!rec.splits.is_empty());
    // its first diagram: columns (i/3, z_i) with their hull
    let d = &rec.steps[0];
    assert_eq!(d.diagram.len(), 16);
    assert_eq!(d.hull.len(), 4, "{:?}", d.hull);
}

#[test]
fn bad_input_is_refused() {
    let p = bilinear();
    for a in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            p.intersect_ray(&down(0.5, 0.5), a),
            Err(Error::InvalidTolerance { .. })
        ));
    }
    // a denominator that vanishes is refused when the patch is made
    let w = RationalBezierPatch::from_nets(2, 2, p.net().to_vec(), vec![1.0, -1.0, 1.0, 1.0]);
    assert!(w.is_err());
    // a far ray stays finite or is refused, never a panic
    let far = Ray::new(DVec3::splat(1e300), DVec3::new(-1.0, -1.0, -1.0)).unwrap();
    match p.intersect_ray(&far, 1e-12) {
        Ok(hits) => assert!(
            hits.iter()
                .all(|h| h.point.is_finite() && h.residual <= 1e-12)
        ),
        Err(e) => assert!(matches!(e, Error::NonFinite { .. }), "{e:?}"),
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(128))]
    #[test]
    fn a_ray_through_a_surface_point_finds_it(
        z in proptest::collection::vec(-1.0f64..1.0, 16),
        u in 0.0f64..1.0,
        v in 0.0f64..1.0,
        dx in -0.5f64..0.5,
        dy in -0.5f64..0.5,
    ) {
        let p = BezierPatch::new(
            (0..4)
                .map(|i| (0..4).map(|j| DVec3::new(i as f64 / 3.0, j as f64 / 3.0, z[4 * i + j])).collect())
                .collect(),
        )
        .unwrap();
        let target = p.eval(u, v);
        let dir = DVec3::new(dx, dy, -1.0);
        let r = Ray::new(target - dir * 3.0, dir).unwrap();
        let hits = p.intersect_ray(&r, 1e-12).unwrap();
        // the point is found (at this t, maybe among others)
        let found = hits.iter().any(|h| (h.t - 3.0).abs() < 1e-8);
        proptest::prop_assert!(found, "{hits:?}");
        for h in &hits {
            let f = p.eval(h.uv.x, h.uv.y);
            proptest::prop_assert!((f - h.point).length() < 1e-12);
            proptest::prop_assert!(h.residual < 1e-12, "{h:?}");
        }
    }

    /// Newton's shortcut on boxes mapped one to one finds the hits that
    /// clipping to convergence (the recorded path, which does not take
    /// it) finds, on curved patches and rays from every side.
    #[test]
    fn newtons_shortcut_finds_what_clipping_finds(
        d in proptest::collection::vec(-0.3f64..0.3, 48),
        u in 0.0f64..1.0,
        v in 0.0f64..1.0,
        dir in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0),
    ) {
        let dir = DVec3::new(dir.0, dir.1, dir.2);
        proptest::prop_assume!(dir.length() > 0.1);
        let net: Vec<Vec<DVec3>> = (0..4)
            .map(|i| {
                (0..4)
                    .map(|j| {
                        let k = 3 * (4 * i + j);
                        DVec3::new(i as f64 / 3.0 + d[k], j as f64 / 3.0 + d[k + 1], 3.0 * d[k + 2])
                    })
                    .collect()
            })
            .collect();
        let p = BezierPatch::new(net.clone()).unwrap();
        let r = RationalBezierPatch::new(net, vec![vec![1.0; 4]; 4]).unwrap();
        let ray = Ray::new(p.eval(u, v) - dir * 2.0, dir).unwrap();
        let fast = p.intersect_ray(&ray, 1e-10).unwrap();
        let (slow, _) = intersect_recorded(&r, &ray, 1e-10).unwrap();
        let near = |a: &Hit, list: &[Hit]| list.iter().any(|b| (a.point - b.point).length() < 1e-8);
        // a grazing hit may be one hit or two close ones either way
        let grazing = |h: &Hit| h.normal.dot(ray.direction().normalize()).abs() < 1e-3;
        for h in &fast {
            proptest::prop_assert!(near(h, &slow) || grazing(h), "{h:?} not in {slow:?}");
        }
        for h in &slow {
            proptest::prop_assert!(near(h, &fast) || grazing(h), "{h:?} not in {fast:?}");
        }
        proptest::prop_assert!(fast.iter().any(|h| (h.t - 2.0).abs() < 1e-8), "{fast:?}");
    }
}
