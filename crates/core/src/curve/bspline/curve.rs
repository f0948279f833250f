//! B-spline curves: de Boor evaluation, batches with span caching,
//! derivatives (lecture §4.2, Def. 4.2, eq. 4.4, Thm. 4.1; §4.5.1,
//! Algorithm 4.1, eq. 4.12).

use alloc::borrow::Cow;
use alloc::boxed::Box;
use alloc::vec::Vec;

use once_cell::race::OnceBox;

use super::knots::KnotVector;
use crate::curve::{BezierPiece, ParamCurve, ParamCurveBezier, ParamCurveDeriv};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::basis_derivs_on_span;
use crate::vector::{Vector, check_finite, check_result, check_scalar, check_scalars};

/// A B-spline curve `F(u) = Σ_{i=0}^{m−1} N_i^n(u) d_i` with de Boor points
/// `d_i` (lecture Def. 4.2, eq. 4.4), over any [`Vector`] type.
///
/// The domain is that of the knot vector, `[t_n, t_m]`. [`BSplineCurve::eval`]
/// extrapolates the end pieces outside it; [`BSplineCurve::eval_checked`]
/// refuses such parameters; [`BSplineCurve::eval_clamped`] clamps them.
///
/// ```
/// use casteljau::{BSplineCurve, KnotVector};
/// use glam::DVec2;
/// // lecture L1676: n = 3, T = (0,0,0,0,1,2,3,3,3,3), u = 3/2:
/// // F(3/2) = (d1 + 15 d2 + 15 d3 + d4)/32
/// let d: Vec<DVec2> = (0..6).map(|i| DVec2::new(i as f64, (i * i) as f64)).collect();
/// let t = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0], 3)?;
/// let c = BSplineCurve::new(t, d.clone())?;
/// let want = (d[1] + d[2] * 15.0 + d[3] * 15.0 + d[4]) / 32.0;
/// assert_eq!(c.de_boor(1.5)?.point(), want); // the textbook construction, exact here
/// assert!((c.eval(1.5) - want).length() < 1e-14); // the fast path, to rounding
/// assert_eq!(c.eval(0.0), d[0]); // clamped ends interpolate (lecture Thm. 4.4)
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "BSplineData<V>",
        into = "BSplineData<V>",
        bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct BSplineCurve<V: Vector> {
    knots: KnotVector,
    points: Vec<V>,
    /// Every piece in Bézier form, so that evaluation needs no division but
    /// one: derived from knots and points when first needed (a curve that is
    /// built and not evaluated, an interpolant handed on, costs nothing
    /// more), dropped by every edit.
    pieces: OnceBox<PieceTable<V>>,
}

/// Curves are equal when their knots and de Boor points are (the pieces
/// follow from them).
impl<V: Vector> PartialEq for BSplineCurve<V> {
    fn eq(&self, other: &Self) -> bool {
        self.knots == other.knots && self.points == other.points
    }
}

/// The serialized form of a [`BSplineCurve`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned")]
struct BSplineData<V: Vector> {
    knots: KnotVector,
    points: Vec<V>,
}

#[cfg(feature = "serde")]
impl<V: Vector> TryFrom<BSplineData<V>> for BSplineCurve<V> {
    type Error = Error;
    fn try_from(d: BSplineData<V>) -> Result<Self> {
        BSplineCurve::new(d.knots, d.points)
    }
}

#[cfg(feature = "serde")]
impl<V: Vector> From<BSplineCurve<V>> for BSplineData<V> {
    fn from(c: BSplineCurve<V>) -> Self {
        BSplineData {
            knots: c.knots,
            points: c.points,
        }
    }
}

/// The de Boor scheme at one parameter (lecture Algorithm 4.1, eq. 4.12,
/// Figs. 4.11-4.15): level `k` holds `d_{j−n+k}^k … d_j^k` and the ratios
/// `α_i^k = (u − t_i)/(t_{i+n+1−k} − t_i)` that made them,
/// `d_i^k = (1 − α) d_{i−1}^{k−1} + α d_i^{k−1}`.
#[derive(Clone, Debug, PartialEq)]
pub struct DeBoorScheme<V: Vector> {
    span: usize,
    degree: usize,
    param: f64,
    levels: Vec<Vec<V>>,
    alphas: Vec<Vec<f64>>,
}

impl<V: Vector> DeBoorScheme<V> {
    /// The span `j` with `t_j ≤ u < t_{j+1}`.
    pub fn span(&self) -> usize {
        self.span
    }

    /// The parameter.
    pub fn param(&self) -> f64 {
        self.param
    }

    /// Level `k` (`0..=n`): `d_{j−n+k}^k … d_j^k` (level 0 holds the `n + 1`
    /// active de Boor points); empty beyond `n`.
    pub fn level(&self, k: usize) -> &[V] {
        self.levels.get(k).map_or(&[], |v| v.as_slice())
    }

    /// The ratios `α_i^k`, i = j−n+k..=j, of level `k ≥ 1` (empty for 0).
    pub fn alphas(&self, k: usize) -> &[f64] {
        if k == 0 {
            return &[];
        }
        self.alphas.get(k - 1).map_or(&[], |v| v.as_slice())
    }

    /// The curve point `d_j^n`.
    pub fn point(&self) -> V {
        self.levels[self.degree][0]
    }
}

