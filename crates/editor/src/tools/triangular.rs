//! The user interface of triangular Bézier patches: the inspector reads
//! the picked point in barycentric coordinates, raises the degree, splits
//! the patch at the picked point or where the next click lands (1-to-3
//! inside, 1-to-2 snapped onto a near edge) or 1-to-4, compares it with a
//! neighbour across their common edge (the diamonds of lecture Fig. 9.11
//! with their planarity defects, the `G¹` factors of chapter §6.24, and a
//! button that makes the join `G¹`) and lists the control points `P_ijk`.
//! The 3D view drags the points, draws the scaffolding of de Casteljau's
//! algorithm at the probe and the diamonds across the chosen join.

use casteljau::triangle::index::indices;

use crate::actions::Action;
use crate::document::command::Command;
use crate::document::kinds::triangular::{EdgeJoin, barycentric, edge_join};
use crate::document::kinds::{SceneObject, TriangularObject};
use crate::session::Session;
use crate::tools::KindUi;
use crate::tools::surface::choose_other;
use crate::widgets::{Edits, action_button, coordinate_row, long_list};

impl KindUi for TriangularObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        ui.label(
            "a triangular Bézier patch (lecture ch. 9): its points P_ijk, i + j + k = n, over \
             the triangle of barycentric coordinates (u, v, w); the 3D view shows the scaffolding \
             of de Casteljau's algorithm at the picked point",
        );
        let [u, v] = s.surface_uv;
        let b = barycentric(crate::document::kinds::triangular::into_triangle(
            casteljau::glam::DVec2::new(u, v),
        ));
        ui.monospace(format!(
            "picked (u, v, w) = ({:.3}, {:.3}, {:.3})",
            b[0], b[1], b[2]
        ));
        ui.horizontal_wrapped(|ui| {
            action_button(ui, Action::ElevateDegree, e);
            action_button(ui, Action::SplitSurface, e);
            action_button(ui, Action::SplitInFour, e);
        });
        ui.checkbox(&mut s.click_split, "Click to split")
            .on_hover_text(
                "the next click on the patch (in 3D or in its domain) splits it there: \
                 1-to-3 inside, 1-to-2 on an edge when the click is within 0.04 of it",
            );
        join_ui(self, s, ui, i, e);
        let n = self.patch().degree();
        long_list(ui, "Control points", self.patch().net().len(), |ui| {
            for (k, ijk) in indices(n).enumerate() {
                let mut c = self.patch().net()[k].to_array();
                let label = format!("P{}{}{}", ijk[0], ijk[1], ijk[2]);
                let change = coordinate_row(ui, &label, &mut c, &e.refusal);
                e.field(change, || Command::MovePoint3 {
                    object: i,
                    index: k,
                    to: c.into(),
                });
            }
        });
    }
}

/// The join of the selected patch with another triangular patch: their
/// common edge, the diamonds' planarity defects and the `G¹` factors.
fn join_ui(f: &TriangularObject, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
    let objects = &s.doc.scene.objects;
    let others: Vec<usize> = (0..objects.len())
        .filter(|k| *k != i && matches!(objects.get(*k), Some(SceneObject::Triangular(_))))
        .collect();
    let Some(j) = choose_other(
        s,
        ui,
        ("Join with another triangular patch", "choose a patch"),
        &others,
        "(split this patch to see how its pieces join)",
    ) else {
        return;
    };
    let Some(SceneObject::Triangular(g)) = s.doc.scene.objects.get(j) else {
        return;
    };
    match edge_join(f, g) {
        Ok(Some(join)) => {
            ui.label(describe(&join));
            if ui
                .button("Make G1")
                .on_hover_text(
                    "move the other patch's row next to the common edge so that every diamond \
                     is planar with the same factors (chapter §6.24)",
                )
                .clicked()
            {
                match join.made_g1() {
                    Ok(p) => e.cmds.push(Command::SetPoints3 {
                        object: j,
                        points: p.net().to_vec(),
                    }),
                    Err(why) => s.status = format!("refused: {why}"),
                }
            }
        }
        Ok(None) => {
            ui.weak("the two patches have no common edge (two corners in the same place)");
        }
        Err(why) => {
            ui.weak(why.to_string());
        }
    }
}

/// The join in words: the diamonds and their defects, the factors.
pub fn describe(j: &EdgeJoin) -> String {
    let mut text = format!(
        "{} diamonds across the common edge (yellow in 3D); the largest planarity defect is {:.2e}{}",
        j.diamonds.len(),
        j.defect(),
        if j.defect() < 1e-9 {
            ": every diamond is planar"
        } else {
            ""
        }
    );
    for (k, d) in j.diamonds.iter().enumerate() {
        text += &format!("\n  diamond {k}: {:.2e}", d.defect);
    }
    text += &match &j.g1 {
        Ok((a, b, r)) => format!(
            "\nG1 factors α = {a:.3}, β = {b:.3}, residual {r:.2e}{}",
            if *r < 1e-9 && a * b > 0.0 {
                ": tangent continuous"
            } else {
                ""
            }
        ),
        Err(why) => format!("\nno G1 factors: {why}"),
    };
    text
}
