//! A triangle mesh (lecture ch. 10): an indexed face set read from a file
//! or made, its half-edge connectivity and topology (Euler
//! characteristic, genus, borders), and its parametrization over the
//! plane (lecture §10.3) with the chosen border map and weights, all
//! derived on first use after each change.
//!
//! Its handles are its vertices (picked to read their valence and rings,
//! dragged to move them); the 3D view draws it shaded or as a wireframe,
//! its border loops, and, where the parametrization exists, a
//! checkerboard through it on request.

use std::sync::OnceLock;

use casteljau::glam::DVec3;
use casteljau::mesh::param::{BorderMap, Parametrization, Weights, parametrize};
use casteljau::mesh::{FaceId, HalfEdgeMesh, IndexedMesh, Topology, VertexId};
use serde::{Deserialize, Serialize};

use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};
use crate::document::kinds::subdivision::{Refined, Subdivision};

/// How the border of a mesh is placed for its parametrization.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Border {
    /// On a circle by chord length.
    #[default]
    Circle,
    /// On the unit square, its corners at the border vertices a quarter of
    /// the border's length apart.
    Square,
    /// Projected onto the border's least-squares plane.
    Projection,
}

impl Border {
    /// Every kind, in menu order.
    pub const ALL: [Border; 3] = [Border::Circle, Border::Square, Border::Projection];

    /// Its name.
    pub fn label(self) -> &'static str {
        match self {
            Border::Circle => "circle (chord length)",
            Border::Square => "square (4 corners)",
            Border::Projection => "least-squares plane",
        }
    }
}

/// The name of a weight kind.
pub fn weights_label(w: Weights) -> &'static str {
    match w {
        Weights::Uniform => "uniform (Tutte)",
        Weights::Centripetal => "centripetal",
        Weights::Chordal => "chordal",
        Weights::Harmonic => "harmonic (cotangent)",
        Weights::ShapePreserving => "shape-preserving (Floater)",
        Weights::MeanValue => "mean value",
    }
}

/// What is derived from the mesh.
#[derive(Debug)]
pub struct Derived {
    /// The half-edge mesh, or why there is none (the validation's first
    /// problem).
    pub halfedge: Result<HalfEdgeMesh, String>,
    /// The parametrization, or why there is none.
    pub param: Result<Parametrization, String>,
    /// The subdivision surface, where one is asked for, or why there is
    /// none.
    pub refined: Option<Result<Refined, String>>,
    shape: Shape3,
}

/// A named triangle mesh.
#[derive(Debug, Serialize, Deserialize)]
#[serde(try_from = "MeshData", into = "MeshData")]
pub struct MeshObject {
    /// The name shown in the object list.
    pub name: String,
    mesh: IndexedMesh,
    /// The weights of the parametrization.
    pub weights: Weights,
    /// The border map of the parametrization.
    pub border: Border,
    /// Colour the mesh by a checkerboard through its parametrization.
    pub checker: bool,
    /// The subdivision surface it controls.
    pub subdivision: Subdivision,
    derived: OnceLock<Derived>,
}

impl Clone for MeshObject {
    fn clone(&self) -> Self {
        MeshObject {
            name: self.name.clone(),
            mesh: self.mesh.clone(),
            weights: self.weights,
            border: self.border,
            checker: self.checker,
            subdivision: self.subdivision.clone(),
            derived: OnceLock::new(),
        }
    }
}

impl PartialEq for MeshObject {
    fn eq(&self, o: &Self) -> bool {
        (
            &self.name,
            &self.mesh,
            self.weights,
            self.border,
            self.checker,
            &self.subdivision,
        ) == (
            &o.name,
            &o.mesh,
            o.weights,
            o.border,
            o.checker,
            &o.subdivision,
        )
    }
}

/// The file form.
#[derive(Clone, Serialize, Deserialize)]
struct MeshData {
    name: String,
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
    #[serde(default)]
    weights: WeightsData,
    #[serde(default)]
    border: Border,
    #[serde(default)]
    checker: bool,
    #[serde(default)]
    subdivision: Subdivision,
}

/// The weights in files, by name.
#[derive(Clone, Copy, Default, Serialize, Deserialize)]
enum WeightsData {
    Uniform,
    Centripetal,
    Chordal,
    Harmonic,
    #[default]
    ShapePreserving,
    MeanValue,
}

impl From<WeightsData> for Weights {
    fn from(w: WeightsData) -> Self {
        match w {
            WeightsData::Uniform => Weights::Uniform,
            WeightsData::Centripetal => Weights::Centripetal,
            WeightsData::Chordal => Weights::Chordal,
            WeightsData::Harmonic => Weights::Harmonic,
            WeightsData::ShapePreserving => Weights::ShapePreserving,
            WeightsData::MeanValue => Weights::MeanValue,
        }
    }
}

