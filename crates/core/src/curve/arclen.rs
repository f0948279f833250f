//! Arc length and its inverse (lecture §6.1, eq. 6.1-6.2, Thm. 6.1): adaptive
//! Gauss-Legendre quadrature of the speed `‖F'‖`, Newton's method with
//! bisection for the inverse, and their piecewise forms, which integrate
//! each Bézier piece on its own so that kinks at the joins cost nothing.

use alloc::vec::Vec;

use crate::curve::{ParamCurveBezier, ParamCurveDeriv};
use crate::error::{Error, Result};
use crate::vector::{Vector, check_scalar};

/// 8-point Gauss-Legendre nodes on [−1, 1] (positive half) and weights.
const GL_X: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const GL_W: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

fn speed<C: ParamCurveDeriv + ?Sized>(c: &C, u: f64) -> f64 {
    c.deriv(u, 1).norm()
}

fn gauss<C: ParamCurveDeriv + ?Sized>(c: &C, a: f64, b: f64) -> f64 {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut s = 0.0;
    for (x, w) in GL_X.iter().zip(GL_W) {
        s += w * (speed(c, m - h * x) + speed(c, m + h * x));
    }
    s * h
}

fn adaptive<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    a: f64,
    b: f64,
    whole: f64,
    tol: f64,
    floor: f64,
    depth: usize,
) -> Result<f64> {
    let mut budget = MAX_PANELS;
    adaptive_within(c, a, b, whole, None, tol, floor, depth, &mut budget)
}

/// The most panels one integral is split into (2^12, 2^17 evaluations of
/// the speed): a speed that keeps every panel from converging (a pole just
/// outside the interval, from extreme weights, or rounding noise far
/// outside a high-degree curve's domain) gives
/// [`Error::ToleranceTooSmall`] instead of a tree of 2^40 panels. A few
/// spikes, each followed down 40 levels, take some hundreds.
const MAX_PANELS: usize = 1 << 12;

#[allow(clippy::too_many_arguments)]
fn adaptive_within<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    a: f64,
    b: f64,
    whole: f64,
    halves: Option<[f64; 2]>,
    tol: f64,
    floor: f64,
    depth: usize,
    budget: &mut usize,
) -> Result<f64> {
    if *budget == 0 {
        return Err(Error::ToleranceTooSmall { value: tol });
    }
    *budget -= 1;
    let m = 0.5 * (a + b);
    // the halves' rules, unless the parent already ran them as its quarters
    let [l, r] = halves.unwrap_or_else(|| [gauss(c, a, m), gauss(c, m, b)]);
    if !(l + r).is_finite() {
        return Err(Error::NumericOverflow { what: "arc length" });
    }
    // The chord is a lower bound: halves that agree below it have missed
    // a burst of speed between the nodes (a rational curve with extreme
    // weights), so the panel is split further.
    let (fa, fb) = (c.eval(a), c.eval(b));
    let chord = (fb * 0.5 - fa * 0.5).norm() * 2.0;
    // On a straight panel the quadrature and the chord differ by rounding
    // alone: relative, and that of the two points the chord joins.
    let rounding = 4.0 * f64::EPSILON * (fa.max_abs() + fb.max_abs());
    let above_chord = l + r >= chord * (1.0 - 1e-9) - rounding - tol.max(floor);
    if m <= a || m >= b {
        return Ok((l + r).max(chord));
    }
    let mut quarters = None;
    if above_chord && (l + r - whole).abs() <= tol.max(floor) {
        // Two estimates can agree by chance near a speed that almost
        // vanishes (a complex zero close to the panel), both off alike:
        // the quarters must agree with the halves too.
        let (q1, q3) = (0.5 * (a + m), 0.5 * (m + b));
        let q = [
            gauss(c, a, q1),
            gauss(c, q1, m),
            gauss(c, m, q3),
            gauss(c, q3, b),
        ];
        let sum = q[0] + q[1] + q[2] + q[3];
        if (sum - (l + r)).abs() <= tol.max(floor) {
            return Ok(sum);
        }
        quarters = Some(q);
    }
    if depth == 0 {
        return Err(Error::ToleranceTooSmall { value: tol });
    }
    let half = 0.5 * tol;
    let (left, right) = match quarters {
        Some(q) => (Some([q[0], q[1]]), Some([q[2], q[3]])),
        None => (None, None),
    };
    Ok(
        adaptive_within(c, a, m, l, left, half, floor, depth - 1, budget)?
            + adaptive_within(c, m, b, r, right, half, floor, depth - 1, budget)?,
    )
}

