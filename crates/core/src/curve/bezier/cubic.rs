//! A cubic Bézier segment of fixed size: four control points by value, over
//! `[0, 1]`, `Copy`, no allocation. The shape of the segments of fonts,
//! SVG paths and drawing programs, where many small cubics are made and
//! evaluated one point at a time.

use alloc::borrow::Cow;

use crate::curve::bezier::BezierCurve;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::cubic_bernstein;
use crate::vector::{Vector, check_finite, check_scalar, check_scalars};

/// A cubic Bézier curve `F(t) = Σ b_i B_i^3(t)` over `[0, 1]` with its four
/// control points stored inline (chapter §6.2; lecture §3.1).
///
/// [`BezierCurve`] holds any degree on any interval; this type is the fixed
/// case for code that handles many separate cubic segments. Evaluation uses
/// the Bernstein form with the cubic basis written out (so it agrees with
/// [`BezierCurve::eval_many`] bit for bit and with de Casteljau to
/// rounding), exact at both ends. All other capabilities (arc length,
/// nearest point, flattening, boxes, intersections) come from the shared
/// Bézier-piece algorithms.
///
/// ```
/// use casteljau::curve::bezier::CubicBezier;
/// use glam::DVec2;
/// // chapter L112: the cubic (0,0), (0.7,1), (0.3,1), (1,0) has P(1/2) = (1/2, 3/4)
/// let c = CubicBezier::new([
///     DVec2::new(0.0, 0.0), DVec2::new(0.7, 1.0), DVec2::new(0.3, 1.0), DVec2::new(1.0, 0.0),
/// ])?;
/// assert!((c.eval(0.5) - DVec2::new(0.5, 0.75)).length() < 1e-15); // to rounding
/// assert_eq!(c.eval(1.0), DVec2::new(1.0, 0.0)); // exact at the ends
/// // dyadic points: every product and sum is exact
/// let d = CubicBezier::new([DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
/// assert_eq!(d.eval(0.5), DVec2::new(1.75, 1.5));
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "[V; 4]",
        into = "[V; 4]",
        bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct CubicBezier<V: Vector> {
    points: [V; 4],
}

impl<V: Vector> TryFrom<[V; 4]> for CubicBezier<V> {
    type Error = Error;
    fn try_from(points: [V; 4]) -> Result<Self> {
        CubicBezier::new(points)
    }
}

impl<V: Vector> From<CubicBezier<V>> for [V; 4] {
    fn from(c: CubicBezier<V>) -> Self {
        c.points
    }
}

impl<V: Vector> TryFrom<&BezierCurve<V>> for CubicBezier<V> {
    type Error = Error;
    /// The same control points over `[0, 1]` (the curve's own interval is
    /// dropped: `CubicBezier::eval(x)` is the curve at its local parameter `x`).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the curve is cubic.
    fn try_from(c: &BezierCurve<V>) -> Result<Self> {
        match *c.points() {
            [p0, p1, p2, p3] => Ok(CubicBezier {
                points: [p0, p1, p2, p3],
            }),
            ref p => Err(Error::LengthMismatch {
                what: "control points of a cubic",
                expected: 4,
                got: p.len(),
            }),
        }
    }
}

impl<V: Vector> From<CubicBezier<V>> for BezierCurve<V> {
    fn from(c: CubicBezier<V>) -> Self {
        BezierCurve::from_parts(c.points.to_vec(), Interval::UNIT)
    }
}

impl<V: Vector> CubicBezier<V> {
    /// A cubic from its four control points.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite coordinate.
    pub fn new(points: [V; 4]) -> Result<Self> {
        check_finite("control points", &points)?;
        Ok(CubicBezier { points })
    }

    /// The control points.
    pub fn points(&self) -> &[V; 4] {
        &self.points
    }

    /// The point at `t` in Bernstein form,
    /// `(1−t)³ b_0 + 3(1−t)²t b_1 + 3(1−t)t² b_2 + t³ b_3` (lecture eq. 3.2).
    /// Exact at `t = 0` and `t = 1`; outside `[0, 1]` it extrapolates, and a
    /// non-finite `t` gives a non-finite point ([`CubicBezier::eval_checked`]
    /// reports it instead).
    #[inline]
    pub fn eval(&self, t: f64) -> V {
        cubic_bernstein(&self.points, t)
    }

    /// [`CubicBezier::eval`] with checks.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `t`; [`Error::NumericOverflow`]
    /// if the point overflows (far extrapolation).
    pub fn eval_checked(&self, t: f64) -> Result<V> {
        check_scalar("parameter", t)?;
        crate::vector::check_point("cubic evaluation", self.eval(t))
    }

