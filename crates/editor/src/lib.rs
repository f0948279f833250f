//! The interactive editor of casteljau.
//!
//! This crate holds the editor's document model, apart from any UI: a
//! [`Scene`] of named curves that saves to and loads from JSON, validated on
//! the way in (a corrupt or foreign file is an error, never a half-read
//! scene; files carry a version, older ones are migrated, newer ones are
//! refused with a message) and written atomically on the desktop. Its
//! objects are shared ([`objects::ObjectList`]: each in an `Arc` with a
//! stable id and a revision), so that copying a scene copies pointers and
//! an edit copies the one object it changes. The [`Command`] enum holds
//! every edit, applied through a [`History`] with undo and redo (bounded in
//! steps and memory; a drag coalesces into one step), which refuses
//! impossible edits with a message and leaves the scene unchanged;
//! and [`EditorApp`], the egui application over them (`cargo run --release
//! -p casteljau-editor`), with its views: the 2D [`canvas`], the knot
//! ruler ([`knots_ui`]) and [`plots`], the [`viewport3d`] with its own wgpu
//! pipeline, one [`tools`] module per kind of curve, and the [`actions`]
//! table behind the menus, shortcuts, command palette and help.
//!
//! The document model works without any UI:
//!
//! ```
//! use casteljau_editor::{Command, History, Scene, document::gallery::gallery};
//!
//! let mut scene = gallery();
//! let mut history = History::default();
//! history.execute(&mut scene, &Command::InsertKnot { object: 1, knot: 2.5 })?;
//! // an impossible edit is refused with a message, and changes nothing
//! let before = scene.clone();
//! let refused = history.execute(&mut scene, &Command::SetWeight { object: 2, index: 0, weight: 0.0 });
//! assert!(refused.is_err() && scene == before);
//! // undo, and the JSON round trip
//! assert!(history.undo(&mut scene));
//! assert_eq!(scene, gallery());
//! assert_eq!(Scene::from_json(&scene.to_json())?, scene);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod actions;
pub mod analysis;
pub mod app;
pub mod camera;
pub mod canvas;
pub mod dispatch;
pub mod document;
pub mod draw;
pub(crate) mod fields;
pub mod inspector;
pub mod io;
pub mod knots_ui;
pub mod plots;
pub mod session;
pub mod tools;
pub mod view;
pub mod viewport3d;
pub(crate) mod widgets;

pub use app::EditorApp;
pub use document::{Command, History, ObjectKind, Refused, Scene, SceneError, SceneObject, apply};
