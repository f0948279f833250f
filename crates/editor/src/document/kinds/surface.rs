//! A NURBS surface (lecture ch. 7; chapter §6.22): a net of control points
//! with positive weights on knots in `u` and `v`. Bézier and B-spline
//! patches are the case of unit weights (and, for a Bézier patch, knots
//! without interior values). Its handles are the net's points in space; the
//! 3D view draws it shaded, with its isoparametric lines and its net. It
//! may be trimmed (lecture §7.7) by closed loops in its parameter domain,
//! an outer one and holes, each a polyline or the closed cubic B-spline its
//! points control.

use casteljau::BSplineCurve;
use casteljau::KnotVector;
use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::ParamSurface as _;
use casteljau::surface::trim::{Contour, TrimmedSurface};
use casteljau::surface::{Direction, NurbsSurface};
use serde::{Deserialize, Serialize};

use super::SceneObject;
use super::degree_word;
use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};

/// A closed loop in a surface's parameter domain: its points in `(u, v)`,
/// the last joined to the first, as a polyline or as the closed uniform
/// cubic B-spline they control (`spline`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrimLoop {
    /// The points (not repeated at the end).
    pub points: Vec<DVec2>,
    /// Whether the loop is the closed cubic B-spline of its points.
    #[serde(default)]
    pub spline: bool,
}

impl TrimLoop {
    /// The loop as a contour of the core.
    ///
    /// # Errors
    /// [`Refused`] for fewer than 3 points; as the core's B-spline.
    pub fn contour(&self) -> Result<Contour, Refused> {
        let n = self.points.len();
        if n < 3 {
            return refuse("a trim loop needs at least 3 points");
        }
        if self.spline {
            // the points wrapped round: n + 3 control points on uniform
            // knots close the curve with C2 continuity
            let wrapped: Vec<DVec2> = (0..n + 3).map(|k| self.points[k % n]).collect();
            let knots = (0..n + 7).map(|k| k as f64).collect();
            let c = BSplineCurve::new(KnotVector::new(knots, 3)?, wrapped)?;
            Ok(Contour::BSpline(c))
        } else {
            let mut p = self.points.clone();
            p.push(p[0]);
            Ok(Contour::Polyline(p))
        }
    }

    /// The loop as a polyline to draw (a spline flattened to `1e-4` of the
    /// parameters), closed.
    pub fn polyline(&self) -> Vec<DVec2> {
        match self.contour() {
            Ok(Contour::BSpline(c)) => {
                let d = c.domain();
                (0..=(24 * self.points.len()))
                    .map(|k| c.eval(d.global(k as f64 / (24 * self.points.len()) as f64)))
                    .collect()
            }
            _ => {
                let mut p = self.points.clone();
                if let Some(first) = p.first().copied() {
                    p.push(first);
                }
                p
            }
        }
    }
}

/// `s` trimmed by `loops`, the outer one first (`None` for no loops).
fn trimmed(
    s: &NurbsSurface<DVec3>,
    loops: &[TrimLoop],
) -> Result<Option<TrimmedSurface<NurbsSurface<DVec3>>>, Refused> {
    let Some((outer, holes)) = loops.split_first() else {
        return Ok(None);
    };
    let holes = holes
        .iter()
        .map(TrimLoop::contour)
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Some(TrimmedSurface::new(
        s.clone(),
        outer.contour()?,
        holes,
    )?))
}

/// A named NURBS surface, trimmed or not.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SurfaceData", into = "SurfaceData")]
pub struct SurfaceObject {
    /// The name shown in the object list.
    pub name: String,
    /// The surface.
    pub surface: NurbsSurface<DVec3>,
    /// The control points and weights, row by row (kept beside the surface
    /// so that the handles borrow them).
    points: Vec<DVec3>,
    weights: Vec<f64>,
    /// The trim loops, the outer one first (none: untrimmed), validated.
    trim: Vec<TrimLoop>,
}

/// The serialized form of a [`SurfaceObject`]: its name, surface and trim.
#[derive(Clone, Serialize, Deserialize)]
struct SurfaceData {
    name: String,
    surface: NurbsSurface<DVec3>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    trim: Vec<TrimLoop>,
}

impl TryFrom<SurfaceData> for SurfaceObject {
    type Error = String;
    fn try_from(d: SurfaceData) -> Result<Self, String> {
        SurfaceObject::new(d.name, d.surface)
            .with_trim(d.trim)
            .map_err(|e| e.to_string())
    }
}

impl From<SurfaceObject> for SurfaceData {
    fn from(o: SurfaceObject) -> Self {
        SurfaceData {
            name: o.name,
            surface: o.surface,
            trim: o.trim,
        }
    }
}

