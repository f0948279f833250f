//! Property tests (proptest) of the B-spline kernel (lecture ch. 4).

use casteljau::curve::bspline::{
    CubicEnds, chaikin, fit_least_squares, interpolate, interpolate_cubic, lane_riesenfeld,
};
use casteljau::glam::DVec2;
use casteljau::{BSplineCurve, Error, KnotVector};
use proptest::prelude::*;

/// A random valid knot vector: degree 1..=5, clamped or not, some repeated
/// interior knots (never above the degree).
fn knots() -> impl Strategy<Value = KnotVector> {
    (
        1usize..=5,
        0usize..10,
        any::<bool>(),
        prop::collection::vec((0.05..1.0f64, 0usize..3), 20),
    )
        .prop_filter_map(
            "a knot vector with a non-empty domain",
            |(n, extra, clamped, gaps)| {
                let m = n + 1 + extra;
                let total = m + n + 1;
                let mut t = Vec::with_capacity(total);
                let mut x = 0.0;
                let mut g = gaps.iter().cycle();
                if clamped {
                    t.extend(std::iter::repeat_n(0.0, n + 1));
                }
                while t.len() < total - if clamped { n + 1 } else { 0 } {
                    let (gap, rep) = *g.next().unwrap();
                    x += gap;
                    for _ in 0..=rep.min(n - 1) {
                        if t.len() < total - if clamped { n + 1 } else { 0 } {
                            t.push(x);
                        }
                    }
                }
                if clamped {
                    x += 0.5;
                    t.extend(std::iter::repeat_n(x, n + 1));
                }
                KnotVector::new(t, n).ok()
            },
        )
}

fn curve() -> impl Strategy<Value = BSplineCurve<DVec2>> {
    knots().prop_flat_map(|k| {
        let m = k.control_count();
        prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), m).prop_map(move |p| {
            BSplineCurve::new(
                k.clone(),
                p.into_iter().map(|(x, y)| DVec2::new(x, y)).collect(),
            )
            .unwrap()
        })
    })
}

fn samples(c: &BSplineCurve<DVec2>, count: usize) -> Vec<f64> {
    let d = c.domain();
    (0..=count)
        .map(|i| d.global(i as f64 / count as f64))
        .collect()
}

