//! The capability traits on every curve type: Bézier pieces, derivatives,
//! flattening, nearest points, arc length and bounds, checked against
//! dense sampling of each curve, and their bad input.

use casteljau::curve::bounds::hull;
use casteljau::curve::conic::circle;
use casteljau::glam::DVec2;
use casteljau::prelude::*;
use casteljau::{
    BSplineCurve, BezierCurve, BezierSpline, Error, Interval, KnotVector, NurbsCurve,
    RationalBezierCurve, RationalBezierSpline,
};
use proptest::prelude::*;

/// A planar curve of any type.
#[derive(Clone, Debug)]
enum AnyCurve {
    Bezier(BezierCurve<DVec2>),
    BSpline(BSplineCurve<DVec2>),
    Rational(RationalBezierCurve<DVec2>),
    Nurbs(NurbsCurve<DVec2>),
    Spline(BezierSpline<DVec2>),
    RationalSpline(RationalBezierSpline<DVec2>),
}

/// `ParamCurveSplit` (not object safe: it returns `Self`) applied to any type,
/// the results as trait objects.
type Parts = (Box<dyn Curve<Point = DVec2>>, Box<dyn Curve<Point = DVec2>>);

fn boxed<C: Curve<Point = DVec2> + 'static>(c: C) -> Box<dyn Curve<Point = DVec2>> {
    Box::new(c)
}

fn split_any<C: ParamCurveSplit + Curve<Point = DVec2> + 'static>(
    c: &C,
    t: f64,
) -> Result<Parts, Error> {
    let (a, b) = ParamCurveSplit::split(c, t)?;
    Ok((boxed(a), boxed(b)))
}

fn reverse_any<C: ParamCurveSplit + Curve<Point = DVec2> + 'static>(
    c: &C,
) -> Result<Box<dyn Curve<Point = DVec2>>, Error> {
    Ok(boxed(ParamCurveSplit::reverse(c)?))
}

fn moved_any<C: ParamCurveSplit + Curve<Point = DVec2> + 'static>(
    c: &C,
    to: Interval,
) -> Result<Box<dyn Curve<Point = DVec2>>, Error> {
    Ok(boxed(ParamCurveSplit::with_domain(c, to)?))
}

impl AnyCurve {
    fn split(&self, t: f64) -> Result<Parts, Error> {
        match self {
            AnyCurve::Bezier(c) => split_any(c, t),
            AnyCurve::BSpline(c) => split_any(c, t),
            AnyCurve::Rational(c) => split_any(c, t),
            AnyCurve::Nurbs(c) => split_any(c, t),
            AnyCurve::Spline(c) => split_any(c, t),
            AnyCurve::RationalSpline(c) => split_any(c, t),
        }
    }

    fn reverse(&self) -> Result<Box<dyn Curve<Point = DVec2>>, Error> {
        match self {
            AnyCurve::Bezier(c) => reverse_any(c),
            AnyCurve::BSpline(c) => reverse_any(c),
            AnyCurve::Rational(c) => reverse_any(c),
            AnyCurve::Nurbs(c) => reverse_any(c),
            AnyCurve::Spline(c) => reverse_any(c),
            AnyCurve::RationalSpline(c) => reverse_any(c),
        }
    }

    fn with_domain(&self, to: Interval) -> Result<Box<dyn Curve<Point = DVec2>>, Error> {
        match self {
            AnyCurve::Bezier(c) => moved_any(c, to),
            AnyCurve::BSpline(c) => moved_any(c, to),
            AnyCurve::Rational(c) => moved_any(c, to),
            AnyCurve::Nurbs(c) => moved_any(c, to),
            AnyCurve::Spline(c) => moved_any(c, to),
            AnyCurve::RationalSpline(c) => moved_any(c, to),
        }
    }

