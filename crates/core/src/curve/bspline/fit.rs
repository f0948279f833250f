//! Interpolation and least-squares approximation with B-splines
//! (lecture §4.6, eqs. 4.16-4.17, Thm. 4.5; §4.6.2 cubic interpolation at
//! the knots; §4.6.3 approximation).

use alloc::vec::Vec;

use super::curve::BSplineCurve;
use super::knots::KnotVector;
use super::parametrize::{check_params, knots_by_averaging};
use crate::error::{Error, Result};
use crate::kernel::{basis_derivs_on_span, basis_on_span};
use crate::linalg::Banded;
use crate::vector::{Vector, check_finite, check_scalars};

/// End conditions of cubic interpolation at the knots (lecture §4.6.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CubicEnds<V: Vector> {
    /// Given end tangents `F'(x_0) = ξ_0`, `F'(x_{N−1}) = ξ_1` (lecture condition 1).
    /// scipy's `bc_type="clamped"` is `Tangents(0, 0)`.
    Tangents(V, V),
    /// `F''(x_0) = F''(x_{N−1}) = 0` (lecture condition 2; Example 1).
    Natural,
    /// The first and last interior knots are dropped, so the first two and the
    /// last two pieces are one cubic each (needs at least 4 points).
    NotAKnot,
    /// End tangents from the parabola through the first (last) three points
    /// (Bessel's end condition).
    Bessel,
    /// A closed C2 curve: `F'` and `F''` agree at both ends (lecture
    /// condition 3); the data must close, `c_0 = c_{N−1}`.
    Periodic,
}

/// Global interpolation (lecture §4.6.1, eq. 4.16): the B-spline with the
/// given knots (by default [`knots_by_averaging`]) with `F(x_k) = c_k`, from
/// the banded collocation system `A d = c`, `A_{ki} = N_i^n(x_k)`. The
/// Schoenberg-Whitney condition is checked first. O(N n²).
///
/// ```
/// use casteljau::curve::bspline::interpolate;
/// use glam::DVec2;
/// let c = [DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 3.0), DVec2::new(4.0, 0.0), DVec2::new(6.0, 1.0)];
/// let x = [0.0, 0.2, 0.5, 0.7, 1.0];
/// let s = interpolate(&c, &x, 3, None)?;
/// for (p, u) in c.iter().zip(x) { assert!((s.eval(u) - *p).length() < 1e-14); }
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`]; [`Error::NonFinite`]; [`Error::NotIncreasing`];
/// [`Error::InvalidDegree`]; [`Error::TooShort`];
/// [`Error::SchoenbergWhitney`]; [`Error::Singular`] for a singular system
/// or an interpolant that misses its data; [`Error::TooLarge`] above
/// [`MAX_INTERPOLATION_WORK`].
pub fn interpolate<V: Vector>(
    points: &[V],
    params: &[f64],
    degree: usize,
    knots: Option<KnotVector>,
) -> Result<BSplineCurve<V>> {
    let c = interpolate_solve(points, params, degree, knots)?;
    crate::curve::bspline::fit::meets_data(c, points, params)
}

fn interpolate_solve<V: Vector>(
    points: &[V],
    params: &[f64],
    degree: usize,
    knots: Option<KnotVector>,
) -> Result<BSplineCurve<V>> {
    check_data(points, params)?;
    check_params(params, degree)?;
    check_work(params.len(), degree)?;
    let knots = match knots {
        Some(k) => {
            if k.degree() != degree {
                return Err(Error::LengthMismatch {
                    what: "knot vector degree",
                    expected: degree,
                    got: k.degree(),
                });
            }
            k
        }
        None => knots_by_averaging(params, degree)?,
    };
    let n = degree;
    let m = knots.control_count();
    if params.len() != m {
        return Err(Error::LengthMismatch {
            what: "data parameters",
            expected: m,
            got: params.len(),
        });
    }
    // The collocation matrix is totally positive where Schoenberg-Whitney holds.
    let mut a = Banded::totally_positive(m, n, n)?;
    let mut row = alloc::vec![0.0; n + 1];
    for (k, &x) in params.iter().enumerate() {
        // The Schoenberg-Whitney condition, checked on the row itself: N_k(x_k) ≠ 0.
        let j = knots
            .basis(x, &mut row)
            .map_err(|_| Error::SchoenbergWhitney { index: k })?;
        if !(k + n >= j && k <= j && row[k + n - j] > 0.0) {
            return Err(Error::SchoenbergWhitney { index: k });
        }
        for (r, v) in row.iter().enumerate() {
            a.add(k, j - n + r, *v);
        }
    }
    let mut d = points.to_vec();
    a.solve(&mut d)?;
    BSplineCurve::new(knots, d)
}

/// Cubic interpolation at the knots (lecture §4.6.2): the C2 cubic with
/// `F(x_k) = c_k` whose interior knots are the data parameters, closed by
/// the chosen end conditions. Clamped knots make the system banded
/// (tridiagonal up to the end rows, lecture L2035); it is solved in O(N).
///
/// ```
/// use casteljau::curve::bspline::{interpolate_cubic, CubicEnds};
/// let x = [0.0, 1.0, 2.5, 3.0, 4.0];
/// let c = [0.0, 1.0, -1.0, 0.5, 2.0];
/// let s = interpolate_cubic(&c, &x, CubicEnds::Natural)?;
/// assert!(s.deriv(0.0, 2).abs() < 1e-12 && s.deriv(4.0, 2).abs() < 1e-12);
/// assert!((s.eval(2.5) + 1.0).abs() < 1e-14);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`interpolate`]; [`Error::TooShort`] for fewer than 2 points (4 for
/// `NotAKnot`, 3 for `Bessel` and `Periodic`); [`Error::Degenerate`] for
/// `Periodic` data that does not close.
pub fn interpolate_cubic<V: Vector>(
    points: &[V],
    params: &[f64],
    ends: CubicEnds<V>,
) -> Result<BSplineCurve<V>> {
    let c = interpolate_cubic_solve(points, params, ends)?;
    crate::curve::bspline::fit::meets_data(c, points, params)
}

