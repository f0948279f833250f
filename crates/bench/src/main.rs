//! Side-by-side benchmarks of casteljau against peer libraries.
//!
//! `cargo run --release -p casteljau-bench -- [FILTER]` runs every measure
//! whose name contains FILTER, ours and the peer's on the same data in the
//! same run, and prints one line per measure:
//! `<measure> ours=<value>/s peer=<value>/s ratio=<ours/peer>`.
//! The peers are Python packages pinned in `crates/bench/peers/requirements.txt`,
//! installed into a virtual environment under `target/` on first use
//! (or taken from `CASTELJAU_BENCH_PYTHON`).

mod meshes;
mod peer;
mod raytrace;
mod rust_peers;

use std::hint::black_box;
use std::time::Instant;

use casteljau::curve::bspline::{CubicEnds, interpolate_cubic};
use casteljau::curve::intersect::intersect;
use casteljau::curve::nurbs::NurbsCurve;
use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::{BSplineSurface, NurbsSurface};
use casteljau::triangle::TriangularPatch;
use casteljau::triangle::index::Order;
use casteljau::triangle::scattered::{CloughTocher, CrossDirection, Gradients};
use casteljau::{BSplineCurve, BezierCurve, KnotVector, Vector};
use serde_json::{Value, json};

/// A small deterministic generator (SplitMix64) for benchmark data.
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The best wall time of `repeats` runs of `f`, in seconds.
pub(crate) fn best_of(repeats: usize, mut f: impl FnMut()) -> f64 {
    (0..repeats)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The best wall time of each of `fs` over `repeats` rounds, the
/// functions taking turns within every round, so that a slow phase of a
/// shared machine weighs on all of them alike.
pub(crate) fn best_of_each(repeats: usize, fs: &mut [&mut dyn FnMut()]) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; fs.len()];
    for _ in 0..repeats {
        for (b, f) in best.iter_mut().zip(fs.iter_mut()) {
            let t = Instant::now();
            f();
            *b = b.min(t.elapsed().as_secs_f64());
        }
    }
    best
}

/// The correctly rounded sum of all coordinates (Neumaier summation is
/// close enough to compare with the peer's `math.fsum` at 1e-9).
fn checksum<V: Vector>(points: &[V]) -> f64 {
    let (mut s, mut c) = (0.0f64, 0.0f64);
    for p in points {
        for i in 0..V::DIM {
            let x = p.coord(i);
            let t = s + x;
            c += if s.abs() >= x.abs() {
                (s - t) + x
            } else {
                (x - t) + s
            };
            s = t;
        }
    }
    s + c
}

struct Measure {
    name: &'static str,
    ours_per_s: f64,
    peer_per_s: f64,
    peer: String,
    agree: bool,
}

fn nodes_json<V: Vector>(points: &[V]) -> Value {
    Value::Array(
        points
            .iter()
            .map(|p| Value::Array((0..V::DIM).map(|i| json!(p.coord(i))).collect()))
            .collect(),
    )
}

fn bezier_eval<V: Vector>(
    name: &'static str,
    python: &std::path::Path,
    curve: &BezierCurve<V>,
    params: &[f64],
    single: bool,
) -> Result<Measure, String> {
    let file = peer::write_params(name, params)?;
    let task = if single {
        "evaluate_single"
    } else {
        "evaluate_multi"
    };
    let repeats = if single { 5 } else { 10 };
    let answer = peer::call(
        python,
        "bezier_peer.py",
        &json!({"task": task, "nodes": nodes_json(curve.points()), "params_file": file,
                "count": params.len(), "repeats": repeats}),
    )?;
    let peer_s = answer["best_seconds"].as_f64().ok_or("no best_seconds")?;
    let peer_sum = answer["checksum"].as_f64().ok_or("no checksum")?;
    let mut out = vec![V::zero(); params.len()];
    let ours_s = if single {
        best_of(repeats, || {
            for (o, &t) in out.iter_mut().zip(params) {
                *o = curve.eval(black_box(t));
            }
            black_box(&out);
        })
    } else {
        best_of(repeats, || {
            curve.eval_many(black_box(params), &mut out).ok();
            black_box(&out);
        })
    };
    let ours_sum = checksum(&out);
    let agree = (ours_sum - peer_sum).abs() <= 1e-9 * ours_sum.abs().max(1.0);
    Ok(Measure {
        name,
        ours_per_s: params.len() as f64 / ours_s,
        peer_per_s: params.len() as f64 / peer_s,
        peer: format!(
            "bezier {} (numpy {})",
            answer["version"].as_str().unwrap_or("?"),
            answer["numpy"].as_str().unwrap_or("?")
        ),
        agree,
    })
}

