//! The document model: scenes share their objects, an edit copies the one
//! object it changes, and undo stays within its limits however long the
//! session.

use casteljau::surface::Direction;
use std::sync::Arc;

use casteljau::glam::DVec2;
use casteljau_editor::document::gallery::{benchmark, gallery};
#[allow(unused_imports)]
use casteljau_editor::document::{BSplineObject, BezierObject, NurbsObject, SplineObject};
use casteljau_editor::document::{Command, History, HistoryLimits, apply};

/// The `k`-th edit of a session on a curve of `n` points.
fn move_point(k: usize, n: usize) -> Command {
    Command::MovePoint {
        object: 0,
        index: (k * 37) % n,
        to: DVec2::new((k % 7) as f64 * 0.25 - 6.0, (k % 5) as f64 * 0.5),
    }
}

#[test]
fn an_edit_copies_only_the_object_it_changes() {
    let scene = gallery();
    let next = apply(
        &scene,
        &Command::MovePoint {
            object: 1,
            index: 2,
            to: DVec2::new(0.5, 0.5),
        },
    )
    .unwrap();
    for i in 0..scene.objects.len() {
        assert_eq!(next.objects.id(i), scene.objects.id(i));
        let shared = Arc::ptr_eq(&next.objects.shared(i), &scene.objects.shared(i));
        assert_eq!(shared, i != 1, "object {i}");
        assert_eq!(
            next.objects.revision(i) == scene.objects.revision(i),
            i != 1
        );
    }
    assert_ne!(next, scene);
}

#[test]
fn a_long_session_stays_within_the_undo_limits() {
    let limits = HistoryLimits {
        steps: 100,
        bytes: 1 << 20,
    };
    let mut history = History::with_limits(limits);
    let mut scene = benchmark(1000);
    // the scenes after each step, to compare what undo restores
    let mut states = vec![scene.clone()];
    for k in 0..2_000 {
        history.execute(&mut scene, &move_point(k, 1000)).unwrap();
        states.push(scene.clone());
        assert!(history.undo_steps() <= limits.steps);
        assert!(history.memory_bytes() <= limits.bytes);
    }
    // a 1,000-point B-spline holds about 24 KB: the byte limit binds first
    let kept = history.undo_steps();
    assert!(kept > 10 && kept < limits.steps, "{kept} steps kept");
    for back in 1..=kept {
        assert!(history.undo(&mut scene));
        assert_eq!(scene, states[states.len() - 1 - back]);
    }
    assert!(!history.undo(&mut scene));
    assert!(history.redo(&mut scene));
    assert_eq!(scene, states[states.len() - kept]);
}

#[test]
fn surface_drags_stay_within_the_undo_memory_limit() {
    use casteljau_editor::document::gallery::surface_benchmark;
    let limits = HistoryLimits {
        steps: 500,
        bytes: 1 << 20,
    };
    let mut history = History::with_limits(limits);
    // a 32 × 32 NURBS surface holds about 100 KB: the bytes bind first
    let mut scene = surface_benchmark(32);
    let mut states = vec![scene.clone()];
    for k in 0..200 {
        let cmd = Command::MovePoint3 {
            object: 0,
            index: (k * 37) % 1024,
            to: casteljau::glam::DVec3::new(0.0, 0.0, k as f64 * 0.01),
        };
        history.execute(&mut scene, &cmd).unwrap();
        states.push(scene.clone());
        assert!(
            history.memory_bytes() <= limits.bytes,
            "{}",
            history.memory_bytes()
        );
    }
    let kept = history.undo_steps();
    assert!(kept > 2 && kept < 200, "{kept} steps kept");
    for back in 1..=kept {
        assert!(history.undo(&mut scene));
        assert_eq!(scene, states[states.len() - 1 - back]);
    }
    assert!(!history.undo(&mut scene));
}

#[test]
fn the_default_limits_keep_a_thousand_steps() {
    let mut history = History::default();
    let mut scene = benchmark(100);
    for k in 0..3_000 {
        history.execute(&mut scene, &move_point(k, 100)).unwrap();
    }
    assert_eq!(history.undo_steps(), HistoryLimits::default().steps);
    assert!(history.memory_bytes() <= HistoryLimits::default().bytes);
}

