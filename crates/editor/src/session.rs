//! The editor's state apart from its window ([`Session`]): the document,
//! the selection, the 2D view and its overlays, the tools, and what the
//! panels remember between frames, with the edits every panel and tool
//! goes through ([`Session::execute`], the gesture methods, undo, redo).

use casteljau::curve::bspline::Parametrization;
use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::Direction;
use egui::{Pos2, Rect};

use crate::document::gallery::gallery;
use crate::document::{Command, Document, Scene, SceneObject};
use crate::files::{FileDialogs, Recent, Scripted};
use crate::view::View;
use crate::viewport3d::Viewport3d;

/// What a click in the domain view does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DomainTool {
    /// Pick `(u, v)`; drag a trim loop's point.
    #[default]
    Pick,
    /// Add a point to the outer trim loop being drawn.
    Outer,
    /// Add a point to the hole being drawn.
    Hole,
    /// Split the surface at the clicked `(u, v)`.
    Split,
}

/// The trim loop being drawn in the domain view and the trim switches.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TrimDraft {
    /// What a click does.
    pub tool: DomainTool,
    /// Whether the new loop is a closed spline.
    pub spline: bool,
    /// Its points so far.
    pub points: Vec<DVec2>,
    /// Show the ray-parity test of the picked point.
    pub parity: bool,
    /// The surface the points were drawn on (another one starts afresh).
    pub object: Option<crate::document::objects::ObjectId>,
}

/// The sections picked for a loft and its settings.
#[derive(Clone, Debug, PartialEq)]
pub struct LoftDraft {
    /// Whether the window is shown.
    pub open: bool,
    /// The curves picked, in the surface's order.
    pub sections: Vec<crate::document::objects::ObjectId>,
    /// The distance between the planes of consecutive planar sections.
    pub spacing: f64,
    /// The degree across the sections (lowered to their number less one).
    pub degree: usize,
    /// Why the last loft was refused.
    pub error: Option<String>,
}

impl Default for LoftDraft {
    fn default() -> Self {
        LoftDraft {
            open: false,
            sections: Vec::new(),
            spacing: 2.0,
            degree: 3,
            error: None,
        }
    }
}

/// The de Casteljau scaffolding of a surface at the picked `(u, v)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ScaffoldOptions {
    /// Whether it is shown.
    pub on: bool,
    /// Which scheme.
    pub scheme: crate::viewport3d::scaffold::Scheme,
    /// How many of its steps are shown.
    pub steps: usize,
}

impl Default for ScaffoldOptions {
    fn default() -> Self {
        ScaffoldOptions {
            on: false,
            scheme: crate::viewport3d::scaffold::Scheme::TensorU,
            steps: usize::MAX,
        }
    }
}

/// A knot removal refused for its tolerance, offered again with the
/// tolerance that removes the knot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RemovalOffer {
    /// The object.
    pub object: crate::document::objects::ObjectId,
    /// The parameter of the knot.
    pub dir: casteljau::surface::Direction,
    /// The knot.
    pub knot: f64,
    /// The tolerance that removes it.
    pub tol: f64,
}

/// A file operation only the browser can do, left for the web shell.
#[derive(Clone, Debug, PartialEq)]
pub enum WebRequest {
    /// Offer `text` as a download named `name`.
    Download {
        /// The file name.
        name: String,
        /// The contents.
        text: String,
    },
    /// Ask the user for a scene file to open.
    Upload,
    /// Ask the user for a mesh file to import.
    UploadMesh,
}

/// What a drag on the 2D canvas moves.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Grab {
    /// Control point `index` of object `object`.
    Point { object: usize, index: usize },
    /// Its weight (a NURBS point dragged with Alt held).
    Weight { object: usize, index: usize },
    /// Knot `index` of object `object` on the knot ruler.
    Knot {
        object: usize,
        dir: Direction,
        index: usize,
    },
}

/// An interactive edit in progress: what is grabbed (the edits coalesce
/// into one undo step in [`crate::document::History`]).
#[derive(Clone, Debug)]
pub(crate) struct Gesture {
    pub(crate) grab: Grab,
    /// The last refusal during the gesture (the edit stopped there).
    pub(crate) refused: Option<String>,
}

/// The shape of an object before a change of its control points: its
/// control polygon, and, when the change moved the curve, the curve.
#[derive(Clone, Debug)]
pub(crate) struct Ghost {
    pub(crate) object: usize,
    pub(crate) polygon: Vec<casteljau::glam::DVec2>,
    pub(crate) curve: Option<Vec<casteljau::glam::DVec2>>,
    /// A surface's control net, as polylines.
    pub(crate) net3: Vec<Vec<casteljau::glam::DVec3>>,
}

