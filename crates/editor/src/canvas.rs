//! The 2D canvas: grid, curves, control polygons and handles; picking,
//! dragging (Alt+drag changes a NURBS weight), snapping and hover
//! highlights; the pens' clicks; and the explanatory overlays: de Casteljau
//! (lecture §3.1, Alg. 3.1) and de Boor (Alg. 4.1) constructions at `t`,
//! blossom mode (lecture §2.4: level `j` evaluated at `t_j`), convex and
//! local hulls, Bézier points of B-spline segments, Boehm insertion
//! (Alg. 4.2), the curvature comb and the osculating circle (lecture §6.1).

use casteljau::curve::bezier::convex_hull;
use casteljau::curve::frame::{curvature_comb, planar_frame};
use casteljau::glam::DVec2;
use casteljau::poly::blossom_bezier;
use casteljau::{Interval, ParamCurveDeriv};
use egui::{Align2, Color32, FontId, Key, Pos2, Rect, Sense, Shape, Stroke, Vec2};

use crate::app::{EditorApp, Grab};
use crate::command::Command;
use crate::scene::SceneObject;
use crate::tools::Tool;

/// Colours of the canvas.
pub(crate) const CURVE: Color32 = Color32::from_rgb(66, 135, 245);
const POLYGON: Color32 = Color32::from_gray(140);
const HANDLE: Color32 = Color32::from_rgb(240, 240, 240);
pub(crate) const SELECTED: Color32 = Color32::from_rgb(255, 170, 40);
const GHOST: Color32 = Color32::from_rgb(200, 120, 120);
const COMB: Color32 = Color32::from_rgb(200, 90, 200);
const PEN: Color32 = Color32::from_rgb(120, 230, 140);
/// The colours of successive construction levels.
pub(crate) const SCAFFOLD: [Color32; 4] = [
    Color32::from_rgb(230, 90, 60),
    Color32::from_rgb(90, 190, 90),
    Color32::from_rgb(180, 110, 220),
    Color32::from_rgb(60, 180, 200),
];
const SNAP: f64 = 0.25;

/// The planar control points of an object, as the canvas shows them (for a
/// Bézier spline the joins once), in the numbering of [`Command::MovePoint`].
pub fn handles(o: &SceneObject) -> Vec<DVec2> {
    match o {
        SceneObject::Bezier { curve, .. } => curve.points().to_vec(),
        SceneObject::BSpline { curve, .. } => curve.points().to_vec(),
        SceneObject::Nurbs { curve, .. } => curve.points().to_vec(),
        SceneObject::BezierSpline { spline, .. } => {
            let mut v = Vec::new();
            for (s, seg) in spline.segments().iter().enumerate() {
                v.extend_from_slice(&seg.points()[usize::from(s > 0)..]);
            }
            v
        }
        SceneObject::SpaceCurve { .. } => Vec::new(),
    }
}

fn handles_len(o: &SceneObject) -> usize {
    match o {
        SceneObject::BSpline { curve, .. } => curve.points().len(),
        SceneObject::Nurbs { curve, .. } => curve.points().len(),
        _ => 0,
    }
}

/// The parameter domain of an object.
pub fn domain(o: &SceneObject) -> Interval {
    match o {
        SceneObject::Bezier { curve, .. } => curve.interval(),
        SceneObject::BezierSpline { spline, .. } => spline.domain(),
        SceneObject::BSpline { curve, .. } => curve.domain(),
        SceneObject::Nurbs { curve, .. } => curve.domain(),
        SceneObject::SpaceCurve { curve, .. } => curve.domain(),
    }
}

/// The global parameter of local `t ∈ [0, 1]`.
pub fn global_t(o: &SceneObject, t: f64) -> f64 {
    domain(o).global(t)
}

/// The point at `u` of a planar object (the xy of a space curve).
pub fn eval2(o: &SceneObject, u: f64) -> DVec2 {
    match o {
        SceneObject::Bezier { curve, .. } => curve.eval(u),
        SceneObject::BezierSpline { spline, .. } => spline.eval(u),
        SceneObject::BSpline { curve, .. } => curve.eval(u),
        SceneObject::Nurbs { curve, .. } => curve.eval(u),
        SceneObject::SpaceCurve { curve, .. } => curve.eval(u).truncate(),
    }
}

