//! The user interface of surfaces: the inspector lists the net's points
//! (coordinates and weights, as numbers and sliders) and offers degree
//! elevation and refinement; the 3D view draws the surface shaded with its
//! isoparametric lines and its net, and drags its points in space.

use crate::actions::Action;
use crate::document::command::Command;
use crate::document::kinds::{SceneObject, SurfaceObject};
use crate::document::surface_join::{Smooth, find_join, made_join};
use crate::session::Session;
use crate::tools::KindUi;
use crate::viewport3d::NetDrag;
use crate::viewport3d::scaffold::Scheme;
use crate::widgets::{Edits, action_button, coordinate_row, long_list, weight_row};

impl KindUi for SurfaceObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        let (rows, cols) = self.shape();
        ui.label(format!(
            "control net of {rows} × {cols} points (rows along u, columns along v); drag them in the 3D view"
        ));
        net_drag_ui(s, ui);
        ui.horizontal_wrapped(|ui| {
            action_button(ui, Action::ElevateDegree, e);
            action_button(ui, Action::RefineMidpoints, e);
            action_button(ui, Action::SplitSurface, e);
        });
        scaffold_ui(s, ui, self.surface.degree());
        join_ui(s, ui, i, e);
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

/// The switches of the de Casteljau scaffolding at the picked `(u, v)`:
/// on or off, the scheme, and its steps (the tensor product has `m + n`,
/// the direct scheme `max(m, n)`) for a patch of degree `(m, n)`.
fn scaffold_ui(s: &mut Session, ui: &mut egui::Ui, (m, n): (usize, usize)) {
    let o = &mut s.scaffold;
    ui.checkbox(&mut o.on, "de Casteljau scaffolding at the picked (u, v)")
        .on_hover_text("the scheme on the Bézier patch under the point picked in the domain view (lecture Figs. 7.3 to 7.5)");
    if !o.on {
        return;
    }
    ui.horizontal_wrapped(|ui| {
        for scheme in Scheme::ALL {
            ui.radio_value(&mut o.scheme, scheme, scheme.label());
        }
    });
    let total = match o.scheme {
        Scheme::Direct => m.max(n),
        _ => m + n,
    };
    let mut steps = o.steps.min(total);
    ui.add(egui::Slider::new(&mut steps, 0..=total).text("steps"))
        .on_hover_text("step through the scheme level by level");
    o.steps = if steps == total { usize::MAX } else { steps };
}

/// The join inspector of surface `i`: pick another surface; the boundary
/// they share and the continuity across it (C0, G1 with its factor, C1) in
/// words; buttons that move the other surface to join with G1 or C1.
fn join_ui(s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
    let objects = &s.doc.scene.objects;
    let others: Vec<usize> = (0..objects.len())
        // the surfaces whose control points are their own (an interpolating
        // surface's handles are its data)
        .filter(|k| *k != i && matches!(objects.get(*k), Some(SceneObject::Surface(_))))
        .collect();
    let Some(j) = choose_other(
        s,
        ui,
        ("Join with another surface", "choose a surface"),
        &others,
        "(split this surface at the picked (u, v) to see how its patches join)",
    ) else {
        return;
    };
    let objects = &s.doc.scene.objects;
    let (Some(a), Some(b)) = (
        objects.get(i).and_then(|o| o.surface()),
        objects.get(j).and_then(|o| o.surface()),
    ) else {
        return;
    };
    match find_join(a, b) {
        Ok(join) => {
            ui.label(join.describe(a, b));
            ui.horizontal_wrapped(|ui| {
                for (smooth, label, tip) in [
                    (Smooth::G1, "Make G1", "move the other surface's row next to the boundary so that the tangent planes agree (its legs keep their mean length)"),
                    (Smooth::C1, "Make C1", "move the other surface's row next to the boundary so that the cross derivatives agree"),
                ] {
                    if ui.button(label).on_hover_text(tip).clicked() {
                        match made_join(a, b, smooth) {
                            Ok(points) => e.cmds.push(Command::SetPoints3 { object: j, points }),
                            Err(why) => s.status = format!("refused: {why}"),
                        }
                    }
                }
            });
        }
        Err(why) => {
            ui.weak(why.to_string());
        }
    }
}

/// The choice, among the objects `others`, of the one a join inspector
/// compares the selected object with (kept in the session); `None` until
/// one is chosen, with `none` said where there is no other; `title` is
/// the choice's title and what the box says before a choice.
pub(crate) fn choose_other(
    s: &mut Session,
    ui: &mut egui::Ui,
    (title, placeholder): (&str, &str),
    others: &[usize],
    none: &str,
) -> Option<usize> {
    ui.separator();
    let title = ui.label(title);
    if others.is_empty() {
        ui.weak(none);
        return None;
    }
    let objects = &s.doc.scene.objects;
    let current = s
        .join_surface
        .and_then(|id| objects.position(id))
        .filter(|k| others.contains(k));
    let name = |k: usize| {
        objects
            .get(k)
            .map_or(String::new(), |o| o.name().to_owned())
    };
    let mut chosen = current;
    egui::ComboBox::from_id_salt("join surface")
        .selected_text(chosen.map_or(placeholder.to_owned(), name))
        .show_ui(ui, |ui| {
            for k in others {
                ui.selectable_value(&mut chosen, Some(*k), name(*k));
            }
        })
        .response
        .labelled_by(title.id);
    if chosen != current {
        s.join_surface = chosen.map(|k| s.doc.scene.objects.id(k));
    }
    chosen
}

/// The choice of what a drag in 3D moves: a point, its row or its column.
pub(crate) fn net_drag_ui(s: &mut Session, ui: &mut egui::Ui) {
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
}