/// Triangular de Casteljau (lecture Alg. 9.1) at `bary` against `bezier`'s
/// `Triangle.evaluate_barycentric_multi`, the same points in the same run.
fn triangle_eval(
    name: &'static str,
    python: &std::path::Path,
    patch: &TriangularPatch<DVec3>,
    bary: &[[f64; 3]],
) -> Result<Measure, String> {
    let flat: Vec<f64> = bary.iter().flatten().copied().collect();
    let file = peer::write_params(name, &flat)?;
    // `bezier` lists the net in rows parallel to the edge w = 0
    let theirs: Vec<DVec3> = Order::EdgeRowsFirst
        .indices(patch.degree())
        .map_err(|e| e.to_string())?
        .into_iter()
        .map(|ijk| patch.point(ijk).expect("an index of the net"))
        .collect();
    let repeats = 5;
    let answer = peer::call(
        python,
        "bezier_peer.py",
        &json!({"task": "triangle_barycentric_multi", "nodes": nodes_json(&theirs),
                "degree": patch.degree(), "params_file": file, "count": bary.len(),
                "repeats": repeats}),
    )?;
    let peer_s = answer["best_seconds"].as_f64().ok_or("no best_seconds")?;
    let peer_sum = answer["checksum"].as_f64().ok_or("no checksum")?;
    let mut out = vec![DVec3::ZERO; bary.len()];
    let ours_s = best_of(repeats, || {
        patch.eval_many(black_box(bary), &mut out).ok();
        black_box(&out);
    });
    let ours_sum = checksum(&out);
    let agree = (ours_sum - peer_sum).abs() <= 1e-9 * ours_sum.abs().max(1.0);
    Ok(Measure {
        name,
        ours_per_s: bary.len() as f64 / ours_s,
        peer_per_s: bary.len() as f64 / peer_s,
        peer: format!(
            "bezier {} (numpy {})",
            answer["version"].as_str().unwrap_or("?"),
            answer["numpy"].as_str().unwrap_or("?")
        ),
        agree,
    })
}

/// Curve–curve intersection by Bézier clipping against `bezier`'s
/// `Curve.intersect` (its default geometric strategy), the same pair `count`
/// times per run; the checksum is the sum of every `s` and `t`.
fn intersect_pair(
    name: &'static str,
    python: &std::path::Path,
    a: &BezierCurve<DVec2>,
    b: &BezierCurve<DVec2>,
    count: usize,
) -> Result<Measure, String> {
    let repeats = 5;
    let answer = peer::call(
        python,
        "bezier_peer.py",
        &json!({"task": "intersect", "nodes": nodes_json(a.points()), "other": nodes_json(b.points()),
                "params_file": "", "count": count, "repeats": repeats}),
    )?;
    let mut sum = 0.0;
    let ours_s = best_of(repeats, || {
        for _ in 0..count {
            let x = intersect(black_box(a), black_box(b), 1e-13).expect("finite curves");
            sum = x.hits.iter().map(|h| h.s + h.t).sum();
        }
    });
    finish(name, answer, count, ours_s, sum)
}

