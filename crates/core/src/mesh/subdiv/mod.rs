//! Subdivision of triangle meshes (lecture ch. 11): the 1-to-4 split with
//! its even (old) and odd (new, one per edge) vertices, Loop's
//! approximating scheme ([`loop_scheme`], lecture §11.1) and the modified
//! butterfly ([`butterfly`], interpolating, §11.2), sharp creases and
//! corners ([`Creases`]), limit points and normals ([`limit`], §11.3) and
//! the analysis of the schemes by their subdivision matrices
//! ([`analysis`], §11.3). The stencils are data: [`Scheme::even_stencil`]
//! and [`Scheme::odd_stencil`] return them as vertex–weight lists.
//!
//! After a step the vertices are numbered: the old ones first, as they
//! were, then one per edge in the order of the edges' first half-edges
//! (see [`split`] for the faces).
//!
//! ```
//! use casteljau::mesh::subdiv::{Options, Scheme, LoopBeta, subdivide};
//! use casteljau::mesh::{HalfEdgeMesh, shapes};
//! let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
//! let o = Options { scheme: Scheme::Loop(LoopBeta::Warren), levels: 2, ..Options::default() };
//! let fine = subdivide(&ico, None, &o)?;
//! assert_eq!(fine.mesh.face_count(), 20 * 16);
//! # Ok::<(), casteljau::Error>(())
//! ```

pub mod analysis;
pub mod butterfly;
mod creases;
pub mod limit;
pub mod loop_scheme;
pub mod split;

use alloc::vec::Vec;
use glam::DVec2;

pub use butterfly::butterfly_weights;
pub use creases::{Creases, Sharpness, VertexRule};
pub use loop_scheme::LoopBeta;

use super::{HalfEdgeMesh, HalfedgeId, IndexedMesh, VertexId};
use crate::error::{Error, Result};
use butterfly::ButterflyRules;
use loop_scheme::LoopRules;
use split::Edges;

/// The most faces a subdivision makes before it is refused: about 1.6 GiB
/// of connectivity and positions.
pub const MAX_FACES: usize = 1 << 26;

/// The bytes a refined mesh takes per face, about: twelve half-edges of
/// three `u32`, and half a vertex of position and `out`.
pub const BYTES_PER_FACE: usize = 12 * 3 * 4 + 14;

/// A subdivision scheme.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Scheme {
    /// Loop's scheme with its `β` (lecture §11.1).
    Loop(LoopBeta),
    /// The modified butterfly with tension `w` (lecture §11.2; `0`: the
    /// eight-point rule).
    Butterfly {
        /// The ten-point rule's `w`.
        tension: f64,
    },
}

impl Default for Scheme {
    fn default() -> Self {
        Scheme::Loop(LoopBeta::Warren)
    }
}

impl Scheme {
    /// The modified butterfly of Zorin et al. (`w = 0`).
    pub const BUTTERFLY: Scheme = Scheme::Butterfly { tension: 0.0 };

    /// Whether the scheme keeps the old vertices.
    pub fn interpolates(&self) -> bool {
        matches!(self, Scheme::Butterfly { .. })
    }

    fn rules(&self) -> Result<Rules> {
        Ok(match *self {
            Scheme::Loop(b) => Rules::Loop(alloc::boxed::Box::new(LoopRules::new(b))),
            Scheme::Butterfly { tension } => {
                if !tension.is_finite() {
                    return Err(Error::NonFinite {
                        what: "butterfly tension",
                        index: None,
                    });
                }
                Rules::Butterfly(ButterflyRules::new(tension))
            }
        })
    }