impl<V: Vector> BSplineCurve<V> {
    /// A curve from its knot vector and `m = #knots − n − 1` de Boor points.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for the wrong number of points;
    /// [`Error::NonFinite`] for a NaN or infinite coordinate;
    /// [`Error::NumericOverflow`] for a knot span too short for the
    /// reciprocal of its length. Points anywhere in the f64 range are
    /// fine: pieces whose scaled form could overflow are evaluated by de
    /// Casteljau's scheme, within the convex hull.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let t = KnotVector::clamped(3, 2, 0.0, 1.0)?;
    /// let big = BSplineCurve::new(t, vec![0.0, 1.7e308, 1.0])?;
    /// assert_eq!(big.eval(0.5), 0.25 + 0.5 * 1.7e308);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn new(knots: KnotVector, points: Vec<V>) -> Result<Self> {
        if points.len() != knots.control_count() {
            return Err(Error::LengthMismatch {
                what: "de Boor points",
                expected: knots.control_count(),
                got: points.len(),
            });
        }
        check_finite("de Boor points", &points)?;
        // 1/(t_{j+1} − t_j) must be finite for every non-empty span
        let t = knots.knots();
        if t.windows(2)
            .any(|w| w[1] > w[0] && !(1.0 / (w[1] - w[0])).is_finite())
        {
            return Err(Error::NumericOverflow {
                what: "knot spans too short for f64 (subnormal lengths)",
            });
        }
        Ok(Self::from_parts(knots, points))
    }

    /// A curve from parts known to be valid.
    pub(crate) fn from_parts(knots: KnotVector, points: Vec<V>) -> Self {
        debug_assert_eq!(points.len(), knots.control_count());
        BSplineCurve {
            knots,
            points,
            pieces: OnceBox::new(),
        }
    }

    /// The pieces in Bézier form, built on first use.
    #[inline]
    pub(crate) fn pieces(&self) -> &PieceTable<V> {
        self.pieces
            .get_or_init(|| Box::new(PieceTable::build(&self.knots, &self.points)))
    }

    /// The clamped curve of degree `n` over `[0, 1]` with uniform interior
    /// knots: it starts at the first point and ends at the last.
    ///
    /// # Errors
    /// [`Error::TooShort`] for fewer than `n + 1` points; [`Error::NonFinite`].
    pub fn clamped_uniform(points: Vec<V>, degree: usize) -> Result<Self> {
        let knots = KnotVector::clamped(points.len(), degree, 0.0, 1.0)?;
        Self::new(knots, points)
    }

    /// The knot vector.
    pub fn knots(&self) -> &KnotVector {
        &self.knots
    }

    /// The de Boor points.
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// The degree `n`.
    pub fn degree(&self) -> usize {
        self.knots.degree()
    }

    /// The domain `[t_n, t_m]`.
    pub fn domain(&self) -> Interval {
        self.knots.domain()
    }

    /// Replaces de Boor point `i`; only `[t_i, t_{i+n+1}]` changes (local
    /// control, lecture Thm. 4.1.3).
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// let mut m = c.clone();
    /// m.set_point(0, 10.0)?;
    /// assert_eq!(m.eval(2.5), c.eval(2.5)); // d_0 acts on [t_0, t_4] = [0, 1] only
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`], [`Error::NonFinite`] (the curve is then
    /// unchanged).
    pub fn set_point(&mut self, i: usize, p: V) -> Result<()> {
        if i >= self.points.len() {
            return Err(Error::IndexOutOfRange {
                what: "de Boor point",
                index: i,
                len: self.points.len(),
            });
        }
        check_finite("de Boor point", core::slice::from_ref(&p))?;
        self.points[i] = p;
        self.pieces = OnceBox::new();
        Ok(())
    }

    /// `F(u)`: the span from the knot vector's lookup table (O(1)), then the
    /// piece in Bézier form, built from the polar form (lecture Thm. 4.2,
    /// §4.5.2), by the Bernstein sum (cubics) or Horner's scheme in Bernstein
    /// form: O(n), no allocation. The table of pieces and the span lookup
    /// are built by the first evaluation (O(m)) and kept until an edit. It
    /// agrees with de Boor's algorithm
    /// ([`BSplineCurve::de_boor`], lecture Algorithm 4.1) to rounding.
    /// Outside the domain the first or last polynomial piece is
    /// extrapolated; a NaN gives NaN.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// assert_eq!(c.eval(0.0), 0.0);
    /// assert_eq!(c.eval(3.0), 4.0);
    /// assert!((c.eval(1.5) - c.de_boor(1.5)?.point()).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    #[inline]
    pub fn eval(&self, u: f64) -> V {
        let j = self.knots.span_clamped(u);
        if self.degree() == 3 {
            // the common case inline: the piece's record holds its points
            // and span, so one index check reaches everything
            if let Some(c) = self.pieces().cubic.get(j.wrapping_sub(3)) {
                return c.eval(u);
            }
        }
        self.eval_on_span(j, u)
    }

    /// [`BSplineCurve::eval`] that refuses parameters outside the domain.
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 1.0, 3.0, 2.0], 2)?;
    /// assert!(c.eval_checked(1.5).is_err());
    /// assert_eq!(c.eval_clamped(1.5), 2.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] outside `[t_n, t_m]` (NaN included).
    pub fn eval_checked(&self, u: f64) -> Result<V> {
        let j = self.knots.span(u)?;
        Ok(self.eval_on_span(j, u))
    }

    /// `F(clamp(u, t_n, t_m))`; NaN gives the start point of the domain.
    pub fn eval_clamped(&self, u: f64) -> V {
        let d = self.domain();
        let v = if u.is_nan() {
            d.start()
        } else {
            u.clamp(d.start(), d.end())
        };
        self.eval(v)
    }

    /// The local parameter of `u` on span `j` (non-empty) of a curve of
    /// degree other than 3, by the stored reciprocal of its length
    /// ([`local_parameter`]).
    #[inline]
    fn local(&self, j: usize, u: f64) -> f64 {
        let t = self.knots.knots();
        local_parameter(u, t[j], t[j + 1], self.pieces().inv_len[j - self.degree()])
    }

    /// The point on span `j` (which must be non-empty) from its piece in
    /// Bernstein form: the Bernstein sum for cubics, Horner's scheme
    /// otherwise; exact at the span's ends.
    #[inline]
    pub(crate) fn eval_on_span(&self, j: usize, u: f64) -> V {
        let n = self.degree();
        if n == 0 {
            return self.points[j];
        }
        let w = n + 1;
        let k = j - n;
        let pieces = self.pieces();
        if pieces.direct {
            return self.eval_by_de_boor(j, u);
        }
        if n == 3 {
            return pieces.cubic[k].eval(u);
        }
        let x = self.local(j, u);
        let p = &pieces.points[k * w..(k + 1) * w];
        match n {
            1 => V::lerp(p[0], p[1], x),
            _ if pieces.is_plain(k) => plain_piece(p, x),
            _ => crate::kernel::bernstein_horner(p, x),
        }
    }

    /// The point on span `j` by the de Boor scheme (lecture Algorithm 4.1),
    /// for curves without a table of pieces; out of line, so that the
    /// evaluators that inline [`BSplineCurve::eval_on_span`] stay small.
    #[cold]
    #[inline(never)]
    fn eval_by_de_boor(&self, j: usize, u: f64) -> V {
        let n = self.degree();
        crate::curve::bezier::with_scratch(&self.points[j - n..=j], |p| {
            for level in 0..n {
                self.de_boor_step(j, p, level, u);
            }
            p[n]
        })
    }

    /// The whole de Boor scheme at `u` (for drawing the construction),
    /// with the ratios of each step.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let t = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0], 3)?;
    /// let c = BSplineCurve::new(t, vec![0.0, 0.0, 1.0, 0.0, 0.0, 0.0])?;
    /// let s = c.de_boor(1.5)?;
    /// // lecture L1676 (derived): level 1 is d2¹ = ¼d1 + ¾d2, d3¹ = ½d2 + ½d3, d4¹ = ¾d3 + ¼d4
    /// assert_eq!(s.alphas(1), &[0.75, 0.5, 0.25]);
    /// assert!((s.point() - c.eval(1.5)).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] outside the domain.
    pub fn de_boor(&self, u: f64) -> Result<DeBoorScheme<V>> {
        let j = self.knots.span(u)?;
        let n = self.degree();
        let t = self.knots.knots();
        let mut levels = alloc::vec![self.points[j - n..=j].to_vec()];
        let mut alphas = Vec::with_capacity(n);
        for k in 1..=n {
            let prev = &levels[k - 1];
            let mut lev = Vec::with_capacity(n + 1 - k);
            let mut al = Vec::with_capacity(n + 1 - k);
            for i in j - n + k..=j {
                let a = (u - t[i]) / (t[i + n + 1 - k] - t[i]);
                let q = i - (j - n + k); // index in this level; prev index q and q+1
                lev.push(V::lerp(prev[q], prev[q + 1], a));
                al.push(a);
            }
            levels.push(lev);
            alphas.push(al);
        }
        Ok(DeBoorScheme {
            span: j,
            degree: n,
            param: u,
            levels,
            alphas,
        })
    }

    /// `F(u) = Σ N_i^n(u) d_i` with the basis values of
    /// [`KnotVector::basis`] (lecture eq. 4.4); agrees with de Boor to rounding.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// assert!((c.eval_basis(1.2)? - c.eval(1.2)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] outside the domain.
    pub fn eval_basis(&self, u: f64) -> Result<V> {
        let n = self.degree();
        let mut b = alloc::vec![0.0; n + 1];
        let j = self.knots.basis(u, &mut b)?;
        Ok(b.iter()
            .zip(&self.points[j - n..=j])
            .fold(V::zero(), |acc, (w, p)| acc + *p * *w))
    }

    /// Evaluates at every parameter into `out` with span caching: the span
    /// of the previous parameter is tried first, then its successor, before
    /// a binary search, so sorted parameters cost O(1) per span lookup.
    /// Each point is evaluated on its piece's Bézier form, as in
    /// [`BSplineCurve::eval`]: O(n) per point, no allocation. Outside the
    /// domain the end pieces are extrapolated.
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 1.0, 3.0, 2.0, 5.0], 3)?;
    /// let u = [0.0, 0.25, 0.5, 1.0];
    /// let mut out = [0.0; 4];
    /// c.eval_many(&u, &mut out)?;
    /// assert_eq!(out[3], 5.0);
    /// assert_eq!(out[1], c.eval(0.25));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`]; [`Error::NonFinite`] for a non-finite
    /// parameter; [`Error::NumericOverflow`].
    pub fn eval_many(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        if params.len() != out.len() {
            return Err(Error::LengthMismatch {
                what: "output points",
                expected: params.len(),
                got: out.len(),
            });
        }
        let mut cache = SpanCache::new(&self.knots);
        if self.eval_many_unchecked(params, out, &mut cache, |p| p) {
            // Only a parameter outside the domain (or not finite) can give a
            // non-finite point: look closer then.
            check_scalars("parameters", params)?;
            crate::vector::check_result("batch evaluation", out)?;
        }
        Ok(())
    }

    /// [`BSplineCurve::eval_many`] on rayon's thread pool, in chunks of 4096
    /// parameters, each with its own span cache (feature `parallel`).
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 1.0, 3.0, 2.0, 5.0], 3)?;
    /// let u: Vec<f64> = (0..10_000).map(|i| i as f64 / 9_999.0).collect();
    /// let mut out = vec![0.0; u.len()];
    /// c.eval_many_par(&u, &mut out)?;
    /// assert_eq!(out[9_999], 5.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::eval_many`].
    #[cfg(feature = "parallel")]
    pub fn eval_many_par(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        crate::vector::par_chunked(params, out, |p, o| self.eval_many(p, o))
    }

    /// The batch loop of [`BSplineCurve::eval_many`] without the checks,
    /// with the caller's span cache (for chunked batches); each point goes
    /// through `map` as it is stored (NURBS project their homogeneous points
    /// there, in the same pass). Returns whether a parameter lies outside
    /// the domain (or is not finite).
    #[inline]
    pub(crate) fn eval_many_unchecked<W>(
        &self,
        params: &[f64],
        out: &mut [W],
        cache: &mut SpanCache<'_>,
        map: impl Fn(V) -> W,
    ) -> bool {
        let n = self.degree();
        let d = self.domain();
        let (d0, d1) = (d.start(), d.end());
        // One pass finds whether the parameters are sorted and all inside
        // the domain. Unsorted ones gain nothing from the span cache (its
        // branches then mispredict): they are evaluated one by one.
        let (mut sorted, mut outside) = (true, false);
        let mut prev = f64::NEG_INFINITY;
        for &u in params {
            sorted &= prev <= u;
            outside |= !(u >= d0 && u <= d1);
            prev = u;
        }
        if !sorted {
            for (o, &u) in out.iter_mut().zip(params) {
                *o = map(self.eval(u));
            }
            return outside;
        }
        if n == 3 && !self.pieces().direct {
            let pieces = self.pieces();
            // Runs of parameters in one span reuse its piece in power form,
            // derived once per run and kept in registers.
            let t = self.knots.knots();
            let mut i = 0;
            while i < params.len() {
                let u = params[i];
                let j = cache.find(u);
                out[i] = map(self.eval_on_span(j, u));
                i += 1;
                let (lo, hi) = (t[j], t[j + 1]);
                if pieces.is_plain(j - 3) {
                    // points whose power form would overflow: the Bernstein sum
                    while i < params.len() && lo <= params[i] && params[i] < hi {
                        out[i] = map(self.eval_on_span(j, params[i]));
                        i += 1;
                    }
                    continue;
                }
                let piece = &pieces.cubic[j - 3];
                let c = crate::kernel::power_of_cubic(piece.points);
                let inv = piece.inv;
                // two points at a time (the sorted parameters between lo
                // and hi), which the compiler evaluates side by side
                while i + 1 < params.len() && lo <= params[i] && params[i + 1] < hi {
                    let (x, y) = ((params[i] - lo) * inv, (params[i + 1] - lo) * inv);
                    let (a, b) = (
                        crate::kernel::power_cubic(c, x),
                        crate::kernel::power_cubic(c, y),
                    );
                    out[i] = map(a);
                    out[i + 1] = map(b);
                    i += 2;
                }
                while i < params.len() && lo <= params[i] && params[i] < hi {
                    out[i] = map(crate::kernel::power_cubic(c, (params[i] - lo) * inv));
                    i += 1;
                }
            }
        } else {
            for (o, &u) in out.iter_mut().zip(params) {
                let j = cache.find(u);
                *o = map(self.eval_on_span(j, u));
            }
        }
        outside
    }

    /// The derivative curve `F' = Σ N_{i+1}^{n−1} d*_i` with
    /// `d*_i = n/(t_{i+n+1} − t_{i+1}) (d_{i+1} − d_i)` over the knots
    /// `t_1 … t_{m+n−1}` (lecture Thm. 4.1.7, eq. 4.5). A zero knot
    /// difference gives `d*_i = 0` (its basis function vanishes). A degree-0
    /// curve has the zero curve as derivative.
    ///
    /// A knot of multiplicity `n` (a C0 join) makes the derivative jump
    /// there; such a knot vector is not allowed for degree `n − 1`, so the
    /// call fails; [`BSplineCurve::deriv`] still gives one-sided values.
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 1.0, 3.0, 2.0, 5.0], 3)?;
    /// let d = c.derivative_curve()?;
    /// assert_eq!(d.degree(), 2);
    /// assert!((d.eval(0.3) - c.deriv(0.3, 1)).abs() < 1e-13);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Knots`] for a C0 join, as above; [`Error::NumericOverflow`]
    /// for derivative points beyond the f64 range.
    pub fn derivative_curve(&self) -> Result<BSplineCurve<V>> {
        let n = self.degree();
        let t = self.knots.knots();
        if n == 0 {
            return Ok(BSplineCurve::from_parts(
                self.knots.clone(),
                alloc::vec![V::zero(); self.points.len()],
            ));
        }
        let knots = KnotVector::new(t[1..t.len() - 1].to_vec(), n - 1)?;
        let points: Vec<V> = (0..self.points.len() - 1)
            .map(|i| {
                let h = t[i + n + 1] - t[i + 1];
                if h > 0.0 {
                    (self.points[i + 1] - self.points[i]) * (n as f64 / h)
                } else {
                    V::zero()
                }
            })
            .collect();
        check_result("derivative control points", &points)?;
        Ok(BSplineCurve::from_parts(knots, points))
    }

    /// The `k`-th derivative at `u` (`k = 0` is the point), from the basis
    /// derivatives (lecture eq. 4.3); zero for `k > n`. The span is that of
    /// [`KnotVector::span_clamped`]: at an interior knot the right-hand
    /// derivative, at the right end the left-hand one.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// let h = 1e-6;
    /// let fd = (c.eval(1.3 + h) - c.eval(1.3 - h)) / (2.0 * h);
    /// assert!((c.deriv(1.3, 1) - fd).abs() < 1e-7);
    /// assert_eq!(c.deriv(1.3, 4), 0.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn deriv(&self, u: f64, k: usize) -> V {
        if k > self.degree() {
            return V::zero();
        }
        if k == 0 {
            return self.eval(u);
        }
        let mut out = [V::zero(); 8];
        if k < out.len() {
            self.derivs_on_span(self.knots.span_clamped(u), u, &mut out[..=k]);
            return out[k];
        }
        let mut out = alloc::vec![V::zero(); k + 1];
        self.derivs_on_span(self.knots.span_clamped(u), u, &mut out);
        out[k]
    }

    /// All derivatives of order `0..=k` at `u` into `out` (length `k + 1`),
    /// refusing parameters outside the domain (the trait method
    /// [`ParamCurveDeriv::derivs`] extrapolates instead).
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// let mut d = [0.0; 3];
    /// c.derivs_checked(2.5, &mut d)?;
    /// assert!((d[0] - c.eval(2.5)).abs() < 1e-14);
    /// assert!((d[2] - c.deriv(2.5, 2)).abs() < 1e-12);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for an empty `out`; [`Error::ParameterOutOfRange`]
    /// outside the domain.
    pub fn derivs_checked(&self, u: f64, out: &mut [V]) -> Result<()> {
        if out.is_empty() {
            return Err(Error::LengthMismatch {
                what: "derivatives",
                expected: 1,
                got: 0,
            });
        }
        let j = self.knots.span(u)?;
        self.derivs_on_span(j, u, out);
        Ok(())
    }

    /// The derivatives of orders `0..out.len()` on span `j` from the basis
    /// derivatives (lecture eq. 4.3); orders above `n` are zero. The basis
    /// table lives on the stack up to 8 orders of degree 7 (a heap buffer
    /// beyond).
    fn derivs_on_span(&self, j: usize, u: f64, out: &mut [V]) {
        let n = self.degree();
        let w = n + 1;
        let k = (out.len() - 1).min(n);
        let pts = &self.points[j - n..=j];
        let point = self.eval_on_span(j, u);
        let mut combine = |ders: &[f64]| {
            for (q, o) in out.iter_mut().enumerate() {
                // Order 0 is the point of `eval`, to the bit.
                *o = if q == 0 {
                    point
                } else if q > k {
                    V::zero()
                } else {
                    ders[q * w..(q + 1) * w]
                        .iter()
                        .zip(pts)
                        .fold(V::zero(), |acc, (c, p)| acc + *p * *c)
                };
            }
        };
        const STACK: usize = 64;
        let len = (k + 1) * w;
        crate::kernel::with_zeroed::<f64, STACK, ()>(len, 0.0, |ders| {
            basis_derivs_on_span(self.knots.knots(), n, j, u, k, ders);
            combine(ders);
        });
    }

    /// The B-spline blossom `f_j(u_1, …, u_n)` of the polynomial piece on the
    /// span containing `u_ref`: de Boor with argument `u_k` at level `k`
    /// (lecture Thm. 4.2, eq. 4.6). With the knot arguments
    /// `t_{l+1} … t_{l+n}` it returns `d_l` for `j − n ≤ l ≤ j`.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let t = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0], 3)?;
    /// let c = BSplineCurve::new(t, vec![0.0, 1.0, 5.0, 2.0, 4.0, 3.0])?;
    /// // lecture L1611-L1634: on [1, 2), d2 = f4(0, 1, 2)
    /// assert_eq!(c.blossom(1.5, &[0.0, 1.0, 2.0])?, 5.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `args.len() = n`; [`Error::NonFinite`];
    /// [`Error::ParameterOutOfRange`] if `u_ref` is outside the domain;
    /// [`Error::NumericOverflow`] where the value overflows (arguments far
    /// outside the span, points near the end of the f64 range).
    pub fn blossom(&self, u_ref: f64, args: &[f64]) -> Result<V> {
        let n = self.degree();
        if args.len() != n {
            return Err(Error::LengthMismatch {
                what: "blossom arguments",
                expected: n,
                got: args.len(),
            });
        }
        check_scalars("blossom arguments", args)?;
        check_scalar("reference parameter", u_ref)?;
        let j = self.knots.span(u_ref)?;
        crate::vector::check_point("blossom", self.blossom_on_span(j, args))
    }

    /// The blossom of the piece on span `j` (non-empty), arguments unchecked.
    pub(crate) fn blossom_on_span(&self, j: usize, args: &[f64]) -> V {
        let n = self.degree();
        crate::curve::bezier::with_scratch(&self.points[j - n..=j], |w| {
            for (level, &u) in args.iter().enumerate() {
                self.de_boor_step(j, w, level, u);
            }
            w[n]
        })
    }

    /// Step `level + 1` of the blossom's de Boor recursion on span `j`
    /// (lecture Thm. 4.2) at the argument `u`, in place on `w[level..]`.
    pub(crate) fn de_boor_step(&self, j: usize, w: &mut [V], level: usize, u: f64) {
        let n = self.degree();
        let t = self.knots().knots();
        for q in (level + 1..=n).rev() {
            let i = q + j - n;
            let a = (u - t[i]) / (t[i + n - level] - t[i]);
            w[q] = V::lerp(w[q - 1], w[q], a);
        }
    }
}