impl SurfaceObject {
    /// The surface under `name`.
    pub fn new(name: impl Into<String>, surface: NurbsSurface<DVec3>) -> Self {
        let (points, weights) = (surface.points(), surface.weights());
        SurfaceObject {
            name: name.into(),
            surface,
            points,
            weights,
            trim: Vec::new(),
        }
    }

    /// The surface trimmed by `loops`, the outer one first (lecture §7.7;
    /// none: untrimmed).
    ///
    /// # Errors
    /// [`Refused`]: a loop of fewer than 3 points, crossing itself, leaving
    /// the domain; holes outside the outer loop, meeting it or each other.
    pub fn with_trim(mut self, loops: Vec<TrimLoop>) -> Result<Self, Refused> {
        trimmed(&self.surface, &loops)?;
        self.trim = loops;
        Ok(self)
    }

    /// The trim loops, the outer one first (empty: untrimmed).
    pub fn trim(&self) -> &[TrimLoop] {
        &self.trim
    }

    /// The shape `(rows, columns)` of the net.
    pub fn shape(&self) -> (usize, usize) {
        self.surface.homogeneous().shape()
    }

    /// Rebuilds with new control points or weights (validated by the core).
    fn rebuild(&mut self, points: Vec<DVec3>, weights: Vec<f64>) -> Result<(), Refused> {
        let h = self.surface.homogeneous();
        let s = NurbsSurface::new(h.knots_u().clone(), h.knots_v().clone(), points, weights)?;
        self.replace(s)
    }

    /// Replaces the surface, keeping the name and the trim (refused if the
    /// trim does not fit the new surface's domain).
    fn replace(&mut self, s: NurbsSurface<DVec3>) -> Result<(), Refused> {
        let next = SurfaceObject::new(self.name.clone(), s)
            .with_trim(self.trim.clone())
            .map_err(|e| Refused(format!("{e} (the trim loops must stay in the domain)")))?;
        *self = next;
        Ok(())
    }
}

