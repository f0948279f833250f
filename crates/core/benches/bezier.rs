//! Criterion benchmarks of Bézier evaluation and flattening.

use std::hint::black_box;

use casteljau::BezierCurve;
use casteljau::glam::{DVec2, DVec3};
use casteljau::prelude::*;
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

fn params(n: usize) -> Vec<f64> {
    // A fixed low-discrepancy sequence in [0, 1).
    (0..n)
        .map(|i| (i as f64 * 0.618_033_988_749_895).fract())
        .collect()
}

fn curves() -> (BezierCurve<DVec2>, BezierCurve<DVec3>, BezierCurve<DVec3>) {
    let c2 = BezierCurve::new(vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(0.7, 1.0),
        DVec2::new(0.3, 1.0),
        DVec2::new(1.0, 0.0),
    ])
    .unwrap();
    let c3 = BezierCurve::new(vec![
        DVec3::new(0.0, 1.0, 1.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(4.0, 2.0, 0.0),
        DVec3::new(6.0, 1.0, 1.0),
    ])
    .unwrap();
    let d7 = BezierCurve::new(
        (0..8)
            .map(|i| {
                let t = i as f64;
                DVec3::new(t, (t * 1.3).sin(), (t * 0.7).cos())
            })
            .collect(),
    )
    .unwrap();
    (c2, c3, d7)
}

fn single(c: &mut Criterion) {
    let (c2, c3, d7) = curves();
    let ts = params(1024);
    let mut g = c.benchmark_group("bezier_eval_single");
    g.throughput(Throughput::Elements(ts.len() as u64));
    g.bench_function("cubic_2d", |b| {
        b.iter(|| {
            ts.iter()
                .map(|&t| c2.eval(black_box(t)))
                .fold(DVec2::ZERO, |a, p| a + p)
        })
    });
    g.bench_function("cubic_3d", |b| {
        b.iter(|| {
            ts.iter()
                .map(|&t| c3.eval(black_box(t)))
                .fold(DVec3::ZERO, |a, p| a + p)
        })
    });
    g.bench_function("degree7_3d", |b| {
        b.iter(|| {
            ts.iter()
                .map(|&t| d7.eval(black_box(t)))
                .fold(DVec3::ZERO, |a, p| a + p)
        })
    });
    g.finish();
}

fn batch(c: &mut Criterion) {
    let (c2, c3, d7) = curves();
    let mut g = c.benchmark_group("bezier_eval_many");
    for n in [1_000usize, 100_000] {
        let ts = params(n);
        g.throughput(Throughput::Elements(n as u64));
        let mut o2 = vec![DVec2::ZERO; n];
        let mut o3 = vec![DVec3::ZERO; n];
        g.bench_with_input(BenchmarkId::new("cubic_2d", n), &ts, |b, ts| {
            b.iter(|| c2.eval_many(black_box(ts), &mut o2).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("cubic_3d", n), &ts, |b, ts| {
            b.iter(|| c3.eval_many(black_box(ts), &mut o3).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("degree7_3d", n), &ts, |b, ts| {
            b.iter(|| d7.eval_many(black_box(ts), &mut o3).unwrap())
        });
    }
    g.finish();
}

fn flatten(c: &mut Criterion) {
    let (c2, _, d7) = curves();
    let mut g = c.benchmark_group("bezier_flatten");
    for tol in [1e-2, 1e-4, 1e-6] {
        g.bench_with_input(BenchmarkId::new("cubic_2d", tol), &tol, |b, &tol| {
            b.iter(|| c2.flatten(black_box(tol)).unwrap().len())
        });
        g.bench_with_input(BenchmarkId::new("degree7_3d", tol), &tol, |b, &tol| {
            b.iter(|| d7.flatten(black_box(tol)).unwrap().len())
        });
    }
    g.bench_function("forward_differences_cubic_2d_1000", |b| {
        b.iter(|| {
            c2.forward_differences(black_box(1000))
                .unwrap()
                .fold(DVec2::ZERO, |a, p| a + p)
        })
    });
    g.finish();
}

criterion_group!(benches, single, batch, flatten);
criterion_main!(benches);
