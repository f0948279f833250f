//! The 3D view of space curves and surfaces: an orbit camera, picking and
//! dragging a control point in the view plane, the Frenet frame and
//! osculating circle at the parameter slider, a shaded tube; surfaces
//! shaded, colour-mapped or striped ([`surface`]), with the probe at the
//! picked `(u, v)` and the point under the pointer. Drawn by its own wgpu
//! pipeline ([`gpu`]) when the editor runs on wgpu; otherwise projected
//! onto egui's painter without depth, so the view works on any backend.

pub mod geometry;
pub mod gpu;
pub mod render;
pub mod scaffold;
pub mod surface;

use std::collections::HashMap;
use std::sync::Arc;

use casteljau::curve::frame::space_frame;
use casteljau::glam::{DVec2, DVec3};
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};

use crate::camera::OrbitCamera;
use crate::document::objects::{ObjectId, Revision};
use crate::document::scene::Scene;
use crate::document::{Command, Document};
use surface::{SurfaceDisplay, SurfaceLook};

const BACKGROUND: Color32 = Color32::from_rgb(20, 22, 26);

#[derive(Clone, Debug)]
struct Drag3 {
    object: usize,
    index: usize,
    /// Alt held at the start: the drag changes the point's weight.
    weight: bool,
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
    /// What surfaces show.
    pub surface: SurfaceDisplay,
    /// Whether the wgpu pipeline is installed.
    pub gpu: bool,
    drag: Option<Drag3>,
    rect: Rect,
    /// The looks of the surfaces, by object, with the revision and display
    /// they were built for.
    looks: HashMap<ObjectId, (Revision, SurfaceDisplay, Arc<SurfaceLook>)>,
}

/// What the 3D view shows of the session besides the scene.
#[derive(Clone, Debug, Default)]
pub struct Frame3d {
    /// The selected object.
    pub selected: Option<usize>,
    /// The slider's parameter, local in `[0, 1]` (the Frenet frame).
    pub t: f64,
    /// The probe on the selected surface, in its parameters.
    pub probe: Option<DVec2>,
    /// The control net of the selected object before its last refinement
    /// (drawn dashed, so that the new rows and columns stand out).
    pub ghost_net: Vec<Vec<DVec3>>,
    /// Polylines to mark (the diamonds across a triangular join, the edges
    /// of a mesh vertex's k-neighbourhood).
    pub marks: Vec<Vec<DVec3>>,
    /// Points to mark (a mesh vertex and its rings).
    pub mark_dots: Vec<DVec3>,
    /// Texts at points (the weights of a subdivision stencil).
    pub labels: Vec<(DVec3, String)>,
    /// What dragging a point of a surface's net moves.
    pub net_drag: NetDrag,
    /// The de Casteljau scaffolding of the selected surface: the scheme,
    /// the steps shown and the picked `(u, v)` it is built at.
    pub scaffold: Option<(scaffold::Scheme, usize, DVec2)>,
}

/// What dragging a point of a surface's net moves.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NetDrag {
    /// The point.
    #[default]
    Point,
    /// Its row: every point with the same `u` index.
    Row,
    /// Its column: every point with the same `v` index.
    Column,
}

impl NetDrag {
    /// The points that move with point `index` of a net of `(rows,
    /// columns)` (`None`: the point alone).
    pub fn lane(self, (rows, cols): (usize, usize), index: usize) -> Option<Vec<usize>> {
        let (i, j) = (index / cols.max(1), index % cols.max(1));
        match self {
            NetDrag::Point => None,
            NetDrag::Row => Some((0..cols).map(|c| i * cols + c).collect()),
            NetDrag::Column => Some((0..rows).map(|r| r * cols + j).collect()),
        }
    }
}

impl Default for Viewport3d {
    fn default() -> Self {
        Viewport3d {
            camera: OrbitCamera::default(),
            frenet: true,
            tube: false,
            planar: true,
            surface: SurfaceDisplay::default(),
            gpu: false,
            drag: None,
            rect: Rect::NOTHING,
            looks: HashMap::new(),
        }
    }
}

/// What the view reports to the application after a frame.
#[derive(Debug, Default)]
pub struct Outcome {
    /// An object was picked.
    pub select: Option<usize>,
    /// A control point of it was picked.
    pub select_point: Option<usize>,
    /// The parameters of the selected surface under the pointer.
    pub hover_uv: Option<DVec2>,
    /// A message for the status bar.
    pub status: Option<String>,
    /// A click off the handles: the surface under it and its parameters
    /// there.
    pub clicked_surface: Option<(usize, DVec2)>,
    /// A click off the handles: where its ray meets the floor `z = 0`.
    pub clicked_floor: Option<DVec2>,
    /// A click off the handles: where it was, on the screen.
    pub clicked_at: Option<Pos2>,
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

