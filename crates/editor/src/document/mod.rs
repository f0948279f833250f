//! The document: a [`Scene`] of named objects as plain serde data wrapping
//! the core's types, the [`Command`]s that edit it and the [`History`] that
//! undoes them. Nothing here knows about the user interface; the views and tools above
//! read the document and send it commands.
//!
//! - [`kind`]: the [`ObjectKind`] trait, what any kind of object says about
//!   itself and the edits it takes; [`kinds`]: one module per kind and the
//!   [`SceneObject`] that lists them.
//! - [`objects`]: the shared object list (objects in `Arc`s with ids and
//!   revisions, so copies and caches share what an edit did not touch).
//! - [`scene`]: the scene and its versioned file format.
//! - [`command`] and [`history`]: edits, refusals, undo and redo.
//! - [`gallery`]: the scenes the editor opens with.

pub mod command;
pub mod construct;
pub mod gallery;
pub mod history;
pub mod kind;
pub mod kinds;
pub mod objects;
pub mod scene;
pub mod surface_join;

pub use command::{Command, JoinKind, Refused, apply};
pub use history::{History, HistoryLimits};
pub use kind::ObjectKind;
pub use kinds::surface::TrimLoop;
pub use kinds::{
    BSplineObject, BezierObject, GregoryObject, HierarchicalObject, InterpolatingObject,
    MeshObject, NurbsObject, ScatteredObject, SceneObject, SplineObject, SurfaceObject,
    TriangularObject,
};
use objects::ObjectList;
pub use scene::{Scene, SceneError};

/// The document being edited: the scene, its undo history and the file it
/// is saved to.
#[derive(Clone, Debug)]
pub struct Document {
    /// The scene.
    pub scene: Scene,
    /// Undo and redo of the scene's edits.
    pub history: History,
    /// The file the document is saved to (empty for a new document: Save
    /// asks where).
    pub path: String,
}

impl Document {
    /// A document on `scene`, with no history, saved to `path`.
    pub fn new(scene: Scene, path: impl Into<String>) -> Self {
        Document {
            scene,
            history: History::default(),
            path: path.into(),
        }
    }

    /// The name of the document's file (`untitled.json` for a new one).
    pub fn file_name(&self) -> String {
        std::path::Path::new(&self.path).file_name().map_or_else(
            || "untitled.json".into(),
            |n| n.to_string_lossy().into_owned(),
        )
    }

    /// The objects of the scene.
    pub fn objects(&self) -> &ObjectList {
        &self.scene.objects
    }

    /// Applies `cmd` as one undo step.
    ///
    /// # Errors
    /// [`Refused`]: the scene is left as it was.
    pub fn execute(&mut self, cmd: &Command) -> Result<(), Refused> {
        self.history.execute(&mut self.scene, cmd)
    }

    /// Replaces the whole scene, as one undo step.
    pub fn replace(&mut self, scene: Scene) {
        let before = std::mem::replace(&mut self.scene, scene);
        self.history.record(before, &self.scene);
    }

    /// Undoes the last step; false if there is none.
    pub fn undo(&mut self) -> bool {
        self.history.undo(&mut self.scene)
    }

    /// Redoes the last undone step; false if there is none.
    pub fn redo(&mut self) -> bool {
        self.history.redo(&mut self.scene)
    }

    /// Begins a gesture: the edits until [`Document::end_gesture`] are one
    /// undo step.
    pub fn begin_gesture(&mut self) {
        self.history.begin_gesture(&self.scene);
    }

    /// One frame of a gesture.
    ///
    /// # Errors
    /// [`Refused`]: the scene is left as it was (the gesture goes on).
    pub fn gesture_step(&mut self, cmd: &Command) -> Result<(), Refused> {
        self.history.gesture_step(&mut self.scene, cmd)
    }

    /// Ends the gesture; whether it changed the scene.
    pub fn end_gesture(&mut self) -> bool {
        self.history.end_gesture(&self.scene)
    }
}
