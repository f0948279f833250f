//! The editor application: menus, the object list and inspector, the 2D
//! canvas with its constructions, and the status bar. Every edit goes
//! through [`Command`]s and the [`History`].

use casteljau::glam::DVec2;
use egui::{Align2, Color32, FontId, Key, Pos2, Rect, Sense, Shape, Stroke, Vec2};

use crate::command::{Command, History};
use crate::gallery::gallery;
use crate::scene::{Scene, SceneObject};
use crate::view::View;

/// Colours of the canvas.
const CURVE: Color32 = Color32::from_rgb(66, 135, 245);
const POLYGON: Color32 = Color32::from_gray(140);
const HANDLE: Color32 = Color32::from_rgb(240, 240, 240);
const SELECTED: Color32 = Color32::from_rgb(255, 170, 40);
const SCAFFOLD: [Color32; 4] = [
    Color32::from_rgb(230, 90, 60),
    Color32::from_rgb(90, 190, 90),
    Color32::from_rgb(180, 110, 220),
    Color32::from_rgb(60, 180, 200),
];

/// A control point being dragged: which one, and the scene before the drag
/// (so that the whole drag is one undo step).
#[derive(Clone, Debug)]
struct Drag {
    object: usize,
    index: usize,
    before: Scene,
}

/// The editor's state.
pub struct EditorApp {
    /// The document.
    pub scene: Scene,
    history: History,
    /// The selected object.
    pub selected: Option<usize>,
    view: View,
    canvas: Rect,
    drag: Option<Drag>,
    /// The construction parameter (de Casteljau, de Boor), local in `[0, 1]`.
    pub t: f64,
    /// Show the de Casteljau / de Boor construction at `t`.
    pub show_construction: bool,
    /// Show the convex hull of the control polygon.
    pub show_hull: bool,
    /// The last message for the status bar.
    pub status: String,
    path: String,
}

impl Default for EditorApp {
    fn default() -> Self {
        Self::new()
    }
}

impl EditorApp {
    /// The editor on the gallery scene.
    pub fn new() -> Self {
        EditorApp {
            scene: gallery(),
            history: History::default(),
            selected: Some(0),
            view: View::default(),
            canvas: Rect::NOTHING,
            drag: None,
            t: 0.4,
            show_construction: true,
            show_hull: false,
            status: "Drag a control point; Ctrl+Z undoes, Ctrl+Y redoes.".into(),
            path: "scene.json".into(),
        }
    }

    /// Executes a command, reporting a refusal in the status bar.
    pub fn execute(&mut self, cmd: Command) {
        match self.history.execute(&mut self.scene, &cmd) {
            Ok(()) => self.status = describe(&cmd),
            Err(e) => self.status = format!("refused: {e}"),
        }
        if let Some(s) = self.selected
            && s >= self.scene.objects.len()
        {
            self.selected = self.scene.objects.len().checked_sub(1);
        }
    }

    /// Undoes the last edit.
    pub fn undo(&mut self) {
        self.status = if self.history.undo(&mut self.scene) {
            "undone".into()
        } else {
            "nothing to undo".into()
        };
    }

    /// Redoes the last undone edit.
    pub fn redo(&mut self) {
        self.status = if self.history.redo(&mut self.scene) {
            "redone".into()
        } else {
            "nothing to redo".into()
        };
    }

    /// The screen position of control point `index` of object `object` in
    /// the last frame (for tests and tools).
    pub fn handle_screen_pos(&self, object: usize, index: usize) -> Option<Pos2> {
        handles(self.scene.objects.get(object)?)
            .get(index)
            .map(|p| self.view.to_screen(self.canvas, *p))
    }

