//! The half-edge mesh: a manifold, consistently oriented triangle mesh
//! whose connectivity answers every neighbourhood query in constant time
//! per element (the structure of geometry-central and pmp; lecture §10.2
//! lists the simpler ones it replaces).
//!
//! Each face `f` owns the half-edges `3f, 3f + 1, 3f + 2`, half-edge
//! `3f + k` running from corner `k` to corner `k + 1` of the face. Each
//! border edge has, after those, a border half-edge without a face,
//! running the other way, so that every half-edge has a twin and the
//! border half-edges chain along each border loop. A vertex's half-edge
//! leaves it; at a border vertex it is the border half-edge, so that a
//! walk round the vertex from it meets its faces in order.

use alloc::vec;
use alloc::vec::Vec;
use glam::DVec3;

use super::indexed::{IndexedMesh, NONE};
use crate::error::{Error, MeshError, Result};

/// A vertex, by its index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct VertexId(pub u32);

/// A face, by its index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct FaceId(pub u32);

/// A half-edge, by its index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct HalfedgeId(pub u32);

/// A manifold, consistently oriented triangle mesh with half-edge
/// connectivity and vertex positions.
///
/// ```
/// use casteljau::mesh::{HalfEdgeMesh, IndexedMesh, VertexId};
/// use glam::DVec3;
/// // the lecture's tetrahedron (§10.1)
/// let m = IndexedMesh::new(
///     vec![DVec3::new(1.0, 1.0, 1.0), DVec3::new(-1.0, 1.0, -1.0), DVec3::new(-1.0, -1.0, 1.0), DVec3::new(1.0, -1.0, -1.0)],
///     vec![[0, 1, 2], [0, 2, 3], [0, 3, 1], [3, 2, 1]],
/// )?;
/// let h = HalfEdgeMesh::new(&m)?;
/// assert_eq!((h.vertex_count(), h.edge_count(), h.face_count()), (4, 6, 4));
/// assert_eq!(h.valence(VertexId(0)), 3);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct HalfEdgeMesh {
    positions: Vec<DVec3>,
    /// Per half-edge: the vertex it points to.
    to: Vec<u32>,
    /// Per border half-edge `3·faces + i`, at `i`: the next half-edge of
    /// its border loop (inside a face the successor is arithmetic).
    next: Vec<u32>,
    /// Per half-edge: the opposite half-edge.
    twin: Vec<u32>,
    /// Per vertex: a half-edge leaving it (the border one at the border).
    out: Vec<u32>,
    faces: usize,
}

