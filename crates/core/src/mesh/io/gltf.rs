//! glTF 2.0: `.gltf` (JSON, buffers embedded as base64 data URIs) and
//! `.glb` (binary) read by the gltf crate; GLB written.

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::vec::Vec;

use glam::{DMat4, DVec2, DVec3, Mat4};
use gltf::json;
use gltf::json::validation::{Checked::Valid, USize64};

use super::MeshFile;
use crate::error::{MeshError, Result};
use crate::mesh::IndexedMesh;

fn file(what: &'static str) -> crate::Error {
    MeshError::File { what }.into()
}

/// The bytes of a base64 text (standard alphabet, padding optional).
fn base64(text: &str) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(text.len() * 3 / 4);
    let (mut acc, mut bits) = (0u32, 0);
    for c in text.bytes() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            b'=' => break,
            _ => return None,
        };
        acc = (acc << 6) | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
        }
    }
    Some(out)
}

/// The data of every buffer: the GLB's binary chunk or an embedded data
/// URI (an external file is refused: the reader does not touch the file
/// system).
fn buffers(g: &gltf::Gltf) -> Result<Vec<Vec<u8>>> {
    g.buffers()
        .map(|b| {
            let data = match b.source() {
                gltf::buffer::Source::Bin => g.blob.clone().ok_or_else(|| {
                    file("a buffer refers to a binary chunk the file does not have")
                })?,
                gltf::buffer::Source::Uri(uri) => {
                    let (_, data) = uri
                        .split_once(";base64,")
                        .filter(|(head, _)| head.starts_with("data:"))
                        .ok_or_else(|| {
                            file("a buffer is an external file (embed it, or use GLB)")
                        })?;
                    base64(data).ok_or_else(|| file("a buffer's base64 data is malformed"))?
                }
            };
            if data.len() < b.length() {
                return Err(file("a buffer is shorter than the file says"));
            }
            Ok(data)
        })
        .collect()
}

/// Whether accessor `a` lies inside its view and the view inside its
/// buffer (so that reading it cannot run past the data).
fn fits(a: &gltf::Accessor<'_>, data: &[Vec<u8>]) -> bool {
    let Some(view) = a.view() else {
        return false;
    };
    let Some(buf) = data.get(view.buffer().index()) else {
        return false;
    };
    let elem = a.size();
    let stride = view.stride().unwrap_or(elem).max(elem);
    let need = match a.count() {
        0 => Some(0),
        n => (n - 1)
            .checked_mul(stride)
            .and_then(|x| x.checked_add(elem)),
    }
    .and_then(|x| x.checked_add(a.offset()));
    let view_end = view.offset().checked_add(view.length());
    matches!((need, view_end), (Some(n), Some(e)) if n <= view.length() && e <= buf.len())
}

/// A GLB's 12-byte header, before gltf reads it: its declared length is at
/// least the header and at most the file (gltf subtracts the header from it
/// unchecked, which a debug build stops on).
fn check_glb_header(bytes: &[u8]) -> Result<()> {
    if !bytes.starts_with(b"glTF") {
        return Ok(());
    }
    let length = bytes
        .get(8..12)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
        .ok_or_else(|| file("a GLB header shorter than 12 bytes"))?;
    if length < 12 || length > bytes.len() {
        return Err(file("a GLB whose declared length is not that of the file"));
    }
    Ok(())
}

/// The document and binary chunk of `bytes`, validated. (gltf's own
/// validation indexes the POSITION accessor before checking that it is
/// there, so the primitives' accessors are checked first.)
fn parse(bytes: &[u8]) -> Result<gltf::Gltf> {
    check_glb_header(bytes)?;
    let raw = gltf::Gltf::from_slice_without_validation(bytes)
        .map_err(|_| file("not a valid glTF 2.0 file"))?;
    let root = raw.document.into_json();
    let n = root.accessors.len();
    for mesh in &root.meshes {
        for p in &mesh.primitives {
            if p.attributes
                .values()
                .chain(p.indices.iter())
                .any(|a| a.value() >= n)
            {
                return Err(file("a primitive names an accessor that is not there"));
            }
        }
    }
    let document =
        gltf::Document::from_json(root).map_err(|_| file("not a valid glTF 2.0 file"))?;
    Ok(gltf::Gltf {
        document,
        blob: raw.blob,
    })
}

