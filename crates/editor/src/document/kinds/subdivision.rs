//! The subdivision surface of a triangle mesh (lecture ch. 11): the
//! scheme (Loop with either β, or the modified butterfly), the number of
//! steps, the projection onto Loop's limit surface, and the creases and
//! corners the user tags. The mesh stays the control mesh: its vertices
//! are dragged, the surface follows.
//!
//! Beside the surface it answers the questions of the lecture's figures:
//! the stencil of a vertex (even) or an edge (odd) with its weights, and
//! the spectrum of a vertex's subdivision matrix with the C¹ test and the
//! limit mask (§11.3).

use casteljau::glam::DVec3;
use casteljau::mesh::subdiv::analysis::{Spectrum, local_matrix, ring_matrix};
use casteljau::mesh::subdiv::limit::{limit_normals, project_to_limit};
use casteljau::mesh::subdiv::{
    Creases, LoopBeta, Options, Scheme, Sharpness, VertexRule, subdivide,
};
use casteljau::mesh::{HalfEdgeMesh, HalfedgeId, VertexId};
use serde::{Deserialize, Serialize};

/// The steps the editor makes at most.
pub const MAX_LEVELS: usize = 5;

/// The most faces the editor subdivides to.
pub const MAX_FACES: usize = 600_000;

/// The scheme, by name in files.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SchemeChoice {
    /// Loop with Warren's β.
    #[default]
    LoopWarren,
    /// Loop with Loop's own β.
    LoopLoop,
    /// The modified butterfly (interpolating).
    Butterfly,
}

impl SchemeChoice {
    /// Every scheme, in menu order.
    pub const ALL: [SchemeChoice; 3] = [
        SchemeChoice::LoopWarren,
        SchemeChoice::LoopLoop,
        SchemeChoice::Butterfly,
    ];

    /// Its name.
    pub fn label(self) -> &'static str {
        match self {
            SchemeChoice::LoopWarren => "Loop, Warren's β = 3/(8n)",
            SchemeChoice::LoopLoop => "Loop, Loop's β",
            SchemeChoice::Butterfly => "modified butterfly (interpolating)",
        }
    }

    /// The core's scheme.
    pub fn scheme(self) -> Scheme {
        match self {
            SchemeChoice::LoopWarren => Scheme::Loop(LoopBeta::Warren),
            SchemeChoice::LoopLoop => Scheme::Loop(LoopBeta::Loop),
            SchemeChoice::Butterfly => Scheme::BUTTERFLY,
        }
    }

    /// Loop's β, for Loop.
    pub fn beta(self) -> Option<LoopBeta> {
        match self.scheme() {
            Scheme::Loop(b) => Some(b),
            Scheme::Butterfly { .. } => None,
        }
    }
}

/// How a mesh is subdivided for display.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Subdivision {
    /// The scheme.
    #[serde(default)]
    pub scheme: SchemeChoice,
    /// The steps (0: the mesh itself).
    #[serde(default)]
    pub levels: usize,
    /// Move the refined mesh onto Loop's limit surface (with the limit
    /// normals).
    #[serde(default)]
    pub limit: bool,
    /// Sharp edges, by their vertices.
    #[serde(default)]
    pub creases: Vec<[u32; 2]>,
    /// Corner vertices.
    #[serde(default)]
    pub corners: Vec<u32>,
}

/// A refined mesh to draw: its positions, unit normals and triangles.
#[derive(Clone, Debug)]
pub struct Refined {
    /// The mesh.
    pub mesh: HalfEdgeMesh,
    /// A unit normal per vertex.
    pub normals: Vec<DVec3>,
}

/// A stencil to show: its kind and its vertices with their weights.
#[derive(Clone, Debug, PartialEq)]
pub struct StencilView {
    /// What it is, in words.
    pub title: String,
    /// The vertices and weights, each vertex once.
    pub weights: Vec<(VertexId, f64)>,
}

/// The analysis of a vertex's subdivision matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexAnalysis {
    /// What the matrix is of.
    pub title: String,
    /// Its size.
    pub size: usize,
    /// The spectrum.
    pub spectrum: Spectrum,
    /// Whether `λ1 = 1 > λ2 = λ3 > |λ4|`.
    pub c1: bool,
    /// The limit mask over the vertex and its neighbours, where the matrix
    /// is over the 1-ring (Loop).
    pub limit_mask: Option<Vec<(VertexId, f64)>>,
}

impl Subdivision {
    /// Whether anything is shown beyond the mesh itself.
    pub fn is_on(&self) -> bool {
        self.levels > 0 || self.limit_applies()
    }

    /// Whether the projection onto the limit applies (Loop only).
    pub fn limit_applies(&self) -> bool {
        self.limit && self.scheme.beta().is_some()
    }

    /// The user's tags.
    pub fn tags(&self) -> Creases {
        Creases {
            edges: self.creases.clone(),
            corners: self.corners.clone(),
        }
    }