/// B-spline batch evaluation against `scipy.interpolate.BSpline.__call__`.
fn bspline_eval(
    name: &'static str,
    python: &std::path::Path,
    curve: &BSplineCurve<DVec3>,
    params: &[f64],
) -> Result<Measure, String> {
    let file = peer::write_params(name, params)?;
    let repeats = 10;
    let answer = peer::call(
        python,
        "scipy_peer.py",
        &json!({"task": "bspline_eval", "degree": curve.degree(), "knots": curve.knots().knots(),
                "coeffs": nodes_json(curve.points()), "params_file": file,
                "count": params.len(), "repeats": repeats}),
    )?;
    let mut out = vec![DVec3::ZERO; params.len()];
    let ours_s = best_of(repeats, || {
        curve.eval_many(black_box(params), &mut out).ok();
        black_box(&out);
    });
    finish(name, answer, params.len(), ours_s, checksum(&out))
}

/// Grid evaluation of a bicubic B-spline surface against scipy's
/// `NdBSpline` on the same grid.
fn surface_grid(
    name: &'static str,
    python: &std::path::Path,
    s: &BSplineSurface<DVec3>,
    us: &[f64],
    vs: &[f64],
) -> Result<Measure, String> {
    let file = peer::write_params(name, &[us, vs].concat())?;
    let repeats = 5;
    let (p, q) = s.degree();
    let count = us.len() * vs.len();
    let answer = peer::call(
        python,
        "scipy_peer.py",
        &json!({"task": "surface_grid", "degrees": [p, q], "knots_u": s.knots_u().knots(),
                "knots_v": s.knots_v().knots(), "net": nodes_json(s.net()), "nu": us.len(),
                "nv": vs.len(), "params_file": file, "count": count, "repeats": repeats}),
    )?;
    let mut out = vec![DVec3::ZERO; count];
    let ours_s = best_of(repeats, || {
        s.eval_grid(black_box(us), black_box(vs), &mut out).ok();
        black_box(&out);
    });
    finish(name, answer, count, ours_s, checksum(&out))
}

/// NURBS surface grid evaluation, against OpenCASCADE's per-point `D0`
/// called from Python on a 200 × 200 subgrid of the same parameters (the
/// points of both agree; the rates are per point).
fn nurbs_surface_grid(
    python: &std::path::Path,
    s: &NurbsSurface<DVec3>,
    grid: &[f64],
) -> Result<Measure, String> {
    let sub: Vec<f64> = grid.iter().step_by(5).copied().collect();
    let file = peer::write_params("nurbs_surface_grid", &[&sub[..], &sub[..]].concat())?;
    let (p, q) = s.degree();
    let h = s.homogeneous();
    let answer = peer::call(
        python,
        "occ_peer.py",
        &json!({"task": "nurbs_surface_d0", "degrees": [p, q], "knots_u": h.knots_u().knots(),
                "knots_v": h.knots_v().knots(), "net": nodes_json(&s.points()), "weights": s.weights(),
                "nu": sub.len(), "nv": sub.len(), "params_file": file, "count": sub.len() * sub.len(),
                "repeats": 2}),
    )?;
    let peer_s = answer["best_seconds"].as_f64().ok_or("no best_seconds")?;
    let peer_sum = answer["checksum"].as_f64().ok_or("no checksum")?;
    let mut small = vec![DVec3::ZERO; sub.len() * sub.len()];
    s.eval_grid(&sub, &sub, &mut small)
        .map_err(|e| e.to_string())?;
    let ours_sum = checksum(&small);
    let mut out = vec![DVec3::ZERO; grid.len() * grid.len()];
    let ours_s = best_of(5, || {
        s.eval_grid(black_box(grid), black_box(grid), &mut out).ok();
        black_box(&out);
    });
    Ok(Measure {
        name: "nurbs_surface_grid_20x20_1000x1000",
        ours_per_s: out.len() as f64 / ours_s,
        peer_per_s: small.len() as f64 / peer_s,
        peer: answer["version"]
            .as_str()
            .unwrap_or("OpenCASCADE")
            .to_owned(),
        agree: (ours_sum - peer_sum).abs() <= 1e-9 * ours_sum.abs().max(1.0),
    })
}

