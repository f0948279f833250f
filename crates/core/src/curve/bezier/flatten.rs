//! Drawing: uniform sampling, recursive subdivision to a depth and adaptive
//! flattening to a tolerance (lecture §3.2.3, Algorithms 3.2-3.3, Lemma 3.1).

use alloc::vec::Vec;

use super::{BezierCurve, subdivide::split_points};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::Vector;

/// The deepest recursion adaptive flattening accepts: `bound/tol ≤ 4^26`
/// covers tolerances down to f64 resolution relative to the curve's size.
pub(crate) const MAX_FLATTEN_DEPTH: usize = 26;

/// The deepest uniform subdivision [`BezierCurve::subdivide_to_depth`] makes (2^20 pieces).
pub const MAX_SUBDIVISION_DEPTH: usize = 20;

/// Lemma 3.1's bound on the distance between a Bézier curve over its own
/// interval and its chord: `‖F − L‖ ≤ 1/8 · max‖F''‖ ≤ n(n−1)/8 · max_i ‖Δ²b_i‖`
/// (in the local parameter, where `(t − s)` is 1).
pub(crate) fn flatness_bound<V: Vector>(b: &[V]) -> f64 {
    let n = b.len().saturating_sub(1);
    if n < 2 {
        return 0.0;
    }
    let m = b
        .windows(3)
        .fold(0.0f64, |m, w| m.max((w[2] - w[1] * 2.0 + w[0]).norm()));
    (n * (n - 1)) as f64 / 8.0 * m
}

impl<V: Vector> BezierCurve<V> {
    /// `count` points at equally spaced parameters from `s` to `t`
    /// (lecture Algorithm 3.2), into `out`.
    ///
    /// # Errors
    /// [`Error::TooShort`] if `out.len() < 2`; [`Error::NumericOverflow`].
    pub fn sample_uniform_into(&self, out: &mut [V]) -> Result<()> {
        if out.len() < 2 {
            return Err(Error::TooShort {
                what: "sample points",
                needed: 2,
                got: out.len(),
            });
        }
        let m = (out.len() - 1) as f64;
        for (j, o) in out.iter_mut().enumerate() {
            *o = self.eval(self.interval.global(j as f64 / m));
        }
        crate::vector::check_result("uniform samples", out)
    }

    /// `count` equally spaced samples (lecture Algorithm 3.2; example L906:
    /// `count = 5` samples at 0, ¼, ½, ¾, 1).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// let c = BezierCurve::new(vec![0.0, 1.0, 4.0, 6.0])?;
    /// assert_eq!(c.sample_uniform(3)?, vec![0.0, 2.625, 6.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::sample_uniform_into`]; [`Error::TooLarge`] if
    /// `count` points cannot be allocated.
    pub fn sample_uniform(&self, count: usize) -> Result<Vec<V>> {
        let mut out = crate::vector::try_vec("sample points", count, V::zero())?;
        self.sample_uniform_into(&mut out)?;
        Ok(out)
    }

    /// The `2^depth` pieces of recursive midpoint subdivision (lecture
    /// Algorithm 3.3, Figs. 3.8-3.9), left to right.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let pieces = c.subdivide_to_depth(3)?;
    /// assert_eq!(pieces.len(), 8);
    /// assert_eq!(pieces[4].interval().start(), 0.5);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] for `depth > MAX_SUBDIVISION_DEPTH` (20).
    pub fn subdivide_to_depth(&self, depth: usize) -> Result<Vec<BezierCurve<V>>> {
        if depth > MAX_SUBDIVISION_DEPTH {
            return Err(Error::ParameterOutOfRange {
                what: "subdivision depth",
                value: depth as f64,
            });
        }
        let mut pieces = alloc::vec![self.clone()];
        for _ in 0..depth {
            let mut next = Vec::with_capacity(pieces.len() * 2);
            for p in &pieces {
                let (l, r) = split_points(&p.points, 0.5);
                let (s, t) = (p.interval.start(), p.interval.end());
                let m = 0.5 * (s + t);
                // Midpoints of representable intervals stay strictly inside until
                // the interval is two ulps wide; then keep the piece whole.
                match (Interval::new(s, m), Interval::new(m, t)) {
                    (Ok(a), Ok(b)) => {
                        next.push(BezierCurve::from_parts(l, a));
                        next.push(BezierCurve::from_parts(r, b));
                    }
                    _ => next.push(p.clone()),
                }
            }
            pieces = next;
        }
        Ok(pieces)
    }

