//! Rational Bézier curves as homogeneous Bézier curves followed by the
//! central projection (lecture ch. 5, Defs. 5.1-5.2, eq. 5.1; chapter §6.15).

use alloc::vec::Vec;

use crate::curve::bezier::{BezierCurve, bernstein_roots};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::poly::binomial;
use crate::vector::{Projective, Vector, check_finite, check_scalar};

/// A rational Bézier curve `R(u) = Σ w_i b_i B_i^n(u) / Σ w_i B_i^n(u)`
/// (lecture eq. 5.1; chapter §6.15), held as the polynomial curve of the
/// homogeneous points `(w_i b_i, w_i)` (lecture L2101-L2131).
///
/// Weights may have any sign (chapter L1475) as long as the denominator
/// does not vanish on the interval, which [`RationalBezierCurve::new`]
/// checks. A weight of zero makes its point a direction (a point at
/// infinity).
///
/// ```
/// use casteljau::RationalBezierCurve;
/// use glam::DVec2;
/// // chapter L1123-L1127: (1,0), (1,1), (0,1) with weights (1, 1, 2) is the circle
/// // ((1 − t²)/(1 + t²), 2t/(1 + t²)); P(1/2) = (3/5, 4/5)
/// let c = RationalBezierCurve::new(
///     vec![DVec2::new(1.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0)],
///     vec![1.0, 1.0, 2.0],
/// )?;
/// assert!((c.eval(0.5) - DVec2::new(0.6, 0.8)).length() < 1e-15);
/// assert!((c.eval(0.3).length() - 1.0).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "RationalData<V>",
        into = "RationalData<V>",
        bound = "V: Projective + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct RationalBezierCurve<V: Projective> {
    points: Vec<V>,
    weights: Vec<f64>,
    h: BezierCurve<V::Homogeneous>,
}

/// The serialized form of a [`RationalBezierCurve`]: validated when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "V: Projective + serde::Serialize + serde::de::DeserializeOwned")]
struct RationalData<V: Projective> {
    points: Vec<V>,
    weights: Vec<f64>,
    #[serde(default)]
    interval: Interval,
}

#[cfg(feature = "serde")]
impl<V: Projective> TryFrom<RationalData<V>> for RationalBezierCurve<V> {
    type Error = Error;
    fn try_from(d: RationalData<V>) -> Result<Self> {
        RationalBezierCurve::with_interval(d.points, d.weights, d.interval)
    }
}

#[cfg(feature = "serde")]
impl<V: Projective> From<RationalBezierCurve<V>> for RationalData<V> {
    fn from(c: RationalBezierCurve<V>) -> Self {
        RationalData {
            interval: c.h.domain(),
            points: c.points,
            weights: c.weights,
        }
    }
}

/// The type of a conic (lecture L2224-L2227, Thm. 5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ConicType {
    /// `det > 0`; for a rational quadratic in standard form, `0 < w1 < 1`.
    Ellipse,
    /// `det = 0`; `w1 = 1`.
    Parabola,
    /// `det < 0`; `w1 > 1`.
    Hyperbola,
}

/// Recovers the affine points of homogeneous ones: `head / w`, or the head
/// itself (a direction) for weight 0.
fn split<V: Projective>(h: &[V::Homogeneous]) -> (Vec<V>, Vec<f64>) {
    h.iter()
        .map(|q| {
            let w = V::weight(*q);
            let p = if w == 0.0 {
                V::head(*q)
            } else {
                V::project(*q)
            };
            (p, w)
        })
        .unzip()
}

impl<V: Projective> RationalBezierCurve<V> {
    /// A curve over `[0, 1]`.
    ///
    /// # Errors
    /// As [`RationalBezierCurve::with_interval`].
    pub fn new(points: Vec<V>, weights: Vec<f64>) -> Result<Self> {
        Self::with_interval(points, weights, Interval::UNIT)
    }

