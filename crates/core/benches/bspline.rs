//! Criterion benchmarks of B-spline evaluation, knot insertion and interpolation.

use std::hint::black_box;

use casteljau::curve::bspline::{CubicEnds, interpolate_cubic};
use casteljau::glam::DVec3;
use casteljau::{BSplineCurve, KnotVector};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};

fn spline(m: usize) -> BSplineCurve<DVec3> {
    let pts = (0..m)
        .map(|i| {
            let t = i as f64;
            DVec3::new(t, (t * 0.7).sin(), (t * 0.3).cos())
        })
        .collect();
    BSplineCurve::new(KnotVector::clamped(m, 3, 0.0, 1.0).unwrap(), pts).unwrap()
}

fn params(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (i as f64 * 0.618_033_988_749_895).fract())
        .collect()
}

fn eval(c: &mut Criterion) {
    let s = spline(60);
    let random = params(1024);
    let mut g = c.benchmark_group("bspline_eval");
    g.throughput(Throughput::Elements(random.len() as u64));
    g.bench_function("single_random_cubic_3d_60", |b| {
        b.iter(|| {
            random
                .iter()
                .fold(DVec3::ZERO, |a, &u| a + s.eval(black_box(u)))
        })
    });
    g.bench_function("de_boor_scheme_cubic_3d_60", |b| {
        b.iter(|| {
            random.iter().fold(DVec3::ZERO, |a, &u| {
                a + s.de_boor(black_box(u)).unwrap().point()
            })
        })
    });
    for n in [10_000usize, 1_000_000] {
        let mut sorted = params(n);
        sorted.sort_by(f64::total_cmp);
        let mut out = vec![DVec3::ZERO; n];
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(
            BenchmarkId::new("many_sorted_cubic_3d_60", n),
            &sorted,
            |b, u| b.iter(|| s.eval_many(black_box(u), &mut out).unwrap()),
        );
    }
    g.finish();
}

fn refine(c: &mut Criterion) {
    let s = spline(60);
    let mut g = c.benchmark_group("bspline_refine");
    g.bench_function("insert_knot_cubic_60", |b| {
        b.iter(|| s.insert_knot(black_box(0.4321)).unwrap())
    });
    g.bench_function("subdivide_uniform_cubic_60", |b| {
        b.iter(|| s.subdivide_uniform().unwrap())
    });
    g.bench_function("to_bezier_cubic_60", |b| {
        b.iter(|| s.to_bezier_spline().unwrap())
    });
    g.finish();
}

fn interpolation(c: &mut Criterion) {
    let mut g = c.benchmark_group("bspline_interpolate_cubic");
    g.sample_size(10);
    for n in [10_000usize, 100_000] {
        let x: Vec<f64> = (0..n)
            .map(|i| i as f64 + 0.25 * ((i * 7 % 5) as f64))
            .collect();
        let y: Vec<DVec3> = (0..n)
            .map(|i| DVec3::new(i as f64, ((i * 7) % 11) as f64, ((i * 3) % 5) as f64))
            .collect();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::new("not_a_knot", n), &n, |b, _| {
            b.iter(|| interpolate_cubic(black_box(&y), &x, CubicEnds::NotAKnot).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("natural", n), &n, |b, _| {
            b.iter(|| interpolate_cubic(black_box(&y), &x, CubicEnds::Natural).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, eval, refine, interpolation);
criterion_main!(benches);