#[test]
fn a_drag_is_one_undo_step() {
    let mut history = History::default();
    let mut scene = benchmark(50);
    let start = scene.clone();
    history.begin_gesture(&scene);
    assert!(history.in_gesture());
    for k in 0..200 {
        let to = DVec2::new(k as f64 * 0.01, 1.0);
        history
            .gesture_step(
                &mut scene,
                &Command::MovePoint {
                    object: 0,
                    index: 7,
                    to,
                },
            )
            .unwrap();
    }
    // a refused frame leaves the scene as the last accepted one
    let last = scene.clone();
    assert!(
        history
            .gesture_step(
                &mut scene,
                &Command::MovePoint {
                    object: 0,
                    index: 99,
                    to: DVec2::ZERO
                }
            )
            .is_err()
    );
    assert_eq!(scene, last);
    assert!(history.end_gesture(&scene));
    assert!(!history.in_gesture());
    assert_eq!(history.undo_steps(), 1);
    assert!(history.undo(&mut scene));
    assert_eq!(scene, start);
    assert!(history.redo(&mut scene));
    assert_eq!(scene, last);
    // a gesture that changes nothing leaves no step
    history.begin_gesture(&scene);
    assert!(!history.end_gesture(&scene));
    assert_eq!(history.undo_steps(), 1);
    // undo in the middle of a drag undoes the drag
    history.begin_gesture(&scene);
    let cmd = Command::MovePoint {
        object: 0,
        index: 3,
        to: DVec2::new(9.0, 9.0),
    };
    history.gesture_step(&mut scene, &cmd).unwrap();
    assert!(history.undo(&mut scene));
    assert_eq!(scene, last);
}

mod random_sessions {
    use super::*;
    use casteljau::glam::DVec3;
    use casteljau_editor::document::command::JoinKind;
    use casteljau_editor::{Scene, SceneObject};
    use proptest::prelude::*;

    /// One step of a session: an edit (sensible or not) or an undo/redo.
    #[derive(Clone, Debug)]
    enum Step {
        Edit(Command),
        Undo,
        Redo,
    }

    /// Numbers a user may type: ordinary ones, extreme ones, non-finite ones.
    fn number() -> impl Strategy<Value = f64> {
        prop_oneof![
            8 => -8.0..8.0f64,
            1 => Just(0.0),
            1 => Just(1e308),
            1 => Just(-1e-320),
            1 => Just(f64::NAN),
            1 => Just(f64::INFINITY),
        ]
    }

    fn dir() -> impl Strategy<Value = Direction> {
        prop_oneof![Just(Direction::U), Just(Direction::V)]
    }

