//! Tessellation of a triangular patch in space into the mesh the surfaces
//! use ([`SurfaceMesh`]), by subdivision to a proved chordal tolerance.
//!
//! A patch minus the flat triangle through its corners is again a Bézier
//! triangle, whose control points are `P_ijk − L(i/n, j/n, k/n)` (the
//! Bézier points of a linear function are its values there); by the convex
//! hull property the patch is within the largest of their lengths of that
//! triangle. [`tessellate`] subdivides 1-to-4 (lecture Alg. 9.4), region
//! by region, until the pieces pass this test, and meshes every piece at
//! the deepest depth `L` reached, so that neighbours share their edges and
//! the mesh has no cracks: the mesh is the grid of `2^L` segments per
//! edge. The vertices' `uvs` hold `(v, w)`, the
//! Cartesian parameters of the unit triangle (`u = 1 − v − w`).

use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use super::index::{count, indices};
use super::patch::TriangularPatch;
use crate::error::{Error, Result};
use crate::surface::tessellate::{MAX_VERTICES, SurfaceMesh};

/// The most halvings [`tessellate`] makes of an edge.
pub const MAX_DEPTH: usize = 10;

/// How far the patch is at most from the flat triangle through its
/// corners: the largest `|P_ijk − L(i/n, j/n, k/n)|`.
pub fn flatness(p: &TriangularPatch<DVec3>) -> f64 {
    let n = p.degree();
    if n == 0 {
        return 0.0;
    }
    let corner = |ijk| p.point(ijk).expect("a corner of the net");
    let (a, b, c) = (corner([n, 0, 0]), corner([0, n, 0]), corner([0, 0, n]));
    indices(n)
        .zip(p.net())
        .map(|([i, j, k], q)| {
            let flat = (a * i as f64 + b * j as f64 + c * k as f64) / n as f64;
            (*q - flat).length()
        })
        .fold(0.0, f64::max)
}

/// The mesh of `p` on the uniform grid of `m ≥ 1` segments per edge:
/// `(m + 1)(m + 2)/2` vertices with unit normals, `m²` triangles,
/// counter-clockwise seen from the side the normals point to.
///
/// # Errors
/// [`Error::TooShort`] for `m = 0`; [`Error::TooLarge`] beyond
/// [`MAX_VERTICES`].
pub fn tessellate_uniform(p: &TriangularPatch<DVec3>, m: usize) -> Result<SurfaceMesh> {
    if m == 0 {
        return Err(Error::TooShort {
            what: "segments per edge",
            needed: 1,
            got: 0,
        });
    }
    if m > 1 << 13 || count(m) > MAX_VERTICES {
        return Err(Error::TooLarge {
            what: "triangular mesh vertices",
            requested: if m > 1 << 13 { usize::MAX } else { count(m) },
        });
    }
    let mut mesh = SurfaceMesh::default();
    // vertex (a, b) with v = a/m, w = b/m, numbered row by row in b
    let id = |a: usize, b: usize| -> u32 {
        // rows b' < b hold m + 1 − b' vertices each
        (b * (m + 1) - b * (b.saturating_sub(1)) / 2 + a) as u32
    };
    let centre = [1.0 / 3.0; 3];
    let fallback = p.normal(centre).unwrap_or(DVec3::Z);
    for b in 0..=m {
        for a in 0..=(m - b) {
            let (v, w) = (a as f64 / m as f64, b as f64 / m as f64);
            let bary = [1.0 - v - w, v, w];
            let pos = p.eval(bary)?;
            crate::vector::check_result("triangular patch point", &[pos])?;
            // at a degenerate corner, the normal of a point just inside
            let n = p.normal(bary).or_else(|_| {
                let inside = core::array::from_fn(|x| bary[x] * 0.999 + centre[x] * 0.001);
                p.normal(inside)
            });
            mesh.positions.push(pos);
            mesh.normals.push(n.unwrap_or(fallback));
            mesh.uvs.push(DVec2::new(v, w));
        }
    }
    debug_assert_eq!(mesh.positions.len(), count(m));
    for b in 0..m {
        for a in 0..(m - b) {
            // (u, v, w) corners in the order U, V, W: the point with more u
            // first; the normal is (F_V − F_U) × (F_W − F_U)
            mesh.triangles.push([id(a, b), id(a + 1, b), id(a, b + 1)]);
            if a + 1 < m - b {
                mesh.triangles
                    .push([id(a + 1, b), id(a + 1, b + 1), id(a, b + 1)]);
            }
        }
    }
    Ok(mesh)
}

/// The most pieces [`depth_for`] examines before it gives up.
pub const MAX_PIECES: usize = 1 << 18;

