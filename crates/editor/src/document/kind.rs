//! What every kind of object of a scene can say about itself and which
//! edits it takes: the [`ObjectKind`] trait. Each kind implements it in its
//! own module under [`crate::document::kinds`]; the editor's commands, views
//! and tools reach an object only through it (and the kind's UI through
//! the tools' panel of the same kind), so a new kind of object is one new
//! module and one variant of [`crate::document::SceneObject`].
//!
//! Every edit has a default that refuses it with a message saying which
//! kinds take it, and a kind overrides the edits it supports. An edit that
//! is refused leaves the object as it was.

use std::borrow::Cow;

use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::trim::TrimmedSurface;
use casteljau::surface::{Direction, NurbsSurface, ParamSurfaceDeriv};
use casteljau::{Curve, Interval, KnotVector, Vector as _};

use casteljau::Error;

use super::kinds::SceneObject;
use super::kinds::interpolating::GridParametrization;
use super::kinds::surface::TrimLoop;

/// The continuity a join is made to have.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JoinKind {
    /// Equal first derivatives.
    C1,
    /// Equal first and second derivatives.
    C2,
    /// Tangent continuity with the speed ratio `beta1 > 0`.
    G1 {
        /// The ratio of the derivatives.
        beta1: f64,
    },
    /// Curvature continuity with the shape parameters `beta1 > 0`, `beta2`.
    G2 {
        /// The first shape parameter.
        beta1: f64,
        /// The second shape parameter.
        beta2: f64,
    },
}

impl JoinKind {
    /// The continuity in words, rounded: `C1`, `G1 (β1 = 1.50)`.
    pub fn describe(&self) -> String {
        match *self {
            JoinKind::C1 => "C1".into(),
            JoinKind::C2 => "C2".into(),
            JoinKind::G1 { beta1 } => format!("G1 (β1 = {beta1:.2})"),
            JoinKind::G2 { beta1, beta2 } => format!("G2 (β1 = {beta1:.2}, β2 = {beta2:.2})"),
        }
    }
}

/// Why a command was refused: a message for the status bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Refused(pub String);

impl std::fmt::Display for Refused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Refused {}

impl From<Error> for Refused {
    fn from(e: Error) -> Self {
        Refused(e.to_string())
    }
}

/// A polyline `(parameter, point)` within `tol` of the curve (the core's
/// adaptive flattening), or 400 equal parameter steps where that tolerance
/// cannot be met (an extreme zoom, a degenerate curve).
pub fn polyline<C: Curve + ?Sized>(c: &C, tol: f64) -> Vec<(f64, C::Point)> {
    let mut line = Vec::new();
    if c.flatten_with(tol, &mut |u, p| line.push((u, p))).is_err() || line.len() < 2 {
        let d = c.domain();
        line = (0..=400)
            .map(|k| d.global(k as f64 / 400.0))
            .map(|u| (u, c.eval(u)))
            .collect();
    }
    line
}

/// A polyline of a curve within 1/2000 of the size of its control box.
pub fn fine_polyline<C: Curve + ?Sized>(c: &C) -> Vec<(f64, C::Point)> {
    let b = c.control_box();
    let size = (0..<C::Point as casteljau::Vector>::DIM)
        .map(|i| b.max.coord(i) - b.min.coord(i))
        .fold(0.0f64, f64::max);
    polyline(c, (size / 2000.0).max(f64::MIN_POSITIVE))
}

