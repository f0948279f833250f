//! Evaluation: de Casteljau, its scheme, the Bernstein sum, batches
//! (lecture §3.2.1, Algorithm 3.1; chapter §6.2, §6.6).

use alloc::vec::Vec;

use super::{BezierCurve, de_casteljau_in_place, with_scratch};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::{bernstein_horner, binomial_scaled, cubic_bernstein};
use crate::poly::MonomialCurve;
use crate::vector::{Vector, check_scalar, check_scalars};

/// The whole de Casteljau scheme at one parameter (lecture Algorithm 3.1,
/// Fig. 3.4; chapter §6.6, the scaffolding): level `j` holds
/// `b_0^j, …, b_{n−j}^j`, where `b_i^j = f(u^j, s^(n−j−i), t^i)` (lecture L790).
///
/// ```
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// // lecture L799-L809: the parabola over [-1, 1] at u = 0
/// let c = BezierCurve::with_interval(
///     vec![DVec2::new(-1.0, 1.0), DVec2::new(0.0, -1.0), DVec2::new(1.0, 1.0)],
///     casteljau::Interval::new(-1.0, 1.0)?,
/// )?;
/// let s = c.de_casteljau(0.0)?;
/// assert_eq!(s.level(1), &[DVec2::new(-0.5, 0.0), DVec2::new(0.5, 0.0)]);
/// assert_eq!(s.point(), DVec2::new(0.0, 0.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DeCasteljauScheme<V: Vector> {
    degree: usize,
    param: f64,
    /// Levels 0..=n stored one after the other.
    points: Vec<V>,
}

impl<V: Vector> DeCasteljauScheme<V> {
    fn offset(&self, level: usize) -> usize {
        // Σ_{k<level} (n + 1 − k)
        level * (self.degree + 1) - level * level.saturating_sub(1) / 2
    }

    /// The degree `n` of the curve.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The (global) parameter the scheme was built at.
    pub fn param(&self) -> f64 {
        self.param
    }

    /// Level `j` (`0..=n`), holding `n + 1 − j` points; empty for `j > n`.
    pub fn level(&self, j: usize) -> &[V] {
        if j > self.degree {
            return &[];
        }
        let o = self.offset(j);
        &self.points[o..o + self.degree + 1 - j]
    }

    /// The curve point `b_0^n`.
    pub fn point(&self) -> V {
        self.points[self.points.len() - 1]
    }

    /// The control points of the left part (the upper edge `b_0^i`,
    /// lecture Thm. 3.4).
    pub fn left(&self) -> Vec<V> {
        (0..=self.degree).map(|j| self.level(j)[0]).collect()
    }

    /// The control points of the right part (the diagonal `b_i^{n−i}`,
    /// lecture Thm. 3.4).
    pub fn right(&self) -> Vec<V> {
        (0..=self.degree)
            .map(|i| {
                let l = self.level(self.degree - i);
                l[l.len() - 1]
            })
            .collect()
    }

    /// The last segment of the scaffolding `(b_0^{n−1}, b_1^{n−1})`, which
    /// touches the curve at the point (chapter §6.6, the sliding segment);
    /// `None` for degree 0.
    pub fn tangent_segment(&self) -> Option<(V, V)> {
        (self.degree >= 1).then(|| {
            let l = self.level(self.degree - 1);
            (l[0], l[1])
        })
    }
}

impl<V: Vector> BezierCurve<V> {
    /// `F(u)` by de Casteljau (lecture Algorithm 3.1): convex combinations
    /// only for `u ∈ [s, t]`, hence numerically stable; O(n²), no allocation
    /// below degree 16, the cubic scheme written out on fixed-size arrays
    /// (the same operations, so the same bits). Exact where the arithmetic
    /// is: at `u = 1/2` with dyadic points every step halves exactly.
    /// Outside the interval it extrapolates; a non-finite `u` gives a
    /// non-finite point (use [`BezierCurve::eval_checked`] to get an error
    /// instead).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// assert_eq!(c.eval(0.5), DVec2::new(1.75, 1.5));
    /// assert_eq!(c.eval(2.0), DVec2::new(-14.0, -12.0)); // extrapolation (chapter §6.10)
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    #[inline]
    pub fn eval(&self, u: f64) -> V {
        let x = self.interval.local(u);
        if let [p0, p1, p2, p3] = self.points[..] {
            let l = V::lerp;
            let (a, b, c) = (l(p0, p1, x), l(p1, p2, x), l(p2, p3, x));
            let (d, e) = (l(a, b, x), l(b, c, x));
            return l(d, e, x);
        }
        self.eval_local_general(x)
    }

