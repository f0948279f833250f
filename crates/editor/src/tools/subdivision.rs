//! The user interface of subdivision surfaces (lecture ch. 11), in the
//! inspector of a triangle mesh: the scheme, the levels, the projection
//! onto the limit surface, creases and corners tagged by clicking, the
//! stencil of the picked vertex or edge with its weights (also written at
//! its vertices in 3D, lecture Figs. 11.2, 11.3, 11.6, 11.7), and the
//! spectrum of the picked vertex's subdivision matrix with the C¹ test and
//! the limit mask (§11.3).

use casteljau::mesh::VertexId;

use crate::document::command::Command;
use crate::document::kinds::subdivision::{MAX_LEVELS, SchemeChoice, fraction};
use crate::document::kinds::{MeshObject, SceneObject};
use crate::session::Session;
use crate::widgets::Edits;

/// The most stencil weights listed.
const MAX_LISTED: usize = 24;

/// The subdivision section of the inspector of mesh `i`.
pub(crate) fn subdivision_ui(
    o: &MeshObject,
    s: &mut Session,
    ui: &mut egui::Ui,
    i: usize,
    e: &mut Edits,
) {
    ui.separator();
    ui.label("Subdivision surface (lecture ch. 11)");
    let mut sub = o.subdivision.clone();
    egui::ComboBox::from_label("scheme")
        .selected_text(sub.scheme.label())
        .show_ui(ui, |ui| {
            for c in SchemeChoice::ALL {
                ui.selectable_value(&mut sub.scheme, c, c.label());
            }
        });
    ui.horizontal(|ui| {
        let l = ui.label("levels");
        ui.add(egui::Slider::new(&mut sub.levels, 0..=MAX_LEVELS))
            .labelled_by(l.id)
            .on_hover_text("the 1-to-4 splits applied to the mesh; it stays as the control mesh");
    });
    let is_loop = sub.scheme.beta().is_some();
    ui.add_enabled(
        is_loop,
        egui::Checkbox::new(&mut sub.limit, "Project onto the limit surface"),
    )
    .on_hover_text("move every vertex to its limit point, with the limit normals (Loop)")
    .on_disabled_hover_text("the butterfly interpolates: its vertices are on the limit already");
    match &o.derived().refined {
        Some(Ok(r)) => {
            ui.weak(format!("{} faces drawn", r.mesh.face_count()));
        }
        Some(Err(why)) => {
            ui.colored_label(egui::Color32::from_rgb(230, 120, 90), why);
        }
        None => {}
    }
    ui.checkbox(&mut s.tag_creases, "Click edges to tag creases")
        .on_hover_text(
            "a click on an edge in 3D makes it sharp, or smooth again (Hoppe et al. 1994)",
        );
    ui.horizontal(|ui| {
        ui.label(format!(
            "{} crease edges, {} corners",
            sub.creases.len(),
            sub.corners.len()
        ));
        if ui
            .add_enabled(
                !sub.creases.is_empty() || !sub.corners.is_empty(),
                egui::Button::new("Clear"),
            )
            .on_hover_text("untag every crease and corner")
            .clicked()
        {
            sub.creases.clear();
            sub.corners.clear();
        }
    });
    if let Some(v) = s.selection.point.filter(|_| s.mesh_edge.is_none())
        && v < o.mesh().positions().len()
    {
        let tagged = sub.corners.contains(&(v as u32));
        let label = if tagged {
            format!("Untag vertex {v} as a corner")
        } else {
            format!("Tag vertex {v} as a corner")
        };
        if ui
            .button(label)
            .on_hover_text("a corner stays where it is at every level")
            .clicked()
        {
            sub = sub.toggled_corner(v as u32);
        }
    }
    if sub != o.subdivision {
        e.cmds.push(Command::Replace {
            object: i,
            with: Box::new(SceneObject::from(o.with_subdivision(sub))),
        });
    }
    stencil_ui(s, ui);
    analysis_ui(o, s, ui);
}

/// The stencil of the picked vertex or edge, listed.
fn stencil_ui(s: &Session, ui: &mut egui::Ui) {
    let Some((_, st)) = s.mesh_stencil() else {
        ui.weak("pick a vertex, or click an edge, to see its stencil");
        return;
    };
    ui.label(&st.title);
    let sum: f64 = st.weights.iter().map(|x| x.1).sum();
    egui::Grid::new("stencil").num_columns(4).show(ui, |ui| {
        for (k, (v, w)) in st.weights.iter().take(MAX_LISTED).enumerate() {
            ui.monospace(format!("v{}", v.0));
            ui.monospace(fraction(*w));
            if k % 2 == 1 {
                ui.end_row();
            }
        }
    });
    if st.weights.len() > MAX_LISTED {
        ui.weak(format!("and {} more", st.weights.len() - MAX_LISTED));
    }
    ui.weak(format!(
        "{} vertices, weights summing to {} (affine invariance); written at the vertices in 3D",
        st.weights.len(),
        fraction(sum)
    ));
}

/// The spectrum of the picked vertex's subdivision matrix.
fn analysis_ui(o: &MeshObject, s: &Session, ui: &mut egui::Ui) {
    let (Some(v), None) = (s.selection.point, s.mesh_edge) else {
        return;
    };
    let Ok(h) = &o.derived().halfedge else {
        return;
    };
    if v >= h.vertex_count() {
        return;
    }
    let Some(a) = o.subdivision.analysis(h, VertexId(v as u32)) else {
        ui.weak("no spectrum: the matrix has no eigenvalue 1");
        return;
    };
    ui.label(format!("Spectrum of {} ({} × {})", a.title, a.size, a.size));
    let values: Vec<String> = a
        .spectrum
        .eigenvalues
        .iter()
        .take(8)
        .map(|l| {
            if l.im == 0.0 {
                format!("{:.4}", l.re)
            } else {
                format!("{:.4}{:+.4}i", l.re, l.im)
            }
        })
        .collect();
    ui.monospace(format!("λ = {}", values.join(", ")));
    let (text, color) = if a.c1 {
        (
            "C¹ test λ1 = 1 > λ2 = λ3 > |λ4|: passes",
            egui::Color32::from_rgb(120, 200, 120),
        )
    } else {
        (
            "C¹ test λ1 = 1 > λ2 = λ3 > |λ4|: fails",
            egui::Color32::from_rgb(230, 120, 90),
        )
    };
    ui.colored_label(color, text);
    if let Some(mask) = &a.limit_mask {
        let parts: Vec<String> = mask
            .iter()
            .take(8)
            .map(|(w, x)| format!("v{}: {}", w.0, fraction(*x)))
            .collect();
        ui.weak(format!(
            "limit mask (left eigenvector of λ1): {}",
            parts.join(", ")
        ));
    }
}
