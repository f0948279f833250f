//! A planar NURBS curve (lecture ch. 5): control points with positive
//! weights, the knot edits of B-splines, and the conic a single rational
//! quadratic arc is (lecture Thm. 5.2).

use casteljau::surface::Direction;
use std::borrow::Cow;

use casteljau::curve::rational::ConicType;
use casteljau::glam::DVec2;
use casteljau::{Curve, NurbsCurve, RationalBezierCurve};
use serde::{Deserialize, Serialize};

use super::degree_word;
use super::knots::{clamped, knot_edits, moved};
use crate::document::kind::{F64, ObjectKind, Refused, refuse};

/// A named planar NURBS curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NurbsObject {
    /// The name shown in the object list.
    pub name: String,
    /// The curve.
    pub curve: NurbsCurve<DVec2>,
}

impl NurbsObject {
    /// The curve under `name`.
    pub fn new(name: impl Into<String>, curve: NurbsCurve<DVec2>) -> Self {
        NurbsObject {
            name: name.into(),
            curve,
        }
    }

    /// The conic of a single rational quadratic arc, `None` for any other
    /// curve.
    pub fn conic(&self) -> Option<ConicType> {
        let c = &self.curve;
        if c.degree() != 2 || c.points().len() != 3 {
            return None;
        }
        RationalBezierCurve::new(c.points().to_vec(), c.weights().to_vec())
            .and_then(|r| r.conic_type())
            .ok()
    }
}

impl ObjectKind for NurbsObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        match self.conic() {
            Some(kind) => {
                let word = match kind {
                    ConicType::Ellipse => "ellipse",
                    ConicType::Parabola => "parabola",
                    ConicType::Hyperbola => "hyperbola",
                };
                format!("NURBS: {word} arc")
            }
            None => format!(
                "{} NURBS, {} points",
                degree_word(self.curve.degree()),
                self.curve.points().len()
            ),
        }
    }

    fn heap_bytes(&self) -> usize {
        let c = &self.curve;
        self.name.len() + (c.points().len() * 3 + c.knots().knots().len()) * F64
    }

    fn curve2(&self) -> Option<&dyn Curve<Point = DVec2>> {
        Some(&self.curve)
    }

    fn points2(&self) -> Cow<'_, [DVec2]> {
        Cow::Borrowed(self.curve.points())
    }

    fn weights(&self) -> Option<&[f64]> {
        Some(self.curve.weights())
    }

    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        if index >= self.curve.points().len() {
            return refuse(&format!("there is no control point {index}"));
        }
        Ok(self.curve.set_point(index, to)?)
    }

    fn set_weight(&mut self, index: usize, weight: f64) -> Result<(), Refused> {
        if !(weight > 0.0 && weight.is_finite()) {
            return refuse("weights must be positive");
        }
        if index >= self.curve.weights().len() {
            return refuse(&format!("there is no control point {index}"));
        }
        Ok(self.curve.set_weight(index, weight)?)
    }

    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        crate::document::kind::curve_parameter(dir)?;
        let c = &self.curve;
        let knots = moved(c.knots(), index, to)?;
        self.curve = NurbsCurve::new(knots, c.points().to_vec(), c.weights().to_vec())?;
        Ok(())
    }

    fn set_degree(&mut self, degree: usize) -> Result<(), Refused> {
        let c = &self.curve;
        let (p, w) = (c.points().to_vec(), c.weights().to_vec());
        self.curve = NurbsCurve::new(clamped(p.len(), degree)?, p, w)?;
        Ok(())
    }

    knot_edits!(curve);
}
