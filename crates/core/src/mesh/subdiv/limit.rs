//! Limit points and limit normals of Loop surfaces (lecture §11.3), for
//! every valence, inside, on the border, on creases and at corners.
//!
//! - Smooth vertex of valence `n`: `v∞ = (1 − nχ) v + χ Σ v_i` with `χ =
//!   1/(n + 3/(8β))`, the dominant left eigenvector of the subdivision
//!   matrix (lecture §11.3.2 for `n = 6`: `½ v + Σ v_i/12`). Tangents
//!   `Σ cos(2πi/n) v_i` and `Σ sin(2πi/n) v_i` (C. Loop 1987; J. Stam,
//!   *Evaluation of Loop subdivision surfaces*, 1998).
//! - Border or crease vertex: the cubic B-spline limit `⅙ v_prev + ⅔ v +
//!   ⅙ v_next` of its curve (lecture §11.3.1), tangent `v_next − v_prev`
//!   along it; across it, on each side of `k` faces with neighbours `u_0
//!   … u_k` (`u_0`, `u_k` on the curve), the left eigenvector of `λ = 3/8
//!   + ¼ cos(π/k)` of the side's subdivision matrix: `sin(iπ/k)` on `u_i`,
//!   `x` on `u_0` and `u_k`, `c` on `v`, from its two equations (derived
//!   here; `k = 1`: `u_0 + u_1 − 2v`, the eigenvector of `¼`).
//! - Dart vertex: the eigenvectors of its 1-ring matrix, computed
//!   ([`super::analysis::ring_matrix`]).
//! - Corner: the vertex itself; its normal is the mesh's (a corner has no
//!   tangent plane).

use alloc::vec::Vec;
use glam::DVec3;

use super::super::{HalfEdgeMesh, VertexId};
use super::analysis::{Spectrum, ring_matrix};
use super::{LoopBeta, Scheme, Sharpness, VertexRule};
use crate::error::{Error, Result};
use crate::math::sin_cos;

/// A weighted sum of vertices.
pub type Mask = Vec<(VertexId, f64)>;

/// The limit stencil of vertex `v` of a Loop surface: where `v` goes
/// after infinitely many steps, as a mask over its 1-ring.
///
/// ```
/// use casteljau::mesh::subdiv::limit::limit_stencil;
/// use casteljau::mesh::subdiv::{LoopBeta, Sharpness};
/// use casteljau::mesh::{HalfEdgeMesh, VertexId, shapes};
/// let t = HalfEdgeMesh::new(&shapes::torus(8, 8, 2.0, 0.7)?)?;
/// let m = limit_stencil(&t, &Sharpness::none(), VertexId(9), LoopBeta::Warren)?;
/// // lecture §11.3.2: ½ on the vertex, 1/12 on each of its six neighbours
/// assert!((m[0].1 - 0.5).abs() < 1e-15 && (m[1].1 - 1.0 / 12.0).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::IndexOutOfRange`] for a vertex `h` does not have; for a dart,
/// those of the eigenvector computation.
pub fn limit_stencil(
    h: &HalfEdgeMesh,
    sharp: &Sharpness,
    v: VertexId,
    beta: LoopBeta,
) -> Result<Mask> {
    super::check_index("vertex", v.0, h.vertex_count())?;
    let (rule, two, n) = sharp.classify(h, v);
    Ok(match rule {
        VertexRule::Corner => alloc::vec![(v, 1.0)],
        VertexRule::Crease => alloc::vec![(v, 2.0 / 3.0), (two[0], 1.0 / 6.0), (two[1], 1.0 / 6.0)],
        VertexRule::Smooth => {
            let chi = 1.0 / (n as f64 + 3.0 / (8.0 * beta.beta(n)));
            let mut m = alloc::vec![(v, 1.0 - n as f64 * chi)];
            m.extend(h.neighbours(v).map(|w| (w, chi)));
            m
        }
        VertexRule::Dart => {
            let (s, ids) = ring_matrix(h, sharp, v, Scheme::Loop(beta))?;
            let mask = Spectrum::of(&s)?.limit_mask(&s)?;
            ids.into_iter().zip(mask).collect()
        }
    })
}

/// The tangent masks at `v`: one pair per side of the surface there (one
/// inside and on the border, two at a crease, none at a corner), each
/// pair spanning the side's limit tangent plane.
///
/// # Errors
/// As [`limit_stencil`].
pub fn tangent_stencils(
    h: &HalfEdgeMesh,
    sharp: &Sharpness,
    v: VertexId,
    beta: LoopBeta,
) -> Result<Vec<[Mask; 2]>> {
    super::check_index("vertex", v.0, h.vertex_count())?;
    let (rule, _, n) = sharp.classify(h, v);
    let ring: Vec<VertexId> = h.neighbours(v).collect();
    Ok(match rule {
        VertexRule::Corner => Vec::new(),
        VertexRule::Smooth => {
            let step = core::f64::consts::TAU / n as f64;
            let cs: Vec<(f64, f64)> = (0..n).map(|i| sin_cos(step * i as f64)).collect();
            alloc::vec![[
                ring.iter().zip(&cs).map(|(w, c)| (*w, c.1)).collect(),
                ring.iter().zip(&cs).map(|(w, c)| (*w, c.0)).collect(),
            ]]
        }
        VertexRule::Crease => {
            // the sides: the runs of the ring from one sharp edge to the next
            let sharp_at: Vec<usize> = h
                .outgoing(v)
                .enumerate()
                .filter(|(_, e)| sharp.is_sharp(h, *e))
                .map(|(i, _)| i)
                .collect();
            let (i, j) = (sharp_at[0], sharp_at[1]);
            if h.is_border_vertex(v) {
                // the faces run from the border half-edge's end round to
                // the ring's last vertex
                alloc::vec![crease_side(v, &ring)]
            } else {
                [(i, j), (j, i + n)]
                    .iter()
                    .map(|&(a, b)| {
                        let side: Vec<VertexId> = (a..=b).map(|x| ring[x % n]).collect();
                        crease_side(v, &side)
                    })
                    .collect()
            }
        }
        VertexRule::Dart => {
            let (s, ids) = ring_matrix(h, sharp, v, Scheme::Loop(beta))?;
            let t = Spectrum::of(&s)?;
            let mut masks = t.tangent_masks(&s)?;
            if masks.len() < 2 {
                // λ2 simple: the third eigenvalue's vector completes the plane
                let l3 = t
                    .eigenvalues
                    .get(2)
                    .copied()
                    .filter(|l| l.is_real())
                    .ok_or(Error::Degenerate {
                        what: "dart without a real tangent pair",
                    })?;
                masks.extend(s.left_eigenvectors(l3.re, 1e-7)?);
            }
            let pair = |m: &[f64]| ids.iter().copied().zip(m.iter().copied()).collect();
            match masks.as_slice() {
                [a, b, ..] => alloc::vec![[pair(a), pair(b)]],
                _ => {
                    return Err(Error::Degenerate {
                        what: "dart without a real tangent pair",
                    });
                }
            }
        }
    })
}

