//! Builds a circle, an ellipse and a hyperbola branch exactly as rational
//! curves, checks them against their implicit equations and prints their
//! control points and weights.
//!
//! `cargo run -p casteljau --example conics`

use casteljau::Error;
use casteljau::curve::conic::{circle, ellipse, hyperbola_branch};
use casteljau::curve::nurbs::NurbsCurve;
use casteljau::glam::DVec2;

fn main() -> Result<(), Error> {
    let c = circle(DVec2::new(1.0, 1.0), 2.0, 3)?;
    let e = ellipse(DVec2::ZERO, 3.0, 1.5, 0.5)?;
    let h = hyperbola_branch(1.0, 0.5, -0.8, 0.8)?;
    let n = NurbsCurve::circle(DVec2::ZERO, 1.0)?;

    let (mut dc, mut de, mut dh, mut dn) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (s, co) = 0.5f64.sin_cos();
    for k in 0..=1000 {
        let u = k as f64 / 1000.0;
        dc = dc.max(((c.eval(3.0 * u) - DVec2::new(1.0, 1.0)).length() - 2.0).abs());
        let p = e.eval(4.0 * u);
        let (x, y) = (co * p.x + s * p.y, -s * p.x + co * p.y); // back to the ellipse's axes
        de = de.max((x * x / 9.0 + y * y / 2.25 - 1.0).abs());
        let q = h.eval(u);
        dh = dh.max((q.x * q.x - q.y * q.y / 0.25 - 1.0).abs());
        dn = dn.max((n.eval(u).length() - 1.0).abs());
    }
    println!("circle of 3 arcs: largest radial error {dc:.1e}");
    for seg in c.segments() {
        println!("  points {:?} weights {:?}", seg.points(), seg.weights());
    }
    println!("ellipse 3 × 1.5 turned by 0.5 rad: largest implicit residual {de:.1e}");
    println!("hyperbola x² − 4y² = 1, t ∈ [−0.8, 0.8]: largest implicit residual {dh:.1e}");
    println!(
        "  points {:?} weights {:?} ({:?})",
        h.points(),
        h.weights(),
        h.conic_type()?
    );
    println!("unit circle as one quadratic NURBS: largest radial error {dn:.1e}");
    Ok(())
}
