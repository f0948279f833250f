//! Tests of trimming: the parity test at vertices, along edges and at
//! tangents, spline contours, orientation, and every refusal.

use super::*;
use crate::surface::BezierPatch;

fn patch() -> BezierPatch<f64> {
    BezierPatch::new(vec![vec![0.0, 1.0], vec![2.0, 3.0]]).unwrap()
}

fn poly(pts: &[(f64, f64)]) -> Contour {
    Contour::Polyline(pts.iter().map(|&(x, y)| DVec2::new(x, y)).collect())
}

fn square(a: f64, b: f64) -> Contour {
    poly(&[(a, a), (b, a), (b, b), (a, b), (a, a)])
}

fn circle(cx: f64, cy: f64, r: f64) -> Contour {
    Contour::Nurbs(NurbsCurve::circle(DVec2::new(cx, cy), r).unwrap())
}

fn at(t: &TrimmedSurface<BezierPatch<f64>>, x: f64, y: f64) -> bool {
    t.contains(DVec2::new(x, y)).unwrap()
}

#[test]
fn rays_through_vertices_and_along_edges_count_right() {
    let diamond = poly(&[(0.5, 0.1), (0.9, 0.5), (0.5, 0.9), (0.1, 0.5), (0.5, 0.1)]);
    let t = TrimmedSurface::new(patch(), diamond, vec![]).unwrap();
    assert!(at(&t, 0.3, 0.5)); // the ray meets the vertex (0.9, 0.5)
    assert!(!at(&t, 0.05, 0.5)); // through two vertices: outside
    assert!(!at(&t, 0.2, 0.9)); // the ray touches the top vertex only
    assert!(at(&t, 0.5, 0.85) && !at(&t, 0.8, 0.8));
    let s = TrimmedSurface::new(patch(), square(0.1, 0.9), vec![]).unwrap();
    assert!(!at(&s, 0.05, 0.1)); // the ray runs along the bottom edge
    assert!(at(&s, 0.5, 0.1)); // a point on the contour belongs to it
    assert!(at(&s, 0.3, 0.3) && !at(&s, 0.95, 0.3));
}

#[test]
fn a_circular_hole_with_a_ray_tangent_to_it_and_one_through_its_seam() {
    let t = TrimmedSurface::new(patch(), square(0.05, 0.95), vec![circle(0.5, 0.5, 0.2)]).unwrap();
    assert!(!at(&t, 0.5, 0.5)); // in the hole: the ray leaves through the circle's seam at (0.7, 0.5)
    assert!(!at(&t, 0.45, 0.55));
    assert!(at(&t, 0.5, 0.75)); // above the hole
    assert!(at(&t, 0.2, 0.7)); // the ray touches the top of the circle
    assert!(at(&t, 0.2, 0.5)); // the ray crosses the circle twice
    assert!(at(&t, 0.5, 0.3)); // on the circle's bottom
    assert!(!at(&t, 0.97, 0.5) && !at(&t, 0.5, 0.01));
}

#[test]
fn spline_outer_contours_and_normalized_orientation() {
    // a closed cubic B-spline contour (first and last points equal), clockwise
    let pts: Vec<DVec2> = [
        (0.5, 0.1),
        (0.1, 0.1),
        (0.1, 0.9),
        (0.9, 0.9),
        (0.9, 0.1),
        (0.5, 0.1),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    let outer = Contour::BSpline(BSplineCurve::clamped_uniform(pts, 3).unwrap());
    assert!(outer.signed_area2().unwrap() < 0.0);
    let hole = poly(&[(0.4, 0.4), (0.6, 0.4), (0.6, 0.6), (0.4, 0.6), (0.4, 0.4)]); // counter-clockwise
    let t = TrimmedSurface::new(patch(), outer, vec![hole]).unwrap();
    assert!(t.outer().signed_area2().unwrap() > 0.0);
    assert!(t.inner()[0].signed_area2().unwrap() < 0.0);
    assert!(at(&t, 0.3, 0.5) && !at(&t, 0.5, 0.5) && !at(&t, 0.02, 0.5));
    assert_eq!(t.surface().degree(), (1, 1));
    // it evaluates as its surface
    use crate::surface::ParamSurface;
    assert_eq!(ParamSurface::eval(&t, 0.3, 0.5), t.surface().eval(0.3, 0.5));
}

#[test]
fn bad_contours_are_refused() {
    let err = |outer: Contour, inner: Vec<Contour>| {
        TrimmedSurface::new(patch(), outer, inner).unwrap_err()
    };
    // open, too short, not finite, crossing itself
    assert!(matches!(
        err(
            poly(&[(0.1, 0.1), (0.9, 0.1), (0.9, 0.9), (0.1, 0.9)]),
            vec![]
        ),
        Error::Degenerate { .. }
    ));
    assert!(matches!(
        err(poly(&[(0.1, 0.1), (0.9, 0.1), (0.1, 0.1)]), vec![]),
        Error::TooShort { .. }
    ));
    assert!(matches!(
        err(
            poly(&[(0.1, 0.1), (f64::NAN, 0.1), (0.9, 0.9), (0.1, 0.1)]),
            vec![]
        ),
        Error::NonFinite { .. }
    ));
    let backtrack = poly(&[(0.1, 0.1), (0.9, 0.1), (0.5, 0.1), (0.5, 0.9), (0.1, 0.1)]);
    assert!(
        matches!(err(backtrack, vec![]), Error::Degenerate { what } if what.contains("crosses itself"))
    );
    let bowtie = poly(&[(0.1, 0.1), (0.9, 0.9), (0.9, 0.1), (0.1, 0.9), (0.1, 0.1)]);
    assert!(
        matches!(err(bowtie, vec![]), Error::Degenerate { what } if what.contains("crosses itself"))
    );
    // outside the domain
    assert!(matches!(
        err(square(-0.1, 0.5), vec![]),
        Error::ParameterOutOfRange { .. }
    ));
    // an inner contour crossing the outer one, outside it, nested in another
    assert!(
        matches!(err(square(0.1, 0.6), vec![square(0.5, 0.9)]), Error::Degenerate { what } if what.contains("meets"))
    );
    let outside = poly(&[(0.7, 0.7), (0.8, 0.7), (0.8, 0.8), (0.7, 0.8), (0.7, 0.7)]);
    assert!(
        matches!(err(square(0.1, 0.6), vec![outside]), Error::Degenerate { what } if what.contains("outside"))
    );
    assert!(matches!(
        err(square(0.05, 0.95), vec![square(0.2, 0.8), square(0.4, 0.6)]),
        Error::Degenerate { what } if what.contains("inside another")
    ));
    assert!(matches!(
        err(square(0.05, 0.95), vec![square(0.2, 0.5), square(0.4, 0.7)]),
        Error::Degenerate { what } if what.contains("meet")
    ));
    let t = TrimmedSurface::new(patch(), square(0.1, 0.9), vec![]).unwrap();
    assert!(t.contains(DVec2::new(f64::NAN, 0.5)).is_err());
    // a spline contour that is not closed
    let open = Contour::BSpline(
        BSplineCurve::clamped_uniform(
            vec![
                DVec2::new(0.1, 0.1),
                DVec2::new(0.9, 0.1),
                DVec2::new(0.9, 0.9),
                DVec2::new(0.2, 0.9),
            ],
            3,
        )
        .unwrap(),
    );
    assert!(matches!(err(open, vec![]), Error::Degenerate { what } if what.contains("not closed")));
}
