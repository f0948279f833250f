//! The ray-traced render of the scene (View › Ray-traced render…): its
//! surfaces traced by Bézier clipping (lecture ch. 8) from the 3D view's
//! camera, a few tiles a frame so that the window stays live, restarted
//! when the scene or the camera changes, stoppable. A click on the image
//! shows the clipping of that pixel's ray against the patch it hits: the
//! projected net with the clipping line, the u–d diagram with its hull
//! and interval, and the boxes of the domain shrinking step by step
//! (lecture Figs. 8.2 to 8.5).

use casteljau::glam::DVec2;
use casteljau::surface::Direction;
use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};

use crate::session::Session;
use crate::viewport3d::render::Probe;

impl Session {
    /// The render window, while open.
    pub(crate) fn render_ui(&mut self, ctx: &egui::Context) {
        if !self.render.open {
            return;
        }
        let mut open = true;
        let busy = self
            .render
            .advance(&self.doc.scene.objects, &self.viewport.camera);
        if busy {
            ctx.request_repaint();
        }
        egui::Window::new("Ray-traced render")
            .open(&mut open)
            .default_width(360.0)
            .show(ctx, |ui| self.render_window(ui));
        self.render.open = open;
    }

    fn render_window(&mut self, ui: &mut egui::Ui) {
        let r = &mut self.render;
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("width")
                .selected_text(r.width.to_string())
                .show_ui(ui, |ui| {
                    for w in [160, 320, 640] {
                        ui.selectable_value(&mut r.width, w, w.to_string());
                    }
                });
            ui.checkbox(&mut r.shadows, "Shadows");
            let (label, tip) = if r.stopped {
                ("Resume", "go on rendering the tiles left")
            } else {
                ("Stop", "stop rendering; what is done stays")
            };
            if ui.button(label).on_hover_text(tip).clicked() {
                r.stopped = !r.stopped;
            }
        });
        let (done, all) = r.progress;
        ui.weak(format!(
            "Bézier clipping from the 3D view's camera: {done} of {all} tiles{}",
            if r.stopped { " (stopped)" } else { "" }
        ));
        if let Some(e) = &r.error {
            ui.colored_label(Color32::from_rgb(230, 120, 90), e);
        }
        let Some(img) = &r.image else {
            return;
        };
        let color = egui::ColorImage::from_rgb([img.width, img.height], &img.to_srgb8());
        let tex = match &mut r.texture {
            Some(t) => {
                t.set(color, egui::TextureOptions::NEAREST);
                t.clone()
            }
            None => {
                let t = ui.ctx().load_texture(
                    "ray-traced render",
                    color,
                    egui::TextureOptions::NEAREST,
                );
                r.texture = Some(t.clone());
                t
            }
        };
        let scale = (340.0 / img.width as f32).max(0.25);
        let size = Vec2::new(img.width as f32, img.height as f32) * scale;
        let resp = ui
            .add(egui::Image::new((tex.id(), size)).sense(Sense::click()))
            .on_hover_text("click a pixel to see how its ray is clipped");
        r.image_rect = Some((resp.rect, scale));
        if resp.clicked()
            && let Some(p) = resp.interact_pointer_pos()
        {
            let q = (p - resp.rect.min) / scale;
            let (x, y) = (q.x.max(0.0) as usize, q.y.max(0.0) as usize);
            if x < img.width && y < img.height {
                r.pick(&self.doc.scene.objects, x, y);
            }
        }
        if let Some(probe) = &r.probe {
            let c = resp.rect.min
                + Vec2::new(probe.pixel[0] as f32 + 0.5, probe.pixel[1] as f32 + 0.5) * scale;
            ui.painter()
                .circle_stroke(c, 5.0, Stroke::new(1.5, Color32::YELLOW));
        }
        self.probe_ui(ui);
    }

    /// The clipping of the picked pixel's ray, step by step.
    fn probe_ui(&mut self, ui: &mut egui::Ui) {
        let r = &mut self.render;
        let Some(p) = &r.probe else {
            ui.weak("no pixel picked (or its surface is triangles)");
            return;
        };
        let steps = p.record.steps.len();
        let name = self
            .doc
            .scene
            .objects
            .get(p.object)
            .map_or(String::new(), |o| o.name().to_owned());
        ui.label(format!(
            "pixel ({}, {}): {name}, patch {}: {} hit{}, {steps} clipping steps, {} splits{}",
            p.pixel[0],
            p.pixel[1],
            p.patch,
            p.hits.len(),
            if p.hits.len() == 1 { "" } else { "s" },
            p.record.splits.len(),
            if p.record.capped { ", capped" } else { "" }
        ));
        if steps == 0 {
            return;
        }
        r.step = r.step.min(steps - 1);
        ui.horizontal(|ui| {
            let l = ui.label("step");
            ui.add(egui::Slider::new(&mut r.step, 0..=steps - 1))
                .labelled_by(l.id);
        });
        let s = &p.record.steps[r.step];
        ui.weak(format!(
            "clip in {}: {}",
            match s.direction {
                Direction::U => "u (the line L_u along the v edges)",
                Direction::V => "v (the line L_v along the u edges)",
            },
            match s.interval {
                Some((a, b)) => format!("keep [{a:.4}, {b:.4}] of the box"),
                None => "the hull misses the axis: no hit in this box".into(),
            }
        ));
        ui.horizontal(|ui| {
            let side = 112.0;
            net_plot(ui, side, s.net.as_slice(), s.shape, s.line);
            diagram_plot(ui, side, &s.diagram, &s.hull, s.interval);
            domain_plot(ui, side, p, r.step);
        });
    }
}

