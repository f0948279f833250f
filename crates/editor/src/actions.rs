//! Every named action of the editor, in one table: the menus, the keyboard
//! shortcuts, the command palette and the help panel are all built from
//! [`Action::ALL`], so a feature is listed everywhere or nowhere.

use egui::{Key, KeyboardShortcut, Modifiers};

/// The menu an action is listed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// Files and export.
    File,
    /// Undo, redo, deletion.
    Edit,
    /// Edits of the selected curve.
    Curve,
    /// Canvas tools that create curves.
    Tools,
    /// New surfaces.
    Surface,
    /// What is shown.
    View,
    /// Help.
    Help,
}

impl Group {
    /// Every menu, in menu-bar order.
    pub const ALL: [Group; 7] = [
        Group::File,
        Group::Edit,
        Group::Curve,
        Group::Tools,
        Group::Surface,
        Group::View,
        Group::Help,
    ];

    /// The menu title.
    pub fn name(self) -> &'static str {
        match self {
            Group::File => "File",
            Group::Edit => "Edit",
            Group::Curve => "Curve",
            Group::Tools => "Tools",
            Group::Surface => "Surface",
            Group::View => "View",
            Group::Help => "Help",
        }
    }
}

/// A named action.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Action {
    AddSurfacePatch,
    AddSurfaceSphere,
    AddSurfaceTorus,
    AddSurfaceCylinder,
    AddSurfacePlane,
    AddInterpolating,
    AddGregory,
    AddHierarchical,
    AddTriangular,
    AddScattered,
    AddMesh,
    AddSubdivision,
    AddTeapot,
    RevolveCurve,
    ExtrudeCurve,
    LoftCurves,
    SplitSurface,
    SplitInFour,
    NewGallery,
    NewEmpty,
    Save,
    SaveAs,
    Open,
    ImportMesh,
    ExportSvg,
    ExportPolyline,
    Undo,
    Redo,
    DeleteObject,
    DeletePoint,
    ElevateDegree,
    ReduceDegree,
    ReduceDegreeKeepEnds,
    DegreeUp,
    DegreeDown,
    SplitAtT,
    InsertKnotAtT,
    RemoveKnot,
    RefineMidpoints,
    MakeC1,
    MakeC2,
    MakeG1,
    MakeG2,
    ToolSelect,
    ToolBezier,
    ToolCatmullRom,
    ToolChapter,
    ToolBezierThrough,
    ToolInterpolate,
    ToolFit,
    ToolConic,
    ToolCircle,
    ToolArc,
    ToggleConstruction,
    ToggleBlossom,
    ToggleHull,
    ToggleLocalHull,
    ToggleBezierPoints,
    ToggleComb,
    ToggleOsculating,
    ToggleSnap,
    ToggleFrenet3d,
    ToggleTube,
    SurfaceShaded,
    SurfaceWireframe,
    SurfaceIso,
    SurfaceNormals,
    SurfaceNet,
    ShadePlain,
    ShadeGaussian,
    ShadeMean,
    ShadeZebra,
    ResetView,
    ToggleRender,
    Animate,
    Palette,
    Help,
}

const fn key(k: Key) -> Option<KeyboardShortcut> {
    Some(KeyboardShortcut::new(Modifiers::NONE, k))
}

const fn ctrl(k: Key) -> Option<KeyboardShortcut> {
    Some(KeyboardShortcut::new(Modifiers::COMMAND, k))
}

/// How the mouse works, for the help panel.
pub const MOUSE_HELP: &str = "2D canvas: drag a control point to move it (Alt+drag on a NURBS point \
changes its weight); drag the background to pan; scroll to zoom; click a point to select it. \
Pen tools: click to place points, Enter finishes, Esc cancels.\n\
Knot ruler: drag a knot, click an empty place to insert one, right-click a knot to remove it.\n\
Basis plot: hover to highlight a basis function and its control point.\n\
3D view: drag to orbit, Shift+drag to pan, scroll to zoom, drag a point to move it in the view plane, \
double-click to frame the scene, click a surface to select it.\n\
A selected surface: the 3D view takes the centre, its parameter domain the right; click or drag in the \
domain to pick (u, v) (its isoparametric curves and local convex hull show in 3D); hovering either view \
marks the point in the other; the strip holds the knot rulers in u and in v.";

