//! The editor application: its state, the layout of its panels, menus,
//! shortcuts, the command palette and the status bar. Every edit goes
//! through [`Command`]s and the [`History`]; the panels live in their own
//! modules ([`crate::canvas`], [`crate::inspector`], [`crate::knots_ui`],
//! [`crate::viewport3d`], [`crate::plots`]).

use egui::{Pos2, Rect, Vec2};

use crate::actions::{Action, Group};
use crate::document::gallery::gallery;
use crate::document::scene::Scene;
use crate::document::{Command, History};
use crate::tools::Tool;
use crate::view::View;
use crate::viewport3d::Viewport3d;

/// A file operation only the browser can do, left for the web shell.
#[derive(Clone, Debug, PartialEq)]
pub enum WebRequest {
    /// Offer `text` as a download named `name`.
    Download {
        /// The file name.
        name: String,
        /// The contents.
        text: String,
    },
    /// Ask the user for a scene file to open.
    Upload,
}

/// A menu of the menu bar, or an entry of an open menu.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MenuItem {
    /// The menu's button.
    Menu(Group),
    /// An action's entry.
    Action(Action),
}

/// What a drag on the 2D canvas moves.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Grab {
    /// Control point `index` of object `object`.
    Point { object: usize, index: usize },
    /// Its weight (a NURBS point dragged with Alt held).
    Weight { object: usize, index: usize },
    /// Knot `index` of object `object` on the knot ruler.
    Knot { object: usize, index: usize },
}

/// An interactive edit in progress: what is grabbed (the edits coalesce
/// into one undo step in [`crate::document::History`]).
#[derive(Clone, Debug)]
pub(crate) struct Gesture {
    pub(crate) grab: Grab,
    /// The last refusal during the gesture (the edit stopped there).
    pub(crate) refused: Option<String>,
}

/// The shape of an object before a change of its control points: its
/// control polygon, and, when the change moved the curve, the curve.
#[derive(Clone, Debug)]
pub(crate) struct Ghost {
    pub(crate) object: usize,
    pub(crate) polygon: Vec<casteljau::glam::DVec2>,
    pub(crate) curve: Option<Vec<casteljau::glam::DVec2>>,
}

/// What the canvas shows besides the curves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlays {
    /// The de Casteljau / de Boor construction at `t`.
    pub construction: bool,
    /// Blossom mode: the de Casteljau levels at distinct arguments.
    pub blossom: bool,
    /// The convex hull of the control polygon.
    pub hull: bool,
    /// The local convex hull of the active B-spline span.
    pub local_hull: bool,
    /// The Bézier points of every B-spline segment.
    pub bezier_points: bool,
    /// The curvature comb.
    pub comb: bool,
    /// The length of the comb's teeth per unit of curvature.
    pub comb_scale: f64,
    /// The osculating circle and Frenet frame at `t`.
    pub osculating: bool,
    /// Snap dragged points to the grid.
    pub snap: bool,
}

impl Default for Overlays {
    fn default() -> Self {
        Overlays {
            construction: true,
            blossom: false,
            hull: false,
            local_hull: false,
            bezier_points: false,
            comb: false,
            comb_scale: 1.5,
            osculating: false,
            snap: false,
        }
    }
}