/// Global cubic interpolation (not-a-knot) against `make_interp_spline`.
fn interp_cubic(
    name: &'static str,
    python: &std::path::Path,
    count: usize,
) -> Result<Measure, String> {
    let mut rng = Rng(7);
    let mut x = Vec::with_capacity(count);
    let mut acc = 0.0;
    for _ in 0..count {
        acc += 0.1 + rng.next_f64();
        x.push(acc);
    }
    let y: Vec<DVec3> = random_points(&mut rng, count);
    let mut file_data = x.clone();
    file_data.extend(y.iter().flat_map(|p| [p.x, p.y, p.z]));
    let file = peer::write_params(name, &file_data)?;
    let repeats = 5;
    let answer = peer::call(
        python,
        "scipy_peer.py",
        &json!({"task": "interp_cubic", "dim": 3, "params_file": file, "count": count, "repeats": repeats}),
    )?;
    let mut sum = 0.0;
    let ours_s = best_of(repeats, || {
        let s = interpolate_cubic(black_box(&y), &x, CubicEnds::NotAKnot).expect("valid data");
        sum = checksum(s.points());
    });
    finish(name, answer, count, ours_s, sum)
}

/// The Clough–Tocher interpolant of `n` scattered points (scipy's global
/// gradients, its cross-boundary directions) built and evaluated at the
/// queries, against scipy's `CloughTocher2DInterpolator` doing the same;
/// the rate is of whole jobs (build plus every query).
fn clough_tocher(
    name: &'static str,
    python: &std::path::Path,
    n: usize,
    queries: usize,
) -> Result<Measure, String> {
    let mut rng = Rng(11);
    let mut pts = vec![DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ONE];
    pts.extend((4..n).map(|_| DVec2::new(rng.next_f64(), rng.next_f64())));
    let z: Vec<f64> = pts
        .iter()
        .map(|p| (3.0 * p.x).sin() * (2.0 * p.y).cos() + p.x * p.y)
        .collect();
    let qs: Vec<DVec2> = (0..queries)
        .map(|_| DVec2::new(0.01 + 0.98 * rng.next_f64(), 0.01 + 0.98 * rng.next_f64()))
        .collect();
    let mut file_data: Vec<f64> = pts.iter().flat_map(|p| [p.x, p.y]).collect();
    file_data.extend(&z);
    file_data.extend(qs.iter().flat_map(|p| [p.x, p.y]));
    let file = peer::write_params(name, &file_data)?;
    let repeats = 3;
    let answer = peer::call(
        python,
        "scipy_peer.py",
        &json!({"task": "clough_tocher", "points": n, "params_file": file,
                "count": queries, "repeats": repeats}),
    )?;
    let mut out = vec![0.0; queries];
    let ours_s = best_of(repeats, || {
        let ct = CloughTocher::new(
            black_box(&pts),
            &z,
            Gradients::Global {
                tol: 1e-6,
                max_sweeps: 400,
            },
            CrossDirection::Centroids,
        )
        .expect("scattered data inside the square");
        ct.eval_many(&qs, &mut out)
            .expect("queries inside the hull");
        black_box(&out);
    });
    let sum: f64 = out.iter().sum();
    finish(name, answer, 1, ours_s, sum)
}

/// Our single evaluations at random parameters, in points per second (no peer:
/// a Python call per point measures the interpreter, not the algorithm).
fn single_eval_rate(curve: &BSplineCurve<DVec3>, params: &[f64]) -> f64 {
    let s = best_of(10, || {
        let mut acc = DVec3::ZERO;
        for &u in params {
            acc += curve.eval(black_box(u));
        }
        black_box(acc);
    });
    params.len() as f64 / s
}

