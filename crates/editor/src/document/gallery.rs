//! The scene the editor opens on: a cubic Bézier curve with its de
//! Casteljau construction, a cubic B-spline, a NURBS circle and a space curve.

use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::NurbsSurface;
use casteljau::{BSplineCurve, BezierCurve, KnotVector, NurbsCurve};

use crate::document::kinds::{BSplineObject, BezierObject, NurbsObject, SurfaceObject};
use crate::document::scene::{Scene, SceneObject};

/// The gallery scene (every curve valid by construction).
pub fn gallery() -> Scene {
    let cubic = BezierCurve::new(vec![
        DVec2::new(-6.0, 0.0),
        DVec2::new(-5.0, 3.0),
        DVec2::new(-2.0, 3.5),
        DVec2::new(-1.0, 0.5),
    ])
    .expect("finite points");
    let spline = BSplineCurve::new(
        KnotVector::clamped(7, 3, 0.0, 4.0).expect("valid knots"),
        vec![
            DVec2::new(0.5, 0.0),
            DVec2::new(1.0, 3.0),
            DVec2::new(2.5, 3.5),
            DVec2::new(3.5, 0.5),
            DVec2::new(5.0, 1.0),
            DVec2::new(5.5, 3.5),
            DVec2::new(7.0, 2.5),
        ],
    )
    .expect("matching counts");
    let circle = NurbsCurve::circle(DVec2::new(-3.5, -4.0), 2.0).expect("positive radius");
    let helix = BSplineCurve::clamped_uniform(
        (0..12)
            .map(|i| {
                let a = i as f64 * 0.8;
                DVec3::new(2.0 * a.cos() + 3.5, 2.0 * a.sin() - 4.0, 0.3 * i as f64)
            })
            .collect(),
        3,
    )
    .expect("enough points");
    Scene {
        objects: vec![
            SceneObject::from(BezierObject::new("cubic Bézier", cubic)),
            SceneObject::from(BSplineObject::new("cubic B-spline", spline)),
            SceneObject::from(NurbsObject::new("NURBS circle", circle)),
            SceneObject::from(BSplineObject::new("space curve", helix)),
        ]
        .into(),
    }
}

/// A scene of one cubic B-spline with `n ≥ 4` control points along a wave
/// across the default view (for measuring the editor's frame time).
pub fn benchmark(n: usize) -> Scene {
    let n = n.max(4);
    let points = (0..n)
        .map(|i| {
            let x = -6.0 + 12.0 * i as f64 / (n - 1) as f64;
            DVec2::new(x, 2.0 * (x * 1.7).sin() + 0.6 * (x * 13.0).cos())
        })
        .collect();
    let curve = BSplineCurve::clamped_uniform(points, 3).expect("n >= 4 finite points");
    Scene {
        objects: vec![SceneObject::BSpline(BSplineObject {
            name: format!("B-spline of {n} points"),
            curve,
        })]
        .into(),
    }
}

/// A scene of one bicubic NURBS surface of `n × n ≥ 4 × 4` control points
/// over a wave, with weights between 0.75 and 1.25 (for measuring the frame
/// time of a surface drag).
pub fn surface_benchmark(n: usize) -> Scene {
    let n = n.max(4);
    let k = KnotVector::clamped(n, 3, 0.0, 1.0).expect("n >= 4");
    let (mut points, mut weights) = (Vec::with_capacity(n * n), Vec::with_capacity(n * n));
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (
                -5.0 + 10.0 * i as f64 / (n - 1) as f64,
                -5.0 + 10.0 * j as f64 / (n - 1) as f64,
            );
            points.push(DVec3::new(x, y, (0.7 * x).sin() * (0.5 * y).cos()));
            weights.push(1.0 + 0.5 * ((i * 7 + j * 3) % 5) as f64 / 4.0 - 0.25);
        }
    }
    let s =
        NurbsSurface::new(k.clone(), k, points, weights).expect("finite points, positive weights");
    Scene {
        objects: vec![SurfaceObject::new(format!("NURBS surface of {n} × {n} points"), s).into()]
            .into(),
    }
}

/// A bicubic surface through 5 × 5 data points over a wave, beside the
/// bicubic patch (chordal parameters).
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn interpolating_patch() -> Result<SceneObject, crate::document::Refused> {
    let points = (0..25)
        .map(|n| {
            let (i, j) = ((n / 5) as f64, (n % 5) as f64);
            DVec3::new(
                1.0 + 1.1 * i,
                -7.0 + 1.1 * j,
                0.8 * (0.9 * i).sin() * (0.7 * j).cos(),
            )
        })
        .collect();
    Ok(crate::document::kinds::InterpolatingObject::new(
        "interpolating surface",
        (5, 5),
        points,
        (3, 3),
        crate::document::kinds::interpolating::GridParametrization::Chordal,
    )?
    .into())
}

