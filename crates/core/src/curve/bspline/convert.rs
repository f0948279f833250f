//! B-spline ↔ Bézier spline conversion (lecture §4.5.2, Cor. 4.1, Thm. 4.2)
//! and closed (periodic) curves.

use alloc::vec::Vec;

use super::curve::BSplineCurve;
use super::knots::KnotVector;
use crate::curve::bezier::BezierCurve;
use crate::curve::bezier_spline::BezierSpline;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Vector, check_finite};

impl<V: Vector> BSplineCurve<V> {
    /// The Bézier spline of the curve over its domain, by knot insertion:
    /// every distinct knot of the domain is raised to multiplicity `n`
    /// (lecture §4.5.2, method 1; Cor. 4.1), after which the control points
    /// between two such knots are the Bézier points of that piece.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// // lecture §4.5.2: uniform cubic knots, b_0 of [1, 2] is (d0 + 4 d1 + d2)/6
    /// let t = KnotVector::uniform(4, 3, -2.0, 5.0)?; // knots -2..5, domain [1, 2]
    /// let c = BSplineCurve::new(t, vec![0.0, 6.0, 12.0, 0.0])?;
    /// let s = c.to_bezier_spline()?;
    /// assert_eq!(s.len(), 1);
    /// assert!((s.segments()[0].points()[0] - (0.0 + 24.0 + 12.0) / 6.0).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] for degree 0; [`Error::NumericOverflow`].
    pub fn to_bezier_spline(&self) -> Result<BezierSpline<V>> {
        let n = self.degree();
        if n == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 1,
            });
        }
        let dom = self.domain();
        let mut extra = Vec::new();
        for (v, mult) in self.knots().distinct() {
            if dom.contains(v) {
                extra.extend(core::iter::repeat_n(v, n.saturating_sub(mult)));
            }
        }
        let r = self.refine(&extra)?;
        let t = r.knots().knots();
        let d = r.points();
        let mut segments = Vec::new();
        for j in n..r.points().len() {
            if t[j] < t[j + 1] && t[j] >= dom.start() && t[j + 1] <= dom.end() {
                segments.push(BezierCurve::with_interval(
                    d[j - n..=j].to_vec(),
                    Interval::new(t[j], t[j + 1])?,
                )?);
            }
        }
        BezierSpline::new(segments)
    }

    /// The Bézier points of every piece from the polar form:
    /// `b_{j,r} = f_j(t_j^(n−r), t_{j+1}^r)` (lecture §4.5.2, method 2;
    /// Thm. 4.2, L1478-L1480). Equal to [`BSplineCurve::to_bezier_spline`]
    /// up to rounding. The `n + 1` blossoms of a piece share their de Boor
    /// steps (see `two_value_blossoms`): O(L n²) for L pieces.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// let a = c.to_bezier_spline()?;
    /// let b = c.to_bezier_spline_by_blossoms()?;
    /// for (s, t) in a.segments().iter().zip(b.segments()) {
    ///     for (p, q) in s.points().iter().zip(t.points()) { assert!((p - q).abs() < 1e-14); }
    /// }
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] for degree 0.
    pub fn to_bezier_spline_by_blossoms(&self) -> Result<BezierSpline<V>> {
        let n = self.degree();
        if n == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 1,
            });
        }
        let t = self.knots().knots();
        let mut segments = Vec::new();
        for j in n..self.points().len() {
            if t[j] < t[j + 1] {
                let mut pts = alloc::vec![V::zero(); n + 1];
                self.bezier_points(j, &mut pts);
                crate::vector::check_result("Bézier points", &pts)?;
                segments.push(BezierCurve::with_interval(
                    pts,
                    Interval::new(t[j], t[j + 1])?,
                )?);
            }
        }
        BezierSpline::new(segments)
    }

    /// The Bézier points `f_j(t_j^(n−r), t_{j+1}^r)` of the non-empty span
    /// `j` into `out` (`n + 1` of them; degree `n ≥ 1`).
    pub(crate) fn bezier_points(&self, j: usize, out: &mut [V]) {
        let n = self.degree();
        let t = self.knots().knots();
        let depth = (usize::BITS - (n + 1).leading_zeros()) as usize + 1;
        crate::kernel::with_zeroed::<V, 64, ()>((n + 1) * depth, V::zero(), |scratch| {
            let w = &self.points()[j - n..=j];
            self.two_value_blossoms(j, w, (t[j], t[j + 1]), (0, n), out, scratch);
        });
    }

    /// The blossoms `f_j(a^(n−r), b^r)` of span `j` for `r` in `lo..=hi`
    /// into `out[r]`, from the de Boor points `w` after the steps that all
    /// of them share: `n − hi` at `a` and `lo` at `b` (`w[n − hi + lo..]`
    /// hold them). The blossom is symmetric, so the lower half of the range
    /// shares `hi − mid` more steps at `a`, the upper half `mid + 1 − lo`
    /// more at `b`; with `s = hi − lo + 1` points left to step, that is
    /// `T(s) = 2 T(s/2) + O(s²)`, O(n²) for the piece instead of the O(n³)
    /// of `n + 1` separate blossoms. `scratch` holds `n + 1` points for
    /// each level of halving below this one.
    fn two_value_blossoms(
        &self,
        j: usize,
        w: &[V],
        (a, b): (f64, f64),
        (lo, hi): (usize, usize),
        out: &mut [V],
        scratch: &mut [V],
    ) {
        let n = self.degree();
        let level = n - hi + lo;
        if lo == hi {
            out[lo] = w[n];
            return;
        }
        let mid = (lo + hi) / 2;
        let (buf, rest) = scratch.split_at_mut(n + 1);
        for (u, steps, range) in [(a, hi - mid, (lo, mid)), (b, mid + 1 - lo, (mid + 1, hi))] {
            buf[level..].copy_from_slice(&w[level..]);
            for l in level..level + steps {
                self.de_boor_step(j, buf, l, u);
            }
            self.two_value_blossoms(j, buf, (a, b), range, out, rest);
        }
    }

    /// The B-spline of a C0 Bézier spline: knots of multiplicity `n` at the
    /// joins and `n + 1` at the ends (lecture Cor. 4.1), the Bézier points
    /// as de Boor points. Segments of lower degree are elevated to the
    /// highest degree first.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, BezierSpline};
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::new(2.0, 1.0), DVec2::new(2.0, 0.0)];
    /// let s = BezierSpline::from_joined_points(&p, 2, &[0.0, 1.0, 3.0])?;
    /// let b = BSplineCurve::from_bezier_spline(&s)?;
    /// assert_eq!(b.knots().knots(), &[0.0, 0.0, 0.0, 1.0, 1.0, 3.0, 3.0, 3.0]);
    /// assert_eq!(b.eval(2.0), s.eval(2.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] if every segment has degree 0;
    /// [`Error::DoesNotChain`] if consecutive segments do not meet (to 1e-12 relative).
    pub fn from_bezier_spline(spline: &BezierSpline<V>) -> Result<Self> {
        let n = spline
            .segments()
            .iter()
            .map(|s| s.degree())
            .max()
            .unwrap_or(0);
        if n == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 1,
            });
        }
        let mut points: Vec<V> = Vec::with_capacity(n * spline.len() + 1);
        for (i, seg) in spline.segments().iter().enumerate() {
            let seg = seg.elevate_by(n - seg.degree())?;
            let p = seg.points();
            if let Some(last) = points.last() {
                let scale = 1.0f64.max(last.max_abs()).max(p[0].max_abs());
                if (*last - p[0]).max_abs() > 1e-12 * scale {
                    return Err(Error::DoesNotChain {
                        what: "segment points",
                        index: i,
                    });
                }
                points.extend_from_slice(&p[1..]);
            } else {
                points.extend_from_slice(p);
            }
        }
        let knots = KnotVector::from_bezier_breaks(&spline.breaks(), n)?;
        BSplineCurve::new(knots, points)
    }

    /// The same curve over another knot vector of the same degree and
    /// domain whose spline space contains it (every knot inside the domain
    /// at least as often as before): each new control point is the blossom
    /// `d̄_l = f_J(t̄_{l+1}, …, t̄_{l+n})` of a piece `J` of the domain in its
    /// support (lecture Thm. 4.2). O(m n²).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for another degree; [`Error::InvalidInterval`]
    /// for another domain; [`Error::Degenerate`] if an old knot is missing.
    pub(crate) fn reexpress(&self, knots: KnotVector) -> Result<Self> {
        let n = self.degree();
        if knots.degree() != n {
            return Err(Error::LengthMismatch {
                what: "degree",
                expected: n,
                got: knots.degree(),
            });
        }
        let (old, new) = (self.domain(), knots.domain());
        if old != new {
            return Err(Error::InvalidInterval {
                start: new.start(),
                end: new.end(),
            });
        }
        for (v, mult) in self.knots().distinct() {
            if v > old.start() && v < old.end() && knots.multiplicity(v) < mult {
                return Err(Error::Degenerate {
                    what: "the new knot vector lacks an old knot",
                });
            }
        }
        let t = knots.knots();
        let mm = knots.control_count();
        let points: Vec<V> = (0..mm)
            .map(|l| {
                // The non-empty span of the support nearest its middle keeps the
                // blossom's arguments closest to the span (least extrapolation).
                let mid = l + n.div_ceil(2);
                let jn = (l.max(n)..=(l + n).min(mm - 1))
                    .filter(|&jj| t[jj] < t[jj + 1])
                    .min_by_key(|&jj| jj.abs_diff(mid))
                    .unwrap_or_else(|| knots.span_clamped(t[l + 1]));
                let jo = self.knots().span_clamped(0.5 * (t[jn] + t[jn + 1]));
                self.blossom_on_span(jo, &t[l + 1..=l + n])
            })
            .collect();
        crate::vector::check_result("control points", &points)?;
        Ok(BSplineCurve::from_parts(knots, points))
    }

    /// The closed curve of degree `n` of the cyclic control polygon
    /// `points` (`m ≥ n + 1` distinct points): the first `n` points repeated
    /// at the end, uniform knots of [`KnotVector::periodic`] with domain
    /// `[0, m]`. It is `C^{n−1}` everywhere, including where it closes.
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// use glam::DVec2;
    /// let sq = vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
    /// let c = BSplineCurve::periodic(sq, 3)?;
    /// let d = c.domain();
    /// assert!((c.eval(d.start()) - c.eval(d.end())).length() < 1e-15);
    /// assert!((c.deriv(d.start(), 2) - c.deriv(d.end(), 2)).length() < 1e-13);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::TooShort`] for fewer than `n + 1` points; [`Error::NonFinite`].
    pub fn periodic(points: Vec<V>, degree: usize) -> Result<Self> {
        if points.len() <= degree {
            return Err(Error::TooShort {
                what: "control points",
                needed: degree.saturating_add(1),
                got: points.len(),
            });
        }
        check_finite("control points", &points)?;
        let m = points.len();
        let mut wrapped = points;
        for i in 0..degree {
            let p = wrapped[i];
            wrapped.push(p);
        }
        BSplineCurve::new(KnotVector::periodic(m, degree, 0.0, m as f64)?, wrapped)
    }
}
