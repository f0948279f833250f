//! What the views and tools draw with: the colours, the screen polylines
//! of objects (the core's adaptive flattening), dashed lines, and the
//! geometry of the knot ruler.

use casteljau::KnotVector;
use casteljau::glam::DVec2;
use egui::{Color32, Pos2, Rect, Shape, Stroke};

use crate::document::scene::SceneObject;
use crate::view::View;

/// Colours of the canvas.
pub(crate) const CURVE: Color32 = Color32::from_rgb(66, 135, 245);
pub(crate) const POLYGON: Color32 = Color32::from_gray(140);
pub(crate) const HANDLE: Color32 = Color32::from_rgb(240, 240, 240);
pub(crate) const SELECTED: Color32 = Color32::from_rgb(255, 170, 40);
pub(crate) const GHOST: Color32 = Color32::from_rgb(200, 120, 120);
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
/// Bézier spline the joins once), in the numbering of [`crate::document::Command::MovePoint`].
pub fn handles(o: &SceneObject) -> Vec<DVec2> {
    o.points2().into_owned()
}

/// The global parameter of local `t ∈ [0, 1]`.
pub fn global_t(o: &SceneObject, t: f64) -> f64 {
    o.domain().global(t)
}

/// The point at `u` of a planar object (the xy of a space curve).
pub fn eval2(o: &SceneObject, u: f64) -> DVec2 {
    match (o.curve2(), o.curve3()) {
        (Some(c), _) => c.eval(u),
        (None, Some(c)) => c.eval(u).truncate(),
        (None, None) => DVec2::NAN,
    }
}

/// The parameter of the point of `o` nearest to `p`.
pub(crate) fn nearest_param(o: &SceneObject, p: DVec2) -> Option<f64> {
    o.curve2()?.nearest(p, 1e-10).ok().map(|n| n.param)
}

/// A polyline of a planar curve within half a pixel at the zoom `scale`
/// (pixels per unit).
pub(crate) fn samples(o: &SceneObject, scale: f64) -> Vec<DVec2> {
    let Some(c) = o.curve2() else {
        return Vec::new();
    };
    crate::document::kind::polyline(c, 0.5 / scale)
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

/// The levels of a de Casteljau or de Boor scheme, one colour each, the
/// last point ringed.
pub(crate) fn draw_levels(painter: &egui::Painter, view: &View, rect: Rect, levels: &[Vec<DVec2>]) {
    let to = |p: DVec2| view.to_screen(rect, p);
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

/// The knot ruler: its margin at both ends.
pub(crate) const MARGIN: f32 = 16.0;

/// The full range of the knot vector shown on the ruler.
pub(crate) fn range(k: &KnotVector) -> (f64, f64) {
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
pub(crate) fn pick_knot(rect: Rect, k: &KnotVector, x: f32) -> Option<usize> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use egui::Vec2;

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
