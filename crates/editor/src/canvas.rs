//! The 2D canvas: grid, curves, control polygons and handles; picking,
//! dragging (Alt+drag changes a NURBS weight), snapping, hover highlights
//! and Shift+click to pick `t`. The overlays of each kind of curve are
//! drawn by its tool module ([`crate::tools`]) and by [`crate::analysis`].

use casteljau::curve::bezier::convex_hull;
use casteljau::glam::DVec2;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Shape, Stroke, Vec2};

use crate::document::scene::SceneObject;
use crate::draw::{CURVE, GHOST, HANDLE, POLYGON, SCAFFOLD, SELECTED, dashed, handles, samples};
use crate::session::Session;
use crate::tools::{CanvasTool, Layer, Tool};

impl Session {
    /// The canvas, with `tool` handling its input and drawing over it.
    /// Returns the tool to switch to, if the tool asks for one.
    pub(crate) fn canvas_ui(
        &mut self,
        ui: &mut egui::Ui,
        size: Vec2,
        tool: &mut dyn CanvasTool,
    ) -> Option<Tool> {
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.canvas = rect;
        let painter = painter.with_clip_rect(rect);
        painter.rect_filled(rect, 0.0, Color32::from_gray(24));
        self.draw_grid(&painter, rect);
        if self.doc.scene.objects.is_empty() && tool.is_idle() {
            painter.text(
                rect.center(),
                Align2::CENTER_CENTER,
                "The scene is empty: pick a pen in Tools and click to place points,\n\
                 add a surface from the Surface menu,\n\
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
        let next = tool.input(self, ui, &response, rect);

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
        tool.draw(self, &painter, rect, response.hover_pos());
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
        next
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
        let kind = crate::tools::ui_of(o);
        if selected {
            kind.overlays(self, painter, rect, Layer::Under);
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
            kind.overlays(self, painter, rect, Layer::Over);
            if self.overlays.comb {
                self.draw_comb(painter, rect, o);
            }
            if self.overlays.osculating {
                self.draw_osculating(painter, rect, o);
            }
        }
        let weights = o.weights();
        for (k, p) in hs.iter().enumerate() {
            let c = if selected { SELECTED } else { HANDLE };
            // a NURBS handle grows with its weight
            let r = weights.map_or(4.0, |w| (3.0 + 2.0 * w[k].sqrt()).min(9.0) as f32);
            painter.circle_filled(to(*p), r, c);
            let hot = hover == Some((i, k)) || (selected && self.selection.point == Some(k));
            if hot {
                painter.circle_stroke(to(*p), r + 3.0, Stroke::new(1.5, Color32::WHITE));
            }
            // the point of the basis function hovered in the plot: a wider
            // ring in that function's colour, named like it
            if selected && self.hover_basis == Some(k) {
                let col = SCAFFOLD[k % SCAFFOLD.len()];
                painter.circle_stroke(to(*p), r + 7.0, Stroke::new(2.5, col));
                painter.text(
                    to(*p) + Vec2::new(-10.0, -10.0),
                    Align2::RIGHT_BOTTOM,
                    format!("N_{k}"),
                    FontId::proportional(12.0),
                    col,
                );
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
        // the name below and left of the first point: clear of the parameter
        // ticks' labels (above right of the curve points) and the weights
        // (below right of the handles)
        painter.text(
            to(hs[0]) + Vec2::new(-8.0, 8.0),
            Align2::RIGHT_TOP,
            o.name(),
            FontId::proportional(12.0),
            Color32::from_gray(200),
        );
    }
}
