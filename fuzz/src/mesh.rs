//! Triangle meshes: building and validating the structures, repairs,
//! queries, parametrization and subdivision (lecture ch. 10-11).

use arbitrary::Arbitrary;
use casteljau::glam::{DVec2, DVec3};
use casteljau::mesh::param::{BorderMap, Solver, Weights, fit_surface, parametrize_with};
use casteljau::mesh::subdiv::analysis::{Spectrum, local_matrix, ring_matrix};
use casteljau::mesh::subdiv::limit::{limit_normals, limit_positions, project_to_limit};
use casteljau::mesh::subdiv::{Creases, LoopBeta, Options, Scheme, UvRule, subdivide};
use casteljau::mesh::{HalfEdgeMesh, IndexedMesh, SharedVertexMesh, VertexId};

use crate::{Count, Num, P2, P3, Small, finite, ok, points3};

#[derive(Debug, Arbitrary)]
pub struct Input {
    positions: Vec<P3>,
    triangles: Vec<[u8; 3]>,
    uvs: Option<Vec<P2>>,
    repair: u8,
    ops: Vec<Op>,
}

#[derive(Debug, Arbitrary)]
enum Op {
    Queries(u8, Small),
    Param(u8, u8, Vec<(u8, P2)>, Option<(Num, Count)>),
    Fit(Count, Num),
    Subdivide(bool, Num, Small, Vec<[u8; 2]>, Vec<u8>, bool),
    Limit(Vec<[u8; 2]>, bool),
    Local(bool, Num, Count, bool, Count),
    Ring(u8, bool),
    SetPosition(u8, P3),
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    let pos = points3(&input.positions);
    let tris: Vec<[u32; 3]> = input.triangles.iter().map(|t| t.map(u32::from)).collect();
    let Some(mut m) = ok(IndexedMesh::new(pos, tris)) else {
        return;
    };
    if let Some(uv) = &input.uvs {
        let uv: Vec<DVec2> = uv.iter().map(|p| p.get()).collect();
        if let Some(with) = ok(m.clone().with_uvs(uv)) {
            m = with;
        }
    }
    let report = m.validate();
    let _ = report.is_manifold();
    let _ = report.first_error().map(|e| format!("{e}"));
    m = match input.repair % 5 {
        0 => m,
        1 => m.without_degenerate_faces().0,
        2 => m.without_duplicate_faces().0,
        3 => m.with_split_vertices().0,
        _ => match ok(m.oriented()) {
            Some((o, _)) => o,
            None => return,
        },
    };
    let _ = ok(m.is_orientable());
    if let Some(s) = ok(SharedVertexMesh::new(&m)) {
        let back = s.to_indexed();
        assert_eq!(back.triangles().len(), m.triangles().len());
    }
    let Some(mut h) = ok(HalfEdgeMesh::new(&m)) else {
        return;
    };
    // Building from a mesh the structure accepted gives the same faces back.
    let again = h.to_indexed();
    assert_eq!(again.triangles().len(), m.triangles().len());
    for op in input.ops.iter().take(6) {
        if let Some(next) = mesh_op(&h, op) {
            h = next;
        }
    }
}

fn vertex(h: &HalfEdgeMesh, i: u8) -> Option<VertexId> {
    let n = h.vertex_count();
    (n > 0).then(|| VertexId((usize::from(i) % n) as u32))
}

