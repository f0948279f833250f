//! Mesh files (the `io` feature): OBJ read by tobj and written by the
//! crate, glTF 2.0 and GLB read and GLB written by gltf. Readers take the
//! file's bytes (they touch no file system, so they work in a browser) and
//! refuse malformed, truncated or hostile data with a typed error.
//!
//! ```
//! use casteljau::mesh::{io, shapes};
//! let m = shapes::icosphere(1);
//! let back = io::read_gltf(&io::write_glb(&m)?)?.mesh;
//! assert_eq!(back.triangles(), m.triangles());
//! let again = io::read_obj(io::write_obj(&m).as_bytes())?.mesh;
//! assert_eq!(again.to_soup(), m.to_soup());
//! # Ok::<(), casteljau::Error>(())
//! ```

mod gltf;
mod obj;

pub use gltf::{read_gltf, write_glb, write_glb_textured};
pub use obj::{read_obj, write_obj};

use super::IndexedMesh;

/// A mesh read from a file.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshFile {
    /// The mesh.
    pub mesh: IndexedMesh,
    /// The vertices that were split because their corners carry different
    /// normals or texture coordinates (OBJ), by their index in the mesh;
    /// the copies are added at the end.
    pub split_vertices: Vec<u32>,
}

/// Reads a mesh file by its contents: GLB by its magic bytes, glTF JSON by
/// its leading brace, OBJ otherwise.
///
/// # Errors
/// As [`read_obj`] and [`read_gltf`].
pub fn read_mesh(bytes: &[u8]) -> crate::Result<MeshFile> {
    let text_start = bytes.iter().find(|b| !b.is_ascii_whitespace());
    if bytes.starts_with(b"glTF") || text_start == Some(&b'{') {
        read_gltf(bytes)
    } else {
        read_obj(bytes)
    }
}

#[cfg(test)]
mod tests;
