//! The side panel: the object list and the inspector of the selected
//! object, with numeric entry for every coordinate, weight and knot, and
//! the per-curve commands (degree, subdivision, knots, joins, tools).

use casteljau::curve::bspline::Parametrization;
use casteljau::glam::DVec2;

use crate::actions::Action;
use crate::app::EditorApp;
use crate::command::Command;
use crate::scene::SceneObject;
use crate::tools::{PenKind, Tool};

impl EditorApp {
    pub(crate) fn side_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Objects");
        let mut pick = None;
        for (i, o) in self.scene.objects.iter().enumerate() {
            if ui
                .selectable_label(self.selected == Some(i), o.name())
                .clicked()
            {
                pick = Some(i);
            }
        }
        if let Some(i) = pick {
            self.selected = Some(i);
            self.selected_point = None;
            self.selected_knot = None;
        }
        if let Tool::Pen(kind) = self.tool {
            ui.separator();
            self.pen_panel(ui, kind);
        }
        ui.separator();
        let Some(i) = self.selected.filter(|i| *i < self.scene.objects.len()) else {
            ui.label("Nothing selected.");
            return;
        };
        ui.heading("Inspector");
        let mut cmds = Vec::new();
        let mut actions = Vec::new();
        let button = |ui: &mut egui::Ui, a: Action, acts: &mut Vec<Action>| {
            if ui.button(a.label()).on_hover_text(a.help()).clicked() {
                acts.push(a);
            }
        };
        let scene = self.scene.clone();
        let object = &scene.objects[i];
        self.analysis_rows(ui, object);
        match object {
            SceneObject::Bezier { curve, .. } => {
                ui.label(format!("Bézier curve of degree {}", curve.degree()));
                point_editors(ui, i, curve.points(), &mut cmds);
                ui.horizontal_wrapped(|ui| {
                    if ui
                        .button("Elevate")
                        .on_hover_text(Action::ElevateDegree.help())
                        .clicked()
                    {
                        actions.push(Action::ElevateDegree);
                    }
                    if ui
                        .button("Reduce")
                        .on_hover_text(Action::ReduceDegree.help())
                        .clicked()
                    {
                        actions.push(Action::ReduceDegree);
                    }
                    if ui
                        .button("Split at t")
                        .on_hover_text(Action::SplitAtT.help())
                        .clicked()
                    {
                        actions.push(Action::SplitAtT);
                    }
                    if ui
                        .button("Delete point")
                        .on_hover_text(Action::DeletePoint.help())
                        .clicked()
                    {
                        actions.push(Action::DeletePoint);
                    }
                    if ui
                        .button("Add point")
                        .on_hover_text("append a control point after the last")
                        .clicked()
                    {
                        let p = curve.points();
                        let at = p[p.len() - 1] + (p[p.len() - 1] - p[p.len() - 2]) * 0.5;
                        cmds.push(Command::InsertPoint {
                            object: i,
                            index: p.len(),
                            at,
                        });
                    }
                });
                ui.checkbox(
                    &mut self.overlays.blossom,
                    "Blossom mode (arguments in the toolbar)",
                );
            }
            SceneObject::BezierSpline { spline, .. } => {
                ui.label(format!("Bézier spline of {} segments", spline.len()));
                let pts = crate::canvas::handles(object);
                point_editors(ui, i, &pts, &mut cmds);
                if spline.len() >= 2 {
                    ui.separator();
                    ui.strong("Join inspector");
                    let max = spline.len() - 2;
                    ui.add(egui::Slider::new(&mut self.selected_join, 0..=max).text("join"));
                    self.selected_join = self.selected_join.min(max);
                    let text = match spline.continuity(self.selected_join, 1e-9) {
                        Ok(Some(k)) => format!("C{k}"),
                        Ok(None) => "not even C0".into(),
                        Err(e) => e.to_string(),
                    };
                    let g = match spline.geometric_continuity(self.selected_join, 1e-9) {
                        Ok(Some(c)) => format!("{c:?}"),
                        Ok(None) => "no geometric continuity".into(),
                        Err(e) => e.to_string(),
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
                            button(ui, a, &mut actions);
                        }
                    });
                }
            }
            SceneObject::BSpline { curve, .. } => {
                ui.label(format!(
                    "B-spline of degree {}, {} control points",
                    curve.degree(),
                    curve.points().len()
                ));
                self.degree_row(ui, &mut actions);
                point_editors(ui, i, curve.points(), &mut cmds);
                knot_editors(ui, i, curve.knots().knots(), &mut cmds);
                self.knot_buttons(ui, &mut actions);
                self.de_boor_rows(ui, object);
            }
            SceneObject::Nurbs { curve, .. } => {
                ui.label(format!("NURBS of degree {}", curve.degree()));
                if let Ok(r) = casteljau::RationalBezierCurve::new(
                    curve.points().to_vec(),
                    curve.weights().to_vec(),
                ) && curve.degree() == 2
                    && curve.points().len() == 3
                    && let Ok(kind) = r.conic_type()
                {
                    ui.label(format!("a conic: {kind:?}"));
                }
                self.degree_row(ui, &mut actions);
                point_editors(ui, i, curve.points(), &mut cmds);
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
                            cmds.push(Command::SetWeight {
                                object: i,
                                index: k,
                                weight: v,
                            });
                        }
                    }
                });
                knot_editors(ui, i, curve.knots().knots(), &mut cmds);
                self.knot_buttons(ui, &mut actions);
            }
            SceneObject::SpaceCurve { curve, .. } => {
                ui.label(format!("space B-spline of degree {}", curve.degree()));
                self.degree_row(ui, &mut actions);
                long_list(ui, "Control points", curve.points().len(), |ui| {
                    for (k, p) in curve.points().iter().enumerate() {
                        let mut q = p.to_array();
                        if coordinate_row(ui, &format!("d{k}"), &mut q) {
                            cmds.push(Command::MovePoint3 {
                                object: i,
                                index: k,
                                to: q.into(),
                            });
                        }
                    }
                });
                knot_editors(ui, i, curve.knots().knots(), &mut cmds);
                self.knot_buttons(ui, &mut actions);
                ui.checkbox(&mut self.viewport.frenet, "Frenet frame in 3D");
                ui.checkbox(&mut self.viewport.tube, "tube");
                ui.checkbox(&mut self.viewport.planar, "planar curves at z = 0");
            }
        }
        ui.separator();
        if ui.button("Delete object").clicked() {
            actions.push(Action::DeleteObject);
        }
        for c in cmds {
            self.execute(c);
        }
        for a in actions {
            self.run(a);
        }
    }

    fn degree_row(&self, ui: &mut egui::Ui, actions: &mut Vec<Action>) {
        ui.horizontal(|ui| {
            ui.label("degree");
            if ui
                .button("−")
                .on_hover_text(Action::DegreeDown.help())
                .clicked()
            {
                actions.push(Action::DegreeDown);
            }
            if ui
                .button("+")
                .on_hover_text(Action::DegreeUp.help())
                .clicked()
            {
                actions.push(Action::DegreeUp);
            }
            if ui
                .button("Elevate")
                .on_hover_text(Action::ElevateDegree.help())
                .clicked()
            {
                actions.push(Action::ElevateDegree);
            }
        });
    }

    fn knot_buttons(&mut self, ui: &mut egui::Ui, actions: &mut Vec<Action>) {
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Insert knot at t")
                .on_hover_text(Action::InsertKnotAtT.help())
                .clicked()
            {
                actions.push(Action::InsertKnotAtT);
            }
            if ui
                .button("Remove knot")
                .on_hover_text(Action::RemoveKnot.help())
                .clicked()
            {
                actions.push(Action::RemoveKnot);
            }
            if ui
                .button("Corner cut")
                .on_hover_text(Action::RefineMidpoints.help())
                .clicked()
            {
                actions.push(Action::RefineMidpoints);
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
    fn de_boor_rows(&self, ui: &mut egui::Ui, o: &SceneObject) {
        let SceneObject::BSpline { curve, .. } = o else {
            return;
        };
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
            let a: Vec<String> = b.alphas.iter().map(|x| format!("{x:.3}")).collect();
            ui.monospace(format!("Boehm ratios from d{}: {}", b.first, a.join(" ")));
        }
    }

    fn analysis_rows(&mut self, ui: &mut egui::Ui, o: &SceneObject) {
        let u = crate::canvas::global_t(o, self.t);
        // the arc length is integrated once per shape, not once per frame,
        // and not during a drag
        if self.gesture.is_none() && self.length_cache.as_ref().is_none_or(|(c, _)| c != o) {
            let len = crate::canvas::length_of(o).and_then(Result::ok);
            self.length_cache = Some((o.clone(), len));
        }
        match &self.length_cache {
            Some((c, Some(len))) if c == o => {
                ui.label(format!("arc length {len:.6}"));
            }
            Some((c, None)) if c == o => {
                ui.label("arc length: not defined");
            }
            _ => {
                ui.label("arc length: after the drag");
            }
        }
        match crate::canvas::frame_of(o, u) {
            Some(Ok(f)) => {
                ui.label(format!("at t: κ = {:.5}", f.curvature));
            }
            Some(Err(e)) => {
                ui.label(format!("at t: {e}"));
            }
            None => {}
        }
    }

    fn pen_panel(&mut self, ui: &mut egui::Ui, kind: PenKind) {
        ui.heading(self.tool.name());
        ui.label(self.tool.hint());
        ui.label(format!("{} point(s) placed", self.pen.len()));
        let o = &mut self.pen_options;
        if matches!(
            kind,
            PenKind::CatmullRom | PenKind::Interpolate | PenKind::Fit
        ) {
            egui::ComboBox::from_label("parameters")
                .selected_text(format!("{:?}", o.parametrization))
                .show_ui(ui, |ui| {
                    for p in [
                        Parametrization::Uniform,
                        Parametrization::Chordal,
                        Parametrization::Centripetal,
                    ] {
                        ui.selectable_value(&mut o.parametrization, p, format!("{p:?}"));
                    }
                });
        }
        if kind == PenKind::Fit {
            ui.add(egui::Slider::new(&mut o.fit_controls, 4..=30).text("control points"));
        }
        if kind == PenKind::Conic {
            ui.add(
                egui::Slider::new(&mut o.conic_weight, 0.05..=5.0)
                    .logarithmic(true)
                    .text("w1"),
            );
            let t = if o.conic_weight < 1.0 {
                "ellipse"
            } else if o.conic_weight > 1.0 {
                "hyperbola"
            } else {
                "parabola"
            };
            ui.label(format!("type: {t}"));
        }
        ui.horizontal(|ui| {
            if ui.button("Finish (Enter)").clicked() {
                self.finish_pen(kind);
            }
            if ui.button("Cancel (Esc)").clicked() {
                self.set_tool(Tool::Select);
            }
        });
    }
}