fn same(a: &BSplineCurve<DVec2>, b: &BSplineCurve<DVec2>, tol: f64) -> Result<(), TestCaseError> {
    for u in samples(a, 37) {
        let (p, q) = (a.eval(u), b.eval(u));
        prop_assert!(
            (p - q).length() <= tol * (1.0 + p.length()),
            "at {}: {:?} vs {:?}",
            u,
            p,
            q
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn partition_of_unity_and_evaluators_agree(c in curve(), x in 0.0..=1.0f64) {
        let u = c.domain().global(x);
        let n = c.degree();
        let mut b = vec![0.0; n + 1];
        c.knots().basis(u, &mut b).unwrap();
        prop_assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-13);
        prop_assert!(b.iter().all(|v| *v >= -1e-16));
        let p = c.eval(u);
        prop_assert!((c.eval_basis(u).unwrap() - p).length() <= 1e-12 * (1.0 + p.length()));
        let mut out = [DVec2::ZERO];
        c.eval_many(&[u], &mut out).unwrap();
        prop_assert!((out[0] - p).length() <= 1e-12 * (1.0 + p.length()));
        prop_assert!((c.de_boor(u).unwrap().point() - p).length() <= 1e-12 * (1.0 + p.length()));
    }

    #[test]
    fn knot_insertion_and_refinement_keep_the_curve(c in curve(), xs in prop::collection::vec(0.0..=1.0f64, 1..6)) {
        let d = c.domain();
        let mut new: Vec<f64> = xs.iter().map(|&x| d.global(x)).collect();
        new.sort_by(f64::total_cmp);
        // Refinement is refused only where a knot would exceed the degree's multiplicity.
        let r = c.refine(&new);
        prop_assume!(!matches!(r, Err(Error::Knots(casteljau::KnotError::MultiplicityTooHigh { .. }))));
        let r = r.unwrap();
        same(&c, &r, 1e-12)?;
        let mut seq = c.clone();
        for &u in &new {
            seq = seq.insert_knot(u).unwrap();
        }
        prop_assert_eq!(seq.knots(), r.knots());
        for (p, q) in seq.points().iter().zip(r.points()) {
            prop_assert!((*p - *q).length() <= 1e-12 * (1.0 + p.length()));
        }
    }

    #[test]
    fn insert_then_remove_restores(c in curve(), x in 0.01..0.99f64) {
        let u = c.domain().global(x);
        let ins = c.insert_knot(u);
        prop_assume!(!matches!(ins, Err(Error::Knots(casteljau::KnotError::MultiplicityTooHigh { .. }))));
        let ins = ins.unwrap();
        let r = ins.remove_knot(u, 1e-9).unwrap();
        prop_assert_eq!(r.curve.knots(), c.knots());
        prop_assert!(r.error <= 1e-10);
        for (p, q) in r.curve.points().iter().zip(c.points()) {
            prop_assert!((*p - *q).length() <= 1e-9 * (1.0 + q.length()));
        }
    }

    #[test]
    fn elevation_keeps_the_curve(c in curve()) {
        let e = c.elevate().unwrap();
        prop_assert_eq!(e.degree(), c.degree() + 1);
        prop_assert_eq!(e.domain(), c.domain());
        same(&c, &e, 1e-11)?;
    }

    #[test]
    fn bezier_conversion_round_trip(c in curve()) {
        let s = c.to_bezier_spline().unwrap();
        let sb = c.to_bezier_spline_by_blossoms().unwrap();
        prop_assert_eq!(s.len(), sb.len());
        for (a, b) in s.segments().iter().zip(sb.segments()) {
            for (p, q) in a.points().iter().zip(b.points()) {
                prop_assert!((*p - *q).length() <= 1e-10 * (1.0 + p.length()));
            }
        }
        for u in samples(&c, 23) {
            prop_assert!((s.eval(u) - c.eval(u)).length() <= 1e-11 * (1.0 + c.eval(u).length()));
        }
        let back = BSplineCurve::from_bezier_spline(&s).unwrap();
        same(&c, &back, 1e-11)?;
    }

    #[test]
    fn subdivision_keeps_the_curve(c in curve()) {
        let s = c.subdivide_uniform().unwrap();
        prop_assert_eq!(s.domain(), c.domain());
        same(&c, &s, 1e-11)?;
    }

    #[test]
    fn lane_riesenfeld_is_uniform_refinement(n in 1usize..6, pts in prop::collection::vec((-5.0..5.0f64, -5.0..5.0f64), 7..12)) {
        let p: Vec<DVec2> = pts.into_iter().map(|(x, y)| DVec2::new(x, y)).collect();
        let c = BSplineCurve::new(KnotVector::uniform(p.len(), n, 0.0, (p.len() + n) as f64).unwrap(), p.clone()).unwrap();
        let s = c.subdivide_uniform().unwrap();
        let lr = lane_riesenfeld(&p, n).unwrap();
        prop_assert_eq!(s.points().len(), lr.len());
        for (a, b) in s.points().iter().zip(&lr) {
            prop_assert!((*a - *b).length() <= 1e-12 * (1.0 + a.length()));
        }
        if n == 2 {
            prop_assert_eq!(chaikin(&p).unwrap(), lr);
        }
    }

    #[test]
    fn derivatives_match_finite_differences(c in curve(), x in 0.05..0.95f64) {
        let d = c.domain();
        let u = d.global(x);
        let h = 1e-6 * d.len();
        // stay inside one polynomial piece
        let j = c.knots().span_clamped(u);
        let t = c.knots().knots();
        prop_assume!(u - h > t[j] && u + h < t[j + 1]);
        let fd = (c.eval(u + h) - c.eval(u - h)) / (2.0 * h);
        let dv = c.deriv(u, 1);
        prop_assert!((fd - dv).length() <= 1e-5 * (1.0 + dv.length()) * (1.0 + c.deriv(u, 2).length()));
        // The derivative curve exists unless a C0 join (an inner knot of
        // multiplicity n) makes the derivative jump.
        match c.derivative_curve() {
            Ok(dc) => prop_assert!((dc.eval(u) - dv).length() <= 1e-10 * (1.0 + dv.length())),
            Err(Error::Knots(casteljau::KnotError::MultiplicityTooHigh { .. })) => {
                // only if the derivative's knots t_1 … t_{m+n−1} hold a knot of
                // multiplicity above n − 1 inside (n at the ends)
                let t = c.knots().knots();
                let inner = &t[1..t.len() - 1];
                let n = c.degree();
                let mut too_high = false;
                let mut i = 0;
                while i < inner.len() {
                    let run = inner[i..].iter().take_while(|&&x| x == inner[i]).count();
                    let at_end = i == 0 || i + run == inner.len();
                    too_high |= run > if at_end { n } else { n - 1 };
                    i += run;
                }
                prop_assert!(too_high);
            }
            Err(e) => prop_assert!(false, "{}", e),
        }
    }

    #[test]
    fn local_control(c in curve(), i in 0usize..20, delta in (-3.0..3.0f64, -3.0..3.0f64)) {
        let i = i % c.points().len();
        let mut moved = c.clone();
        moved.set_point(i, c.points()[i] + DVec2::new(delta.0, delta.1)).unwrap();
        // Outside its support the curve does not move; a basis function that
        // vanishes on the whole domain moves nothing.
        let supp = match c.knots().support(i) {
            Ok(s) => Some(s),
            Err(Error::Degenerate { .. }) => None,
            Err(e) => return Err(TestCaseError::fail(e.to_string())),
        };
        for u in samples(&c, 41) {
            if supp.is_none_or(|s| !s.contains(u)) {
                prop_assert_eq!(moved.eval(u), c.eval(u));
            }
        }
    }

    #[test]
    fn interpolation_passes_through_data_and_reproduces_polynomials(
        n in 1usize..6,
        gaps in prop::collection::vec(0.1..2.0f64, 6..30),
        coeffs in prop::collection::vec(-3.0..3.0f64, 6),
    ) {
        let mut x = vec![0.0];
        for g in &gaps {
            x.push(x[x.len() - 1] + g);
        }
        let poly = |u: f64| coeffs.iter().take(n + 1).rev().fold(0.0, |a, c| a * u + c);
        let y: Vec<f64> = x.iter().map(|&u| poly(u)).collect();
        let s = interpolate(&y, &x, n, None).unwrap();
        let scale = y.iter().fold(1.0f64, |m, v| m.max(v.abs()));
        for (u, v) in x.iter().zip(&y) {
            prop_assert!((s.eval(*u) - v).abs() <= 1e-9 * scale);
        }
        let last = x[x.len() - 1];
        for k in 0..50 {
            let u = last * k as f64 / 49.0;
            prop_assert!((s.eval(u) - poly(u)).abs() <= 1e-8 * scale, "n {} u {}", n, u);
        }
    }

    #[test]
    fn cubic_end_conditions(
        gaps in prop::collection::vec(0.1..2.0f64, 4..20),
        ys in prop::collection::vec((-5.0..5.0f64, -5.0..5.0f64), 25),
        tan in (-3.0..3.0f64, -3.0..3.0f64),
    ) {
        let mut x = vec![0.0];
        for g in &gaps {
            x.push(x[x.len() - 1] + g);
        }
        let mut c: Vec<DVec2> = ys.iter().take(x.len()).map(|&(a, b)| DVec2::new(a, b)).collect();
        let ends = [
            CubicEnds::Natural,
            CubicEnds::NotAKnot,
            CubicEnds::Bessel,
            CubicEnds::Tangents(DVec2::new(tan.0, tan.1), DVec2::new(tan.1, tan.0)),
        ];
        for e in ends {
            let s = interpolate_cubic(&c, &x, e).unwrap();
            for (u, p) in x.iter().zip(&c) {
                prop_assert!((s.eval(*u) - *p).length() <= 1e-9 * (1.0 + p.length()), "{:?}", e);
            }
            let last = x[x.len() - 1];
            match e {
                CubicEnds::Natural => {
                    prop_assert!(s.deriv(0.0, 2).length() <= 1e-8 * (1.0 + s.deriv(x[1], 2).length()));
                    prop_assert!(s.deriv(last, 2).length() <= 1e-8 * (1.0 + s.deriv(x[1], 2).length()));
                }
                CubicEnds::Tangents(a, b) => {
                    prop_assert!((s.deriv(0.0, 1) - a).length() <= 1e-9 * (1.0 + a.length()));
                    prop_assert!((s.deriv(last, 1) - b).length() <= 1e-9 * (1.0 + b.length()));
                }
                _ => {}
            }
        }
        // periodic: closed data gives a closed C2 curve
        let k = c.len();
        c[k - 1] = c[0];
        let s = interpolate_cubic(&c, &x, CubicEnds::Periodic).unwrap();
        let last = x[x.len() - 1];
        for (u, p) in x.iter().zip(&c) {
            prop_assert!((s.eval(*u) - *p).length() <= 1e-9 * (1.0 + p.length()));
        }
        for order in 1..=2 {
            let (a, b) = (s.deriv(0.0, order), s.deriv(last, order));
            prop_assert!((a - b).length() <= 1e-8 * (1.0 + a.length()));
        }
    }

    #[test]
    fn least_squares_reproduces_splines_of_its_space(c in curve(), extra in 0usize..40) {
        let count = c.points().len() * 3 + extra;
        let d = c.domain();
        let x: Vec<f64> = (0..count).map(|i| d.global(i as f64 / (count - 1) as f64)).collect();
        let y: Vec<DVec2> = x.iter().map(|&u| c.eval(u)).collect();
        // Three samples per control point on a uniform grid satisfy Schoenberg-Whitney
        // unless a knot is repeated beyond what the samples can separate.
        let f = fit_least_squares(&y, &x, None, c.knots().clone());
        prop_assume!(!matches!(f, Err(Error::SchoenbergWhitney { .. }) | Err(Error::Singular { .. })));
        let f = f.unwrap();
        same(&c, &f, 1e-8)?;
    }

    #[test]
    fn fits_to_a_tolerance_meet_it_or_say_how_close_they_came(
        count in 8usize..120,
        freq in 0.5..12.0f64,
        noise in 0.0..0.05f64,
        degree in 1usize..5,
        tol in 1e-6..0.5f64,
    ) {
        let x: Vec<f64> = (0..count).map(|i| i as f64 / (count - 1) as f64).collect();
        let y: Vec<DVec2> = x
            .iter()
            .enumerate()
            .map(|(i, &u)| DVec2::new((freq * u).sin(), (freq * u).cos() + noise * ((i * 7919) % 13) as f64 / 13.0))
            .collect();
        match casteljau::curve::bspline::fit_to_tolerance(&y, &x, degree, tol) {
            Ok(f) => {
                // the reported residual is the largest one, and within tol
                let worst = x.iter().zip(&y).map(|(&u, p)| (f.curve.eval(u) - *p).length()).fold(0.0f64, f64::max);
                prop_assert!((f.max_residual - worst).abs() <= 1e-15 * worst, "{} against {}", f.max_residual, worst);
                prop_assert!(worst <= tol);
                prop_assert!(f.curve.points().len() <= count);
            }
            Err(Error::ToleranceNotMet { achieved }) => prop_assert!(achieved > tol && achieved.is_finite()),
            Err(e) => prop_assert!(false, "{e:?}"),
        }
    }
}

/// The span by definition: before the domain (or for NaN) the first
/// non-empty span, otherwise the last non-empty span `j ≤ m − 1` with
/// `t_j ≤ u`.
fn span_by_definition(kv: &KnotVector, u: f64) -> usize {
    let (t, n, m) = (kv.knots(), kv.degree(), kv.control_count());
    let nonempty = |j: usize| t[j] < t[j + 1];
    if u.is_nan() || u < t[n] {
        return (n..m).find(|&j| nonempty(j)).unwrap();
    }
    (n..m).rev().find(|&j| nonempty(j) && t[j] <= u).unwrap()
}

/// Knot vectors whose interior knots cluster: runs of knots a few ulps of
/// the range apart beside long empty stretches, so that lookup cells hold
/// no knot, one, or many.
fn clustered_knots() -> impl Strategy<Value = KnotVector> {
    (
        1usize..=4,
        prop::collection::vec((0.0..1.0f64, 1usize..4, 0usize..6), 1..12),
    )
        .prop_filter_map("valid clustered knots", |(n, clusters)| {
            let mut inner: Vec<f64> = Vec::new();
            for (at, rep, spread) in clusters {
                for s in 0..=spread {
                    let x = at + s as f64 * 4.0 * f64::EPSILON;
                    inner.extend(std::iter::repeat_n(x, rep.min(n)));
                }
            }
            inner.retain(|&x| x > 0.0 && x < 1.0);
            inner.sort_by(f64::total_cmp);
            let mut t = vec![0.0; n + 1];
            t.extend(inner);
            t.extend(std::iter::repeat_n(1.0, n + 1));
            KnotVector::new(t, n).ok()
        })
}

proptest! {
    #[test]
    fn span_lookup_matches_the_definition(
        kv in prop_oneof![knots(), clustered_knots()],
        xs in prop::collection::vec(-0.2..1.2f64, 20),
    ) {
        let t = kv.knots().to_vec();
        let (a, b) = (t[kv.degree()], t[kv.control_count()]);
        let mut probes: Vec<f64> = xs.iter().map(|x| a + x * (b - a)).collect();
        // every knot and its neighbouring floats, and the awkward values
        for &k in &t {
            probes.extend([k, k.next_up(), k.next_down()]);
        }
        probes.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, -f64::MAX]);
        for u in probes {
            prop_assert_eq!(kv.span_clamped(u), span_by_definition(&kv, u), "u = {:e}", u);
            if u >= a && u <= b {
                prop_assert_eq!(kv.span(u).unwrap(), span_by_definition(&kv, u));
            } else {
                prop_assert!(kv.span(u).is_err());
            }
        }
    }
}

