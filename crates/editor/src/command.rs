//! Every edit of a scene is a [`Command`]; [`History`] applies commands,
//! refuses impossible ones with a message (the document stays as it was),
//! and undoes and redoes them.

use casteljau::glam::{DVec2, DVec3};
use casteljau::{BSplineCurve, Error, KnotVector, NurbsCurve};

use crate::scene::{Scene, SceneObject};

/// One edit of the scene.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Appends an object.
    AddObject(SceneObject),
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
        /// The knot value.
        knot: f64,
    },
    /// Removes one copy of a knot if the curve moves by at most `tol`.
    RemoveKnot {
        /// The object index.
        object: usize,
        /// The knot value.
        knot: f64,
        /// The largest allowed change of the control points.
        tol: f64,
    },
    /// Moves knot `index` of a B-spline (between its neighbours).
    MoveKnot {
        /// The object index.
        object: usize,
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

/// The continuity a join is made to have.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JoinKind {
    /// Equal first derivatives.
    C1,
    /// Equal first and second derivatives.
    C2,
    /// Tangent continuity with the speed ratio `beta1 > 0`.
    G1 {
        /// The ratio of the derivatives.
        beta1: f64,
    },
    /// Curvature continuity with the shape parameters `beta1 > 0`, `beta2`.
    G2 {
        /// The first shape parameter.
        beta1: f64,
        /// The second shape parameter.
        beta2: f64,
    },
}

impl JoinKind {
    /// The continuity in words, rounded: `C1`, `G1 (β1 = 1.50)`.
    pub fn describe(&self) -> String {
        match *self {
            JoinKind::C1 => "C1".into(),
            JoinKind::C2 => "C2".into(),
            JoinKind::G1 { beta1 } => format!("G1 (β1 = {beta1:.2})"),
            JoinKind::G2 { beta1, beta2 } => format!("G2 (β1 = {beta1:.2}, β2 = {beta2:.2})"),
        }
    }
}

/// Why a command was refused: a message for the status bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Refused(pub String);

impl std::fmt::Display for Refused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Refused {}

impl From<Error> for Refused {
    fn from(e: Error) -> Self {
        Refused(e.to_string())
    }
}

fn refuse<T>(msg: &str) -> Result<T, Refused> {
    Err(Refused(msg.to_owned()))
}

/// The removal tolerance to offer for a knot whose removal moves the curve
/// by `achieved`: that bound rounded up to two significant digits.
pub fn removal_tolerance_for(achieved: f64) -> f64 {
    if !(achieved > 0.0 && achieved.is_finite()) {
        return achieved.max(0.0);
    }
    let scale = 10f64.powi(achieved.log10().floor() as i32 - 1);
    let t = (achieved / scale).ceil() * scale;
    // rounding in the scale must not land below the bound
    if t < achieved { t * (1.0 + 1e-12) } else { t }
}

/// The tolerance that removes `knot` from object `i` of `scene`, if the
/// object has that knot and only the tolerance stands in the way.
pub fn tolerance_to_remove(scene: &Scene, i: usize, knot: f64) -> Option<f64> {
    let bound = match scene.objects.get(i)? {
        SceneObject::BSpline { curve, .. } => curve.remove_knot(knot, f64::MAX).ok()?.error,
        SceneObject::Nurbs { curve, .. } => curve.remove_knot(knot, f64::MAX).ok()?.error,
        SceneObject::SpaceCurve { curve, .. } => curve.remove_knot(knot, f64::MAX).ok()?.error,
        _ => return None,
    };
    Some(removal_tolerance_for(bound))
}

