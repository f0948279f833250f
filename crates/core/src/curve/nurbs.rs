//! NURBS curves: B-splines over homogeneous points, projected (lecture
//! §5.2, Defs. 5.4-5.5, eq. 5.8).

use alloc::vec::Vec;
use glam::DVec2;

use crate::curve::bspline::{BSplineCurve, KnotRemoval, KnotVector};
use crate::curve::rational::{RationalBezierCurve, rational_derivs};
use crate::curve::rational_spline::RationalBezierSpline;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Projective, Vector, check_finite, check_scalar, check_scalars};

/// A NURBS curve `F(u) = Σ N_i^n(u) w_i d_i / Σ N_i^n(u) w_i` (lecture eq. 5.8):
/// the B-spline of the homogeneous points `(w_i d_i, w_i)`, projected. Every
/// B-spline algorithm (de Boor, insertion, refinement, removal, elevation,
/// Bézier extraction) runs on the homogeneous curve; there is no second copy
/// of them.
///
/// ```
/// use casteljau::curve::nurbs::NurbsCurve;
/// use glam::DVec2;
/// let c = NurbsCurve::circle(DVec2::new(1.0, 2.0), 3.0)?;
/// for k in 0..=20 {
///     let p = c.eval(k as f64 / 20.0);
///     assert!(((p - DVec2::new(1.0, 2.0)).length() - 3.0).abs() < 1e-14);
/// }
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "NurbsData<V>",
        into = "NurbsData<V>",
        bound = "V: Projective + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct NurbsCurve<V: Projective> {
    points: Vec<V>,
    weights: Vec<f64>,
    h: BSplineCurve<V::Homogeneous>,
}

/// The serialized form of a [`NurbsCurve`]: validated when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "V: Projective + serde::Serialize + serde::de::DeserializeOwned")]
struct NurbsData<V: Projective> {
    knots: KnotVector,
    points: Vec<V>,
    weights: Vec<f64>,
}

#[cfg(feature = "serde")]
impl<V: Projective> TryFrom<NurbsData<V>> for NurbsCurve<V> {
    type Error = Error;
    fn try_from(d: NurbsData<V>) -> Result<Self> {
        NurbsCurve::new(d.knots, d.points, d.weights)
    }
}

#[cfg(feature = "serde")]
impl<V: Projective> From<NurbsCurve<V>> for NurbsData<V> {
    fn from(c: NurbsCurve<V>) -> Self {
        NurbsData {
            knots: c.h.knots().clone(),
            points: c.points,
            weights: c.weights,
        }
    }
}

impl<V: Projective> NurbsCurve<V> {
    /// A NURBS curve from knots, control points and weights.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for wrong counts; [`Error::NonFinite`];
    /// [`Error::VanishingDenominator`] if `Σ N_i w_i` has a zero in the domain.
    pub fn new(knots: KnotVector, points: Vec<V>, weights: Vec<f64>) -> Result<Self> {
        if weights.len() != points.len() {
            return Err(Error::LengthMismatch {
                what: "weights",
                expected: points.len(),
                got: weights.len(),
            });
        }
        check_finite("control points", &points)?;
        crate::vector::check_weights(&weights)?;
        let hp: Vec<V::Homogeneous> = points
            .iter()
            .zip(&weights)
            .map(|(p, w)| p.lift(*w))
            .collect();
        crate::vector::check_result("homogeneous points", &hp)?;
        let h = BSplineCurve::new(knots, hp)?;
        check_denominator(&h, &weights)?;
        Ok(NurbsCurve { points, weights, h })
    }

    /// The curve whose homogeneous B-spline is `h`.
    ///
    /// # Errors
    /// [`Error::VanishingDenominator`]; [`Error::NumericOverflow`] when a
    /// projected point is not finite (a tiny weight).
    pub fn from_homogeneous(h: BSplineCurve<V::Homogeneous>) -> Result<Self> {
        let (points, weights): (Vec<V>, Vec<f64>) = h
            .points()
            .iter()
            .map(|q| {
                let w = V::weight(*q);
                (
                    if w == 0.0 {
                        V::head(*q)
                    } else {
                        V::project(*q)
                    },
                    w,
                )
            })
            .unzip();
        crate::vector::check_result("projected control points", &points)?;
        check_denominator(&h, &weights)?;
        Ok(NurbsCurve { points, weights, h })
    }