fn finish(
    name: &'static str,
    answer: Value,
    count: usize,
    ours_s: f64,
    ours_sum: f64,
) -> Result<Measure, String> {
    let peer_s = answer["best_seconds"].as_f64().ok_or("no best_seconds")?;
    let peer_sum = answer["checksum"].as_f64().ok_or("no checksum")?;
    Ok(Measure {
        name,
        ours_per_s: count as f64 / ours_s,
        peer_per_s: count as f64 / peer_s,
        peer: format!(
            "{} {} (numpy {})",
            answer["peer"].as_str().unwrap_or("?"),
            answer["version"].as_str().unwrap_or("?"),
            answer["numpy"].as_str().unwrap_or("?")
        ),
        agree: (ours_sum - peer_sum).abs() <= 1e-9 * ours_sum.abs().max(1.0),
    })
}

/// The Bernstein coefficient `i` of the Chebyshev polynomial `T_n` on
/// `[−1, 1]` (so that the graph `(x, T_n(x))` is a Bézier curve).
fn chebyshev_bernstein(n: usize, i: usize) -> f64 {
    // T_n(x) in the monomial basis of u = (x + 1)/2, then to Bernstein form.
    let mut t0 = vec![1.0];
    let mut t1 = vec![-1.0, 2.0]; // x = 2u − 1
    if n == 0 {
        return 1.0;
    }
    for _ in 1..n {
        let mut t2 = vec![0.0; t1.len() + 1];
        for (k, c) in t1.iter().enumerate() {
            t2[k] -= 2.0 * c;
            t2[k + 1] += 4.0 * c;
        }
        for (k, c) in t0.iter().enumerate() {
            t2[k] -= c;
        }
        t0 = t1;
        t1 = t2;
    }
    // b_i = Σ_{k ≤ i} C(i, k)/C(n, k) a_k
    let binom =
        |n: usize, k: usize| (0..k).fold(1.0, |acc, j| acc * (n - j) as f64 / (j + 1) as f64);
    (0..=i).map(|k| binom(i, k) / binom(n, k) * t1[k]).sum()
}

fn random_points<V: Vector>(rng: &mut Rng, n: usize) -> Vec<V> {
    (0..n)
        .map(|_| {
            let c: Vec<f64> = (0..V::DIM).map(|_| 20.0 * rng.next_f64() - 10.0).collect();
            V::from_coords(&c)
        })
        .collect()
}