/// Every span's Bézier points (binomially scaled for degrees other than 1
/// and 3) and the reciprocal `1/(t_{j+1} − t_j)` of the span's length, so
/// that evaluation needs no division; empty spans hold zeros and 1 (they
/// are never evaluated).
///
/// A piece whose scaled points or sums could overflow (points near the
/// end of the f64 range, or degrees whose binomials do) is stored as it
/// is and marked `plain`: it is evaluated by de Casteljau's scheme, whose
/// convex combinations stay within its points. `plain` is empty when no
/// piece is.
///
/// A table larger than [`MAX_PIECE_TABLE`] entries, or whose blossoms
/// would take more than [`MAX_PIECE_TABLE_WORK`] steps to build, is not
/// built (`direct`): the curve is then evaluated by the de Boor scheme at
/// each parameter, and its pieces are made when they are asked for, so
/// that one evaluation of a long curve of high degree costs O(n²) instead
/// of a table of all its pieces.
///
/// Cubic pieces are kept apart, each in one record with its span
/// ([`CubicPiece`]), so that a single evaluation reads one place.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct PieceTable<V: Vector> {
    /// The points of piece `k` at `k(n + 1)..(k + 1)(n + 1)` (degrees
    /// other than 0 and 3).
    points: Vec<V>,
    /// `1/(t_{j+1} − t_j)` of piece `k` at `k` (degrees other than 3).
    inv_len: Vec<f64>,
    /// The pieces of a cubic.
    pub(crate) cubic: Vec<CubicPiece<V>>,
    plain: Vec<bool>,
    pub(crate) direct: bool,
}