    /// A curve over `interval` from its control points and weights.
    ///
    /// # Errors
    /// [`Error::TooShort`]; [`Error::LengthMismatch`] unless there is one weight
    /// per point; [`Error::NonFinite`]; [`Error::VanishingDenominator`] if
    /// `Σ w_i B_i^n` has a zero on the interval (all weights zero included).
    pub fn with_interval(points: Vec<V>, weights: Vec<f64>, interval: Interval) -> Result<Self> {
        if points.is_empty() {
            return Err(Error::TooShort {
                what: "control points",
                needed: 1,
                got: 0,
            });
        }
        if weights.len() != points.len() {
            return Err(Error::LengthMismatch {
                what: "weights",
                expected: points.len(),
                got: weights.len(),
            });
        }
        check_finite("control points", &points)?;
        crate::vector::check_weights(&weights)?;
        check_denominator(&weights, interval)?;
        let hp: Vec<V::Homogeneous> = points
            .iter()
            .zip(&weights)
            .map(|(p, w)| p.lift(*w))
            .collect();
        crate::vector::check_result("homogeneous points", &hp)?;
        Ok(RationalBezierCurve {
            points,
            weights,
            h: BezierCurve::from_parts(hp, interval),
        })
    }

    /// The curve whose homogeneous control points are those of `h`.
    ///
    /// # Errors
    /// [`Error::VanishingDenominator`] as for [`RationalBezierCurve::with_interval`];
    /// [`Error::NumericOverflow`] when a projected point `b_i = (w b_i)/w_i`
    /// is not finite (a tiny weight).
    pub fn from_homogeneous(h: BezierCurve<V::Homogeneous>) -> Result<Self> {
        let (points, weights) = split::<V>(h.points());
        crate::vector::check_result("projected control points", &points)?;
        check_denominator(&weights, h.domain())?;
        Ok(RationalBezierCurve { points, weights, h })
    }

    /// The control points `b_i` (for weight 0 the direction of the point at infinity).
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// The weights `w_i`.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The homogeneous polynomial curve `Σ (w_i b_i, w_i) B_i^n`.
    pub fn homogeneous(&self) -> &BezierCurve<V::Homogeneous> {
        &self.h
    }

    /// The degree `n`.
    pub fn degree(&self) -> usize {
        self.points.len() - 1
    }

    /// The parameter interval.
    pub fn domain(&self) -> Interval {
        self.h.domain()
    }

    /// `R(u)` by homogeneous de Casteljau followed by the projection
    /// (lecture §5.1.2, method 1). Outside the interval it extrapolates
    /// (and may meet a zero of the denominator there: the result is then
    /// not finite; see [`RationalBezierCurve::eval_checked`]).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// assert!((q.eval(0.5) - DVec2::new(s, s)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    #[inline]
    pub fn eval(&self, u: f64) -> V {
        V::project(self.h.eval(u))
    }

    /// [`RationalBezierCurve::eval`] with checks.
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// assert!(q.eval_checked(f64::NAN).is_err());
    /// assert!((q.eval_checked(0.2)?.length() - 1.0).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `u`; [`Error::VanishingDenominator`]
    /// where the denominator is zero (outside the interval).
    pub fn eval_checked(&self, u: f64) -> Result<V> {
        check_scalar("parameter", u)?;
        let q = self.h.eval(u);
        if V::weight(q) == 0.0 {
            return Err(Error::VanishingDenominator { at: u });
        }
        crate::vector::check_point("rational evaluation", V::project(q))
    }

