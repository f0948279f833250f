//! Surfaces in the real application, driven through egui_kittest: added
//! from the Surface menu, a net point dragged in the 3D view and undone, a
//! whole row dragged, a weight set and a weight that is not positive
//! refused, a knot row inserted from the u ruler and a knot dragged past
//! its neighbour refused, a split at the (u, v) picked in the domain view,
//! revolution and extrusion of a curve, and the linked hover of the domain
//! and 3D views.

use casteljau::surface::{Direction, ParamSurface as _};
use casteljau_editor::actions::Action;
use casteljau_editor::document::SurfaceObject;
use casteljau_editor::viewport3d::NetDrag;
use casteljau_editor::{EditorApp, SceneObject};
use egui::{Key, Modifiers, Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

mod common;
use common::drag;

fn harness() -> Harness<'static, EditorApp> {
    Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), EditorApp::new())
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

/// A harness with the bicubic patch added and selected.
fn patch_harness() -> (Harness<'static, EditorApp>, usize) {
    let mut h = harness();
    h.run();
    h.state_mut().run(Action::AddSurfacePatch);
    h.run();
    h.run();
    let object = h
        .state()
        .selection
        .object
        .expect("the new patch is selected");
    (h, object)
}

fn click(h: &mut Harness<'static, EditorApp>, p: Pos2, button: egui::PointerButton) {
    h.hover_at(p);
    h.run();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: p,
            button,
            pressed,
            modifiers: Modifiers::NONE,
        });
    }
    h.run();
}

#[test]
fn clicking_the_u_ruler_inserts_a_row_and_the_surface_stays() {
    let (mut h, object) = patch_harness();
    let old = surface(h.state(), object).surface.clone();
    let at = h
        .state()
        .ruler_screen_pos_in(Direction::U, 0.5)
        .expect("the u ruler is shown for a surface");
    click(&mut h, at, egui::PointerButton::Primary);
    let new = &surface(h.state(), object).surface;
    assert_eq!(new.homogeneous().shape(), (5, 4), "{}", h.state().status);
    let k = new.homogeneous().knots_u().knots().to_vec();
    assert!(k.iter().any(|t| (t - 0.5).abs() < 0.02), "{k:?}");
    for a in 0..=6 {
        for b in 0..=6 {
            let (u, v) = (f64::from(a) / 6.0, f64::from(b) / 6.0);
            assert!((new.eval(u, v) - old.eval(u, v)).length() < 1e-12);
        }
    }
    // the v ruler: insert a column, then right-click removes it again
    let at = h.state().ruler_screen_pos_in(Direction::V, 0.3).unwrap();
    click(&mut h, at, egui::PointerButton::Primary);
    assert_eq!(surface(h.state(), object).shape(), (5, 5));
    let knot = surface(h.state(), object)
        .surface
        .homogeneous()
        .knots_v()
        .knots()[4];
    let at = h.state().ruler_screen_pos_in(Direction::V, knot).unwrap();
    click(&mut h, at, egui::PointerButton::Secondary);
    assert_eq!(
        surface(h.state(), object).shape(),
        (5, 4),
        "{}",
        h.state().status
    );
}

#[test]
fn a_knot_dragged_past_its_neighbour_is_refused_and_the_surface_kept() {
    let (mut h, object) = patch_harness();
    h.state_mut()
        .execute(casteljau_editor::Command::InsertKnot {
            object,
            dir: Direction::V,
            knot: 0.5,
        });
    h.run();
    let before = h.state().doc.scene.clone();
    h.state_mut().execute(casteljau_editor::Command::MoveKnot {
        object,
        dir: Direction::V,
        index: 4,
        to: 1.5,
    });
    h.run();
    assert_eq!(h.state().doc.scene, before);
    assert!(
        h.state().status.contains("neighbour"),
        "{}",
        h.state().status
    );
}

