//! casteljau's triangular patches against the PyPI package `bezier`'s
//! `Triangle` (data: tests/data/triangle_reference.json, made by
//! tests/data/gen_triangle_reference.py): points at barycentric and
//! Cartesian parameters (some outside the triangle), the 1-to-4 split and
//! degree elevation, for degrees 1 to 7 in 1, 2 and 3 dimensions. Values
//! agree to 1e-12 relative to the size of each case's data.

use casteljau::Vector;
use casteljau::glam::{DVec2, DVec3};
use casteljau::triangle::TriangularPatch;
use casteljau::triangle::index::{Order, reorder};
use serde::Deserialize;

const REL: f64 = 1e-12;

type Rows = Vec<Vec<f64>>;

#[derive(Deserialize)]
struct Case {
    id: String,
    degree: usize,
    nodes: Rows,
    barycentric: Vec<[f64; 3]>,
    points: Rows,
    cartesian: Vec<[f64; 2]>,
    cartesian_points: Rows,
    subdivide: Vec<Rows>,
    elevated: Rows,
}

#[derive(Deserialize)]
struct File {
    cases: Vec<Case>,
}

fn vectors<V: Vector>(rows: &Rows) -> Vec<V> {
    rows.iter()
        .map(|r| {
            assert_eq!(r.len(), V::DIM);
            V::from_coords(r)
        })
        .collect()
}

/// A net in `bezier`'s node order as a patch.
fn patch<V: Vector>(degree: usize, rows: &Rows) -> TriangularPatch<V> {
    let net = reorder(degree, &vectors::<V>(rows), Order::EdgeRowsFirst).unwrap();
    TriangularPatch::new(degree, net).unwrap()
}

#[track_caller]
fn check<V: Vector>(id: &str, got: &[V], want: &[V], scale: f64) {
    assert_eq!(got.len(), want.len(), "{id}: length");
    for (g, w) in got.iter().zip(want) {
        for i in 0..V::DIM {
            let err = (g.coord(i) - w.coord(i)).abs();
            assert!(err <= REL * scale, "{id}: {g:?} vs {w:?}, error {err:e}");
        }
    }
}

fn run<V: Vector>(c: &Case) {
    let scale = c
        .nodes
        .iter()
        .chain(&c.points)
        .flatten()
        .fold(1.0f64, |m, v| m.max(v.abs()));
    let p = patch::<V>(c.degree, &c.nodes);
    let got: Vec<V> = c.barycentric.iter().map(|b| p.eval(*b).unwrap()).collect();
    check(&c.id, &got, &vectors::<V>(&c.points), scale);
    // evaluate_cartesian(s, t) is the point (1 − s − t, s, t)
    let got: Vec<V> = c
        .cartesian
        .iter()
        .map(|[s, t]| p.eval([1.0 - s - t, *s, *t]).unwrap())
        .collect();
    check(&c.id, &got, &vectors::<V>(&c.cartesian_points), scale);
    // `bezier` lists the 1-to-4 pieces as corner l1, middle, corner l2,
    // corner l3; ours are the three corners, then the middle, each with
    // the same corners in the same order
    let four = p.split4();
    for (ours, theirs) in [0, 3, 1, 2].into_iter().zip(&c.subdivide) {
        let want = patch::<V>(c.degree, theirs);
        check(&c.id, four.patches[ours].net(), want.net(), scale);
    }
    let e = p.elevate();
    check(
        &c.id,
        e.net(),
        patch::<V>(c.degree + 1, &c.elevated).net(),
        scale,
    );
}

#[test]
fn triangles_agree_with_bezier() {
    let text = include_str!("../data/triangle_reference.json");
    let file: File = serde_json::from_str(text).unwrap();
    assert_eq!(file.cases.len(), 21);
    for c in &file.cases {
        match c.nodes[0].len() {
            1 => run::<f64>(c),
            2 => run::<DVec2>(c),
            3 => run::<DVec3>(c),
            d => panic!("dimension {d}"),
        }
    }
}