/// What the canvas shows besides the curves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overlays {
    /// The de Casteljau / de Boor construction at `t`.
    pub construction: bool,
    /// Blossom mode: the de Casteljau levels at distinct arguments.
    pub blossom: bool,
    /// The convex hull of the control polygon.
    pub hull: bool,
    /// The local convex hull of the active B-spline span.
    pub local_hull: bool,
    /// The Bézier points of every B-spline segment.
    pub bezier_points: bool,
    /// The curvature comb.
    pub comb: bool,
    /// The length of the comb's teeth per unit of curvature.
    pub comb_scale: f64,
    /// The osculating circle and Frenet frame at `t`.
    pub osculating: bool,
    /// Snap dragged points to the grid.
    pub snap: bool,
}

impl Default for Overlays {
    fn default() -> Self {
        Overlays {
            construction: true,
            blossom: false,
            hull: false,
            local_hull: false,
            bezier_points: false,
            comb: false,
            comb_scale: 1.5,
            osculating: false,
            snap: false,
        }
    }
}

/// Options of the pens.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PenOptions {
    /// Parameters of the data points (interpolation, fitting, Catmull-Rom).
    pub parametrization: Parametrization,
    /// The number of control points of a least-squares fit.
    pub fit_controls: usize,
    /// The middle weight of a conic (`< 1` ellipse, `1` parabola, `> 1` hyperbola).
    pub conic_weight: f64,
}

impl Default for PenOptions {
    fn default() -> Self {
        PenOptions {
            parametrization: Parametrization::Centripetal,
            fit_controls: 6,
            conic_weight: 0.7,
        }
    }
}

/// Data points with their parameters, kept to show an interpolation or a
/// fit: the ticks at the parameters and the residual vectors.
#[derive(Clone, Debug, PartialEq)]
pub struct DataFit {
    /// The object made from the data.
    pub object: usize,
    /// The data points.
    pub points: Vec<DVec2>,
    /// Their parameters.
    pub params: Vec<f64>,
}

/// How the session reaches files: the dialogs that choose them and the
/// list of recent scene files.
pub struct Files {
    /// The dialogs.
    pub dialogs: Box<dyn FileDialogs>,
    /// The recent scene files.
    pub recent: Recent,
}

impl Files {
    /// No dialogs (every question is cancelled) and recent files in memory:
    /// for tests, scripts and the browser.
    pub fn offline() -> Self {
        Files {
            dialogs: Box::new(Scripted::default()),
            recent: Recent::in_memory(),
        }
    }

    /// The operating system's dialogs and the user's recent files.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn native() -> Self {
        Files {
            dialogs: Box::new(crate::files::Native),
            recent: Recent::for_user(),
        }
    }
}

impl std::fmt::Debug for Files {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Files")
            .field("recent", &self.recent)
            .finish()
    }
}

/// What is selected: an object, and in it a control point, a knot and a
/// join (each an index; the point and knot are cleared when the object
/// changes under them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Selection {
    /// The selected object.
    pub object: Option<usize>,
    /// The selected control point of the selected object.
    pub point: Option<usize>,
    /// The selected knot of the selected object: its parameter (`U` for a
    /// curve) and its index into that knot vector.
    pub knot: Option<(Direction, usize)>,
    /// The join of a Bézier spline the join inspector works on.
    pub join: usize,
}