fn main() {
    let filter = std::env::args().nth(1).unwrap_or_default();
    let mut rng = Rng(20261214);
    let many: Vec<f64> = (0..1_000_000).map(|_| rng.next_f64()).collect();
    let few: Vec<f64> = many[..10_000].to_vec();
    let cubic2 = BezierCurve::new(random_points::<DVec2>(&mut rng, 4)).expect("finite data");
    let cubic3 = BezierCurve::new(random_points::<DVec3>(&mut rng, 4)).expect("finite data");
    let deg7 = BezierCurve::new(random_points::<DVec3>(&mut rng, 8)).expect("finite data");
    let spline60 = BSplineCurve::new(
        KnotVector::clamped(60, 3, 0.0, 1.0).expect("valid knots"),
        random_points::<DVec3>(&mut rng, 60),
    )
    .expect("finite data");
    let mut sorted = many.clone();
    sorted.sort_by(f64::total_cmp);
    // Two cubics crossing at 9 points and two degree-7 curves crossing at 49
    // (graphs of Chebyshev polynomials, y = T_n(x) against x = T_n(y), shifted).
    let cheb = |n: usize, shift: f64, swap: bool| {
        let pts: Vec<DVec2> = (0..=n)
            .map(|i| {
                let x = -1.0 + 2.0 * i as f64 / n as f64;
                let y = chebyshev_bernstein(n, i) * 0.95 + shift;
                if swap {
                    DVec2::new(y, x)
                } else {
                    DVec2::new(x, y)
                }
            })
            .collect();
        BezierCurve::new(pts).expect("finite data")
    };
    let (wave_a, wave_b) = (cheb(3, 0.0, false), cheb(3, 0.013, true));
    let (cheb_a, cheb_b) = (cheb(7, 0.0, false), cheb(7, 0.011, true));

    // a bicubic surface on a 20 × 20 net, and its NURBS twin with random weights
    let k20 = KnotVector::clamped(20, 3, 0.0, 1.0).expect("valid knots");
    let surf20 = BSplineSurface::new(
        k20.clone(),
        k20.clone(),
        random_points::<DVec3>(&mut rng, 400),
    )
    .expect("finite data");
    let weights: Vec<f64> = (0..400).map(|_| 0.5 + 2.0 * rng.next_f64()).collect();
    let nurbs20 = NurbsSurface::new(k20.clone(), k20, surf20.net().to_vec(), weights)
        .expect("positive weights");
    let grid: Vec<f64> = (0..1000).map(|i| i as f64 / 999.0).collect();

    // triangular patches of degree 3 and 7 and a million points inside
    let tri3 = TriangularPatch::new(3, random_points::<DVec3>(&mut rng, 10)).expect("finite data");
    let tri7 = TriangularPatch::new(7, random_points::<DVec3>(&mut rng, 36)).expect("finite data");
    let bary: Vec<[f64; 3]> = (0..1_000_000)
        .map(|_| {
            let (a, b) = (rng.next_f64(), rng.next_f64());
            let (a, b) = if a + b > 1.0 {
                (1.0 - a, 1.0 - b)
            } else {
                (a, b)
            };
            [1.0 - a - b, a, b]
        })
        .collect();

    type Job<'a> = Box<dyn Fn(&std::path::Path) -> Result<Measure, String> + 'a>;
    let jobs: Vec<(&str, Job<'_>)> = vec![
        (
            "bezier_eval_many_cubic_2d",
            Box::new(|py| bezier_eval("bezier_eval_many_cubic_2d", py, &cubic2, &many, false)),
        ),
        (
            "bezier_eval_many_cubic_3d",
            Box::new(|py| bezier_eval("bezier_eval_many_cubic_3d", py, &cubic3, &many, false)),
        ),
        (
            "bezier_eval_many_deg7_3d",
            Box::new(|py| bezier_eval("bezier_eval_many_deg7_3d", py, &deg7, &many, false)),
        ),
        (
            "bezier_eval_single_cubic_2d",
            Box::new(|py| bezier_eval("bezier_eval_single_cubic_2d", py, &cubic2, &few, true)),
        ),
        (
            "bspline_eval_many_cubic_3d_60",
            Box::new(|py| bspline_eval("bspline_eval_many_cubic_3d_60", py, &spline60, &sorted)),
        ),
        (
            "intersect_cubic_cubic",
            Box::new(|py| intersect_pair("intersect_cubic_cubic", py, &wave_a, &wave_b, 200)),
        ),
        (
            "intersect_deg7_deg7",
            Box::new(|py| intersect_pair("intersect_deg7_deg7", py, &cheb_a, &cheb_b, 50)),
        ),
        (
            "bspline_surface_grid_20x20_1000x1000",
            Box::new(|py| {
                surface_grid(
                    "bspline_surface_grid_20x20_1000x1000",
                    py,
                    &surf20,
                    &grid,
                    &grid,
                )
            }),
        ),
        (
            "triangle_eval_many_deg3_3d",
            Box::new(|py| triangle_eval("triangle_eval_many_deg3_3d", py, &tri3, &bary)),
        ),
        (
            "triangle_eval_many_deg7_3d",
            Box::new(|py| triangle_eval("triangle_eval_many_deg7_3d", py, &tri7, &bary)),
        ),
        (
            "clough_tocher_10000_points_1000000_queries",
            Box::new(|py| {
                clough_tocher(
                    "clough_tocher_10000_points_1000000_queries",
                    py,
                    10_000,
                    1_000_000,
                )
            }),
        ),
        (
            "bspline_interp_cubic_10000",
            Box::new(|py| interp_cubic("bspline_interp_cubic_10000", py, 10_000)),
        ),
        (
            "bspline_interp_cubic_100000",
            Box::new(|py| interp_cubic("bspline_interp_cubic_100000", py, 100_000)),
        ),
    ];
    let selected: Vec<_> = jobs.iter().filter(|(n, _)| n.contains(&filter)).collect();
    let single = "bspline_eval_single_cubic_3d_60".contains(&filter);
    let rational = "nurbs_eval_many_cubic_3d_60".contains(&filter);
    // The Rust peers need no Python.
    let mut lines = Vec::new();
    if "kurbo_cubic_eval".contains(&filter) || filter.contains("kurbo_cubic_eval") {
        lines.extend(rust_peers::cubic_eval(&cubic2, &many));
    }
    if "kurbo_cubic_flatten".contains(&filter) || filter.contains("kurbo_cubic_flatten") {
        lines.extend(rust_peers::cubic_flatten(&cubic2));
    }
    if "curvo_point_at".contains(&filter) || filter.contains("curvo") {
        lines.extend(rust_peers::spline_eval(&spline60, &many[..200_000]));
    }
    let mut extra = false;
    let nurbs_grid =
        "nurbs_surface_grid_20x20_1000x1000".contains(&filter) || filter.contains("nurbs_surface");
    if "teapot_tessellation".contains(&filter) || filter.contains("teapot") {
        extra = true;
        let teapot =
            casteljau::surface::model::PatchModel::utah_teapot().expect("the shipped teapot");
        for tol in [1e-3, 1e-4] {
            let start = std::time::Instant::now();
            let mesh = teapot.tessellate(tol).expect("a valid tolerance");
            println!(
                "teapot_tessellation tol={tol:e} {:.1} ms, {} triangles, {} vertices",
                start.elapsed().as_secs_f64() * 1e3,
                mesh.triangles.len(),
                mesh.positions.len()
            );
        }
    }
    if "mesh_halfedge_build".contains(&filter) || filter.contains("mesh_halfedge") {
        extra = true;
        meshes::halfedge_build();
    }
    if "raytrace_bicubic_patch_tests".contains(&filter) || filter.contains("raytrace") {
        extra = true;
        raytrace::patch_tests();
    }
    if "raytrace_teapot_1024".contains(&filter) || filter.contains("raytrace") {
        extra = true;
        raytrace::teapot();
    }
    if "mesh_obj_read".contains(&filter) || filter.contains("mesh_obj") {
        extra = true;
        meshes::obj_read();
    }
    let mesh_param = "mesh_param_disc".contains(&filter) || filter.contains("mesh_param");
    let mesh_loop = "mesh_loop_step".contains(&filter) || filter.contains("mesh_loop");
    let mesh_butterfly =
        "mesh_butterfly_3_levels".contains(&filter) || filter.contains("mesh_butterfly");
    let embree = "raytrace_teapot_embree".contains(&filter) || filter.contains("embree");
    let mut failed = false;
    for l in &lines {
        println!(
            "{} ours={:.4e}/s peer={:.4e}/s ratio={:.2}{}{}",
            l.name,
            l.ours,
            l.peer,
            l.ours / l.peer,
            l.note,
            if l.agree { "" } else { " (RESULTS DIFFER)" }
        );
        failed |= !l.agree;
    }
    if selected.is_empty()
        && !single
        && !rational
        && !nurbs_grid
        && !mesh_param
        && !mesh_loop
        && !mesh_butterfly
        && !embree
    {
        if !lines.is_empty() || extra {
            std::process::exit(i32::from(failed));
        }
        eprintln!("no measure matches {filter:?}");
        std::process::exit(2);
    }
    let python = match peer::python() {
        Ok(p) => p,
        Err(e) => {
            eprintln!("cannot set up the peers: {e}");
            std::process::exit(1);
        }
    };
    let mut nurbs_failed = false;
    if mesh_param && let Err(e) = meshes::param_disc(&python) {
        nurbs_failed = true;
        println!("mesh_param_disc failed: {e}");
    }
    if mesh_loop && let Err(e) = meshes::loop_step(&python) {
        nurbs_failed = true;
        println!("mesh_loop_step failed: {e}");
    }
    if mesh_butterfly && let Err(e) = meshes::butterfly_levels(&python) {
        nurbs_failed = true;
        println!("mesh_butterfly_3_levels failed: {e}");
    }
    if embree && let Err(e) = raytrace::embree(&python) {
        nurbs_failed = true;
        println!("raytrace_teapot_embree failed: {e}");
    }
    if nurbs_grid {
        match nurbs_surface_grid(&python, &nurbs20, &grid) {
            Ok(m) => {
                nurbs_failed = !m.agree;
                println!(
                    "nurbs_surface_grid_20x20_1000x1000 ours={:.4e}/s peer={:.4e}/s ratio={:.1} (peer: {}, per-point D0 from Python on a 200 x 200 subgrid){}",
                    m.ours_per_s,
                    m.peer_per_s,
                    m.ours_per_s / m.peer_per_s,
                    m.peer,
                    if m.agree { "" } else { " (RESULTS DIFFER)" }
                )
            }
            Err(e) => {
                nurbs_failed = true;
                println!("nurbs_surface_grid_20x20_1000x1000 failed: {e}");
            }
        }
    }
    let mut peers = std::collections::BTreeSet::new();
    for (name, job) in selected {
        match job(&python) {
            Ok(m) => {
                println!(
                    "{} ours={:.4e}/s peer={:.4e}/s ratio={:.2}{}",
                    m.name,
                    m.ours_per_s,
                    m.peer_per_s,
                    m.ours_per_s / m.peer_per_s,
                    if m.agree { "" } else { " (RESULTS DIFFER)" }
                );
                failed |= !m.agree;
                peers.insert(m.peer);
            }
            Err(e) => {
                eprintln!("{name}: {e}");
                failed = true;
            }
        }
    }
    if "nurbs_eval_many_cubic_3d_60".contains(&filter) {
        // The rational path against the polynomial one, same knots and points, same run.
        let w: Vec<f64> = (0..60).map(|i| 0.5 + (i % 7) as f64 * 0.25).collect();
        let nurbs = NurbsCurve::new(spline60.knots().clone(), spline60.points().to_vec(), w)
            .expect("positive weights");
        let (mut ob, mut on) = (
            vec![DVec3::ZERO; sorted.len()],
            vec![DVec3::ZERO; sorted.len()],
        );
        let t = best_of_each(
            10,
            &mut [
                &mut || {
                    spline60.eval_many(black_box(&sorted), &mut ob).ok();
                },
                &mut || {
                    nurbs.eval_many(black_box(&sorted), &mut on).ok();
                },
            ],
        );
        let (tb, tn) = (t[0], t[1]);
        println!(
            "nurbs_eval_many_cubic_3d_60 ours={:.4e}/s bspline={:.4e}/s nurbs_time/bspline_time={:.2}",
            sorted.len() as f64 / tn,
            sorted.len() as f64 / tb,
            tn / tb
        );
    }
    if single {
        let rate = single_eval_rate(&spline60, &many);
        println!(
            "bspline_eval_single_cubic_3d_60 ours={rate:.4e}/s ({:.1} ns per random parameter)",
            1e9 / rate
        );
    }
    if !lines.is_empty() {
        peers.insert("kurbo 0.13.1, curvo 0.3.3 (Rust, same process)".to_owned());
    }
    for p in peers {
        println!("peer: {p}");
    }
    peer::cleanup();
    if failed || nurbs_failed {
        std::process::exit(1);
    }
}
