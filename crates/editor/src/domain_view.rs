//! The parameter domain of the selected surface, linked to the 3D view
//! (lecture Fig. 7.2: the map from the rectangle of parameters to the
//! surface): the rectangle `[u0, u1] × [v0, v1]` with, for a spline
//! surface, the knot lines of both parameters, the span pair under the
//! picked point (whose local convex hull the 3D view shows) and the
//! support of the selected control point; for every surface, the picked
//! point and the point under the pointer in either view. Click or drag
//! to pick `(u, v)`.

use casteljau::glam::DVec2;
use casteljau::surface::Direction;
use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};

use crate::session::Session;

const KNOT_LINE: Color32 = Color32::from_rgb(70, 95, 140);
const SPAN: Color32 = Color32::from_rgba_premultiplied(55, 18, 50, 60);
const SUPPORT: Color32 = Color32::from_rgba_premultiplied(30, 60, 30, 60);
const PICK: Color32 = Color32::from_rgb(235, 90, 210);
const REGION: Color32 = Color32::from_rgb(240, 190, 80);

/// The square on the screen that shows the unit square of local
/// parameters (`u` to the right, `v` up) inside `rect`.
pub fn domain_square(rect: Rect) -> Rect {
    let side = (rect.width().min(rect.height()) - 56.0).max(40.0);
    Rect::from_center_size(rect.center() + Vec2::new(0.0, -8.0), Vec2::splat(side))
}

/// The screen point of local parameters `l` in `sq`.
pub fn to_screen(sq: Rect, l: DVec2) -> Pos2 {
    Pos2::new(
        sq.left() + l.x as f32 * sq.width(),
        sq.bottom() - l.y as f32 * sq.height(),
    )
}

/// The local parameters of screen point `p` in `sq` (clamped to the unit
/// square).
pub fn to_local(sq: Rect, p: Pos2) -> DVec2 {
    DVec2::new(
        f64::from((p.x - sq.left()) / sq.width()),
        f64::from((sq.bottom() - p.y) / sq.height()),
    )
    .clamp(DVec2::ZERO, DVec2::ONE)
}

