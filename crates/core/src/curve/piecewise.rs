//! Piecewise curves: segments of any curve type whose parameter intervals
//! chain, `[u_0, u_1], [u_1, u_2], …` (lecture Def. 3.3, §5.1.6). Domain,
//! segment lookup, evaluation, derivatives, geometric continuity at the
//! joins and every capability trait are written here once;
//! [`crate::BezierSpline`] and [`crate::RationalBezierSpline`] are this type
//! over Bézier and rational Bézier segments, with their constructions in
//! [`crate::curve::bezier_spline`] and [`crate::curve::rational_spline`].

use alloc::vec::Vec;

use crate::curve::frame::{Continuity, geometric_continuity};
use crate::curve::piece::BezierPiece;
use crate::curve::{ParamCurve, ParamCurveBezier, ParamCurveDeriv, ParamCurveSplit};
use crate::error::{Error, Result};
use crate::interval::Interval;

/// A curve made of segments whose intervals chain exactly. Segments may
/// have different degrees; positions need not agree at the joins (C0 is a
/// property that the continuity tests report, not a requirement).
///
/// ```
/// use casteljau::curve::Piecewise;
/// use casteljau::{BezierCurve, Interval};
/// use glam::DVec2;
/// let a = BezierCurve::with_interval(vec![DVec2::ZERO, DVec2::X, DVec2::ONE], Interval::new(0.0, 1.0)?)?;
/// let b = BezierCurve::with_interval(vec![DVec2::ONE, DVec2::new(1.0, 2.0)], Interval::new(1.0, 3.0)?)?;
/// let s = Piecewise::new(vec![a, b])?;
/// assert_eq!(s.breaks(), vec![0.0, 1.0, 3.0]);
/// assert_eq!(s.segment_index(1.0), 1); // half-open intervals: a join belongs to the right
/// assert_eq!(s.eval(2.0), DVec2::new(1.0, 1.5));
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "Vec<C>",
        into = "Vec<C>",
        bound = "C: ParamCurve + Clone + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct Piecewise<C> {
    pub(crate) segments: Vec<C>,
}

impl<C: ParamCurve> TryFrom<Vec<C>> for Piecewise<C> {
    type Error = Error;
    fn try_from(v: Vec<C>) -> Result<Self> {
        Piecewise::new(v)
    }
}

impl<C> From<Piecewise<C>> for Vec<C> {
    fn from(s: Piecewise<C>) -> Self {
        s.segments
    }
}

impl<C: ParamCurve> Piecewise<C> {
    /// A piecewise curve from segments whose intervals chain exactly.
    ///
    /// # Errors
    /// [`Error::TooShort`] for no segments; [`Error::DoesNotChain`] if a
    /// segment does not start where its predecessor ends.
    pub fn new(segments: Vec<C>) -> Result<Self> {
        Self::check_chain(&segments)?;
        Ok(Piecewise { segments })
    }

    /// Segments known to chain (crate-internal constructions).
    pub(crate) fn from_chained(segments: Vec<C>) -> Self {
        debug_assert!(Self::check_chain(&segments).is_ok());
        Piecewise { segments }
    }

    fn check_chain(segments: &[C]) -> Result<()> {
        if segments.is_empty() {
            return Err(Error::TooShort {
                what: "segments",
                needed: 1,
                got: 0,
            });
        }
        match segments
            .windows(2)
            .position(|w| w[0].domain().end() != w[1].domain().start())
        {
            Some(i) => Err(Error::DoesNotChain {
                what: "segment intervals",
                index: i + 1,
            }),
            None => Ok(()),
        }
    }

    /// The segments.
    pub fn segments(&self) -> &[C] {
        &self.segments
    }

    /// The segments, owned.
    pub fn into_segments(self) -> Vec<C> {
        self.segments
    }

    /// The number of segments.
    pub fn len(&self) -> usize {
        self.segments.len()
    }

    /// Always false: a piecewise curve has at least one segment.
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The break points `u_0 < u_1 < … < u_L`.
    pub fn breaks(&self) -> Vec<f64> {
        let mut b: Vec<f64> = self.segments.iter().map(|s| s.domain().start()).collect();
        b.push(self.domain().end());
        b
    }

