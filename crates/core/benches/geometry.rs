//! Criterion benchmarks of NURBS evaluation (against the non-rational path),
//! derivatives, Frenet frames, arc length, nearest points, flattening and
//! tight boxes through the capability traits.

use std::hint::black_box;

use casteljau::curve::arclen::arc_length;
use casteljau::curve::frame::{planar_frame, space_frame};
use casteljau::curve::nurbs::NurbsCurve;
use casteljau::glam::{DVec2, DVec3};
use casteljau::prelude::*;
use casteljau::{BSplineCurve, BezierCurve, KnotVector};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn curves() -> (BSplineCurve<DVec3>, NurbsCurve<DVec3>) {
    let knots = KnotVector::clamped(60, 3, 0.0, 1.0).unwrap();
    let pts: Vec<DVec3> = (0..60)
        .map(|i| DVec3::new(i as f64, (i as f64 * 0.7).sin(), (i as f64 * 0.3).cos()))
        .collect();
    let w: Vec<f64> = (0..60)
        .map(|i| 1.0 + 0.5 * (i as f64 * 0.9).sin().abs())
        .collect();
    (
        BSplineCurve::new(knots.clone(), pts.clone()).unwrap(),
        NurbsCurve::new(knots, pts, w).unwrap(),
    )
}

fn nurbs(c: &mut Criterion) {
    let (b, n) = curves();
    let mut u: Vec<f64> = (0..100_000)
        .map(|i| (i as f64 * 0.618_033_988_749_895).fract())
        .collect();
    u.sort_by(f64::total_cmp);
    let mut out = vec![DVec3::ZERO; u.len()];
    let mut g = c.benchmark_group("nurbs_vs_bspline_eval_many_cubic_3d_60");
    g.throughput(Throughput::Elements(u.len() as u64));
    g.bench_function("bspline", |bch| {
        bch.iter(|| b.eval_many(black_box(&u), &mut out).unwrap())
    });
    g.bench_function("nurbs", |bch| {
        bch.iter(|| n.eval_many(black_box(&u), &mut out).unwrap())
    });
    g.finish();
}

fn geometry(c: &mut Criterion) {
    let cubic = BezierCurve::new(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(4.0, 0.0),
    ])
    .unwrap();
    let circle = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    let mut g = c.benchmark_group("curve_geometry");
    for tol in [1e-6, 1e-12] {
        g.bench_function(format!("arc_length_cubic_{tol:e}"), |b| {
            b.iter(|| arc_length(&cubic, 0.0, 1.0, black_box(tol)).unwrap())
        });
        g.bench_function(format!("arc_length_nurbs_circle_{tol:e}"), |b| {
            b.iter(|| arc_length(&circle, 0.0, 1.0, black_box(tol)).unwrap())
        });
    }
    g.bench_function("nearest_point_cubic", |b| {
        b.iter(|| {
            cubic
                .nearest(black_box(DVec2::new(1.7, 2.5)), 1e-12)
                .unwrap()
        })
    });
    let spline = BSplineCurve::clamped_uniform(
        (0..30)
            .map(|i| DVec2::new(i as f64, (i as f64 * 0.8).sin()))
            .collect(),
        3,
    )
    .unwrap();
    g.bench_function("nearest_point_bspline_30", |b| {
        b.iter(|| {
            spline
                .nearest(black_box(DVec2::new(13.3, 2.0)), 1e-12)
                .unwrap()
        })
    });
    g.bench_function("arclen_trait_bspline_30_1e-10", |b| {
        b.iter(|| spline.arclen(black_box(1e-10)).unwrap())
    });
    g.bench_function("flatten_nurbs_circle_1e-4", |b| {
        b.iter(|| circle.flatten(black_box(1e-4)).unwrap().len())
    });
    g.bench_function("flatten_bspline_30_1e-4", |b| {
        b.iter(|| spline.flatten(black_box(1e-4)).unwrap().len())
    });
    g.bench_function("bounding_box_nurbs_circle", |b| {
        b.iter(|| black_box(&circle).bounding_box().unwrap())
    });
    g.bench_function("nearest_point_nurbs_circle", |b| {
        b.iter(|| {
            circle
                .nearest(black_box(DVec2::new(3.0, 4.0)), 1e-12)
                .unwrap()
        })
    });
    g.finish();
}

/// Derivatives and frames: the allocation-free `derivs` paths.
fn derivatives(c: &mut Criterion) {
    let (b, n) = curves();
    let mut g = c.benchmark_group("derivatives_cubic_3d_60");
    let mut d = [DVec3::ZERO; 4];
    g.bench_function("bspline_derivs_0_to_3", |bch| {
        bch.iter(|| b.derivs(black_box(0.4321), &mut d))
    });
    g.bench_function("bspline_deriv_2", |bch| {
        bch.iter(|| b.deriv(black_box(0.4321), 2))
    });
    g.bench_function("nurbs_derivs_0_to_3", |bch| {
        bch.iter(|| n.derivs(black_box(0.4321), &mut d))
    });
    g.bench_function("nurbs_deriv_2", |bch| {
        bch.iter(|| n.deriv(black_box(0.4321), 2))
    });
    g.bench_function("bspline_space_frame", |bch| {
        bch.iter(|| space_frame(&b, black_box(0.4321)).unwrap())
    });
    g.bench_function("nurbs_space_frame", |bch| {
        bch.iter(|| space_frame(&n, black_box(0.4321)).unwrap())
    });
    let circle = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    g.bench_function("nurbs_circle_planar_frame", |bch| {
        bch.iter(|| planar_frame(&circle, black_box(0.4321)).unwrap())
    });
    g.finish();
}

criterion_group!(benches, nurbs, geometry, derivatives);
criterion_main!(benches);
