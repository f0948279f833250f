//! Triangle soups and indexed face sets (lecture §10.2 (1) and (2)), the
//! validation of an indexed set against the manifold conditions of lecture
//! §10.1, and the repairs a user asks for by name.

use alloc::vec;
use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use crate::error::{Error, MeshError, Result};

/// The marker of "no element" in index arrays.
pub const NONE: u32 = u32::MAX;

/// A triangle soup (lecture §10.2 (1)): each triangle with its own three
/// corners, `18n` floats for `n` vertices, nothing shared.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriangleSoup {
    /// The triangles, counter-clockwise seen from outside.
    pub triangles: Vec<[DVec3; 3]>,
}

/// An indexed face set (lecture §10.2 (2), the shared-vertex structure):
/// the vertices once, each triangle as three vertex indices in
/// counter-clockwise order, with optional per-vertex normals and texture
/// coordinates.
///
/// ```
/// use casteljau::mesh::IndexedMesh;
/// use glam::DVec3;
/// let m = IndexedMesh::new(
///     vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z],
///     vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]],
/// )?;
/// assert!(m.validate().is_manifold());
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IndexedMesh {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
    normals: Option<Vec<DVec3>>,
    uvs: Option<Vec<DVec2>>,
}

/// What [`IndexedMesh::validate`] finds, each problem with its elements
/// (indices in the mesh as it is).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct MeshReport {
    /// Faces that repeat a vertex or have no area.
    pub degenerate_faces: Vec<u32>,
    /// Faces with the vertex set of an earlier face, and that face.
    pub duplicate_faces: Vec<(u32, u32)>,
    /// Edges with more than two faces, and how many they have.
    pub non_manifold_edges: Vec<([u32; 2], usize)>,
    /// Edges that two faces run through in the same direction.
    pub inconsistent_edges: Vec<[u32; 2]>,
    /// Vertices whose faces make more than one fan.
    pub non_manifold_vertices: Vec<u32>,
    /// Vertices of no face.
    pub unreferenced_vertices: Vec<u32>,
}

impl MeshReport {
    /// Whether the mesh meets the manifold conditions 1–4 of lecture
    /// §10.1 (connectedness aside) with no degenerate or duplicate faces
    /// and no unreferenced vertices: a half-edge mesh can be built.
    pub fn is_manifold(&self) -> bool {
        self.first_error().is_none()
    }

    /// The first problem, as an error (in the order of the fields).
    pub fn first_error(&self) -> Option<MeshError> {
        if let Some(&face) = self.degenerate_faces.first() {
            return Some(MeshError::DegenerateFace { face });
        }
        if let Some(&(face, of)) = self.duplicate_faces.first() {
            return Some(MeshError::DuplicateFace { face, of });
        }
        if let Some(&(edge, faces)) = self.non_manifold_edges.first() {
            return Some(MeshError::NonManifoldEdge { edge, faces });
        }
        if let Some(&edge) = self.inconsistent_edges.first() {
            return Some(MeshError::InconsistentOrientation { edge });
        }
        if let Some(&vertex) = self.non_manifold_vertices.first() {
            return Some(MeshError::NonManifoldVertex { vertex });
        }
        self.unreferenced_vertices
            .first()
            .map(|&vertex| MeshError::UnreferencedVertex { vertex })
    }
}

/// Whether triangle `abc` has no area: twice its area at most `1e-14`
/// times its longest side squared (relative, so that scale does not
/// matter).
pub(crate) fn is_flat(a: DVec3, b: DVec3, c: DVec3) -> bool {
    let longest = (b - a)
        .length_squared()
        .max((c - b).length_squared())
        .max((a - c).length_squared());
    (b - a).cross(c - a).length() <= 1e-14 * longest
}

