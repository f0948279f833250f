//! A B-spline curve, planar or in space (lecture ch. 4): control points,
//! knots to insert (Boehm), remove, move and refine, degree elevation, and
//! a new degree on the same points.

use casteljau::surface::Direction;
use std::borrow::Cow;

use casteljau::glam::{DVec2, DVec3};
use casteljau::{BSplineCurve, Curve, Vector};
use serde::{Deserialize, Serialize};

use super::degree_word;
use super::knots::{clamped, knot_edits, moved};
use crate::document::kind::{F64, ObjectKind, Refused};

/// A named B-spline curve with points of type `V` (`DVec2` in the plane,
/// `DVec3` in space).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "V: Vector + Serialize + serde::de::DeserializeOwned")]
pub struct BSplineObject<V: Vector> {
    /// The name shown in the object list.
    pub name: String,
    /// The curve.
    pub curve: BSplineCurve<V>,
}

impl<V: Vector> BSplineObject<V> {
    /// The curve under `name`.
    pub fn new(name: impl Into<String>, curve: BSplineCurve<V>) -> Self {
        BSplineObject {
            name: name.into(),
            curve,
        }
    }

    fn bytes(&self, dim: usize) -> usize {
        self.name.len() + (self.curve.points().len() * dim + self.curve.knots().knots().len()) * F64
    }

    fn label(&self, what: &str) -> String {
        format!(
            "{} {what}, {} points",
            degree_word(self.curve.degree()),
            self.curve.points().len()
        )
    }

    fn knot_moved(&mut self, index: usize, to: f64) -> Result<(), Refused> {
        let knots = moved(self.curve.knots(), index, to)?;
        self.curve = BSplineCurve::new(knots, self.curve.points().to_vec())?;
        Ok(())
    }

    fn with_degree(&mut self, degree: usize) -> Result<(), Refused> {
        let p = self.curve.points().to_vec();
        self.curve = BSplineCurve::new(clamped(p.len(), degree)?, p)?;
        Ok(())
    }
}

impl ObjectKind for BSplineObject<DVec2> {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        self.label("B-spline")
    }

    fn heap_bytes(&self) -> usize {
        self.bytes(2)
    }

    fn curve2(&self) -> Option<&dyn Curve<Point = DVec2>> {
        Some(&self.curve)
    }

    fn points2(&self) -> Cow<'_, [DVec2]> {
        Cow::Borrowed(self.curve.points())
    }

    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        Ok(self.curve.set_point(index, to)?)
    }

    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        crate::document::kind::curve_parameter(dir)?;
        self.knot_moved(index, to)
    }

    fn set_degree(&mut self, degree: usize) -> Result<(), Refused> {
        self.with_degree(degree)
    }

    knot_edits!(curve);
}

impl ObjectKind for BSplineObject<DVec3> {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        self.label("space B-spline")
    }

    fn heap_bytes(&self) -> usize {
        self.bytes(3)
    }

    fn curve3(&self) -> Option<&dyn Curve<Point = DVec3>> {
        Some(&self.curve)
    }

    fn points3(&self) -> &[DVec3] {
        self.curve.points()
    }

    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        let _ = (index, to);
        crate::document::kind::refuse("a space curve moves by 3D points")
    }

    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        Ok(self.curve.set_point(index, to)?)
    }

    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        crate::document::kind::curve_parameter(dir)?;
        self.knot_moved(index, to)
    }

    fn set_degree(&mut self, degree: usize) -> Result<(), Refused> {
        self.with_degree(degree)
    }

    knot_edits!(curve);
}
