//! The user interface of surfaces: the inspector lists the net's points
//! (coordinates and weights, as numbers and sliders) and offers degree
//! elevation and refinement; the 3D view draws the surface shaded with its
//! isoparametric lines and its net, and drags its points in space.

use crate::actions::Action;
use crate::document::command::Command;
use crate::document::kinds::SurfaceObject;
use crate::session::Session;
use crate::tools::KindUi;
use crate::viewport3d::NetDrag;
use crate::widgets::{Edits, action_button, coordinate_row, long_list, weight_row};

impl KindUi for SurfaceObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        let (rows, cols) = self.shape();
        ui.label(format!(
            "control net of {rows} × {cols} points (rows along u, columns along v); drag them in the 3D view"
        ));
        ui.label("A drag in 3D moves");
        ui.horizontal(|ui| {
            for (mode, label, tip) in [
                (
                    NetDrag::Point,
                    "the point",
                    "only the dragged control point",
                ),
                (
                    NetDrag::Row,
                    "its row",
                    "every point of the dragged point's row (the same u index)",
                ),
                (
                    NetDrag::Column,
                    "its column",
                    "every point of the dragged point's column (the same v index)",
                ),
            ] {
                ui.radio_value(&mut s.net_drag, mode, label)
                    .on_hover_text(tip);
            }
        });
        ui.horizontal_wrapped(|ui| {
            action_button(ui, Action::ElevateDegree, e);
            action_button(ui, Action::RefineMidpoints, e);
            action_button(ui, Action::SplitSurface, e);
        });
        let weights = casteljau::surface::NurbsSurface::weights(&self.surface);
        long_list(ui, "Control points and weights", rows * cols, |ui| {
            for (k, p) in crate::document::ObjectKind::points3(self)
                .iter()
                .enumerate()
            {
                let (r, c) = (k / cols, k % cols);
                let mut q = p.to_array();
                let change = coordinate_row(ui, &format!("d{r},{c}"), &mut q, &e.refusal);
                e.field(change, || Command::MovePoint3 {
                    object: i,
                    index: k,
                    to: q.into(),
                });
                let mut w = weights[k];
                let change = weight_row(ui, &format!("w{r},{c}"), &mut w, &e.refusal);
                e.field(change, || Command::SetWeight {
                    object: i,
                    index: k,
                    weight: w,
                });
            }
        });
    }
}
