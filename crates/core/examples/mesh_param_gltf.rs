//! Parametrizes a disc-like mesh (an OBJ, glTF or GLB file; a bumpy disc
//! when none is given) with Floater's shape-preserving weights over a
//! circle (lecture §10.3) and writes it as GLB with a checkerboard texture
//! mapped by the parameters, so that any glTF viewer shows how the layout
//! stretches the squares.
//!
//! ```sh
//! cargo run -p casteljau --features io --example mesh_param_gltf -- [OUT.glb] [IN]
//! ```

use casteljau::glam::DVec3;
use casteljau::mesh::param::{BorderMap, Weights, parametrize};
use casteljau::mesh::{HalfEdgeMesh, IndexedMesh, io, shapes};

/// A PNG of `w × h` RGB pixels, its image data in stored (uncompressed)
/// deflate blocks.
fn png(w: u32, h: u32, rgb: &[u8]) -> Vec<u8> {
    fn crc(bytes: &[u8]) -> u32 {
        let mut c = 0xffff_ffffu32;
        for b in bytes {
            c ^= u32::from(*b);
            for _ in 0..8 {
                c = if c & 1 == 1 {
                    0xedb8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc(&body).to_be_bytes());
    }
    let mut raw = Vec::new();
    for row in rgb.chunks(3 * w as usize) {
        raw.push(0); // no filter
        raw.extend_from_slice(row);
    }
    let mut z = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(65_535).collect();
    for (k, b) in blocks.iter().enumerate() {
        z.push(u8::from(k + 1 == blocks.len()));
        z.extend_from_slice(&(b.len() as u16).to_le_bytes());
        z.extend_from_slice(&(!(b.len() as u16)).to_le_bytes());
        z.extend_from_slice(b);
    }
    let (mut a, mut b) = (1u32, 0u32);
    for x in &raw {
        a = (a + u32::from(*x)) % 65_521;
        b = (b + a) % 65_521;
    }
    z.extend_from_slice(&((b << 16) | a).to_be_bytes());
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &z);
    chunk(&mut out, b"IEND", &[]);
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| "parametrized.glb".into());
    let mesh = match args.next() {
        Some(path) => io::read_mesh(&std::fs::read(&path)?)?.mesh,
        None => {
            let d = shapes::disc(12, 32)?;
            let lifted = d
                .positions()
                .iter()
                .map(|p| *p + DVec3::Z * (0.6 * (-4.0 * p.length_squared()).exp()))
                .collect();
            IndexedMesh::new(lifted, d.triangles().to_vec())?
        }
    };
    let h = HalfEdgeMesh::new(&mesh)?;
    let p = parametrize(&h, &BorderMap::Circle, Weights::ShapePreserving)?;
    println!(
        "{} vertices, {} flipped triangles, angle distortion mean {:.4} rad, max {:.4} rad",
        h.vertex_count(),
        p.flipped.len(),
        p.distortion.angle_mean,
        p.distortion.angle_max
    );
    // a checkerboard of 16 × 16 squares
    let size = 256u32;
    let rgb: Vec<u8> = (0..size * size)
        .flat_map(|k| {
            let (x, y) = (k % size / 16, k / size / 16);
            if (x + y) % 2 == 0 {
                [235, 235, 235]
            } else {
                [40, 90, 200]
            }
        })
        .collect();
    let textured = mesh
        .with_normals(h.vertex_normals())?
        .with_uvs(p.uv.clone())?;
    std::fs::write(
        &out,
        io::write_glb_textured(&textured, &png(size, size, &rgb))?,
    )?;
    println!("wrote {out}");
    Ok(())
}
