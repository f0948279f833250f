//! Evaluates a NURBS surface, the exact unit sphere, at a few parameters
//! and prints each point with its unit normal and its distance from the
//! centre (1 up to rounding):
//!
//! ```text
//! cargo run -p casteljau --example nurbs_surface_point
//! ```

use casteljau::surface::{NurbsSurface, surface_normal};

fn main() -> Result<(), casteljau::Error> {
    let sphere = NurbsSurface::sphere(1.0)?;
    for (u, v) in [(0.0, 0.0), (0.125, 0.5), (0.3, 0.8), (0.75, 1.0)] {
        let p = sphere.eval(u, v);
        let n = surface_normal(&sphere, u, v)?;
        println!(
            "S({u:.3}, {v:.3}) = ({:+.6}, {:+.6}, {:+.6})  normal ({:+.6}, {:+.6}, {:+.6})  |S| - 1 = {:+.1e}",
            p.x,
            p.y,
            p.z,
            n.x,
            n.y,
            n.z,
            p.length() - 1.0
        );
    }
    Ok(())
}
