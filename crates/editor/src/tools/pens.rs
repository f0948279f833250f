//! The pens: canvas tools that create curves from clicked points — a
//! Bézier pen, the interpolating pens (Catmull-Rom, lecture Thm. 3.8; the
//! chapter's C1 interpolant and single interpolating Bézier curve, chapter
//! §6.12; cubic B-spline interpolation, lecture §4.6.2), least-squares
//! fitting (lecture §4.6.3), and the conic, circle and arc tools (lecture
//! §5.1) — with their panel and overlays (the placed points, a live
//! preview, and the parameter ticks and residuals of the last fit).
//! Building a curve is a pure function of the points and options, so it is
//! tested without a UI.

use casteljau::curve::bspline::{
    CubicEnds, Parametrization, fit_least_squares, interpolate_cubic, parametrize,
};
use casteljau::curve::interpolate::{
    CatmullRomEnds, CatmullRomTangents, catmull_rom, chapter_interpolant, interpolating_bezier,
};
use casteljau::glam::DVec2;
use casteljau::{BezierCurve, Interval, KnotVector, NurbsCurve, RationalBezierCurve};

use egui::{Align2, Color32, FontId, Key, Pos2, Rect, Shape, Stroke, Vec2};

use super::{CanvasTool, Tool};
use crate::document::command::Command;
use crate::document::kinds::{BSplineObject, BezierObject, NurbsObject, SplineObject};
use crate::document::scene::SceneObject;
use crate::draw::{PEN, SNAP, dashed, eval2, samples};
use crate::session::Session;
pub use crate::session::{DataFit, PenOptions};

/// What a pen creates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PenKind {
    /// A Bézier curve on the clicked control points.
    Bezier,
    /// A Catmull-Rom spline through the points.
    CatmullRom,
    /// The chapter's C1 cubic interpolant.
    Chapter,
    /// One Bézier curve through all the points (chapter §6.12).
    BezierThrough,
    /// An interpolating cubic B-spline.
    Interpolate,
    /// A least-squares cubic B-spline.
    Fit,
    /// A conic arc: rational quadratic on three points.
    Conic,
    /// A circle: centre and a rim point.
    Circle,
    /// A circular arc through three points.
    Arc,
}

/// A new curve, and a line for the status bar.
pub struct Built {
    /// The object.
    pub object: SceneObject,
    /// What was made (a residual, a conic type, ...).
    pub note: String,
    /// The parameters of the data points, for interpolation and fitting.
    pub params: Option<Vec<f64>>,
}

fn err(e: casteljau::Error) -> String {
    e.to_string()
}

/// The circle through three points: centre and radius, or `None` for
/// (nearly) collinear points.
pub fn circumcircle(a: DVec2, b: DVec2, c: DVec2) -> Option<(DVec2, f64)> {
    let (ab, ac) = (b - a, c - a);
    let d = 2.0 * ab.perp_dot(ac);
    let scale = ab.length_squared().max(ac.length_squared());
    if d.abs() <= 1e-12 * scale || !d.is_finite() {
        return None;
    }
    let m = a + (ab.perp() * ac.length_squared() - ac.perp() * ab.length_squared()) / d;
    Some((m, (a - m).length()))
}

