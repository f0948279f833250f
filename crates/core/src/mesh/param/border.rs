//! The map of the border vertices into the plane (lecture §10.3.2): onto
//! a circle by chord length, onto a polygon with chosen corners, by
//! projection onto the least-squares plane, or given.

use alloc::vec;
use alloc::vec::Vec;
use core::f64::consts::TAU;
use glam::{DVec2, DVec3};

use crate::error::{Error, MeshError, Result};
use crate::mesh::{HalfEdgeMesh, VertexId};

/// How the border vertices are placed in the plane. Every map but
/// [`BorderMap::Fixed`] places them in the unit square, counter-clockwise
/// where the mesh's faces are.
#[derive(Clone, Debug, PartialEq)]
pub enum BorderMap {
    /// On the circle inscribed in the unit square, spaced by chord length
    /// (lecture §10.3.2 (i)).
    Circle,
    /// On a convex polygon whose corners are the given border vertices:
    /// the unit square for four (the first given at the origin, the
    /// others counter-clockwise in the order of the border loop), a
    /// regular polygon inscribed in the circle of [`BorderMap::Circle`]
    /// otherwise (the first at angle 0); the vertices between two corners
    /// spaced by chord length along the side (lecture §10.3.2 (ii)).
    Polygon(Vec<VertexId>),
    /// Projected onto the least-squares plane of the border, scaled into
    /// the unit square (lecture §10.3.2 (iii)); the border may fold or be
    /// concave there, which can fold the parametrization.
    Projection,
    /// Given: a position for every border vertex.
    Fixed(Vec<(VertexId, DVec2)>),
}

/// The border loop counter-clockwise (the border half-edges run the other
/// way round the faces).
pub(crate) fn border_loop(mesh: &HalfEdgeMesh) -> Result<Vec<VertexId>> {
    let t = mesh.topology();
    if t.components != 1 || t.borders != 1 || t.genus != 0 {
        return Err(MeshError::NotADisc {
            components: t.components,
            borders: t.borders,
        }
        .into());
    }
    let mut lp = mesh.border_loops().remove(0);
    lp.reverse();
    Ok(lp)
}

/// The cumulative chord lengths along `pts` and back to the first, from 0
/// (the last entry is the whole length).
fn chord_lengths(pts: &[DVec3]) -> Vec<f64> {
    let mut s = vec![0.0];
    for k in 0..pts.len() {
        let d = (pts[(k + 1) % pts.len()] - pts[k]).length();
        s.push(s[k] + d);
    }
    s
}