/// The tangent pair of one side of a crease or border vertex `v`: along
/// the curve, `u_k − u_0`, and across it (see the module docs).
pub(crate) fn crease_side(v: VertexId, u: &[VertexId]) -> [Mask; 2] {
    let k = u.len() - 1;
    let along = alloc::vec![(u[k], 1.0), (u[0], -1.0)];
    if k == 1 {
        return [along, alloc::vec![(u[0], 1.0), (u[1], 1.0), (v, -2.0)]];
    }
    let theta = core::f64::consts::PI / k as f64;
    let lambda = 0.375 + 0.25 * sin_cos(theta).1;
    let sines: Vec<f64> = (1..k).map(|i| sin_cos(theta * i as f64).0).collect();
    let sum: f64 = sines.iter().sum();
    // (λ − ½) x − c/8 = sin θ / 8 and −x + (λ − ¾) c = 3 S / 8
    let x = (3.0 * sum / 8.0 + (lambda - 0.75) * sines[0])
        / (-1.0 + 8.0 * (lambda - 0.75) * (lambda - 0.5));
    let c = 8.0 * (lambda - 0.5) * x - sines[0];
    let mut across = alloc::vec![(v, c), (u[0], x), (u[k], x)];
    across.extend(u[1..k].iter().zip(&sines).map(|(w, s)| (*w, *s)));
    [along, across]
}

fn apply(p: &[DVec3], m: &[(VertexId, f64)]) -> DVec3 {
    m.iter().map(|(v, w)| p[v.0 as usize] * *w).sum()
}

/// The limit positions of every vertex ([`limit_stencil`]).
///
/// # Errors
/// As [`limit_stencil`].
pub fn limit_positions(h: &HalfEdgeMesh, sharp: &Sharpness, beta: LoopBeta) -> Result<Vec<DVec3>> {
    (0..h.vertex_count() as u32)
        .map(|v| {
            Ok(apply(
                h.positions(),
                &limit_stencil(h, sharp, VertexId(v), beta)?,
            ))
        })
        .collect()
}

/// The unit limit normal of every vertex: the cross product of its
/// tangents, turned to the side of the mesh's normal there; at a crease
/// the mean of its sides', at a corner (or where the tangents are
/// parallel) the mesh's own ([`HalfEdgeMesh::vertex_normal`]).
///
/// # Errors
/// As [`limit_stencil`].
pub fn limit_normals(h: &HalfEdgeMesh, sharp: &Sharpness, beta: LoopBeta) -> Result<Vec<DVec3>> {
    let p = h.positions();
    (0..h.vertex_count() as u32)
        .map(|v| {
            let v = VertexId(v);
            let mesh = h.vertex_normal(v);
            let mut sum = DVec3::ZERO;
            for [a, b] in tangent_stencils(h, sharp, v, beta)? {
                let n = apply(p, &a).cross(apply(p, &b)).normalize_or_zero();
                sum += if n.dot(mesh) < 0.0 { -n } else { n };
            }
            let n = sum.normalize_or_zero();
            Ok(if n == DVec3::ZERO { mesh } else { n })
        })
        .collect()
}

/// The mesh with every vertex moved to its limit position: a projection
/// onto the Loop limit surface (the limit surface passes through the new
/// vertices, with [`limit_normals`] there).
///
/// ```
/// use casteljau::mesh::subdiv::limit::project_to_limit;
/// use casteljau::mesh::subdiv::{LoopBeta, Sharpness, loop_subdivide};
/// use casteljau::mesh::{HalfEdgeMesh, shapes};
/// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
/// let limit = project_to_limit(&ico, &Sharpness::none(), LoopBeta::Warren)?;
/// // the limit of a vertex is where many steps take it
/// let deep = loop_subdivide(&ico, 6, LoopBeta::Warren)?;
/// assert!((limit.positions()[0] - deep.positions()[0]).length() < 1e-3);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`limit_stencil`].
pub fn project_to_limit(
    h: &HalfEdgeMesh,
    sharp: &Sharpness,
    beta: LoopBeta,
) -> Result<HalfEdgeMesh> {
    Ok(h.clone().with_positions(limit_positions(h, sharp, beta)?))
}
