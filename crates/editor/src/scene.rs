//! The scene document: named objects wrapping core types, as plain serde data.

use std::path::Path;

use casteljau::curve::rational::ConicType;
use casteljau::glam::{DVec2, DVec3};
use casteljau::{BSplineCurve, BezierCurve, BezierSpline, Curve, NurbsCurve};
use serde::{Deserialize, Serialize};

pub use crate::objects::ObjectList;

/// The file format's identifier, written into every scene file.
pub const FORMAT: &str = "casteljau-scene";
/// The version of the file format.
pub const VERSION: u32 = 1;

/// One object of a scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SceneObject {
    /// A planar Bézier curve.
    Bezier {
        /// The name shown in the object list.
        name: String,
        /// The curve.
        curve: BezierCurve<DVec2>,
    },
    /// A planar Bézier spline.
    BezierSpline {
        /// The name shown in the object list.
        name: String,
        /// The spline.
        spline: BezierSpline<DVec2>,
    },
    /// A planar B-spline curve.
    BSpline {
        /// The name shown in the object list.
        name: String,
        /// The curve.
        curve: BSplineCurve<DVec2>,
    },
    /// A planar NURBS curve.
    Nurbs {
        /// The name shown in the object list.
        name: String,
        /// The curve.
        curve: NurbsCurve<DVec2>,
    },
    /// A B-spline space curve (the 3D view).
    SpaceCurve {
        /// The name shown in the object list.
        name: String,
        /// The curve.
        curve: BSplineCurve<DVec3>,
    },
}

impl SceneObject {
    /// The name shown in the object list.
    pub fn name(&self) -> &str {
        match self {
            SceneObject::Bezier { name, .. }
            | SceneObject::BezierSpline { name, .. }
            | SceneObject::BSpline { name, .. }
            | SceneObject::Nurbs { name, .. }
            | SceneObject::SpaceCurve { name, .. } => name,
        }
    }

    /// The object as a planar curve with every capability of the core
    /// (flattening, nearest points, arc length, bounds, derivatives);
    /// `None` for a space curve.
    pub fn curve2(&self) -> Option<&dyn Curve<Point = DVec2>> {
        match self {
            SceneObject::Bezier { curve, .. } => Some(curve),
            SceneObject::BezierSpline { spline, .. } => Some(spline),
            SceneObject::BSpline { curve, .. } => Some(curve),
            SceneObject::Nurbs { curve, .. } => Some(curve),
            SceneObject::SpaceCurve { .. } => None,
        }
    }

    /// The object as a space curve (`None` for a planar one).
    pub fn curve3(&self) -> Option<&dyn Curve<Point = DVec3>> {
        match self {
            SceneObject::SpaceCurve { curve, .. } => Some(curve),
            _ => None,
        }
    }

    /// The parameter domain.
    pub fn domain(&self) -> casteljau::Interval {
        match (self.curve2(), self.curve3()) {
            (Some(c), _) => c.domain(),
            (None, Some(c)) => c.domain(),
            (None, None) => casteljau::Interval::UNIT,
        }
    }