/// Runs `f` on the object as a planar curve with derivatives.
fn with_curve<R>(o: &SceneObject, f: impl Fn(&dyn Planar) -> R) -> Option<R> {
    match o {
        SceneObject::Bezier { curve, .. } => Some(f(curve)),
        SceneObject::BezierSpline { spline, .. } => Some(f(spline)),
        SceneObject::BSpline { curve, .. } => Some(f(curve)),
        SceneObject::Nurbs { curve, .. } => Some(f(curve)),
        SceneObject::SpaceCurve { .. } => None,
    }
}

/// A planar curve with derivatives, as a trait object.
pub(crate) trait Planar {
    /// The planar Frenet frame at `u`.
    fn frame(&self, u: f64) -> casteljau::Result<casteljau::curve::frame::PlanarFrame>;
    /// The curvature comb.
    fn comb(&self, n: usize, scale: f64) -> casteljau::Result<Vec<(DVec2, DVec2)>>;
    /// The arc length over the domain.
    fn length(&self) -> casteljau::Result<f64>;
}

impl<C: ParamCurveDeriv<Point = DVec2>> Planar for C {
    fn frame(&self, u: f64) -> casteljau::Result<casteljau::curve::frame::PlanarFrame> {
        planar_frame(self, u)
    }
    fn comb(&self, n: usize, scale: f64) -> casteljau::Result<Vec<(DVec2, DVec2)>> {
        curvature_comb(self, n, scale)
    }
    fn length(&self) -> casteljau::Result<f64> {
        let d = self.domain();
        casteljau::curve::frame::arc_length(self, d.start(), d.end(), 1e-10)
    }
}

/// The planar frame of an object at `u`.
pub(crate) fn frame_of(
    o: &SceneObject,
    u: f64,
) -> Option<casteljau::Result<casteljau::curve::frame::PlanarFrame>> {
    with_curve(o, |c| c.frame(u))
}

/// The arc length of an object.
pub(crate) fn length_of(o: &SceneObject) -> Option<casteljau::Result<f64>> {
    if let SceneObject::SpaceCurve { curve, .. } = o {
        let d = curve.domain();
        return Some(casteljau::curve::frame::arc_length(
            curve,
            d.start(),
            d.end(),
            1e-10,
        ));
    }
    with_curve(o, |c| c.length())
}

/// The parameter of the point of `o` nearest to `p`.
pub(crate) fn nearest_param(o: &SceneObject, p: DVec2) -> Option<f64> {
    let tol = 1e-10;
    match o {
        SceneObject::Bezier { curve, .. } => curve.nearest(p, tol).ok().map(|n| n.param),
        SceneObject::BSpline { curve, .. } => curve.nearest(p, tol).ok().map(|n| n.param),
        SceneObject::Nurbs { curve, .. } => curve.nearest(p, tol).ok().map(|n| n.param),
        SceneObject::BezierSpline { spline, .. } => spline
            .segments()
            .iter()
            .filter_map(|s| s.nearest(p, tol).ok())
            .min_by(|a, b| a.distance.total_cmp(&b.distance))
            .map(|n| n.param),
        SceneObject::SpaceCurve { .. } => None,
    }
}

/// A polyline of the curve fine enough for the zoom.
fn samples(o: &SceneObject, scale: f64) -> Vec<DVec2> {
    let tol = 0.5 / scale;
    match o {
        SceneObject::Bezier { curve, .. } => curve.flatten(tol).unwrap_or_default(),
        SceneObject::BezierSpline { spline, .. } => spline
            .segments()
            .iter()
            .flat_map(|s| s.flatten(tol).unwrap_or_default())
            .collect(),
        SceneObject::BSpline { .. } | SceneObject::Nurbs { .. } => {
            let d = domain(o);
            // about eight samples per control point
            let n = (8 * handles_len(o)).max(400);
            (0..=n)
                .map(|k| eval2(o, d.global(k as f64 / n as f64)))
                .filter(|p| p.is_finite())
                .collect()
        }
        SceneObject::SpaceCurve { .. } => Vec::new(),
    }
}

fn dashed(painter: &egui::Painter, pts: &[Pos2], stroke: Stroke) {
    for w in pts.windows(2) {
        painter.extend(Shape::dashed_line(&[w[0], w[1]], stroke, 6.0, 4.0));
    }
}

