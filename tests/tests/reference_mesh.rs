//! casteljau's triangle meshes and parametrizations against libigl (data:
//! tests/data/mesh_reference.json, made by tests/data/gen_mesh_reference.py):
//! boundary loops, Euler characteristics and neighbour lists exactly, and
//! on a bumpy disc with its border on libigl's circle, the harmonic
//! (cotangent) parametrization of `igl.harmonic` and the Tutte (uniform)
//! one at 1e-9 relative; two levels of Loop subdivision (`igl.loop`,
//! Warren's β, boundary ¾, ⅛) of an open and a closed mesh at 1e-12
//! relative, with the same faces up to the numbering of the new vertices
//! (both keep the old vertices first; libigl numbers its edges otherwise,
//! so the new vertices are matched by position). The modified butterfly
//! against pymeshlab's (tests/data/subdiv_reference.json, made by
//! tests/data/gen_subdiv_reference.py) where both use the same rule.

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
struct Subdivided {
    name: String,
    vertices: Vec<[f64; 3]>,
    faces: Vec<[u32; 3]>,
    levels: usize,
    result_vertices: Vec<[f64; 3]>,
    result_faces: Vec<[u32; 3]>,
}

#[derive(Deserialize)]
struct Reference {
    meshes: Vec<Mesh>,
    parametrization: Param,
    #[serde(rename = "loop")]
    loop_: Vec<Subdivided>,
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

/// Checks that `ours` is the reference's subdivided mesh: the old vertices
/// in place, the new ones matched by position, the same faces.
fn same_mesh(
    name: &str,
    n0: usize,
    ours: &HalfEdgeMesh,
    vertices: &[[f64; 3]],
    faces: &[[u32; 3]],
) {
    let theirs: Vec<DVec3> = vertices.iter().map(|p| DVec3::from_array(*p)).collect();
    assert_eq!(ours.vertex_count(), theirs.len(), "{name}");
    assert_eq!(ours.face_count(), faces.len(), "{name}");
    // the old vertices keep their numbers in both: compare them in place;
    // the others by position
    let scale = theirs.iter().map(|p| p.length()).fold(1.0, f64::max);
    for k in 0..n0 {
        let d = (ours.positions()[k] - theirs[k]).length();
        assert!(d <= 1e-12 * scale, "{name}: vertex {k} off by {d:e}");
    }
    // our vertex of each of theirs: both sorted by their coordinates
    // rounded to 1e-9 (far below the vertices' spacing, far above the
    // rounding errors), then paired in order
    let order = |pts: &[DVec3]| {
        let mut o: Vec<usize> = (0..pts.len()).collect();
        o.sort_by_key(|k| pts[*k].to_array().map(|c| (c * 1e9).round() as i64));
        o
    };
    let (oo, ot) = (order(ours.positions()), order(&theirs));
    let mut map = vec![0u32; theirs.len()];
    for (a, b) in oo.iter().zip(&ot) {
        let d = (ours.positions()[*a] - theirs[*b]).length();
        assert!(d <= 1e-12 * scale, "{name}: a new vertex off by {d:e}");
        map[*b] = *a as u32;
    }
    // the same faces: each as its vertex set, in our numbering
    let key = |t: [u32; 3]| {
        let mut t = t;
        t.sort_unstable();
        t
    };
    let mut mine: Vec<[u32; 3]> = (0..ours.face_count() as u32)
        .map(|f| key(ours.face_vertices(casteljau::mesh::FaceId(f)).map(|v| v.0)))
        .collect();
    let mut other: Vec<[u32; 3]> = faces
        .iter()
        .map(|t| key(t.map(|v| map[v as usize])))
        .collect();
    mine.sort_unstable();
    other.sort_unstable();
    assert_eq!(mine, other, "{name}");
}

fn input(vertices: &[[f64; 3]], faces: &[[u32; 3]]) -> HalfEdgeMesh {
    let v = vertices.iter().map(|p| DVec3::from_array(*p)).collect();
    HalfEdgeMesh::new(&IndexedMesh::new(v, faces.to_vec()).unwrap()).unwrap()
}

#[test]
fn loop_subdivision_agrees_with_libigl() {
    use casteljau::mesh::subdiv::{LoopBeta, loop_subdivide};
    for case in reference().loop_ {
        let h = input(&case.vertices, &case.faces);
        let ours = loop_subdivide(&h, case.levels, LoopBeta::Warren).unwrap();
        same_mesh(
            &case.name,
            case.vertices.len(),
            &ours,
            &case.result_vertices,
            &case.result_faces,
        );
    }
}

#[derive(Deserialize)]
struct ButterflyReference {
    butterfly: Vec<Subdivided>,
}

/// pymeshlab's butterfly is the eight-point rule everywhere (VCG's
/// `MidPointButterfly`): on a regular torus it is Zorin's modified
/// butterfly, for one level and two; on the icosphere and the disc the two
/// agree on every edge whose ends are inner vertices of valence 6 whose
/// stencil stays off the border, and on border edges (the four-point
/// rule); at an end of valence 5 ours takes Zorin's ring rule and differs.
#[test]
fn the_butterfly_agrees_with_pymeshlab_where_both_use_the_eight_point_rule() {
    use casteljau::mesh::HalfedgeId;
    use casteljau::mesh::subdiv::{Scheme, Sharpness, butterfly_subdivide};
    let r: ButterflyReference =
        serde_json::from_str(include_str!("../data/subdiv_reference.json")).unwrap();
    let (mut same, mut border, mut differ) = (0, 0, 0);
    for case in r.butterfly {
        let h = input(&case.vertices, &case.faces);
        let ours = butterfly_subdivide(&h, case.levels).unwrap();
        let n0 = case.vertices.len();
        if case.name == "torus" {
            same_mesh(
                &case.name,
                n0,
                &ours,
                &case.result_vertices,
                &case.result_faces,
            );
            continue;
        }
        // their new vertex of each edge: the old vertices that share a face
        // with a new one are its edge's ends
        let theirs: Vec<DVec3> = case
            .result_vertices
            .iter()
            .map(|p| DVec3::from_array(*p))
            .collect();
        let mut ends_of = std::collections::HashMap::<u32, Vec<u32>>::new();
        for t in &case.result_faces {
            for &m in t.iter().filter(|m| **m as usize >= n0) {
                let old = t.iter().filter(|v| (**v as usize) < n0);
                ends_of.entry(m).or_default().extend(old);
            }
        }
        let mut of_edge = std::collections::HashMap::new();
        for (m, mut v) in ends_of {
            v.sort_unstable();
            v.dedup();
            assert_eq!(v.len(), 2, "{}: new vertex {m}", case.name);
            of_edge.insert([v[0], v[1]], m);
        }
        let regular = |v: casteljau::mesh::VertexId| !h.is_border_vertex(v) && h.valence(v) == 6;
        let mut stencil = Vec::new();
        for e in (0..h.halfedge_count() as u32).map(HalfedgeId) {
            if e > h.twin(e) {
                continue;
            }
            let (a, b) = (h.from(e), h.to(e));
            let mut ends = [a.0, b.0];
            ends.sort_unstable();
            let p = theirs[of_edge[&ends] as usize];
            Scheme::BUTTERFLY
                .odd_stencil(&h, &Sharpness::none(), e, &mut stencil)
                .unwrap();
            let q: DVec3 = stencil
                .iter()
                .map(|(v, w)| h.positions()[v.0 as usize] * *w)
                .sum();
            let on_border = h.is_border_halfedge(e) || h.is_border_halfedge(h.twin(e));
            let wings_inside = [
                h.next(e),
                h.next(h.next(e)),
                h.next(h.twin(e)),
                h.next(h.next(h.twin(e))),
            ]
            .iter()
            .all(|g| !h.is_border_halfedge(h.twin(*g)));
            let d = (p - q).length();
            if on_border {
                assert!(
                    d < 1e-12,
                    "{}: border edge {ends:?} off by {d:e}",
                    case.name
                );
                border += 1;
            } else if regular(a) && regular(b) && wings_inside {
                assert!(d < 1e-12, "{}: edge {ends:?} off by {d:e}", case.name);
                same += 1;
            } else if !h.is_border_vertex(a) && !h.is_border_vertex(b) {
                // Zorin's ring rule at an irregular end, not the eight points
                assert!(d > 1e-4, "{}: edge {ends:?}", case.name);
                differ += 1;
            }
        }
    }
    assert!(
        same > 100 && border == 12 && differ > 100,
        "{same} {border} {differ}"
    );
}