/// Reads glTF 2.0 (`.gltf` with embedded buffers, or `.glb`): every
/// triangle primitive of every mesh of the default scene (or the first
/// scene, or every mesh where there is none), placed by its node's
/// transform, in one mesh. Positions, normals (turned by the transform)
/// and the first texture coordinates are kept; each primitive has its own
/// vertices, as glTF stores them.
///
/// # Errors
/// [`MeshError::File`] for data that is not glTF, buffers that are
/// missing, external, short or malformed, accessors beyond their data,
/// primitives that are not triangles only or whose attributes disagree in
/// length; [`crate::Error::TooShort`] for a file without triangles; as
/// [`IndexedMesh::new`].
pub fn read_gltf(bytes: &[u8]) -> Result<MeshFile> {
    let g = parse(bytes)?;
    let data = buffers(&g)?;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let (mut any_normal, mut any_uv) = (false, false);
    // (mesh, world matrix) pairs from the scene's node tree
    let mut placed: Vec<(gltf::Mesh<'_>, DMat4)> = Vec::new();
    let scene = g.default_scene().or_else(|| g.scenes().next());
    match scene {
        Some(s) => {
            let mut stack: Vec<(gltf::Node<'_>, DMat4, usize)> =
                s.nodes().map(|n| (n, DMat4::IDENTITY, 0)).collect();
            while let Some((node, parent, depth)) = stack.pop() {
                if depth > 64 {
                    return Err(file("the node tree is deeper than 64 levels (a cycle?)"));
                }
                let local = Mat4::from_cols_array_2d(&node.transform().matrix()).as_dmat4();
                let world = parent * local;
                if let Some(m) = node.mesh() {
                    placed.push((m, world));
                }
                stack.extend(node.children().map(|c| (c, world, depth + 1)));
            }
        }
        None => placed.extend(g.meshes().map(|m| (m, DMat4::IDENTITY))),
    }
    for (mesh, world) in placed {
        let normal_matrix = world.inverse().transpose();
        for prim in mesh.primitives() {
            if prim.mode() != gltf::mesh::Mode::Triangles {
                return Err(file(
                    "a primitive is not made of triangles (points, lines or strips)",
                ));
            }
            use gltf::Semantic as S;
            use gltf::accessor::{DataType as T, Dimensions as D};
            for (semantic, a) in prim.attributes() {
                // the types the reader expects for what is read
                let ok = match semantic {
                    S::Positions | S::Normals => {
                        a.data_type() == T::F32 && a.dimensions() == D::Vec3
                    }
                    S::TexCoords(0) => {
                        matches!(a.data_type(), T::F32 | T::U8 | T::U16)
                            && a.dimensions() == D::Vec2
                    }
                    _ => true,
                };
                if !ok {
                    return Err(file("an attribute's accessor has the wrong type"));
                }
                if !fits(&a, &data) {
                    return Err(file("an accessor reaches beyond its data"));
                }
            }
            if let Some(a) = prim.indices() {
                if !matches!(a.data_type(), T::U8 | T::U16 | T::U32) || a.dimensions() != D::Scalar
                {
                    return Err(file("the indices' accessor has the wrong type"));
                }
                if !fits(&a, &data) {
                    return Err(file("an accessor reaches beyond its data"));
                }
            }
            let reader = prim.reader(|b| data.get(b.index()).map(Vec::as_slice));
            let p: Vec<[f32; 3]> = reader
                .read_positions()
                .ok_or_else(|| file("a primitive has no positions"))?
                .collect();
            let n: Option<Vec<[f32; 3]>> = reader.read_normals().map(Iterator::collect);
            let t: Option<Vec<[f32; 2]>> =
                reader.read_tex_coords(0).map(|t| t.into_f32().collect());
            if n.as_ref().is_some_and(|n| n.len() != p.len())
                || t.as_ref().is_some_and(|t| t.len() != p.len())
            {
                return Err(file("a primitive's attributes disagree in length"));
            }
            let base = positions.len() as u32;
            let count = p.len() as u32;
            let idx: Vec<u32> = match reader.read_indices() {
                Some(i) => i.into_u32().collect(),
                None => (0..count).collect(),
            };
            if !idx.len().is_multiple_of(3) || idx.iter().any(|i| *i >= count) {
                return Err(file(
                    "a primitive's indices are not triangles of its vertices",
                ));
            }
            let f = |c: [f32; 3]| DVec3::new(c[0].into(), c[1].into(), c[2].into());
            positions.extend(p.iter().map(|c| world.transform_point3(f(*c))));
            any_normal |= n.is_some();
            any_uv |= t.is_some();
            match n {
                Some(n) => normals.extend(
                    n.iter()
                        .map(|c| normal_matrix.transform_vector3(f(*c)).normalize_or_zero()),
                ),
                None => normals.extend(core::iter::repeat_n(DVec3::ZERO, p.len())),
            }
            match t {
                Some(t) => uvs.extend(t.iter().map(|c| DVec2::new(c[0].into(), c[1].into()))),
                None => uvs.extend(core::iter::repeat_n(DVec2::ZERO, p.len())),
            }
            triangles.extend(
                idx.chunks_exact(3)
                    .map(|c| [c[0] + base, c[1] + base, c[2] + base]),
            );
        }
    }
    if triangles.is_empty() {
        return Err(crate::Error::TooShort {
            what: "triangles in the glTF data",
            needed: 1,
            got: 0,
        });
    }
    let mut mesh = IndexedMesh::new(positions, triangles)?;
    if any_normal {
        mesh = mesh.with_normals(normals)?;
    }
    if any_uv {
        mesh = mesh.with_uvs(uvs)?;
    }
    Ok(MeshFile {
        mesh,
        split_vertices: Vec::new(),
    })
}

/// Checks that every one of `values` is finite in `f32` (a texture
/// coordinate of 4e70 read from an OBJ file would be written as
/// infinity).
///
/// # Errors
/// [`crate::Error::NumericOverflow`] naming `what` otherwise.
fn fits_f32(values: impl IntoIterator<Item = f64>, what: &'static str) -> Result<()> {
    if values.into_iter().any(|v| !(v as f32).is_finite()) {
        return Err(crate::Error::NumericOverflow { what });
    }
    Ok(())
}

/// The bytes of `values` as little-endian `f32`s.
fn f32_bytes(out: &mut Vec<u8>, values: impl Iterator<Item = f64>) {
    for v in values {
        out.extend_from_slice(&(v as f32).to_le_bytes());
    }
}

/// The mesh as a GLB file: one mesh of one triangle primitive with
/// positions, normals (the mesh's, or none) and texture coordinates (the
/// mesh's, or none), `f32` as glTF stores them, and `u32` indices.
///
/// # Errors
/// [`crate::Error::NumericOverflow`] for positions, normals or texture
/// coordinates beyond `f32` or a file beyond 4 GiB; [`MeshError::File`] if the JSON cannot be written.
pub fn write_glb(m: &IndexedMesh) -> Result<Vec<u8>> {
    glb(m, None)
}

/// The mesh as a GLB file (as [`write_glb`]) with a material whose base
/// colour is the PNG image `png`, mapped by the mesh's texture
/// coordinates.
///
/// # Errors
/// As [`write_glb`]; [`crate::Error::Degenerate`] for a mesh without
/// texture coordinates or bytes that are not a PNG.
pub fn write_glb_textured(m: &IndexedMesh, png: &[u8]) -> Result<Vec<u8>> {
    if m.uvs().is_none() {
        return Err(crate::Error::Degenerate {
            what: "textured mesh without texture coordinates",
        });
    }
    if !png.starts_with(b"\x89PNG\r\n\x1a\n") {
        return Err(crate::Error::Degenerate {
            what: "texture image (not a PNG)",
        });
    }
    glb(m, Some(png))
}

fn glb(m: &IndexedMesh, texture: Option<&[u8]>) -> Result<Vec<u8>> {
    // every value stored must be finite in f32 (a texture coordinate of
    // 4e70 read from an OBJ file would be written as infinity)
    fits_f32(
        m.positions().iter().flat_map(|p| p.to_array()),
        "mesh positions in f32",
    )?;
    if let Some(n) = m.normals() {
        fits_f32(n.iter().flat_map(|p| p.to_array()), "mesh normals in f32")?;
    }
    if let Some(t) = m.uvs() {
        fits_f32(
            t.iter().flat_map(|p| p.to_array()),
            "mesh texture coordinates in f32",
        )?;
    }
    let mut bin = Vec::new();
    let mut sections: Vec<(usize, usize)> = Vec::new();
    let mut section = |bin: &mut Vec<u8>, write: &dyn Fn(&mut Vec<u8>)| {
        let start = bin.len();
        write(bin);
        sections.push((start, bin.len() - start));
    };
    section(&mut bin, &|b| {
        f32_bytes(b, m.positions().iter().flat_map(|p| p.to_array()))
    });
    if let Some(n) = m.normals() {
        section(&mut bin, &|b| {
            f32_bytes(b, n.iter().flat_map(|p| p.to_array()))
        });
    }
    if let Some(t) = m.uvs() {
        section(&mut bin, &|b| {
            f32_bytes(b, t.iter().flat_map(|p| p.to_array()))
        });
    }
    section(&mut bin, &|b| {
        for t in m.triangles() {
            for v in t {
                b.extend_from_slice(&v.to_le_bytes());
            }
        }
    });
    let image_section = texture.map(|png| {
        let start = bin.len();
        bin.extend_from_slice(png);
        while bin.len() % 4 != 0 {
            bin.push(0);
        }
        (start, png.len())
    });
    if bin.len() > u32::MAX as usize / 2 {
        return Err(crate::Error::NumericOverflow {
            what: "GLB file size",
        });
    }
    let mut root = json::Root::default();
    let buffer = root.push(json::Buffer {
        byte_length: USize64::from(bin.len()),
        name: None,
        uri: None,
        extensions: Default::default(),
        extras: Default::default(),
    });
    let mut views = Vec::new();
    for (k, &(offset, len)) in sections.iter().enumerate() {
        let target = if k + 1 == sections.len() {
            json::buffer::Target::ElementArrayBuffer
        } else {
            json::buffer::Target::ArrayBuffer
        };
        views.push(root.push(json::buffer::View {
            buffer,
            byte_length: USize64::from(len),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: Some(Valid(target)),
            extensions: Default::default(),
            extras: Default::default(),
        }));
    }
    use json::accessor::{ComponentType, GenericComponentType, Type};
    let accessor = |root: &mut json::Root,
                    view: json::Index<json::buffer::View>,
                    count: usize,
                    ct: ComponentType,
                    ty: Type,
                    bounds: Option<(json::Value, json::Value)>| {
        let (min, max) = match bounds {
            Some((a, b)) => (Some(a), Some(b)),
            None => (None, None),
        };
        root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(count),
            component_type: Valid(GenericComponentType(ct)),
            extensions: Default::default(),
            extras: Default::default(),
            type_: Valid(ty),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    };
    let bb = crate::curve::bezier::BoundingBox::of_points(m.positions());
    let bounds = bb.map(|b| {
        let v = |p: DVec3| json::Value::from(p.as_vec3().to_array().to_vec());
        (v(b.min), v(b.max))
    });
    let n = m.positions().len();
    let mut attributes = BTreeMap::new();
    let mut view = views.iter().copied();
    let next = |it: &mut dyn Iterator<Item = json::Index<json::buffer::View>>| {
        it.next().expect("one view per section")
    };
    attributes.insert(
        Valid(json::mesh::Semantic::Positions),
        accessor(
            &mut root,
            next(&mut view),
            n,
            ComponentType::F32,
            Type::Vec3,
            bounds,
        ),
    );
    if m.normals().is_some() {
        attributes.insert(
            Valid(json::mesh::Semantic::Normals),
            accessor(
                &mut root,
                next(&mut view),
                n,
                ComponentType::F32,
                Type::Vec3,
                None,
            ),
        );
    }
    if m.uvs().is_some() {
        attributes.insert(
            Valid(json::mesh::Semantic::TexCoords(0)),
            accessor(
                &mut root,
                next(&mut view),
                n,
                ComponentType::F32,
                Type::Vec2,
                None,
            ),
        );
    }
    let indices = accessor(
        &mut root,
        next(&mut view),
        3 * m.triangles().len(),
        ComponentType::U32,
        Type::Scalar,
        None,
    );
    let material = image_section.map(|(offset, len)| {
        let view = root.push(json::buffer::View {
            buffer,
            byte_length: USize64::from(len),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: None,
            extensions: Default::default(),
            extras: Default::default(),
        });
        let image = root.push(json::Image {
            buffer_view: Some(view),
            mime_type: Some(json::image::MimeType("image/png".into())),
            name: None,
            uri: None,
            extensions: Default::default(),
            extras: Default::default(),
        });
        let sampler = root.push(json::texture::Sampler::default());
        let texture = root.push(json::Texture {
            name: None,
            sampler: Some(sampler),
            source: image,
            extensions: Default::default(),
            extras: Default::default(),
        });
        let mut material = json::Material::default();
        material.pbr_metallic_roughness.base_color_texture = Some(json::texture::Info {
            index: texture,
            tex_coord: 0,
            extensions: Default::default(),
            extras: Default::default(),
        });
        material.pbr_metallic_roughness.metallic_factor = json::material::StrengthFactor(0.0);
        root.push(material)
    });
    let primitive = json::mesh::Primitive {
        attributes,
        extensions: Default::default(),
        extras: Default::default(),
        indices: Some(indices),
        material,
        mode: Valid(json::mesh::Mode::Triangles),
        targets: None,
    };
    let mesh = root.push(json::Mesh {
        extensions: Default::default(),
        extras: Default::default(),
        name: None,
        primitives: vec![primitive],
        weights: None,
    });
    let node = root.push(json::Node {
        mesh: Some(mesh),
        ..Default::default()
    });
    let scene = root.push(json::Scene {
        extensions: Default::default(),
        extras: Default::default(),
        name: None,
        nodes: vec![node],
    });
    root.scene = Some(scene);
    let text = root
        .to_vec()
        .map_err(|_| file("the glTF JSON could not be written"))?;
    gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length: 0,
        },
        json: Cow::Owned(text),
        bin: Some(Cow::Owned(bin)),
    }
    .to_vec()
    .map_err(|_| file("the GLB could not be assembled"))
}