/// One piece of a cubic B-spline: its Bézier points and its span
/// `[lo, hi)` with `inv = 1/(hi − lo)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct CubicPiece<V: Vector> {
    pub(crate) points: [V; 4],
    pub(crate) lo: f64,
    pub(crate) hi: f64,
    pub(crate) inv: f64,
}

impl<V: Vector> CubicPiece<V> {
    /// The point at `u` by the Bernstein sum (exact at the span's ends).
    #[inline]
    pub(crate) fn eval(&self, u: f64) -> V {
        let x = local_parameter(u, self.lo, self.hi, self.inv);
        crate::kernel::cubic_bernstein(&self.points, x)
    }
}

/// The point at `x` of a piece stored plain, by de Casteljau's scheme
/// (out of line, as [`BSplineCurve::eval_by_de_boor`]).
#[cold]
#[inline(never)]
fn plain_piece<V: Vector>(p: &[V], x: f64) -> V {
    crate::kernel::with_scratch(p, |w| crate::kernel::de_casteljau_in_place(w, x))
}

/// The local parameter `(u − lo)·inv` of `u` on the span `[lo, hi]` with
/// `inv = 1/(hi − lo)`, and exactly 1 at the span's end (where
/// `(hi − lo)·inv` may round below 1, and a clamped end would miss its
/// control point).
#[inline]
fn local_parameter(u: f64, lo: f64, hi: f64, inv: f64) -> f64 {
    if u == hi { 1.0 } else { (u - lo) * inv }
}

