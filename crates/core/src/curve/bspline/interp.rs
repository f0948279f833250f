//! Interpolation of any degree with the knot placements a scipy user
//! expects: not-a-knot (`scipy.interpolate.make_interp_spline`'s default)
//! and periodic (`bc_type="periodic"`), both on the collocation systems of
//! lecture §4.6.1.

use alloc::vec::Vec;

use super::curve::BSplineCurve;
use super::fit::interpolate;
use super::knots::KnotVector;
use super::parametrize::check_params;
use crate::error::{Error, Result};
use crate::kernel::basis_on_span;
use crate::linalg::solve_cyclic_band;
use crate::vector::{Vector, check_finite};

/// The not-a-knot knots of degree `k ≥ 1` for data parameters `x_0 < … <
/// x_{N−1}`, as scipy places them: the ends repeated `k + 1` times and
/// `N − k − 1` interior knots, for odd `k` the parameters
/// `x_h … x_{N−1−h}` with `h = (k + 1)/2`, for even `k` the midpoints
/// `(x_i + x_{i+1})/2` for `i = h … N − 2 − h` with `h = k/2`. So the
/// interpolant has `N` coefficients and its first and last `⌈k/2⌉`-odd
/// gaps carry no knot (for cubics: the second and last-but-one
/// parameters are not knots).
///
/// ```
/// use casteljau::curve::bspline::not_a_knot_knots;
/// let x = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5];
/// let t = not_a_knot_knots(&x, 2)?;
/// assert_eq!(t.knots(), &[0.0, 0.0, 0.0, 0.75, 1.25, 1.75, 2.25, 2.75, 3.5, 3.5, 3.5]);
/// let t = not_a_knot_knots(&x, 3)?;
/// assert_eq!(&t.knots()[4..8], &[1.0, 1.5, 2.0, 2.5]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidDegree`] for `k = 0`; [`Error::TooShort`] for fewer
/// than `k + 1` parameters; [`Error::NonFinite`]; [`Error::NotIncreasing`].
pub fn not_a_knot_knots(x: &[f64], k: usize) -> Result<KnotVector> {
    check_params(x, k)?;
    let n = x.len();
    let mut t = Vec::with_capacity(n + k + 1);
    t.extend(core::iter::repeat_n(x[0], k + 1));
    if k % 2 == 1 {
        let h = k.div_ceil(2);
        t.extend_from_slice(&x[h..n - h]);
    } else {
        let h = k / 2;
        t.extend((h..n - 1 - h).map(|i| 0.5 * (x[i] + x[i + 1])));
    }
    t.extend(core::iter::repeat_n(x[n - 1], k + 1));
    KnotVector::new(t, k)
}

/// Interpolation of degree `k` with [`not_a_knot_knots`] (scipy's
/// `make_interp_spline(x, y, k)` with its default boundary condition):
/// `F(x_i) = c_i`, solved on the banded collocation system. O(N k²).
///
/// ```
/// use casteljau::curve::bspline::interpolate_not_a_knot;
/// let x = [0.0, 1.0, 2.0, 3.5, 4.0, 5.0];
/// let y: Vec<f64> = x.iter().map(|u| u * u * u * u - 3.0 * u).collect();
/// let s = interpolate_not_a_knot(&y, &x, 4)?; // quartics are reproduced
/// assert!((s.eval(2.7) - (2.7f64.powi(4) - 8.1)).abs() < 1e-11);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`not_a_knot_knots`] and [`interpolate`]; [`Error::LengthMismatch`].
pub fn interpolate_not_a_knot<V: Vector>(
    points: &[V],
    x: &[f64],
    k: usize,
) -> Result<BSplineCurve<V>> {
    let c = interpolate_not_a_knot_solve(points, x, k)?;
    crate::curve::bspline::fit::meets_data(c, points, x)
}

fn interpolate_not_a_knot_solve<V: Vector>(
    points: &[V],
    x: &[f64],
    k: usize,
) -> Result<BSplineCurve<V>> {
    check_lengths(points, x)?;
    crate::curve::bspline::fit::check_work(x.len(), k)?;
    let knots = not_a_knot_knots(x, k)?;
    if k == 3 {
        check_finite("data points", points)?;
        return not_a_knot_cubic(points, x, knots);
    }
    interpolate(points, x, k, Some(knots))
}

