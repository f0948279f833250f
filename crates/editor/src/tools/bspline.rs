//! B-splines (planar and space curves): the inspector panel (degree,
//! points, knots, knot insertion and removal, corner cutting, the de Boor
//! coefficients at `t`) and the overlays: the local convex hull of the
//! active span (lecture Thm. 4.1.3), the Bézier points of every segment
//! (lecture §4.4), and Boehm's insertion of `t` (lecture Alg. 4.2).

use casteljau::BSplineCurve;
use casteljau::curve::bezier::convex_hull;
use casteljau::glam::{DVec2, DVec3};
use egui::{Align2, Color32, FontId, Pos2, Rect, Shape, Stroke, Vec2};

use super::{KindUi, Layer};
use crate::actions::Action;
use crate::document::command::Command;
use crate::document::kinds::BSplineObject;
use crate::draw::{PEN, SCAFFOLD, dashed};
use crate::session::Session;
use crate::widgets::{
    Edits, action_button, coordinate_row, knot_editors, long_list, point_editors,
};

impl Session {
    /// The inspector of a planar B-spline.
    pub(crate) fn bspline_panel(
        &mut self,
        ui: &mut egui::Ui,
        i: usize,
        curve: &BSplineCurve<DVec2>,
        e: &mut Edits,
    ) {
        self.degree_row(ui, e);
        point_editors(ui, i, curve.points(), e);
        knot_editors(ui, i, curve.knots().knots(), e);
        self.knot_buttons(ui, e);
        self.de_boor_rows(ui, curve);
    }

    /// The inspector of a space curve.
    pub(crate) fn space_panel(
        &mut self,
        ui: &mut egui::Ui,
        i: usize,
        curve: &BSplineCurve<DVec3>,
        e: &mut Edits,
    ) {
        self.degree_row(ui, e);
        long_list(ui, "Control points", curve.points().len(), |ui| {
            for (k, p) in curve.points().iter().enumerate() {
                let mut q = p.to_array();
                let change = coordinate_row(ui, &format!("d{k}"), &mut q, &e.refusal);
                e.field(change, || Command::MovePoint3 {
                    object: i,
                    index: k,
                    to: q.into(),
                });
            }
        });
        knot_editors(ui, i, curve.knots().knots(), e);
        self.knot_buttons(ui, e);
        ui.checkbox(&mut self.viewport.frenet, "Frenet frame in 3D");
        ui.checkbox(&mut self.viewport.tube, "tube");
        ui.checkbox(&mut self.viewport.planar, "planar curves at z = 0");
    }

    /// Degree −1 / +1 (new clamped knots) and elevation (same curve).
    pub(crate) fn degree_row(&self, ui: &mut egui::Ui, e: &mut Edits) {
        ui.horizontal(|ui| {
            ui.label("degree");
            for (text, a) in [
                ("−", Action::DegreeDown),
                ("+", Action::DegreeUp),
                ("Elevate", Action::ElevateDegree),
            ] {
                if ui.button(text).on_hover_text(a.help()).clicked() {
                    e.actions.push(a);
                }
            }
        });
    }

    /// Knot insertion and removal, corner cutting, and the B-spline overlays.
    pub(crate) fn knot_buttons(&mut self, ui: &mut egui::Ui, e: &mut Edits) {
        ui.horizontal_wrapped(|ui| {
            for a in [
                Action::InsertKnotAtT,
                Action::RemoveKnot,
                Action::RefineMidpoints,
            ] {
                action_button(ui, a, e);
            }
        });
        ui.horizontal(|ui| {
            let l = ui.label("removal tolerance");
            ui.add(
                egui::DragValue::new(&mut self.knot_tolerance)
                    .range(0.0..=100.0)
                    .speed(1e-3)
                    .max_decimals(8),
            )
            .labelled_by(l.id);
        });
        if let Some(crate::session::RemovalOffer {
            object: id,
            dir,
            knot,
            tol: needed,
        }) = self.removal_offer
            && self.selection.object.is_some_and(|s| {
                s < self.doc.scene.objects.len() && self.doc.scene.objects.id(s) == id
            })
        {
            let label = format!("Remove knot {knot:.4} with tolerance {needed:.2e}");
            if ui
                .button(label)
                .on_hover_text("sets the removal tolerance to the change this removal makes, and removes the knot")
                .clicked()
            {
                self.knot_tolerance = needed;
                self.removal_offer = None;
                if let Some(object) = self.selection.object {
                    e.cmds.push(Command::RemoveKnot {
                        object,
                        dir,
                        knot,
                        tol: needed,
                    });
                }
            }
        }
        ui.checkbox(
            &mut self.overlays.local_hull,
            "local convex hull of t's span",
        );
        ui.checkbox(
            &mut self.overlays.bezier_points,
            "Bézier points of the segments",
        );
        ui.checkbox(
            &mut self.boehm_preview,
            "Boehm insertion at t, step by step",
        );
    }

