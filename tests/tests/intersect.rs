//! Curve–curve, curve–line and self-intersections: transversal hits against
//! the PyPI package `bezier` (data: tests/data/intersection_reference.json,
//! made by tests/data/gen_intersection_reference.py) at 1e-12, tangential
//! and coincident cases made by hand, every curve type, and bad input.

use casteljau::curve::conic::circle;
use casteljau::curve::intersect::{
    ClipAction, Contact, intersect, intersect_line, intersect_recorded, self_intersections,
};
use casteljau::glam::DVec2;
use casteljau::prelude::*;
use casteljau::{
    BSplineCurve, BezierCurve, BezierSpline, Error, Interval, NurbsCurve, RationalBezierCurve,
};
use proptest::prelude::*;
use serde::Deserialize;

#[derive(Deserialize)]
struct Case {
    id: String,
    a: Vec<[f64; 2]>,
    b: Vec<[f64; 2]>,
    hits: Vec<[f64; 2]>,
    points: Vec<[f64; 2]>,
}

#[derive(Deserialize)]
struct Reference {
    cases: Vec<Case>,
}

fn curve(rows: &[[f64; 2]]) -> BezierCurve<DVec2> {
    BezierCurve::new(rows.iter().map(|r| DVec2::new(r[0], r[1])).collect()).unwrap()
}

#[test]
fn transversal_hits_agree_with_bezier_at_1e_12() {
    let data: Reference =
        serde_json::from_str(include_str!("../data/intersection_reference.json")).unwrap();
    assert!(data.cases.len() >= 70);
    let mut total = 0;
    for c in &data.cases {
        let (a, b) = (curve(&c.a), curve(&c.b));
        let x = intersect(&a, &b, 1e-13).unwrap();
        assert!(x.overlaps.is_empty(), "{}", c.id);
        assert_eq!(
            x.hits.len(),
            c.hits.len(),
            "{}: {:?} vs {:?}",
            c.id,
            x.hits,
            c.hits
        );
        let scale =
            c.a.iter()
                .chain(&c.b)
                .flatten()
                .fold(1.0f64, |m, v| m.max(v.abs()));
        for ((h, want), p) in x.hits.iter().zip(&c.hits).zip(&c.points) {
            assert!(
                (h.s - want[0]).abs() <= 1e-12,
                "{}: s {} vs {}",
                c.id,
                h.s,
                want[0]
            );
            assert!(
                (h.t - want[1]).abs() <= 1e-12,
                "{}: t {} vs {}",
                c.id,
                h.t,
                want[1]
            );
            assert!(
                (h.point - DVec2::new(p[0], p[1])).abs().max_element() <= 1e-12 * scale,
                "{}",
                c.id
            );
            assert_eq!(h.contact, Contact::Transversal, "{}", c.id);
        }
        total += x.hits.len();
    }
    assert!(total >= 150);
}

#[test]
fn tangential_contacts_are_one_hit_each() {
    // the parabola y = x² − … touching the line y = 0 at x = 1
    let p = BezierCurve::new(vec![
        DVec2::new(0.0, 1.0),
        DVec2::new(1.0, -1.0),
        DVec2::new(2.0, 1.0),
    ])
    .unwrap();
    let l = BezierCurve::new(vec![DVec2::new(-1.0, 0.0), DVec2::new(3.0, 0.0)]).unwrap();
    let x = intersect(&p, &l, 1e-12).unwrap();
    assert_eq!(x.hits.len(), 1, "{:?}", x.hits);
    let h = x.hits[0];
    assert_eq!(h.contact, Contact::Tangential);
    assert!((h.point - DVec2::new(1.0, 0.0)).length() < 1e-6);
    assert!(h.distance < 1e-12);
    // two circles touching from outside at (1, 0), and a circle touched by a line
    let c1 = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    let c2 = NurbsCurve::circle(DVec2::new(2.0, 0.0), 1.0).unwrap();
    let x = intersect(&c1, &c2, 1e-12).unwrap();
    assert_eq!(x.hits.len(), 1, "{:?}", x.hits);
    assert_eq!(x.hits[0].contact, Contact::Tangential);
    assert!((x.hits[0].point - DVec2::new(1.0, 0.0)).length() < 1e-6);
    let tangent = BezierCurve::new(vec![DVec2::new(-2.0, 1.0), DVec2::new(2.0, 1.0)]).unwrap();
    let x = intersect(&c1, &tangent, 1e-12).unwrap();
    assert_eq!(x.hits.len(), 1, "{:?}", x.hits);
    assert_eq!(x.hits[0].contact, Contact::Tangential);
    let x = intersect_line(&c1, DVec2::new(-2.0, 1.0), DVec2::new(2.0, 1.0), 1e-14).unwrap();
    assert_eq!(x.hits.len(), 1, "{:?}", x.hits);
    assert_eq!(x.hits[0].contact, Contact::Tangential);
}