fn interpolate_cubic_solve<V: Vector>(
    points: &[V],
    params: &[f64],
    ends: CubicEnds<V>,
) -> Result<BSplineCurve<V>> {
    check_data(points, params)?;
    let big_n = params.len();
    let need = match ends {
        CubicEnds::NotAKnot => 4,
        CubicEnds::Bessel | CubicEnds::Periodic => 3,
        _ => 2,
    };
    if big_n < need {
        return Err(Error::TooShort {
            what: "data points",
            needed: need,
            got: big_n,
        });
    }
    check_scalars("data parameters", params)?;
    if let Some(i) = params.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::NotIncreasing {
            what: "data parameters",
            index: i + 1,
        });
    }
    let (x0, x1) = (params[0], params[big_n - 1]);
    match ends {
        CubicEnds::NotAKnot => super::interp::interpolate_not_a_knot(points, params, 3),
        CubicEnds::Periodic => super::interp::interpolate_periodic(points, params, 3),
        CubicEnds::Tangents(..) | CubicEnds::Natural | CubicEnds::Bessel => {
            let (order, start, end) = match ends {
                CubicEnds::Tangents(a, b) => {
                    check_finite("end tangents", &[a, b])?;
                    (1, a, b)
                }
                CubicEnds::Bessel => (
                    1,
                    bessel(points, params, false),
                    bessel(points, params, true),
                ),
                _ => (2, V::zero(), V::zero()),
            };
            let knots = KnotVector::clamped_with_interior(&params[1..big_n - 1], 3, x0, x1)?;
            let m = big_n + 2;
            let t = knots.knots();
            let mut a = Banded::new(m, 3, 3)?;
            let mut rhs = Vec::with_capacity(m);
            let mut row = [0.0; 4];
            let (mut left, mut right) = ([0.0; 4], [0.0; 4]);
            let mut ders = [0.0; 12];
            // Rows: F(x_0), end condition at x_0, F(x_1..x_{N−2}), end condition at x_{N−1}, F(x_{N−1}).
            let mut r = 0;
            for (k, &x) in params.iter().enumerate() {
                let j = knots.span_clamped(x);
                if k == big_n - 1 {
                    basis_derivs_on_span(t, 3, j, x, order, &mut ders);
                    for q in 0..4 {
                        a.add(r, j - 3 + q, ders[order * 4 + q]);
                    }
                    rhs.push(end);
                    r += 1;
                }
                basis_on_span(t, 3, j, x, &mut row, &mut left, &mut right);
                for q in 0..4 {
                    a.add(r, j - 3 + q, row[q]);
                }
                rhs.push(points[k]);
                r += 1;
                if k == 0 {
                    basis_derivs_on_span(t, 3, j, x, order, &mut ders);
                    for q in 0..4 {
                        a.add(r, j - 3 + q, ders[order * 4 + q]);
                    }
                    rhs.push(start);
                    r += 1;
                }
            }
            a.solve(&mut rhs)?;
            BSplineCurve::new(knots, rhs)
        }
    }
}

