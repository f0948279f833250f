//! The 2D canvas: grid, curves, control polygons and handles; picking,
//! dragging (Alt+drag changes a NURBS weight), snapping, hover highlights
//! and Shift+click to pick `t`. The overlays of each kind of curve are
//! drawn by its tool module ([`crate::tools`]) and by [`crate::analysis`].

use casteljau::Interval;
use casteljau::curve::bezier::convex_hull;
use casteljau::glam::DVec2;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, Vec2};

use crate::document::command::Command;
use crate::document::scene::SceneObject;
use crate::session::{Grab, Session};
use crate::tools::Tool;

/// Colours of the canvas.
pub(crate) const CURVE: Color32 = Color32::from_rgb(66, 135, 245);
const POLYGON: Color32 = Color32::from_gray(140);
const HANDLE: Color32 = Color32::from_rgb(240, 240, 240);
pub(crate) const SELECTED: Color32 = Color32::from_rgb(255, 170, 40);
const GHOST: Color32 = Color32::from_rgb(200, 120, 120);
/// Points placed by a pen and new points of a construction.
pub(crate) const PEN: Color32 = Color32::from_rgb(120, 230, 140);
/// The colours of successive construction levels.
pub(crate) const SCAFFOLD: [Color32; 4] = [
    Color32::from_rgb(230, 90, 60),
    Color32::from_rgb(90, 190, 90),
    Color32::from_rgb(180, 110, 220),
    Color32::from_rgb(60, 180, 200),
];
/// The grid step that snapping rounds to.
pub(crate) const SNAP: f64 = 0.25;

/// The planar control points of an object, as the canvas shows them (for a
/// Bézier spline the joins once), in the numbering of [`Command::MovePoint`].
pub fn handles(o: &SceneObject) -> Vec<DVec2> {
    o.points2().into_owned()
}

/// The parameter domain of an object.
pub fn domain(o: &SceneObject) -> Interval {
    o.domain()
}

/// The global parameter of local `t ∈ [0, 1]`.
pub fn global_t(o: &SceneObject, t: f64) -> f64 {
    domain(o).global(t)
}

/// The point at `u` of a planar object (the xy of a space curve).
pub fn eval2(o: &SceneObject, u: f64) -> DVec2 {
    match (o.curve2(), o.curve3()) {
        (Some(c), _) => c.eval(u),
        (None, Some(c)) => c.eval(u).truncate(),
        (None, None) => DVec2::NAN,
    }
}

/// A polyline `(parameter, point)` within `tol` of the curve (the core's
/// adaptive flattening), or 400 equal parameter steps where that tolerance
/// cannot be met (an extreme zoom).
pub(crate) fn polyline<C: casteljau::Curve + ?Sized>(c: &C, tol: f64) -> Vec<(f64, C::Point)> {
    let mut line = Vec::new();
    if c.flatten_with(tol, &mut |u, p| line.push((u, p))).is_err() || line.len() < 2 {
        let d = c.domain();
        line = (0..=400)
            .map(|k| d.global(k as f64 / 400.0))
            .map(|u| (u, c.eval(u)))
            .collect();
    }
    line
}

/// A polyline of a planar curve within half a pixel at the zoom `scale`
/// (pixels per unit).
pub(crate) fn samples(o: &SceneObject, scale: f64) -> Vec<DVec2> {
    let Some(c) = o.curve2() else {
        return Vec::new();
    };
    polyline(c, 0.5 / scale)
        .into_iter()
        .map(|(_, p)| p)
        .filter(|p| p.is_finite())
        .collect()
}

pub(crate) fn dashed(painter: &egui::Painter, pts: &[Pos2], stroke: Stroke) {
    for w in pts.windows(2) {
        painter.extend(Shape::dashed_line(&[w[0], w[1]], stroke, 6.0, 4.0));
    }
}