/// The editor's state apart from its window: the document, the
/// selection, the view, the tools and what the panels remember between
/// frames. The panels and tools read and change it; the application
/// (the editor application) lays them out around it and holds the active
/// canvas tool.
pub struct Session {
    /// The file dialogs and the recent files (on the desktop).
    pub files: Files,
    /// The document: the scene, its undo history and its file.
    pub doc: Document,
    /// What is selected.
    pub selection: Selection,
    pub(crate) view: View,
    pub(crate) canvas: Rect,
    pub(crate) rulers: [Rect; 2],
    pub(crate) gesture: Option<Gesture>,
    /// The construction parameter (de Casteljau, de Boor), local in `[0, 1]`.
    pub t: f64,
    /// The picked point `(u, v)` of a surface, local in `[0, 1]²` (its
    /// scaffolding, isoparametric lines and local hull are drawn there).
    pub surface_uv: [f64; 2],
    /// The surface point under the pointer in the last frame, in the
    /// selected surface's parameters (from the domain view or the 3D view).
    pub hover_uv: Option<DVec2>,
    /// What dragging a point of a surface's net moves.
    pub net_drag: crate::viewport3d::NetDrag,
    /// The de Casteljau scaffolding of the selected surface.
    pub scaffold: ScaffoldOptions,
    /// The surface the join inspector compares the selected one with.
    pub join_surface: Option<crate::document::objects::ObjectId>,
    /// The trim loop being drawn and the trim switches.
    pub trim_draft: TrimDraft,
    /// The curves picked for a loft and its settings.
    pub loft: LoftDraft,
    /// The ray-traced render window.
    pub render: crate::viewport3d::render::RenderView,
    /// The side of a new hierarchical level's region, as a fraction of the
    /// domain.
    pub level_size: f64,
    /// A click on a triangular patch (in 3D or in its domain) splits it
    /// there.
    pub click_split: bool,
    /// A click on the floor `z = 0` of the 3D view adds a data point to
    /// the selected scattered data.
    pub add_sites: bool,
    /// The site being dragged in the plane view of scattered data, and the
    /// view's map at the start of the drag.
    pub(crate) site_drag: Option<(usize, View)>,
    /// The k of the k-neighbourhood shown round a picked mesh vertex.
    pub k_ring: usize,
    /// Clicks on the edges of the selected mesh tag and untag creases.
    pub tag_creases: bool,
    /// The picked edge of the selected mesh (its stencil is shown).
    pub mesh_edge: Option<[u32; 2]>,
    /// The trim point being dragged: its loop and index.
    pub(crate) trim_drag: Option<(usize, usize)>,
    /// Scroll the object list to the selected object at the next frame
    /// (it was selected elsewhere: in 3D, by a new object).
    pub(crate) scroll_to_selection: bool,
    /// The point under the pointer in the domain view in the last frame.
    pub(crate) hover_uv_domain: Option<DVec2>,
    /// The domain view's rectangle in the last frame.
    pub(crate) domain_rect: Rect,
    /// The blossom arguments, local in `[0, 1]`, one per level (blossom mode).
    pub blossom_args: Vec<f64>,
    /// What the canvas shows.
    pub overlays: Overlays,
    /// The 3D view.
    pub viewport: Viewport3d,
    /// The polygon before the last degree change (shown with the new one).
    pub(crate) ghost: Option<Ghost>,
    /// The hovered basis function (knot-ruler plot) or control point.
    pub(crate) hover_basis: Option<usize>,
    /// The arc length of the inspected object, keyed by its revision.
    pub(crate) length_cache: Option<(crate::document::objects::Revision, Option<f64>)>,
    /// The scene point under the pointer on the canvas.
    pub(crate) hover_scene: Option<casteljau::glam::DVec2>,
    /// The name being typed for an object (committed on Enter or when the
    /// field loses focus).
    pub(crate) name_edit: Option<(crate::document::objects::ObjectId, String)>,
    /// The tolerance of knot removal.
    pub knot_tolerance: f64,
    /// A knot removal refused for its tolerance: the object, the knot and
    /// the tolerance that removes it (offered in the inspector).
    pub(crate) removal_offer: Option<RemovalOffer>,
    /// Show Boehm's insertion of a knot at `t` on the canvas.
    pub boehm_preview: bool,
    /// The step of Boehm's insertion shown (0: all of them).
    pub boehm_step: usize,
    /// The data of the last interpolation or fit (ticks and residuals).
    pub data_fit: Option<DataFit>,
    /// A browser file operation for the web shell to carry out.
    pub web_request: Option<WebRequest>,
    /// Sweep `t` back and forth.
    pub animate: bool,
    pub(crate) animate_dir: f64,
    /// The tension of a cubic (chapter §6.11): previewed, applied on demand.
    pub tension: f64,
    /// Show the frame time in the status bar.
    pub show_frame_time: bool,
    /// The last message for the status bar.
    pub status: String,
    /// The shape parameters β1, β2 of G1 / G2 joins.
    pub beta: (f64, f64),
    /// Options of the pen tools.
    pub pen_options: PenOptions,
}

impl Default for Session {
    fn default() -> Self {
        Self::new()
    }
}

