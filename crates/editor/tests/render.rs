//! The ray-traced render window in the real application, driven through
//! egui_kittest: opened from the View menu, the gallery's surfaces traced
//! tile by tile from the 3D camera, stopped and resumed, restarted when
//! the camera moves, and a clicked pixel's ray shown clipped step by step.

use casteljau_editor::EditorApp;
use egui::Vec2;
use egui_kittest::kittest::Queryable as _;

mod common;
use common::{click, harness};

#[test]
fn the_render_window_traces_the_scene_and_shows_a_rays_clipping() {
    let mut h = harness(EditorApp::new());
    h.run();
    // a surface in the middle of the view
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add a NURBS sphere").click();
    h.run();
    let object = h.state().selection.object.unwrap();
    let mut only = h.state().doc.scene.clone();
    only.objects = vec![h.state().doc.scene.objects[object].clone()].into();
    h.state_mut().viewport.frame_scene(&only);
    h.run();
    h.get_by_label("View").click();
    h.run();
    h.get_by_label("Ray-traced render…").click();
    h.step();
    assert!(h.state().render.open);
    h.state_mut().render.width = 160;
    // a few tiles a frame: the window repaints until the image is done
    for _ in 0..80 {
        h.step();
    }
    h.run();
    let (done, all) = h.state().render.progress;
    assert_eq!(done, all, "every tile rendered");
    let img = h.state().render.image.clone().unwrap();
    assert!(img.complete);
    let covered = img.surface.iter().filter(|s| s.is_some()).count();
    assert!(covered > img.width * img.height / 10, "{covered}");
    assert!(
        h.query_by_label_contains(&format!("{all} of {all} tiles"))
            .is_some()
    );
    // a pixel on the sphere: its ray's clipping, step by step
    let (rect, scale) = h.state().render.image_rect.unwrap();
    let (w, hh) = (img.width, img.height);
    let at = (0..w * hh)
        .filter(|i| img.surface[*i].is_some())
        .min_by_key(|i| {
            let (x, y) = (
                (i % w) as i64 - w as i64 / 2,
                (i / w) as i64 - hh as i64 / 2,
            );
            x * x + y * y
        })
        .unwrap();
    let p = rect.min + Vec2::new((at % w) as f32 + 0.5, (at / w) as f32 + 0.5) * scale;
    click(&mut h, p);
    h.run();
    let probe = h.state().render.probe.as_ref().expect("a probe");
    assert_eq!(probe.hits.len().min(1), 1);
    assert!(!probe.record.steps.is_empty());
    assert!(h.query_by_label_contains("clipping steps").is_some());
    assert!(h.query_by_label_contains("clip in u").is_some());
    // stop, then a camera move restarts the render
    h.get_by_label("Stop").click();
    h.run();
    assert!(h.state().render.stopped);
    h.get_by_label("Resume").click();
    h.step();
    h.state_mut().viewport.camera.orbit(Vec2::new(30.0, 0.0));
    h.step();
    let (done, all) = h.state().render.progress;
    assert!(done < all, "restarted: {done} of {all}");
    assert!(h.state().render.probe.is_none());
}
