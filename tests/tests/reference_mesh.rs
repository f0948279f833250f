//! casteljau's triangle meshes and parametrizations against libigl (data:
//! tests/data/mesh_reference.json, made by tests/data/gen_mesh_reference.py):
//! boundary loops, Euler characteristics and neighbour lists exactly, and
//! on a bumpy disc with its border on libigl's circle, the harmonic
//! (cotangent) parametrization of `igl.harmonic` and the Tutte (uniform)
//! one at 1e-9 relative.

use casteljau::glam::{DVec2, DVec3};
use casteljau::mesh::param::{BorderMap, Solver, Weights, parametrize_with};
use casteljau::mesh::{HalfEdgeMesh, IndexedMesh, VertexId};
use serde::Deserialize;

#[derive(Deserialize)]
struct Mesh {
    name: String,
    vertices: Vec<[f64; 3]>,
    faces: Vec<[u32; 3]>,
    euler: i64,
    boundary_loops: Vec<Vec<u32>>,
    neighbours: Vec<Vec<u32>>,
}

#[derive(Deserialize)]
struct Param {
    border: Vec<u32>,
    border_uv: Vec<[f64; 2]>,
    harmonic: Vec<[f64; 2]>,
    tutte: Vec<[f64; 2]>,
}

#[derive(Deserialize)]
struct Reference {
    meshes: Vec<Mesh>,
    parametrization: Param,
}

fn reference() -> Reference {
    serde_json::from_str(include_str!("../data/mesh_reference.json")).unwrap()
}

fn build(m: &Mesh) -> HalfEdgeMesh {
    let v = m.vertices.iter().map(|p| DVec3::from_array(*p)).collect();
    HalfEdgeMesh::new(&IndexedMesh::new(v, m.faces.clone()).unwrap()).unwrap()
}

/// Whether `a` is `b` turned round (same cycle, any start, either way).
fn same_cycle(a: &[u32], b: &[u32]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let n = a.len();
    let Some(s) = b.iter().position(|x| *x == a[0]) else {
        return false;
    };
    let forward = (0..n).all(|k| a[k] == b[(s + k) % n]);
    let backward = (0..n).all(|k| a[k] == b[(s + n - k) % n]);
    forward || backward
}

#[test]
fn topology_and_neighbours_agree_with_libigl() {
    for m in reference().meshes {
        let h = build(&m);
        assert_eq!(h.euler_characteristic(), m.euler, "{}", m.name);
        let loops: Vec<Vec<u32>> = h
            .border_loops()
            .iter()
            .map(|l| l.iter().map(|v| v.0).collect())
            .collect();
        assert_eq!(loops.len(), m.boundary_loops.len(), "{}", m.name);
        for theirs in &m.boundary_loops {
            assert!(
                loops.iter().any(|ours| same_cycle(ours, theirs)),
                "{}: loop {theirs:?}",
                m.name
            );
        }
        for (v, want) in m.neighbours.iter().enumerate() {
            let mut got: Vec<u32> = h.neighbours(VertexId(v as u32)).map(|w| w.0).collect();
            got.sort_unstable();
            assert_eq!(&got, want, "{}: vertex {v}", m.name);
        }
    }
}

fn relative_error(got: &[DVec2], want: &[[f64; 2]]) -> f64 {
    got.iter()
        .zip(want)
        .map(|(g, w)| {
            (*g - DVec2::from_array(*w)).length() / DVec2::from_array(*w).length().max(1.0)
        })
        .fold(0.0, f64::max)
}

#[test]
fn harmonic_and_tutte_parametrizations_agree_with_libigl() {
    let r = reference();
    let disc = r.meshes.iter().find(|m| m.name == "bumpy disc").unwrap();
    let h = build(disc);
    let p = &r.parametrization;
    // libigl's border loop is ours, and its circle map is by chord length
    let ours: Vec<u32> = h.border_loops()[0].iter().map(|v| v.0).collect();
    assert!(same_cycle(&ours, &p.border));
    let fixed = BorderMap::Fixed(
        p.border
            .iter()
            .zip(&p.border_uv)
            .map(|(v, uv)| (VertexId(*v), DVec2::from_array(*uv)))
            .collect(),
    );
    let solvers = [
        Solver::default(),
        Solver::Iterative {
            tol: 1e-14,
            max_iterations: 10_000,
        },
    ];
    for solver in solvers {
        for (w, want) in [
            (Weights::Harmonic, &p.harmonic),
            (Weights::Uniform, &p.tutte),
        ] {
            let ours = parametrize_with(&h, &fixed, w, solver).unwrap();
            let e = relative_error(&ours.uv, want);
            assert!(e < 1e-9, "{w:?} by {solver:?}: {e:e}");
            assert!(ours.flipped.is_empty());
        }
    }
    // our own circle map puts the border where libigl's does, in the unit
    // square: (1 + x)/2
    // (both start at their loop's first vertex: the angles between
    // consecutive border vertices are compared)
    let circle =
        parametrize_with(&h, &BorderMap::Circle, Weights::Uniform, Solver::default()).unwrap();
    let angle = |a: DVec2, b: DVec2| a.angle_to(b).abs();
    for k in 0..circle.border.len() {
        let (a, b) = (
            circle.border[k].0,
            circle.border[(k + 1) % circle.border.len()].0,
        );
        let ia = p.border.iter().position(|v| *v == a).unwrap();
        let ib = p.border.iter().position(|v| *v == b).unwrap();
        let ours = angle(
            circle.uv[a as usize] * 2.0 - DVec2::ONE,
            circle.uv[b as usize] * 2.0 - DVec2::ONE,
        );
        let theirs = angle(
            DVec2::from_array(p.border_uv[ia]),
            DVec2::from_array(p.border_uv[ib]),
        );
        assert!((ours - theirs).abs() < 1e-12, "border step {k}");
    }
}
