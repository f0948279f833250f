//! The 3D view of space curves: an orbit camera, picking and dragging a
//! control point in the view plane, the Frenet frame and osculating circle
//! at the parameter slider, and a shaded tube. Drawn by its own wgpu
//! pipeline ([`gpu`]) when the editor runs on wgpu; otherwise projected
//! onto egui's painter without depth, so the view works on any backend.

pub mod geometry;
pub mod gpu;

use std::sync::Arc;

use casteljau::curve::frame::space_frame;
use casteljau::glam::DVec3;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};

use crate::camera::OrbitCamera;
use crate::document::scene::Scene;
use crate::document::{Command, Document};

const BACKGROUND: Color32 = Color32::from_rgb(20, 22, 26);

#[derive(Clone, Debug)]
struct Drag3 {
    object: usize,
    index: usize,
}

/// The state of the 3D view.
pub struct Viewport3d {
    /// The camera.
    pub camera: OrbitCamera,
    /// Show the Frenet frame and osculating circle at the slider's parameter.
    pub frenet: bool,
    /// Draw space curves as shaded tubes.
    pub tube: bool,
    /// Show the planar curves in the plane z = 0.
    pub planar: bool,
    /// Whether the wgpu pipeline is installed.
    pub gpu: bool,
    drag: Option<Drag3>,
    rect: Rect,
}

impl Default for Viewport3d {
    fn default() -> Self {
        Viewport3d {
            camera: OrbitCamera::default(),
            frenet: true,
            tube: false,
            planar: true,
            gpu: false,
            drag: None,
            rect: Rect::NOTHING,
        }
    }
}

/// What the view reports to the application after a frame.
#[derive(Debug, Default)]
pub struct Outcome {
    /// An object was picked.
    pub select: Option<usize>,
    /// A message for the status bar.
    pub status: Option<String>,
}

impl Viewport3d {
    /// The 3D view's rectangle on the screen in the last frame.
    pub fn screen_rect(&self) -> Rect {
        self.rect
    }

    /// The screen positions of every control point of space object
    /// `object` in the last frame (`None` behind the camera or outside the
    /// view).
    pub fn handle_screen_positions(&self, scene: &Scene, object: usize) -> Vec<Option<Pos2>> {
        let to = self.camera.projector(self.rect);
        scene
            .objects
            .get(object)
            .map_or(&[][..], |o| o.points3())
            .iter()
            .map(|p| to(*p).filter(|s| self.rect.contains(*s)))
            .collect()
    }

    /// Turns the camera to show every object in space (what a double-click
    /// does).
    pub fn frame_scene(&mut self, scene: &Scene) {
        if let Some((lo, hi)) = geometry::space_bounds(scene) {
            let r = self.rect;
            let aspect = if r.height() > 1.0 {
                r.width() / r.height()
            } else {
                1.0
            };
            self.camera.frame_box(lo, hi, f64::from(aspect));
        }
    }

    fn pick(&self, scene: &Scene, pos: Pos2) -> Option<(usize, usize)> {
        let to = self.camera.projector(self.rect);
        let mut best = None;
        let mut best_d = 10.0f32;
        for (i, o) in scene.objects.iter().enumerate() {
            for (k, p) in o.points3().iter().enumerate() {
                if let Some(s) = to(*p) {
                    let d = s.distance(pos);
                    if d < best_d {
                        best_d = d;
                        best = Some((i, k));
                    }
                }
            }
        }
        best
    }

