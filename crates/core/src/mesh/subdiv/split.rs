//! The 1-to-4 split (lecture Fig. 11.1) as connectivity: the half-edge
//! mesh of the refined faces built straight from the coarse one, without
//! matching half-edges again, `O(F)` with no search.
//!
//! Numbering: the old vertices keep their indices; the new (odd) vertex of
//! edge `k` is `V + k`, the edges numbered in the order of their first
//! half-edges. Face `f` with corners `(a, b, c)` (half-edge `3f + k` from
//! corner `k`) and edge vertices `m_k` on half-edge `3f + k` becomes faces
//! `4f + i`, `i < 3`, `(corner_i, m_i, m_{i−1})`, and `4f + 3`, `(m_0,
//! m_1, m_2)`. Each coarse half-edge `g` becomes two, [`first_half`] from
//! its start to its middle and [`second_half`] from there on.

use alloc::vec::Vec;
use glam::DVec3;

use super::super::HalfEdgeMesh;

/// The edges of a mesh: the first half-edge of each, and the edge of
/// every half-edge.
pub(crate) struct Edges {
    /// Per edge: its half-edge of the smaller index (always in a face).
    pub(crate) first: Vec<u32>,
    /// Per half-edge: its edge.
    pub(crate) of: Vec<u32>,
}

impl Edges {
    pub(crate) fn new(h: &HalfEdgeMesh) -> Self {
        let (_, _, twin, _) = h.parts();
        let mut first = Vec::with_capacity(twin.len() / 2);
        let mut of = alloc::vec![0u32; twin.len()];
        for (e, &t) in twin.iter().enumerate() {
            if (e as u32) < t {
                of[e] = first.len() as u32;
                first.push(e as u32);
            }
        }
        for (e, &t) in twin.iter().enumerate() {
            if (e as u32) > t {
                of[e] = of[t as usize];
            }
        }
        Edges { first, of }
    }
}

/// The refined half-edge from the start of coarse half-edge `g` to its
/// middle (in a mesh of `faces` faces).
#[inline]
pub(crate) fn first_half(g: u32, faces: u32) -> u32 {
    if g < 3 * faces {
        12 * (g / 3) + 3 * (g % 3)
    } else {
        12 * faces + 2 * (g - 3 * faces)
    }
}

/// The refined half-edge from the middle of coarse half-edge `g` to its
/// end.
#[inline]
pub(crate) fn second_half(g: u32, faces: u32) -> u32 {
    if g < 3 * faces {
        12 * (g / 3) + 3 * ((g % 3 + 1) % 3) + 2
    } else {
        12 * faces + 2 * (g - 3 * faces) + 1
    }
}