    /// The stencil of the even vertex `v`: the vertices of the coarse
    /// mesh and their weights, `v` first, into `out` (cleared first).
    ///
    /// ```
    /// use casteljau::mesh::subdiv::{LoopBeta, Scheme, Sharpness};
    /// use casteljau::mesh::{HalfEdgeMesh, VertexId, shapes};
    /// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
    /// let mut s = Vec::new();
    /// let warren = Scheme::Loop(LoopBeta::Warren);
    /// warren.even_stencil(&ico, &Sharpness::none(), VertexId(0), &mut s)?;
    /// // valence 5: 1 − 5·3/40 on the vertex, 3/40 on each neighbour
    /// assert_eq!(s.len(), 6);
    /// assert!((s[0].1 - 0.625).abs() < 1e-15 && (s[1].1 - 0.075).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a vertex `h` does not have;
    /// [`Error::NonFinite`] for a non-finite tension.
    pub fn even_stencil(
        &self,
        h: &HalfEdgeMesh,
        sharp: &Sharpness,
        v: VertexId,
        out: &mut Vec<(VertexId, f64)>,
    ) -> Result<()> {
        check_index("vertex", v.0, h.vertex_count())?;
        out.clear();
        self.rules()?.even(h, sharp, v, |w, x| out.push((w, x)));
        Ok(())
    }

    /// The stencil of the odd vertex of the edge of half-edge `e`, into
    /// `out` (cleared first). A vertex may appear twice (the butterfly's
    /// ghost points add to real ones).
    ///
    /// # Errors
    /// As [`Scheme::even_stencil`], for the half-edge.
    pub fn odd_stencil(
        &self,
        h: &HalfEdgeMesh,
        sharp: &Sharpness,
        e: HalfedgeId,
        out: &mut Vec<(VertexId, f64)>,
    ) -> Result<()> {
        check_index("half-edge", e.0, h.halfedge_count())?;
        out.clear();
        self.rules()?.odd(h, sharp, e, |w, x| out.push((w, x)));
        Ok(())
    }
}

fn check_index(what: &'static str, i: u32, len: usize) -> Result<()> {
    if (i as usize) < len {
        Ok(())
    } else {
        Err(Error::IndexOutOfRange {
            what,
            index: i as usize,
            len,
        })
    }
}

/// A scheme's rules, ready to apply.
pub(crate) enum Rules {
    Loop(alloc::boxed::Box<LoopRules>),
    Butterfly(ButterflyRules),
}

impl Rules {
    #[inline]
    pub(crate) fn even(
        &self,
        h: &HalfEdgeMesh,
        s: &Sharpness,
        v: VertexId,
        mut emit: impl FnMut(VertexId, f64),
    ) {
        match self {
            Rules::Loop(r) => r.even(h, s, v, emit),
            Rules::Butterfly(_) => emit(v, 1.0),
        }
    }

    #[inline]
    pub(crate) fn odd(
        &self,
        h: &HalfEdgeMesh,
        s: &Sharpness,
        e: HalfedgeId,
        emit: impl FnMut(VertexId, f64),
    ) {
        match self {
            Rules::Loop(_) => LoopRules::odd(h, s, e, emit),
            Rules::Butterfly(r) => r.odd(h, s, e, emit),
        }
    }
}

/// How texture coordinates follow a subdivision.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum UvRule {
    /// The old vertices keep theirs, the new ones take their edge's
    /// midpoint: the texture is mapped linearly onto each coarse face.
    #[default]
    Linear,
    /// The same stencils as the positions.
    Smooth,
}

/// What [`subdivide`] does.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Options {
    /// The scheme.
    pub scheme: Scheme,
    /// The number of steps.
    pub levels: usize,
    /// Sharp edges and corners, by the input's vertex indices.
    pub creases: Creases,
    /// How texture coordinates follow.
    pub uvs: UvRule,
}

/// A subdivided mesh with what travelled along.
#[derive(Clone, Debug, PartialEq)]
pub struct Refined {
    /// The mesh.
    pub mesh: HalfEdgeMesh,
    /// Its texture coordinates, where the input had them.
    pub uvs: Option<Vec<DVec2>>,
    /// The creases and corners on it ([`Sharpness::to_creases`] names
    /// them by its vertices).
    pub sharpness: Sharpness,
}

