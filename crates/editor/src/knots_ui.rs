//! The knot ruler of a B-spline or NURBS curve, or of one parameter of a
//! surface: the knot vector on a line, multiplicities as stacked marks. Drag a knot to move it between
//! its neighbours, click an empty place to insert a knot there (Boehm,
//! lecture Alg. 4.2), right-click a knot to remove it (lecture §4.5.4),
//! click a knot to select it; `+`/`−` in the strip change its multiplicity.

use casteljau::surface::Direction;
use egui::{Align2, Color32, FontId, Pos2, Sense, Stroke, Vec2};

use crate::document::SceneObject;
use crate::document::command::Command;
use crate::draw::{pick_knot, range, ruler_pos, ruler_value};
use crate::session::{Grab, Session};

impl Session {
    /// The knot ruler of parameter `dir` of the selected object (a `size`
    /// strip; `U` for a curve), marking `at` (a local parameter in
    /// `[0, 1]`: the slider's, or the picked point's on a surface).
    pub(crate) fn knot_ruler_ui(
        &mut self,
        ui: &mut egui::Ui,
        size: Vec2,
        object: usize,
        dir: Direction,
        at: f64,
    ) {
        // the ruler edits the scene while it reads these knots: a copy
        let Some(kv) = self.doc.scene.objects[object].knots_in(dir).cloned() else {
            return;
        };
        let symbol = knot_symbol(&self.doc.scene.objects[object], dir);
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.rulers[dir as usize] = rect;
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
        let tp = ruler_pos(rect, &kv, d.global(at));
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
                .is_some_and(|(sd, s)| sd == dir && kv.knots().get(s) == Some(&u));
            let hot = hover.is_some_and(|h| kv.knots()[h] == u);
            let c = if sel {
                crate::draw::SELECTED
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
                    format!("{}{first} = {u:.3}", symbol),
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
            self.selection.knot = Some((dir, index));
            self.begin(Grab::Knot { object, dir, index });
        }
        if response.dragged()
            && let Some(Grab::Knot { object, dir, index }) =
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
                g.grab = Grab::Knot {
                    object,
                    dir,
                    index: idx,
                };
            }
            self.selection.knot = Some((dir, idx));
            self.preview(&Command::MoveKnot {
                object,
                dir,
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
                    self.selection.knot = Some((dir, i));
                    self.status = format!(
                        "knot {}{i} = {:.4}, multiplicity {}",
                        symbol,
                        kv.knots()[i],
                        kv.multiplicity(kv.knots()[i])
                    );
                }
                None => {
                    let knot = ruler_value(rect, &kv, pos.x);
                    self.execute(Command::InsertKnot { object, dir, knot });
                }
            }
        }
        if response.secondary_clicked()
            && let Some(pos) = response.interact_pointer_pos()
            && let Some(i) = pick_knot(rect, &kv, pos.x)
        {
            self.execute(Command::RemoveKnot {
                object,
                dir,
                knot: kv.knots()[i],
                tol: self.knot_tolerance,
            });
        }
    }

    /// `+` and `−` for the multiplicity of the selected knot of parameter
    /// `dir`, after `title`.
    pub(crate) fn multiplicity_ui(
        &mut self,
        ui: &mut egui::Ui,
        object: usize,
        dir: Direction,
        title: &str,
    ) {
        let Some(kv) = self.doc.scene.objects[object].knots_in(dir).cloned() else {
            return;
        };
        ui.horizontal(|ui| {
            ui.label(title);
            let picked = self
                .selection
                .knot
                .filter(|(d, _)| *d == dir)
                .and_then(|(_, i)| kv.knots().get(i).copied());
            if let Some(u) = picked {
                ui.separator();
                let name = match dir {
                    Direction::U => "u",
                    Direction::V => "v",
                };
                ui.label(format!(
                    "{name} = {u:.4}, multiplicity {}",
                    kv.multiplicity(u)
                ));
                if ui
                    .small_button("+")
                    .on_hover_text("insert the knot once more")
                    .clicked()
                {
                    self.execute(Command::InsertKnot {
                        object,
                        dir,
                        knot: u,
                    });
                    self.selection.knot = self.doc.scene.objects[object]
                        .knots_in(dir)
                        .and_then(|k| k.knots().iter().position(|x| *x == u))
                        .map(|i| (dir, i));
                }
                if ui
                    .small_button("−")
                    .on_hover_text("remove one copy (within the tolerance)")
                    .clicked()
                {
                    self.execute(Command::RemoveKnot {
                        object,
                        dir,
                        knot: u,
                        tol: self.knot_tolerance,
                    });
                }
            }
        });
    }
}

/// The letter of the knots of parameter `dir` of `o` on the ruler: `t` for
/// a curve's, `u` and `v` for a surface's.
fn knot_symbol(o: &SceneObject, dir: Direction) -> &'static str {
    match (o.knots_in(Direction::V).is_some(), dir) {
        (false, _) => "t",
        (true, Direction::U) => "u",
        (true, Direction::V) => "v",
    }
}