    /// Draws the view into `ui` (a `size` area) and handles its input:
    /// drag a control point to move it in the view plane (one undo step),
    /// drag elsewhere to orbit, Shift+drag or the middle button to pan,
    /// scroll to zoom, double-click to frame the curves.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        size: Vec2,
        doc: &mut Document,
        selected: Option<usize>,
        t: f64,
    ) -> Outcome {
        let mut out = Outcome::default();
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.rect = rect;
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y + i.zoom_delta().ln() * 200.0);
            if scroll != 0.0 {
                self.camera.zoom((f64::from(scroll) / 300.0).exp());
            }
        }
        if response.double_clicked() {
            self.frame_scene(&doc.scene);
        }
        let origin = ui.input(|i| i.pointer.press_origin());
        if response.drag_started()
            && let Some(pos) = origin.or(response.interact_pointer_pos())
        {
            self.drag = self
                .pick(&doc.scene, pos)
                .map(|(object, index)| Drag3 { object, index });
            if let Some(d) = &self.drag {
                out.select = Some(d.object);
                doc.begin_gesture();
            }
        }
        if response.dragged() {
            let pan = ui.input(|i| i.modifiers.shift)
                || response.dragged_by(egui::PointerButton::Middle)
                || response.dragged_by(egui::PointerButton::Secondary);
            match &self.drag {
                Some(d) => {
                    let from = doc.scene.objects[d.object].points3()[d.index];
                    if let Some(pos) = response.interact_pointer_pos()
                        && let Some(to) = self.camera.drag_in_view_plane(rect, from, pos)
                    {
                        let cmd = Command::MovePoint3 {
                            object: d.object,
                            index: d.index,
                            to,
                        };
                        if let Err(e) = doc.gesture_step(&cmd) {
                            out.status = Some(format!("refused: {e}"));
                        }
                    }
                }
                None if pan => self.camera.pan(response.drag_delta(), rect.height()),
                None => self.camera.orbit(response.drag_delta()),
            }
        }
        if response.drag_stopped()
            && let Some(d) = self.drag.take()
            && doc.end_gesture()
        {
            out.status = Some(format!(
                "moved control point {} of {} in 3D",
                d.index,
                doc.scene.objects[d.object].name()
            ));
        }

        let opts = geometry::Options {
            selected,
            t,
            frenet: self.frenet,
            tube: self.tube && self.gpu,
            planar: self.planar,
        };
        let geo = geometry::build(&doc.scene, &opts);
        if self.gpu {
            let ppp = ui.ctx().pixels_per_point();
            let size_px = [
                (rect.width() * ppp).round().max(1.0) as u32,
                (rect.height() * ppp).round().max(1.0) as u32,
            ];
            let bg = BACKGROUND.to_normalized_gamma_f32();
            painter.add(gpu::paint_callback(
                rect,
                gpu::ViewCallback {
                    geometry: Arc::new(geo),
                    view_proj: self
                        .camera
                        .view_projection(rect)
                        .as_mat4()
                        .to_cols_array_2d(),
                    size: size_px,
                    clear: bg.map(f64::from),
                    light: (self.camera.eye() - self.camera.target)
                        .normalize()
                        .as_vec3()
                        .to_array(),
                },
            ));
        } else {
            painter.rect_filled(rect, 0.0, BACKGROUND);
            self.paint_flat(&painter, rect, &geo);
        }
        self.overlay(&painter, rect, &doc.scene, selected, t);
        out
    }

    /// The fallback drawing: the same geometry projected without depth.
    fn paint_flat(&self, painter: &egui::Painter, rect: Rect, g: &geometry::Geometry) {
        let color = |c: [f32; 4]| {
            Color32::from_rgba_unmultiplied(
                (c[0] * 255.0) as u8,
                (c[1] * 255.0) as u8,
                (c[2] * 255.0) as u8,
                (c[3] * 255.0) as u8,
            )
        };
        let to = self.camera.projector(rect);
        let painter = painter.with_clip_rect(rect);
        for s in &g.segments {
            let a = to(DVec3::from(s.a.map(f64::from)));
            let b = to(DVec3::from(s.b.map(f64::from)));
            if let (Some(a), Some(b)) = (a, b) {
                painter.line_segment([a, b], Stroke::new(s.width, color(s.color)));
            }
        }
        for d in &g.dots {
            if let Some(c) = to(DVec3::from(d.center.map(f64::from))) {
                painter.circle_filled(c, d.size * 0.5, color(d.color));
            }
        }
    }

    fn overlay(
        &self,
        painter: &egui::Painter,
        rect: Rect,
        scene: &Scene,
        selected: Option<usize>,
        t: f64,
    ) {
        let font = FontId::proportional(12.0);
        let text = Color32::from_gray(200);
        painter.text(
            rect.left_top() + Vec2::new(8.0, 6.0),
            Align2::LEFT_TOP,
            "3D view · drag: orbit · Shift+drag: pan · scroll: zoom\n\
             drag a point: move it in the view plane · double-click: frame",
            font.clone(),
            Color32::from_gray(150),
        );
        let curve = selected
            .and_then(|i| scene.objects.get(i))
            .and_then(|o| o.curve3());
        if let Some(c) = curve {
            let line = match space_frame(c, c.domain().global(t)) {
                Ok(f) => format!(
                    "Frenet frame at t = {t:.3}: κ = {:.4}, τ = {:.4}\ne1 red, e2 green, e3 blue; osculating circle yellow",
                    f.curvature, f.torsion
                ),
                Err(e) => format!("no Frenet frame at t = {t:.3}: {e}"),
            };
            painter.text(
                rect.left_bottom() + Vec2::new(8.0, -6.0),
                Align2::LEFT_BOTTOM,
                line,
                font,
                text,
            );
        }
    }
}
