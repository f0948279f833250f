//! The side panel: the object list, the active pen's options, and the
//! inspector of the selected object (its panel comes from the tool module
//! of its kind, [`crate::tools`]), with the shared widgets: numeric entry
//! for coordinates and knots, folded long lists, action buttons.

use crate::actions::Action;
use crate::document::command::Command;
use crate::session::Session;
use crate::tools::{CanvasTool, Tool};
use crate::widgets::{Edits, action_button};

impl Session {
    /// The side panel: the object list, the active tool's panel, and the
    /// inspector of the selected object. Returns the tool to switch to,
    /// if the tool's panel asks for one.
    pub(crate) fn side_panel(
        &mut self,
        ui: &mut egui::Ui,
        tool: &mut dyn CanvasTool,
    ) -> Option<Tool> {
        ui.heading("Objects");
        let mut pick = None;
        // a long list (a model of many patches) scrolls on its own, so that
        // the inspector stays in view
        egui::ScrollArea::vertical()
            .id_salt("objects")
            .max_height(180.0)
            .auto_shrink([false, true])
            .show(ui, |ui| {
                for (i, o) in self.doc.scene.objects.iter().enumerate() {
                    let selected = self.selection.object == Some(i);
                    let r = ui
                        .selectable_label(selected, o.name())
                        .on_hover_text(o.kind_label());
                    if selected && self.scroll_to_selection {
                        r.scroll_to_me(Some(egui::Align::Center));
                    }
                    if r.clicked() {
                        pick = Some(i);
                    }
                }
            });
        self.scroll_to_selection = false;
        if let Some(i) = pick {
            self.selection.object = Some(i);
            self.selection.point = None;
            self.selection.knot = None;
        }
        let next = if tool.id() == Tool::Select {
            None
        } else {
            ui.separator();
            tool.panel(self, ui)
        };
        self.inspector(ui);
        next
    }

    /// The inspector of the selected object.
    fn inspector(&mut self, ui: &mut egui::Ui) {
        ui.separator();
        let Some(i) = self
            .selection
            .object
            .filter(|i| *i < self.doc.scene.objects.len())
        else {
            ui.label("Nothing selected.");
            return;
        };
        ui.heading("Inspector");
        let mut e = Edits::default();
        self.name_row(ui, i, &mut e);
        // the panels edit the app while they read the object: a shared
        // handle on it (a pointer copied, not the object)
        let shared = self.doc.scene.objects.shared(i);
        let object = &*shared;
        self.analysis_rows(ui, i, object);
        crate::tools::ui_of(object).inspector(self, ui, i, &mut e);
        ui.separator();
        action_button(ui, Action::DeleteObject, &mut e);
        if let Some(why) = e.refusal.take() {
            self.status = format!("refused: {why}");
        }
        if e.drag_start {
            self.doc.begin_gesture();
        }
        for c in &e.drag {
            self.preview(c);
        }
        if e.drag_end {
            self.doc.end_gesture();
        }
        for c in e.cmds {
            self.execute(c);
        }
        for a in e.actions {
            self.run(a);
        }
    }
}

impl Session {
    /// The object's name, editable (Enter or leaving the field renames it,
    /// as one undo step; Esc keeps the old name), and beside it what the
    /// object is now.
    fn name_row(&mut self, ui: &mut egui::Ui, i: usize, e: &mut Edits) {
        let id = self.doc.scene.objects.id(i);
        let current = self.doc.scene.objects[i].name().to_owned();
        let field = ui.make_persistent_id(("object name", id));
        // while the field is not being typed in, it shows the current name
        // (after an undo, a rename elsewhere, another selection)
        if !ui.memory(|m| m.has_focus(field))
            || self.name_edit.as_ref().is_none_or(|(o, _)| *o != id)
        {
            self.name_edit = Some((id, current.clone()));
        }
        ui.horizontal(|ui| {
            let l = ui.label("Name");
            if let Some((_, text)) = self.name_edit.as_mut() {
                let r = ui.add(
                    egui::TextEdit::singleline(text)
                        .id(field)
                        .desired_width(140.0)
                        .char_limit(64),
                );
                let r = r.labelled_by(l.id);
                if r.lost_focus() {
                    let escaped = ui.input(|i| i.key_pressed(egui::Key::Escape));
                    let name = text.trim().to_owned();
                    if escaped || name.is_empty() {
                        *text = current.clone();
                    } else if name != current {
                        e.cmds.push(Command::Rename { object: i, name });
                    }
                }
            }
        });
        ui.weak(self.doc.scene.objects[i].kind_label());
    }
}
