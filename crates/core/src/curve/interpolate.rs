//! Interpolating Bézier splines and curves: Catmull-Rom with any
//! parameters (lecture §3.3.4, Thm. 3.8), the chapter's handle
//! construction (chapter §6.12) and the global solve (chapter §6.13).

use alloc::vec::Vec;

use crate::curve::bezier::BezierCurve;
use crate::curve::bezier_spline::BezierSpline;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::poly::bernstein_to_lagrange;
use crate::vector::{Vector, check_finite, check_scalars};

/// How a Catmull-Rom spline treats its ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CatmullRomEnds {
    /// Open curve with natural end conditions `F''(t_0) = F''(t_k) = 0`
    /// (lecture L1245-L1247): `b_1 = (b_0 + b_2)/2` on the first segment and
    /// `b_2 = (b_1 + b_3)/2` on the last.
    Natural,
    /// Open curve with the chapter's end handles (chapter §6.12, L1002):
    /// the end tangent is half the chord to the neighbour,
    /// `X = P_1 + (P_2 − P_1)/6` for unit intervals.
    Chord,
    /// Closed curve: indices wrap (lecture L1245). The spline returns to
    /// the first point over the last parameter interval.
    Closed,
}

/// The tangent prescribed at an interior data point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CatmullRomTangents {
    /// `F'(t_i) = ½(p_{i+1} − p_{i−1})` whatever the parameters (lecture
    /// eq. 3.12), giving `b_1 = p_i + (t_{i+1} − t_i)/6 · (p_{i+1} − p_{i−1})` (eq. 3.14).
    Lecture,
    /// `F'(t_i) = (p_{i+1} − p_{i−1})/(t_{i+1} − t_{i−1})`, the secant slope,
    /// which respects non-uniform parameters; equal to `Lecture` for `t_i = i`.
    Secant,
}