impl HalfEdgeMesh {
    /// The half-edge mesh of `m`: `O(V + F)`, about ten million triangles
    /// a second.
    ///
    /// # Errors
    /// [`Error::TooShort`] for a mesh without faces;
    /// [`Error::TooLarge`] beyond `u32::MAX / 4` faces; the first problem
    /// [`IndexedMesh::validate`] would report as an [`Error::Mesh`]: a
    /// degenerate face, an edge with more than two faces, two faces that
    /// run through an edge in the same direction, a duplicate face, a
    /// vertex whose faces make more than one fan, a vertex of no face.
    pub fn new(m: &IndexedMesh) -> Result<Self> {
        let tris = m.triangles();
        let nv = m.positions().len();
        let nf = tris.len();
        if nf == 0 {
            return Err(Error::TooShort {
                what: "mesh faces",
                needed: 1,
                got: 0,
            });
        }
        if nf > (u32::MAX / 4) as usize {
            return Err(Error::TooLarge {
                what: "mesh faces",
                requested: nf,
            });
        }
        let pos = m.positions();
        for (f, t) in tris.iter().enumerate() {
            let [a, b, c] = t.map(|v| pos[v as usize]);
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || super::indexed::is_flat(a, b, c) {
                return Err(MeshError::DegenerateFace { face: f as u32 }.into());
            }
        }
        let nh = 3 * nf;
        let mut to = Vec::with_capacity(nh + nh / 8);
        let mut next = Vec::new();
        for t in tris {
            for k in 0..3 {
                to.push(t[(k + 1) % 3]);
            }
        }
        let from = |h: usize| tris[h / 3][h % 3];
        // the half-edges leaving each vertex, grouped by vertex
        let mut start = vec![0u32; nv + 1];
        for t in tris {
            for &v in t {
                start[v as usize + 1] += 1;
            }
        }
        for v in 0..nv {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut leaving = vec![0u32; nh];
        for h in 0..nh {
            let v = from(h) as usize;
            leaving[fill[v] as usize] = h as u32;
            fill[v] += 1;
        }
        if let Some(v) = (0..nv).find(|v| start[*v] == start[*v + 1]) {
            return Err(MeshError::UnreferencedVertex { vertex: v as u32 }.into());
        }
        // twins: the half-edge b → a among those leaving b
        let mut twin = vec![NONE; nh];
        for h in 0..nh {
            let (a, b) = (from(h), to[h]);
            let mut found = NONE;
            let mut same = 0;
            for &g in &leaving[start[b as usize] as usize..start[b as usize + 1] as usize] {
                if to[g as usize] == a {
                    if found != NONE {
                        return Err(MeshError::NonManifoldEdge {
                            edge: [a.min(b), a.max(b)],
                            faces: 3,
                        }
                        .into());
                    }
                    found = g;
                }
            }
            for &g in &leaving[start[a as usize] as usize..start[a as usize + 1] as usize] {
                if to[g as usize] == b {
                    same += 1;
                }
            }
            if same > 1 {
                return Err(if found != NONE {
                    MeshError::NonManifoldEdge {
                        edge: [a.min(b), a.max(b)],
                        faces: same + 1,
                    }
                } else {
                    MeshError::InconsistentOrientation { edge: [a, b] }
                }
                .into());
            }
            twin[h] = found;
        }
        // two faces on the same three vertices, back to back (a pillow):
        // every edge of one is an edge of the other
        for f in 0..nf {
            let g = [0, 1, 2].map(|k| twin[3 * f + k]);
            if g.iter().all(|x| *x != NONE) && g[0] / 3 == g[1] / 3 && g[1] / 3 == g[2] / 3 {
                let other = g[0] / 3;
                return Err(MeshError::DuplicateFace {
                    face: (f as u32).max(other),
                    of: (f as u32).min(other),
                }
                .into());
            }
        }
        // border half-edges: one per half-edge without a twin, the other
        // way; at most one leaves each vertex
        let mut out = vec![NONE; nv];
        let mut border_out = vec![NONE; nv];
        for h in 0..nh {
            if twin[h] != NONE {
                continue;
            }
            let g = to.len() as u32;
            let (a, b) = (from(h), to[h]);
            to.push(a);
            next.push(NONE);
            twin[h] = g;
            twin.push(h as u32);
            if border_out[b as usize] != NONE {
                return Err(MeshError::NonManifoldVertex { vertex: b }.into());
            }
            border_out[b as usize] = g;
        }
        for g in nh..to.len() {
            // g runs b → a; its successor leaves a along the border (there
            // is one wherever the orientation is consistent)
            let a = to[g];
            if border_out[a as usize] == NONE {
                return Err(MeshError::NonManifoldVertex { vertex: a }.into());
            }
            next[g - nh] = border_out[a as usize];
        }
        for v in 0..nv {
            out[v] = if border_out[v] != NONE {
                border_out[v]
            } else {
                leaving[start[v] as usize]
            };
        }
        let mesh = HalfEdgeMesh {
            positions: pos.to_vec(),
            to,
            next,
            twin,
            out,
            faces: nf,
        };
        // each vertex one fan: the walk round it meets every half-edge
        // leaving it
        for v in 0..nv {
            let all = (start[v + 1] - start[v]) as usize + usize::from(border_out[v] != NONE);
            let mut h = mesh.out[v];
            let mut seen = 0;
            loop {
                seen += 1;
                h = mesh.rotate(h);
                if h == mesh.out[v] || seen > all {
                    break;
                }
            }
            if seen != all {
                return Err(MeshError::NonManifoldVertex { vertex: v as u32 }.into());
            }
        }
        Ok(mesh)
    }

    /// A mesh from its arrays, which the caller has built to the
    /// invariants of [`HalfEdgeMesh::new`]: faces own half-edges `3f` to
    /// `3f + 2`, border half-edges come after them (`next` holds their
    /// successors, in their order), and `out` leaves each vertex, on the
    /// border where there is one.
    pub(crate) fn from_parts(
        positions: Vec<DVec3>,
        to: Vec<u32>,
        next: Vec<u32>,
        twin: Vec<u32>,
        out: Vec<u32>,
        faces: usize,
    ) -> Self {
        debug_assert!(
            to.len() == 3 * faces + next.len()
                && to.len() == twin.len()
                && out.len() == positions.len()
        );
        HalfEdgeMesh {
            positions,
            to,
            next,
            twin,
            out,
            faces,
        }
    }

    /// The arrays: per half-edge `to` and `twin`, per border half-edge its
    /// successor (from `3·faces` on), per vertex `out`.
    pub(crate) fn parts(&self) -> (&[u32], &[u32], &[u32], &[u32]) {
        (&self.to, &self.next, &self.twin, &self.out)
    }

    /// Replaces the positions (as many as there are vertices).
    pub(crate) fn with_positions(mut self, positions: Vec<DVec3>) -> Self {
        debug_assert_eq!(positions.len(), self.positions.len());
        self.positions = positions;
        self
    }

    /// The next half-edge leaving the same vertex, clockwise round it
    /// (seen from the side the normals of counter-clockwise faces point
    /// to): the successor of the twin.
    #[inline]
    fn rotate(&self, h: u32) -> u32 {
        self.next_of(self.twin[h as usize])
    }

    /// The successor of half-edge `g`: by arithmetic inside the faces
    /// (half-edges `3f, 3f + 1, 3f + 2` run around face `f`), from the
    /// table on the border, so that a walk round a vertex reads one table
    /// entry per step.
    #[inline]
    fn next_of(&self, g: u32) -> u32 {
        if (g as usize) < 3 * self.faces {
            if g % 3 == 2 { g - 2 } else { g + 1 }
        } else {
            self.next[g as usize - 3 * self.faces]
        }
    }

    /// The vertices.
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// Moves vertex `v` to `p` (the connectivity stays).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`].
    pub fn set_position(&mut self, v: VertexId, p: DVec3) -> Result<()> {
        let n = self.positions.len();
        let slot = self
            .positions
            .get_mut(v.0 as usize)
            .ok_or(Error::IndexOutOfRange {
                what: "mesh vertices",
                index: v.0 as usize,
                len: n,
            })?;
        if !p.is_finite() {
            return Err(Error::NonFinite {
                what: "mesh vertex",
                index: Some(v.0 as usize),
            });
        }
        *slot = p;
        Ok(())
    }

    /// The number of vertices.
    #[inline]
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// The number of faces.
    #[inline]
    pub fn face_count(&self) -> usize {
        self.faces
    }

    /// The number of half-edges (twice the number of edges).
    pub fn halfedge_count(&self) -> usize {
        self.to.len()
    }

    /// The number of edges.
    pub fn edge_count(&self) -> usize {
        self.to.len() / 2
    }

    /// The vertex `h` points to.
    #[inline]
    pub fn to(&self, h: HalfedgeId) -> VertexId {
        VertexId(self.to[h.0 as usize])
    }

    /// The vertex `h` leaves.
    #[inline]
    pub fn from(&self, h: HalfedgeId) -> VertexId {
        let g = h.0;
        // inside a face: where the face's previous half-edge ends (the
        // same few bytes of the table, not a jump through the twin)
        let before = if (g as usize) < 3 * self.faces {
            if g.is_multiple_of(3) { g + 2 } else { g - 1 }
        } else {
            self.twin[g as usize]
        };
        VertexId(self.to[before as usize])
    }

    /// The next half-edge of `h`'s face (or border loop).
    #[inline]
    pub fn next(&self, h: HalfedgeId) -> HalfedgeId {
        HalfedgeId(self.next_of(h.0))
    }

    /// The opposite half-edge.
    #[inline]
    pub fn twin(&self, h: HalfedgeId) -> HalfedgeId {
        HalfedgeId(self.twin[h.0 as usize])
    }

    /// The face of `h`, `None` for a border half-edge.
    pub fn face(&self, h: HalfedgeId) -> Option<FaceId> {
        let i = h.0 as usize;
        (i < 3 * self.faces).then_some(FaceId((i / 3) as u32))
    }

    /// Whether `h` is a border half-edge (it has no face).
    #[inline]
    pub fn is_border_halfedge(&self, h: HalfedgeId) -> bool {
        h.0 as usize >= 3 * self.faces
    }

    /// A half-edge leaving `v` (the border one at a border vertex).
    #[inline]
    pub fn halfedge(&self, v: VertexId) -> HalfedgeId {
        HalfedgeId(self.out[v.0 as usize])
    }

    /// The three half-edges of face `f`, in order.
    pub fn face_halfedges(&self, f: FaceId) -> [HalfedgeId; 3] {
        [0, 1, 2].map(|k| HalfedgeId(3 * f.0 + k))
    }

    /// The three corners of face `f`, counter-clockwise.
    pub fn face_vertices(&self, f: FaceId) -> [VertexId; 3] {
        // half-edge 3f + k ends at corner k + 1
        [2, 0, 1].map(|k| VertexId(self.to[(3 * f.0 + k) as usize]))
    }

    /// The half-edges leaving `v`, clockwise round it (seen from outside),
    /// from its half-edge.
    #[inline]
    pub fn outgoing(&self, v: VertexId) -> Outgoing<'_> {
        let first = self.out[v.0 as usize];
        Outgoing {
            mesh: self,
            first,
            at: Some(first),
        }
    }