/// The derivative at an end of the parabola through the three end points.
fn bessel<V: Vector>(c: &[V], x: &[f64], at_end: bool) -> V {
    let k = c.len();
    let (p, u) = if at_end {
        (
            [c[k - 1], c[k - 2], c[k - 3]],
            [x[k - 1], x[k - 2], x[k - 3]],
        )
    } else {
        ([c[0], c[1], c[2]], [x[0], x[1], x[2]])
    };
    // P(u) = p0 + a(u − u0) + b(u − u0)² through the three points has
    // P'(u0) = a = (d1 h2 − d2 h1)/(h2 − h1) with divided differences d1, d2.
    let (h1, h2) = (u[1] - u[0], u[2] - u[0]);
    let d1 = (p[1] - p[0]) / h1;
    let d2 = (p[2] - p[0]) / h2;
    (d1 * h2 - d2 * h1) / (h2 - h1)
}

/// Least-squares approximation with given knots (lecture §4.6.3, eq. 4.17):
/// minimizes `Σ w_k ‖F(x_k) − c_k‖²`, the solution of `AᵀWA d = AᵀW c`,
/// computed by a banded QR factorization of `W^{1/2} A` with Givens
/// rotations, row by row (better conditioned than forming the normal
/// equations). The solution is unique exactly when the columns of `A` are
/// independent; a rank-deficient system is an error. O(N n²).
///
/// **The weights multiply the squared residuals** (the lecture's `W`).
/// scipy's `make_lsq_spline(x, y, t, k, w)` minimizes `Σ (w_k ‖F(x_k) −
/// c_k‖)²` instead: pass the squares `w_k²` of scipy's weights to get its
/// spline (tested against scipy 1.17 at 1e-12).
///
/// ```
/// use casteljau::{KnotVector, curve::bspline::fit_least_squares};
/// let x: Vec<f64> = (0..50).map(|i| i as f64 / 49.0).collect();
/// let y: Vec<f64> = x.iter().map(|u| u * u * u - u).collect();
/// let t = KnotVector::clamped(6, 3, 0.0, 1.0)?;
/// let s = fit_least_squares(&y, &x, None, t)?;
/// assert!((s.eval(0.3) - (0.027 - 0.3)).abs() < 1e-13); // cubics are reproduced
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`]; [`Error::NonFinite`]; [`Error::ParameterOutOfRange`]
/// for parameters outside the domain or negative weights;
/// [`Error::Singular`] for a rank-deficient system.
pub fn fit_least_squares<V: Vector>(
    points: &[V],
    params: &[f64],
    weights: Option<&[f64]>,
    knots: KnotVector,
) -> Result<BSplineCurve<V>> {
    check_data(points, params)?;
    if let Some(w) = weights {
        if w.len() != points.len() {
            return Err(Error::LengthMismatch {
                what: "weights",
                expected: points.len(),
                got: w.len(),
            });
        }
        check_scalars("weights", w)?;
        if let Some(&bad) = w.iter().find(|v| **v < 0.0) {
            return Err(Error::ParameterOutOfRange {
                what: "weight",
                value: bad,
            });
        }
    }
    let n = knots.degree();
    let m = knots.control_count();
    let w = n + 1;
    // Banded QR by Givens rotations (no normal equations, whose condition
    // number is the square of A's): row r of R holds columns r..=r+n.
    let mut rr = crate::vector::try_vec("least-squares factor", m.saturating_mul(w), 0.0)?;
    let mut z = crate::vector::try_vec("least-squares right-hand side", m, V::zero())?;
    let mut h = alloc::vec![0.0; w];
    for (k, (&x, c)) in params.iter().zip(points).enumerate() {
        let j = knots.basis(x, &mut h)?;
        let sw = weights.map_or(1.0, |w| crate::math::sqrt(w[k]));
        let mut y = *c * sw;
        h.iter_mut().for_each(|v| *v *= sw);
        let j0 = j - n;
        for i in 0..w {
            let piv = h[i];
            if piv == 0.0 {
                continue;
            }
            let col = j0 + i;
            let a = rr[col * w];
            let r = crate::math::sqrt(a * a + piv * piv);
            let (cs, sn) = (a / r, piv / r);
            rr[col * w] = r;
            let zc = z[col];
            z[col] = zc * cs + y * sn;
            y = y * cs - zc * sn;
            for q in i + 1..w {
                let (ra, hb) = (rr[col * w + q - i], h[q]);
                rr[col * w + q - i] = cs * ra + sn * hb;
                h[q] = cs * hb - sn * ra;
            }
        }
    }
    // Back substitution, with a rank check on the diagonal of R.
    let scale = (0..m).fold(0.0f64, |s, r| s.max(rr[r * w].abs()));
    let mut d = alloc::vec![V::zero(); m];
    for r in (0..m).rev() {
        let diag = rr[r * w];
        if diag.abs() <= scale * 1e-13 || diag == 0.0 {
            return Err(Error::Singular {
                what: "least squares: the data do not determine every control point",
            });
        }
        let mut acc = z[r];
        for q in 1..w.min(m - r) {
            acc -= d[r + q] * rr[r * w + q];
        }
        d[r] = acc / diag;
    }
    crate::vector::check_result("least-squares control points", &d)?;
    BSplineCurve::new(knots, d)
}

/// The result of [`fit_to_tolerance`]: the curve and its largest residual.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit<V: Vector> {
    /// The fitted curve.
    pub curve: BSplineCurve<V>,
    /// `max_k ‖F(x_k) − c_k‖`.
    pub max_residual: f64,
}

/// Least-squares fitting to a tolerance (lecture §4.6.3 with knot
/// insertion, §4.5.3): starting from a single Bézier piece of degree `n`,
/// each round inserts a knot in the middle of every span that holds a data
/// point farther than `tol`, and fits again, until every residual is at
/// most `tol`. Where the data cannot carry all those knots (more control
/// points than data, or a singular system), the worst half of the spans
/// are split, then the worst quarter, down to the worst one. The spans
/// double each round, so a fit of `N` points takes O(log N) rounds. The
/// parameters must not decrease (repeated ones are allowed).
///
/// ```
/// use casteljau::curve::bspline::fit_to_tolerance;
/// let x: Vec<f64> = (0..200).map(|i| i as f64 / 199.0).collect();
/// let y: Vec<f64> = x.iter().map(|u| (6.0 * u).sin()).collect();
/// let f = fit_to_tolerance(&y, &x, 3, 1e-4)?;
/// assert!(f.max_residual <= 1e-4);
/// assert!(f.curve.points().len() < 40);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`fit_least_squares`]; [`Error::InvalidTolerance`];
/// [`Error::InvalidDegree`] for degree 0; [`Error::Knots`] for
/// decreasing parameters; [`Error::InvalidInterval`] if they are all equal;
/// [`Error::ToleranceNotMet`] when no further knot can be placed (every
/// span is down to its data) before the tolerance is met.
pub fn fit_to_tolerance<V: Vector>(
    points: &[V],
    params: &[f64],
    degree: usize,
    tol: f64,
) -> Result<Fit<V>> {
    if !(tol >= 0.0 && tol.is_finite()) {
        return Err(Error::InvalidTolerance { value: tol });
    }
    check_data(points, params)?;
    if degree == 0 {
        return Err(Error::InvalidDegree {
            degree: 0,
            requested: 1,
        });
    }
    // Repeated parameters are fine for least squares; decreasing ones are not.
    if let Some(i) = params.windows(2).position(|w| w[1] < w[0]) {
        return Err(Error::Knots(crate::error::KnotError::Decreasing {
            index: i + 1,
        }));
    }
    let (a, b) = (params[0], params[params.len() - 1]);
    if a >= b {
        return Err(Error::InvalidInterval { start: a, end: b });
    }
    let mut interior: Vec<f64> = Vec::new();
    let knots = KnotVector::clamped_with_interior(&interior, degree, a, b)?;
    let mut curve = fit_least_squares(points, params, None, knots)?;
    loop {
        // the worst residual of each span that holds one above tol
        // (the parameters do not decrease, so a span's points are adjacent)
        let mut bad: Vec<(f64, usize)> = Vec::new();
        let mut max_residual = 0.0f64;
        for (&x, c) in params.iter().zip(points) {
            let r = (curve.eval(x) - *c).norm();
            max_residual = max_residual.max(r);
            if r > tol {
                let j = curve.knots().span_clamped(x);
                match bad.last_mut() {
                    Some((worst, span)) if *span == j => *worst = worst.max(r),
                    _ => bad.push((r, j)),
                }
            }
        }
        if max_residual <= tol {
            return Ok(Fit {
                curve,
                max_residual,
            });
        }
        // Split spans at their middles where f64 has one; worst first.
        let t = curve.knots().knots();
        let mut mids: Vec<(f64, f64)> = bad
            .iter()
            .map(|&(r, j)| (r, j, 0.5 * (t[j] + t[j + 1])))
            .filter(|&(_, j, mid)| t[j] < mid && mid < t[j + 1])
            .map(|(r, _, mid)| (r, mid))
            .collect();
        mids.sort_by(|p, q| q.0.total_cmp(&p.0));
        let room = points.len().saturating_sub(curve.points().len());
        let mut count = mids.len().min(room);
        loop {
            if count == 0 {
                return Err(Error::ToleranceNotMet {
                    achieved: max_residual,
                });
            }
            let mut candidate = interior.clone();
            candidate.extend(mids[..count].iter().map(|m| m.1));
            candidate.sort_by(f64::total_cmp);
            let fitted = KnotVector::clamped_with_interior(&candidate, degree, a, b)
                .and_then(|k| fit_least_squares(points, params, None, k));
            match fitted {
                Ok(c) if c.points().len() <= points.len() => {
                    interior = candidate;
                    curve = c;
                    break;
                }
                _ => count /= 2,
            }
        }
    }
}

