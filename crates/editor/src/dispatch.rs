//! What the named actions do ([`crate::actions::Action`]): the edit an
//! action stands for given the selection, whether it applies now (the
//! greyed-out menu entries), and running it on the session. The window's
//! own actions (the palette, the help) are the application's.

use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::Direction;

use crate::actions::Action;
use crate::document::command::{Command, JoinKind};
use crate::document::gallery::gallery;
use crate::document::scene::{Scene, SceneObject};
use crate::session::Session;
use crate::view::View;
use crate::viewport3d::surface::Shading;

fn toggle(b: &mut bool, app_status: &mut String, what: &str) {
    *b = !*b;
    *app_status = format!("{what} {}", if *b { "on" } else { "off" });
}

impl Session {
    /// Whether a toggle or tool is on (`None` for plain commands).
    pub fn action_state(&self, a: Action) -> Option<bool> {
        let app = self;
        use Action::*;
        let o = &app.overlays;
        match a {
            ToggleConstruction => Some(o.construction),
            ToggleBlossom => Some(o.blossom),
            ToggleHull => Some(o.hull),
            ToggleLocalHull => Some(o.local_hull),
            ToggleBezierPoints => Some(o.bezier_points),
            ToggleComb => Some(o.comb),
            ToggleOsculating => Some(o.osculating),
            ToggleSnap => Some(o.snap),
            ToggleFrenet3d => Some(app.viewport.frenet),
            ToggleTube => Some(app.viewport.tube),
            SurfaceShaded => Some(app.viewport.surface.shaded),
            SurfaceWireframe => Some(app.viewport.surface.wireframe),
            SurfaceIso => Some(app.viewport.surface.iso),
            SurfaceNormals => Some(app.viewport.surface.normals),
            SurfaceNet => Some(app.viewport.surface.net),
            ShadePlain => Some(app.viewport.surface.shading == Shading::Plain),
            ShadeGaussian => Some(app.viewport.surface.shading == Shading::Gaussian),
            ShadeMean => Some(app.viewport.surface.shading == Shading::Mean),
            ShadeZebra => Some(app.viewport.surface.shading == Shading::Zebra),
            Animate => Some(app.animate),
            _ => None,
        }
    }

