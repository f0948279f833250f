//! Bézier curves and splines: the inspector panel (points, elevation and
//! reduction, subdivision, tension, blossom mode; the join inspector of
//! splines) and the overlays: the de Casteljau construction at `t`
//! (lecture §3.1, Alg. 3.1), blossom mode (lecture §2.4, Thm. 2.6: level
//! `j` evaluated at `t_j`), the tension preview (chapter §6.11) and the
//! construction lines of the selected join (lecture §3.3.3).

use casteljau::glam::DVec2;
use casteljau::poly::blossom_bezier;
use casteljau::{BezierCurve, BezierSpline};
use egui::{Align2, Color32, FontId, Pos2, Rect, Stroke, Vec2};

use super::{KindUi, Layer};
use crate::actions::Action;
use crate::document::command::Command;
use crate::document::kinds::{BezierObject, SplineObject};
use crate::document::scene::SceneObject;
use crate::draw::dashed;
use crate::session::Session;
use crate::widgets::{Edits, action_button, point_editors};

impl Session {
    /// The inspector of a Bézier curve.
    pub(crate) fn bezier_panel(
        &mut self,
        ui: &mut egui::Ui,
        i: usize,
        curve: &BezierCurve<DVec2>,
        e: &mut Edits,
    ) {
        point_editors(ui, i, curve.points(), e);
        ui.horizontal_wrapped(|ui| {
            for a in [
                Action::ElevateDegree,
                Action::ReduceDegree,
                Action::ReduceDegreeKeepEnds,
                Action::SplitAtT,
                Action::DeletePoint,
            ] {
                action_button(ui, a, e);
            }
            if ui
                .button("Insert point")
                .on_hover_text(
                    "insert a control point before the selected one (halfway), or append one",
                )
                .clicked()
            {
                let p = curve.points();
                let (index, at) = match self.selection.point {
                    Some(k) if k > 0 && k < p.len() => (k, (p[k - 1] + p[k]) * 0.5),
                    _ => (
                        p.len(),
                        p[p.len() - 1] + (p[p.len() - 1] - p[p.len() - 2]) * 0.5,
                    ),
                };
                e.cmds.push(Command::InsertPoint {
                    object: i,
                    index,
                    at,
                });
            }
        });
        ui.checkbox(
            &mut self.overlays.blossom,
            "Blossom mode (arguments in the toolbar)",
        );
        if curve.degree() == 3 {
            ui.horizontal(|ui| {
                let l = ui.label("tension s");
                ui.add(egui::Slider::new(&mut self.tension, 0.0..=6.0))
                    .labelled_by(l.id)
                    .on_hover_text(
                        "chapter §6.11: end tangents s(P1 − P0), s(P3 − P2); 3 is the curve itself",
                    );
            });
            if self.tension != 3.0 && ui.button("Apply tension").clicked() {
                let p = curve.points();
                match BezierCurve::cubic_with_tension(p[0], p[1], p[2], p[3], self.tension) {
                    Ok(c) => e.cmds.push(Command::Replace {
                        object: i,
                        with: Box::new(SceneObject::from(BezierObject::new(String::new(), c))),
                    }),
                    Err(err) => self.status = format!("refused: {err}"),
                }
                self.tension = 3.0;
            }
        }
    }

    /// The inspector of a Bézier spline, with the join inspector.
    pub(crate) fn spline_panel(
        &mut self,
        ui: &mut egui::Ui,
        i: usize,
        spline: &BezierSpline<DVec2>,
        e: &mut Edits,
    ) {
        ui.label(format!("Bézier spline of {} segments", spline.len()));
        let pts = spline.joined_points();
        point_editors(ui, i, &pts, e);
        if spline.len() < 2 {
            return;
        }
        ui.separator();
        ui.strong("Join inspector");
        let max = spline.len() - 2;
        ui.add(egui::Slider::new(&mut self.selection.join, 0..=max).text("join"));
        self.selection.join = self.selection.join.min(max);
        let text = match spline.continuity(self.selection.join, 1e-9) {
            Ok(Some(k)) => format!("C{k}"),
            Ok(None) => "not even C0".into(),
            Err(err) => err.to_string(),
        };
        let g = match spline.geometric_continuity(self.selection.join, 1e-9) {
            Ok(Some(c)) => match (c.order, c.beta1, c.beta2) {
                (2, Some(b1), Some(b2)) => format!("G2, β1 = {b1:.3}, β2 = {b2:.3}"),
                (1, Some(b1), _) => format!("G1, β1 = {b1:.3}"),
                (k, ..) => format!("G{k}"),
            },
            Ok(None) => "none (the pieces do not meet)".into(),
            Err(err) => err.to_string(),
        };
        ui.label(format!("parametric: {text}"));
        ui.label(format!("geometric: {g}"));
        ui.horizontal(|ui| {
            let l = ui.label("β1, β2");
            ui.add(egui::DragValue::new(&mut self.beta.0).speed(0.01))
                .labelled_by(l.id);
            ui.add(egui::DragValue::new(&mut self.beta.1).speed(0.01))
                .labelled_by(l.id);
        });
        ui.horizontal_wrapped(|ui| {
            for a in [
                Action::MakeC1,
                Action::MakeC2,
                Action::MakeG1,
                Action::MakeG2,
            ] {
                action_button(ui, a, e);
            }
        });
    }

