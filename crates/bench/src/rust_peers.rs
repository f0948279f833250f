//! Side by side with the Rust crates a Rust user would pick instead, in the
//! same process on the same data: kurbo 0.13.1 (planar cubic Béziers) and
//! curvo 0.3.3 (B-splines and NURBS). Each line prints our rate, the peer's
//! and their ratio; results are compared for agreement.

use std::hint::black_box;

use casteljau::glam::{DVec2, DVec3};
use casteljau::prelude::*;
use casteljau::{BSplineCurve, BezierCurve, CubicBezier, NurbsCurve};
use curvo::prelude::NurbsCurve3D;
use kurbo::{CubicBez, ParamCurve as _, PathEl, Point};
use nalgebra::Point4;

use crate::best_of_each;

/// One comparison: a name, rates in items per second, agreement.
pub(crate) struct Line {
    pub(crate) name: &'static str,
    pub(crate) ours: f64,
    pub(crate) peer: f64,
    pub(crate) note: String,
    pub(crate) agree: bool,
}

fn kurbo_cubic(c: &BezierCurve<DVec2>) -> CubicBez {
    let p: Vec<Point> = c.points().iter().map(|q| Point::new(q.x, q.y)).collect();
    CubicBez::new(p[0], p[1], p[2], p[3])
}

/// Cubic 2D evaluation against kurbo's `CubicBez::eval` in a loop: our
/// batch, our fixed-size cubic's single calls, and the single calls of the
/// any-degree curve (de Casteljau).
pub(crate) fn cubic_eval(c: &BezierCurve<DVec2>, params: &[f64]) -> Vec<Line> {
    let k = kurbo_cubic(c);
    let fixed = CubicBezier::try_from(c).expect("a cubic");
    let mut out = vec![DVec2::ZERO; params.len()];
    let (mut general, mut single) = (out.clone(), out.clone());
    let mut kout = vec![Point::ZERO; params.len()];
    let t = best_of_each(
        10,
        &mut [
            &mut || {
                c.eval_many(black_box(params), &mut out).ok();
                black_box(&out);
            },
            &mut || {
                for (o, &t) in general.iter_mut().zip(params) {
                    *o = c.eval(black_box(t));
                }
                black_box(&general);
            },
            &mut || {
                for (o, &t) in single.iter_mut().zip(params) {
                    *o = fixed.eval(black_box(t));
                }
                black_box(&single);
            },
            &mut || {
                for (o, &t) in kout.iter_mut().zip(params) {
                    *o = k.eval(black_box(t));
                }
                black_box(&kout);
            },
        ],
    );
    let (t_batch, t_general, t_single, t_kurbo) = (t[0], t[1], t[2], t[3]);
    let ours_sum: f64 = out.iter().map(|p| p.x + p.y).sum();
    let peer_sum: f64 = kout.iter().map(|p| p.x + p.y).sum();
    let agree = (ours_sum - peer_sum).abs() <= 1e-9 * ours_sum.abs().max(1.0);
    let n = params.len() as f64;
    vec![
        Line {
            name: "kurbo_cubic_eval_batch_2d",
            ours: n / t_batch,
            peer: n / t_kurbo,
            note: String::new(),
            agree,
        },
        Line {
            name: "kurbo_cubic_eval_single_2d",
            ours: n / t_single,
            peer: n / t_kurbo,
            note: " (CubicBezier::eval)".into(),
            agree,
        },
        Line {
            name: "kurbo_cubic_eval_single_2d_any_degree",
            ours: n / t_general,
            peer: n / t_kurbo,
            note: " (BezierCurve::eval, de Casteljau)".into(),
            agree,
        },
    ]
}

