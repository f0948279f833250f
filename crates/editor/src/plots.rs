//! The strip under the canvas: for a B-spline or NURBS curve the knot
//! ruler and the plot of its basis functions `N_i^n` (lecture Def. 4.1,
//! eq. 4.1; the rational basis `w_i N_i / Σ w_j N_j` for NURBS, lecture
//! §5.3) with the function under the cursor highlighted; for the other
//! curves the curvature plot `κ(u)` (lecture Def. 6.3).

use casteljau::surface::Direction;
use egui::{Align2, Color32, FontId, Pos2, Sense, Shape, Stroke, Vec2};

use crate::analysis::frame_of;
use crate::draw::SCAFFOLD;
use crate::session::Session;

const SAMPLES: usize = 240;

impl Session {
    /// Whether the selected object has a strip.
    /// The strip under the canvas: the knot ruler and basis plot of a
    /// B-spline or NURBS, the knot rulers of a spline surface, the
    /// curvature plot of another curve, a hint for a patch without knots
    /// or when nothing is selected (the strip keeps its place either way).
    pub(crate) fn strip_ui(&mut self, ui: &mut egui::Ui, size: Vec2) {
        let Some(i) = self
            .selection
            .object
            .filter(|i| *i < self.doc.scene.objects.len())
        else {
            self.hover_basis = None;
            ui.allocate_ui(size, |ui| {
                ui.set_min_size(size);
                ui.centered_and_justified(|ui| {
                    ui.weak(
                        "select a curve for its knot ruler and basis functions or its curvature, a surface for its knot rulers",
                    );
                });
            });
            return;
        };
        if self.doc.scene.objects[i].knots_in(Direction::V).is_some() {
            // a surface: a ruler for u (the net's rows) and one for v
            self.hover_basis = None;
            let rows = match self.doc.scene.objects[i].knots_follow() {
                Some(why) => [
                    (Direction::U, format!("Knots in u: {why}")),
                    (Direction::V, format!("Knots in v: {why}")),
                ],
                None => [
                    (
                        Direction::U,
                        "Knots in u (a knot adds a row of the net): drag, click to insert, right-click to remove".to_owned(),
                    ),
                    (
                        Direction::V,
                        "Knots in v (a knot adds a column): drag, click to insert, right-click to remove".to_owned(),
                    ),
                ],
            };
            for (dir, title) in rows {
                self.multiplicity_ui(ui, i, dir, &title);
                let at = self.surface_uv[dir as usize];
                self.knot_ruler_ui(ui, Vec2::new(size.x, 34.0), i, dir, at);
            }
        } else if self.doc.scene.objects[i].knots().is_some() {
            self.multiplicity_ui(
                ui,
                i,
                Direction::U,
                "Knot ruler: drag a knot, click to insert, right-click to remove.",
            );
            self.knot_ruler_ui(ui, Vec2::new(size.x, 34.0), i, Direction::U, self.t);
            let rest = (size.y - 34.0 - 26.0).max(40.0);
            self.basis_plot_ui(ui, Vec2::new(size.x, rest), i);
        } else if self.doc.scene.objects[i].param_surface().is_some() {
            // a single patch without knots (a Gregory patch)
            self.hover_basis = None;
            ui.allocate_ui(size, |ui| {
                ui.set_min_size(size);
                ui.centered_and_justified(|ui| {
                    ui.weak(
                        "a single patch has no knots: pick (u, v) in the parameter domain to see its construction there",
                    );
                });
            });
        } else if self.doc.scene.objects[i].curve2().is_none()
            && self.doc.scene.objects[i].curve3().is_none()
        {
            // scattered data or a mesh: no curve, no knots
            self.hover_basis = None;
            let text = match &self.doc.scene.objects[i] {
                crate::document::SceneObject::Mesh(_) => {
                    "a triangle mesh: click a vertex (in 3D or in its parametrization, right) for its rings; drag it to move it"
                }
                _ => {
                    "scattered data: add and move the points' sites in the plane view (right), drag their heights in 3D"
                }
            };
            ui.allocate_ui(size, |ui| {
                ui.set_min_size(size);
                ui.centered_and_justified(|ui| {
                    ui.weak(text);
                });
            });
        } else {
            self.hover_basis = None;
            self.curvature_plot_ui(ui, size, i);
        }
    }