/// Applies `cmd` to a copy of `scene` and returns it, or why not.
///
/// # Errors
/// [`Refused`] with a message for impossible edits: an index out of range,
/// a knot moved past its neighbours, a multiplicity above the degree, a
/// weight ≤ 0, fewer points than the curve needs, a command that does not
/// fit the object.
pub fn apply(scene: &Scene, cmd: &Command) -> Result<Scene, Refused> {
    let mut next = scene.clone();
    let len = next.objects.len();
    let object = |i: usize| -> Result<usize, Refused> {
        if i < len {
            Ok(i)
        } else {
            refuse(&format!("there is no object {i}"))
        }
    };
    match cmd {
        Command::AddObject(o) => next.objects.push(o.clone()),
        Command::RemoveObject { object: i } => {
            next.objects.remove(object(*i)?);
        }
        Command::Rename { object: i, name } => next.objects[object(*i)?].set_name(name.clone()),
        Command::MovePoint {
            object: i,
            index,
            to,
        } => {
            let o = &mut next.objects[object(*i)?];
            match o {
                SceneObject::Bezier { curve, .. } => curve.set_point(*index, *to)?,
                SceneObject::BSpline { curve, .. } => curve.set_point(*index, *to)?,
                SceneObject::Nurbs { curve, .. } => {
                    if *index >= curve.points().len() {
                        return refuse(&format!("there is no control point {index}"));
                    }
                    curve.set_point(*index, *to)?;
                }
                SceneObject::BezierSpline { spline, .. } => {
                    if *index >= spline.joined_points().len() {
                        return refuse(&format!("there is no control point {index}"));
                    }
                    spline.set_joined_point(*index, *to)?;
                }
                SceneObject::SpaceCurve { .. } => {
                    return refuse("a space curve moves by 3D points");
                }
            }
        }
        Command::MovePoint3 {
            object: i,
            index,
            to,
        } => match &mut next.objects[object(*i)?] {
            SceneObject::SpaceCurve { curve, .. } => curve.set_point(*index, *to)?,
            _ => return refuse("only space curves have 3D points"),
        },
        Command::InsertPoint {
            object: i,
            index,
            at,
        } => match &mut next.objects[object(*i)?] {
            SceneObject::Bezier { curve, .. } => curve.insert_point(*index, *at)?,
            _ => return refuse("points are inserted into Bézier curves; B-splines take knots"),
        },
        Command::DeletePoint { object: i, index } => match &mut next.objects[object(*i)?] {
            SceneObject::Bezier { curve, .. } => {
                if curve.degree() < 2 {
                    return refuse("a curve needs at least two control points");
                }
                curve.remove_point(*index)?;
            }
            _ => return refuse("points are deleted from Bézier curves; B-splines lose knots"),
        },
        Command::SetWeight {
            object: i,
            index,
            weight,
        } => match &mut next.objects[object(*i)?] {
            SceneObject::Nurbs { curve, .. } => {
                if !(*weight > 0.0 && weight.is_finite()) {
                    return refuse("weights must be positive");
                }
                if *index >= curve.weights().len() {
                    return refuse(&format!("there is no control point {index}"));
                }
                curve.set_weight(*index, *weight)?;
            }
            _ => return refuse("only NURBS curves have weights"),
        },
        Command::InsertKnot { object: i, knot } => match &mut next.objects[object(*i)?] {
            SceneObject::BSpline { curve, .. } => *curve = curve.insert_knot(*knot)?,
            SceneObject::Nurbs { curve, .. } => *curve = curve.insert_knot(*knot)?,
            SceneObject::SpaceCurve { curve, .. } => *curve = curve.insert_knot(*knot)?,
            _ => return refuse("only B-splines and NURBS have knots"),
        },
        Command::RemoveKnot {
            object: i,
            knot,
            tol,
        } => {
            let o = &mut next.objects[object(*i)?];
            let result = match o {
                SceneObject::BSpline { curve, .. } => {
                    curve.remove_knot(*knot, *tol).map(|r| *curve = r.curve)
                }
                SceneObject::Nurbs { curve, .. } => {
                    curve.remove_knot(*knot, *tol).map(|r| *curve = r.curve)
                }
                SceneObject::SpaceCurve { curve, .. } => {
                    curve.remove_knot(*knot, *tol).map(|r| *curve = r.curve)
                }
                _ => return refuse("only B-splines and NURBS have knots"),
            };
            match result {
                Err(Error::ToleranceNotMet { achieved }) => {
                    return refuse(&format!(
                        "removing the knot {knot:.4} moves the curve by up to {achieved:.2e}, \
                         more than the removal tolerance {tol:.2e}; a tolerance of {:.2e} removes it",
                        removal_tolerance_for(achieved)
                    ));
                }
                r => r?,
            }
        }
        Command::MoveKnot {
            object: i,
            index,
            to,
        } => {
            let moved = |k: &KnotVector| -> Result<KnotVector, Refused> {
                let mut t = k.knots().to_vec();
                let slot = t
                    .get_mut(*index)
                    .ok_or_else(|| Refused(format!("there is no knot {index}")))?;
                *slot = *to;
                KnotVector::new(t, k.degree()).map_err(|e| match e {
                    Error::Knots(casteljau::KnotError::Decreasing { .. }) => {
                        Refused("a knot cannot pass its neighbours".into())
                    }
                    Error::Knots(casteljau::KnotError::MultiplicityTooHigh { max, .. }) => {
                        Refused(format!("a knot may appear at most {max} times there"))
                    }
                    e => e.into(),
                })
            };
            match &mut next.objects[object(*i)?] {
                SceneObject::BSpline { curve, .. } => {
                    *curve = BSplineCurve::new(moved(curve.knots())?, curve.points().to_vec())?
                }
                SceneObject::SpaceCurve { curve, .. } => {
                    *curve = BSplineCurve::new(moved(curve.knots())?, curve.points().to_vec())?
                }
                SceneObject::Nurbs { curve, .. } => {
                    *curve = NurbsCurve::new(
                        moved(curve.knots())?,
                        curve.points().to_vec(),
                        curve.weights().to_vec(),
                    )?
                }
                _ => return refuse("only B-splines and NURBS have knots"),
            }
        }
        Command::ElevateDegree { object: i } => match &mut next.objects[object(*i)?] {
            SceneObject::Bezier { curve, .. } => *curve = curve.elevate()?,
            SceneObject::BSpline { curve, .. } => *curve = curve.elevate()?,
            SceneObject::Nurbs { curve, .. } => *curve = curve.elevate()?,
            SceneObject::SpaceCurve { curve, .. } => *curve = curve.elevate()?,
            SceneObject::BezierSpline { .. } => return refuse("elevate the segments one by one"),
        },
        Command::ReduceDegree {
            object: i,
            keep_ends,
        } => match &mut next.objects[object(*i)?] {
            SceneObject::Bezier { curve, .. } => {
                *curve = if *keep_ends {
                    curve.reduce_keep_ends()?.curve
                } else {
                    curve.reduce()?.curve
                }
            }
            _ => return refuse("degree reduction applies to Bézier curves"),
        },
        Command::Subdivide { object: i, at } => {
            let idx = object(*i)?;
            let replacement = match &next.objects[idx] {
                SceneObject::Bezier { name, curve } => {
                    let (l, r) = curve.subdivide(*at)?;
                    SceneObject::BezierSpline {
                        name: name.clone(),
                        spline: casteljau::BezierSpline::new(vec![l, r])?,
                    }
                }
                _ => return refuse("subdivision at a parameter applies to Bézier curves"),
            };
            next.objects[idx] = replacement;
        }
        Command::SetDegree { object: i, degree } => {
            let d = *degree;
            let knots = |m: usize| -> Result<KnotVector, Refused> {
                if d == 0 || d >= m {
                    return Err(Refused(format!(
                        "the degree must be between 1 and {} for {m} control points",
                        m - 1
                    )));
                }
                Ok(KnotVector::clamped(m, d, 0.0, (m - d) as f64)?)
            };
            match &mut next.objects[object(*i)?] {
                SceneObject::BSpline { curve, .. } => {
                    let p = curve.points().to_vec();
                    *curve = BSplineCurve::new(knots(p.len())?, p)?
                }
                SceneObject::SpaceCurve { curve, .. } => {
                    let p = curve.points().to_vec();
                    *curve = BSplineCurve::new(knots(p.len())?, p)?
                }
                SceneObject::Nurbs { curve, .. } => {
                    let (p, w) = (curve.points().to_vec(), curve.weights().to_vec());
                    *curve = NurbsCurve::new(knots(p.len())?, p, w)?
                }
                _ => {
                    return refuse(
                        "the degree of a Bézier curve changes by elevation or reduction",
                    );
                }
            }
        }
        Command::MakeJoin {
            object: i,
            join,
            kind,
        } => match &mut next.objects[object(*i)?] {
            SceneObject::BezierSpline { spline, .. } => {
                if *join + 1 >= spline.len() {
                    return Err(Refused(format!(
                        "a spline of {} segments has joins 0 to {}",
                        spline.len(),
                        spline.len().saturating_sub(2)
                    )));
                }
                match *kind {
                    JoinKind::C1 => spline.make_ck(*join, 1)?,
                    JoinKind::C2 => spline.make_ck(*join, 2)?,
                    JoinKind::G1 { beta1 } => spline.make_g1(*join, beta1)?,
                    JoinKind::G2 { beta1, beta2 } => spline.make_g2(*join, beta1, beta2)?,
                }
            }
            _ => return refuse("joins belong to Bézier splines (subdivide a Bézier curve first)"),
        },
        Command::Replace { object: i, with } => {
            let idx = object(*i)?;
            let name = next.objects[idx].name().to_owned();
            let mut o = (**with).clone();
            o.set_name(name);
            next.objects[idx] = o;
        }
        Command::RefineMidpoints { object: i } => {
            let mids = |k: &KnotVector| -> Vec<f64> {
                let d = k.domain();
                k.distinct()
                    .windows(2)
                    .map(|w| 0.5 * (w[0].0 + w[1].0))
                    .filter(|m| *m > d.start() && *m < d.end())
                    .collect()
            };
            match &mut next.objects[object(*i)?] {
                SceneObject::BSpline { curve, .. } => {
                    *curve = curve.refine(&mids(curve.knots()))?
                }
                SceneObject::SpaceCurve { curve, .. } => {
                    *curve = curve.refine(&mids(curve.knots()))?
                }
                SceneObject::Nurbs { curve, .. } => *curve = curve.refine(&mids(curve.knots()))?,
                _ => return refuse("corner cutting applies to B-splines and NURBS"),
            }
        }
    }
    Ok(next)
}