/// The most entries (`spans · (n + 1)` points) a B-spline's table of Bézier
/// pieces may hold: 2^22, 64 MB of 2D points.
pub const MAX_PIECE_TABLE: usize = 1 << 22;

/// The most de Boor steps (`spans · (n + 1)³/6`) the table of Bézier
/// pieces may take to build: 2^24 (tens of milliseconds).
pub const MAX_PIECE_TABLE_WORK: usize = 1 << 24;

impl<V: Vector> PieceTable<V> {
    /// The Bézier form of every piece of the curve with these knots and
    /// de Boor points.
    fn build(knots: &KnotVector, points: &[V]) -> Self {
        let n = knots.degree();
        let spans = points.len() - n;
        let entries = spans.saturating_mul(n + 1);
        let work = entries.saturating_mul((n + 1) * (n + 1) / 6);
        if entries > MAX_PIECE_TABLE || work > MAX_PIECE_TABLE_WORK {
            return PieceTable {
                points: Vec::new(),
                inv_len: Vec::new(),
                cubic: Vec::new(),
                plain: Vec::new(),
                direct: true,
            };
        }
        let cubic = n == 3;
        let empty = CubicPiece {
            points: [V::zero(); 4],
            lo: 0.0,
            hi: 0.0,
            inv: 1.0,
        };
        let mut table = PieceTable {
            points: if n == 0 || cubic {
                Vec::new()
            } else {
                alloc::vec![V::zero(); spans * (n + 1)]
            },
            inv_len: if cubic {
                Vec::new()
            } else {
                alloc::vec![1.0; spans]
            },
            cubic: if cubic {
                alloc::vec![empty; spans]
            } else {
                Vec::new()
            },
            plain: Vec::new(),
            direct: false,
        };
        let mut lattice = Vec::with_capacity((n + 1) * (n + 1));
        for j in n..points.len() {
            table.fill_piece(knots, points, j, &mut lattice);
        }
        table
    }

