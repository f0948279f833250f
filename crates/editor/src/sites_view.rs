//! The plane of the selected scattered data, seen from above (lecture
//! §9.6): the sites `(x, y)` of its points, their Delaunay triangulation,
//! the split of each triangle into the interpolant's sub-triangles, and
//! the interpolant's value under the pointer. Click to add a point (on
//! the surface, or at the mean height outside the hull), drag a site to
//! move it in the plane (one undo step), click a site to select it.

use casteljau::glam::{DVec2, DVec3};
use egui::{Align2, Color32, FontId, Pos2, Sense, Stroke, Vec2};

use crate::document::Command;
use crate::document::kinds::SceneObject;
use crate::session::Session;
use crate::view::View;

const EDGE: Color32 = Color32::from_rgb(90, 140, 230);
const SEAM: Color32 = Color32::from_gray(85);
const SITE: Color32 = Color32::from_gray(230);
const PICKED: Color32 = Color32::from_rgb(255, 170, 40);

impl Session {
    /// The plane view of scattered data `object` in a `size` area.
    pub(crate) fn sites_ui(&mut self, ui: &mut egui::Ui, size: Vec2, object: usize) {
        let Some(SceneObject::Scattered(o)) = self.doc.scene.objects.get(object) else {
            return;
        };
        let o = (**o).clone();
        let (response, painter) = ui.allocate_painter(size, Sense::click_and_drag());
        let rect = response.rect;
        self.domain_rect = rect;
        self.hover_uv_domain = None;
        painter.rect_filled(rect, 0.0, Color32::from_gray(24));
        let inner = rect.shrink2(Vec2::new(12.0, 40.0));
        let sites: Vec<DVec2> = o.points().iter().map(|p| p.truncate()).collect();
        // the map is fixed while a site is dragged, so that it follows the
        // pointer
        let map = match self.site_drag {
            Some((_, map)) => map,
            None => View::fit(&sites, inner),
        };
        let near = |s: Pos2| -> Option<usize> {
            sites
                .iter()
                .enumerate()
                .map(|(k, p)| (k, map.to_screen(inner, *p).distance(s)))
                .filter(|(_, d)| *d < 10.0)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(k, _)| k)
        };
        // drag a site in the plane; click a site to select it, elsewhere to
        // add a point there
        let origin = ui.input(|i| i.pointer.press_origin());
        if response.drag_started()
            && let Some(p) = origin
            && let Some(k) = near(p)
        {
            self.site_drag = Some((k, map));
            self.selection.point = Some(k);
            self.doc.begin_gesture();
        }
        if let Some((k, _)) = self.site_drag {
            if response.dragged()
                && let Some(p) = response.interact_pointer_pos()
            {
                let mut next = o.points().to_vec();
                let at = map.to_scene(inner, p);
                next[k] = DVec3::new(at.x, at.y, next[k].z);
                if let Err(e) = self.doc.gesture_step(&Command::SetPoints3 {
                    object,
                    points: next,
                }) {
                    self.status = format!("refused: {e}");
                }
            }
            if response.drag_stopped() {
                self.site_drag = None;
                if self.doc.end_gesture() {
                    self.status = format!("moved the site of data point {k}");
                }
            }
        } else if response.clicked()
            && let Some(p) = response.interact_pointer_pos()
        {
            match near(p) {
                Some(k) => self.selection.point = Some(k),
                None => {
                    let index = o.points().len();
                    self.execute(Command::InsertPoint {
                        object,
                        index,
                        at: map.to_scene(inner, p),
                    });
                    if self.doc.scene.objects[object].points3().len() > index {
                        self.selection.point = Some(index);
                    }
                }
            }
        }

        // the sub-triangles' seams, then the triangles' edges, then the sites
        let o = match self.doc.scene.objects.get(object) {
            Some(SceneObject::Scattered(now)) => (**now).clone(),
            _ => o,
        };
        let at = |k: usize| map.to_screen(inner, o.points()[k].truncate());
        for d in o.sub_triangles() {
            for e in 0..3 {
                painter.line_segment(
                    [
                        map.to_screen(inner, d[e]),
                        map.to_screen(inner, d[(e + 1) % 3]),
                    ],
                    Stroke::new(1.0, SEAM),
                );
            }
        }
        for t in o.triangles() {
            for e in 0..3 {
                painter.line_segment([at(t[e]), at(t[(e + 1) % 3])], Stroke::new(1.5, EDGE));
            }
        }
        for k in 0..o.points().len() {
            let picked = self.selection.object == Some(object) && self.selection.point == Some(k);
            painter.circle_filled(
                at(k),
                if picked { 5.5 } else { 4.0 },
                if picked { PICKED } else { SITE },
            );
        }
        let caption = match response.hover_pos() {
            Some(p) => {
                let q = map.to_scene(inner, p);
                match o.height_at(q) {
                    Some(z) => format!("(x, y) = ({:.3}, {:.3}), z = {z:.4}", q.x, q.y),
                    None => format!("(x, y) = ({:.3}, {:.3}): outside the hull", q.x, q.y),
                }
            }
            None => format!(
                "{} points, {} triangles",
                o.points().len(),
                o.triangles().len()
            ),
        };
        painter.text(
            rect.left_top() + Vec2::new(8.0, 6.0),
            Align2::LEFT_TOP,
            format!(
                "the plane, from above\n{caption}\nclick to add a point, drag a site to move it\n(heights are dragged in 3D)"
            ),
            FontId::proportional(12.0),
            Color32::from_gray(200),
        );
    }
}
