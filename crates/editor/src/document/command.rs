//! Every edit of a scene is a [`Command`]; [`super::History`] applies commands,
//! refuses impossible ones with a message (the document stays as it was),
//! and undoes and redoes them.

use casteljau::glam::{DVec2, DVec3};
pub use casteljau::surface::Direction;

use crate::document::kind::refuse;
pub use crate::document::kind::{JoinKind, Refused};
pub use crate::document::kinds::removal_tolerance_for;
use crate::document::scene::{Scene, SceneObject};

/// One edit of the scene.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Appends an object.
    AddObject(SceneObject),
    /// Adds several objects at the end in one step (a model of many
    /// patches).
    AddObjects(Vec<SceneObject>),
    /// Removes object `object`.
    RemoveObject {
        /// The object index.
        object: usize,
    },
    /// Renames an object.
    Rename {
        /// The object index.
        object: usize,
        /// The new name.
        name: String,
    },
    /// Moves control point `index` of a planar curve (for a Bézier spline,
    /// the points are numbered along the spline, a join counting once).
    MovePoint {
        /// The object index.
        object: usize,
        /// The control point.
        index: usize,
        /// Its new position.
        to: DVec2,
    },
    /// Moves control point `index` of a space curve.
    MovePoint3 {
        /// The object index.
        object: usize,
        /// The control point.
        index: usize,
        /// Its new position.
        to: DVec3,
    },
    /// Moves control points `indices` of an object in space by `by` (a row
    /// or a column of a surface's net).
    TranslatePoints3 {
        /// The object index.
        object: usize,
        /// The control points.
        indices: Vec<usize>,
        /// The displacement.
        by: DVec3,
    },
    /// Sets every control point of an object in space (a surface moved to
    /// join another).
    SetPoints3 {
        /// The object index.
        object: usize,
        /// The new points, as many as it has.
        points: Vec<DVec3>,
    },
    /// Trims a surface by closed loops in its domain, the outer one first
    /// (none: untrimmed).
    SetTrim {
        /// The object index.
        object: usize,
        /// The loops.
        loops: Vec<crate::document::kinds::surface::TrimLoop>,
    },
    /// Solves an interpolating surface again with other degrees or another
    /// parametrization of its data.
    SetInterpolation {
        /// The object index.
        object: usize,
        /// The degrees `(p, q)`.
        degree: (usize, usize),
        /// How the data get their parameters.
        parametrization: crate::document::kinds::interpolating::GridParametrization,
    },
    /// Splits a surface at `at = (u, v)` into the patches before and after
    /// `u` and `v` (those strictly inside the domain), which replace it.
    SplitSurface {
        /// The object index.
        object: usize,
        /// The split parameters.
        at: DVec2,
    },
    /// Splits a triangular patch at the midpoints of its edges into the
    /// four patches that replace it.
    SplitInFour {
        /// The object index.
        object: usize,
    },
    /// Inserts a control point of a Bézier curve before `index`.
    InsertPoint {
        /// The object index.
        object: usize,
        /// Where.
        index: usize,
        /// The new point.
        at: DVec2,
    },
    /// Deletes a control point of a Bézier curve.
    DeletePoint {
        /// The object index.
        object: usize,
        /// The control point.
        index: usize,
    },
    /// Sets the weight of a NURBS control point (must be positive).
    SetWeight {
        /// The object index.
        object: usize,
        /// The control point.
        index: usize,
        /// The new weight.
        weight: f64,
    },
    /// Inserts a knot into a B-spline or NURBS curve (Boehm).
    InsertKnot {
        /// The object index.
        object: usize,
        /// The parameter whose knots change (`U` for a curve).
        dir: Direction,
        /// The knot value.
        knot: f64,
    },
    /// Removes one copy of a knot if the curve moves by at most `tol`.
    RemoveKnot {
        /// The object index.
        object: usize,
        /// The parameter whose knots change (`U` for a curve).
        dir: Direction,
        /// The knot value.
        knot: f64,
        /// The largest allowed change of the control points.
        tol: f64,
    },
    /// Moves knot `index` of a B-spline (between its neighbours).
    MoveKnot {
        /// The object index.
        object: usize,
        /// The parameter whose knots change (`U` for a curve).
        dir: Direction,
        /// The knot index.
        index: usize,
        /// The new value.
        to: f64,
    },
    /// Raises the degree of a Bézier, B-spline or NURBS curve by one.
    ElevateDegree {
        /// The object index.
        object: usize,
    },
    /// Lowers the degree of a Bézier curve by one (least squares, lecture
    /// §3.5; with `keep_ends` the end points stay where they are).
    ReduceDegree {
        /// The object index.
        object: usize,
        /// Keep the end points (constrained least squares).
        keep_ends: bool,
    },
    /// Splits a Bézier curve at a parameter into a two-segment spline.
    Subdivide {
        /// The object index.
        object: usize,
        /// The split parameter.
        at: f64,
    },
    /// Rebuilds a B-spline or NURBS curve on the same control points with
    /// another degree and clamped uniform knots.
    SetDegree {
        /// The object index.
        object: usize,
        /// The new degree (1 up to one less than the number of points).
        degree: usize,
    },
    /// Makes join `join` (0-based: between segments `join` and `join + 1`) of a Bézier spline C1, C2, G1 or G2 by moving the
    /// points after it (lecture Thm. 3.2, §6.3).
    MakeJoin {
        /// The object index.
        object: usize,
        /// The join (0 ..= segments − 2).
        join: usize,
        /// The continuity to reach.
        kind: JoinKind,
    },
    /// Replaces object `object` by another curve (a construction result:
    /// tension applied, a fit, ...), keeping its name.
    Replace {
        /// The object index.
        object: usize,
        /// The new curve.
        with: Box<SceneObject>,
    },
    /// Inserts the midpoint of every non-empty knot span of a B-spline or
    /// NURBS curve (one corner-cutting subdivision step, lecture §4.7).
    RefineMidpoints {
        /// The object index.
        object: usize,
    },
}

