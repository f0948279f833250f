//! The user interface of triangle meshes: the inspector gives the
//! topology (V, E, F, the Euler characteristic, genus, components, border
//! loops; lecture Thm. 10.1) or why the mesh is not a manifold with the
//! repairs that apply, the picked vertex's valence, fan and k-rings, and
//! the subdivision surface it controls ([`crate::tools::subdivision`]),
//! the parametrization's weights, border map and checkerboard; the 3D
//! view draws the k-neighbourhood and the border loops, the plane beside
//! it the parametrization.

use casteljau::mesh::param::Weights;
use casteljau::mesh::{Fan, IndexedMesh, VertexId};

use crate::actions::Action;
use crate::document::command::Command;
use crate::document::kinds::mesh::{Border, weights_label};
use crate::document::kinds::{MeshObject, SceneObject};
use crate::session::Session;
use crate::tools::KindUi;
use crate::widgets::{Edits, action_button};

impl KindUi for MeshObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        let replace = |with: MeshObject| Command::Replace {
            object: i,
            with: Box::new(SceneObject::from(with)),
        };
        match self.topology() {
            Some(t) => {
                ui.label(format!(
                    "V = {}, E = {}, F = {}: V − E + F = {}",
                    t.vertices, t.edges, t.faces, t.euler
                ));
                ui.label(format!(
                    "{} component{}, genus {}, {} border loop{} (blue in 3D, orange beside)",
                    t.components,
                    if t.components == 1 { "" } else { "s" },
                    t.genus,
                    t.borders,
                    if t.borders == 1 { "" } else { "s" }
                ));
            }
            None => {
                if let Err(why) = &self.derived().halfedge {
                    ui.colored_label(egui::Color32::from_rgb(230, 120, 90), why);
                }
                repairs(self, ui, e, &replace);
            }
        }
        // the picked vertex
        match s.selection.point.filter(|v| *v < self.points3_len()) {
            Some(v) => {
                ui.horizontal(|ui| {
                    let l = ui.label("k-neighbourhood: k =");
                    ui.add(egui::DragValue::new(&mut s.k_ring).range(1..=6))
                        .labelled_by(l.id)
                        .on_hover_text("the vertices within k edges and their faces, marked in 3D");
                });
                if let Ok(h) = &self.derived().halfedge {
                    let id = VertexId(v as u32);
                    let fan = match h.fan(id) {
                        Fan::Closed => "inner vertex (a closed fan)",
                        Fan::Open => "border vertex (an open fan)",
                    };
                    ui.label(format!("vertex {v}: valence {}, {fan}", h.valence(id)));
                    if let Some((rings, _)) = self.k_ring(v, s.k_ring) {
                        let sizes: Vec<String> =
                            rings.iter().skip(1).map(|r| r.len().to_string()).collect();
                        ui.weak(format!("ring sizes {}", sizes.join(", ")));
                    }
                }
            }
            None => {
                ui.weak("click a vertex (in 3D or in the parametrization) to see its rings");
            }
        }
        ui.separator();
        ui.label("Parametrization (lecture §10.3)");
        let mut weights = self.weights;
        let mut border = self.border;
        let mut checker = self.checker;
        egui::ComboBox::from_label("weights")
            .selected_text(weights_label(weights))
            .show_ui(ui, |ui| {
                for w in Weights::ALL {
                    ui.selectable_value(&mut weights, w, weights_label(w));
                }
            });
        egui::ComboBox::from_label("border")
            .selected_text(border.label())
            .show_ui(ui, |ui| {
                for b in Border::ALL {
                    ui.selectable_value(&mut border, b, b.label());
                }
            });
        ui.checkbox(&mut checker, "Checkerboard in 3D")
            .on_hover_text("colour the mesh by a 12 × 12 checkerboard laid through its parameters; flipped triangles red");
        if (weights, border, checker) != (self.weights, self.border, self.checker) {
            e.cmds
                .push(replace(self.with_settings(weights, border, checker)));
        }
        match &self.derived().param {
            Ok(p) => {
                ui.label(format!("{} flipped triangles", p.flipped.len()));
            }
            Err(why) => {
                ui.weak(why);
            }
        }
        action_button(ui, Action::ImportMesh, e);
        crate::tools::subdivision::subdivision_ui(self, s, ui, i, e);
    }
}

impl MeshObject {
    fn points3_len(&self) -> usize {
        crate::document::ObjectKind::points3(self).len()
    }
}

/// The repairs that apply to a mesh that is not a manifold, as buttons.
fn repairs(
    o: &MeshObject,
    ui: &mut egui::Ui,
    e: &mut Edits,
    replace: &dyn Fn(MeshObject) -> Command,
) {
    let m = o.mesh();
    let r = m.validate();
    let mut offer = |ui: &mut egui::Ui, label: &str, tip: &str, fixed: Option<IndexedMesh>| {
        if let Some(fixed) = fixed
            && ui.button(label).on_hover_text(tip).clicked()
            && let Ok(mut next) = MeshObject::new(o.name.clone(), fixed)
        {
            next = next
                .with_settings(o.weights, o.border, o.checker)
                .with_subdivision(o.subdivision.clone());
            e.cmds.push(replace(next));
        }
    };
    ui.horizontal_wrapped(|ui| {
        offer(
            ui,
            "Drop degenerate faces",
            "remove the faces that repeat a vertex or have no area",
            (!r.degenerate_faces.is_empty()).then(|| m.without_degenerate_faces().0),
        );
        offer(
            ui,
            "Drop duplicate faces",
            "remove the faces with the vertices of an earlier face",
            (!r.duplicate_faces.is_empty()).then(|| m.without_duplicate_faces().0),
        );
        offer(
            ui,
            "Split bow-tie vertices",
            "give each fan of faces round a non-manifold vertex its own vertex",
            (!r.non_manifold_vertices.is_empty()).then(|| m.with_split_vertices().0),
        );
        offer(
            ui,
            "Orient the faces",
            "flip faces so that every edge is run through both ways (refused for a Möbius strip)",
            (!r.inconsistent_edges.is_empty())
                .then(|| m.oriented().ok().map(|x| x.0))
                .flatten(),
        );
        offer(
            ui,
            "Drop unused vertices",
            "remove the vertices of no face",
            (!r.unreferenced_vertices.is_empty()).then(|| m.without_unreferenced_vertices().0),
        );
    });
}
