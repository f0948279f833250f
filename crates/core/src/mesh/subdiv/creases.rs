//! Sharp creases and corners tagged by the user, beyond the text (H.
//! Hoppe, T. DeRose, T. Duchamp et al., *Piecewise smooth surface
//! reconstruction*, SIGGRAPH 1994, §3: smooth, dart, crease and corner
//! vertices; smooth and sharp edges).
//!
//! A tagged edge, like a border edge, is *sharp*: the stencils treat it
//! as a border, so the limit surface has a crease along it, the subdivided
//! crease following the border curve rules (cubic B-spline for Loop, the
//! four-point rule for the butterfly). A vertex is classified by the sharp
//! edges it has ([`VertexRule`]); a tagged corner stays where it is.

use alloc::vec::Vec;

use super::super::{HalfEdgeMesh, HalfedgeId, VertexId};
use super::split::{first_half, second_half};
use crate::error::{Error, MeshError, Result};

/// Creases and corners named by vertex indices: the user's tags of a mesh.
///
/// ```
/// use casteljau::mesh::subdiv::{Creases, VertexRule};
/// use casteljau::mesh::{HalfEdgeMesh, VertexId, shapes};
/// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
/// let ring: Vec<u32> = ico.neighbours(VertexId(0)).map(|v| v.0).collect();
/// let c = Creases { edges: vec![[0, ring[0]], [ring[3], 0]], corners: vec![] };
/// let s = c.resolve(&ico)?;
/// assert_eq!(s.rule(&ico, VertexId(0)), VertexRule::Crease);
/// assert_eq!(s.rule(&ico, VertexId(ring[0])), VertexRule::Dart);
/// assert_eq!(s.rule(&ico, VertexId(ring[1])), VertexRule::Smooth);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Creases {
    /// Sharp edges, by their two vertices (either order).
    pub edges: Vec<[u32; 2]>,
    /// Corner vertices, kept fixed.
    pub corners: Vec<u32>,
}

/// How the even rule treats a vertex, by the number of sharp edges at it
/// (border edges included).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexRule {
    /// No sharp edge: the smooth rule.
    Smooth,
    /// One sharp edge ending here: the smooth rule too (Hoppe et al.'s
    /// dart).
    Dart,
    /// Two sharp edges: the rule along them (a border or crease curve).
    Crease,
    /// Three or more sharp edges, or tagged: the vertex stays.
    Corner,
}

impl Creases {
    /// No creases, no corners.
    pub fn new() -> Self {
        Creases::default()
    }

