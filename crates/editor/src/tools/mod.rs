//! The tools. One module per kind of object, each owning its inspector
//! panel and its canvas overlays: [`bezier`] (curves and splines),
//! [`bspline`] (B-splines and space curves), [`nurbs`] (weights, conics),
//! [`surface`], [`interpolating`], [`gregory`], [`hierarchical`],
//! [`triangular`] (triangular patches and their joins), [`scattered`]
//! (scattered data), [`mesh`] (triangle meshes and their
//! parametrization).
//! And the canvas tools, each a type implementing [`CanvasTool`]:
//! [`SelectTool`] and the pens ([`PenTool`], the tools that create curves).

pub mod bezier;
pub mod bspline;
pub mod gregory;
pub mod hierarchical;
pub mod interpolating;
pub mod mesh;
pub mod nurbs;
pub mod pens;
pub mod scattered;
pub mod select;
pub mod subdivision;
pub mod surface;
pub mod triangular;

use egui::{Pos2, Rect};

pub use pens::{Built, DataFit, PenKind, PenOptions, PenTool, build, circumcircle, residual};
pub use select::SelectTool;

use crate::document::SceneObject;
use crate::session::Session;
use crate::widgets::Edits;

/// Where a kind's canvas overlays go: under the control polygon (the local
/// hull) or over the curve (the constructions).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Layer {
    /// Under the control polygon and the curve.
    Under,
    /// Over the curve.
    Over,
}

/// The user interface of a kind of object, beside its
/// [`crate::document::ObjectKind`]: its section of the inspector and the
/// overlays it draws on the canvas while it is selected. Each kind
/// implements it in its tool module.
pub(crate) trait KindUi {
    /// The kind's section of the inspector for object `i` (edits go to `e`).
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits);

    /// The kind's overlays on the canvas in `layer` (their switches are in
    /// the session's overlays).
    fn overlays(&self, s: &Session, painter: &egui::Painter, rect: Rect, layer: Layer) {
        let _ = (s, painter, rect, layer);
    }
}

/// The user interface of object `o`'s kind.
pub(crate) fn ui_of(o: &SceneObject) -> &dyn KindUi {
    match o {
        SceneObject::Bezier(o) => o,
        SceneObject::BezierSpline(o) => o,
        SceneObject::BSpline(o) => o,
        SceneObject::Nurbs(o) => o,
        SceneObject::SpaceCurve(o) => o,
        SceneObject::Surface(o) => o,
        SceneObject::Interpolating(o) => o.as_ref(),
        SceneObject::Gregory(o) => o.as_ref(),
        SceneObject::Hierarchical(o) => o.as_ref(),
        SceneObject::Triangular(o) => o.as_ref(),
        SceneObject::Scattered(o) => o.as_ref(),
        SceneObject::Mesh(o) => o.as_ref(),
    }
}

/// A canvas tool: what clicks, drags and keys on the canvas do, what it
/// draws over the scene, and its section of the side panel. A tool that is
/// done asks for the next one (a pen hands over to Select).
pub trait CanvasTool {
    /// Which tool this is.
    fn id(&self) -> Tool;

    /// Handles the canvas input of one frame (`rect` is the canvas);
    /// returns the tool to switch to, if any.
    fn input(
        &mut self,
        s: &mut Session,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: Rect,
    ) -> Option<Tool>;

    /// Draws the tool's own marks over the scene (`hover`: the pointer).
    fn draw(&self, s: &Session, painter: &egui::Painter, rect: Rect, hover: Option<Pos2>) {
        let _ = (s, painter, rect, hover);
    }

    /// The tool's section of the side panel; returns the tool to switch
    /// to, if any.
    fn panel(&mut self, s: &mut Session, ui: &mut egui::Ui) -> Option<Tool> {
        let _ = (s, ui);
        None
    }

    /// Whether the tool holds no unfinished input (placed points).
    fn is_idle(&self) -> bool {
        true
    }
}

/// Which canvas tool: the identity of a [`CanvasTool`] (for the menus,
/// the status bar and [`Tool::start`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    /// Select and drag.
    Select,
    /// Place points for a new curve.
    Pen(PenKind),
}

impl Tool {
    /// A fresh tool of this kind.
    pub fn start(self) -> Box<dyn CanvasTool> {
        match self {
            Tool::Select => Box::new(SelectTool),
            Tool::Pen(kind) => Box::new(PenTool::new(kind)),
        }
    }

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