#[test]
fn coincident_curves_are_overlaps_not_clouds() {
    let c = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(4.0, 0.0),
    ])
    .unwrap();
    // the same curve
    let x = intersect(&c, &c, 1e-12).unwrap();
    assert!(x.hits.is_empty(), "{:?}", x.hits);
    assert_eq!(x.overlaps.len(), 1);
    assert_eq!(x.overlaps[0].s, c.domain());
    assert_eq!(x.overlaps[0].t, (0.0, 1.0));
    // a part of it, reversed: [0.2, 0.7] of c is [0.3, 0.8] of the reversed part's domain
    let (_, tail) = c.subdivide(0.2).unwrap();
    let (mid, _) = tail.subdivide(0.7).unwrap();
    let rev = mid.reverse().with_domain(Interval::UNIT);
    let x = intersect(&c, &rev, 1e-12).unwrap();
    assert!(x.hits.is_empty(), "{:?}", x.hits);
    assert_eq!(x.overlaps.len(), 1, "{:?}", x.overlaps);
    let o = x.overlaps[0];
    assert!(
        (o.s.start() - 0.2).abs() < 1e-9 && (o.s.end() - 0.7).abs() < 1e-9,
        "{o:?}"
    );
    assert!((o.t.0 - 1.0).abs() < 1e-9 && o.t.1.abs() < 1e-9, "{o:?}");
    // a B-spline and its own Bézier pieces
    let s = BSplineCurve::clamped_uniform(
        vec![
            DVec2::ZERO,
            DVec2::new(1.0, 2.0),
            DVec2::new(3.0, 2.0),
            DVec2::new(4.0, 0.0),
            DVec2::new(5.0, 1.0),
        ],
        3,
    )
    .unwrap();
    let pieces = s.to_bezier_spline().unwrap();
    let x = intersect(&s, &pieces, 1e-12).unwrap();
    assert!(x.hits.is_empty(), "{:?}", x.hits);
    assert_eq!(x.overlaps.len(), 2);
    // a line segment on a line
    let seg = BezierCurve::new(vec![DVec2::new(1.0, 1.0), DVec2::new(3.0, 3.0)]).unwrap();
    let x = intersect_line(&seg, DVec2::ZERO, DVec2::ONE, 1e-14).unwrap();
    assert!(x.hits.is_empty());
    assert_eq!(x.overlaps.len(), 1);
    assert_eq!(x.overlaps[0].t, (1.0, 3.0));
}

/// The crossings of polylines within 1e-5 of two curves (segments whose
/// directions make a sine of at most `parallel` are skipped).
fn polyline_crossings(
    a: &dyn Curve<Point = DVec2>,
    b: &dyn Curve<Point = DVec2>,
    parallel: f64,
) -> usize {
    let (pa, pb) = (a.flatten(1e-5).unwrap(), b.flatten(1e-5).unwrap());
    let mut crossings = 0;
    for u in pa.windows(2) {
        for v in pb.windows(2) {
            let (d1, d2) = (u[1] - u[0], v[1] - v[0]);
            let den = d1.perp_dot(d2);
            if den.abs() > parallel * d1.length() * d2.length() && den != 0.0 {
                let r = v[0] - u[0];
                let (s, t) = (r.perp_dot(d2) / den, r.perp_dot(d1) / den);
                if (0.0..1.0).contains(&s) && (0.0..1.0).contains(&t) {
                    crossings += 1;
                }
            }
        }
    }
    crossings
}