    /// The waist of a mesh between two poles: vertex 0 and the vertex
    /// farthest from it; the edges from a neighbour of the one to a
    /// neighbour of the other (on an icosahedron, the zigzag of ten edges
    /// round its middle). Empty where the two rings share no edge.
    ///
    /// ```
    /// use casteljau::mesh::subdiv::{Creases, VertexRule};
    /// use casteljau::mesh::{HalfEdgeMesh, VertexId, shapes};
    /// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
    /// let w = Creases::waist(&ico);
    /// assert_eq!(w.edges.len(), 10);
    /// let s = w.resolve(&ico)?;
    /// let creased = (0..12).filter(|v| s.rule(&ico, VertexId(*v)) == VertexRule::Crease);
    /// assert_eq!(creased.count(), 10);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn waist(h: &HalfEdgeMesh) -> Creases {
        let p = h.positions();
        let a = VertexId(0);
        let Some(b) = (0..h.vertex_count() as u32).map(VertexId).max_by(|x, y| {
            let d = |v: &VertexId| (p[v.0 as usize] - p[0]).length_squared();
            d(x).total_cmp(&d(y))
        }) else {
            return Creases::new();
        };
        let ra: Vec<VertexId> = h.neighbours(a).collect();
        let rb: Vec<VertexId> = h.neighbours(b).collect();
        let edges = (0..h.halfedge_count() as u32)
            .map(HalfedgeId)
            .filter(|e| *e < h.twin(*e))
            .map(|e| (h.from(e), h.to(e)))
            .filter(|(u, w)| {
                (ra.contains(u) && rb.contains(w)) || (ra.contains(w) && rb.contains(u))
            })
            .map(|(u, w)| [u.0, w.0])
            .collect();
        Creases {
            edges,
            corners: Vec::new(),
        }
    }

    /// Whether nothing is tagged.
    pub fn is_empty(&self) -> bool {
        self.edges.is_empty() && self.corners.is_empty()
    }

    /// The tags on the half-edges and vertices of `h`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a vertex `h` does not have;
    /// [`MeshError::NotAnEdge`] for two vertices no edge joins.
    pub fn resolve(&self, h: &HalfEdgeMesh) -> Result<Sharpness> {
        let nv = h.vertex_count();
        let check = |v: u32| {
            if (v as usize) < nv {
                Ok(VertexId(v))
            } else {
                Err(Error::IndexOutOfRange {
                    what: "crease vertex",
                    index: v as usize,
                    len: nv,
                })
            }
        };
        let mut s = Sharpness::none();
        if !self.edges.is_empty() {
            s.sharp = alloc::vec![false; h.halfedge_count()];
        }
        for &[a, b] in &self.edges {
            let (va, vb) = (check(a)?, check(b)?);
            let e = h
                .halfedge_between(va, vb)
                .ok_or(MeshError::NotAnEdge { edge: [a, b] })?;
            s.sharp[e.0 as usize] = true;
            s.sharp[h.twin(e).0 as usize] = true;
        }
        if !self.corners.is_empty() {
            s.corner = alloc::vec![false; nv];
        }
        for &v in &self.corners {
            s.corner[check(v)?.0 as usize] = true;
        }
        Ok(s)
    }
}

/// Creases and corners resolved on one mesh ([`Creases::resolve`]): what
/// the stencils read.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Sharpness {
    /// Per half-edge, both of an edge: tagged sharp (empty: none).
    sharp: Vec<bool>,
    /// Per vertex: tagged corner (empty: none).
    corner: Vec<bool>,
}

impl Sharpness {
    /// Nothing tagged: only border edges are sharp.
    pub fn none() -> Self {
        Sharpness::default()
    }

    /// Whether the edge of `e` is sharp: on the border or tagged.
    #[inline]
    pub fn is_sharp(&self, h: &HalfEdgeMesh, e: HalfedgeId) -> bool {
        h.is_border_halfedge(e)
            || h.is_border_halfedge(h.twin(e))
            || self.sharp.get(e.0 as usize).copied().unwrap_or(false)
    }

    /// Whether `v` is tagged as a corner.
    #[inline]
    pub fn is_corner(&self, v: VertexId) -> bool {
        self.corner.get(v.0 as usize).copied().unwrap_or(false)
    }

    /// The rule for `v`, and its first two sharp neighbours (in the order
    /// of [`HalfEdgeMesh::outgoing`]), and its valence.
    #[inline]
    pub(crate) fn classify(
        &self,
        h: &HalfEdgeMesh,
        v: VertexId,
    ) -> (VertexRule, [VertexId; 2], usize) {
        self.classify_with(h, v, |_| {})
    }

    /// [`Sharpness::classify`], each neighbour passed to `each` on the
    /// way.
    #[inline]
    pub(crate) fn classify_with(
        &self,
        h: &HalfEdgeMesh,
        v: VertexId,
        mut each: impl FnMut(VertexId),
    ) -> (VertexRule, [VertexId; 2], usize) {
        let (mut n, mut s) = (0, 0);
        let mut two = [v; 2];
        for e in h.outgoing(v) {
            n += 1;
            each(h.to(e));
            if self.is_sharp(h, e) {
                if s < 2 {
                    two[s] = h.to(e);
                }
                s += 1;
            }
        }
        let rule = match s {
            _ if self.is_corner(v) => VertexRule::Corner,
            0 => VertexRule::Smooth,
            1 => VertexRule::Dart,
            2 => VertexRule::Crease,
            _ => VertexRule::Corner,
        };
        (rule, two, n)
    }

