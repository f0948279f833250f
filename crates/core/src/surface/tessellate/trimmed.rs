//! Trimmed surfaces triangulated along their contours: the grid points of
//! the adaptive tessellation that lie inside, the contours flattened in the
//! parameter domain as constraint edges of spade's constrained Delaunay
//! triangulation, and the triangles inside kept.

use alloc::vec::Vec;
use glam::{DVec2, DVec3};
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};

use super::{SurfaceMesh, adaptive_grid};
use crate::error::{Error, Result};
use crate::surface::traits::ParamSurfaceDeriv;
use crate::surface::trim::TrimmedSurface;

impl<S: ParamSurfaceDeriv<Point = DVec3>> TrimmedSurface<S> {
    /// The mesh of the trimmed surface: inside, the grid points of
    /// [`adaptive_grid`] for `tol`; along the contours, their points
    /// flattened in the parameter domain to `tol` over the largest first
    /// partial on the grid (so that the border lies within about `tol` of the
    /// true border in space), and cut into pieces that span at most the
    /// grid's smallest step in `u` and in `v` (so that a long straight
    /// stretch of a contour, which is curved on the surface, is followed as
    /// closely as the grid follows the surface). The triangles next to the contours join the two and are
    /// not refined further.
    ///
    /// ```
    /// use casteljau::surface::{BezierPatch, trim::{Contour, TrimmedSurface}};
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::{DVec2, DVec3};
    /// let plane = BezierPatch::new(vec![vec![DVec3::ZERO, DVec3::Y], vec![DVec3::X, DVec3::ONE - DVec3::Z]])?;
    /// let square = Contour::Polyline(vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y, DVec2::ZERO]);
    /// let hole = Contour::Nurbs(NurbsCurve::circle(DVec2::splat(0.5), 0.25)?);
    /// let t = TrimmedSurface::new(plane, square, vec![hole])?;
    /// let m = t.tessellate(1e-3)?;
    /// // the area of the mesh is the square less the hole
    /// let area: f64 = m.triangles.iter().map(|t| {
    ///     let [a, b, c] = t.map(|i| m.positions[i as usize]);
    ///     0.5 * (b - a).cross(c - a).length()
    /// }).sum();
    /// assert!((area - (1.0 - std::f64::consts::PI / 16.0)).abs() < 2e-3);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`adaptive_grid`]; [`Error::Degenerate`] if the flattened contours
    /// come too close to be triangulated; [`Error::TooLarge`] for contours
    /// that need more than [`super::MAX_VERTICES`] points.
    pub fn tessellate(&self, tol: f64) -> Result<SurfaceMesh> {
        let s = self.surface();
        let (us, vs) = adaptive_grid(s, tol, 4)?;
        // the largest first partial on the grid: parameter tolerance
        // (a row of the grid at a time: the batch shares the work of a row)
        let mut speed = 0.0f64;
        let mut row = alloc::vec![[DVec3::ZERO; 3]; vs.len()];
        for u in &us {
            s.eval_grid_partials(core::slice::from_ref(u), &vs, &mut row)?;
            for [_, su, sv] in &row {
                speed = speed.max(su.length()).max(sv.length());
            }
        }
        let ptol = if speed > 0.0 { tol / speed } else { tol };
        let mut cdt: ConstrainedDelaunayTriangulation<Point2<f64>> =
            ConstrainedDelaunayTriangulation::new();
        let bad = |_| Error::Degenerate {
            what: "trimmed tessellation: a point the triangulation cannot take",
        };
        let (hu, hv) = (min_step(&us), min_step(&vs));
        let step = hu.min(hv);
        let mut budget = super::MAX_VERTICES;
        // the contours first, as closed chains of constraint edges
        for c in core::iter::once(self.outer()).chain(self.inner()) {
            let pts = densified(&c.polyline(ptol)?, hu, hv, &mut budget)?;
            let mut handles = Vec::with_capacity(pts.len());
            for p in &pts[..pts.len() - 1] {
                handles.push(cdt.insert(Point2::new(p.x, p.y)).map_err(bad)?);
            }
            for k in 0..handles.len() {
                let (a, b) = (handles[k], handles[(k + 1) % handles.len()]);
                if a != b {
                    if !cdt.can_add_constraint(a, b) {
                        return Err(Error::Degenerate {
                            what: "trimmed tessellation: contours too close for their flattening",
                        });
                    }
                    cdt.add_constraint(a, b);
                }
            }
        }
        // then the grid points strictly inside, away from the contours
        for &u in &us {
            for &v in &vs {
                let p = DVec2::new(u, v);
                if self.contains(p)? && self.distance_to_contours(p) >= 0.25 * step {
                    cdt.insert(Point2::new(u, v)).map_err(bad)?;
                }
            }
        }
        let mut m = SurfaceMesh::default();
        let mut index = alloc::vec![u32::MAX; cdt.num_vertices()];
        for f in cdt.inner_faces() {
            let [a, b, c] = f.positions();
            let centroid = DVec2::new((a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0);
            if !self.contains(centroid)? {
                continue;
            }
            let mut tri = [0u32; 3];
            for (k, vh) in f.vertices().iter().enumerate() {
                let i = vh.fix().index();
                if index[i] == u32::MAX {
                    let p = vh.position();
                    index[i] = m.vertex(s, p.x, p.y)?;
                }
                tri[k] = index[i];
            }
            m.triangles.push(tri);
        }
        Ok(m)
    }
}

/// The closed polyline `pts` with every segment cut into equal pieces that
/// span at most `hu` in `u` and `hv` in `v` (its last point, the first
/// repeated, kept), spending at most `budget` points.
///
/// # Errors
/// [`Error::TooLarge`] beyond the budget.
fn densified(pts: &[DVec2], hu: f64, hv: f64, budget: &mut usize) -> Result<Vec<DVec2>> {
    let mut out = Vec::with_capacity(pts.len());
    for w in pts.windows(2) {
        let d = (w[1] - w[0]).abs();
        let n = (d.x / hu).max(d.y / hv).ceil().max(1.0);
        let n = if n.is_finite() && n < *budget as f64 {
            n as usize
        } else {
            usize::MAX
        };
        if n > *budget {
            return Err(Error::TooLarge {
                what: "trimmed tessellation: contour points",
                requested: n,
            });
        }
        *budget -= n;
        for k in 0..n {
            out.push(w[0].lerp(w[1], k as f64 / n as f64));
        }
    }
    if let Some(last) = pts.last() {
        out.push(*last);
    }
    Ok(out)
}

/// The smallest step of an increasing list.
fn min_step(t: &[f64]) -> f64 {
    t.windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min)
}
