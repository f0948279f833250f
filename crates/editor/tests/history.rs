//! The document model: scenes share their objects, an edit copies the one
//! object it changes, and undo stays within its limits however long the
//! session.

use std::sync::Arc;

use casteljau::glam::DVec2;
use casteljau_editor::command::{Command, History, HistoryLimits, apply};
use casteljau_editor::gallery::{benchmark, gallery};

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
        assert!(history.memory_bytes(&scene) <= limits.bytes);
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
fn the_default_limits_keep_a_thousand_steps() {
    let mut history = History::default();
    let mut scene = benchmark(100);
    for k in 0..3_000 {
        history.execute(&mut scene, &move_point(k, 100)).unwrap();
    }
    assert_eq!(history.undo_steps(), HistoryLimits::default().steps);
    assert!(history.memory_bytes(&scene) <= HistoryLimits::default().bytes);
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
