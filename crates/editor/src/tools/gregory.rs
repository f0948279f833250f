//! The user interface of Gregory patches: the inspector tells which twin
//! shapes which boundary, gives the blends' weights at the picked
//! `(u, v)` (the net the patch uses there, which the 3D view draws), joins
//! the twins back into a bicubic, and lists the 20 points; the 3D view
//! draws the boundary polygon with each twin tied to its boundary point
//! and drags every point in space.

use casteljau::surface::gregory::twin_weights;

use crate::document::command::Command;
use crate::document::kinds::GregoryObject;
use crate::document::kinds::gregory::{INNER, twin_handle};
use crate::session::Session;
use crate::tools::KindUi;
use crate::widgets::{Edits, coordinate_row, long_list};

/// The label of handle `k`: `P{i}{j}` on the boundary, `P{i}{j}0` and
/// `P{i}{j}1` for the twins.
pub fn handle_label(k: usize) -> String {
    for (slot, (i, j)) in INNER.into_iter().enumerate() {
        for which in 0..2 {
            if twin_handle(slot, which) == k {
                return format!("P{i}{j}{which}");
            }
        }
    }
    format!("P{}{}", k / 4, k % 4)
}

impl KindUi for GregoryObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        ui.label(
            "a bicubic whose four inner points are split into twins (chapter §6.26): \
             P_ij0 shapes the tangent plane across the boundary v = 0 or v = 1 next to it, \
             P_ij1 the one across u = 0 or u = 1, so each boundary is set on its own; \
             drag them in the 3D view",
        );
        let [u, v] = s.surface_uv;
        let w = twin_weights(u, v);
        ui.label(format!(
            "at the picked (u, v) = ({u:.2}, {v:.2}) the inner points are the blends (drawn in 3D):"
        ));
        for (k, (a, b)) in INNER.into_iter().enumerate() {
            ui.monospace(format!(
                "Q{a}{b} = {:.3} P{a}{b}0 + {:.3} P{a}{b}1",
                w[k],
                1.0 - w[k]
            ));
        }
        let join = ui
            .add_enabled(
                !self.is_bicubic(),
                egui::Button::new("Join the twins (a bicubic)"),
            )
            .on_hover_text(
                "move each twin pair to its mean: the patch becomes a bicubic Bézier patch",
            )
            .on_disabled_hover_text("the twins already coincide: the patch is a bicubic");
        if join.clicked() {
            e.cmds.push(Command::SetPoints3 {
                object: i,
                points: self.merged_twins(),
            });
        }
        long_list(ui, "Control points", 20, |ui| {
            for (k, pt) in crate::document::ObjectKind::points3(self)
                .iter()
                .enumerate()
            {
                let mut c = pt.to_array();
                let change = coordinate_row(ui, &handle_label(k), &mut c, &e.refusal);
                e.field(change, || Command::MovePoint3 {
                    object: i,
                    index: k,
                    to: c.into(),
                });
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::handle_label;

    #[test]
    fn handles_are_named_as_the_chapter_names_them() {
        assert_eq!(handle_label(0), "P00");
        assert_eq!(handle_label(5), "P110");
        assert_eq!(handle_label(16), "P111");
        assert_eq!(handle_label(14), "P32");
        assert_eq!(handle_label(19), "P221");
        assert_eq!(handle_label(10), "P220");
    }
}