proptest! {
    /// Greville abscissae slide their window sums along the vector; on
    /// knots that are multiples of 1/8 every sum is exact, so each abscissa
    /// must be the window's exact sum divided once by the degree.
    #[test]
    fn greville_abscissae_are_the_window_averages(
        n in 0usize..40,
        mut inner in prop::collection::vec(-8000i32..8000, 0..120),
    ) {
        inner.sort();
        let (a, b) = (-8001.0 / 8.0, 8001.0 / 8.0);
        let inner: Vec<f64> = inner.iter().map(|k| f64::from(*k) / 8.0).collect();
        let kv = KnotVector::clamped_with_interior(&inner, n, a, b);
        prop_assume!(kv.is_ok()); // a knot repeated more than n + 1 times
        let kv = kv.unwrap();
        let t = kv.knots();
        let g = kv.greville();
        prop_assert_eq!(g.len(), kv.control_count());
        for (i, gi) in g.iter().enumerate() {
            let w = if n == 0 { &t[i..=i + 1] } else { &t[i + 1..=i + n] };
            let exact = w.iter().sum::<f64>() / w.len() as f64;
            prop_assert_eq!(*gi, exact, "abscissa {}", i);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    /// The cubic not-a-knot interpolant on its own five-diagonal band is the
    /// one of the general collocation solve.
    #[test]
    fn cubic_not_a_knot_band_matches_the_general_solve(
        gaps in prop::collection::vec(0.01..2.0f64, 4..40),
        ys in prop::collection::vec(-5.0..5.0f64, 40),
    ) {
        use casteljau::curve::bspline::{interpolate_not_a_knot, not_a_knot_knots};
        let x: Vec<f64> = gaps.iter().scan(0.0, |s, g| { *s += g; Some(*s) }).collect();
        let y: Vec<DVec2> = (0..x.len()).map(|i| DVec2::new(ys[i], ys[(i + 7) % 40])).collect();
        let fast = interpolate_not_a_knot(&y, &x, 3).unwrap();
        let general = interpolate(&y, &x, 3, Some(not_a_knot_knots(&x, 3).unwrap())).unwrap();
        prop_assert_eq!(fast.knots(), general.knots());
        let scale = fast.points().iter().chain(general.points()).map(|p| p.length()).fold(1.0, f64::max);
        for (a, b) in fast.points().iter().zip(general.points()) {
            prop_assert!((*a - *b).length() <= 1e-9 * scale, "{a} vs {b}");
        }
        for (xi, yi) in x.iter().zip(&y) {
            prop_assert!((fast.eval(*xi) - *yi).length() <= 1e-9 * scale);
        }
    }
}
