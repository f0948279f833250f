//! scratch
use casteljau::glam::DVec3;
use casteljau::{BSplineCurve, KnotVector};
use std::hint::black_box;
use std::time::Instant;
fn main() {
    let mut s = 12345u64;
    let mut r = || { s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407); (s >> 11) as f64 / (1u64 << 53) as f64 };
    let params: Vec<f64> = (0..1_000_000).map(|_| r()).collect();
    let pts: Vec<DVec3> = (0..60).map(|_| DVec3::new(r(), r(), r())).collect();
    let kv = KnotVector::clamped(60, 3, 0.0, 1.0).unwrap();
    let c = BSplineCurve::new(kv.clone(), pts).unwrap();
    let (mut a, mut b) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..15 {
        let t = Instant::now();
        let mut acc = 0usize;
        for &u in &params { acc += kv.span_clamped(black_box(u)); }
        black_box(acc);
        a = a.min(t.elapsed().as_secs_f64() * 1e9 / 1e6);
        let t = Instant::now();
        let mut acc = DVec3::ZERO;
        for &u in &params { acc += c.eval(black_box(u)); }
        black_box(acc);
        b = b.min(t.elapsed().as_secs_f64() * 1e9 / 1e6);
    }
    println!("span {a:.2} ns, eval {b:.2} ns");
}