    /// Replaces control point `i`, keeping its weight; only
    /// `[t_i, t_{i+n+1}]` changes (local control, lecture §5.2). The curve is
    /// edited in place (no new curve per edit).
    ///
    /// ```
    /// use casteljau::NurbsCurve;
    /// use glam::DVec2;
    /// let mut c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// c.set_point(0, DVec2::new(2.0, 0.0))?;
    /// assert_eq!(c.points()[0], DVec2::new(2.0, 0.0));
    /// assert_eq!(c.eval(0.0), DVec2::new(2.0, 0.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`];
    /// [`Error::NumericOverflow`] for a point whose homogeneous form
    /// overflows; the curve is unchanged on error.
    pub fn set_point(&mut self, i: usize, p: V) -> Result<()> {
        let w = self.weights.get(i).copied().unwrap_or(1.0);
        let h = crate::vector::lift_control(i, self.points.len(), p, w)?;
        self.h.set_point(i, h)?;
        self.points[i] = p;
        Ok(())
    }

    /// Replaces weight `i`, keeping the point (lecture §5.2: a larger weight
    /// pulls the curve towards its point).
    ///
    /// ```
    /// use casteljau::{KnotVector, NurbsCurve};
    /// use glam::DVec2;
    /// let k = KnotVector::clamped(3, 2, 0.0, 1.0)?;
    /// let mut c = NurbsCurve::new(k, vec![DVec2::ZERO, DVec2::Y, DVec2::X], vec![1.0; 3])?;
    /// let before = c.eval(0.5);
    /// c.set_weight(1, 4.0)?;
    /// assert!(c.eval(0.5).distance(DVec2::Y) < before.distance(DVec2::Y));
    /// assert!(c.set_weight(1, -5.0).is_err()); // the denominator would vanish
    /// assert_eq!(c.weights()[1], 4.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`];
    /// [`Error::NumericOverflow`] for a homogeneous point that overflows;
    /// [`Error::VanishingDenominator`] if the denominator would vanish in the
    /// domain; the curve is unchanged on error.
    pub fn set_weight(&mut self, i: usize, w: f64) -> Result<()> {
        let p = self.points.get(i).copied().unwrap_or_default();
        let h = crate::vector::lift_control(i, self.points.len(), p, w)?;
        let old = self.weights[i];
        self.weights[i] = w;
        let checked = check_denominator(&self.h, &self.weights);
        if let Err(e) = checked {
            self.weights[i] = old;
            return Err(e);
        }
        if let Err(e) = self.h.set_point(i, h) {
            self.weights[i] = old;
            return Err(e);
        }
        Ok(())
    }

    /// The control points.
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// The weights.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The knot vector.
    pub fn knots(&self) -> &KnotVector {
        self.h.knots()
    }

    /// The degree.
    pub fn degree(&self) -> usize {
        self.h.degree()
    }

    /// The domain.
    pub fn domain(&self) -> Interval {
        self.h.domain()
    }

    /// The homogeneous B-spline.
    pub fn homogeneous(&self) -> &BSplineCurve<V::Homogeneous> {
        &self.h
    }

    /// `F(u)`: homogeneous evaluation, then the projection (lecture §5.2).
    #[inline]
    pub fn eval(&self, u: f64) -> V {
        V::project(self.h.eval(u))
    }

    /// [`NurbsCurve::eval`] refusing parameters outside the domain.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`]; [`Error::NumericOverflow`] for a
    /// point beyond the f64 range (a curve that reaches past it).
    pub fn eval_checked(&self, u: f64) -> Result<V> {
        crate::vector::check_point("NURBS point", V::project(self.h.eval_checked(u)?))
    }

    /// Batch evaluation into `out`: the homogeneous batch (with the
    /// B-spline's span caching) in chunks of 256 on the stack, each chunk
    /// then projected; no allocation.
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let mut out = [DVec2::ZERO; 5];
    /// c.eval_many(&[0.0, 0.25, 0.5, 0.75, 1.0], &mut out)?;
    /// assert!(out.iter().all(|p| (p.length() - 1.0).abs() < 1e-15));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::eval_many`]; [`Error::VanishingDenominator`] outside the domain.
    pub fn eval_many(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        if out.len() != params.len() {
            return Err(Error::LengthMismatch {
                what: "output points",
                expected: params.len(),
                got: out.len(),
            });
        }
        // Each homogeneous point projected as it is stored. Divided, not
        // multiplied by a reciprocal: the same bits as `eval`.
        let mut cache = crate::curve::bspline::SpanCache::new(self.h.knots());
        let outside = self
            .h
            .eval_many_unchecked(params, out, &mut cache, V::project);
        // Inside the domain the denominator is positive and the points finite.
        if outside {
            check_scalars("parameters", params)?;
            if let Some(i) = out.iter().position(|p| !p.is_finite_vec()) {
                // a vanishing denominator, or an overflow far outside
                if V::weight(self.h.eval(params[i])) == 0.0 {
                    return Err(Error::VanishingDenominator { at: params[i] });
                }
            }
            crate::vector::check_result("NURBS evaluation", out)?;
        }
        Ok(())
    }

