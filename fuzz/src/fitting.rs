//! Fitting: interpolation, least squares and parametrizations (lecture
//! §4.5-§4.6, §6.13 of the chapter).

use arbitrary::Arbitrary;
use casteljau::curve::bspline::{
    CubicEnds, Parametrization, check_schoenberg_whitney, fit_least_squares, fit_to_tolerance,
    interpolate, interpolate_cubic, interpolate_not_a_knot, interpolate_periodic,
    knots_by_averaging, not_a_knot_knots, parametrize, periodic_knots,
};
use casteljau::curve::interpolate::{
    CatmullRomEnds, CatmullRomTangents, catmull_rom, chapter_interpolant, interpolating_bezier,
    interpolating_bezier_uniform,
};
use casteljau::glam::DVec2;
use casteljau::{BSplineCurve, Interval, KnotVector};

use crate::{Count, Num, P2, finite, nums, ok, points2, scale};

/// Data points, their parameters (given or computed) and a fitting method.
#[derive(Debug, Arbitrary)]
pub struct Input {
    points: Vec<P2>,
    params: Params,
    method: Method,
}

#[derive(Debug, Arbitrary)]
enum Params {
    Given(Vec<Num>),
    Uniform,
    Chordal,
    Centripetal,
    Exponent(Num),
}

#[derive(Debug, Arbitrary)]
enum Method {
    Interpolate(Count, Option<(Vec<Num>, Count)>),
    Cubic(u8, P2, P2),
    NotAKnot(Count),
    Periodic(Count),
    LeastSquares(Count, Vec<Num>, Option<Vec<Num>>),
    ToTolerance(Count, Num),
    CatmullRom(u8, bool),
    Chapter,
    Bezier,
    BezierUniform,
    Averaging(Count),
    KnotsOnly(Count, bool),
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    let pts = points2(&input.points);
    let unit = Interval::UNIT;
    let params = match &input.params {
        Params::Given(v) => Some(nums(v)),
        Params::Uniform => ok(parametrize(&pts, Parametrization::Uniform, unit)),
        Params::Chordal => ok(parametrize(&pts, Parametrization::Chordal, unit)),
        Params::Centripetal => ok(parametrize(&pts, Parametrization::Centripetal, unit)),
        Params::Exponent(p) => ok(parametrize(&pts, Parametrization::Exponent(p.0), unit)),
    };
    let Some(x) = params else { return };
    if !matches!(input.params, Params::Given(_)) {
        assert_eq!(x.len(), pts.len());
        assert!(
            x.windows(2).all(|w| w[0] < w[1]),
            "parameters not increasing: {x:?}"
        );
        assert!(x[0] == 0.0 && x[x.len() - 1] == 1.0, "{x:?}");
    }
    let s = scale(&pts);
    match &input.method {
        Method::Interpolate(n, knots) => {
            let t = match knots {
                Some((k, m)) => match ok(KnotVector::new(nums(k), m.0)) {
                    Some(t) => Some(t),
                    None => return,
                },
                None => None,
            };
            if let Some(c) = ok(interpolate(&pts, &x, n.0, t)) {
                interpolates(&c, &pts, &x, s);
            }
        }
        Method::Cubic(kind, a, b) => {
            let ends = match kind % 5 {
                0 => CubicEnds::Tangents(a.get(), b.get()),
                1 => CubicEnds::Natural,
                2 => CubicEnds::NotAKnot,
                3 => CubicEnds::Bessel,
                _ => CubicEnds::Periodic,
            };
            if let Some(c) = ok(interpolate_cubic(&pts, &x, ends)) {
                interpolates(&c, &pts, &x, s);
            }
        }
        Method::NotAKnot(k) => {
            if let Some(t) = ok(not_a_knot_knots(&x, k.0)) {
                ok(check_schoenberg_whitney(&t, &x));
            }
            if let Some(c) = ok(interpolate_not_a_knot(&pts, &x, k.0)) {
                interpolates(&c, &pts, &x, s);
            }
        }
        Method::Periodic(k) => {
            ok(periodic_knots(&x, k.0));
            if let Some(c) = ok(interpolate_periodic(&pts, &x, k.0)) {
                finite("periodic interpolant", c.points());
            }
        }
        Method::LeastSquares(n, knots, weights) => {
            let Some(t) = ok(KnotVector::new(nums(knots), n.0)) else {
                return;
            };
            let w = weights.as_ref().map(|w| nums(w));
            if let Some(c) = ok(fit_least_squares(&pts, &x, w.as_deref(), t)) {
                finite("least-squares fit", c.points());
            }
        }
        Method::ToTolerance(n, tol) => {
            if let Some(f) = ok(fit_to_tolerance(&pts, &x, n.0, tol.0)) {
                finite("fit to tolerance", f.curve.points());
                assert!(
                    f.max_residual <= tol.0 * (1.0 + 1e-9),
                    "{} > {}",
                    f.max_residual,
                    tol.0
                );
            }
        }
        Method::CatmullRom(kind, secant) => {
            let ends = match kind % 3 {
                0 => CatmullRomEnds::Natural,
                1 => CatmullRomEnds::Chord,
                _ => CatmullRomEnds::Closed,
            };
            let tangents = if *secant {
                CatmullRomTangents::Secant
            } else {
                CatmullRomTangents::Lecture
            };
            if let Some(sp) = ok(catmull_rom(&pts, &x, ends, tangents)) {
                sp.segments()
                    .iter()
                    .for_each(|b| finite("Catmull-Rom", b.points()));
                for (p, u) in pts.iter().zip(&x) {
                    let q = sp.eval(*u);
                    assert!(
                        (q - *p).abs().max_element() <= 1e-9 * s,
                        "Catmull-Rom misses {p:?}: {q:?}"
                    );
                }
            }
        }
        Method::Chapter => {
            if let Some(sp) = ok(chapter_interpolant(&pts)) {
                sp.segments()
                    .iter()
                    .for_each(|b| finite("chapter interpolant", b.points()));
            }
        }
        Method::Bezier | Method::BezierUniform => {
            let r = if matches!(input.method, Method::Bezier) {
                interpolating_bezier(&pts, &x)
            } else {
                interpolating_bezier_uniform(&pts)
            };
            if let Some(c) = ok(r) {
                finite("interpolating Bézier", c.points());
                if matches!(input.method, Method::Bezier) {
                    for (p, u) in pts.iter().zip(&x) {
                        let q = c.eval(*u);
                        assert!(
                            (q - *p).abs().max_element() <= 1e-8 * s,
                            "misses {p:?}: {q:?}"
                        );
                    }
                }
            }
        }
        Method::Averaging(n) => {
            if let Some(t) = ok(knots_by_averaging(&x, n.0)) {
                ok(check_schoenberg_whitney(&t, &x));
            }
        }
        Method::KnotsOnly(k, periodic) => {
            if *periodic {
                ok(periodic_knots(&x, k.0));
            } else {
                ok(not_a_knot_knots(&x, k.0));
            }
        }
    }
}

/// An interpolant meets its data (relative to the data's size).
fn interpolates(c: &BSplineCurve<DVec2>, pts: &[DVec2], x: &[f64], s: f64) {
    finite("interpolant", c.points());
    for (p, u) in pts.iter().zip(x) {
        let q = c.eval(*u);
        assert!(
            (q - *p).abs().max_element() <= 1e-6 * s,
            "the interpolant misses {p:?} at {u}: {q:?}"
        );
    }
}