impl Session {
    pub(crate) fn canvas_ui(&mut self, ui: &mut egui::Ui, size: Vec2) {
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.canvas = rect;
        let painter = painter.with_clip_rect(rect);
        painter.rect_filled(rect, 0.0, Color32::from_gray(24));
        self.draw_grid(&painter, rect);
        if self.doc.scene.objects.is_empty() && self.pen.is_empty() {
            painter.text(
                rect.center(),
                Align2::CENTER_CENTER,
                "The scene is empty: pick a pen in Tools and click to place points,\n\
                 or File > New (gallery) for the example curves.",
                FontId::proportional(15.0),
                Color32::from_gray(150),
            );
        }

        if let Some(pos) = response.hover_pos() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y + i.zoom_delta().ln() * 200.0);
            if scroll != 0.0 {
                self.view.zoom(rect, pos, (f64::from(scroll) / 300.0).exp());
            }
        }
        match self.tool {
            Tool::Select => self.select_input(ui, &response, rect),
            Tool::Pen(kind) => self.pen_input(ui, &response, rect, kind),
        }

        let hover = response.hover_pos().and_then(|p| self.pick(p));
        self.hover_scene = response.hover_pos().map(|p| self.view.to_scene(rect, p));
        if let Some(g) = &self.ghost
            && self.selection.object == Some(g.object)
        {
            let to_screen = |k: &[DVec2]| -> Vec<Pos2> {
                k.iter().map(|p| self.view.to_screen(rect, *p)).collect()
            };
            let pts = to_screen(&g.polygon);
            dashed(&painter, &pts, Stroke::new(1.2, GHOST));
            for p in &pts {
                painter.circle_stroke(*p, 3.0, Stroke::new(1.0, GHOST));
            }
            if let Some(c) = &g.curve {
                dashed(&painter, &to_screen(c), Stroke::new(1.6, GHOST));
            }
        }
        for (i, o) in self.doc.scene.objects.iter().enumerate() {
            self.draw_object(&painter, rect, i, o, hover);
        }
        self.draw_pen(&painter, rect, response.hover_pos());
        self.draw_data_fit(&painter, rect);
        if let Some(pos) = response.hover_pos() {
            let p = self.view.to_scene(rect, pos);
            painter.text(
                rect.right_bottom() - Vec2::new(8.0, 6.0),
                Align2::RIGHT_BOTTOM,
                format!("({:.3}, {:.3})", p.x, p.y),
                FontId::monospace(11.0),
                Color32::from_gray(150),
            );
        }
    }

    fn select_input(&mut self, ui: &egui::Ui, response: &egui::Response, rect: Rect) {
        let origin = ui.input(|i| i.pointer.press_origin());
        let shift = ui.input(|i| i.modifiers.shift);
        if response.clicked()
            && shift
            && let Some(pos) = response.interact_pointer_pos()
            && let Some(o) = self
                .selection
                .object
                .and_then(|i| self.doc.scene.objects.get(i))
            && let Some(u) = crate::analysis::nearest_param(o, self.view.to_scene(rect, pos))
        {
            self.t = domain(o).local(u).clamp(0.0, 1.0);
            self.status = format!("t picked on the curve: u = {u:.4}");
        } else if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match self.pick(pos) {
                Some((o, k)) => {
                    self.selection.object = Some(o);
                    self.selection.point = Some(k);
                    self.status =
                        format!("selected point {k} of {}", self.doc.scene.objects[o].name());
                }
                None => self.selection.point = None,
            }
        }
        if response.drag_started()
            && let Some(pos) = origin.or(response.interact_pointer_pos())
            && let Some((object, index)) = self.pick(pos)
        {
            self.selection.object = Some(object);
            self.selection.point = Some(index);
            let alt = ui.input(|i| i.modifiers.alt);
            let nurbs = self.doc.scene.objects[object].weights().is_some();
            self.begin(if alt && nurbs {
                Grab::Weight { object, index }
            } else {
                Grab::Point { object, index }
            });
        }
        if response.dragged() {
            let grab = self.gesture.as_ref().map(|g| g.grab.clone());
            match grab {
                Some(Grab::Point { object, index }) => {
                    if let Some(pos) = response.interact_pointer_pos() {
                        let mut to = self.view.to_scene(rect, pos);
                        if self.overlays.snap {
                            to = (to / SNAP).round() * SNAP;
                        }
                        self.preview(&Command::MovePoint { object, index, to });
                    }
                }
                Some(Grab::Weight { object, index }) => {
                    if let Some(w) = self.doc.scene.objects[object].weights() {
                        let w = w[index] * f64::from(-response.drag_delta().y / 80.0).exp();
                        self.preview(&Command::SetWeight {
                            object,
                            index,
                            weight: w,
                        });
                        self.status = format!("weight {index} = {w:.4}");
                    }
                }
                _ => self.view.pan(response.drag_delta()),
            }
        }
        if response.drag_stopped() {
            let what = match self.gesture.as_ref().map(|g| g.grab.clone()) {
                Some(Grab::Weight { index, .. }) => format!("changed weight {index}"),
                Some(Grab::Point { index, object }) => format!(
                    "moved control point {index} of {}",
                    self.doc.scene.objects[object].name()
                ),
                _ => String::new(),
            };
            self.finish(&what);
        }
    }

    pub(crate) fn pick(&self, pos: Pos2) -> Option<(usize, usize)> {
        let mut best = None;
        let mut best_d = 10.0f32;
        for (i, o) in self.doc.scene.objects.iter().enumerate() {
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
        // a step of about 40 screen points: 10^k, 2·10^k or 5·10^k
        let raw = 40.0 / self.view.scale;
        let e = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0]
            .into_iter()
            .map(|m| m * e)
            .find(|s| *s >= raw)
            .unwrap_or(10.0 * e);
        let line = |a: DVec2, b: DVec2, axis: bool| {
            let c = if axis { 70 } else { 40 };
            painter.line_segment(
                [self.view.to_screen(rect, a), self.view.to_screen(rect, b)],
                Stroke::new(1.0, Color32::from_gray(c)),
            );
        };
        let mut x = (lo.x / step).floor() * step;
        while x <= hi.x {
            line(
                DVec2::new(x, lo.y),
                DVec2::new(x, hi.y),
                x.abs() < step * 1e-9,
            );
            x += step;
        }
        let mut y = (lo.y / step).floor() * step;
        while y <= hi.y {
            line(
                DVec2::new(lo.x, y),
                DVec2::new(hi.x, y),
                y.abs() < step * 1e-9,
            );
            y += step;
        }
    }

    fn draw_object(
        &self,
        painter: &egui::Painter,
        rect: Rect,
        i: usize,
        o: &SceneObject,
        hover: Option<(usize, usize)>,
    ) {
        let selected = self.selection.object == Some(i);
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let hs = handles(o);
        if hs.is_empty() {
            return;
        }
        if selected && self.overlays.hull {
            let hull = convex_hull(&hs);
            if hull.len() >= 3 {
                painter.add(Shape::convex_polygon(
                    hull.iter().map(|p| to(*p)).collect(),
                    Color32::from_rgba_unmultiplied(66, 135, 245, 28),
                    Stroke::new(1.0, Color32::from_rgba_unmultiplied(66, 135, 245, 90)),
                ));
            }
        }
        if selected && self.overlays.local_hull {
            self.draw_local_hull(painter, rect, o);
        }
        painter.add(Shape::line(
            hs.iter().map(|p| to(*p)).collect(),
            Stroke::new(1.0, POLYGON),
        ));
        let width = if selected { 2.5 } else { 1.8 };
        painter.add(Shape::line(
            samples(o, self.view.scale).iter().map(|p| to(*p)).collect(),
            Stroke::new(width, CURVE),
        ));
        if selected {
            if self.overlays.bezier_points {
                self.draw_bezier_points(painter, rect, o);
            }
            if self.overlays.comb {
                self.draw_comb(painter, rect, o);
            }
            if self.overlays.blossom {
                self.draw_blossom(painter, rect, o);
            } else if self.overlays.construction {
                self.draw_construction(painter, rect, o);
                self.draw_de_boor(painter, rect, o);
            }
            if self.overlays.osculating {
                self.draw_osculating(painter, rect, o);
            }
            self.draw_join(painter, rect, o);
            if self.boehm_preview {
                self.draw_boehm(painter, rect, o);
            }
            self.draw_tension(painter, rect, o);
        }
        let weights = o.weights();
        for (k, p) in hs.iter().enumerate() {
            let c = if selected { SELECTED } else { HANDLE };
            // a NURBS handle grows with its weight
            let r = weights.map_or(4.0, |w| (3.0 + 2.0 * w[k].sqrt()).min(9.0) as f32);
            painter.circle_filled(to(*p), r, c);
            let hot = hover == Some((i, k))
                || (selected && self.selection.point == Some(k))
                || (selected && self.hover_basis == Some(k));
            if hot {
                painter.circle_stroke(to(*p), r + 3.0, Stroke::new(1.5, Color32::WHITE));
            }
            if selected && weights.is_some() {
                painter.text(
                    to(*p) + Vec2::new(7.0, 7.0),
                    Align2::LEFT_TOP,
                    format!("w={:.2}", weights.map_or(1.0, |w| w[k])),
                    FontId::proportional(10.0),
                    Color32::from_gray(170),
                );
            }
        }
        painter.text(
            to(hs[0]) + Vec2::new(6.0, -6.0),
            Align2::LEFT_BOTTOM,
            o.name(),
            FontId::proportional(12.0),
            Color32::from_gray(200),
        );
    }

    pub(crate) fn draw_levels(&self, painter: &egui::Painter, rect: Rect, levels: &[Vec<DVec2>]) {
        let to = |p: DVec2| self.view.to_screen(rect, p);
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