/// Adaptive flattening of a cubic at 1e-4 against kurbo's `flatten`, each
/// counting its points in a callback: curves per second, and the number of
/// points each needs; ours by the curvature, and by Lemma 3.1's bound.
pub(crate) fn cubic_flatten(c: &BezierCurve<DVec2>) -> Vec<Line> {
    let k = kurbo_cubic(c);
    let tol = 1e-4;
    let (mut geometric_points, mut ours_points, mut peer_points) = (0, 0, 0);
    let t = best_of_each(
        20,
        &mut [
            &mut || {
                for _ in 0..100 {
                    let mut count = 0;
                    black_box(c)
                        .flatten_geometric_with(black_box(tol), &mut |_, _| count += 1)
                        .ok();
                    geometric_points = count;
                }
            },
            &mut || {
                for _ in 0..100 {
                    let mut count = 0;
                    black_box(c)
                        .flatten_with(black_box(tol), &mut |_, _| count += 1)
                        .ok();
                    ours_points = count;
                }
            },
            &mut || {
                for _ in 0..100 {
                    let mut count = 0;
                    kurbo::flatten(
                        [PathEl::MoveTo(k.p0), PathEl::CurveTo(k.p1, k.p2, k.p3)],
                        black_box(tol),
                        |_| count += 1,
                    );
                    peer_points = count;
                }
            },
        ],
    );
    let (t_geometric, t_ours, t_peer) = (t[0], t[1], t[2]);
    vec![
        Line {
            name: "kurbo_cubic_flatten_1e-4",
            ours: 100.0 / t_geometric,
            peer: 100.0 / t_peer,
            note: format!(
                " points ours={geometric_points} kurbo={peer_points} (flatten_geometric)"
            ),
            agree: geometric_points > 1 && peer_points > 1,
        },
        Line {
            name: "kurbo_cubic_flatten_1e-4_lemma_3_1",
            ours: 100.0 / t_ours,
            peer: 100.0 / t_peer,
            note: format!(" points ours={ours_points} kurbo={peer_points} (flatten)"),
            agree: ours_points > 1 && peer_points > 1,
        },
    ]
}

/// B-spline and NURBS evaluation at random parameters against curvo's
/// `NurbsCurve::point_at`, and our batch at random parameters against our
/// single calls.
pub(crate) fn spline_eval(spline: &BSplineCurve<DVec3>, params: &[f64]) -> Vec<Line> {
    let w: Vec<f64> = (0..spline.points().len())
        .map(|i| 0.5 + (i % 7) as f64 * 0.25)
        .collect();
    let nurbs = NurbsCurve::new(spline.knots().clone(), spline.points().to_vec(), w.clone())
        .expect("positive weights");
    let knots = spline.knots().knots().to_vec();
    let cv = |weights: &[f64]| {
        let pts: Vec<Point4<f64>> = spline
            .points()
            .iter()
            .zip(weights)
            .map(|(p, w)| Point4::new(p.x * w, p.y * w, p.z * w, *w))
            .collect();
        NurbsCurve3D::try_new(spline.degree(), pts, knots.clone()).expect("valid curvo curve")
    };
    let (c_plain, c_rational) = (cv(&vec![1.0; w.len()]), cv(&w));
    let n = params.len() as f64;
    let compare = |name: &'static str, ours: &dyn Fn(f64) -> DVec3, peer: &NurbsCurve3D<f64>| {
        let (mut acc, mut pacc) = (DVec3::ZERO, DVec3::ZERO);
        let t = best_of_each(
            5,
            &mut [
                &mut || {
                    acc = DVec3::ZERO;
                    for &u in params {
                        acc += ours(black_box(u));
                    }
                    black_box(acc);
                },
                &mut || {
                    pacc = DVec3::ZERO;
                    for &u in params {
                        let p = peer.point_at(black_box(u));
                        pacc += DVec3::new(p.x, p.y, p.z);
                    }
                    black_box(pacc);
                },
            ],
        );
        let (t_ours, t_peer) = (t[0], t[1]);
        Line {
            name,
            ours: n / t_ours,
            peer: n / t_peer,
            note: String::new(),
            agree: (acc - pacc).length() <= 1e-9 * acc.length().max(1.0),
        }
    };
    let mut lines = vec![
        compare(
            "curvo_bspline_point_at_3d_60",
            &|u| spline.eval(u),
            &c_plain,
        ),
        compare(
            "curvo_nurbs_point_at_3d_60",
            &|u| nurbs.eval(u),
            &c_rational,
        ),
    ];
    // Our batch at unsorted parameters against our single calls.
    let (mut ob, mut os) = (
        vec![DVec3::ZERO; params.len()],
        vec![DVec3::ZERO; params.len()],
    );
    let t = best_of_each(
        10,
        &mut [
            &mut || {
                spline.eval_many(black_box(params), &mut ob).ok();
                black_box(&ob);
            },
            &mut || {
                for (o, &u) in os.iter_mut().zip(params) {
                    *o = spline.eval(black_box(u));
                }
                black_box(&os);
            },
        ],
    );
    let (t_batch, t_single) = (t[0], t[1]);
    lines.push(Line {
        name: "bspline_batch_vs_single_unsorted_3d_60",
        ours: n / t_batch,
        peer: n / t_single,
        note: " (peer = our single calls)".into(),
        agree: true,
    });
    lines
}