fn mesh_op(h: &HalfEdgeMesh, op: &Op) -> Option<HalfEdgeMesh> {
    match op {
        Op::Queries(v, k) => {
            let t = h.topology();
            let _ = (t.genus, t.borders, t.components);
            let _ = h.euler_characteristic();
            let (count, labels) = h.components();
            assert!(labels.iter().all(|&c| (c as usize) < count.max(1)));
            let _ = h.border_loops();
            let a = h.area();
            assert!(a.is_nan() || a >= 0.0);
            let v = vertex(h, *v)?;
            let rings = h.k_ring(v, k.0);
            assert!(rings.len() <= k.0 + 1);
            let _ = h.k_ring_faces(v, k.0);
            let _ = h.fan(v);
            let _ = h.vertex_normal(v);
            assert!(h.valence(v) <= h.halfedge_count());
        }
        Op::Param(kind, w, fixed, iterative) => {
            let border = match kind % 4 {
                0 => BorderMap::Circle,
                1 => BorderMap::Projection,
                2 => {
                    BorderMap::Polygon(fixed.iter().map(|(i, _)| VertexId(u32::from(*i))).collect())
                }
                _ => BorderMap::Fixed(
                    fixed
                        .iter()
                        .map(|(i, p)| (VertexId(u32::from(*i)), p.get()))
                        .collect(),
                ),
            };
            let weights = match w % 6 {
                0 => Weights::Uniform,
                1 => Weights::Centripetal,
                2 => Weights::Chordal,
                3 => Weights::Harmonic,
                4 => Weights::ShapePreserving,
                _ => Weights::MeanValue,
            };
            let solver = match iterative {
                Some((tol, it)) => Solver::Iterative {
                    tol: tol.0,
                    max_iterations: it.0.min(1 << 20),
                },
                None => Solver::Direct,
            };
            if let Some(p) = ok(parametrize_with(h, &border, weights, solver)) {
                assert_eq!(p.uv.len(), h.vertex_count());
                finite("parametrization", &p.uv);
            }
        }
        Op::Fit(degree, tol) => {
            let p = ok(parametrize_with(
                h,
                &BorderMap::Circle,
                Weights::ShapePreserving,
                Solver::Direct,
            ))?;
            if let Some(f) = ok(fit_surface(h, &p, degree.0, tol.0)) {
                assert!(f.max_error.is_finite());
            }
        }
        Op::Subdivide(butterfly, tension, levels, edges, corners, smooth) => {
            let scheme = if *butterfly {
                Scheme::Butterfly { tension: tension.0 }
            } else {
                Scheme::Loop(LoopBeta::Warren)
            };
            let creases = Creases {
                edges: edges.iter().map(|e| e.map(u32::from)).collect(),
                corners: corners.iter().map(|&c| u32::from(c)).collect(),
            };
            // chained steps would grow without bound: at most 2^18 faces
            // out of one input keeps every run well inside its time budget
            let levels = levels.0.min(3);
            if h.face_count() << (2 * levels) > 1 << 18 {
                return None;
            }
            let o = Options {
                scheme,
                levels,
                creases,
                uvs: if *smooth {
                    UvRule::Smooth
                } else {
                    UvRule::Linear
                },
            };
            let r = ok(subdivide(h, None, &o))?;
            finite("subdivided positions", r.mesh.positions());
            return Some(r.mesh);
        }
        Op::Limit(edges, project) => {
            let creases = Creases {
                edges: edges.iter().map(|e| e.map(u32::from)).collect(),
                corners: vec![],
            };
            let sharp = ok(creases.resolve(h))?;
            if let Some(p) = ok(limit_positions(h, &sharp, LoopBeta::Warren)) {
                finite("limit positions", &p);
            }
            if let Some(n) = ok(limit_normals(h, &sharp, LoopBeta::Warren)) {
                finite("limit normals", &n);
            }
            if *project {
                if let Some(m) = ok(project_to_limit(h, &sharp, LoopBeta::Warren)) {
                    finite("projected positions", m.positions());
                }
            }
        }
        Op::Local(butterfly, tension, valence, border, rings) => {
            let scheme = if *butterfly {
                Scheme::Butterfly { tension: tension.0 }
            } else {
                Scheme::Loop(LoopBeta::Loop)
            };
            if let Some(l) = ok(local_matrix(
                scheme,
                valence.0.min(64),
                *border,
                rings.0.min(3),
            )) {
                if let Some(s) = ok(Spectrum::of(&l.matrix)) {
                    let _ = s.is_c1();
                }
            }
        }
        Op::Ring(v, butterfly) => {
            let v = vertex(h, *v)?;
            let sharp = ok(Creases::default().resolve(h))?;
            let scheme = if *butterfly {
                Scheme::BUTTERFLY
            } else {
                Scheme::Loop(LoopBeta::Warren)
            };
            ok(ring_matrix(h, &sharp, v, scheme));
        }
        Op::SetPosition(v, p) => {
            let mut e = h.clone();
            let v = vertex(h, *v)?;
            if ok(e.set_position(v, p.get())).is_some() {
                return Some(e);
            }
        }
    }
    let _ = DVec3::ZERO;
    None
}
