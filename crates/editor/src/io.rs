//! Saving, opening and exporting. The SVG and polyline writers are pure
//! functions of the scene. On the desktop the files are chosen in file
//! dialogs ([`crate::files`]; Save reuses the document's file) and every
//! message names the full path; the scene files opened and saved go to
//! the recent files. In the browser they are downloaded and uploaded (see
//! the `casteljau-wasm` crate).

use casteljau::BezierCurve;
use casteljau::glam::DVec2;
use casteljau::prelude::*;

use crate::document::scene::{Scene, SceneObject};
use std::path::Path;
#[cfg(not(target_arch = "wasm32"))]
use std::path::PathBuf;

#[cfg(not(target_arch = "wasm32"))]
use crate::files::Purpose;
use crate::session::Session;

/// The pieces of a planar object as SVG path commands: polynomial Bézier
/// pieces of degree ≤ 3 (Bézier curves and splines, cubic B-splines through
/// their Bézier pieces) exactly, higher degrees as chords within `tol`, and
/// a curve with rational pieces as chords within `tol` (SVG has no
/// rational curves).
fn svg_path(o: &SceneObject, tol: f64) -> Option<String> {
    let f = |p: DVec2| format!("{:.6} {:.6}", p.x, -p.y);
    let curve = o.curve2()?;
    let pieces = curve.pieces();
    let rational = pieces
        .iter()
        .any(|p| p.weights().is_some_and(|w| w.iter().any(|&x| x != 1.0)));
    if rational {
        let pts: Vec<String> = curve.flatten(tol).ok()?.into_iter().map(f).collect();
        return Some(format!("M {} L {}", pts.first()?, pts[1..].join(" ")));
    }
    let mut d = format!("M {}", f(pieces.first()?.point(0)));
    for c in &pieces {
        let p: Vec<DVec2> = (0..=c.degree()).map(|i| c.point(i)).collect();
        match p.len() {
            1 => {}
            2 => d += &format!(" L {}", f(p[1])),
            3 => d += &format!(" Q {} {}", f(p[1]), f(p[2])),
            4 => d += &format!(" C {} {} {}", f(p[1]), f(p[2]), f(p[3])),
            _ => {
                for q in BezierCurve::new(p).ok()?.flatten(tol).ok()?.iter().skip(1) {
                    d += &format!(" L {}", f(*q));
                }
            }
        }
    }
    Some(d)
}

/// The planar curves of `scene` as an SVG document (y up, as in the editor).
pub fn svg(scene: &Scene) -> String {
    let paths: Vec<(String, String)> = scene
        .objects
        .iter()
        .filter_map(|o| Some((o.name().to_owned(), svg_path(o, 1e-3)?)))
        .collect();
    let mut body = String::new();
    for (name, d) in &paths {
        let title = name
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        body += &format!(
            "  <path d=\"{d}\" fill=\"none\" stroke=\"#2a6fd6\" stroke-width=\"0.05\"><title>{title}</title></path>\n"
        );
    }
    format!("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-12 -10 24 20\">\n{body}</svg>\n")
}

/// Every curve sampled as a polyline: a `# name` line, then one point per
/// line (`x y`, or `x y z` for space curves), a blank line between curves.
pub fn polylines(scene: &Scene, samples: usize) -> String {
    let n = samples.max(1);
    let mut out = String::new();
    for o in &scene.objects {
        out += &format!("# {}\n", o.name());
        let d = o.domain();
        for k in 0..=n {
            let u = d.global(k as f64 / n as f64);
            match o.curve3() {
                Some(curve) => {
                    let p = curve.eval(u);
                    out += &format!("{} {} {}\n", p.x, p.y, p.z);
                }
                None => {
                    let p = crate::draw::eval2(o, u);
                    out += &format!("{} {}\n", p.x, p.y);
                }
            }
        }
        out.push('\n');
    }
    out
}

/// Where a new file of the document goes by default: next to its file,
/// with extension `ext` (in the working folder for a new document).
#[cfg(not(target_arch = "wasm32"))]
fn suggested(app: &Session, ext: &str) -> PathBuf {
    let name = Path::new(&app.doc.file_name()).with_extension(ext);
    match Path::new(&app.doc.path).parent() {
        Some(dir) if !app.doc.path.is_empty() => crate::files::full_path(&dir.join(name)),
        _ => crate::files::full_path(&name),
    }
}

