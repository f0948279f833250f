//! The analysis of lecture §11.3 for Loop's scheme and the modified
//! butterfly at every valence, and for the lecture's curve schemes: the
//! leading eigenvalues of the local subdivision matrix, the C¹ test from
//! them, and how fast the vertices of an icosahedron approach their limit
//! points.
//!
//! ```sh
//! cargo run -p casteljau --example subdivision_analysis
//! ```

use casteljau::mesh::subdiv::analysis::{CurveScheme, Spectrum, curve_matrix, local_matrix};
use casteljau::mesh::subdiv::limit::limit_positions;
use casteljau::mesh::subdiv::{LoopBeta, Scheme, Sharpness, loop_subdivide};
use casteljau::mesh::{HalfEdgeMesh, shapes};

fn leading(s: &Spectrum, n: usize) -> String {
    s.eigenvalues
        .iter()
        .take(n)
        .map(|l| {
            if l.im == 0.0 {
                format!("{:.4}", l.re)
            } else {
                format!("{:.4}{:+.4}i", l.re, l.im)
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

fn main() -> Result<(), casteljau::Error> {
    for (name, scheme, rings) in [
        ("Loop (Warren's β)", Scheme::Loop(LoopBeta::Warren), 2),
        ("Loop (Loop's β)", Scheme::Loop(LoopBeta::Loop), 2),
        ("modified butterfly", Scheme::BUTTERFLY, 2),
    ] {
        println!("{name}, inside, over {rings} rings:");
        for k in 3..=10 {
            let m = local_matrix(scheme, k, false, rings)?;
            let s = Spectrum::of(&m.matrix)?;
            println!(
                "  valence {k:2}: {:3} × {:<3} λ = {}  C1 test: {}",
                m.matrix.rows(),
                m.matrix.rows(),
                leading(&s, 5),
                if s.is_c1() { "passes" } else { "fails" }
            );
        }
    }
    println!("curve schemes:");
    for c in [
        CurveScheme::Chaikin,
        CurveScheme::CubicBSpline,
        CurveScheme::FourPoint,
    ] {
        let m = curve_matrix(c);
        let s = Spectrum::of(&m)?;
        let mask = s.limit_mask(&m)?;
        println!(
            "  {c:?}: λ = {}  limit mask {:?}  C1 test: {}",
            leading(&s, m.rows()),
            mask.iter()
                .map(|x| (x * 1e12).round() / 1e12)
                .collect::<Vec<_>>(),
            if s.is_c1_curve() { "passes" } else { "fails" }
        );
    }
    // the vertices of an icosahedron towards their limit points
    let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
    let limit = limit_positions(&ico, &Sharpness::none(), LoopBeta::Warren)?;
    println!("icosahedron, distance of its vertices from their limit points:");
    let mut last = f64::NAN;
    for levels in 1..=7 {
        let fine = loop_subdivide(&ico, levels, LoopBeta::Warren)?;
        let err = (0..12)
            .map(|v| (fine.positions()[v] - limit[v]).length())
            .fold(0.0, f64::max);
        // the centre moves only along the rotation-invariant eigenvectors:
        // the error falls by 5/8 − nβ a level (¼ for Warren's β)
        println!(
            "  level {levels}: {err:.3e}  (ratio to the level before {:.4}; 5/8 − 5β = {:.4})",
            err / last,
            0.625 - 5.0 * LoopBeta::Warren.beta(5)
        );
        last = err;
    }
    Ok(())
}