    /// Whether piece `k` (of span `k + n`) is stored unscaled, for de
    /// Casteljau's scheme.
    #[inline]
    pub(crate) fn is_plain(&self, k: usize) -> bool {
        !self.plain.is_empty() && self.plain[k]
    }

    /// Marks piece `k` plain.
    fn mark_plain(&mut self, k: usize) {
        if self.plain.is_empty() {
            let spans = self.inv_len.len().max(self.cubic.len());
            self.plain = alloc::vec![false; spans];
        }
        self.plain[k] = true;
    }

    /// The stored points of piece `k` (of a table that is not `direct`,
    /// degree at least 1).
    #[inline]
    pub(crate) fn piece(&self, k: usize) -> &[V] {
        if self.cubic.is_empty() {
            let w = self.points.len() / self.inv_len.len();
            &self.points[k * w..(k + 1) * w]
        } else {
            &self.cubic[k].points
        }
    }

    /// Whether sums of the points `p` weighted by up to `2^bits` could
    /// overflow (or a point is not finite).
    fn could_overflow(p: &[V], bits: usize) -> bool {
        let big = p.iter().fold(0.0f64, |m, q| m.max(q.max_abs()));
        // MAX / 2^(bits + 1), 0 once 2^(bits + 1) is out of range
        let limit = f64::MAX * crate::math::powi(0.5, bits + 1);
        big.is_nan() || big > limit
    }

