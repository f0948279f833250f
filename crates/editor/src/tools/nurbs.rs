//! NURBS curves (lecture §5.3): the inspector panel with a weight slider
//! per control point (Alt+drag on the canvas does the same), the conic type
//! of a single rational quadratic (lecture §5.1.4), degree and knots.

use casteljau::glam::DVec2;
use casteljau::{NurbsCurve, RationalBezierCurve};

use crate::app::EditorApp;
use crate::command::Command;
use crate::inspector::{Edits, knot_editors, long_list, point_editors};

impl EditorApp {
    /// The inspector of a NURBS curve.
    pub(crate) fn nurbs_panel(
        &mut self,
        ui: &mut egui::Ui,
        i: usize,
        curve: &NurbsCurve<DVec2>,
        e: &mut Edits,
    ) {
        if curve.degree() == 2
            && curve.points().len() == 3
            && let Ok(r) =
                RationalBezierCurve::new(curve.points().to_vec(), curve.weights().to_vec())
            && let Ok(kind) = r.conic_type()
        {
            ui.label(format!("a conic: {kind:?}"));
        }
        self.degree_row(ui, e);
        point_editors(ui, i, curve.points(), &mut e.cmds);
        ui.label("Weights (or Alt+drag a point)");
        long_list(ui, "Weights", curve.weights().len(), |ui| {
            for (k, w) in curve.weights().iter().enumerate() {
                let mut v = *w;
                let changed = ui
                    .horizontal(|ui| {
                        let l = ui.label(format!("w{k}"));
                        ui.add(egui::Slider::new(&mut v, 0.05..=10.0).logarithmic(true))
                            .labelled_by(l.id)
                            .changed()
                    })
                    .inner;
                if changed {
                    e.cmds.push(Command::SetWeight {
                        object: i,
                        index: k,
                        weight: v,
                    });
                }
            }
        });
        knot_editors(ui, i, curve.knots().knots(), &mut e.cmds);
        self.knot_buttons(ui, e);
    }
}
