//! Trimming in the domain view (lecture §7.7): draw the outer loop or a
//! hole by clicking its points (as a polyline, or as the closed cubic
//! B-spline they control), close it by clicking its first point or with
//! Enter, drag a loop's points, remove the trim; and the ray-parity test of
//! the picked point (lecture Thm. 7.4, Fig. 7.10): the ray to the right,
//! its crossings with every loop, and what their parities decide. A loop
//! that crosses itself, leaves the domain or meets another is refused with
//! the reason and the trim stays as it was.

use casteljau::Interval;
use casteljau::glam::DVec2;
use egui::{Color32, Pos2, Rect, Stroke, Vec2};

use crate::document::TrimLoop;
use crate::document::command::Command;
use crate::domain_view::{to_local, to_screen};
use crate::session::{DomainTool, Session};

const OUTER: Color32 = Color32::from_rgb(250, 140, 60);
const HOLE: Color32 = Color32::from_rgb(120, 200, 250);
const DRAFT: Color32 = Color32::from_rgb(240, 240, 120);

/// The four corners of the domain as a loop: the outer loop a hole needs
/// when none was drawn.
fn domain_loop(du: Interval, dv: Interval) -> TrimLoop {
    TrimLoop {
        points: vec![
            DVec2::new(du.start(), dv.start()),
            DVec2::new(du.end(), dv.start()),
            DVec2::new(du.end(), dv.end()),
            DVec2::new(du.start(), dv.end()),
        ],
        spline: false,
    }
}

/// The loops with a drafted loop closed into them: the new outer loop, or
/// a new hole (inside the domain's rectangle if no outer loop was drawn).
pub fn with_loop(
    loops: &[TrimLoop],
    new: TrimLoop,
    hole: bool,
    (du, dv): (Interval, Interval),
) -> Vec<TrimLoop> {
    let mut out = loops.to_vec();
    match (hole, out.is_empty()) {
        (false, true) => out.push(new),
        (false, false) => out[0] = new,
        (true, true) => out = vec![domain_loop(du, dv), new],
        (true, false) => out.push(new),
    }
    out
}

impl Session {
    /// The trim tools above the domain view of surface `object`.
    pub(crate) fn trim_toolbar(&mut self, ui: &mut egui::Ui, object: usize) {
        let trimmed = self.doc.scene.objects[object]
            .trim_loops()
            .is_some_and(|l| !l.is_empty());
        ui.horizontal_wrapped(|ui| {
            let d = &mut self.trim_draft;
            let before = d.tool;
            ui.selectable_value(&mut d.tool, DomainTool::Pick, "Pick (u, v)")
                .on_hover_text("click or drag to pick the point of the scaffolding and the probe; drag a loop's point to move it");
            ui.selectable_value(&mut d.tool, DomainTool::Outer, "Draw the outer loop")
                .on_hover_text("click its points; click the first point again or press Enter to close it, Esc cancels");
            ui.selectable_value(&mut d.tool, DomainTool::Hole, "Draw a hole")
                .on_hover_text("click its points; click the first point again or press Enter to close it, Esc cancels");
            ui.selectable_value(&mut d.tool, DomainTool::Split, "Split at a click")
                .on_hover_text("click a point of the domain: the surface splits there into two or four patches");
            if d.tool != before {
                d.points.clear();
            }
            ui.checkbox(&mut d.spline, "as a spline")
                .on_hover_text("the new loop is the closed cubic B-spline of its points, not a polyline");
            ui.checkbox(&mut d.parity, "ray parity")
                .on_hover_text("the ray from the picked point and its crossings with the loops: odd for the outer loop and even for every hole is on the surface (lecture Fig. 7.10)");
            if ui
                .add_enabled(trimmed, egui::Button::new("Remove the trim"))
                .on_hover_text("the whole surface again")
                .on_disabled_hover_text("the surface is not trimmed")
                .clicked()
            {
                self.execute(Command::SetTrim {
                    object,
                    loops: Vec::new(),
                });
            }
        });
    }

    /// The screen positions of the points of every trim loop of `object`
    /// in the last frame, loop by loop.
    pub fn trim_screen_positions(&self, object: usize) -> Vec<Vec<Pos2>> {
        let Some(o) = self.doc.scene.objects.get(object) else {
            return Vec::new();
        };
        let (Some(s), Some(loops)) = (o.surface(), o.trim_loops()) else {
            return Vec::new();
        };
        let (du, dv) = casteljau::surface::ParamSurface::domain(s);
        let sq = crate::domain_view::domain_square(self.domain_rect);
        loops
            .iter()
            .map(|l| {
                l.points
                    .iter()
                    .map(|p| to_screen(sq, DVec2::new(du.local(p.x), dv.local(p.y))))
                    .collect()
            })
            .collect()
    }

