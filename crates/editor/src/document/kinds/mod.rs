//! The kinds of objects of a scene, one module each, and [`SceneObject`],
//! the one place that lists them.
//!
//! A scene object dereferences to its kind's [`ObjectKind`], so the rest of
//! the editor asks an object what it is and edits it without knowing its
//! kind: `object.points2()`, `object.insert_knot(1.5)`.

pub mod bezier;
pub mod bezier_spline;
pub mod bspline;
pub mod gregory;
pub mod hierarchical;
pub mod interpolating;
mod knots;
pub mod mesh;
pub mod nurbs;
pub mod scattered;
pub mod subdivision;
pub mod surface;
pub mod triangular;

use serde::{Deserialize, Serialize};

pub use bezier::BezierObject;
pub use bezier_spline::SplineObject;
pub use bspline::BSplineObject;
pub use gregory::GregoryObject;
pub use hierarchical::HierarchicalObject;
pub use interpolating::InterpolatingObject;
pub use knots::removal_tolerance_for;
pub use mesh::MeshObject;
pub use nurbs::NurbsObject;
pub use scattered::ScatteredObject;
pub use surface::SurfaceObject;
pub use triangular::TriangularObject;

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
    /// A B-spline or NURBS surface (the 3D view).
    Surface(SurfaceObject),
    /// A surface through a grid of data points (the 3D view).
    #[serde(rename = "interpolating_surface")]
    Interpolating(Box<InterpolatingObject>),
    /// A Gregory patch, its inner points split into twins (the 3D view).
    #[serde(rename = "gregory_patch")]
    Gregory(Box<GregoryObject>),
    /// A hierarchical B-spline surface, edited at one level (the 3D view).
    #[serde(rename = "hierarchical_surface")]
    Hierarchical(Box<HierarchicalObject>),
    /// A triangular Bézier patch (the 3D view).
    #[serde(rename = "triangular_patch")]
    Triangular(Box<TriangularObject>),
    /// Scattered data and its Clough–Tocher or Powell–Sabin surface (the
    /// 3D view).
    #[serde(rename = "scattered_data")]
    Scattered(Box<ScatteredObject>),
    /// A triangle mesh with its topology and parametrization (the 3D
    /// view).
    #[serde(rename = "triangle_mesh")]
    Mesh(Box<MeshObject>),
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
            SceneObject::Surface(o) => o,
            SceneObject::Interpolating(o) => o.as_ref(),
            SceneObject::Gregory(o) => o.as_ref(),
            SceneObject::Hierarchical(o) => o.as_ref(),
            SceneObject::Triangular(o) => o.as_ref(),
            SceneObject::Scattered(o) => o.as_ref(),
            SceneObject::Mesh(o) => o.as_ref(),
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
            SceneObject::Surface(o) => o,
            SceneObject::Interpolating(o) => o.as_mut(),
            SceneObject::Gregory(o) => o.as_mut(),
            SceneObject::Hierarchical(o) => o.as_mut(),
            SceneObject::Triangular(o) => o.as_mut(),
            SceneObject::Scattered(o) => o.as_mut(),
            SceneObject::Mesh(o) => o.as_mut(),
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
    BSplineObject<casteljau::glam::DVec3> => SpaceCurve,
    SurfaceObject => Surface
);

impl From<InterpolatingObject> for SceneObject {
    fn from(o: InterpolatingObject) -> Self {
        SceneObject::Interpolating(Box::new(o))
    }
}

impl From<HierarchicalObject> for SceneObject {
    fn from(o: HierarchicalObject) -> Self {
        SceneObject::Hierarchical(Box::new(o))
    }
}

impl From<GregoryObject> for SceneObject {
    fn from(o: GregoryObject) -> Self {
        SceneObject::Gregory(Box::new(o))
    }
}

impl From<TriangularObject> for SceneObject {
    fn from(o: TriangularObject) -> Self {
        SceneObject::Triangular(Box::new(o))
    }
}

impl From<MeshObject> for SceneObject {
    fn from(o: MeshObject) -> Self {
        SceneObject::Mesh(Box::new(o))
    }
}

