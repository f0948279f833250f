//! casteljau against scipy.interpolate (data: tests/data/bspline_reference.json,
//! made by tests/data/gen_bspline_reference.py), at 1e-12 relative to each case's
//! size. scipy's conventions match ours: right limits at interior knots, the left
//! limit at the right end of the domain.

use casteljau::glam::{DVec2, DVec3};
use casteljau::{BSplineCurve, KnotVector, Vector};
use casteljau_tests::reference::{self, Nodes};

const REL: f64 = 1e-12;

fn points<V: Vector>(rows: &Nodes) -> Vec<V> {
    rows.iter().map(|r| V::from_coords(r)).collect()
}

fn scale(sets: &[&Nodes]) -> f64 {
    sets.iter()
        .flat_map(|s| s.iter().flatten())
        .fold(1.0f64, |m, v| m.max(v.abs()))
}

#[track_caller]
fn check<V: Vector>(id: &str, got: &[V], want: &Nodes, scale: f64) {
    let want: Vec<V> = points(want);
    assert_eq!(got.len(), want.len(), "{id}: length");
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        for i in 0..V::DIM {
            let err = (g.coord(i) - w.coord(i)).abs();
            assert!(
                err <= REL * scale,
                "{id}[{k}]: {g:?} vs {w:?}, error {err:e} at scale {scale}"
            );
        }
    }
}

macro_rules! by_dim {
    ($dim:expr, $f:ident, $($arg:expr),*) => {
        match $dim {
            1 => $f::<f64>($($arg),*),
            2 => $f::<DVec2>($($arg),*),
            3 => $f::<DVec3>($($arg),*),
            d => panic!("dimension {d}"),
        }
    };
}

fn eval_case<V: Vector>(c: &reference::SplineEvaluate) {
    let kv = KnotVector::new(c.knots.clone(), c.degree).unwrap();
    let curve = BSplineCurve::new(kv, points::<V>(&c.coeffs)).unwrap();
    let sc = scale(&[&c.coeffs, &c.values]);
    let single: Vec<V> = c.x.iter().map(|&u| curve.eval(u)).collect();
    check(&c.id, &single, &c.values, sc);
    let mut batch = vec![V::zero(); c.x.len()];
    curve.eval_many(&c.x, &mut batch).unwrap();
    check(&c.id, &batch, &c.values, sc);
    let basis: Vec<V> = c.x.iter().map(|&u| curve.eval_basis(u).unwrap()).collect();
    check(&c.id, &basis, &c.values, sc);
    let dc = curve.derivative_curve();
    for (k, want) in [(1, &c.d1), (2, &c.d2), (3, &c.d3)] {
        let sck = scale(&[&c.coeffs, want]) * 10f64.powi(k);
        let got: Vec<V> = c.x.iter().map(|&u| curve.deriv(u, k as usize)).collect();
        check(&format!("{} d{k}", c.id), &got, want, sck);
        let mut all = vec![V::zero(); k as usize + 1];
        let via: Vec<V> =
            c.x.iter()
                .map(|&u| {
                    curve.derivs_checked(u, &mut all).unwrap();
                    all[k as usize]
                })
                .collect();
        check(&format!("{} derivs d{k}", c.id), &via, want, sck);
        // A knot of multiplicity n makes the derivative a discontinuous spline.
        if let (1, Ok(dc)) = (k, &dc) {
            let hod: Vec<V> = c.x.iter().map(|&u| dc.eval(u)).collect();
            check(&format!("{} derivative curve", c.id), &hod, want, sck);
        }
    }
}

#[test]
fn evaluation_and_derivatives_match_scipy() {
    let r = reference::bspline();
    assert!(r.generator["scipy"].is_string());
    assert!(r.evaluate.len() >= 30);
    for c in &r.evaluate {
        by_dim!(c.coeffs[0].len(), eval_case, c);
    }
}

#[test]
fn design_matrices_match_scipy() {
    for c in &reference::bspline().design_matrix {
        let kv = KnotVector::new(c.knots.clone(), c.degree).unwrap();
        let a = kv.design_matrix(&c.x).unwrap();
        for (k, row) in c.matrix.iter().enumerate() {
            for (i, v) in row.iter().enumerate() {
                assert!(
                    (a.get(k, i) - v).abs() <= REL,
                    "{}: ({k},{i}) {} vs {v}",
                    c.id,
                    a.get(k, i)
                );
            }
        }
    }
}