/// The arc length `∫_a^b ‖F'(u)‖ du` (lecture eq. 6.1, Thm. 6.1) to the
/// absolute accuracy `tol`, by adaptive 8-point Gauss-Legendre quadrature
/// (a panel is accepted when its two halves agree with it, and its four
/// quarters with its halves, to the panel's share of `tol`). `a > b` gives
/// the negative length. Tolerances below the
/// rounding of the length (`4ε·L`) are raised to it.
///
/// The speed is integrated as one smooth function: a corner inside
/// `[a, b]` (a join of a piecewise curve where the speed jumps) keeps the
/// panel around it from converging, whatever `tol`, and ends in
/// [`Error::ToleranceTooSmall`]. For the curve types of this crate the
/// methods of [`crate::curve::ParamCurveArclen`] (`arclen_between`,
/// `inv_arclen`, `arclen_samples`) integrate piece by piece instead.
///
/// ```
/// use casteljau::curve::{conic::circular_arc, arclen::arc_length};
/// use glam::DVec2;
/// let q = circular_arc(DVec2::ZERO, 2.0, 0.0, 1.0)?; // 1 radian of radius 2
/// assert!((arc_length(&q, 0.0, 1.0, 1e-13)? - 2.0).abs() < 1e-13);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`] for bad bounds; [`Error::InvalidTolerance`];
/// [`Error::ToleranceTooSmall`] if 40 levels of halving, or 2^12 panels, do
/// not reach `tol`;
/// [`Error::NumericOverflow`] if the speed is not finite on `[a, b]`.
pub fn arc_length<C: ParamCurveDeriv + ?Sized>(c: &C, a: f64, b: f64, tol: f64) -> Result<f64> {
    check_scalar("start", a)?;
    check_scalar("end", b)?;
    crate::vector::check_tolerance(tol)?;
    if a == b {
        return Ok(0.0);
    }
    if a > b {
        return Ok(-arc_length(c, b, a, tol)?);
    }
    integrate(c, a, b, tol, 0.0)
}

/// [`arc_length`] for `a < b` (checked) with a floor under the accuracy of
/// every panel: no panel can do better than the rounding of the length it
/// belongs to.
fn integrate<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    a: f64,
    b: f64,
    tol: f64,
    floor: f64,
) -> Result<f64> {
    let whole = gauss(c, a, b);
    let floor = floor.max(4.0 * f64::EPSILON * whole.abs());
    adaptive(c, a, b, whole, tol, floor, 40)
}

/// The parameter `u` with `arc_length(a, u) = s` for `0 ≤ s ≤ L(a, b)`
/// (the inverse of lecture eq. 6.2's `Φ`), by Newton's method on
/// `Φ(u) − s` safeguarded by bisection, to `tol` in length.
///
/// ```
/// use casteljau::BezierCurve;
/// use casteljau::curve::arclen::{arc_length, param_at_length};
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::X * 4.0])?;
/// let half = arc_length(&c, 0.0, 1.0, 1e-12)? / 2.0;
/// let u = param_at_length(&c, 0.0, 1.0, half, 1e-12)?;
/// assert!((arc_length(&c, 0.0, u, 1e-12)? - half).abs() < 1e-10);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`arc_length`]; [`Error::ParameterOutOfRange`] for `s` outside `[0, L]`.
pub fn param_at_length<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    a: f64,
    b: f64,
    s: f64,
    tol: f64,
) -> Result<f64> {
    check_scalar("length", s)?;
    let total = arc_length(c, a, b, tol)?;
    if !(s >= -tol && s <= total + tol) {
        return Err(Error::ParameterOutOfRange {
            what: "arc length",
            value: s,
        });
    }
    solve_length(c, a, b, s, total, tol)
}

