//! Triangular patches and scattered data in the real application, driven
//! through egui_kittest: a patch added from the Surface menu, its point
//! picked in the triangle of its domain and read in barycentric
//! coordinates, its degree raised, split by a click (1-to-2 near an edge,
//! 1-to-3 inside) and 1-to-4, the diamonds across the pieces' common edge
//! read, bent by a drag in 3D and made planar again; scattered data added,
//! its interpolant and gradients switched, points added by clicks on the
//! floor of the 3D view and in the plane view, a height dragged in 3D and
//! a site in the plane.

use casteljau::glam::DVec2;
use casteljau_editor::actions::Action;
use casteljau_editor::document::ObjectKind as _;
use casteljau_editor::document::{ScatteredObject, TriangularObject};
use casteljau_editor::{EditorApp, SceneObject};
use egui::accesskit::Role;
use egui::{Key, Modifiers, Pos2, Vec2};
use egui_kittest::Harness;

mod common;
use common::{click, drag, harness};
use egui_kittest::kittest::Queryable as _;

/// The screen point of `(u, v)` in the domain view of the last frame.
fn domain_point(h: &Harness<'static, EditorApp>, u: f64, v: f64) -> Pos2 {
    let sq = casteljau_editor::domain_view::domain_square(h.state().domain_screen_rect());
    casteljau_editor::domain_view::to_screen(sq, DVec2::new(u, v))
}

fn triangular(app: &EditorApp, object: usize) -> TriangularObject {
    match &app.doc.scene.objects[object] {
        SceneObject::Triangular(o) => (**o).clone(),
        other => panic!("object {object} is not a triangular patch: {other:?}"),
    }
}

fn scattered(app: &EditorApp, object: usize) -> ScatteredObject {
    match &app.doc.scene.objects[object] {
        SceneObject::Scattered(o) => (**o).clone(),
        other => panic!("object {object} is not scattered data: {other:?}"),
    }
}

/// Adds a triangular patch from the Surface menu; its index.
fn add_patch(h: &mut Harness<'static, EditorApp>) -> usize {
    h.run();
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add a triangular Bézier patch").click();
    h.run();
    h.run();
    h.state()
        .selection
        .object
        .expect("the new patch is selected")
}

#[test]
fn a_triangular_patch_is_picked_in_its_triangle_raised_and_split() {
    let mut h = harness(EditorApp::new());
    let object = add_patch(&mut h);
    let n = h.state().doc.scene.objects.len();
    assert_eq!(triangular(h.state(), object).degree(), 3);
    // a click beyond the edge u + v = 1 picks the point on it; inside,
    // the point itself, read in barycentric coordinates
    let out = domain_point(&h, 0.8, 0.8);
    click(&mut h, out);
    let [u, v] = h.state().surface_uv;
    assert!(
        (u + v - 1.0).abs() < 1e-9 && (u - 0.5).abs() < 0.01,
        "{u} {v}"
    );
    let at = domain_point(&h, 0.2, 0.3);
    click(&mut h, at);
    assert!(
        h.query_by_label_contains("picked (u, v, w) = (0.20")
            .is_some(),
        "the inspector reads the point in barycentric coordinates"
    );
    // the probe shows the scaffolding there: 6 + 3 + 1 points
    let frame = h.state().frame3d();
    let probe = frame.probe.expect("the probe of the selected patch");
    let made = h.state().doc.scene.objects[object].construction_at(probe);
    assert_eq!(made.handles.len(), 10);
    // the pointer over the patch in 3D: its (u, v) there, inside the
    // triangle (the domain view reads it as (u, v, w))
    let centre = triangular(h.state(), object)
        .param_surface()
        .unwrap()
        .eval(0.3, 0.3);
    let view = &h.state().viewport;
    let over = view.camera.to_screen(view.screen_rect(), centre).unwrap();
    h.hover_at(over);
    h.run();
    h.run();
    let uv = h.state().hover_uv.expect("the pointer is over the patch");
    assert!((uv - DVec2::splat(0.3)).length() < 0.05, "{uv}");
    // raise the degree: the same surface
    let before = triangular(h.state(), object);
    h.get_by_label("Elevate degree").click();
    h.run();
    let raised = triangular(h.state(), object);
    assert_eq!(raised.degree(), 4);
    let s = |o: &TriangularObject| o.param_surface().unwrap().eval(0.2, 0.3);
    assert!((s(&raised) - s(&before)).length() < 1e-13);
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    // click-to-split near an edge: two pieces on it; inside: three
    h.get_by_role_and_label(Role::CheckBox, "Click to split")
        .click();
    h.run();
    assert!(h.state().click_split);
    let near = domain_point(&h, 0.5, 0.02);
    click(&mut h, near);
    assert_eq!(
        h.state().doc.scene.objects.len(),
        n + 1,
        "{}",
        h.state().status
    );
    assert!(!h.state().click_split, "one split per click of the mode");
    // the first piece has the clicked point snapped onto v = 0 as a
    // corner: (u, 0, w) scaled to sum to 1
    let first = triangular(h.state(), object);
    let [u, v] = h.state().surface_uv;
    assert!(v > 0.0 && v < 0.04, "{v}");
    let snapped = before.param_surface().unwrap().eval(u / (1.0 - v), 0.0);
    assert!(
        first
            .corners()
            .iter()
            .any(|c| (*c - snapped).length() < 1e-12)
    );
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    h.get_by_role_and_label(Role::CheckBox, "Click to split")
        .click();
    h.run();
    let inside = domain_point(&h, 0.3, 0.3);
    click(&mut h, inside);
    assert_eq!(h.state().doc.scene.objects.len(), n + 2);
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    // 1-to-4 from the inspector
    h.get_by_label("Split the triangular patch 1-to-4").click();
    h.run();
    assert_eq!(h.state().doc.scene.objects.len(), n + 3);
    assert!(h.state().status.contains("four"), "{}", h.state().status);
}