    /// de Casteljau at a local parameter for every degree, out of line so
    /// that the cubic path of [`BezierCurve::eval`] inlines into callers.
    #[inline(never)]
    fn eval_local_general(&self, x: f64) -> V {
        with_scratch(&self.points, |w| de_casteljau_in_place(w, x))
    }

    /// [`BezierCurve::eval`] with checks.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// assert!(c.eval_checked(f64::NAN).is_err());
    /// assert_eq!(c.eval_checked(1.0)?, DVec2::new(2.0, 0.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `u`; [`Error::NumericOverflow`]
    /// if the point overflows (far extrapolation).
    pub fn eval_checked(&self, u: f64) -> Result<V> {
        check_scalar("parameter", u)?;
        crate::vector::check_point("curve evaluation", self.eval(u))
    }

    /// The whole de Casteljau scheme at `u` (for drawing the construction).
    /// O(n²) time and memory.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `u`; [`Error::TooLarge`] if the
    /// scheme cannot be allocated; [`Error::NumericOverflow`] if a point of
    /// the scheme overflows (far extrapolation).
    pub fn de_casteljau(&self, u: f64) -> Result<DeCasteljauScheme<V>> {
        check_scalar("parameter", u)?;
        let x = self.interval.local(u);
        let n = self.degree();
        let total = (n + 1)
            .checked_mul(n + 2)
            .map(|v| v / 2)
            .ok_or(Error::TooLarge {
                what: "de Casteljau scheme",
                requested: usize::MAX,
            })?;
        let mut points = Vec::new();
        points
            .try_reserve_exact(total)
            .map_err(|_| Error::TooLarge {
                what: "de Casteljau scheme",
                requested: total,
            })?;
        points.extend_from_slice(&self.points);
        let mut start = 0;
        for level in 1..=n {
            let len = n + 2 - level;
            for i in 0..len - 1 {
                let p = V::lerp(points[start + i], points[start + i + 1], x);
                points.push(p);
            }
            start += len;
        }
        crate::vector::check_result("de Casteljau scheme", &points)?;
        Ok(DeCasteljauScheme {
            degree: n,
            param: u,
            points,
        })
    }