impl Session {
    /// The session on the gallery scene.
    pub fn new() -> Self {
        Session {
            doc: Document::new(gallery(), ""),
            selection: Selection {
                object: Some(0),
                ..Selection::default()
            },
            view: View::default(),
            canvas: Rect::NOTHING,
            rulers: [Rect::NOTHING; 2],
            gesture: None,
            t: 0.4,
            surface_uv: [0.4, 0.6],
            hover_uv: None,
            net_drag: crate::viewport3d::NetDrag::Point,
            scaffold: ScaffoldOptions::default(),
            join_surface: None,
            trim_draft: TrimDraft::default(),
            loft: LoftDraft::default(),
            render: crate::viewport3d::render::RenderView::default(),
            level_size: 0.6,
            click_split: false,
            add_sites: false,
            site_drag: None,
            k_ring: 1,
            tag_creases: false,
            mesh_edge: None,
            trim_drag: None,
            scroll_to_selection: false,
            hover_uv_domain: None,
            domain_rect: Rect::NOTHING,
            blossom_args: vec![0.2, 0.5, 0.8],
            overlays: Overlays::default(),
            viewport: Viewport3d::default(),
            ghost: None,
            hover_basis: None,
            name_edit: None,
            knot_tolerance: 1e-6,
            removal_offer: None,
            hover_scene: None,
            length_cache: None,
            boehm_preview: false,
            boehm_step: 0,
            show_frame_time: true,
            animate: false,
            animate_dir: 1.0,
            tension: 3.0,
            data_fit: None,
            web_request: None,
            files: Files::offline(),
            status: "Drag a control point; Ctrl+P opens the command palette, F1 the help.".into(),
            beta: (1.0, 0.0),
            pen_options: PenOptions::default(),
        }
    }

    /// Installs the 3D view's wgpu pipeline into egui's renderer.
    pub fn init_gpu(&mut self, render_state: &eframe::egui_wgpu::RenderState) {
        crate::viewport3d::gpu::Gpu::install(render_state);
        self.viewport.gpu = true;
    }

    /// Executes a command, reporting a refusal in the status bar.
    pub fn execute(&mut self, cmd: Command) {
        let ghost = match &cmd {
            Command::ElevateDegree { object }
            | Command::ReduceDegree { object, .. }
            | Command::RefineMidpoints { object }
            | Command::InsertKnot { object, .. } => Some(*object),
            _ => None,
        };
        // a reduction changes the curve: the old one is kept to be drawn
        // dashed, and the bound of the change is reported
        let reduced = match &cmd {
            Command::ReduceDegree { object, keep_ends } => self
                .doc
                .scene
                .objects
                .get(*object)
                .and_then(|o| o.reduction_error(*keep_ends))
                .map(|e| (e, *keep_ends)),
            _ => None,
        };
        let before = ghost.and_then(|o| {
            self.doc.scene.objects.get(o).map(|x| Ghost {
                object: o,
                polygon: crate::draw::handles(x),
                curve: reduced.and(x.curve2()).and_then(|c| {
                    let b = c.control_box();
                    c.flatten(1e-3 * (1.0 + (b.max - b.min).length())).ok()
                }),
                net3: match x.surface() {
                    Some(_) => x.shape3().net,
                    None => Vec::new(),
                },
            })
        });
        match self.doc.execute(&cmd) {
            Ok(()) => {
                self.status = match reduced {
                    Some((error, true)) => format!(
                        "degree reduced with the end points kept: the curve moves by up to {error:.2e} (old curve dashed)"
                    ),
                    Some((error, false)) => format!(
                        "degree reduced: the curve moves by up to {error:.2e}, its end points too (old curve dashed); \"Reduce degree, keeping the ends\" keeps them"
                    ),
                    None => describe(&cmd),
                };
                if before.is_some() {
                    self.ghost = before;
                }
                // a new object is the one the user means to work on next
                let added: &[SceneObject] = match &cmd {
                    Command::AddObject(o) => std::slice::from_ref(o),
                    Command::AddObjects(all) => all,
                    _ => &[],
                };
                if !added.is_empty() {
                    let n = self.doc.scene.objects.len();
                    self.selection.object = n.checked_sub(added.len());
                    self.selection.point = None;
                    self.scroll_to_selection = true;
                    // and in space it is brought into view
                    if added.iter().any(|o| !o.points3().is_empty()) {
                        self.viewport.frame_scene(&self.doc.scene);
                    }
                }
            }
            Err(e) => {
                self.status = format!("refused: {e}");
                // a knot that a larger tolerance removes: offer it
                if let Command::RemoveKnot {
                    object,
                    dir,
                    knot,
                    tol,
                } = cmd
                    && let Some(needed) = crate::document::command::tolerance_to_remove(
                        &self.doc.scene,
                        object,
                        dir,
                        knot,
                    )
                    && needed > tol
                {
                    self.removal_offer = Some(RemovalOffer {
                        object: self.doc.scene.objects.id(object),
                        dir,
                        knot,
                        tol: needed,
                    });
                }
            }
        }
        self.clamp_selection();
    }

    pub(crate) fn clamp_selection(&mut self) {
        if let Some(s) = self.selection.object
            && s >= self.doc.scene.objects.len()
        {
            self.selection.object = self.doc.scene.objects.len().checked_sub(1);
        }
        let n = self
            .selection
            .object
            .map(|s| {
                // the handles on the canvas, or in space
                let o = &self.doc.scene.objects[s];
                crate::draw::handles(o).len().max(o.points3().len())
            })
            .unwrap_or(0);
        if self.selection.point.is_some_and(|p| p >= n) {
            self.selection.point = None;
        }
        self.selection.knot = None;
    }