    /// The de Boor coefficients at `t` and the Boehm ratios of inserting t.
    fn de_boor_rows(&mut self, ui: &mut egui::Ui, curve: &BSplineCurve<DVec2>) {
        let u = curve.domain().global(self.t);
        if let Ok(s) = curve.de_boor(u) {
            ui.label(format!("de Boor at u = {u:.3} (span {})", s.span()));
            for k in 1..=curve.degree() {
                let a: Vec<String> = s.alphas(k).iter().map(|x| format!("{x:.3}")).collect();
                ui.monospace(format!("  α^{k}: {}", a.join(" ")));
            }
        }
        if self.boehm_preview
            && let Ok(b) = curve.boehm(u)
        {
            let n = b.alphas.len();
            ui.horizontal(|ui| {
                let l = ui.label("Boehm step");
                ui.add(
                    egui::Slider::new(&mut self.boehm_step, 0..=n).custom_formatter(move |v, _| {
                        if v == 0.0 || v as usize >= n {
                            "all".into()
                        } else {
                            format!("{v} of {n}")
                        }
                    }),
                )
                .labelled_by(l.id)
                .on_hover_text("one new point per step: new d_i = (1 − α_i) d_{i−1} + α_i d_i");
            });
            let a: Vec<String> = b.alphas.iter().map(|x| format!("{x:.3}")).collect();
            ui.monospace(format!("Boehm ratios from d{}: {}", b.first, a.join(" ")));
        }
    }

    /// The de Boor scheme at `t` (lecture Alg. 4.1), level by level.
    fn draw_de_boor(&self, painter: &egui::Painter, rect: Rect, curve: &BSplineCurve<DVec2>) {
        if let Ok(s) = curve.de_boor(curve.domain().global(self.t)) {
            let levels: Vec<Vec<DVec2>> =
                (1..=curve.degree()).map(|j| s.level(j).to_vec()).collect();
            crate::draw::draw_levels(painter, &self.view, rect, &levels);
        }
    }

    /// The convex hull of the control points of the span at `t` (the
    /// local convex hull property, lecture §4.4).
    pub(crate) fn draw_local_hull(
        &self,
        painter: &egui::Painter,
        rect: Rect,
        pts: &[DVec2],
        knots: &casteljau::KnotVector,
    ) {
        let active = knots.active_controls(knots.domain().global(self.t));
        let hull = convex_hull(&pts[active]);
        if hull.len() >= 3 {
            painter.add(Shape::convex_polygon(
                hull.iter().map(|p| self.view.to_screen(rect, *p)).collect(),
                Color32::from_rgba_unmultiplied(255, 170, 40, 30),
                Stroke::new(1.0, Color32::from_rgba_unmultiplied(255, 170, 40, 120)),
            ));
        }
    }

    fn draw_bezier_points(&self, painter: &egui::Painter, rect: Rect, curve: &BSplineCurve<DVec2>) {
        let Ok(p) = curve.to_bezier_spline() else {
            return;
        };
        for (s, seg) in p.segments().iter().enumerate() {
            let c = SCAFFOLD[s % SCAFFOLD.len()];
            let pts: Vec<Pos2> = seg
                .points()
                .iter()
                .map(|q| self.view.to_screen(rect, *q))
                .collect();
            dashed(painter, &pts, Stroke::new(1.0, c));
            for q in &pts {
                painter.rect_filled(Rect::from_center_size(*q, Vec2::splat(5.0)), 0.0, c);
            }
        }
    }

    /// Boehm's insertion of `t` (lecture Alg. 4.2, eq. 4.13): each new
    /// point `d̄_i = (1 − α_i) d_{i−1} + α_i d_i` on its leg of the old
    /// polygon, labelled with `α_i`, and the new polygon dashed.
    fn draw_boehm(&self, painter: &egui::Painter, rect: Rect, curve: &BSplineCurve<DVec2>) {
        let Ok(b) = curve.boehm(curve.domain().global(self.t)) else {
            return;
        };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let (old, new) = (curve.points(), b.curve.points());
        let steps = b.alphas.len();
        let shown = if self.boehm_step == 0 {
            steps
        } else {
            self.boehm_step.min(steps)
        };
        for (k, a) in b.alphas.iter().enumerate().take(shown) {
            let i = b.first + k;
            // step k: the new point d̄_i cuts the leg d_{i−1} d_i at α_i
            let current = k + 1 == shown && shown < steps;
            let leg = Stroke::new(if current { 3.0 } else { 1.5 }, PEN.gamma_multiply(0.6));
            painter.line_segment([to(old[i - 1]), to(old[i])], leg);
            let p = to(new[i]);
            painter.circle_filled(p, if current { 5.5 } else { 4.0 }, PEN);
            painter.text(
                p + Vec2::new(6.0, 4.0),
                Align2::LEFT_TOP,
                format!("α{i} = {a:.3}"),
                FontId::proportional(11.0),
                PEN,
            );
        }
        if shown == steps {
            let moved: Vec<Pos2> = new.iter().map(|p| to(*p)).collect();
            dashed(painter, &moved, Stroke::new(1.2, PEN));
        }
    }
}

impl KindUi for BSplineObject<DVec2> {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        s.bspline_panel(ui, i, &self.curve, e);
    }

    fn overlays(&self, s: &Session, painter: &egui::Painter, rect: Rect, layer: Layer) {
        let c = &self.curve;
        match layer {
            Layer::Under if s.overlays.local_hull => {
                s.draw_local_hull(painter, rect, c.points(), c.knots());
            }
            Layer::Under => {}
            Layer::Over => {
                if s.overlays.bezier_points {
                    s.draw_bezier_points(painter, rect, c);
                }
                if !s.overlays.blossom && s.overlays.construction {
                    s.draw_de_boor(painter, rect, c);
                }
                if s.boehm_preview {
                    s.draw_boehm(painter, rect, c);
                }
            }
        }
    }
}

impl KindUi for BSplineObject<DVec3> {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        s.space_panel(ui, i, &self.curve, e);
    }
}
