//! Parametrization of a disc-like mesh over the plane (lecture §10.3): the
//! border vertices placed first ([`BorderMap`]), then every inner vertex
//! where the springs of the chosen [`Weights`] balance (the spring model,
//! §10.3.1): `Σ_j D_ij (x_i − x_j) = 0`, a sparse system in the inner
//! vertices, solved once per coordinate ([`Solver`]). With a convex border
//! and positive weights the result has no folds (Tutte, Floater); the
//! result reports its flipped triangles and its angle and area distortion
//! anyway.
//!
//! ```
//! use casteljau::mesh::{HalfEdgeMesh, shapes};
//! use casteljau::mesh::param::{BorderMap, Weights, parametrize};
//! let disc = HalfEdgeMesh::new(&shapes::disc(4, 12)?)?;
//! let p = parametrize(&disc, &BorderMap::Circle, Weights::ShapePreserving)?;
//! assert!(p.flipped.is_empty());
//! // a planar mesh is reproduced by shape-preserving weights: the angles
//! // of the layout are those of the disc (up to its border's chords)
//! assert!(p.distortion.angle_mean < 0.05);
//! # Ok::<(), casteljau::Error>(())
//! ```

mod border;
mod fit;
#[cfg(feature = "sparse")]
mod order;
mod solve;
mod weights;

pub use border::BorderMap;
pub use fit::{SurfaceFit, fit_surface};
pub use solve::Solver;
pub use weights::Weights;

use alloc::vec;
use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use super::{FaceId, HalfEdgeMesh, VertexId};
use crate::error::Result;
use solve::Csr;

/// How far a parametrization is from preserving angles and areas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distortion {
    /// The mean, over the corners of the triangles, of `|θ_3D − θ_2D|`
    /// (radians).
    pub angle_mean: f64,
    /// The largest `|θ_3D − θ_2D|`.
    pub angle_max: f64,
    /// The smallest ratio of a triangle's share of the area in the plane
    /// to its share in space (1: areas preserved; ≤ 0: flipped).
    pub area_ratio_min: f64,
    /// The largest such ratio.
    pub area_ratio_max: f64,
}

/// A parametrization of a mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Parametrization {
    /// The parameters of every vertex.
    pub uv: Vec<DVec2>,
    /// The border loop, counter-clockwise.
    pub border: Vec<VertexId>,
    /// The triangles whose orientation in the plane is reversed (or that
    /// have no area there).
    pub flipped: Vec<FaceId>,
    /// The distortion of angles and areas.
    pub distortion: Distortion,
}

/// The parametrization of `mesh` with border map `border` and weights
/// `weights`, by the default [`Solver`]. `O(V)` to set up; the solve is
/// sparse.
///
/// # Errors
/// As [`parametrize_with`].
pub fn parametrize(
    mesh: &HalfEdgeMesh,
    border: &BorderMap,
    weights: Weights,
) -> Result<Parametrization> {
    parametrize_with(mesh, border, weights, Solver::default())
}

/// The parametrization of `mesh` by `solver`.
///
/// # Errors
/// [`crate::MeshError::NotADisc`] unless the mesh is one component with
/// one border loop and genus 0; as the border map: [`crate::Error::TooShort`]
/// for fewer than three polygon corners, [`crate::Error::IndexOutOfRange`]
/// for a corner or fixed vertex off the border, [`crate::Error::Coincident`]
/// for one given twice, [`crate::Error::LengthMismatch`] for fixed
/// positions that leave border vertices out, [`crate::Error::Degenerate`]
/// for a border of no length; [`crate::Error::Singular`] for weights whose
/// sum at an inner vertex is not positive (harmonic weights on a bad
/// mesh) or a system without a unique solution;
/// [`crate::Error::ToleranceNotMet`] when the iterative solver does not
/// converge; [`crate::Error::Degenerate`] for [`Solver::Direct`] without
/// the `sparse` feature, [`crate::Error::TooLarge`] with it for a system
/// whose factor cannot be allocated.
pub fn parametrize_with(
    mesh: &HalfEdgeMesh,
    border: &BorderMap,
    weights: Weights,
    solver: Solver,
) -> Result<Parametrization> {
    let lp = border::border_loop(mesh)?;
    let placed = border.place(mesh, &lp)?;
    let nv = mesh.vertex_count();
    let mut uv = vec![DVec2::ZERO; nv];
    // the unknowns: the inner vertices, numbered in order
    let mut unknown = vec![u32::MAX; nv];
    for (v, p) in lp.iter().zip(&placed) {
        uv[v.0 as usize] = *p;
    }
    let mut inner = Vec::new();
    for v in 0..nv as u32 {
        if !mesh.is_border_vertex(VertexId(v)) {
            unknown[v as usize] = inner.len() as u32;
            inner.push(VertexId(v));
        }
    }
    let n = inner.len();
    let mut a = Csr {
        n,
        start: Vec::with_capacity(n + 1),
        col: Vec::with_capacity(7 * n),
        val: Vec::with_capacity(7 * n),
        diag: Vec::with_capacity(n),
    };
    let mut rhs = [vec![0.0; n], vec![0.0; n]];
    let mut w = Vec::new();
    a.start.push(0);
    for (r, &v) in inner.iter().enumerate() {
        weights::weights_at(mesh, weights, v, &mut w);
        let mut diag = 0.0;
        let row_start = a.col.len();
        a.col.push(r as u32);
        a.val.push(0.0);
        for &(j, d) in &w {
            diag += d;
            match unknown[j as usize] {
                u32::MAX => {
                    rhs[0][r] += d * uv[j as usize].x;
                    rhs[1][r] += d * uv[j as usize].y;
                }
                c => {
                    a.col.push(c);
                    a.val.push(-d);
                }
            }
        }
        a.val[row_start] = diag;
        a.diag.push(diag);
        a.start.push(a.col.len());
    }
    if n > 0 {
        let at: Vec<DVec3> = inner
            .iter()
            .map(|v| mesh.positions()[v.0 as usize])
            .collect();
        let x = solve::solve(&a, &rhs, weights.is_symmetric(), solver, &at)?;
        for (r, v) in inner.iter().enumerate() {
            uv[v.0 as usize] = DVec2::new(x[0][r], x[1][r]);
        }
    }
    let (flipped, distortion) = distortion(mesh, &uv);
    Ok(Parametrization {
        uv,
        border: lp,
        flipped,
        distortion,
    })
}