#[test]
fn the_diamonds_across_split_pieces_are_planar_until_a_drag_and_g1_mends_them() {
    let mut h = harness(EditorApp::new());
    let object = add_patch(&mut h);
    h.state_mut().surface_uv = [0.3, 0.35];
    h.state_mut().run(Action::SplitSurface);
    h.run();
    let (f, g) = (object, object + 1);
    h.state_mut().selection.object = Some(f);
    h.state_mut().join_surface = Some(h.state().doc.scene.objects.id(g));
    h.run();
    h.run();
    assert!(
        h.query_by_label_contains("every diamond is planar")
            .is_some(),
        "the inspector reads the diamonds"
    );
    assert_eq!(h.state().frame3d().marks.len(), 3, "three diamonds drawn");
    // pull up in 3D a point of the second piece that bends a diamond (one
    // next to the common edge)
    let join = casteljau_editor::document::kinds::triangular::edge_join;
    h.state_mut().selection.object = Some(g);
    h.run();
    let before = triangular(h.state(), g);
    let k = (0..10)
        .find(|&k| {
            let moved = {
                let mut o = before.clone();
                let p = o.points3()[k] + casteljau::glam::DVec3::Z;
                o.move_point3(k, p).unwrap();
                o
            };
            join(&triangular(h.state(), f), &moved)
                .unwrap()
                .is_some_and(|j| j.defect() > 1e-3)
        })
        .expect("a point next to the edge bends a diamond");
    let p0 = h.state().handle_screen_pos(g, k).expect("in view");
    drag(&mut h, p0, p0 + Vec2::new(0.0, -40.0));
    let bent = join(&triangular(h.state(), f), &triangular(h.state(), g))
        .unwrap()
        .unwrap();
    assert!(bent.defect() > 1e-3, "{}", bent.defect());
    // from the first piece's inspector: make the join G1
    h.state_mut().selection.object = Some(f);
    h.run();
    h.get_by_label("Make G1").click();
    h.run();
    h.run();
    let mended = join(&triangular(h.state(), f), &triangular(h.state(), g))
        .unwrap()
        .unwrap();
    assert!(mended.defect() < 1e-9, "{}", h.state().status);
    assert!(
        h.query_by_label_contains("every diamond is planar")
            .is_some()
    );
}

