//! A NURBS surface (lecture ch. 7; chapter §6.22): a net of control points
//! with positive weights on knots in `u` and `v`. Bézier and B-spline
//! patches are the case of unit weights (and, for a Bézier patch, knots
//! without interior values). Its handles are the net's points in space; the
//! 3D view draws it shaded, with its isoparametric lines and its net.

use casteljau::KnotVector;
use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::ParamSurface as _;
use casteljau::surface::{Direction, NurbsSurface};
use serde::{Deserialize, Serialize};

use super::SceneObject;
use super::degree_word;
use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};

/// A named NURBS surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "SurfaceData", into = "SurfaceData")]
pub struct SurfaceObject {
    /// The name shown in the object list.
    pub name: String,
    /// The surface.
    pub surface: NurbsSurface<DVec3>,
    /// The control points and weights, row by row (kept beside the surface
    /// so that the handles borrow them).
    points: Vec<DVec3>,
    weights: Vec<f64>,
}

/// The serialized form of a [`SurfaceObject`]: its name and surface.
#[derive(Clone, Serialize, Deserialize)]
struct SurfaceData {
    name: String,
    surface: NurbsSurface<DVec3>,
}

impl From<SurfaceData> for SurfaceObject {
    fn from(d: SurfaceData) -> Self {
        SurfaceObject::new(d.name, d.surface)
    }
}

impl From<SurfaceObject> for SurfaceData {
    fn from(o: SurfaceObject) -> Self {
        SurfaceData {
            name: o.name,
            surface: o.surface,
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
        }
    }

    /// The shape `(rows, columns)` of the net.
    pub fn shape(&self) -> (usize, usize) {
        self.surface.homogeneous().shape()
    }

    /// Rebuilds with new control points or weights (validated by the core).
    fn rebuild(&mut self, points: Vec<DVec3>, weights: Vec<f64>) -> Result<(), Refused> {
        let h = self.surface.homogeneous();
        let s = NurbsSurface::new(h.knots_u().clone(), h.knots_v().clone(), points, weights)?;
        self.replace(s);
        Ok(())
    }

    /// Replaces the surface, keeping the name.
    fn replace(&mut self, s: NurbsSurface<DVec3>) {
        *self = SurfaceObject::new(std::mem::take(&mut self.name), s);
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
        self.name.len() + (h.net().len() * 4 + self.points.len() * 4 + knots) * F64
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

    fn split_surface(&self, at: DVec2) -> Result<Vec<SceneObject>, Refused> {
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
        self.replace(s);
        Ok(())
    }

    fn remove_knot(&mut self, dir: Direction, knot: f64, tol: f64) -> Result<(), Refused> {
        let removed = self
            .surface
            .remove_knot(dir, knot, tol)
            .map_err(|e| super::knots::removal_refused(e, knot, tol))?;
        self.replace(removed.curve);
        Ok(())
    }

    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        let h = self.surface.homogeneous();
        let (mut ku, mut kv) = (h.knots_u().clone(), h.knots_v().clone());
        match dir {
            Direction::U => ku = super::knots::moved(&ku, index, to)?,
            Direction::V => kv = super::knots::moved(&kv, index, to)?,
        }
        let s = NurbsSurface::new(ku, kv, self.points.clone(), self.weights.clone())?;
        self.replace(s);
        Ok(())
    }

    fn elevate(&mut self) -> Result<(), Refused> {
        let s = self.surface.elevate(Direction::U)?.elevate(Direction::V)?;
        self.replace(s);
        Ok(())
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
        self.replace(s);
        Ok(())
    }
}
