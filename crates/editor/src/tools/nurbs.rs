//! NURBS curves (lecture §5.3): the inspector panel with a weight slider
//! and field per control point (Alt+drag on the canvas does the same),
//! degree and knots (the conic a single rational quadratic makes, lecture
//! §5.1.4, is in the object's type line).

use casteljau::NurbsCurve;
use casteljau::glam::DVec2;
use egui::Rect;

use super::{KindUi, Layer};
use crate::document::command::Command;
use crate::document::kinds::NurbsObject;
use crate::session::Session;
use crate::widgets::{Edits, knot_editors, long_list, point_editors, weight_row};

impl Session {
    /// The inspector of a NURBS curve.
    pub(crate) fn nurbs_panel(
        &mut self,
        ui: &mut egui::Ui,
        i: usize,
        curve: &NurbsCurve<DVec2>,
        e: &mut Edits,
    ) {
        self.degree_row(ui, e);
        point_editors(ui, i, curve.points(), e);
        ui.label("Weights (or Alt+drag a point)");
        long_list(ui, "Weights", curve.weights().len(), |ui| {
            for (k, w) in curve.weights().iter().enumerate() {
                let mut v = *w;
                let change = weight_row(ui, &format!("w{k}"), &mut v, &e.refusal);
                e.field(change, || Command::SetWeight {
                    object: i,
                    index: k,
                    weight: v,
                });
            }
        });
        knot_editors(ui, i, curve.knots().knots(), e);
        self.knot_buttons(ui, e);
    }
}

impl KindUi for NurbsObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        s.nurbs_panel(ui, i, &self.curve, e);
    }

    fn overlays(&self, s: &Session, painter: &egui::Painter, rect: Rect, layer: Layer) {
        if layer == Layer::Under && s.overlays.local_hull {
            let c = &self.curve;
            s.draw_local_hull(painter, rect, c.points(), c.knots());
        }
    }
}
