//! Polar forms (blossoms) of polynomial curves (lecture §2.3, Thm. 2.6,
//! eq. 2.11; lecture §3.2.1, L816-L839; chapter §6.7).

use alloc::vec::Vec;

use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::poly::binomial::binomial;
use crate::vector::{Vector, check_finite, check_scalars};

/// The elementary symmetric polynomials `e_0 … e_n` of `args` into `out`
/// (length `args.len() + 1`), by `e_k(u_1..u_j) = e_k(u_1..u_{j−1}) + u_j e_{k−1}(u_1..u_{j−1})`.
pub(crate) fn elementary_symmetric(args: &[f64], out: &mut [f64]) {
    out.iter_mut().for_each(|v| *v = 0.0);
    out[0] = 1.0;
    for (j, &u) in args.iter().enumerate() {
        for k in (1..=j + 1).rev() {
            out[k] += u * out[k - 1];
        }
    }
}

/// The blossom of `P(u) = Σ a_k u^k` (coefficients ascending, degree
/// `n = coeffs.len() − 1`) at `args` (length `n`), by lecture eq. 2.11:
/// `f(u_1..u_n) = Σ_k a_k / C(n, k) · e_k(u_1..u_n)`.
///
/// Cost O(n²).
///
/// ```
/// use casteljau::poly::blossom_monomial;
/// // chapter §6.7, L702-L706: P(t) = -3t³ + 6t² + 3t has
/// // f(u,v,w) = -3uvw + 2(uv+uw+vw) + (u+v+w)
/// let p = [0.0, 3.0, 6.0, -3.0];
/// let (u, v, w) = (0.5, 2.0, -1.0);
/// let f = -3.0 * u * v * w + 2.0 * (u * v + u * w + v * w) + (u + v + w);
/// assert_eq!(blossom_monomial(&p, &[u, v, w])?, f);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for no coefficients, [`Error::LengthMismatch`] if
/// `args.len() != n`, [`Error::NonFinite`] for NaN or infinite input;
/// [`Error::NumericOverflow`] if the value overflows (arguments far outside).
pub fn blossom_monomial<V: Vector>(coeffs: &[V], args: &[f64]) -> Result<V> {
    if coeffs.is_empty() {
        return Err(Error::TooShort {
            what: "polynomial coefficients",
            needed: 1,
            got: 0,
        });
    }
    let n = coeffs.len() - 1;
    if args.len() != n {
        return Err(Error::LengthMismatch {
            what: "blossom arguments",
            expected: n,
            got: args.len(),
        });
    }
    check_finite("polynomial coefficients", coeffs)?;
    check_scalars("blossom arguments", args)?;
    let mut e = alloc::vec![0.0; n + 1];
    elementary_symmetric(args, &mut e);
    let r = coeffs
        .iter()
        .enumerate()
        .fold(V::zero(), |acc, (k, a)| acc + *a * (e[k] / binomial(n, k)));
    crate::vector::check_point("blossom", r)
}

/// The blossom of the Bézier curve with control points `points` over
/// `interval` at `args` (length `n = points.len() − 1`): de Casteljau with
/// argument `args[j]` at level `j` (lecture L816-L839; chapter §6.7).
///
/// By symmetry the order of `args` does not matter; with all arguments equal
/// it is the curve point (diagonal property), and
/// `f(s^(n−i), t^i) = b_i` (lecture Thm. 3.1). Cost O(n²).
///
/// ```
/// use casteljau::{poly::blossom_bezier, Interval};
/// use glam::DVec2;
/// // lecture L816-L839: the parabola (u, u²) over [-1, 1]
/// let b = [DVec2::new(-1.0, 1.0), DVec2::new(0.0, -1.0), DVec2::new(1.0, 1.0)];
/// let d = Interval::new(-1.0, 1.0)?;
/// assert_eq!(blossom_bezier(&b, d, &[0.0, 0.5])?, DVec2::new(0.25, 0.0));
/// assert_eq!(blossom_bezier(&b, d, &[0.5, 0.0])?, DVec2::new(0.25, 0.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`blossom_monomial`].
pub fn blossom_bezier<V: Vector>(points: &[V], interval: Interval, args: &[f64]) -> Result<V> {
    if points.is_empty() {
        return Err(Error::TooShort {
            what: "control points",
            needed: 1,
            got: 0,
        });
    }
    let n = points.len() - 1;
    if args.len() != n {
        return Err(Error::LengthMismatch {
            what: "blossom arguments",
            expected: n,
            got: args.len(),
        });
    }
    check_finite("control points", points)?;
    check_scalars("blossom arguments", args)?;
    let local: Vec<f64> = args.iter().map(|&u| interval.local(u)).collect();
    crate::kernel::blossom(points, &local)
}