    /// The settings with the crease on edge `[a, b]` tagged or untagged.
    pub fn toggled_crease(&self, [a, b]: [u32; 2]) -> Self {
        let mut s = self.clone();
        let before = s.creases.len();
        s.creases.retain(|e| *e != [a, b] && *e != [b, a]);
        if s.creases.len() == before {
            s.creases.push([a.min(b), a.max(b)]);
        }
        s
    }

    /// The settings with vertex `v` tagged or untagged as a corner.
    pub fn toggled_corner(&self, v: u32) -> Self {
        let mut s = self.clone();
        let before = s.corners.len();
        s.corners.retain(|c| *c != v);
        if s.corners.len() == before {
            s.corners.push(v);
        }
        s
    }

    /// The tags resolved on `h` (tags `h` does not have are dropped).
    pub fn sharpness(&self, h: &HalfEdgeMesh) -> Sharpness {
        self.tags().resolve(h).unwrap_or_else(|_| {
            let edges = self
                .creases
                .iter()
                .filter(|e| {
                    Creases {
                        edges: vec![**e],
                        corners: vec![],
                    }
                    .resolve(h)
                    .is_ok()
                })
                .copied()
                .collect();
            let nv = h.vertex_count() as u32;
            let corners = self.corners.iter().filter(|c| **c < nv).copied().collect();
            Creases { edges, corners }.resolve(h).unwrap_or_default()
        })
    }

    /// The refined mesh of `h`, or why there is none (too many faces).
    pub fn refine(&self, h: &HalfEdgeMesh) -> Result<Refined, String> {
        let levels = self.levels.min(MAX_LEVELS);
        let faces = h.face_count().saturating_mul(1 << (2 * levels));
        if faces > MAX_FACES {
            return Err(format!(
                "{levels} levels would make {faces} faces; the editor draws at most {MAX_FACES}"
            ));
        }
        let sharp = self.sharpness(h);
        let o = Options {
            scheme: self.scheme.scheme(),
            levels,
            creases: sharp.to_creases(h),
            ..Options::default()
        };
        let r = subdivide(h, None, &o).map_err(|e| e.to_string())?;
        match self.scheme.beta().filter(|_| self.limit) {
            Some(beta) => {
                let normals =
                    limit_normals(&r.mesh, &r.sharpness, beta).map_err(|e| e.to_string())?;
                let mesh =
                    project_to_limit(&r.mesh, &r.sharpness, beta).map_err(|e| e.to_string())?;
                Ok(Refined { mesh, normals })
            }
            None => Ok(Refined {
                normals: r.mesh.vertex_normals(),
                mesh: r.mesh,
            }),
        }
    }

    /// The even stencil of vertex `v` of `h`.
    pub fn vertex_stencil(&self, h: &HalfEdgeMesh, v: VertexId) -> Option<StencilView> {
        let sharp = self.sharpness(h);
        let mut s = Vec::new();
        self.scheme
            .scheme()
            .even_stencil(h, &sharp, v, &mut s)
            .ok()?;
        let rule = match sharp.rule(h, v) {
            VertexRule::Smooth => "smooth",
            VertexRule::Dart => "dart (one sharp edge)",
            VertexRule::Crease => "crease or border",
            VertexRule::Corner => "corner",
        };
        Some(StencilView {
            title: format!(
                "even stencil of vertex {} ({rule}, valence {})",
                v.0,
                h.valence(v)
            ),
            weights: merged(s),
        })
    }

    /// The odd stencil of the edge `[a, b]` of `h`.
    pub fn edge_stencil(&self, h: &HalfEdgeMesh, [a, b]: [u32; 2]) -> Option<StencilView> {
        let e = edge(h, a, b)?;
        let sharp = self.sharpness(h);
        let mut s = Vec::new();
        self.scheme
            .scheme()
            .odd_stencil(h, &sharp, e, &mut s)
            .ok()?;
        let kind = if sharp.is_sharp(h, e) {
            "sharp"
        } else {
            "smooth"
        };
        Some(StencilView {
            title: format!("odd stencil of edge ({a}, {b}), {kind}"),
            weights: merged(s),
        })
    }

    /// The spectrum of the subdivision matrix at vertex `v` of `h`: over
    /// its 1-ring for Loop; for the butterfly, whose stencils reach
    /// further, over two rings of a model neighbourhood of its valence.
    pub fn analysis(&self, h: &HalfEdgeMesh, v: VertexId) -> Option<VertexAnalysis> {
        let sharp = self.sharpness(h);
        let scheme = self.scheme.scheme();
        match ring_matrix(h, &sharp, v, scheme) {
            Ok((m, ids)) => {
                let spectrum = Spectrum::of(&m).ok()?;
                let limit_mask = spectrum
                    .limit_mask(&m)
                    .ok()
                    .map(|l| ids.iter().copied().zip(l).collect());
                Some(VertexAnalysis {
                    title: format!("the subdivision matrix over the 1-ring of vertex {}", v.0),
                    size: m.rows(),
                    c1: spectrum.is_c1(),
                    spectrum,
                    limit_mask,
                })
            }
            Err(_) => {
                let border = h.is_border_vertex(v);
                let k = h.valence(v) - usize::from(border);
                let l = local_matrix(scheme, k, border, 2).ok()?;
                let spectrum = Spectrum::of(&l.matrix).ok()?;
                Some(VertexAnalysis {
                    title: format!(
                        "the subdivision matrix over 2 rings round a {} vertex of valence {} (others regular)",
                        if border { "border" } else { "inner" },
                        h.valence(v)
                    ),
                    size: l.matrix.rows(),
                    c1: spectrum.is_c1(),
                    spectrum,
                    limit_mask: None,
                })
            }
        }
    }
}