    /// Draws the whole editor into `ui`.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        self.shortcuts(ui);
        ui.vertical(|ui| {
            self.menu_bar(ui);
            ui.separator();
            let avail = ui.available_size();
            let status_h = 36.0;
            let body = Vec2::new(avail.x, (avail.y - status_h).max(100.0));
            // A fixed-height row, so that the status bar stays in view.
            ui.allocate_ui_with_layout(body, egui::Layout::left_to_right(egui::Align::Min), |ui| {
                ui.set_height(body.y);
                let side = Vec2::new(260.0, body.y);
                ui.allocate_ui_with_layout(side, egui::Layout::top_down(egui::Align::Min), |ui| {
                    ui.set_width(side.x);
                    egui::ScrollArea::vertical().show(ui, |ui| self.side_panel(ui));
                });
                ui.separator();
                let size = Vec2::new(ui.available_width(), body.y);
                self.canvas_ui(ui, size);
            });
            ui.separator();
            ui.label(&self.status);
        });
    }

    fn shortcuts(&mut self, ui: &egui::Ui) {
        let (undo, redo) = ui.input(|i| {
            let c = i.modifiers.command;
            (
                c && !i.modifiers.shift && i.key_pressed(Key::Z),
                c && (i.key_pressed(Key::Y) || (i.modifiers.shift && i.key_pressed(Key::Z))),
            )
        });
        if undo {
            self.undo();
        }
        if redo {
            self.redo();
        }
    }

    fn menu_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.menu_button("File", |ui| {
                ui.label("Scene file:");
                ui.text_edit_singleline(&mut self.path);
                if ui.button("Save").clicked() {
                    self.status = match self.scene.save(std::path::Path::new(&self.path)) {
                        Ok(()) => format!("saved {}", self.path),
                        Err(e) => format!("not saved: {e}"),
                    };
                }
                if ui.button("Open").clicked() {
                    match Scene::load(std::path::Path::new(&self.path)) {
                        Ok(s) => {
                            let before = std::mem::replace(&mut self.scene, s);
                            self.history.record(before);
                            self.selected = (!self.scene.objects.is_empty()).then_some(0);
                            self.status = format!("opened {}", self.path);
                        }
                        Err(e) => self.status = format!("kept the current scene: {e}"),
                    }
                }
                if ui.button("New (gallery)").clicked() {
                    let before = std::mem::replace(&mut self.scene, gallery());
                    self.history.record(before);
                    self.status = "gallery scene".into();
                }
            });
            ui.menu_button("Edit", |ui| {
                if ui.button("Undo  (Ctrl+Z)").clicked() {
                    self.undo();
                }
                if ui.button("Redo  (Ctrl+Y)").clicked() {
                    self.redo();
                }
            });
            ui.menu_button("View", |ui| {
                ui.checkbox(&mut self.show_construction, "Construction at t");
                ui.checkbox(&mut self.show_hull, "Convex hull");
                if ui.button("Reset view").clicked() {
                    self.view = View::default();
                }
            });
            ui.menu_button("Help", |ui| {
                ui.label("Drag a control point to move it (one undo step per drag).");
                ui.label("Scroll to zoom; drag the background to pan.");
                ui.label("Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo.");
                ui.label("The inspector edits coordinates, weights and knots numerically.");
            });
            ui.separator();
            ui.add(egui::Slider::new(&mut self.t, 0.0..=1.0).text("t"));
        });
    }

    fn side_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Objects");
        for (i, o) in self.scene.objects.iter().enumerate() {
            if ui
                .selectable_label(self.selected == Some(i), o.name())
                .clicked()
            {
                self.selected = Some(i);
            }
        }
        ui.separator();
        let Some(i) = self.selected.filter(|i| *i < self.scene.objects.len()) else {
            ui.label("Nothing selected.");
            return;
        };
        ui.heading("Inspector");
        let mut cmds = Vec::new();
        match &self.scene.objects[i] {
            SceneObject::Bezier { curve, .. } => {
                ui.label(format!("Bézier curve of degree {}", curve.degree()));
                point_editors(ui, i, curve.points(), &mut cmds);
                ui.horizontal(|ui| {
                    if ui.button("Elevate").clicked() {
                        cmds.push(Command::ElevateDegree { object: i });
                    }
                    if ui.button("Reduce").clicked() {
                        cmds.push(Command::ReduceDegree { object: i });
                    }
                    if ui.button("Split at t").clicked() {
                        cmds.push(Command::Subdivide {
                            object: i,
                            at: self.t,
                        });
                    }
                });
            }
            SceneObject::BezierSpline { spline, .. } => {
                ui.label(format!("Bézier spline of {} segments", spline.len()));
            }
            SceneObject::BSpline { curve, .. } => {
                ui.label(format!("B-spline of degree {}", curve.degree()));
                point_editors(ui, i, curve.points(), &mut cmds);
                knot_editors(ui, i, curve.knots().knots(), &mut cmds);
                ui.horizontal(|ui| {
                    if ui.button("Insert knot at t").clicked() {
                        cmds.push(Command::InsertKnot {
                            object: i,
                            knot: curve.domain().global(self.t),
                        });
                    }
                    if ui.button("Elevate").clicked() {
                        cmds.push(Command::ElevateDegree { object: i });
                    }
                });
            }
            SceneObject::Nurbs { curve, .. } => {
                ui.label(format!("NURBS of degree {}", curve.degree()));
                point_editors(ui, i, curve.points(), &mut cmds);
                ui.label("Weights");
                for (k, w) in curve.weights().iter().enumerate() {
                    let mut v = *w;
                    let changed = ui
                        .horizontal(|ui| {
                            let l = ui.label(format!("w{k}"));
                            ui.add(egui::DragValue::new(&mut v).speed(0.01))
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
            }
            SceneObject::SpaceCurve { curve, .. } => {
                ui.label(format!("space B-spline of degree {}", curve.degree()));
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
            }
        }
        for c in cmds {
            self.execute(c);
        }
    }

    fn canvas_ui(&mut self, ui: &mut egui::Ui, size: Vec2) {
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.canvas = rect;
        painter.rect_filled(rect, 0.0, Color32::from_gray(24));
        self.draw_grid(&painter, rect);

        // Zoom with the wheel, pan by dragging the background.
        if let Some(pos) = response.hover_pos() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y + i.zoom_delta().ln() * 200.0);
            if scroll != 0.0 {
                self.view.zoom(rect, pos, (scroll as f64 / 300.0).exp());
            }
        }
        // Pick where the button went down, not where the drag was recognized.
        let origin = ui.input(|i| i.pointer.press_origin());
        if response.drag_started()
            && let Some(pos) = origin.or(response.interact_pointer_pos())
        {
            self.drag = self.pick(pos).map(|(object, index)| Drag {
                object,
                index,
                before: self.scene.clone(),
            });
            if let Some(d) = &self.drag {
                self.selected = Some(d.object);
            }
        }
        if response.dragged() {
            match &self.drag {
                Some(d) => {
                    if let Some(pos) = response.interact_pointer_pos() {
                        let to = self.view.to_scene(rect, pos);
                        let cmd = Command::MovePoint {
                            object: d.object,
                            index: d.index,
                            to,
                        };
                        match crate::command::apply(&self.scene, &cmd) {
                            Ok(s) => self.scene = s,
                            Err(e) => self.status = format!("refused: {e}"),
                        }
                    }
                }
                None => self.view.pan(response.drag_delta()),
            }
        }
        if response.drag_stopped()
            && let Some(d) = self.drag.take()
            && d.before != self.scene
        {
            self.history.record(d.before);
            self.status = format!(
                "moved control point {} of {}",
                d.index,
                self.scene.objects[d.object].name()
            );
        }

        for (i, o) in self.scene.objects.iter().enumerate() {
            self.draw_object(&painter, rect, o, self.selected == Some(i));
        }
    }

    fn pick(&self, pos: Pos2) -> Option<(usize, usize)> {
        let mut best = None;
        let mut best_d = 10.0f32;
        for (i, o) in self.scene.objects.iter().enumerate() {
            for (k, p) in handles(o).iter().enumerate() {
                let d = self.view.to_screen(self.canvas, *p).distance(pos);
                if d < best_d {
                    best_d = d;
                    best = Some((i, k));
                }
            }
        }
        best
    }

    fn draw_grid(&self, painter: &egui::Painter, rect: Rect) {
        let lo = self.view.to_scene(rect, rect.left_bottom());
        let hi = self.view.to_scene(rect, rect.right_top());
        let step = 1.0;
        let grid = Stroke::new(1.0, Color32::from_gray(40));
        let mut x = lo.x.floor();
        while x <= hi.x {
            let a = self.view.to_screen(rect, DVec2::new(x, lo.y));
            let b = self.view.to_screen(rect, DVec2::new(x, hi.y));
            painter.line_segment([a, b], grid);
            x += step;
        }
        let mut y = lo.y.floor();
        while y <= hi.y {
            let a = self.view.to_screen(rect, DVec2::new(lo.x, y));
            let b = self.view.to_screen(rect, DVec2::new(hi.x, y));
            painter.line_segment([a, b], grid);
            y += step;
        }
    }

    fn draw_object(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject, selected: bool) {
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let width = if selected { 2.5 } else { 1.8 };
        let polyline = |pts: &[DVec2], stroke: Stroke| {
            painter.add(Shape::line(pts.iter().map(|p| to(*p)).collect(), stroke));
        };
        let samples: Vec<DVec2> = match o {
            SceneObject::Bezier { curve, .. } => {
                curve.flatten(0.5 / self.view.scale).unwrap_or_default()
            }
            SceneObject::BezierSpline { spline, .. } => spline
                .segments()
                .iter()
                .flat_map(|s| s.flatten(0.5 / self.view.scale).unwrap_or_default())
                .collect(),
            SceneObject::BSpline { curve, .. } => sample(|u| curve.eval(u), curve.domain(), 400),
            SceneObject::Nurbs { curve, .. } => sample(|u| curve.eval(u), curve.domain(), 400),
            SceneObject::SpaceCurve { .. } => Vec::new(),
        };
        let hs = handles(o);
        if hs.is_empty() {
            return;
        }
        if self.show_hull {
            let hull = casteljau::curve::bezier::convex_hull(&hs);
            if hull.len() >= 3 {
                let pts: Vec<Pos2> = hull.iter().map(|p| to(*p)).collect();
                painter.add(Shape::convex_polygon(
                    pts,
                    Color32::from_rgba_unmultiplied(66, 135, 245, 24),
                    Stroke::NONE,
                ));
            }
        }
        polyline(&hs, Stroke::new(1.0, POLYGON));
        polyline(&samples, Stroke::new(width, CURVE));
        if selected && self.show_construction {
            self.draw_construction(painter, rect, o);
        }
        for p in &hs {
            painter.circle_filled(to(*p), 4.0, if selected { SELECTED } else { HANDLE });
        }
        painter.text(
            to(hs[0]) + Vec2::new(6.0, -6.0),
            Align2::LEFT_BOTTOM,
            o.name(),
            FontId::proportional(12.0),
            Color32::from_gray(200),
        );
    }

    fn draw_construction(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let levels: Vec<Vec<DVec2>> = match o {
            SceneObject::Bezier { curve, .. } => {
                match curve.de_casteljau(curve.interval().global(self.t)) {
                    Ok(s) => (1..=curve.degree()).map(|j| s.level(j).to_vec()).collect(),
                    Err(_) => return,
                }
            }
            SceneObject::BSpline { curve, .. } => {
                match curve.de_boor(curve.domain().global(self.t)) {
                    Ok(s) => (1..=curve.degree()).map(|j| s.level(j).to_vec()).collect(),
                    Err(_) => return,
                }
            }
            _ => return,
        };
        for (j, level) in levels.iter().enumerate() {
            let c = SCAFFOLD[j % SCAFFOLD.len()];
            painter.add(Shape::line(
                level.iter().map(|p| to(*p)).collect(),
                Stroke::new(1.2, c),
            ));
            for p in level {
                painter.circle_filled(to(*p), 3.0, c);
            }
        }
        if let Some(last) = levels.last().and_then(|l| l.first()) {
            painter.circle_stroke(to(*last), 6.0, Stroke::new(2.0, Color32::WHITE));
        }
    }
}