    /// The command action `a` stands for, for the current selection: `Ok(None)`
    /// for actions that are not edits of the document, `Err` with the reason
    /// when it needs something not selected.
    pub fn command_for(&self, a: Action) -> Result<Option<Command>, String> {
        let app = self;
        use Action::*;
        let sel = app
            .selection
            .object
            .filter(|i| *i < app.doc.scene.objects.len());
        let object = || sel.ok_or_else(|| "select an object first".to_owned());
        Ok(Some(match a {
            DeleteObject => Command::RemoveObject { object: object()? },
            AddSurfacePatch | AddSurfaceSphere | AddSurfaceTorus | AddSurfaceCylinder => {
                let made = match a {
                    AddSurfacePatch => crate::document::gallery::surface_patch(),
                    AddSurfaceSphere => crate::document::gallery::sphere(),
                    AddSurfaceTorus => crate::document::gallery::torus(),
                    _ => crate::document::gallery::cylinder(),
                };
                Command::AddObject(made.map_err(|e| e.to_string())?)
            }
            AddTeapot => {
                Command::AddObjects(crate::document::gallery::teapot().map_err(|e| e.to_string())?)
            }
            AddInterpolating => Command::AddObject(
                crate::document::gallery::interpolating_patch().map_err(|e| e.to_string())?,
            ),
            AddHierarchical => Command::AddObject(
                crate::document::gallery::hierarchical_patch().map_err(|e| e.to_string())?,
            ),
            AddMesh => Command::AddObject(
                crate::document::gallery::mesh_disc().map_err(|e| e.to_string())?,
            ),
            AddSubdivision => Command::AddObject(
                crate::document::gallery::subdivision_surface().map_err(|e| e.to_string())?,
            ),
            AddTriangular => Command::AddObject(
                crate::document::gallery::triangular_patch().map_err(|e| e.to_string())?,
            ),
            AddScattered => Command::AddObject(
                crate::document::gallery::scattered_data().map_err(|e| e.to_string())?,
            ),
            SplitInFour => Command::SplitInFour {
                object: app
                    .selected_surface()
                    .ok_or_else(|| "select a triangular patch first".to_owned())?,
            },
            AddGregory => Command::AddObject(
                crate::document::gallery::gregory_patch().map_err(|e| e.to_string())?,
            ),
            AddSurfacePlane => Command::AddObject(
                crate::document::construct::plane(DVec3::new(0.0, -6.0, 0.0), 5.0)
                    .map_err(|e| e.to_string())?,
            ),
            RevolveCurve | ExtrudeCurve => {
                let o = &app.doc.scene.objects[object()?];
                let made = match a {
                    RevolveCurve => crate::document::construct::revolved(o),
                    _ => crate::document::construct::extruded(o, 3.0),
                };
                Command::AddObject(made.map_err(|e| e.to_string())?)
            }
            SplitSurface => {
                let object = app
                    .selected_surface()
                    .ok_or_else(|| "select a surface first".to_owned())?;
                let s = app.doc.scene.objects[object]
                    .param_surface()
                    .ok_or("only surfaces split at (u, v)")?;
                let (du, dv) = s.domain();
                let at = DVec2::new(du.global(app.surface_uv[0]), dv.global(app.surface_uv[1]));
                Command::SplitSurface { object, at }
            }
            DeletePoint => match (sel, app.selection.point) {
                (Some(object), Some(index)) => Command::DeletePoint { object, index },
                _ => return Err("select a control point first (click it)".into()),
            },
            ElevateDegree => Command::ElevateDegree { object: object()? },
            ReduceDegree => Command::ReduceDegree {
                object: object()?,
                keep_ends: false,
            },
            ReduceDegreeKeepEnds => Command::ReduceDegree {
                object: object()?,
                keep_ends: true,
            },
            DegreeUp | DegreeDown => {
                let object = object()?;
                let d = degree_of(&app.doc.scene.objects[object])
                    .ok_or_else(|| "this curve has no degree to set".to_owned())?;
                let degree = if a == DegreeUp {
                    d + 1
                } else {
                    d.saturating_sub(1)
                };
                Command::SetDegree { object, degree }
            }
            SplitAtT => {
                let object = object()?;
                let at = crate::draw::global_t(&app.doc.scene.objects[object], app.t);
                Command::Subdivide { object, at }
            }
            InsertKnotAtT => {
                let object = object()?;
                let knot = crate::draw::global_t(&app.doc.scene.objects[object], app.t);
                Command::InsertKnot {
                    object,
                    dir: Direction::U,
                    knot,
                }
            }
            RemoveKnot => {
                let object = object()?;
                let knot = app.selection.knot.and_then(|(dir, k)| {
                    let kv = app.doc.scene.objects[object].knots_in(dir)?;
                    Some((dir, *kv.knots().get(k)?))
                });
                match knot {
                    Some((dir, knot)) => Command::RemoveKnot {
                        object,
                        dir,
                        knot,
                        tol: app.knot_tolerance,
                    },
                    None => return Err("select a knot on the ruler first".into()),
                }
            }
            RefineMidpoints => Command::RefineMidpoints { object: object()? },
            MakeC1 | MakeC2 | MakeG1 | MakeG2 => {
                let kind = match a {
                    MakeC1 => JoinKind::C1,
                    MakeC2 => JoinKind::C2,
                    MakeG1 => JoinKind::G1 { beta1: app.beta.0 },
                    _ => JoinKind::G2 {
                        beta1: app.beta.0,
                        beta2: app.beta.1,
                    },
                };
                Command::MakeJoin {
                    object: object()?,
                    join: app.selection.join,
                    kind,
                }
            }
            _ => return Ok(None),
        }))
    }