/// The flipped triangles and the distortion of the layout `uv` of `mesh`,
/// in one pass over the triangles.
pub fn distortion(mesh: &HalfEdgeMesh, uv: &[DVec2]) -> (Vec<FaceId>, Distortion) {
    let nf = mesh.face_count();
    let mut flipped = Vec::new();
    let (mut area3, mut area2) = (0.0, 0.0);
    // The ratio of a triangle's shares, (A2/ΣA2)/(A3/ΣA3), is (A2/A3) times
    // ΣA3/ΣA2: the extremes of A2/A3 are scaled once the sums are known.
    let (mut q_min, mut q_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut angle_sum, mut angle_max) = (0.0, 0.0f64);
    for f in 0..nf as u32 {
        let f = FaceId(f);
        let corners = mesh.face_vertices(f);
        let p3 = corners.map(|v| mesh.positions()[v.0 as usize]);
        let p2 = corners.map(|v| uv[v.0 as usize]);
        let a3 = 0.5 * (p3[1] - p3[0]).cross(p3[2] - p3[0]).length();
        let signed = 0.5 * (p2[1] - p2[0]).perp_dot(p2[2] - p2[0]);
        if signed <= 0.0 {
            flipped.push(f);
        }
        area3 += a3;
        area2 += signed;
        let q = signed / a3;
        q_min = q_min.min(q);
        q_max = q_max.max(q);
        for k in 0..3 {
            let (o, a, b) = (k, (k + 1) % 3, (k + 2) % 3);
            let e = angle_change(
                (p3[a] - p3[o], p3[b] - p3[o]),
                (p2[a] - p2[o], p2[b] - p2[o]),
            );
            angle_sum += e;
            angle_max = angle_max.max(e);
        }
    }
    let c = area3 / area2;
    let (lo, hi) = if c >= 0.0 {
        (q_min, q_max)
    } else {
        (q_max, q_min)
    };
    let d = Distortion {
        angle_mean: angle_sum / (3 * nf.max(1)) as f64,
        angle_max,
        area_ratio_min: if nf == 0 { f64::INFINITY } else { c * lo },
        area_ratio_max: if nf == 0 { f64::NEG_INFINITY } else { c * hi },
    };
    (flipped, d)
}

/// `|θ_3D − θ_2D|` for the corner angles between the edge vectors `(u, v)`
/// in space and in the plane, by one `atan2`: with `z = u·v + i |u × v|`
/// (each scaled by its largest part, so the products cannot overflow),
/// `θ_3D − θ_2D` is the argument of `z_3D · conj(z_2D)`. A corner with a
/// vanishing edge has angle 0, as `atan2(0, 0)` gives.
fn angle_change((u3, v3): (DVec3, DVec3), (u2, v2): (DVec2, DVec2)) -> f64 {
    let unit = |x: f64, d: f64| {
        let m = x.abs().max(d.abs());
        if m > 0.0 { (x / m, d / m) } else { (0.0, 1.0) }
    };
    let (x3, d3) = unit(u3.cross(v3).length(), u3.dot(v3));
    let (x2, d2) = unit(u2.perp_dot(v2).abs(), u2.dot(v2));
    crate::math::atan2(x3 * d2 - d3 * x2, d3 * d2 + x3 * x2).abs()
}

#[cfg(test)]
mod tests;
