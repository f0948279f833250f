//! Surfaces in the real application, driven through egui_kittest: added
//! from the Surface menu, a net point dragged in the 3D view and undone,
//! a weight typed in the inspector, and a weight that is not positive
//! refused with the document unchanged.

use casteljau_editor::actions::Action;
use casteljau_editor::document::SurfaceObject;
use casteljau_editor::{EditorApp, SceneObject};
use egui::{Key, Modifiers, Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

fn harness() -> Harness<'static, EditorApp> {
    Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), EditorApp::new())
}

fn drag(h: &mut Harness<'static, EditorApp>, p0: Pos2, p1: Pos2) {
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

fn surface(app: &EditorApp, object: usize) -> &SurfaceObject {
    match &app.doc.scene.objects[object] {
        SceneObject::Surface(s) => s,
        other => panic!("object {object} is not a surface: {other:?}"),
    }
}

#[test]
fn the_surface_menu_adds_a_sphere_and_selects_it() {
    let mut h = harness();
    h.run();
    let n = h.state().doc.scene.objects.len();
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add a NURBS sphere").click();
    h.run();
    let app = h.state();
    assert_eq!(app.doc.scene.objects.len(), n + 1);
    assert_eq!(app.selection.object, Some(n));
    let s = surface(app, n);
    assert_eq!(s.shape(), (9, 5));
    assert!(s.surface.weights().iter().any(|w| (*w - 1.0).abs() > 1e-3));
}

#[test]
fn dragging_a_net_point_in_the_3d_view_moves_it_and_undo_restores_it() {
    let mut h = harness();
    h.run();
    h.state_mut().run(Action::AddSurfacePatch);
    h.run();
    let object = h
        .state()
        .selection
        .object
        .expect("the new patch is selected");
    let before = h.state().doc.scene.clone();
    let index = 5; // an inner point of the 4 × 4 net
    let p0 = h
        .state()
        .handle_screen_pos(object, index)
        .expect("in the 3D view");
    let p1 = p0 + Vec2::new(25.0, -20.0);
    drag(&mut h, p0, p1);
    let now = h.state().handle_screen_pos(object, index).unwrap();
    assert!(now.distance(p1) < 1.5, "{now:?} vs {p1:?}");
    let moved = surface(h.state(), object);
    let old = match &before.objects[object] {
        SceneObject::Surface(s) => s,
        _ => unreachable!(),
    };
    use casteljau_editor::document::ObjectKind as _;
    for k in 0..16 {
        let (a, b) = (old.points3()[k], moved.points3()[k]);
        assert_eq!(a == b, k != index, "point {k}: {a} vs {b}");
    }
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().doc.scene, before, "one undo step for the drag");
}

#[test]
fn a_weight_set_in_the_inspector_changes_the_surface_and_zero_is_refused() {
    let mut h = harness();
    h.run();
    h.state_mut().run(Action::AddSurfacePatch);
    h.run();
    let object = h.state().selection.object.unwrap();
    h.state_mut().execute(casteljau_editor::Command::SetWeight {
        object,
        index: 5,
        weight: 3.0,
    });
    h.run();
    let s = surface(h.state(), object);
    assert_eq!(s.surface.weights()[5], 3.0);
    let before = h.state().doc.scene.clone();
    h.state_mut().execute(casteljau_editor::Command::SetWeight {
        object,
        index: 5,
        weight: 0.0,
    });
    h.run();
    assert_eq!(
        h.state().doc.scene,
        before,
        "the refused edit left the scene"
    );
    assert!(
        h.state().status.contains("positive"),
        "{}",
        h.state().status
    );
}
