//! A NURBS surface (lecture ch. 7; chapter §6.22): a net of control points
//! with positive weights on knots in `u` and `v`. Bézier and B-spline
//! patches are the case of unit weights (and, for a Bézier patch, knots
//! without interior values). Its handles are the net's points in space; the
//! 3D view draws it shaded, with its isoparametric lines and its net.

use casteljau::glam::DVec3;
use casteljau::surface::tessellate::tessellate_grid;
use casteljau::surface::{Direction, NurbsSurface, ParamSurface};
use serde::{Deserialize, Serialize};

use super::degree_word;
use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};

/// The cells per direction of the surface's mesh in the 3D view.
const MESH_CELLS: usize = 24;
/// The isoparametric lines drawn per direction.
const ISO_LINES: usize = 8;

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
        *self = SurfaceObject::new(std::mem::take(&mut self.name), s);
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
        self.name.len() + (h.net().len() * 4 + self.points.len() * 4 + knots) * F64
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

    fn shape3(&self) -> Shape3 {
        let mut shape = Shape3::default();
        if let Ok(mesh) = tessellate_grid(&self.surface, MESH_CELLS, MESH_CELLS) {
            for t in &mesh.triangles {
                let [a, b, c] = t.map(|i| (mesh.positions[i as usize], mesh.normals[i as usize]));
                shape.triangles.push([a, b, c]);
            }
        }
        let (du, dv) = self.surface.domain();
        let line =
            |f: &dyn Fn(f64) -> DVec3| (0..=48).map(|k| f(k as f64 / 48.0)).collect::<Vec<DVec3>>();
        for k in 0..=ISO_LINES {
            let t = k as f64 / ISO_LINES as f64;
            shape
                .curves
                .push(line(&|x| self.surface.eval(du.global(t), dv.global(x))));
            shape
                .curves
                .push(line(&|x| self.surface.eval(du.global(x), dv.global(t))));
        }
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

    fn elevate(&mut self) -> Result<(), Refused> {
        let s = self.surface.elevate(Direction::U)?.elevate(Direction::V)?;
        *self = SurfaceObject::new(std::mem::take(&mut self.name), s);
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
        *self = SurfaceObject::new(std::mem::take(&mut self.name), s);
        Ok(())
    }
}