/// Builds the curve of a pen from its points.
///
/// # Errors
/// A message: too few points, coincident points, collinear arc points, a
/// weight ≤ 0, or what the construction refuses.
pub fn build(kind: PenKind, pts: &[DVec2], opts: &PenOptions) -> Result<Built, String> {
    let need = |n: usize| -> Result<(), String> {
        if pts.len() < n {
            Err(format!(
                "this tool needs at least {n} points, got {}",
                pts.len()
            ))
        } else {
            Ok(())
        }
    };
    let params = || parametrize(pts, opts.parametrization, Interval::UNIT).map_err(err);
    let built = |object, note: String, params| Built {
        object,
        note,
        params,
    };
    match kind {
        PenKind::Bezier => {
            need(2)?;
            let c = BezierCurve::new(pts.to_vec()).map_err(err)?;
            let n = c.degree();
            Ok(built(
                SceneObject::from(BezierObject::new(format!("Bézier of degree {n}"), c)),
                format!("Bézier curve of degree {n}"),
                None,
            ))
        }
        PenKind::CatmullRom => {
            need(2)?;
            let u = params()?;
            let s = catmull_rom(pts, &u, CatmullRomEnds::Natural, CatmullRomTangents::Secant)
                .map_err(err)?;
            Ok(built(
                SceneObject::from(SplineObject::new("Catmull-Rom", s)),
                format!("Catmull-Rom spline through {} points", pts.len()),
                Some(u),
            ))
        }
        PenKind::Chapter => {
            need(2)?;
            let s = chapter_interpolant(pts).map_err(err)?;
            let u = (0..pts.len()).map(|i| i as f64).collect();
            Ok(built(
                SceneObject::from(SplineObject::new("interpolant", s)),
                format!("C1 cubic interpolant through {} points", pts.len()),
                Some(u),
            ))
        }
        PenKind::BezierThrough => {
            need(2)?;
            let u = params()?;
            let c = interpolating_bezier(pts, &u).map_err(err)?;
            let n = c.degree();
            Ok(built(
                SceneObject::from(BezierObject::new(
                    format!("Bézier of degree {n} through points"),
                    c,
                )),
                format!(
                    "Bézier of degree {n} through {} points ({:?} parameters)",
                    pts.len(),
                    opts.parametrization
                ),
                Some(u),
            ))
        }
        PenKind::Interpolate => {
            need(2)?;
            let u = params()?;
            let c = interpolate_cubic(pts, &u, CubicEnds::Natural).map_err(err)?;
            Ok(built(
                SceneObject::from(BSplineObject::new("interpolating B-spline", c)),
                format!(
                    "natural cubic through {} points ({:?} parameters)",
                    pts.len(),
                    opts.parametrization
                ),
                Some(u),
            ))
        }
        PenKind::Fit => {
            let m = opts.fit_controls.max(4);
            need(m)?;
            let u = params()?;
            let knots = KnotVector::clamped(m, 3, 0.0, 1.0).map_err(err)?;
            let c = fit_least_squares(pts, &u, None, knots).map_err(err)?;
            let (max, rms) = residual(pts, &u, |x| c.eval(x));
            Ok(built(
                SceneObject::from(BSplineObject::new(format!("fit, {m} points"), c)),
                format!(
                    "least-squares cubic, {m} control points: residual max {max:.4}, rms {rms:.4}"
                ),
                Some(u),
            ))
        }
        PenKind::Conic => {
            need(3)?;
            let w = opts.conic_weight;
            if !(w > 0.0 && w.is_finite()) {
                return Err("the conic weight must be positive".into());
            }
            let pts3 = pts[..3].to_vec();
            let r = RationalBezierCurve::new(pts3.clone(), vec![1.0, w, 1.0]).map_err(err)?;
            let kind = r.conic_type().map_err(err)?;
            let knots = KnotVector::clamped(3, 2, 0.0, 1.0).map_err(err)?;
            let c = NurbsCurve::new(knots, pts3, vec![1.0, w, 1.0]).map_err(err)?;
            Ok(built(
                SceneObject::from(NurbsObject::new(format!("conic ({kind:?})"), c)),
                format!("rational quadratic, w1 = {w}: {kind:?}"),
                None,
            ))
        }
        PenKind::Circle => {
            need(2)?;
            let r = (pts[1] - pts[0]).length();
            let c = NurbsCurve::circle(pts[0], r).map_err(err)?;
            Ok(built(
                SceneObject::from(NurbsObject::new("circle", c)),
                format!("exact circle of radius {r:.4}"),
                None,
            ))
        }
        PenKind::Arc => {
            need(3)?;
            let (m, r) = circumcircle(pts[0], pts[1], pts[2])
                .ok_or_else(|| "the three points are collinear: no arc".to_owned())?;
            let ang = |p: DVec2| (p - m).y.atan2((p - m).x);
            let tau = std::f64::consts::TAU;
            let (a0, a1, a2) = (ang(pts[0]), ang(pts[1]), ang(pts[2]));
            // counter-clockwise sweep from the start to the end; go the other
            // way when the middle point is not on it
            let ccw = |a: f64| (a - a0).rem_euclid(tau);
            let mut sweep = ccw(a2);
            if ccw(a1) > sweep {
                sweep -= tau;
            }
            let c = NurbsCurve::arc(m, r, a0, sweep).map_err(err)?;
            Ok(built(
                SceneObject::from(NurbsObject::new("arc", c)),
                format!("exact arc of radius {r:.4}, {:.1}°", sweep.to_degrees()),
                None,
            ))
        }
    }
}

