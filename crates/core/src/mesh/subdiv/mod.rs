//! Subdivision of triangle meshes (lecture ch. 11): the 1-to-4 split with
//! its even (old) and odd (new, one per edge) vertices, and Loop's
//! approximating scheme (lecture §11.1) with its stencils as data.
//!
//! The masks are not in the text (its figures are lost); they are Loop's
//! (C. Loop, *Smooth subdivision surfaces based on triangles*, 1987) with
//! the boundary rules of Hoppe et al. (*Piecewise smooth surface
//! reconstruction*, 1994):
//!
//! - even, inside, valence `n`: `(1 − nβ) v + β Σ v_i`, with Loop's
//!   `β = (1/n)(5/8 − (3/8 + ¼ cos(2π/n))²)` or Warren's `β = 3/(8n)`
//!   (`3/16` for `n = 3`); both give the text's `1/16` at `n = 6`;
//! - even, on the border: `¾ v + ⅛ (v_prev + v_next)`, its two border
//!   neighbours;
//! - odd, inside: `⅜ (a + b) + ⅛ (c + d)`, `a b` the edge, `c d` the
//!   opposite corners; on the border: `½ (a + b)`.
//!
//! After a step the vertices are numbered: the old ones first, as they
//! were, then one per edge in the order of the edges' first half-edges.

use alloc::vec::Vec;
use glam::DVec3;

use super::{FaceId, HalfEdgeMesh, HalfedgeId, IndexedMesh, VertexId};
use crate::error::{Error, Result};

/// The most faces a subdivision makes before it is refused (about 1.6
/// GiB of connectivity and positions).
pub const MAX_FACES: usize = 1 << 26;

/// The weight of the ring in Loop's even rule for inner vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LoopBeta {
    /// Loop's `β = (1/n)(5/8 − (3/8 + ¼ cos(2π/n))²)`.
    Loop,
    /// Warren's `β = 3/(8n)`, `3/16` for valence 3 (libigl's choice).
    #[default]
    Warren,
}

impl LoopBeta {
    /// `β` for valence `n ≥ 3`.
    pub fn beta(self, n: usize) -> f64 {
        let n = n as f64;
        match self {
            LoopBeta::Loop => {
                let c = 3.0 / 8.0 + 0.25 * crate::math::sin_cos(core::f64::consts::TAU / n).1;
                (5.0 / 8.0 - c * c) / n
            }
            LoopBeta::Warren if n == 3.0 => 3.0 / 16.0,
            LoopBeta::Warren => 3.0 / (8.0 * n),
        }
    }
}

/// The edges of `h`, each once: its first half-edge, and the index of
/// every half-edge's edge.
fn edges(h: &HalfEdgeMesh) -> (Vec<HalfedgeId>, Vec<u32>) {
    let mut first = Vec::with_capacity(h.edge_count());
    let mut of = alloc::vec![u32::MAX; h.halfedge_count()];
    for e in 0..h.halfedge_count() as u32 {
        let e = HalfedgeId(e);
        let t = h.twin(e);
        if e < t {
            of[e.0 as usize] = first.len() as u32;
            of[t.0 as usize] = first.len() as u32;
            first.push(e);
        }
    }
    (first, of)
}

/// The triangles of the 1-to-4 split of `h` (lecture Fig. 11.1): for each
/// face `(a, b, c)` with edge vertices `ab`, `bc`, `ca`, the faces `(a,
/// ab, ca)`, `(b, bc, ab)`, `(c, ca, bc)` and `(ab, bc, ca)`; edge vertex
/// `k` is numbered `V + k`.
fn split_faces(h: &HalfEdgeMesh, edge_of: &[u32]) -> Vec<[u32; 3]> {
    let nv = h.vertex_count() as u32;
    let mut t = Vec::with_capacity(4 * h.face_count());
    for f in 0..h.face_count() as u32 {
        let [a, b, c] = h.face_vertices(FaceId(f)).map(|v| v.0);
        // half-edge 3f + k runs from corner k to corner k + 1
        let [ab, bc, ca] = [0, 1, 2].map(|k| nv + edge_of[(3 * f + k) as usize]);
        t.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
    }
    t
}

