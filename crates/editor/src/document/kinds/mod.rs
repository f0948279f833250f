//! The kinds of objects of a scene, one module each, and [`SceneObject`],
//! the one place that lists them.
//!
//! A scene object dereferences to its kind's [`ObjectKind`], so the rest of
//! the editor asks an object what it is and edits it without knowing its
//! kind: `object.points2()`, `object.insert_knot(1.5)`.

pub mod bezier;
pub mod bezier_spline;
pub mod bspline;
mod knots;
pub mod nurbs;

use serde::{Deserialize, Serialize};

pub use bezier::BezierObject;
pub use bezier_spline::SplineObject;
pub use bspline::BSplineObject;
pub use knots::removal_tolerance_for;
pub use nurbs::NurbsObject;

use super::kind::ObjectKind;

/// One object of a scene (serialized with a `kind` tag beside its fields).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SceneObject {
    /// A planar Bézier curve.
    Bezier(BezierObject),
    /// A planar Bézier spline.
    BezierSpline(SplineObject),
    /// A planar B-spline curve.
    BSpline(BSplineObject<casteljau::glam::DVec2>),
    /// A planar NURBS curve.
    Nurbs(NurbsObject),
    /// A B-spline space curve (the 3D view).
    SpaceCurve(BSplineObject<casteljau::glam::DVec3>),
}

impl SceneObject {
    /// The object's kind, to ask and edit it.
    pub fn kind(&self) -> &(dyn ObjectKind + 'static) {
        match self {
            SceneObject::Bezier(o) => o,
            SceneObject::BezierSpline(o) => o,
            SceneObject::BSpline(o) => o,
            SceneObject::Nurbs(o) => o,
            SceneObject::SpaceCurve(o) => o,
        }
    }

    /// The object's kind, to edit it in place.
    pub fn kind_mut(&mut self) -> &mut (dyn ObjectKind + 'static) {
        match self {
            SceneObject::Bezier(o) => o,
            SceneObject::BezierSpline(o) => o,
            SceneObject::BSpline(o) => o,
            SceneObject::Nurbs(o) => o,
            SceneObject::SpaceCurve(o) => o,
        }
    }
}

impl std::ops::Deref for SceneObject {
    type Target = dyn ObjectKind;
    fn deref(&self) -> &Self::Target {
        self.kind()
    }
}

impl std::ops::DerefMut for SceneObject {
    fn deref_mut(&mut self) -> &mut Self::Target {
        self.kind_mut()
    }
}

macro_rules! into_object {
    ($($ty:ty => $variant:ident),*) => {$(
        impl From<$ty> for SceneObject {
            fn from(o: $ty) -> Self {
                SceneObject::$variant(o)
            }
        }
    )*};
}

into_object!(
    BezierObject => Bezier,
    SplineObject => BezierSpline,
    BSplineObject<casteljau::glam::DVec2> => BSpline,
    NurbsObject => Nurbs,
    BSplineObject<casteljau::glam::DVec3> => SpaceCurve
);

/// A degree in words: `linear`, `quadratic`, `cubic`, `degree-5`.
pub(crate) fn degree_word(n: usize) -> String {
    match n {
        0 => "constant".into(),
        1 => "linear".into(),
        2 => "quadratic".into(),
        3 => "cubic".into(),
        n => format!("degree-{n}"),
    }
}