fn solve_length<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    a: f64,
    b: f64,
    s: f64,
    total: f64,
    tol: f64,
) -> Result<f64> {
    let mut budget = 4 * MAX_PANELS;
    let ends = [(a, Known::start()), (b, Known::end(total))];
    Ok(search(c, ends, s, total, tol, 0.1 * tol, &mut budget)?.0)
}

/// The length from the start to a parameter, and the error allowance the
/// pieces it was summed from have spent.
#[derive(Clone, Copy)]
struct Known {
    length: f64,
    spent: f64,
}

impl Known {
    fn start() -> Self {
        Known {
            length: 0.0,
            spent: 0.0,
        }
    }
    fn end(total: f64) -> Self {
        Known {
            length: total,
            spent: 0.0,
        }
    }
}

/// The parameter `u` in the bracket `[lo, hi]`, whose lengths are known,
/// where the length reaches `s`, with the length found there. Newton's
/// method safeguarded by bisection; each step integrates only from the
/// nearer end of the bracket, so that the whole search costs about one
/// integral, not one per step. Each new piece is integrated to half of
/// what its end has left of `allowance`, so that no sum strays by more
/// than that (and rounding); every piece draws on `budget`.
fn search<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    [(mut lo, mut at_lo), (mut hi, mut at_hi)]: [(f64, Known); 2],
    s: f64,
    total: f64,
    tol: f64,
    allowance: f64,
    budget: &mut usize,
) -> Result<(f64, Known)> {
    // A curve of zero length (all points equal) reaches every length at its start.
    if s <= at_lo.length || total.is_nan() || total <= 0.0 {
        return Ok((lo, at_lo));
    }
    let (a, b) = (lo, hi);
    let floor = 4.0 * f64::EPSILON * total;
    let piece = |x: f64, y: f64, from: Known, budget: &mut usize| -> Result<Known> {
        let t = 0.5 * (allowance - from.spent);
        let len = if x < y {
            adaptive_within(c, x, y, gauss(c, x, y), None, t, floor, 40, budget)?
        } else {
            0.0
        };
        Ok(Known {
            length: len,
            spent: from.spent + t,
        })
    };
    let span = (at_hi.length - at_lo.length).max(f64::MIN_POSITIVE);
    let mut u = lo + (hi - lo) * ((s - at_lo.length) / span).clamp(0.0, 1.0);
    for _ in 0..100 {
        let here = if u - lo <= hi - u {
            let p = piece(lo, u, at_lo, budget)?;
            Known {
                length: at_lo.length + p.length,
                spent: p.spent,
            }
        } else {
            let p = piece(u, hi, at_hi, budget)?;
            Known {
                length: at_hi.length - p.length,
                spent: p.spent,
            }
        };
        let f = here.length - s;
        if f.abs() <= tol {
            return Ok((u, here));
        }
        if f > 0.0 {
            (hi, at_hi) = (u, here);
        } else {
            (lo, at_lo) = (u, here);
        }
        if hi - lo <= f64::EPSILON * (a.abs() + b.abs()) {
            // the bracket has closed on the parameter just measured
            return Ok((u, here));
        }
        let v = speed(c, u);
        let newton = u - f / v;
        u = if v > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
    }
    // after 100 steps: the end of the bracket below the length
    Ok((lo, at_lo))
}

