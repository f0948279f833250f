//! The extended shared-vertex structure of lecture §10.2 (3): the indexed
//! face set with, per vertex, one of its triangles and, per triangle, its
//! three neighbours, neighbour `k` across the edge opposite corner `k`
//! (`None` at the border).

use alloc::vec::Vec;
use glam::DVec3;

use super::halfedge::{FaceId, HalfEdgeMesh, VertexId};
use super::indexed::IndexedMesh;
use crate::error::Result;

/// The extended shared-vertex mesh (lecture §10.2 (3)): `3n` floats and
/// about `13n` integers for `n` vertices.
///
/// ```
/// use casteljau::mesh::{SharedVertexMesh, shapes};
/// let m = SharedVertexMesh::new(&shapes::tetrahedron())?;
/// // the lecture's table: v3 → t1; t0's neighbours (3, 1, 2)
/// assert_eq!(m.vertex_triangle(3), 1);
/// assert_eq!(m.neighbours(0), [Some(3), Some(1), Some(2)]);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SharedVertexMesh {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
    vertex_triangle: Vec<u32>,
    neighbours: Vec<[Option<u32>; 3]>,
}

impl SharedVertexMesh {
    /// The structure of `m`, through its half-edge mesh.
    ///
    /// # Errors
    /// As [`HalfEdgeMesh::new`]: the mesh must be a manifold.
    pub fn new(m: &IndexedMesh) -> Result<Self> {
        Ok(Self::from_halfedge(&HalfEdgeMesh::new(m)?))
    }

    /// The structure of a half-edge mesh. A vertex's triangle is, inside,
    /// the first of its triangles in the face order; on the border, the
    /// one whose border edge leaves the vertex (from it, turning
    /// counter-clockwise round the vertex, every triangle of its open fan
    /// follows).
    pub fn from_halfedge(h: &HalfEdgeMesh) -> Self {
        let nf = h.face_count() as u32;
        let triangles = (0..nf)
            .map(|f| h.face_vertices(FaceId(f)).map(|v| v.0))
            .collect();
        let neighbours = (0..nf)
            .map(|f| h.face_neighbours(FaceId(f)).map(|g| g.map(|g| g.0)))
            .collect();
        let vertex_triangle = (0..h.vertex_count() as u32)
            .map(|v| {
                let v = VertexId(v);
                let pick = if h.is_border_vertex(v) {
                    h.outgoing(v)
                        .find(|e| !h.is_border_halfedge(*e) && h.is_border_halfedge(h.twin(*e)))
                        .and_then(|e| h.face(e))
                } else {
                    h.vertex_faces(v).min()
                };
                pick.expect("every vertex has a face").0
            })
            .collect();
        SharedVertexMesh {
            positions: h.positions().to_vec(),
            triangles,
            vertex_triangle,
            neighbours,
        }
    }

    /// The vertices.
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// The triangles.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The triangle of vertex `v` (see [`SharedVertexMesh::from_halfedge`]).
    ///
    /// # Panics
    /// For a vertex that is not there.
    pub fn vertex_triangle(&self, v: u32) -> u32 {
        self.vertex_triangle[v as usize]
    }

    /// The neighbours of triangle `t`, entry `k` across the edge opposite
    /// corner `k`.
    ///
    /// # Panics
    /// For a triangle that is not there.
    pub fn neighbours(&self, t: u32) -> [Option<u32>; 3] {
        self.neighbours[t as usize]
    }

    /// The indexed face set.
    pub fn to_indexed(&self) -> IndexedMesh {
        IndexedMesh::new(self.positions.clone(), self.triangles.clone()).expect("a valid mesh")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;

    #[test]
    fn the_tetrahedron_table_of_the_lecture() {
        let m = SharedVertexMesh::new(&shapes::tetrahedron()).unwrap();
        // lecture §10.2: v0 → 0, v1 → 0, v2 → 0, v3 → 1
        assert_eq!(
            (0..4).map(|v| m.vertex_triangle(v)).collect::<Vec<_>>(),
            [0, 0, 0, 1]
        );
        let n: Vec<[Option<u32>; 3]> = (0..4).map(|t| m.neighbours(t)).collect();
        let s = |a, b, c| [Some(a), Some(b), Some(c)];
        assert_eq!(n, [s(3, 1, 2), s(3, 2, 0), s(3, 0, 1), s(0, 2, 1)]);
        assert_eq!(m.to_indexed(), shapes::tetrahedron());
    }

    #[test]
    fn border_triangles_have_no_neighbour_across_the_border() {
        let m = SharedVertexMesh::new(&shapes::disc(2, 6).unwrap()).unwrap();
        let n = m.triangles().len() as u32;
        assert_eq!(
            (0..n).filter(|t| m.neighbours(*t).contains(&None)).count(),
            6
        );
        // a border vertex's triangle has a border edge leaving the vertex
        let v = m.positions().len() as u32 - 1;
        let t = m.vertex_triangle(v);
        let k = m.triangles()[t as usize]
            .iter()
            .position(|x| *x == v)
            .unwrap();
        // the edge from v to the next corner is opposite corner k + 2
        assert_eq!(m.neighbours(t)[(k + 2) % 3], None);
        assert!(SharedVertexMesh::new(&shapes::bowtie()).is_err());
    }
}