/// Saves the scene to its file (atomically); a new document asks where
/// first. In the browser the scene is downloaded.
pub fn save(app: &mut Session) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        if app.doc.path.is_empty() {
            save_as(app);
        } else {
            let path = PathBuf::from(&app.doc.path);
            write_scene(app, &path);
        }
    }
    #[cfg(target_arch = "wasm32")]
    download_scene(app);
}

/// Saves the scene to a file the user chooses, which becomes its file. In
/// the browser the scene is downloaded.
pub fn save_as(app: &mut Session) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let start = suggested(app, "json");
        match app.files.dialogs.choose(Purpose::Save, &start) {
            Some(path) => write_scene(app, &path),
            None => app.status = "not saved: no file chosen".into(),
        }
    }
    #[cfg(target_arch = "wasm32")]
    download_scene(app);
}

#[cfg(target_arch = "wasm32")]
fn download_scene(app: &mut Session) {
    let name = app.doc.file_name();
    app.status = format!("downloading {name}");
    app.web_request = Some(crate::session::WebRequest::Download {
        name,
        text: app.doc.scene.to_json(),
    });
}

/// Writes the scene to `path`, makes it the document's file and the most
/// recent one; the status bar gives the full path.
#[cfg(not(target_arch = "wasm32"))]
fn write_scene(app: &mut Session, path: &Path) {
    let full = crate::files::full_path(path);
    app.status = match app.doc.scene.save(&full) {
        Ok(()) => {
            app.doc.path = full.to_string_lossy().into_owned();
            remember(app, &full);
            format!("saved {}", full.display())
        }
        Err(e) => format!("not saved to {}: {e}", full.display()),
    };
}

/// Puts `path` first among the recent files (a list that cannot be
/// written is said in the status bar).
#[cfg(not(target_arch = "wasm32"))]
fn remember(app: &mut Session, path: &Path) {
    if let Err(e) = app.files.recent.add(path) {
        app.status = format!("{}; the recent files were not written: {e}", app.status);
    }
}

/// Opens a scene file the user chooses; a bad file keeps the scene. In
/// the browser the web shell asks for an upload.
pub fn open(app: &mut Session) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let start = suggested(app, "json");
        match app.files.dialogs.choose(Purpose::Open, &start) {
            Some(path) => open_path(app, &path),
            None => app.status = "nothing opened: no file chosen".into(),
        }
    }
    #[cfg(target_arch = "wasm32")]
    {
        app.web_request = Some(crate::session::WebRequest::Upload);
        app.status = "choose a scene file".into();
    }
}

/// Opens the scene file `path` (one step of undo), which becomes the
/// document's file and the most recent one; a file that cannot be read or
/// is not a scene keeps the scene, says why with the full path, and leaves
/// the recent files.
#[cfg(not(target_arch = "wasm32"))]
pub fn open_path(app: &mut Session, path: &Path) {
    let full = crate::files::full_path(path);
    match Scene::load(&full) {
        Ok(s) => {
            app.replace_scene(s, &format!("opened {}", full.display()));
            app.doc.path = full.to_string_lossy().into_owned();
            remember(app, &full);
        }
        Err(e) => {
            app.status = format!("kept the current scene: {}: {e}", full.display());
            if let Err(w) = app.files.recent.remove(&full) {
                app.status = format!("{}; the recent files were not written: {w}", app.status);
            }
        }
    }
}

/// Imports a mesh file the user chooses (OBJ, glTF, GLB) as a new object.
/// In the browser the web shell asks for an upload.
pub fn import_mesh(app: &mut Session) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let start = suggested(app, "obj");
        match app.files.dialogs.choose(Purpose::ImportMesh, &start) {
            Some(path) => match std::fs::read(&path) {
                Ok(bytes) => {
                    let name = path
                        .file_name()
                        .map_or("mesh".into(), |n| n.to_string_lossy().into_owned());
                    import_mesh_bytes(app, &name, &bytes);
                }
                Err(e) => app.status = format!("nothing imported: {}: {e}", path.display()),
            },
            None => app.status = "nothing imported: no file chosen".into(),
        }
    }
    #[cfg(target_arch = "wasm32")]
    {
        app.web_request = Some(crate::session::WebRequest::UploadMesh);
        app.status = "choose an OBJ, glTF or GLB file".into();
    }
}

