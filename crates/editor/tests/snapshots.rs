//! Snapshot pictures of the editor, rendered headless by wgpu (lavapipe on
//! machines without a GPU) with the 3D view's own pipeline installed: the
//! gallery, the B-spline view with its knot ruler and basis plot, and the
//! 3D view of the space curve with its Frenet frame and tube, a degree
//! reduction with the old curve dashed, the hint of an empty scene. The PNGs are
//! committed under `tests/snapshots/`; `UPDATE_SNAPSHOTS=1` rewrites them.

use casteljau_editor::EditorApp;
use eframe::egui_wgpu::RendererOptions;
use egui::Vec2;
use egui_kittest::Harness;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};

fn harness(setup: impl FnOnce(&mut EditorApp)) -> Harness<'static, EditorApp> {
    let render_state = create_render_state(default_wgpu_setup(), RendererOptions::PREDICTABLE);
    let mut app = EditorApp::new();
    // a clock reading would differ from run to run
    app.show_frame_time = false;
    app.init_gpu(&render_state);
    setup(&mut app);
    let mut h = Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .renderer(WgpuTestRenderer::from_render_state(render_state))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), app);
    h.run();
    h
}

#[test]
fn gallery() {
    let mut h = harness(|_| {});
    h.snapshot("gallery");
}

#[test]
fn bspline_with_ruler_and_basis_plot() {
    let mut h = harness(|app| {
        app.selection.object = Some(1);
        app.t = 0.55;
        app.overlays.local_hull = true;
    });
    h.snapshot("bspline_basis");
}

#[test]
fn space_curve_in_3d() {
    let mut h = harness(|app| {
        app.selection.object = Some(3);
        app.t = 0.3;
        app.viewport.tube = true;
    });
    h.snapshot("space_curve_3d");
}

#[test]
fn degree_reduction_with_the_old_curve_dashed() {
    let mut h = harness(|app| {
        app.selection.object = Some(0);
        app.run(casteljau_editor::actions::Action::ElevateDegree);
        app.execute(casteljau_editor::Command::MovePoint {
            object: 0,
            index: 2,
            to: casteljau::glam::DVec2::new(-3.0, 5.0),
        });
        app.run(casteljau_editor::actions::Action::ReduceDegree);
    });
    h.snapshot("degree_reduction");
}

#[test]
fn an_empty_scene_says_how_to_begin() {
    let mut h = harness(|app| app.run(casteljau_editor::actions::Action::NewEmpty));
    h.snapshot("empty_scene");
}