#[test]
fn dragging_with_the_row_mode_moves_the_whole_row() {
    let (mut h, object) = patch_harness();
    h.state_mut().net_drag = NetDrag::Row;
    use casteljau_editor::document::ObjectKind as _;
    let before = surface(h.state(), object).points3().to_vec();
    let p0 = h
        .state()
        .handle_screen_pos(object, 6)
        .expect("in the 3D view");
    drag(&mut h, p0, p0 + Vec2::new(0.0, -30.0));
    let after = surface(h.state(), object).points3().to_vec();
    let by = after[6] - before[6];
    assert!(by.length() > 0.1, "the point moved: {by}");
    for k in 0..16 {
        let moved = after[k] - before[k];
        if k / 4 == 1 {
            assert!((moved - by).length() < 1e-12, "row point {k}");
        } else {
            assert_eq!(moved.length(), 0.0, "point {k} of another row");
        }
    }
    // and the column mode moves the column of the dragged point
    h.state_mut().net_drag = NetDrag::Column;
    let before = after;
    let p0 = h.state().handle_screen_pos(object, 6).unwrap();
    drag(&mut h, p0, p0 + Vec2::new(25.0, 0.0));
    let after = surface(h.state(), object).points3().to_vec();
    let by = after[6] - before[6];
    assert!(by.length() > 0.1, "the point moved: {by}");
    for k in 0..16 {
        let moved = after[k] - before[k];
        if k % 4 == 2 {
            assert!((moved - by).length() < 1e-12, "column point {k}");
        } else {
            assert_eq!(moved.length(), 0.0, "point {k} of another column");
        }
    }
}

#[test]
fn the_patch_splits_at_the_picked_point_into_four() {
    let (mut h, object) = patch_harness();
    let old = surface(h.state(), object).surface.clone();
    let n = h.state().doc.scene.objects.len();
    // pick (u, v) in the domain view by a click
    let r = h.state().domain_screen_rect();
    let sq = casteljau_editor::domain_view::domain_square(r);
    let at = casteljau_editor::domain_view::to_screen(sq, casteljau::glam::DVec2::new(0.25, 0.75));
    click(&mut h, at, egui::PointerButton::Primary);
    let [u, v] = h.state().surface_uv;
    assert!(
        (u - 0.25).abs() < 0.01 && (v - 0.75).abs() < 0.01,
        "{u} {v}"
    );
    h.state_mut().run(Action::SplitSurface);
    h.run();
    assert_eq!(
        h.state().doc.scene.objects.len(),
        n + 3,
        "{}",
        h.state().status
    );
    // each piece is the old surface over its part of the domain
    for k in 0..4 {
        let s = &surface(h.state(), object + k).surface;
        let (du, dv) = s.domain();
        for (a, b) in [(0.2, 0.3), (0.7, 0.9), (0.5, 0.5)] {
            let (x, y) = (du.global(a), dv.global(b));
            assert!(
                (s.eval(x, y) - old.eval(x, y)).length() < 1e-12,
                "piece {k}"
            );
        }
    }
    // a point on the boundary splits in the other direction only
    h.state_mut().surface_uv = [0.0, 0.5];
    h.state_mut().run(Action::SplitSurface);
    h.run();
    assert_eq!(h.state().doc.scene.objects.len(), n + 4);
    h.state_mut().surface_uv = [1.0, 0.0];
    let before = h.state().doc.scene.clone();
    h.state_mut().run(Action::SplitSurface);
    h.run();
    assert_eq!(h.state().doc.scene, before, "a corner does not split");
    assert!(h.state().status.contains("inside"), "{}", h.state().status);
}

#[test]
fn a_click_in_split_mode_splits_the_patch_where_it_lands() {
    let (mut h, object) = patch_harness();
    let old = surface(h.state(), object).surface.clone();
    let n = h.state().doc.scene.objects.len();
    h.get_by_label("Split at a click").click();
    h.run();
    let at = domain_point(&h, 0.5, 0.3);
    click(&mut h, at, egui::PointerButton::Primary);
    assert_eq!(
        h.state().doc.scene.objects.len(),
        n + 3,
        "{}",
        h.state().status
    );
    // the first piece ends at the clicked (u, v), and the mode is over
    let (du, dv) = surface(h.state(), object).surface.domain();
    assert!((du.end() - 0.5).abs() < 0.01 && (dv.end() - 0.3).abs() < 0.01);
    let p = surface(h.state(), object).surface.eval(du.end(), dv.end());
    assert!((p - old.eval(du.end(), dv.end())).length() < 1e-12);
    let count = h.state().doc.scene.objects.len();
    let again = domain_point(&h, 0.5, 0.5);
    click(&mut h, again, egui::PointerButton::Primary);
    assert_eq!(
        h.state().doc.scene.objects.len(),
        count,
        "one split per click of the mode"
    );
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().doc.scene.objects.len(), n);
}