#[test]
fn scattered_data_switch_interpolants_take_clicked_points_and_dragged_heights() {
    let mut h = harness(EditorApp::new());
    h.run();
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add scattered data (Clough–Tocher, Powell–Sabin)")
        .click();
    h.run();
    h.run();
    let object = h.state().selection.object.unwrap();
    let o = scattered(h.state(), object);
    assert!(o.kind_label().starts_with("Clough–Tocher"));
    let t = o.triangles().len();
    assert!(
        h.query_by_label_contains(&format!("{} patches", 3 * t))
            .is_some()
    );
    // Powell-Sabin: six quadratics per triangle; then local gradients
    h.get_by_label("Powell–Sabin (6 quadratics per triangle)")
        .click();
    h.run();
    assert_eq!(scattered(h.state(), object).patch_count(), 6 * t);
    h.get_by_label("local least-squares quadratic").click();
    h.run();
    let o = scattered(h.state(), object);
    assert_eq!(
        o.estimator,
        casteljau_editor::document::kinds::scattered::Estimator::LocalQuadratic
    );
    // a drag moves a height only
    let p = o.points()[3];
    let at = h.state().handle_screen_pos(object, 3).expect("in view");
    drag(&mut h, at, at + Vec2::new(0.0, -30.0));
    let q = scattered(h.state(), object).points()[3];
    assert!(q.z > p.z + 0.1 && q.truncate() == p.truncate(), "{p} {q}");
    // clicks on the floor add points where they land, on the surface
    h.get_by_role_and_label(Role::CheckBox, "Click the floor to add points")
        .click();
    h.run();
    // the data close up; a spot of the floor under a triangle's centre,
    // away from every point on the screen
    let mut only = h.state().doc.scene.clone();
    only.objects = vec![h.state().doc.scene.objects[object].clone()].into();
    h.state_mut().viewport.frame_scene(&only);
    h.run();
    let handles = h.state().handle_screen_positions(object);
    let view = &h.state().viewport;
    let (floor, spot) = o
        .triangles()
        .iter()
        .map(|t| {
            let c = t.iter().map(|k| o.points()[*k].truncate()).sum::<DVec2>() / 3.0;
            let floor = c.extend(0.0);
            (
                floor,
                view.camera.to_screen(view.screen_rect(), floor).unwrap(),
            )
        })
        .find(|(_, spot)| handles.iter().flatten().all(|p| p.distance(*spot) > 14.0))
        .expect("a spot of the floor away from the points");
    let k = o.points().len();
    let inside = o.height_at(floor.truncate()).expect("inside the hull");
    click(&mut h, spot);
    let o = scattered(h.state(), object);
    assert_eq!(o.points().len(), k + 1, "{}", h.state().status);
    // where the click met the floor, at the surface's height there
    let new = o.points()[k];
    assert!((new.truncate() - floor.truncate()).length() < 0.05, "{new}");
    assert!((new.z - inside).abs() < 0.05, "{new} {inside}");
    assert_eq!(h.state().selection.point, Some(k));
    // and the selected one is deleted again
    h.get_by_label("Delete control point").click();
    h.run();
    assert_eq!(scattered(h.state(), object).points().len(), k);
    // the plane view: a click off the sites adds one there, a drag moves
    // a site in the plane and keeps its height
    let map = |h: &Harness<'static, EditorApp>| {
        let o = scattered(h.state(), object);
        let sites: Vec<DVec2> = o.points().iter().map(|p| p.truncate()).collect();
        let rect = h
            .state()
            .domain_screen_rect()
            .shrink2(Vec2::new(12.0, 40.0));
        (casteljau_editor::view::View::fit(&sites, rect), rect)
    };
    let m = map(&h);
    let o = scattered(h.state(), object);
    let t = o.triangles()[0];
    let c = t.iter().map(|k| o.points()[*k].truncate()).sum::<DVec2>() / 3.0;
    click(&mut h, m.0.to_screen(m.1, c));
    let o = scattered(h.state(), object);
    assert_eq!(o.points().len(), k + 1, "{}", h.state().status);
    assert!((o.points()[k].truncate() - c).length() < 0.05);
    let m = map(&h);
    let before = o.points()[0];
    let from = m.0.to_screen(m.1, before.truncate());
    drag(&mut h, from, from + Vec2::new(6.0, 4.0));
    let after = scattered(h.state(), object).points()[0];
    assert!(
        after.x > before.x && after.y < before.y && after.z == before.z,
        "{before} {after}"
    );
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(
        scattered(h.state(), object).points()[0],
        before,
        "one undo step"
    );
}
