//! Knot insertion (Boehm), refinement, knot removal and degree elevation
//! (lecture §4.5.3, Algorithm 4.2, eq. 4.13; §4.5.4, eqs. 4.14-4.15; §4.4,
//! Thm. 4.3 for the nested spaces).

use alloc::vec::Vec;

use super::curve::BSplineCurve;
use super::knots::KnotVector;
use crate::error::{Error, Result};
use crate::linalg::Matrix;
use crate::vector::{Vector, check_result, check_scalar, check_scalars};

/// One Boehm insertion, as data for drawing it (lecture Fig. 4.16-4.17):
/// the new points `d̄_i = (1 − α_i) d_{i−1} + α_i d_i` for
/// `i = j − n + 1 ..= j` with `α_i = (t̄ − t_i)/(t_{i+n} − t_i)`.
#[derive(Clone, Debug, PartialEq)]
pub struct BoehmInsertion<V: Vector> {
    /// The span `j` with `t_j ≤ t̄ < t_{j+1}` (the last non-empty span at the right end).
    pub span: usize,
    /// The index `j − n + 1` of the first new point.
    pub first: usize,
    /// The ratios `α_i`, i = j−n+1..=j.
    pub alphas: Vec<f64>,
    /// The curve after the insertion.
    pub curve: BSplineCurve<V>,
}

/// The result of a knot removal from a curve of type `C` (a B-spline or a
/// NURBS curve): the curve and the largest distance between its control
/// points re-expressed on the old knots and the old control points, an
/// upper bound of the distance between the curves (convex hull).
#[derive(Clone, Debug, PartialEq)]
pub struct KnotRemoval<C> {
    /// The curve with one knot fewer.
    pub curve: C,
    /// The bound `max_i ‖(A d)_i − d̄_i‖` (lecture eq. 4.14).
    pub error: f64,
}

impl<V: Vector> BSplineCurve<V> {
    /// Inserts the knot `t̄` once by Boehm's algorithm (lecture Algorithm
    /// 4.2, eq. 4.13), returning the construction; the curve is unchanged.
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// // lecture L1775: n = 3, local knots (0,1,2,4,5,6), t̄ = 3
    /// let t = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 4.0, 5.0, 6.0, 6.0, 6.0, 6.0], 3)?;
    /// let c = BSplineCurve::new(t, vec![0.0, 1.0, 2.0, 4.0, 3.0, 5.0, 6.0, 7.0])?;
    /// let b = c.boehm(3.0)?;
    /// assert_eq!(b.alphas, vec![0.75, 0.5, 0.25]); // β = ¾, δ = ½, ζ = ¼
    /// assert_eq!(b.curve.points().len(), 9);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] outside the
    /// domain; [`Error::Knots`] beyond `n` inside (or `n + 1`
    /// at the ends).
    pub fn boehm(&self, knot: f64) -> Result<BoehmInsertion<V>> {
        check_scalar("knot", knot)?;
        let j = self.knots().span(knot)?;
        let n = self.degree();
        let t = self.knots().knots();
        let mut new_knots = Vec::with_capacity(t.len() + 1);
        let pos = t.partition_point(|&x| x <= knot);
        new_knots.extend_from_slice(&t[..pos]);
        new_knots.push(knot);
        new_knots.extend_from_slice(&t[pos..]);
        let kv = KnotVector::new(new_knots, n)?;
        let d = self.points();
        let mut points = Vec::with_capacity(d.len() + 1);
        let first = (j + 1).saturating_sub(n);
        points.extend_from_slice(&d[..first]);
        let mut alphas = Vec::with_capacity(n);
        for i in first..=j {
            let a = crate::kernel::boehm_ratio(t, n, i, knot);
            alphas.push(a);
            points.push(V::lerp(d[i - 1], d[i], a));
        }
        // (For degree 0 the loop is empty and d_j is repeated: the split span keeps its value.)
        points.extend_from_slice(&d[j..]);
        Ok(BoehmInsertion {
            span: j,
            first,
            alphas,
            curve: BSplineCurve::from_parts(kv, points),
        })
    }

