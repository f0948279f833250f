//! Queries of a half-edge mesh (lecture §10.1): k-rings, fans, border
//! loops, connected components, the Euler characteristic with genus and
//! borders (Thm. 10.1), normals, areas and the bounding box.

use alloc::vec;
use alloc::vec::Vec;
use glam::DVec3;

use super::halfedge::{FaceId, HalfEdgeMesh, HalfedgeId, VertexId};
use crate::curve::bezier::BoundingBox;

/// The fan of faces round a vertex (lecture §10.1 condition 3, Fig. 10.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fan {
    /// A closed fan: an inner vertex, valence = number of faces.
    Closed,
    /// An open fan: a border vertex, valence = number of faces + 1.
    Open,
}

/// The topology of a mesh (lecture Thm. 10.1: `V − E + F = 2(1 − G) − B`
/// for each connected component).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Topology {
    /// `V`.
    pub vertices: usize,
    /// `E`.
    pub edges: usize,
    /// `F`.
    pub faces: usize,
    /// `V − E + F`.
    pub euler: i64,
    /// The connected components.
    pub components: usize,
    /// `B`: the border loops.
    pub borders: usize,
    /// `G`: the sum of the components' genera.
    pub genus: usize,
}

/// The angle at `o` between `a − o` and `b − o`, by `atan2` (accurate
/// near 0 and π, where `acos` is not).
pub(crate) fn corner_angle(o: DVec3, a: DVec3, b: DVec3) -> f64 {
    let (u, v) = (a - o, b - o);
    crate::math::atan2(u.cross(v).length(), u.dot(v))
}

impl HalfEdgeMesh {
    /// The vertices at each distance `0 ..= k` from `v` along edges: the
    /// k-neighbourhood of lecture §10.1 (Fig. 10.1), layer by layer.
    pub fn k_ring(&self, v: VertexId, k: usize) -> Vec<Vec<VertexId>> {
        let mut seen = vec![false; self.vertex_count()];
        seen[v.0 as usize] = true;
        let mut layers = vec![vec![v]];
        for _ in 0..k {
            let mut next = Vec::new();
            for &u in layers.last().expect("one layer at least") {
                for w in self.neighbours(u) {
                    if !seen[w.0 as usize] {
                        seen[w.0 as usize] = true;
                        next.push(w);
                    }
                }
            }
            if next.is_empty() {
                break;
            }
            layers.push(next);
        }
        layers
    }

    /// The faces of the k-neighbourhood of `v`: those with a corner at
    /// distance below `k` (`k ≥ 1`; the 1-neighbourhood is the faces at
    /// `v`).
    pub fn k_ring_faces(&self, v: VertexId, k: usize) -> Vec<FaceId> {
        let mut seen = vec![false; self.face_count()];
        let mut out = Vec::new();
        for layer in self.k_ring(v, k.saturating_sub(1)) {
            for u in layer {
                for f in self.vertex_faces(u) {
                    if !seen[f.0 as usize] {
                        seen[f.0 as usize] = true;
                        out.push(f);
                    }
                }
            }
        }
        out
    }

    /// The fan round `v`.
    pub fn fan(&self, v: VertexId) -> Fan {
        if self.is_border_vertex(v) {
            Fan::Open
        } else {
            Fan::Closed
        }
    }

