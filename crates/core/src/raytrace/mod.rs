//! Ray tracing of patches by Bézier clipping (lecture ch. 8): every hit
//! of a ray with a Bézier, rational Bézier, B-spline, NURBS or trimmed
//! surface, with its ray parameter, surface parameters, point and normal,
//! to an explicit accuracy, and on request the whole clipping record.
//!
//! [`RayIntersect`] is the capability: [`RayIntersect::intersect_ray`]
//! lists the hits with `t ≥ 0` by increasing `t`. B-spline and NURBS
//! surfaces are traced through their Bézier patches ([`Ray`]s miss the
//! patches whose control boxes they miss), and a trimmed surface keeps the
//! hits inside its contours by the parity test of lecture §7.7.
//!
//! ```
//! use casteljau::glam::DVec3;
//! use casteljau::raytrace::{Ray, RayIntersect};
//! use casteljau::surface::BezierPatch;
//! // lecture ch. 8 [derived]: the bilinear patch F(u, v) = (u, v, 0)
//! let p = BezierPatch::new(vec![
//!     vec![DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.0, 1.0, 0.0)],
//!     vec![DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 0.0)],
//! ])?;
//! let ray = Ray::new(DVec3::new(0.3, 0.6, 1.0), DVec3::new(0.0, 0.0, -1.0))?;
//! let hits = p.intersect_ray(&ray, 1e-12)?;
//! assert_eq!(hits.len(), 1);
//! assert!((hits[0].t - 1.0).abs() < 1e-14);
//! assert!((hits[0].uv.x - 0.3).abs() < 1e-14 && (hits[0].uv.y - 0.6).abs() < 1e-14);
//! # Ok::<(), casteljau::Error>(())
//! ```

mod bvh;
mod clip;
mod net;
mod ray;
mod render;
mod scene;

use alloc::vec::Vec;
use glam::{DVec2, DVec3, DVec4};

pub use bvh::{Aabb, Bvh};
pub use clip::{ClipRecord, ClipStep, DomainBox, MAX_BOXES};
pub use ray::Ray;
pub use render::{
    Camera, Image, MAX_IMAGE_SIDE, MAX_REFLECTIONS, Progress, RenderOptions, render, render_tile,
};
pub use scene::{Light, Material, Scene, SceneHit, Trim, ray_triangle};

use crate::error::Result;
use crate::surface::{
    BSplineSurface, BezierPatch, NurbsSurface, RationalBezierPatch, TrimmedSurface,
};

/// A hit of a ray with a surface.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Hit {
    /// The ray parameter: the hit is `origin + t direction`.
    pub t: f64,
    /// The surface parameters.
    pub uv: DVec2,
    /// The surface point `F(u, v)`.
    pub point: DVec3,
    /// The unit normal `F_u × F_v` (not turned to face the ray; zero where
    /// the surface has none).
    pub normal: DVec3,
    /// The distance from the point to the ray after Newton's polish.
    pub residual: f64,
}

/// Surfaces a ray can be traced against.
pub trait RayIntersect {
    /// Every hit of `ray` with `t ≥ 0`, by increasing `t`, each within
    /// `accuracy` of the ray (then polished by Newton's method).
    ///
    /// # Errors
    /// [`crate::Error::InvalidTolerance`] for an accuracy that is not
    /// positive and finite; [`crate::Error::NonFinite`] where the
    /// projection of the patch overflows.
    fn intersect_ray(&self, ray: &Ray, accuracy: f64) -> Result<Vec<Hit>>;

    /// The nearest hit with `t ≥ 0`, if any.
    ///
    /// # Errors
    /// As [`RayIntersect::intersect_ray`].
    fn nearest_hit(&self, ray: &Ray, accuracy: f64) -> Result<Option<Hit>> {
        Ok(self.intersect_ray(ray, accuracy)?.into_iter().next())
    }
}