/// The largest and root-mean-square distance between data points and the
/// curve at their parameters.
pub fn residual(pts: &[DVec2], params: &[f64], f: impl Fn(f64) -> DVec2) -> (f64, f64) {
    let d: Vec<f64> = pts
        .iter()
        .zip(params)
        .map(|(p, u)| (f(*u) - *p).length())
        .collect();
    let max = d.iter().fold(0.0f64, |a, b| a.max(*b));
    let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len().max(1) as f64).sqrt();
    (max, rms)
}

/// A pen: the points placed so far for a curve of kind `kind`. It builds
/// the curve when it has the points it needs (or on Enter), adds it and
/// hands over to the Select tool.
#[derive(Clone, Debug, PartialEq)]
pub struct PenTool {
    kind: PenKind,
    points: Vec<DVec2>,
}

impl PenTool {
    /// A pen with no points placed.
    pub fn new(kind: PenKind) -> Self {
        PenTool {
            kind,
            points: Vec::new(),
        }
    }

    /// The points placed so far.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// Builds the curve from the placed points and adds it to the
    /// document (selected); the Select tool follows. A refusal (too few
    /// points, coincident ones) keeps the pen and its points.
    pub fn finish(&mut self, s: &mut Session) -> Option<Tool> {
        match build(self.kind, &self.points, &s.pen_options) {
            Ok(b) => {
                let pts = std::mem::take(&mut self.points);
                s.execute(Command::AddObject(b.object));
                let object = s.doc.scene.objects.len() - 1;
                s.data_fit = b.params.map(|params| DataFit {
                    object,
                    points: pts,
                    params,
                });
                // back to selection, so that the next drag edits the new curve
                s.status = format!("{}; the Select tool is on again", b.note);
                Some(Tool::Select)
            }
            Err(e) => {
                s.status = format!("refused: {e}");
                None
            }
        }
    }
}

impl CanvasTool for PenTool {
    fn id(&self) -> Tool {
        Tool::Pen(self.kind)
    }

    fn input(
        &mut self,
        s: &mut Session,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: Rect,
    ) -> Option<Tool> {
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let p = snapped(s, s.view.to_scene(rect, pos));
            self.points.push(p);
            s.status = format!("{} point(s): {}", self.points.len(), self.id().hint());
        }
        if response.dragged() {
            s.view.pan(response.drag_delta());
        }
        let done = self
            .id()
            .points_needed()
            .is_some_and(|n| self.points.len() >= n)
            || (!ui.ctx().egui_wants_keyboard_input() && ui.input(|i| i.key_pressed(Key::Enter)));
        if done { self.finish(s) } else { None }
    }

    fn panel(&mut self, s: &mut Session, ui: &mut egui::Ui) -> Option<Tool> {
        let kind = self.kind;
        ui.heading(self.id().name());
        ui.label(self.id().hint());
        ui.label(format!("{} point(s) placed", self.points.len()));
        let o = &mut s.pen_options;
        if matches!(
            kind,
            PenKind::CatmullRom | PenKind::Interpolate | PenKind::Fit
        ) {
            egui::ComboBox::from_label("parameters")
                .selected_text(format!("{:?}", o.parametrization))
                .show_ui(ui, |ui| {
                    for p in [
                        Parametrization::Uniform,
                        Parametrization::Chordal,
                        Parametrization::Centripetal,
                    ] {
                        ui.selectable_value(&mut o.parametrization, p, format!("{p:?}"));
                    }
                });
        }
        if kind == PenKind::Fit {
            ui.add(egui::Slider::new(&mut o.fit_controls, 4..=30).text("control points"));
        }
        if kind == PenKind::Conic {
            ui.add(
                egui::Slider::new(&mut o.conic_weight, 0.05..=5.0)
                    .logarithmic(true)
                    .text("w1"),
            );
            let t = if o.conic_weight < 1.0 {
                "ellipse"
            } else if o.conic_weight > 1.0 {
                "hyperbola"
            } else {
                "parabola"
            };
            ui.label(format!("type: {t}"));
        }
        let mut next = None;
        ui.horizontal(|ui| {
            if ui.button("Finish (Enter)").clicked() {
                next = self.finish(s);
            }
            if ui.button("Cancel (Esc)").clicked() {
                next = Some(Tool::Select);
            }
        });
        next
    }

    fn draw(&self, s: &Session, painter: &egui::Painter, rect: Rect, hover: Option<Pos2>) {
        if self.points.is_empty() {
            return;
        }
        let mut pts: Vec<Pos2> = self
            .points
            .iter()
            .map(|p| s.view.to_screen(rect, *p))
            .collect();
        for p in &pts {
            painter.circle_filled(*p, 4.0, PEN);
        }
        if let Some(h) = hover {
            pts.push(h);
        }
        dashed(painter, &pts, Stroke::new(1.0, PEN));
        let under = hover.map(|h| snapped(s, s.view.to_scene(rect, h)));
        if let Some(object) = self.preview(s, under) {
            let preview = samples(&object, s.view.scale);
            painter.add(Shape::line(
                preview.iter().map(|p| s.view.to_screen(rect, *p)).collect(),
                Stroke::new(1.5, PEN),
            ));
        }
    }

    fn is_idle(&self) -> bool {
        self.points.is_empty()
    }
}

