//! The widgets the panels are built of: the edits a panel asks for in a
//! frame ([`Edits`]), action buttons, and the rows of coordinates and knots.

use casteljau::surface::Direction;
use std::cell::RefCell;

use casteljau::glam::DVec2;

use crate::actions::Action;
use crate::document::command::Command;
use crate::fields::{self, FieldChange, number_field};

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
                dir: Direction::U,
                index: k,
                to: v,
            });
        }
    });
}

/// A weight: a logarithmic slider (0.05 to 10) and a number field beside it,
/// both labelled `label`; what changed, as one field change.
pub(crate) fn weight_row(
    ui: &mut egui::Ui,
    label: &str,
    v: &mut f64,
    refusal: &RefCell<Option<String>>,
) -> FieldChange {
    ui.horizontal(|ui| {
        let l = ui.label(label);
        let s = ui
            .add(
                egui::Slider::new(v, 0.05..=10.0)
                    .logarithmic(true)
                    .show_value(false),
            )
            .labelled_by(l.id);
        let slid = FieldChange {
            changed: s.changed(),
            drag_start: s.drag_started(),
            dragging: s.dragged(),
            drag_end: s.drag_stopped(),
        };
        let (r, typed) = number_field(ui, v, &fields::WEIGHT, refusal);
        r.labelled_by(l.id);
        slid.or(typed)
    })
    .inner
}
