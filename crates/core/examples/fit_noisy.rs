//! Fits B-splines to noisy samples of a planar curve and prints the
//! residuals: least squares on fixed knots, then fitting to a tolerance.
//!
//! `cargo run -p casteljau --example fit_noisy`

use casteljau::curve::bspline::{
    Parametrization, fit_least_squares, fit_to_tolerance, parametrize,
};
use casteljau::glam::DVec2;
use casteljau::{Error, Interval, KnotVector};

/// Deterministic noise in [-1, 1] (a linear congruential generator).
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn main() -> Result<(), Error> {
    let mut noise = Noise(2026);
    let amplitude = 0.01;
    // A lemniscate-like figure eight, sampled at 400 points with noise.
    let data: Vec<DVec2> = (0..400)
        .map(|i| {
            let s = std::f64::consts::TAU * i as f64 / 399.0;
            let clean = DVec2::new(s.cos(), (2.0 * s).sin() / 2.0);
            clean + DVec2::new(noise.next(), noise.next()) * amplitude
        })
        .collect();
    let x = parametrize(&data, Parametrization::Centripetal, Interval::UNIT)?;

    let knots = KnotVector::clamped(24, 3, 0.0, 1.0)?;
    let lsq = fit_least_squares(&data, &x, None, knots)?;
    let residuals: Vec<f64> = data
        .iter()
        .zip(&x)
        .map(|(p, &u)| (lsq.eval(u) - *p).length())
        .collect();
    let rms = (residuals.iter().map(|r| r * r).sum::<f64>() / residuals.len() as f64).sqrt();
    let max = residuals.iter().fold(0.0f64, |m, r| m.max(*r));
    println!(
        "least squares, 24 control points: rms residual {rms:.5}, max {max:.5} (noise amplitude {amplitude})"
    );

    for tol in [0.05, 0.02] {
        let fit = fit_to_tolerance(&data, &x, 3, tol)?;
        println!(
            "fit to tolerance {tol}: {} control points, max residual {:.5}",
            fit.curve.points().len(),
            fit.max_residual
        );
    }
    Ok(())
}