/// A depth `L` at which every piece of the `4^L` of the 1-to-4 subdivision
/// is within `tol` of its flat triangle: the subdivision stops in each
/// region at a piece within `tol/2` (whose pieces at any depth are then
/// within `tol`: a piece's difference from its flat triangle is the
/// parent's difference `D` less the linear function through `D` at the
/// piece's corners, and both are bounded by the largest control point of
/// `D`, since the piece's net of `D` is made of blossom values of `D` inside
/// the parent, convex combinations of its net), and `L` is the deepest of
/// those stops.
///
/// # Errors
/// [`Error::InvalidTolerance`]; [`Error::TooLarge`] beyond
/// [`MAX_DEPTH`] halvings or [`MAX_PIECES`] pieces examined.
pub fn depth_for(p: &TriangularPatch<DVec3>, tol: f64) -> Result<usize> {
    crate::vector::check_tolerance(tol)?;
    let mut stack: Vec<(TriangularPatch<DVec3>, usize)> = alloc::vec![(p.clone(), 0)];
    let (mut deepest, mut seen) = (0, 0);
    while let Some((q, depth)) = stack.pop() {
        seen += 1;
        if flatness(&q) <= tol / 2.0 {
            deepest = deepest.max(depth);
            continue;
        }
        if depth == MAX_DEPTH || seen + stack.len() + 4 > MAX_PIECES {
            return Err(Error::TooLarge {
                what: "triangular tessellation (tolerance too small for the patch)",
                requested: seen + stack.len() + 4,
            });
        }
        stack.extend(
            // by blossoms inside the piece (stable: no extrapolation)
            q.split4().patches.into_iter().map(|c| (c, depth + 1)),
        );
    }
    Ok(deepest)
}

/// The mesh of `p` within the chordal tolerance `tol`: the uniform grid of
/// `2^L` segments per edge for the depth `L` of [`depth_for`], so that
/// every triangle is within `tol` of the patch over it (proved, not
/// sampled).
///
/// ```
/// use casteljau::triangle::{TriangularPatch, tessellate::tessellate};
/// use glam::DVec3;
/// let dome = TriangularPatch::new(2, vec![
///     DVec3::new(0.0, 1.0, 0.0),
///     DVec3::new(0.0, 0.5, 0.5), DVec3::new(0.5, 0.5, 0.5),
///     DVec3::ZERO, DVec3::new(0.5, 0.0, 0.5), DVec3::X,
/// ])?;
/// let mesh = tessellate(&dome, 1e-3)?;
/// assert!(mesh.triangles.len() >= 64);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`depth_for`] and [`tessellate_uniform`].
pub fn tessellate(p: &TriangularPatch<DVec3>, tol: f64) -> Result<SurfaceMesh> {
    let depth = depth_for(p, tol)?;
    tessellate_uniform(p, 1 << depth)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dome(n: usize) -> TriangularPatch<DVec3> {
        TriangularPatch::new(
            n,
            indices(n)
                .map(|[i, j, k]| {
                    let (a, b, c) = (
                        i as f64 / n as f64,
                        j as f64 / n as f64,
                        k as f64 / n as f64,
                    );
                    DVec3::new(a + 0.5 * b, 0.8 * b, 2.0 * a * b + 1.5 * b * c + a * c)
                })
                .collect(),
        )
        .unwrap()
    }

    #[test]
    fn the_mesh_holds_the_grid_faces_outward_and_meets_its_tolerance() {
        let p = dome(3);
        let m = tessellate_uniform(&p, 4).unwrap();
        assert_eq!((m.positions.len(), m.triangles.len()), (15, 16));
        // every vertex is on the patch, every triangle faces its normals
        for (q, uv) in m.positions.iter().zip(&m.uvs) {
            let b = [1.0 - uv.x - uv.y, uv.x, uv.y];
            assert!((*q - p.eval(b).unwrap()).length() < 1e-14);
        }
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| i as usize);
            let face = (m.positions[b] - m.positions[a]).cross(m.positions[c] - m.positions[a]);
            assert!(face.dot(m.normals[a] + m.normals[b] + m.normals[c]) > 0.0);
        }
        // each edge of the grid is shared by at most two triangles and the
        // border is the 3m edges of the boundary: no cracks, no holes
        let mut edges = alloc::collections::BTreeMap::new();
        for t in &m.triangles {
            for e in 0..3 {
                let (a, b) = (t[e], t[(e + 1) % 3]);
                *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        assert!(edges.values().all(|c| *c <= 2));
        assert_eq!(edges.values().filter(|c| **c == 1).count(), 12);
        // the tolerance: centroids of the triangles against the patch
        for tol in [1e-2, 1e-3, 1e-4] {
            let mesh = tessellate(&p, tol).unwrap();
            for t in &mesh.triangles {
                let [a, b, c] = t.map(|i| i as usize);
                let centroid = (mesh.positions[a] + mesh.positions[b] + mesh.positions[c]) / 3.0;
                let uv = (mesh.uvs[a] + mesh.uvs[b] + mesh.uvs[c]) / 3.0;
                let on = p.eval([1.0 - uv.x - uv.y, uv.x, uv.y]).unwrap();
                assert!((on - centroid).length() <= tol, "{tol}");
            }
        }
        // a flat patch needs no subdivision
        let flat = TriangularPatch::new(1, alloc::vec![DVec3::Y, DVec3::ZERO, DVec3::X]).unwrap();
        assert_eq!(depth_for(&flat.elevate().elevate(), 1e-9).unwrap(), 0);
    }

    #[test]
    fn bad_tolerances_and_sizes_are_refused() {
        let p = dome(4);
        assert!(tessellate(&p, 0.0).is_err());
        assert!(tessellate(&p, f64::NAN).is_err());
        assert!(matches!(
            tessellate(&p, 1e-300),
            Err(Error::TooLarge { .. })
        ));
        assert!(tessellate_uniform(&p, 0).is_err());
        assert!(tessellate_uniform(&p, 1 << 13).is_err());
    }
}
