//! Files on the desktop: the dialogs that choose them ([`FileDialogs`]:
//! native ones, or scripted answers for tests and scripts) and the list of
//! recent scene files ([`Recent`]), kept between runs in the user's
//! configuration folder.

use std::collections::VecDeque;
use std::path::{Path, PathBuf};

/// What a file dialog is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Purpose {
    /// Choose a scene file to open.
    Open,
    /// Choose where to save the scene.
    Save,
    /// Choose where to write an export with this extension.
    Export(&'static str),
    /// Choose a mesh file to import.
    ImportMesh,
}

/// Asks the user for a file.
pub trait FileDialogs {
    /// A file for `purpose`, starting from `suggested` (a folder and a
    /// name); `None` when the user cancels.
    fn choose(&mut self, purpose: Purpose, suggested: &Path) -> Option<PathBuf>;
}

/// Answers given in advance, one per question, then cancels (for tests
/// and scripts; also the editor's default where there are no dialogs).
#[derive(Clone, Debug, Default)]
pub struct Scripted {
    answers: VecDeque<Option<PathBuf>>,
    /// The questions asked so far.
    pub asked: Vec<(Purpose, PathBuf)>,
}

impl Scripted {
    /// Dialogs that answer `answers` in turn (`None`: the user cancels).
    pub fn new(answers: impl IntoIterator<Item = Option<PathBuf>>) -> Self {
        Scripted {
            answers: answers.into_iter().collect(),
            asked: Vec::new(),
        }
    }
}

impl FileDialogs for Scripted {
    fn choose(&mut self, purpose: Purpose, suggested: &Path) -> Option<PathBuf> {
        self.asked.push((purpose, suggested.to_owned()));
        self.answers.pop_front().flatten()
    }
}

/// The operating system's file dialogs.
#[cfg(not(target_arch = "wasm32"))]
#[derive(Clone, Copy, Debug, Default)]
pub struct Native;

#[cfg(not(target_arch = "wasm32"))]
impl FileDialogs for Native {
    fn choose(&mut self, purpose: Purpose, suggested: &Path) -> Option<PathBuf> {
        let mut d = rfd::FileDialog::new();
        if let Some(dir) = suggested.parent().filter(|p| p.is_dir()) {
            d = d.set_directory(dir);
        }
        if let Some(name) = suggested.file_name() {
            d = d.set_file_name(name.to_string_lossy());
        }
        match purpose {
            Purpose::Open => d
                .add_filter("casteljau scene", &["json"])
                .set_title("Open a scene")
                .pick_file(),
            Purpose::Save => d
                .add_filter("casteljau scene", &["json"])
                .set_title("Save the scene")
                .save_file(),
            Purpose::Export(ext) => d.add_filter(ext, &[ext]).set_title("Export").save_file(),
            Purpose::ImportMesh => d
                .add_filter("triangle mesh", &["obj", "gltf", "glb"])
                .set_title("Import a mesh")
                .pick_file(),
        }
    }
}

/// The most recent scene files, newest first, at most [`Recent::MAX`],
/// kept in a file when it has one.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recent {
    paths: Vec<PathBuf>,
    store: Option<PathBuf>,
}

impl Recent {
    /// The most files remembered.
    pub const MAX: usize = 8;

    /// A list kept only in memory.
    pub fn in_memory() -> Self {
        Recent::default()
    }

    /// The list kept in `store` (one path per line), read from it now; a
    /// missing or unreadable file is an empty list.
    pub fn stored_in(store: PathBuf) -> Self {
        let paths = std::fs::read_to_string(&store)
            .map(|t| {
                t.lines()
                    .filter(|l| !l.trim().is_empty())
                    .map(PathBuf::from)
                    .take(Self::MAX)
                    .collect()
            })
            .unwrap_or_default();
        Recent {
            paths,
            store: Some(store),
        }
    }

    /// The list kept in the user's configuration folder
    /// (`$XDG_CONFIG_HOME`, `%APPDATA%` or `~/.config`, then
    /// `casteljau/recent-files.txt`); in memory where there is none.
    pub fn for_user() -> Self {
        let base = std::env::var_os("XDG_CONFIG_HOME")
            .or_else(|| std::env::var_os("APPDATA"))
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config")));
        match base {
            Some(b) => Recent::stored_in(b.join("casteljau").join("recent-files.txt")),
            None => Recent::in_memory(),
        }
    }

    /// The files, newest first.
    pub fn paths(&self) -> &[PathBuf] {
        &self.paths
    }

    /// Puts `path` first (once), drops the oldest beyond [`Recent::MAX`]
    /// and writes the list to its file. An error writing it is returned
    /// (the list in memory is updated all the same).
    ///
    /// # Errors
    /// What the file system says.
    pub fn add(&mut self, path: &Path) -> std::io::Result<()> {
        self.paths.retain(|p| p != path);
        self.paths.insert(0, path.to_owned());
        self.paths.truncate(Self::MAX);
        self.save()
    }

    /// Forgets `path` (a file that could not be opened) and writes the list.
    ///
    /// # Errors
    /// What the file system says.
    pub fn remove(&mut self, path: &Path) -> std::io::Result<()> {
        self.paths.retain(|p| p != path);
        self.save()
    }

    fn save(&self) -> std::io::Result<()> {
        let Some(store) = &self.store else {
            return Ok(());
        };
        if let Some(dir) = store.parent() {
            std::fs::create_dir_all(dir)?;
        }
        let mut text = String::new();
        for p in &self.paths {
            text += &p.to_string_lossy();
            text.push('\n');
        }
        crate::document::scene::write_atomic(store, &text)
    }
}

/// `path` made absolute against the working folder (as it is where that
/// fails), for messages that say exactly which file.
pub fn full_path(path: &Path) -> PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recent_files_are_newest_first_once_each_bounded_and_kept() {
        let dir = std::env::temp_dir().join(format!("casteljau-recent-{}", std::process::id()));
        let store = dir.join("sub/recent.txt");
        let mut r = Recent::stored_in(store.clone());
        assert!(r.paths().is_empty());
        for i in 0..10 {
            r.add(Path::new(&format!("/s/{i}.json"))).unwrap();
        }
        r.add(Path::new("/s/5.json")).unwrap();
        assert_eq!(r.paths().len(), Recent::MAX);
        assert_eq!(r.paths()[0], Path::new("/s/5.json"));
        assert_eq!(r.paths()[1], Path::new("/s/9.json"));
        assert_eq!(
            r.paths().iter().filter(|p| p.ends_with("5.json")).count(),
            1
        );
        // read back by a new list
        assert_eq!(Recent::stored_in(store.clone()).paths(), r.paths());
        r.remove(Path::new("/s/9.json")).unwrap();
        assert_eq!(Recent::stored_in(store).paths().len(), Recent::MAX - 1);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn scripted_dialogs_answer_in_turn_then_cancel() {
        let mut d = Scripted::new([Some(PathBuf::from("/a.json")), None]);
        assert_eq!(
            d.choose(Purpose::Open, Path::new("x.json")),
            Some(PathBuf::from("/a.json"))
        );
        assert_eq!(d.choose(Purpose::Save, Path::new("x.json")), None);
        assert_eq!(d.choose(Purpose::Export("svg"), Path::new("x.svg")), None);
        assert_eq!(d.asked.len(), 3);
        assert!(full_path(Path::new("rel.json")).is_absolute());
    }
}
