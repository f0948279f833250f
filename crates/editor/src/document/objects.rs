//! The objects of a scene, shared: each is held by an [`Arc`] with a stable
//! id and a revision, so that copying a scene (for undo, for a command's
//! result) copies pointers, an edit deep-copies only the object it touches,
//! and caches know an object has changed by its revision alone.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::document::scene::SceneObject;

/// An object's identity: stable across edits, undo and redo, fresh for every
/// object added or read from a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ObjectId(u64);

/// An object's revision: changes whenever the object is edited. Ids and
/// revisions come from one counter, so a revision is never reused.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Revision(u64);

fn next() -> u64 {
    static COUNTER: AtomicU64 = AtomicU64::new(1);
    COUNTER.fetch_add(1, Ordering::Relaxed)
}

#[derive(Clone, Debug)]
struct Entry {
    id: ObjectId,
    rev: Revision,
    object: Arc<SceneObject>,
}

impl Entry {
    fn new(object: SceneObject) -> Self {
        Entry {
            id: ObjectId(next()),
            rev: Revision(next()),
            object: Arc::new(object),
        }
    }
}

/// The objects of a scene in drawing order. Indexing reads an object;
/// mutable indexing copies it first if a snapshot shares it
/// ([`Arc::make_mut`]) and gives it a new revision.
///
/// Two lists are equal when their objects are (ids and revisions aside).
///
/// ```
/// use casteljau_editor::document::{BezierObject, objects::ObjectList};
/// use casteljau::{glam::DVec2, BezierCurve};
/// let curve = BezierCurve::new(vec![DVec2::ZERO, DVec2::X]).unwrap();
/// let mut list = ObjectList::from(vec![BezierObject::new("line", curve).into()]);
/// let snapshot = list.clone(); // pointers only
/// let before = list.revision(0);
/// list[0].set_name("renamed".into());
/// assert_ne!(list.revision(0), before);
/// assert_eq!(list.id(0), snapshot.id(0));
/// assert_eq!(snapshot[0].name(), "line"); // the snapshot kept its copy
/// ```
#[derive(Clone, Debug, Default)]
pub struct ObjectList {
    entries: Vec<Entry>,
}

impl ObjectList {
    /// The number of objects.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// Object `i`, if there is one.
    pub fn get(&self, i: usize) -> Option<&SceneObject> {
        self.entries.get(i).map(|e| &*e.object)
    }

    /// The last object.
    pub fn last(&self) -> Option<&SceneObject> {
        self.entries.last().map(|e| &*e.object)
    }

    /// The objects in drawing order.
    pub fn iter(&self) -> Iter<'_> {
        Iter(self.entries.iter())
    }

    /// Adds an object at the end (with a fresh id).
    pub fn push(&mut self, object: SceneObject) {
        self.entries.push(Entry::new(object));
    }

    /// Inserts an object at position `i` (with a fresh id), the later ones
    /// moving up.
    ///
    /// # Panics
    /// If `i > len`, like [`Vec::insert`].
    pub fn insert(&mut self, i: usize, object: SceneObject) {
        self.entries.insert(i, Entry::new(object));
    }

    /// Removes object `i` and returns it.
    ///
    /// # Panics
    /// If `i` is out of range, like [`Vec::remove`].
    pub fn remove(&mut self, i: usize) -> SceneObject {
        let e = self.entries.remove(i);
        Arc::unwrap_or_clone(e.object)
    }

    /// A shared handle on object `i` (a pointer copied, not the object).
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn shared(&self, i: usize) -> Arc<SceneObject> {
        Arc::clone(&self.entries[i].object)
    }

    /// The id of object `i`.
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn id(&self, i: usize) -> ObjectId {
        self.entries[i].id
    }

    /// The revision of object `i`.
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn revision(&self, i: usize) -> Revision {
        self.entries[i].rev
    }

    /// The index of the object with id `id`.
    pub fn position(&self, id: ObjectId) -> Option<usize> {
        self.entries.iter().position(|e| e.id == id)
    }

    /// Whether `self` and `other` hold the same objects at the same
    /// revisions (a cheap test that nothing was edited in between).
    pub fn same_revisions(&self, other: &ObjectList) -> bool {
        self.entries.len() == other.entries.len()
            && self
                .entries
                .iter()
                .zip(&other.entries)
                .all(|(a, b)| a.id == b.id && a.rev == b.rev)
    }

    /// The heap memory of the objects this list holds alone or first (an
    /// object shared with `seen` is not counted again); `seen` collects
    /// the objects counted.
    pub(crate) fn heap_bytes(&self, seen: &mut std::collections::HashSet<usize>) -> usize {
        self.entries
            .iter()
            .filter(|e| seen.insert(Arc::as_ptr(&e.object) as usize))
            .map(|e| e.object.heap_bytes())
            .sum()
    }
}

impl std::ops::Index<usize> for ObjectList {
    type Output = SceneObject;
    fn index(&self, i: usize) -> &SceneObject {
        &self.entries[i].object
    }
}

impl std::ops::IndexMut<usize> for ObjectList {
    fn index_mut(&mut self, i: usize) -> &mut SceneObject {
        let e = &mut self.entries[i];
        e.rev = Revision(next());
        Arc::make_mut(&mut e.object)
    }
}

impl PartialEq for ObjectList {
    fn eq(&self, other: &Self) -> bool {
        self.entries.len() == other.entries.len()
            && self
                .entries
                .iter()
                .zip(&other.entries)
                .all(|(a, b)| Arc::ptr_eq(&a.object, &b.object) || a.object == b.object)
    }
}

impl From<Vec<SceneObject>> for ObjectList {
    fn from(objects: Vec<SceneObject>) -> Self {
        ObjectList {
            entries: objects.into_iter().map(Entry::new).collect(),
        }
    }
}

impl FromIterator<SceneObject> for ObjectList {
    fn from_iter<I: IntoIterator<Item = SceneObject>>(iter: I) -> Self {
        ObjectList {
            entries: iter.into_iter().map(Entry::new).collect(),
        }
    }
}

/// The objects of an [`ObjectList`] in drawing order.
#[derive(Clone, Debug)]
pub struct Iter<'a>(std::slice::Iter<'a, Entry>);

impl<'a> Iterator for Iter<'a> {
    type Item = &'a SceneObject;
    fn next(&mut self) -> Option<&'a SceneObject> {
        self.0.next().map(|e| &*e.object)
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        self.0.size_hint()
    }
}

impl DoubleEndedIterator for Iter<'_> {
    fn next_back(&mut self) -> Option<Self::Item> {
        self.0.next_back().map(|e| &*e.object)
    }
}

impl ExactSizeIterator for Iter<'_> {}

impl<'a> IntoIterator for &'a ObjectList {
    type Item = &'a SceneObject;
    type IntoIter = Iter<'a>;
    fn into_iter(self) -> Iter<'a> {
        self.iter()
    }
}

/// Written as the plain sequence of objects (the file format does not know
/// ids or revisions).
impl Serialize for ObjectList {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.iter())
    }
}

impl<'de> Deserialize<'de> for ObjectList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Ok(Vec::<SceneObject>::deserialize(d)?.into())
    }
}
