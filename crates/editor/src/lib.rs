//! The interactive editor of casteljau.
//!
//! This crate holds the editor's document model, apart from any UI: a
//! [`Scene`] of named curves that saves to and loads from JSON, validated on
//! the way in (a corrupt or foreign file is an error, never a half-read
//! scene) and written atomically on the desktop.

pub mod scene;

pub use scene::{Scene, SceneError, SceneObject};
