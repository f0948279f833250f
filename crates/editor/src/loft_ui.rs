//! The loft window (Surface > Loft through curves…): the curves of the
//! scene with a box each, ticked in the order the surface is to pass
//! through them; the spacing that stacks planar curves in the planes
//! `z = 0, h, 2h, …` (space curves stay where they are); the degree across
//! the sections; and the button that adds the skinned surface
//! ([`crate::document::construct::lofted`]).

use crate::document::Command;
use crate::session::Session;

impl Session {
    /// Opens the loft window, with the selected object among the sections
    /// if it is a curve.
    pub fn open_loft(&mut self) {
        self.loft.open = true;
        if let Some(i) = self.selection.object
            && let Some(o) = self.doc.scene.objects.get(i)
            && (o.curve2().is_some() || o.curve3().is_some())
        {
            let id = self.doc.scene.objects.id(i);
            if !self.loft.sections.contains(&id) {
                self.loft.sections.push(id);
            }
        }
        self.status = "loft: tick the curves in the order the surface passes through them".into();
    }

    /// The indices of the picked sections still in the scene, in order.
    pub fn loft_sections(&self) -> Vec<usize> {
        self.loft
            .sections
            .iter()
            .filter_map(|id| self.doc.scene.objects.position(*id))
            .collect()
    }

    /// Adds the loft through the picked sections (a refusal is shown in the
    /// window and the status bar).
    pub fn make_loft(&mut self) {
        let picked = self.loft_sections();
        let objects = &self.doc.scene.objects;
        let refs: Vec<_> = picked.iter().filter_map(|i| objects.get(*i)).collect();
        match crate::document::construct::lofted(&refs, self.loft.spacing, self.loft.degree) {
            Ok(made) => {
                self.loft.error = None;
                self.loft.open = false;
                self.loft.sections.clear();
                self.execute(Command::AddObject(made));
            }
            Err(e) => {
                self.status = format!("refused: {e}");
                self.loft.error = Some(e.to_string());
            }
        }
    }

    /// The loft window, while open.
    pub(crate) fn loft_ui(&mut self, ctx: &egui::Context) {
        if !self.loft.open {
            return;
        }
        let mut open = true;
        // at the lower right, clear of the menus, the lists and the 3D view
        let corner = ctx.content_rect().right_bottom() - egui::vec2(16.0, 40.0);
        egui::Window::new("Loft through curves")
            .open(&mut open)
            .pivot(egui::Align2::RIGHT_BOTTOM)
            .default_pos(corner)
            .default_width(340.0)
            .show(ctx, |ui| {
                ui.label(
                    "Tick the curves in the order the surface passes through them. Planar curves \
                     are stacked in the planes z = 0, h, 2h, …; space curves stay where they are.",
                );
                ui.separator();
                let objects = &self.doc.scene.objects;
                let mut curves = 0;
                for i in 0..objects.len() {
                    let o = &objects[i];
                    if o.curve2().is_none() && o.curve3().is_none() {
                        continue;
                    }
                    curves += 1;
                    let id = objects.id(i);
                    let place = self.loft.sections.iter().position(|x| *x == id);
                    let mut on = place.is_some();
                    let text = match place {
                        Some(k) => format!("{}. {}", k + 1, o.name()),
                        None => o.name().to_owned(),
                    };
                    if ui.checkbox(&mut on, text).changed() {
                        match place {
                            Some(k) => {
                                self.loft.sections.remove(k);
                            }
                            None => self.loft.sections.push(id),
                        }
                    }
                }
                if curves == 0 {
                    ui.weak("the scene has no curves: draw some with the pens first");
                }
                ui.separator();
                ui.horizontal(|ui| {
                    ui.label("spacing h");
                    ui.add(
                        egui::DragValue::new(&mut self.loft.spacing)
                            .speed(0.05)
                            .range(-100.0..=100.0),
                    )
                    .on_hover_text("the distance between the planes of consecutive planar curves");
                });
                ui.horizontal(|ui| {
                    ui.label("degree across");
                    ui.add(egui::Slider::new(&mut self.loft.degree, 1..=5))
                        .on_hover_text("lowered to the number of sections less one");
                });
                let n = self.loft_sections().len();
                let go = ui
                    .add_enabled(n >= 2, egui::Button::new("Loft"))
                    .on_disabled_hover_text("tick at least two curves");
                if go.clicked() {
                    self.make_loft();
                }
                if let Some(e) = &self.loft.error {
                    ui.colored_label(egui::Color32::from_rgb(230, 120, 100), e);
                }
            });
        if !open {
            self.loft.open = false;
        }
    }
}