/// The editor's state.
pub struct EditorApp {
    /// The document.
    pub scene: Scene,
    pub(crate) history: History,
    /// The selected object.
    pub selected: Option<usize>,
    /// The selected control point of the selected object.
    pub selected_point: Option<usize>,
    /// The selected knot (index into the knot vector) of the selected object.
    pub selected_knot: Option<usize>,
    pub(crate) view: View,
    pub(crate) canvas: Rect,
    pub(crate) ruler: Rect,
    pub(crate) gesture: Option<Gesture>,
    /// The construction parameter (de Casteljau, de Boor), local in `[0, 1]`.
    pub t: f64,
    /// The blossom arguments, local in `[0, 1]`, one per level (blossom mode).
    pub blossom_args: Vec<f64>,
    /// What the canvas shows.
    pub overlays: Overlays,
    /// The active canvas tool.
    pub tool: Tool,
    /// The 3D view.
    pub viewport: Viewport3d,
    /// The polygon before the last degree change (shown with the new one).
    pub(crate) ghost: Option<Ghost>,
    /// The hovered basis function (knot-ruler plot) or control point.
    pub(crate) hover_basis: Option<usize>,
    /// The arc length of the inspected object, keyed by its revision.
    pub(crate) length_cache: Option<(crate::document::objects::Revision, Option<f64>)>,
    /// The scene point under the pointer on the canvas.
    pub(crate) hover_scene: Option<casteljau::glam::DVec2>,
    /// The name being typed for an object (committed on Enter or when the
    /// field loses focus).
    pub(crate) name_edit: Option<(crate::document::objects::ObjectId, String)>,
    /// The tolerance of knot removal.
    pub knot_tolerance: f64,
    /// A knot removal refused for its tolerance: the object, the knot and
    /// the tolerance that removes it (offered in the inspector).
    pub(crate) removal_offer: Option<(crate::document::objects::ObjectId, f64, f64)>,
    /// Show Boehm's insertion of a knot at `t` on the canvas.
    pub boehm_preview: bool,
    /// The step of Boehm's insertion shown (0: all of them).
    pub boehm_step: usize,
    /// The data of the last interpolation or fit (ticks and residuals).
    pub data_fit: Option<crate::tools::DataFit>,
    /// A browser file operation for the web shell to carry out.
    pub web_request: Option<WebRequest>,
    /// Sweep `t` back and forth.
    pub animate: bool,
    animate_dir: f64,
    /// The tension of a cubic (chapter §6.11): previewed, applied on demand.
    pub tension: f64,
    /// Show the frame time in the status bar.
    pub show_frame_time: bool,
    /// The last message for the status bar.
    pub status: String,
    pub(crate) path: String,
    pub(crate) palette: Option<String>,
    pub(crate) menu_rects: Vec<(MenuItem, Rect)>,
    /// The join of a Bézier spline the join inspector works on.
    pub selected_join: usize,
    /// The shape parameters β1, β2 of G1 / G2 joins.
    pub beta: (f64, f64),
    /// The points placed by the active pen tool.
    pub pen: Vec<casteljau::glam::DVec2>,
    /// Options of the pen tools.
    pub pen_options: crate::tools::PenOptions,
    pub(crate) show_help: bool,
    /// Timing of the last frames (for the status bar).
    pub(crate) frame_ms: f32,
    themed: bool,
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
            selected_point: None,
            selected_knot: None,
            view: View::default(),
            canvas: Rect::NOTHING,
            ruler: Rect::NOTHING,
            gesture: None,
            t: 0.4,
            blossom_args: vec![0.2, 0.5, 0.8],
            overlays: Overlays::default(),
            tool: Tool::Select,
            viewport: Viewport3d::default(),
            ghost: None,
            hover_basis: None,
            name_edit: None,
            knot_tolerance: 1e-6,
            removal_offer: None,
            hover_scene: None,
            length_cache: None,
            boehm_preview: false,
            boehm_step: 0,
            show_frame_time: true,
            animate: false,
            animate_dir: 1.0,
            tension: 3.0,
            data_fit: None,
            web_request: None,
            status: "Drag a control point; Ctrl+P opens the command palette, F1 the help.".into(),
            path: "scene.json".into(),
            palette: None,
            menu_rects: Vec::new(),
            selected_join: 0,
            beta: (1.0, 0.0),
            pen: Vec::new(),
            pen_options: crate::tools::PenOptions::default(),
            show_help: false,
            frame_ms: 0.0,
            themed: false,
        }
    }

    /// Installs the 3D view's wgpu pipeline into egui's renderer.
    pub fn init_gpu(&mut self, render_state: &eframe::egui_wgpu::RenderState) {
        crate::viewport3d::gpu::Gpu::install(render_state);
        self.viewport.gpu = true;
    }

    /// Executes a command, reporting a refusal in the status bar.
    pub fn execute(&mut self, cmd: Command) {
        let ghost = match &cmd {
            Command::ElevateDegree { object }
            | Command::ReduceDegree { object, .. }
            | Command::RefineMidpoints { object }
            | Command::InsertKnot { object, .. } => Some(*object),
            _ => None,
        };
        // a reduction changes the curve: the old one is kept to be drawn
        // dashed, and the bound of the change is reported
        let reduced = match &cmd {
            Command::ReduceDegree { object, keep_ends } => self
                .scene
                .objects
                .get(*object)
                .and_then(|o| o.reduction_error(*keep_ends))
                .map(|e| (e, *keep_ends)),
            _ => None,
        };
        let before = ghost.and_then(|o| {
            self.scene.objects.get(o).map(|x| Ghost {
                object: o,
                polygon: crate::canvas::handles(x),
                curve: reduced.and(x.curve2()).and_then(|c| {
                    let b = c.control_box();
                    c.flatten(1e-3 * (1.0 + (b.max - b.min).length())).ok()
                }),
            })
        });
        match self.history.execute(&mut self.scene, &cmd) {
            Ok(()) => {
                self.status = match reduced {
                    Some((error, true)) => format!(
                        "degree reduced with the end points kept: the curve moves by up to {error:.2e} (old curve dashed)"
                    ),
                    Some((error, false)) => format!(
                        "degree reduced: the curve moves by up to {error:.2e}, its end points too (old curve dashed); \"Reduce degree, keeping the ends\" keeps them"
                    ),
                    None => describe(&cmd),
                };
                if before.is_some() {
                    self.ghost = before;
                }
            }
            Err(e) => {
                self.status = format!("refused: {e}");
                // a knot that a larger tolerance removes: offer it
                if let Command::RemoveKnot { object, knot, tol } = cmd
                    && let Some(needed) =
                        crate::document::command::tolerance_to_remove(&self.scene, object, knot)
                    && needed > tol
                {
                    self.removal_offer = Some((self.scene.objects.id(object), knot, needed));
                }
            }
        }
        self.clamp_selection();
    }

    pub(crate) fn clamp_selection(&mut self) {
        if let Some(s) = self.selected
            && s >= self.scene.objects.len()
        {
            self.selected = self.scene.objects.len().checked_sub(1);
        }
        let n = self
            .selected
            .map(|s| crate::canvas::handles(&self.scene.objects[s]).len())
            .unwrap_or(0);
        if self.selected_point.is_some_and(|p| p >= n) {
            self.selected_point = None;
        }
        self.selected_knot = None;
    }

    /// Whether a drag is in progress (the scene is a preview until it ends).
    pub fn is_gesture_active(&self) -> bool {
        self.gesture.is_some() || self.history.in_gesture()
    }

    /// The CPU time of drawing the editor, ms, smoothed over the last frames.
    pub fn frame_time_ms(&self) -> f32 {
        self.frame_ms
    }

    /// Where a menu or an open menu's entry was drawn in the last frame
    /// (for scripts and tests that click through the menus).
    pub fn menu_item_rect(&self, item: MenuItem) -> Option<Rect> {
        self.menu_rects
            .iter()
            .find(|(i, _)| *i == item)
            .map(|(_, r)| *r)
    }

    /// Sets the scene file of Save and Open.
    pub fn set_path(&mut self, path: &str) {
        path.clone_into(&mut self.path);
    }

    /// Switches the canvas tool (dropping unfinished pen points).
    pub fn set_tool(&mut self, tool: Tool) {
        self.tool = tool;
        self.pen.clear();
        self.status = format!("{}: {}", tool.name(), tool.hint());
    }

    /// Starts a gesture on `grab`.
    pub(crate) fn begin(&mut self, grab: Grab) {
        self.history.begin_gesture(&self.scene);
        self.gesture = Some(Gesture {
            grab,
            refused: None,
        });
    }

    /// Shows the effect of `cmd` during a gesture (no undo step yet).
    pub(crate) fn preview(&mut self, cmd: &Command) {
        match self.history.gesture_step(&mut self.scene, cmd) {
            Ok(()) => {}
            Err(e) => {
                self.status = format!("refused: {e}");
                if let Some(g) = self.gesture.as_mut() {
                    g.refused = Some(e.to_string());
                }
            }
        }
    }

    /// Ends the gesture: one undo step if the scene changed.
    pub(crate) fn finish(&mut self, what: &str) {
        if let Some(g) = self.gesture.take() {
            let changed = self.history.end_gesture(&self.scene);
            self.status = match (changed, g.refused) {
                (true, None) => what.to_owned(),
                (true, Some(r)) => format!("{what}, as far as allowed (refused beyond: {r})"),
                (false, Some(r)) => format!("refused: {r}"),
                (false, None) => return,
            };
        }
    }

    /// Replaces the whole scene (one undo step).
    pub fn replace_scene(&mut self, scene: Scene, what: &str) {
        let before = std::mem::replace(&mut self.scene, scene);
        self.history.record(before, &self.scene);
        self.selected = (!self.scene.objects.is_empty()).then_some(0);
        self.clamp_selection();
        self.status = what.to_owned();
    }

    /// Undoes the last edit.
    pub fn undo(&mut self) {
        self.status = if self.history.undo(&mut self.scene) {
            "undone".into()
        } else {
            "nothing to undo".into()
        };
        self.ghost = None;
        self.clamp_selection();
    }

    /// Redoes the last undone edit.
    pub fn redo(&mut self) {
        self.status = if self.history.redo(&mut self.scene) {
            "redone".into()
        } else {
            "nothing to redo".into()
        };
        self.ghost = None;
        self.clamp_selection();
    }

    /// The screen position of control point `index` of object `object` in
    /// the last frame: on the 2D canvas for planar curves, in the 3D view
    /// for space curves.
    pub fn handle_screen_pos(&self, object: usize, index: usize) -> Option<Pos2> {
        self.handle_screen_positions(object)
            .get(index)
            .copied()
            .flatten()
    }

    /// The screen positions of every control point of object `object` in
    /// the last frame: on the canvas, or in the 3D view for space curves
    /// (`None` for a point behind the 3D camera).
    pub fn handle_screen_positions(&self, object: usize) -> Vec<Option<Pos2>> {
        let Some(o) = self.scene.objects.get(object) else {
            return Vec::new();
        };
        if o.curve3().is_some() {
            return self.viewport.handle_screen_positions(&self.scene, object);
        }
        crate::canvas::handles(o)
            .iter()
            .map(|p| Some(self.view.to_screen(self.canvas, *p)))
            .collect()
    }

    /// The screen position of knot value `u` on the knot ruler of the
    /// selected object in the last frame.
    pub fn ruler_screen_pos(&self, u: f64) -> Option<Pos2> {
        let k = crate::knots_ui::knot_vector(self.scene.objects.get(self.selected?)?)?;
        Some(crate::knots_ui::ruler_pos(self.ruler, k, u))
    }

    /// Draws the whole editor into `ui`.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let start = web_time_now();
        if !self.themed {
            // the canvases are dark: so is the rest, whatever the system prefers
            ui.ctx().set_theme(egui::ThemePreference::Dark);
            self.themed = true;
        }
        self.shortcuts(ui);
        if self.animate {
            let dt = ui.input(|i| f64::from(i.stable_dt).min(0.1));
            self.t += self.animate_dir * dt * 0.25;
            if !(0.0..=1.0).contains(&self.t) {
                self.t = self.t.clamp(0.0, 1.0);
                self.animate_dir = -self.animate_dir;
            }
            ui.ctx().request_repaint();
        }
        ui.vertical(|ui| {
            self.menu_bar(ui);
            ui.separator();
            let avail = ui.available_size();
            let status_h = 36.0;
            let body = Vec2::new(avail.x, (avail.y - status_h).max(100.0));
            // A fixed-height row, so that the status bar stays in view.
            ui.allocate_ui_with_layout(body, egui::Layout::left_to_right(egui::Align::Min), |ui| {
                ui.set_height(body.y);
                let side = Vec2::new(270.0, body.y);
                ui.allocate_ui_with_layout(side, egui::Layout::top_down(egui::Align::Min), |ui| {
                    ui.set_width(side.x);
                    egui::ScrollArea::vertical()
                        .scroll_bar_visibility(
                            egui::scroll_area::ScrollBarVisibility::AlwaysVisible,
                        )
                        .show(ui, |ui| self.side_panel(ui));
                });
                ui.separator();
                let rest = ui.available_width();
                let width_3d = (rest * 0.36).max(200.0);
                let centre = Vec2::new(rest - width_3d - 8.0, body.y);
                ui.allocate_ui_with_layout(
                    centre,
                    egui::Layout::top_down(egui::Align::Min),
                    |ui| {
                        // the strip is always there, so that the canvas keeps
                        // its size whatever is selected
                        let strip = 190.0;
                        let canvas = Vec2::new(centre.x, body.y - strip);
                        self.canvas_ui(ui, canvas);
                        self.strip_ui(ui, Vec2::new(centre.x, strip - 8.0));
                    },
                );
                ui.separator();
                let size = Vec2::new(ui.available_width(), body.y);
                let out = self.viewport.ui(
                    ui,
                    size,
                    &mut self.scene,
                    &mut self.history,
                    self.selected,
                    self.t,
                );
                if let Some(s) = out.select {
                    self.selected = Some(s);
                }
                if let Some(s) = out.status {
                    self.status = s;
                }
            });
            ui.separator();
            // one line whatever the message: the tool on the right, the
            // status truncated (whole on hover), so nothing above moves
            ui.horizontal(|ui| {
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    ui.label(format!("tool: {}", self.tool.name()));
                    if self.show_frame_time {
                        ui.weak(format!("frame {:.1} ms", self.frame_ms));
                    }
                    ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                        ui.add(egui::Label::new(&self.status).truncate())
                            .on_hover_text(&self.status);
                    });
                });
            });
        });
        self.palette_ui(ui);
        self.help_ui(ui);
        let ms = (web_time_now() - start) * 1e3;
        self.frame_ms = 0.9 * self.frame_ms + 0.1 * ms as f32;
    }

    fn shortcuts(&mut self, ui: &egui::Ui) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let pressed: Vec<Action> = ui.input(|i| {
            Action::ALL
                .iter()
                .copied()
                .filter(|a| {
                    a.shortcut().is_some_and(|s| {
                        i.modifiers.matches_exact(s.modifiers) && i.key_pressed(s.logical_key)
                    })
                })
                .collect()
        });
        for a in pressed {
            self.run(a);
        }
    }

    fn menu_bar(&mut self, ui: &mut egui::Ui) {
        self.menu_rects.clear();
        ui.horizontal(|ui| {
            for group in Group::ALL {
                let menu = ui.menu_button(group.name(), |ui| {
                    if group == Group::File {
                        ui.label("Scene file:");
                        ui.text_edit_singleline(&mut self.path);
                    }
                    for a in Action::ALL.iter().filter(|a| a.group() == group) {
                        let mut label = a.label().to_owned();
                        if let Some(s) = a.shortcut() {
                            label = format!("{label}    {}", ui.ctx().format_shortcut(&s));
                        }
                        // what does not apply to the selection is greyed out,
                        // with the reason
                        let available = crate::actions::availability(self, *a);
                        let enabled = available.is_ok();
                        let response = match a.state(self) {
                            Some(mut on) => {
                                ui.add_enabled(enabled, egui::Checkbox::new(&mut on, label))
                            }
                            None => ui.add_enabled(enabled, egui::Button::new(label)),
                        }
                        .on_hover_text(a.help())
                        .on_disabled_hover_text(match &available {
                            Err(why) => format!("{}: {why}", a.help()),
                            Ok(()) => a.help().to_owned(),
                        });
                        self.menu_rects.push((MenuItem::Action(*a), response.rect));
                        if response.clicked() {
                            self.run(*a);
                            ui.close();
                        }
                    }
                });
                self.menu_rects
                    .push((MenuItem::Menu(group), menu.response.rect));
            }
            ui.separator();
            ui.add(
                egui::Slider::new(&mut self.t, 0.0..=1.0)
                    .fixed_decimals(3)
                    .text("t"),
            )
            .on_hover_text("the parameter of the constructions; Shift+click a curve to pick it");
            let play = if self.animate { "Pause" } else { "Play" };
            // one width for both words, so that the toolbar does not shift
            if ui
                .add_sized(
                    [52.0, ui.spacing().interact_size.y],
                    egui::Button::new(play),
                )
                .on_hover_text("animate t (Space)")
                .clicked()
            {
                self.run(Action::Animate);
            }
            if let Some(o) = self.selected.and_then(|i| self.scene.objects.get(i)) {
                let t = self.t;
                self.blossom_args.resize(o.degree(), t);
            }
            if self.overlays.blossom {
                let l = ui.label("blossom arguments");
                for a in self.blossom_args.iter_mut() {
                    ui.add(egui::DragValue::new(a).range(0.0..=1.0).speed(0.005))
                        .labelled_by(l.id);
                }
            }
            if ui.button("Commands… (Ctrl+P)").clicked() {
                self.palette = Some(String::new());
            }
        });
    }

    /// Runs a named action (menus, shortcuts and the palette all come here).
    pub fn run(&mut self, a: Action) {
        crate::actions::run(self, a);
    }

    fn palette_ui(&mut self, ui: &egui::Ui) {
        let Some(mut filter) = self.palette.take() else {
            return;
        };
        let mut open = true;
        let mut chosen = None;
        egui::Window::new("Command palette")
            .open(&mut open)
            .collapsible(false)
            .anchor(egui::Align2::CENTER_TOP, Vec2::new(0.0, 60.0))
            .show(ui.ctx(), |ui| {
                let r =
                    ui.add(egui::TextEdit::singleline(&mut filter).hint_text("type to filter…"));
                r.request_focus();
                let matches = crate::actions::filter(&filter);
                if ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                    chosen = matches.first().copied();
                }
                egui::ScrollArea::vertical()
                    .max_height(360.0)
                    .show(ui, |ui| {
                        for a in matches {
                            let state = match a.state(self) {
                                Some(true) => "  (on)",
                                Some(false) => "  (off)",
                                None => "",
                            };
                            let key = a
                                .shortcut()
                                .map(|s| format!("    {}", ui.ctx().format_shortcut(&s)))
                                .unwrap_or_default();
                            let text = format!("{} › {}{state}{key}", a.group().name(), a.label());
                            if ui
                                .selectable_label(false, text)
                                .on_hover_text(a.help())
                                .clicked()
                            {
                                chosen = Some(a);
                            }
                        }
                    });
            });
        if ui.input(|i| i.key_pressed(egui::Key::Escape)) {
            open = false;
        }
        match chosen {
            Some(a) => self.run(a),
            None if open => self.palette = Some(filter),
            None => {}
        }
    }

    fn help_ui(&mut self, ui: &egui::Ui) {
        let mut open = self.show_help;
        egui::Window::new("Help")
            .open(&mut open)
            .default_width(520.0)
            .show(ui.ctx(), |ui| {
                egui::ScrollArea::vertical()
                    .max_height(560.0)
                    .show(ui, |ui| {
                        ui.label(crate::actions::MOUSE_HELP);
                        ui.separator();
                        for group in Group::ALL {
                            ui.strong(group.name());
                            for a in Action::ALL.iter().filter(|a| a.group() == group) {
                                let key = a
                                    .shortcut()
                                    .map(|s| ui.ctx().format_shortcut(&s))
                                    .unwrap_or_default();
                                ui.label(format!("{}  {}  — {}", a.label(), key, a.help()));
                            }
                        }
                    });
            });
        self.show_help = open;
    }
}

/// Seconds on a monotonic clock (the browser's `performance.now` on the web).
fn web_time_now() -> f64 {
    use std::sync::OnceLock;
    static START: OnceLock<web_time::Instant> = OnceLock::new();
    START
        .get_or_init(web_time::Instant::now)
        .elapsed()
        .as_secs_f64()
}

impl eframe::App for EditorApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        if !self.viewport.gpu
            && let Some(rs) = frame.wgpu_render_state()
        {
            self.init_gpu(rs);
        }
        EditorApp::ui(self, ui);
    }
}

/// A status-bar message for an applied command.
pub(crate) fn describe(cmd: &Command) -> String {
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
        Command::ElevateDegree { .. } => "degree elevated (old polygon dashed)".into(),
        Command::ReduceDegree { .. } => "degree reduced (old polygon dashed)".into(),
        Command::Subdivide { at, .. } => format!("split at {at:.4}"),
        Command::SetDegree { degree, .. } => format!("degree set to {degree}"),
        Command::MakeJoin { join, kind, .. } => format!("join {join} made {}", kind.describe()),
        Command::RefineMidpoints { .. } => "every knot span halved".into(),
        Command::Replace { object, .. } => format!("object {object} replaced"),
    }
}
