//! The fuzz targets' bodies, one module per family of the public API, and
//! the structured inputs they read (through `arbitrary`).
//!
//! Every target checks more than "no panic": an `Ok` result is finite and
//! valid, round trips hold (serialize then read, insert then remove a knot,
//! split then join), and every error's `Display` runs. The size of anything
//! a target builds is bounded by its input, so a call that allocates or
//! loops beyond that comes from the library, not the harness.

pub mod input;

pub mod bezier;
pub mod bspline;
pub mod fitting;
pub mod geometry;
pub mod mesh;
pub mod mesh_files;
pub mod rational;
pub mod raytrace;
pub mod scene;
pub mod serde_read;
pub mod surface;
pub mod teapot;
pub mod tessellate;
pub mod triangle;

pub use input::*;

/// Reads a structured input; inputs too short for it are skipped.
pub fn read<'a, T: arbitrary::Arbitrary<'a>>(data: &'a [u8]) -> Option<T> {
    let mut u = arbitrary::Unstructured::new(data);
    T::arbitrary(&mut u).ok()
}

/// The input of target `target` as the target reads it (for triage).
pub fn describe(target: &str, data: &[u8]) -> String {
    fn show<'a, T: arbitrary::Arbitrary<'a> + core::fmt::Debug>(data: &'a [u8]) -> String {
        match read::<T>(data) {
            Some(v) => format!("{v:#?}"),
            None => "(too short for the target's input)".into(),
        }
    }
    match target {
        "bezier" => show::<bezier::Input>(data),
        "bspline" => show::<bspline::Input>(data),
        "rational" => show::<rational::Input>(data),
        "fitting" => show::<fitting::Input>(data),
        "geometry" => show::<geometry::Input>(data),
        "surface" => show::<surface::Input>(data),
        "tessellate" => show::<tessellate::Input>(data),
        "triangle" => show::<triangle::Input>(data),
        "mesh" => show::<mesh::Input>(data),
        "raytrace" => show::<raytrace::Input>(data),
        _ => String::from_utf8_lossy(data).into_owned(),
    }
}