/// A square plot: its painter and the map from a box of data to it.
fn plot(
    ui: &mut egui::Ui,
    side: f32,
    lo: DVec2,
    hi: DVec2,
) -> (egui::Painter, impl Fn(DVec2) -> Pos2) {
    let (resp, painter) = ui.allocate_painter(Vec2::splat(side), Sense::hover());
    let rect = resp.rect;
    painter.rect_filled(rect, 2.0, Color32::from_gray(22));
    let inner = rect.shrink(6.0);
    let span = (hi - lo).max(DVec2::splat(1e-300));
    let s = (inner.width() as f64 / span.x).min(inner.height() as f64 / span.y);
    let centre = (lo + hi) * 0.5;
    let c = inner.center();
    let to = move |p: DVec2| {
        let q = (p - centre) * s;
        Pos2::new(c.x + q.x as f32, c.y - q.y as f32)
    };
    (painter, to)
}

/// The projected net (Fig. 8.2) with the clipping line through the origin
/// (Fig. 8.3).
fn net_plot(
    ui: &mut egui::Ui,
    side: f32,
    net: &[DVec2],
    (rows, cols): (usize, usize),
    line: DVec2,
) {
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    for q in net.iter().chain([DVec2::ZERO].iter()) {
        lo = lo.min(*q);
        hi = hi.max(*q);
    }
    let pad = (hi - lo).max_element().max(1e-300) * 0.1;
    let (painter, to) = plot(ui, side, lo - DVec2::splat(pad), hi + DVec2::splat(pad));
    let grid = Stroke::new(1.0, Color32::from_rgb(110, 140, 200));
    for i in 0..rows {
        let row: Vec<Pos2> = (0..cols).map(|j| to(net[i * cols + j])).collect();
        painter.add(egui::Shape::line(row, grid));
    }
    for j in 0..cols {
        let col: Vec<Pos2> = (0..rows).map(|i| to(net[i * cols + j])).collect();
        painter.add(egui::Shape::line(col, grid));
    }
    let reach = (hi - lo).length().max(1e-300);
    painter.line_segment(
        [to(-line * reach), to(line * reach)],
        Stroke::new(1.5, Color32::from_rgb(255, 200, 60)),
    );
    painter.circle_filled(to(DVec2::ZERO), 3.0, Color32::WHITE);
    painter.text(
        painter.clip_rect().min + Vec2::new(4.0, 2.0),
        egui::Align2::LEFT_TOP,
        "(r, s) net, L",
        egui::FontId::proportional(10.0),
        Color32::from_gray(180),
    );
}

/// The u–d (or v–d) diagram with its hull and the interval kept (Fig.
/// 8.4).
fn diagram_plot(
    ui: &mut egui::Ui,
    side: f32,
    pts: &[DVec2],
    hull: &[DVec2],
    interval: Option<(f64, f64)>,
) {
    let (mut lo, mut hi) = (DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0));
    for q in pts {
        lo = lo.min(*q);
        hi = hi.max(*q);
    }
    let pad = DVec2::new(0.05, (hi.y - lo.y).max(1e-300) * 0.1);
    let (painter, to) = plot(ui, side, lo - pad, hi + pad);
    painter.line_segment(
        [to(DVec2::new(0.0, 0.0)), to(DVec2::new(1.0, 0.0))],
        Stroke::new(1.0, Color32::from_gray(120)),
    );
    if hull.len() >= 2 {
        let mut h: Vec<Pos2> = hull.iter().map(|q| to(*q)).collect();
        h.push(h[0]);
        painter.add(egui::Shape::line(
            h,
            Stroke::new(1.2, Color32::from_rgb(120, 200, 140)),
        ));
    }
    for q in pts {
        painter.circle_filled(to(*q), 2.0, Color32::from_rgb(170, 190, 255));
    }
    if let Some((a, b)) = interval {
        painter.line_segment(
            [to(DVec2::new(a, 0.0)), to(DVec2::new(b, 0.0))],
            Stroke::new(3.0, Color32::from_rgb(255, 200, 60)),
        );
    }
    painter.text(
        painter.clip_rect().min + Vec2::new(4.0, 2.0),
        egui::Align2::LEFT_TOP,
        "diagram, hull, kept",
        egui::FontId::proportional(10.0),
        Color32::from_gray(180),
    );
}

/// The domain with the boxes of the steps so far (Fig. 8.5) and the hits.
fn domain_plot(ui: &mut egui::Ui, side: f32, p: &Probe, upto: usize) {
    let (painter, to) = plot(ui, side, DVec2::ZERO, DVec2::ONE);
    let rect =
        |b: [f64; 4]| Rect::from_two_pos(to(DVec2::new(b[0], b[2])), to(DVec2::new(b[1], b[3])));
    painter.rect_stroke(
        rect([0.0, 1.0, 0.0, 1.0]),
        0.0,
        Stroke::new(1.0, Color32::from_gray(120)),
        egui::StrokeKind::Inside,
    );
    for (k, s) in p.record.steps.iter().take(upto + 1).enumerate() {
        let fade = if k == upto { 255 } else { 90 };
        painter.rect_stroke(
            rect(s.domain),
            0.0,
            Stroke::new(1.0, Color32::from_rgba_unmultiplied(255, 200, 60, fade)),
            egui::StrokeKind::Inside,
        );
    }
    for h in &p.hits {
        painter.circle_filled(to(h.uv), 3.0, Color32::from_rgb(240, 90, 80));
    }
    painter.text(
        painter.clip_rect().min + Vec2::new(4.0, 2.0),
        egui::Align2::LEFT_TOP,
        "(u, v) boxes",
        egui::FontId::proportional(10.0),
        Color32::from_gray(180),
    );
}