    /// The border half-edges (no face), each border edge once.
    pub fn border_halfedges(&self) -> impl Iterator<Item = HalfedgeId> + '_ {
        (3 * self.face_count()..self.halfedge_count()).map(|h| HalfedgeId(h as u32))
    }

    /// The border loops, each as its vertices in order (lecture §10.1
    /// condition 5: the border edges make closed polygons).
    pub fn border_loops(&self) -> Vec<Vec<VertexId>> {
        let mut seen = vec![false; self.halfedge_count()];
        let mut loops = Vec::new();
        for start in self.border_halfedges() {
            if seen[start.0 as usize] {
                continue;
            }
            let mut lp = Vec::new();
            let mut h = start;
            while !seen[h.0 as usize] {
                seen[h.0 as usize] = true;
                lp.push(self.from(h));
                h = self.next(h);
            }
            loops.push(lp);
        }
        loops
    }

    /// The connected components: their number and each face's component.
    pub fn components(&self) -> (usize, Vec<u32>) {
        let nf = self.face_count();
        let mut label = vec![u32::MAX; nf];
        let mut count = 0;
        let mut stack = Vec::new();
        for s in 0..nf {
            if label[s] != u32::MAX {
                continue;
            }
            label[s] = count;
            stack.push(FaceId(s as u32));
            while let Some(f) = stack.pop() {
                for g in self.face_neighbours(f).into_iter().flatten() {
                    if label[g.0 as usize] == u32::MAX {
                        label[g.0 as usize] = count;
                        stack.push(g);
                    }
                }
            }
            count += 1;
        }
        (count as usize, label)
    }

    /// `V − E + F` (lecture Thm. 10.1).
    pub fn euler_characteristic(&self) -> i64 {
        self.vertex_count() as i64 - self.edge_count() as i64 + self.face_count() as i64
    }

    /// The topology: counts, Euler characteristic, components, border
    /// loops and genus (each component's `G = (2 − χ − B)/2`, summed).
    /// `O(V + F)`.
    pub fn topology(&self) -> Topology {
        let (components, label) = self.components();
        let mut v = vec![0i64; components];
        let mut e = vec![0i64; components];
        let mut f = vec![0i64; components];
        let mut b = vec![0i64; components];
        for l in &label {
            f[*l as usize] += 1;
        }
        for x in 0..self.vertex_count() {
            let face = self
                .vertex_faces(VertexId(x as u32))
                .next()
                .expect("every vertex has a face");
            v[label[face.0 as usize] as usize] += 1;
        }
        for h in 0..self.halfedge_count() {
            let h = HalfedgeId(h as u32);
            let face = self.face(h).or(self.face(self.twin(h)));
            let c = label[face.expect("an edge has a face").0 as usize] as usize;
            if h < self.twin(h) {
                e[c] += 1;
            }
        }
        let loops = self.border_loops();
        for lp in &loops {
            let face = self
                .vertex_faces(lp[0])
                .next()
                .expect("a border vertex has a face");
            b[label[face.0 as usize] as usize] += 1;
        }
        let genus = (0..components)
            .map(|c| ((2 - (v[c] - e[c] + f[c]) - b[c]) / 2).max(0) as usize)
            .sum();
        Topology {
            vertices: self.vertex_count(),
            edges: self.edge_count(),
            faces: self.face_count(),
            euler: self.euler_characteristic(),
            components,
            borders: loops.len(),
            genus,
        }
    }

    /// The positions of the corners of `f`.
    pub fn face_points(&self, f: FaceId) -> [DVec3; 3] {
        self.face_vertices(f)
            .map(|v| self.positions()[v.0 as usize])
    }

    /// The unit normal of `f` (counter-clockwise corners face the viewer).
    pub fn face_normal(&self, f: FaceId) -> DVec3 {
        let [a, b, c] = self.face_points(f);
        (b - a).cross(c - a).normalize_or_zero()
    }

    /// The area of `f`.
    pub fn face_area(&self, f: FaceId) -> f64 {
        let [a, b, c] = self.face_points(f);
        0.5 * (b - a).cross(c - a).length()
    }

    /// The total area.
    pub fn area(&self) -> f64 {
        (0..self.face_count() as u32)
            .map(|f| self.face_area(FaceId(f)))
            .sum()
    }

    /// The unit normal at `v`: the faces' normals weighted by their angles
    /// at `v`.
    pub fn vertex_normal(&self, v: VertexId) -> DVec3 {
        let p = self.positions()[v.0 as usize];
        let mut n = DVec3::ZERO;
        for f in self.vertex_faces(v) {
            let corners = self.face_vertices(f);
            let k = corners.iter().position(|c| *c == v).expect("v is a corner");
            let a = self.positions()[corners[(k + 1) % 3].0 as usize];
            let b = self.positions()[corners[(k + 2) % 3].0 as usize];
            let angle = corner_angle(p, a, b);
            n += self.face_normal(f) * angle;
        }
        n.normalize_or_zero()
    }

    /// Every vertex normal (see [`HalfEdgeMesh::vertex_normal`]).
    pub fn vertex_normals(&self) -> Vec<DVec3> {
        (0..self.vertex_count() as u32)
            .map(|v| self.vertex_normal(VertexId(v)))
            .collect()
    }

    /// The box of the vertices.
    pub fn bounding_box(&self) -> BoundingBox<DVec3> {
        BoundingBox::of_points(self.positions()).expect("a mesh has vertices")
    }

    /// The mesh as an indexed face set.
    pub fn to_indexed(&self) -> super::IndexedMesh {
        let t = (0..self.face_count() as u32)
            .map(|f| self.face_vertices(FaceId(f)).map(|v| v.0))
            .collect();
        super::IndexedMesh::new(self.positions().to_vec(), t).expect("a valid mesh")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{IndexedMesh, shapes};

    fn he(m: &IndexedMesh) -> HalfEdgeMesh {
        HalfEdgeMesh::new(m).unwrap()
    }

    #[test]
    fn the_euler_characteristic_tells_the_shapes_apart() {
        // (mesh, χ, components, borders, genus)
        let cases = [
            (shapes::tetrahedron(), 2, 1, 0, 0),
            (shapes::icosphere(2), 2, 1, 0, 0),
            (shapes::torus(12, 8, 2.0, 0.5).unwrap(), 0, 1, 0, 1),
            (shapes::disc(4, 10).unwrap(), 1, 1, 1, 0),
            (shapes::cylinder(10, 3).unwrap(), 0, 1, 2, 0),
        ];
        for (m, chi, comp, borders, genus) in cases {
            let t = he(&m).topology();
            assert_eq!(
                (t.euler, t.components, t.borders, t.genus),
                (chi, comp, borders, genus),
                "{t:?}"
            );
            assert_eq!(t.euler, t.vertices as i64 - t.edges as i64 + t.faces as i64);
        }
        let t = he(&shapes::icosphere(2)).topology();
        assert_eq!((t.vertices, t.faces), (162, 320));
    }

    #[test]
    fn two_spheres_make_two_components_and_the_genus_adds_up() {
        let (a, b) = (shapes::torus(9, 6, 2.0, 0.5).unwrap(), shapes::icosphere(1));
        let n = a.positions().len() as u32;
        let mut p = a.positions().to_vec();
        p.extend(b.positions().iter().map(|q| *q + DVec3::splat(9.0)));
        let mut t = a.triangles().to_vec();
        t.extend(b.triangles().iter().map(|f| f.map(|v| v + n)));
        let t = he(&IndexedMesh::new(p, t).unwrap()).topology();
        assert_eq!((t.components, t.genus, t.euler), (2, 1, 2));
    }

    #[test]
    fn rings_fans_and_borders_of_a_disc() {
        let h = he(&shapes::disc(3, 8).unwrap());
        let rings = h.k_ring(VertexId(0), 3);
        assert_eq!(rings.iter().map(Vec::len).collect::<Vec<_>>(), [1, 8, 8, 8]);
        assert_eq!(h.k_ring_faces(VertexId(0), 1).len(), 8);
        assert_eq!(h.fan(VertexId(0)), Fan::Closed);
        let loops = h.border_loops();
        assert_eq!(loops.len(), 1);
        assert_eq!(loops[0].len(), 8);
        assert!(loops[0].iter().all(|v| h.fan(*v) == Fan::Open));
        // consecutive border vertices share a border edge
        for w in loops[0].windows(2) {
            assert!(h.neighbours(w[0]).any(|n| n == w[1]));
        }
        // a flat disc: normals up, area below π
        for v in 0..h.vertex_count() as u32 {
            assert!((h.vertex_normal(VertexId(v)) - DVec3::Z).length() < 1e-12);
        }
        let a = h.area();
        assert!(a < core::f64::consts::PI && a > 2.8);
        let b = h.bounding_box();
        assert!(b.max.x <= 1.0 && b.max.x > 0.9 && b.max.z == 0.0 && b.min.z == 0.0);
    }

    #[test]
    fn the_tetrahedrons_normals_point_outwards() {
        // lecture §10.1: (−4, 4, 4), (4, −4, 4), (4, 4, −4), (−4, −4, −4)
        let h = he(&shapes::tetrahedron());
        let want = [
            DVec3::new(-1.0, 1.0, 1.0),
            DVec3::new(1.0, -1.0, 1.0),
            DVec3::new(1.0, 1.0, -1.0),
            DVec3::new(-1.0, -1.0, -1.0),
        ];
        for (f, w) in want.iter().enumerate() {
            assert!((h.face_normal(FaceId(f as u32)) - w.normalize()).length() < 1e-15);
        }
        // the vertex normals point away from the centre
        for v in 0..4 {
            let p = h.positions()[v as usize];
            assert!((h.vertex_normal(VertexId(v)) - p.normalize()).length() < 1e-12);
        }
        assert_eq!(h.to_indexed(), shapes::tetrahedron());
    }

    #[test]
    fn the_mobius_strip_is_refused_and_not_orientable() {
        let m = shapes::mobius(10).unwrap();
        assert!(!m.is_orientable().unwrap());
        assert!(!m.validate().inconsistent_edges.is_empty());
        assert!(HalfEdgeMesh::new(&m).is_err());
        assert!(matches!(
            m.oriented(),
            Err(crate::Error::Mesh(crate::MeshError::NotOrientable { .. }))
        ));
        // a bow-tie is split into two fans on request
        let b = shapes::bowtie();
        assert_eq!(b.validate().non_manifold_vertices, vec![0]);
        let (fixed, split) = b.with_split_vertices();
        assert_eq!(split, vec![0]);
        assert_eq!(fixed.positions().len(), 6);
        assert_eq!(he(&fixed).topology().components, 2);
    }
}
