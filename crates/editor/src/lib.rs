//! The interactive editor of casteljau.
//!
//! This crate holds the editor's document model, apart from any UI: a
//! [`Scene`] of named curves that saves to and loads from JSON, validated on
//! the way in (a corrupt or foreign file is an error, never a half-read
//! scene) and written atomically on the desktop; and the [`Command`] enum of
//! every edit, applied through a [`History`] with undo and redo, which
//! refuses impossible edits with a message and leaves the scene unchanged;
//! and [`EditorApp`], the egui application over them (`cargo run --release
//! -p casteljau-editor`).

pub mod actions;
pub mod analysis;
pub mod app;
pub mod camera;
pub mod canvas;
pub mod command;
pub mod gallery;
pub mod inspector;
pub mod io;
pub mod knots_ui;
pub mod plots;
pub mod scene;
pub mod tools;
pub mod view;
pub mod viewport3d;

pub use app::EditorApp;
pub use command::{Command, History, Refused, apply};
pub use scene::{Scene, SceneError, SceneObject};
