//! The interactive editor of casteljau.
//!
//! Its modules are layered, each depending only on those below it:
//!
//! - [`document`]: the model, apart from any UI. A [`Scene`] of named
//!   objects that saves to and loads from JSON, validated on the way in (a
//!   corrupt or foreign file is an error, never a half-read scene; files
//!   carry a version, older ones are migrated, newer ones are refused with
//!   a message) and written atomically on the desktop. Every kind of object
//!   implements one trait, [`ObjectKind`] (its handles, curve, 3D shape, knots,
//!   weights and edits), in its own module under [`document::kinds`]. The
//!   objects are shared ([`document::objects::ObjectList`]: each in an
//!   `Arc` with a stable id and a revision), so that copying a scene copies
//!   pointers and an edit copies the one object it changes. The [`Command`]
//!   enum holds every edit, applied through a [`History`] with undo and redo
//!   (bounded in steps and memory; a drag coalesces into one step), which
//!   refuses impossible edits with a message and leaves the scene unchanged.
//! - [`session`]: the editor's state apart from its window: the
//!   [`document::Document`], the [`session::Selection`], the 2D view, the
//!   overlays, and what the panels remember between frames.
//! - [`draw`] and the panel widgets: colours, screen polylines through the
//!   core's adaptive flattening, ruler geometry.
//! - [`tools`]: the canvas tools as types ([`tools::CanvasTool`]: the Select
//!   tool and the pens) and one module per kind of object with its
//!   inspector panel and canvas overlays.
//! - the views: the 2D [`canvas`], the knot rulers ([`knots_ui`]), the
//!   [`plots`], the [`inspector`], the [`viewport3d`] with its own wgpu
//!   pipeline (curves, and surfaces shaded, colour-mapped or striped with
//!   their scaffolding), a surface's parameter domain ([`domain_view`],
//!   with the trim editor of [`trim_ui`]; a triangle for a triangular
//!   patch) linked to it, and the plane of scattered data ([`sites_view`]);
//!   [`dispatch`]: what the named actions of the [`actions`] table do.
//! - [`EditorApp`], the egui application over them (`cargo run --release
//!   -p casteljau-editor`): the layout, menus, shortcuts, command palette,
//!   status bar and the active tool.
//!
//! A test (`tests/layers.rs`) keeps the layers: no module cycles, nothing
//! depends on the application, the document names no UI.
//!
//! The document model works without any UI:
//!
//! ```
//! use casteljau_editor::{Command, History, Scene, document::gallery::gallery};
//!
//! let mut scene = gallery();
//! let mut history = History::default();
//! history.execute(&mut scene, &Command::InsertKnot { object: 1, dir: casteljau::surface::Direction::U, knot: 2.5 })?;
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
pub mod domain_view;
pub mod draw;
pub(crate) mod fields;
pub mod files;
pub mod inspector;
pub mod io;
pub mod knots_ui;
pub mod loft_ui;
pub mod mesh_view;
pub mod plots;
pub mod render_ui;
pub mod session;
pub mod sites_view;
pub mod tools;
pub mod trim_ui;
pub mod view;
pub mod viewport3d;
pub(crate) mod widgets;

pub use app::EditorApp;
pub use document::{Command, History, ObjectKind, Refused, Scene, SceneError, SceneObject, apply};