impl Action {
    /// Every action, in menu order.
    pub const ALL: [Action; 77] = [
        Action::NewGallery,
        Action::NewEmpty,
        Action::Save,
        Action::SaveAs,
        Action::Open,
        Action::ImportMesh,
        Action::ExportSvg,
        Action::ExportPolyline,
        Action::Undo,
        Action::Redo,
        Action::DeleteObject,
        Action::DeletePoint,
        Action::ElevateDegree,
        Action::ReduceDegree,
        Action::ReduceDegreeKeepEnds,
        Action::DegreeUp,
        Action::DegreeDown,
        Action::SplitAtT,
        Action::InsertKnotAtT,
        Action::RemoveKnot,
        Action::RefineMidpoints,
        Action::MakeC1,
        Action::MakeC2,
        Action::MakeG1,
        Action::MakeG2,
        Action::ToolSelect,
        Action::ToolBezier,
        Action::ToolCatmullRom,
        Action::ToolChapter,
        Action::ToolBezierThrough,
        Action::ToolInterpolate,
        Action::ToolFit,
        Action::ToolConic,
        Action::ToolCircle,
        Action::ToolArc,
        Action::ToggleConstruction,
        Action::ToggleBlossom,
        Action::ToggleHull,
        Action::ToggleLocalHull,
        Action::ToggleBezierPoints,
        Action::ToggleComb,
        Action::ToggleOsculating,
        Action::ToggleSnap,
        Action::ToggleFrenet3d,
        Action::ToggleTube,
        Action::SurfaceShaded,
        Action::SurfaceWireframe,
        Action::SurfaceIso,
        Action::SurfaceNormals,
        Action::SurfaceNet,
        Action::ShadePlain,
        Action::ShadeGaussian,
        Action::ShadeMean,
        Action::ShadeZebra,
        Action::ResetView,
        Action::ToggleRender,
        Action::Animate,
        Action::Palette,
        Action::Help,
        Action::AddSurfacePatch,
        Action::AddSurfaceSphere,
        Action::AddSurfaceTorus,
        Action::AddSurfaceCylinder,
        Action::AddSurfacePlane,
        Action::AddInterpolating,
        Action::AddGregory,
        Action::AddHierarchical,
        Action::AddTriangular,
        Action::AddScattered,
        Action::AddMesh,
        Action::AddSubdivision,
        Action::AddTeapot,
        Action::RevolveCurve,
        Action::ExtrudeCurve,
        Action::LoftCurves,
        Action::SplitSurface,
        Action::SplitInFour,
    ];

    /// The menu it is listed in.
    pub fn group(self) -> Group {
        use Action::*;
        match self {
            NewGallery | NewEmpty | Save | SaveAs | Open | ImportMesh | ExportSvg
            | ExportPolyline => Group::File,
            AddSurfacePatch | AddSurfaceSphere | AddSurfaceTorus | AddSurfaceCylinder
            | AddSurfacePlane | AddInterpolating | AddGregory | AddHierarchical | AddTeapot
            | AddTriangular | AddScattered | AddMesh | AddSubdivision | RevolveCurve
            | ExtrudeCurve | LoftCurves | SplitSurface | SplitInFour => Group::Surface,
            Undo | Redo | DeleteObject | DeletePoint => Group::Edit,
            ElevateDegree | ReduceDegree | ReduceDegreeKeepEnds | DegreeUp | DegreeDown
            | SplitAtT | InsertKnotAtT | RemoveKnot | RefineMidpoints | MakeC1 | MakeC2
            | MakeG1 | MakeG2 => Group::Curve,
            ToolSelect | ToolBezier | ToolCatmullRom | ToolChapter | ToolBezierThrough
            | ToolInterpolate | ToolFit | ToolConic | ToolCircle | ToolArc => Group::Tools,
            ToggleConstruction | ToggleBlossom | ToggleHull | ToggleLocalHull
            | ToggleBezierPoints | ToggleComb | ToggleOsculating | ToggleSnap | ToggleFrenet3d
            | ToggleTube | ResetView | ToggleRender | Animate => Group::View,
            SurfaceShaded | SurfaceWireframe | SurfaceIso | SurfaceNormals | SurfaceNet
            | ShadePlain | ShadeGaussian | ShadeMean | ShadeZebra => Group::View,
            Palette | Help => Group::Help,
        }
    }