/// The tolerance that removes `knot` of parameter `dir` from object `i` of `scene`, if the
/// object has that knot and only the tolerance stands in the way.
pub fn tolerance_to_remove(scene: &Scene, i: usize, dir: Direction, knot: f64) -> Option<f64> {
    Some(removal_tolerance_for(
        scene.objects.get(i)?.removal_bound(dir, knot)?,
    ))
}

/// Applies `cmd` to a copy of `scene` and returns it, or why not. The copy
/// shares every object but the one the command changes, which its kind
/// ([`crate::document::kind::ObjectKind`]) edits.
///
/// # Errors
/// [`Refused`] with a message for impossible edits: an index out of range,
/// a knot moved past its neighbours, a multiplicity above the degree, a
/// weight ≤ 0, fewer points than the curve needs, a command that does not
/// fit the object.
pub fn apply(scene: &Scene, cmd: &Command) -> Result<Scene, Refused> {
    let mut next = scene.clone();
    let object = |i: usize| -> Result<usize, Refused> {
        if i < scene.objects.len() {
            Ok(i)
        } else {
            refuse(&format!("there is no object {i}"))
        }
    };
    match cmd {
        Command::AddObject(o) => next.objects.push(o.clone()),
        Command::AddObjects(objects) => {
            if objects.is_empty() {
                return refuse("nothing to add");
            }
            for o in objects {
                next.objects.push(o.clone());
            }
        }
        Command::RemoveObject { object: i } => {
            next.objects.remove(object(*i)?);
        }
        Command::Rename { object: i, name } => next.objects[object(*i)?].set_name(name.clone()),
        Command::Replace { object: i, with } => {
            let idx = object(*i)?;
            let mut o = (**with).clone();
            o.set_name(next.objects[idx].name().to_owned());
            next.objects[idx] = o;
        }
        Command::Subdivide { object: i, at } => {
            let idx = object(*i)?;
            next.objects[idx] = scene.objects[idx].subdivided(*at)?;
        }
        &Command::MovePoint {
            object: i,
            index,
            to,
        } => next.objects[object(i)?].move_point(index, to)?,
        &Command::MovePoint3 {
            object: i,
            index,
            to,
        } => next.objects[object(i)?].move_point3(index, to)?,
        Command::TranslatePoints3 {
            object: i,
            indices,
            by,
        } => next.objects[object(*i)?].translate_points3(indices, *by)?,
        Command::SetPoints3 { object: i, points } => {
            next.objects[object(*i)?].set_points3(points)?
        }
        Command::SetTrim { object: i, loops } => {
            next.objects[object(*i)?].set_trim(loops.clone())?
        }
        &Command::SetInterpolation {
            object: i,
            degree,
            parametrization,
        } => next.objects[object(i)?].set_interpolation(degree, parametrization)?,
        Command::SplitSurface { object: i, .. } | Command::SplitInFour { object: i } => {
            let idx = object(*i)?;
            let parts = match cmd {
                Command::SplitSurface { at, .. } => scene.objects[idx].split_surface(*at)?,
                _ => scene.objects[idx].split_in_four()?,
            };
            next.objects.remove(idx);
            for (k, p) in parts.into_iter().enumerate() {
                next.objects.insert(idx + k, p);
            }
        }
        &Command::InsertPoint {
            object: i,
            index,
            at,
        } => next.objects[object(i)?].insert_point(index, at)?,
        &Command::DeletePoint { object: i, index } => {
            next.objects[object(i)?].delete_point(index)?
        }
        &Command::SetWeight {
            object: i,
            index,
            weight,
        } => next.objects[object(i)?].set_weight(index, weight)?,
        &Command::InsertKnot {
            object: i,
            dir,
            knot,
        } => next.objects[object(i)?].insert_knot(dir, knot)?,
        &Command::RemoveKnot {
            object: i,
            dir,
            knot,
            tol,
        } => next.objects[object(i)?].remove_knot(dir, knot, tol)?,
        &Command::MoveKnot {
            object: i,
            dir,
            index,
            to,
        } => next.objects[object(i)?].move_knot(dir, index, to)?,
        &Command::ElevateDegree { object: i } => next.objects[object(i)?].elevate()?,
        &Command::ReduceDegree {
            object: i,
            keep_ends,
        } => next.objects[object(i)?].reduce(keep_ends)?,
        &Command::SetDegree { object: i, degree } => next.objects[object(i)?].set_degree(degree)?,
        &Command::MakeJoin {
            object: i,
            join,
            kind,
        } => next.objects[object(i)?].make_join(join, kind)?,
        &Command::RefineMidpoints { object: i } => next.objects[object(i)?].refine_midpoints()?,
    }
    Ok(next)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::history::History;
    use crate::document::kinds::{BSplineObject, BezierObject, NurbsObject, SplineObject};
    use casteljau::{BSplineCurve, BezierCurve, KnotVector, NurbsCurve};

    fn scene() -> Scene {
        Scene {
            objects: vec![
                SceneObject::from(BezierObject::new(
                    "cubic",
                    BezierCurve::new(vec![
                        DVec2::ZERO,
                        DVec2::new(1.0, 2.0),
                        DVec2::new(3.0, 2.0),
                        DVec2::new(4.0, 0.0),
                    ])
                    .unwrap(),
                )),
                SceneObject::from(BSplineObject::new(
                    "spline",
                    BSplineCurve::new(
                        KnotVector::clamped(6, 3, 0.0, 3.0).unwrap(),
                        (0..6)
                            .map(|i| DVec2::new(i as f64, (i % 2) as f64))
                            .collect(),
                    )
                    .unwrap(),
                )),
                SceneObject::from(NurbsObject::new(
                    "circle",
                    NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap(),
                )),
            ]
            .into(),
        }
    }

    #[test]
    fn drag_a_point_then_undo_and_redo() {
        let mut s = scene();
        let before = s.clone();
        let mut h = History::default();
        h.execute(
            &mut s,
            &Command::MovePoint {
                object: 0,
                index: 1,
                to: DVec2::new(1.0, 5.0),
            },
        )
        .unwrap();
        match &s.objects[0] {
            SceneObject::Bezier(BezierObject { curve, .. }) => {
                assert_eq!(curve.points()[1], DVec2::new(1.0, 5.0))
            }
            _ => unreachable!(),
        }
        let after = s.clone();
        assert!(h.undo(&mut s));
        assert_eq!(s, before);
        assert!(h.redo(&mut s));
        assert_eq!(s, after);
        assert!(!h.redo(&mut s));
    }

    #[test]
    fn knots_weights_and_degrees() {
        let mut s = scene();
        let mut h = History::default();
        h.execute(
            &mut s,
            &Command::InsertKnot {
                object: 1,
                dir: Direction::U,
                knot: 1.5,
            },
        )
        .unwrap();
        h.execute(
            &mut s,
            &Command::SetWeight {
                object: 2,
                index: 1,
                weight: 2.0,
            },
        )
        .unwrap();
        h.execute(&mut s, &Command::ElevateDegree { object: 0 })
            .unwrap();
        h.execute(
            &mut s,
            &Command::ReduceDegree {
                object: 0,
                keep_ends: false,
            },
        )
        .unwrap();
        h.execute(
            &mut s,
            &Command::MoveKnot {
                object: 1,
                dir: Direction::U,
                index: 5,
                to: 1.6,
            },
        )
        .unwrap();
        h.execute(&mut s, &Command::Subdivide { object: 0, at: 0.5 })
            .unwrap();
        assert!(matches!(
            s.objects[0],
            SceneObject::BezierSpline(SplineObject { .. })
        ));
        // the join of the split curve moves with both segments
        h.execute(
            &mut s,
            &Command::MovePoint {
                object: 0,
                index: 3,
                to: DVec2::new(2.0, 9.0),
            },
        )
        .unwrap();
        if let SceneObject::BezierSpline(SplineObject { spline, .. }) = &s.objects[0] {
            assert_eq!(spline.segments()[0].end_point(), DVec2::new(2.0, 9.0));
            assert_eq!(spline.segments()[1].start_point(), DVec2::new(2.0, 9.0));
        }
        for _ in 0..7 {
            assert!(h.undo(&mut s));
        }
        assert_eq!(s, scene());
    }

    #[test]
    fn impossible_edits_are_refused_and_change_nothing() {
        let mut s = scene();
        let before = s.clone();
        let mut h = History::default();
        let refused = [
            Command::MoveKnot {
                object: 1,
                dir: Direction::U,
                index: 4,
                to: 2.5,
            }, // past its neighbour (knot 2)
            Command::InsertKnot {
                object: 1,
                dir: Direction::U,
                knot: 0.0,
            }, // multiplicity above the degree
            Command::SetWeight {
                object: 2,
                index: 0,
                weight: 0.0,
            },
            Command::SetWeight {
                object: 2,
                index: 0,
                weight: -1.0,
            },
            Command::MovePoint {
                object: 7,
                index: 0,
                to: DVec2::ZERO,
            },
            Command::MovePoint {
                object: 0,
                index: 9,
                to: DVec2::ZERO,
            },
            Command::MovePoint {
                object: 0,
                index: 0,
                to: DVec2::new(f64::NAN, 0.0),
            },
            Command::SetWeight {
                object: 0,
                index: 0,
                weight: 1.0,
            },
            Command::RemoveKnot {
                object: 1,
                dir: Direction::U,
                knot: 1.0,
                tol: 1e-12,
            },
        ];
        for c in &refused {
            let e = h.execute(&mut s, c).unwrap_err();
            assert!(!e.0.is_empty());
            assert_eq!(s, before, "{c:?} changed the scene");
        }
        // deleting below the minimum number of points
        let mut line = Scene {
            objects: vec![SceneObject::from(BezierObject::new(
                "l",
                BezierCurve::new(vec![DVec2::ZERO, DVec2::X]).unwrap(),
            ))]
            .into(),
        };
        assert!(
            h.execute(
                &mut line,
                &Command::DeletePoint {
                    object: 0,
                    index: 0
                }
            )
            .is_err()
        );
        assert!(!h.can_undo());
    }

    #[test]
    fn degree_joins_refinement_and_replacement() {
        let mut h = History::default();
        let mut s = scene();
        // a B-spline rebuilt on its points with another degree
        h.execute(
            &mut s,
            &Command::SetDegree {
                object: 1,
                degree: 2,
            },
        )
        .unwrap();
        let SceneObject::BSpline(BSplineObject { curve, .. }) = &s.objects[1] else {
            unreachable!()
        };
        assert_eq!((curve.degree(), curve.points().len()), (2, 6));
        // midpoint refinement keeps the curve and doubles the spans
        let before = curve.clone();
        h.execute(&mut s, &Command::RefineMidpoints { object: 1 })
            .unwrap();
        let SceneObject::BSpline(BSplineObject { curve, .. }) = &s.objects[1] else {
            unreachable!()
        };
        assert_eq!(
            curve.knots().distinct().len() - 1,
            2 * (before.knots().distinct().len() - 1)
        );
        for k in 0..=30 {
            let u = before.domain().global(f64::from(k) / 30.0);
            assert!((curve.eval(u) - before.eval(u)).length() < 1e-12);
        }
        // split the cubic, then make its join C2 and G1
        h.execute(&mut s, &Command::Subdivide { object: 0, at: 0.3 })
            .unwrap();
        h.execute(
            &mut s,
            &Command::MovePoint {
                object: 0,
                index: 4,
                to: DVec2::new(2.5, 3.0),
            },
        )
        .unwrap();
        for kind in [JoinKind::C2, JoinKind::G1 { beta1: 2.0 }] {
            h.execute(
                &mut s,
                &Command::MakeJoin {
                    object: 0,
                    join: 0,
                    kind,
                },
            )
            .unwrap();
        }
        let SceneObject::BezierSpline(SplineObject { spline, .. }) = &s.objects[0] else {
            unreachable!()
        };
        assert!(spline.geometric_continuity(0, 1e-9).unwrap().is_some());
        // joins out of range, and on objects without joins
        for bad in [
            Command::MakeJoin {
                object: 0,
                join: 1,
                kind: JoinKind::C1,
            },
            Command::MakeJoin {
                object: 2,
                join: 0,
                kind: JoinKind::C1,
            },
            Command::SetDegree {
                object: 1,
                degree: 0,
            },
            Command::RefineMidpoints { object: 0 },
        ] {
            let kept = s.clone();
            assert!(h.execute(&mut s, &bad).is_err(), "{bad:?}");
            assert_eq!(s, kept);
        }
        // a replacement keeps the name
        let with = Box::new(SceneObject::from(NurbsObject::new(
            "other",
            NurbsCurve::circle(DVec2::ZERO, 2.0).unwrap(),
        )));
        h.execute(&mut s, &Command::Replace { object: 2, with })
            .unwrap();
        assert_eq!(s.objects[2].name(), "circle");
        assert!(h.undo(&mut s));
        assert!(
            matches!(&s.objects[2], SceneObject::Nurbs(NurbsObject { curve, .. }) if (curve.eval(curve.domain().start()).length() - 1.0).abs() < 1e-12)
        );
    }
}
