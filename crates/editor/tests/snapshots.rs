//! Snapshot pictures of the editor, rendered headless by wgpu (lavapipe on
//! machines without a GPU) with the 3D view's own pipeline installed: the
//! gallery, the B-spline view with its knot ruler and basis plot, and the
//! 3D view of the space curve with its Frenet frame and tube, a degree
//! reduction with the old curve dashed, a torus and a bicubic patch
//! shaded with their nets and isoparametric lines, a torus coloured by
//! its Gaussian curvature, zebra stripes on a bump, two steps of the
//! direct de Casteljau scheme on a bicubic patch, the trim editor with
//! its ray-parity test, an interpolating surface with its data grid, a
//! Gregory patch with its twins and the blends at the picked point, a
//! loft through two curves with the loft window, a hierarchical surface
//! edited at its level of detail, a triangular patch with its de
//! Casteljau scaffolding and the three families of lines, split pieces
//! with the diamonds across their common edge, scattered data with its
//! Clough–Tocher surface, a mesh with a checkerboard through its
//! parametrization and a vertex's 2-ring, the
//! Utah teapot shaded and with a patch's net, the
//! hint of an empty scene, a
//! hovered basis function with its control point marked, and the live
//! preview of the circle pen after its first click. The PNGs are
//! committed under `tests/snapshots/`; `UPDATE_SNAPSHOTS=1` rewrites them.

use casteljau_editor::{EditorApp, SceneObject};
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
fn surfaces_in_3d_shaded_with_their_nets() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddSurfaceTorus);
        app.run(casteljau_editor::actions::Action::AddSurfacePatch);
    });
    // a second frame: the view is framed once its size is known
    let scene = h.state().doc.scene.clone();
    h.state_mut().viewport.frame_scene(&scene);
    h.run();
    h.snapshot("surfaces_3d");
}

#[test]
fn a_torus_coloured_by_its_gaussian_curvature_with_the_legend() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddSurfaceTorus);
        app.run(casteljau_editor::actions::Action::ShadeGaussian);
        app.surface_uv = [0.3, 0.1];
    });
    let scene = h.state().doc.scene.clone();
    h.state_mut().viewport.frame_scene(&scene);
    h.run();
    h.snapshot("surface_gaussian");
}

#[test]
fn the_direct_de_casteljau_scheme_on_a_bicubic_patch() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddSurfacePatch);
        app.scaffold.on = true;
        app.scaffold.scheme = casteljau_editor::viewport3d::scaffold::Scheme::Direct;
        app.scaffold.steps = 2;
        app.surface_uv = [0.35, 0.55];
        app.viewport.surface.shaded = false;
    });
    let scene = h.state().doc.scene.clone();
    let object = h.state().selection.object.unwrap();
    // the patch alone fills the view
    let mut only = scene.clone();
    only.objects = vec![scene.objects.get(object).unwrap().clone()].into();
    h.state_mut().viewport.frame_scene(&only);
    h.run();
    h.snapshot("surface_direct_scheme");
}

#[test]
fn the_trim_editor_with_a_spline_outer_loop_a_hole_and_the_ray_parity_test() {
    use casteljau::glam::DVec2;
    use casteljau_editor::document::TrimLoop;
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddSurfacePatch);
        let object = app.selection.object.unwrap();
        let outer = TrimLoop {
            points: [
                (0.1, 0.15),
                (0.9, 0.1),
                (0.95, 0.85),
                (0.5, 0.95),
                (0.08, 0.8),
            ]
            .map(|(u, v)| DVec2::new(u, v))
            .to_vec(),
            spline: true,
        };
        let hole = TrimLoop {
            points: [(0.35, 0.35), (0.65, 0.4), (0.55, 0.65)]
                .map(|(u, v)| DVec2::new(u, v))
                .to_vec(),
            spline: false,
        };
        app.execute(casteljau_editor::Command::SetTrim {
            object,
            loops: vec![outer, hole],
        });
        app.surface_uv = [0.5, 0.48];
        app.trim_draft.parity = true;
    });
    frame_selected(&mut h);
    h.snapshot("surface_trim");
}

/// The editor with the Utah teapot added, framed, and `setup` applied.
fn teapot_harness(setup: impl FnOnce(&mut EditorApp)) -> Harness<'static, EditorApp> {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddTeapot);
        setup(app);
    });
    let scene = h.state().doc.scene.clone();
    let mut only = scene.clone();
    only.objects = scene
        .objects
        .iter()
        .filter(|o| o.surface().is_some())
        .cloned()
        .collect::<Vec<_>>()
        .into();
    h.state_mut().viewport.frame_scene(&only);
    h.run();
    h
}