/// The Catmull-Rom spline through `points` at the parameters `params`: a
/// C1 cubic Bézier spline with segment `[t_i, t_{i+1}]` having
/// `b_0 = p_i`, `b_1 = p_i + h/3 · m_i`, `b_2 = p_{i+1} − h/3 · m_{i+1}`,
/// `b_3 = p_{i+1}` (lecture Thm. 3.8, eq. 3.14), `h = t_{i+1} − t_i`.
///
/// Open ends (`Natural`, `Chord`): `params.len() = points.len() ≥ 2`.
/// `Closed`: `points.len() ≥ 2` distinct points and one more parameter than
/// points, the last closing the loop back to `points[0]`.
///
/// ```
/// use casteljau::curve::interpolate::{catmull_rom, CatmullRomEnds, CatmullRomTangents};
/// use glam::DVec2;
/// let p = [DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 3.0), DVec2::new(4.0, 0.0)];
/// let s = catmull_rom(&p, &[0.0, 2.0, 4.0, 5.0], CatmullRomEnds::Natural, CatmullRomTangents::Lecture)?;
/// assert_eq!(s.eval(2.0), p[1]);
/// // lecture check: h = 2 gives b_1 = p_1 + (p_2 − p_0)/3 = (2, 3)
/// assert_eq!(s.segments()[1].points()[1], DVec2::new(2.0, 3.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`], [`Error::LengthMismatch`], [`Error::NonFinite`],
/// [`Error::NotIncreasing`] for parameters that do not increase strictly.
pub fn catmull_rom<V: Vector>(
    points: &[V],
    params: &[f64],
    ends: CatmullRomEnds,
    tangents: CatmullRomTangents,
) -> Result<BezierSpline<V>> {
    if points.len() < 2 {
        return Err(Error::TooShort {
            what: "data points",
            needed: 2,
            got: points.len(),
        });
    }
    let closed = ends == CatmullRomEnds::Closed;
    let expected = points.len() + usize::from(closed);
    if params.len() != expected {
        return Err(Error::LengthMismatch {
            what: "parameters",
            expected,
            got: params.len(),
        });
    }
    check_finite("data points", points)?;
    check_scalars("parameters", params)?;
    if let Some(i) = params.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::NotIncreasing {
            what: "parameters",
            index: i + 1,
        });
    }
    let k = params.len() - 1; // number of segments
    // Data point i (cyclic when closed) and its parameter, extended periodically.
    let count = points.len() as isize;
    let period = params[k] - params[0];
    let p = |i: isize| points[i.rem_euclid(count) as usize];
    let t = |i: isize| {
        if closed {
            let q = i.div_euclid(k as isize);
            params[i.rem_euclid(k as isize) as usize] + q as f64 * period
        } else {
            params[i as usize]
        }
    };
    // Tangent at data point i, if it is prescribed.
    let tangent = |i: isize| -> Option<V> {
        let interior = closed || (i > 0 && i < k as isize);
        if interior {
            let d = p(i + 1) - p(i - 1);
            Some(match tangents {
                CatmullRomTangents::Lecture => d * 0.5,
                CatmullRomTangents::Secant => d / (t(i + 1) - t(i - 1)),
            })
        } else if ends == CatmullRomEnds::Chord {
            // Chapter §6.12: half the chord to the neighbour per unit parameter.
            let chord = if i == 0 { p(1) - p(0) } else { p(i) - p(i - 1) };
            let h = if i == 0 { t(1) - t(0) } else { t(i) - t(i - 1) };
            Some(chord * (0.5 / h))
        } else {
            None
        }
    };
    let mut segments = Vec::with_capacity(k);
    for i in 0..k as isize {
        let (t0, t1) = (t(i), t(i + 1));
        let h = t1 - t0;
        let (b0, b3) = (p(i), p(i + 1));
        let b1 = tangent(i).map(|m| b0 + m * (h / 3.0));
        let b2 = tangent(i + 1).map(|m| b3 - m * (h / 3.0));
        let (b1, b2) = match (b1, b2) {
            (Some(b1), Some(b2)) => (b1, b2),
            // F'' = 0 at the start: b0 − 2b1 + b2 = 0.
            (None, Some(b2)) => ((b0 + b2) * 0.5, b2),
            // F'' = 0 at the end: b1 − 2b2 + b3 = 0.
            (Some(b1), None) => (b1, (b1 + b3) * 0.5),
            // Both ends natural: the straight segment with b1, b2 at thirds.
            (None, None) => (V::lerp(b0, b3, 1.0 / 3.0), V::lerp(b0, b3, 2.0 / 3.0)),
        };
        let pts = alloc::vec![b0, b1, b2, b3];
        crate::vector::check_result("Catmull-Rom control points", &pts)?;
        segments.push(BezierCurve::with_interval(pts, Interval::new(t0, t1)?)?);
    }
    BezierSpline::new(segments)
}

/// The chapter's interpolating Bézier curve I (chapter §6.12, eq. 6.27):
/// one cubic per pair of consecutive points, segment `k` over `[k, k+1]`,
/// with handles `X_k = P_k + (P_{k+1} − P_{k−1})/6` and
/// `Y_k = P_{k+1} − (P_{k+2} − P_k)/6`, and the end rule of L1002. This is
/// [`catmull_rom`] with unit parameters, [`CatmullRomEnds::Chord`] and
/// [`CatmullRomTangents::Lecture`].
///
/// ```
/// use casteljau::curve::interpolate::chapter_interpolant;
/// use glam::DVec2;
/// // chapter L1015-L1027
/// let p = [(0.5, 0.0), (0.5, 0.5), (0.0, 1.0), (1.0, 1.5), (1.5, 1.0), (1.0, 0.5)]
///     .map(|(x, y)| DVec2::new(x, y));
/// let s = chapter_interpolant(&p)?;
/// assert_eq!(s.segments()[1].points()[1], DVec2::new(5.0 / 12.0, 2.0 / 3.0)); // X1
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`catmull_rom`].
pub fn chapter_interpolant<V: Vector>(points: &[V]) -> Result<BezierSpline<V>> {
    let params: Vec<f64> = (0..points.len()).map(|i| i as f64).collect();
    catmull_rom(
        points,
        &params,
        CatmullRomEnds::Chord,
        CatmullRomTangents::Lecture,
    )
}