/// Refuses steps that would make more than [`MAX_FACES`] faces, with the
/// estimate.
fn check_size(faces: usize, levels: usize) -> Result<()> {
    let mut f = faces;
    for _ in 0..levels {
        f = f.saturating_mul(4);
        if f > MAX_FACES {
            return Err(Error::TooLarge {
                what: "subdivided mesh faces",
                requested: f,
            });
        }
    }
    Ok(())
}

/// `o.levels` steps of `o.scheme` on `h`, with creases, corners and
/// texture coordinates carried along. `O(F)` per level.
///
/// # Errors
/// [`Error::TooLarge`] when the result would have more than
/// [`MAX_FACES`] faces (refused before anything is allocated);
/// [`Error::LengthMismatch`] for texture coordinates that are not one per
/// vertex; the errors of [`Creases::resolve`]; [`Error::NonFinite`] for a
/// non-finite tension or texture coordinate; [`Error::NumericOverflow`]
/// where a refined position or texture coordinate leaves the range of
/// `f64` (a huge tension, points near `±1.8e308`).
pub fn subdivide(h: &HalfEdgeMesh, uvs: Option<&[DVec2]>, o: &Options) -> Result<Refined> {
    check_size(h.face_count(), o.levels)?;
    let rules = o.scheme.rules()?;
    let mut sharp = o.creases.resolve(h)?;
    let mut uv = match uvs {
        Some(t) if t.len() != h.vertex_count() => {
            return Err(Error::LengthMismatch {
                what: "texture coordinates",
                expected: h.vertex_count(),
                got: t.len(),
            });
        }
        Some(t) => {
            crate::vector::check_finite("texture coordinates", t)?;
            Some(t.to_vec())
        }
        None => None,
    };
    // The input is read in place by the first level, not copied.
    let mut refined: Option<HalfEdgeMesh> = None;
    for _ in 0..o.levels {
        let cur = refined.as_ref().unwrap_or(h);
        let edges = Edges::new(cur);
        let p = refine(cur, &edges, &rules, &sharp, cur.positions());
        // (a huge tension, or points near the overflow range)
        crate::vector::check_result("subdivided positions", &p)?;

        if let Some(t) = uv.as_mut() {
            *t = match o.uvs {
                UvRule::Smooth => refine(cur, &edges, &rules, &sharp, t),
                UvRule::Linear => with_midpoints(cur, &edges, t),
            };
            crate::vector::check_result("subdivided texture coordinates", t)?;
        }
        sharp = sharp.refined(cur, p.len());
        let next = split::split(cur, &edges, p);
        refined = Some(next);
    }
    Ok(Refined {
        mesh: refined.unwrap_or_else(|| h.clone()),
        uvs: uv,
        sharpness: sharp,
    })
}

/// The refined values of one attribute (positions, texture coordinates):
/// the even vertices' stencils, then the odd ones'.
fn refine<T>(h: &HalfEdgeMesh, edges: &Edges, rules: &Rules, s: &Sharpness, x: &[T]) -> Vec<T>
where
    T: Copy + Default + Send + Sync + core::ops::Add<Output = T> + core::ops::Mul<f64, Output = T>,
{
    let nv = h.vertex_count();
    let mut p = alloc::vec![T::default(); nv + edges.first.len()];
    let (even, odd) = p.split_at_mut(nv);
    match rules {
        Rules::Butterfly(_) => even.copy_from_slice(x),
        Rules::Loop(_) => crate::parallel::fill(even, |v| {
            let mut acc = T::default();
            rules.even(h, s, VertexId(v as u32), |w, c| {
                acc = acc + x[w.0 as usize] * c
            });
            acc
        }),
    }
    crate::parallel::fill(odd, |e| {
        let mut acc = T::default();
        rules.odd(h, s, HalfedgeId(edges.first[e]), |w, c| {
            acc = acc + x[w.0 as usize] * c
        });
        acc
    });
    p
}