    /// Whether a drag is in progress (the scene is a preview until it ends).
    pub fn is_gesture_active(&self) -> bool {
        self.gesture.is_some() || self.doc.history.in_gesture()
    }

    /// Sets the scene file of Save and Open.
    pub fn set_path(&mut self, path: &str) {
        path.clone_into(&mut self.doc.path);
    }

    /// Starts a gesture on `grab`.
    pub(crate) fn begin(&mut self, grab: Grab) {
        self.doc.begin_gesture();
        self.gesture = Some(Gesture {
            grab,
            refused: None,
        });
    }

    /// Shows the effect of `cmd` during a gesture (no undo step yet).
    pub(crate) fn preview(&mut self, cmd: &Command) {
        match self.doc.gesture_step(cmd) {
            Ok(()) => {}
            Err(e) => {
                self.status = format!("refused: {e}");
                if let Some(g) = self.gesture.as_mut() {
                    g.refused = Some(e.to_string());
                }
            }
        }
    }

    /// Ends the gesture: one undo step if the scene changed.
    pub(crate) fn finish(&mut self, what: &str) {
        if let Some(g) = self.gesture.take() {
            let changed = self.doc.end_gesture();
            self.status = match (changed, g.refused) {
                (true, None) => what.to_owned(),
                (true, Some(r)) => format!("{what}, as far as allowed (refused beyond: {r})"),
                (false, Some(r)) => format!("refused: {r}"),
                (false, None) => return,
            };
        }
    }

    /// Replaces the whole scene (one undo step).
    pub fn replace_scene(&mut self, scene: Scene, what: &str) {
        self.doc.replace(scene);
        self.selection.object = (!self.doc.scene.objects.is_empty()).then_some(0);
        self.clamp_selection();
        self.status = what.to_owned();
    }

    /// Undoes the last edit.
    pub fn undo(&mut self) {
        self.status = if self.doc.undo() {
            "undone".into()
        } else {
            "nothing to undo".into()
        };
        self.ghost = None;
        self.clamp_selection();
    }

    /// Redoes the last undone edit.
    pub fn redo(&mut self) {
        self.status = if self.doc.redo() {
            "redone".into()
        } else {
            "nothing to redo".into()
        };
        self.ghost = None;
        self.clamp_selection();
    }

    /// The screen position of control point `index` of object `object` in
    /// the last frame: on the 2D canvas for planar curves, in the 3D view
    /// for space curves.
    pub fn handle_screen_pos(&self, object: usize, index: usize) -> Option<Pos2> {
        self.handle_screen_positions(object)
            .get(index)
            .copied()
            .flatten()
    }

    /// The screen positions of every control point of object `object` in
    /// the last frame: on the canvas, or in the 3D view for space curves
    /// (`None` for a point behind the 3D camera).
    pub fn handle_screen_positions(&self, object: usize) -> Vec<Option<Pos2>> {
        let Some(o) = self.doc.scene.objects.get(object) else {
            return Vec::new();
        };
        if !o.points3().is_empty() {
            return self
                .viewport
                .handle_screen_positions(&self.doc.scene, object);
        }
        crate::draw::handles(o)
            .iter()
            .map(|p| Some(self.view.to_screen(self.canvas, *p)))
            .collect()
    }

    /// The basis function hovered in the basis plot in the last frame (its
    /// control point is marked on the canvas).
    pub fn hover_basis(&self) -> Option<usize> {
        self.hover_basis
    }

    /// The domain view's rectangle on the screen in the last frame.
    pub fn domain_screen_rect(&self) -> Rect {
        self.domain_rect
    }

    /// The selected object, if it lives in space only (a surface, or
    /// scattered data): the 3D view takes the centre for it, and its plane
    /// of parameters (or of sites) is shown beside.
    pub fn selected_in_space(&self) -> Option<usize> {
        self.selected_surface()
            .or(self.selection.object.filter(|i| {
                matches!(
                    self.doc.scene.objects.get(*i),
                    Some(SceneObject::Scattered(_) | SceneObject::Mesh(_))
                )
            }))
    }

    /// The selected object, if it is a surface.
    pub fn selected_surface(&self) -> Option<usize> {
        self.selection.object.filter(|i| {
            self.doc
                .scene
                .objects
                .get(*i)
                .is_some_and(|o| o.param_surface().is_some())
        })
    }

