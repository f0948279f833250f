//! The real application driven through egui_kittest: drag a control point
//! in 2D and in 3D, undo and redo with the keyboard, insert a knot by
//! clicking the ruler, change a weight, save and load, the palette and a
//! pen; refused edits and bad files keep the scene.

use casteljau::surface::Direction;
use casteljau_editor::actions::{Action, Group};
use casteljau_editor::app::MenuItem;
#[allow(unused_imports)]
use casteljau_editor::document::{BSplineObject, BezierObject, NurbsObject, SplineObject};
use casteljau_editor::files::Scripted;
use casteljau_editor::{Command, EditorApp, Scene, SceneObject};
use egui::{Key, Modifiers, Pos2, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

mod common;

fn harness() -> Harness<'static, EditorApp> {
    Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), EditorApp::new())
}

/// Drags from `p0` to `p1` in a few steps, with `modifiers` held.
fn drag(h: &mut Harness<'static, EditorApp>, p0: Pos2, p1: Pos2, modifiers: Modifiers) {
    h.event(egui::Event::ModifiersChanged(modifiers));
    common::drag(h, p0, p1);
    h.event(egui::Event::ModifiersChanged(Modifiers::NONE));
    h.run();
}

/// A click of `button` at `p` with `modifiers` held.
fn click_with(
    h: &mut Harness<'static, EditorApp>,
    p: Pos2,
    button: egui::PointerButton,
    modifiers: Modifiers,
) {
    h.event(egui::Event::ModifiersChanged(modifiers));
    h.hover_at(p);
    h.run();
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: p,
            button,
            pressed,
            modifiers,
        });
    }
    h.run();
    h.event(egui::Event::ModifiersChanged(Modifiers::NONE));
}

/// A primary click at `p`.
fn click(h: &mut Harness<'static, EditorApp>, p: Pos2) {
    click_with(h, p, egui::PointerButton::Primary, Modifiers::NONE);
}

/// The knots of the gallery's cubic B-spline (object 1).
fn spline_knots(app: &EditorApp) -> Vec<f64> {
    match &app.doc.scene.objects[1] {
        SceneObject::BSpline(BSplineObject { curve, .. }) => curve.knots().knots().to_vec(),
        _ => panic!("the gallery's second object is a B-spline"),
    }
}

/// The harness with the gallery's B-spline selected (its ruler shown).
fn spline_harness() -> Harness<'static, EditorApp> {
    let mut h = harness();
    h.run();
    h.state_mut().selection.object = Some(1);
    h.run();
    h
}

fn point(app: &EditorApp, object: usize, index: usize) -> casteljau::glam::DVec2 {
    casteljau_editor::draw::handles(&app.doc.scene.objects[object])[index]
}

#[test]
fn dragging_a_control_point_changes_the_document_and_undo_restores_it() {
    let mut h = harness();
    h.run();
    let before = h.state().doc.scene.clone();
    let p0 = h
        .state()
        .handle_screen_pos(0, 1)
        .expect("the handle is on the canvas");
    let p1 = p0 + Vec2::new(40.0, 25.0);
    drag(&mut h, p0, p1, Modifiers::NONE);
    let moved = point(h.state(), 0, 1);
    assert_ne!(h.state().doc.scene, before, "the drag moved the point");
    let now: Pos2 = h.state().handle_screen_pos(0, 1).unwrap();
    assert!(now.distance(p1) < 1.5, "{now:?} vs {p1:?}");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(
        h.state().doc.scene,
        before,
        "one undo step for the whole drag"
    );
    h.key_press_modifiers(Modifiers::COMMAND, Key::Y);
    h.run();
    assert_eq!(point(h.state(), 0, 1), moved);
}

#[test]
fn dragging_a_space_curve_point_in_the_3d_view_moves_it_in_the_view_plane() {
    let mut h = harness();
    h.run();
    let before = h.state().doc.scene.clone();
    let p0 = h.state().handle_screen_pos(3, 5).expect("in the 3D view");
    let p1 = p0 + Vec2::new(-30.0, 20.0);
    drag(&mut h, p0, p1, Modifiers::NONE);
    assert_eq!(h.state().selection.object, Some(3));
    let now = h.state().handle_screen_pos(3, 5).unwrap();
    assert!(now.distance(p1) < 1.5, "{now:?} vs {p1:?}");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(h.state().doc.scene, before);
}