/// The cubic case of [`interpolate_not_a_knot`] on its own band: the
/// collocation matrix at the sites has at most two sub- and two
/// super-diagonals (rows 1 and `N − 2`, whose sites are not knots, hold
/// four entries; every other row three, at a knot, in closed form, or
/// one), so each row is eliminated as it is built, without pivoting, which
/// is stable for this totally positive matrix (de Boor & Pinkus 1977), and
/// only its pivot and its two entries right of the diagonal are kept for
/// the back substitution. O(N), and no span lookup: the span of every site
/// is known.
fn not_a_knot_cubic<V: Vector>(
    points: &[V],
    x: &[f64],
    knots: KnotVector,
) -> Result<BSplineCurve<V>> {
    const SINGULAR: Error = Error::Singular {
        what: "not-a-knot collocation",
    };
    let m = x.len();
    let t = knots.knots();
    // The entries are B-spline values in [0, 1], each row summing to 1.
    let tiny = f64::EPSILON * m as f64;
    let mut d = points.to_vec();
    // Row k once eliminated: 1/pivot and the entries of columns k+1, k+2.
    let mut rows: Vec<[f64; 3]> = Vec::new();
    rows.try_reserve_exact(m).map_err(|_| Error::TooLarge {
        what: "band matrix",
        requested: m,
    })?;
    let (mut basis, mut left, mut right) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    for (i, &u) in x.iter().enumerate() {
        // Row i: columns i − 2 ..= i + 2 at offsets 0..5. The span of x_i is
        // known: x_i = t_{i+2} inside, the first and the last span at the
        // two sites on each end.
        let j = (i + 2).clamp(3, m - 1);
        let mut r = [0.0f64; 5];
        if i >= 2 && i + 3 <= m {
            // x_i = t_j, a knot: only N_{j−3}, N_{j−2}, N_{j−1} are non-zero
            let (tm2, tm1, t0, tp1, tp2) = (t[j - 2], t[j - 1], t[j], t[j + 1], t[j + 2]);
            let a = (tp1 - t0) * (tp1 - t0) / ((tp1 - tm2) * (tp1 - tm1));
            let c = (t0 - tm1) * (t0 - tm1) / ((tp2 - tm1) * (tp1 - tm1));
            r[1] = a;
            r[2] = 1.0 - a - c;
            r[3] = c;
        } else {
            basis_on_span(t, 3, j, u, &mut basis, &mut left, &mut right);
            for (q, &v) in basis.iter().enumerate() {
                if v != 0.0 {
                    let off = (j + q + 2 - 3).checked_sub(i).filter(|&o| o < 5);
                    r[off.ok_or(SINGULAR)?] = v;
                }
            }
        }
        // Eliminate columns i − 2 and i − 1 with the rows above (Gaussian
        // elimination row by row: the same operations as column by column).
        let mut di = d[i];
        for (off, k) in [(0usize, i.wrapping_sub(2)), (1, i.wrapping_sub(1))] {
            if r[off] != 0.0 && k < i {
                let [inv, u1, u2] = rows[k];
                let f = r[off] * inv;
                r[off + 1] -= f * u1;
                r[off + 2] -= f * u2;
                di -= d[k] * f;
            }
        }
        d[i] = di;
        let pivot = r[2];
        if pivot.abs() <= tiny || !pivot.is_finite() {
            return Err(SINGULAR);
        }
        rows.push([1.0 / pivot, r[3], r[4]]);
    }
    // Back substitution.
    for k in (0..m).rev() {
        let [inv, u1, u2] = rows[k];
        let mut s = d[k];
        if k + 1 < m {
            s -= d[k + 1] * u1;
        }
        if k + 2 < m {
            s -= d[k + 2] * u2;
        }
        d[k] = s * inv;
    }
    if !d.iter().all(Vector::is_finite_vec) {
        return Err(Error::NumericOverflow {
            what: "not-a-knot interpolation",
        });
    }
    BSplineCurve::new(knots, d)
}

/// The periodic knots of degree `k` for data parameters `x_0 < … <
/// x_{N−1}`, as scipy places them: `N` inner knots (for odd `k` the
/// parameters themselves, for even `k` the ends and the midpoints
/// `(x_{i−1} + x_i)/2`, `0 < i < N − 1`), continued by `k` knots on each
/// side with the spacings of the other end, so that the curve closes with
/// `C^{k−1}` continuity; `t_k = x_0`, `t_{N+k−1} = x_{N−1}`.
///
/// ```
/// use casteljau::curve::bspline::periodic_knots;
/// let t = periodic_knots(&[0.0, 1.0, 3.0, 4.0, 6.0], 3)?;
/// assert_eq!(t.knots(), &[-5.0, -3.0, -2.0, 0.0, 1.0, 3.0, 4.0, 6.0, 7.0, 9.0, 10.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidDegree`] for `k = 0`; [`Error::TooShort`] for fewer
/// than 3 parameters; [`Error::NonFinite`]; [`Error::NotIncreasing`];
/// [`Error::TooLarge`] past [`MAX_KNOTS`](crate::curve::bspline::MAX_KNOTS).
pub fn periodic_knots(x: &[f64], k: usize) -> Result<KnotVector> {
    if k == 0 {
        return Err(Error::InvalidDegree {
            degree: 0,
            requested: 1,
        });
    }
    // At least three sites, finite and increasing (as for a quadratic).
    check_params(x, 2)?;
    let n = x.len();
    let count = k.saturating_mul(2).saturating_add(n).saturating_add(1);
    if count > crate::curve::bspline::MAX_KNOTS {
        return Err(Error::TooLarge {
            what: "knot vector",
            requested: count,
        });
    }
    let inner: Vec<f64> = if k % 2 == 1 {
        x.to_vec()
    } else {
        let mut v = Vec::with_capacity(n);
        v.push(x[0]);
        v.extend((1..n - 1).map(|i| x[i] - 0.5 * (x[i] - x[i - 1])));
        v.push(x[n - 1]);
        v
    };
    // The outer knots repeat the gaps of the other end, cyclically (so that
    // fewer than k + 1 data points still close).
    let gaps = n - 1;
    let gap = |q: usize| inner[q + 1] - inner[q];
    let mut t = alloc::vec![0.0; n + 2 * k];
    t[k..k + n].copy_from_slice(&inner);
    for j in 0..k {
        t[k - 1 - j] = t[k - j] - gap(gaps - 1 - j % gaps);
        t[k + n + j] = t[k + n - 1 + j] + gap(j % gaps);
    }
    KnotVector::new(t, k)
}