/// The values `x` of the old vertices, then the mean of each edge's two.
fn with_midpoints<T>(h: &HalfEdgeMesh, edges: &Edges, x: &[T]) -> Vec<T>
where
    T: Copy + core::ops::Add<Output = T> + core::ops::Mul<f64, Output = T>,
{
    let mut p = Vec::with_capacity(x.len() + edges.first.len());
    p.extend_from_slice(x);
    p.extend(edges.first.iter().map(|&g| {
        let g = HalfedgeId(g);
        // halves first: the same rounding, and no overflow near ±1.8e308
        x[h.from(g).0 as usize] * 0.5 + x[h.to(g).0 as usize] * 0.5
    }));
    p
}

/// [`subdivide`] on an indexed mesh: texture coordinates carried along,
/// normals (where the input has them) those of the refined faces
/// ([`HalfEdgeMesh::vertex_normals`]).
///
/// # Errors
/// Those of [`HalfEdgeMesh::new`] and [`subdivide`].
pub fn subdivide_mesh(m: &IndexedMesh, o: &Options) -> Result<IndexedMesh> {
    let h = HalfEdgeMesh::new(m)?;
    let r = subdivide(&h, m.uvs(), o)?;
    let mut out = r.mesh.to_indexed();
    if let Some(t) = r.uvs {
        out = out.with_uvs(t)?;
    }
    if m.normals().is_some() {
        out = out.with_normals(r.mesh.vertex_normals())?;
    }
    Ok(out)
}

/// `levels` steps of Loop subdivision (lecture §11.1) with `beta`, no
/// creases.
///
/// ```
/// use casteljau::mesh::subdiv::{LoopBeta, loop_subdivide};
/// use casteljau::mesh::{HalfEdgeMesh, shapes};
/// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
/// let fine = loop_subdivide(&ico, 2, LoopBeta::Warren)?;
/// assert_eq!(fine.face_count(), 20 * 16);
/// assert_eq!(fine.topology().euler, 2);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`subdivide`].
pub fn loop_subdivide(h: &HalfEdgeMesh, levels: usize, beta: LoopBeta) -> Result<HalfEdgeMesh> {
    let o = Options {
        scheme: Scheme::Loop(beta),
        levels,
        ..Options::default()
    };
    Ok(subdivide(h, None, &o)?.mesh)
}

/// `levels` steps of the modified butterfly (lecture §11.2, `w = 0`): the
/// old vertices kept (it interpolates), one new vertex per edge.
///
/// ```
/// use casteljau::mesh::subdiv::butterfly_subdivide;
/// use casteljau::mesh::{HalfEdgeMesh, shapes};
/// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
/// let fine = butterfly_subdivide(&ico, 1)?;
/// assert_eq!(&fine.positions()[..12], ico.positions());
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`subdivide`].
pub fn butterfly_subdivide(h: &HalfEdgeMesh, levels: usize) -> Result<HalfEdgeMesh> {
    let o = Options {
        scheme: Scheme::BUTTERFLY,
        levels,
        ..Options::default()
    };
    Ok(subdivide(h, None, &o)?.mesh)
}

/// The 1-to-4 split of `h` without moving anything: the old vertices, and
/// the midpoint of every edge (the even and odd vertices of lecture ch.
/// 11 before any rule).
///
/// # Errors
/// [`Error::TooLarge`] beyond [`MAX_FACES`].
pub fn split4(h: &HalfEdgeMesh) -> Result<HalfEdgeMesh> {
    check_size(h.face_count(), 1)?;
    let edges = Edges::new(h);
    let p = with_midpoints(h, &edges, h.positions());
    Ok(split::split(h, &edges, p))
}

#[cfg(test)]
mod tests;
