//! Saving, opening and exporting. The SVG and polyline writers are pure
//! functions of the scene; on the desktop the files go next to the scene
//! file, in the browser they are downloaded (see the `casteljau-wasm` crate).

use casteljau::BezierCurve;
use casteljau::glam::DVec2;
use casteljau::prelude::*;

use crate::document::scene::{Scene, SceneObject};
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

/// A file next to the scene file with another extension.
#[cfg(not(target_arch = "wasm32"))]
fn sibling(app: &Session, ext: &str) -> std::path::PathBuf {
    std::path::Path::new(&app.doc.path).with_extension(ext)
}

/// Saves the scene to the file named in the File menu (atomically).
pub fn save(app: &mut Session) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        app.status = match app.doc.scene.save(std::path::Path::new(&app.doc.path)) {
            Ok(()) => format!("saved {}", app.doc.path),
            Err(e) => format!("not saved: {e}"),
        };
    }
    #[cfg(target_arch = "wasm32")]
    {
        app.web_request = Some(crate::session::WebRequest::Download {
            name: app.doc.path.clone(),
            text: app.doc.scene.to_json(),
        });
        app.status = format!("downloading {}", app.doc.path);
    }
}

/// Opens the file named in the File menu; a bad file keeps the scene.
pub fn open(app: &mut Session) {
    #[cfg(not(target_arch = "wasm32"))]
    match Scene::load(std::path::Path::new(&app.doc.path)) {
        Ok(s) => {
            let what = format!("opened {}", app.doc.path);
            app.replace_scene(s, &what);
        }
        Err(e) => app.status = format!("kept the current scene: {e}"),
    }
    #[cfg(target_arch = "wasm32")]
    {
        app.web_request = Some(crate::session::WebRequest::Upload);
        app.status = "choose a scene file".into();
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

fn export(app: &mut Session, ext: &str, text: String) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let path = sibling(app, ext);
        app.status = match crate::document::scene::write_atomic(&path, &text) {
            Ok(()) => format!("exported {}", path.display()),
            Err(e) => format!("not exported: {e}"),
        };
    }
    #[cfg(target_arch = "wasm32")]
    {
        let name = format!("casteljau.{ext}");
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
