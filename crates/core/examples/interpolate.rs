//! Fits interpolating Bézier splines through points and prints their
//! control points: lecture Catmull-Rom with chord-length parameters, the
//! chapter's §6.12 handles and the §6.13 single interpolating curve.
//!
//! `cargo run -p casteljau --example interpolate`

use casteljau::curve::interpolate::{
    CatmullRomEnds, CatmullRomTangents, catmull_rom, chapter_interpolant, interpolating_bezier,
};
use casteljau::glam::DVec2;
use casteljau::{BezierSpline, Error};

fn print_spline(title: &str, s: &BezierSpline<DVec2>) {
    println!("{title}");
    for seg in s.segments() {
        let pts: Vec<String> = seg
            .points()
            .iter()
            .map(|p| format!("({:.4}, {:.4})", p.x, p.y))
            .collect();
        println!(
            "  [{:.4}, {:.4}]  {}",
            seg.domain().start(),
            seg.domain().end(),
            pts.join("  ")
        );
    }
}

fn main() -> Result<(), Error> {
    // Chapter §6.12 worked example (L1015-L1027).
    let data: Vec<DVec2> = [
        (0.5, 0.0),
        (0.5, 0.5),
        (0.0, 1.0),
        (1.0, 1.5),
        (1.5, 1.0),
        (1.0, 0.5),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    print_spline(
        "chapter §6.12 interpolant (unit parameters):",
        &chapter_interpolant(&data)?,
    );

    let mut chord = vec![0.0];
    for w in data.windows(2) {
        chord.push(chord[chord.len() - 1] + (w[1] - w[0]).length());
    }
    let cr = catmull_rom(
        &data,
        &chord,
        CatmullRomEnds::Natural,
        CatmullRomTangents::Secant,
    )?;
    print_spline("Catmull-Rom, chord-length parameters, natural ends:", &cr);
    for (j, (p, t)) in data.iter().zip(&chord).enumerate() {
        let err = (cr.eval(*t) - *p).length();
        println!("  point {j}: interpolation error {err:.1e}");
    }

    // Chapter §6.13 worked example (L1083-L1089).
    let q = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(2.0, 1.0),
        DVec2::new(3.0, 0.0),
    ];
    let c = interpolating_bezier(&q, &[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0])?;
    let pts: Vec<String> = c
        .points()
        .iter()
        .map(|p| format!("({:.4}, {:.4})", p.x, p.y))
        .collect();
    println!("chapter §6.13 interpolating cubic: {}", pts.join("  "));
    Ok(())
}