    /// [`NurbsCurve::eval_many`] on rayon's thread pool, in chunks of 4096
    /// parameters, each with its own span cache (feature `parallel`).
    ///
    /// ```
    /// use casteljau::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let u: Vec<f64> = (0..10_000).map(|i| i as f64 / 9_999.0).collect();
    /// let mut out = vec![DVec2::ZERO; u.len()];
    /// c.eval_many_par(&u, &mut out)?;
    /// assert!(out.iter().all(|p| (p.length() - 1.0).abs() < 1e-15));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`NurbsCurve::eval_many`].
    #[cfg(feature = "parallel")]
    pub fn eval_many_par(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        crate::vector::par_chunked(params, out, |p, o| self.eval_many(p, o))
    }

    /// The derivatives of order `0..=k` at `u` into `out` (length `k + 1`),
    /// by the Leibniz rule on the homogeneous derivatives, refusing
    /// parameters outside the domain (the trait method
    /// [`crate::curve::ParamCurveDeriv::derivs`] extrapolates instead).
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let mut d = [DVec2::ZERO; 3];
    /// c.derivs_checked(0.1, &mut d)?;
    /// assert!(d[0].dot(d[1]).abs() < 1e-13); // tangent ⟂ radius
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`]; [`Error::ParameterOutOfRange`]; [`Error::VanishingDenominator`].
    pub fn derivs_checked(&self, u: f64, out: &mut [V]) -> Result<()> {
        let mut a = crate::vector::try_vec("derivatives", out.len(), V::Homogeneous::zero())?;
        self.h.derivs_checked(u, &mut a)?;
        rational_derivs::<V>(&a, out, u)
    }

    /// The `k`-th derivative at `u`, refusing parameters outside the domain.
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// assert!(c.deriv_checked(0.3, 1)?.dot(c.eval(0.3)).abs() < 1e-13);
    /// assert!(c.deriv_checked(1.5, 1).is_err());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`NurbsCurve::derivs_checked`]; [`Error::TooLarge`] for `k` above
    /// [`MAX_DERIVATIVE_ORDER`](crate::curve::rational::MAX_DERIVATIVE_ORDER);
    /// [`Error::NumericOverflow`] when an order overflows.
    pub fn deriv_checked(&self, u: f64, k: usize) -> Result<V> {
        crate::curve::rational::check_derivative_order(k)?;
        let mut out = crate::vector::try_vec("derivatives", k + 1, V::zero())?;
        self.derivs_checked(u, &mut out)?;
        Ok(out[k])
    }

    /// The `k`-th derivative at `u`; outside the domain the first or last
    /// piece extrapolates, as [`NurbsCurve::eval`] does. Not finite where
    /// the denominator vanishes or `u` is not finite.
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// assert!(c.deriv(0.3, 1).dot(c.eval(0.3)).abs() < 1e-13);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn deriv(&self, u: f64, k: usize) -> V {
        if k < 8 {
            let mut out = [V::zero(); 8];
            crate::curve::ParamCurveDeriv::derivs(self, u, &mut out[..=k]);
            return out[k];
        }
        if crate::curve::rational::check_derivative_order(k).is_err() {
            return crate::vector::nan();
        }
        let mut out = alloc::vec![V::zero(); k + 1];
        crate::curve::ParamCurveDeriv::derivs(self, u, &mut out);
        out[k]
    }

    /// Inserts a knot (Boehm in homogeneous space); the curve is unchanged.
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let r = c.insert_knot(0.6)?;
    /// assert!((r.eval(0.62) - c.eval(0.62)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::insert_knot`].
    pub fn insert_knot(&self, knot: f64) -> Result<Self> {
        Self::from_homogeneous(self.h.insert_knot(knot)?)
    }

    /// Inserts many knots at once (refinement in homogeneous space).
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let r = c.refine(&[0.1, 0.6, 0.9])?;
    /// assert_eq!(r.points().len(), 12);
    /// assert!((r.eval(0.95).length() - 1.0).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::refine`].
    pub fn refine(&self, knots: &[f64]) -> Result<Self> {
        Self::from_homogeneous(self.h.refine(knots)?)
    }

    /// Removes one copy of an interior knot within `tol`, measured on the
    /// homogeneous control points `(w d, w)` (see [`BSplineCurve::remove_knot`]).
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let r = c.insert_knot(0.6)?.remove_knot(0.6, 1e-12)?;
    /// assert!(r.error < 1e-14);
    /// assert_eq!(r.curve.points().len(), 9);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::remove_knot`]; [`Error::VanishingDenominator`].
    pub fn remove_knot(&self, knot: f64, tol: f64) -> Result<KnotRemoval<Self>> {
        let KnotRemoval { curve, error } = self.h.remove_knot(knot, tol)?;
        Ok(KnotRemoval {
            curve: Self::from_homogeneous(curve)?,
            error,
        })
    }

    /// Degree elevation in homogeneous space.
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let e = c.elevate()?;
    /// assert_eq!(e.degree(), 3);
    /// assert!((e.eval(0.3).length() - 1.0).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::elevate`].
    pub fn elevate(&self) -> Result<Self> {
        Self::from_homogeneous(self.h.elevate()?)
    }

    /// The rational Bézier segments of the curve over its domain.
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let s = c.to_rational_bezier_spline()?;
    /// assert_eq!(s.len(), 4);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::to_bezier_spline`].
    pub fn to_rational_bezier_spline(&self) -> Result<RationalBezierSpline<V>> {
        let s = self.h.to_bezier_spline()?;
        let segs = s
            .segments()
            .iter()
            .map(|seg| RationalBezierCurve::from_homogeneous(seg.clone()))
            .collect::<Result<Vec<_>>>()?;
        RationalBezierSpline::new(segs)
    }
}