    /// What the object is now, in words (it follows every edit, unlike the
    /// name): `cubic Bézier curve`, `B-spline of degree 3, 8 points`,
    /// `NURBS: hyperbola arc`, …
    pub fn kind_label(&self) -> String {
        fn degree_word(n: usize) -> String {
            match n {
                0 => "constant".into(),
                1 => "linear".into(),
                2 => "quadratic".into(),
                3 => "cubic".into(),
                n => format!("degree-{n}"),
            }
        }
        match self {
            SceneObject::Bezier { curve, .. } => {
                format!("{} Bézier curve", degree_word(curve.degree()))
            }
            SceneObject::BezierSpline { spline, .. } => {
                let n = spline.segments().first().map_or(0, |c| c.degree());
                let k = spline.len();
                let pieces = if k == 1 { "piece" } else { "pieces" };
                format!("{} Bézier spline, {k} {pieces}", degree_word(n))
            }
            SceneObject::BSpline { curve, .. } => format!(
                "{} B-spline, {} points",
                degree_word(curve.degree()),
                curve.points().len()
            ),
            SceneObject::Nurbs { curve, .. } => {
                // one rational quadratic arc is a conic (lecture Thm. 5.2)
                let conic = (curve.degree() == 2 && curve.points().len() == 3)
                    .then(|| {
                        casteljau::RationalBezierCurve::new(
                            curve.points().to_vec(),
                            curve.weights().to_vec(),
                        )
                        .and_then(|r| r.conic_type())
                        .ok()
                    })
                    .flatten();
                if let Some(kind) = conic {
                    let word = match kind {
                        ConicType::Ellipse => "ellipse",
                        ConicType::Parabola => "parabola",
                        ConicType::Hyperbola => "hyperbola",
                    };
                    format!("NURBS: {word} arc")
                } else {
                    format!(
                        "{} NURBS, {} points",
                        degree_word(curve.degree()),
                        curve.points().len()
                    )
                }
            }
            SceneObject::SpaceCurve { curve, .. } => format!(
                "{} space B-spline, {} points",
                degree_word(curve.degree()),
                curve.points().len()
            ),
        }
    }

    /// An estimate of the object's heap memory: its name and its control
    /// data (points, weights, knots), counted at their sizes.
    pub fn heap_bytes(&self) -> usize {
        const F: usize = std::mem::size_of::<f64>();
        let data = match self {
            SceneObject::Bezier { curve, .. } => curve.points().len() * 2 * F,
            SceneObject::BezierSpline { spline, .. } => spline
                .segments()
                .iter()
                .map(|s| s.points().len() * 2 * F)
                .sum(),
            SceneObject::BSpline { curve, .. } => {
                curve.points().len() * 2 * F + curve.knots().knots().len() * F
            }
            SceneObject::Nurbs { curve, .. } => {
                curve.points().len() * 2 * F
                    + curve.weights().len() * F
                    + curve.knots().knots().len() * F
            }
            SceneObject::SpaceCurve { curve, .. } => {
                curve.points().len() * 3 * F + curve.knots().knots().len() * F
            }
        };
        self.name().len() + data
    }

    /// Renames the object.
    pub fn set_name(&mut self, new: String) {
        match self {
            SceneObject::Bezier { name, .. }
            | SceneObject::BezierSpline { name, .. }
            | SceneObject::BSpline { name, .. }
            | SceneObject::Nurbs { name, .. }
            | SceneObject::SpaceCurve { name, .. } => *name = new,
        }
    }
}

/// Writes `text` to `path` atomically: a temporary file beside it (the
/// name with `.tmp` appended), then a rename, so a failed write never
/// leaves a half-written file under the name.
///
/// # Errors
/// What the file system says.
pub fn write_atomic(path: &Path, text: &str) -> std::io::Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = std::path::PathBuf::from(tmp);
    std::fs::write(&tmp, text)?;
    std::fs::rename(&tmp, path)
}

/// A scene: the document the editor edits. Cloning it copies pointers
/// ([`ObjectList`]); an edit copies the one object it changes.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Scene {
    /// The objects, in drawing order.
    pub objects: ObjectList,
}

/// Why a scene could not be read or written.
#[derive(Debug)]
pub enum SceneError {
    /// The file could not be read or written.
    Io(std::io::Error),
    /// The text is not a scene of this format (or its data is invalid).
    Format(String),
}

impl std::fmt::Display for SceneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SceneError::Io(e) => write!(f, "file error: {e}"),
            SceneError::Format(m) => write!(f, "not a valid scene: {m}"),
        }
    }
}

impl std::error::Error for SceneError {}

#[derive(Serialize)]
struct SceneFile<'a> {
    format: &'a str,
    version: u32,
    scene: &'a Scene,
}

/// The first version this editor reads; older ones do not exist.
pub const OLDEST_VERSION: u32 = 1;

/// A file of version `from` brought to the current version, step by step
/// (each format change adds its step; version 1 is the current one, so
/// there is none yet).
fn migrate(scene: serde_json::Value, from: u32) -> Result<serde_json::Value, SceneError> {
    match from {
        VERSION => Ok(scene),
        v => Err(SceneError::Format(format!("no migration from version {v}"))),
    }
}