    /// Inserts `knot` once (see [`BSplineCurve::boehm`]).
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// let r = c.insert_knot(2.2)?;
    /// assert_eq!(r.points().len(), 7);
    /// assert!((r.eval(2.4) - c.eval(2.4)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::boehm`].
    pub fn insert_knot(&self, knot: f64) -> Result<Self> {
        Ok(self.boehm(knot)?.curve)
    }

    /// Inserts `knot` `times` times (up to full multiplicity `n` inside, where
    /// the curve passes through a control point: lecture L1786-L1790).
    ///
    /// ```
    /// use casteljau::{BSplineCurve, KnotVector};
    /// let c = BSplineCurve::new(KnotVector::clamped(6, 3, 0.0, 3.0)?, vec![0.0, 1.0, 3.0, 2.0, 5.0, 4.0])?;
    /// let r = c.insert_knot_times(1.5, 3)?; // full multiplicity n: the curve passes a control point
    /// assert!(r.points().iter().any(|p| (p - c.eval(1.5)).abs() < 1e-14));
    /// assert!(c.insert_knot_times(1.0, 3).is_err()); // 1 is already a knot
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineCurve::boehm`]; nothing is inserted if any step would fail.
    pub fn insert_knot_times(&self, knot: f64, times: usize) -> Result<Self> {
        check_scalar("knot", knot)?;
        let target = self.knots().multiplicity(knot).saturating_add(times);
        let d = self.domain();
        let t = self.knots().knots();
        let max = if knot == t[0] || knot == t[t.len() - 1] {
            self.degree() + 1
        } else {
            self.degree()
        };
        if target > max && d.contains(knot) {
            return Err(Error::Knots(crate::error::KnotError::MultiplicityTooHigh {
                index: self.knots().knots().partition_point(|&x| x < knot),
                multiplicity: target,
                max,
            }));
        }
        let mut c = self.clone();
        for _ in 0..times {
            c = c.insert_knot(knot)?;
        }
        Ok(c)
    }

    /// Inserts many knots at once (knot refinement; the Oslo/Boehm scheme of
    /// Piegl-Tiller's Algorithm A5.4), O(m + r n) for `r` new knots. The
    /// knots must be sorted and lie in the domain; the curve is unchanged.
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 2.0, 1.0, 3.0, 0.0], 3)?;
    /// let r = c.refine(&[0.25, 0.25, 0.6])?;
    /// assert_eq!(r.points().len(), 8);
    /// assert!((r.eval(0.4) - c.eval(0.4)).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Knots`] for unsorted knots;
    /// [`Error::ParameterOutOfRange`] outside the domain;
    /// [`Error::Knots`].
    pub fn refine(&self, new: &[f64]) -> Result<Self> {
        if new.is_empty() {
            return Ok(self.clone());
        }
        check_scalars("new knots", new)?;
        if let Some(i) = new.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::Knots(crate::error::KnotError::Decreasing {
                index: i + 1,
            }));
        }
        let dom = self.domain();
        if let Some(&v) = new.iter().find(|&&v| !dom.contains(v)) {
            return Err(Error::ParameterOutOfRange {
                what: "new knot",
                value: v,
            });
        }
        let p = self.degree();
        let u = self.knots().knots();
        // The merged knot vector, validated before any work.
        let mut merged = Vec::with_capacity(u.len() + new.len());
        let (mut a, mut b) = (0, 0);
        while a < u.len() || b < new.len() {
            if b >= new.len() || (a < u.len() && u[a] <= new[b]) {
                merged.push(u[a]);
                a += 1;
            } else {
                merged.push(new[b]);
                b += 1;
            }
        }
        let kv = KnotVector::new(merged, p)?;
        let q = crate::kernel::refine_points(u, p, self.points(), new);
        check_result("refined control points", &q)?;
        Ok(BSplineCurve::from_parts(kv, q))
    }

    /// Removes one copy of the interior knot `knot` by least squares
    /// (lecture §4.5.4): with `A` the matrix of inserting it back (eq. 4.14),
    /// the new points solve `AᵀA d = Aᵀ d̄` (eq. 4.15), a local tridiagonal
    /// system of `n + 1` unknowns. Fails if the bound exceeds `tol`.
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 2.0, 1.0, 3.0, 0.0], 3)?;
    /// let r = c.insert_knot(0.3)?.remove_knot(0.3, 1e-12)?;
    /// assert!(r.error < 1e-14);
    /// assert!((r.curve.points()[2] - c.points()[2]).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::InvalidTolerance`];
    /// [`Error::ParameterOutOfRange`] unless `knot` is a knot strictly inside the domain;
    /// [`Error::ToleranceNotMet`] if the error bound exceeds `tol`;
    /// [`Error::TooShort`] if the curve would have fewer than `n + 1` points.
    pub fn remove_knot(&self, knot: f64, tol: f64) -> Result<KnotRemoval<BSplineCurve<V>>> {
        check_scalar("knot", knot)?;
        if !(tol >= 0.0 && tol.is_finite()) {
            return Err(Error::InvalidTolerance { value: tol });
        }
        let n = self.degree();
        let tb = self.knots().knots();
        let dom = self.domain();
        if self.knots().multiplicity(knot) == 0 || knot <= dom.start() || knot >= dom.end() {
            return Err(Error::ParameterOutOfRange {
                what: "knot to remove",
                value: knot,
            });
        }
        // T: one copy of `knot` fewer.
        let pos = tb.partition_point(|&x| x < knot);
        let mut t: Vec<f64> = tb.to_vec();
        t.remove(pos);
        let kv = KnotVector::new(t, n)?;
        let m = kv.control_count();
        // The span of `knot` in T (t_j ≤ knot < t_{j+1}, n ≤ j < m: it is inside the domain).
        let tk = kv.knots();
        let j = kv.span_clamped(knot);
        let dbar = self.points();
        // Rows i of A: d̄_i = d_i (i ≤ j−n), (1−α_i) d_{i−1} + α_i d_i (j−n+1 ≤ i ≤ j), d_{i−1} (i ≥ j+1).
        let (lo, hi) = (j - n, j); // the unknowns of the local system
        let mut out: Vec<V> = Vec::with_capacity(m);
        for i in 0..lo {
            out.push(dbar[i]);
        }
        let size = hi - lo + 1;
        let mut ata = Matrix::try_zeros(size, size)?;
        let mut atb = alloc::vec![V::zero(); size];
        // Accumulate rows lo..=hi+1 of A restricted to columns lo..=hi.
        for row in lo..=hi + 1 {
            let mut coeffs: [(usize, f64); 2] = [(usize::MAX, 0.0); 2];
            if row + n <= j {
                coeffs[0] = (row, 1.0);
            } else if row > j {
                coeffs[0] = (row - 1, 1.0);
            } else {
                let a = (knot - tk[row]) / (tk[row + n] - tk[row]);
                coeffs[0] = (row - 1, 1.0 - a);
                coeffs[1] = (row, a);
            }
            for &(c1, v1) in &coeffs {
                if c1 < lo || c1 > hi {
                    continue;
                }
                atb[c1 - lo] += dbar[row] * v1;
                for &(c2, v2) in &coeffs {
                    if c2 >= lo && c2 <= hi {
                        let cur = ata.get(c1 - lo, c2 - lo);
                        ata.set(c1 - lo, c2 - lo, cur + v1 * v2);
                    }
                }
            }
        }
        let local = ata.solve(&atb)?;
        out.extend_from_slice(&local);
        for i in hi + 1..m {
            out.push(dbar[i + 1]);
        }
        check_result("control points after removal", &out)?;
        let curve = BSplineCurve::from_parts(kv, out);
        // The error bound: re-insert and compare with d̄.
        let back = curve.insert_knot(knot)?;
        let error = back
            .points()
            .iter()
            .zip(dbar)
            .fold(0.0f64, |e, (a, b)| e.max((*a - *b).norm()));
        if error > tol {
            return Err(Error::ToleranceNotMet { achieved: error });
        }
        Ok(KnotRemoval { curve, error })
    }

    /// Degree elevation: the same curve as a spline of degree `n + 1` over
    /// the same domain, each distinct knot of the domain one more time (so
    /// every join keeps its continuity `C^{n−μ}`, lecture Thm. 4.3; beyond
    /// the domain one knot is added at each end). The new control points are blossom
    /// values `d̄_l = f̄(t̄_{l+1}, …, t̄_{l+n+1})` of the elevated blossom
    /// `f̄(u_1..u_{n+1}) = 1/(n+1) Σ_k f(u_1..û_k..u_{n+1})` (lecture eq. 3.9,
    /// applied piecewise with Thm. 4.2). The `n + 1` blossoms of a point
    /// share their de Boor steps (see `omitted_sum`): O(m n²).
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// let c = BSplineCurve::clamped_uniform(vec![0.0, 2.0, 1.0, 3.0, 0.0], 2)?;
    /// let e = c.elevate()?;
    /// assert_eq!(e.degree(), 3);
    /// assert!((e.eval(0.7) - c.eval(0.7)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NumericOverflow`] on overflow.
    pub fn elevate(&self) -> Result<Self> {
        let n = self.degree();
        let dom = self.domain();
        let tt = self.knots().knots();
        // Knots inside the domain (all copies of t_n and t_m included) gain one
        // copy each; outside it one more knot is needed on each side, taken as a
        // second copy of the outermost knot if there are exterior knots at all.
        let mut nt = Vec::with_capacity(tt.len() + tt.len() / 2 + 2);
        let below: Vec<f64> = tt.iter().copied().filter(|&v| v < dom.start()).collect();
        let above: Vec<f64> = tt.iter().copied().filter(|&v| v > dom.end()).collect();
        if let Some(&first) = below.first() {
            nt.push(first);
        }
        nt.extend_from_slice(&below);
        for (v, mult) in self.knots().distinct() {
            if dom.contains(v) {
                nt.extend(core::iter::repeat_n(v, mult + 1));
            }
        }
        nt.extend_from_slice(&above);
        if let Some(&last) = above.last() {
            nt.push(last);
        }
        let kv = KnotVector::new(nt, n + 1)?;
        let t = kv.knots();
        let mm = kv.control_count();
        let (dom_lo, dom_hi) = (n + 1, mm - 1);
        let depth = (usize::BITS - (n + 1).leading_zeros()) as usize + 1;
        let mut scratch = alloc::vec![V::zero(); (n + 1) * depth];
        let mut points = Vec::with_capacity(mm);
        for l in 0..mm {
            // A non-empty span of the new vector inside the support and the domain.
            let range = l.max(dom_lo)..=(l + n + 1).min(dom_hi);
            // The span nearest the middle of the support: least extrapolation.
            let mid = l + (n + 1).div_ceil(2);
            let jn = range
                .clone()
                .filter(|&jj| t[jj] < t[jj + 1])
                .min_by_key(|&jj| jj.abs_diff(mid))
                .unwrap_or_else(|| kv.span_clamped(t[(l + 1).min(t.len() - 1)]));
            let mid = 0.5 * (t[jn] + t[jn + 1]);
            let jo = self.knots().span_clamped(mid);
            let full = &t[l + 1..=l + n + 1];
            let w = &self.points()[jo - n..=jo];
            let acc = self.omitted_sum(jo, w, 0, full, &mut scratch);
            points.push(acc / (n + 1) as f64);
        }
        check_result("elevated control points", &points)?;
        Ok(BSplineCurve::from_parts(kv, points))
    }

    /// `Σ_k f(args without args[k])`, the blossoms of span `j` at all
    /// arguments but one, from the de Boor points `w` after `level` steps
    /// (`w[level..]` hold them; `args.len() = n + 1 − level`). The blossom
    /// is symmetric, so the arguments may be taken in any order: the
    /// omissions from each half of `args` share the steps of the other
    /// half, taken first. With `s = args.len()` that is
    /// `T(s) = 2 T(s/2) + O(s²)`, O(n²) in all instead of the O(n³) of
    /// `n + 1` separate blossoms. `scratch` holds `n + 1` points for each
    /// level of halving below this one.
    fn omitted_sum(&self, j: usize, w: &[V], level: usize, args: &[f64], scratch: &mut [V]) -> V {
        let n = self.degree();
        if args.len() == 1 {
            return w[n]; // every other argument is taken: the blossom's value
        }
        let (first, second) = args.split_at(args.len() / 2);
        let (buf, rest) = scratch.split_at_mut(n + 1);
        let mut sum = V::zero();
        for (take, omit) in [(second, first), (first, second)] {
            buf[level..].copy_from_slice(&w[level..]);
            let mut l = level;
            for &u in take {
                self.de_boor_step(j, buf, l, u);
                l += 1;
            }
            sum += self.omitted_sum(j, buf, l, omit, rest);
        }
        sum
    }
}
