//! Tessellates the exact NURBS torus to a chordal tolerance and writes it
//! as Wavefront OBJ (positions, normals, parameters), then prints the size
//! of the mesh and the time it took:
//!
//! ```text
//! cargo run --release -p casteljau --example surface_obj -- torus.obj 1e-4
//! ```

use casteljau::surface::NurbsSurface;
use casteljau::surface::tessellate::tessellate_adaptive;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "torus.obj".into());
    let tol: f64 = args.next().map_or(Ok(1e-3), |t| t.parse())?;
    let torus = NurbsSurface::torus(3.0, 1.0)?;
    let start = std::time::Instant::now();
    let mesh = tessellate_adaptive(&torus, tol)?;
    let took = start.elapsed();
    std::fs::write(&path, mesh.to_obj())?;
    println!(
        "torus to {tol:e}: {} vertices, {} triangles in {:.2} ms, written to {path}",
        mesh.positions.len(),
        mesh.triangles.len(),
        took.as_secs_f64() * 1e3
    );
    Ok(())
}