    fn get(&self) -> &dyn Curve<Point = DVec2> {
        match self {
            AnyCurve::Bezier(c) => c,
            AnyCurve::BSpline(c) => c,
            AnyCurve::Rational(c) => c,
            AnyCurve::Nurbs(c) => c,
            AnyCurve::Spline(c) => c,
            AnyCurve::RationalSpline(c) => c,
        }
    }
}

fn pt() -> impl Strategy<Value = DVec2> {
    (-10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}

fn knots(count: usize, degree: usize, gaps: &[f64], clamped: bool) -> KnotVector {
    let mut t = Vec::new();
    let mut x = 0.0;
    for (i, g) in gaps.iter().take(count + degree + 1).enumerate() {
        t.push(x);
        let end = clamped && (i < degree || i >= count);
        if !end {
            x += g;
        }
    }
    KnotVector::new(t, degree).unwrap()
}

/// Geometric flattening meets its tolerance up to rounding.
const GEOMETRIC_SLACK: f64 = 1.0 + 1e-9;

fn any_curve() -> impl Strategy<Value = AnyCurve> {
    let bezier =
        (prop::collection::vec(pt(), 2..7), -2.0..2.0f64, 0.5..3.0f64).prop_map(|(p, a, len)| {
            AnyCurve::Bezier(
                BezierCurve::with_interval(p, Interval::new(a, a + len).unwrap()).unwrap(),
            )
        });
    let bspline = (1usize..5, 6usize..12, any::<bool>()).prop_flat_map(|(n, m, clamped)| {
        (
            prop::collection::vec(pt(), m),
            prop::collection::vec(0.2..2.0f64, m + n + 1),
        )
            .prop_map(move |(p, g)| {
                AnyCurve::BSpline(BSplineCurve::new(knots(m, n, &g, clamped), p).unwrap())
            })
    });
    let rational = (2usize..6).prop_flat_map(|k| {
        (
            prop::collection::vec(pt(), k),
            prop::collection::vec(0.2..5.0f64, k),
        )
            .prop_map(|(p, w)| AnyCurve::Rational(RationalBezierCurve::new(p, w).unwrap()))
    });
    let nurbs = (1usize..4, 5usize..10).prop_flat_map(|(n, m)| {
        (
            prop::collection::vec(pt(), m),
            prop::collection::vec(0.2..5.0f64, m),
            prop::collection::vec(0.2..2.0f64, m + n + 1),
        )
            .prop_map(move |(p, w, g)| {
                AnyCurve::Nurbs(NurbsCurve::new(knots(m, n, &g, true), p, w).unwrap())
            })
    });
    let spline = (1usize..4, 1usize..4).prop_flat_map(|(n, segs)| {
        (
            prop::collection::vec(pt(), n * segs + 1),
            prop::collection::vec(0.2..2.0f64, segs),
        )
            .prop_map(move |(p, g)| {
                let mut b = vec![0.0];
                for x in &g {
                    b.push(b[b.len() - 1] + x);
                }
                AnyCurve::Spline(BezierSpline::from_joined_points(&p, n, &b).unwrap())
            })
    });
    let rational_spline =
        (0.3..4.0f64, pt()).prop_map(|(r, c)| AnyCurve::RationalSpline(circle(c, r, 5).unwrap()));
    prop_oneof![bezier, bspline, rational, nurbs, spline, rational_spline]
}

/// The size of the curve's control data (for relative tolerances).
fn scale(c: &dyn Curve<Point = DVec2>) -> f64 {
    let b = c.control_box();
    1.0 + b.min.abs().max_element().max(b.max.abs().max_element())
}

fn params(d: Interval, count: usize) -> Vec<f64> {
    (0..=count)
        .map(|k| d.global(k as f64 / count as f64))
        .collect()
}

fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let s = if d.length_squared() > 0.0 {
        ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * s)).length()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn pieces_cover_the_domain_and_reproduce_the_curve(a in any_curve()) {
        let c = a.get();
        let pieces = c.pieces();
        prop_assert!(!pieces.is_empty());
        let d = c.domain();
        prop_assert_eq!(pieces[0].domain().start(), d.start());
        prop_assert_eq!(pieces[pieces.len() - 1].domain().end(), d.end());
        for w in pieces.windows(2) {
            prop_assert_eq!(w[0].domain().end(), w[1].domain().start());
        }
        let s = scale(c);
        for p in &pieces {
            for k in 0..=8 {
                let x = k as f64 / 8.0;
                let u = p.domain().global(x);
                let (got, want) = (p.eval_local(x), c.eval(u));
                prop_assert!((got - want).length() <= 1e-11 * s, "{:?} vs {:?} at {}", got, want, u);
            }
        }
    }

    #[test]
    fn derivs_agree_with_deriv(a in any_curve(), x in 0.0..1.0f64) {
        let c = a.get();
        let u = c.domain().global(x);
        let mut d = [DVec2::ZERO; 4];
        c.derivs(u, &mut d);
        prop_assert_eq!(d[0], c.eval(u));
        for (k, dk) in d.iter().enumerate() {
            let want = c.deriv(u, k);
            prop_assert!((*dk - want).length() <= 1e-9 * (1.0 + want.length()), "order {}: {:?} vs {:?}", k, dk, want);
        }
        // the first derivative is the limit of difference quotients
        let h = 1e-6 * c.domain().len();
        let v = if x < 0.5 { (c.eval(u + h) - c.eval(u)) / h } else { (c.eval(u) - c.eval(u - h)) / h };
        prop_assert!((v - d[1]).length() <= 1e-3 * (1.0 + d[1].length() + d[2].length() * h));
    }

    #[test]
    fn flattening_stays_within_its_tolerance(a in any_curve(), e in -5.0..-1.0f64) {
        let c = a.get();
        let tol = 10f64.powf(e) * scale(c);
        let mut v: Vec<(f64, DVec2)> = Vec::new();
        c.flatten_with(tol, &mut |u, p| v.push((u, p))).unwrap();
        let d = c.domain();
        prop_assert!(v.len() >= 2);
        prop_assert_eq!(v[0].0, d.start());
        prop_assert_eq!(v[v.len() - 1].0, d.end());
        prop_assert!((v[0].1 - c.eval(d.start())).length() <= 1e-12 * scale(c));
        prop_assert!((v[v.len() - 1].1 - c.eval(d.end())).length() <= 1e-12 * scale(c));
        for w in v.windows(2) {
            let ((u0, p0), (u1, p1)) = (w[0], w[1]);
            prop_assert!(u1 > u0);
            for k in 1..16 {
                let u = u0 + (u1 - u0) * k as f64 / 16.0;
                let dist = distance_to_segment(c.eval(u), p0, p1);
                prop_assert!(dist <= tol * (1.0 + 1e-9), "{} > {} at {}", dist, tol, u);
            }
        }
        prop_assert_eq!(c.flatten(tol).unwrap().len(), v.len());
    }

    #[test]
    fn geometric_flattening_stays_within_its_tolerance(a in any_curve(), e in -5.0..-1.0f64) {
        let c = a.get();
        let tol = 10f64.powf(e) * scale(c);
        let mut v: Vec<(f64, DVec2)> = Vec::new();
        c.flatten_geometric_with(tol, &mut |u, p| v.push((u, p))).unwrap();
        let d = c.domain();
        prop_assert!(v.len() >= 2);
        prop_assert_eq!(v[0].0, d.start());
        prop_assert_eq!(v[v.len() - 1].0, d.end());
        prop_assert!((v[v.len() - 1].1 - c.eval(d.end())).length() <= 1e-12 * scale(c));
        let mut worst = 0.0f64;
        for w in v.windows(2) {
            let ((u0, p0), (u1, p1)) = (w[0], w[1]);
            prop_assert!(u1 > u0);
            prop_assert!((p1 - c.eval(u1)).length() <= 1e-9 * scale(c));
            for k in 1..16 {
                let u = u0 + (u1 - u0) * k as f64 / 16.0;
                worst = worst.max(distance_to_segment(c.eval(u), p0, p1) / tol);
            }
        }
        prop_assert!(worst <= GEOMETRIC_SLACK, "deviation {} tol", worst);
        prop_assert_eq!(c.flatten_geometric(tol).unwrap().len(), v.len());
    }

    #[test]
    fn nearest_is_no_farther_than_any_sample(a in any_curve(), q in pt()) {
        let c = a.get();
        let n = c.nearest(q, 1e-12).unwrap();
        prop_assert!(c.domain().contains(n.param));
        prop_assert!((c.eval(n.param) - n.point).length() <= 1e-12 * scale(c));
        prop_assert!(((n.point - q).length() - n.distance).abs() <= 1e-12 * scale(c));
        let best = params(c.domain(), 4000)
            .into_iter()
            .map(|u| (c.eval(u) - q).length())
            .fold(f64::INFINITY, f64::min);
        prop_assert!(n.distance <= best + 1e-9 * scale(c), "{} > sampled {}", n.distance, best);
    }

    #[test]
    fn arc_length_lies_just_above_inscribed_polygons(a in any_curve()) {
        let c = a.get();
        let l = c.arclen(1e-10).unwrap();
        // an inscribed polygon through every break (where corners are)
        let mut us = params(c.domain(), 4096);
        us.extend(c.pieces().iter().map(|p| p.domain().end()));
        us.sort_by(f64::total_cmp);
        let pts: Vec<DVec2> = us.into_iter().map(|u| c.eval(u)).collect();
        let chords: f64 = pts.windows(2).map(|w| (w[1] - w[0]).length()).sum();
        prop_assert!(l >= chords - 1e-8 * scale(c), "{} < chords {}", l, chords);
        prop_assert!(l - chords <= 1e-3 * l + 1e-9, "{} vs chords {}", l, chords);
        // the inverse
        let d = c.domain();
        for frac in [0.0, 0.3, 0.71, 1.0] {
            let u = c.inv_arclen(frac * l, 1e-10).unwrap();
            prop_assert!(d.contains(u));
            let back = c.arclen_between(d.start(), u, 1e-11).unwrap();
            // to the accuracy asked: 1e-10 for the length found, as much
            // for the lengths of the pieces before it, 1e-11 for `back`
            let slack = 2.1e-10 + 16.0 * f64::EPSILON * l;
            prop_assert!((back - frac * l).abs() <= slack, "{} vs {}", back, frac * l);
        }
        prop_assert!((c.arclen_between(d.end(), d.start(), 1e-10).unwrap() + l).abs() <= 1e-9 * (1.0 + l));
        // equal steps of length on a smooth stretch (one piece: the plain
        // quadrature does not look for corners), each sample found from
        // the one before
        let p = c.pieces()[0].domain();
        let lp = c.arclen_between(p.start(), p.end(), 1e-11).unwrap();
        let us = casteljau::curve::arclen::sample_by_arc_length(c, p.start(), p.end(), 7, 1e-10).unwrap();
        prop_assert!(us.windows(2).all(|w| w[0] <= w[1]));
        for (k, u) in us.iter().enumerate() {
            let at = c.arclen_between(p.start(), *u, 1e-11).unwrap();
            let slack = 2.2e-10 + 16.0 * f64::EPSILON * lp;
            prop_assert!((at - lp * k as f64 / 6.0).abs() <= slack, "sample {}: {} of {}", k, at, lp);
        }
        // and over the whole domain, corners and all, piece by piece
        let us = c.arclen_samples(9, 1e-10).unwrap();
        prop_assert_eq!((us[0], us[8]), (d.start(), d.end()));
        prop_assert!(us.windows(2).all(|w| w[0] <= w[1]));
        for (k, u) in us.iter().enumerate() {
            let at = c.arclen_between(d.start(), *u, 1e-11).unwrap();
            let slack = 2.2e-10 + 16.0 * f64::EPSILON * l;
            prop_assert!((at - l * k as f64 / 8.0).abs() <= slack, "sample {}: {} of {}", k, at, l);
        }
    }

    #[test]
    fn the_tight_box_holds_the_curve_and_is_reached(a in any_curve()) {
        let c = a.get();
        let b = c.bounding_box().unwrap();
        let cb = c.control_box();
        let s = scale(c);
        prop_assert!(cb.contains(b.min, 1e-12 * s) && cb.contains(b.max, 1e-12 * s));
        // dense samples and every break (where corners are)
        let mut us = params(c.domain(), 20_000);
        us.extend(c.pieces().iter().map(|p| p.domain().end()));
        let pts: Vec<DVec2> = us.into_iter().map(|u| c.eval(u)).collect();
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for p in &pts {
            prop_assert!(b.contains(*p, 1e-10 * s), "{:?} outside {:?}", p, b);
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        let extent = (b.max - b.min).max_element();
        prop_assert!((lo - b.min).max_element() <= 1e-5 * extent + 1e-12 * s, "{:?} vs {:?}", lo, b.min);
        prop_assert!((b.max - hi).max_element() <= 1e-5 * extent + 1e-12 * s, "{:?} vs {:?}", hi, b.max);
        // the hull holds every sample
        let h = hull(c);
        if h.len() >= 3 {
            for p in pts.iter().step_by(97) {
                for i in 0..h.len() {
                    let (a, b) = (h[i], h[(i + 1) % h.len()]);
                    prop_assert!((b - a).perp_dot(*p - a) >= -1e-9 * s * (1.0 + (b - a).length()));
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn split_reverse_and_reparametrization_keep_the_point_set(a in any_curve(), x in 0.01..0.99f64, lo in -3.0..3.0f64, len in 0.1..5.0f64) {
        let c = a.get();
        let d = c.domain();
        let s = scale(c);
        let t = d.global(x);
        let (l, r) = a.split(t).unwrap();
        prop_assert_eq!(l.domain().start(), d.start());
        prop_assert_eq!(l.domain().end(), t);
        prop_assert_eq!(r.domain().start(), t);
        prop_assert_eq!(r.domain().end(), d.end());
        for k in 0..=20 {
            let u = d.global(k as f64 / 20.0);
            let part = if u <= t { &l } else { &r };
            prop_assert!((part.eval(u) - c.eval(u)).length() <= 1e-10 * s, "at {}: {:?} vs {:?}", u, part.eval(u), c.eval(u));
        }
        prop_assert!((l.eval(t) - r.eval(t)).length() <= 1e-10 * s);
        let rev = a.reverse().unwrap();
        prop_assert_eq!(rev.domain(), d);
        for k in 0..=20 {
            let u = d.global(k as f64 / 20.0);
            let back = rev.eval(d.start() + d.end() - u);
            prop_assert!((back - c.eval(u)).length() <= 1e-10 * s, "at {}: {:?} vs {:?}", u, back, c.eval(u));
        }
        let to = Interval::new(lo, lo + len).unwrap();
        let m = a.with_domain(to).unwrap();
        prop_assert_eq!(m.domain(), to);
        for k in 0..=20 {
            let x = k as f64 / 20.0;
            prop_assert!((m.eval(to.global(x)) - c.eval(d.global(x))).length() <= 1e-10 * s);
        }
        // at or outside the ends there is nothing to split
        for bad in [d.start(), d.end(), d.start() - 1.0, f64::NAN] {
            prop_assert!(a.split(bad).is_err());
        }
    }
}

#[test]
fn batch_evaluation_of_piecewise_curves_matches_single_evaluation() {
    let s = circle(DVec2::new(1.0, -1.0), 2.0, 5).unwrap();
    let d = s.domain();
    let mut u: Vec<f64> = (0..=997).map(|k| d.global(k as f64 / 997.0)).collect();
    u.extend([d.end() + 0.5, d.start() - 0.5, d.global(0.5), d.global(0.1)]); // unsorted and outside
    let mut out = vec![DVec2::ZERO; u.len()];
    s.eval_many(&u, &mut out).unwrap();
    for (p, &x) in out.iter().zip(&u) {
        assert_eq!(*p, s.eval(x));
    }
    assert!(matches!(
        s.eval_many(&u, &mut out[1..]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        s.eval_many(&[f64::NAN], &mut out[..1]),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn weights_and_points_are_edited_in_place() {
    let mut q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, 1.0, 1.0])
        .unwrap();
    let before = q.clone();
    assert!(matches!(
        q.set_weight(1, -3.0),
        Err(Error::VanishingDenominator { .. })
    ));
    assert!(matches!(
        q.set_weight(3, 1.0),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        q.set_weight(0, f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        q.set_point(0, DVec2::NAN),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(q, before);
    // w·b overflowing is refused and changes nothing
    q.set_point(1, DVec2::splat(f64::MAX)).unwrap();
    let big = q.clone();
    assert!(matches!(
        q.set_weight(1, 4.0),
        Err(Error::NumericOverflow { .. })
    ));
    assert_eq!(q, big);
    let mut q = before.clone();
    q.set_weight(1, 0.5f64.sqrt()).unwrap();
    let rebuilt = RationalBezierCurve::new(
        vec![DVec2::X, DVec2::ONE, DVec2::Y],
        vec![1.0, 0.5f64.sqrt(), 1.0],
    )
    .unwrap();
    assert_eq!(q, rebuilt);
    // NURBS: the same edits, and a refused one leaves the curve as it was
    let mut c = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    let c0 = c.clone();
    assert!(matches!(
        c.set_weight(1, -10.0),
        Err(Error::VanishingDenominator { .. })
    ));
    assert_eq!(c, c0);
    assert!(matches!(
        c.set_point(99, DVec2::ONE),
        Err(Error::IndexOutOfRange { .. })
    ));
    c.set_point(2, DVec2::new(0.0, 3.0)).unwrap();
    let rebuilt = NurbsCurve::new(
        c0.knots().clone(),
        c.points().to_vec(),
        c0.weights().to_vec(),
    )
    .unwrap();
    assert_eq!(c, rebuilt);
    // a B-spline point at the end of the range is taken, and the curve
    // stays finite inside its domain; a non-finite one is refused, the
    // curve kept
    let mut b = BSplineCurve::clamped_uniform(
        vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y, DVec2::ZERO],
        2,
    )
    .unwrap();
    let b0 = b.clone();
    assert!(matches!(
        b.set_point(2, DVec2::new(f64::INFINITY, 0.0)),
        Err(Error::NonFinite { .. })
    ));
    assert_eq!(b, b0);
    b.set_point(2, DVec2::splat(f64::MAX)).unwrap();
    let d = b.domain();
    assert!((0..=16).all(|k| b.eval(d.global(f64::from(k) / 16.0)).is_finite()));
}

#[test]
fn exact_values_on_the_circle() {
    // A unit NURBS circle: length 2π, tight box [−1, 1]², nearest points radial.
    let c = NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap();
    assert!((c.arclen(1e-13).unwrap() - std::f64::consts::TAU).abs() < 1e-12);
    let b = c.bounding_box().unwrap();
    assert!((b.min + DVec2::ONE).length() < 1e-14 && (b.max - DVec2::ONE).length() < 1e-14);
    let n = c.nearest(DVec2::new(-3.0, 4.0), 1e-12).unwrap();
    assert!((n.point - DVec2::new(-0.6, 0.8)).length() < 1e-12);
    assert!((n.distance - 4.0).abs() < 1e-12);
    // a quarter of the length is a quarter turn from (1, 0)
    let u = c.inv_arclen(std::f64::consts::FRAC_PI_2, 1e-12).unwrap();
    assert!((c.eval(u) - DVec2::Y).length() < 1e-10);
    // the four-arc circle spline as well
    let s = circle(DVec2::ZERO, 2.0, 4).unwrap();
    assert!((s.arclen(1e-12).unwrap() - 2.0 * std::f64::consts::TAU).abs() < 1e-11);
    assert!(
        s.flatten(1e-3)
            .unwrap()
            .iter()
            .all(|p| (p.length() - 2.0).abs() < 1e-12)
    );
}

#[test]
fn rational_pieces_with_mixed_weights_are_split_until_positive() {
    // Weights 1, −0.2, 1 keep the denominator 1 − 1.2·2t(1−t) > 0 on [0, 1]
    // (its minimum 0.4 at t = ½), but the middle weight is negative, so the
    // hull property does not hold until the pieces are split.
    let c = RationalBezierCurve::new(
        vec![DVec2::ZERO, DVec2::new(1.0, 3.0), DVec2::new(2.0, 0.0)],
        vec![1.0, -0.2, 1.0],
    )
    .unwrap();
    let line = c.flatten(1e-4).unwrap();
    for w in line.windows(2) {
        let m = (w[0] + w[1]) / 2.0;
        assert!(m.is_finite());
    }
    let b = c.bounding_box().unwrap();
    for k in 0..=1000 {
        assert!(b.contains(c.eval(k as f64 / 1000.0), 1e-12));
    }
    let n = c.nearest(DVec2::new(1.0, -2.0), 1e-12).unwrap();
    let best = (0..=10_000)
        .map(|k| (c.eval(k as f64 / 10_000.0) - DVec2::new(1.0, -2.0)).length())
        .fold(f64::INFINITY, f64::min);
    assert!(n.distance <= best + 1e-9);
}

fn every_type() -> Vec<AnyCurve> {
    let p = vec![
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, 2.0),
        DVec2::new(4.0, 0.0),
    ];
    vec![
        AnyCurve::Bezier(BezierCurve::new(p.clone()).unwrap()),
        AnyCurve::BSpline(BSplineCurve::clamped_uniform(p.clone(), 2).unwrap()),
        AnyCurve::Rational(RationalBezierCurve::new(p.clone(), vec![1.0, 2.0, 0.5, 1.0]).unwrap()),
        AnyCurve::Nurbs(NurbsCurve::circle(DVec2::ZERO, 1.0).unwrap()),
        AnyCurve::Spline(
            BezierSpline::from_joined_points(
                &[
                    p.clone(),
                    vec![
                        DVec2::new(5.0, -2.0),
                        DVec2::new(6.0, 1.0),
                        DVec2::new(8.0, 0.0),
                    ],
                ]
                .concat(),
                3,
                &[0.0, 1.0, 2.0],
            )
            .unwrap(),
        ),
        AnyCurve::RationalSpline(circle(DVec2::ZERO, 1.0, 3).unwrap()),
    ]
}

#[test]
fn polylines_flatten_exactly_at_any_tolerance() {
    let p = [DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0)];
    let s = BezierSpline::from_joined_points(&p, 1, &[0.0, 1.0, 2.0]).unwrap();
    assert_eq!(s.flatten(5e-324).unwrap(), p.to_vec());
    assert_eq!(s.flatten_geometric(5e-324).unwrap(), p.to_vec());
}

#[test]
fn bad_tolerances_and_points_are_refused_by_every_type() {
    for a in every_type() {
        let c = a.get();
        for tol in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(
                matches!(c.flatten(tol), Err(Error::InvalidTolerance { .. })),
                "{a:?}"
            );
            assert!(
                matches!(
                    c.flatten_geometric(tol),
                    Err(Error::InvalidTolerance { .. })
                ),
                "{a:?}"
            );
            assert!(matches!(
                c.nearest(DVec2::ONE, tol),
                Err(Error::InvalidTolerance { .. })
            ));
            assert!(matches!(c.arclen(tol), Err(Error::InvalidTolerance { .. })));
            assert!(matches!(
                c.inv_arclen(0.5, tol),
                Err(Error::InvalidTolerance { .. })
            ));
        }
        for q in [
            DVec2::NAN,
            DVec2::new(f64::INFINITY, 0.0),
            DVec2::new(0.0, f64::NEG_INFINITY),
        ] {
            assert!(
                matches!(c.nearest(q, 1e-9), Err(Error::NonFinite { .. })),
                "{a:?}"
            );
        }
        // tolerances far below the curve's resolution fail at once (no hang)
        for tol in [1e-300, 5e-324] {
            assert!(
                matches!(c.flatten(tol), Err(Error::ToleranceTooSmall { .. })),
                "{a:?}"
            );
            assert!(
                matches!(
                    c.flatten_geometric(tol),
                    Err(Error::ToleranceTooSmall { .. })
                ),
                "{a:?}"
            );
        }
        let l = c.arclen(1e-10).unwrap();
        for s in [-1.0, l + 1.0] {
            assert!(
                matches!(
                    c.inv_arclen(s, 1e-10),
                    Err(Error::ParameterOutOfRange { .. })
                ),
                "{a:?} {s}"
            );
        }
        for s in [f64::NAN, f64::INFINITY] {
            assert!(
                matches!(c.inv_arclen(s, 1e-10), Err(Error::NonFinite { .. })),
                "{a:?} {s}"
            );
        }
        let d = c.domain();
        assert!(matches!(
            c.arclen_between(f64::NAN, d.end(), 1e-10),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            c.arclen_between(d.start(), f64::INFINITY, 1e-10),
            Err(Error::NonFinite { .. })
        ));
        // derivatives at a non-finite parameter are not finite, never a panic
        let mut out = [DVec2::ZERO; 3];
        c.derivs(f64::NAN, &mut out);
        assert!(out.iter().all(|p| !p.is_finite()), "{a:?}: {out:?}");
        c.derivs(0.5, &mut []);
    }
}

#[test]
fn far_query_points_and_tiny_accuracies_terminate() {
    for a in every_type() {
        let c = a.get();
        for q in [
            DVec2::new(5e171, -3e171),
            DVec2::new(1e300, 1e300),
            DVec2::new(-1e-300, 0.0),
        ] {
            let n = c.nearest(q, 1e-300).unwrap();
            assert!(n.distance.is_finite(), "{a:?}");
            assert!(n.distance >= 0.99 * q.abs().max_element(), "{a:?}");
            assert!(c.domain().contains(n.param));
        }
    }
}

#[test]
fn degenerate_curves_have_defined_answers() {
    let p = DVec2::new(1.5, -2.0);
    let curves = vec![
        AnyCurve::Bezier(BezierCurve::new(vec![p; 4]).unwrap()),
        AnyCurve::Bezier(BezierCurve::new(vec![p]).unwrap()),
        AnyCurve::BSpline(BSplineCurve::clamped_uniform(vec![p; 5], 3).unwrap()),
        AnyCurve::Rational(RationalBezierCurve::new(vec![p; 3], vec![1.0, 3.0, 1.0]).unwrap()),
        AnyCurve::Nurbs(
            NurbsCurve::new(
                KnotVector::clamped(4, 2, 0.0, 1.0).unwrap(),
                vec![p; 4],
                vec![1.0, 2.0, 2.0, 1.0],
            )
            .unwrap(),
        ),
    ];
    for a in curves {
        let c = a.get();
        let line = c.flatten(1e-6).unwrap();
        assert!(
            line.len() >= 2 && line.iter().all(|q| (*q - p).length() < 1e-14),
            "{a:?}"
        );
        let n = c.nearest(DVec2::ZERO, 1e-12).unwrap();
        assert!((n.point - p).length() < 1e-14 && (n.distance - p.length()).abs() < 1e-14);
        assert!(c.arclen(1e-10).unwrap() < 1e-14, "{a:?}");
        let u = c.inv_arclen(0.0, 1e-10).unwrap();
        assert!(c.domain().contains(u), "{a:?}: {u}");
        let b = c.bounding_box().unwrap();
        assert!((b.min - p).length() < 1e-14 && (b.max - p).length() < 1e-14);
    }
}
