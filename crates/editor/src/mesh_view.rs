//! The parametrization of the selected mesh beside the 3D view (lecture
//! §10.3): the layout of its vertices in the unit square over the squares
//! of the checkerboard the 3D view can show through it, its border loop,
//! the triangles the layout flips (filled red), the picked vertex with its
//! rings, and the distortion in words. Click to pick the vertex nearest
//! the pointer.

use casteljau::glam::DVec2;
use egui::{Align2, Color32, FontId, Pos2, Sense, Stroke, Vec2};

use crate::document::kinds::SceneObject;
use crate::document::kinds::mesh::weights_label;
use crate::session::Session;
use crate::view::View;

/// The most triangle edges the layout draws (beyond: the border and the
/// flipped triangles only).
const MAX_EDGES: usize = 60_000;

const EDGE: Color32 = Color32::from_rgb(120, 150, 200);
const BORDER: Color32 = Color32::from_rgb(255, 170, 40);
const FLIPPED: Color32 = Color32::from_rgba_premultiplied(200, 30, 20, 200);
const PICK: Color32 = Color32::from_rgb(255, 215, 60);

impl Session {
    /// The plane beside the 3D view for object `object`, which is no
    /// surface: the sites of scattered data, or a mesh's parametrization.
    pub(crate) fn plane_ui(&mut self, ui: &mut egui::Ui, size: Vec2, object: usize) {
        match self.doc.scene.objects.get(object) {
            Some(SceneObject::Mesh(_)) => self.mesh_plane_ui(ui, size, object),
            _ => self.sites_ui(ui, size, object),
        }
    }

    fn mesh_plane_ui(&mut self, ui: &mut egui::Ui, size: Vec2, object: usize) {
        let Some(SceneObject::Mesh(o)) = self.doc.scene.objects.get(object) else {
            return;
        };
        let o = o.clone();
        let (response, painter) = ui.allocate_painter(size, Sense::click());
        let rect = response.rect;
        self.domain_rect = rect;
        self.hover_uv_domain = None;
        painter.rect_filled(rect, 0.0, Color32::from_gray(24));
        let inner = rect.shrink2(Vec2::new(12.0, 48.0));
        let view = View::fit(&[DVec2::ZERO, DVec2::ONE], inner);
        let at = |p: DVec2| view.to_screen(inner, p);
        let d = o.derived();
        let text = match &d.param {
            Ok(p) => {
                // the checkerboard's squares
                let n = 12;
                for i in 0..n {
                    for j in 0..n {
                        let (a, b) = (
                            DVec2::new(i as f64, j as f64) / n as f64,
                            DVec2::new(i as f64 + 1.0, j as f64 + 1.0) / n as f64,
                        );
                        let c = if (i + j) % 2 == 1 { 46 } else { 32 };
                        painter.rect_filled(
                            egui::Rect::from_two_pos(at(a), at(b)),
                            0.0,
                            Color32::from_gray(c),
                        );
                    }
                }
                let h = d.halfedge.as_ref().expect("a parametrization has a mesh");
                if h.edge_count() <= MAX_EDGES {
                    for e in 0..h.halfedge_count() as u32 {
                        let e = casteljau::mesh::HalfedgeId(e);
                        if e < h.twin(e) {
                            let (a, b) = (h.from(e), h.to(e));
                            painter.line_segment(
                                [at(p.uv[a.0 as usize]), at(p.uv[b.0 as usize])],
                                Stroke::new(0.6, EDGE),
                            );
                        }
                    }
                }
                for f in &p.flipped {
                    let c = h.face_vertices(*f).map(|v| at(p.uv[v.0 as usize]));
                    painter.add(egui::Shape::convex_polygon(
                        c.to_vec(),
                        FLIPPED,
                        Stroke::NONE,
                    ));
                }
                let border: Vec<Pos2> = p
                    .border
                    .iter()
                    .chain(p.border.first())
                    .map(|v| at(p.uv[v.0 as usize]))
                    .collect();
                painter.add(egui::Shape::line(border, Stroke::new(2.0, BORDER)));
                if let Some(v) = self.selection.point.filter(|v| *v < p.uv.len()) {
                    if let Some((rings, _)) = o.k_ring(v, self.k_ring) {
                        for w in rings.iter().flatten() {
                            painter.circle_filled(at(p.uv[w.0 as usize]), 3.0, PICK);
                        }
                    }
                    painter.circle_stroke(at(p.uv[v]), 6.0, Stroke::new(2.0, PICK));
                }
                // a click picks the nearest vertex
                if response.clicked()
                    && let Some(s) = response.interact_pointer_pos()
                {
                    let q = view.to_scene(inner, s);
                    let nearest = (0..p.uv.len())
                        .min_by(|a, b| (p.uv[*a] - q).length().total_cmp(&(p.uv[*b] - q).length()));
                    self.selection.point = nearest;
                }
                let dist = &p.distortion;
                format!(
                    "{} weights, {} flipped triangles\nangles off by {:.3} rad on average, {:.3} at most\nareas {:.2} to {:.2} times their share",
                    weights_label(o.weights),
                    p.flipped.len(),
                    dist.angle_mean,
                    dist.angle_max,
                    dist.area_ratio_min,
                    dist.area_ratio_max
                )
            }
            Err(why) => why.clone(),
        };
        painter.text(
            rect.left_top() + Vec2::new(8.0, 6.0),
            Align2::LEFT_TOP,
            format!("parametrization (lecture §10.3) · click to pick a vertex\n{text}"),
            FontId::proportional(12.0),
            Color32::from_gray(200),
        );
    }
}
