//! Undo and redo: [`History`] applies [`Command`]s to a [`Scene`], keeps
//! bounded snapshots (they share every object an edit did not touch), and
//! coalesces a gesture (a drag) into one step.

use super::command::{Command, Refused, apply};
use super::scene::Scene;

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
/// by every snapshot ([`crate::document::objects::ObjectList`]). The steps kept are
/// bounded by [`HistoryLimits`].
///
/// Each step keeps, beside its snapshot, the memory of the objects it holds
/// that its neighbour towards the current scene does not (an edit's old
/// objects): as an object lives in one unbroken run of the snapshots, these
/// add up to the memory of the whole history, kept up to date at the cost
/// of one scene per step.
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: std::collections::VecDeque<Step>,
    redo: Vec<Step>,
    /// The sum of the steps' own memory.
    bytes: usize,
    limits: HistoryLimits,
    /// The scene when the gesture in progress began.
    gesture: Option<Scene>,
}

/// A snapshot and the memory of the objects it holds beyond its neighbour
/// towards the current scene.
#[derive(Clone, Debug)]
struct Step {
    scene: Scene,
    bytes: usize,
}

impl Step {
    /// `scene`, whose neighbour towards the current scene is `toward`.
    fn new(scene: Scene, toward: &Scene) -> Self {
        let mut seen = std::collections::HashSet::new();
        let _ = toward.objects.heap_bytes(&mut seen);
        let bytes = scene.objects.heap_bytes(&mut seen);
        Step { scene, bytes }
    }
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
        let step = Step::new(before, now);
        self.bytes += step.bytes;
        self.undo.push_back(step);
        for s in self.redo.drain(..) {
            self.bytes -= s.bytes;
        }
        self.trim();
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

    /// Drops the oldest steps beyond the limits (the oldest step is
    /// nobody's neighbour towards the current scene: dropping it changes no
    /// other step's memory).
    fn trim(&mut self) {
        while self.undo.len() > self.limits.steps
            || (!self.undo.is_empty() && self.bytes > self.limits.bytes)
        {
            if let Some(s) = self.undo.pop_front() {
                self.bytes -= s.bytes;
            }
        }
    }

    /// The memory the undo and redo steps hold beyond the current scene
    /// (an estimate from the objects' control data,
    /// [`crate::document::ObjectKind::heap_bytes`]; an object shared by
    /// several steps counts once).
    pub fn memory_bytes(&self) -> usize {
        self.bytes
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
                self.bytes -= prev.bytes;
                let old = std::mem::replace(scene, prev.scene);
                let step = Step::new(old, scene);
                self.bytes += step.bytes;
                self.redo.push(step);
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
                self.bytes -= next.bytes;
                let old = std::mem::replace(scene, next.scene);
                let step = Step::new(old, scene);
                self.bytes += step.bytes;
                self.undo.push_back(step);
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
    use crate::document::gallery::gallery;
    use casteljau::glam::DVec2;
    use proptest::prelude::*;

    /// The memory of the history counted from scratch: every object of the
    /// undo and redo snapshots once, less those of the current scene.
    fn counted(h: &History, now: &Scene) -> usize {
        let mut seen = std::collections::HashSet::new();
        let _ = now.objects.heap_bytes(&mut seen);
        h.undo
            .iter()
            .chain(&h.redo)
            .map(|s| s.scene.objects.heap_bytes(&mut seen))
            .sum()
    }

    proptest! {
        #[test]
        fn the_kept_memory_is_what_the_snapshots_hold(
            ops in proptest::collection::vec((0u8..6, 0usize..4, -3.0f64..3.0), 1..80),
            steps in 3usize..20,
        ) {
            let mut h = History::with_limits(HistoryLimits { steps, bytes: usize::MAX });
            let mut scene = gallery();
            for (op, object, x) in ops {
                let object = object % scene.objects.len().max(1);
                match op {
                    0 | 1 => {
                        let _ = h.execute(&mut scene, &Command::MovePoint {
                            object,
                            index: 0,
                            to: DVec2::new(x, 1.0),
                        });
                    }
                    2 => {
                        let o = gallery().objects[object % 4].clone();
                        h.execute(&mut scene, &Command::AddObject(o)).unwrap();
                    }
                    3 if scene.objects.len() > 1 => {
                        h.execute(&mut scene, &Command::RemoveObject { object }).unwrap();
                    }
                    4 => {
                        h.undo(&mut scene);
                    }
                    _ => {
                        h.redo(&mut scene);
                    }
                }
                prop_assert_eq!(h.memory_bytes(), counted(&h, &scene));
                prop_assert!(h.undo_steps() <= steps);
            }
        }
    }
}