    /// `F(u) = Σ B_i^{Δ,n}(u) b_i` with the Bernstein values from their
    /// recursion (lecture Def. 3.1; chapter eq. 6.5). O(n²); agrees with
    /// de Casteljau up to rounding.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec3;
    /// // chapter Ex. 6.10: P(1/2) = (21/8, 11/8, 1/4)
    /// let c = BezierCurve::new(vec![
    ///     DVec3::new(0.0, 1.0, 1.0), DVec3::new(1.0, 1.0, 0.0),
    ///     DVec3::new(4.0, 2.0, 0.0), DVec3::new(6.0, 1.0, 1.0),
    /// ])?;
    /// assert_eq!(c.eval_bernstein(0.5), DVec3::new(21.0 / 8.0, 11.0 / 8.0, 0.25));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn eval_bernstein(&self, u: f64) -> V {
        let x = self.interval.local(u);
        let mut b = [0.0; 16];
        if self.points.len() <= b.len() {
            let b = &mut b[..self.points.len()];
            crate::poly::bernstein_all_unchecked(x, b);
            dot(b, &self.points)
        } else {
            let mut b = alloc::vec![0.0; self.points.len()];
            crate::poly::bernstein_all_unchecked(x, &mut b);
            dot(&b, &self.points)
        }
    }

    /// Evaluates at every parameter of `params` into `out` (same length).
    /// Cubics use the Bernstein sum with the basis written out; other
    /// degrees use Horner's scheme in Bernstein form (O(n) per point, ratios
    /// of magnitude at most 1). Results agree with de Casteljau to rounding.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// let c = BezierCurve::new(vec![0.0, 1.0, 4.0, 6.0])?; // chapter §6.14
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
        let (s, t) = (self.interval.start(), self.interval.end());
        // Inside the interval the results are convex combinations of finite
        // points: only parameters outside it (or not finite) need the checks,
        // and whether there are any is gathered in the evaluation loop.
        let inside = |u: f64| (u >= s) & (u <= t);
        let mut all_inside = true;
        let d = self.interval;
        match self.points[..] {
            [p0] => {
                all_inside = params.iter().fold(true, |a, &u| a & inside(u));
                out.iter_mut().for_each(|o| *o = p0);
            }
            [p0, p1] => {
                for (o, &u) in out.iter_mut().zip(params) {
                    all_inside &= inside(u);
                    *o = V::lerp(p0, p1, d.local(u));
                }
            }
            [p0, p1, p2, p3] => {
                let p = [p0, p1, p2, p3];
                for (o, &u) in out.iter_mut().zip(params) {
                    all_inside &= inside(u);
                    *o = cubic_bernstein(&p, d.local(u));
                }
            }
            _ => {
                all_inside = params.iter().fold(true, |a, &u| a & inside(u));
                let scaled = binomial_scaled(&self.points);
                let mut done = false;
                if scaled.iter().all(|p| p.is_finite_vec()) {
                    for (o, &u) in out.iter_mut().zip(params) {
                        *o = bernstein_horner(&scaled, d.local(u));
                    }
                    done = crate::vector::check_result("batch evaluation", out).is_ok();
                }
                if !done {
                    // coordinates near f64::MAX / C(n, i): the scaled points
                    // or Horner's sums overflow; de Casteljau's convex
                    // combinations do not
                    for (o, &u) in out.iter_mut().zip(params) {
                        *o = self.eval(u);
                    }
                }
            }
        }
        if !all_inside {
            check_scalars("parameters", params)?;
        }
        // (A sum of a few terms can round past f64::MAX only for points near it.)
        let big = self.points.iter().any(|p| p.max_abs() > f64::MAX / 8.0);
        if !all_inside || big {
            crate::vector::check_result("batch evaluation", out)?;
        }
        Ok(())
    }

    /// [`BezierCurve::eval_many`] on rayon's thread pool, in chunks of 4096
    /// parameters (feature `parallel`).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// let c = BezierCurve::new(vec![0.0, 1.0, 4.0, 6.0])?;
    /// let params: Vec<f64> = (0..10_000).map(|i| i as f64 / 9_999.0).collect();
    /// let mut out = vec![0.0; params.len()];
    /// c.eval_many_par(&params, &mut out)?;
    /// assert_eq!(out[9_999], 6.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::eval_many`].
    #[cfg(feature = "parallel")]
    pub fn eval_many_par(&self, params: &[f64], out: &mut [V]) -> Result<()> {
        use rayon::prelude::*;
        if params.len() != out.len() {
            return Err(Error::LengthMismatch {
                what: "output points",
                expected: params.len(),
                got: out.len(),
            });
        }
        const CHUNK: usize = 4096;
        let results: Vec<Result<()>> = params
            .par_chunks(CHUNK)
            .zip(out.par_chunks_mut(CHUNK))
            .map(|(p, o)| self.eval_many(p, o))
            .collect();
        // Report the first failing chunk's error, with its index made global.
        for (chunk, r) in results.into_iter().enumerate() {
            match r {
                Err(Error::NonFinite { what, index }) => {
                    return Err(Error::NonFinite {
                        what,
                        index: index.map(|i| i + chunk * CHUNK),
                    });
                }
                Err(e) => return Err(e),
                Ok(()) => {}
            }
        }
        Ok(())
    }

    /// The monomial form in the global parameter `u`, `F(u) = Σ a_k u^k`,
    /// for Horner evaluation (lecture §2.2.4, Algorithm 2.1; chapter eq. 6.9).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// // chapter §6.7: the x-coordinates 0, 1, 4, 6 give -3t³ + 6t² + 3t
    /// let m = BezierCurve::new(vec![0.0, 1.0, 4.0, 6.0])?.to_monomial()?;
    /// assert_eq!(m.coeffs(), &[0.0, 3.0, 6.0, -3.0]);
    /// assert_eq!(m.eval(0.5), 2.625);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// In O(n²): the coefficients in the local parameter are
    /// `c_k = C(n, k) Δ^k b_0` (lecture §2.2.4; chapter eq. 6.9), which are
    /// then divided by `h^k` for `h = t − s` and shifted by `s` (Horner's
    /// Taylor shift), so no matrix of [`crate::poly::bernstein_to_monomial`]
    /// is built.
    ///
    /// # Errors
    /// [`Error::NumericOverflow`] if the coefficients overflow (or
    /// underflow while the local ones do not vanish).
    pub fn to_monomial(&self) -> Result<MonomialCurve<V>> {
        let n = self.degree();
        let overflow = Error::NumericOverflow {
            what: "monomial coefficients",
        };
        // the difference table in place: after step k, d[0] = Δ^k b_0
        let mut d = self.points.clone();
        let mut coeffs = Vec::with_capacity(n + 1);
        coeffs.push(d[0]);
        for k in 1..=n {
            for i in 0..=n - k {
                d[i] = d[i + 1] - d[i];
            }
            // (a vanishing difference stays 0 where the binomial overflows)
            coeffs.push(if d[0] == V::zero() {
                d[0]
            } else {
                d[0] * crate::poly::binomial(n, k)
            });
        }
        let (s, h) = (self.interval.start(), self.interval.len());
        if h != 1.0 {
            let mut f = 1.0;
            for c in coeffs.iter_mut().skip(1) {
                f /= h;
                if f == 0.0 && c.max_abs() != 0.0 {
                    return Err(overflow);
                }
                *c = *c * f;
            }
        }
        if s != 0.0 {
            // Σ c_k (u − s)^k in powers of u
            for i in 0..n {
                for k in (i..n).rev() {
                    let next = coeffs[k + 1];
                    coeffs[k] -= next * s;
                }
            }
        }
        crate::vector::check_result("monomial coefficients", &coeffs).map_err(|_| overflow)?;
        MonomialCurve::new(coeffs)
    }

    /// The Bézier form over `interval` of a monomial curve (lecture Thm. 3.1:
    /// `b_i = f(s^(n−i), t^i)`).
    ///
    /// ```
    /// use casteljau::{BezierCurve, Interval, MonomialCurve};
    /// use glam::DVec2;
    /// // lecture L665: F = (u, u²) over [-1, 1] has b = (-1,1), (0,-1), (1,1)
    /// let f = MonomialCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::Y])?;
    /// let c = BezierCurve::from_monomial(&f, Interval::new(-1.0, 1.0)?)?;
    /// assert_eq!(c.points(), &[DVec2::new(-1.0, 1.0), DVec2::new(0.0, -1.0), DVec2::new(1.0, 1.0)]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NumericOverflow`] if the points overflow.
    pub fn from_monomial(curve: &MonomialCurve<V>, interval: Interval) -> Result<Self> {
        let points = if interval == Interval::UNIT {
            unit_monomial_to_bernstein(curve.coeffs())
        } else {
            None
        };
        let points = match points {
            Some(p) => p,
            None => monomial_horner_bernstein(curve.coeffs(), interval),
        };
        crate::vector::check_result("control points", &points)?;
        Ok(BezierCurve::from_parts(points, interval))
    }
}