impl From<Weights> for WeightsData {
    fn from(w: Weights) -> Self {
        match w {
            Weights::Uniform => WeightsData::Uniform,
            Weights::Centripetal => WeightsData::Centripetal,
            Weights::Chordal => WeightsData::Chordal,
            Weights::Harmonic => WeightsData::Harmonic,
            Weights::MeanValue => WeightsData::MeanValue,
            Weights::ShapePreserving => WeightsData::ShapePreserving,
        }
    }
}

impl TryFrom<MeshData> for MeshObject {
    type Error = Refused;
    fn try_from(d: MeshData) -> Result<Self, Refused> {
        let mut o = MeshObject::new(d.name, IndexedMesh::new(d.positions, d.triangles)?)?;
        o.weights = d.weights.into();
        o.border = d.border;
        o.checker = d.checker;
        o.subdivision = d.subdivision;
        Ok(o)
    }
}

impl From<MeshObject> for MeshData {
    fn from(o: MeshObject) -> Self {
        MeshData {
            positions: o.mesh.positions().to_vec(),
            triangles: o.mesh.triangles().to_vec(),
            weights: o.weights.into(),
            border: o.border,
            checker: o.checker,
            subdivision: o.subdivision,
            name: o.name,
        }
    }
}

/// A vertex's k-neighbourhood: its vertices ring by ring (the vertex
/// first) and the edges of its faces.
pub type Neighbourhood = (Vec<Vec<VertexId>>, Vec<[DVec3; 2]>);

/// The most edges the wireframe draws.
const MAX_WIRE_EDGES: usize = 150_000;

impl MeshObject {
    /// The mesh `mesh` (any indexed set: one that is not a manifold is
    /// shown with the reason, and has no topology or parametrization).
    ///
    /// # Errors
    /// [`Refused`] for a mesh without faces.
    pub fn new(name: impl Into<String>, mesh: IndexedMesh) -> Result<Self, Refused> {
        if mesh.triangles().is_empty() {
            return refuse("a mesh needs at least one triangle");
        }
        Ok(MeshObject {
            name: name.into(),
            mesh,
            weights: Weights::ShapePreserving,
            border: Border::Circle,
            checker: false,
            subdivision: Subdivision::default(),
            derived: OnceLock::new(),
        })
    }

    /// The indexed face set.
    pub fn mesh(&self) -> &IndexedMesh {
        &self.mesh
    }

    /// What is derived from it (built on first use).
    pub fn derived(&self) -> &Derived {
        self.derived.get_or_init(|| self.derive())
    }

    /// The topology, if the mesh is a manifold.
    pub fn topology(&self) -> Option<Topology> {
        self.derived()
            .halfedge
            .as_ref()
            .ok()
            .map(HalfEdgeMesh::topology)
    }

    fn border_map(&self, h: &HalfEdgeMesh) -> BorderMap {
        match self.border {
            Border::Circle => BorderMap::Circle,
            Border::Projection => BorderMap::Projection,
            Border::Square => {
                let lp = h.border_loops().into_iter().next().unwrap_or_default();
                let n = lp.len();
                BorderMap::Polygon((0..4).filter_map(|k| lp.get(k * n / 4).copied()).collect())
            }
        }
    }

    fn derive(&self) -> Derived {
        let report = self.mesh.validate();
        let halfedge = match report.first_error() {
            Some(e) => Err(format!("not a manifold: {}", casteljau::Error::from(e))),
            None => HalfEdgeMesh::new(&self.mesh).map_err(|e| e.to_string()),
        };
        let param = match &halfedge {
            Ok(h) => parametrize(h, &self.border_map(h), self.weights).map_err(|e| e.to_string()),
            Err(_) => Err("no parametrization without a manifold".into()),
        };
        let refined = match &halfedge {
            Ok(h) if self.subdivision.is_on() => Some(self.subdivision.refine(h)),
            _ => None,
        };
        let mut shape = self.make_shape(halfedge.as_ref().ok(), param.as_ref().ok());
        if let Some(Ok(r)) = &refined {
            // the surface replaces the mesh, which stays as its control
            // mesh (drawn as a net) and its handles
            shape.net = std::mem::take(&mut shape.wire);
            let p = r.mesh.positions();
            shape.triangle_colors.clear();
            shape.triangles = (0..r.mesh.face_count() as u32)
                .map(|f| {
                    r.mesh
                        .face_vertices(FaceId(f))
                        .map(|v| (p[v.0 as usize], r.normals[v.0 as usize]))
                })
                .collect();
        }
        if let Ok(h) = &halfedge {
            // the creases
            let pos = self.mesh.positions();
            let sharp = self.subdivision.sharpness(h);
            shape.sharp.extend(
                sharp
                    .to_creases(h)
                    .edges
                    .iter()
                    .map(|[a, b]| vec![pos[*a as usize], pos[*b as usize]]),
            );
        }
        Derived {
            halfedge,
            param,
            refined,
            shape,
        }
    }