/// The hits of `ray` with the homogeneous patch `h` (its weights of one
/// strict sign), with the clipping recorded into `record` when given.
fn trace<H: clip::Homogeneous + ?Sized>(
    h: &H,
    ray: &Ray,
    accuracy: f64,
    record: Option<&mut ClipRecord>,
) -> Result<Vec<Hit>> {
    let accuracy = crate::curve::intersect::check_accuracy(accuracy)?;
    let (rows, cols) = h.shape();
    // the net on the stack for the common sizes
    match rows * cols {
        0..=16 => trace_in(
            h,
            ray,
            accuracy,
            record,
            net::Net {
                rows,
                cols,
                pts: [DVec2::ZERO; 16],
            },
        ),
        17..=64 => trace_in(
            h,
            ray,
            accuracy,
            record,
            net::Net {
                rows,
                cols,
                pts: [DVec2::ZERO; 64],
            },
        ),
        n => trace_in(
            h,
            ray,
            accuracy,
            record,
            net::Net {
                rows,
                cols,
                pts: alloc::vec![DVec2::ZERO; n],
            },
        ),
    }
}

/// [`trace`] with the projected net in `net`'s buffer.
fn trace_in<H: clip::Homogeneous + ?Sized, P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    h: &H,
    ray: &Ray,
    accuracy: f64,
    record: Option<&mut ClipRecord>,
    mut net: net::Net<P>,
) -> Result<Vec<Hit>> {
    let projection = clip::project(h, ray, &mut net)?;
    // (R, S) is w(u, v) times the distance to the ray's line: its bound
    // is the accuracy times the smallest weight
    let tol = accuracy * projection.wmin;
    let mut hits: Vec<Hit> = Vec::new();
    clip::candidates(&net, &projection, tol, record, |uv| {
        let (point, normal) = clip::point_normal(h, uv.x, uv.y);
        let t = ray.param_of(point);
        let residual = (point - ray.at(t)).length();
        if t >= 0.0 && residual <= accuracy && point.is_finite() {
            hits.push(Hit {
                t,
                uv,
                point,
                normal,
                residual,
            });
        }
    });
    let mut out = merge(hits);
    out.sort_by(|a, b| a.t.total_cmp(&b.t));
    Ok(out)
}

/// The parameter distance within which hits are one (the boxes that
/// converged round one hit, or round a grazing ray's touching point).
const SAME_HIT: f64 = 1e-6;

/// One hit per cluster of hits chained within [`SAME_HIT`] in the
/// parameters, the one nearest the ray.
fn merge(hits: Vec<Hit>) -> Vec<Hit> {
    let n = hits.len();
    if n <= 1 {
        return hits;
    }
    let mut root: Vec<usize> = (0..n).collect();
    fn find(root: &mut [usize], mut i: usize) -> usize {
        while root[i] != i {
            root[i] = root[root[i]];
            i = root[i];
        }
        i
    }
    for i in 0..n {
        for j in i + 1..n {
            if (hits[i].uv - hits[j].uv).length() <= SAME_HIT {
                let (a, b) = (find(&mut root, i), find(&mut root, j));
                root[a] = b;
            }
        }
    }
    let mut best: Vec<Option<Hit>> = alloc::vec![None; n];
    for (i, h) in hits.iter().enumerate() {
        let r = find(&mut root, i);
        if best[r].is_none_or(|b| h.residual < b.residual) {
            best[r] = Some(*h);
        }
    }
    best.into_iter().flatten().collect()
}

/// The hits of `ray` with `patch` and the whole clipping record (lecture
/// Figs. 8.2 to 8.5): each step's box, projected net, line, diagram, hull
/// and interval, the splits and the boxes that converged.
///
/// # Errors
/// As [`RayIntersect::intersect_ray`].
pub fn intersect_recorded(
    patch: &RationalBezierPatch<DVec3>,
    ray: &Ray,
    accuracy: f64,
) -> Result<(Vec<Hit>, ClipRecord)> {
    let mut record = ClipRecord::default();
    let hits = trace(patch.homogeneous(), ray, accuracy, Some(&mut record))?;
    Ok((hits, record))
}

/// The homogeneous form of a polynomial patch (weights 1).
fn lift(p: &BezierPatch<DVec3>) -> Result<BezierPatch<DVec4>> {
    let (rows, cols) = p.shape();
    BezierPatch::from_net(rows, cols, p.net().iter().map(|q| q.extend(1.0)).collect())
}

impl RayIntersect for BezierPatch<DVec3> {
    /// The hits (as [`RayIntersect::intersect_ray`]), none without
    /// clipping where the ray misses the box of the control points.
    fn intersect_ray(&self, ray: &Ray, accuracy: f64) -> Result<Vec<Hit>> {
        let accuracy = crate::curve::intersect::check_accuracy(accuracy)?;
        if !may_meet(self.net().iter().copied(), ray, accuracy) {
            return Ok(Vec::new());
        }
        trace(self, ray, accuracy, None)
    }
}

