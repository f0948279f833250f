use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use super::*;
use crate::error::{Error, MeshError};
use crate::mesh::{IndexedMesh, shapes};

/// A sheet over the unit square, `n × n` cells, lifted by `lift`.
fn sheet(n: usize, lift: impl Fn(f64, f64) -> f64) -> HalfEdgeMesh {
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            // a little shear inside, so that the mesh is not a grid
            let (x, y) = if i % n != 0 && j % n != 0 {
                (x + 0.1 / n as f64 * ((i * 7 + j * 3) % 5) as f64 / 5.0, y)
            } else {
                (x, y)
            };
            p.push(DVec3::new(x, y, lift(x, y)));
        }
    }
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    HalfEdgeMesh::new(&IndexedMesh::new(p, t).unwrap()).unwrap()
}

fn bump(x: f64, y: f64) -> f64 {
    0.4 * (-8.0 * ((x - 0.5).powi(2) + (y - 0.4).powi(2))).exp()
}

fn corners(_: &HalfEdgeMesh, n: usize) -> Vec<VertexId> {
    [0, n, (n + 1) * (n + 1) - 1, n * (n + 1)]
        .map(|k| VertexId(k as u32))
        .to_vec()
}

#[test]
fn reproducing_weights_reproduce_a_planar_mesh() {
    // lecture §10.3.3 goal (1): a mesh in the plane, its border fixed
    // where it is, comes back as it was
    let m = sheet(6, |_, _| 0.0);
    let lp = border::border_loop(&m).unwrap();
    let fixed = BorderMap::Fixed(
        lp.iter()
            .map(|v| (*v, m.positions()[v.0 as usize].truncate()))
            .collect(),
    );
    for w in [
        Weights::Harmonic,
        Weights::ShapePreserving,
        Weights::MeanValue,
    ] {
        for solver in [
            Solver::Iterative {
                tol: 1e-14,
                max_iterations: 10_000,
            },
            Solver::default(),
        ] {
            let p = parametrize_with(&m, &fixed, w, solver).unwrap();
            for (uv, x) in p.uv.iter().zip(m.positions()) {
                let e = (*uv - x.truncate()).length();
                assert!(e < 1e-11, "{w:?} {solver:?}: {e}");
            }
            assert!(p.flipped.is_empty());
            assert!(p.distortion.angle_max < 1e-10);
            assert!((p.distortion.area_ratio_min - 1.0).abs() < 1e-9);
        }
    }
    // the uniform weights move the inner vertices: not reproducing
    let p = parametrize(&m, &fixed, Weights::Uniform).unwrap();
    assert!(p.distortion.angle_max > 1e-3);
}

#[test]
fn every_weight_lays_a_bumpy_disc_out_without_folds() {
    let m = HalfEdgeMesh::new(&shapes::disc(5, 14).unwrap()).unwrap();
    let mut bumpy = m.clone();
    for v in 0..m.vertex_count() as u32 {
        let p = m.positions()[v as usize];
        bumpy
            .set_position(VertexId(v), p + DVec3::Z * bump(p.x, p.y))
            .unwrap();
    }
    for w in Weights::ALL {
        let p = parametrize(&bumpy, &BorderMap::Circle, w).unwrap();
        assert!(p.flipped.is_empty(), "{w:?}");
        // the border on the circle of the unit square
        for v in &p.border {
            let uv = p.uv[v.0 as usize];
            assert!(((uv - DVec2::splat(0.5)).length() - 0.5).abs() < 1e-14);
        }
        assert!(
            p.uv.iter()
                .all(|q| q.x >= 0.0 && q.x <= 1.0 && q.y >= 0.0 && q.y <= 1.0)
        );
    }
}

