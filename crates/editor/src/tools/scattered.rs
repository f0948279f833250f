//! The user interface of scattered data: the inspector chooses the
//! interpolant (Clough–Tocher or Powell–Sabin) and the gradient estimate,
//! switches between dragging heights and whole points, turns on adding
//! points by clicking the floor of the 3D view, tells the triangulation's
//! size and lists the points.

use crate::actions::Action;
use crate::document::ObjectKind;
use crate::document::command::Command;
use crate::document::kinds::scattered::{Estimator, Interpolant};
use crate::document::kinds::{ScatteredObject, SceneObject};
use crate::session::Session;
use crate::tools::KindUi;
use crate::widgets::{Edits, action_button, coordinate_row, long_list};

impl KindUi for ScatteredObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        ui.label(
            "data points in space and the C1 surface through them over the Delaunay \
             triangulation of their sites (lecture §9.6): blue lines are the triangles' edges \
             on the surface, grey ones the seams inside each triangle and the triangulation \
             on the floor",
        );
        let replace = |with: ScatteredObject| Command::Replace {
            object: i,
            with: Box::new(SceneObject::from(with)),
        };
        ui.label("Interpolant");
        for it in Interpolant::ALL {
            if ui.radio(self.interpolant == it, it.label()).clicked() {
                let mut o = self.clone();
                match o.set_interpolant(it) {
                    Ok(()) => e.cmds.push(replace(o)),
                    Err(why) => s.status = format!("refused: {why}"),
                }
            }
        }
        ui.label("Gradients at the points");
        for est in Estimator::ALL {
            if ui.radio(self.estimator == est, est.label()).clicked() {
                let mut o = self.clone();
                match o.set_estimator(est) {
                    Ok(()) => e.cmds.push(replace(o)),
                    Err(why) => s.status = format!("refused: {why}"),
                }
            }
        }
        let mut heights = self.heights_only;
        if ui
            .checkbox(&mut heights, "Drags move heights only")
            .on_hover_text("off: a drag in 3D moves the whole point in the view plane")
            .changed()
        {
            let mut o = self.clone();
            o.heights_only = heights;
            e.cmds.push(replace(o));
        }
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut s.add_sites, "Click the floor to add points")
                .on_hover_text(
                    "each click on the 3D view off the points adds a data point where the \
                     click meets the floor z = 0, at the surface's height there",
                );
            action_button(ui, Action::DeletePoint, e);
        });
        ui.weak(format!(
            "{} points, {} triangles, {} patches of degree {}",
            self.points().len(),
            self.triangles().len(),
            self.patch_count(),
            self.degree()
        ));
        long_list(ui, "Data points", self.points().len(), |ui| {
            for (k, pt) in self.points().iter().enumerate() {
                let mut c = pt.to_array();
                let change = coordinate_row(ui, &format!("{k}"), &mut c, &e.refusal);
                e.field(change, || {
                    let mut all = self.points().to_vec();
                    all[k] = c.into();
                    Command::SetPoints3 {
                        object: i,
                        points: all,
                    }
                });
            }
        });
    }
}