    /// What the 3D view shows of the session: the selection, the slider's
    /// parameter, the probe on the selected surface (the point under the
    /// pointer, else the picked one) and the net before the last
    /// refinement.
    pub fn frame3d(&self) -> crate::viewport3d::Frame3d {
        let surface = self
            .selected_surface()
            .and_then(|i| self.doc.scene.objects[i].param_surface());
        let probe = surface.map(|s| {
            let (du, dv) = s.domain();
            self.hover_uv.unwrap_or(DVec2::new(
                du.global(self.surface_uv[0]),
                dv.global(self.surface_uv[1]),
            ))
        });
        let triangular = self
            .selected_surface()
            .is_some_and(|i| self.doc.scene.objects[i].triangular());
        let probe = probe.map(|p| {
            if triangular {
                crate::document::kinds::triangular::into_triangle(p)
            } else {
                p
            }
        });
        let ghost_net = self
            .ghost
            .as_ref()
            .filter(|g| self.selection.object == Some(g.object))
            .map(|g| g.net3.clone())
            .unwrap_or_default();
        crate::viewport3d::Frame3d {
            selected: self.selection.object,
            t: self.t,
            probe,
            ghost_net,
            marks: self.selection_marks(),
            mark_dots: self.ring_dots(),
            labels: self.stencil_labels(),
            net_drag: self.net_drag,
            scaffold: surface.filter(|_| self.scaffold.on).map(|s| {
                let (du, dv) = s.domain();
                let at = DVec2::new(du.global(self.surface_uv[0]), dv.global(self.surface_uv[1]));
                (self.scaffold.scheme, self.scaffold.steps, at)
            }),
        }
    }

    /// Splits triangular patch `object` at parameters `uv` (1-to-3, or
    /// 1-to-2 snapped onto a near edge), and leaves the click-to-split mode.
    pub(crate) fn split_triangle_at(&mut self, object: usize, uv: DVec2) {
        self.click_split = false;
        self.execute(Command::SplitSurface { object, at: uv });
    }

    /// What a click in the 3D view does beyond selecting: splits the
    /// selected triangular patch where it was clicked (in click-to-split
    /// mode), or adds a data point to the selected scattered data where the
    /// click meets the floor (in add-points mode).
    pub(crate) fn click3(
        &mut self,
        surface: Option<(usize, DVec2)>,
        floor: Option<DVec2>,
        at: Option<Pos2>,
    ) {
        let selected = self.selection.object;
        if let Some(pos) = at
            && self.click_mesh_edge(pos)
        {
            return;
        }
        if self.click_split
            && let Some((object, uv)) = surface
            && selected == Some(object)
            && self.doc.scene.objects[object].triangular()
        {
            self.surface_uv = [uv.x, uv.y];
            self.split_triangle_at(object, uv);
            return;
        }
        if self.add_sites
            && let Some(at) = floor
            && let Some(object) = selected
            && let Some(SceneObject::Scattered(o)) = self.doc.scene.objects.get(object)
        {
            let index = o.points().len();
            self.execute(Command::InsertPoint { object, index, at });
            self.selection.point = Some(index);
        }
    }

    /// A click at `pos` in the 3D view on an edge of the selected mesh:
    /// tags or untags it as a crease (in crease mode), else picks it for
    /// its stencil. Whether an edge was hit.
    fn click_mesh_edge(&mut self, pos: Pos2) -> bool {
        let Some(object) = self.selection.object else {
            return false;
        };
        let Some(SceneObject::Mesh(o)) = self.doc.scene.objects.get(object) else {
            return false;
        };
        let Ok(h) = &o.derived().halfedge else {
            return false;
        };
        let p = h.positions();
        let edges: Vec<[u32; 2]> = (0..h.halfedge_count() as u32)
            .map(casteljau::mesh::HalfedgeId)
            .filter(|e| *e < h.twin(*e))
            .map(|e| [h.from(e).0, h.to(e).0])
            .collect();
        let segments: Vec<[DVec3; 2]> = edges
            .iter()
            .map(|[a, b]| [p[*a as usize], p[*b as usize]])
            .collect();
        let Some(k) = self.viewport.nearest_segment(pos, &segments, 10.0) else {
            return false;
        };
        let [a, b] = edges[k];
        if self.tag_creases {
            let with = o.with_subdivision(o.subdivision.toggled_crease([a, b]));
            self.execute(Command::Replace {
                object,
                with: Box::new(SceneObject::from(with)),
            });
            self.status = format!("toggled the crease on edge ({a}, {b})");
        } else {
            self.mesh_edge = Some([a, b]);
            self.selection.point = None;
        }
        true
    }