#[test]
fn a_curve_revolves_and_extrudes_into_surfaces_and_a_bad_profile_is_refused() {
    let mut h = harness();
    h.run();
    // the NURBS circle crosses the axis: refused, with the reason
    h.state_mut().selection.object = Some(2);
    let before = h.state().doc.scene.clone();
    h.state_mut().run(Action::RevolveCurve);
    assert_eq!(h.state().doc.scene, before);
    assert!(
        h.state().status.contains("right of the axis"),
        "{}",
        h.state().status
    );
    // the extrusion of the B-spline
    h.state_mut().selection.object = Some(1);
    h.state_mut().run(Action::ExtrudeCurve);
    h.run();
    let n = h.state().doc.scene.objects.len();
    assert_eq!(n, before.objects.len() + 1);
    assert_eq!(h.state().selection.object, Some(n - 1));
    let s = surface(h.state(), n - 1);
    assert_eq!(s.surface.degree(), (3, 1));
    // with nothing selected, the commands say what they need
    h.state_mut().selection.object = None;
    h.state_mut().run(Action::ExtrudeCurve);
    assert!(h.state().status.contains("select"), "{}", h.state().status);
}

#[test]
fn hovering_the_domain_shows_the_point_in_3d_and_the_surface_shows_it_in_the_domain() {
    let (mut h, object) = patch_harness();
    let r = h.state().domain_screen_rect();
    let sq = casteljau_editor::domain_view::domain_square(r);
    let at = casteljau_editor::domain_view::to_screen(sq, casteljau::glam::DVec2::new(0.6, 0.3));
    h.hover_at(at);
    h.run();
    h.run();
    let uv = h.state().hover_uv.expect("the domain's point");
    assert!(
        (uv.x - 0.6).abs() < 0.01 && (uv.y - 0.3).abs() < 0.01,
        "{uv}"
    );
    assert_eq!(h.state().frame3d().probe, Some(uv));
    // the pointer over the surface in 3D: its (u, v) there
    let s = surface(h.state(), object).surface.clone();
    let p = s.eval(0.5, 0.5);
    let screen = h
        .state()
        .viewport
        .camera
        .to_screen(h.state().viewport.screen_rect(), p)
        .unwrap();
    h.hover_at(screen);
    h.run();
    h.run();
    let uv = h.state().hover_uv.expect("over the surface");
    assert!(
        (uv.x - 0.5).abs() < 0.03 && (uv.y - 0.5).abs() < 0.03,
        "{uv}"
    );
    let _ = object;
}

#[test]
fn the_join_inspector_reads_the_split_patches_and_makes_a_kinked_join_c1() {
    use casteljau::surface::bezier::ops::JoinContinuity;
    use casteljau_editor::document::surface_join::find_join;
    let (mut h, object) = patch_harness();
    h.state_mut().surface_uv = [0.5, 0.5];
    h.state_mut().run(Action::SplitSurface);
    h.run();
    // pieces: (u < 0.5, v < 0.5), (u < 0.5, v > 0.5), (u > 0.5, ...), ...
    let (a, b) = (object, object + 1);
    let join = |app: &EditorApp| {
        find_join(&surface(app, a).surface, &surface(app, b).surface).map(|j| j.continuity)
    };
    assert_eq!(join(h.state()), Ok(JoinContinuity::C1));
    // kink the second piece's row next to the shared boundary
    use casteljau_editor::document::ObjectKind as _;
    let n = surface(h.state(), b).points3().len();
    let (_, cols) = surface(h.state(), b).shape();
    let column: Vec<usize> = (0..n).filter(|k| k % cols == 1).collect();
    h.state_mut()
        .execute(casteljau_editor::Command::TranslatePoints3 {
            object: b,
            indices: column,
            by: casteljau::glam::DVec3::new(0.0, 0.0, 0.8),
        });
    h.state_mut().selection.object = Some(a);
    let id = h.state().doc.scene.objects.id(b);
    h.state_mut().join_surface = Some(id);
    h.run();
    assert_eq!(join(h.state()), Ok(JoinContinuity::C0));
    assert!(
        h.query_by_label_contains("C0 only").is_some(),
        "the inspector says how the patches join"
    );
    h.get_by_label("Make C1").click();
    h.run();
    h.run();
    assert_eq!(
        join(h.state()),
        Ok(JoinContinuity::C1),
        "{}",
        h.state().status
    );
    assert!(
        h.query_by_label_contains("C1 (the cross derivatives agree)")
            .is_some()
    );
    // one undo step takes it back
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(join(h.state()), Ok(JoinContinuity::C0));
}