#[test]
fn the_utah_teapot_shaded() {
    let mut h = teapot_harness(|app| {
        app.run(casteljau_editor::actions::Action::SurfaceNet);
    });
    h.snapshot("teapot_shaded");
}

#[test]
fn the_utah_teapot_with_the_net_of_a_patch() {
    let mut h = teapot_harness(|app| {
        // a patch of the lid, its net and probe
        app.selection.object = Some(app.doc.scene.objects.len() - 32 + 20);
    });
    h.snapshot("teapot_net");
}

/// Turns the 3D view to show the selected object alone.
fn frame_selected(h: &mut Harness<'static, EditorApp>) {
    let scene = h.state().doc.scene.clone();
    let object = h.state().selection.object.unwrap();
    let mut only = scene.clone();
    only.objects = vec![scene.objects.get(object).unwrap().clone()].into();
    h.state_mut().viewport.frame_scene(&only);
    h.run();
}

#[test]
fn an_interpolating_surface_through_its_data_points() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddInterpolating);
        app.run(casteljau_editor::actions::Action::SurfaceWireframe);
    });
    frame_selected(&mut h);
    h.snapshot("surface_interpolating");
}

#[test]
fn a_gregory_patch_with_its_twins_and_blends() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddGregory);
        app.surface_uv = [0.3, 0.6];
    });
    frame_selected(&mut h);
    h.snapshot("surface_gregory");
}

#[test]
fn a_triangular_patch_with_its_scaffolding_and_three_families_of_lines() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddTriangular);
        app.run(casteljau_editor::actions::Action::SurfaceWireframe);
        app.surface_uv = [0.3, 0.35];
    });
    frame_selected(&mut h);
    h.snapshot("surface_triangular");
}

#[test]
fn split_triangular_pieces_with_the_diamonds_across_their_edge() {
    use casteljau::glam::DVec3;
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddTriangular);
        app.run(casteljau_editor::actions::Action::SplitInFour);
        // the middle piece and the corner piece at U: lift the corner
        // piece's inner point, which bends the diamonds across their edge
        let first = app.selection.object.unwrap();
        let (mid, corner) = (first + 3, first);
        let p = app.doc.scene.objects[corner].points3()[4];
        app.execute(casteljau_editor::Command::MovePoint3 {
            object: corner,
            index: 4,
            to: p + DVec3::new(0.0, 0.0, 0.8),
        });
        app.selection.object = Some(mid);
        app.join_surface = Some(app.doc.scene.objects.id(corner));
        app.surface_uv = [0.2, 0.2];
    });
    // the patch in view, from higher up
    let mid = h.state().selection.object.unwrap();
    let mut pair = h.state().doc.scene.clone();
    pair.objects = [mid - 3, mid]
        .map(|k| h.state().doc.scene.objects.get(k).unwrap().clone())
        .to_vec()
        .into();
    h.state_mut().viewport.camera.orbit(Vec2::new(0.0, 60.0));
    h.state_mut().viewport.frame_scene(&pair);
    h.run();
    h.snapshot("surface_triangular_join");
}

#[test]
fn a_mesh_with_its_checkerboard_parametrization_and_a_vertex_ring() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddMesh);
        let object = app.selection.object.unwrap();
        let SceneObject::Mesh(m) = &app.doc.scene.objects[object] else {
            panic!("a mesh")
        };
        let checked = m.with_settings(m.weights, m.border, true);
        app.execute(casteljau_editor::Command::Replace {
            object,
            with: Box::new(checked.into()),
        });
        app.selection.point = Some(40);
        app.k_ring = 2;
    });
    frame_selected(&mut h);
    h.snapshot("mesh_parametrization");
}