/// `count ≥ 2` parameters at equal arc-length steps from `a` to `b`
/// (arc-length-uniform sampling; the ends are exact). Integrates across
/// corners as [`arc_length`] does; see
/// [`ParamCurveArclen::arclen_samples`](crate::curve::ParamCurveArclen::arclen_samples)
/// for piecewise curves.
///
/// ```
/// use casteljau::curve::{conic::circular_arc, arclen::sample_by_arc_length};
/// use glam::DVec2;
/// let q = circular_arc(DVec2::ZERO, 1.0, 0.0, 1.5)?;
/// let u = sample_by_arc_length(&q, 0.0, 1.0, 4, 1e-12)?;
/// let angles: Vec<f64> = u.iter().map(|&t| { let p = q.eval(t); p.y.atan2(p.x) }).collect();
/// assert!((angles[1] - 0.5).abs() < 1e-9 && (angles[2] - 1.0).abs() < 1e-9);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`arc_length`]; [`Error::TooShort`] for `count < 2`; [`Error::TooLarge`]
/// above [`MAX_SAMPLES`](crate::curve::MAX_SAMPLES).
pub fn sample_by_arc_length<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    a: f64,
    b: f64,
    count: usize,
    tol: f64,
) -> Result<Vec<f64>> {
    crate::curve::check_sample_count(count)?;
    let total = arc_length(c, a, b, tol)?;
    let mut out = crate::vector::try_vec("samples", count, a)?;
    // Each sample's search starts from the one before, whose length it
    // knows, so that the samples cost about one integral in all. The chain
    // of pieces to sample k may spend k/(count − 1) of a tenth of `tol`.
    let mut budget = (4 * MAX_PANELS).saturating_add(16 * count);
    let mut from = (a, Known::start());
    for (k, o) in out.iter_mut().enumerate().skip(1) {
        *o = if k == count - 1 {
            b
        } else {
            let share = k as f64 / (count - 1) as f64;
            let s = total * share;
            let ends = [from, (b, Known::end(total))];
            let (u, at) = search(c, ends, s, total, tol, 0.1 * tol * share, &mut budget)?;
            from = (u, at);
            u
        };
    }
    Ok(out)
}

/// The stretches `(lo, hi, estimate)` of `[a, b]` (`a < b`) between the
/// ends of the Bézier pieces of `c`, each with its Gauss estimate of the
/// length, and the accuracy no stretch can beat: the rounding `4ε Σ|L_i|`
/// of the whole length.
fn stretches<C: ParamCurveBezier + ?Sized>(c: &C, a: f64, b: f64) -> (Vec<(f64, f64, f64)>, f64) {
    let mut cuts = Vec::new();
    c.for_each_piece(&mut |p| {
        let e = p.domain().end();
        if e > a && e < b {
            cuts.push(e);
        }
    });
    cuts.push(b);
    let mut lo = a;
    let mut out = Vec::with_capacity(cuts.len());
    for hi in cuts {
        out.push((lo, hi, gauss(c, lo, hi)));
        lo = hi;
    }
    let floor = 4.0 * f64::EPSILON * out.iter().map(|s| s.2.abs()).sum::<f64>();
    (out, floor)
}

/// The length of one stretch to its share of `tol` by parameter length
/// (`span` the whole parameter length), never below `floor`.
fn stretch_length<C: ParamCurveDeriv + ?Sized>(
    c: &C,
    (lo, hi, estimate): (f64, f64, f64),
    span: f64,
    tol: f64,
    floor: f64,
) -> Result<f64> {
    let share = tol * ((hi - lo) / span);
    adaptive(c, lo, hi, estimate, share.max(floor), floor, 40)
}

