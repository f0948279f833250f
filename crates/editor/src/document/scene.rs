//! The scene document: named objects wrapping core types, as plain serde data.

use std::path::Path;

use serde::{Deserialize, Serialize};

pub use crate::document::kinds::SceneObject;
pub use crate::document::objects::ObjectList;

/// The file format's identifier, written into every scene file.
pub const FORMAT: &str = "casteljau-scene";
/// The version of the file format.
pub const VERSION: u32 = 2;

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
/// (each format change adds its step). Version 2 added surfaces: a version
/// 1 scene is a version 2 scene without them.
fn migrate(scene: serde_json::Value, from: u32) -> Result<serde_json::Value, SceneError> {
    match from {
        1 => migrate(scene, 2),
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
    use crate::document::kinds::BezierObject;
    use casteljau::BezierCurve;
    use casteljau::glam::DVec2;

    fn sample() -> Scene {
        Scene {
            objects: vec![
                BezierObject::new(
                    "cubic",
                    BezierCurve::new(vec![
                        DVec2::ZERO,
                        DVec2::new(1.0, 2.0),
                        DVec2::new(3.0, 2.0),
                        DVec2::new(2.0, 0.0),
                    ])
                    .unwrap(),
                )
                .into(),
            ]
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