impl ObjectKind for SurfaceObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        let (n, m) = self.surface.degree();
        let (r, c) = self.shape();
        let rational = self.weights.iter().any(|w| *w != 1.0);
        let what = if rational {
            "NURBS surface"
        } else {
            "B-spline surface"
        };
        if n == m {
            format!("{} {what}, {r} × {c} points", degree_word(n))
        } else {
            format!("degree {n} × {m} {what}, {r} × {c} points")
        }
    }

    fn heap_bytes(&self) -> usize {
        let h = self.surface.homogeneous();
        let knots = h.knots_u().knots().len() + h.knots_v().knots().len();
        let trim: usize = self.trim.iter().map(|l| l.points.len() * 2).sum();
        self.name.len() + (h.net().len() * 4 + self.points.len() * 4 + knots + trim) * F64
    }

    fn surface(&self) -> Option<&NurbsSurface<DVec3>> {
        Some(&self.surface)
    }

    fn points3(&self) -> &[DVec3] {
        &self.points
    }

    fn weights(&self) -> Option<&[f64]> {
        Some(&self.weights)
    }

    fn degree(&self) -> usize {
        let (n, m) = self.surface.degree();
        n.max(m)
    }

    /// The net and its handles; the 3D view draws the surface itself with
    /// the display the user chose (shaded, colour-mapped, striped, ...).
    fn shape3(&self) -> Shape3 {
        let mut shape = Shape3::default();
        let (rows, cols) = self.shape();
        for i in 0..rows {
            shape
                .net
                .push(self.points[i * cols..(i + 1) * cols].to_vec());
        }
        for j in 0..cols {
            shape
                .net
                .push((0..rows).map(|i| self.points[i * cols + j]).collect());
        }
        shape.handles = self.points.clone();
        shape
    }

    fn move_point(&mut self, index: usize, to: casteljau::glam::DVec2) -> Result<(), Refused> {
        let _ = (index, to);
        refuse("a surface's points move in space (the 3D view)")
    }

    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        if index >= self.points.len() {
            return refuse(&format!("there is no control point {index}"));
        }
        let mut pts = self.points.clone();
        pts[index] = to;
        self.rebuild(pts, self.weights.clone())
    }

    fn translate_points3(&mut self, indices: &[usize], by: DVec3) -> Result<(), Refused> {
        if !by.is_finite() {
            return refuse("the displacement must be finite");
        }
        let mut pts = self.points.clone();
        for &k in indices {
            let Some(p) = pts.get_mut(k) else {
                return refuse(&format!("there is no control point {k}"));
            };
            *p += by;
        }
        self.rebuild(pts, self.weights.clone())
    }

    fn set_points3(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        if points.len() != self.points.len() {
            return refuse(&format!(
                "{} points given for {} control points",
                points.len(),
                self.points.len()
            ));
        }
        self.rebuild(points.to_vec(), self.weights.clone())
    }

    fn trim_loops(&self) -> Option<&[TrimLoop]> {
        Some(&self.trim)
    }

    fn to_trimmed(&self) -> Option<TrimmedSurface<NurbsSurface<DVec3>>> {
        trimmed(&self.surface, &self.trim).ok().flatten()
    }

    fn set_trim(&mut self, loops: Vec<TrimLoop>) -> Result<(), Refused> {
        let next = self.clone().with_trim(loops)?;
        *self = next;
        Ok(())
    }

    fn split_surface(&self, at: DVec2) -> Result<Vec<SceneObject>, Refused> {
        if !self.trim.is_empty() {
            return refuse("remove the trim before splitting the surface (its loops would be cut)");
        }
        let (du, dv) = self.surface.domain();
        let inside = |i: casteljau::Interval, t: f64| t > i.start() && t < i.end();
        let (su, sv) = (inside(du, at.x), inside(dv, at.y));
        if !su && !sv {
            return refuse("pick (u, v) inside the domain to split there");
        }
        let mut parts = vec![self.surface.clone()];
        if su {
            parts = parts
                .iter()
                .map(|s| s.split(Direction::U, at.x))
                .collect::<Result<Vec<_>, _>>()?
                .into_iter()
                .flat_map(|(a, b)| [a, b])
                .collect();
        }
        if sv {
            parts = parts
                .iter()
                .map(|s| s.split(Direction::V, at.y))
                .collect::<Result<Vec<_>, _>>()?
                .into_iter()
                .flat_map(|(a, b)| [a, b])
                .collect();
        }
        let n = parts.len();
        Ok(parts
            .into_iter()
            .enumerate()
            .map(|(k, s)| SurfaceObject::new(format!("{} ({}/{n})", self.name, k + 1), s).into())
            .collect())
    }

    fn set_weight(&mut self, index: usize, weight: f64) -> Result<(), Refused> {
        if !(weight > 0.0 && weight.is_finite()) {
            return refuse("weights must be positive");
        }
        let mut w = self.weights.clone();
        if index >= w.len() {
            return refuse(&format!("there is no control point {index}"));
        }
        w[index] = weight;
        self.rebuild(self.points.clone(), w)
    }

    fn knots(&self) -> Option<&KnotVector> {
        Some(self.surface.homogeneous().knots_u())
    }

    fn knots_in(&self, dir: Direction) -> Option<&KnotVector> {
        let h = self.surface.homogeneous();
        Some(match dir {
            Direction::U => h.knots_u(),
            Direction::V => h.knots_v(),
        })
    }

    fn removal_bound(&self, dir: Direction, knot: f64) -> Option<f64> {
        Some(self.surface.remove_knot(dir, knot, f64::MAX).ok()?.error)
    }

    fn insert_knot(&mut self, dir: Direction, knot: f64) -> Result<(), Refused> {
        let s = self.surface.insert_knot(dir, knot)?;
        self.replace(s)
    }

    fn remove_knot(&mut self, dir: Direction, knot: f64, tol: f64) -> Result<(), Refused> {
        let removed = self
            .surface
            .remove_knot(dir, knot, tol)
            .map_err(|e| super::knots::removal_refused(e, knot, tol))?;
        self.replace(removed.curve)
    }

    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        let h = self.surface.homogeneous();
        let (mut ku, mut kv) = (h.knots_u().clone(), h.knots_v().clone());
        match dir {
            Direction::U => ku = super::knots::moved(&ku, index, to)?,
            Direction::V => kv = super::knots::moved(&kv, index, to)?,
        }
        let s = NurbsSurface::new(ku, kv, self.points.clone(), self.weights.clone())?;
        self.replace(s)
    }

    fn elevate(&mut self) -> Result<(), Refused> {
        let s = self.surface.elevate(Direction::U)?.elevate(Direction::V)?;
        self.replace(s)
    }

    fn refine_midpoints(&mut self) -> Result<(), Refused> {
        let h = self.surface.homogeneous();
        let (mu, mv) = (
            super::knots::midpoints(h.knots_u()),
            super::knots::midpoints(h.knots_v()),
        );
        let s = self
            .surface
            .refine(Direction::U, &mu)?
            .refine(Direction::V, &mv)?;
        self.replace(s)
    }
}
