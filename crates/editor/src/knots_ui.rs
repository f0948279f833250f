//! The knot ruler of a B-spline or NURBS curve: the knot vector on a
//! line, multiplicities as stacked marks. Drag a knot to move it between
//! its neighbours, click an empty place to insert a knot there (Boehm,
//! lecture Alg. 4.2), right-click a knot to remove it (lecture §4.5.4),
//! click a knot to select it; `+`/`−` in the strip change its multiplicity.

use casteljau::KnotVector;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};

use crate::document::command::Command;
use crate::document::scene::SceneObject;
use crate::session::{Grab, Session};

/// The knot vector of an object, if it has one.
pub fn knot_vector(o: &SceneObject) -> Option<&KnotVector> {
    o.knots()
}

const MARGIN: f32 = 16.0;

/// The full range of the knot vector shown on the ruler.
fn range(k: &KnotVector) -> (f64, f64) {
    let t = k.knots();
    let (a, b) = (t[0], t[t.len() - 1]);
    if b > a { (a, b) } else { (a, a + 1.0) }
}

/// The screen point of knot value `u` on a ruler `rect`.
pub fn ruler_pos(rect: Rect, k: &KnotVector, u: f64) -> Pos2 {
    let (a, b) = range(k);
    let w = f64::from(rect.width() - 2.0 * MARGIN);
    Pos2::new(
        rect.left() + MARGIN + ((u - a) / (b - a) * w) as f32,
        rect.center().y,
    )
}

/// The knot value at screen x on a ruler `rect`.
pub fn ruler_value(rect: Rect, k: &KnotVector, x: f32) -> f64 {
    let (a, b) = range(k);
    let w = f64::from(rect.width() - 2.0 * MARGIN).max(1.0);
    a + f64::from(x - rect.left() - MARGIN) / w * (b - a)
}

/// The index of the knot nearest to screen x, within 6 points.
fn pick_knot(rect: Rect, k: &KnotVector, x: f32) -> Option<usize> {
    let t = k.knots();
    let mut best = None;
    let mut best_d = 6.0f32;
    for (i, u) in t.iter().enumerate() {
        let d = (ruler_pos(rect, k, *u).x - x).abs();
        if d < best_d {
            best_d = d;
            best = Some(i);
        }
    }
    best
}