    /// The keyboard shortcut, if any.
    pub fn shortcut(self) -> Option<KeyboardShortcut> {
        use Action::*;
        match self {
            Save => ctrl(Key::S),
            // in the browser Save always asks (it downloads)
            SaveAs if cfg!(target_arch = "wasm32") => None,
            SaveAs => Some(KeyboardShortcut::new(
                Modifiers::COMMAND.plus(Modifiers::SHIFT),
                Key::S,
            )),
            // browsers keep Ctrl+O, and open file pickers only on a click
            Open if cfg!(target_arch = "wasm32") => None,
            Open => ctrl(Key::O),
            Undo => ctrl(Key::Z),
            Redo => ctrl(Key::Y),
            DeletePoint => key(Key::Delete),
            ElevateDegree => key(Key::E),
            ReduceDegree => key(Key::R),
            SplitAtT => key(Key::D),
            InsertKnotAtT => key(Key::K),
            ToolSelect => key(Key::Escape),
            ToolBezier => key(Key::B),
            ToolCatmullRom => key(Key::C),
            ToolInterpolate => key(Key::I),
            ToolFit => key(Key::F),
            ToggleConstruction => key(Key::T),
            ToggleHull => key(Key::H),
            ToggleComb => key(Key::M),
            ToggleOsculating => key(Key::O),
            ToggleSnap => key(Key::G),
            Animate => key(Key::Space),
            Palette => ctrl(Key::P),
            Help => key(Key::F1),
            _ => None,
        }
    }