    /// Whether the handles of object `i` can be picked: those of a surface
    /// only while it is selected and its net shown.
    fn pickable(&self, scene: &Scene, i: usize, selected: Option<usize>) -> bool {
        scene.objects.get(i).is_some_and(|o| {
            o.param_surface().is_none() || (selected == Some(i) && self.surface.net)
        })
    }

    fn pick(&self, scene: &Scene, pos: Pos2, selected: Option<usize>) -> Option<(usize, usize)> {
        let to = self.camera.projector(self.rect);
        let mut best = None;
        let mut best_d = 10.0f32;
        for (i, o) in scene.objects.iter().enumerate() {
            if !self.pickable(scene, i, selected) {
                continue;
            }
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

    /// The look of surface object `i` (built when its revision or the
    /// display changed since the last frame).
    fn look(&mut self, scene: &Scene, i: usize) -> Option<Arc<SurfaceLook>> {
        let o = scene.objects.get(i)?;
        let src = surface::SurfaceSource::of(o.kind())?;
        let (id, rev) = (scene.objects.id(i), scene.objects.revision(i));
        if let Some((r, d, look)) = self.looks.get(&id)
            && *r == rev
            && *d == self.surface
        {
            return Some(Arc::clone(look));
        }
        let trimmed = o.to_trimmed();
        let look = Arc::new(surface::build(&src, trimmed.as_ref(), &self.surface));
        self.looks
            .insert(id, (rev, self.surface, Arc::clone(&look)));
        Some(look)
    }

    /// The surface under `pos` nearest to the camera: its object and the
    /// parameters there.
    fn pick_surface(&mut self, scene: &Scene, pos: Pos2) -> Option<(usize, DVec2)> {
        let to = self.camera.projector(self.rect);
        let eye = self.camera.eye();
        let mut best: Option<(f64, usize, DVec2)> = None;
        for i in 0..scene.objects.len() {
            let Some(look) = self.look(scene, i) else {
                continue;
            };
            if let Some(uv) = surface::pick_uv(&look.mesh, &to, eye, pos) {
                let s = scene.objects.get(i).and_then(|o| o.param_surface())?;
                let d = (s.eval(uv.x, uv.y) - eye).length();
                if best.is_none_or(|(b, ..)| d < b) {
                    best = Some((d, i, uv));
                }
            }
        }
        best.map(|(_, i, uv)| (i, uv))
    }

    /// Draws the view into `ui` (a `size` area) and handles its input:
    /// drag a control point to move it in the view plane (one undo step),
    /// drag elsewhere to orbit, Shift+drag or the middle button to pan,
    /// scroll to zoom, double-click to frame the scene, click a surface to
    /// select it; hovering a surface reports its `(u, v)` there.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        size: Vec2,
        doc: &mut Document,
        frame: &Frame3d,
    ) -> Outcome {
        let selected = frame.selected;
        let mut out = Outcome::default();
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.rect = rect;
        // forget the looks of deleted objects
        if self.looks.len() > doc.scene.objects.len() {
            let live: std::collections::HashSet<ObjectId> = (0..doc.scene.objects.len())
                .map(|i| doc.scene.objects.id(i))
                .collect();
            self.looks.retain(|id, _| live.contains(id));
        }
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
            let alt = ui.input(|i| i.modifiers.alt);
            self.drag = self
                .pick(&doc.scene, pos, selected)
                .map(|(object, index)| Drag3 {
                    object,
                    index,
                    weight: alt && doc.scene.objects[object].weights().is_some(),
                });
            if let Some(d) = &self.drag {
                out.select = Some(d.object);
                out.select_point = Some(d.index);
                doc.begin_gesture();
            }
        }
        if response.dragged() {
            let pan = ui.input(|i| i.modifiers.shift)
                || response.dragged_by(egui::PointerButton::Middle)
                || response.dragged_by(egui::PointerButton::Secondary);
            match &self.drag {
                // up raises the weight, down lowers it, as on the canvas
                Some(d) if d.weight => {
                    if let Some(w) = doc.scene.objects[d.object].weights() {
                        let w = w[d.index] * f64::from(-response.drag_delta().y / 80.0).exp();
                        let cmd = Command::SetWeight {
                            object: d.object,
                            index: d.index,
                            weight: w,
                        };
                        out.status = Some(match doc.gesture_step(&cmd) {
                            Ok(()) => format!("weight {} = {w:.4}", d.index),
                            Err(e) => format!("refused: {e}"),
                        });
                    }
                }
                Some(d) => {
                    let from = doc.scene.objects[d.object].points3()[d.index];
                    if let Some(pos) = response.interact_pointer_pos()
                        && let Some(to) = self.camera.drag_in_view_plane(rect, from, pos)
                    {
                        let o = &doc.scene.objects[d.object];
                        let lane = o
                            .net_shape()
                            .and_then(|shape| frame.net_drag.lane(shape, d.index));
                        let cmd = match lane {
                            Some(indices) => Command::TranslatePoints3 {
                                object: d.object,
                                indices,
                                by: to - from,
                            },
                            None => Command::MovePoint3 {
                                object: d.object,
                                index: d.index,
                                to,
                            },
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
            out.status = Some(if d.weight {
                format!(
                    "changed weight {} of {}",
                    d.index,
                    doc.scene.objects[d.object].name()
                )
            } else {
                format!(
                    "moved control point {} of {} in 3D",
                    d.index,
                    doc.scene.objects[d.object].name()
                )
            });
        }
        // a click on a handle selects it, elsewhere on a surface selects
        // the surface
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            if let Some((object, index)) = self.pick(&doc.scene, pos, selected) {
                out.select = Some(object);
                out.select_point = Some(index);
            } else {
                let hit = self.pick_surface(&doc.scene, pos);
                if let Some((object, _)) = hit {
                    out.select = Some(object);
                }
                // a click that changes the selection only selects
                if hit.is_none_or(|(object, _)| selected == Some(object)) {
                    out.clicked_surface = hit;
                    out.clicked_at = Some(pos);
                    let (from, dir) = self.camera.ray(rect, pos);
                    let t = -from.z / dir.z;
                    if dir.z != 0.0 && t.is_finite() && t > 0.0 {
                        out.clicked_floor = Some((from + dir * t).truncate());
                    }
                }
            }
        }
        // the point under the pointer on the selected surface
        if self.drag.is_none()
            && let Some(pos) = response.hover_pos()
            && let Some(i) = selected
            && let Some(look) = self.look(&doc.scene, i)
        {
            let to = self.camera.projector(rect);
            out.hover_uv = surface::pick_uv(&look.mesh, &to, self.camera.eye(), pos);
        }

        let opts = geometry::Options {
            selected,
            t: frame.t,
            frenet: self.frenet,
            tube: self.tube && self.gpu,
            planar: self.planar,
            shaded: self.surface.shaded,
            wireframe: self.surface.wireframe,
        };
        let mut geo = geometry::build(&doc.scene, &opts);
        let mut legend = None;
        let mut caption = None;
        for i in 0..doc.scene.objects.len() {
            let Some(look) = self.look(&doc.scene, i) else {
                continue;
            };
            geo.extend(&look.geometry);
            let o = &doc.scene.objects[i];
            if selected == Some(i) {
                legend = look.legend;
                if let Some(e) = &look.error {
                    caption = Some(e.clone());
                }
                if self.surface.net {
                    // the net before the last refinement or elevation, dashed
                    let size = geometry::space_bounds(&doc.scene)
                        .map_or(10.0, |(lo, hi)| (hi - lo).length());
                    for n in &frame.ghost_net {
                        geo.dashed(n, size / 150.0, 1.2, geometry::rgba(150, 150, 150, 190));
                    }
                    geometry::add_net(&mut geo, &o.shape3(), true);
                }
                // the scaffolding replaces the local hull (it starts from it)
                if let Some(uv) = frame.probe {
                    surface::probe(&mut geo, o.kind(), uv, frame.scaffold.is_none());
                }
                if let (Some(s), Some((scheme, steps, at))) = (o.surface(), frame.scaffold) {
                    caption = Some(match scaffold::scaffold(&mut geo, s, at, scheme, steps) {
                        Ok(info) => info.caption,
                        Err(e) => format!("no scaffolding: {e}"),
                    });
                }
            }
        }
        // the marks of the selection: a join's diamonds, a vertex's rings
        let mark = geometry::rgba(255, 215, 60, 255);
        for m in &frame.marks {
            geo.polyline(m, 2.4, mark);
        }
        for p in &frame.mark_dots {
            geo.dot(*p, 10.0, mark);
        }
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
                    eye: self.camera.eye().as_vec3().to_array(),
                },
            ));
        } else {
            painter.rect_filled(rect, 0.0, BACKGROUND);
            self.paint_flat(&painter, rect, &geo);
        }
        self.overlay(&painter, rect, &doc.scene, selected, frame.t);
        if let Some(l) = legend {
            surface_legend(&painter, rect, &l);
        }
        let to = self.camera.projector(rect);
        for (p, text) in &frame.labels {
            if let Some(at) = to(*p) {
                let g = painter.layout_no_wrap(
                    text.clone(),
                    FontId::monospace(12.0),
                    Color32::from_rgb(255, 230, 120),
                );
                let r = Rect::from_min_size(at + Vec2::new(6.0, -18.0), g.size()).expand(2.0);
                painter.rect_filled(r, 3.0, Color32::from_black_alpha(190));
                painter.galley(r.min + Vec2::splat(2.0), g, Color32::WHITE);
            }
        }
        if let Some(c) = caption {
            painter.text(
                rect.left_bottom() + Vec2::new(8.0, -6.0),
                Align2::LEFT_BOTTOM,
                c,
                FontId::proportional(12.0),
                Color32::from_gray(210),
            );
        }
        out
    }

    /// The segment of `segments` nearest the screen point `pos` in the
    /// last frame, if one passes within `within` points of it.
    pub fn nearest_segment(
        &self,
        pos: Pos2,
        segments: &[[DVec3; 2]],
        within: f32,
    ) -> Option<usize> {
        let to = self.camera.projector(self.rect);
        let mut best: Option<(f32, usize)> = None;
        for (i, [a, b]) in segments.iter().enumerate() {
            let (Some(a), Some(b)) = (to(*a), to(*b)) else {
                continue;
            };
            let ab = b - a;
            let t = ((pos - a).dot(ab) / ab.length_sq().max(1e-6)).clamp(0.0, 1.0);
            let d = (a + ab * t - pos).length();
            if d <= within && best.is_none_or(|(e, _)| d < e) {
                best = Some((d, i));
            }
        }
        best.map(|(_, i)| i)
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
            "3D view · drag: orbit · Shift+drag: pan · scroll: zoom · double-click: frame\n\
             drag a point: move it in the view plane · Alt+drag: its weight",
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

/// The colour map's legend: a bar from `−limit` to `+limit` with its ends
/// and the range on the surface.
fn surface_legend(painter: &egui::Painter, rect: Rect, l: &surface::Legend) {
    let bar = Rect::from_min_size(
        Pos2::new(rect.right() - 150.0, rect.bottom() - 48.0),
        Vec2::new(130.0, 10.0),
    );
    let steps = 32;
    for k in 0..steps {
        let x0 = bar.left() + bar.width() * k as f32 / steps as f32;
        let x1 = bar.left() + bar.width() * (k + 1) as f32 / steps as f32;
        let c = surface::diverging(2.0 * (f64::from(k) + 0.5) / f64::from(steps) - 1.0);
        painter.rect_filled(
            Rect::from_min_max(Pos2::new(x0, bar.top()), Pos2::new(x1, bar.bottom())),
            0.0,
            Color32::from_rgb(
                (c[0] * 255.0) as u8,
                (c[1] * 255.0) as u8,
                (c[2] * 255.0) as u8,
            ),
        );
    }
    let font = FontId::proportional(10.0);
    let text = Color32::from_gray(210);
    let name = match l.shading {
        surface::Shading::Gaussian => "Gaussian curvature K",
        _ => "mean curvature H",
    };
    painter.text(
        bar.left_top() - Vec2::new(0.0, 3.0),
        Align2::LEFT_BOTTOM,
        name,
        font.clone(),
        text,
    );
    painter.text(
        bar.left_bottom() + Vec2::new(0.0, 2.0),
        Align2::LEFT_TOP,
        format!("{:.3}", -l.limit),
        font.clone(),
        text,
    );
    painter.text(
        bar.right_bottom() + Vec2::new(0.0, 2.0),
        Align2::RIGHT_TOP,
        format!("{:.3}", l.limit),
        font.clone(),
        text,
    );
    painter.text(
        bar.center_bottom() + Vec2::new(0.0, 14.0),
        Align2::CENTER_TOP,
        format!("on the surface: {:.3} to {:.3}", l.min, l.max),
        font,
        text,
    );
}