impl EditorApp {
    pub(crate) fn canvas_ui(&mut self, ui: &mut egui::Ui, size: Vec2) {
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.canvas = rect;
        let painter = painter.with_clip_rect(rect);
        painter.rect_filled(rect, 0.0, Color32::from_gray(24));
        self.draw_grid(&painter, rect);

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
        if let Some((o, k)) = self.ghost.clone()
            && self.selected == Some(o)
        {
            let pts: Vec<Pos2> = k.iter().map(|p| self.view.to_screen(rect, *p)).collect();
            dashed(&painter, &pts, Stroke::new(1.2, GHOST));
            for p in &pts {
                painter.circle_stroke(*p, 3.0, Stroke::new(1.0, GHOST));
            }
        }
        for (i, o) in self.scene.objects.iter().enumerate() {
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
            && let Some(o) = self.selected.and_then(|i| self.scene.objects.get(i))
            && let Some(u) = nearest_param(o, self.view.to_scene(rect, pos))
        {
            self.t = domain(o).local(u).clamp(0.0, 1.0);
            self.status = format!("t picked on the curve: u = {u:.4}");
        } else if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match self.pick(pos) {
                Some((o, k)) => {
                    self.selected = Some(o);
                    self.selected_point = Some(k);
                    self.status = format!("selected point {k} of {}", self.scene.objects[o].name());
                }
                None => self.selected_point = None,
            }
        }
        if response.drag_started()
            && let Some(pos) = origin.or(response.interact_pointer_pos())
            && let Some((object, index)) = self.pick(pos)
        {
            self.selected = Some(object);
            self.selected_point = Some(index);
            let alt = ui.input(|i| i.modifiers.alt);
            let nurbs = matches!(self.scene.objects[object], SceneObject::Nurbs { .. });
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
                    if let SceneObject::Nurbs { curve, .. } = &self.scene.objects[object] {
                        let w = curve.weights()[index]
                            * f64::from(-response.drag_delta().y / 80.0).exp();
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
                    self.scene.objects[object].name()
                ),
                _ => String::new(),
            };
            self.finish(&what);
        }
    }

    fn pen_input(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: Rect,
        kind: crate::tools::PenKind,
    ) {
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let mut p = self.view.to_scene(rect, pos);
            if self.overlays.snap {
                p = (p / SNAP).round() * SNAP;
            }
            self.pen.push(p);
            self.status = format!("{} point(s): {}", self.pen.len(), self.tool.hint());
        }
        if response.dragged() {
            self.view.pan(response.drag_delta());
        }
        let done = self
            .tool
            .points_needed()
            .is_some_and(|n| self.pen.len() >= n)
            || (!ui.ctx().egui_wants_keyboard_input() && ui.input(|i| i.key_pressed(Key::Enter)));
        if done {
            self.finish_pen(kind);
        }
    }

    /// Builds the pen's curve from the placed points and adds it.
    pub fn finish_pen(&mut self, kind: crate::tools::PenKind) {
        let pts = std::mem::take(&mut self.pen);
        match crate::tools::build(kind, &pts, &self.pen_options) {
            Ok(b) => {
                self.execute(Command::AddObject(b.object));
                let object = self.scene.objects.len() - 1;
                self.selected = Some(object);
                self.data_fit = b.params.map(|params| crate::tools::DataFit {
                    object,
                    points: pts,
                    params,
                });
                self.status = b.note;
            }
            Err(e) => self.status = format!("refused: {e}"),
        }
    }

    pub(crate) fn pick(&self, pos: Pos2) -> Option<(usize, usize)> {
        let mut best = None;
        let mut best_d = 10.0f32;
        for (i, o) in self.scene.objects.iter().enumerate() {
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
        let selected = self.selected == Some(i);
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
        let weights = match o {
            SceneObject::Nurbs { curve, .. } => Some(curve.weights()),
            _ => None,
        };
        for (k, p) in hs.iter().enumerate() {
            let c = if selected { SELECTED } else { HANDLE };
            // a NURBS handle grows with its weight
            let r = weights.map_or(4.0, |w| (3.0 + 2.0 * w[k].sqrt()).min(9.0) as f32);
            painter.circle_filled(to(*p), r, c);
            let hot = hover == Some((i, k))
                || (selected && self.selected_point == Some(k))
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

    fn draw_levels(&self, painter: &egui::Painter, rect: Rect, levels: &[Vec<DVec2>]) {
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

    fn draw_construction(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let levels: Vec<Vec<DVec2>> = match o {
            SceneObject::Bezier { curve, .. } => {
                match curve.de_casteljau(curve.interval().global(self.t)) {
                    Ok(s) => (1..=curve.degree()).map(|j| s.level(j).to_vec()).collect(),
                    Err(_) => return,
                }
            }
            SceneObject::BSpline { curve, .. } => {
                match curve.de_boor(curve.domain().global(self.t)) {
                    Ok(s) => (1..=curve.degree()).map(|j| s.level(j).to_vec()).collect(),
                    Err(_) => return,
                }
            }
            _ => return,
        };
        self.draw_levels(painter, rect, &levels);
    }

    /// Blossom mode: level `j` of the scheme is `b[t_1, …, t_j, a^{n−j−i}, b^i]`,
    /// the de Casteljau step at the `j`-th argument (lecture §2.4, Thm. 2.6).
    fn draw_blossom(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let SceneObject::Bezier { curve, .. } = o else {
            return;
        };
        let n = curve.degree();
        let d = curve.interval();
        let args: Vec<f64> = (0..n)
            .map(|j| d.global(*self.blossom_args.get(j).unwrap_or(&self.t)))
            .collect();
        let mut levels = Vec::new();
        for j in 1..=n {
            let level: Option<Vec<DVec2>> = (0..=n - j)
                .map(|i| {
                    let mut a = args[..j].to_vec();
                    a.extend(std::iter::repeat_n(d.start(), n - j - i));
                    a.extend(std::iter::repeat_n(d.end(), i));
                    blossom_bezier(curve.points(), d, &a).ok()
                })
                .collect();
            match level {
                Some(l) => levels.push(l),
                None => return,
            }
        }
        self.draw_levels(painter, rect, &levels);
        if let Some(p) = levels.last().and_then(|l| l.first()) {
            let label: Vec<String> = args.iter().map(|a| format!("{a:.2}")).collect();
            painter.text(
                self.view.to_screen(rect, *p) + Vec2::new(8.0, 8.0),
                Align2::LEFT_TOP,
                format!("b[{}]", label.join(", ")),
                FontId::proportional(12.0),
                Color32::WHITE,
            );
        }
    }

    fn draw_local_hull(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let (pts, knots) = match o {
            SceneObject::BSpline { curve, .. } => (curve.points(), curve.knots()),
            SceneObject::Nurbs { curve, .. } => (curve.points(), curve.knots()),
            _ => return,
        };
        let active = knots.active_controls(knots.domain().global(self.t));
        let hull = convex_hull(&pts[active]);
        if hull.len() >= 3 {
            painter.add(Shape::convex_polygon(
                hull.iter().map(|p| self.view.to_screen(rect, *p)).collect(),
                Color32::from_rgba_unmultiplied(255, 170, 40, 30),
                Stroke::new(1.0, Color32::from_rgba_unmultiplied(255, 170, 40, 120)),
            ));
        }
    }

    fn draw_bezier_points(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let pieces = match o {
            SceneObject::BSpline { curve, .. } => curve.to_bezier_spline().ok(),
            _ => None,
        };
        let Some(p) = pieces else { return };
        for (s, seg) in p.segments().iter().enumerate() {
            let c = SCAFFOLD[s % SCAFFOLD.len()];
            let pts: Vec<Pos2> = seg
                .points()
                .iter()
                .map(|q| self.view.to_screen(rect, *q))
                .collect();
            dashed(painter, &pts, Stroke::new(1.0, c));
            for q in &pts {
                painter.rect_filled(Rect::from_center_size(*q, Vec2::splat(5.0)), 0.0, c);
            }
        }
    }

    fn draw_comb(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let scale = 1.5;
        let Some(Ok(teeth)) = with_curve(o, |c| c.comb(121, scale)) else {
            return;
        };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        for (p, tip) in &teeth {
            painter.line_segment([to(*p), to(*tip)], Stroke::new(1.0, COMB));
        }
        painter.add(Shape::line(
            teeth.iter().map(|(_, t)| to(*t)).collect(),
            Stroke::new(1.2, COMB),
        ));
    }

    fn draw_osculating(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let u = global_t(o, self.t);
        let Some(Ok(f)) = frame_of(o, u) else { return };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let unit = 1.5;
        painter.arrow(
            to(f.point),
            to(f.point + f.tangent * unit) - to(f.point),
            Stroke::new(2.0, SCAFFOLD[0]),
        );
        painter.arrow(
            to(f.point),
            to(f.point + f.normal * unit) - to(f.point),
            Stroke::new(2.0, SCAFFOLD[1]),
        );
        let label = match f.osculating_circle() {
            Some((m, r)) => {
                painter.circle_stroke(
                    to(m),
                    (r * self.view.scale) as f32,
                    Stroke::new(1.2, Color32::from_rgb(220, 200, 90)),
                );
                painter.circle_filled(to(m), 2.5, Color32::from_rgb(220, 200, 90));
                format!("κ = {:.4}, ρ = {:.4}", f.curvature, r)
            }
            None => "κ = 0 (inflection)".into(),
        };
        painter.text(
            to(f.point) + Vec2::new(10.0, 10.0),
            Align2::LEFT_TOP,
            label,
            FontId::proportional(12.0),
            Color32::WHITE,
        );
    }

    /// The construction lines of the selected join of a Bézier spline: the
    /// last leg before and the first after it (collinear for G1, in the
    /// ratio of the intervals for C1).
    fn draw_join(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let SceneObject::BezierSpline { spline, .. } = o else {
            return;
        };
        let Some(a) = spline.segments().get(self.selected_join) else {
            return;
        };
        let Some(b) = spline.segments().get(self.selected_join + 1) else {
            return;
        };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let (pa, pb) = (a.points(), b.points());
        let (l, m, r) = (pa[pa.len() - 2], pa[pa.len() - 1], pb[1]);
        painter.line_segment(
            [to(l), to(r)],
            Stroke::new(1.0, Color32::from_rgb(230, 200, 90)),
        );
        painter.circle_stroke(
            to(m),
            7.0,
            Stroke::new(1.5, Color32::from_rgb(230, 200, 90)),
        );
    }

    /// Boehm's insertion of `t` (lecture Alg. 4.2, eq. 4.13): each new
    /// point `d̄_i = (1 − α_i) d_{i−1} + α_i d_i` on its leg of the old
    /// polygon, labelled with `α_i`, and the new polygon dashed.
    fn draw_boehm(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let SceneObject::BSpline { curve, .. } = o else {
            return;
        };
        let Ok(b) = curve.boehm(curve.domain().global(self.t)) else {
            return;
        };
        let to = |p: DVec2| self.view.to_screen(rect, p);
        let new = b.curve.points();
        let moved: Vec<Pos2> = new.iter().map(|p| to(*p)).collect();
        dashed(painter, &moved, Stroke::new(1.2, PEN));
        for (k, a) in b.alphas.iter().enumerate() {
            let i = b.first + k;
            let p = to(new[i]);
            painter.circle_filled(p, 4.0, PEN);
            painter.text(
                p + Vec2::new(6.0, 4.0),
                Align2::LEFT_TOP,
                format!("α{i} = {a:.3}"),
                FontId::proportional(11.0),
                PEN,
            );
        }
    }

    /// The cubic with the inspector's tension `s` (chapter §6.11), dashed,
    /// while it differs from the curve (`s = 3` is the curve itself).
    fn draw_tension(&self, painter: &egui::Painter, rect: Rect, o: &SceneObject) {
        let SceneObject::Bezier { curve, .. } = o else {
            return;
        };
        if curve.degree() != 3 || self.tension == 3.0 {
            return;
        }
        let p = curve.points();
        let Ok(c) =
            casteljau::BezierCurve::cubic_with_tension(p[0], p[1], p[2], p[3], self.tension)
        else {
            return;
        };
        let pts: Vec<Pos2> = (0..=64)
            .map(|k| self.view.to_screen(rect, c.eval(f64::from(k) / 64.0)))
            .collect();
        dashed(painter, &pts, Stroke::new(1.5, Color32::from_rgb(240, 200, 120)));
    }

    fn draw_pen(&self, painter: &egui::Painter, rect: Rect, hover: Option<Pos2>) {
        if self.pen.is_empty() {
            return;
        }
        let mut pts: Vec<Pos2> = self
            .pen
            .iter()
            .map(|p| self.view.to_screen(rect, *p))
            .collect();
        for p in &pts {
            painter.circle_filled(*p, 4.0, PEN);
        }
        if let Some(h) = hover {
            pts.push(h);
        }
        dashed(painter, &pts, Stroke::new(1.0, PEN));
        if let Tool::Pen(kind) = self.tool
            && let Ok(b) = crate::tools::build(kind, &self.pen, &self.pen_options)
        {
            let preview = samples(&b.object, self.view.scale);
            painter.add(Shape::line(
                preview
                    .iter()
                    .map(|p| self.view.to_screen(rect, *p))
                    .collect(),
                Stroke::new(1.5, PEN),
            ));
        }
    }

    /// The data of the last interpolation or fit: the points, the curve
    /// point at each parameter (the tick), and the residual between them.
    fn draw_data_fit(&self, painter: &egui::Painter, rect: Rect) {
        let Some(fit) = &self.data_fit else { return };
        let Some(o) = self.scene.objects.get(fit.object) else {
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