/// Refuses a step that would make more than [`MAX_FACES`] faces.
fn check_size(faces: usize, levels: usize) -> Result<()> {
    let mut f = faces;
    for _ in 0..levels {
        f = f.saturating_mul(4);
        if f > MAX_FACES {
            return Err(Error::TooLarge {
                what: "subdivided mesh faces",
                requested: f,
            });
        }
    }
    Ok(())
}

/// The 1-to-4 split of `h` without moving anything: the old vertices, and
/// the midpoint of every edge (the even and odd vertices of lecture ch.
/// 11 before any rule).
///
/// # Errors
/// [`Error::TooLarge`] beyond [`MAX_FACES`].
pub fn split4(h: &HalfEdgeMesh) -> Result<HalfEdgeMesh> {
    check_size(h.face_count(), 1)?;
    let (first, of) = edges(h);
    let mut p = h.positions().to_vec();
    let pos = h.positions();
    p.extend(
        first
            .iter()
            .map(|e| (pos[h.from(*e).0 as usize] + pos[h.to(*e).0 as usize]) * 0.5),
    );
    HalfEdgeMesh::new(&IndexedMesh::new(p, split_faces(h, &of))?)
}

/// Loop's stencil of even vertex `v` (see the module docs): the vertices
/// and their weights, `v` first, into `out` (cleared first).
pub fn loop_even_stencil(
    h: &HalfEdgeMesh,
    v: VertexId,
    beta: LoopBeta,
    out: &mut Vec<(VertexId, f64)>,
) {
    out.clear();
    if h.is_border_vertex(v) {
        // the border neighbours: the ends of the border half-edges at v
        let next = h.to(h.halfedge(v));
        let prev = h
            .outgoing(v)
            .find(|e| h.is_border_halfedge(h.twin(*e)))
            .map_or(next, |e| h.to(e));
        out.extend([(v, 0.75), (prev, 0.125), (next, 0.125)]);
        return;
    }
    let n = h.valence(v);
    let b = beta.beta(n);
    out.push((v, 1.0 - n as f64 * b));
    out.extend(h.neighbours(v).map(|w| (w, b)));
}

/// Loop's stencil of the odd vertex of the edge of half-edge `e` (see the
/// module docs), into `out` (cleared first).
pub fn loop_odd_stencil(h: &HalfEdgeMesh, e: HalfedgeId, out: &mut Vec<(VertexId, f64)>) {
    out.clear();
    let t = h.twin(e);
    let (a, b) = (h.from(e), h.to(e));
    if h.is_border_halfedge(e) || h.is_border_halfedge(t) {
        out.extend([(a, 0.5), (b, 0.5)]);
        return;
    }
    let c = h.to(h.next(e));
    let d = h.to(h.next(t));
    out.extend([(a, 0.375), (b, 0.375), (c, 0.125), (d, 0.125)]);
}