/// The most basis evaluations an interpolation spends, `N·(n + 1)²` for
/// `N` data points of degree `n` (2^30): higher degrees are refused.
pub const MAX_INTERPOLATION_WORK: usize = 1 << 30;

/// [`Error::TooLarge`] above [`MAX_INTERPOLATION_WORK`].
pub(crate) fn check_work(points: usize, degree: usize) -> Result<()> {
    let w = degree.saturating_add(1);
    let work = points.saturating_mul(w.saturating_mul(w));
    if work > MAX_INTERPOLATION_WORK {
        return Err(Error::TooLarge {
            what: "interpolation work",
            requested: work,
        });
    }
    Ok(())
}

/// An interpolant that misses a data point by more than
/// [`INTERPOLATION_TOLERANCE`](crate::curve::interpolate::INTERPOLATION_TOLERANCE)
/// times the largest point is reported as too ill-conditioned (very
/// uneven parameters), not returned.
pub(crate) fn meets_data<V: Vector>(
    c: BSplineCurve<V>,
    points: &[V],
    params: &[f64],
) -> Result<BSplineCurve<V>> {
    let scale = points.iter().fold(0.0f64, |m, p| m.max(p.norm()));
    let tol = crate::curve::interpolate::INTERPOLATION_TOLERANCE * scale;
    let misses = points.iter().zip(params).any(|(p, &t)| {
        let miss = (c.eval(t) - *p).norm();
        miss.is_nan() || miss > tol
    });
    if misses {
        return Err(Error::Singular {
            what: "interpolation system (too ill-conditioned to meet the data)",
        });
    }
    Ok(c)
}

fn check_data<V: Vector>(points: &[V], params: &[f64]) -> Result<()> {
    if points.len() != params.len() {
        return Err(Error::LengthMismatch {
            what: "data parameters",
            expected: points.len(),
            got: params.len(),
        });
    }
    if points.is_empty() {
        return Err(Error::TooShort {
            what: "data points",
            needed: 1,
            got: 0,
        });
    }
    check_finite("data points", points)?;
    check_scalars("data parameters", params)
}