/// [`arc_length`] summed over the Bézier pieces of `c` between `a` and `b`,
/// each piece given its share of `tol` by its parameter length.
///
/// # Errors
/// As [`arc_length`].
pub(crate) fn piecewise_length<C: ParamCurveBezier + ?Sized>(
    c: &C,
    a: f64,
    b: f64,
    tol: f64,
) -> Result<f64> {
    check_scalar("start", a)?;
    check_scalar("end", b)?;
    crate::vector::check_tolerance(tol)?;
    if a > b {
        return Ok(-piecewise_length(c, b, a, tol)?);
    }
    if a == b {
        return Ok(0.0);
    }
    let (parts, floor) = stretches(c, a, b);
    let mut total = 0.0;
    for part in parts {
        total += stretch_length(c, part, b - a, tol, floor)?;
    }
    Ok(total)
}

/// The parameter where the length from the start of the domain reaches `s`:
/// the piece holding it is found from the lengths of the pieces, then
/// [`param_at_length`] solves on that piece alone.
///
/// # Errors
/// As [`param_at_length`].
pub(crate) fn piecewise_param_at_length<C: ParamCurveBezier + ?Sized>(
    c: &C,
    s: f64,
    tol: f64,
) -> Result<f64> {
    check_scalar("length", s)?;
    crate::vector::check_tolerance(tol)?;
    let d = c.domain();
    let (parts, floor) = stretches(c, d.start(), d.end());
    let count = parts.len();
    let mut before = 0.0;
    for (i, part) in parts.into_iter().enumerate() {
        let (lo, hi, _) = part;
        let len = stretch_length(c, part, d.len(), tol, floor)?;
        if s <= before + len || i + 1 == count {
            let local = (s - before).clamp(0.0, len.max(0.0));
            if !(s >= -tol && s <= before + len + tol) {
                return Err(Error::ParameterOutOfRange {
                    what: "arc length",
                    value: s,
                });
            }
            return param_at_length(c, lo, hi, local, tol);
        }
        before += len;
    }
    Err(Error::ParameterOutOfRange {
        what: "arc length",
        value: s,
    })
}

/// `count ≥ 2` parameters at equal arc-length steps over the domain of `c`,
/// the ends exact: [`sample_by_arc_length`] on the Bézier pieces of `c`.
/// The length of each piece is found to its share of `tol`, so that a
/// corner at a join costs nothing; then each sample is searched for on its
/// piece alone, from the sample before it when that lies on the same piece.
///
/// # Errors
/// As [`sample_by_arc_length`].
pub(crate) fn piecewise_samples<C: ParamCurveBezier + ?Sized>(
    c: &C,
    count: usize,
    tol: f64,
) -> Result<Vec<f64>> {
    crate::curve::check_sample_count(count)?;
    crate::vector::check_tolerance(tol)?;
    let d = c.domain();
    let (parts, floor) = stretches(c, d.start(), d.end());
    let mut lengths = Vec::with_capacity(parts.len());
    for &part in &parts {
        lengths.push(stretch_length(c, part, d.len(), tol, floor)?);
    }
    let total: f64 = lengths.iter().sum();
    let mut out = crate::vector::try_vec("samples", count, d.start())?;
    out[count - 1] = d.end();
    let mut budget = (4 * MAX_PANELS).saturating_add(16 * count);
    // the piece of the last sample, the length before it, and where on it
    // the last sample lies
    let (mut i, mut before) = (0, 0.0);
    let mut from = (parts[0].0, Known::start());
    for (k, o) in out.iter_mut().enumerate().take(count - 1).skip(1) {
        let s = total * (k as f64 / (count - 1) as f64);
        while i + 1 < parts.len() && s > before + lengths[i] {
            before += lengths[i];
            i += 1;
            from = (parts[i].0, Known::start());
        }
        let len = lengths[i];
        let ends = [from, (parts[i].1, Known::end(len))];
        let local = (s - before).clamp(0.0, len);
        // the chain along this piece may spend a tenth of `tol`, in shares
        // that grow with the samples (as in `sample_by_arc_length`)
        let share = (local / len).max(1.0 / (count - 1) as f64).min(1.0);
        let (u, at) = search(c, ends, local, len, tol, 0.1 * tol * share, &mut budget)?;
        from = (u, at);
        *o = u;
    }
    Ok(out)
}
