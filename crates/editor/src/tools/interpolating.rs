//! The user interface of interpolating surfaces: the inspector lists the
//! data points (numbers), the degrees and the parametrization, and tells
//! that the surface is solved again after every edit; the data points are
//! dragged in the 3D view like a net's.

use crate::document::command::Command;
use crate::document::kinds::InterpolatingObject;
use crate::document::kinds::interpolating::GridParametrization;
use crate::session::Session;
use crate::tools::KindUi;
use crate::widgets::{Edits, coordinate_row, long_list};

impl KindUi for InterpolatingObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        let (rows, cols) = self.shape();
        ui.label(format!(
            "through {rows} × {cols} data points (lecture §7.6): drag them in the 3D view, the surface is solved again"
        ));
        let (mut p, mut q) = self.degrees();
        let mut method = self.parametrization();
        ui.horizontal(|ui| {
            ui.label("degrees");
            ui.add(
                egui::DragValue::new(&mut p)
                    .range(1..=rows.saturating_sub(1).max(1))
                    .prefix("u "),
            );
            ui.add(
                egui::DragValue::new(&mut q)
                    .range(1..=cols.saturating_sub(1).max(1))
                    .prefix("v "),
            );
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("parameters");
            for m in GridParametrization::ALL {
                ui.radio_value(&mut method, m, m.label());
            }
        });
        if (p, q) != self.degrees() || method != self.parametrization() {
            e.cmds.push(Command::SetInterpolation {
                object: i,
                degree: (p, q),
                parametrization: method,
            });
        }
        crate::tools::surface::net_drag_ui(s, ui);
        long_list(ui, "Data points", rows * cols, |ui| {
            for (k, pt) in crate::document::ObjectKind::points3(self)
                .iter()
                .enumerate()
            {
                let mut c = pt.to_array();
                let change = coordinate_row(
                    ui,
                    &format!("D{},{}", k / cols, k % cols),
                    &mut c,
                    &e.refusal,
                );
                e.field(change, || Command::MovePoint3 {
                    object: i,
                    index: k,
                    to: c.into(),
                });
            }
        });
    }
}
