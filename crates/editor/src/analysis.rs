//! Differential geometry on screen (lecture §6.1): arc length and
//! curvature in the inspector, the curvature comb, and the osculating
//! circle with the Frenet frame at `t` or at the curve point under the
//! cursor; also picking the parameter of the point nearest to the pointer.

use casteljau::curve::frame::{curvature_comb, planar_frame};
use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::ParamSurfaceDeriv;
use casteljau::surface::curvature::curvature;
use egui::{Align2, Color32, FontId, Rect, Shape, Stroke, Vec2};

use crate::document::scene::SceneObject;
use crate::draw::{SCAFFOLD, global_t, nearest_param};
use crate::session::Session;

const COMB: Color32 = Color32::from_rgb(200, 90, 200);

/// The planar frame of an object at `u`.
pub(crate) fn frame_of(
    o: &SceneObject,
    u: f64,
) -> Option<casteljau::Result<casteljau::curve::frame::PlanarFrame>> {
    o.curve2().map(|c| planar_frame(c, u))
}

/// The arc length of an object over its domain.
pub(crate) fn length_of(o: &SceneObject) -> Option<casteljau::Result<f64>> {
    const ACCURACY: f64 = 1e-10;
    match (o.curve2(), o.curve3()) {
        (Some(c), _) => Some(c.arclen(ACCURACY)),
        (None, Some(c)) => Some(c.arclen(ACCURACY)),
        (None, None) => None,
    }
}

impl Session {
    /// The measures of a surface at the picked `(u, v)`: the point, the
    /// normal and the curvatures (Gaussian, mean, principal).
    fn surface_rows(&self, ui: &mut egui::Ui, s: &dyn ParamSurfaceDeriv<Point = DVec3>) {
        let (du, dv) = s.domain();
        let (u, v) = (du.global(self.surface_uv[0]), dv.global(self.surface_uv[1]));
        let p = s.eval(u, v);
        ui.label(format!(
            "at (u, v) = ({u:.3}, {v:.3}): S = ({:.3}, {:.3}, {:.3})",
            p.x, p.y, p.z
        ));
        match curvature(s, u, v) {
            Ok(c) => {
                ui.label(format!(
                    "normal ({:.3}, {:.3}, {:.3})",
                    c.normal.x, c.normal.y, c.normal.z
                ));
                ui.label(format!("K = {:.5}, H = {:.5}", c.gaussian, c.mean));
                ui.label(format!(
                    "κ1 = {:.5}, κ2 = {:.5}",
                    c.principal[0], c.principal[1]
                ));
            }
            Err(e) => {
                ui.label(format!("no curvature there: {e}"));
            }
        }
    }

    /// The rows of the measures of object `i` (`o`): arc length, frame,
    /// curvature at the marked parameter.
    pub(crate) fn analysis_rows(&mut self, ui: &mut egui::Ui, i: usize, o: &SceneObject) {
        if let Some(s) = o.param_surface() {
            self.surface_rows(ui, s);
            return;
        }
        if o.curve2().is_none() && o.curve3().is_none() {
            // scattered data: its own inspector says what it is
            return;
        }
        let u = crate::draw::global_t(o, self.t);
        // the arc length is integrated once per revision of the object (a
        // revision is never reused), not once per frame, and not during a drag
        let rev = self.doc.scene.objects.revision(i);
        if self.gesture.is_none() && self.length_cache.is_none_or(|(r, _)| r != rev) {
            let len = length_of(o).and_then(Result::ok);
            self.length_cache = Some((rev, len));
        }
        match &self.length_cache {
            Some((r, Some(len))) if *r == rev => {
                ui.label(format!("arc length {len:.6}"));
            }
            Some((r, None)) if *r == rev => {
                ui.label("arc length: not defined");
            }
            _ => {
                ui.label("arc length: after the drag");
            }
        }
        if self.overlays.comb {
            ui.add(
                egui::Slider::new(&mut self.overlays.comb_scale, 0.05..=50.0)
                    .logarithmic(true)
                    .text("comb length"),
            )
            .on_hover_text("the length of the comb's teeth per unit of curvature");
        }
        match frame_of(o, u) {
            Some(Ok(f)) => {
                ui.label(format!("at t: κ = {:.5}", f.curvature));
            }
            Some(Err(e)) => {
                ui.label(format!("at t: {e}"));
            }
            None => {}
        }
    }

    pub(crate) fn draw_comb(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let scale = self.overlays.comb_scale;
        let Some(Ok(teeth)) = o.curve2().map(|c| curvature_comb(c, 121, scale)) else {
            return;
        };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        for (p, tip) in &teeth {
            painter.line_segment([to(*p), to(*tip)], Stroke::new(1.0, COMB));
        }
        painter.add(Shape::line(
            teeth.iter().map(|(_, t)| to(*t)).collect(),
            Stroke::new(1.2, COMB),
        ));
    }

    /// The Frenet frame and osculating circle at the curve point under the
    /// cursor (within 24 points of the curve), else at `t`.
    pub(crate) fn draw_osculating(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let at_cursor = self.hover_scene.and_then(|p| {
            let u = nearest_param(o, p)?;
            let q = crate::draw::eval2(o, u);
            ((q - p).length() * self.view.scale < 24.0).then_some(u)
        });
        let u = at_cursor.unwrap_or_else(|| global_t(o, self.t));
        let Some(Ok(f)) = frame_of(o, u) else { return };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let unit = 1.5;
        painter.arrow(
            to(f.point),
            to(f.point + f.tangent * unit) - to(f.point),
            Stroke::new(2.0, SCAFFOLD[0]),
        );
        painter.arrow(
            to(f.point),
            to(f.point + f.normal * unit) - to(f.point),
            Stroke::new(2.0, SCAFFOLD[1]),
        );
        let label = match f.osculating_circle() {
            Some((m, r)) => {
                painter.circle_stroke(
                    to(m),
                    (r * self.view.scale) as f32,
                    Stroke::new(1.2, Color32::from_rgb(220, 200, 90)),
                );
                painter.circle_filled(to(m), 2.5, Color32::from_rgb(220, 200, 90));
                format!("κ = {:.4}, ρ = {:.4}", f.curvature, r)
            }
            None => "κ = 0 (inflection)".into(),
        };
        painter.text(
            to(f.point) + Vec2::new(10.0, 10.0),
            Align2::LEFT_TOP,
            label,
            FontId::proportional(12.0),
            Color32::WHITE,
        );
    }
}