/// The closed `C^{k−1}` B-spline of degree `k` through closed data
/// (`c_0 = c_{N−1}`) on [`periodic_knots`] (scipy's `make_interp_spline(x,
/// y, k, bc_type="periodic")`): `N − 1` distinct de Boor points `e_i`, the
/// last `k` of the `N + k − 1` repeating the first `k`, from the cyclic
/// collocation system `Σ_p N_p(x_i) e_{p mod (N−1)} = c_i`, solved as a band
/// plus its corners (Sherman-Morrison-Woodbury). O(N k²).
///
/// ```
/// use casteljau::curve::bspline::interpolate_periodic;
/// use glam::DVec2;
/// let x: Vec<f64> = (0..=8).map(|i| i as f64).collect();
/// let c: Vec<DVec2> = x.iter().map(|&u| {
///     let a = u * std::f64::consts::TAU / 8.0;
///     DVec2::new(a.cos(), a.sin())
/// }).collect();
/// let s = interpolate_periodic(&c, &x, 4)?;
/// assert!((s.eval(8.0) - s.eval(0.0)).length() < 1e-14);
/// assert!((s.deriv(8.0, 3) - s.deriv(0.0, 3)).length() < 1e-10); // C^3 at the seam
/// assert!((s.eval(2.5).length() - 1.0).abs() < 1e-3);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`periodic_knots`]; [`Error::LengthMismatch`]; [`Error::NonFinite`];
/// [`Error::Degenerate`] for data that does not close; [`Error::Singular`].
pub fn interpolate_periodic<V: Vector>(
    points: &[V],
    x: &[f64],
    k: usize,
) -> Result<BSplineCurve<V>> {
    let c = interpolate_periodic_solve(points, x, k)?;
    crate::curve::bspline::fit::meets_data(c, points, x)
}

fn interpolate_periodic_solve<V: Vector>(
    points: &[V],
    x: &[f64],
    k: usize,
) -> Result<BSplineCurve<V>> {
    check_lengths(points, x)?;
    crate::curve::bspline::fit::check_work(x.len(), k)?;
    check_finite("data points", points)?;
    let knots = periodic_knots(x, k)?;
    let n = x.len();
    let (c0, cl) = (points[0], points[n - 1]);
    let scale = 1.0f64.max(c0.max_abs()).max(cl.max_abs());
    if (c0 - cl).max_abs() > 1e-12 * scale {
        return Err(Error::Degenerate {
            what: "periodic data must end where it starts",
        });
    }
    let m = n - 1;
    let t = knots.knots();
    // Row i (the data point x_i) sits at the unknown in the middle of its
    // non-zero functions, so that the band is centred.
    let mut rows: Vec<Vec<(usize, f64)>> = alloc::vec![Vec::new(); m];
    let mut rhs = alloc::vec![V::zero(); m];
    let mut vals = alloc::vec![0.0; k + 1];
    let (mut left, mut right) = (alloc::vec![0.0; k + 1], alloc::vec![0.0; k + 1]);
    for i in 0..m {
        let j = knots.span_clamped(x[i]);
        basis_on_span(t, k, j, x[i], &mut vals, &mut left, &mut right);
        let centre = (j - k + k / 2) % m;
        let row = &mut rows[centre];
        if !row.is_empty() {
            return Err(Error::Singular {
                what: "periodic interpolation",
            });
        }
        for (q, v) in vals.iter().enumerate() {
            let col = (j - k + q) % m;
            match row.iter_mut().find(|(c, _)| *c == col) {
                Some(e) => e.1 += v,
                None => row.push((col, *v)),
            }
        }
        rhs[centre] = points[i];
    }
    solve_cyclic_band(&rows, k.min(m), &mut rhs)?;
    let d: Vec<V> = (0..m + k).map(|i| rhs[i % m]).collect();
    BSplineCurve::new(knots, d)
}

/// One parameter per data point.
fn check_lengths<V: Vector>(points: &[V], x: &[f64]) -> Result<()> {
    if points.len() != x.len() {
        return Err(Error::LengthMismatch {
            what: "data parameters",
            expected: points.len(),
            got: x.len(),
        });
    }
    Ok(())
}
