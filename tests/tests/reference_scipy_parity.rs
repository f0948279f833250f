//! The B-spline functions a scipy user reaches for, against scipy 1.17
//! (data: tests/data/scipy_parity_reference.json, made by
//! tests/data/gen_scipy_parity_reference.py): `BSpline.basis_element`, the
//! design matrix with derivative rows, `make_interp_spline` for degrees 1
//! to 5 with its default (not-a-knot) knots and with `bc_type="periodic"`
//! and `"natural"`, and `make_lsq_spline` with weights. Values agree to
//! 1e-12 relative to each case's data.

use casteljau::curve::bspline::{
    BasisElement, CubicEnds, fit_least_squares, interpolate_cubic, interpolate_not_a_knot,
    interpolate_periodic, not_a_knot_knots, periodic_knots,
};
use casteljau::glam::DVec2;
use casteljau::{BSplineCurve, Error, KnotVector};
use serde::Deserialize;

const REL: f64 = 1e-12;

#[derive(Deserialize)]
struct Element {
    id: String,
    t: Vec<f64>,
    x: Vec<f64>,
    values: Vec<Option<f64>>,
    d1: Vec<Option<f64>>,
    d2: Vec<Option<f64>>,
}

#[derive(Deserialize)]
struct Design {
    id: String,
    k: usize,
    t: Vec<f64>,
    x: Vec<f64>,
    n0: Vec<Vec<f64>>,
    n1: Vec<Vec<f64>>,
    n2: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct Interp {
    id: String,
    k: usize,
    bc_type: Option<String>,
    x: Vec<f64>,
    y: Vec<Vec<f64>>,
    t: Vec<f64>,
    c: Vec<Vec<f64>>,
    xe: Vec<f64>,
    ye: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct Lsq {
    id: String,
    k: usize,
    x: Vec<f64>,
    y: Vec<Vec<f64>>,
    w: Option<Vec<f64>>,
    t: Vec<f64>,
    c: Vec<Vec<f64>>,
}

#[derive(Deserialize)]
struct Data {
    basis_element: Vec<Element>,
    design_matrix: Vec<Design>,
    interp: Vec<Interp>,
    lsq: Vec<Lsq>,
}

fn data() -> Data {
    serde_json::from_str(include_str!("../data/scipy_parity_reference.json")).unwrap()
}

fn scale(rows: &[Vec<f64>]) -> f64 {
    rows.iter().flatten().fold(1.0f64, |m, v| m.max(v.abs()))
}

#[track_caller]
fn close(id: &str, got: f64, want: f64, scale: f64) {
    assert!(
        (got - want).abs() <= REL * scale,
        "{id}: {got} vs {want} (scale {scale})"
    );
}

#[test]
fn basis_elements_and_their_derivatives() {
    let d = data();
    assert!(d.basis_element.len() >= 10);
    for c in &d.basis_element {
        let b = BasisElement::new(&c.t).unwrap();
        let s = c
            .values
            .iter()
            .chain(&c.d1)
            .chain(&c.d2)
            .flatten()
            .fold(1.0f64, |m, v| m.max(v.abs()));
        for (i, &x) in c.x.iter().enumerate() {
            let mut got = [0.0; 3];
            b.derivs(x, &mut got);
            for (order, want) in [&c.values, &c.d1, &c.d2].iter().enumerate() {
                if let Some(w) = want[i] {
                    close(&format!("{} order {order} at {x}", c.id), got[order], w, s);
                }
            }
        }
    }
}

#[test]
fn design_matrices_with_derivative_rows() {
    let d = data();
    for c in &d.design_matrix {
        let t = KnotVector::new(c.t.clone(), c.k).unwrap();
        let a = t.design_matrix_derivs(&c.x, 2).unwrap();
        for (order, want) in [&c.n0, &c.n1, &c.n2].iter().enumerate() {
            let dense = a.dense(order).unwrap();
            let s = scale(want);
            assert_eq!(dense.rows(), want.len());
            for (r, row) in want.iter().enumerate() {
                assert_eq!(dense.cols(), row.len(), "{}", c.id);
                for (col, w) in row.iter().enumerate() {
                    close(
                        &format!("{} N{order}[{r}][{col}]", c.id),
                        dense.get(r, col),
                        *w,
                        s,
                    );
                    assert_eq!(dense.get(r, col), a.get(r, col, order));
                }
            }
        }
        // the values agree with the dense design matrix of the knot vector
        assert_eq!(t.design_matrix(&c.x).unwrap(), a.dense(0).unwrap());
    }
}

fn points(rows: &[Vec<f64>]) -> Vec<DVec2> {
    rows.iter()
        .map(|r| DVec2::new(r[0], r.get(1).copied().unwrap_or(0.0)))
        .collect()
}

#[test]
fn interpolation_of_every_degree_with_scipys_knots() {
    let d = data();
    let mut counted = [0usize; 3];
    for c in &d.interp {
        let y = points(&c.y);
        let s: BSplineCurve<DVec2> = match c.bc_type.as_deref() {
            None => {
                let t = not_a_knot_knots(&c.x, c.k).unwrap();
                assert_eq!(t.knots(), c.t.as_slice(), "{}: knots", c.id);
                counted[0] += 1;
                interpolate_not_a_knot(&y, &c.x, c.k).unwrap()
            }
            Some("periodic") => {
                let t = periodic_knots(&c.x, c.k).unwrap();
                for (g, w) in t.knots().iter().zip(&c.t) {
                    close(
                        &format!("{}: knots", c.id),
                        *g,
                        *w,
                        scale(std::slice::from_ref(&c.x)),
                    );
                }
                assert_eq!(t.knots().len(), c.t.len());
                counted[1] += 1;
                interpolate_periodic(&y, &c.x, c.k).unwrap()
            }
            Some("natural") => {
                counted[2] += 1;
                interpolate_cubic(&y, &c.x, CubicEnds::Natural).unwrap()
            }
            Some(other) => panic!("{}: unknown bc_type {other}", c.id),
        };
        let sc = scale(&c.y).max(scale(&c.c));
        assert_eq!(s.points().len(), c.c.len(), "{}: coefficient count", c.id);
        for (g, w) in s.points().iter().zip(points(&c.c)) {
            close(&c.id, g.x, w.x, sc);
            close(&c.id, g.y, w.y, sc);
        }
        for (x, w) in c.xe.iter().zip(points(&c.ye)) {
            let g = s.eval(*x);
            close(&format!("{} at {x}", c.id), g.x, w.x, sc);
            close(&format!("{} at {x}", c.id), g.y, w.y, sc);
        }
    }
    assert!(
        counted[0] >= 50 && counted[1] >= 8 && counted[2] >= 3,
        "{counted:?}"
    );
}

#[test]
fn least_squares_with_scipys_weights_squared() {
    let d = data();
    for c in &d.lsq {
        let y = points(&c.y);
        let t = KnotVector::new(c.t.clone(), c.k).unwrap();
        // scipy minimizes Σ (w r)²: our weights are its squares
        let w2: Option<Vec<f64>> = c.w.as_ref().map(|w| w.iter().map(|v| v * v).collect());
        let s = fit_least_squares(&y, &c.x, w2.as_deref(), t).unwrap();
        let sc = scale(&c.y).max(scale(&c.c));
        for (g, w) in s.points().iter().zip(points(&c.c)) {
            close(&c.id, g.x, w.x, sc);
            close(&c.id, g.y, w.y, sc);
        }
    }
}

#[test]
fn bad_input_to_the_scipy_style_functions() {
    assert!(matches!(
        BasisElement::new(&[1.0]),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        BasisElement::new(&[0.0, 2.0, 1.0]),
        Err(Error::Knots(casteljau::KnotError::Decreasing { .. }))
    ));
    assert!(matches!(
        BasisElement::new(&[1.0, 1.0, 1.0]),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        BasisElement::new(&[0.0, f64::NAN]),
        Err(Error::NonFinite { .. })
    ));
    let b = BasisElement::new(&[0.0, 1.0, 2.0]).unwrap();
    assert!(b.eval(f64::NAN).is_nan());
    assert_eq!(b.eval(-1.0), 0.0);
    let x = [0.0, 1.0, 2.0, 3.0];
    assert!(matches!(
        not_a_knot_knots(&x, 0),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        not_a_knot_knots(&x, 4),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        not_a_knot_knots(&[0.0, 2.0, 1.0, 3.0], 2),
        Err(Error::NotIncreasing { .. })
    ));
    let y = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
    assert!(matches!(
        interpolate_not_a_knot(&y[..3], &x, 2),
        Err(Error::LengthMismatch { .. })
    ));
    // periodic data must close
    assert!(matches!(
        interpolate_periodic(&y, &x, 2),
        Err(Error::Degenerate { .. })
    ));
    let closed = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::ZERO];
    assert!(interpolate_periodic(&closed, &x, 2).is_ok());
    assert!(matches!(
        interpolate_periodic(&closed[..2], &x[..2], 2),
        Err(Error::TooShort { .. })
    ));
    let t = KnotVector::clamped(5, 2, 0.0, 1.0).unwrap();
    assert!(matches!(
        t.design_matrix_derivs(&[2.0], 1),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        t.design_matrix_derivs(&[f64::NAN], 1),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        t.design_matrix_derivs(&[0.5], usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    let a = t.design_matrix_derivs(&[0.5], 1).unwrap();
    assert!(matches!(a.dense(2), Err(Error::ParameterOutOfRange { .. })));
    assert!(a.band(1, 0).is_empty() && a.band(0, 5).is_empty());
}