#[test]
fn clicking_the_knot_ruler_inserts_a_knot_and_right_click_removes_it() {
    let mut h = spline_harness();
    let before = h.state().doc.scene.clone();
    let n0 = spline_knots(h.state()).len();
    let at = h.state().ruler_screen_pos(2.5).expect("the ruler is shown");
    click(&mut h, at);
    let k = spline_knots(h.state());
    assert_eq!(k.len(), n0 + 1);
    let added = k.iter().find(|u| (**u - 2.5).abs() < 0.02).copied();
    let added = added.expect("a knot near 2.5");
    // the curve did not move: Boehm insertion
    let SceneObject::BSpline(BSplineObject { curve: old, .. }) = &before.objects[1] else {
        unreachable!()
    };
    let SceneObject::BSpline(BSplineObject { curve: new, .. }) = &h.state().doc.scene.objects[1]
    else {
        unreachable!()
    };
    for s in 0..=40 {
        let u = 4.0 * f64::from(s) / 40.0;
        assert!((old.eval(u) - new.eval(u)).length() < 1e-12);
    }
    // right-click the new knot: removed (it is removable exactly)
    let at = h.state().ruler_screen_pos(added).unwrap();
    click_with(&mut h, at, egui::PointerButton::Secondary, Modifiers::NONE);
    assert_eq!(spline_knots(h.state()).len(), n0, "{}", h.state().status);
}

#[test]
fn alt_drag_on_a_nurbs_point_changes_its_weight() {
    let mut h = harness();
    h.run();
    let weight = |app: &EditorApp| match &app.doc.scene.objects[2] {
        SceneObject::Nurbs(NurbsObject { curve, .. }) => curve.weights()[1],
        _ => f64::NAN,
    };
    let (w0, p0) = (weight(h.state()), point(h.state(), 2, 1));
    let at = h.state().handle_screen_pos(2, 1).unwrap();
    drag(&mut h, at, at + Vec2::new(0.0, -40.0), Modifiers::ALT);
    let w1 = weight(h.state());
    assert!(w1 > w0 * 1.2, "dragging up raises the weight: {w0} -> {w1}");
    assert_eq!(point(h.state(), 2, 1), p0, "the point stays");
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(weight(h.state()), w0);
}

/// Scripted file dialogs: `answers` in turn, then cancel.
fn dialogs(h: &mut Harness<'static, EditorApp>, answers: Vec<Option<std::path::PathBuf>>) {
    h.state_mut().session.files.dialogs = Box::new(Scripted::new(answers));
}