/// The shape of an object in space, as plain data for the 3D view: its
/// curves as polylines, its control net, its handles and its lit
/// triangles (a kind with a fixed mesh; a surface's look depends on the
/// view's display and is built by the 3D view).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Shape3 {
    /// The curves, each within 1/2000 of the object's size.
    pub curves: Vec<Vec<DVec3>>,
    /// The control polygon or net, as polylines.
    pub net: Vec<Vec<DVec3>>,
    /// The handles, numbered as [`ObjectKind::move_point3`] numbers them.
    pub handles: Vec<DVec3>,
    /// Triangles: three corners, each with its unit normal.
    pub triangles: Vec<[(DVec3, DVec3); 3]>,
    /// A colour per triangle (empty: the surface colour).
    pub triangle_colors: Vec<[f32; 4]>,
    /// The edges of the triangles (a mesh's wireframe), drawn where the
    /// display's wireframe is on.
    pub wire: Vec<Vec<DVec3>>,
    /// Sharp edges (the creases of a subdivision surface's control mesh),
    /// drawn in orange.
    pub sharp: Vec<Vec<DVec3>>,
    /// A planar object shown in the plane z = 0 (its handles are edited
    /// on the 2D canvas, not in space).
    pub planar: bool,
}

/// Refuses the parameter `V` of a curve (its knots are those of `U`).
pub(crate) fn curve_parameter(dir: Direction) -> Result<(), Refused> {
    match dir {
        Direction::U => Ok(()),
        Direction::V => refuse("a curve has knots in one parameter only"),
    }
}

/// A refusal with `msg`.
pub(crate) fn refuse<T>(msg: &str) -> Result<T, Refused> {
    Err(Refused(msg.to_owned()))
}

/// The size of one coordinate, for [`ObjectKind::heap_bytes`].
pub(crate) const F64: usize = std::mem::size_of::<f64>();

/// A kind of object of a scene: its data as the views need it (handles,
/// curve, shape in space, knots, weights), and its edits.
pub trait ObjectKind {
    /// The name shown in the object list (the user's; see
    /// [`ObjectKind::kind_label`] for what the object is).
    fn name(&self) -> &str;

    /// Renames the object.
    fn set_name(&mut self, name: String);

    /// What the object is now, in words (it follows every edit, unlike the
    /// name): `cubic Bézier curve`, `B-spline of degree 3, 8 points`,
    /// `NURBS: hyperbola arc`, ...
    fn kind_label(&self) -> String;

    /// An estimate of the object's heap memory: its name and its control
    /// data (points, weights, knots), counted at their sizes.
    fn heap_bytes(&self) -> usize;

    /// The object as a planar curve with every capability of the core
    /// (flattening, nearest points, arc length, bounds, derivatives).
    fn curve2(&self) -> Option<&dyn Curve<Point = DVec2>> {
        None
    }

    /// The object as a space curve.
    fn curve3(&self) -> Option<&dyn Curve<Point = DVec3>> {
        None
    }

    /// The object as a surface in space (a B-spline or NURBS surface: the
    /// unit weights of the former are those of the latter).
    fn surface(&self) -> Option<&NurbsSurface<DVec3>> {
        None
    }

    /// The object as a parametric surface in space, for what needs only
    /// points and partials (shading, curvature, picking, the probe, the
    /// domain view): every kind with a [`ObjectKind::surface`], and a
    /// Gregory patch, which is not a NURBS surface.
    fn param_surface(&self) -> Option<&dyn ParamSurfaceDeriv<Point = DVec3>> {
        self.surface()
            .map(|s| s as &dyn ParamSurfaceDeriv<Point = DVec3>)
    }

    /// The parameter domain (of the curve; the unit interval otherwise).
    fn domain(&self) -> Interval {
        match (self.curve2(), self.curve3()) {
            (Some(c), _) => c.domain(),
            (None, Some(c)) => c.domain(),
            (None, None) => Interval::UNIT,
        }
    }