impl Session {
    /// The domain view of surface `object` in a `size` area.
    pub(crate) fn domain_ui(&mut self, ui: &mut egui::Ui, size: Vec2, object: usize) {
        let Some(domain) = self.doc.scene.objects[object]
            .param_surface()
            .map(|s| s.domain())
        else {
            return;
        };
        // the knots, spans and supports of a spline surface (a single
        // patch that is not one has none)
        let spline = self.doc.scene.objects[object].surface().cloned();
        // another surface than the last frame's: the loop being drawn, a
        // trim drag and the hovered point belonged to that one
        let id = self.doc.scene.objects.id(object);
        if self.trim_draft.object != Some(id) {
            self.trim_draft.points.clear();
            self.trim_draft.tool = crate::session::DomainTool::Pick;
            self.trim_draft.object = Some(id);
            if self.trim_drag.take().is_some() {
                self.doc.end_gesture();
            }
            self.hover_uv = None;
        }
        let (du, dv) = domain;
        let local = |g: DVec2| DVec2::new(du.local(g.x), dv.local(g.y));
        let global = |l: DVec2| DVec2::new(du.global(l.x), dv.global(l.y));
        // the trim tools, for a surface that can be trimmed
        let trims = self.doc.scene.objects[object].trim_loops().is_some();
        let bar = ui.allocate_ui(Vec2::new(size.x, 48.0), |ui| {
            ui.set_min_size(Vec2::new(size.x, 48.0));
            if trims {
                self.trim_toolbar(ui, object);
            } else {
                ui.weak(self.doc.scene.objects[object].domain_note());
            }
        });
        // below the square: the ray-parity test in words
        let words = 64.0;
        let rest = Vec2::new(
            size.x,
            (size.y - bar.response.rect.height() - 4.0 - words).max(60.0),
        );
        let (response, painter) = ui.allocate_painter(rest, Sense::click_and_drag());
        let rect = response.rect;
        self.domain_rect = rect;
        painter.rect_filled(rect, 0.0, Color32::from_gray(24));
        let sq = domain_square(rect);
        let tri = self.doc.scene.objects[object].triangular();
        if tri {
            // the triangle of barycentric coordinates in the square
            painter.rect_filled(sq, 0.0, Color32::from_gray(28));
            painter.add(egui::Shape::convex_polygon(
                [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]
                    .map(|(u, v)| to_screen(sq, DVec2::new(u, v)))
                    .to_vec(),
                Color32::from_gray(40),
                Stroke::new(1.0, Color32::from_gray(150)),
            ));
        } else {
            painter.rect_filled(sq, 0.0, Color32::from_gray(34));
        }

        // the trim's clicks and drags, else the picked point: click or drag
        let trimming = self.trim_input(ui, &response, sq, object);
        if !trimming
            && (response.clicked() || response.dragged())
            && let Some(p) = response.interact_pointer_pos()
        {
            let l = to_local(sq, p);
            let l = if tri {
                crate::document::kinds::triangular::into_triangle(l)
            } else {
                l
            };
            self.surface_uv = [l.x, l.y];
            if tri && self.click_split && response.clicked() {
                self.split_triangle_at(object, global(l));
            }
        }
        let picked = global(DVec2::from(self.surface_uv));

        // the span pair under the picked point and the support of the
        // selected control point
        let span_rect = |a: (f64, f64), b: (f64, f64)| {
            Rect::from_two_pos(
                to_screen(sq, local(DVec2::new(a.0, b.0))),
                to_screen(sq, local(DVec2::new(a.1, b.1))),
            )
        };
        let knots = spline.as_ref().map(|s| {
            let h = s.homogeneous();
            (h.knots_u().clone(), h.knots_v().clone(), h.shape().1)
        });
        let spans = knots
            .as_ref()
            .map(|(ku, kv, _)| (ku.span(picked.x), kv.span(picked.y)));
        if let (Some((ku, kv, _)), Some((Ok(iu), Ok(iv)))) = (&knots, spans) {
            let (tu, tv) = (ku.knots(), kv.knots());
            painter.rect_filled(
                span_rect((tu[iu], tu[iu + 1]), (tv[iv], tv[iv + 1])),
                0.0,
                SPAN,
            );
        }
        if let (Some(s), Some((_, _, cols))) = (&spline, &knots)
            && let Some(k) = self.selection.point
            && let Ok((su, sv)) = s.support(k / cols, k % cols)
        {
            painter.rect_filled(
                span_rect((su.start(), su.end()), (sv.start(), sv.end())),
                0.0,
                SUPPORT,
            );
        }

        // the knot lines of both parameters, the boundary brighter
        let font = FontId::proportional(10.0);
        let lines = match &knots {
            Some((ku, kv, _)) => vec![(Direction::U, ku.distinct()), (Direction::V, kv.distinct())],
            // the triangle is outlined already
            None if tri => Vec::new(),
            None => vec![
                (Direction::U, vec![(du.start(), 1), (du.end(), 1)]),
                (Direction::V, vec![(dv.start(), 1), (dv.end(), 1)]),
            ],
        };
        for (dir, distinct) in lines {
            // labels at least 30 points apart (a dense knot vector labels
            // some of its knots; the ends always)
            let mut last_label: Option<f32> = None;
            let count = distinct.len();
            for (n, (t, m)) in distinct.into_iter().enumerate() {
                let l = match dir {
                    Direction::U => du.local(t),
                    Direction::V => dv.local(t),
                };
                if !(0.0..=1.0).contains(&l) {
                    continue;
                }
                let edge = l == 0.0 || l == 1.0;
                let stroke = Stroke::new(
                    if m > 1 && !edge { 2.0 } else { 1.0 },
                    if edge {
                        Color32::from_gray(150)
                    } else {
                        KNOT_LINE
                    },
                );
                let (a, b, label, align) = match dir {
                    Direction::U => (
                        to_screen(sq, DVec2::new(l, 0.0)),
                        to_screen(sq, DVec2::new(l, 1.0)),
                        to_screen(sq, DVec2::new(l, 0.0)) + Vec2::new(0.0, 3.0),
                        Align2::CENTER_TOP,
                    ),
                    Direction::V => (
                        to_screen(sq, DVec2::new(0.0, l)),
                        to_screen(sq, DVec2::new(1.0, l)),
                        to_screen(sq, DVec2::new(0.0, l)) - Vec2::new(3.0, 0.0),
                        Align2::RIGHT_CENTER,
                    ),
                };
                painter.line_segment([a, b], stroke);
                let along = match dir {
                    Direction::U => label.x,
                    Direction::V => label.y,
                };
                let end = n == 0 || n + 1 == count;
                if end || last_label.is_none_or(|x| (x - along).abs() >= 30.0) {
                    painter.text(
                        label,
                        align,
                        format!("{t:.2}"),
                        font.clone(),
                        Color32::from_gray(150),
                    );
                    last_label = Some(along);
                }
            }
        }
        painter.text(
            sq.right_bottom() + Vec2::new(4.0, 14.0),
            Align2::RIGHT_TOP,
            "u",
            font.clone(),
            Color32::from_gray(180),
        );
        painter.text(
            sq.left_top() + Vec2::new(-4.0, -4.0),
            Align2::RIGHT_BOTTOM,
            "v",
            font.clone(),
            Color32::from_gray(180),
        );

        // the regions of a hierarchical surface's levels, the edited one filled
        for ([a, b], current) in self.doc.scene.objects[object].domain_regions() {
            let r = Rect::from_two_pos(to_screen(sq, local(a)), to_screen(sq, local(b)));
            if current {
                painter.rect_filled(r, 0.0, REGION.gamma_multiply(0.25));
            }
            painter.rect_stroke(
                r,
                0.0,
                Stroke::new(if current { 2.0 } else { 1.0 }, REGION),
                egui::StrokeKind::Middle,
            );
        }

        let parity = self.trim_paint(&painter, sq, object, picked, response.hover_pos());

        // the picked point and its isoparametric lines (of a triangle: u,
        // v and w constant, inside it)
        let pp = to_screen(sq, local(picked));
        let iso = Stroke::new(1.0, PICK.gamma_multiply(0.6));
        let segments = if tri {
            let l = local(picked);
            let w = 1.0 - l.x - l.y;
            [
                (DVec2::new(l.x, 0.0), DVec2::new(l.x, 1.0 - l.x)),
                (DVec2::new(0.0, l.y), DVec2::new(1.0 - l.y, l.y)),
                (DVec2::new(0.0, 1.0 - w), DVec2::new(1.0 - w, 0.0)),
            ]
            .map(|(a, b)| Some([to_screen(sq, a), to_screen(sq, b)]))
        } else {
            [
                Some([Pos2::new(pp.x, sq.top()), Pos2::new(pp.x, sq.bottom())]),
                Some([Pos2::new(sq.left(), pp.y), Pos2::new(sq.right(), pp.y)]),
                None,
            ]
        };
        for seg in segments.into_iter().flatten() {
            painter.line_segment(seg, iso);
        }
        painter.circle_filled(pp, 4.5, PICK);

        // the point under the pointer, here or on the surface in 3D
        let here = response
            .hover_pos()
            .filter(|p| sq.expand(4.0).contains(*p))
            .map(|p| to_local(sq, p))
            .filter(|l| !tri || l.x + l.y <= 1.0 + 1e-3)
            .map(global);
        if let Some(g) = here.or(self.hover_uv) {
            let p = to_screen(sq, local(g));
            painter.circle_stroke(p, 6.0, Stroke::new(1.5, Color32::WHITE));
        }
        // where a click splits the patch: the point snapped onto an edge
        if tri
            && self.click_split
            && let Some(g) = here
            && let Ok(b) = crate::document::kinds::triangular::snapped(
                crate::document::kinds::triangular::barycentric(g),
            )
        {
            painter.circle_stroke(
                to_screen(sq, DVec2::new(b[0], b[1])),
                8.0,
                Stroke::new(2.0, REGION),
            );
        }
        self.hover_uv_domain = here;
        let caption = match (here.or(self.hover_uv), tri) {
            (Some(g), true) => format!(
                "(u, v, w) = ({:.3}, {:.3}, {:.3})",
                g.x,
                g.y,
                1.0 - g.x - g.y
            ),
            (Some(g), false) => format!("(u, v) = ({:.3}, {:.3})", g.x, g.y),
            (None, true) => format!(
                "picked ({:.3}, {:.3}, {:.3})",
                picked.x,
                picked.y,
                1.0 - picked.x - picked.y
            ),
            (None, false) => format!("picked ({:.3}, {:.3})", picked.x, picked.y),
        };
        let how = match (tri, self.click_split) {
            (true, true) => "click to split there (near an edge: 1-to-2 on it)",
            (true, false) => "click or drag to pick a point of the triangle",
            _ => "click or drag to pick (u, v)",
        };
        painter.text(
            Pos2::new(rect.left() + 8.0, rect.top() + 6.0),
            Align2::LEFT_TOP,
            format!("parameter domain · {caption}\n{how}"),
            FontId::proportional(12.0),
            Color32::from_gray(200),
        );
        ui.allocate_ui(Vec2::new(size.x, words), |ui| {
            ui.set_min_size(Vec2::new(size.x, words));
            if let Some(text) = parity {
                ui.label(text);
            }
        });
    }
}