/// The Bézier points over `[s, t]` of `Σ a_k u^k` by Horner's scheme in
/// Bernstein form, O(n²): `p ← u·p + a_k` from `k = n` down, where
/// multiplying a form of degree `d` by `u = s(1 − x) + t x` gives degree
/// `d + 1` with `r_i = (s (d + 1 − i) q_i + t i q_{i−1})/(d + 1)` (lecture
/// Thm. 3.1: the blossom of `u·p` at `s` and `t` arguments).
fn monomial_horner_bernstein<V: Vector>(a: &[V], interval: Interval) -> Vec<V> {
    let (s, t) = (interval.start(), interval.end());
    let n = a.len() - 1;
    let mut q = Vec::with_capacity(n + 1);
    q.push(a[n]);
    for (d, &ak) in (0..n).zip(a[..n].iter().rev()) {
        // the weights (d + 1 − i)/(d + 1) and i/(d + 1) are at most 1, so
        // no product exceeds |s| or |t| times a point
        let e = (d + 1) as f64;
        q.push(q[d] * t);
        for i in (1..=d).rev() {
            q[i] = q[i] * (s * ((d + 1 - i) as f64 / e)) + q[i - 1] * (t * (i as f64 / e));
        }
        q[0] = q[0] * s;
        for p in q.iter_mut() {
            *p += ak;
        }
    }
    q
}

/// Over `[0, 1]`, `b_i = Σ_k C(i,k)/C(n,k) a_k`. With `L` a common multiple
/// of the `C(n,k)` the weights `C(i,k)·L/C(n,k)` are integers, so
/// `b_i = (Σ_k w_ik a_k)/L` needs one rounding per coordinate when the
/// numerator is exact (lecture Thm. 3.1; chapter Ex. 6.3 comes out exact).
/// `None` when the integers would exceed 2^53.
fn unit_monomial_to_bernstein<V: Vector>(a: &[V]) -> Option<Vec<V>> {
    use crate::poly::binomial_exact;
    let n = a.len() - 1;
    let mut l: u128 = 1;
    for k in 0..=n {
        let c = binomial_exact(n, k)?;
        l = l.checked_mul(c / gcd(l, c))?;
    }
    if l > 1 << 53 {
        return None;
    }
    let lf = l as f64;
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..=n {
        let mut acc = V::zero();
        for (k, ak) in a.iter().enumerate().take(i + 1) {
            let w = binomial_exact(i, k)? * (l / binomial_exact(n, k)?);
            if w > 1 << 53 {
                return None;
            }
            acc += *ak * w as f64;
        }
        out.push(acc / lf);
    }
    Some(out)
}

fn gcd(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

#[inline]
fn dot<V: Vector>(w: &[f64], p: &[V]) -> V {
    w.iter().zip(p).fold(V::zero(), |acc, (w, p)| acc + *p * *w)
}