    /// Evaluates at every parameter of `params` into `out` (same length).
    ///
    /// ```
    /// use casteljau::curve::bezier::CubicBezier;
    /// let c = CubicBezier::new([0.0, 1.0, 4.0, 6.0])?; // chapter §6.14
    /// let mut out = [0.0; 3];
    /// c.eval_many(&[0.0, 0.5, 1.0], &mut out)?;
    /// assert_eq!(out, [0.0, 2.625, 6.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the lengths differ; [`Error::NonFinite`]
    /// for a non-finite parameter; [`Error::NumericOverflow`] if a point
    /// overflows. After an error the contents of `out` are unspecified.
    pub fn eval_many(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        if params.len() != out.len() {
            return Err(Error::LengthMismatch {
                what: "output points",
                expected: params.len(),
                got: out.len(),
            });
        }
        let mut all_inside = true;
        for (o, &t) in out.iter_mut().zip(params) {
            all_inside &= (0.0..=1.0).contains(&t);
            *o = self.eval(t);
        }
        if !all_inside {
            check_scalars("parameters", params)?;
        }
        let big = self.points.iter().any(|p| p.max_abs() > f64::MAX / 8.0);
        if !all_inside || big {
            crate::vector::check_result("batch evaluation", out)?;
        }
        Ok(())
    }

    /// The `k`-th derivative at `t`: `3 Σ Δb_i B_i^2`, `6 Σ Δ²b_i B_i^1`,
    /// `6 Δ³b_0`, then zero (lecture eq. 3.7).
    ///
    /// ```
    /// use casteljau::curve::bezier::CubicBezier;
    /// let c = CubicBezier::new([0.0, 1.0, 4.0, 6.0])?;
    /// assert_eq!(c.deriv(0.0, 1), 3.0);
    /// assert_eq!(c.deriv(1.0, 1), 6.0);
    /// assert_eq!(c.deriv(0.5, 3), 6.0 * (6.0 - 12.0 + 3.0));
    /// assert_eq!(c.deriv(0.5, 4), 0.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn deriv(&self, t: f64, k: usize) -> V {
        let [p0, p1, p2, p3] = self.points;
        let (d0, d1, d2) = (p1 - p0, p2 - p1, p3 - p2);
        let s = 1.0 - t;
        match k {
            0 => self.eval(t),
            1 => (d0 * (s * s) + d1 * (2.0 * s * t) + d2 * (t * t)) * 3.0,
            2 => ((d1 - d0) * s + (d2 - d1) * t) * 6.0,
            3 => (d2 - d1 * 2.0 + d0) * 6.0,
            _ => V::zero(),
        }
    }

    /// The two halves at `t ∈ (0, 1)` by de Casteljau (lecture §3.3), each
    /// over `[0, 1]` again; they meet exactly at the split point.
    ///
    /// ```
    /// use casteljau::curve::bezier::CubicBezier;
    /// let (a, b) = CubicBezier::new([0.0, 1.0, 4.0, 6.0])?.subdivide(0.5)?;
    /// assert_eq!(a.points(), &[0.0, 0.5, 1.5, 2.625]);
    /// assert_eq!(b.points(), &[2.625, 3.75, 5.0, 6.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ParameterOutOfRange`] unless
    /// `0 < t < 1`.
    pub fn subdivide(&self, t: f64) -> Result<(Self, Self)> {
        check_scalar("split parameter", t)?;
        if !(t > 0.0 && t < 1.0) {
            return Err(Error::ParameterOutOfRange {
                what: "split parameter (strictly inside [0, 1])",
                value: t,
            });
        }
        let [p0, p1, p2, p3] = self.points;
        let l = V::lerp;
        let (a, b, c) = (l(p0, p1, t), l(p1, p2, t), l(p2, p3, t));
        let (d, e) = (l(a, b, t), l(b, c, t));
        let m = l(d, e, t);
        Ok((
            CubicBezier {
                points: [p0, a, d, m],
            },
            CubicBezier {
                points: [m, e, c, p3],
            },
        ))
    }

    /// The same curve traversed backwards.
    pub fn reverse(&self) -> Self {
        let [p0, p1, p2, p3] = self.points;
        CubicBezier {
            points: [p3, p2, p1, p0],
        }
    }
}

impl<V: Vector> crate::curve::ParamCurve for CubicBezier<V> {
    type Point = V;
    fn domain(&self) -> Interval {
        Interval::UNIT
    }
    fn eval(&self, t: f64) -> V {
        CubicBezier::eval(self, t)
    }
}

impl<V: Vector> crate::curve::ParamCurveDeriv for CubicBezier<V> {
    fn deriv(&self, t: f64, k: usize) -> V {
        CubicBezier::deriv(self, t, k)
    }
}

impl<V: Vector> crate::curve::ParamCurveBezier for CubicBezier<V> {
    fn for_each_piece(&self, visit: &mut dyn FnMut(crate::curve::BezierPiece<'_, V>)) {
        visit(crate::curve::BezierPiece::polynomial(
            Cow::Borrowed(&self.points[..]),
            Interval::UNIT,
        ));
    }
}

crate::curve::traits::impl_piecewise_capabilities!(CubicBezier<V: Vector>);
