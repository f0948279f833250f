//! Inserts knots into a cubic B-spline, printing each Boehm step, then
//! converts the curve to its Bézier segments and prints them.
//!
//! `cargo run -p casteljau --example knot_insertion`

use casteljau::glam::DVec2;
use casteljau::{BSplineCurve, Error, KnotVector};

fn fmt(p: DVec2) -> String {
    format!("({:.4}, {:.4})", p.x, p.y)
}

fn main() -> Result<(), Error> {
    let knots = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0], 3)?;
    let points = vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 3.0),
        DVec2::new(5.0, 1.0),
        DVec2::new(6.0, 3.0),
        DVec2::new(8.0, 0.0),
    ];
    let mut curve = BSplineCurve::new(knots, points)?;
    println!("knots {:?}", curve.knots().knots());
    for knot in [1.5, 1.5, 2.25] {
        let step = curve.boehm(knot)?;
        println!(
            "insert {knot}: span {}, new points d̄_{}..d̄_{} with α = {:?}",
            step.span,
            step.first,
            step.first + step.alphas.len() - 1,
            step.alphas
        );
        curve = step.curve;
    }
    println!("knots {:?}", curve.knots().knots());
    let bezier = curve.to_bezier_spline()?;
    println!("{} Bézier segments:", bezier.len());
    for seg in bezier.segments() {
        let pts: Vec<String> = seg.points().iter().map(|p| fmt(*p)).collect();
        println!(
            "  [{}, {}]  {}",
            seg.domain().start(),
            seg.domain().end(),
            pts.join("  ")
        );
    }
    Ok(())
}
