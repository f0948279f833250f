//! The side panel: the object list, the active pen's options, and the
//! inspector of the selected object (its panel comes from the tool module
//! of its kind, [`crate::tools`]), with the shared widgets: numeric entry
//! for coordinates and knots, folded long lists, action buttons.

use std::cell::RefCell;

use casteljau::glam::DVec2;

use crate::actions::Action;
use crate::document::command::Command;
use crate::document::kinds::{BSplineObject, BezierObject, NurbsObject, SplineObject};
use crate::document::scene::SceneObject;
use crate::fields::{self, FieldChange, number_field};
use crate::session::Session;
use crate::tools::Tool;

impl Session {
    pub(crate) fn side_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Objects");
        let mut pick = None;
        for (i, o) in self.doc.scene.objects.iter().enumerate() {
            if ui
                .selectable_label(self.selection.object == Some(i), o.name())
                .on_hover_text(o.kind_label())
                .clicked()
            {
                pick = Some(i);
            }
        }
        if let Some(i) = pick {
            self.selection.object = Some(i);
            self.selection.point = None;
            self.selection.knot = None;
        }
        if let Tool::Pen(kind) = self.tool {
            ui.separator();
            self.pen_panel(ui, kind);
        }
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
        match object {
            SceneObject::Bezier(BezierObject { curve, .. }) => {
                self.bezier_panel(ui, i, curve, &mut e)
            }
            SceneObject::BezierSpline(SplineObject { spline, .. }) => {
                self.spline_panel(ui, i, spline, object, &mut e)
            }
            SceneObject::BSpline(BSplineObject { curve, .. }) => {
                self.bspline_panel(ui, i, curve, &mut e)
            }
            SceneObject::Nurbs(NurbsObject { curve, .. }) => self.nurbs_panel(ui, i, curve, &mut e),
            SceneObject::SpaceCurve(BSplineObject { curve, .. }) => {
                self.space_panel(ui, i, curve, &mut e)
            }
        }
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

/// The edits a panel asks for in one frame, run after it is drawn.
#[derive(Default)]
pub(crate) struct Edits {
    /// Commands to execute.
    pub(crate) cmds: Vec<Command>,
    /// Actions to run.
    pub(crate) actions: Vec<Action>,
    /// Edits of a value being dragged (the drag is one undo step).
    pub(crate) drag: Vec<Command>,
    /// A drag of a value began in this frame.
    pub(crate) drag_start: bool,
    /// A drag of a value ended in this frame.
    pub(crate) drag_end: bool,
    /// Why a typed value was refused.
    pub(crate) refusal: RefCell<Option<String>>,
}

impl Edits {
    /// Routes the change of a number field: a drag's edits coalesce, a
    /// typed value is one command.
    pub(crate) fn field(&mut self, change: FieldChange, cmd: impl FnOnce() -> Command) {
        self.drag_start |= change.drag_start;
        self.drag_end |= change.drag_end;
        if change.changed {
            if change.dragging || change.drag_start {
                self.drag.push(cmd());
            } else {
                self.cmds.push(cmd());
            }
        }
    }
}

/// A button for action `a`, with its help as the tooltip.
pub(crate) fn action_button(ui: &mut egui::Ui, a: Action, e: &mut Edits) {
    if ui.button(a.label()).on_hover_text(a.help()).clicked() {
        e.actions.push(a);
    }
}

/// One labelled row of coordinate fields ([`fields::COORDINATE`]).
pub(crate) fn coordinate_row(
    ui: &mut egui::Ui,
    label: &str,
    coords: &mut [f64],
    refusal: &RefCell<Option<String>>,
) -> FieldChange {
    ui.horizontal(|ui| {
        let l = ui.label(label);
        let mut change = FieldChange::default();
        for c in coords {
            let (r, ch) = number_field(ui, c, &fields::COORDINATE, refusal);
            r.labelled_by(l.id);
            change = change.or(ch);
        }
        change
    })
    .inner
}

/// Shows `add` directly for short lists, folded under `title` for long
/// ones (a thousand rows are not laid out unless asked for).
pub(crate) fn long_list(ui: &mut egui::Ui, title: &str, n: usize, add: impl FnOnce(&mut egui::Ui)) {
    if n <= 24 {
        add(ui);
    } else {
        egui::CollapsingHeader::new(format!("{title} ({n})"))
            .default_open(false)
            .show(ui, add);
    }
}

pub(crate) fn point_editors(ui: &mut egui::Ui, object: usize, points: &[DVec2], e: &mut Edits) {
    long_list(ui, "Control points", points.len(), |ui| {
        point_rows(ui, object, points, e)
    });
}

fn point_rows(ui: &mut egui::Ui, object: usize, points: &[DVec2], e: &mut Edits) {
    for (k, p) in points.iter().enumerate() {
        let mut q = p.to_array();
        let change = coordinate_row(ui, &format!("P{k}"), &mut q, &e.refusal);
        e.field(change, || Command::MovePoint {
            object,
            index: k,
            to: q.into(),
        });
    }
}

pub(crate) fn knot_editors(ui: &mut egui::Ui, object: usize, knots: &[f64], e: &mut Edits) {
    long_list(ui, "Knots", knots.len(), |ui| {
        knot_rows(ui, object, knots, e)
    });
}

fn knot_rows(ui: &mut egui::Ui, object: usize, knots: &[f64], e: &mut Edits) {
    let l = ui.label("Knots");
    ui.horizontal_wrapped(|ui| {
        for (k, t) in knots.iter().enumerate() {
            let mut v = *t;
            let (r, change) = number_field(ui, &mut v, &fields::KNOT, &e.refusal);
            r.labelled_by(l.id);
            e.field(change, || Command::MoveKnot {
                object,
                index: k,
                to: v,
            });
        }
    });
}
