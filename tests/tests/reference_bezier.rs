//! casteljau against the PyPI package `bezier` (data: tests/data/bezier_reference.json,
//! made by tests/data/gen_bezier_reference.py). Values agree to 1e-12 relative to
//! the size of each case's data.

use casteljau::glam::{DVec2, DVec3, DVec4};
use casteljau::{BezierCurve, Vector};
use casteljau_tests::reference::{self, Nodes};

const REL: f64 = 1e-12;

fn points<V: Vector>(rows: &Nodes) -> Vec<V> {
    rows.iter()
        .map(|r| {
            assert_eq!(r.len(), V::DIM);
            V::from_coords(r)
        })
        .collect()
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
    for (g, w) in got.iter().zip(&want) {
        for i in 0..V::DIM {
            let err = (g.coord(i) - w.coord(i)).abs();
            assert!(
                err <= REL * scale,
                "{id}: {g:?} vs {w:?}, error {err:e} at scale {scale}"
            );
        }
    }
}

/// Runs `$body` with `$v` bound to the vector type of dimension `$dim`.
macro_rules! by_dim {
    ($dim:expr, $f:ident, $($arg:expr),*) => {
        match $dim {
            1 => $f::<f64>($($arg),*),
            2 => $f::<DVec2>($($arg),*),
            3 => $f::<DVec3>($($arg),*),
            4 => $f::<DVec4>($($arg),*),
            d => panic!("dimension {d}"),
        }
    };
}

fn eval_case<V: Vector>(c: &reference::Evaluate) {
    let curve = BezierCurve::new(points::<V>(&c.nodes)).unwrap();
    let sc = scale(&[&c.nodes, &c.points]);
    let mut batch = vec![V::zero(); c.s.len()];
    curve.eval_many(&c.s, &mut batch).unwrap();
    check(&c.id, &batch, &c.points, sc);
    let single: Vec<V> = c.s.iter().map(|&s| curve.eval(s)).collect();
    check(&c.id, &single, &c.points, sc);
    let bern: Vec<V> = c.s.iter().map(|&s| curve.eval_bernstein(s)).collect();
    check(&c.id, &bern, &c.points, sc);
    let mono = curve.to_monomial().unwrap();
    let horner: Vec<V> = c.s.iter().map(|&s| mono.eval(s)).collect();
    check(&format!("{} (Horner)", c.id), &horner, &c.points, sc * 1e2);
}

#[test]
fn evaluation_matches_bezier() {
    let r = reference::bezier();
    assert!(r.evaluate.len() >= 40);
    for c in &r.evaluate {
        by_dim!(c.nodes[0].len(), eval_case, c);
    }
}

fn hodograph_case<V: Vector>(c: &reference::Hodograph) {
    let curve = BezierCurve::new(points::<V>(&c.nodes)).unwrap();
    let sc = scale(&[&c.nodes, &c.vectors]);
    let d: Vec<V> = c.s.iter().map(|&s| curve.deriv(s, 1)).collect();
    check(&c.id, &d, &c.vectors, sc);
    let h = curve.hodograph().unwrap();
    let d2: Vec<V> = c.s.iter().map(|&s| h.eval(s)).collect();
    check(&c.id, &d2, &c.vectors, sc);
}

#[test]
fn derivatives_match_bezier() {
    let r = reference::bezier();
    for c in &r.hodograph {
        by_dim!(c.nodes[0].len(), hodograph_case, c);
    }
}

fn subdivide_case<V: Vector>(c: &reference::Subdivide) {
    let curve = BezierCurve::new(points::<V>(&c.nodes)).unwrap();
    let sc = scale(&[&c.nodes, &c.left, &c.right]);
    let (l, r) = curve.subdivide(c.t).unwrap();
    check(&c.id, l.points(), &c.left, sc);
    check(&c.id, r.points(), &c.right, sc);
}

#[test]
fn subdivision_matches_bezier() {
    let r = reference::bezier();
    for c in &r.subdivide {
        by_dim!(c.nodes[0].len(), subdivide_case, c);
    }
}

fn elevate_case<V: Vector>(c: &reference::Elevate) {
    let curve = BezierCurve::new(points::<V>(&c.nodes)).unwrap();
    let sc = scale(&[&c.nodes, &c.elevated]);
    check(&c.id, curve.elevate().unwrap().points(), &c.elevated, sc);
}

#[test]
fn elevation_matches_bezier() {
    let r = reference::bezier();
    for c in &r.elevate {
        by_dim!(c.nodes[0].len(), elevate_case, c);
    }
}

fn specialize_case<V: Vector>(c: &reference::Specialize) {
    let curve = BezierCurve::new(points::<V>(&c.nodes)).unwrap();
    let sc = scale(&[&c.nodes, &c.nodes_out]);
    let q = curve.restrict_to_unit(c.a, c.b).unwrap();
    check(&c.id, q.points(), &c.nodes_out, sc);
}

#[test]
fn restriction_matches_bezier() {
    let r = reference::bezier();
    assert!(r.generator["bezier"].is_string());
    for c in &r.specialize {
        by_dim!(c.nodes[0].len(), specialize_case, c);
    }
}