    /// `R(u)` by the rational de Casteljau algorithm (lecture §5.1.2,
    /// method 2, L2173-L2174): `w_i^k = (1−x) w_i^{k−1} + x w_{i+1}^{k−1}` and
    /// `b_i^k = (1−x)(w_i^{k−1}/w_i^k) b_i^{k−1} + x (w_{i+1}^{k−1}/w_i^k) b_{i+1}^{k−1}`:
    /// only affine combinations of points, which the lecture prefers when the
    /// weights differ a lot. O(n²).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let c = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, 1.0, 2.0])?;
    /// assert!((c.eval_rational_de_casteljau(0.5)? - c.eval(0.5)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::VanishingDenominator`] if an
    /// intermediate weight `w_i^k` is zero (possible with zero or negative weights);
    /// [`Error::NumericOverflow`] if the point overflows (far outside).
    pub fn eval_rational_de_casteljau(&self, u: f64) -> Result<V> {
        check_scalar("parameter", u)?;
        let x = self.domain().local(u);
        let mut b = self.points.clone();
        let mut w = self.weights.clone();
        let n = self.degree();
        for k in 1..=n {
            for i in 0..=n - k {
                let wk = (1.0 - x) * w[i] + x * w[i + 1];
                if wk == 0.0 {
                    return Err(Error::VanishingDenominator { at: u });
                }
                b[i] = b[i] * ((1.0 - x) * w[i] / wk) + b[i + 1] * (x * w[i + 1] / wk);
                w[i] = wk;
            }
        }
        crate::vector::check_point("rational de Casteljau", b[0])
    }

    /// Evaluates at every parameter into `out` (same length).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// let mut out = [DVec2::ZERO; 3];
    /// q.eval_many(&[0.0, 0.5, 1.0], &mut out)?;
    /// assert_eq!(out[2], DVec2::Y);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::eval_many`]; [`Error::VanishingDenominator`] where
    /// the denominator vanishes (outside the interval).
    pub fn eval_many(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        if out.len() != params.len() {
            return Err(Error::LengthMismatch {
                what: "output points",
                expected: params.len(),
                got: out.len(),
            });
        }
        // Homogeneous points in chunks on the stack, then projected.
        const CHUNK: usize = 256;
        let mut buf = [V::Homogeneous::zero(); CHUNK];
        for (pc, oc) in params.chunks(CHUNK).zip(out.chunks_mut(CHUNK)) {
            let h = &mut buf[..pc.len()];
            self.h.eval_many(pc, h)?;
            for ((o, q), &u) in oc.iter_mut().zip(h.iter()).zip(pc) {
                if V::weight(*q) == 0.0 {
                    return Err(Error::VanishingDenominator { at: u });
                }
                *o = V::project(*q);
            }
        }
        crate::vector::check_result("rational evaluation", out)
    }

    /// [`RationalBezierCurve::eval_many`] on rayon's thread pool, in chunks of
    /// 4096 parameters (feature `parallel`).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, 0.5f64.sqrt(), 1.0])?;
    /// let u: Vec<f64> = (0..10_000).map(|i| i as f64 / 9_999.0).collect();
    /// let mut out = vec![DVec2::ZERO; u.len()];
    /// q.eval_many_par(&u, &mut out)?;
    /// assert!(out.iter().all(|p| (p.length() - 1.0).abs() < 1e-15));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`RationalBezierCurve::eval_many`].
    #[cfg(feature = "parallel")]
    pub fn eval_many_par(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        crate::vector::par_chunked(params, out, |p, o| self.eval_many(p, o))
    }