    /// The basis functions over the whole knot range.
    fn basis_plot_ui(&mut self, ui: &mut egui::Ui, size: Vec2, object: usize) {
        let o = &self.doc.scene.objects[object];
        let Some(kv) = o.knots() else {
            return;
        };
        let weights = o.weights();
        let (response, painter) = ui.allocate_painter(size, Sense::hover());
        let rect = response.rect;
        painter.rect_filled(rect, 2.0, Color32::from_gray(28));
        let plot = rect.shrink2(Vec2::new(0.0, 10.0));
        let m = kv.control_count();
        let n = kv.degree();
        let d = kv.domain();
        let mut vals = vec![0.0; n + 1];
        // curves[i] = the samples of N_i on its support: each sample only
        // touches the n + 1 functions active there, O(samples · n)
        let samples = (8 * m).max(SAMPLES);
        let mut curves: Vec<Vec<Pos2>> = vec![Vec::new(); m];
        let y_of = |v: f64| plot.bottom() - (v as f32) * plot.height();
        for s in 0..=samples {
            let u = d.global(s as f64 / samples as f64);
            let x = crate::draw::ruler_pos(rect, kv, u).x;
            let active = kv.active_controls(u);
            if kv.basis(u, &mut vals).is_err() {
                continue;
            }
            if let Some(w) = &weights {
                let sum: f64 = active.clone().zip(&vals).map(|(i, v)| w[i] * v).sum();
                for (k, i) in active.clone().enumerate() {
                    vals[k] *= w[i] / sum;
                }
            }
            for (k, i) in active.enumerate() {
                curves[i].push(Pos2::new(x, y_of(vals[k])));
            }
        }
        // the function under the cursor: the one closest to it vertically
        self.hover_basis = response.hover_pos().and_then(|h| {
            curves
                .iter()
                .enumerate()
                .filter_map(|(i, c)| {
                    let p = c
                        .iter()
                        .min_by(|a, b| (a.x - h.x).abs().total_cmp(&(b.x - h.x).abs()))?;
                    Some((i, (p.y - h.y).abs()))
                })
                .filter(|(_, dy)| *dy < 12.0)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| i)
        });
        for (i, c) in curves.iter().enumerate() {
            let hot = self.hover_basis == Some(i);
            let col = SCAFFOLD[i % SCAFFOLD.len()];
            let stroke = if hot {
                Stroke::new(3.0, col)
            } else {
                Stroke::new(1.3, col.gamma_multiply(0.8))
            };
            painter.add(Shape::line(c.clone(), stroke));
        }
        let tu = d.global(self.t);
        let tx = crate::draw::ruler_pos(rect, kv, tu).x;
        painter.line_segment(
            [Pos2::new(tx, plot.top()), Pos2::new(tx, plot.bottom())],
            Stroke::new(1.0, Color32::from_gray(200)),
        );
        let label = match self.hover_basis {
            Some(i) => format!("N_{i}^{n}  (control point {i} highlighted)"),
            None => format!(
                "{}basis functions of degree {n}: hover one",
                if weights.is_some() { "rational " } else { "" }
            ),
        };
        painter.text(
            rect.left_top() + Vec2::new(6.0, 2.0),
            Align2::LEFT_TOP,
            label,
            FontId::proportional(11.0),
            Color32::from_gray(190),
        );
    }

    fn curvature_plot_ui(&mut self, ui: &mut egui::Ui, size: Vec2, object: usize) {
        let o = &self.doc.scene.objects[object];
        let (response, painter) = ui.allocate_painter(size, Sense::hover());
        let rect = response.rect;
        painter.rect_filled(rect, 2.0, Color32::from_gray(28));
        let plot = rect.shrink2(Vec2::new(16.0, 14.0));
        let d = o.domain();
        let ks: Vec<(f64, f64)> = (0..=SAMPLES)
            .filter_map(|s| {
                let u = d.global(s as f64 / SAMPLES as f64);
                match frame_of(o, u)? {
                    Ok(f) if f.curvature.is_finite() => Some((u, f.curvature)),
                    _ => None,
                }
            })
            .collect();
        let kmax = ks.iter().fold(1e-9f64, |a, (_, k)| a.max(k.abs()));
        let to = |u: f64, k: f64| {
            Pos2::new(
                plot.left() + (d.local(u) as f32) * plot.width(),
                plot.center().y - (k / kmax) as f32 * plot.height() * 0.5,
            )
        };
        painter.line_segment(
            [
                Pos2::new(plot.left(), plot.center().y),
                Pos2::new(plot.right(), plot.center().y),
            ],
            Stroke::new(1.0, Color32::from_gray(70)),
        );
        painter.add(Shape::line(
            ks.iter().map(|(u, k)| to(*u, *k)).collect(),
            Stroke::new(1.5, Color32::from_rgb(200, 90, 200)),
        ));
        let tx = plot.left() + self.t as f32 * plot.width();
        painter.line_segment(
            [Pos2::new(tx, plot.top()), Pos2::new(tx, plot.bottom())],
            Stroke::new(1.0, Color32::from_gray(200)),
        );
        let at = frame_of(o, d.global(self.t))
            .and_then(|r| r.ok())
            .map(|f| format!("κ(t) = {:.4}", f.curvature))
            .unwrap_or_default();
        painter.text(
            rect.left_top() + Vec2::new(6.0, 2.0),
            Align2::LEFT_TOP,
            format!("curvature plot, |κ| ≤ {kmax:.3}   {at}"),
            FontId::proportional(11.0),
            Color32::from_gray(190),
        );
    }
}