    /// The handles the 2D canvas draws and drags, numbered as
    /// [`ObjectKind::move_point`] numbers them (a Bézier spline's join
    /// counts once); empty for an object without planar handles.
    fn points2(&self) -> Cow<'_, [DVec2]> {
        Cow::Borrowed(&[])
    }

    /// The handles the 3D view draws and drags; empty for a planar object.
    fn points3(&self) -> &[DVec3] {
        &[]
    }

    /// The object's shape in space for the 3D view. By default: a space
    /// curve with its control polygon and handles, or a planar curve in the
    /// plane z = 0; a surface gives its net and handles.
    fn shape3(&self) -> Shape3 {
        if let Some(c) = self.curve3() {
            let handles = self.points3().to_vec();
            Shape3 {
                curves: vec![fine_polyline(c).into_iter().map(|(_, p)| p).collect()],
                net: vec![handles.clone()],
                handles,
                ..Shape3::default()
            }
        } else if let Some(c) = self.curve2() {
            Shape3 {
                curves: vec![
                    fine_polyline(c)
                        .into_iter()
                        .map(|(_, p)| p.extend(0.0))
                        .collect(),
                ],
                planar: true,
                ..Shape3::default()
            }
        } else {
            Shape3::default()
        }
    }

    /// What the 3D view draws of the construction of the surface point at
    /// `uv`, as polylines (`net`) and points (`handles`): a Gregory patch's
    /// blended inner points there. Nothing by default.
    fn construction_at(&self, uv: DVec2) -> Shape3 {
        let _ = uv;
        Shape3::default()
    }

    /// The weights of the handles, for a rational object.
    fn weights(&self) -> Option<&[f64]> {
        None
    }

    /// The knot vector, for a B-spline or NURBS object.
    fn knots(&self) -> Option<&KnotVector> {
        None
    }

    /// The knot vector of parameter `dir`: a curve's knots are its only
    /// ones (`U`); a surface has knots in `u` (its rows) and in `v`.
    fn knots_in(&self, dir: Direction) -> Option<&KnotVector> {
        match dir {
            Direction::U => self.knots(),
            Direction::V => None,
        }
    }

    /// The handles as a grid `(rows, columns)`, row by row, for the drags
    /// of whole rows and columns (a surface's net; `None` for handles that
    /// are no grid).
    fn net_shape(&self) -> Option<(usize, usize)> {
        self.surface().map(|s| s.homogeneous().shape())
    }

    /// Where the knots come from, for a surface whose knots are shown but
    /// not edited (they follow from something else): the rulers say it.
    fn knots_follow(&self) -> Option<&'static str> {
        None
    }

    /// What the domain view says of a surface that is not trimmed (one
    /// without [`ObjectKind::trim_loops`]).
    fn domain_note(&self) -> &'static str {
        "a single patch without knots: pick (u, v) to see its construction there"
    }

    /// Whether the parameter domain is the triangle `u, v ≥ 0, u + v ≤ 1`
    /// of the unit square, `(u, v, 1 − u − v)` barycentric coordinates (a
    /// triangular patch): the views mesh, pick and draw inside it only.
    fn triangular(&self) -> bool {
        false
    }

    /// Regions of the parameter domain to mark in the domain view, as
    /// opposite corners, each with whether it is the one being edited: a
    /// hierarchical surface's levels.
    fn domain_regions(&self) -> Vec<([DVec2; 2], bool)> {
        Vec::new()
    }

    /// The polynomial degree (of every segment, for a spline).
    fn degree(&self) -> usize;

    /// The tight bound on how far removing one copy of `knot` moves the
    /// curve (`None` without that knot, or without knots).
    fn removal_bound(&self, dir: Direction, knot: f64) -> Option<f64> {
        let _ = (dir, knot);
        None
    }

    /// How far lowering the degree by one (see [`ObjectKind::reduce`])
    /// would move the curve at most; `None` where it cannot be lowered.
    fn reduction_error(&self, keep_ends: bool) -> Option<f64> {
        let _ = keep_ends;
        None
    }

    /// Moves planar handle `index` to `to`.
    ///
    /// # Errors
    /// [`Refused`]: no such handle, a non-finite position, no planar handles.
    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        let _ = (index, to);
        refuse("this object has no planar control points")
    }

    /// Moves 3D handle `index` to `to`.
    ///
    /// # Errors
    /// [`Refused`]: no such handle, a non-finite position, no 3D handles.
    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        let _ = (index, to);
        refuse("only space curves have 3D points")
    }

    /// Inserts a control point before `index`.
    ///
    /// # Errors
    /// [`Refused`]: out of range, non-finite, or a kind without free points.
    fn insert_point(&mut self, index: usize, at: DVec2) -> Result<(), Refused> {
        let _ = (index, at);
        refuse("points are inserted into Bézier curves; B-splines take knots")
    }

    /// Deletes control point `index`.
    ///
    /// # Errors
    /// [`Refused`]: out of range, too few points left, or a kind without
    /// free points.
    fn delete_point(&mut self, index: usize) -> Result<(), Refused> {
        let _ = index;
        refuse("points are deleted from Bézier curves; B-splines lose knots")
    }

    /// Sets the weight of handle `index` (positive and finite).
    ///
    /// # Errors
    /// [`Refused`]: a weight ≤ 0 or not finite, out of range, no weights.
    fn set_weight(&mut self, index: usize, weight: f64) -> Result<(), Refused> {
        let _ = (index, weight);
        refuse("only NURBS curves have weights")
    }

    /// Inserts `knot` once (Boehm, lecture §4.5).
    ///
    /// # Errors
    /// [`Refused`]: outside the domain, a multiplicity above the degree,
    /// no knots.
    fn insert_knot(&mut self, dir: Direction, knot: f64) -> Result<(), Refused> {
        let _ = (dir, knot);
        refuse("only B-splines and NURBS have knots")
    }

    /// Removes one copy of `knot` if the curve moves by at most `tol`.
    ///
    /// # Errors
    /// [`Refused`]: no such knot, the tolerance not met (the message says
    /// which tolerance would do), no knots.
    fn remove_knot(&mut self, dir: Direction, knot: f64, tol: f64) -> Result<(), Refused> {
        let _ = (dir, knot, tol);
        refuse("only B-splines and NURBS have knots")
    }

    /// Moves knot `index` to `to` (between its neighbours).
    ///
    /// # Errors
    /// [`Refused`]: past a neighbour, a multiplicity too high, no knots.
    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        let _ = (dir, index, to);
        refuse("only B-splines and NURBS have knots")
    }

    /// Inserts the midpoint of every non-empty knot span (one
    /// corner-cutting subdivision step, lecture §4.7).
    ///
    /// # Errors
    /// [`Refused`] for a kind without knots.
    fn refine_midpoints(&mut self) -> Result<(), Refused> {
        refuse("corner cutting applies to B-splines and NURBS")
    }

    /// Raises the degree by one, keeping the curve.
    ///
    /// # Errors
    /// [`Refused`] for a kind whose degree cannot be raised as a whole.
    fn elevate(&mut self) -> Result<(), Refused> {
        refuse("the degree of this object cannot be raised")
    }

    /// Lowers the degree by one (least squares, lecture §3.5; with
    /// `keep_ends` the end points stay).
    ///
    /// # Errors
    /// [`Refused`]: degree 1 already, or a kind without degree reduction.
    fn reduce(&mut self, keep_ends: bool) -> Result<(), Refused> {
        let _ = keep_ends;
        refuse("degree reduction applies to Bézier curves")
    }

    /// Rebuilds the object on the same control points with another degree
    /// and clamped uniform knots.
    ///
    /// # Errors
    /// [`Refused`]: a degree outside 1 ..= points − 1, or a kind whose
    /// degree changes otherwise.
    fn set_degree(&mut self, degree: usize) -> Result<(), Refused> {
        let _ = degree;
        refuse("the degree of a Bézier curve changes by elevation or reduction")
    }

    /// Makes join `join` C1, C2, G1 or G2 by moving the points after it
    /// (lecture Thm. 3.2, §6.3).
    ///
    /// # Errors
    /// [`Refused`]: no such join, or a kind without joins.
    fn make_join(&mut self, join: usize, kind: JoinKind) -> Result<(), Refused> {
        let _ = (join, kind);
        refuse("joins belong to Bézier splines (subdivide a Bézier curve first)")
    }

    /// The object split at parameter `at` (a new object, possibly of
    /// another kind: a Bézier curve becomes a two-segment spline).
    ///
    /// # Errors
    /// [`Refused`]: `at` outside the domain, or a kind without this split.
    fn subdivided(&self, at: f64) -> Result<SceneObject, Refused> {
        let _ = at;
        refuse("subdivision at a parameter applies to Bézier curves")
    }

    /// Moves 3D handles `indices` by `by`.
    ///
    /// # Errors
    /// [`Refused`]: a handle out of range, a non-finite displacement or
    /// result, no 3D handles.
    fn translate_points3(&mut self, indices: &[usize], by: DVec3) -> Result<(), Refused> {
        if !by.is_finite() {
            return refuse("the displacement must be finite");
        }
        let mut next = self.points3().to_vec();
        for &k in indices {
            let Some(p) = next.get_mut(k) else {
                return refuse(&format!("there is no control point {k}"));
            };
            *p += by;
        }
        for &k in indices {
            self.move_point3(k, next[k])?;
        }
        Ok(())
    }

    /// Sets every 3D handle.
    ///
    /// # Errors
    /// [`Refused`]: another number of points, a non-finite one, no 3D
    /// handles.
    fn set_points3(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        if points.len() != self.points3().len() {
            return refuse(&format!(
                "{} points given for {} control points",
                points.len(),
                self.points3().len()
            ));
        }
        for (k, p) in points.iter().enumerate() {
            self.move_point3(k, *p)?;
        }
        Ok(())
    }

    /// The trim loops of a surface, the outer one first (empty: untrimmed;
    /// `None`: not a surface).
    fn trim_loops(&self) -> Option<&[TrimLoop]> {
        None
    }

    /// Solves an interpolating surface again with degrees `degree` and
    /// `parametrization`.
    ///
    /// # Errors
    /// [`Refused`]: not an interpolating surface; too high a degree for
    /// the data; coincident neighbours under a chordal parametrization.
    fn set_interpolation(
        &mut self,
        degree: (usize, usize),
        parametrization: GridParametrization,
    ) -> Result<(), Refused> {
        let _ = (degree, parametrization);
        refuse("only interpolating surfaces have a parametrization of their data")
    }

    /// The surface with its trim, if trimmed (built anew: it holds the
    /// loops flattened finely, which the object does not keep).
    fn to_trimmed(&self) -> Option<TrimmedSurface<NurbsSurface<DVec3>>> {
        None
    }

    /// Trims a surface by `loops`, the outer one first (none: untrimmed).
    ///
    /// # Errors
    /// [`Refused`]: not a surface; a loop crossing itself or leaving the
    /// domain; holes outside the outer loop or meeting.
    fn set_trim(&mut self, loops: Vec<TrimLoop>) -> Result<(), Refused> {
        let _ = loops;
        refuse("only surfaces are trimmed")
    }

    /// The patches of a surface split at `at = (u, v)`: before and after
    /// `u`, and before and after `v`, for those strictly inside the domain
    /// (lecture §4.5.2 on every row and column).
    ///
    /// # Errors
    /// [`Refused`]: neither parameter strictly inside, not a surface.
    fn split_surface(&self, at: DVec2) -> Result<Vec<SceneObject>, Refused> {
        let _ = at;
        refuse("only surfaces split at (u, v)")
    }

    /// The four patches of a triangular patch split at the midpoints of
    /// its edges (lecture Alg. 9.4).
    ///
    /// # Errors
    /// [`Refused`] for every other kind.
    fn split_in_four(&self) -> Result<Vec<SceneObject>, Refused> {
        refuse("only triangular patches split 1-to-4")
    }
}