    /// How the even rule treats `v`.
    pub fn rule(&self, h: &HalfEdgeMesh, v: VertexId) -> VertexRule {
        self.classify(h, v).0
    }

    /// The tags carried to the 1-to-4 split of `h`: each sharp edge's two
    /// halves are sharp, the corners stay corners.
    pub(crate) fn refined(&self, h: &HalfEdgeMesh, vertices: usize) -> Sharpness {
        let nf = h.face_count() as u32;
        let mut out = Sharpness::none();
        if !self.sharp.is_empty() {
            let nb = h.halfedge_count() - 3 * h.face_count();
            out.sharp = alloc::vec![false; 12 * h.face_count() + 2 * nb];
            for (g, _) in self.sharp.iter().enumerate().filter(|x| *x.1) {
                let g = g as u32;
                out.sharp[first_half(g, nf) as usize] = true;
                out.sharp[second_half(g, nf) as usize] = true;
            }
        }
        if !self.corner.is_empty() {
            out.corner = self.corner.clone();
            out.corner.resize(vertices, false);
        }
        out
    }

    /// The tags as vertex indices again (each tagged edge once, border
    /// edges only where tagged).
    pub fn to_creases(&self, h: &HalfEdgeMesh) -> Creases {
        let edges = (0..self.sharp.len() as u32)
            .map(HalfedgeId)
            .filter(|e| self.sharp[e.0 as usize] && *e < h.twin(*e))
            .map(|e| [h.from(e).0, h.to(e).0])
            .collect();
        let corners = (0..self.corner.len() as u32)
            .filter(|v| self.corner[*v as usize])
            .collect();
        Creases { edges, corners }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;

    #[test]
    fn tags_resolve_refine_and_come_back() {
        let h = HalfEdgeMesh::new(&shapes::icosphere(0)).unwrap();
        let n0: Vec<u32> = h.neighbours(VertexId(0)).map(|v| v.0).collect();
        let c = Creases {
            edges: vec![[0, n0[0]], [n0[2], 0], [0, n0[3]]],
            corners: vec![7],
        };
        let s = c.resolve(&h).unwrap();
        assert_eq!(s.rule(&h, VertexId(0)), VertexRule::Corner);
        assert_eq!(s.rule(&h, VertexId(n0[0])), VertexRule::Dart);
        assert_eq!(s.rule(&h, VertexId(7)), VertexRule::Corner);
        let back = s.to_creases(&h);
        assert_eq!(back.edges.len(), 3);
        assert_eq!(back.corners, [7]);
        let e = super::super::split::Edges::new(&h);
        let fine = s.refined(&h, h.vertex_count() + e.first.len());
        let tagged = fine.sharp.iter().filter(|x| **x).count();
        assert_eq!(tagged, 12, "three edges, two halves, two half-edges each");
        assert!(fine.is_corner(VertexId(7)) && !fine.is_corner(VertexId(12)));
    }

    #[test]
    fn bad_tags_are_refused() {
        let h = HalfEdgeMesh::new(&shapes::icosphere(0)).unwrap();
        let far = (1..12)
            .find(|v| h.neighbours(VertexId(0)).all(|w| w.0 != *v))
            .unwrap();
        let c = Creases {
            edges: vec![[0, far]],
            corners: vec![],
        };
        assert_eq!(
            c.resolve(&h),
            Err(MeshError::NotAnEdge { edge: [0, far] }.into())
        );
        let c = Creases {
            edges: vec![],
            corners: vec![12],
        };
        assert!(matches!(c.resolve(&h), Err(Error::IndexOutOfRange { .. })));
        let c = Creases {
            edges: vec![[0, 99]],
            corners: vec![],
        };
        assert!(matches!(c.resolve(&h), Err(Error::IndexOutOfRange { .. })));
        assert!(Creases::new().is_empty());
    }
}