    /// The text of its menu entry.
    pub fn label(self) -> &'static str {
        use Action::*;
        match self {
            AddSurfacePatch => "Add a bicubic patch",
            AddSurfaceSphere => "Add a NURBS sphere",
            AddSurfaceTorus => "Add a NURBS torus",
            AddSurfaceCylinder => "Add a NURBS cylinder",
            AddSurfacePlane => "Add a plane (flat bicubic, 5 × 5 points)",
            AddTeapot => "Add the Utah teapot (32 bicubic patches)",
            AddInterpolating => "Add an interpolating surface (5 × 5 data points)",
            AddGregory => "Add a Gregory patch (twin inner points)",
            AddTriangular => "Add a triangular Bézier patch",
            AddMesh => "Add a triangle mesh (a bumpy disc)",
            AddSubdivision => "Add a subdivision surface (Loop, a creased icosahedron)",
            ImportMesh => "Import a mesh (OBJ, glTF, GLB)…",
            AddScattered => "Add scattered data (Clough–Tocher, Powell–Sabin)",
            SplitInFour => "Split the triangular patch 1-to-4",
            AddHierarchical => "Add a hierarchical surface (a level of detail)",
            RevolveCurve => "Revolve the selected curve about the z-axis",
            ExtrudeCurve => "Extrude the selected curve along z",
            LoftCurves => "Loft through curves…",
            SplitSurface => "Split the surface at the picked (u, v)",
            NewGallery => "New (gallery)",
            NewEmpty => "New (empty)",
            Save => "Save",
            SaveAs => "Save as…",
            Open => "Open…",
            ExportSvg => "Export SVG…",
            ExportPolyline => "Export polylines…",
            Undo => "Undo",
            Redo => "Redo",
            DeleteObject => "Delete object",
            DeletePoint => "Delete control point",
            ElevateDegree => "Elevate degree",
            ReduceDegree => "Reduce degree",
            ReduceDegreeKeepEnds => "Reduce degree, keeping the ends",
            DegreeUp => "B-spline degree +1 (new knots)",
            DegreeDown => "B-spline degree −1 (new knots)",
            SplitAtT => "Subdivide at t",
            InsertKnotAtT => "Insert knot at t",
            RemoveKnot => "Remove selected knot",
            RefineMidpoints => "Corner cutting: insert all midpoints",
            MakeC1 => "Make join C1",
            MakeC2 => "Make join C2",
            MakeG1 => "Make join G1",
            MakeG2 => "Make join G2",
            ToolSelect => "Select and drag",
            ToolBezier => "Bézier pen (control points)",
            ToolCatmullRom => "Catmull-Rom pen",
            ToolChapter => "Interpolating Bézier pen",
            ToolBezierThrough => "Bézier through points",
            ToolInterpolate => "B-spline interpolation",
            ToolFit => "Least-squares fit",
            ToolConic => "Conic (3 points + weight)",
            ToolCircle => "Circle (centre, rim)",
            ToolArc => "Arc (3 points)",
            ToggleConstruction => "Construction at t",
            ToggleBlossom => "Blossom mode",
            ToggleHull => "Convex hull",
            ToggleLocalHull => "Local convex hull of the span",
            ToggleBezierPoints => "Bézier points of the segments",
            ToggleComb => "Curvature comb",
            ToggleOsculating => "Osculating circle and Frenet frame",
            ToggleSnap => "Snap to grid",
            ToggleFrenet3d => "3D: Frenet frame",
            ToggleTube => "3D: tube",
            SurfaceShaded => "Surfaces: shaded",
            SurfaceWireframe => "Surfaces: wireframe",
            SurfaceIso => "Surfaces: isoparametric lines at the knots",
            SurfaceNormals => "Surfaces: normals",
            SurfaceNet => "Surfaces: control net",
            ShadePlain => "Surface colour: plain",
            ShadeGaussian => "Surface colour: Gaussian curvature",
            ShadeMean => "Surface colour: mean curvature",
            ShadeZebra => "Surface colour: zebra stripes",
            ResetView => "Reset 2D view",
            ToggleRender => "Ray-traced render…",
            Animate => "Animate t",
            Palette => "Command palette",
            Help => "Help",
        }
    }

    /// A sentence on what it does.
    pub fn help(self) -> &'static str {
        use Action::*;
        match self {
            AddSurfacePatch => {
                "add a bicubic B-spline surface (4 × 4 points) to drag in the 3D view"
            }
            AddSurfaceSphere => {
                "add the exact sphere, a NURBS surface of revolution, to the 3D view"
            }
            AddSurfaceTorus => "add the exact torus, a NURBS surface of revolution, to the 3D view",
            AddSurfaceCylinder => {
                "add the exact cylinder, a NURBS surface of revolution, to the 3D view"
            }
            AddHierarchical => {
                "a B-spline surface with a level of detail over a region: edit it level by level, add levels where you need control"
            }
            AddMesh => {
                "a disc-like triangle mesh: its topology, the rings of a picked vertex, its parametrization beside the 3D view"
            }
            AddSubdivision => {
                "an icosahedron as the control mesh of a Loop surface with a crease: change the levels and the scheme, drag its vertices, click edges to tag creases, pick a vertex for its stencil and spectrum"
            }
            ImportMesh => {
                "read a triangle mesh from an OBJ, glTF or GLB file (or drop the file on the window) as a new object"
            }
            AddTriangular => {
                "a cubic triangular Bézier patch: drag its 10 points, see de Casteljau's scaffolding, split it, raise its degree"
            }
            AddScattered => {
                "points in space and the C1 surface through them over their Delaunay triangulation: click the floor to add points, drag their heights"
            }
            SplitInFour => {
                "split the selected triangular patch at the midpoints of its edges into four patches"
            }
            AddGregory => {
                "a bicubic whose inner points are split into twins, each shaping one boundary's tangent plane"
            }
            AddInterpolating => {
                "a bicubic surface through 5 × 5 data points: drag them and the surface is solved again"
            }
            AddTeapot => {
                "add Newell's teapot: 32 bicubic Bézier patches, each a surface to select and edit"
            }
            AddSurfacePlane => {
                "add a flat bicubic B-spline surface to pull into shape in the 3D view"
            }
            LoftCurves => {
                "a surface through several curves in turn: tick them in order, planar ones are stacked along z"
            }
            RevolveCurve => {
                "the surface of revolution of the selected planar curve, its (x, y) read as (radius, height)"
            }
            ExtrudeCurve => {
                "the selected planar curve swept 3 units along z: a NURBS surface of degree 1 in v"
            }
            SplitSurface => {
                "split the selected surface at the (u, v) picked in the domain view into two or four patches (a triangular patch: 1-to-3, or 1-to-2 near an edge)"
            }
            NewGallery => "replace the scene by the gallery (undoable)",
            NewEmpty => "start an empty scene (undoable)",
            Save if cfg!(target_arch = "wasm32") => {
                "download the scene as a JSON file (your browser asks where, or saves it to Downloads)"
            }
            Save => "save the scene as JSON to its file (a new scene asks where)",
            SaveAs if cfg!(target_arch = "wasm32") => {
                "download the scene as a JSON file, as Save does"
            }
            SaveAs => "save the scene as JSON to a file you choose",
            Open if cfg!(target_arch = "wasm32") => {
                "open a scene file from your computer; a bad file leaves the current scene"
            }
            Open => "open a scene file you choose; a bad file leaves the current scene",
            ExportSvg if cfg!(target_arch = "wasm32") => {
                "download every planar curve as an SVG path"
            }
            ExportSvg => "write every planar curve as an SVG path to a file you choose",
            ExportPolyline if cfg!(target_arch = "wasm32") => {
                "download sampled polylines (x y per line)"
            }
            ExportPolyline => "write sampled polylines (x y per line) to a file you choose",
            Undo => "undo the last edit",
            Redo => "redo the last undone edit",
            DeleteObject => "delete the selected object",
            DeletePoint => {
                "delete the selected control point of a Bézier curve, or the selected point of scattered data"
            }
            ElevateDegree => "raise the degree, same curve or patch (old polygon shown dashed)",
            ReduceDegree => {
                "lower a Bézier curve's degree by least squares (the end points move too)"
            }
            ReduceDegreeKeepEnds => {
                "lower a Bézier curve's degree by least squares with its end points fixed"
            }
            DegreeUp => "rebuild a B-spline on the same points one degree higher",
            DegreeDown => "rebuild a B-spline on the same points one degree lower",
            SplitAtT => "subdivide a Bézier curve at the slider's t (de Casteljau)",
            InsertKnotAtT => "insert a knot at t (Boehm); the old polygon is shown dashed",
            RemoveKnot => "remove the selected knot if the curve moves less than the tolerance",
            RefineMidpoints => "insert the midpoint of every knot span (one subdivision step)",
            MakeC1 => "move points at the selected join so that it is C1",
            MakeC2 => "move points at the selected join so that it is C2",
            MakeG1 => "make the selected join G1 (β1 from the inspector)",
            MakeG2 => "make the selected join G2 (β1, β2 from the inspector)",
            ToolSelect => "select and drag points",
            ToolBezier => "click control points, Enter makes a Bézier curve",
            ToolCatmullRom => "click data points, Enter makes a Catmull-Rom spline",
            ToolChapter => "click data points, Enter makes the chapter's C1 interpolant",
            ToolBezierThrough => {
                "click data points, Enter makes one Bézier curve through all of them"
            }
            ToolInterpolate => {
                "click data points, Enter makes an interpolating cubic B-spline (parametrization in the inspector)"
            }
            ToolFit => {
                "click data points, Enter fits a least-squares B-spline and shows the residual"
            }
            ToolConic => "click P0, the tangent point P1, P2: a rational quadratic with its type",
            ToolCircle => "click the centre, then a rim point: an exact NURBS circle",
            ToolArc => "click start, a point on the arc and the end: an exact NURBS arc",
            ToggleConstruction => "the de Casteljau or de Boor construction at t",
            ToggleBlossom => "de Casteljau with a different argument per level: b[t1, t2, …]",
            ToggleHull => "the convex hull of the control points",
            ToggleLocalHull => "the hull of the control points acting on t's span",
            ToggleBezierPoints => "the Bézier points of every segment of a B-spline",
            ToggleComb => "curvature comb along the selected curve",
            ToggleOsculating => "osculating circle and Frenet frame at t",
            ToggleSnap => "dragged points snap to the grid (0.25)",
            ToggleFrenet3d => "Frenet frame, κ, τ and osculating circle in the 3D view",
            ToggleTube => "draw space curves as shaded tubes",
            SurfaceShaded => "draw surfaces as lit triangles (off: lines only)",
            SurfaceWireframe => "the edges of the surfaces' tessellation",
            SurfaceIso => {
                "the isoparametric lines at the knots: the boundaries of the Bézier patches"
            }
            SurfaceNormals => "unit normals on a grid of each surface",
            SurfaceNet => "the control net of the selected surface, to drag its points",
            ShadePlain => "one lit colour",
            ShadeGaussian => {
                "colour by the Gaussian curvature K = κ1 κ2 (blue < 0 < red), with a legend"
            }
            ShadeMean => {
                "colour by the mean curvature H = (κ1 + κ2)/2 (blue < 0 < red), with a legend"
            }
            ShadeZebra => {
                "reflected stripes: they stay continuous across a G1 join, and smooth across a G2 one"
            }
            ResetView => "reset pan and zoom of the 2D canvas",
            ToggleRender => {
                "the scene's surfaces ray traced by Bézier clipping from the 3D view's camera; click a pixel to see its ray clipped step by step"
            }
            Animate => "sweep t back and forth: the constructions move along the curve",
            Palette => "find and run any command by name",
            Help => "this list of every tool and shortcut",
        }
    }
}