impl RayIntersect for RationalBezierPatch<DVec3> {
    fn intersect_ray(&self, ray: &Ray, accuracy: f64) -> Result<Vec<Hit>> {
        trace(self.homogeneous(), ray, accuracy, None)
    }
}

/// Whether the ray meets the bounding box of the control points `net`
/// (whose hull holds the patch) widened by `slack`.
fn may_meet(net: impl Iterator<Item = DVec3>, ray: &Ray, slack: f64) -> bool {
    let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
    for p in net {
        lo = lo.min(p);
        hi = hi.max(p);
    }
    let (lo, hi) = (lo - DVec3::splat(slack), hi + DVec3::splat(slack));
    // the slab test
    let (o, d) = (ray.origin(), ray.direction());
    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
    for k in 0..3 {
        if d[k] == 0.0 {
            if o[k] < lo[k] || o[k] > hi[k] {
                return false;
            }
            continue;
        }
        let (a, b) = ((lo[k] - o[k]) / d[k], (hi[k] - o[k]) / d[k]);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
    }
    t0 <= t1
}

/// The breakpoints of a knot vector inside its domain.
fn breaks(k: &crate::curve::bspline::KnotVector) -> Vec<f64> {
    let d = k.domain();
    k.distinct()
        .into_iter()
        .map(|(x, _)| x)
        .filter(|x| *x >= d.start() && *x <= d.end())
        .collect()
}

/// The hits of `ray` with the patches `(span in u, span in v, patch)` of
/// a surface with breakpoints `bu`, `bv`, in the surface's parameters.
fn trace_spans(
    patches: &[(usize, usize, BezierPatch<DVec4>)],
    bu: &[f64],
    bv: &[f64],
    ray: &Ray,
    accuracy: f64,
) -> Result<Vec<Hit>> {
    let mut hits = Vec::new();
    for (a, b, h) in patches {
        if !may_meet(h.net().iter().map(|q| q.truncate() / q.w), ray, accuracy) {
            continue;
        }
        let (u0, u1) = (bu[*a], bu[*a + 1]);
        let (v0, v1) = (bv[*b], bv[*b + 1]);
        for mut x in trace(h, ray, accuracy, None)? {
            x.uv = DVec2::new(u0 + (u1 - u0) * x.uv.x, v0 + (v1 - v0) * x.uv.y);
            hits.push(x);
        }
    }
    hits.sort_by(|a, b| a.t.total_cmp(&b.t));
    // a hit on an edge shared by two patches counts once
    let mut out: Vec<Hit> = Vec::with_capacity(hits.len());
    for h in hits {
        if !out.last().is_some_and(|l| {
            (l.point - h.point).length() <= accuracy && (l.t - h.t).abs() <= accuracy
        }) {
            out.push(h);
        }
    }
    Ok(out)
}

impl RayIntersect for BSplineSurface<DVec3> {
    fn intersect_ray(&self, ray: &Ray, accuracy: f64) -> Result<Vec<Hit>> {
        let patches: Vec<(usize, usize, BezierPatch<DVec4>)> = self
            .to_bezier_patches()?
            .into_iter()
            .map(|(a, b, p)| Ok((a, b, lift(&p)?)))
            .collect::<Result<_>>()?;
        trace_spans(
            &patches,
            &breaks(self.knots_u()),
            &breaks(self.knots_v()),
            ray,
            accuracy,
        )
    }
}

impl RayIntersect for NurbsSurface<DVec3> {
    fn intersect_ray(&self, ray: &Ray, accuracy: f64) -> Result<Vec<Hit>> {
        let h = self.homogeneous();
        let patches = h.to_bezier_patches()?;
        trace_spans(
            &patches,
            &breaks(h.knots_u()),
            &breaks(h.knots_v()),
            ray,
            accuracy,
        )
    }
}

impl<S: RayIntersect + crate::surface::ParamSurface> RayIntersect for TrimmedSurface<S> {
    /// The hits on the surface whose parameters lie inside the trimmed
    /// domain (lecture §7.7: an odd number of crossings of the outer
    /// contour, an even number of every inner one).
    fn intersect_ray(&self, ray: &Ray, accuracy: f64) -> Result<Vec<Hit>> {
        let mut out = Vec::new();
        for h in self.surface().intersect_ray(ray, accuracy)? {
            if self.contains(h.uv)? {
                out.push(h);
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests;