    /// The half-edge from `a` to `b`, if an edge joins them (`None` also
    /// for a vertex the mesh does not have).
    ///
    /// ```
    /// use casteljau::mesh::{HalfEdgeMesh, VertexId, shapes};
    /// let tet = HalfEdgeMesh::new(&shapes::tetrahedron())?;
    /// let e = tet.halfedge_between(VertexId(0), VertexId(1)).unwrap();
    /// assert_eq!((tet.from(e), tet.to(e)), (VertexId(0), VertexId(1)));
    /// assert!(tet.halfedge_between(VertexId(0), VertexId(9)).is_none());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn halfedge_between(&self, a: VertexId, b: VertexId) -> Option<HalfedgeId> {
        let n = self.vertex_count() as u32;
        if a.0 >= n || b.0 >= n {
            return None;
        }
        self.outgoing(a).find(|e| self.to(*e) == b)
    }

    /// The neighbours of `v` (its 1-ring of vertices, lecture §10.1),
    /// clockwise.
    pub fn neighbours(&self, v: VertexId) -> impl Iterator<Item = VertexId> + '_ {
        self.outgoing(v).map(|h| self.to(h))
    }

    /// The faces round `v`, clockwise.
    pub fn vertex_faces(&self, v: VertexId) -> impl Iterator<Item = FaceId> + '_ {
        self.outgoing(v).filter_map(|h| self.face(h))
    }

    /// The valence: the number of edges at `v` (lecture §10.1).
    pub fn valence(&self, v: VertexId) -> usize {
        self.outgoing(v).count()
    }

    /// Whether `v` is on the border (its faces make an open fan).
    pub fn is_border_vertex(&self, v: VertexId) -> bool {
        self.is_border_halfedge(self.halfedge(v))
    }

    /// The faces across the edges of `f`, opposite its corners (as in the
    /// extended shared-vertex structure of lecture §10.2: entry `k` shares
    /// the edge that does not hold corner `k`), `None` at the border.
    pub fn face_neighbours(&self, f: FaceId) -> [Option<FaceId>; 3] {
        // corner k is opposite half-edge 3f + (k + 1) % 3
        [1, 2, 0].map(|k| self.face(self.twin(HalfedgeId(3 * f.0 + k))))
    }
}