    /// Whether action `a` applies now, or why not (the reason a greyed-out
    /// menu entry shows): edits are tried on a copy of the document, which
    /// costs a pointer copy and the one object they change.
    pub fn availability(&self, a: Action) -> Result<(), String> {
        let app = self;
        match a {
            Action::Undo if !app.doc.history.can_undo() => return Err("nothing to undo".into()),
            Action::Redo if !app.doc.history.can_redo() => return Err("nothing to redo".into()),
            _ => {}
        }
        match self.command_for(a)? {
            Some(cmd) => crate::document::command::apply(&app.doc.scene, &cmd)
                .map(|_| ())
                .map_err(|e| e.to_string()),
            None => Ok(()),
        }
    }

    /// Runs `a` on the application.
    pub fn run(&mut self, a: Action) {
        let app = self;
        use Action::*;
        match app.command_for(a) {
            Ok(Some(cmd)) => {
                app.execute(cmd);
                return;
            }
            Err(why) => {
                app.status = why;
                return;
            }
            Ok(None) => {}
        }
        match a {
            NewGallery => app.replace_scene(gallery(), "gallery scene"),
            NewEmpty => app.replace_scene(Scene::default(), "empty scene"),
            Save => crate::io::save(app),
            Open => crate::io::open(app),
            ImportMesh => crate::io::import_mesh(app),
            ExportSvg => crate::io::export_svg(app),
            ExportPolyline => crate::io::export_polylines(app),
            SaveAs => crate::io::save_as(app),
            LoftCurves => app.open_loft(),
            Undo => app.undo(),
            Redo => app.redo(),
            ToggleConstruction => toggle(
                &mut app.overlays.construction,
                &mut app.status,
                "construction",
            ),
            ToggleBlossom => toggle(&mut app.overlays.blossom, &mut app.status, "blossom mode"),
            ToggleHull => toggle(&mut app.overlays.hull, &mut app.status, "convex hull"),
            ToggleLocalHull => toggle(&mut app.overlays.local_hull, &mut app.status, "local hull"),
            ToggleBezierPoints => toggle(
                &mut app.overlays.bezier_points,
                &mut app.status,
                "Bézier points",
            ),
            ToggleComb => toggle(&mut app.overlays.comb, &mut app.status, "curvature comb"),
            ToggleOsculating => toggle(
                &mut app.overlays.osculating,
                &mut app.status,
                "osculating circle",
            ),
            ToggleSnap => toggle(&mut app.overlays.snap, &mut app.status, "snapping"),
            ToggleFrenet3d => toggle(&mut app.viewport.frenet, &mut app.status, "3D Frenet frame"),
            ToggleTube => toggle(&mut app.viewport.tube, &mut app.status, "3D tube"),
            SurfaceShaded => toggle(
                &mut app.viewport.surface.shaded,
                &mut app.status,
                "shaded surfaces",
            ),
            SurfaceWireframe => toggle(
                &mut app.viewport.surface.wireframe,
                &mut app.status,
                "surface wireframe",
            ),
            SurfaceIso => toggle(
                &mut app.viewport.surface.iso,
                &mut app.status,
                "isoparametric lines",
            ),
            SurfaceNormals => toggle(
                &mut app.viewport.surface.normals,
                &mut app.status,
                "surface normals",
            ),
            SurfaceNet => toggle(
                &mut app.viewport.surface.net,
                &mut app.status,
                "control net",
            ),
            ShadePlain | ShadeGaussian | ShadeMean | ShadeZebra => {
                let shading = match a {
                    ShadeGaussian => Shading::Gaussian,
                    ShadeMean => Shading::Mean,
                    ShadeZebra => Shading::Zebra,
                    _ => Shading::Plain,
                };
                app.viewport.surface.shading = shading;
                app.viewport.surface.shaded = true;
                app.status = format!("surfaces coloured: {}", shading.label());
            }
            ResetView => app.view = View::default(),
            ToggleRender => app.render.open = !app.render.open,
            Animate => toggle(&mut app.animate, &mut app.status, "animation"),
            // the palette and the help belong to the window
            Palette | Help => {}
            // the edits were handled above
            _ => {}
        }
    }
}

/// The degree of a B-spline or NURBS object.
fn degree_of(o: &SceneObject) -> Option<usize> {
    o.knots().map(|_| o.degree())
}
