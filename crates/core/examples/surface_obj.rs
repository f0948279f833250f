//! Tessellates the Utah teapot (32 bicubic patches, merged along their
//! shared boundaries) or the exact NURBS torus to a chordal tolerance,
//! writes the mesh as Wavefront OBJ (positions, normals, parameters), and
//! prints its size and the time it took:
//!
//! ```text
//! cargo run --release -p casteljau --example surface_obj -- teapot teapot.obj 1e-4
//! cargo run --release -p casteljau --example surface_obj -- torus torus.obj 1e-3
//! ```

use casteljau::surface::NurbsSurface;
use casteljau::surface::model::PatchModel;
use casteljau::surface::tessellate::tessellate_adaptive;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let what = args.next().unwrap_or_else(|| "teapot".into());
    let path = args.next().unwrap_or_else(|| format!("{what}.obj"));
    let tol: f64 = args.next().map_or(Ok(1e-4), |t| t.parse())?;
    let start = std::time::Instant::now();
    let mesh = match what.as_str() {
        "teapot" => PatchModel::utah_teapot()?.tessellate(tol)?,
        "torus" => tessellate_adaptive(&NurbsSurface::torus(3.0, 1.0)?, tol)?,
        other => return Err(format!("unknown surface {other:?}: teapot or torus").into()),
    };
    let took = start.elapsed();
    std::fs::write(&path, mesh.to_obj())?;
    println!(
        "{what} to {tol:e}: {} vertices, {} triangles in {:.2} ms, written to {path}",
        mesh.positions.len(),
        mesh.triangles.len(),
        took.as_secs_f64() * 1e3
    );
    Ok(())
}
