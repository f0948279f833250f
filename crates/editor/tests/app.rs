//! The real application driven through egui_kittest: drag a control point,
//! undo and redo with the keyboard, refused edits keep the scene.

use casteljau_editor::{Command, EditorApp, SceneObject};
use egui::{Key, Modifiers, Pos2, Vec2};
use egui_kittest::Harness;

fn harness() -> Harness<'static, EditorApp> {
    Harness::builder()
        .with_size(Vec2::new(1200.0, 800.0))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), EditorApp::new())
}

fn first_point(app: &EditorApp) -> casteljau::glam::DVec2 {
    match &app.scene.objects[0] {
        SceneObject::Bezier { curve, .. } => curve.points()[1],
        _ => unreachable!("the gallery starts with a Bézier curve"),
    }
}

#[test]
fn dragging_a_control_point_changes_the_document_and_undo_restores_it() {
    let mut h = harness();
    h.run();
    let before = h.state().scene.clone();
    let p0 = h
        .state()
        .handle_screen_pos(0, 1)
        .expect("the handle is on the canvas");
    let p1 = p0 + Vec2::new(40.0, 25.0);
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
    let moved = first_point(h.state());
    assert_ne!(h.state().scene, before, "the drag moved the point");
    // the point follows the pointer: its new screen position is where the drag ended
    let now: Pos2 = h.state().handle_screen_pos(0, 1).unwrap();
    assert!(now.distance(p1) < 1.5, "{now:?} vs {p1:?}");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().scene, before, "one undo step for the whole drag");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Y);
    h.run();
    assert_eq!(first_point(h.state()), moved);
}

#[test]
fn refused_edits_keep_the_scene_and_say_why() {
    let mut h = harness();
    h.run();
    let before = h.state().scene.clone();
    h.state_mut().execute(Command::SetWeight {
        object: 2,
        index: 0,
        weight: -1.0,
    });
    h.run();
    assert_eq!(h.state().scene, before);
    assert!(
        h.state().status.starts_with("refused"),
        "{}",
        h.state().status
    );
    h.state_mut().execute(Command::MoveKnot {
        object: 1,
        index: 4,
        to: 9.0,
    });
    assert_eq!(h.state().scene, before);
    assert!(
        h.state().status.contains("neighbours"),
        "{}",
        h.state().status
    );
}

#[test]
fn inserting_a_knot_from_the_inspector() {
    let mut h = harness();
    h.run();
    h.state_mut().selected = Some(1);
    h.run();
    let knots = |app: &EditorApp| match &app.scene.objects[1] {
        SceneObject::BSpline { curve, .. } => curve.knots().knots().len(),
        _ => 0,
    };
    let n0 = knots(h.state());
    use egui_kittest::kittest::Queryable as _;
    h.get_by_label("Insert knot at t").click();
    h.run();
    assert_eq!(knots(h.state()), n0 + 1);
}
