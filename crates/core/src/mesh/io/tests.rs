use glam::{DVec2, DVec3};

use super::*;
use crate::error::{Error, MeshError};
use crate::mesh::{HalfEdgeMesh, shapes};

fn with_attributes(m: &IndexedMesh) -> IndexedMesh {
    let h = HalfEdgeMesh::new(m).unwrap();
    let uvs = m.positions().iter().map(|p| DVec2::new(p.x, p.y)).collect();
    m.clone()
        .with_normals(h.vertex_normals())
        .unwrap()
        .with_uvs(uvs)
        .unwrap()
}

/// Every triangle corner with its position, normal and texture
/// coordinates (the mesh whatever the numbering of its vertices).
fn corners(m: &IndexedMesh) -> Vec<(DVec3, Option<DVec3>, Option<DVec2>)> {
    m.triangles()
        .iter()
        .flatten()
        .map(|&v| {
            let v = v as usize;
            (
                m.positions()[v],
                m.normals().map(|n| n[v]),
                m.uvs().map(|t| t[v]),
            )
        })
        .collect()
}

#[test]
fn obj_round_trips_exactly_with_normals_and_texture_coordinates() {
    for m in [
        shapes::torus(10, 6, 2.0, 0.7).unwrap(),
        shapes::disc(3, 7).unwrap(),
    ] {
        let m = with_attributes(&m);
        let back = read_obj(write_obj(&m).as_bytes()).unwrap();
        assert_eq!(corners(&back.mesh), corners(&m));
        assert_eq!(back.mesh.positions().len(), m.positions().len());
        assert!(back.split_vertices.is_empty());
        let t = HalfEdgeMesh::new(&back.mesh).unwrap().topology();
        let t0 = HalfEdgeMesh::new(&m).unwrap().topology();
        assert_eq!(t, t0);
    }
    let plain = read_obj(write_obj(&shapes::icosphere(1)).as_bytes()).unwrap();
    assert_eq!(plain.mesh.to_soup(), shapes::icosphere(1).to_soup());
}

#[test]
fn glb_round_trips_in_f32_and_keeps_the_topology() {
    let m = with_attributes(&shapes::torus(12, 8, 2.0, 0.5).unwrap());
    let bytes = write_glb(&m).unwrap();
    let back = read_gltf(&bytes).unwrap().mesh;
    assert_eq!(back.triangles(), m.triangles());
    for (a, b) in back.positions().iter().zip(m.positions()) {
        assert!((*a - *b).length() < 1e-6);
    }
    assert!(back.uvs().is_some() && back.normals().is_some());
    let t = HalfEdgeMesh::new(&back).unwrap().topology();
    assert_eq!((t.genus, t.borders), (1, 0));
    // read_mesh tells the formats apart
    assert_eq!(read_mesh(&bytes).unwrap().mesh, back);
    assert_eq!(
        corners(&read_mesh(write_obj(&m).as_bytes()).unwrap().mesh),
        corners(&m)
    );
}

#[test]
fn obj_polygons_are_triangulated_and_seams_split_vertices() {
    let text = b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n\
vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n\
f 1/1 2/2 3/3 4/4\nf 2/5 5/2 6/3 3/3\n";
    let f = read_obj(text).unwrap();
    assert_eq!(f.mesh.triangles().len(), 4);
    // vertex 2 (index 1) has two texture coordinates: split once
    assert_eq!(f.split_vertices, vec![1]);
    assert_eq!(f.mesh.positions().len(), 7);
    assert_eq!(f.mesh.positions()[6], DVec3::X);
    assert_eq!(f.mesh.uvs().unwrap()[6], DVec2::new(0.5, 0.5));
}

/// `m` as JSON glTF with its buffer embedded, its node moved by `shift`.
fn embedded(m: &IndexedMesh, shift: [f32; 3]) -> String {
    let glb = write_glb(m).unwrap();
    let g = ::gltf::Gltf::from_slice(&glb).unwrap();
    let bin = g.blob.clone().unwrap();
    let mut root = g.document.into_json();
    root.buffers[0].uri = Some(format!(
        "data:application/octet-stream;base64,{}",
        b64(&bin)
    ));
    root.nodes[0].translation = Some(shift);
    root.to_string().unwrap()
}

#[test]
fn a_gltf_node_transform_places_its_mesh() {
    // a JSON glTF with an embedded buffer and a translated node
    let m = shapes::tetrahedron();
    let text = embedded(&m, [10.0, 0.0, 0.0]);
    let back = read_gltf(text.as_bytes()).unwrap().mesh;
    for (a, b) in back.positions().iter().zip(m.positions()) {
        assert!((*a - (*b + DVec3::new(10.0, 0.0, 0.0))).length() < 1e-6);
    }
}

