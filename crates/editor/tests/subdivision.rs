//! Subdivision surfaces in the real application, driven through
//! egui_kittest: a creased Loop surface added from the Surface menu, its
//! levels, scheme and limit projection changed in the inspector (one undo
//! step each), a vertex picked for its stencil, spectrum and C¹ test, an
//! edge clicked for its stencil and, in crease mode, tagged and untagged,
//! and a corner tagged from the inspector.

use casteljau::mesh::HalfEdgeMesh;
use casteljau_editor::document::MeshObject;
use casteljau_editor::document::ObjectKind as _;
use casteljau_editor::document::kinds::subdivision::SchemeChoice;
use casteljau_editor::{EditorApp, SceneObject};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

mod common;
use common::{click, harness};

fn mesh(app: &EditorApp, object: usize) -> MeshObject {
    match &app.doc.scene.objects[object] {
        SceneObject::Mesh(o) => (**o).clone(),
        other => panic!("object {object} is not a mesh: {other:?}"),
    }
}

/// Adds the creased icosahedron and frames the 3D view on it alone.
fn add_surface(h: &mut Harness<'static, EditorApp>) -> usize {
    h.run();
    h.get_by_label("Surface").click();
    h.run();
    h.get_by_label("Add a subdivision surface (Loop, a creased icosahedron)")
        .click();
    h.run();
    h.run();
    let object = h
        .state()
        .selection
        .object
        .expect("the new surface is selected");
    let mut only = h.state().doc.scene.clone();
    only.objects = vec![h.state().doc.scene.objects[object].clone()].into();
    h.state_mut().viewport.frame_scene(&only);
    h.run();
    object
}

#[test]
fn the_surface_follows_its_levels_scheme_and_limit() {
    let mut h = harness(EditorApp::new());
    let object = add_surface(&mut h);
    let o = mesh(h.state(), object);
    assert_eq!(o.subdivision.levels, 3);
    assert_eq!(o.subdivision.creases.len(), 10);
    assert_eq!(o.shape3().triangles.len(), 20 * 64);
    assert!(h.query_by_label_contains("1280 faces drawn").is_some());
    assert!(
        h.query_by_label_contains("10 crease edges, 0 corners")
            .is_some()
    );
    // one level fewer
    h.get_by_role_and_label(Role::Slider, "levels")
        .set_value_accesskit(2.0);
    h.run();
    h.run();
    assert_eq!(mesh(h.state(), object).shape3().triangles.len(), 20 * 16);
    // onto the limit: the drawn vertices move
    let before = mesh(h.state(), object).shape3().triangles[0];
    h.get_by_label("Project onto the limit surface").click();
    h.run();
    let o = mesh(h.state(), object);
    assert!(o.subdivision.limit);
    assert_ne!(o.shape3().triangles[0][0].0, before[0].0);
    // the butterfly interpolates: the control vertices are on the surface
    h.get_by_label("scheme").click();
    h.run();
    h.get_by_label("modified butterfly (interpolating)").click();
    h.run();
    let o = mesh(h.state(), object);
    assert_eq!(o.subdivision.scheme, SchemeChoice::Butterfly);
    let Some(Ok(r)) = &o.derived().refined else {
        panic!("no surface");
    };
    assert_eq!(&r.mesh.positions()[..12], o.points3());
    assert!(o.kind_label().contains("butterfly"));
    // each change was one undo step
    for _ in 0..3 {
        h.state_mut().undo();
    }
    let o = mesh(h.state(), object);
    assert_eq!((o.subdivision.levels, o.subdivision.limit), (3, false));
    assert_eq!(o.subdivision.scheme, SchemeChoice::LoopWarren);
}