impl From<ScatteredObject> for SceneObject {
    fn from(o: ScatteredObject) -> Self {
        SceneObject::Scattered(Box::new(o))
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::gallery::gallery;
    use casteljau::glam::DVec2;
    use casteljau::surface::Direction;

    fn every_kind() -> Vec<SceneObject> {
        let mut all: Vec<SceneObject> = gallery().objects.iter().cloned().collect();
        all.push(all[0].subdivided(0.5).unwrap());
        all.push(crate::document::gallery::surface_patch().unwrap());
        all.push(crate::document::gallery::interpolating_patch().unwrap());
        all.push(crate::document::gallery::gregory_patch().unwrap());
        all.push(crate::document::gallery::hierarchical_patch().unwrap());
        all.push(crate::document::gallery::triangular_patch().unwrap());
        all.push(crate::document::gallery::scattered_data().unwrap());
        all.push(crate::document::gallery::mesh_disc().unwrap());
        all
    }

    #[test]
    fn every_kind_answers_for_itself() {
        let all = every_kind();
        let tags: Vec<String> = all
            .iter()
            .map(|o| {
                serde_json::to_value(o).unwrap()["kind"]
                    .as_str()
                    .unwrap()
                    .to_owned()
            })
            .collect();
        assert_eq!(
            tags,
            [
                "bezier",
                "b_spline",
                "nurbs",
                "space_curve",
                "bezier_spline",
                "surface",
                "interpolating_surface",
                "gregory_patch",
                "hierarchical_surface",
                "triangular_patch",
                "scattered_data",
                "triangle_mesh"
            ]
        );
        for o in &all {
            assert!(!o.kind_label().is_empty() && o.heap_bytes() > o.name().len());
            let back: SceneObject =
                serde_json::from_value(serde_json::to_value(o).unwrap()).unwrap();
            assert_eq!(&back, o);
            assert!(o.degree() >= 1);
            if let Some(s) = o.surface() {
                // a surface: its net in space, weights, knots in u and v
                assert!(o.curve2().is_none() && o.curve3().is_none());
                assert!(o.knots_in(casteljau::surface::Direction::V).is_some());
                let shape = o.shape3();
                assert_eq!(shape.handles, o.points3());
                let (rows, cols) = o.net_shape().unwrap();
                assert_eq!(shape.net.len(), rows + cols);
                assert_eq!(o.points3().len(), rows * cols);
                // the handles are the net's, with weights, on a NURBS
                // surface; one that interpolates data or is made of levels
                // has other handles and no weights
                if matches!(o, SceneObject::Surface(_)) {
                    assert_eq!(o.points3(), s.points());
                    assert_eq!(o.weights().map(<[f64]>::len), Some(s.points().len()));
                    assert!(o.knots_follow().is_none());
                } else {
                    assert!(o.weights().is_none() && o.knots_follow().is_some());
                }
                continue;
            }
            if o.param_surface().is_some() {
                // a single patch that is no NURBS surface (Gregory,
                // triangular): its handles in space, no knots, no weights,
                // no curve, a construction at a point
                assert!(o.curve2().is_none() && o.curve3().is_none() && o.weights().is_none());
                assert!(o.knots_in(Direction::U).is_none() && o.knots_in(Direction::V).is_none());
                assert_eq!(o.shape3().handles, o.points3());
                let made = o.construction_at(DVec2::new(0.3, 0.4)).handles.len();
                assert_eq!(made, if o.triangular() { 6 + 3 + 1 } else { 4 });
                continue;
            }
            if let SceneObject::Mesh(m) = o {
                // a mesh: its vertices are its handles, its triangles lit
                let shape = o.shape3();
                assert_eq!(o.points3(), m.mesh().positions());
                assert_eq!(shape.triangles.len(), m.mesh().triangles().len());
                assert_eq!(shape.curves.len(), 1, "one border loop");
                continue;
            }
            if let SceneObject::Scattered(s) = o {
                // data points in space and the triangles of their surface
                assert!(o.curve2().is_none() && o.curve3().is_none());
                let shape = o.shape3();
                assert_eq!(shape.handles, o.points3());
                assert!(
                    !shape.triangles.is_empty() && shape.curves.len() == 3 * s.triangles().len()
                );
                continue;
            }
            // a curve in the plane or in space, never both
            assert!(o.curve2().is_some() != o.curve3().is_some(), "{}", o.name());
            assert_eq!(o.points2().is_empty(), o.curve2().is_none());
            assert_eq!(o.points3().is_empty(), o.curve3().is_none());
            assert_eq!(o.weights().is_some(), matches!(o, SceneObject::Nurbs(_)));
            // the 3D view's shape: a fine polyline, flat for a planar curve
            let shape = o.shape3();
            assert_eq!(shape.planar, o.curve2().is_some());
            assert_eq!(shape.handles, o.points3());
            assert_eq!(shape.curves.len(), 1);
            assert!(shape.curves[0].len() > 10 && shape.curves[0].iter().all(|p| p.is_finite()));
            assert!(shape.planar == shape.curves[0].iter().all(|p| p.z == 0.0));
            let back: SceneObject =
                serde_json::from_value(serde_json::to_value(o).unwrap()).unwrap();
            assert_eq!(&back, o);
        }
    }

    #[test]
    fn an_edit_a_kind_does_not_take_is_refused_and_changes_nothing() {
        for mut o in every_kind() {
            let before = o.clone();
            let planar = o.curve2().is_some();
            // a surface may show knots that come from elsewhere and take no
            // knot edits
            let follows = o.knots_follow().is_some();
            let knots = o.knots().is_some() && !follows;
            let bezier = matches!(o, SceneObject::Bezier(_));
            let surface = o.knots_in(Direction::V).is_some() && !follows;
            let u = o.domain().global(0.3);
            assert_eq!(
                o.insert_knot(Direction::U, u).is_ok(),
                knots,
                "{}",
                o.name()
            );
            o = before.clone();
            assert_eq!(
                o.insert_knot(Direction::V, 0.3).is_ok(),
                surface,
                "{}",
                o.name()
            );
            o = before.clone();
            assert_eq!(o.set_weight(0, 2.0).is_ok(), o.weights().is_some());
            o = before.clone();
            // points go into Bézier curves, and data points into scattered
            // data (at a new site)
            let scattered = matches!(o, SceneObject::Scattered(_));
            assert_eq!(
                o.insert_point(1, DVec2::new(12.3, 2.1)).is_ok(),
                bezier || scattered
            );
            o = before.clone();
            assert_eq!(o.subdivided(0.5).is_ok(), bezier);
            assert_eq!(o.reduction_error(false).is_some(), bezier);
            assert_eq!(o.move_point(0, DVec2::ONE).is_ok(), planar);
            o = before.clone();
            // refusals leave the object as it was
            for refused in [
                o.move_point(999, DVec2::ZERO),
                o.move_knot(Direction::U, 999, 0.0),
                o.move_knot(Direction::V, 999, 0.0),
                o.set_degree(0),
                o.make_join(99, crate::document::JoinKind::C1),
            ] {
                assert!(refused.is_err());
            }
            assert_eq!(o, before);
        }
    }
}