impl Session {
    /// The knot ruler of the selected object (a `size` strip).
    pub(crate) fn knot_ruler_ui(&mut self, ui: &mut egui::Ui, size: Vec2, object: usize) {
        // the ruler edits the scene while it reads these knots: a copy
        let Some(kv) = knot_vector(&self.doc.scene.objects[object]).cloned() else {
            return;
        };
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.ruler = rect;
        painter.rect_filled(rect, 2.0, Color32::from_gray(32));
        let d = kv.domain();
        let (a, b) = (
            ruler_pos(rect, &kv, d.start()),
            ruler_pos(rect, &kv, d.end()),
        );
        painter.line_segment([a, b], Stroke::new(2.0, Color32::from_gray(150)));
        let full = (
            ruler_pos(rect, &kv, range(&kv).0),
            ruler_pos(rect, &kv, range(&kv).1),
        );
        painter.line_segment([full.0, full.1], Stroke::new(1.0, Color32::from_gray(90)));
        // the slider's parameter
        let tp = ruler_pos(rect, &kv, d.global(self.t));
        painter.line_segment(
            [
                Pos2::new(tp.x, rect.top() + 2.0),
                Pos2::new(tp.x, rect.bottom() - 2.0),
            ],
            Stroke::new(1.0, Color32::WHITE),
        );
        let hover = response.hover_pos().and_then(|p| pick_knot(rect, &kv, p.x));
        for (u, m) in kv.distinct() {
            let p = ruler_pos(rect, &kv, u);
            let first = kv.knots().iter().position(|x| *x == u).unwrap_or(0);
            let sel = self
                .selection
                .knot
                .is_some_and(|s| kv.knots().get(s) == Some(&u));
            let hot = hover.is_some_and(|h| kv.knots()[h] == u);
            let c = if sel {
                crate::canvas::SELECTED
            } else if hot {
                Color32::WHITE
            } else {
                Color32::from_rgb(120, 170, 255)
            };
            for j in 0..m {
                painter.circle_filled(p + Vec2::new(0.0, -6.0 * j as f32), 3.5, c);
            }
            if m > 1 {
                painter.text(
                    p + Vec2::new(5.0, 3.0),
                    Align2::LEFT_TOP,
                    format!("×{m}"),
                    FontId::proportional(10.0),
                    Color32::from_gray(180),
                );
            }
            if hot || sel {
                painter.text(
                    Pos2::new(p.x, rect.bottom() - 1.0),
                    Align2::CENTER_BOTTOM,
                    format!("t{first} = {u:.3}"),
                    FontId::proportional(10.0),
                    Color32::WHITE,
                );
            }
        }

        let origin = ui.input(|i| i.pointer.press_origin());
        if response.drag_started()
            && let Some(pos) = origin.or(response.interact_pointer_pos())
            && let Some(index) = pick_knot(rect, &kv, pos.x)
        {
            self.selection.knot = Some(index);
            self.begin(Grab::Knot { object, index });
        }
        if response.dragged()
            && let Some(Grab::Knot { object, index }) =
                self.gesture.as_ref().map(|g| g.grab.clone())
            && let Some(pos) = response.interact_pointer_pos()
        {
            let to = ruler_value(rect, &kv, pos.x);
            // a multiple knot moves its outermost copy in the drag's direction
            let t = kv.knots();
            let v = t[index];
            let idx = if to > v {
                t.iter().rposition(|x| *x == v).unwrap_or(index)
            } else {
                t.iter().position(|x| *x == v).unwrap_or(index)
            };
            if let Some(g) = self.gesture.as_mut() {
                g.grab = Grab::Knot { object, index: idx };
            }
            self.selection.knot = Some(idx);
            self.preview(&Command::MoveKnot {
                object,
                index: idx,
                to,
            });
        }
        if response.drag_stopped() {
            self.finish("moved a knot");
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match pick_knot(rect, &kv, pos.x) {
                Some(i) => {
                    self.selection.knot = Some(i);
                    self.status = format!(
                        "knot t{i} = {:.4}, multiplicity {}",
                        kv.knots()[i],
                        kv.multiplicity(kv.knots()[i])
                    );
                }
                None => {
                    let knot = ruler_value(rect, &kv, pos.x);
                    self.execute(Command::InsertKnot { object, knot });
                }
            }
        }
        if response.secondary_clicked()
            && let Some(pos) = response.interact_pointer_pos()
            && let Some(i) = pick_knot(rect, &kv, pos.x)
        {
            self.execute(Command::RemoveKnot {
                object,
                knot: kv.knots()[i],
                tol: self.knot_tolerance,
            });
        }
    }

    /// `+` and `−` for the multiplicity of the selected knot.
    pub(crate) fn multiplicity_ui(&mut self, ui: &mut egui::Ui, object: usize) {
        let Some(kv) = knot_vector(&self.doc.scene.objects[object]).cloned() else {
            return;
        };
        ui.horizontal(|ui| {
            ui.label("Knot ruler: drag a knot, click to insert, right-click to remove.");
            if let Some(u) = self.selection.knot.and_then(|i| kv.knots().get(i).copied()) {
                ui.separator();
                ui.label(format!("u = {u:.4}, multiplicity {}", kv.multiplicity(u)));
                if ui
                    .small_button("+")
                    .on_hover_text("insert the knot once more")
                    .clicked()
                {
                    self.execute(Command::InsertKnot { object, knot: u });
                    self.selection.knot = knot_vector(&self.doc.scene.objects[object])
                        .and_then(|k| k.knots().iter().position(|x| *x == u));
                }
                if ui
                    .small_button("−")
                    .on_hover_text("remove one copy (within the tolerance)")
                    .clicked()
                {
                    self.execute(Command::RemoveKnot {
                        object,
                        knot: u,
                        tol: self.knot_tolerance,
                    });
                }
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ruler_positions_and_values_are_inverse() {
        let k = KnotVector::clamped(7, 3, 0.0, 4.0).unwrap();
        let r = Rect::from_min_size(Pos2::new(10.0, 5.0), Vec2::new(300.0, 30.0));
        for u in [0.0, 1.25, 4.0] {
            let p = ruler_pos(r, &k, u);
            assert!((ruler_value(r, &k, p.x) - u).abs() < 1e-5);
        }
        assert_eq!(pick_knot(r, &k, ruler_pos(r, &k, 1.0).x + 2.0), Some(4));
        assert_eq!(pick_knot(r, &k, ruler_pos(r, &k, 0.5).x), None);
    }
}
