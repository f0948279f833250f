//! The editor application: its state, the layout of its panels, menus,
//! shortcuts, the command palette and the status bar. Every edit goes
//! through [`crate::document::Command`]s and the [`crate::document::History`]; the panels live in their own
//! modules ([`crate::canvas`], [`crate::inspector`], [`crate::knots_ui`],
//! [`crate::viewport3d`], [`crate::plots`]).

use egui::{Rect, Vec2};

use crate::actions::{Action, Group};
pub use crate::session::{Overlays, Session, WebRequest};
use crate::tools::{CanvasTool, PenKind, Tool};

/// A menu of the menu bar, or an entry of an open menu.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MenuItem {
    /// The menu's button.
    Menu(Group),
    /// An action's entry.
    Action(Action),
    /// Entry `k` of the recent files (newest first).
    Recent(usize),
}

/// The editor application: a [`Session`] and the window around it (menus,
/// command palette, help, status bar).
pub struct EditorApp {
    /// The editor's state.
    pub session: Session,
    /// The active canvas tool.
    tool: Box<dyn CanvasTool>,
    palette: Option<String>,
    menu_rects: Vec<(MenuItem, Rect)>,
    show_help: bool,
    /// Timing of the last frames (for the status bar).
    frame_ms: f32,
    themed: bool,
}

impl Default for EditorApp {
    fn default() -> Self {
        Self::new()
    }
}

impl std::ops::Deref for EditorApp {
    type Target = Session;
    fn deref(&self) -> &Session {
        &self.session
    }
}

impl std::ops::DerefMut for EditorApp {
    fn deref_mut(&mut self) -> &mut Session {
        &mut self.session
    }
}

