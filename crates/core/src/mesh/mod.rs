//! Triangle meshes (lecture ch. 10): triangle soups, indexed face sets
//! with their validation against the manifold conditions and the repairs
//! a user asks for, the lecture's extended shared-vertex structure, and a
//! half-edge mesh with its queries (rings, fans, border loops,
//! components, Euler characteristic and genus, normals, areas).
//!
//! Connectivity is kept apart from attributes: [`HalfEdgeMesh`] holds the
//! half-edges and the positions; normals and texture coordinates travel
//! in [`IndexedMesh`]. Elements are named by index newtypes
//! ([`VertexId`], [`FaceId`], [`HalfedgeId`]); algorithms are functions
//! or methods with stated preconditions.
//!
//! ```
//! use casteljau::mesh::{HalfEdgeMesh, shapes};
//! let torus = HalfEdgeMesh::new(&shapes::torus(16, 8, 2.0, 0.5)?)?;
//! let t = torus.topology();
//! // lecture Thm. 10.1: V − E + F = 2(1 − G) − B
//! assert_eq!((t.euler, t.genus, t.borders), (0, 1, 0));
//! # Ok::<(), casteljau::Error>(())
//! ```

pub mod extended;
pub mod halfedge;
pub mod indexed;
#[cfg(feature = "io")]
pub mod io;
pub mod param;
pub mod query;
pub mod shapes;
pub mod subdiv;

pub use extended::SharedVertexMesh;
pub use halfedge::{FaceId, HalfEdgeMesh, HalfedgeId, VertexId};
pub use indexed::{IndexedMesh, MeshReport, TriangleSoup};
pub use query::{Fan, Topology};
