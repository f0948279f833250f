//! What the kittests share: the application at the editor's size, a click
//! and a drag (each test binary uses some of them).
#![allow(dead_code)]

use casteljau_editor::EditorApp;
use egui::{Modifiers, Pos2, Vec2};
use egui_kittest::Harness;

/// The real application, 1280 × 800.
pub fn harness(app: EditorApp) -> Harness<'static, EditorApp> {
    Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), app)
}

/// A primary click at `p`.
pub fn click(h: &mut Harness<'static, EditorApp>, p: Pos2) {
    h.hover_at(p);
    h.run();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: p,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
    h.run();
}

/// A drag from `p0` to `p1` in four steps.
pub fn drag(h: &mut Harness<'static, EditorApp>, p0: Pos2, p1: Pos2) {
    h.hover_at(p0);
    h.run();
    h.drag_at(p0);
    h.run();
    for k in 1..=4 {
        h.hover_at(p0 + (p1 - p0) * (k as f32 / 4.0));
        h.run();
    }
    h.drop_at(p1);
    h.run();
}