impl NurbsCurve<DVec2> {
    /// The exact circle of centre `center` and radius `r > 0` as a quadratic
    /// NURBS over `[0, 1]`: the nine points of the circumscribed square's
    /// corners and edge midpoints, weights `1, 1/√2, 1, …`, knots
    /// `0,0,0, ¼,¼, ½,½, ¾,¾, 1,1,1` (lecture L2366-L2370 as one NURBS).
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] for `r ≤ 0`.
    pub fn circle(center: DVec2, r: f64) -> Result<Self> {
        check_finite("centre", &[center])?;
        check_scalar("radius", r)?;
        if r <= 0.0 {
            return Err(Error::ParameterOutOfRange {
                what: "radius",
                value: r,
            });
        }
        let s = core::f64::consts::FRAC_1_SQRT_2;
        let dirs = [
            (1.0, 0.0),
            (1.0, 1.0),
            (0.0, 1.0),
            (-1.0, 1.0),
            (-1.0, 0.0),
            (-1.0, -1.0),
            (0.0, -1.0),
            (1.0, -1.0),
            (1.0, 0.0),
        ];
        let points = dirs
            .iter()
            .map(|&(x, y)| center + DVec2::new(x, y) * r)
            .collect();
        let weights = (0..9).map(|i| if i % 2 == 0 { 1.0 } else { s }).collect();
        let knots = KnotVector::new(
            alloc::vec![
                0.0, 0.0, 0.0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1.0, 1.0, 1.0
            ],
            2,
        )?;
        NurbsCurve::new(knots, points, weights)
    }

    /// An exact circular arc of any sweep `0 < |sweep| ≤ 2π` as a quadratic
    /// NURBS over `[0, 1]`: the arcs of [`crate::curve::conic::arc_spline`]
    /// joined with double knots.
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let a = NurbsCurve::arc(DVec2::ZERO, 2.0, 0.0, 4.0)?; // four radians: three arcs
    /// assert!((a.eval(1.0) - DVec2::new(2.0 * 4f64.cos(), 2.0 * 4f64.sin())).length() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`crate::curve::conic::arc_spline`].
    pub fn arc(center: DVec2, r: f64, start: f64, sweep: f64) -> Result<Self> {
        let s = crate::curve::conic::arc_spline(center, r, start, sweep)?;
        let k = s.len();
        let mut points = Vec::with_capacity(2 * k + 1);
        let mut weights = Vec::with_capacity(2 * k + 1);
        for (i, seg) in s.segments().iter().enumerate() {
            let skip = usize::from(i > 0);
            points.extend_from_slice(&seg.points()[skip..]);
            weights.extend_from_slice(&seg.weights()[skip..]);
        }
        let breaks: Vec<f64> = (0..=k).map(|i| i as f64 / k as f64).collect();
        let knots = KnotVector::from_bezier_breaks(&breaks, 2)?;
        NurbsCurve::new(knots, points, weights)
    }
}