    /// The trim's input on the domain view `sq` of `object`: drawing,
    /// closing, cancelling, dragging. Whether it took the pointer (a click
    /// or drag that does not pick `(u, v)`).
    pub(crate) fn trim_input(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        sq: Rect,
        object: usize,
    ) -> bool {
        let Some(s) = self.doc.scene.objects[object].surface() else {
            return false;
        };
        let domain = casteljau::surface::ParamSurface::domain(s);
        let (du, dv) = domain;
        let global = |p: Pos2| {
            let l = to_local(sq, p);
            DVec2::new(du.global(l.x), dv.global(l.y))
        };
        if self.trim_draft.tool == DomainTool::Split {
            if response.clicked()
                && let Some(p) = response.interact_pointer_pos()
            {
                let l = to_local(sq, p);
                self.surface_uv = [l.x, l.y];
                self.trim_draft.tool = DomainTool::Pick;
                self.execute(Command::SplitSurface {
                    object,
                    at: global(p),
                });
            }
            return response.clicked() || response.dragged();
        }
        let loops = self.doc.scene.objects[object]
            .trim_loops()
            .map(<[TrimLoop]>::to_vec)
            .unwrap_or_default();
        let screens = self.trim_screen_positions(object);
        let near = |p: Pos2| -> Option<(usize, usize)> {
            let mut best = None;
            let mut best_d = 8.0f32;
            for (l, pts) in screens.iter().enumerate() {
                for (k, q) in pts.iter().enumerate() {
                    if q.distance(p) < best_d {
                        best_d = q.distance(p);
                        best = Some((l, k));
                    }
                }
            }
            best
        };
        let drawing = matches!(self.trim_draft.tool, DomainTool::Outer | DomainTool::Hole);
        let close = |s: &mut Session| {
            let d = &mut s.trim_draft;
            if d.points.len() < 3 {
                s.status = "a trim loop needs at least 3 points".into();
                return;
            }
            let new = TrimLoop {
                points: std::mem::take(&mut d.points),
                spline: d.spline,
            };
            let hole = d.tool == DomainTool::Hole;
            d.tool = DomainTool::Pick;
            s.execute(Command::SetTrim {
                object,
                loops: with_loop(&loops, new, hole, domain),
            });
        };
        if drawing {
            let (enter, escape) = ui.input(|i| {
                (
                    i.key_pressed(egui::Key::Enter),
                    i.key_pressed(egui::Key::Escape),
                )
            });
            if escape || response.secondary_clicked() {
                self.trim_draft.points.clear();
                self.trim_draft.tool = DomainTool::Pick;
                self.status = "trim loop cancelled".into();
                return true;
            }
            if enter {
                close(self);
                return true;
            }
            if response.clicked()
                && let Some(p) = response.interact_pointer_pos()
            {
                let first = self
                    .trim_draft
                    .points
                    .first()
                    .map(|f| to_screen(sq, DVec2::new(du.local(f.x), dv.local(f.y))));
                if first.is_some_and(|f| f.distance(p) < 8.0) && self.trim_draft.points.len() >= 3 {
                    close(self);
                } else {
                    self.trim_draft.points.push(global(p));
                    self.status = format!(
                        "trim loop: {} points; click the first one or press Enter to close it",
                        self.trim_draft.points.len()
                    );
                }
            }
            return true;
        }
        // dragging a loop's point
        let origin = ui.input(|i| i.pointer.press_origin());
        if response.drag_started()
            && let Some(p) = origin
            && let Some(hit) = near(p)
        {
            self.trim_drag = Some(hit);
            self.doc.begin_gesture();
        }
        let Some((l, k)) = self.trim_drag else {
            return false;
        };
        if response.dragged()
            && let Some(p) = response.interact_pointer_pos()
        {
            let mut next = loops.clone();
            if let Some(q) = next.get_mut(l).and_then(|lp| lp.points.get_mut(k)) {
                *q = global(p);
            }
            if let Err(e) = self.doc.gesture_step(&Command::SetTrim {
                object,
                loops: next,
            }) {
                self.status = format!("refused: {e}");
            }
        }
        if response.drag_stopped() {
            self.trim_drag = None;
            if self.doc.end_gesture() {
                // a refusal on the way says where the point stopped, and why
                self.status = match self.status.strip_prefix("refused: ") {
                    Some(why) => {
                        format!("moved point {k} of trim loop {l} as far as it goes: {why}")
                    }
                    None => format!("moved point {k} of trim loop {l}"),
                };
            }
        }
        true
    }