    /// The Bézier points `b_r = f_j(t_j^(n−r), t_{j+1}^r)` of span `j`
    /// (lecture §4.5.2, method 2), scaled by `C(n, r)` for Horner's scheme in
    /// Bernstein form where that is the evaluator. The blossoms share their
    /// prefixes: level `k` of the lattice holds, for each count `r` of
    /// arguments `t_{j+1}` among the first `k`, the `n + 1 − k` points of the
    /// de Boor step, so a cubic piece costs 16 affine steps and 6 divisions.
    fn fill_piece(&mut self, knots: &KnotVector, points: &[V], j: usize, lattice: &mut Vec<V>) {
        let n = knots.degree();
        if n == 0 {
            return;
        }
        let t = knots.knots();
        let (a, b) = (t[j], t[j + 1]);
        let k0 = j - n;
        let w = n + 1;
        if a >= b {
            // an empty span: the zeros of the new table stay
            return;
        }
        if n == 3 {
            // The cubic lattice written out (the same blossoms, 6 affine steps):
            // b1 = f(a,a,b), b2 = f(a,b,b) on d_{j−2} d_{j−1}; P = f(t_{j−1},a,a) on
            // d_{j−3} d_{j−2}; R = f(b,b,t_{j+2}) on d_{j−1} d_j; then b0, b3.
            let d = &points[k0..=j];
            let (tm2, tm1, tp2, tp3) = (t[j - 2], t[j - 1], t[j + 2], t[j + 3]);
            // One division per step, as a convex combination (which stays
            // within its points at the end of the f64 range); at an end of
            // the step's interval (a multiple knot) the point itself, exactly.
            let aff = |p: V, q: V, lo: f64, hi: f64, u: f64| {
                if u == lo {
                    p
                } else if u == hi {
                    q
                } else {
                    V::lerp(p, q, (u - lo) / (hi - lo))
                }
            };
            let b1 = aff(d[1], d[2], tm1, tp2, a);
            let b2 = aff(d[1], d[2], tm1, tp2, b);
            let pp = aff(d[0], d[1], tm2, b, a);
            let rr = aff(d[2], d[3], a, tp3, b);
            let b0 = aff(pp, b1, tm1, b, a);
            let b3 = aff(b2, rr, a, tp2, b);
            self.cubic[k0] = CubicPiece {
                points: [b0, b1, b2, b3],
                lo: a,
                hi: b,
                inv: 1.0 / (b - a),
            };
            // the Bernstein sum stays within the points; only the power
            // form of the batches (sums of up to 27 points) could not
            if Self::could_overflow(&[b0, b1, b2, b3], 5) {
                self.mark_plain(k0);
            }
            return;
        }
        // lattice[r][q]: state r (r arguments equal to b), point q of the level.
        lattice.clear();
        lattice.extend_from_slice(&points[k0..=j]);
        for _ in 1..w {
            lattice.extend(core::iter::repeat_n(V::zero(), w));
        }
        let mut alpha_a = [0.0f64; 16];
        let mut alpha_b = [0.0f64; 16];
        for k in 1..=n {
            // The ratios of this level for the arguments a and b (they do not
            // depend on the state): one division per point of the level.
            // At an end of the step's interval (a multiple knot) the ratio is
            // 0 or 1 exactly, so that clamped ends keep their points exactly.
            let ratio = |u: f64, lo: f64, hi: f64, inv: f64| {
                if u == hi {
                    1.0
                } else if u == lo {
                    0.0
                } else {
                    (u - lo) * inv
                }
            };
            for i in j - n + k..=j {
                let q = i - k0;
                let (lo, hi) = (t[i], t[i + n + 1 - k]);
                let inv = 1.0 / (hi - lo);
                if q < 16 {
                    alpha_a[q] = ratio(a, lo, hi, inv);
                    alpha_b[q] = ratio(b, lo, hi, inv);
                }
            }
            // States r = k down to 0 (so that state k−1 is still level k−1 when state k reads it).
            for r in (0..=k).rev() {
                let src = if r == k { k - 1 } else { r };
                for q in (k..=n).rev() {
                    let al = if q < 16 {
                        if r == k { alpha_b[q] } else { alpha_a[q] }
                    } else {
                        let i = k0 + q;
                        let u = if r == k { b } else { a };
                        (u - t[i]) / (t[i + n + 1 - k] - t[i])
                    };
                    let (p0, p1) = (lattice[src * w + q - 1], lattice[src * w + q]);
                    lattice[r * w + q] = V::lerp(p0, p1, al);
                }
            }
        }
        let out = &mut self.points[k0 * w..(k0 + 1) * w];
        for (r, o) in out.iter_mut().enumerate() {
            *o = lattice[r * w + n];
        }
        // Horner's sums of the scaled points reach 2^n times the points
        if n != 1 && Self::could_overflow(out, n) {
            self.mark_plain(k0);
        } else if n != 1 {
            for (r, o) in out.iter_mut().enumerate() {
                *o = *o * crate::poly::binomial(n, r);
            }
        }
        self.inv_len[k0] = 1.0 / (b - a);
    }
}