#[test]
fn every_curve_type_intersects_every_other() {
    let bez = BezierCurve::new(vec![
        DVec2::new(-1.0, -2.0),
        DVec2::new(0.0, 5.0),
        DVec2::new(1.0, -2.0),
    ])
    .unwrap();
    let bsp = BSplineCurve::clamped_uniform(
        vec![
            DVec2::new(-2.0, 0.3),
            DVec2::new(-1.0, 0.2),
            DVec2::new(0.0, 0.4),
            DVec2::new(1.0, 0.2),
            DVec2::new(2.0, 0.3),
        ],
        3,
    )
    .unwrap();
    let rat = RationalBezierCurve::new(
        vec![
            DVec2::new(-2.0, 1.0),
            DVec2::new(0.0, 0.5),
            DVec2::new(2.0, -1.0),
        ],
        vec![1.0, 3.0, 1.0],
    )
    .unwrap();
    let nurbs = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    let spline = BezierSpline::from_joined_points(
        &[
            DVec2::new(-2.0, -1.0),
            DVec2::new(0.0, 0.1),
            DVec2::new(2.0, 1.0),
        ],
        1,
        &[0.0, 1.0, 2.0],
    )
    .unwrap();
    let arcs = circle(DVec2::new(0.0, 0.2), 0.9, 3).unwrap();
    let all: Vec<&dyn Curve<Point = DVec2>> = vec![&bez, &bsp, &rat, &nurbs, &spline, &arcs];
    for (i, a) in all.iter().enumerate() {
        for (j, b) in all.iter().enumerate() {
            if i == j {
                continue;
            }
            let x = intersect(*a, *b, 1e-12).unwrap();
            assert!(!x.hits.is_empty(), "{i} × {j}");
            // the same hits both ways round, with s and t exchanged
            let y = intersect(*b, *a, 1e-12).unwrap();
            assert_eq!(
                x.hits.len(),
                y.hits.len(),
                "{i} × {j}: {:?} vs {:?}",
                x.hits,
                y.hits
            );
            for h in &x.hits {
                assert!(
                    (a.eval(h.s) - b.eval(h.t)).length() < 1e-12,
                    "{i} × {j}: {h:?}"
                );
                assert!(
                    y.hits
                        .iter()
                        .any(|g| (g.s - h.t).abs() < 1e-9 && (g.t - h.s).abs() < 1e-9)
                );
            }
            // every crossing of fine polylines is a hit
            assert_eq!(polyline_crossings(*a, *b, 0.0), x.hits.len(), "{i} × {j}");
        }
    }
}

#[test]
fn self_intersections_of_loops_and_figures_of_eight() {
    // no loop
    let c = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(4.0, 0.0),
    ])
    .unwrap();
    assert!(self_intersections(&c, 1e-12).unwrap().hits.is_empty());
    // a closed curve is not a hit at its closing point
    let circle = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    assert!(self_intersections(&circle, 1e-12).unwrap().hits.is_empty());
    // a figure of eight: a closed B-spline crossing itself once at the origin
    let eight = BSplineCurve::clamped_uniform(
        vec![
            DVec2::ZERO,
            DVec2::new(1.0, 1.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(1.0, -1.0),
            DVec2::ZERO,
            DVec2::new(-1.0, 1.0),
            DVec2::new(-2.0, 0.0),
            DVec2::new(-1.0, -1.0),
            DVec2::ZERO,
        ],
        2,
    )
    .unwrap();
    let x = self_intersections(&eight, 1e-12).unwrap();
    assert_eq!(x.hits.len(), 1, "{:?}", x.hits);
    assert!(x.hits[0].point.length() < 1e-12);
    // a cubic loop, checked by a fine polyline
    let l = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(3.0, 2.0),
        DVec2::new(-1.0, 2.0),
        DVec2::new(2.0, 0.0),
    ])
    .unwrap();
    let x = self_intersections(&l, 1e-12).unwrap();
    assert_eq!(x.hits.len(), 1);
    let h = x.hits[0];
    assert!((l.eval(h.s) - l.eval(h.t)).length() < 1e-12);
    assert_eq!(h.contact, Contact::Transversal);
}

#[test]
fn the_clipping_record_shows_each_step() {
    let a = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(2.0, 0.0),
    ])
    .unwrap();
    // inside the control box of the parabola (its apex is at y = 1), above the curve
    let b = BezierCurve::new(vec![DVec2::new(0.0, 1.5), DVec2::new(2.0, 1.5)]).unwrap();
    let (x, steps) = intersect_recorded(&a, &b, 1e-12).unwrap();
    assert!(x.hits.is_empty());
    assert!(!steps.is_empty());
    assert!(steps.iter().any(|s| s.action == ClipAction::Eliminated));
    for s in &steps {
        assert!((s.fat_line.normal.length() - 1.0).abs() < 1e-15);
        assert!(s.fat_line.dmin <= 0.0 && s.fat_line.dmax >= 0.0);
        if let ClipAction::Clipped(x0, x1) = s.action {
            assert!((0.0..=1.0).contains(&x0) && x0 <= x1 && x1 <= 1.0);
        }
    }
}