#[test]
fn a_vertex_shows_its_stencil_and_spectrum_and_becomes_a_corner() {
    let mut h = harness(EditorApp::new());
    let object = add_surface(&mut h);
    // the pole facing the camera (off the waist: smooth, valence 5)
    let o = mesh(h.state(), object);
    let eye = h.state().viewport.camera.eye();
    let near = |v: &usize| (o.points3()[*v] - eye).length();
    let v = (0..12)
        .filter(|v| {
            !o.subdivision
                .creases
                .iter()
                .any(|c| c.contains(&(*v as u32)))
        })
        .min_by(|a, b| near(a).total_cmp(&near(b)))
        .expect("a pole");
    let at = h.state().handle_screen_pos(object, v).expect("in view");
    click(&mut h, at);
    assert_eq!(h.state().selection.point, Some(v), "{}", h.state().status);
    assert!(
        h.query_by_label_contains(&format!("even stencil of vertex {v} (smooth, valence 5)"))
            .is_some()
    );
    // Warren's β = 3/40 on each of the five neighbours, written in 3D at
    // those that face the camera
    let labels = h.state().frame3d().labels;
    assert!(labels.len() >= 4, "{labels:?}");
    assert_eq!(labels[0], (o.points3()[v], "5/8".to_string()));
    assert!(labels[1..].iter().all(|l| l.1 == "3/40"));
    assert!(
        h.query_by_label_contains("C¹ test λ1 = 1 > λ2 = λ3 > |λ4|: passes")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("λ = 1.0000, 0.4523, 0.4523")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("limit mask (left eigenvector of λ1)")
            .is_some()
    );
    // tagged as a corner it stays put
    h.get_by_label(&format!("Tag vertex {v} as a corner"))
        .click();
    h.run();
    h.run();
    let o = mesh(h.state(), object);
    assert_eq!(o.subdivision.corners, [v as u32]);
    let Some(Ok(r)) = &o.derived().refined else {
        panic!("no surface");
    };
    assert_eq!(r.mesh.positions()[v], o.points3()[v]);
    assert_eq!(
        h.state().selection.point,
        Some(v),
        "the vertex stays picked"
    );
    assert!(h.query_by_label_contains("(corner, valence 5)").is_some());
}

#[test]
fn clicking_an_edge_shows_its_stencil_and_tags_a_crease() {
    let mut h = harness(EditorApp::new());
    let object = add_surface(&mut h);
    let o = mesh(h.state(), object);
    let hm = HalfEdgeMesh::new(o.mesh()).unwrap();
    // an edge off the crease, whose middle is in view and nearer the
    // camera than the far side
    let eye = h.state().viewport.camera.eye();
    let (a, b) = (0..hm.halfedge_count() as u32)
        .map(casteljau::mesh::HalfedgeId)
        .filter(|e| *e < hm.twin(*e))
        .map(|e| (hm.from(e).0 as usize, hm.to(e).0 as usize))
        .filter(|(a, b)| {
            !o.subdivision
                .creases
                .iter()
                .any(|c| c.contains(&(*a as u32)) && c.contains(&(*b as u32)))
        })
        .min_by(|x, y| {
            let d = |(a, b): &(usize, usize)| {
                ((o.points3()[*a] + o.points3()[*b]) * 0.5 - eye).length()
            };
            d(x).total_cmp(&d(y))
        })
        .unwrap();
    let (pa, pb) = (
        h.state().handle_screen_pos(object, a).unwrap(),
        h.state().handle_screen_pos(object, b).unwrap(),
    );
    let mid = pa + (pb - pa) * 0.5;
    click(&mut h, mid);
    assert_eq!(
        h.state().mesh_edge.map(|mut e| {
            e.sort();
            e
        }),
        Some({
            let mut e = [a as u32, b as u32];
            e.sort();
            e
        })
    );
    assert!(h.query_by_label_contains("odd stencil of edge").is_some());
    assert!(h.query_by_label_contains(", smooth").is_some());
    // ⅜ on its ends, ⅛ on the opposite corners
    let labels: Vec<String> = h
        .state()
        .frame3d()
        .labels
        .into_iter()
        .map(|l| l.1)
        .collect();
    assert_eq!(labels, ["3/8", "3/8", "1/8", "1/8"]);
    // in crease mode the click tags it, and again untags it
    h.get_by_label("Click edges to tag creases").click();
    h.run();
    click(&mut h, mid);
    assert_eq!(mesh(h.state(), object).subdivision.creases.len(), 11);
    assert!(h.query_by_label_contains("11 crease edges").is_some());
    h.state_mut().tag_creases = false;
    click(&mut h, mid);
    let labels: Vec<String> = h
        .state()
        .frame3d()
        .labels
        .into_iter()
        .map(|l| l.1)
        .collect();
    assert_eq!(labels, ["1/2", "1/2"], "a sharp edge: the midpoint");
    h.state_mut().tag_creases = true;
    click(&mut h, mid);
    assert_eq!(mesh(h.state(), object).subdivision.creases.len(), 10);
    h.state_mut().undo();
    assert_eq!(mesh(h.state(), object).subdivision.creases.len(), 11);
}