    /// The stencil shown for the selected mesh: of its picked edge, else
    /// of its picked vertex.
    pub(crate) fn mesh_stencil(
        &self,
    ) -> Option<(
        &crate::document::MeshObject,
        crate::document::kinds::subdivision::StencilView,
    )> {
        let o = match self.doc.scene.objects.get(self.selection.object?)? {
            SceneObject::Mesh(o) => o,
            _ => return None,
        };
        let h = o.derived().halfedge.as_ref().ok()?;
        let st = match (self.mesh_edge, self.selection.point) {
            (Some(e), _) => o.subdivision.edge_stencil(h, e)?,
            (None, Some(v)) if v < h.vertex_count() => o
                .subdivision
                .vertex_stencil(h, casteljau::mesh::VertexId(v as u32))?,
            _ => return None,
        };
        Some((o, st))
    }

    /// The weights of the shown stencil at its vertices that the drawn
    /// surface does not hide from the camera.
    fn stencil_labels(&self) -> Vec<(DVec3, String)> {
        let Some((o, st)) = self.mesh_stencil() else {
            return Vec::new();
        };
        let Ok(h) = &o.derived().halfedge else {
            return Vec::new();
        };
        let surface = match &o.derived().refined {
            Some(Ok(r)) => &r.mesh,
            _ => h,
        };
        let p = h.positions();
        let eye = self.viewport.camera.eye();
        st.weights
            .iter()
            .filter(|(v, _)| !hidden(surface, eye, p[v.0 as usize]))
            .map(|(v, w)| {
                (
                    p[v.0 as usize],
                    crate::document::kinds::subdivision::fraction(*w),
                )
            })
            .collect()
    }

    /// The picked vertex of the selected mesh and its rings' vertices.
    fn ring_dots(&self) -> Vec<DVec3> {
        if let Some((o, st)) = self.mesh_stencil().filter(|_| self.mesh_edge.is_some()) {
            let p = crate::document::ObjectKind::points3(o);
            return st.weights.iter().map(|(v, _)| p[v.0 as usize]).collect();
        }
        let Some((o, v)) = self.selected_mesh_vertex() else {
            return Vec::new();
        };
        o.k_ring(v, self.k_ring)
            .map(|(rings, _)| {
                rings
                    .iter()
                    .flatten()
                    .map(|w| crate::document::ObjectKind::points3(o)[w.0 as usize])
                    .collect()
            })
            .unwrap_or_default()
    }

    /// The selected mesh and its picked vertex.
    pub(crate) fn selected_mesh_vertex(&self) -> Option<(&crate::document::MeshObject, usize)> {
        match self.doc.scene.objects.get(self.selection.object?)? {
            SceneObject::Mesh(o) => Some((o, self.selection.point?)),
            _ => None,
        }
    }

