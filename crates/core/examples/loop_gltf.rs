//! Loop-subdivides a mesh (an OBJ, glTF or GLB file; an icosahedron with a
//! sharp crease round its middle when none is given), moves it onto the
//! limit surface and writes it as GLB with the limit normals, so that any
//! glTF viewer shows the smooth surface (lecture ch. 11).
//!
//! ```sh
//! cargo run --release -p casteljau --features io --example loop_gltf -- [OUT.glb] [IN] [LEVELS]
//! ```

use casteljau::mesh::subdiv::limit::{limit_normals, project_to_limit};
use casteljau::mesh::subdiv::{Creases, LoopBeta, Options, Scheme, subdivide};
use casteljau::mesh::{HalfEdgeMesh, io, shapes};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| "loop.glb".into());
    let input = args.next().filter(|a| a != "-");
    let levels: usize = args.next().map_or(Ok(3), |l| l.parse())?;
    let (mesh, creases) = match input {
        Some(path) => (io::read_mesh(&std::fs::read(&path)?)?.mesh, Creases::new()),
        None => {
            // an icosahedron, creased along the ten edges round its waist
            let m = shapes::icosphere(0);
            let creases = Creases::waist(&HalfEdgeMesh::new(&m)?);
            (m, creases)
        }
    };
    let h = HalfEdgeMesh::new(&mesh)?;
    let start = std::time::Instant::now();
    let o = Options {
        scheme: Scheme::Loop(LoopBeta::Warren),
        levels,
        creases,
        uvs: Default::default(),
    };
    let fine = subdivide(&h, mesh.uvs(), &o)?;
    let limit = project_to_limit(&fine.mesh, &fine.sharpness, LoopBeta::Warren)?;
    let normals = limit_normals(&fine.mesh, &fine.sharpness, LoopBeta::Warren)?;
    let took = start.elapsed();
    let mut m = limit.to_indexed().with_normals(normals)?;
    if let Some(t) = fine.uvs {
        m = m.with_uvs(t)?;
    }
    std::fs::write(&out, io::write_glb(&m)?)?;
    println!(
        "{} faces → {} faces in {levels} levels, on the limit surface, in {:.1} ms; wrote {out}",
        h.face_count(),
        limit.face_count(),
        took.as_secs_f64() * 1e3
    );
    Ok(())
}
