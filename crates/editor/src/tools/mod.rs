//! The tools, one module per kind of object, each owning its inspector
//! panel and its canvas overlays: [`bezier`] (curves and splines), [`bspline`]
//! (B-splines and space curves), [`nurbs`] (weights, conics), and [`pens`]
//! (the canvas tools that create curves).

pub mod bezier;
pub mod bspline;
pub mod nurbs;
pub mod pens;

pub use pens::{Built, DataFit, PenKind, PenOptions, build, circumcircle, residual};

/// The active canvas tool.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// Select and drag.
    Select,
    /// Place points for a new curve.
    Pen(PenKind),
}

impl Tool {
    /// The tool's name for the status bar.
    pub fn name(self) -> &'static str {
        match self {
            Tool::Select => "Select",
            Tool::Pen(PenKind::Bezier) => "Bézier pen",
            Tool::Pen(PenKind::CatmullRom) => "Catmull-Rom pen",
            Tool::Pen(PenKind::Chapter) => "interpolating Bézier pen",
            Tool::Pen(PenKind::BezierThrough) => "Bézier through points",
            Tool::Pen(PenKind::Interpolate) => "B-spline interpolation",
            Tool::Pen(PenKind::Fit) => "least-squares fit",
            Tool::Pen(PenKind::Conic) => "conic",
            Tool::Pen(PenKind::Circle) => "circle",
            Tool::Pen(PenKind::Arc) => "arc",
        }
    }

    /// How to use it.
    pub fn hint(self) -> &'static str {
        match self {
            Tool::Select => "drag points, click to select",
            Tool::Pen(PenKind::Conic) => "click P0, the tangent point P1 and P2",
            Tool::Pen(PenKind::Circle) => "click the centre, then a point on the circle",
            Tool::Pen(PenKind::Arc) => "click the start, a point on the arc, the end",
            Tool::Pen(_) => "click to place points, Enter finishes, Esc cancels",
        }
    }

    /// The number of points after which the tool finishes by itself.
    pub fn points_needed(self) -> Option<usize> {
        match self {
            Tool::Pen(PenKind::Conic | PenKind::Arc) => Some(3),
            Tool::Pen(PenKind::Circle) => Some(2),
            _ => None,
        }
    }
}