    fn command() -> impl Strategy<Value = Command> {
        let o = 0usize..8;
        let i = 0usize..14;
        prop_oneof![
            (o.clone(), i.clone(), number(), number()).prop_map(|(object, index, x, y)| {
                Command::MovePoint {
                    object,
                    index,
                    to: DVec2::new(x, y),
                }
            }),
            (o.clone(), i.clone(), number(), number(), number()).prop_map(
                |(object, index, x, y, z)| {
                    Command::MovePoint3 {
                        object,
                        index,
                        to: DVec3::new(x, y, z),
                    }
                }
            ),
            (o.clone(), i.clone(), number(), number()).prop_map(|(object, index, x, y)| {
                Command::InsertPoint {
                    object,
                    index,
                    at: DVec2::new(x, y),
                }
            }),
            (o.clone(), i.clone())
                .prop_map(|(object, index)| Command::DeletePoint { object, index }),
            (o.clone(), i.clone(), number()).prop_map(|(object, index, weight)| {
                Command::SetWeight {
                    object,
                    index,
                    weight,
                }
            }),
            (o.clone(), dir(), number()).prop_map(|(object, dir, knot)| Command::InsertKnot {
                object,
                dir,
                knot
            }),
            (o.clone(), dir(), number(), number()).prop_map(|(object, dir, knot, tol)| {
                Command::RemoveKnot {
                    object,
                    dir,
                    knot,
                    tol,
                }
            }),
            (o.clone(), dir(), i.clone(), number()).prop_map(|(object, dir, index, to)| {
                Command::MoveKnot {
                    object,
                    dir,
                    index,
                    to,
                }
            }),
            (
                o.clone(),
                prop::collection::vec(0usize..20, 0..5),
                number(),
                number()
            )
                .prop_map(|(object, indices, x, y)| Command::TranslatePoints3 {
                    object,
                    indices,
                    by: DVec3::new(x, y, 0.5),
                }),
            (
                o.clone(),
                prop::collection::vec((number(), number()), 0..20)
            )
                .prop_map(|(object, pts)| Command::SetPoints3 {
                    object,
                    points: pts
                        .into_iter()
                        .map(|(x, y)| DVec3::new(x, y, 1.0))
                        .collect(),
                }),
            (o.clone(), number(), number()).prop_map(|(object, u, v)| Command::SplitSurface {
                object,
                at: DVec2::new(u, v),
            }),
            o.clone()
                .prop_map(|object| Command::ElevateDegree { object }),
            (o.clone(), any::<bool>())
                .prop_map(|(object, keep_ends)| Command::ReduceDegree { object, keep_ends }),
            (o.clone(), number()).prop_map(|(object, at)| Command::Subdivide { object, at }),
            (o.clone(), 0usize..9)
                .prop_map(|(object, degree)| Command::SetDegree { object, degree }),
            (o.clone(), 0usize..3).prop_map(|(object, join)| Command::MakeJoin {
                object,
                join,
                kind: JoinKind::C2
            }),
            o.clone()
                .prop_map(|object| Command::RefineMidpoints { object }),
            (o.clone(), "[a-z]{0,8}").prop_map(|(object, name)| Command::Rename { object, name }),
            o.prop_map(|object| Command::RemoveObject { object }),
        ]
    }

    fn step() -> impl Strategy<Value = Step> {
        prop_oneof![
            6 => command().prop_map(Step::Edit),
            1 => Just(Step::Undo),
            1 => Just(Step::Redo),
        ]
    }

    /// Every curve and surface of the scene evaluates to finite points over
    /// its domain.
    fn finite(s: &Scene) -> bool {
        s.objects.iter().all(|o| {
            if let Some(s) = o.param_surface() {
                let (du, dv) = s.domain();
                return (0..=4).all(|a| {
                    (0..=4).all(|b| {
                        let (x, y) = (f64::from(a) / 4.0, f64::from(b) / 4.0);
                        s.eval(du.global(x), dv.global(y)).is_finite()
                    })
                });
            }
            let d = o.domain();
            (0..=8).all(|k| {
                let u = d.global(f64::from(k) / 8.0);
                match o {
                    SceneObject::SpaceCurve(BSplineObject { curve, .. }) => {
                        curve.eval(u).is_finite()
                    }
                    _ => casteljau_editor::draw::eval2(o, u).is_finite(),
                }
            })
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn random_edits_and_undos_keep_the_document_whole(steps in prop::collection::vec(step(), 1..40)) {
            let mut history = History::default();
            let mut first = gallery();
            first.objects.push(casteljau_editor::document::gallery::surface_patch().unwrap());
            first.objects.push(casteljau_editor::document::gallery::gregory_patch().unwrap());
            first.objects.push(casteljau_editor::document::gallery::hierarchical_patch().unwrap());
            let mut scene = first.clone();
            for s in &steps {
                match s {
                    Step::Edit(c) => {
                        let before = scene.clone();
                        if history.execute(&mut scene, c).is_err() {
                            // a refused edit leaves the document as it was
                            prop_assert_eq!(&scene, &before);
                        }
                    }
                    Step::Undo => { history.undo(&mut scene); }
                    Step::Redo => { history.redo(&mut scene); }
                }
                prop_assert!(finite(&scene), "after {:?}", s);
            }
            while history.undo(&mut scene) {}
            prop_assert_eq!(&scene, &first);
        }
    }
}