#[test]
fn the_scaffolding_steps_through_the_scheme_at_the_picked_point() {
    let (mut h, _) = patch_harness();
    h.state_mut().scaffold.on = true;
    h.state_mut().scaffold.steps = 2;
    h.run();
    assert!(
        h.query_by_label_contains("de Casteljau scaffolding")
            .is_some(),
        "the switch is in the inspector"
    );
    let frame = h.state().frame3d();
    let (scheme, steps, at) = frame.scaffold.expect("shown for the selected surface");
    assert_eq!(
        (scheme, steps),
        (casteljau_editor::viewport3d::scaffold::Scheme::TensorU, 2)
    );
    assert!((at.x - 0.4).abs() < 1e-12 && (at.y - 0.6).abs() < 1e-12);
    h.state_mut().scaffold.on = false;
    assert!(h.state().frame3d().scaffold.is_none());
}

/// The screen point of global `(u, v)` in the domain view of the last
/// frame (the patch's domain is the unit square).
fn domain_point(h: &Harness<'static, EditorApp>, u: f64, v: f64) -> Pos2 {
    let sq = casteljau_editor::domain_view::domain_square(h.state().domain_screen_rect());
    casteljau_editor::domain_view::to_screen(sq, casteljau::glam::DVec2::new(u, v))
}

/// The area of the surface's tessellation (trimmed if trimmed).
fn mesh_area(app: &EditorApp, object: usize) -> f64 {
    use casteljau_editor::document::ObjectKind as _;
    let o = surface(app, object);
    let mesh = match o.to_trimmed() {
        Some(t) => t.tessellate(1e-3).unwrap(),
        None => casteljau::surface::tessellate::tessellate_grid(&o.surface, 32, 32).unwrap(),
    };
    mesh.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            0.5 * (b - a).cross(c - a).length()
        })
        .sum()
}

#[test]
fn drawing_a_hole_trims_the_surface_and_a_crossing_loop_is_refused() {
    let (mut h, object) = patch_harness();
    let whole = mesh_area(h.state(), object);
    h.state_mut().trim_draft.tool = casteljau_editor::session::DomainTool::Hole;
    h.run();
    for (u, v) in [(0.3, 0.3), (0.7, 0.3), (0.7, 0.7), (0.3, 0.7)] {
        let p = domain_point(&h, u, v);
        click(&mut h, p, egui::PointerButton::Primary);
    }
    // click the first point again: the hole closes
    let p = domain_point(&h, 0.3, 0.3);
    click(&mut h, p, egui::PointerButton::Primary);
    let trim = surface(h.state(), object).trim().to_vec();
    assert_eq!(
        trim.len(),
        2,
        "the domain as the outer loop and the hole: {}",
        h.state().status
    );
    assert!((trim[1].points[2] - casteljau::glam::DVec2::new(0.7, 0.7)).length() < 0.01);
    let trimmed = mesh_area(h.state(), object);
    assert!(
        trimmed < 0.95 * whole,
        "the hole removes area: {trimmed} of {whole}"
    );
    // the picked point (0.4, 0.6) lies in the hole: the ray-parity view says so
    h.state_mut().trim_draft.parity = true;
    h.run();
    assert!(h.query_by_label_contains("trimmed away").is_some());
    // drag a hole's corner over the opposite edge: where the loop would
    // cross itself the drag is refused, the corner stays where it was last
    // valid, and one undo step takes the drag back
    let before = h.state().doc.scene.clone();
    let from = h.state().trim_screen_positions(object)[1][0];
    let to = domain_point(&h, 0.9, 0.5);
    drag(&mut h, from, to);
    assert!(
        h.state().status.contains("crosses itself"),
        "{}",
        h.state().status
    );
    let corner = surface(h.state(), object).trim()[1].points[0];
    assert!(corner.x < 0.7, "stopped before the crossing: {corner}");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().doc.scene, before);
    // a loop outside the domain, by command: refused
    h.state_mut().execute(casteljau_editor::Command::SetTrim {
        object,
        loops: vec![casteljau_editor::document::TrimLoop {
            points: vec![
                casteljau::glam::DVec2::new(0.2, 0.2),
                casteljau::glam::DVec2::new(1.4, 0.2),
                casteljau::glam::DVec2::new(0.2, 0.8),
            ],
            spline: false,
        }],
    });
    assert_eq!(h.state().doc.scene, before);
    assert!(h.state().status.contains("outside"), "{}", h.state().status);
    // remove the trim from the toolbar: the whole surface again, one undo
    h.get_by_label("Remove the trim").click();
    h.run();
    assert!(surface(h.state(), object).trim().is_empty());
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(surface(h.state(), object).trim().len(), 2);
}

