//! Triangle meshes in the real application, driven through egui_kittest:
//! a mesh added from the Surface menu with its topology in the inspector,
//! a vertex picked in 3D with its valence and k-rings, the
//! parametrization's weights and border switched and the checkerboard
//! shown, a vertex picked in the parametrization, an OBJ and a GLB
//! imported through the file dialog and a broken file refused, a
//! non-manifold mesh repaired from the inspector.

use casteljau::mesh::{io, shapes};
use casteljau_editor::document::MeshObject;
use casteljau_editor::document::ObjectKind as _;
use casteljau_editor::files::Scripted;
use casteljau_editor::{EditorApp, SceneObject};
use egui::accesskit::Role;
use egui::{Key, Modifiers, Vec2};
use egui_kittest::Harness;

mod common;
use common::{click, harness};
use egui_kittest::kittest::Queryable as _;

fn mesh(app: &EditorApp, object: usize) -> MeshObject {
    match &app.doc.scene.objects[object] {
        SceneObject::Mesh(o) => (**o).clone(),
        other => panic!("object {object} is not a mesh: {other:?}"),
    }
}

fn add_disc(h: &mut Harness<'static, EditorApp>) -> usize {
    h.run();
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add a triangle mesh (a bumpy disc)").click();
    h.run();
    h.run();
    h.state()
        .selection
        .object
        .expect("the new mesh is selected")
}

#[test]
fn a_mesh_shows_its_topology_rings_and_parametrization() {
    let mut h = harness(EditorApp::new());
    let object = add_disc(&mut h);
    assert!(h.query_by_label_contains("V − E + F = 1").is_some());
    assert!(
        h.query_by_label_contains("genus 0, 1 border loop")
            .is_some()
    );
    // pick the centre vertex in 3D: valence 24, an inner vertex
    let mut only = h.state().doc.scene.clone();
    only.objects = vec![h.state().doc.scene.objects[object].clone()].into();
    h.state_mut().viewport.frame_scene(&only);
    h.run();
    let centre = h.state().handle_screen_pos(object, 0).expect("in view");
    click(&mut h, centre);
    assert_eq!(h.state().selection.point, Some(0), "{}", h.state().status);
    assert!(
        h.query_by_label_contains("vertex 0: valence 24, inner vertex")
            .is_some()
    );
    // the 1-ring's faces are marked in 3D, then the 2-ring's
    assert_eq!(h.state().frame3d().marks.len(), 3 * 24);
    h.state_mut().k_ring = 2;
    h.run();
    assert_eq!(h.state().frame3d().mark_dots.len(), 1 + 24 + 24);
    assert!(h.query_by_label_contains("ring sizes 24, 24").is_some());
    // the weights and the border map switch the parametrization; the
    // checkerboard colours the mesh
    h.get_by_label("weights").click();
    h.run();
    h.get_by_label("harmonic (cotangent)").click();
    h.run();
    assert_eq!(
        mesh(h.state(), object).weights,
        casteljau::mesh::param::Weights::Harmonic
    );
    h.get_by_label("border").click();
    h.run();
    h.get_by_label("square (4 corners)").click();
    h.run();
    h.get_by_role_and_label(Role::CheckBox, "Checkerboard in 3D")
        .click();
    h.run();
    let m = mesh(h.state(), object);
    assert!(m.checker);
    assert_eq!(
        m.shape3().triangle_colors.len(),
        16 * m.mesh().triangles().len()
    );
    let p = m.derived().param.as_ref().unwrap();
    assert!(p.flipped.is_empty());
    assert!(h.query_by_label_contains("0 flipped triangles").is_some());
    // a click in the parametrization picks the vertex nearest it
    let rect = h
        .state()
        .domain_screen_rect()
        .shrink2(Vec2::new(12.0, 48.0));
    let view = casteljau_editor::view::View::fit(
        &[casteljau::glam::DVec2::ZERO, casteljau::glam::DVec2::ONE],
        rect,
    );
    let target = 100;
    click(&mut h, view.to_screen(rect, p.uv[target]));
    assert_eq!(h.state().selection.point, Some(target));
    // the settings are one undo step each
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run();
    assert!(!mesh(h.state(), object).checker);
}

#[test]
fn meshes_are_imported_from_files_and_a_broken_one_refused() {
    let dir = std::env::temp_dir().join(format!("casteljau-meshes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let obj = dir.join("torus.obj");
    std::fs::write(
        &obj,
        io::write_obj(&shapes::torus(12, 6, 2.0, 0.5).unwrap()),
    )
    .unwrap();
    let glb = dir.join("sphere.glb");
    std::fs::write(&glb, io::write_glb(&shapes::icosphere(1)).unwrap()).unwrap();
    let bad = dir.join("broken.glb");
    std::fs::write(&bad, b"glTF not really").unwrap();
    let mut app = EditorApp::new();
    app.files.dialogs = Box::new(Scripted::new([
        Some(obj.clone()),
        Some(glb.clone()),
        Some(bad.clone()),
        None,
    ]));
    let mut h = harness(app);
    h.run();
    let n = h.state().doc.scene.objects.len();
    // from the File menu, then (a mesh selected) from its inspector
    h.get_by_label("File").click();
    h.run();
    h.get_by_label("Import a mesh (OBJ, glTF, GLB)…").click();
    h.run();
    h.run();
    h.get_by_label("Import a mesh (OBJ, glTF, GLB)…").click();
    h.run();
    assert_eq!(
        h.state().doc.scene.objects.len(),
        n + 2,
        "{}",
        h.state().status
    );
    let torus = mesh(h.state(), n);
    assert_eq!(torus.name, "torus");
    assert_eq!(torus.topology().unwrap().genus, 1);
    let sphere = mesh(h.state(), n + 1);
    assert_eq!(sphere.topology().unwrap().euler, 2);
    assert!(
        h.query_by_label_contains("genus 0, 0 border loops")
            .is_some()
    );
    // a sphere has no disc parametrization, and says so
    assert!(sphere.derived().param.is_err());
    h.state_mut()
        .run(casteljau_editor::actions::Action::ImportMesh);
    h.run();
    assert!(
        h.state()
            .status
            .starts_with("nothing imported from broken.glb: mesh file:"),
        "{}",
        h.state().status
    );
    h.state_mut()
        .run(casteljau_editor::actions::Action::ImportMesh);
    h.run();
    assert_eq!(h.state().status, "nothing imported: no file chosen");
    assert_eq!(h.state().doc.scene.objects.len(), n + 2);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_bow_tie_is_shown_with_its_fault_and_repaired() {
    let mut app = EditorApp::new();
    app.execute(casteljau_editor::Command::AddObject(
        MeshObject::new("bow-tie", shapes::bowtie()).unwrap().into(),
    ));
    let object = app.doc.scene.objects.len() - 1;
    app.selection.object = Some(object);
    let mut h = harness(app);
    h.run();
    assert!(h.query_by_label_contains("not a manifold").is_some());
    h.get_by_label("Split bow-tie vertices").click();
    h.run();
    let m = mesh(h.state(), object);
    assert_eq!(m.mesh().positions().len(), 6);
    assert_eq!(m.topology().unwrap().components, 2);
}