/// One labelled row of coordinate drag values; true when any changed.
fn coordinate_row(ui: &mut egui::Ui, label: &str, coords: &mut [f64]) -> bool {
    ui.horizontal(|ui| {
        let l = ui.label(label);
        let mut changed = false;
        for c in coords {
            changed |= ui
                .add(egui::DragValue::new(c).speed(0.05))
                .labelled_by(l.id)
                .changed();
        }
        changed
    })
    .inner
}

/// Shows `add` directly for short lists, folded under `title` for long
/// ones (a thousand rows are not laid out unless asked for).
fn long_list(ui: &mut egui::Ui, title: &str, n: usize, add: impl FnOnce(&mut egui::Ui)) {
    if n <= 24 {
        add(ui);
    } else {
        egui::CollapsingHeader::new(format!("{title} ({n})"))
            .default_open(false)
            .show(ui, add);
    }
}

fn point_editors(ui: &mut egui::Ui, object: usize, points: &[DVec2], cmds: &mut Vec<Command>) {
    long_list(ui, "Control points", points.len(), |ui| {
        point_rows(ui, object, points, cmds)
    });
}

fn point_rows(ui: &mut egui::Ui, object: usize, points: &[DVec2], cmds: &mut Vec<Command>) {
    for (k, p) in points.iter().enumerate() {
        let mut q = p.to_array();
        if coordinate_row(ui, &format!("P{k}"), &mut q) {
            cmds.push(Command::MovePoint {
                object,
                index: k,
                to: q.into(),
            });
        }
    }
}

fn knot_editors(ui: &mut egui::Ui, object: usize, knots: &[f64], cmds: &mut Vec<Command>) {
    long_list(ui, "Knots", knots.len(), |ui| {
        knot_rows(ui, object, knots, cmds)
    });
}

fn knot_rows(ui: &mut egui::Ui, object: usize, knots: &[f64], cmds: &mut Vec<Command>) {
    let l = ui.label("Knots");
    ui.horizontal_wrapped(|ui| {
        for (k, t) in knots.iter().enumerate() {
            let mut v = *t;
            if ui
                .add(egui::DragValue::new(&mut v).speed(0.01))
                .labelled_by(l.id)
                .changed()
            {
                cmds.push(Command::MoveKnot {
                    object,
                    index: k,
                    to: v,
                });
            }
        }
    });
}
