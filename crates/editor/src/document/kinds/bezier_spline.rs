//! A planar Bézier spline (lecture §3.6, chapter §6.3): segments sharing
//! their end points, dragged as one polygon in which a join counts once,
//! whose joins can be made C1, C2, G1 or G2.

use std::borrow::Cow;

use casteljau::glam::DVec2;
use casteljau::{BezierSpline, Curve};
use serde::{Deserialize, Serialize};

use super::degree_word;
use crate::document::kind::{F64, JoinKind, ObjectKind, Refused, refuse};

/// A named planar Bézier spline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SplineObject {
    /// The name shown in the object list.
    pub name: String,
    /// The spline.
    pub spline: BezierSpline<DVec2>,
}

impl SplineObject {
    /// The spline under `name`.
    pub fn new(name: impl Into<String>, spline: BezierSpline<DVec2>) -> Self {
        SplineObject {
            name: name.into(),
            spline,
        }
    }
}

impl ObjectKind for SplineObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        let k = self.spline.len();
        let pieces = if k == 1 { "piece" } else { "pieces" };
        format!("{} Bézier spline, {k} {pieces}", degree_word(self.degree()))
    }

    fn heap_bytes(&self) -> usize {
        let points: usize = self
            .spline
            .segments()
            .iter()
            .map(|s| s.points().len())
            .sum();
        self.name.len() + points * 2 * F64
    }

    fn curve2(&self) -> Option<&dyn Curve<Point = DVec2>> {
        Some(&self.spline)
    }

    fn points2(&self) -> Cow<'_, [DVec2]> {
        Cow::Owned(self.spline.joined_points())
    }

    fn degree(&self) -> usize {
        self.spline.segments().first().map_or(0, |c| c.degree())
    }

    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        if index >= self.spline.joined_points().len() {
            return refuse(&format!("there is no control point {index}"));
        }
        Ok(self.spline.set_joined_point(index, to)?)
    }

    fn elevate(&mut self) -> Result<(), Refused> {
        refuse("elevate the segments one by one")
    }

    fn make_join(&mut self, join: usize, kind: JoinKind) -> Result<(), Refused> {
        let s = &mut self.spline;
        if join + 1 >= s.len() {
            return Err(Refused(format!(
                "a spline of {} segments has joins 0 to {}",
                s.len(),
                s.len().saturating_sub(2)
            )));
        }
        match kind {
            JoinKind::C1 => s.make_ck(join, 1)?,
            JoinKind::C2 => s.make_ck(join, 2)?,
            JoinKind::G1 { beta1 } => s.make_g1(join, beta1)?,
            JoinKind::G2 { beta1, beta2 } => s.make_g2(join, beta1, beta2)?,
        }
        Ok(())
    }
}