    fn make_shape(&self, h: Option<&HalfEdgeMesh>, param: Option<&Parametrization>) -> Shape3 {
        let pos = self.mesh.positions();
        let normals = match h {
            Some(h) => h.vertex_normals(),
            None => vec![DVec3::Z; pos.len()],
        };
        let mut shape = Shape3::default();
        let checker = self.checker.then_some(()).and(param.zip(h));
        // the checkerboard on each face split into s² pieces, each coloured
        // by the square its centre's parameters fall in
        let s = if self.mesh.triangles().len() <= 20_000 {
            4
        } else {
            1
        };
        for (f, t) in self.mesh.triangles().iter().enumerate() {
            let Some((p, h)) = checker else {
                shape
                    .triangles
                    .push(t.map(|v| (pos[v as usize], normals[v as usize])));
                continue;
            };
            let c = h.face_vertices(FaceId(f as u32)).map(|v| v.0 as usize);
            let flipped = p.flipped.contains(&FaceId(f as u32));
            let at = |a: usize, b: usize| {
                // the point a/s of the way to corner 1, b/s to corner 2
                let (x, y) = (a as f64 / s as f64, b as f64 / s as f64);
                let w = [1.0 - x - y, x, y];
                let mix3 =
                    |v: &dyn Fn(usize) -> DVec3| (0..3).map(|k| v(c[k]) * w[k]).sum::<DVec3>();
                let uv = (0..3)
                    .map(|k| p.uv[c[k]] * w[k])
                    .sum::<casteljau::glam::DVec2>();
                (
                    mix3(&|i| pos[i]),
                    mix3(&|i| normals[i]).normalize_or_zero(),
                    uv,
                )
            };
            let mut piece = |q: [(DVec3, DVec3, casteljau::glam::DVec2); 3]| {
                let centre = (q[0].2 + q[1].2 + q[2].2) / 3.0;
                let odd = ((centre.x * 12.0).floor() + (centre.y * 12.0).floor()) as i64 % 2 != 0;
                shape.triangles.push(q.map(|(x, n, _)| (x, n)));
                shape.triangle_colors.push(if flipped {
                    [0.9, 0.15, 0.1, 1.0]
                } else if odd {
                    [0.16, 0.35, 0.78, 1.0]
                } else {
                    [0.92, 0.92, 0.92, 1.0]
                });
            };
            for b in 0..s {
                for a in 0..s - b {
                    piece([at(a, b), at(a + 1, b), at(a, b + 1)]);
                    if a + b + 1 < s {
                        piece([at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)]);
                    }
                }
            }
        }
        if let Some(h) = h {
            if h.edge_count() <= MAX_WIRE_EDGES {
                for e in 0..h.halfedge_count() as u32 {
                    let e = casteljau::mesh::HalfedgeId(e);
                    if e < h.twin(e) {
                        let (a, b) = (h.from(e), h.to(e));
                        shape.wire.push(vec![pos[a.0 as usize], pos[b.0 as usize]]);
                    }
                }
            }
            for lp in h.border_loops() {
                let mut line: Vec<DVec3> = lp.iter().map(|v| pos[v.0 as usize]).collect();
                line.push(line[0]);
                shape.curves.push(line);
            }
        }
        shape
    }

    /// The k-neighbourhood of vertex `v` (lecture Fig. 10.1): its vertices
    /// ring by ring and the edges of its faces, as segments.
    pub fn k_ring(&self, v: usize, k: usize) -> Option<Neighbourhood> {
        let h = self.derived().halfedge.as_ref().ok()?;
        if v >= h.vertex_count() {
            return None;
        }
        let rings = h.k_ring(VertexId(v as u32), k);
        let pos = h.positions();
        let mut edges = Vec::new();
        for f in h.k_ring_faces(VertexId(v as u32), k) {
            let c = h.face_vertices(f).map(|x| pos[x.0 as usize]);
            edges.extend([[c[0], c[1]], [c[1], c[2]], [c[2], c[0]]]);
        }
        Some((rings, edges))
    }

    /// The mesh with its subdivision settings changed.
    pub fn with_subdivision(&self, subdivision: Subdivision) -> Self {
        let mut o = self.clone();
        o.subdivision = subdivision;
        o
    }

    /// The mesh with its weights, border map or checkerboard changed.
    pub fn with_settings(&self, weights: Weights, border: Border, checker: bool) -> Self {
        let mut o = self.clone();
        o.weights = weights;
        o.border = border;
        o.checker = checker;
        o
    }
}