/// The half-edges `(from, to, face)` of the valid faces, sorted by their
/// undirected edge (smaller vertex first).
fn sorted_edges(triangles: &[[u32; 3]], skip: &[bool]) -> Vec<(u64, u32, u32)> {
    let mut edges = Vec::with_capacity(3 * triangles.len());
    for (f, t) in triangles.iter().enumerate() {
        if skip[f] {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let key = (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
            edges.push((key, a, f as u32));
        }
    }
    edges.sort_unstable();
    edges
}

fn key_edge(key: u64) -> [u32; 2] {
    [(key >> 32) as u32, key as u32]
}

impl IndexedMesh {
    /// The mesh of `positions` and `triangles`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a position that is not finite;
    /// [`Error::IndexOutOfRange`] for a triangle that names a vertex that
    /// is not there; [`Error::TooLarge`] beyond `u32::MAX − 1` vertices.
    /// (The manifold conditions are checked by [`IndexedMesh::validate`]
    /// and by the half-edge mesh.)
    pub fn new(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> Result<Self> {
        if positions.len() >= NONE as usize {
            return Err(Error::TooLarge {
                what: "mesh vertices",
                requested: positions.len(),
            });
        }
        crate::vector::check_finite("mesh vertices", &positions)?;
        let n = positions.len();
        for t in &triangles {
            for &v in t {
                if v as usize >= n {
                    return Err(Error::IndexOutOfRange {
                        what: "mesh vertices",
                        index: v as usize,
                        len: n,
                    });
                }
            }
        }
        Ok(IndexedMesh {
            positions,
            triangles,
            normals: None,
            uvs: None,
        })
    }

    /// The indexed set of a soup, its corners merged where they are equal
    /// (bit for bit, `-0.0` as `0.0`).
    ///
    /// # Errors
    /// As [`IndexedMesh::new`].
    pub fn from_soup(soup: &TriangleSoup) -> Result<Self> {
        let corners: Vec<DVec3> = soup.triangles.iter().flatten().copied().collect();
        crate::vector::check_finite("triangle soup corners", &corners)?;
        let key = |p: DVec3| (p + DVec3::ZERO).to_array().map(f64::to_bits);
        let mut order: Vec<u32> = (0..corners.len() as u32).collect();
        order.sort_unstable_by_key(|&i| key(corners[i as usize]));
        let mut index = vec![0u32; corners.len()];
        let mut positions: Vec<DVec3> = Vec::new();
        for (k, &i) in order.iter().enumerate() {
            let p = corners[i as usize];
            if k == 0 || key(corners[order[k - 1] as usize]) != key(p) {
                positions.push(p);
            }
            index[i as usize] = positions.len() as u32 - 1;
        }
        let triangles = index.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
        Self::new(positions, triangles)
    }

    /// The mesh of a tessellation (of a surface or a triangular patch),
    /// with its normals and its parameters as texture coordinates.
    ///
    /// ```
    /// use casteljau::mesh::IndexedMesh;
    /// use casteljau::surface::{BezierPatch, tessellate::tessellate_grid};
    /// use glam::DVec3;
    /// let s = BezierPatch::new(vec![vec![DVec3::ZERO, DVec3::Y], vec![DVec3::X, DVec3::new(1.0, 1.0, 1.0)]])?;
    /// let m = IndexedMesh::from_surface_mesh(&tessellate_grid(&s, 4, 4)?)?;
    /// assert_eq!((m.positions().len(), m.triangles().len()), (25, 32));
    /// assert!(m.normals().is_some() && m.uvs().is_some());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`IndexedMesh::new`] and [`IndexedMesh::with_normals`].
    pub fn from_surface_mesh(m: &crate::surface::tessellate::SurfaceMesh) -> Result<Self> {
        Self::new(m.positions.clone(), m.triangles.clone())?
            .with_normals(m.normals.clone())?
            .with_uvs(m.uvs.clone())
    }

    /// The soup of the mesh's triangles.
    pub fn to_soup(&self) -> TriangleSoup {
        TriangleSoup {
            triangles: self
                .triangles
                .iter()
                .map(|t| t.map(|v| self.positions[v as usize]))
                .collect(),
        }
    }

    /// The mesh with per-vertex normals.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless there is one per vertex;
    /// [`Error::NonFinite`].
    pub fn with_normals(mut self, normals: Vec<DVec3>) -> Result<Self> {
        self.check_len("vertex normals", normals.len())?;
        crate::vector::check_finite("vertex normals", &normals)?;
        self.normals = Some(normals);
        Ok(self)
    }

    /// The mesh with per-vertex texture coordinates.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless there is one per vertex;
    /// [`Error::NonFinite`].
    pub fn with_uvs(mut self, uvs: Vec<DVec2>) -> Result<Self> {
        self.check_len("texture coordinates", uvs.len())?;
        crate::vector::check_finite("texture coordinates", &uvs)?;
        self.uvs = Some(uvs);
        Ok(self)
    }

    fn check_len(&self, what: &'static str, got: usize) -> Result<()> {
        if got != self.positions.len() {
            return Err(Error::LengthMismatch {
                what,
                expected: self.positions.len(),
                got,
            });
        }
        Ok(())
    }

    /// The vertices.
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// The triangles.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The per-vertex normals, if any.
    pub fn normals(&self) -> Option<&[DVec3]> {
        self.normals.as_deref()
    }

    /// The per-vertex texture coordinates, if any.
    pub fn uvs(&self) -> Option<&[DVec2]> {
        self.uvs.as_deref()
    }

    /// Every problem with the manifold conditions (lecture §10.1, Fig.
    /// 10.2), each with its elements. `O(F log F)`.
    pub fn validate(&self) -> MeshReport {
        let mut r = MeshReport::default();
        let mut skip = vec![false; self.triangles.len()];
        for (f, t) in self.triangles.iter().enumerate() {
            let [a, b, c] = t.map(|v| self.positions[v as usize]);
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || is_flat(a, b, c) {
                r.degenerate_faces.push(f as u32);
                skip[f] = true;
            }
        }
        // duplicates: equal sorted vertex triples
        let mut sorted: Vec<([u32; 3], u32)> = self
            .triangles
            .iter()
            .enumerate()
            .filter(|(f, _)| !skip[*f])
            .map(|(f, t)| {
                let mut s = *t;
                s.sort_unstable();
                (s, f as u32)
            })
            .collect();
        sorted.sort_unstable();
        for w in sorted.windows(2) {
            if w[0].0 == w[1].0 {
                r.duplicate_faces.push((w[1].1, w[0].1));
                skip[w[1].1 as usize] = true;
            }
        }
        r.duplicate_faces.sort_unstable();
        // edges: more than two faces, or two in the same direction
        let edges = sorted_edges(&self.triangles, &skip);
        let mut bad_edge = vec![false; self.triangles.len()];
        let mut i = 0;
        while i < edges.len() {
            let mut j = i + 1;
            while j < edges.len() && edges[j].0 == edges[i].0 {
                j += 1;
            }
            let edge = key_edge(edges[i].0);
            if j - i > 2 {
                r.non_manifold_edges.push((edge, j - i));
                for e in &edges[i..j] {
                    bad_edge[e.2 as usize] = true;
                }
            } else if j - i == 2 && edges[i].1 == edges[i + 1].1 {
                let from = edges[i].1;
                let to = if edge[0] == from { edge[1] } else { edge[0] };
                r.inconsistent_edges.push([from, to]);
            }
            i = j;
        }
        // vertices: the fans of each, by the faces' adjacency around it
        let mut incident: Vec<Vec<u32>> = vec![Vec::new(); self.positions.len()];
        let mut used = vec![false; self.positions.len()];
        for (f, t) in self.triangles.iter().enumerate() {
            for &v in t {
                used[v as usize] = true;
                if !skip[f] {
                    incident[v as usize].push(f as u32);
                }
            }
        }
        for (v, faces) in incident.iter().enumerate() {
            if !used[v] {
                r.unreferenced_vertices.push(v as u32);
                continue;
            }
            if faces.is_empty() || faces.iter().any(|f| bad_edge[*f as usize]) {
                continue;
            }
            if fans(&self.triangles, v as u32, faces) > 1 {
                r.non_manifold_vertices.push(v as u32);
            }
        }
        r
    }

    /// Whether the faces can be oriented consistently (lecture §10.1
    /// condition 4; a Möbius strip cannot), for a mesh without
    /// non-manifold edges.
    ///
    /// # Errors
    /// As [`IndexedMesh::oriented`] for the mesh's shape.
    pub fn is_orientable(&self) -> Result<bool> {
        match self.oriented() {
            Ok(_) => Ok(true),
            Err(Error::Mesh(MeshError::NotOrientable { .. })) => Ok(false),
            Err(e) => Err(e),
        }
    }

    /// The mesh with faces flipped so that every edge is run through in
    /// opposite directions by its two faces (a breadth-first walk from
    /// the first face of each component, which keeps its orientation),
    /// and the faces that were flipped.
    ///
    /// # Errors
    /// [`MeshError::NonManifoldEdge`] for an edge with more than two
    /// faces; [`MeshError::NotOrientable`] for a mesh that cannot be
    /// oriented (a Möbius strip).
    pub fn oriented(&self) -> Result<(Self, Vec<u32>)> {
        let skip = vec![false; self.triangles.len()];
        let edges = sorted_edges(&self.triangles, &skip);
        // the neighbours of each face across its edges
        let mut adj: Vec<Vec<(u32, bool)>> = vec![Vec::new(); self.triangles.len()];
        let mut i = 0;
        while i < edges.len() {
            let mut j = i + 1;
            while j < edges.len() && edges[j].0 == edges[i].0 {
                j += 1;
            }
            if j - i > 2 {
                return Err(MeshError::NonManifoldEdge {
                    edge: key_edge(edges[i].0),
                    faces: j - i,
                }
                .into());
            }
            if j - i == 2 {
                let (f, g) = (edges[i].2, edges[i + 1].2);
                // same direction: one of the two must be flipped
                let same = edges[i].1 == edges[i + 1].1;
                adj[f as usize].push((g, same));
                adj[g as usize].push((f, same));
            }
            i = j;
        }
        let mut flip: Vec<Option<bool>> = vec![None; self.triangles.len()];
        let mut queue = Vec::new();
        for start in 0..self.triangles.len() {
            if flip[start].is_some() {
                continue;
            }
            flip[start] = Some(false);
            queue.push(start as u32);
            while let Some(f) = queue.pop() {
                let ff = flip[f as usize].expect("set before it is queued");
                for &(g, same) in &adj[f as usize] {
                    let want = ff ^ same;
                    match flip[g as usize] {
                        None => {
                            flip[g as usize] = Some(want);
                            queue.push(g);
                        }
                        Some(x) if x != want => {
                            return Err(MeshError::NotOrientable { face: g }.into());
                        }
                        Some(_) => {}
                    }
                }
            }
        }
        let mut out = self.clone();
        let mut flipped = Vec::new();
        for (f, t) in out.triangles.iter_mut().enumerate() {
            if flip[f] == Some(true) {
                t.swap(1, 2);
                flipped.push(f as u32);
            }
        }
        Ok((out, flipped))
    }

    /// The mesh without its degenerate faces (a repeated vertex or no
    /// area), and those faces.
    pub fn without_degenerate_faces(&self) -> (Self, Vec<u32>) {
        let r = self.validate();
        (self.without_faces(&r.degenerate_faces), r.degenerate_faces)
    }

    /// The mesh without faces that repeat an earlier face's vertices, and
    /// those faces.
    pub fn without_duplicate_faces(&self) -> (Self, Vec<u32>) {
        let dup: Vec<u32> = self
            .validate()
            .duplicate_faces
            .iter()
            .map(|d| d.0)
            .collect();
        (self.without_faces(&dup), dup)
    }

    fn without_faces(&self, faces: &[u32]) -> Self {
        let mut drop = vec![false; self.triangles.len()];
        for f in faces {
            drop[*f as usize] = true;
        }
        let mut out = self.clone();
        out.triangles = self
            .triangles
            .iter()
            .enumerate()
            .filter(|(f, _)| !drop[*f])
            .map(|(_, t)| *t)
            .collect();
        out
    }

    /// The mesh without vertices of no face (the others renumbered in
    /// order), and the old index of each vertex kept.
    pub fn without_unreferenced_vertices(&self) -> (Self, Vec<u32>) {
        let mut used = vec![false; self.positions.len()];
        for t in &self.triangles {
            for v in t {
                used[*v as usize] = true;
            }
        }
        let kept: Vec<u32> = (0..self.positions.len() as u32)
            .filter(|v| used[*v as usize])
            .collect();
        let mut new = vec![NONE; self.positions.len()];
        for (k, v) in kept.iter().enumerate() {
            new[*v as usize] = k as u32;
        }
        let pick = |k: &u32| *k as usize;
        let out = IndexedMesh {
            positions: kept.iter().map(|v| self.positions[pick(v)]).collect(),
            triangles: self
                .triangles
                .iter()
                .map(|t| t.map(|v| new[v as usize]))
                .collect(),
            normals: self
                .normals
                .as_ref()
                .map(|n| kept.iter().map(|v| n[pick(v)]).collect()),
            uvs: self
                .uvs
                .as_ref()
                .map(|n| kept.iter().map(|v| n[pick(v)]).collect()),
        };
        (out, kept)
    }

    /// The mesh with every non-manifold vertex split into one vertex per
    /// fan (the first fan keeps the index, the others get new vertices at
    /// the same place, with its attributes), and the vertices that were
    /// split. Faces on non-manifold edges are left as they are.
    pub fn with_split_vertices(&self) -> (Self, Vec<u32>) {
        let r = self.validate();
        let mut out = self.clone();
        for &v in &r.non_manifold_vertices {
            let faces: Vec<u32> = (0..self.triangles.len() as u32)
                .filter(|f| self.triangles[*f as usize].contains(&v))
                .filter(|f| !r.degenerate_faces.contains(f))
                .collect();
            for (k, fan) in fan_groups(&self.triangles, v, &faces)
                .into_iter()
                .enumerate()
            {
                if k == 0 {
                    continue;
                }
                let nv = out.positions.len() as u32;
                out.positions.push(self.positions[v as usize]);
                if let Some(n) = out.normals.as_mut() {
                    n.push(n[v as usize]);
                }
                if let Some(u) = out.uvs.as_mut() {
                    u.push(u[v as usize]);
                }
                for f in fan {
                    for x in out.triangles[f as usize].iter_mut() {
                        if *x == v {
                            *x = nv;
                        }
                    }
                }
            }
        }
        (out, r.non_manifold_vertices)
    }
}

/// The faces of `faces` (all holding `v`) grouped into fans: two faces
/// are in one fan when they share an edge through `v`.
fn fan_groups(triangles: &[[u32; 3]], v: u32, faces: &[u32]) -> Vec<Vec<u32>> {
    // the other two vertices of each face
    let others = |f: u32| -> [u32; 2] {
        let t = triangles[f as usize];
        let k = t.iter().position(|x| *x == v).expect("the face holds v");
        [t[(k + 1) % 3], t[(k + 2) % 3]]
    };
    let mut group = vec![usize::MAX; faces.len()];
    let mut groups: Vec<Vec<u32>> = Vec::new();
    for s in 0..faces.len() {
        if group[s] != usize::MAX {
            continue;
        }
        let g = groups.len();
        groups.push(Vec::new());
        group[s] = g;
        let mut stack = vec![s];
        while let Some(i) = stack.pop() {
            groups[g].push(faces[i]);
            let oi = others(faces[i]);
            for (j, &fj) in faces.iter().enumerate() {
                if group[j] == usize::MAX {
                    let oj = others(fj);
                    if oi.iter().any(|a| oj.contains(a)) {
                        group[j] = g;
                        stack.push(j);
                    }
                }
            }
        }
    }
    groups
}

/// The number of fans the faces `faces` around `v` make.
fn fans(triangles: &[[u32; 3]], v: u32, faces: &[u32]) -> usize {
    fan_groups(triangles, v, faces).len()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> IndexedMesh {
        IndexedMesh::new(
            vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
            vec![[0, 1, 2], [0, 2, 3]],
        )
        .unwrap()
    }

    #[test]
    fn a_soup_welds_into_shared_vertices_and_back() {
        let m = square();
        let soup = m.to_soup();
        assert_eq!(soup.triangles.len(), 2);
        let back = IndexedMesh::from_soup(&soup).unwrap();
        assert_eq!(back.positions().len(), 4);
        assert_eq!(back.to_soup(), soup);
        assert!(back.validate().is_manifold());
    }

    #[test]
    fn every_defect_is_reported_with_its_elements() {
        let p = vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::Y,
            DVec3::Z,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(0.5, -1.0, 0.3),
            DVec3::splat(5.0),
        ];
        // face 1 duplicates face 0; face 2 repeats a vertex; face 3 is
        // flat; faces 0, 4, 5 share edge (0, 1); vertex 6 is unused
        let t = vec![
            [0, 1, 2],
            [1, 2, 0],
            [0, 0, 3],
            [0, 1, 4],
            [1, 0, 3],
            [0, 1, 5],
        ];
        let r = IndexedMesh::new(p, t).unwrap().validate();
        assert_eq!(r.duplicate_faces, vec![(1, 0)]);
        assert_eq!(r.degenerate_faces, vec![2, 3]);
        assert_eq!(r.non_manifold_edges, vec![([0, 1], 3)]);
        assert_eq!(r.unreferenced_vertices, vec![6]);
        assert!(!r.is_manifold());
        assert_eq!(r.first_error(), Some(MeshError::DegenerateFace { face: 2 }));
        let (clean, dropped) = IndexedMesh::new(
            vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            vec![[0, 1, 1], [0, 1, 2]],
        )
        .unwrap()
        .without_degenerate_faces();
        assert_eq!((clean.triangles().len(), dropped), (1, vec![0]));
    }

    #[test]
    fn orientation_is_found_mended_and_refused_where_impossible() {
        // the square with its second face flipped
        let mut m = square();
        m.triangles[1] = [0, 3, 2];
        let r = m.validate();
        assert_eq!(r.inconsistent_edges.len(), 1);
        let (fixed, flipped) = m.oriented().unwrap();
        assert_eq!(flipped, vec![1]);
        assert!(fixed.validate().is_manifold());
        assert!(m.is_orientable().unwrap());
    }

    #[test]
    fn bad_input_is_refused() {
        assert!(matches!(
            IndexedMesh::new(vec![DVec3::ZERO], vec![[0, 1, 0]]),
            Err(Error::IndexOutOfRange { index: 1, .. })
        ));
        assert!(IndexedMesh::new(vec![DVec3::NAN], vec![]).is_err());
        assert!(square().with_uvs(vec![DVec2::ZERO]).is_err());
        assert!(square().with_normals(vec![DVec3::NAN; 4]).is_err());
        let soup = TriangleSoup {
            triangles: vec![[DVec3::ZERO, DVec3::X, DVec3::INFINITY]],
        };
        assert!(IndexedMesh::from_soup(&soup).is_err());
    }
}
