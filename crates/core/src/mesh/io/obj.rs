//! Wavefront OBJ: read by tobj (polygons triangulated as fans), written by
//! the crate.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::vec;
use std::vec::Vec;

use glam::{DVec2, DVec3};

use super::MeshFile;
use crate::error::{MeshError, Result};
use crate::mesh::IndexedMesh;

fn file_error(e: tobj::LoadError) -> crate::Error {
    use tobj::LoadError as L;
    let what = match e {
        L::PositionParseError => "a vertex position does not parse",
        L::NormalParseError => "a normal does not parse",
        L::TexcoordParseError => "a texture coordinate does not parse",
        L::FaceParseError => "a face does not parse",
        L::InvalidPolygon => "a face has fewer than three vertices",
        L::FaceVertexOutOfBounds => "a face names a vertex that is not there",
        L::FaceTexCoordOutOfBounds => "a face names a texture coordinate that is not there",
        L::FaceNormalOutOfBounds => "a face names a normal that is not there",
        L::ReadError => "the text is not UTF-8 or cannot be read",
        L::UnrecognizedCharacter => "an unrecognized character",
        _ => "the OBJ data cannot be read",
    };
    MeshError::File { what }.into()
}

/// Reads OBJ text: every object's faces, triangulated as fans, in one
/// mesh; positions shared as the file shares them, numbered object by
/// object in the order the faces first use them (vertices no face uses are
/// not kept); normals and texture coordinates kept per vertex (vertices
/// whose corners carry different ones are split, one per combination, and
/// listed in the result). Points, lines and materials are ignored.
///
/// ```
/// let obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n";
/// let file = casteljau::mesh::io::read_obj(obj)?;
/// assert_eq!(file.mesh.triangles().len(), 2);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`MeshError::File`] for text that is not OBJ (what is wrong with it);
/// [`crate::Error::TooShort`] for a file without faces; as
/// [`IndexedMesh::new`] for positions that are not finite.
pub fn read_obj(bytes: &[u8]) -> Result<MeshFile> {
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = bytes;
    let (models, _materials) =
        tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(file_error)?;
    let mut positions: Vec<DVec3> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut normals: Vec<Option<DVec3>> = Vec::new();
    let mut uvs: Vec<Option<DVec2>> = Vec::new();
    let (mut any_normal, mut any_uv) = (false, false);
    let mut split = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let v3 = |a: &[f64], i: u32| -> Option<DVec3> {
            let i = 3 * i as usize;
            a.get(i..i + 3).map(|c| DVec3::new(c[0], c[1], c[2]))
        };
        let v2 = |a: &[f64], i: u32| -> Option<DVec2> {
            let i = 2 * i as usize;
            a.get(i..i + 2).map(|c| DVec2::new(c[0], c[1]))
        };
        let base = positions.len() as u32;
        let count = m.positions.len() / 3;
        for i in 0..count as u32 {
            positions.push(v3(&m.positions, i).expect("in range"));
            normals.push(None);
            uvs.push(None);
        }
        // per corner: position, normal and texture coordinate; a vertex
        // met again with other attributes becomes a new vertex
        let mut copies: HashMap<(u32, u32, u32), u32> = HashMap::new();
        let mut assigned = vec![false; count];
        let mut corners = Vec::with_capacity(m.indices.len());
        for (c, &p) in m.indices.iter().enumerate() {
            let n = m.normal_indices.get(c).copied();
            let t = m.texcoord_indices.get(c).copied();
            let nv = n.and_then(|n| v3(&m.normals, n));
            let tv = t.and_then(|t| v2(&m.texcoords, t));
            any_normal |= nv.is_some();
            any_uv |= tv.is_some();
            let key = (p, n.unwrap_or(u32::MAX), t.unwrap_or(u32::MAX));
            let at = (base + p) as usize;
            let v = if let Some(&v) = copies.get(&key) {
                v
            } else if !assigned[p as usize] {
                assigned[p as usize] = true;
                normals[at] = nv;
                uvs[at] = tv;
                copies.insert(key, base + p);
                base + p
            } else {
                let v = positions.len() as u32;
                positions.push(positions[at]);
                normals.push(nv);
                uvs.push(tv);
                copies.insert(key, v);
                split.push(base + p);
                v
            };
            corners.push(v);
        }
        for c in corners.chunks_exact(3) {
            triangles.push([c[0], c[1], c[2]]);
        }
    }
    if triangles.is_empty() {
        return Err(crate::Error::TooShort {
            what: "faces in the OBJ data",
            needed: 1,
            got: 0,
        });
    }
    let mut mesh = IndexedMesh::new(positions, triangles)?;
    if any_normal {
        mesh = mesh.with_normals(normals.iter().map(|n| n.unwrap_or(DVec3::ZERO)).collect())?;
    }
    if any_uv {
        mesh = mesh.with_uvs(uvs.iter().map(|t| t.unwrap_or(DVec2::ZERO)).collect())?;
    }
    split.sort_unstable();
    split.dedup();
    Ok(MeshFile {
        mesh,
        split_vertices: split,
    })
}

/// The mesh as OBJ text: `v` lines, `vt` and `vn` where the mesh has
/// texture coordinates and normals, and one `f` line per triangle; each
/// number in the shortest form that reads back to the same `f64`.
pub fn write_obj(m: &IndexedMesh) -> String {
    let mut s = String::with_capacity(64 * (m.positions().len() + m.triangles().len()));
    s.push_str("# casteljau\n");
    for p in m.positions() {
        let _ = writeln!(s, "v {:e} {:e} {:e}", p.x, p.y, p.z);
    }
    if let Some(t) = m.uvs() {
        for t in t {
            let _ = writeln!(s, "vt {:e} {:e}", t.x, t.y);
        }
    }
    if let Some(n) = m.normals() {
        for n in n {
            let _ = writeln!(s, "vn {:e} {:e} {:e}", n.x, n.y, n.z);
        }
    }
    let (t, n) = (m.uvs().is_some(), m.normals().is_some());
    for f in m.triangles() {
        s.push('f');
        for v in f {
            let v = v + 1;
            let _ = match (t, n) {
                (true, true) => write!(s, " {v}/{v}/{v}"),
                (true, false) => write!(s, " {v}/{v}"),
                (false, true) => write!(s, " {v}//{v}"),
                (false, false) => write!(s, " {v}"),
            };
        }
        s.push('\n');
    }
    s
}
