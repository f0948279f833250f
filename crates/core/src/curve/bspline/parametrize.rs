//! Parameters for data points and knots from parameters (lecture §4.6.4,
//! L2050-L2079; Schoenberg-Whitney, Thm. 4.5).

use alloc::vec::Vec;

use super::knots::KnotVector;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Vector, check_finite, check_scalars};

/// How data points get their parameters (lecture §4.6.4): `x_0 = 0`,
/// `x_i = x_{i−1} + ‖c_i − c_{i−1}‖^p`, then normalized to an interval.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Parametrization {
    /// `p = 0`: equal steps, ignoring the geometry.
    Uniform,
    /// `p = 1`: chord lengths.
    Chordal,
    /// `p = ½`: square roots of chord lengths (Lee's centripetal method).
    Centripetal,
    /// Any exponent `p ≥ 0`.
    Exponent(f64),
}

impl Parametrization {
    fn exponent(self) -> f64 {
        match self {
            Parametrization::Uniform => 0.0,
            Parametrization::Chordal => 1.0,
            Parametrization::Centripetal => 0.5,
            Parametrization::Exponent(p) => p,
        }
    }
}

/// The parameters of `points` by `method`, normalized to `interval`
/// (lecture L2071: `x̄_i = a + x_i/x_{N−1} (b − a)`); the first is exactly
/// `a`, the last exactly `b`.
///
/// ```
/// use casteljau::curve::bspline::{parametrize, Parametrization};
/// use casteljau::Interval;
/// use glam::DVec2;
/// // lecture §4.6.4 (derived): chord lengths 5, 1, 10
/// let c = [DVec2::new(0.0, 0.0), DVec2::new(3.0, 4.0), DVec2::new(3.0, 5.0), DVec2::new(9.0, 13.0)];
/// let x = parametrize(&c, Parametrization::Chordal, Interval::UNIT)?;
/// assert_eq!(x, vec![0.0, 5.0 / 16.0, 6.0 / 16.0, 1.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for fewer than 2 points; [`Error::NonFinite`];
/// [`Error::ParameterOutOfRange`] for a negative or non-finite exponent;
/// [`Error::Coincident`] when two consecutive points coincide and
/// `p > 0`, or lie so close against the whole polygon that their
/// parameters round to the same value.
pub fn parametrize<V: Vector>(
    points: &[V],
    method: Parametrization,
    interval: Interval,
) -> Result<Vec<f64>> {
    if points.len() < 2 {
        return Err(Error::TooShort {
            what: "data points",
            needed: 2,
            got: points.len(),
        });
    }
    check_finite("data points", points)?;
    let p = method.exponent();
    if !(p >= 0.0 && p.is_finite()) {
        return Err(Error::ParameterOutOfRange {
            what: "parametrization exponent",
            value: p,
        });
    }
    let mut x = Vec::with_capacity(points.len());
    x.push(0.0);
    for (i, w) in points.windows(2).enumerate() {
        let d = (w[1] - w[0]).norm();
        // 0^0 := 1, so the uniform method accepts coincident points.
        let s = if p == 0.0 {
            1.0
        } else if d == 0.0 {
            return Err(Error::Coincident {
                what: "data points",
                index: i + 1,
            });
        } else if p == 1.0 {
            d
        } else if p == 0.5 {
            crate::math::sqrt(d)
        } else {
            crate::math::powf(d, p)
        };
        x.push(x[i] + s);
    }
    let total = x[x.len() - 1];
    if !(total > 0.0 && total.is_finite()) {
        return Err(Error::NumericOverflow {
            what: "parametrization",
        });
    }
    let last = x.len() - 1;
    for (i, v) in x.iter_mut().enumerate() {
        *v = if i == last {
            interval.end()
        } else {
            interval.start() + *v / total * interval.len()
        };
    }
    // A chord tiny against the total length rounds to a repeated parameter.
    if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::Coincident {
            what: "data points",
            index: i + 1,
        });
    }
    Ok(x)
}

/// The clamped knot vector of degree `n ≥ 1` for interpolating at the
/// increasing parameters `x_0..x_{N−1}` by averaging: interior knots
/// `t_{j+n} = (x_j + … + x_{j+n−1})/n`, j = 1..N−n−1 (lecture L2079 for
/// cubics). It satisfies the Schoenberg-Whitney condition.
///
/// ```
/// use casteljau::curve::bspline::knots_by_averaging;
/// let t = knots_by_averaging(&[0.0, 1.0, 2.0, 4.0, 7.0], 3)?;
/// assert_eq!(t.knots(), &[0.0, 0.0, 0.0, 0.0, 7.0 / 3.0, 7.0, 7.0, 7.0, 7.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidDegree`] for degree 0; [`Error::TooShort`] for fewer
/// than `n + 1` parameters; [`Error::NonFinite`]; [`Error::NotIncreasing`].
pub fn knots_by_averaging(params: &[f64], degree: usize) -> Result<KnotVector> {
    check_params(params, degree)?;
    let n = degree;
    let big_n = params.len();
    let interior: Vec<f64> = (1..big_n - n)
        .map(|j| params[j..j + n].iter().sum::<f64>() / n as f64)
        .collect();
    KnotVector::clamped_with_interior(&interior, n, params[0], params[big_n - 1])
}

/// Checks the Schoenberg-Whitney condition `N_i^n(x_i) ≠ 0` for every `i`
/// (lecture Thm. 4.5; with clamped ends `x_0 = t_0` and `x_{m−1} = t_{m+n}`
/// are accepted, as the condition is `N_i(x_i) ≠ 0`).
///
/// ```
/// use casteljau::{KnotVector, curve::bspline::check_schoenberg_whitney};
/// let t = KnotVector::clamped(4, 2, 0.0, 1.0)?;
/// assert!(check_schoenberg_whitney(&t, &[0.0, 0.3, 0.7, 1.0]).is_ok());
/// // N_0 lives on [0, 0.5]: a first parameter beyond it breaks the condition
/// assert!(check_schoenberg_whitney(&t, &[0.6, 0.7, 0.8, 1.0]).is_err());
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] unless there is one parameter per control
/// point; [`Error::NonFinite`]; [`Error::SchoenbergWhitney`] naming the
/// first basis function that vanishes at its parameter.
pub fn check_schoenberg_whitney(knots: &KnotVector, params: &[f64]) -> Result<()> {
    let m = knots.control_count();
    if params.len() != m {
        return Err(Error::LengthMismatch {
            what: "data parameters",
            expected: m,
            got: params.len(),
        });
    }
    check_scalars("data parameters", params)?;
    let n = knots.degree();
    let mut b = alloc::vec![0.0; n + 1];
    for (i, &x) in params.iter().enumerate() {
        let ok = match knots.basis(x, &mut b) {
            Ok(j) => i + n >= j && i <= j && b[i + n - j] > 0.0,
            Err(_) => false,
        };
        if !ok {
            return Err(Error::SchoenbergWhitney { index: i });
        }
    }
    Ok(())
}

pub(crate) fn check_params(params: &[f64], degree: usize) -> Result<()> {
    if degree == 0 {
        return Err(Error::InvalidDegree {
            degree: 0,
            requested: 1,
        });
    }
    if params.len() <= degree {
        return Err(Error::TooShort {
            what: "data parameters",
            needed: degree.saturating_add(1),
            got: params.len(),
        });
    }
    check_scalars("data parameters", params)?;
    if let Some(i) = params.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::NotIncreasing {
            what: "data parameters",
            index: i + 1,
        });
    }
    Ok(())
}
