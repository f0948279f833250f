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
    /// from the objects' control data, [`crate::document::ObjectKind::heap_bytes`]).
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