#[test]
fn a_spline_outer_loop_drawn_with_enter_is_saved_and_opened_again() {
    let (mut h, object) = patch_harness();
    h.state_mut().trim_draft.tool = casteljau_editor::session::DomainTool::Outer;
    h.state_mut().trim_draft.spline = true;
    h.run();
    for (u, v) in [
        (0.2, 0.2),
        (0.8, 0.25),
        (0.75, 0.8),
        (0.3, 0.7),
        (0.15, 0.5),
    ] {
        let p = domain_point(&h, u, v);
        click(&mut h, p, egui::PointerButton::Primary);
    }
    h.key_press(Key::Enter);
    h.run();
    let o = surface(h.state(), object);
    assert_eq!(o.trim().len(), 1, "{}", h.state().status);
    assert!(o.trim()[0].spline);
    let text = h.state().doc.scene.to_json();
    let back = casteljau_editor::Scene::from_json(&text).unwrap();
    assert_eq!(back, h.state().doc.scene);
    // a file whose loop crosses itself is refused as a whole
    let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
    let objects = value["scene"]["objects"].as_array_mut().unwrap();
    // a bow tie: the loop's second edge crosses its fourth
    objects.last_mut().unwrap()["trim"] = serde_json::json!([{
        "points": [[0.2, 0.2], [0.8, 0.8], [0.8, 0.2], [0.2, 0.8]],
        "spline": false
    }]);
    let bad = serde_json::to_string(&value).unwrap();
    let e = casteljau_editor::Scene::from_json(&bad).unwrap_err();
    assert!(e.to_string().contains("crosses itself"), "{e}");
    // too few points: refused with the reason
    h.state_mut().trim_draft.tool = casteljau_editor::session::DomainTool::Hole;
    let p = domain_point(&h, 0.5, 0.5);
    click(&mut h, p, egui::PointerButton::Primary);
    h.key_press(Key::Enter);
    h.run();
    assert!(
        h.state().status.contains("at least 3"),
        "{}",
        h.state().status
    );
}

#[test]
fn an_interpolating_surface_follows_its_dragged_data_point() {
    use casteljau_editor::document::InterpolatingObject;
    let mut h = harness();
    h.run();
    h.state_mut().run(Action::AddInterpolating);
    h.run();
    h.run();
    let object = h.state().selection.object.unwrap();
    let get = |app: &EditorApp| -> InterpolatingObject {
        match &app.doc.scene.objects[object] {
            SceneObject::Interpolating(o) => (**o).clone(),
            other => panic!("not an interpolating surface: {other:?}"),
        }
    };
    let before = h.state().doc.scene.clone();
    let p0 = h
        .state()
        .handle_screen_pos(object, 12)
        .expect("the middle data point is in view");
    drag(&mut h, p0, p0 + Vec2::new(0.0, -30.0));
    let o = get(h.state());
    use casteljau_editor::document::ObjectKind as _;
    let moved = o.points3()[12];
    let (us, vs) = o.params();
    // the surface was solved again through the moved point
    let s = o.surface().unwrap();
    assert!((s.eval(us[2], vs[2]) - moved).length() < 1e-12);
    assert_ne!(h.state().doc.scene, before);
    // the knots follow from the data: the ruler refuses, with the reason
    let at = h.state().ruler_screen_pos_in(Direction::U, 0.2).unwrap();
    click(&mut h, at, egui::PointerButton::Primary);
    assert!(
        h.state().status.contains("follow from its data"),
        "{}",
        h.state().status
    );
    // another parametrization, from the inspector; then undo both steps
    h.get_by_label("uniform").click();
    h.run();
    assert_eq!(
        get(h.state()).parametrization(),
        casteljau_editor::document::kinds::interpolating::GridParametrization::Uniform
    );
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().doc.scene, before);
}

