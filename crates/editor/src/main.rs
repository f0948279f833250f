//! The native entry point of the casteljau editor.

fn main() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1200.0, 800.0])
            .with_title("casteljau"),
        ..Default::default()
    };
    eframe::run_native(
        "casteljau",
        options,
        Box::new(|_cc| Ok(Box::new(casteljau_editor::EditorApp::desktop()))),
    )
}
