//! Reads a mesh file (OBJ, glTF or GLB; a torus with a hole punched in it
//! when none is given) and prints what lecture ch. 10 asks of it: the
//! manifold check, V, E, F, the Euler characteristic, the genus and the
//! border loops (Thm. 10.1).
//!
//! ```sh
//! cargo run -p casteljau --features io --example mesh_topology -- [FILE]
//! ```

use casteljau::mesh::{HalfEdgeMesh, IndexedMesh, io, shapes};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mesh = match std::env::args().nth(1) {
        Some(path) => io::read_mesh(&std::fs::read(&path)?)?.mesh,
        None => {
            // a torus without two of its faces: genus 1, one border
            let t = shapes::torus(24, 12, 2.0, 0.6)?;
            IndexedMesh::new(t.positions().to_vec(), t.triangles()[2..].to_vec())?
        }
    };
    let report = mesh.validate();
    if !report.is_manifold() {
        println!("not a manifold: {report:?}");
        return Ok(());
    }
    let h = HalfEdgeMesh::new(&mesh)?;
    let t = h.topology();
    println!(
        "V = {}, E = {}, F = {}: V - E + F = {}",
        t.vertices, t.edges, t.faces, t.euler
    );
    println!(
        "{} component(s), genus {}, {} border loop(s)",
        t.components, t.genus, t.borders
    );
    for (k, lp) in h.border_loops().iter().enumerate() {
        println!("border {k}: {} vertices", lp.len());
    }
    Ok(())
}