impl Scene {
    /// The scene as JSON text.
    pub fn to_json(&self) -> String {
        let file = SceneFile {
            format: FORMAT,
            version: VERSION,
            scene: self,
        };
        // Serializing plain data with finite floats cannot fail.
        serde_json::to_string_pretty(&file).unwrap_or_default()
    }

    /// A scene from JSON text. Every curve is validated as it is read.
    ///
    /// # Errors
    /// [`SceneError::Format`] for malformed JSON, another format, a version
    /// this editor does not read (files of older versions are migrated; a
    /// newer one is refused with a message saying so), or invalid curve data.
    pub fn from_json(text: &str) -> Result<Scene, SceneError> {
        let bad = |m: String| SceneError::Format(m);
        let mut file: serde_json::Value =
            serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
        let format = file.get("format").and_then(|f| f.as_str());
        if format != Some(FORMAT) {
            return Err(bad(match format {
                Some(f) => format!("unknown format {f:?}"),
                None => "no format field: not a scene file".into(),
            }));
        }
        let version = file
            .get("version")
            .and_then(|v| v.as_u64())
            .ok_or_else(|| bad("no version number".into()))?;
        if version > u64::from(VERSION) {
            return Err(bad(format!(
                "written by a newer casteljau (file version {version}; this one reads versions {OLDEST_VERSION} to {VERSION})"
            )));
        }
        if version < u64::from(OLDEST_VERSION) {
            return Err(bad(format!("unsupported version {version}")));
        }
        let scene = file
            .get_mut("scene")
            .map(serde_json::Value::take)
            .ok_or_else(|| bad("no scene".into()))?;
        let scene = migrate(scene, version as u32)?;
        serde_json::from_value(scene).map_err(|e| bad(e.to_string()))
    }

    /// Writes the scene atomically: a temporary file beside `path`, then a rename.
    ///
    /// # Errors
    /// [`SceneError::Io`].
    pub fn save(&self, path: &Path) -> Result<(), SceneError> {
        write_atomic(path, &self.to_json()).map_err(SceneError::Io)
    }

    /// Reads a scene file.
    ///
    /// # Errors
    /// [`SceneError::Io`] or [`SceneError::Format`].
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let text = std::fs::read_to_string(path).map_err(SceneError::Io)?;
        Scene::from_json(&text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Scene {
        Scene {
            objects: vec![SceneObject::Bezier {
                name: "cubic".into(),
                curve: BezierCurve::new(vec![
                    DVec2::ZERO,
                    DVec2::new(1.0, 2.0),
                    DVec2::new(3.0, 2.0),
                    DVec2::new(2.0, 0.0),
                ])
                .unwrap(),
            }]
            .into(),
        }
    }

    #[test]
    fn save_then_load_gives_an_equal_scene() {
        let dir = std::env::temp_dir().join(format!("casteljau-scene-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("scene.json");
        let scene = sample();
        scene.save(&path).unwrap();
        assert_eq!(Scene::load(&path).unwrap(), scene);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn corrupt_and_foreign_files_are_errors() {
        assert!(matches!(
            Scene::from_json("{not json"),
            Err(SceneError::Format(_))
        ));
        let foreign = r#"{"format":"other","version":1,"scene":{"objects":[]}}"#;
        assert!(matches!(
            Scene::from_json(foreign),
            Err(SceneError::Format(_))
        ));
        // An empty control polygon is rejected by the core's validation.
        let bad = r#"{"format":"casteljau-scene","version":1,"scene":{"objects":[
            {"kind":"bezier","name":"x","curve":{"points":[],"interval":[0.0,1.0]}}]}}"#;
        assert!(matches!(Scene::from_json(bad), Err(SceneError::Format(_))));
        let reversed = r#"{"format":"casteljau-scene","version":1,"scene":{"objects":[
            {"kind":"bezier","name":"x","curve":{"points":[[0.0,0.0]],"interval":[1.0,0.0]}}]}}"#;
        assert!(matches!(
            Scene::from_json(reversed),
            Err(SceneError::Format(_))
        ));
    }
}