/// `levels` steps of Loop subdivision (lecture §11.1) with `beta`: the
/// new positions by the stencils of [`loop_even_stencil`] and
/// [`loop_odd_stencil`], the faces by the 1-to-4 split. `O(F)` per level.
///
/// ```
/// use casteljau::mesh::subdiv::{LoopBeta, loop_subdivide};
/// use casteljau::mesh::{HalfEdgeMesh, shapes};
/// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
/// let fine = loop_subdivide(&ico, 2, LoopBeta::Warren)?;
/// assert_eq!(fine.face_count(), 20 * 16);
/// assert_eq!(fine.topology().euler, 2);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooLarge`] when the result would have more than
/// [`MAX_FACES`] faces (refused before anything is allocated).
pub fn loop_subdivide(h: &HalfEdgeMesh, levels: usize, beta: LoopBeta) -> Result<HalfEdgeMesh> {
    check_size(h.face_count(), levels)?;
    let mut cur = h.clone();
    let mut s = Vec::with_capacity(16);
    for _ in 0..levels {
        let (first, of) = edges(&cur);
        let pos = cur.positions();
        let apply = |s: &[(VertexId, f64)]| -> DVec3 {
            s.iter().map(|(v, w)| pos[v.0 as usize] * *w).sum()
        };
        let mut p = Vec::with_capacity(cur.vertex_count() + first.len());
        for v in 0..cur.vertex_count() as u32 {
            loop_even_stencil(&cur, VertexId(v), beta, &mut s);
            p.push(apply(&s));
        }
        for e in &first {
            loop_odd_stencil(&cur, *e, &mut s);
            p.push(apply(&s));
        }
        cur = HalfEdgeMesh::new(&IndexedMesh::new(p, split_faces(&cur, &of))?)?;
    }
    Ok(cur)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;

    #[test]
    fn the_regular_masks_are_the_lectures() {
        // lecture §11.3.2: 10/16 for the vertex, 1/16 for each neighbour
        assert!((LoopBeta::Loop.beta(6) - 1.0 / 16.0).abs() < 1e-15);
        assert_eq!(LoopBeta::Warren.beta(6), 1.0 / 16.0);
        assert_eq!(LoopBeta::Warren.beta(3), 3.0 / 16.0);
        let h = HalfEdgeMesh::new(&shapes::torus(8, 8, 2.0, 0.7)).unwrap();
        let mut s = Vec::new();
        loop_even_stencil(&h, VertexId(9), LoopBeta::Loop, &mut s);
        assert_eq!(s.len(), 7);
        assert!((s[0].1 - 10.0 / 16.0).abs() < 1e-15);
        assert!((s.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-15);
        loop_odd_stencil(&h, HalfedgeId(0), &mut s);
        assert_eq!(
            s.iter().map(|x| x.1).collect::<Vec<_>>(),
            [0.375, 0.375, 0.125, 0.125]
        );
    }

    #[test]
    fn a_step_keeps_the_topology_and_a_plane_stays_flat() {
        for m in [
            shapes::icosphere(1),
            shapes::torus(6, 5, 2.0, 0.6),
            shapes::disc(3, 7),
        ] {
            let h = HalfEdgeMesh::new(&m).unwrap();
            let t0 = h.topology();
            let f = loop_subdivide(&h, 2, LoopBeta::Loop).unwrap();
            let t = f.topology();
            assert_eq!(
                (t.euler, t.genus, t.borders),
                (t0.euler, t0.genus, t0.borders)
            );
            assert_eq!(t.faces, 16 * t0.faces);
            assert_eq!(
                t.vertices,
                t0.vertices + t0.edges + (t0.edges * 2 + 3 * t0.faces)
            );
        }
        // a flat disc stays in its plane; its border on the polygon's hull
        let f = loop_subdivide(
            &HalfEdgeMesh::new(&shapes::disc(3, 7)).unwrap(),
            1,
            LoopBeta::Warren,
        )
        .unwrap();
        assert!(
            f.positions()
                .iter()
                .all(|p| p.z == 0.0 && p.length() <= 1.0 + 1e-12)
        );
        // split4 alone puts the odd vertices at the midpoints
        let tet = HalfEdgeMesh::new(&shapes::tetrahedron()).unwrap();
        let s = split4(&tet).unwrap();
        assert_eq!((s.vertex_count(), s.face_count()), (10, 16));
        assert_eq!(&s.positions()[..4], tet.positions());
    }

    #[test]
    fn too_many_levels_are_refused_before_allocating() {
        let h = HalfEdgeMesh::new(&shapes::icosphere(2)).unwrap();
        assert!(matches!(
            loop_subdivide(&h, 40, LoopBeta::Loop),
            Err(Error::TooLarge { .. })
        ));
        assert_eq!(loop_subdivide(&h, 0, LoopBeta::Loop).unwrap(), h);
    }
}