/// The half-edges leaving a vertex, clockwise
/// ([`HalfEdgeMesh::outgoing`]).
#[derive(Clone, Debug)]
pub struct Outgoing<'a> {
    mesh: &'a HalfEdgeMesh,
    first: u32,
    at: Option<u32>,
}

impl Iterator for Outgoing<'_> {
    type Item = HalfedgeId;
    #[inline]
    fn next(&mut self) -> Option<HalfedgeId> {
        let h = self.at?;
        let n = self.mesh.rotate(h);
        self.at = (n != self.first).then_some(n);
        Some(HalfedgeId(h))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;

    #[test]
    fn the_tetrahedron_has_the_lectures_tables() {
        let m = shapes::tetrahedron();
        let h = HalfEdgeMesh::new(&m).unwrap();
        assert_eq!(
            (h.vertex_count(), h.edge_count(), h.face_count()),
            (4, 6, 4)
        );
        for v in 0..4 {
            assert_eq!(h.valence(VertexId(v)), 3);
            assert!(!h.is_border_vertex(VertexId(v)));
        }
        // lecture §10.2: the neighbours opposite the corners,
        // t0 (3, 1, 2), t1 (3, 2, 0), t2 (3, 0, 1), t3 (0, 2, 1)
        let n: Vec<[u32; 3]> = (0..4)
            .map(|f| h.face_neighbours(FaceId(f)).map(|g| g.unwrap().0))
            .collect();
        assert_eq!(n, vec![[3, 1, 2], [3, 2, 0], [3, 0, 1], [0, 2, 1]]);
        assert_eq!(h.face_vertices(FaceId(3)), [3, 2, 1].map(VertexId));
    }

    #[test]
    fn a_disc_walks_round_its_border_vertices_from_the_border() {
        let h = HalfEdgeMesh::new(&shapes::disc(3, 8).unwrap()).unwrap();
        let centre = VertexId(0);
        assert_eq!(h.valence(centre), 8);
        assert!(!h.is_border_vertex(centre));
        let border: Vec<u32> = (0..h.vertex_count() as u32)
            .filter(|v| h.is_border_vertex(VertexId(*v)))
            .collect();
        assert_eq!(border.len(), 8);
        for v in border {
            let v = VertexId(v);
            // an open fan: one edge more than faces
            assert_eq!(h.valence(v), h.vertex_faces(v).count() + 1);
            let first = h.halfedge(v);
            assert!(h.is_border_halfedge(first) && h.from(first) == v);
        }
    }

    proptest::proptest! {
        /// Any list of triangles over seven points (no three on a line)
        /// builds a half-edge mesh exactly when the validation finds it a
        /// manifold, and the mesh built is consistent: twins pair up, faces
        /// have three half-edges, every half-edge leaving a vertex is met
        /// walking round it.
        #[test]
        fn any_triangle_list_builds_iff_it_is_a_manifold(
            tris in proptest::collection::vec([0u32..7, 0u32..7, 0u32..7], 1..14)
        ) {
            let p: Vec<DVec3> = (0..7)
                .map(|k| {
                    let t = f64::from(k) - 3.0;
                    DVec3::new(t, t * t, t * t * t)
                })
                .collect();
            // keep only the vertices used, so that none is unreferenced
            let m = IndexedMesh::new(p, tris).unwrap();
            let (m, _) = m.without_unreferenced_vertices();
            let built = HalfEdgeMesh::new(&m);
            proptest::prop_assert_eq!(built.is_ok(), m.validate().is_manifold(), "{:?}", built);
            if let Ok(h) = built {
                for e in 0..h.halfedge_count() as u32 {
                    let e = HalfedgeId(e);
                    proptest::prop_assert_eq!(h.twin(h.twin(e)), e);
                    proptest::prop_assert_eq!(h.from(h.twin(e)), h.to(e));
                    if !h.is_border_halfedge(e) {
                        proptest::prop_assert_eq!(h.next(h.next(h.next(e))), e);
                    }
                    proptest::prop_assert!(h.outgoing(h.from(e)).any(|x| x == e));
                }
            }
        }
    }

    #[test]
    fn non_manifold_input_is_refused_with_its_element() {
        let e = HalfEdgeMesh::new(&shapes::bowtie()).unwrap_err();
        assert_eq!(e, Error::Mesh(MeshError::NonManifoldVertex { vertex: 0 }));
        let m = IndexedMesh::new(vec![DVec3::ZERO, DVec3::X, DVec3::Y], vec![]).unwrap();
        assert!(matches!(HalfEdgeMesh::new(&m), Err(Error::TooShort { .. })));
        // a flipped face: two faces run through (0, 2) the same way
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
        let m = IndexedMesh::new(p.clone(), vec![[0, 1, 2], [0, 2, 3], [2, 0, 3]]).unwrap();
        assert!(matches!(
            HalfEdgeMesh::new(&m),
            Err(Error::Mesh(MeshError::NonManifoldEdge { .. }))
        ));
        let m = IndexedMesh::new(p.clone(), vec![[0, 1, 2], [0, 3, 2]]).unwrap();
        assert_eq!(
            HalfEdgeMesh::new(&m).unwrap_err(),
            Error::Mesh(MeshError::InconsistentOrientation { edge: [2, 0] })
        );
        let mut extra = p;
        extra.push(DVec3::Z);
        let m = IndexedMesh::new(extra, vec![[0, 1, 2], [0, 2, 3]]).unwrap();
        assert_eq!(
            HalfEdgeMesh::new(&m).unwrap_err(),
            Error::Mesh(MeshError::UnreferencedVertex { vertex: 4 })
        );
        let mut h = HalfEdgeMesh::new(&shapes::tetrahedron()).unwrap();
        assert!(h.set_position(VertexId(9), DVec3::ZERO).is_err());
        assert!(h.set_position(VertexId(0), DVec3::NAN).is_err());
    }
}