impl BorderMap {
    /// The positions of the border loop `lp` (counter-clockwise) of
    /// `mesh`, in its order.
    pub(crate) fn place(&self, mesh: &HalfEdgeMesh, lp: &[VertexId]) -> Result<Vec<DVec2>> {
        let pos = |v: &VertexId| mesh.positions()[v.0 as usize];
        let pts: Vec<DVec3> = lp.iter().map(pos).collect();
        match self {
            BorderMap::Circle => {
                let s = chord_lengths(&pts);
                let total = s[pts.len()];
                if total <= 0.0 || !total.is_finite() {
                    return Err(Error::Degenerate {
                        what: "border of zero length",
                    });
                }
                Ok(s[..pts.len()]
                    .iter()
                    .map(|si| {
                        let (sin, cos) = crate::math::sin_cos(TAU * si / total);
                        DVec2::new(0.5 + 0.5 * cos, 0.5 + 0.5 * sin)
                    })
                    .collect())
            }
            BorderMap::Polygon(corners) => {
                if corners.len() < 3 {
                    return Err(Error::TooShort {
                        what: "polygon corners",
                        needed: 3,
                        got: corners.len(),
                    });
                }
                // the corners' places on the loop, in loop order
                let mut at: Vec<usize> = Vec::with_capacity(corners.len());
                for (k, c) in corners.iter().enumerate() {
                    let Some(i) = lp.iter().position(|v| v == c) else {
                        return Err(Error::IndexOutOfRange {
                            what: "border vertices (a polygon corner is not on the border)",
                            index: c.0 as usize,
                            len: mesh.vertex_count(),
                        });
                    };
                    if at.contains(&i) {
                        return Err(Error::Coincident {
                            what: "polygon corners",
                            index: k,
                        });
                    }
                    at.push(i);
                }
                // loop order, from the first corner given
                let first = at[0];
                at.sort_unstable_by_key(|i| (*i + lp.len() - first) % lp.len());
                let n = at.len();
                let corner_uv: Vec<DVec2> = if n == 4 {
                    vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]
                } else {
                    (0..n)
                        .map(|k| {
                            let (sin, cos) = crate::math::sin_cos(TAU * k as f64 / n as f64);
                            DVec2::new(0.5 + 0.5 * cos, 0.5 + 0.5 * sin)
                        })
                        .collect()
                };
                let s = chord_lengths(&pts);
                let mut uv = vec![DVec2::ZERO; lp.len()];
                for k in 0..n {
                    let (a, b) = (at[k], at[(k + 1) % n]);
                    // the loop from corner a to corner b, wrapping round
                    let len = |i: usize| {
                        if i >= a {
                            s[i] - s[a]
                        } else {
                            s[lp.len()] - s[a] + s[i]
                        }
                    };
                    let side = if b > a {
                        s[b] - s[a]
                    } else {
                        s[lp.len()] - s[a] + s[b]
                    };
                    if side <= 0.0 {
                        return Err(Error::Degenerate {
                            what: "polygon side of zero length",
                        });
                    }
                    let mut i = a;
                    while i != b {
                        let t = len(i) / side;
                        uv[i] = corner_uv[k].lerp(corner_uv[(k + 1) % n], t);
                        i = (i + 1) % lp.len();
                    }
                }
                Ok(uv)
            }
            BorderMap::Projection => {
                let (c, [e1, e2, _]) = principal_axes(&pts)?;
                let flat: Vec<DVec2> = pts
                    .iter()
                    .map(|p| DVec2::new((*p - c).dot(e1), (*p - c).dot(e2)))
                    .collect();
                // counter-clockwise: the signed area of the projected loop
                let area: f64 = (0..flat.len())
                    .map(|k| flat[k].perp_dot(flat[(k + 1) % flat.len()]))
                    .sum();
                let flat: Vec<DVec2> = if area < 0.0 {
                    flat.iter().map(|p| DVec2::new(p.x, -p.y)).collect()
                } else {
                    flat
                };
                let (lo, hi) = flat.iter().fold(
                    (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                    |(lo, hi), p| (lo.min(*p), hi.max(*p)),
                );
                let size = (hi - lo).max_element();
                if size <= 0.0 || !size.is_finite() {
                    return Err(Error::Degenerate {
                        what: "border projected onto a point",
                    });
                }
                Ok(flat.iter().map(|p| (*p - lo) / size).collect())
            }
            BorderMap::Fixed(given) => {
                let mut uv: Vec<Option<DVec2>> = vec![None; lp.len()];
                for (k, (v, p)) in given.iter().enumerate() {
                    if !p.is_finite() {
                        return Err(Error::NonFinite {
                            what: "border positions",
                            index: Some(k),
                        });
                    }
                    let Some(i) = lp.iter().position(|w| w == v) else {
                        return Err(Error::IndexOutOfRange {
                            what: "border vertices (a fixed vertex is not on the border)",
                            index: v.0 as usize,
                            len: mesh.vertex_count(),
                        });
                    };
                    if uv[i].replace(*p).is_some() {
                        return Err(Error::Coincident {
                            what: "fixed border vertices",
                            index: k,
                        });
                    }
                }
                uv.into_iter()
                    .map(|p| {
                        p.ok_or(Error::LengthMismatch {
                            what: "fixed border vertices (one for every border vertex)",
                            expected: lp.len(),
                            got: given.len(),
                        })
                    })
                    .collect()
            }
        }
    }
}

/// The centroid of `pts` and the axes of their least-squares plane: the
/// eigenvectors of the covariance by decreasing eigenvalue (the last is
/// the plane's normal), by Jacobi rotations.
fn principal_axes(pts: &[DVec3]) -> Result<(DVec3, [DVec3; 3])> {
    let n = pts.len() as f64;
    let c = pts.iter().copied().sum::<DVec3>() / n;
    let mut a = [[0.0f64; 3]; 3];
    for p in pts {
        let d = (*p - c).to_array();
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += d[i] * d[j];
            }
        }
    }
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..64 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        if off <= 1e-30 * (a[0][0].abs() + a[1][1].abs() + a[2][2].abs()) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + crate::math::sqrt(theta * theta + 1.0));
            let t = if theta == 0.0 { 1.0 } else { t };
            let cs = 1.0 / crate::math::sqrt(t * t + 1.0);
            let sn = t * cs;
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = cs * akp - sn * akq;
                a[k][q] = sn * akp + cs * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = cs * apk - sn * aqk;
                a[q][k] = sn * apk + cs * aqk;
            }
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = cs * vp - sn * vq;
                row[q] = sn * vp + cs * vq;
            }
        }
    }
    let mut order = [0usize, 1, 2];
    order.sort_by(|x, y| a[*y][*y].total_cmp(&a[*x][*x]));
    let axis = |k: usize| DVec3::new(v[0][k], v[1][k], v[2][k]);
    let axes = order.map(axis);
    if !axes.iter().all(|e| e.is_finite()) {
        return Err(Error::NonFinite {
            what: "border positions",
            index: None,
        });
    }
    Ok((c, axes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn principal_axes_find_a_tilted_plane() {
        let n = DVec3::new(1.0, 2.0, 2.0).normalize();
        let e1 = n.any_orthonormal_vector();
        let e2 = n.cross(e1);
        let pts: Vec<DVec3> = (0..20)
            .map(|k| {
                let a = k as f64 * 0.7;
                DVec3::splat(3.0) + e1 * (2.0 * a.cos()) + e2 * a.sin()
            })
            .collect();
        let (_, axes) = principal_axes(&pts).unwrap();
        assert!(axes[2].dot(n).abs() > 1.0 - 1e-12);
    }
}
