//! The Select tool: click a handle to select it (Shift+click a curve to
//! pick `t` there), drag it to move it (Alt+drag a NURBS point to change
//! its weight), drag the background to pan. A drag is one undo step.

use egui::Rect;

use super::{CanvasTool, Tool};
use crate::document::command::Command;
use crate::draw::SNAP;
use crate::session::{Grab, Session};

/// The Select tool (it holds nothing between frames: a drag in progress is
/// the session's gesture).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SelectTool;

impl CanvasTool for SelectTool {
    fn id(&self) -> Tool {
        Tool::Select
    }

    fn input(
        &mut self,
        s: &mut Session,
        ui: &egui::Ui,
        response: &egui::Response,
        rect: Rect,
    ) -> Option<Tool> {
        let origin = ui.input(|i| i.pointer.press_origin());
        let shift = ui.input(|i| i.modifiers.shift);
        if response.clicked()
            && shift
            && let Some(pos) = response.interact_pointer_pos()
            && let Some(o) = s.selection.object.and_then(|i| s.doc.scene.objects.get(i))
            && let Some(u) = crate::draw::nearest_param(o, s.view.to_scene(rect, pos))
        {
            s.t = o.domain().local(u).clamp(0.0, 1.0);
            s.status = format!("t picked on the curve: u = {u:.4}");
        } else if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match s.pick(pos) {
                Some((o, k)) => {
                    s.selection.object = Some(o);
                    s.selection.point = Some(k);
                    s.status = format!("selected point {k} of {}", s.doc.scene.objects[o].name());
                }
                None => s.selection.point = None,
            }
        }
        if response.drag_started()
            && let Some(pos) = origin.or(response.interact_pointer_pos())
            && let Some((object, index)) = s.pick(pos)
        {
            s.selection.object = Some(object);
            s.selection.point = Some(index);
            let alt = ui.input(|i| i.modifiers.alt);
            let nurbs = s.doc.scene.objects[object].weights().is_some();
            s.begin(if alt && nurbs {
                Grab::Weight { object, index }
            } else {
                Grab::Point { object, index }
            });
        }
        if response.dragged() {
            let grab = s.gesture.as_ref().map(|g| g.grab.clone());
            match grab {
                Some(Grab::Point { object, index }) => {
                    if let Some(pos) = response.interact_pointer_pos() {
                        let mut to = s.view.to_scene(rect, pos);
                        if s.overlays.snap {
                            to = (to / SNAP).round() * SNAP;
                        }
                        s.preview(&Command::MovePoint { object, index, to });
                    }
                }
                Some(Grab::Weight { object, index }) => {
                    if let Some(w) = s.doc.scene.objects[object].weights() {
                        let w = w[index] * f64::from(-response.drag_delta().y / 80.0).exp();
                        s.preview(&Command::SetWeight {
                            object,
                            index,
                            weight: w,
                        });
                        s.status = format!("weight {index} = {w:.4}");
                    }
                }
                _ => s.view.pan(response.drag_delta()),
            }
        }
        if response.drag_stopped() {
            let what = match s.gesture.as_ref().map(|g| g.grab.clone()) {
                Some(Grab::Weight { index, .. }) => format!("changed weight {index}"),
                Some(Grab::Point { index, object }) => format!(
                    "moved control point {index} of {}",
                    s.doc.scene.objects[object].name()
                ),
                _ => String::new(),
            };
            s.finish(&what);
        }
        None
    }
}