    /// The de Casteljau scheme at `t` (lecture Alg. 3.1), level by level.
    fn draw_construction(&self, painter: &egui::Painter, rect: Rect, curve: &BezierCurve<DVec2>) {
        if let Ok(s) = curve.de_casteljau(curve.domain().global(self.t)) {
            let levels: Vec<Vec<DVec2>> =
                (1..=curve.degree()).map(|j| s.level(j).to_vec()).collect();
            crate::draw::draw_levels(painter, &self.view, rect, &levels);
        }
    }

    /// Blossom mode: level `j` of the scheme is `b[t_1, …, t_j, a^{n−j−i}, b^i]`,
    /// the de Casteljau step at the `j`-th argument (lecture §2.4, Thm. 2.6).
    fn draw_blossom(&self, painter: &egui::Painter, rect: Rect, curve: &BezierCurve<DVec2>) {
        let n = curve.degree();
        let d = curve.domain();
        let args: Vec<f64> = (0..n)
            .map(|j| d.global(*self.blossom_args.get(j).unwrap_or(&self.t)))
            .collect();
        let mut levels = Vec::new();
        for j in 1..=n {
            let level: Option<Vec<DVec2>> = (0..=n - j)
                .map(|i| {
                    let mut a = args[..j].to_vec();
                    a.extend(std::iter::repeat_n(d.start(), n - j - i));
                    a.extend(std::iter::repeat_n(d.end(), i));
                    blossom_bezier(curve.points(), d, &a).ok()
                })
                .collect();
            match level {
                Some(l) => levels.push(l),
                None => return,
            }
        }
        crate::draw::draw_levels(painter, &self.view, rect, &levels);
        if let Some(p) = levels.last().and_then(|l| l.first()) {
            let label: Vec<String> = args.iter().map(|a| format!("{a:.2}")).collect();
            painter.text(
                self.view.to_screen(rect, *p) + Vec2::new(8.0, 8.0),
                Align2::LEFT_TOP,
                format!("b[{}]", label.join(", ")),
                FontId::proportional(12.0),
                Color32::WHITE,
            );
        }
    }

    /// The cubic with the inspector's tension `s` (chapter §6.11), dashed,
    /// while it differs from the curve (`s = 3` is the curve itself).
    fn draw_tension(&self, painter: &egui::Painter, rect: Rect, curve: &BezierCurve<DVec2>) {
        if curve.degree() != 3 || self.tension == 3.0 {
            return;
        }
        let p = curve.points();
        let Ok(c) = BezierCurve::cubic_with_tension(p[0], p[1], p[2], p[3], self.tension) else {
            return;
        };
        let pts: Vec<Pos2> = (0..=64)
            .map(|k| self.view.to_screen(rect, c.eval(f64::from(k) / 64.0)))
            .collect();
        dashed(
            painter,
            &pts,
            Stroke::new(1.5, Color32::from_rgb(240, 200, 120)),
        );
    }

    /// The construction lines of the selected join of a Bézier spline: the
    /// last leg before and the first after it (collinear for G1, in the
    /// ratio of the intervals for C1).
    fn draw_join(&self, painter: &egui::Painter, rect: Rect, spline: &BezierSpline<DVec2>) {
        let Some(a) = spline.segments().get(self.selection.join) else {
            return;
        };
        let Some(b) = spline.segments().get(self.selection.join + 1) else {
            return;
        };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let (pa, pb) = (a.points(), b.points());
        let (l, m, r) = (pa[pa.len() - 2], pa[pa.len() - 1], pb[1]);
        painter.line_segment(
            [to(l), to(r)],
            Stroke::new(1.0, Color32::from_rgb(230, 200, 90)),
        );
        painter.circle_stroke(
            to(m),
            7.0,
            Stroke::new(1.5, Color32::from_rgb(230, 200, 90)),
        );
    }
}

impl KindUi for BezierObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        s.bezier_panel(ui, i, &self.curve, e);
    }

    fn overlays(&self, s: &Session, painter: &egui::Painter, rect: Rect, layer: Layer) {
        if layer != Layer::Over {
            return;
        }
        if s.overlays.blossom {
            s.draw_blossom(painter, rect, &self.curve);
        } else if s.overlays.construction {
            s.draw_construction(painter, rect, &self.curve);
        }
        s.draw_tension(painter, rect, &self.curve);
    }
}

impl KindUi for SplineObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        s.spline_panel(ui, i, &self.spline, e);
    }

    fn overlays(&self, s: &Session, painter: &egui::Painter, rect: Rect, layer: Layer) {
        if layer == Layer::Over {
            s.draw_join(painter, rect, &self.spline);
        }
    }
}