    /// The whole parameter domain `[u_0, u_L]`.
    pub fn domain(&self) -> Interval {
        let a = self.segments[0].domain().start();
        let b = self.segments[self.segments.len() - 1].domain().end();
        // Chained non-empty intervals increase, so this cannot fail.
        Interval::new(a, b).unwrap_or(Interval::UNIT)
    }

    /// The index of the segment that evaluates `u`: the one whose half-open
    /// interval `[u_i, u_{i+1})` holds it, the last one at the right end and
    /// beyond, the first one before the start. O(log L).
    pub fn segment_index(&self, u: f64) -> usize {
        let i = self.segments.partition_point(|s| s.domain().start() <= u);
        i.saturating_sub(1)
    }

    /// `F(u)`: the segment of [`Piecewise::segment_index`] evaluated at `u`
    /// (outside the domain the first or last segment extrapolates as its
    /// type does).
    pub fn eval(&self, u: f64) -> C::Point {
        self.segments[self.segment_index(u)].eval(u)
    }

    /// Evaluates at every parameter into `out` (same length); the segment
    /// of each parameter is looked for next to the previous one's first, so
    /// sorted parameters cost O(1) each. Outside the domain the first or last
    /// segment extrapolates, as [`Piecewise::eval`] does.
    ///
    /// ```
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::new(2.0, 1.0), DVec2::new(2.0, 0.0)];
    /// let s = BezierSpline::from_joined_points(&p, 2, &[0.0, 1.0, 2.0])?;
    /// let mut out = [DVec2::ZERO; 3];
    /// s.eval_many(&[0.0, 1.0, 2.0], &mut out)?;
    /// assert_eq!(out, [p[0], p[2], p[4]]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`]; [`Error::NonFinite`] for a non-finite parameter.
    pub fn eval_many(&self, params: &[f64], out: &mut [C::Point]) -> Result<()> {
        if out.len() != params.len() {
            return Err(Error::LengthMismatch {
                what: "output points",
                expected: params.len(),
                got: out.len(),
            });
        }
        crate::vector::check_scalars("parameters", params)?;
        let last = self.segments.len() - 1;
        let mut i = 0;
        for (o, &u) in out.iter_mut().zip(params) {
            let seg = &self.segments[i];
            let inside =
                (i == 0 || seg.domain().start() <= u) && (i == last || u < seg.domain().end());
            if !inside {
                i = if i < last
                    && u >= seg.domain().end()
                    && self.segments[i + 1].domain().end() > u
                {
                    i + 1
                } else {
                    self.segment_index(u)
                };
            }
            *o = self.segments[i].eval(u);
        }
        crate::vector::check_result("piecewise evaluation", out)
    }

    /// [`Piecewise::eval_many`] on rayon's thread pool in chunks of 4096
    /// parameters (feature `parallel`).
    ///
    /// # Errors
    /// As [`Piecewise::eval_many`].
    #[cfg(feature = "parallel")]
    pub fn eval_many_par(&self, params: &[f64], out: &mut [C::Point]) -> Result<()>
    where
        C: Sync,
    {
        crate::vector::par_chunked(params, out, |p, o| self.eval_many(p, o))
    }

    /// The two segments of join `join` (between segments `join` and `join + 1`).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] unless `join + 1 < len`.
    pub fn join(&self, join: usize) -> Result<(&C, &C)> {
        if join + 1 >= self.segments.len() {
            return Err(Error::IndexOutOfRange {
                what: "join",
                index: join,
                len: self.segments.len().saturating_sub(1),
            });
        }
        Ok((&self.segments[join], &self.segments[join + 1]))
    }
}

impl<C: ParamCurveDeriv> Piecewise<C> {
    /// The `k`-th derivative at `u` from the segment of
    /// [`Piecewise::segment_index`] (the right-hand one at a join).
    pub fn deriv(&self, u: f64, k: usize) -> C::Point {
        self.segments[self.segment_index(u)].deriv(u, k)
    }