/// Span lookup that remembers the last span (lecture §4.5; span caching for
/// batches of parameters).
pub(crate) struct SpanCache<'a> {
    knots: &'a KnotVector,
    span: usize,
    lo: f64,
    hi: f64,
}

impl<'a> SpanCache<'a> {
    pub(crate) fn new(knots: &'a KnotVector) -> Self {
        let span = knots.span_clamped(knots.domain().start());
        let t = knots.knots();
        SpanCache {
            knots,
            span,
            lo: t[span],
            hi: t[span + 1],
        }
    }

    #[inline]
    pub(crate) fn find(&mut self, u: f64) -> usize {
        if self.lo <= u && u < self.hi {
            return self.span;
        }
        let t = self.knots.knots();
        let next = self.span + 1;
        let m = self.knots.control_count();
        let j = if next < m && t[next] <= u && u < t[next + 1] {
            next
        } else {
            self.knots.span_clamped(u)
        };
        self.span = j;
        // Outside the domain (and at the right end) keep the bounds such that
        // the fast path never claims a parameter outside this span's interval.
        self.lo = t[j];
        self.hi = t[j + 1];
        j
    }
}

impl<V: Vector> ParamCurve for BSplineCurve<V> {
    type Point = V;
    fn domain(&self) -> Interval {
        BSplineCurve::domain(self)
    }
    fn eval(&self, t: f64) -> V {
        BSplineCurve::eval(self, t)
    }
}

impl<V: Vector> ParamCurveDeriv for BSplineCurve<V> {
    fn deriv(&self, t: f64, k: usize) -> V {
        BSplineCurve::deriv(self, t, k)
    }
    fn derivs(&self, t: f64, out: &mut [V]) {
        if !out.is_empty() {
            self.derivs_on_span(self.knots.span_clamped(t), t, out);
        }
    }
}

impl<V: Vector> ParamCurveBezier for BSplineCurve<V> {
    /// The Bézier pieces of the non-empty spans, from the piece table of
    /// the curve (lecture §4.5.2), with one buffer for all of them.
    fn for_each_piece(&self, visit: &mut dyn FnMut(BezierPiece<'_, V>)) {
        let n = self.degree();
        let t = self.knots.knots();
        let w = n + 1;
        let pieces = self.pieces();
        let mut buf: Vec<V> = Vec::with_capacity(w);
        for j in n..self.points.len() {
            let Ok(iv) = Interval::new(t[j], t[j + 1]) else {
                continue; // an empty span
            };
            buf.clear();
            if n == 0 {
                buf.push(self.points[j]);
            } else if pieces.direct {
                buf.resize(w, V::zero());
                self.bezier_points(j, &mut buf);
            } else {
                let stored = pieces.piece(j - n);
                match n {
                    1 | 3 => buf.extend_from_slice(stored),
                    _ if pieces.is_plain(j - n) => buf.extend_from_slice(stored),
                    _ => buf.extend(
                        stored
                            .iter()
                            .enumerate()
                            .map(|(r, p)| *p / crate::poly::binomial(n, r)),
                    ),
                }
            }
            visit(BezierPiece::polynomial(Cow::Borrowed(&buf), iv));
        }
    }
}

crate::curve::traits::impl_piecewise_capabilities!(BSplineCurve<V: Vector>);

impl<V: Vector> crate::curve::ParamCurveSplit for BSplineCurve<V> {
    fn split(&self, t: f64) -> Result<(Self, Self)> {
        BSplineCurve::split(self, t)
    }
    fn reverse(&self) -> Result<Self> {
        BSplineCurve::reverse(self)
    }
    fn with_domain(&self, to: Interval) -> Result<Self> {
        BSplineCurve::with_domain(self, to)
    }
}