impl EditorApp {
    /// The editor on the gallery scene.
    pub fn new() -> Self {
        EditorApp {
            session: Session::new(),
            tool: Tool::Select.start(),
            palette: None,
            menu_rects: Vec::new(),
            show_help: false,
            frame_ms: 0.0,
            themed: false,
        }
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

    /// Draws the whole editor into `ui`.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let start = web_time_now();
        if !self.themed {
            // the canvases are dark: so is the rest, whatever the system prefers
            ui.ctx().set_theme(egui::ThemePreference::Dark);
            self.themed = true;
        }
        self.shortcuts(ui);
        #[cfg(not(target_arch = "wasm32"))]
        self.dropped_files(ui);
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
                        .show(ui, |ui| {
                            if let Some(t) = self.session.side_panel(ui, &mut *self.tool) {
                                self.tool = t.start();
                            }
                        });
                });
                ui.separator();
                let rest = ui.available_width();
                let width_3d = (rest * 0.36).max(200.0);
                let centre = Vec2::new(rest - width_3d - 8.0, body.y);
                // a selected surface takes the centre for the 3D view and
                // shows its parameter domain on the right
                let surface = self.session.selected_in_space();
                let mut hover_3d = None;
                ui.allocate_ui_with_layout(
                    centre,
                    egui::Layout::top_down(egui::Align::Min),
                    |ui| {
                        // the strip is always there, so that the canvas keeps
                        // its size whatever is selected
                        let strip = 190.0;
                        let canvas = Vec2::new(centre.x, body.y - strip);
                        if surface.is_some() {
                            hover_3d = self.view3d_ui(ui, canvas);
                        } else if let Some(t) = self.session.canvas_ui(ui, canvas, &mut *self.tool)
                        {
                            self.tool = t.start();
                        }
                        self.strip_ui(ui, Vec2::new(centre.x, strip - 8.0));
                    },
                );
                ui.separator();
                let size = Vec2::new(ui.available_width(), body.y);
                match surface {
                    Some(i) => {
                        ui.allocate_ui_with_layout(
                            size,
                            egui::Layout::top_down(egui::Align::Min),
                            |ui| {
                                if self.session.selected_surface().is_some() {
                                    self.session.domain_ui(ui, size, i);
                                } else {
                                    self.session.plane_ui(ui, size, i);
                                }
                            },
                        );
                    }
                    None => {
                        hover_3d = self.view3d_ui(ui, size);
                        self.session.hover_uv_domain = None;
                    }
                }
                self.session.hover_uv = self.session.hover_uv_domain.or(hover_3d);
            });
            ui.separator();
            // one line whatever the message: the tool on the right, the
            // status truncated (whole on hover), so nothing above moves
            ui.horizontal(|ui| {
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    ui.label(format!("tool: {}", self.tool.id().name()));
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
        self.session.loft_ui(ui.ctx());
        self.session.render_ui(ui.ctx());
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
                        self.file_heading(ui);
                    }
                    for a in Action::ALL.iter().filter(|a| a.group() == group) {
                        let mut label = a.label().to_owned();
                        if let Some(s) = a.shortcut() {
                            label = format!("{label}    {}", ui.ctx().format_shortcut(&s));
                        }
                        // what does not apply to the selection is greyed out,
                        // with the reason
                        let available = self.session.availability(*a);
                        let enabled = available.is_ok();
                        let response = match self.action_state(*a) {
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
                    if group == Group::File {
                        self.recent_menu(ui);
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
            let s = &mut self.session;
            if let Some(o) = s.selection.object.and_then(|i| s.doc.scene.objects.get(i)) {
                s.blossom_args.resize(o.degree(), s.t);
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

    /// The editor on the desktop: the gallery scene, the operating system's
    /// file dialogs and the user's recent files.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn desktop() -> Self {
        let mut app = EditorApp::new();
        app.session.files = crate::session::Files::native();
        app
    }

    /// The top of the File menu: the document's file, in full.
    fn file_heading(&self, ui: &mut egui::Ui) {
        let file = if self.doc.path.is_empty() {
            "a new scene, not saved yet".to_owned()
        } else if cfg!(target_arch = "wasm32") {
            self.doc.file_name()
        } else {
            self.doc.path.clone()
        };
        ui.weak(file);
        ui.separator();
    }

    /// The File menu's list of recent scene files (full paths); choosing
    /// one opens it.
    fn recent_menu(&mut self, ui: &mut egui::Ui) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let recent = self.session.files.recent.paths().to_vec();
            ui.separator();
            let menu = ui.add_enabled_ui(!recent.is_empty(), |ui| {
                ui.menu_button("Open recent", |ui| {
                    for (k, p) in recent.iter().enumerate() {
                        let r = ui.button(p.display().to_string());
                        self.menu_rects.push((MenuItem::Recent(k), r.rect));
                        if r.clicked() {
                            crate::io::open_path(&mut self.session, p);
                            ui.close();
                        }
                    }
                })
            });
            menu.response
                .on_disabled_hover_text("no scene opened or saved yet");
        }
        #[cfg(target_arch = "wasm32")]
        let _ = ui;
    }

    /// The 3D view in a `size` area, with what it reports applied; returns
    /// the parameters of the selected surface under the pointer.
    fn view3d_ui(&mut self, ui: &mut egui::Ui, size: Vec2) -> Option<casteljau::glam::DVec2> {
        let frame = self.session.frame3d();
        let s = &mut self.session;
        let out = s.viewport.ui(ui, size, &mut s.doc, &frame);
        if let Some(o) = out.select {
            if s.selection.object != Some(o) {
                s.selection.knot = None;
                s.mesh_edge = None;
                s.scroll_to_selection = true;
            }
            s.selection.object = Some(o);
            s.selection.point = out.select_point;
            if out.select_point.is_some() {
                s.mesh_edge = None;
            }
        }
        if let Some(msg) = out.status {
            s.status = msg;
        }
        s.click3(out.clicked_surface, out.clicked_floor, out.clicked_at);
        out.hover_uv
    }

    /// Files dropped on the window (the web shell reads them itself): a
    /// scene (`.json`) is opened, a mesh (OBJ, glTF, GLB) imported as a
    /// new object.
    #[cfg(not(target_arch = "wasm32"))]
    fn dropped_files(&mut self, ui: &egui::Ui) {
        let dropped = ui.input(|i| i.raw.dropped_files.clone());
        for f in dropped {
            let name = f
                .path()
                .file_name()
                .map_or("dropped file".into(), |n| n.to_string_lossy().into_owned());
            match f.bytes() {
                Ok(bytes) => crate::io::open_dropped(&mut self.session, &name, &bytes),
                Err(e) => self.session.status = format!("{name} could not be read: {e}"),
            }
        }
    }

    /// Runs a named action (menus, shortcuts and the palette all come here).
    pub fn run(&mut self, a: Action) {
        match a {
            Action::Palette => self.palette = Some(String::new()),
            Action::Help => self.show_help = !self.show_help,
            a => match tool_of(a) {
                Some(tool) => self.set_tool(tool),
                None => self.session.run(a),
            },
        }
    }

    /// Whether a toggle or tool action is on (`None` for plain commands).
    pub fn action_state(&self, a: Action) -> Option<bool> {
        match tool_of(a) {
            Some(tool) => Some(self.tool.id() == tool),
            None => self.session.action_state(a),
        }
    }

    /// The active canvas tool.
    pub fn tool(&self) -> Tool {
        self.tool.id()
    }

    /// Switches the canvas tool (dropping unfinished pen points).
    pub fn set_tool(&mut self, tool: Tool) {
        self.tool = tool.start();
        self.session.status = format!("{}: {}", tool.name(), tool.hint());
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
                            let state = match self.action_state(a) {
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

/// The tool an action switches to.
fn tool_of(a: Action) -> Option<Tool> {
    use Action::*;
    Some(match a {
        ToolSelect => Tool::Select,
        ToolBezier => Tool::Pen(PenKind::Bezier),
        ToolCatmullRom => Tool::Pen(PenKind::CatmullRom),
        ToolChapter => Tool::Pen(PenKind::Chapter),
        ToolBezierThrough => Tool::Pen(PenKind::BezierThrough),
        ToolInterpolate => Tool::Pen(PenKind::Interpolate),
        ToolFit => Tool::Pen(PenKind::Fit),
        ToolConic => Tool::Pen(PenKind::Conic),
        ToolCircle => Tool::Pen(PenKind::Circle),
        ToolArc => Tool::Pen(PenKind::Arc),
        _ => return None,
    })
}
