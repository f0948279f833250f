//! Triangular Bézier patches (lecture ch. 9; chapter §6.23-6.24): the
//! domain triangle and barycentric coordinates ([`DomainTriangle`],
//! lecture Thm. 9.1), the index set `i + j + k = n` and its storage orders
//! ([`index`]), the Bernstein polynomials over a triangle and the polar
//! forms of the monomials ([`bernstein`]), and the patch itself
//! ([`TriangularPatch`]): de Casteljau's algorithm with every level
//! (Alg. 9.1), the direct formula for an intermediate point, blossoms,
//! boundary curves, directional derivatives, degree elevation (Alg. 9.2)
//! and the splits 1-to-2, 1-to-3 and 1-to-4; and the joins of neighbours
//! ([`join`]: the `C^k` test of Thm. 9.7, the diamonds of `C¹` with their
//! planarity defects, `G¹` with constant factors checked and enforced,
//! and a rectangular patch joined to a triangular one); the mesh of a
//! patch within a proved chordal tolerance ([`tessellate`]); and, with the
//! `std` feature, scattered data: spade's Delaunay triangulation and the
//! Clough–Tocher and Powell–Sabin interpolants (`scattered`, lecture
//! §9.6).
//!
//! Barycentric coordinates are written `[u, v, w]`, with `u + v + w = 1`;
//! control point `P_ijk` carries the exponents of `u^i v^j w^k`, so
//! `F(1, 0, 0) = P_n00`, `F(0, 1, 0) = P_0n0`, `F(0, 0, 1) = P_00n`.
//!
//! ```
//! use casteljau::triangle::TriangularPatch;
//! use glam::DVec3;
//! // chapter §6.23, Fig. 6.30: P_ijk = (2i + j, j, i), a linear function
//! let net: Vec<DVec3> = casteljau::triangle::index::indices(3)
//!     .map(|[i, j, _]| DVec3::new((2 * i + j) as f64, j as f64, i as f64))
//!     .collect();
//! let p = TriangularPatch::new(3, net)?;
//! let at = p.eval([1.0 / 6.0, 2.0 / 6.0, 3.0 / 6.0])?;
//! assert!((at - DVec3::new(2.0, 1.0, 0.5)).length() < 1e-15);
//! # Ok::<(), casteljau::Error>(())
//! ```

pub mod barycentric;
pub mod bernstein;
pub mod cartesian;
pub mod index;
pub mod join;
pub mod patch;
#[cfg(feature = "std")]
pub mod scattered;
pub mod tessellate;

pub use barycentric::DomainTriangle;
pub use patch::{Edge, Scaffold, Split, TriangularPatch};