    /// Replaces control point `i`, keeping its weight.
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let mut q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, 2.0, 1.0])?;
    /// q.set_point(1, DVec2::new(2.0, 2.0))?;
    /// assert_eq!(q.points()[1], DVec2::new(2.0, 2.0));
    /// assert_eq!(q.eval(0.0), DVec2::X);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`];
    /// [`Error::NumericOverflow`] where `w_i b_i` overflows; the curve is
    /// unchanged on error.
    pub fn set_point(&mut self, i: usize, p: V) -> Result<()> {
        let w = self.weights.get(i).copied().unwrap_or(1.0);
        let h = crate::vector::lift_control(i, self.points.len(), p, w)?;
        self.h.set_point(i, h)?;
        self.points[i] = p;
        Ok(())
    }

    /// Replaces weight `i`, keeping the point.
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let mut q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, 1.0, 1.0])?;
    /// q.set_weight(1, 0.5f64.sqrt())?; // the quarter circle
    /// assert!((q.eval(0.3).length() - 1.0).abs() < 1e-15);
    /// assert!(q.set_weight(1, -2.0).is_err()); // the denominator would vanish
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`];
    /// [`Error::NumericOverflow`] where `w_i b_i` overflows;
    /// [`Error::VanishingDenominator`] if `Σ w_i B_i^n` would vanish on the
    /// interval; the curve is unchanged on error.
    pub fn set_weight(&mut self, i: usize, w: f64) -> Result<()> {
        let p = self.points.get(i).copied().unwrap_or_default();
        let h = crate::vector::lift_control(i, self.points.len(), p, w)?;
        let old = core::mem::replace(&mut self.weights[i], w);
        if let Err(e) = check_denominator(&self.weights, self.domain()) {
            self.weights[i] = old;
            return Err(e);
        }
        self.h.set_point(i, h)?;
        Ok(())
    }

    /// The derivatives of order `0..=k` at `u` into `out` (length `k + 1`),
    /// from those of the homogeneous curve `A = w R` by the Leibniz rule:
    /// `R^(k) = (A^(k) − Σ_{i=1}^{k} C(k, i) w^(i) R^(k−i)) / w`. O(k n²).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?;
    /// let mut d = [DVec2::ZERO; 3];
    /// q.derivs_checked(0.5, &mut d)?;
    /// assert!(d[0].dot(d[1]).abs() < 1e-14); // the tangent of a circle is normal to the radius
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for an empty `out`; [`Error::NonFinite`];
    /// [`Error::VanishingDenominator`] where the denominator is zero;
    /// [`Error::NumericOverflow`] when an order overflows.
    pub fn derivs_checked(&self, u: f64, out: &mut [V]) -> Result<()> {
        let k = out.len().checked_sub(1).ok_or(Error::LengthMismatch {
            what: "derivatives",
            expected: 1,
            got: 0,
        })?;
        check_scalar("parameter", u)?;
        let a: Vec<V::Homogeneous> = (0..=k).map(|j| self.h.deriv(u, j)).collect();
        rational_derivs::<V>(&a, out, u)
    }

    /// The `k`-th derivative at `u` (see [`RationalBezierCurve::derivs_checked`]).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// let t = q.deriv_checked(0.0, 1)?;
    /// assert!((t - DVec2::new(0.0, 2.0 * s)).length() < 1e-15); // n (w1/w0)(b1 − b0)
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`RationalBezierCurve::derivs_checked`]; [`Error::TooLarge`] for `k` above
    /// [`MAX_DERIVATIVE_ORDER`](crate::curve::rational::MAX_DERIVATIVE_ORDER);
    /// [`Error::NumericOverflow`] when an order overflows.
    pub fn deriv_checked(&self, u: f64, k: usize) -> Result<V> {
        check_derivative_order(k)?;
        let mut out = crate::vector::try_vec("derivatives", k + 1, V::zero())?;
        self.derivs_checked(u, &mut out)?;
        Ok(out[k])
    }

    /// The `k`-th derivative at `u`, not finite where it does not exist (a
    /// zero denominator outside the interval, a non-finite `u`); see
    /// [`RationalBezierCurve::deriv_checked`] for the reasons.
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?;
    /// assert!((q.deriv(0.0, 1) - DVec2::new(0.0, 2.0 * s)).length() < 1e-15);
    /// assert!(!q.deriv(f64::NAN, 1).is_finite());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn deriv(&self, u: f64, k: usize) -> V {
        if k < 8 {
            let mut out = [V::zero(); 8];
            crate::curve::ParamCurveDeriv::derivs(self, u, &mut out[..=k]);
            return out[k];
        }
        self.deriv_checked(u, k)
            .unwrap_or_else(|_| crate::vector::nan())
    }

    /// The end tangents `R'(s) = n/(t−s)·(w_1/w_0)(b_1 − b_0)` and
    /// `R'(t) = n/(t−s)·(w_{n−1}/w_n)(b_n − b_{n−1})` (lecture §5.1.1, end tangency).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// let (a, b) = q.end_tangents()?;
    /// assert!((a - DVec2::new(0.0, 2.0 * s)).length() < 1e-15);
    /// assert!((b - DVec2::new(-2.0 * s, 0.0)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::VanishingDenominator`] if an end weight is zero;
    /// [`Error::NumericOverflow`] where a tangent leaves the range of `f64`.
    pub fn end_tangents(&self) -> Result<(V, V)> {
        let n = self.degree();
        if n == 0 {
            return Ok((V::zero(), V::zero()));
        }
        let (w, b) = (&self.weights, &self.points);
        if w[0] == 0.0 || w[n] == 0.0 {
            return Err(Error::VanishingDenominator {
                at: if w[0] == 0.0 {
                    self.domain().start()
                } else {
                    self.domain().end()
                },
            });
        }
        let f = n as f64 / self.domain().len();
        crate::curve::bezier::deriv::check_tangents((
            (b[1] - b[0]) * (f * w[1] / w[0]),
            (b[n] - b[n - 1]) * (f * w[n - 1] / w[n]),
        ))
    }

    /// Splits at `u` inside the interval, in homogeneous space.
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// let (l, r) = q.subdivide(0.5)?;
    /// assert!((l.eval(0.25).length() - 1.0).abs() < 1e-15 && (r.eval(0.75).length() - 1.0).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::subdivide`].
    pub fn subdivide(&self, u: f64) -> Result<(Self, Self)> {
        let (l, r) = self.h.subdivide(u)?;
        Ok((Self::from_homogeneous(l)?, Self::from_homogeneous(r)?))
    }

    /// The same curve over `[a, b]` (extrapolation allowed), in homogeneous space.
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// let part = q.restrict(0.2, 0.6)?;
    /// assert!((part.eval(0.4) - q.eval(0.4)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::restrict`]; [`Error::VanishingDenominator`] if the
    /// denominator has a zero on `[a, b]`.
    pub fn restrict(&self, a: f64, b: f64) -> Result<Self> {
        Self::from_homogeneous(self.h.restrict(a, b)?)
    }

    /// Degree elevation in homogeneous space (the same curve).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// let e = q.elevate()?;
    /// assert_eq!(e.degree(), 3);
    /// assert!((e.eval(0.3) - q.eval(0.3)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::elevate`].
    pub fn elevate(&self) -> Result<Self> {
        Self::from_homogeneous(self.h.elevate()?)
    }

    /// The reversed curve.
    pub fn reverse(&self) -> Self {
        let mut c = self.clone();
        c.points.reverse();
        c.weights.reverse();
        c.h = self.h.reverse();
        c
    }

    /// All weights times `factor ≠ 0`: the same curve (lecture Thm. 5.1.2).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// let w = q.scale_weights(5.0)?;
    /// assert!((w.eval(0.3) - q.eval(0.3)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Degenerate`] for a zero factor.
    pub fn scale_weights(&self, factor: f64) -> Result<Self> {
        check_scalar("weight factor", factor)?;
        if factor == 0.0 {
            return Err(Error::Degenerate {
                what: "weights scaled by zero",
            });
        }
        let w: Vec<f64> = self.weights.iter().map(|w| w * factor).collect();
        Self::with_interval(self.points.clone(), w, self.domain())
    }

    /// The standard form `w_0 = w_n = 1` (lecture L2196): `w_i ↦ w_i ρ^i / w_0`
    /// with `ρ = (w_0/w_n)^{1/n}`, a reparametrization that keeps the point
    /// set (lecture Thm. 5.1.3) followed by a common scaling (Thm. 5.1.2).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let c = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, 1.0, 2.0])?;
    /// let s = c.standard_form()?;
    /// assert!((s.weights()[0] - 1.0).abs() < 1e-15 && (s.weights()[2] - 1.0).abs() < 1e-15);
    /// assert!((s.weights()[1] - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15); // a quarter circle
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Degenerate`] unless the end weights are non-zero and of one sign.
    pub fn standard_form(&self) -> Result<Self> {
        let n = self.degree();
        let (w0, wn) = (self.weights[0], self.weights[n]);
        if n == 0 || w0 * wn <= 0.0 {
            return Err(Error::Degenerate {
                what: "end weights must be non-zero and of one sign",
            });
        }
        let rho = crate::math::powf(w0 / wn, 1.0 / n as f64);
        let w: Vec<f64> = self
            .weights
            .iter()
            .enumerate()
            .map(|(i, w)| {
                if i == 0 || i == n {
                    1.0
                } else {
                    w * crate::math::powi(rho, i) / w0
                }
            })
            .collect();
        Self::with_interval(self.points.clone(), w, self.domain())
    }

    /// The conic type of a rational quadratic (lecture Thm. 5.2, chapter
    /// L1129) from the invariant `κ = w_1² / (w_0 w_2)`: ellipse for `κ < 1`,
    /// parabola for `κ = 1`, hyperbola for `κ > 1` (in standard form `κ = w_1²`;
    /// lecture Thm. 5.3 with the corrected determinant `4w_1²(1 − w_1²)`).
    ///
    /// ```
    /// use casteljau::RationalBezierCurve;
    /// use glam::DVec2;
    /// let s = std::f64::consts::FRAC_1_SQRT_2;
    /// let q = RationalBezierCurve::new(vec![DVec2::X, DVec2::ONE, DVec2::Y], vec![1.0, s, 1.0])?; // a quarter circle
    /// assert_eq!(q.conic_type()?, casteljau::curve::rational::ConicType::Ellipse);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] unless the degree is 2; [`Error::Degenerate`]
    /// if `w_0 w_2 ≤ 0` or `w_1 = 0` (a line segment) or the points are collinear.
    pub fn conic_type(&self) -> Result<ConicType> {
        if self.degree() != 2 {
            return Err(Error::InvalidDegree {
                degree: self.degree(),
                requested: 2,
            });
        }
        let w = &self.weights;
        let (e1, e2) = (
            self.points[1] - self.points[0],
            self.points[2] - self.points[1],
        );
        let cross2 = e1.norm_squared() * e2.norm_squared() - e1.dot(e2) * e1.dot(e2);
        if cross2 <= 1e-24 * e1.norm_squared() * e2.norm_squared() {
            return Err(Error::Degenerate {
                what: "collinear control points",
            });
        }
        ConicType::of_weights(w[0], w[1], w[2])
    }
}