#[test]
fn a_creased_loop_surface_with_a_vertex_stencil_and_its_spectrum() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddSubdivision);
    });
    // seen from the side, the pole nearest the camera picked: its even
    // stencil written at its vertices
    h.state_mut().viewport.camera.orbit(Vec2::new(90.0, 0.0));
    frame_selected(&mut h);
    let object = h.state().selection.object.unwrap();
    let SceneObject::Mesh(m) = &h.state().doc.scene.objects[object] else {
        panic!("a mesh")
    };
    let eye = h.state().viewport.camera.eye();
    let p = m.mesh().positions();
    let pole = (0..12usize)
        .filter(|v| {
            !m.subdivision
                .creases
                .iter()
                .any(|c| c.contains(&(*v as u32)))
        })
        .min_by(|a, b| (p[*a] - eye).length().total_cmp(&(p[*b] - eye).length()))
        .unwrap();
    h.state_mut().selection.point = Some(pole);
    h.run();
    h.snapshot("subdivision_loop");
}

#[test]
fn the_ray_traced_render_and_a_rays_clipping() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddSurfaceSphere);
    });
    frame_selected(&mut h);
    h.state_mut().render.open = true;
    h.state_mut().render.width = 160;
    for _ in 0..80 {
        h.step();
    }
    // the ray through a pixel on the sphere, a few steps in
    let img = h.state().render.image.clone().unwrap();
    let (x, y) = (img.width / 2 + 8, img.height / 2 - 6);
    assert!(img.surface[y * img.width + x].is_some());
    let objects = h.state().doc.scene.objects.clone();
    h.state_mut().render.pick(&objects, x, y);
    h.state_mut().render.step = 3;
    h.run();
    h.snapshot("raytrace_render");
}

#[test]
fn scattered_data_and_its_clough_tocher_surface() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddScattered);
    });
    frame_selected(&mut h);
    h.snapshot("scattered_data");
}

#[test]
fn a_loft_through_two_curves_and_its_window() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::LoftCurves);
        app.loft.sections = [0, 1].map(|i| app.doc.scene.objects.id(i)).into();
        app.loft.spacing = 3.0;
        app.make_loft();
        // the window again, with three curves ticked for the next loft
        app.run(casteljau_editor::actions::Action::LoftCurves);
        app.loft.sections = [0, 1, 3].map(|i| app.doc.scene.objects.id(i)).into();
    });
    h.run();
    h.snapshot("surface_loft");
}

#[test]
fn a_hierarchical_surface_at_its_level_of_detail() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddHierarchical);
        app.surface_uv = [0.5, 0.5];
    });
    frame_selected(&mut h);
    h.snapshot("surface_hierarchical");
}

#[test]
fn zebra_stripes_on_a_bicubic_patch() {
    let mut h = harness(|app| {
        app.run(casteljau_editor::actions::Action::AddSurfacePlane);
        app.run(casteljau_editor::actions::Action::ShadeZebra);
        app.run(casteljau_editor::actions::Action::SurfaceNet);
    });
    // pull the middle of the plane up: a smooth bump to read the stripes on
    let object = h.state().selection.object.unwrap();
    h.state_mut()
        .execute(casteljau_editor::Command::TranslatePoints3 {
            object,
            indices: vec![6, 7, 8, 11, 12, 13, 16, 17, 18],
            by: casteljau::glam::DVec3::new(0.0, 0.0, 1.2),
        });
    h.state_mut()
        .execute(casteljau_editor::Command::TranslatePoints3 {
            object,
            indices: vec![12],
            by: casteljau::glam::DVec3::new(0.0, 0.0, 1.0),
        });
    let scene = h.state().doc.scene.clone();
    h.state_mut().viewport.frame_scene(&scene);
    h.run();
    h.snapshot("surface_zebra");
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

#[test]
fn hovering_a_basis_function_marks_its_control_point() {
    let mut h = harness(|app| {
        app.selection.object = Some(1);
        app.t = 0.55;
    });
    // N_3 peaks (2/3) at the middle knot u = 2 of the gallery's B-spline
    let x = h.state().ruler_screen_pos(2.0).unwrap().x;
    h.hover_at(egui::Pos2::new(x, 674.0));
    h.run();
    assert_eq!(h.state().hover_basis(), Some(3));
    h.snapshot("basis_hover");
}

#[test]
fn a_circle_pen_previews_the_circle_from_its_first_point() {
    let mut h = harness(|app| {
        app.set_tool(casteljau_editor::tools::Tool::Pen(
            casteljau_editor::tools::PenKind::Circle,
        ));
    });
    let centre = egui::Pos2::new(700.0, 420.0);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos: centre,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        h.run();
    }
    h.hover_at(egui::Pos2::new(780.0, 380.0));
    h.run();
    assert!(
        h.state().status.starts_with("1 point(s)"),
        "{}",
        h.state().status
    );
    h.snapshot("circle_preview");
}