/// A Gregory patch over a dome, its twins pulled apart: `P_ij0` (tied to
/// the boundaries `v = 0` and `v = 1`) lifted and `P_ij1` (tied to `u = 0`
/// and `u = 1`) lowered, so that the patch leans up along one pair of
/// sides and down along the other (chapter §6.26).
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn gregory_patch() -> Result<SceneObject, crate::document::Refused> {
    use crate::document::kinds::gregory::{INNER, twin_handle};
    let at =
        |i: usize, j: usize, z: f64| DVec3::new(6.0 + 1.2 * i as f64, -7.0 + 1.2 * j as f64, z);
    let mut points: Vec<DVec3> = (0..16).map(|n| at(n / 4, n % 4, 0.0)).collect();
    points.resize(20, DVec3::ZERO);
    for (k, (i, j)) in INNER.into_iter().enumerate() {
        points[twin_handle(k, 0)] = at(i, j, 2.0);
        points[twin_handle(k, 1)] = at(i, j, 0.2);
    }
    Ok(crate::document::GregoryObject::from_handles("Gregory patch", &points)?.into())
}

/// A hierarchical bicubic surface over a gentle wave of 6 × 6 points, with
/// one level of detail over the middle of its domain raised into a bump,
/// edited at that level (lecture §7.5).
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn hierarchical_patch() -> Result<SceneObject, crate::document::Refused> {
    let k = KnotVector::clamped(6, 3, 0.0, 1.0)?;
    let net = (0..36)
        .map(|n| {
            let (i, j) = ((n / 6) as f64, (n % 6) as f64);
            DVec3::new(-1.0 + 0.9 * i, 6.0 + 0.9 * j, 0.3 * (0.8 * i).sin())
        })
        .collect();
    let base = casteljau::surface::BSplineSurface::new(k.clone(), k, net)?;
    let whole = crate::document::HierarchicalObject::new("hierarchical surface", base)?;
    let r = casteljau::Interval::new(0.25, 0.75)?;
    let mut o = whole.with_level(r, r)?;
    // lift the level's points: a bump inside the region alone
    let all: Vec<usize> = (0..crate::document::ObjectKind::points3(&o).len()).collect();
    crate::document::ObjectKind::translate_points3(&mut o, &all, DVec3::new(0.0, 0.0, 0.6))?;
    Ok(o.into())
}

/// The Utah teapot: its 32 bicubic Bézier patches (the classic data that
/// ships with the core), each a surface object, standing on the plane
/// z = 0 beside the gallery.
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn teapot() -> casteljau::Result<Vec<SceneObject>> {
    let model = casteljau::surface::model::PatchModel::utah_teapot()?;
    let k = KnotVector::clamped(4, 3, 0.0, 1.0)?;
    model
        .patches()
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let points: Vec<DVec3> = p
                .net()
                .iter()
                .map(|q| *q + DVec3::new(0.0, 9.0, 0.0))
                .collect();
            let n = points.len();
            let s = NurbsSurface::new(k.clone(), k.clone(), points, vec![1.0; n])?;
            Ok(SurfaceObject::new(format!("teapot patch {}", i + 1), s).into())
        })
        .collect()
}

/// `s` moved by `offset` (its control points; the weights stay).
fn translated(s: NurbsSurface<DVec3>, offset: DVec3) -> casteljau::Result<NurbsSurface<DVec3>> {
    let h = s.homogeneous();
    let points = s.points().into_iter().map(|p| p + offset).collect();
    NurbsSurface::new(
        h.knots_u().clone(),
        h.knots_v().clone(),
        points,
        s.weights(),
    )
}

/// A bicubic B-spline patch of 4 × 4 points over a wave, beside the space
/// curve in the 3D view.
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn surface_patch() -> casteljau::Result<SceneObject> {
    let k = KnotVector::clamped(4, 3, 0.0, 1.0)?;
    let points = (0..16)
        .map(|n| {
            let (i, j) = ((n / 4) as f64, (n % 4) as f64);
            DVec3::new(-6.0 + 1.2 * i, -6.0 + 1.2 * j, 0.6 * ((i + j) * 1.3).sin())
        })
        .collect();
    let s = NurbsSurface::new(k.clone(), k, points, vec![1.0; 16])?;
    Ok(SurfaceObject::new("bicubic patch", s).into())
}

