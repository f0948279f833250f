//! The user interface of hierarchical surfaces: the inspector chooses the
//! level to edit, adds a level of detail over a region around the picked
//! `(u, v)`, flattens the hierarchy into one B-spline surface, and lists
//! the handles of the edited level; the 3D view drags them, and the domain
//! view outlines the levels' regions.

use casteljau::Interval;
use casteljau::surface::ParamSurface as _;

use crate::document::command::Command;
use crate::document::kinds::{HierarchicalObject, SceneObject};
use crate::session::Session;
use crate::tools::KindUi;
use crate::widgets::{Edits, coordinate_row, long_list};

/// The region of side `size` (a fraction of each parameter's interval)
/// centred on the local parameters `at`, kept inside the domain `d`.
pub fn region_around(d: Interval, at: f64, size: f64) -> Result<Interval, casteljau::Error> {
    let half = 0.5 * size.clamp(0.02, 1.0);
    let c = at.clamp(half, 1.0 - half);
    Interval::new(d.global(c - half), d.global(c + half))
}

impl KindUi for HierarchicalObject {
    fn inspector(&self, s: &mut Session, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        ui.label(
            "levels of detail over regions of the domain (lecture §7.5): a level's points move \
             the surface inside its region only; level 0 is the base, whose points carry the \
             detail along",
        );
        let replace = |with: HierarchicalObject| Command::Replace {
            object: i,
            with: Box::new(SceneObject::from(with)),
        };
        ui.horizontal_wrapped(|ui| {
            ui.label("edit level");
            for level in 0..self.levels() {
                let text = if level == 0 {
                    "0 (base)".to_owned()
                } else {
                    level.to_string()
                };
                if ui.selectable_label(self.level() == level, text).clicked()
                    && level != self.level()
                    && let Ok(o) = self.at_level(level)
                {
                    e.cmds.push(replace(o));
                }
            }
        });
        let (rows, cols) = self.level_shape();
        ui.weak(if self.level() == 0 {
            format!("the base's {rows} × {cols} points")
        } else {
            format!(
                "{} of the level's {rows} × {cols} offsets move: their basis functions fit in its region; the others stay zero",
                self.points3_len()
            )
        });
        ui.horizontal(|ui| {
            ui.add(
                egui::Slider::new(&mut s.level_size, 0.1..=0.9)
                    .text("region size")
                    .fixed_decimals(2),
            )
            .on_hover_text("the side of the new level's region, as a fraction of the domain");
        });
        let add = ui
            .button("Add a level around the picked (u, v)")
            .on_hover_text("refine the knots of the finest level over a square around the picked (u, v) in the domain view");
        if add.clicked() {
            let (du, dv) = self.flattened().surface.domain();
            let [u, v] = s.surface_uv;
            let made = region_around(du, u, s.level_size)
                .and_then(|ru| Ok((ru, region_around(dv, v, s.level_size)?)))
                .map_err(crate::document::Refused::from)
                .and_then(|(ru, rv)| self.with_level(ru, rv));
            match made {
                Ok(o) => e.cmds.push(replace(o)),
                Err(why) => s.status = format!("refused: {why}"),
            }
        }
        if ui
            .button("Flatten into one B-spline surface")
            .on_hover_text(
                "replace the hierarchy by the single surface on the finest knots that equals it",
            )
            .clicked()
        {
            e.cmds.push(Command::Replace {
                object: i,
                with: Box::new(SceneObject::from(self.flattened())),
            });
        }
        crate::tools::surface::net_drag_ui(s, ui);
        long_list(ui, "Points of the edited level", self.points3_len(), |ui| {
            for (k, (pt, (a, b))) in crate::document::ObjectKind::points3(self)
                .iter()
                .zip(self.editable())
                .enumerate()
            {
                let mut c = pt.to_array();
                let change = coordinate_row(ui, &format!("P{a},{b}"), &mut c, &e.refusal);
                e.field(change, || Command::MovePoint3 {
                    object: i,
                    index: k,
                    to: c.into(),
                });
            }
        });
    }
}

impl HierarchicalObject {
    fn points3_len(&self) -> usize {
        crate::document::ObjectKind::points3(self).len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_stay_inside_the_domain() {
        let d = Interval::new(2.0, 4.0).unwrap();
        let r = region_around(d, 0.5, 0.4).unwrap();
        assert!((r.start() - 2.6).abs() < 1e-12 && (r.end() - 3.4).abs() < 1e-12);
        // near an end the square slides inward
        let r = region_around(d, 0.95, 0.4).unwrap();
        assert!((r.end() - 4.0).abs() < 1e-12 && (r.start() - 3.2).abs() < 1e-12);
    }
}