/// The chapter's interpolating Bézier curve II (chapter §6.13, eq. 6.28):
/// the single curve of degree `n = points.len() − 1` over
/// `[t_0, t_n]` with `F(t_i) = Q_i`, from the system `M P = Q`,
/// `M_ij = B_j^n(t_i)`. The matrix is ill-conditioned for high degrees:
/// a singular system, or a solution that misses a data point by more than
/// [`INTERPOLATION_TOLERANCE`] times the largest point, is an error. O(n³).
///
/// ```
/// use casteljau::curve::interpolate::interpolating_bezier;
/// use glam::DVec2;
/// // chapter L1083-L1089
/// let q = [DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0)];
/// let c = interpolating_bezier(&q, &[0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0])?;
/// assert!((c.points()[1] - DVec2::new(1.0, 1.5)).length() < 1e-14);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for fewer than 2 points; [`Error::LengthMismatch`];
/// [`Error::NonFinite`]; [`Error::NotIncreasing`]; [`Error::Singular`] for a
/// singular or too ill-conditioned system.
pub fn interpolating_bezier<V: Vector>(points: &[V], params: &[f64]) -> Result<BezierCurve<V>> {
    if points.len() < 2 {
        return Err(Error::TooShort {
            what: "data points",
            needed: 2,
            got: points.len(),
        });
    }
    if params.len() != points.len() {
        return Err(Error::LengthMismatch {
            what: "parameters",
            expected: points.len(),
            got: params.len(),
        });
    }
    check_finite("data points", points)?;
    check_scalars("parameters", params)?;
    if let Some(i) = params.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::NotIncreasing {
            what: "parameters",
            index: i + 1,
        });
    }
    let interval = Interval::new(params[0], params[params.len() - 1])?;
    let m = bernstein_to_lagrange(params, interval)?;
    let mut b = m.solve(points)?;
    // The end conditions hold exactly: M's first and last rows are unit rows.
    b[0] = points[0];
    let last = b.len() - 1;
    b[last] = points[points.len() - 1];
    let c = BezierCurve::with_interval(b, interval)?;
    // The matrix is ill-conditioned for high degrees: a solution that misses
    // a data point is reported, not returned.
    let scale = points.iter().fold(0.0f64, |m, p| m.max(p.norm()));
    let miss = points
        .iter()
        .zip(params)
        .fold(0.0f64, |m, (p, &t)| m.max((c.eval(t) - *p).norm()));
    if miss.is_nan() || miss > INTERPOLATION_TOLERANCE * scale {
        return Err(Error::Singular {
            what: "Bézier interpolation system (too ill-conditioned to meet the data)",
        });
    }
    Ok(c)
}

/// The largest miss [`interpolating_bezier`] accepts, relative to the
/// largest data point: `1e-9`.
pub const INTERPOLATION_TOLERANCE: f64 = 1e-9;

/// [`interpolating_bezier`] at the uniform parameters `t_i = i/n` (chapter eq. 6.29).
///
/// ```
/// use casteljau::curve::interpolate::interpolating_bezier_uniform;
/// let c = interpolating_bezier_uniform(&[0.0, 1.0, 1.0, 0.0])?;
/// assert!((c.eval(1.0 / 3.0) - 1.0).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`interpolating_bezier`].
pub fn interpolating_bezier_uniform<V: Vector>(points: &[V]) -> Result<BezierCurve<V>> {
    let n = points.len().saturating_sub(1).max(1) as f64;
    let params: Vec<f64> = (0..points.len()).map(|i| i as f64 / n).collect();
    interpolating_bezier(points, &params)
}
