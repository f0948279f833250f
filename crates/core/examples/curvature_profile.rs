//! Prints the curvature profile of a NURBS curve: parameter, arc length,
//! signed curvature and radius of the osculating circle, and its extrema.
//!
//! `cargo run -p casteljau --example curvature_profile`

use casteljau::curve::nurbs::NurbsCurve;
use casteljau::curve::{arclen::arc_length, frame::planar_frame};
use casteljau::glam::DVec2;
use casteljau::{Error, KnotVector};

fn main() -> Result<(), Error> {
    let knots = KnotVector::clamped(7, 3, 0.0, 1.0)?;
    let points = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(2.5, 2.5),
        DVec2::new(3.5, 0.5),
        DVec2::new(5.0, -1.0),
        DVec2::new(6.0, 1.0),
        DVec2::new(7.0, 0.0),
    ];
    let weights = vec![1.0, 2.0, 0.5, 1.0, 3.0, 1.0, 1.0];
    let c = NurbsCurve::new(knots, points, weights)?;
    println!(
        "{:>6} {:>10} {:>12} {:>12}",
        "u", "length", "curvature", "radius"
    );
    let (mut kmin, mut kmax) = ((0.0, f64::INFINITY), (0.0, f64::NEG_INFINITY));
    for k in 0..=20 {
        let u = k as f64 / 20.0;
        let f = planar_frame(&c, u)?;
        let s = arc_length(&c, 0.0, u, 1e-10)?;
        let r = f.osculating_circle().map_or(f64::INFINITY, |(_, r)| r);
        println!("{u:>6.2} {s:>10.5} {:>12.6} {r:>12.5}", f.curvature);
        if f.curvature < kmin.1 {
            kmin = (u, f.curvature);
        }
        if f.curvature > kmax.1 {
            kmax = (u, f.curvature);
        }
    }
    println!("total length {:.8}", arc_length(&c, 0.0, 1.0, 1e-12)?);
    println!(
        "curvature from {:.6} (u = {}) to {:.6} (u = {})",
        kmin.1, kmin.0, kmax.1, kmax.0
    );
    Ok(())
}