    /// The polyline of lecture Algorithm 3.3: the control polygons of the
    /// pieces of [`BezierCurve::subdivide_to_depth`], joined (shared end
    /// points once). It converges to the curve quadratically in `2^-depth`
    /// (lecture L893).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let poly = c.subdivision_polyline(2)?;
    /// assert_eq!(poly.len(), 4 * 3 + 1);
    /// assert_eq!(poly[6], c.eval(0.5));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::subdivide_to_depth`].
    pub fn subdivision_polyline(&self, depth: usize) -> Result<Vec<V>> {
        let pieces = self.subdivide_to_depth(depth)?;
        let mut out = Vec::with_capacity(pieces.len() * self.degree() + 1);
        out.push(self.start_point());
        for p in &pieces {
            out.extend_from_slice(&p.points[1..]);
        }
        Ok(out)
    }

    /// Adaptive flattening: calls `emit(u, F(u))` for the vertices of a
    /// polyline whose every chord stays within `tol` of the curve, by
    /// midpoint subdivision until Lemma 3.1's bound
    /// `n(n−1)/8 · max‖Δ²b_i‖ ≤ tol` holds on each piece (lecture Lemma 3.1,
    /// L882-L893). The first vertex is `(s, b_0)`, the last `(t, b_n)`.
    /// Each halving divides the bound by at least 4, so the depth is at most
    /// `⌈log_4(bound/tol)⌉`; one scratch buffer serves the whole recursion.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(0.0, 1.0), DVec2::new(1.0, 1.0), DVec2::X])?;
    /// let mut n = 0;
    /// c.flatten_with(1e-3, |_, _| n += 1)?;
    /// assert!(n > 2);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidTolerance`] for `tol ≤ 0` or non-finite;
    /// [`Error::ToleranceTooSmall`] if more than 26 halvings would be needed
    /// (`bound/tol > 4^26`).
    pub fn flatten_with(&self, tol: f64, mut emit: impl FnMut(f64, V)) -> Result<()> {
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(Error::InvalidTolerance { value: tol });
        }
        let bound = flatness_bound(&self.points);
        let depth = if bound <= tol {
            0
        } else {
            crate::math::ceil(crate::math::log2(bound / tol) / 2.0) as usize
        };
        if depth > MAX_FLATTEN_DEPTH || !bound.is_finite() {
            return Err(Error::ToleranceTooSmall { value: tol });
        }
        let len = self.points.len();
        // Per level: the piece being split (len) and its right half (len).
        let slab_len = len.checked_mul(2 * (depth + 1)).ok_or(Error::TooLarge {
            what: "flattening scratch",
            requested: usize::MAX,
        })?;
        let mut slab = crate::vector::try_vec("flattening scratch", slab_len, V::zero())?;
        slab[..len].copy_from_slice(&self.points);
        emit(self.interval.start(), self.start_point());
        let (s, t) = (self.interval.start(), self.interval.end());
        flatten_rec(&mut slab, len, 0, depth, 0.0, 1.0, tol, &mut |x, p| {
            let u = if x == 1.0 { t } else { s + x * (t - s) };
            emit(u, p)
        });
        Ok(())
    }

    /// [`BezierCurve::flatten_with`] collected into a polyline.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let coarse = c.flatten(1e-1)?;
    /// let fine = c.flatten(1e-4)?;
    /// assert!(fine.len() > coarse.len());
    /// assert_eq!(fine[fine.len() - 1], c.end_point());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::flatten_with`].
    pub fn flatten(&self, tol: f64) -> Result<Vec<V>> {
        let mut out = Vec::new();
        self.flatten_with(tol, |_, p| out.push(p))?;
        Ok(out)
    }
}

/// Level `d` of the slab holds the current piece at `[2·len·d, 2·len·d + len)`
/// and a spare right half after it. Emits the end point of every flat piece.
#[allow(clippy::too_many_arguments)]
fn flatten_rec<V: Vector>(
    slab: &mut [V],
    len: usize,
    d: usize,
    max_depth: usize,
    a: f64,
    b: f64,
    tol: f64,
    emit: &mut impl FnMut(f64, V),
) {
    let base = 2 * len * d;
    let flat = flatness_bound(&slab[base..base + len]) <= tol;
    if flat || d == max_depth {
        emit(b, slab[base + len - 1]);
        return;
    }
    // Split in place: the left half goes to level d+1's piece, the right half
    // to this level's spare slot.
    let (this, next) = slab.split_at_mut(base + 2 * len);
    let (piece, spare) = this[base..].split_at_mut(len);
    spare.copy_from_slice(piece);
    let child = &mut next[..len];
    child[0] = spare[0];
    for level in 1..len {
        for i in 0..len - level {
            spare[i] = V::lerp(spare[i], spare[i + 1], 0.5);
        }
        child[level] = spare[0];
    }
    let m = 0.5 * (a + b);
    flatten_rec(slab, len, d + 1, max_depth, a, m, tol, emit);
    // The right half, saved in this level's spare slot, becomes level d+1's piece.
    let (this, next) = slab.split_at_mut(base + 2 * len);
    next[..len].copy_from_slice(&this[base + len..base + 2 * len]);
    flatten_rec(slab, len, d + 1, max_depth, m, b, tol, emit);
}