/// Checks that `Σ w_i B_i^n` has no zero on the closed interval.
fn check_denominator(weights: &[f64], interval: Interval) -> Result<()> {
    if weights.iter().all(|w| *w > 0.0) || weights.iter().all(|w| *w < 0.0) {
        return Ok(());
    }
    match bernstein_roots(weights, 1e-12) {
        Ok(r) if r.is_empty() => Ok(()),
        Ok(r) => Err(Error::VanishingDenominator {
            at: interval.global(r[0]),
        }),
        Err(_) => Err(Error::VanishingDenominator {
            at: interval.start(),
        }),
    }
}

/// `R^(0..=k)` from the homogeneous derivatives `A^(0..=k)` by the Leibniz rule.
pub(crate) fn rational_derivs<V: Projective>(
    a: &[V::Homogeneous],
    out: &mut [V],
    u: f64,
) -> Result<()> {
    let w0 = V::weight(a[0]);
    if w0 == 0.0 {
        return Err(Error::VanishingDenominator { at: u });
    }
    // Orders of the weight function that vanish (all above its degree) add
    // nothing: the work is O(k·n), not O(k²).
    let last = a.iter().rposition(|h| V::weight(*h) != 0.0).unwrap_or(0);
    for k in 0..out.len() {
        let mut v = V::head(a[k]);
        for i in 1..=k.min(last) {
            let w = V::weight(a[i]);
            if w != 0.0 {
                v -= out[k - i] * (binomial(k, i) * w);
            }
        }
        out[k] = v / w0;
        if !out[k].is_finite_vec() {
            // Every higher order depends on this one.
            return Err(Error::NumericOverflow {
                what: "rational derivatives",
            });
        }
    }
    Ok(())
}

