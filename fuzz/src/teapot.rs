//! The patch text format of the teapot (`PatchModel::parse`): a file is a
//! model of finite bicubic patches or a `Malformed` error with its line.

use casteljau::surface::model::PatchModel;

use crate::{finite, ok};

/// Runs one input (the file's text).
pub fn run(data: &[u8]) {
    let Ok(text) = core::str::from_utf8(data) else {
        return;
    };
    let Some(m) = ok(PatchModel::parse(text)) else {
        return;
    };
    for p in m.patches() {
        finite("teapot patch", p.net());
        assert_eq!(p.degree(), (3, 3));
    }
}
