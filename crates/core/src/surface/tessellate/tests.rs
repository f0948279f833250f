//! Tests of tessellation: grid shapes, the chordal tolerance, normals at
//! poles, OBJ text, trimmed meshes, refusals.

use super::*;
use crate::surface::{BezierPatch, NurbsSurface};

#[test]
fn the_adaptive_grid_keeps_every_cell_within_the_tolerance() {
    let s = NurbsSurface::torus(3.0, 1.0).unwrap();
    for tol in [1e-2, 1e-3] {
        let (us, vs) = adaptive_grid(&s, tol, 4).unwrap();
        // check the deviation at points the refinement did not look at
        for w in us.windows(2) {
            for x in vs.windows(2) {
                let (u, v) = (w[0] + 0.3 * (w[1] - w[0]), x[0] + 0.7 * (x[1] - x[0]));
                let c = [
                    s.eval(w[0], x[0]),
                    s.eval(w[1], x[0]),
                    s.eval(w[0], x[1]),
                    s.eval(w[1], x[1]),
                ];
                let bilinear = (c[0] * 0.7 + c[1] * 0.3) * 0.3 + (c[2] * 0.7 + c[3] * 0.3) * 0.7;
                assert!(s.eval(u, v).distance(bilinear) <= 2.0 * tol, "{tol}");
            }
        }
        let m = tessellate_on(&s, &us, &vs).unwrap();
        assert_eq!(m.positions.len(), us.len() * vs.len());
        assert_eq!(m.triangles.len(), 2 * (us.len() - 1) * (vs.len() - 1));
    }
    // a finer tolerance needs more points
    let (a, _) = adaptive_grid(&s, 1e-2, 4).unwrap();
    let (b, _) = adaptive_grid(&s, 1e-4, 4).unwrap();
    assert!(b.len() > 2 * a.len());
}

#[test]
fn normals_are_unit_and_outward_on_the_sphere_with_its_poles() {
    let s = NurbsSurface::sphere(1.0).unwrap();
    let m = tessellate_grid(&s, 8, 8).unwrap();
    for (p, n) in m.positions.iter().zip(&m.normals) {
        assert!((n.length() - 1.0).abs() < 1e-12);
        assert!(n.cross(*p).length() < 1e-6, "{p} {n}");
        assert!(n.dot(*p) > 0.0, "inward at {p}");
    }
    // the triangles face the way the normals point
    let mut agree = 0;
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        let f = (b - a).cross(c - a);
        if f.length() > 1e-12 {
            let n = m.normals[t[0] as usize] + m.normals[t[1] as usize] + m.normals[t[2] as usize];
            agree += usize::from(f.dot(n) > 0.0);
            assert!(f.dot(n) > 0.0 || f.length() < 1e-9, "a triangle faces away");
        }
    }
    assert!(agree > 100);
}

#[test]
fn obj_text_and_refusals() {
    let s = BezierPatch::new(vec![
        vec![DVec3::ZERO, DVec3::Y],
        vec![DVec3::X, DVec3::new(1.0, 1.0, 1.0)],
    ])
    .unwrap();
    let m = tessellate_grid(&s, 1, 1).unwrap();
    let obj = m.to_obj();
    assert_eq!(obj.lines().filter(|l| l.starts_with("v ")).count(), 4);
    assert_eq!(obj.lines().filter(|l| l.starts_with("f ")).count(), 2);
    assert!(obj.contains("f 1/1/1 3/3/3 4/4/4"));
    assert!(tessellate_grid(&s, 0, 3).is_err());
    assert!(tessellate_on(&s, &[0.0], &[0.0, 1.0]).is_err());
    assert!(matches!(
        tessellate_adaptive(&s, 0.0),
        Err(Error::InvalidTolerance { .. })
    ));
    assert!(tessellate_adaptive(&s, f64::NAN).is_err());
    assert!(matches!(
        tessellate_grid(&s, 1 << 13, 1 << 13),
        Err(Error::TooLarge { .. })
    ));
}

#[cfg(feature = "std")]
#[test]
fn a_trimmed_surface_is_triangulated_along_its_contours() {
    use crate::curve::nurbs::NurbsCurve;
    use crate::surface::trim::{Contour, TrimmedSurface};
    let plane = BezierPatch::new(vec![
        vec![DVec3::ZERO, DVec3::Y],
        vec![DVec3::X, DVec3::new(1.0, 1.0, 0.0)],
    ])
    .unwrap();
    let square = Contour::Polyline(vec![
        DVec2::ZERO,
        DVec2::X,
        DVec2::ONE,
        DVec2::Y,
        DVec2::ZERO,
    ]);
    let hole = Contour::Nurbs(NurbsCurve::circle(DVec2::splat(0.5), 0.25).unwrap());
    let t = TrimmedSurface::new(plane, square, vec![hole]).unwrap();
    let m = t.tessellate(1e-4).unwrap();
    let area: f64 = m
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            0.5 * (b - a).cross(c - a).length()
        })
        .sum();
    assert!(
        (area - (1.0 - core::f64::consts::PI / 16.0)).abs() < 1e-3,
        "{area}"
    );
    // no vertex lies in the hole, and every triangle's centre is on the surface
    for uv in &m.uvs {
        assert!(uv.distance(DVec2::splat(0.5)) >= 0.25 - 1e-6);
    }
    // every triangle lies in the square and outside the (flattened) hole:
    // its centre is at least the flattening's sagitta from the circle
    for tri in &m.triangles {
        let c = tri.iter().map(|&i| m.uvs[i as usize]).sum::<DVec2>() / 3.0;
        assert!(c.cmpge(DVec2::ZERO).all() && c.cmple(DVec2::ONE).all());
        assert!(c.distance(DVec2::splat(0.5)) > 0.25 - 1e-3, "{c}");
    }
}

#[test]
fn a_curved_patch_trimmed_by_its_whole_domain_is_meshed_as_closely_as_the_grid() {
    use crate::curve::bspline::KnotVector;
    use crate::surface::trim::{Contour, TrimmedSurface};
    // a wavy bicubic: straight contour edges are curved on the surface
    let k = KnotVector::clamped(4, 3, 0.0, 1.0).unwrap();
    let net = (0..16)
        .map(|n| {
            let (i, j) = ((n / 4) as f64, (n % 4) as f64);
            DVec3::new(1.2 * i, 1.2 * j, 0.6 * ((i + j) * 1.3).sin())
        })
        .collect();
    let s = crate::surface::BSplineSurface::new(k.clone(), k, net).unwrap();
    let area = |m: &SurfaceMesh| -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                0.5 * (b - a).cross(c - a).length()
            })
            .sum()
    };
    let reference = area(&tessellate_grid(&s, 200, 200).unwrap());
    let square = Contour::Polyline(vec![
        DVec2::ZERO,
        DVec2::X,
        DVec2::ONE,
        DVec2::Y,
        DVec2::ZERO,
    ]);
    let t = TrimmedSurface::new(s.clone(), square, Vec::new()).unwrap();
    for tol in [1e-2, 1e-3] {
        let m = t.tessellate(tol).unwrap();
        let a = area(&m);
        // well-shaped triangles have about the surface's area; slivers
        // fanning from long contour edges add much more (Schwarz's lantern)
        assert!(
            (a / reference - 1.0).abs() <= tol,
            "{tol}: {a} vs {reference}"
        );
        // every boundary vertex lies on the boundary of the square
        for uv in &m.uvs {
            assert!(uv.cmpge(DVec2::ZERO).all() && uv.cmple(DVec2::ONE).all());
        }
    }
}