/// The highest derivative order the rational and NURBS curves compute
/// (2^16): `deriv_checked` refuses higher orders with [`Error::TooLarge`]
/// before it allocates, and `deriv` returns NaN for them.
pub const MAX_DERIVATIVE_ORDER: usize = 1 << 16;

/// [`Error::TooLarge`] above [`MAX_DERIVATIVE_ORDER`].
pub(crate) fn check_derivative_order(k: usize) -> Result<()> {
    if k > MAX_DERIVATIVE_ORDER {
        return Err(Error::TooLarge {
            what: "derivative order",
            requested: k,
        });
    }
    Ok(())
}

impl<V: Projective> crate::curve::ParamCurve for RationalBezierCurve<V> {
    type Point = V;
    fn domain(&self) -> Interval {
        RationalBezierCurve::domain(self)
    }
    fn eval(&self, t: f64) -> V {
        RationalBezierCurve::eval(self, t)
    }
}

impl<V: Projective> crate::curve::ParamCurveDeriv for RationalBezierCurve<V> {
    fn deriv(&self, t: f64, k: usize) -> V {
        RationalBezierCurve::deriv(self, t, k)
    }
    /// The Leibniz rule on the homogeneous derivatives, on the stack up to
    /// order 7; not finite where the denominator vanishes.
    fn derivs(&self, t: f64, out: &mut [V]) {
        if out.is_empty() {
            return;
        }
        let mut ok = false;
        if out.len() <= 8 {
            let mut a = [V::Homogeneous::zero(); 8];
            for (j, aj) in a[..out.len()].iter_mut().enumerate() {
                *aj = self.h.deriv(t, j);
            }
            ok = rational_derivs::<V>(&a[..out.len()], out, t).is_ok();
        } else if let Ok(()) = self.derivs_checked(t, out) {
            ok = true;
        }
        if !ok {
            out.iter_mut().for_each(|o| *o = crate::vector::nan());
        }
    }
}

