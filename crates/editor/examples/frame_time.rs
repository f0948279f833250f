//! Logs the CPU time of the editor's frames while a control point is
//! dragged: a point of a 1,000-control-point B-spline on the canvas, and a
//! point of a 32 × 32 bicubic NURBS surface in the 3D view, its look
//! (tessellation, normals, isoparametric lines) rebuilt every frame. No
//! rendering: the time of the editor's own work and egui's layout.
//!
//! `cargo run --release -p casteljau-editor --example frame_time [-- N [M]]`
//! (N points of the B-spline, M × M points of the surface).

use casteljau_editor::EditorApp;
use casteljau_editor::document::gallery::{benchmark, surface_benchmark};
use casteljau_editor::document::scene::Scene;
use egui::Vec2;
use egui_kittest::Harness;

/// The frame times in ms of 200 drag frames of control point `index` of
/// object 0 of `scene`, and whether the drag changed the document.
fn drag_times(scene: Scene, index: usize) -> (Vec<f64>, bool) {
    let mut app = EditorApp::new();
    app.replace_scene(scene.clone(), "benchmark");
    app.selection.object = Some(0);
    let mut h = Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), app);
    h.run();
    // a surface is framed in the 3D view once the view has its size
    let s = h.state().doc.scene.clone();
    h.state_mut().viewport.frame_scene(&s);
    h.run();
    let p0 = h
        .state()
        .handle_screen_pos(0, index)
        .expect("the dragged point is in view");
    h.hover_at(p0);
    h.step();
    h.drag_at(p0);
    h.step();
    let mut times = Vec::new();
    for k in 1..=200 {
        let p = p0 + Vec2::new((k % 40) as f32, (k % 25) as f32);
        h.hover_at(p);
        let t = std::time::Instant::now();
        h.step();
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    h.drop_at(p0);
    h.step();
    times.sort_by(f64::total_cmp);
    let moved = h.state().doc.scene != scene;
    (times, moved)
}

fn report(what: &str, (times, moved): (Vec<f64>, bool)) {
    println!(
        "frame CPU time while dragging a point of {what}: median {:.2} ms, 95th percentile {:.2} ms, max {:.2} ms ({} frames, document changed: {moved})",
        times[times.len() / 2],
        times[times.len() * 95 / 100],
        times[times.len() - 1],
        times.len()
    );
}

fn main() {
    let arg = |k: usize, default: usize| {
        std::env::args()
            .nth(k)
            .and_then(|a| a.parse().ok())
            .unwrap_or(default)
    };
    let (n, m) = (arg(1, 1000), arg(2, 32));
    report(
        &format!("a {n}-point B-spline"),
        drag_times(benchmark(n), n / 2),
    );
    let middle = (m / 2) * m + m / 2;
    report(
        &format!("a {m} × {m} bicubic NURBS surface"),
        drag_times(surface_benchmark(m), middle),
    );
}