/// The connectivity of the 1-to-4 split of `h` with the given positions
/// (old vertices first, then one per edge of `edges`).
pub(crate) fn split(h: &HalfEdgeMesh, edges: &Edges, positions: Vec<DVec3>) -> HalfEdgeMesh {
    let (to, next, twin, out) = h.parts();
    let nf = h.face_count() as u32;
    let nv = h.vertex_count() as u32;
    let nb = to.len() as u32 - 3 * nf;
    let inner = 12 * nf as usize;
    let total = inner + 2 * nb as usize;
    let (mut nto, mut nnext, mut ntwin) = (
        alloc::vec![0u32; total],
        alloc::vec![0u32; total - inner],
        alloc::vec![0u32; total],
    );
    let of = &edges.of;
    // every half-edge of face f's four children lies in 12f..12f + 12
    let block = |f: usize, bt: &mut [u32], bw: &mut [u32]| {
        let g = 3 * f;
        let base = 12 * f as u32;
        // corner k is where half-edge 3f + k starts
        let c = [to[g + 2], to[g], to[g + 1]];
        let m = [nv + of[g], nv + of[g + 1], nv + of[g + 2]];
        for i in 0..3 {
            let b = 3 * i;
            bt[b] = m[i];
            bt[b + 1] = m[(i + 2) % 3];
            bt[b + 2] = c[i];
            // the inner edge m_i → m_{i−1} against the middle face
            let mid = 9 + (i + 2) % 3;
            bw[b + 1] = base + mid as u32;
            bw[mid] = base + b as u32 + 1;
            // the middle face (m_0, m_1, m_2)
            bt[9 + i] = m[(i + 1) % 3];
        }
        for k in 0..3 {
            let g = (g + k) as u32;
            let t = twin[g as usize];
            bw[(first_half(g, nf) - base) as usize] = second_half(t, nf);
            bw[(second_half(g, nf) - base) as usize] = first_half(t, nf);
        }
    };
    crate::parallel::for_each_block2(12, &mut nto[..inner], &mut ntwin[..inner], block);
    for g in 3 * nf..to.len() as u32 {
        // a border half-edge and its two halves
        let gu = g as usize;
        let b = first_half(g, nf);
        let bu = b as usize;
        nto[bu] = nv + of[gu];
        nto[bu + 1] = to[gu];
        nnext[bu - inner] = b + 1;
        nnext[bu + 1 - inner] = first_half(next[gu - 3 * nf as usize], nf);
        ntwin[bu] = second_half(twin[gu], nf);
        ntwin[bu + 1] = first_half(twin[gu], nf);
    }
    let mut nout = Vec::with_capacity(positions.len());
    nout.extend(out.iter().map(|&g| first_half(g, nf)));
    nout.extend(edges.first.iter().map(|&g| {
        let t = twin[g as usize];
        // at the border, the border half leaves the edge's middle
        if t >= 3 * nf {
            second_half(t, nf)
        } else {
            second_half(g, nf)
        }
    }));
    HalfEdgeMesh::from_parts(positions, nto, nnext, ntwin, nout, 4 * nf as usize)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{FaceId, HalfedgeId, IndexedMesh, VertexId, shapes};

    /// The refined faces by the numbering of the module docs, for
    /// [`HalfEdgeMesh::new`] to build as a check.
    fn split_faces(h: &HalfEdgeMesh, edges: &Edges) -> Vec<[u32; 3]> {
        let nv = h.vertex_count() as u32;
        let mut t = Vec::new();
        for f in 0..h.face_count() as u32 {
            let [a, b, c] = h.face_vertices(FaceId(f)).map(|v| v.0);
            let [ab, bc, ca] = [0, 1, 2].map(|k| nv + edges.of[(3 * f + k) as usize]);
            t.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        t
    }

    /// Every invariant a half-edge mesh keeps.
    fn check(h: &HalfEdgeMesh) {
        let n = h.halfedge_count() as u32;
        for e in (0..n).map(HalfedgeId) {
            assert_eq!(h.twin(h.twin(e)), e);
            assert_ne!(h.twin(e), e);
            assert_eq!(h.from(h.next(e)), h.to(e), "{e:?}");
            assert_eq!(h.to(h.twin(e)), h.from(e));
            assert_eq!(h.is_border_halfedge(e), h.face(e).is_none());
            if !h.is_border_halfedge(e) {
                assert_eq!(h.next(h.next(h.next(e))), e);
            }
        }
        for v in (0..h.vertex_count() as u32).map(VertexId) {
            let out = h.halfedge(v);
            assert_eq!(h.from(out), v);
            let border = h.outgoing(v).any(|e| h.is_border_halfedge(e));
            assert_eq!(border, h.is_border_halfedge(out), "{v:?}");
        }
    }

    #[test]
    fn the_split_is_the_half_edge_mesh_of_the_refined_faces() {
        for m in [
            shapes::tetrahedron(),
            shapes::icosphere(1),
            shapes::torus(6, 5, 2.0, 0.6).unwrap(),
            shapes::disc(3, 7).unwrap(),
            shapes::cylinder(9, 4).unwrap(),
        ] {
            let h = HalfEdgeMesh::new(&m).unwrap();
            let e = Edges::new(&h);
            let mut p = h.positions().to_vec();
            let pos = h.positions();
            p.extend(e.first.iter().map(|&g| {
                let g = HalfedgeId(g);
                (pos[h.from(g).0 as usize] + pos[h.to(g).0 as usize]) * 0.5
            }));
            let fast = split(&h, &e, p.clone());
            check(&fast);
            let slow =
                HalfEdgeMesh::new(&IndexedMesh::new(p, split_faces(&h, &e)).unwrap()).unwrap();
            assert_eq!(fast.to_indexed(), slow.to_indexed());
            assert_eq!(fast.topology(), slow.topology());
            for v in (0..fast.vertex_count() as u32).map(VertexId) {
                let a: Vec<_> = fast.neighbours(v).collect();
                let b: Vec<_> = slow.neighbours(v).collect();
                // the same ring, maybe from another start
                assert_eq!(a.len(), b.len());
                let at = a.iter().position(|x| *x == b[0]).unwrap();
                assert!(
                    a.iter().cycle().skip(at).take(a.len()).eq(b.iter()),
                    "{v:?}"
                );
            }
        }
    }
}