    /// The geometric continuity of join `join` (see [`geometric_continuity`]):
    /// `F, F', F''` of the left segment at its end against `G, G', G''` of
    /// the right one at its start (lecture Def. 6.6, Thm. 6.8).
    ///
    /// ```
    /// use casteljau::NurbsCurve;
    /// use glam::DVec2;
    /// let s = NurbsCurve::circle(DVec2::ZERO, 1.0)?.to_rational_bezier_spline()?;
    /// let c = s.geometric_continuity(0, 1e-12)?.unwrap();
    /// assert_eq!(c.order, 2);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] and the errors of [`geometric_continuity`]
    /// (a non-finite derivative is [`Error::NonFinite`]).
    pub fn geometric_continuity(&self, join: usize, tol: f64) -> Result<Option<Continuity>> {
        let (f, g) = self.join(join)?;
        let mut l = [C::Point::default(); 3];
        let mut r = [C::Point::default(); 3];
        f.derivs(f.domain().end(), &mut l);
        g.derivs(g.domain().start(), &mut r);
        geometric_continuity(&l, &r, tol)
    }
}

impl<C: ParamCurve> ParamCurve for Piecewise<C> {
    type Point = C::Point;
    fn domain(&self) -> Interval {
        Piecewise::domain(self)
    }
    fn eval(&self, t: f64) -> C::Point {
        Piecewise::eval(self, t)
    }
}

impl<C: ParamCurveDeriv> ParamCurveDeriv for Piecewise<C> {
    fn deriv(&self, t: f64, k: usize) -> C::Point {
        Piecewise::deriv(self, t, k)
    }
    fn derivs(&self, t: f64, out: &mut [C::Point]) {
        self.segments[self.segment_index(t)].derivs(t, out)
    }
}

impl<C: ParamCurveBezier> ParamCurveBezier for Piecewise<C> {
    fn for_each_piece(&self, visit: &mut dyn FnMut(BezierPiece<'_, C::Point>)) {
        for s in &self.segments {
            s.for_each_piece(visit);
        }
    }
}

impl<C: ParamCurveBezier> crate::curve::ParamCurveArclen for Piecewise<C> {}
impl<C: ParamCurveBezier> crate::curve::ParamCurveNearest for Piecewise<C> {}
impl<C: ParamCurveBezier> crate::curve::ParamCurveFlatten for Piecewise<C> {}
impl<C: ParamCurveBezier> crate::curve::ParamCurveBounds for Piecewise<C> {}

impl<C: ParamCurveSplit + Clone> ParamCurveSplit for Piecewise<C> {
    /// At a break the segments are shared out; inside a segment that
    /// segment is split.
    fn split(&self, t: f64) -> Result<(Self, Self)> {
        crate::vector::check_scalar("split parameter", t)?;
        let d = self.domain();
        if !(t > d.start() && t < d.end()) {
            return Err(Error::ParameterOutOfRange {
                what: "split parameter (strictly inside the domain)",
                value: t,
            });
        }
        let i = self.segment_index(t);
        let mut left: Vec<C> = self.segments[..i].to_vec();
        let mut right: Vec<C> = Vec::with_capacity(self.segments.len() - i);
        if self.segments[i].domain().start() == t {
            right.push(self.segments[i].clone());
        } else {
            let (a, b) = self.segments[i].split(t)?;
            left.push(a);
            right.push(b);
        }
        right.extend_from_slice(&self.segments[i + 1..]);
        Ok((
            Piecewise::from_chained(left),
            Piecewise::from_chained(right),
        ))
    }

    /// Every segment reversed and moved to its reflected interval, in
    /// reverse order.
    fn reverse(&self) -> Result<Self> {
        let d = self.domain();
        let mut out = Vec::with_capacity(self.segments.len());
        let mut start = d.start();
        for seg in self.segments.iter().rev() {
            // The reflected breaks, exact at the ends.
            let end = d.reflect(seg.domain().start());
            let to = Interval::new(start, end)?;
            out.push(seg.reverse()?.with_domain(to)?);
            start = end;
        }
        Piecewise::new(out)
    }

    /// Every break mapped by the affine map of the domain onto `to`.
    fn with_domain(&self, to: Interval) -> Result<Self> {
        let d = self.domain();
        let n = self.segments.len();
        let mut out = Vec::with_capacity(n);
        let mut start = to.start();
        for (k, seg) in self.segments.iter().enumerate() {
            let end = if k + 1 == n {
                to.end()
            } else {
                to.global(d.local(seg.domain().end()))
            };
            out.push(seg.with_domain(Interval::new(start, end)?)?);
            start = end;
        }
        Piecewise::new(out)
    }
}