/// The actions whose menu, label or help contains every word of `query`.
pub fn filter(query: &str) -> Vec<Action> {
    let words: Vec<String> = query.split_whitespace().map(str::to_lowercase).collect();
    Action::ALL
        .iter()
        .copied()
        .filter(|a| {
            let hay = format!("{} {} {}", a.group().name(), a.label(), a.help()).to_lowercase();
            words.iter().all(|w| hay.contains(w.as_str()))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_action_is_in_the_table_once_with_help_and_a_unique_shortcut() {
        for (i, a) in Action::ALL.iter().enumerate() {
            assert!(!a.help().is_empty());
            assert!(!Action::ALL[..i].contains(a), "{a:?} twice");
            if let Some(s) = a.shortcut() {
                assert!(
                    Action::ALL[..i].iter().all(|b| b.shortcut() != Some(s)),
                    "{a:?} shares a shortcut"
                );
            }
        }
        assert!(
            Group::ALL
                .iter()
                .all(|g| Action::ALL.iter().any(|a| a.group() == *g))
        );
    }

    #[test]
    fn the_palette_filter_matches_every_word() {
        let f = filter("knot insert");
        assert!(f.contains(&Action::InsertKnotAtT) && f.contains(&Action::RefineMidpoints));
        assert!(!f.contains(&Action::RemoveKnot));
        assert_eq!(filter("").len(), Action::ALL.len());
        assert!(filter("zzzz").is_empty());
        assert_eq!(filter("CURVATURE comb"), vec![Action::ToggleComb]);
    }
}