    /// Paints the trim loops, the loop being drawn and the ray-parity test
    /// on the domain view `sq` of `object`, the picked point being
    /// `picked`; returns what the parities decide, in words.
    pub(crate) fn trim_paint(
        &self,
        painter: &egui::Painter,
        sq: Rect,
        object: usize,
        picked: DVec2,
        hover: Option<Pos2>,
    ) -> Option<String> {
        let s = self.doc.scene.objects[object].surface()?;
        let (du, dv) = casteljau::surface::ParamSurface::domain(s);
        let at = |p: DVec2| to_screen(sq, DVec2::new(du.local(p.x), dv.local(p.y)));
        let loops = self.doc.scene.objects[object].trim_loops().unwrap_or(&[]);
        for (l, lp) in loops.iter().enumerate() {
            let color = if l == 0 { OUTER } else { HOLE };
            let curve: Vec<Pos2> = lp.polyline().into_iter().map(at).collect();
            painter.add(egui::Shape::line(curve, Stroke::new(2.0, color)));
            let pts: Vec<Pos2> = lp.points.iter().map(|p| at(*p)).collect();
            if lp.spline {
                let mut closed = pts.clone();
                closed.push(pts[0]);
                crate::draw::dashed(
                    painter,
                    &closed,
                    Stroke::new(1.0, color.gamma_multiply(0.6)),
                );
            }
            for p in &pts {
                painter.circle_filled(*p, 4.0, color);
            }
        }
        let draft = &self.trim_draft;
        if !draft.points.is_empty() {
            let mut pts: Vec<Pos2> = draft.points.iter().map(|p| at(*p)).collect();
            if let Some(h) = hover {
                pts.push(h);
            }
            painter.add(egui::Shape::line(pts.clone(), Stroke::new(1.5, DRAFT)));
            for p in &pts[..draft.points.len()] {
                painter.circle_filled(*p, 4.0, DRAFT);
            }
            painter.circle_stroke(pts[0], 8.0, Stroke::new(1.0, DRAFT));
        }
        if !draft.parity || loops.is_empty() {
            return None;
        }
        // the ray-parity test of the picked point
        let from = at(picked);
        painter.line_segment(
            [from, Pos2::new(sq.right() + 6.0, from.y)],
            Stroke::new(1.2, Color32::WHITE),
        );
        let mut lines = Vec::new();
        let mut inside = true;
        for (l, lp) in loops.iter().enumerate() {
            let Ok(c) = lp.contour() else { continue };
            let Ok(hits) = c.ray_crossings(picked) else {
                continue;
            };
            for h in &hits {
                let p = at(*h);
                let d = 4.0;
                let stroke = Stroke::new(2.0, Color32::WHITE);
                painter.line_segment([p - Vec2::splat(d), p + Vec2::splat(d)], stroke);
                painter.line_segment([p + Vec2::new(-d, d), p + Vec2::new(d, -d)], stroke);
            }
            let odd = hits.len() % 2 == 1;
            let (what, meaning) = if l == 0 {
                (
                    "the outer loop".to_owned(),
                    if odd {
                        "odd: inside it"
                    } else {
                        "even: outside it"
                    },
                )
            } else {
                (
                    format!("hole {l}"),
                    if odd {
                        "odd: in the hole"
                    } else {
                        "even: not in it"
                    },
                )
            };
            inside &= if l == 0 { odd } else { !odd };
            let times = match hits.len() {
                0 => "not crossed".to_owned(),
                1 => "crossed once".to_owned(),
                n => format!("crossed {n} times"),
            };
            lines.push(format!("{what}: {times} ({meaning})"));
        }
        lines.push(if inside {
            "so the picked point belongs to the trimmed surface".to_owned()
        } else {
            "so the picked point is trimmed away".to_owned()
        });
        Some(lines.join("\n"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hole_without_an_outer_loop_gets_the_domain_and_an_outer_loop_replaces() {
        let d = (Interval::UNIT, Interval::UNIT);
        let tri = |a: f64| TrimLoop {
            points: vec![
                DVec2::new(a, a),
                DVec2::new(a + 0.1, a),
                DVec2::new(a, a + 0.1),
            ],
            spline: false,
        };
        let l = with_loop(&[], tri(0.4), true, d);
        assert_eq!(l.len(), 2);
        assert_eq!(l[0], domain_loop(Interval::UNIT, Interval::UNIT));
        let l = with_loop(&l, tri(0.1), false, d);
        assert_eq!((l.len(), &l[0]), (2, &tri(0.1)));
        let l = with_loop(&l, tri(0.7), true, d);
        assert_eq!(l.len(), 3);
        assert_eq!(with_loop(&[], tri(0.2), false, d), vec![tri(0.2)]);
    }
}