#[test]
fn a_gregory_twin_dragged_in_3d_shapes_one_boundary_and_the_twins_join_again() {
    use casteljau_editor::document::GregoryObject;
    let mut h = harness();
    h.run();
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add a Gregory patch (twin inner points)")
        .click();
    h.run();
    h.run();
    let object = h.state().selection.object.unwrap();
    let get = |app: &EditorApp| -> GregoryObject {
        match &app.doc.scene.objects[object] {
            SceneObject::Gregory(o) => (**o).clone(),
            other => panic!("not a Gregory patch: {other:?}"),
        }
    };
    let before = h.state().doc.scene.clone();
    let g0 = get(h.state());
    assert!(!g0.is_bicubic());
    // the inspector names the blends at the picked (u, v) and the twins
    assert!(h.query_by_label_contains("Q11 = ").is_some());
    assert!(h.query_all_by_label("P111").next().is_some());
    // the twin P_111 (handle 16) shapes the derivative across u = 0 only
    let p0 = h
        .state()
        .handle_screen_pos(object, 16)
        .expect("the twin is in view");
    drag(&mut h, p0, p0 + Vec2::new(0.0, -30.0));
    let g = get(h.state());
    use casteljau_editor::document::ObjectKind as _;
    assert_ne!(g.points3()[16], g0.points3()[16]);
    for k in (0..20).filter(|k| *k != 16) {
        assert_eq!(g.points3()[k], g0.points3()[k], "point {k}");
    }
    let d = |o: &GregoryObject, u, v, a, b| o.patch().deriv(u, v, a, b);
    let third = 1.0 / 3.0;
    assert!((d(&g, third, 0.0, 0, 1) - d(&g0, third, 0.0, 0, 1)).length() < 1e-12);
    assert!((d(&g, 0.0, third, 1, 0) - d(&g0, 0.0, third, 1, 0)).length() > 1e-3);
    // the patch is picked in the domain view and its inspector follows
    let at = domain_point(&h, 0.25, 0.75);
    click(&mut h, at, egui::PointerButton::Primary);
    assert!((h.state().surface_uv[0] - 0.25).abs() < 0.01);
    assert!(
        h.query_by_label_contains("Q11 = 0.25").is_some(),
        "the blend u/(u + v) at (0.25, 0.75)"
    );
    // join the twins: a bicubic through the means, one undo step
    h.get_by_label("Join the twins (a bicubic)").click();
    h.run();
    assert!(get(h.state()).is_bicubic());
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(get(h.state()), g);
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().doc.scene, before);
    // knots and splits are refused in words, the patch kept
    h.state_mut()
        .execute(casteljau_editor::Command::InsertKnot {
            object,
            dir: Direction::U,
            knot: 0.5,
        });
    h.run();
    assert!(h.state().status.contains("refused"), "{}", h.state().status);
    h.state_mut().run(Action::SplitSurface);
    h.run();
    assert_eq!(h.state().doc.scene, before);
}

const CHECKBOX: egui::accesskit::Role = egui::accesskit::Role::CheckBox;

/// Clicks the box labelled `label` (the object list has the same names).
fn tick(h: &mut Harness<'static, EditorApp>, label: &str) {
    h.get_by_role_and_label(CHECKBOX, label).click();
    h.run();
}

#[test]
fn a_loft_through_ticked_curves_is_added_and_a_rational_section_refused() {
    let mut h = harness();
    h.run();
    let n = h.state().doc.scene.objects.len();
    // the selected Bézier curve is the first section already
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Loft through curves…").click();
    h.run();
    assert!(
        h.query_by_role_and_label(CHECKBOX, "1. cubic Bézier")
            .is_some()
    );
    // a circle is rational: refused in the window, the scene kept
    tick(&mut h, "NURBS circle");
    h.run();
    let before = h.state().doc.scene.clone();
    h.get_by_label("Loft").click();
    h.run();
    assert_eq!(h.state().doc.scene, before);
    // in the window and in the status bar
    assert_eq!(
        h.query_all_by_label_contains("weights other than 1")
            .count(),
        2,
        "{}",
        h.state().status
    );
    // untick it, tick the B-spline and the space curve: three sections
    tick(&mut h, "2. NURBS circle");
    h.run();
    tick(&mut h, "cubic B-spline");
    h.run();
    tick(&mut h, "space curve");
    h.run();
    assert!(
        h.query_by_role_and_label(CHECKBOX, "3. space curve")
            .is_some()
    );
    h.get_by_label("Loft").click();
    h.run();
    let app = h.state();
    assert_eq!(app.doc.scene.objects.len(), n + 1);
    assert_eq!(app.selection.object, Some(n));
    let s = &surface(app, n).surface;
    assert_eq!(s.degree().1, 2, "degree across three sections");
    // it passes through the Bézier curve in the plane z = 0
    let SceneObject::Bezier(b) = &app.doc.scene.objects[0] else {
        panic!("the gallery starts with a Bézier curve");
    };
    let (du, dv) = s.domain();
    for k in 0..=8 {
        let t = k as f64 / 8.0;
        let on = s.eval(du.global(t), dv.start());
        let c = b.curve.eval(b.curve.domain().global(t));
        assert!((on - c.extend(0.0)).length() < 1e-12, "{on} vs {c}");
    }
    assert!(h.query_by_label("Loft").is_none(), "the window closes");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().doc.scene, before);
}