/// Adds the mesh of the file `name` with contents `bytes` (OBJ, glTF or
/// GLB, told apart by their contents), selected; a file that is not one
/// adds nothing and says why.
pub fn import_mesh_bytes(app: &mut Session, name: &str, bytes: &[u8]) {
    let read = casteljau::mesh::io::read_mesh(bytes)
        .map_err(|e| e.to_string())
        .and_then(|f| {
            let stem = name.rsplit_once('.').map_or(name, |(s, _)| s);
            let split = f.split_vertices.len();
            crate::document::MeshObject::new(stem, f.mesh)
                .map(|o| (o, split))
                .map_err(|e| e.to_string())
        });
    match read {
        Ok((o, split)) => {
            let label = crate::document::ObjectKind::kind_label(&o);
            app.execute(crate::document::Command::AddObject(o.into()));
            app.selection.object = Some(app.doc.scene.objects.len() - 1);
            app.selection.point = None;
            app.status = if split > 0 {
                format!(
                    "imported {name}: {label} ({split} vertices split where their texture coordinates or normals differ)"
                )
            } else {
                format!("imported {name}: {label}")
            };
        }
        Err(e) => app.status = format!("nothing imported from {name}: {e}"),
    }
}

/// A file dropped on the window, named `name`: a scene (`.json`) is
/// opened, anything else imported as a mesh.
pub fn open_dropped(app: &mut Session, name: &str, bytes: &[u8]) {
    if name.to_ascii_lowercase().ends_with(".json") {
        open_text(app, name, &String::from_utf8_lossy(bytes));
    } else {
        import_mesh_bytes(app, name, bytes);
    }
}

/// Opens a scene from JSON text (an upload, local storage); a bad text
/// keeps the scene and says why.
pub fn open_text(app: &mut Session, name: &str, text: &str) {
    match Scene::from_json(text) {
        Ok(s) => app.replace_scene(s, &format!("opened {name}")),
        Err(e) => app.status = format!("kept the current scene: {e}"),
    }
}

fn export(app: &mut Session, ext: &'static str, text: String) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let start = suggested(app, ext);
        let Some(path) = app.files.dialogs.choose(Purpose::Export(ext), &start) else {
            app.status = "not exported: no file chosen".into();
            return;
        };
        let full = crate::files::full_path(&path);
        app.status = match crate::document::scene::write_atomic(&full, &text) {
            Ok(()) => format!("exported {}", full.display()),
            Err(e) => format!("not exported to {}: {e}", full.display()),
        };
    }
    #[cfg(target_arch = "wasm32")]
    {
        let name = Path::new(&app.doc.file_name())
            .with_extension(ext)
            .to_string_lossy()
            .into_owned();
        app.status = format!("downloading {name}");
        app.web_request = Some(crate::session::WebRequest::Download { name, text });
    }
}

/// Exports the planar curves as SVG.
pub fn export_svg(app: &mut Session) {
    let text = svg(&app.doc.scene);
    export(app, "svg", text);
}

/// Exports every curve as sampled polylines.
pub fn export_polylines(app: &mut Session) {
    let text = polylines(&app.doc.scene, 256);
    export(app, "txt", text);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::gallery::gallery;

    #[test]
    fn svg_has_one_path_per_planar_curve_with_exact_cubics() {
        let s = svg(&gallery());
        assert_eq!(s.matches("<path").count(), 3);
        // the gallery cubic, y flipped
        assert!(
            s.contains("M -6.000000 -0.000000 C -5.000000 -3.000000"),
            "{s}"
        );
        // the cubic B-spline goes out as Bézier pieces
        assert_eq!(s.matches(" C ").count(), 1 + 4);
    }

    #[test]
    fn polylines_sample_every_curve_at_its_ends() {
        let scene = gallery();
        let t = polylines(&scene, 8);
        let blocks: Vec<&str> = t.split("\n\n").filter(|b| !b.trim().is_empty()).collect();
        assert_eq!(blocks.len(), scene.objects.len());
        for b in &blocks {
            assert_eq!(b.lines().count(), 1 + 9);
        }
        assert!(blocks[0].lines().nth(1).unwrap().starts_with("-6 0"));
        assert_eq!(blocks[3].lines().nth(1).unwrap().split(' ').count(), 3);
    }
}