impl PenTool {
    /// The curve the pen would make if the next click were at `next` (the
    /// point under the pointer; while the pen still needs points), or else
    /// from the points placed so far: the live preview, for every pen
    /// (a circle shows from its first point on).
    pub fn preview(&self, s: &Session, next: Option<DVec2>) -> Option<SceneObject> {
        let room = self
            .id()
            .points_needed()
            .is_none_or(|n| self.points.len() < n);
        if let Some(p) = next.filter(|_| room) {
            let mut pts = self.points.clone();
            pts.push(p);
            if let Ok(b) = build(self.kind, &pts, &s.pen_options) {
                return Some(b.object);
            }
        }
        build(self.kind, &self.points, &s.pen_options)
            .ok()
            .map(|b| b.object)
    }
}

/// `p` on the snapping grid when snapping is on.
fn snapped(s: &Session, p: DVec2) -> DVec2 {
    if s.overlays.snap {
        (p / SNAP).round() * SNAP
    } else {
        p
    }
}

impl Session {
    /// The data of the last interpolation or fit: the points, the curve
    /// point at each parameter (the tick), and the residual between them.
    pub(crate) fn draw_data_fit(&self, painter: &egui::Painter, rect: Rect) {
        let Some(fit) = &self.data_fit else { return };
        let Some(o) = self.doc.scene.objects.get(fit.object) else {
            return;
        };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        for (p, u) in fit.points.iter().zip(&fit.params) {
            let q = eval2(o, *u);
            painter.line_segment(
                [to(*p), to(q)],
                Stroke::new(1.5, Color32::from_rgb(255, 80, 80)),
            );
            painter.rect_stroke(
                Rect::from_center_size(to(*p), Vec2::splat(7.0)),
                0.0,
                Stroke::new(1.2, PEN),
                egui::StrokeKind::Middle,
            );
            painter.circle_filled(to(q), 2.5, Color32::WHITE);
            painter.text(
                to(q) + Vec2::new(4.0, -4.0),
                Align2::LEFT_BOTTOM,
                format!("{u:.2}"),
                FontId::proportional(9.0),
                Color32::from_gray(160),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pens_preview_their_curve_from_the_point_under_the_pointer() {
        let s = Session::new();
        let mut circle = PenTool::new(PenKind::Circle);
        assert!(circle.preview(&s, Some(DVec2::X)).is_none());
        circle.points.push(DVec2::ZERO);
        // one point placed: the circle through the pointer
        let c = circle.preview(&s, Some(DVec2::new(0.0, 2.0))).unwrap();
        let r = c.curve2().unwrap().eval(0.3).length();
        assert!((r - 2.0).abs() < 1e-12, "{r}");
        assert!(circle.preview(&s, None).is_none());
        // an arc and a conic show from their second point
        for kind in [PenKind::Arc, PenKind::Conic] {
            let mut pen = PenTool::new(kind);
            pen.points.extend([DVec2::ZERO, DVec2::new(1.0, 1.0)]);
            let o = pen.preview(&s, Some(DVec2::new(2.0, 0.0))).unwrap();
            let c = o.curve2().unwrap();
            let end = c.eval(c.domain().end());
            assert!((end - DVec2::new(2.0, 0.0)).length() < 1e-12, "{kind:?}");
        }
    }

    #[test]
    fn a_pen_keeps_its_points_until_it_can_build_then_hands_over_to_select() {
        let mut s = Session::new();
        let n = s.doc.scene.objects.len();
        let mut pen = PenTool::new(PenKind::Circle);
        pen.points.push(DVec2::ZERO);
        // one point is not a circle: refused, the point kept
        assert_eq!(pen.finish(&mut s), None);
        assert!(s.status.starts_with("refused"), "{}", s.status);
        assert_eq!(pen.points(), &[DVec2::ZERO]);
        assert!(!pen.is_idle() && s.doc.scene.objects.len() == n);
        pen.points.push(DVec2::new(2.0, 0.0));
        assert_eq!(pen.finish(&mut s), Some(Tool::Select));
        assert!(pen.is_idle());
        assert_eq!(s.doc.scene.objects.len(), n + 1);
        assert_eq!(s.selection.object, Some(n));
        assert_eq!(pen.id(), Tool::Pen(PenKind::Circle));
        // one undo step removes the new curve
        s.undo();
        assert_eq!(s.doc.scene.objects.len(), n);
    }

    fn pts() -> Vec<DVec2> {
        vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(3.0, 2.5),
            DVec2::new(4.0, 0.5),
            DVec2::new(6.0, 1.0),
            DVec2::new(7.0, 3.0),
            DVec2::new(8.0, 2.0),
        ]
    }

    #[test]
    fn interpolating_pens_pass_through_their_points() {
        let o = PenOptions::default();
        for kind in [
            PenKind::CatmullRom,
            PenKind::Chapter,
            PenKind::Interpolate,
            PenKind::BezierThrough,
        ] {
            let b = build(kind, &pts(), &o).unwrap();
            let u = b.params.unwrap();
            let eval = |x: f64| match &b.object {
                SceneObject::Bezier(BezierObject { curve, .. }) => curve.eval(x),
                SceneObject::BezierSpline(SplineObject { spline, .. }) => spline.eval(x),
                SceneObject::BSpline(BSplineObject { curve, .. }) => curve.eval(x),
                _ => unreachable!(),
            };
            let (max, _) = residual(&pts(), &u, eval);
            assert!(max < 1e-9, "{kind:?}: {max}");
        }
    }

    #[test]
    fn the_fit_reports_its_residual_and_needs_enough_points() {
        let o = PenOptions::default();
        let b = build(PenKind::Fit, &pts(), &o).unwrap();
        assert!(b.note.contains("residual"));
        assert!(build(PenKind::Fit, &pts()[..3], &o).is_err());
    }

    #[test]
    fn conic_type_follows_the_weight() {
        let p = &pts()[..3];
        for (w, name) in [(0.5, "Ellipse"), (1.0, "Parabola"), (2.0, "Hyperbola")] {
            let o = PenOptions {
                conic_weight: w,
                ..PenOptions::default()
            };
            assert!(build(PenKind::Conic, p, &o).unwrap().note.contains(name));
        }
        let bad = PenOptions {
            conic_weight: 0.0,
            ..PenOptions::default()
        };
        assert!(build(PenKind::Conic, p, &bad).is_err());
    }

    #[test]
    fn arcs_pass_through_their_three_points_and_refuse_collinear_ones() {
        let (a, b, c) = (
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(-2.0, 0.0),
        );
        let (m, r) = circumcircle(a, b, c).unwrap();
        assert!(m.length() < 1e-14 && (r - 2.0).abs() < 1e-14);
        for order in [[a, b, c], [c, b, a], [b, a, c]] {
            let built = build(PenKind::Arc, &order, &PenOptions::default()).unwrap();
            let SceneObject::Nurbs(NurbsObject { curve, .. }) = built.object else {
                unreachable!()
            };
            let d = curve.domain();
            assert!((curve.eval(d.start()) - order[0]).length() < 1e-12);
            assert!((curve.eval(d.end()) - order[2]).length() < 1e-12);
            // the middle point is on the arc
            let on = (0..=400)
                .any(|k| (curve.eval(d.global(k as f64 / 400.0)) - order[1]).length() < 0.02);
            assert!(on, "{order:?}");
        }
        let line = [DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)];
        assert!(build(PenKind::Arc, &line, &PenOptions::default()).is_err());
        assert!(
            build(
                PenKind::Circle,
                &[DVec2::ZERO, DVec2::ZERO],
                &PenOptions::default()
            )
            .is_err()
        );
    }
}