#[test]
fn bad_accuracies_and_lines_are_refused() {
    let a = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(2.0, 0.0),
    ])
    .unwrap();
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            intersect(&a, &a, tol),
            Err(Error::InvalidTolerance { .. })
        ));
        assert!(matches!(
            self_intersections(&a, tol),
            Err(Error::InvalidTolerance { .. })
        ));
        assert!(matches!(
            intersect_line(&a, DVec2::ZERO, DVec2::X, tol),
            Err(Error::InvalidTolerance { .. })
        ));
    }
    assert!(matches!(
        intersect_line(&a, DVec2::ONE, DVec2::ONE, 1e-12),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        intersect_line(&a, DVec2::NAN, DVec2::ONE, 1e-12),
        Err(Error::NonFinite { .. })
    ));
    // tiny accuracies are floored at the rounding, not refused
    let b = BezierCurve::new(vec![DVec2::new(0.0, 0.5), DVec2::new(2.0, 0.5)]).unwrap();
    assert_eq!(intersect(&a, &b, 5e-324).unwrap().hits.len(), 2);
}

#[test]
fn degenerate_curves_terminate_with_defined_answers() {
    // a curve that is a single point, on and off the other curve
    let a = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(2.0, 0.0),
    ])
    .unwrap();
    let on = BezierCurve::new(vec![DVec2::new(1.0, 1.0); 3]).unwrap();
    let x = intersect(&a, &on, 1e-12).unwrap();
    assert_eq!(x.hits.len(), 1, "{:?}", x);
    assert!((x.hits[0].point - DVec2::new(1.0, 1.0)).length() < 1e-12);
    let off = BezierCurve::new(vec![DVec2::new(1.0, 1.5); 2]).unwrap();
    assert!(intersect(&a, &off, 1e-12).unwrap().hits.is_empty());
    // a cusp touching another curve at the cusp
    let cusp = BezierCurve::new(vec![
        DVec2::new(-1.0, 1.0),
        DVec2::new(1.0, -1.0),
        DVec2::new(-1.0, -1.0),
        DVec2::new(1.0, 1.0),
    ])
    .unwrap();
    let line = BezierCurve::new(vec![DVec2::new(-1.0, -1.0), DVec2::new(1.0, 1.0)]).unwrap();
    let x = intersect(&cusp, &line, 1e-12).unwrap();
    for h in &x.hits {
        assert!((cusp.eval(h.s) - line.eval(h.t)).length() < 1e-9);
    }
    assert!(!x.hits.is_empty() || !x.overlaps.is_empty());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn random_cubics_meet_where_their_polylines_cross(
        pa in prop::collection::vec((-5.0..5.0f64, -5.0..5.0f64), 4),
        pb in prop::collection::vec((-5.0..5.0f64, -5.0..5.0f64), 4),
    ) {
        let a = BezierCurve::new(pa.iter().map(|p| DVec2::new(p.0, p.1)).collect()).unwrap();
        let b = BezierCurve::new(pb.iter().map(|p| DVec2::new(p.0, p.1)).collect()).unwrap();
        let x = intersect(&a, &b, 1e-12).unwrap();
        for h in &x.hits {
            prop_assert!((a.eval(h.s) - b.eval(h.t)).length() < 1e-9);
            prop_assert!((0.0..=1.0).contains(&h.s) && (0.0..=1.0).contains(&h.t));
        }
        // as many hits as transversal crossings of fine polylines
        let crossings = polyline_crossings(&a, &b, 1e-6);
        // near-tangent or very close hits are where polylines may disagree
        let steep = x.hits.iter().all(|h| {
            let (da, db) = (a.deriv(h.s, 1), b.deriv(h.t, 1));
            da.perp_dot(db).abs() > 1e-2 * da.length() * db.length()
        });
        let apart = x.hits.windows(2).all(|w| (w[1].point - w[0].point).length() > 1e-3);
        let ends_clear = x.hits.iter().all(|h| h.s.min(1.0 - h.s) > 1e-4 && h.t.min(1.0 - h.t) > 1e-4);
        prop_assume!(steep && apart && ends_clear);
        prop_assert_eq!(x.hits.len(), crossings);
    }
}