/// How much undo may hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HistoryLimits {
    /// The most undo steps kept (older ones are dropped first).
    pub steps: usize,
    /// The most memory, in bytes, that the undo and redo snapshots may hold
    /// beyond the current scene (objects they share with it or with each
    /// other count once); older steps are dropped first.
    pub bytes: usize,
}

impl Default for HistoryLimits {
    /// 1,000 steps and 256 MiB.
    fn default() -> Self {
        HistoryLimits {
            steps: 1_000,
            bytes: 256 << 20,
        }
    }
}

/// Applied commands with undo and redo. A step is a snapshot of the scene,
/// which copies pointers only: the objects an edit did not touch are shared
/// by every snapshot ([`crate::objects::ObjectList`]). The steps kept are
/// bounded by [`HistoryLimits`].
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: std::collections::VecDeque<Scene>,
    redo: Vec<Scene>,
    limits: HistoryLimits,
    /// The scene when the gesture in progress began.
    gesture: Option<Scene>,
}

impl History {
    /// An empty history with the given limits.
    pub fn with_limits(limits: HistoryLimits) -> Self {
        History {
            limits,
            ..History::default()
        }
    }

    /// Applies `cmd` to `scene`; on success the old scene can be restored by
    /// [`History::undo`] and the redo stack is cleared.
    ///
    /// # Errors
    /// [`Refused`]: `scene` is left as it was.
    pub fn execute(&mut self, scene: &mut Scene, cmd: &Command) -> Result<(), Refused> {
        self.end_gesture(scene);
        let next = apply(scene, cmd)?;
        let before = std::mem::replace(scene, next);
        self.record(before, scene);
        Ok(())
    }

