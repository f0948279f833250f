//! Samples Bézier curves and writes an SVG with the curves, their control
//! polygons and the de Casteljau construction at t = 1/3.
//!
//! `cargo run -p casteljau --example sample_svg -- out.svg` (default: bezier.svg)

use std::fmt::Write as _;

use casteljau::BezierCurve;
use casteljau::glam::DVec2;
use casteljau::prelude::*;

fn polyline(points: &[DVec2], style: &str, out: &mut String) {
    let pts: Vec<String> = points
        .iter()
        .map(|p| format!("{:.4},{:.4}", p.x, p.y))
        .collect();
    let _ = writeln!(out, r#"<polyline points="{}" {style}/>"#, pts.join(" "));
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "bezier.svg".into());
    // Chapter Fig. 6.1: a cubic with a cusp and one with a loop, side by side.
    let curves = [
        BezierCurve::new(vec![
            DVec2::new(40.0, 260.0),
            DVec2::new(360.0, 40.0),
            DVec2::new(40.0, 40.0),
            DVec2::new(360.0, 260.0),
        ])?,
        BezierCurve::new(vec![
            DVec2::new(440.0, 260.0),
            DVec2::new(800.0, 30.0),
            DVec2::new(400.0, 30.0),
            DVec2::new(760.0, 260.0),
        ])?,
    ];
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="800" height="300" viewBox="0 0 800 300">"#
    );
    let _ = writeln!(svg, r#"<rect width="800" height="300" fill="white"/>"#);
    let mut samples = 0;
    for c in &curves {
        polyline(
            c.points(),
            r##"fill="none" stroke="#999" stroke-dasharray="4 3""##,
            &mut svg,
        );
        let line = c.flatten(0.05)?;
        samples += line.len();
        polyline(
            &line,
            r##"fill="none" stroke="#1565c0" stroke-width="2""##,
            &mut svg,
        );
        let scheme = c.de_casteljau(1.0 / 3.0)?;
        for j in 1..c.degree() {
            polyline(
                scheme.level(j),
                r##"fill="none" stroke="#e65100""##,
                &mut svg,
            );
        }
        let p = scheme.point();
        let _ = writeln!(
            svg,
            r##"<circle cx="{:.4}" cy="{:.4}" r="4" fill="#e65100"/>"##,
            p.x, p.y
        );
    }
    svg.push_str("</svg>\n");
    std::fs::write(&path, svg)?;
    println!(
        "wrote {path}: {} curves, {samples} polyline vertices",
        curves.len()
    );
    Ok(())
}