/// `w` as a fraction with a denominator up to 96 where it is one (to
/// rounding), else with four decimals.
pub fn fraction(w: f64) -> String {
    if w == 0.0 {
        return "0".into();
    }
    for d in 1..=96u32 {
        let n = w * f64::from(d);
        if (n - n.round()).abs() < 1e-9 {
            let n = n.round() as i64;
            return if d == 1 {
                n.to_string()
            } else {
                format!("{n}/{d}")
            };
        }
    }
    format!("{w:.4}")
}

/// The half-edge from `a` to `b`.
pub fn edge(h: &HalfEdgeMesh, a: u32, b: u32) -> Option<HalfedgeId> {
    h.halfedge_between(VertexId(a), VertexId(b))
}

/// A stencil with each vertex once (the butterfly's ghost points add to
/// real vertices), in first-seen order.
fn merged(s: Vec<(VertexId, f64)>) -> Vec<(VertexId, f64)> {
    let mut out: Vec<(VertexId, f64)> = Vec::with_capacity(s.len());
    for (v, w) in s {
        match out.iter_mut().find(|x| x.0 == v) {
            Some(x) => x.1 += w,
            None => out.push((v, w)),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use casteljau::mesh::shapes;

    #[test]
    fn weights_read_as_fractions() {
        assert_eq!(fraction(0.375), "3/8");
        assert_eq!(fraction(-1.0 / 16.0), "-1/16");
        assert_eq!(fraction(1.0), "1");
        assert_eq!(fraction(0.0), "0");
        assert_eq!(fraction(1.0 / 12.0), "1/12");
        assert_eq!(fraction(0.030_901_699_4), "0.0309");
    }

    #[test]
    fn settings_refine_stencils_and_spectra() {
        let h = HalfEdgeMesh::new(&shapes::icosphere(0)).unwrap();
        let mut s = Subdivision {
            levels: 2,
            ..Subdivision::default()
        };
        assert!(s.is_on());
        let r = s.refine(&h).unwrap();
        assert_eq!(r.mesh.face_count(), 320);
        assert_eq!(r.normals.len(), r.mesh.vertex_count());
        s.limit = true;
        let lim = s.refine(&h).unwrap();
        assert_ne!(lim.mesh.positions()[0], r.mesh.positions()[0]);
        let st = s.vertex_stencil(&h, VertexId(0)).unwrap();
        assert_eq!(st.weights.len(), 6);
        assert!(st.title.contains("smooth"));
        let ring: Vec<u32> = h.neighbours(VertexId(0)).map(|v| v.0).collect();
        let e = s.edge_stencil(&h, [0, ring[0]]).unwrap();
        assert_eq!(e.weights.iter().map(|x| x.1).sum::<f64>(), 1.0);
        let a = s.analysis(&h, VertexId(0)).unwrap();
        assert!(a.c1 && a.size == 6);
        assert!(a.limit_mask.is_some());
        // a crease toggles on and off
        let c = s.toggled_crease([ring[0], 0]);
        assert_eq!(c.creases, [[0, ring[0]]]);
        assert!(
            c.edge_stencil(&h, [0, ring[0]])
                .unwrap()
                .title
                .contains("sharp")
        );
        assert!(c.toggled_crease([0, ring[0]]).creases.is_empty());
        assert_eq!(
            s.toggled_corner(3).toggled_corner(3).corners,
            Vec::<u32>::new()
        );
        // the butterfly: model matrices over 2 rings, no projection
        let b = Subdivision {
            scheme: SchemeChoice::Butterfly,
            levels: 1,
            limit: true,
            ..Subdivision::default()
        };
        assert!(!b.limit_applies());
        let a = b.analysis(&h, VertexId(0)).unwrap();
        assert!(a.c1 && a.size == 16 && a.limit_mask.is_none());
        // too many faces are refused with the count
        let big = Subdivision {
            levels: 5,
            ..Subdivision::default()
        };
        let many = HalfEdgeMesh::new(&shapes::icosphere(3)).unwrap();
        assert!(big.refine(&many).unwrap_err().contains("faces"));
        // tags the mesh does not have are dropped, not fatal
        let stale = Subdivision {
            creases: vec![[0, 999]],
            corners: vec![999],
            levels: 1,
            ..Subdivision::default()
        };
        assert!(stale.refine(&h).is_ok());
        assert!(edge(&h, 0, 999).is_none());
    }
}