    /// Records an edit made outside [`History::execute`] (a drag applied
    /// frame by frame, a replaced scene): `before` is the scene as it was
    /// when it began, `now` the scene after it.
    pub fn record(&mut self, before: Scene, now: &Scene) {
        self.undo.push_back(before);
        self.redo.clear();
        self.trim(now);
    }

    /// Begins a gesture (a drag): the edits until [`History::end_gesture`]
    /// coalesce into one undo step. A gesture already open is ended first.
    pub fn begin_gesture(&mut self, scene: &Scene) {
        self.end_gesture(scene);
        self.gesture = Some(scene.clone());
    }

    /// One frame of the gesture: `cmd` applied to `scene` without an undo
    /// step of its own (outside a gesture, the same as [`History::execute`]).
    ///
    /// # Errors
    /// [`Refused`]: `scene` is left as it was (the gesture goes on).
    pub fn gesture_step(&mut self, scene: &mut Scene, cmd: &Command) -> Result<(), Refused> {
        if self.gesture.is_none() {
            return self.execute(scene, cmd);
        }
        *scene = apply(scene, cmd)?;
        Ok(())
    }

    /// Ends the gesture: one undo step if it changed the scene. Returns
    /// whether it did (false without a gesture).
    pub fn end_gesture(&mut self, scene: &Scene) -> bool {
        let Some(before) = self.gesture.take() else {
            return false;
        };
        // revisions first: equal ones mean nothing was touched
        let changed = !before.objects.same_revisions(&scene.objects) && before != *scene;
        if changed {
            self.record(before, scene);
        }
        changed
    }

    /// Whether a gesture is in progress.
    pub fn in_gesture(&self) -> bool {
        self.gesture.is_some()
    }

    /// Drops the oldest steps beyond the limits.
    fn trim(&mut self, now: &Scene) {
        while self.undo.len() > self.limits.steps {
            self.undo.pop_front();
        }
        while !self.undo.is_empty() && self.memory_bytes(now) > self.limits.bytes {
            self.undo.pop_front();
        }
    }

