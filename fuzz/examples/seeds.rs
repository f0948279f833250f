//! Writes the seed corpus of the file-reading targets (run once, from the
//! fuzz folder: `cargo run --example seeds`): valid JSON of every type for
//! `serde_read`, OBJ and GLB files for `mesh_files`, the teapot for
//! `teapot`, and the editor's gallery for `scene`. The structured targets
//! keep the inputs the fuzzer minimized instead.

use std::fs;
use std::path::Path;

use casteljau::glam::{DVec2, DVec3};
use casteljau::mesh::io::{write_glb, write_obj};
use casteljau::mesh::shapes;
use casteljau::surface::model::UTAH_TEAPOT;
use casteljau::{BSplineCurve, BezierCurve, KnotVector, NurbsCurve, RationalBezierCurve};

fn put(target: &str, name: &str, bytes: &[u8]) {
    let dir = Path::new("corpus").join(target);
    fs::create_dir_all(&dir).expect("a corpus folder");
    fs::write(dir.join(name), bytes).expect("a seed file");
}

fn json<T: serde::Serialize>(tag: u8, name: &str, v: &T) {
    let mut bytes = vec![tag];
    bytes.extend(serde_json::to_string(v).expect("serializable").into_bytes());
    put("serde_read", name, &bytes);
}

fn main() -> casteljau::Result<()> {
    let p2 = vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(4.0, 0.0),
    ];
    json(0, "bezier2", &BezierCurve::new(p2.clone())?);
    json(
        1,
        "bezier3",
        &BezierCurve::new(vec![DVec3::ZERO, DVec3::ONE, DVec3::X])?,
    );
    json(2, "bezier1", &BezierCurve::new(vec![0.0, 1.0, 0.5])?);
    json(3, "bspline", &BSplineCurve::clamped_uniform(p2.clone(), 2)?);
    json(4, "knots", &KnotVector::clamped(5, 2, 0.0, 1.0)?);
    json(
        5,
        "rational",
        &RationalBezierCurve::new(p2.clone(), vec![1.0, 0.5, 2.0, 1.0])?,
    );
    json(6, "nurbs", &NurbsCurve::circle(DVec2::ZERO, 1.0)?);
    json(
        8,
        "rational_spline",
        &casteljau::curve::conic::circle(DVec2::ZERO, 2.0, 3)?,
    );
    json(
        9,
        "matrix",
        &casteljau::Matrix::from_rows(2, 2, vec![1.0, 2.0, 3.0, 4.0])?,
    );
    json(
        10,
        "conic",
        &casteljau::curve::conic::ImplicitConic::new(1.0, 0.0, 1.0, 0.0, 0.0, -1.0)?,
    );
    json(11, "interval", &casteljau::Interval::new(-1.0, 2.0)?);
    json(
        14,
        "lagrange_basis",
        &casteljau::LagrangeBasis::new(vec![0.0, 0.5, 1.0])?,
    );
    json(
        15,
        "basis_element",
        &casteljau::curve::bspline::BasisElement::new(&[0.0, 1.0, 3.0])?,
    );
    let patch = casteljau::surface::BezierPatch::new(vec![
        vec![DVec3::ZERO, DVec3::X, DVec3::new(2.0, 0.0, 1.0)],
        vec![
            DVec3::Y,
            DVec3::new(1.0, 1.0, 2.0),
            DVec3::new(2.0, 1.0, 0.0),
        ],
    ])?;
    json(17, "patch", &patch);
    json(
        20,
        "ray",
        &casteljau::raytrace::Ray::new(DVec3::ZERO, DVec3::Z)?,
    );
    json(
        21,
        "camera",
        &casteljau::raytrace::Camera::new(
            DVec3::new(0.0, 0.0, 5.0),
            DVec3::ZERO,
            DVec3::Y,
            45.0,
            64,
            48,
        )?,
    );
    json(
        24,
        "render_options",
        &casteljau::raytrace::RenderOptions::default(),
    );

    let ico = shapes::icosphere(1);
    let mut obj = vec![0u8];
    obj.extend(write_obj(&ico).into_bytes());
    put("mesh_files", "icosphere.obj", &obj);
    let mut glb = vec![1u8];
    glb.extend(write_glb(&shapes::disc(2, 6).unwrap())?);
    put("mesh_files", "disc.glb", &glb);
    let mut tet = vec![2u8];
    tet.extend(write_obj(&shapes::tetrahedron()).into_bytes());
    put("mesh_files", "tetrahedron.obj", &tet);

    put("teapot", "utah_teapot.txt", UTAH_TEAPOT.as_bytes());
    let one: String = {
        let mut s = String::from("1\n");
        s.push_str(
            &(1..=16)
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(","),
        );
        s.push_str("\n16\n");
        for i in 0..16 {
            s.push_str(&format!("{},{},{}\n", i % 4, i / 4, (i * 7) % 3));
        }
        s
    };
    put("teapot", "one_patch.txt", one.as_bytes());

    put(
        "scene",
        "gallery.json",
        casteljau_editor::document::gallery::gallery()
            .to_json()
            .as_bytes(),
    );
    put(
        "scene",
        "version1.json",
        &fs::read("../crates/editor/tests/data/scene_v1.json").expect("the v1 scene"),
    );
    Ok(())
}