impl eframe::App for EditorApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        EditorApp::ui(self, ui);
    }
}

/// The planar control points of an object, as the canvas shows them (for a
/// Bézier spline the joins once), in the numbering of [`Command::MovePoint`].
pub fn handles(o: &SceneObject) -> Vec<DVec2> {
    match o {
        SceneObject::Bezier { curve, .. } => curve.points().to_vec(),
        SceneObject::BSpline { curve, .. } => curve.points().to_vec(),
        SceneObject::Nurbs { curve, .. } => curve.points().to_vec(),
        SceneObject::BezierSpline { spline, .. } => {
            let mut v = Vec::new();
            for (s, seg) in spline.segments().iter().enumerate() {
                v.extend_from_slice(&seg.points()[usize::from(s > 0)..]);
            }
            v
        }
        SceneObject::SpaceCurve { .. } => Vec::new(),
    }
}

fn sample(f: impl Fn(f64) -> DVec2, d: casteljau::Interval, n: usize) -> Vec<DVec2> {
    (0..=n)
        .map(|k| f(d.global(k as f64 / n as f64)))
        .filter(|p| p.is_finite())
        .collect()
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

fn point_editors(ui: &mut egui::Ui, object: usize, points: &[DVec2], cmds: &mut Vec<Command>) {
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

fn describe(cmd: &Command) -> String {
    match cmd {
        Command::AddObject(o) => format!("added {}", o.name()),
        Command::RemoveObject { object } => format!("removed object {object}"),
        Command::Rename { name, .. } => format!("renamed to {name}"),
        Command::MovePoint { index, .. } | Command::MovePoint3 { index, .. } => {
            format!("moved point {index}")
        }
        Command::InsertPoint { index, .. } => format!("inserted point {index}"),
        Command::DeletePoint { index, .. } => format!("deleted point {index}"),
        Command::SetWeight { index, weight, .. } => format!("weight {index} = {weight}"),
        Command::InsertKnot { knot, .. } => format!("inserted knot {knot:.4}"),
        Command::RemoveKnot { knot, .. } => format!("removed knot {knot:.4}"),
        Command::MoveKnot { index, to, .. } => format!("knot {index} = {to:.4}"),
        Command::ElevateDegree { .. } => "degree elevated".into(),
        Command::ReduceDegree { .. } => "degree reduced".into(),
        Command::Subdivide { at, .. } => format!("split at {at:.4}"),
    }
}
