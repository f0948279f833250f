//! The editor's scene file: a file is a scene or a format error, and a
//! scene it reads writes and reads back unchanged.

use casteljau_editor::document::scene::Scene;

/// Runs one input (the file's text).
pub fn run(data: &[u8]) {
    let Ok(text) = core::str::from_utf8(data) else {
        return;
    };
    let Ok(scene) = Scene::from_json(text) else {
        return;
    };
    let json = scene.to_json();
    let back = Scene::from_json(&json)
        .unwrap_or_else(|e| panic!("a written scene does not read back: {e}"));
    assert_eq!(back, scene, "the scene changed in a round trip");
}