#[test]
fn save_then_open_gives_an_equal_document_and_a_bad_file_keeps_it() {
    let dir = std::env::temp_dir().join(format!("casteljau-editor-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("scene.json");
    let mut h = harness();
    // a new scene has no file: Save asks where, and the status names it in full
    dialogs(&mut h, vec![Some(file.clone())]);
    h.run();
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run();
    let saved = h.state().doc.scene.clone();
    assert_eq!(
        h.state().status,
        format!("saved {}", file.display()),
        "{}",
        h.state().status
    );
    assert_eq!(h.state().doc.path, file.to_str().unwrap());
    // the second Save asks nothing (the dialogs would cancel now)
    h.state_mut().execute(Command::ElevateDegree { object: 0 });
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run();
    assert!(
        h.state().status.starts_with("saved"),
        "{}",
        h.state().status
    );
    assert_ne!(Scene::load(&file).unwrap(), saved);
    let saved = h.state().doc.scene.clone();
    assert_eq!(Scene::load(&file).unwrap(), saved);
    // Open asks for a file
    h.state_mut().execute(Command::ElevateDegree { object: 0 });
    assert_ne!(h.state().doc.scene, saved);
    dialogs(&mut h, vec![Some(file.clone())]);
    h.key_press_modifiers(Modifiers::COMMAND, Key::O);
    h.run();
    assert_eq!(h.state().doc.scene, saved);
    assert_eq!(Scene::load(&file).unwrap(), saved);
    assert_eq!(
        h.state().session.files.recent.paths(),
        std::slice::from_ref(&file)
    );
    // a cancelled dialog changes nothing and says so
    h.state_mut().execute(Command::ElevateDegree { object: 0 });
    let current = h.state().doc.scene.clone();
    dialogs(&mut h, vec![None]);
    h.key_press_modifiers(Modifiers::COMMAND, Key::O);
    h.run();
    assert_eq!(h.state().doc.scene, current);
    assert!(
        h.state().status.contains("no file chosen"),
        "{}",
        h.state().status
    );
    // corrupt and foreign files: a message with the full path, and the scene stays
    for text in [
        "{ not json",
        r#"{"format":"other","version":1,"scene":{"objects":[]}}"#,
    ] {
        std::fs::write(&file, text).unwrap();
        dialogs(&mut h, vec![Some(file.clone())]);
        h.key_press_modifiers(Modifiers::COMMAND, Key::O);
        h.run();
        assert_eq!(h.state().doc.scene, current);
        assert!(
            h.state()
                .status
                .starts_with(&format!("kept the current scene: {}", file.display())),
            "{}",
            h.state().status
        );
    }
    // and it leaves the recent files
    assert!(h.state().session.files.recent.paths().is_empty());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn save_as_and_open_recent_through_the_file_menu() {
    let dir = std::env::temp_dir().join(format!("casteljau-recent-menu-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (a, b) = (dir.join("a.json"), dir.join("b.json"));
    let mut h = harness();
    dialogs(&mut h, vec![Some(a.clone()), Some(b.clone())]);
    h.state_mut().run(Action::SaveAs);
    let first = h.state().doc.scene.clone();
    h.state_mut().execute(Command::ElevateDegree { object: 0 });
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::S);
    h.run();
    assert_eq!(h.state().doc.path, b.to_str().unwrap());
    assert_eq!(
        h.state().session.files.recent.paths(),
        &[b.clone(), a.clone()]
    );
    // File > Open recent > a.json (the second entry)
    h.run();
    assert!(
        h.state()
            .menu_item_rect(MenuItem::Menu(Group::File))
            .is_some()
    );
    h.get_by_label("File").click();
    h.run();
    let recent = h.get_by_label("Open recent");
    recent.hover();
    h.run();
    h.get_by_label(a.to_str().unwrap()).click();
    h.run();
    assert_eq!(h.state().doc.scene, first, "{}", h.state().status);
    assert_eq!(h.state().doc.path, a.to_str().unwrap());
    assert_eq!(h.state().session.files.recent.paths()[0], a);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn refused_edits_keep_the_scene_and_say_why() {
    let mut h = harness();
    h.run();
    let before = h.state().doc.scene.clone();
    let cases = [
        (
            Command::SetWeight {
                object: 2,
                index: 0,
                weight: -1.0,
            },
            "positive",
        ),
        (
            Command::MoveKnot {
                object: 1,
                dir: Direction::U,
                index: 4,
                to: 9.0,
            },
            "neighbours",
        ),
        (
            Command::SetDegree {
                object: 1,
                degree: 9,
            },
            "degree",
        ),
    ];
    for (cmd, why) in cases {
        h.state_mut().execute(cmd);
        h.run();
        assert_eq!(h.state().doc.scene, before);
        let s = &h.state().status;
        assert!(s.starts_with("refused") && s.contains(why), "{s}");
    }
    // a knot inserted beyond the degree's multiplicity
    for _ in 0..3 {
        h.state_mut().execute(Command::InsertKnot {
            object: 1,
            dir: Direction::U,
            knot: 2.0,
        });
    }
    let full = h.state().doc.scene.clone();
    h.state_mut().execute(Command::InsertKnot {
        object: 1,
        dir: Direction::U,
        knot: 2.0,
    });
    assert_eq!(h.state().doc.scene, full);
    assert!(
        h.state().status.starts_with("refused"),
        "{}",
        h.state().status
    );
    // deleting below the minimum number of points
    let mut h = harness();
    h.run();
    h.state_mut().selection.point = Some(0);
    for _ in 0..2 {
        h.key_press(Key::Delete);
        h.run();
    }
    let line = h.state().doc.scene.clone();
    h.key_press(Key::Delete);
    h.run();
    assert_eq!(h.state().doc.scene, line);
    assert!(
        h.state().status.starts_with("refused"),
        "{}",
        h.state().status
    );
}

#[test]
fn inserting_a_knot_from_the_inspector() {
    let mut h = spline_harness();
    let n0 = spline_knots(h.state()).len();
    h.get_by_label("Insert knot at t").click();
    h.run();
    assert_eq!(spline_knots(h.state()).len(), n0 + 1);
}

#[test]
fn the_palette_runs_a_command_by_name() {
    let mut h = harness();
    h.run();
    assert!(!h.state().overlays.comb);
    h.key_press_modifiers(Modifiers::COMMAND, Key::P);
    h.run();
    h.event(egui::Event::Text("curvature comb".into()));
    h.run();
    h.key_press(Key::Enter);
    h.run();
    assert!(h.state().overlays.comb, "{}", h.state().status);
}

#[test]
fn the_catmull_rom_pen_makes_a_spline_through_the_clicked_points() {
    let mut h = harness();
    h.run();
    h.key_press(Key::C);
    h.run();
    let n0 = h.state().doc.scene.objects.len();
    let base = h.state().handle_screen_pos(0, 0).unwrap() + Vec2::new(0.0, 120.0);
    let clicks: Vec<Pos2> = (0..4)
        .map(|k| base + Vec2::new(60.0 * k as f32, if k % 2 == 0 { 0.0 } else { -50.0 }))
        .collect();
    for p in &clicks {
        click(&mut h, *p);
    }
    h.key_press(Key::Enter);
    h.run();
    assert_eq!(
        h.state().doc.scene.objects.len(),
        n0 + 1,
        "{}",
        h.state().status
    );
    let SceneObject::BezierSpline(SplineObject { spline, .. }) =
        h.state().doc.scene.objects.last().unwrap()
    else {
        panic!("a Catmull-Rom spline is a Bézier spline");
    };
    assert_eq!(spline.len(), 3);
    // it passes through the clicks
    let ends: Vec<_> = casteljau_editor::draw::handles(h.state().doc.scene.objects.last().unwrap());
    let first = h.state().handle_screen_pos(n0, 0).unwrap();
    assert!(first.distance(clicks[0]) < 1.0);
    assert!(ends.len() == 10);
}

#[test]
fn shift_click_on_the_curve_picks_the_parameter() {
    let mut h = harness();
    h.run();
    // the curve point at local t = 0.8, on screen
    let target = {
        let app = h.state();
        let SceneObject::Bezier(BezierObject { curve, .. }) = &app.doc.scene.objects[0] else {
            unreachable!()
        };
        let p = curve.eval(0.8);
        let a = app.handle_screen_pos(0, 0).unwrap();
        let b = app.handle_screen_pos(0, 3).unwrap();
        // the canvas maps scene to screen affinely: interpolate from P0 and P3
        let (p0, p3) = (curve.points()[0], curve.points()[3]);
        let sx = (b.x - a.x) / (p3.x - p0.x) as f32;
        let sy = (b.y - a.y) / (p3.y - p0.y) as f32;
        Pos2::new(
            a.x + (p.x - p0.x) as f32 * sx,
            a.y + (p.y - p0.y) as f32 * sy,
        )
    };
    click_with(
        &mut h,
        target,
        egui::PointerButton::Primary,
        Modifiers::SHIFT,
    );
    assert!((h.state().t - 0.8).abs() < 0.01, "t = {}", h.state().t);
}

#[test]
fn the_conic_tool_makes_a_rational_quadratic_after_three_clicks() {
    let mut h = harness();
    h.run();
    h.state_mut()
        .run(casteljau_editor::actions::Action::ToolConic);
    h.run();
    let n0 = h.state().doc.scene.objects.len();
    let c = h.state().handle_screen_pos(2, 0).unwrap() + Vec2::new(200.0, 0.0);
    for d in [Vec2::ZERO, Vec2::new(50.0, -80.0), Vec2::new(100.0, 0.0)] {
        click(&mut h, c + d);
    }
    assert_eq!(h.state().doc.scene.objects.len(), n0 + 1);
    let SceneObject::Nurbs(NurbsObject { curve, name }) =
        h.state().doc.scene.objects.last().unwrap()
    else {
        panic!("a conic is a NURBS curve");
    };
    assert_eq!(curve.degree(), 2);
    assert!(name.contains("Ellipse"), "{name}");
    assert!(h.state().status.contains("Ellipse"), "{}", h.state().status);
}

#[test]
fn f1_opens_the_help_that_names_the_tools_and_shortcuts() {
    let mut h = harness();
    h.run();
    h.key_press(Key::F1);
    h.run();
    for text in [
        "Undo",
        "Insert knot at t",
        "Catmull-Rom pen",
        "Curvature comb",
    ] {
        assert!(
            h.query_by_label_contains(text).is_some(),
            "the help names {text}"
        );
    }
}

#[test]
fn a_knot_dragged_past_its_neighbour_stops_there_and_says_why() {
    let mut h = spline_harness();
    let before = spline_knots(h.state());
    assert_eq!(before[4..7], [1.0, 2.0, 3.0]);
    let from = h.state().ruler_screen_pos(1.0).unwrap();
    let past = h.state().ruler_screen_pos(3.5).unwrap();
    drag(&mut h, from, past, Modifiers::NONE);
    let after = spline_knots(h.state());
    assert!(after.windows(2).all(|w| w[0] <= w[1]), "{after:?}");
    assert!(after[4] > 1.0 && after[4] <= 2.0, "{after:?}");
    assert_eq!(after[5..], before[5..]);
    assert!(
        h.state().status.contains("neighbours"),
        "{}",
        h.state().status
    );
    // one undo step restores the knot
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert_eq!(spline_knots(h.state()), before);
}

#[test]
fn every_overlay_draws_on_every_gallery_curve() {
    let mut h = harness();
    h.run();
    {
        let app = h.state_mut();
        let o = &mut app.overlays;
        (o.hull, o.local_hull, o.bezier_points, o.comb, o.osculating) =
            (true, true, true, true, true);
        app.boehm_preview = true;
        app.viewport.tube = true;
    }
    for object in 0..4 {
        for step in [0, 1, 2] {
            h.state_mut().selection.object = Some(object);
            h.state_mut().boehm_step = step;
            h.run();
        }
        h.state_mut().overlays.blossom = true;
        h.run();
        h.state_mut().overlays.blossom = false;
    }
    // the help and the palette open over all of it
    h.key_press(Key::F1);
    h.key_press_modifiers(Modifiers::COMMAND, Key::P);
    h.run();
    // drawing explains; it never edits
    assert_eq!(
        h.state().doc.scene,
        casteljau_editor::document::gallery::gallery()
    );
    assert!(
        h.state().status.starts_with("Drag a control point"),
        "{}",
        h.state().status
    );
}

#[test]
fn export_writes_svg_and_polylines_next_to_the_scene_file() {
    let dir = std::env::temp_dir().join(format!("casteljau-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut h = harness();
    h.state_mut()
        .set_path(dir.join("drawing.json").to_str().unwrap());
    h.run();
    // the dialogs start next to the scene file, with its name
    dialogs(
        &mut h,
        vec![Some(dir.join("drawing.svg")), Some(dir.join("drawing.txt"))],
    );
    h.state_mut()
        .run(casteljau_editor::actions::Action::ExportSvg);
    h.state_mut()
        .run(casteljau_editor::actions::Action::ExportPolyline);
    let svg = std::fs::read_to_string(dir.join("drawing.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.matches("<path").count() == 3);
    let txt = std::fs::read_to_string(dir.join("drawing.txt")).unwrap();
    assert_eq!(txt.matches("# ").count(), 4);
    assert!(
        h.state().status.starts_with("exported"),
        "{}",
        h.state().status
    );
    // an export into a folder that does not exist says so
    dialogs(&mut h, vec![Some(dir.join("missing/drawing.svg"))]);
    h.state_mut()
        .run(casteljau_editor::actions::Action::ExportSvg);
    assert!(
        h.state().status.starts_with("not exported"),
        "{}",
        h.state().status
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_name_is_edited_in_the_inspector_and_the_type_follows_the_curve() {
    let mut h = harness();
    h.state_mut().selection.object = Some(0);
    h.run();
    let name = |h: &Harness<'static, EditorApp>| h.state().doc.scene.objects[0].name().to_owned();
    let before = name(&h);
    // what the object is, beside its name
    h.get_by_label("cubic Bézier curve");
    // typing does not rename letter by letter: Enter commits once
    h.get_by_label("Name").click();
    h.run();
    h.key_press_modifiers(Modifiers::COMMAND, Key::A);
    h.run();
    h.event(egui::Event::Text("arch".into()));
    h.run();
    assert_eq!(name(&h), before);
    h.key_press(Key::Enter);
    h.run();
    assert_eq!(name(&h), "arch");
    // one undo step for the whole name
    h.state_mut().undo();
    h.run();
    assert_eq!(name(&h), before);
    // Esc keeps the old name
    h.get_by_label("Name").click();
    h.run();
    h.event(egui::Event::Text("zzz".into()));
    h.run();
    h.key_press(Key::Escape);
    h.run();
    assert_eq!(name(&h), before);
    // the type follows an edit of the degree; the name stays
    h.state_mut().execute(Command::ElevateDegree { object: 0 });
    h.run();
    h.get_by_label("degree-4 Bézier curve");
    assert_eq!(name(&h), before);
}

#[test]
fn single_key_shortcuts_do_not_fire_while_a_text_field_has_focus() {
    let mut h = harness();
    h.state_mut().selection.object = Some(0);
    h.run();
    let degree = |h: &Harness<'static, EditorApp>| h.state().doc.scene.objects[0].degree();
    let d0 = degree(&h);
    // E elevates the degree on the canvas...
    h.key_press(Key::E);
    h.run();
    assert_eq!(degree(&h), d0 + 1);
    h.state_mut().undo();
    h.run();
    // ...but typed into the name field, E (and R, Delete) are text
    h.get_by_label("Name").click();
    h.run();
    for key in [Key::E, Key::R, Key::Delete] {
        h.key_press(key);
        h.run();
    }
    h.event(egui::Event::Text("er".into()));
    h.run();
    assert_eq!(degree(&h), d0);
    assert_eq!(h.state().doc.scene.objects.len(), 4);
    h.key_press(Key::Enter);
    h.run();
    assert!(h.state().doc.scene.objects[0].name().ends_with("er"));
    assert_eq!(degree(&h), d0);
}

#[test]
fn the_conic_type_follows_its_weight() {
    let mut h = harness();
    h.run();
    h.state_mut()
        .run(casteljau_editor::actions::Action::ToolConic);
    h.run();
    let c = h.state().handle_screen_pos(2, 0).unwrap() + Vec2::new(200.0, 0.0);
    for d in [Vec2::ZERO, Vec2::new(50.0, -80.0), Vec2::new(100.0, 0.0)] {
        click(&mut h, c + d);
    }
    let i = h.state().doc.scene.objects.len() - 1;
    let kind = |h: &Harness<'static, EditorApp>| h.state().doc.scene.objects[i].kind_label();
    assert_eq!(kind(&h), "NURBS: ellipse arc");
    h.state_mut().execute(Command::SetWeight {
        object: i,
        index: 1,
        weight: 3.0,
    });
    h.run();
    assert_eq!(kind(&h), "NURBS: hyperbola arc");
    assert!(h.state().doc.scene.objects[i].name().contains("Ellipse"));
}

/// Types `text` into the first field labelled `label` (a click turns a
/// number field into text) and presses `end`.
fn type_into(h: &mut Harness<'static, EditorApp>, label: &str, text: &str, end: Key) {
    let field = field_pos(h, label);
    click(h, field);
    h.key_press_modifiers(Modifiers::COMMAND, Key::A);
    h.run();
    h.event(egui::Event::Text(text.into()));
    h.run();
    h.key_press(end);
    h.run();
}

/// The centre of the first field labelled `label` (the last one for a
/// weight, whose slider comes first).
fn field_pos(h: &Harness<'static, EditorApp>, label: &str) -> egui::Pos2 {
    let mut all = h.get_all_by_label(label);
    let node = if label.starts_with('w') {
        all.last()
    } else {
        all.next()
    };
    node.unwrap().rect().center()
}

#[test]
fn typed_coordinates_apply_once_and_out_of_range_ones_are_refused() {
    let mut h = harness();
    h.state_mut().selection.object = Some(0);
    h.run();
    let p0 = point(h.state(), 0, 0);
    let panel = h.get_by_label("Inspector").rect().width();
    // 25 typed is one edit: Ctrl+Z gives the old value back, not 2
    type_into(&mut h, "P0", "25", Key::Enter);
    assert_eq!(point(h.state(), 0, 0).x, 25.0, "{}", h.state().status);
    h.state_mut().undo();
    h.run();
    assert_eq!(point(h.state(), 0, 0), p0);
    // 1e308, nan and words are refused with a message; the scene is kept
    for (text, why) in [
        ("1e308", "within"),
        ("nan", "finite"),
        ("hello", "not a number"),
    ] {
        type_into(&mut h, "P0", text, Key::Enter);
        assert_eq!(point(h.state(), 0, 0), p0, "{text}");
        assert!(
            h.state().status.contains(why),
            "{text}: {}",
            h.state().status
        );
    }
    // Esc keeps the value
    type_into(&mut h, "P0", "3", Key::Escape);
    assert_eq!(point(h.state(), 0, 0), p0);
    // and the panel kept its size
    h.run();
    assert_eq!(h.get_by_label("Inspector").rect().width(), panel);
}

#[test]
fn weights_refuse_nan_zero_negative_and_words_with_one_message() {
    let mut h = harness();
    h.state_mut().selection.object = Some(2); // the NURBS circle
    h.run();
    let w = |h: &Harness<'static, EditorApp>| match &h.state().doc.scene.objects[2] {
        SceneObject::Nurbs(NurbsObject { curve, .. }) => curve.weights()[1],
        _ => unreachable!(),
    };
    let w0 = w(&h);
    for (text, why) in [
        ("nan", "finite"),
        ("0", "positive"),
        ("-1", "positive"),
        ("hello", "not a number"),
    ] {
        type_into(&mut h, "w1", text, Key::Enter);
        assert_eq!(w(&h), w0, "{text}");
        assert!(
            h.state().status.contains(why),
            "{text}: {}",
            h.state().status
        );
    }
    type_into(&mut h, "w1", "2.5", Key::Enter);
    assert_eq!(w(&h), 2.5, "{}", h.state().status);
}

#[test]
fn a_kinked_bezier_spline_has_an_arc_length() {
    use casteljau::BezierSpline;
    use casteljau::glam::DVec2 as P;
    let mut h = harness();
    let joined = [
        P::new(-6.0, -4.0),
        P::new(-5.0, -2.0),
        P::new(-4.0, -2.0),
        P::new(-3.0, -4.0),
        P::new(-2.0, -6.0),
        P::new(-1.0, -6.0),
        P::new(0.0, -4.0),
    ];
    let spline = BezierSpline::from_joined_points(&joined, 3, &[0.0, 1.0, 2.0]).unwrap();
    h.state_mut()
        .execute(Command::AddObject(SceneObject::BezierSpline(
            SplineObject {
                name: "kinked".into(),
                spline,
            },
        )));
    let i = h.state().doc.scene.objects.len() - 1;
    // the control point after the join moved: a C0 corner
    h.state_mut().execute(Command::MovePoint {
        object: i,
        index: 4,
        to: P::new(-2.0, -1.0),
    });
    h.state_mut().selection.object = Some(i);
    h.run();
    h.get_by_label_contains("arc length");
    assert!(h.query_by_label_contains("not defined").is_none());
    assert!(h.query_by_label_contains("after the drag").is_none());
}

#[test]
fn menu_entries_that_do_not_apply_are_greyed_out_with_the_reason() {
    use casteljau_editor::actions::Action;
    use egui_kittest::kittest::NodeT as _;
    let mut h = harness();
    h.state_mut().selection.object = None;
    h.run();
    let why = |h: &Harness<'static, EditorApp>, a| h.state().availability(a).unwrap_err();
    assert!(why(&h, Action::ElevateDegree).contains("select an object"));
    assert!(why(&h, Action::Undo).contains("nothing to undo"));
    h.state_mut().selection.object = Some(0); // the cubic Bézier
    h.run();
    assert!(h.state().availability(Action::ElevateDegree).is_ok());
    // joins belong to Bézier splines: the command's own refusal is the reason
    assert!(!why(&h, Action::MakeC1).is_empty());
    // in the menu itself
    h.get_by_label("Curve").click();
    h.run();
    let c1 = h.get_by_label(Action::MakeC1.label());
    assert!(c1.accesskit_node().is_disabled());
    // the menu entry (with its shortcut) and the inspector's button
    let elevate: Vec<_> = h
        .get_all_by_label_contains(Action::ElevateDegree.label())
        .collect();
    assert!(elevate.len() >= 2);
    assert!(elevate.iter().all(|n| !n.accesskit_node().is_disabled()));
}

#[test]
fn a_finished_pen_returns_to_the_select_tool_and_says_so() {
    use casteljau_editor::actions::Action;
    let mut h = harness();
    h.run();
    h.state_mut().run(Action::ToolConic);
    h.run();
    assert_eq!(h.state().action_state(Action::ToolConic), Some(true));
    let c = h.state().handle_screen_pos(2, 0).unwrap() + Vec2::new(200.0, 0.0);
    for d in [Vec2::ZERO, Vec2::new(50.0, -80.0), Vec2::new(100.0, 0.0)] {
        click(&mut h, c + d);
    }
    assert_eq!(h.state().action_state(Action::ToolSelect), Some(true));
    assert!(
        h.state().status.contains("Select tool"),
        "{}",
        h.state().status
    );
    h.get_by_label("tool: Select");
}

#[test]
fn the_join_inspector_speaks_in_words_and_rounded_numbers() {
    use casteljau::BezierSpline;
    use casteljau::glam::DVec2 as P;
    let mut h = harness();
    // a G1 join: the tangents line up with a speed ratio of 2
    let joined = [
        P::new(-6.0, -4.0),
        P::new(-5.0, -2.0),
        P::new(-4.0, -2.0),
        P::new(-3.0, -2.0),
        P::new(-1.0, -2.0),
        P::new(0.0, -4.0),
        P::new(1.0, -4.0),
    ];
    let spline = BezierSpline::from_joined_points(&joined, 3, &[0.0, 1.0, 2.0]).unwrap();
    h.state_mut()
        .execute(Command::AddObject(SceneObject::BezierSpline(
            SplineObject {
                name: "joined".into(),
                spline,
            },
        )));
    let i = h.state().doc.scene.objects.len() - 1;
    h.state_mut().selection.object = Some(i);
    h.run();
    h.get_by_label("geometric: G1, β1 = 2.000");
    assert!(h.query_by_label_contains("Continuity").is_none());
    assert!(h.query_by_label_contains("Some(").is_none());
    h.state_mut().run(casteljau_editor::actions::Action::MakeC1);
    h.run();
    assert_eq!(h.state().status, "join 0 made C1");
}

#[test]
fn a_refused_knot_removal_says_which_tolerance_removes_it_and_offers_it() {
    let mut h = spline_harness();
    let n0 = spline_knots(h.state()).len();
    let i = h.state().selection.object.unwrap();
    h.state_mut().knot_tolerance = 1e-9;
    h.state_mut().execute(Command::RemoveKnot {
        object: i,
        dir: Direction::U,
        knot: 2.0,
        tol: 1e-9,
    });
    h.run();
    let status = h.state().status.clone();
    assert!(
        status.contains("a tolerance of") && status.contains("removes it"),
        "{status}"
    );
    assert_eq!(spline_knots(h.state()).len(), n0);
    let offer = h.get_by_label_contains("Remove knot 2.0000 with tolerance");
    offer.click();
    h.run();
    assert_eq!(
        spline_knots(h.state()).len(),
        n0 - 1,
        "{}",
        h.state().status
    );
    assert!(h.state().knot_tolerance > 1e-9);
}

#[test]
fn degree_reduction_reports_its_change_and_can_keep_the_ends() {
    use casteljau_editor::actions::Action;
    let mut h = harness();
    h.state_mut().selection.object = Some(0);
    h.run();
    h.state_mut().run(Action::ElevateDegree);
    h.state_mut().execute(Command::MovePoint {
        object: 0,
        index: 2,
        to: casteljau::glam::DVec2::new(-3.0, 5.0),
    });
    let ends = |h: &Harness<'static, EditorApp>| {
        let p = casteljau_editor::draw::handles(&h.state().doc.scene.objects[0]);
        (p[0], *p.last().unwrap(), p.len())
    };
    let (a, b, n) = ends(&h);
    h.state_mut().run(Action::ReduceDegree);
    h.run();
    let status = h.state().status.clone();
    assert!(
        status.contains("moves by up to") && status.contains("end points too"),
        "{status}"
    );
    assert!(status.contains("keeping the ends"), "{status}");
    let (a1, b1, n1) = ends(&h);
    assert_eq!(n1, n - 1);
    assert!(
        a1 != a || b1 != b,
        "least squares moves the ends of this curve"
    );
    h.state_mut().undo();
    h.state_mut().run(Action::ReduceDegreeKeepEnds);
    h.run();
    assert!(
        h.state().status.contains("end points kept"),
        "{}",
        h.state().status
    );
    assert_eq!(ends(&h), (a, b, n - 1));
    // both are in the inspector
    h.get_by_label("Reduce degree");
    h.get_by_label("Reduce degree, keeping the ends");
}

#[test]
fn the_canvas_keeps_its_size_whatever_is_selected() {
    let mut h = harness();
    let at = |h: &mut Harness<'static, EditorApp>, sel| {
        h.state_mut().selection.object = sel;
        h.run();
        h.run();
        h.state().handle_screen_pos(0, 0).unwrap()
    };
    let bspline = at(&mut h, Some(1));
    assert_eq!(at(&mut h, Some(0)), bspline);
    assert_eq!(at(&mut h, Some(2)), bspline);
    assert_eq!(at(&mut h, None), bspline);
    // with nothing selected the strip says what it would show
    h.get_by_label_contains("select a curve for its knot ruler");
}

#[test]
fn panels_fit_the_window_from_1024_by_700_up() {
    for (w, hgt) in [
        (1024.0, 700.0),
        (1200.0, 800.0),
        (1280.0, 800.0),
        (1600.0, 1000.0),
    ] {
        let mut h = Harness::builder()
            .with_size(Vec2::new(w, hgt))
            .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), EditorApp::new());
        h.state_mut().selection.object = Some(3); // the space curve: the 3D view is busiest
        h.run();
        h.run();
        let view3d = h.state().viewport.screen_rect();
        assert!(
            view3d.right() <= w + 0.5,
            "{w}x{hgt}: 3D view ends at {}",
            view3d.right()
        );
        assert!(view3d.width() >= 200.0, "{w}x{hgt}");
        // every control point of the 3D view's curve is on the screen
        for k in 0..12 {
            if let Some(p) = h.state().handle_screen_pos(3, k) {
                assert!(
                    view3d.expand(1.0).contains(p),
                    "{w}x{hgt}: point {k} at {p:?}"
                );
            }
        }
    }
}

#[test]
fn the_curvature_comb_has_a_length_control_and_play_keeps_its_width() {
    use casteljau_editor::actions::Action;
    let mut h = harness();
    h.state_mut().selection.object = Some(0);
    h.run();
    assert!(h.query_by_label_contains("comb length").is_none());
    h.state_mut().run(Action::ToggleComb);
    h.run();
    assert!(h.get_all_by_label_contains("comb length").next().is_some());
    let before = h.state().overlays.comb_scale;
    h.state_mut().overlays.comb_scale = before * 4.0;
    h.run();
    // the toolbar does not shift when Play turns into Pause
    let play = h.get_by_label("Play").rect();
    let commands = h.get_by_label("Commands… (Ctrl+P)").rect();
    h.state_mut().run(Action::Animate);
    // the animation keeps repainting: a few frames, not until it settles
    h.run_steps(3);
    assert_eq!(h.get_by_label("Pause").rect(), play);
    assert_eq!(h.get_by_label("Commands… (Ctrl+P)").rect(), commands);
    h.state_mut().run(Action::Animate);
    h.run();
}
