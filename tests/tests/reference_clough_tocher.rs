//! casteljau's Clough–Tocher interpolant against scipy's
//! `CloughTocher2DInterpolator` and `Delaunay` (data:
//! tests/data/clough_tocher_reference.json, made by
//! tests/data/gen_clough_tocher_reference.py). With the same (exact)
//! gradients and the cross-boundary direction scipy takes (between the two
//! triangles' centroids), the values agree to 1e-12 relative; so do
//! scipy's own gradients (its global estimate) and ours; the
//! triangulations are the same triangles (random points: no cocircular
//! ties).

use casteljau::glam::DVec2;
use casteljau::triangle::scattered::{CloughTocher, CrossDirection, Gradients};
use serde::Deserialize;

/// How far our global gradient estimate may be from scipy's: both stop
/// when a sweep changes no gradient by more than 1e-6 (relative where it
/// exceeds 1); the sweeps are the same, in the same order from the same
/// start, so they agree to rounding (9e-16 measured on the 24-point case).
const GRADIENT_TOL: f64 = 1e-12;

#[derive(Deserialize)]
struct Case {
    id: String,
    points: Vec<[f64; 2]>,
    values: Vec<f64>,
    gradients: Vec<[f64; 2]>,
    triangles: Vec<[usize; 3]>,
    queries: Vec<[f64; 2]>,
    results: Vec<f64>,
    own_gradients: Vec<[f64; 2]>,
    own_results: Vec<f64>,
}

#[derive(Deserialize)]
struct File {
    cases: Vec<Case>,
}

#[test]
fn clough_tocher_agrees_with_scipy() {
    let file: File =
        serde_json::from_str(include_str!("../data/clough_tocher_reference.json")).unwrap();
    assert_eq!(file.cases.len(), 2);
    for c in &file.cases {
        let pts: Vec<DVec2> = c.points.iter().map(|p| DVec2::from(*p)).collect();
        let grads: Vec<DVec2> = c.gradients.iter().map(|g| DVec2::from(*g)).collect();
        let ct = CloughTocher::new(
            &pts,
            &c.values,
            Gradients::Exact(grads),
            CrossDirection::Centroids,
        )
        .unwrap();
        let mut ours: Vec<[usize; 3]> = ct
            .mesh()
            .triangles()
            .iter()
            .map(|t| {
                let mut t = *t;
                t.sort_unstable();
                t
            })
            .collect();
        ours.sort_unstable();
        assert_eq!(ours, c.triangles, "{}: the triangulation", c.id);
        let scale = c.values.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        // scipy's own gradients: the global estimate, swept in the same
        // order from the same start to the same tolerance
        let global = CloughTocher::new(
            &pts,
            &c.values,
            Gradients::Global {
                tol: 1e-6,
                max_sweeps: 400,
            },
            CrossDirection::Centroids,
        )
        .unwrap();
        let worst = global
            .gradients()
            .iter()
            .zip(&c.own_gradients)
            .map(|(g, w)| (*g - DVec2::from(*w)).abs().max_element())
            .fold(0.0, f64::max);
        assert!(
            worst <= GRADIENT_TOL,
            "{}: gradients differ by {worst:e}",
            c.id
        );
        for (q, want) in c.queries.iter().zip(&c.own_results) {
            let got = global.eval(DVec2::from(*q)).unwrap();
            assert!(
                (got - want).abs() <= GRADIENT_TOL * scale,
                "{}: {got} vs {want}",
                c.id
            );
        }
        for (q, want) in c.queries.iter().zip(&c.results) {
            let got = ct.eval(DVec2::from(*q)).unwrap();
            assert!(
                (got - want).abs() <= 1e-12 * scale,
                "{}: at {q:?} {got} vs {want}",
                c.id
            );
        }
    }
}