/// Checks that `Σ N_i w_i` does not vanish on the domain: trivially when
/// the weights share a sign, otherwise piece by piece in Bézier form.
fn check_denominator<H: Vector>(h: &BSplineCurve<H>, weights: &[f64]) -> Result<()> {
    if weights.iter().all(|w| *w > 0.0) || weights.iter().all(|w| *w < 0.0) {
        return Ok(());
    }
    let wcurve = BSplineCurve::new(h.knots().clone(), weights.to_vec())?;
    if h.degree() == 0 {
        return match weights.iter().position(|w| *w == 0.0) {
            Some(_) => Err(Error::VanishingDenominator {
                at: h.domain().start(),
            }),
            None => Ok(()),
        };
    }
    for seg in wcurve.to_bezier_spline()?.segments() {
        match crate::curve::bezier::bernstein_roots(seg.points(), 1e-12) {
            Ok(r) if r.is_empty() => {}
            Ok(r) => {
                return Err(Error::VanishingDenominator {
                    at: seg.domain().global(r[0]),
                });
            }
            Err(_) => {
                return Err(Error::VanishingDenominator {
                    at: seg.domain().start(),
                });
            }
        }
    }
    Ok(())
}

impl<V: Projective> crate::curve::ParamCurve for NurbsCurve<V> {
    type Point = V;
    fn domain(&self) -> Interval {
        NurbsCurve::domain(self)
    }
    fn eval(&self, t: f64) -> V {
        NurbsCurve::eval(self, t)
    }
}

impl<V: Projective> crate::curve::ParamCurveDeriv for NurbsCurve<V> {
    fn deriv(&self, t: f64, k: usize) -> V {
        NurbsCurve::deriv(self, t, k)
    }
    /// The Leibniz rule on the homogeneous derivatives, on the stack up to
    /// order 7; not finite where the denominator vanishes.
    fn derivs(&self, t: f64, out: &mut [V]) {
        if out.is_empty() {
            return;
        }
        let ok = if out.len() <= 8 {
            let mut a = [V::Homogeneous::zero(); 8];
            crate::curve::ParamCurveDeriv::derivs(&self.h, t, &mut a[..out.len()]);
            rational_derivs::<V>(&a[..out.len()], out, t).is_ok()
        } else {
            let mut a = alloc::vec![V::Homogeneous::zero(); out.len()];
            crate::curve::ParamCurveDeriv::derivs(&self.h, t, &mut a);
            rational_derivs::<V>(&a, out, t).is_ok()
        };
        if !ok {
            out.iter_mut().for_each(|o| *o = crate::vector::nan());
        }
    }
}

impl<V: Projective> crate::curve::ParamCurveBezier for NurbsCurve<V> {
    /// The rational Bézier pieces of the non-empty spans, from the
    /// homogeneous B-spline's pieces.
    fn for_each_piece(&self, visit: &mut dyn FnMut(crate::curve::BezierPiece<'_, V>)) {
        let mut weighted: Vec<V> = Vec::new();
        let mut weights: Vec<f64> = Vec::new();
        crate::curve::ParamCurveBezier::for_each_piece(&self.h, &mut |p| {
            weighted.clear();
            weights.clear();
            weighted.extend(p.weighted_points().iter().map(|h| V::head(*h)));
            weights.extend(p.weighted_points().iter().map(|h| V::weight(*h)));
            visit(crate::curve::BezierPiece::rational(
                alloc::borrow::Cow::Borrowed(&weighted),
                alloc::borrow::Cow::Borrowed(&weights),
                p.domain(),
            ));
        });
    }
}

crate::curve::traits::impl_piecewise_capabilities!(NurbsCurve<V: Projective>);

impl<V: Projective> crate::curve::ParamCurveSplit for NurbsCurve<V> {
    /// The homogeneous B-spline split at `t` (full-multiplicity insertion).
    fn split(&self, t: f64) -> Result<(Self, Self)> {
        let (l, r) = self.h.split(t)?;
        Ok((Self::from_homogeneous(l)?, Self::from_homogeneous(r)?))
    }
    /// Knots reflected in the domain, points and weights in reverse order.
    fn reverse(&self) -> Result<Self> {
        let knots = self.h.reverse()?.knots().clone();
        let points: Vec<V> = self.points.iter().rev().copied().collect();
        let weights: Vec<f64> = self.weights.iter().rev().copied().collect();
        NurbsCurve::new(knots, points, weights)
    }
    fn with_domain(&self, to: Interval) -> Result<Self> {
        let knots = self.h.with_domain(to)?.knots().clone();
        NurbsCurve::new(knots, self.points.clone(), self.weights.clone())
    }
}
