//! Logs the CPU time of the editor's frames while a point of a
//! 1,000-control-point B-spline is dragged (no rendering: the time of the
//! editor's own work and egui's layout for each frame).
//!
//! `cargo run --release -p casteljau-editor --example frame_time [-- N]`

use casteljau_editor::EditorApp;
use casteljau_editor::document::gallery::benchmark;
use egui::Vec2;
use egui_kittest::Harness;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1000);
    let mut app = EditorApp::new();
    app.replace_scene(benchmark(n), "benchmark");
    let mut h = Harness::builder()
        .with_size(Vec2::new(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), app);
    h.run();
    let p0 = h
        .state()
        .handle_screen_pos(0, n / 2)
        .expect("the middle point is on the canvas");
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
    let moved = h.state().doc.scene != benchmark(n);
    println!(
        "frame CPU time while dragging a point of a {n}-point B-spline: median {:.2} ms, 95th percentile {:.2} ms, max {:.2} ms ({} frames, document changed: {moved})",
        times[times.len() / 2],
        times[times.len() * 95 / 100],
        times[times.len() - 1],
        times.len()
    );
}