    /// The polylines that mark the selection in 3D: the edges of the
    /// k-neighbourhood of a picked mesh vertex, or the diamonds (lecture
    /// Fig. 9.11) across the edge the selected triangular patch shares with
    /// the one chosen in its join inspector, closed.
    fn selection_marks(&self) -> Vec<Vec<DVec3>> {
        if let Some((o, st)) = self.mesh_stencil().filter(|_| self.mesh_edge.is_some()) {
            // the picked edge, and the stencil round it
            let p = crate::document::ObjectKind::points3(o);
            let [a, b] = self.mesh_edge.unwrap_or_default();
            let mut m = vec![vec![p[a as usize], p[b as usize]]];
            m.extend(st.weights.iter().map(|(v, _)| {
                let c = (p[a as usize] + p[b as usize]) * 0.5;
                vec![c, p[v.0 as usize]]
            }));
            return m;
        }
        if let Some((o, v)) = self.selected_mesh_vertex() {
            // a mesh vertex's k-neighbourhood: the edges of its faces
            return o
                .k_ring(v, self.k_ring)
                .map(|(_, edges)| edges.iter().map(|e| e.to_vec()).collect())
                .unwrap_or_default();
        }
        let objects = &self.doc.scene.objects;
        let pair = self
            .selection
            .object
            .zip(self.join_surface.and_then(|id| objects.position(id)));
        let Some((SceneObject::Triangular(f), SceneObject::Triangular(g))) =
            pair.map(|(a, b)| (&objects[a], &objects[b]))
        else {
            return Vec::new();
        };
        match crate::document::kinds::triangular::edge_join(f, g) {
            Ok(Some(j)) => j
                .diamonds
                .iter()
                .map(|d| {
                    let c = d.corners;
                    vec![c[0], c[1], c[2], c[3], c[0]]
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// The screen position of knot value `u` on the knot ruler of the
    /// selected curve in the last frame.
    pub fn ruler_screen_pos(&self, u: f64) -> Option<Pos2> {
        self.ruler_screen_pos_in(Direction::U, u)
    }

    /// The screen position of knot value `u` on the ruler of parameter
    /// `dir` of the selected object in the last frame (a surface has one
    /// for `u` and one for `v`).
    pub fn ruler_screen_pos_in(&self, dir: Direction, u: f64) -> Option<Pos2> {
        let k = self
            .doc
            .scene
            .objects
            .get(self.selection.object?)?
            .knots_in(dir)?;
        Some(crate::draw::ruler_pos(self.rulers[dir as usize], k, u))
    }

    /// The handle under screen point `pos` on the canvas (within 10
    /// points): object and control point.
    pub(crate) fn pick(&self, pos: Pos2) -> Option<(usize, usize)> {
        let mut best = None;
        let mut best_d = 10.0f32;
        for (i, o) in self.doc.scene.objects.iter().enumerate() {
            for (k, p) in crate::draw::handles(o).iter().enumerate() {
                let d = self.view.to_screen(self.canvas, *p).distance(pos);
                if d < best_d {
                    best_d = d;
                    best = Some((i, k));
                }
            }
        }
        best
    }
}

/// A status-bar message for an applied command.
pub(crate) fn describe(cmd: &Command) -> String {
    match cmd {
        Command::AddObject(o) => format!("added {}", o.name()),
        Command::AddObjects(all) => format!("added {} objects", all.len()),
        Command::RemoveObject { object } => format!("removed object {object}"),
        Command::Rename { name, .. } => format!("renamed to {name}"),
        Command::MovePoint { index, .. } | Command::MovePoint3 { index, .. } => {
            format!("moved point {index}")
        }
        Command::TranslatePoints3 { indices, .. } => match indices.len() {
            1 => "moved 1 point".into(),
            n => format!("moved {n} points"),
        },
        Command::SetPoints3 { object, .. } => {
            format!("moved the control points of object {object}")
        }
        Command::SetTrim { loops, .. } => match loops.len() {
            0 => "trim removed".into(),
            1 => "trimmed by an outer loop".into(),
            2 => "trimmed by an outer loop and a hole".into(),
            n => format!("trimmed by an outer loop and {} holes", n - 1),
        },
        Command::SetInterpolation {
            degree,
            parametrization,
            ..
        } => format!(
            "solved again: degrees {} × {}, {} parameters",
            degree.0,
            degree.1,
            parametrization.label()
        ),
        Command::SplitSurface { at, .. } => format!(
            "split the surface at (u, v) = ({:.3}, {:.3}) into patches that meet along the isoparametric curves there",
            at.x, at.y
        ),
        Command::SplitInFour { .. } => {
            "split the triangular patch at its edges' midpoints into four".into()
        }
        Command::InsertPoint { index, .. } => format!("inserted point {index}"),
        Command::DeletePoint { index, .. } => format!("deleted point {index}"),
        Command::SetWeight { index, weight, .. } => format!("weight {index} = {weight}"),
        Command::InsertKnot { knot, .. } => format!("inserted knot {knot:.4}"),
        Command::RemoveKnot { knot, .. } => format!("removed knot {knot:.4}"),
        Command::MoveKnot { index, to, .. } => format!("knot {index} = {to:.4}"),
        Command::ElevateDegree { .. } => "degree elevated (old polygon dashed)".into(),
        Command::ReduceDegree { .. } => "degree reduced (old polygon dashed)".into(),
        Command::Subdivide { at, .. } => format!("split at {at:.4}"),
        Command::SetDegree { degree, .. } => format!("degree set to {degree}"),
        Command::MakeJoin { join, kind, .. } => format!("join {join} made {}", kind.describe()),
        Command::RefineMidpoints { .. } => "every knot span halved".into(),
        Command::Replace { object, .. } => format!("object {object} replaced"),
    }
}

/// Whether a face of `m` lies between `eye` and `p` (beyond 100,000
/// faces nothing is hidden, to keep frames fast).
fn hidden(m: &casteljau::mesh::HalfEdgeMesh, eye: DVec3, p: DVec3) -> bool {
    if m.face_count() > 100_000 {
        return false;
    }
    // the segment from the eye to p is the ray's t in [0, 1]
    let Ok(ray) = casteljau::raytrace::Ray::new(eye, p - eye) else {
        return false;
    };
    (0..m.face_count() as u32).any(|f| {
        let tri = m.face_points(casteljau::mesh::FaceId(f));
        casteljau::raytrace::ray_triangle(&ray, &tri)
            .is_some_and(|(t, _)| t > 1e-6 && t < 1.0 - 1e-6)
    })
}