    /// The memory the undo and redo steps hold beyond `now` (an estimate
    /// from the objects' control data, [`SceneObject::heap_bytes`]).
    pub fn memory_bytes(&self, now: &Scene) -> usize {
        let mut seen = std::collections::HashSet::new();
        let _ = now.objects.heap_bytes(&mut seen);
        self.undo
            .iter()
            .chain(&self.redo)
            .map(|s| s.objects.heap_bytes(&mut seen))
            .sum()
    }

    /// The number of undo steps.
    pub fn undo_steps(&self) -> usize {
        self.undo.len()
    }

    /// Restores the scene before the last command (a gesture in progress
    /// ends first, so that it is the step undone); false if there is none.
    pub fn undo(&mut self, scene: &mut Scene) -> bool {
        self.end_gesture(scene);
        match self.undo.pop_back() {
            Some(prev) => {
                self.redo.push(std::mem::replace(scene, prev));
                true
            }
            None => false,
        }
    }

    /// Re-applies the last undone command; false if there is none.
    pub fn redo(&mut self, scene: &mut Scene) -> bool {
        self.end_gesture(scene);
        match self.redo.pop() {
            Some(next) => {
                self.undo.push_back(std::mem::replace(scene, next));
                true
            }
            None => false,
        }
    }

    /// Whether [`History::undo`] would do something.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether [`History::redo`] would do something.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use casteljau::{BezierCurve, KnotVector};

    fn scene() -> Scene {
        Scene {
            objects: vec![
                SceneObject::Bezier {
                    name: "cubic".into(),
                    curve: BezierCurve::new(vec![
                        DVec2::ZERO,
                        DVec2::new(1.0, 2.0),
                        DVec2::new(3.0, 2.0),
                        DVec2::new(4.0, 0.0),
                    ])
                    .unwrap(),
                },
                SceneObject::BSpline {
                    name: "spline".into(),
                    curve: BSplineCurve::new(
                        KnotVector::clamped(6, 3, 0.0, 3.0).unwrap(),
                        (0..6)
                            .map(|i| DVec2::new(i as f64, (i % 2) as f64))
                            .collect(),
                    )
                    .unwrap(),
                },
                SceneObject::Nurbs {
                    name: "circle".into(),
                    curve: NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap(),
                },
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
            SceneObject::Bezier { curve, .. } => {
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
                index: 5,
                to: 1.6,
            },
        )
        .unwrap();
        h.execute(&mut s, &Command::Subdivide { object: 0, at: 0.5 })
            .unwrap();
        assert!(matches!(s.objects[0], SceneObject::BezierSpline { .. }));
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
        if let SceneObject::BezierSpline { spline, .. } = &s.objects[0] {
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
                index: 4,
                to: 2.5,
            }, // past its neighbour (knot 2)
            Command::InsertKnot {
                object: 1,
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
            objects: vec![SceneObject::Bezier {
                name: "l".into(),
                curve: BezierCurve::new(vec![DVec2::ZERO, DVec2::X]).unwrap(),
            }]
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
        let SceneObject::BSpline { curve, .. } = &s.objects[1] else {
            unreachable!()
        };
        assert_eq!((curve.degree(), curve.points().len()), (2, 6));
        // midpoint refinement keeps the curve and doubles the spans
        let before = curve.clone();
        h.execute(&mut s, &Command::RefineMidpoints { object: 1 })
            .unwrap();
        let SceneObject::BSpline { curve, .. } = &s.objects[1] else {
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
        let SceneObject::BezierSpline { spline, .. } = &s.objects[0] else {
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
        let with = Box::new(SceneObject::Nurbs {
            name: "other".into(),
            curve: NurbsCurve::circle(DVec2::ZERO, 2.0).unwrap(),
        });
        h.execute(&mut s, &Command::Replace { object: 2, with })
            .unwrap();
        assert_eq!(s.objects[2].name(), "circle");
        assert!(h.undo(&mut s));
        assert!(
            matches!(&s.objects[2], SceneObject::Nurbs { curve, .. } if (curve.eval(curve.domain().start()).length() - 1.0).abs() < 1e-12)
        );
    }

    #[test]
    fn the_offered_removal_tolerance_covers_the_bound_in_two_digits() {
        for (bound, want) in [
            (1.234e-3, 1.3e-3),
            (9.91e-7, 1.0e-6),
            (5.0, 5.0),
            (0.0, 0.0),
        ] {
            let t = removal_tolerance_for(bound);
            assert!(t >= bound, "{bound}: {t}");
            assert!(
                (t - want).abs() <= 1e-12 * want.max(1.0),
                "{bound}: {t} vs {want}"
            );
        }
    }
}
