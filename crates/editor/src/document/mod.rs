//! The document: a [`Scene`] of named objects as plain serde data wrapping
//! the core's types, the [`Command`]s that edit it and the [`History`] that
//! undoes them. Nothing here knows about egui; the views and tools above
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
pub mod gallery;
pub mod history;
pub mod kind;
pub mod kinds;
pub mod objects;
pub mod scene;

pub use command::{Command, JoinKind, Refused, apply};
pub use history::{History, HistoryLimits};
pub use kind::ObjectKind;
pub use kinds::{BSplineObject, BezierObject, NurbsObject, SceneObject, SplineObject};
pub use scene::{Scene, SceneError};