fn insert_case<V: Vector>(c: &reference::Insert) {
    let kv = KnotVector::new(c.knots.clone(), c.degree).unwrap();
    let curve = BSplineCurve::new(kv, points::<V>(&c.coeffs)).unwrap();
    let sc = scale(&[&c.coeffs, &c.coeffs_out]);
    let ins = curve.insert_knot_times(c.x_new, c.mult).unwrap();
    assert_eq!(ins.knots().knots(), &c.knots_out[..], "{}", c.id);
    check(&c.id, ins.points(), &c.coeffs_out, sc);
    let many = curve.refine(&vec![c.x_new; c.mult]).unwrap();
    assert_eq!(many.knots().knots(), &c.knots_out[..], "{} (refine)", c.id);
    check(
        &format!("{} (refine)", c.id),
        many.points(),
        &c.coeffs_out,
        sc,
    );
}

#[test]
fn knot_insertion_matches_scipy() {
    for c in &reference::bspline().insert {
        by_dim!(c.coeffs[0].len(), insert_case, c);
    }
}

fn interp_case<V: Vector>(c: &reference::Interp) {
    use casteljau::curve::bspline::{CubicEnds, interpolate, interpolate_cubic};
    let y: Vec<V> = points(&c.y);
    let sc = scale(&[&c.y, &c.coeffs]);
    // scipy's own knots through our banded collocation solve
    let kv = KnotVector::new(c.knots.clone(), c.degree).unwrap();
    let bc = &c.bc_type;
    let ours = if bc.is_null() || bc == "not-a-knot" {
        interpolate(&y, &c.x, c.degree, Some(kv.clone())).unwrap()
    } else {
        let ends = if bc == "natural" {
            CubicEnds::Natural
        } else if bc == "clamped" {
            CubicEnds::Tangents(V::zero(), V::zero())
        } else if bc == "periodic" {
            CubicEnds::Periodic
        } else {
            let d0 = V::from_coords(
                &serde_json::from_value::<Vec<f64>>(bc["start"][0][1].clone()).unwrap(),
            );
            let d1 = V::from_coords(
                &serde_json::from_value::<Vec<f64>>(bc["end"][0][1].clone()).unwrap(),
            );
            CubicEnds::Tangents(d0, d1)
        };
        interpolate_cubic(&y, &c.x, ends).unwrap()
    };
    assert_eq!(ours.knots().knots(), &c.knots[..], "{}: knots", c.id);
    check(&c.id, ours.points(), &c.coeffs, sc);
    if bc == "not-a-knot" || (bc.is_null() && c.degree == 3) {
        let nak = interpolate_cubic(&y, &c.x, CubicEnds::NotAKnot).unwrap();
        assert_eq!(
            nak.knots().knots(),
            &c.knots[..],
            "{}: not-a-knot knots",
            c.id
        );
        check(
            &format!("{} (not-a-knot)", c.id),
            nak.points(),
            &c.coeffs,
            sc,
        );
    }
}

#[test]
fn interpolation_matches_scipy() {
    let r = reference::bspline();
    assert!(r.interp.len() >= 10);
    for c in &r.interp {
        by_dim!(c.y[0].len(), interp_case, c);
    }
}

fn lsq_case<V: Vector>(c: &reference::Lsq) {
    let y: Vec<V> = points(&c.y);
    let kv = KnotVector::new(c.knots.clone(), c.degree).unwrap();
    // scipy minimizes Σ (w_k r_k)², ours Σ w_k r_k²: pass the squares.
    let w: Option<Vec<f64>> = c.w.as_ref().map(|w| w.iter().map(|v| v * v).collect());
    let ours = casteljau::curve::bspline::fit_least_squares(&y, &c.x, w.as_deref(), kv).unwrap();
    // least squares amplifies rounding by the condition number of AᵀA
    check(&c.id, ours.points(), &c.coeffs, scale(&[&c.y, &c.coeffs]));
}

#[test]
fn least_squares_matches_scipy() {
    for c in &reference::bspline().lsq {
        by_dim!(c.y[0].len(), lsq_case, c);
    }
}