/// The exact sphere of radius 1.5, above the patch.
///
/// # Errors
/// As [`surface_patch`].
pub fn sphere() -> casteljau::Result<SceneObject> {
    let s = translated(NurbsSurface::sphere(1.5)?, DVec3::new(-4.0, 3.0, 1.5))?;
    Ok(SurfaceObject::new("sphere", s).into())
}

/// The exact torus.
///
/// # Errors
/// As [`surface_patch`].
pub fn torus() -> casteljau::Result<SceneObject> {
    let s = translated(NurbsSurface::torus(2.0, 0.6)?, DVec3::new(3.0, 4.0, 0.6))?;
    Ok(SurfaceObject::new("torus", s).into())
}

/// The exact cylinder.
///
/// # Errors
/// As [`surface_patch`].
pub fn cylinder() -> casteljau::Result<SceneObject> {
    let s = translated(
        NurbsSurface::cylinder(1.0, 3.0)?,
        DVec3::new(7.0, -1.0, 0.0),
    )?;
    Ok(SurfaceObject::new("cylinder", s).into())
}

/// A cubic triangular Bézier patch over a triangle of side 4, its inner
/// point raised and one edge bowed (lecture ch. 9).
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn triangular_patch() -> Result<SceneObject, crate::document::Refused> {
    use casteljau::triangle::index::indices;
    let (a, b, c) = (
        DVec2::new(-10.0, -7.0),
        DVec2::new(-6.0, -7.0),
        DVec2::new(-8.0, -3.5),
    );
    let net = indices(3)
        .map(|[i, j, k]| {
            let at = (a * i as f64 + b * j as f64 + c * k as f64) / 3.0;
            let z = match (i.min(j).min(k), k) {
                (1, _) => 2.4,
                (_, 0) => 0.8,
                _ => 0.0,
            };
            at.extend(z)
        })
        .collect();
    Ok(crate::document::TriangularObject::new(
        "triangular patch",
        casteljau::triangle::TriangularPatch::new(3, net)?,
    )
    .into())
}

/// Fifteen scattered points on a saddle with a bump, and their
/// Clough–Tocher surface (lecture §9.6).
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn scattered_data() -> Result<SceneObject, crate::document::Refused> {
    let points = (0..15)
        .map(|k| {
            // a sunflower's spiral: no three sites on a line, none twice
            let r = 2.6 * ((f64::from(k) + 0.5) / 15.0).sqrt();
            let a = f64::from(k) * 2.399_963;
            let p = DVec2::new(r * a.cos(), r * a.sin());
            let z = 0.25 * (p.x * p.x - p.y * p.y) + 1.2 * (-p.length_squared()).exp();
            (p + DVec2::new(12.0, 2.0)).extend(z)
        })
        .collect();
    Ok(crate::document::ScatteredObject::new("scattered data", points)?.into())
}

/// An icosahedron as the control mesh of a Loop surface, three levels,
/// with a sharp crease round its waist (lecture ch. 11), beside the
/// gallery.
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn subdivision_surface() -> Result<SceneObject, crate::document::Refused> {
    use crate::document::kinds::subdivision::Subdivision;
    let ico = casteljau::mesh::shapes::icosphere(0);
    let placed: Vec<DVec3> = ico
        .positions()
        .iter()
        .map(|p| DVec3::new(3.0 * p.x + 12.0, 3.0 * p.y + 8.0, 3.0 * p.z + 3.5))
        .collect();
    let mesh = casteljau::mesh::IndexedMesh::new(placed, ico.triangles().to_vec())?;
    let h = casteljau::mesh::HalfEdgeMesh::new(&mesh)?;
    let creases = casteljau::mesh::subdiv::Creases::waist(&h).edges;
    let o = crate::document::MeshObject::new("subdivision surface", mesh)?;
    Ok(o.with_subdivision(Subdivision {
        levels: 3,
        creases,
        ..Subdivision::default()
    })
    .into())
}

/// A disc-like triangle mesh lifted into a bump (a centre and 8 rings of
/// 24 vertices), beside the gallery, to parametrize (lecture ch. 10).
///
/// # Errors
/// None in practice (fixed data); the core's validation otherwise.
pub fn mesh_disc() -> Result<SceneObject, crate::document::Refused> {
    let d = casteljau::mesh::shapes::disc(8, 24)?;
    let lifted = d
        .positions()
        .iter()
        .map(|p| {
            let z = 1.2 * (-3.0 * (*p - DVec3::new(0.3, 0.1, 0.0)).length_squared()).exp();
            DVec3::new(2.5 * p.x - 12.0, 2.5 * p.y + 8.0, z)
        })
        .collect();
    let mesh = casteljau::mesh::IndexedMesh::new(lifted, d.triangles().to_vec())?;
    Ok(crate::document::MeshObject::new("bumpy disc", mesh)?.into())
}