impl<V: Projective> crate::curve::ParamCurveBezier for RationalBezierCurve<V> {
    fn for_each_piece(&self, visit: &mut dyn FnMut(crate::curve::BezierPiece<'_, V>)) {
        let weighted: Vec<V> = self.h.points().iter().map(|h| V::head(*h)).collect();
        visit(crate::curve::BezierPiece::rational(
            alloc::borrow::Cow::Owned(weighted),
            alloc::borrow::Cow::Borrowed(&self.weights),
            self.domain(),
        ));
    }
}

crate::curve::traits::impl_piecewise_capabilities!(RationalBezierCurve<V: Projective>);

impl<V: Projective> crate::curve::ParamCurveSplit for RationalBezierCurve<V> {
    fn split(&self, t: f64) -> Result<(Self, Self)> {
        check_scalar("split parameter", t)?;
        let d = self.domain();
        if !(t > d.start() && t < d.end()) {
            return Err(Error::ParameterOutOfRange {
                what: "split parameter (strictly inside the domain)",
                value: t,
            });
        }
        self.subdivide(t)
    }
    fn reverse(&self) -> Result<Self> {
        Ok(RationalBezierCurve::reverse(self))
    }
    fn with_domain(&self, to: Interval) -> Result<Self> {
        Ok(RationalBezierCurve {
            points: self.points.clone(),
            weights: self.weights.clone(),
            h: self.h.with_domain(to),
        })
    }
}