#[test]
fn a_hierarchical_surface_is_edited_level_by_level_and_flattened() {
    use casteljau_editor::document::HierarchicalObject;
    use casteljau_editor::document::ObjectKind as _;
    let mut h = harness();
    h.run();
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add a hierarchical surface (a level of detail)")
        .click();
    h.run();
    h.run();
    let object = h.state().selection.object.unwrap();
    let get = |app: &EditorApp| -> HierarchicalObject {
        match &app.doc.scene.objects[object] {
            SceneObject::Hierarchical(o) => (**o).clone(),
            other => panic!("not a hierarchical surface: {other:?}"),
        }
    };
    let before = h.state().doc.scene.clone();
    let o0 = get(h.state());
    assert_eq!((o0.levels(), o0.level()), (2, 1));
    // drag a point of level 1: the surface moves inside the level's region only
    let k = o0.points3().len() / 2;
    let p0 = h.state().handle_screen_pos(object, k).expect("in view");
    drag(&mut h, p0, p0 + Vec2::new(0.0, -30.0));
    let o1 = get(h.state());
    assert_ne!(o1.points3()[k], o0.points3()[k]);
    let (ru, rv) = o1.hierarchy().overlays()[0].region;
    let (mut inside, mut outside) = (0.0f64, 0.0f64);
    for a in 0..=20 {
        for b in 0..=20 {
            let (u, v) = (a as f64 / 20.0, b as f64 / 20.0);
            let d = (o1.hierarchy().eval(u, v) - o0.hierarchy().eval(u, v)).length();
            if ru.contains(u) && rv.contains(v) {
                inside = inside.max(d);
            } else {
                outside = outside.max(d);
            }
        }
    }
    assert!(inside > 1e-3 && outside == 0.0, "{inside} {outside}");
    // the base level: its 6 × 6 points
    h.get_by_label("0 (base)").click();
    h.run();
    assert_eq!(get(h.state()).level(), 0);
    assert_eq!(get(h.state()).points3().len(), 36);
    // a new level around the point picked in the domain view
    let at = domain_point(&h, 0.7, 0.3);
    click(&mut h, at, egui::PointerButton::Primary);
    h.get_by_label("Add a level around the picked (u, v)")
        .click();
    h.run();
    let o2 = get(h.state());
    assert_eq!((o2.levels(), o2.level()), (3, 2));
    let (ru, rv) = o2.hierarchy().overlays()[1].region;
    assert!(ru.contains(0.7) && rv.contains(0.3), "{ru:?} {rv:?}");
    assert!(o2.points3().len() >= 9);
    // the knots come from the levels: the ruler refuses, in words
    let at = h.state().ruler_screen_pos_in(Direction::U, 0.2).unwrap();
    click(&mut h, at, egui::PointerButton::Primary);
    assert!(
        h.state().status.contains("come from its levels"),
        "{}",
        h.state().status
    );
    // flattened: one B-spline surface, equal to the hierarchy
    h.get_by_label("Flatten into one B-spline surface").click();
    h.run();
    let flat = surface(h.state(), object).surface.clone();
    for (u, v) in [(0.5, 0.5), (0.7, 0.3), (0.1, 0.95)] {
        assert!((flat.eval(u, v) - o2.hierarchy().eval(u, v)).length() < 1e-12);
    }
    // four steps: the drag, the level, the new level, the flattening
    for _ in 0..4 {
        h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
        h.run();
    }
    assert!(
        h.state().doc.scene == before,
        "four undo steps restore the scene"
    );
}