impl ObjectKind for MeshObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        let s = &self.subdivision;
        let sub = if s.is_on() {
            format!(
                ", {} {}",
                s.scheme.label(),
                if s.limit_applies() {
                    format!("{} levels, on the limit", s.levels)
                } else {
                    format!("{} levels", s.levels)
                }
            )
        } else {
            String::new()
        };
        format!(
            "triangle mesh, {} vertices, {} triangles{sub}",
            self.mesh.positions().len(),
            self.mesh.triangles().len()
        )
    }

    fn heap_bytes(&self) -> usize {
        self.name.len()
            + self.mesh.positions().len() * 3 * F64
            + self.mesh.triangles().len() * 3 * std::mem::size_of::<u32>()
    }

    fn points3(&self) -> &[DVec3] {
        self.mesh.positions()
    }

    fn degree(&self) -> usize {
        1
    }

    fn shape3(&self) -> Shape3 {
        self.derived().shape.clone()
    }

    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        if index >= self.mesh.positions().len() {
            return refuse(&format!("there is no vertex {index}"));
        }
        if !to.is_finite() {
            return refuse("a vertex must be finite");
        }
        let mut p = self.mesh.positions().to_vec();
        p[index] = to;
        self.mesh = IndexedMesh::new(p, self.mesh.triangles().to_vec())?;
        self.derived = OnceLock::new();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use casteljau::mesh::shapes;

    #[test]
    fn a_disc_has_its_topology_parametrization_and_rings() {
        let o = MeshObject::new("d", shapes::disc(3, 8).unwrap()).unwrap();
        let t = o.topology().unwrap();
        assert_eq!((t.euler, t.borders, t.genus), (1, 1, 0));
        let p = o.derived().param.as_ref().unwrap();
        assert!(p.flipped.is_empty());
        let (rings, edges) = o.k_ring(0, 2).unwrap();
        assert_eq!(rings.iter().map(Vec::len).collect::<Vec<_>>(), [1, 8, 8]);
        assert_eq!(edges.len(), 3 * (8 + 16));
        let s = o.shape3();
        assert_eq!(s.triangles.len(), o.mesh().triangles().len());
        assert_eq!(s.curves.len(), 1);
        assert_eq!(s.wire.len(), t.edges);
        assert!(s.triangle_colors.is_empty());
        let checked = o.with_settings(Weights::MeanValue, Border::Square, true);
        // each face in 16 pieces, each with its square's colour
        let cs = checked.shape3();
        assert_eq!(cs.triangle_colors.len(), 16 * s.triangles.len());
        assert_eq!(cs.triangles.len(), cs.triangle_colors.len());
        assert!(checked.derived().param.is_ok());
        let text = serde_json::to_string(&checked).unwrap();
        assert_eq!(serde_json::from_str::<MeshObject>(&text).unwrap(), checked);
    }

    #[test]
    fn a_mesh_that_is_no_disc_or_no_manifold_says_why() {
        let sphere = MeshObject::new("s", shapes::icosphere(1)).unwrap();
        assert_eq!(sphere.topology().unwrap().genus, 0);
        assert!(
            sphere
                .derived()
                .param
                .as_ref()
                .unwrap_err()
                .contains("not a disc")
        );
        let bow = MeshObject::new("b", shapes::bowtie()).unwrap();
        assert!(bow.topology().is_none());
        assert!(bow.derived().halfedge.as_ref().unwrap_err().contains("fan"));
        assert_eq!(bow.shape3().triangles.len(), 2);
        let empty = IndexedMesh::new(vec![DVec3::ZERO], vec![]).unwrap();
        assert!(MeshObject::new("e", empty).is_err());
        let mut o = MeshObject::new("d", shapes::disc(2, 6).unwrap()).unwrap();
        assert!(o.move_point3(999, DVec3::ZERO).is_err());
        assert!(o.move_point3(0, DVec3::NAN).is_err());
        o.move_point3(0, DVec3::new(0.0, 0.0, 0.5)).unwrap();
        assert_eq!(o.points3()[0], DVec3::new(0.0, 0.0, 0.5));
        let bad = r#"{"name":"m","positions":[[0,0,0]],"triangles":[[0,1,2]]}"#;
        assert!(serde_json::from_str::<MeshObject>(bad).is_err());
    }
}