#[test]
fn a_polygon_border_puts_the_corners_on_the_square() {
    let n = 8;
    let m = sheet(n, bump);
    let c = corners(&m, n);
    // the first corner at the origin, the others in the loop's order
    let shuffled = vec![c[0], c[3], c[2], c[1]];
    let p = parametrize(&m, &BorderMap::Polygon(shuffled), Weights::MeanValue).unwrap();
    let want = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
    for (v, w) in c.iter().zip(want) {
        assert_eq!(p.uv[v.0 as usize], w);
    }
    assert!(p.flipped.is_empty());
    // five corners: a regular pentagon
    let five = vec![
        c[0],
        c[1],
        VertexId((n * (n + 1) + n / 2) as u32),
        c[2],
        c[3],
    ];
    let p = parametrize(&m, &BorderMap::Polygon(five), Weights::Chordal).unwrap();
    assert!(p.flipped.is_empty());
    // the least-squares plane of the (flat) border: a square again, of
    // side 1 or turned
    let flat = sheet(n, |_, _| 0.0);
    let p = parametrize(&flat, &BorderMap::Projection, Weights::Uniform).unwrap();
    assert!(p.flipped.is_empty());
    let at = |k: usize| p.uv[c[k].0 as usize];
    let ratio = (at(2) - at(0)).length() / (at(1) - at(0)).length();
    assert!((ratio - 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn a_surface_is_fitted_to_the_parametrized_sheet() {
    let n = 10;
    let m = sheet(n, bump);
    let p = parametrize(&m, &BorderMap::Polygon(corners(&m, n)), Weights::MeanValue).unwrap();
    let fit = fit_surface(&m, &p, 3, 2e-3).unwrap();
    assert!(fit.max_error <= 2e-3 && fit.rms_error <= fit.max_error);
    // 196 vertices: 121 control points do not interpolate them, 361 are
    // more than the data determine
    let m = sheet(13, bump);
    let p = parametrize(&m, &BorderMap::Polygon(corners(&m, 13)), Weights::MeanValue).unwrap();
    let r = fit_surface(&m, &p, 3, 1e-12);
    assert!(matches!(r, Err(Error::ToleranceNotMet { .. })), "{r:?}");
    assert!(fit_surface(&m, &p, 0, 1e-3).is_err());
    assert!(fit_surface(&m, &p, 3, f64::NAN).is_err());
}

#[test]
fn bad_meshes_and_borders_are_refused() {
    let sphere = HalfEdgeMesh::new(&shapes::icosphere(1)).unwrap();
    assert!(matches!(
        parametrize(&sphere, &BorderMap::Circle, Weights::Uniform),
        Err(Error::Mesh(MeshError::NotADisc {
            components: 1,
            borders: 0
        }))
    ));
    let tube = HalfEdgeMesh::new(&shapes::cylinder(8, 2).unwrap()).unwrap();
    assert!(matches!(
        parametrize(&tube, &BorderMap::Circle, Weights::Uniform),
        Err(Error::Mesh(MeshError::NotADisc { borders: 2, .. }))
    ));
    let n = 4;
    let m = sheet(n, bump);
    let c = corners(&m, n);
    let uni = Weights::Uniform;
    assert!(matches!(
        parametrize(&m, &BorderMap::Polygon(c[..2].to_vec()), uni),
        Err(Error::TooShort { needed: 3, .. })
    ));
    let inner = VertexId((n + 2) as u32);
    assert!(matches!(
        parametrize(&m, &BorderMap::Polygon(vec![c[0], c[1], inner]), uni),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        parametrize(&m, &BorderMap::Polygon(vec![c[0], c[1], c[1]]), uni),
        Err(Error::Coincident { .. })
    ));
    assert!(matches!(
        parametrize(&m, &BorderMap::Fixed(vec![(c[0], DVec2::ZERO)]), uni),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        parametrize(&m, &BorderMap::Fixed(vec![(c[0], DVec2::NAN)]), uni),
        Err(Error::NonFinite { .. })
    ));
    // coordinates whose lengths overflow
    let mut huge = m.clone();
    for v in 0..m.vertex_count() as u32 {
        let p = m.positions()[v as usize];
        huge.set_position(VertexId(v), p * 1e200).unwrap();
    }
    let r = parametrize(&huge, &BorderMap::Circle, Weights::Harmonic);
    assert!(matches!(r, Err(Error::Degenerate { .. })), "{r:?}");
    // (with a border placed without lengths) no weight sums to a number
    let r = parametrize(&huge, &BorderMap::Polygon(c.clone()), Weights::Harmonic);
    assert!(
        matches!(r, Err(Error::Degenerate { .. } | Error::Singular { .. })),
        "{r:?}"
    );
    // an iterative solve that runs out of iterations
    let few = Solver::Iterative {
        tol: 1e-15,
        max_iterations: 1,
    };
    assert!(matches!(
        parametrize_with(&sheet(12, bump), &BorderMap::Circle, Weights::Harmonic, few),
        Err(Error::ToleranceNotMet { .. })
    ));
    let bad = Solver::Iterative {
        tol: -1.0,
        max_iterations: 10,
    };
    assert!(parametrize_with(&m, &BorderMap::Circle, uni, bad).is_err());
}

#[test]
fn distortion_agrees_with_the_corner_angles_and_area_shares() {
    // The one-pass measures against their definitions: two corner angles by
    // atan2 each, and each triangle's share of the plane's area over its
    // share of the space's, on a bumpy sheet laid out with a fold.
    let m = sheet(6, |x, y| 0.3 * (5.0 * x).sin() * (3.0 * y).cos());
    let mut uv: Vec<DVec2> = m
        .positions()
        .iter()
        .map(|p| DVec2::new(p.x + 0.2 * p.z, p.y * (1.0 + p.x)))
        .collect();
    uv[8] = DVec2::new(0.9, 0.1); // folds the triangles round vertex 8
    let (flipped, d) = distortion(&m, &uv);
    let nf = m.face_count();
    let plane = |f: FaceId| {
        let [a, b, c] = m.face_vertices(f).map(|v| uv[v.0 as usize]);
        0.5 * (b - a).perp_dot(c - a)
    };
    let (area3, area2): (f64, f64) = (0..nf as u32)
        .map(|f| (m.face_area(FaceId(f)), plane(FaceId(f))))
        .fold((0.0, 0.0), |(x, y), (a, b)| (x + a, y + b));
    let (mut sum, mut max) = (0.0, 0.0f64);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut folds = Vec::new();
    for f in (0..nf as u32).map(FaceId) {
        let p3 = m.face_points(f);
        let p2 = m.face_vertices(f).map(|v| uv[v.0 as usize].extend(0.0));
        for k in 0..3 {
            let (o, a, b) = (k, (k + 1) % 3, (k + 2) % 3);
            let e = (crate::mesh::query::corner_angle(p3[o], p3[a], p3[b])
                - crate::mesh::query::corner_angle(p2[o], p2[a], p2[b]))
            .abs();
            sum += e;
            max = max.max(e);
        }
        let ratio = (plane(f) / area2) / (m.face_area(f) / area3);
        lo = lo.min(ratio);
        hi = hi.max(ratio);
        if plane(f) <= 0.0 {
            folds.push(f);
        }
    }
    assert!(!folds.is_empty());
    assert_eq!(flipped, folds);
    assert!(
        (d.angle_mean - sum / (3 * nf) as f64).abs() < 1e-14,
        "{d:?}"
    );
    assert!((d.angle_max - max).abs() < 1e-14, "{d:?}");
    assert!(
        lo < 0.0 && (d.area_ratio_min - lo).abs() < 1e-13 * lo.abs(),
        "{d:?} {lo}"
    );
    assert!((d.area_ratio_max - hi).abs() < 1e-13 * hi, "{d:?} {hi}");
}