/// Standard base64 with padding (for the test's data URI).
fn b64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in bytes.chunks(3) {
        let n = (u32::from(c[0]) << 16)
            | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
            | u32::from(*c.get(2).unwrap_or(&0));
        for k in 0..4 {
            if k <= c.len() {
                s.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

fn file_error(r: crate::Result<MeshFile>) -> bool {
    matches!(r, Err(Error::Mesh(MeshError::File { .. })))
}

#[test]
fn malformed_truncated_and_hostile_files_are_refused() {
    // OBJ: garbage, a face beyond the vertices, no faces, NaN, bad UTF-8
    assert!(file_error(read_obj(
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"
    )));
    assert!(file_error(read_obj(b"v a b c\nf 1 2 3\n")));
    assert!(matches!(
        read_obj(b"v 0 0 0\n"),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        read_obj(b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
        Err(Error::NonFinite { .. })
    ));
    assert!(read_obj(b"v 0 0 0\n\xff\xfe\nf 1 1 1\n").is_err());
    // glTF: not glTF, a truncated GLB, an external buffer, a short buffer
    let glb = write_glb(&shapes::tetrahedron()).unwrap();
    assert!(file_error(read_gltf(b"{\"asset\": 3}")));
    for cut in [12, 20, glb.len() / 2, glb.len() - 4] {
        assert!(read_gltf(&glb[..cut]).is_err(), "cut at {cut}");
    }
    let g = ::gltf::Gltf::from_slice(&glb).unwrap();
    let mut root = g.document.into_json();
    root.buffers[0].uri = Some("mesh.bin".into());
    assert!(file_error(read_gltf(root.to_string().unwrap().as_bytes())));
    root.buffers[0].uri = Some("data:application/octet-stream;base64,AAAA".into());
    assert!(file_error(read_gltf(root.to_string().unwrap().as_bytes())));
    // positions beyond f32 are refused on writing
    let huge = IndexedMesh::new(
        vec![DVec3::ZERO, DVec3::X, DVec3::splat(1e300)],
        vec![[0, 1, 2]],
    )
    .unwrap();
    assert!(matches!(
        write_glb(&huge),
        Err(Error::NumericOverflow { .. })
    ));
}

/// A seeded xorshift generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}

/// `data` with a few bytes changed, dropped or repeated.
fn mutate(data: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut d = data.to_vec();
    for _ in 0..1 + rng.next() % 4 {
        if d.is_empty() {
            break;
        }
        let at = (rng.next() % d.len() as u64) as usize;
        match rng.next() % 4 {
            0 => d[at] = rng.next() as u8,
            1 => d[at] ^= 1 << (rng.next() % 8),
            2 => {
                d.remove(at);
            }
            _ => d.truncate(at),
        }
    }
    d
}

#[test]
fn mutated_files_never_panic() {
    let m = with_attributes(&shapes::disc(2, 5).unwrap());
    let obj = write_obj(&m).into_bytes();
    let glb = write_glb(&m).unwrap();
    let json = embedded(&m, [1.0, 2.0, 3.0]).into_bytes();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut ok, mut refused) = (0, 0);
    let rounds = std::env::var("CASTELJAU_FUZZ_ROUNDS")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(1500);
    for _ in 0..rounds {
        for file in [&obj, &glb, &json] {
            match read_mesh(&mutate(file, &mut rng)) {
                Ok(f) => {
                    ok += 1;
                    // whatever is read is a valid indexed mesh
                    let n = f.mesh.positions().len() as u32;
                    assert!(f.mesh.triangles().iter().flatten().all(|v| *v < n));
                }
                Err(_) => refused += 1,
            }
        }
    }
    // the mutations reach both outcomes
    assert!(ok > 50 && refused > 50, "{ok} read, {refused} refused");
}

#[test]
fn a_textured_glb_carries_its_image_and_reads_back() {
    let m = with_attributes(&shapes::disc(2, 6).unwrap());
    // the smallest PNG signature is enough for the file's structure
    let png = b"\x89PNG\r\n\x1a\nrest of the image".to_vec();
    let bytes = write_glb_textured(&m, &png).unwrap();
    let g = ::gltf::Gltf::from_slice(&bytes).unwrap();
    assert_eq!(g.images().count(), 1);
    assert_eq!(g.materials().count(), 1);
    assert_eq!(read_gltf(&bytes).unwrap().mesh.triangles(), m.triangles());
    assert!(write_glb_textured(&m, b"GIF89a").is_err());
    assert!(write_glb_textured(&shapes::disc(2, 6).unwrap(), &png).is_err());
}
