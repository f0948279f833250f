//! A planar Bézier curve (lecture ch. 3, chapter §6): free control points,
//! insertion and deletion of points, degree elevation and reduction, and
//! subdivision into a two-segment spline.

use std::borrow::Cow;

use casteljau::glam::DVec2;
use casteljau::{BezierCurve, BezierSpline, Curve};
use serde::{Deserialize, Serialize};

use super::{SceneObject, SplineObject, degree_word};
use crate::document::kind::{F64, ObjectKind, Refused, refuse};

/// A named planar Bézier curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BezierObject {
    /// The name shown in the object list.
    pub name: String,
    /// The curve.
    pub curve: BezierCurve<DVec2>,
}

impl BezierObject {
    /// The curve under `name`.
    pub fn new(name: impl Into<String>, curve: BezierCurve<DVec2>) -> Self {
        BezierObject {
            name: name.into(),
            curve,
        }
    }
}

impl ObjectKind for BezierObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        format!("{} Bézier curve", degree_word(self.curve.degree()))
    }

    fn heap_bytes(&self) -> usize {
        self.name.len() + self.curve.points().len() * 2 * F64
    }

    fn curve2(&self) -> Option<&dyn Curve<Point = DVec2>> {
        Some(&self.curve)
    }

    fn points2(&self) -> Cow<'_, [DVec2]> {
        Cow::Borrowed(self.curve.points())
    }

    fn degree(&self) -> usize {
        self.curve.degree()
    }

    fn reduction_error(&self, keep_ends: bool) -> Option<f64> {
        let r = if keep_ends {
            self.curve.reduce_keep_ends()
        } else {
            self.curve.reduce()
        };
        r.ok().map(|r| r.error)
    }

    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        Ok(self.curve.set_point(index, to)?)
    }

    fn insert_point(&mut self, index: usize, at: DVec2) -> Result<(), Refused> {
        Ok(self.curve.insert_point(index, at)?)
    }

    fn delete_point(&mut self, index: usize) -> Result<(), Refused> {
        if self.curve.degree() < 2 {
            return refuse("a curve needs at least two control points");
        }
        self.curve.remove_point(index)?;
        Ok(())
    }

    fn elevate(&mut self) -> Result<(), Refused> {
        self.curve = self.curve.elevate()?;
        Ok(())
    }

    fn reduce(&mut self, keep_ends: bool) -> Result<(), Refused> {
        self.curve = if keep_ends {
            self.curve.reduce_keep_ends()?.curve
        } else {
            self.curve.reduce()?.curve
        };
        Ok(())
    }

    fn subdivided(&self, at: f64) -> Result<SceneObject, Refused> {
        let (l, r) = self.curve.subdivide(at)?;
        Ok(SplineObject::new(self.name.clone(), BezierSpline::new(vec![l, r])?).into())
    }
}
