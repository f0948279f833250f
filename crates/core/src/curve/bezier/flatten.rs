//! Drawing: uniform sampling and recursive subdivision to a depth (lecture
//! §3.2.3, Algorithms 3.2-3.3) and Lemma 3.1's flatness bound; adaptive
//! flattening of every curve type is in [`crate::curve::flatten`].

use alloc::vec::Vec;

use super::BezierCurve;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::split_points;
use crate::vector::Vector;

/// The deepest uniform subdivision [`BezierCurve::subdivide_to_depth`] makes (2^20 pieces).
pub const MAX_SUBDIVISION_DEPTH: usize = 20;

/// The most de Casteljau steps a uniform subdivision takes,
/// `2^depth · (n + 1)²` (2^26, tens of milliseconds: depth 20 up to degree
/// 7), or a uniform sampling, `count · n(n + 1)/2` (11 million points of a
/// cubic): deeper subdivisions and denser samplings of high degrees are
/// refused with [`Error::TooLarge`].
pub const MAX_SUBDIVISION_WORK: usize = 1 << 26;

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
    /// [`Error::TooShort`] if `out.len() < 2`; [`Error::NumericOverflow`];
    /// [`Error::TooLarge`] for more than [`MAX_SUBDIVISION_WORK`] steps.
    pub fn sample_uniform_into(&self, out: &mut [V]) -> Result<()> {
        if out.len() < 2 {
            return Err(Error::TooShort {
                what: "sample points",
                needed: 2,
                got: out.len(),
            });
        }
        self.check_sampling_work(out.len())?;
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
    /// As [`BezierCurve::sample_uniform_into`]; [`Error::TooLarge`] above
    /// [`MAX_SAMPLES`](crate::curve::MAX_SAMPLES) or if `count` points cannot
    /// be allocated.
    pub fn sample_uniform(&self, count: usize) -> Result<Vec<V>> {
        crate::curve::check_samples(count)?;
        self.check_sampling_work(count)?; // before allocating
        let mut out = crate::vector::try_vec("sample points", count, V::zero())?;
        self.sample_uniform_into(&mut out)?;
        Ok(out)
    }

    /// [`Error::TooLarge`] where `count` points by de Casteljau's scheme
    /// would take more than [`MAX_SUBDIVISION_WORK`] steps.
    fn check_sampling_work(&self, count: usize) -> Result<()> {
        let n = self.degree();
        let work = count.saturating_mul(n.saturating_mul(n + 1) / 2);
        if work > MAX_SUBDIVISION_WORK {
            return Err(Error::TooLarge {
                what: "uniform sampling work",
                requested: work,
            });
        }
        Ok(())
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
    /// assert_eq!(pieces[4].domain().start(), 0.5);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] for `depth > MAX_SUBDIVISION_DEPTH` (20);
    /// [`Error::TooLarge`] for more than [`MAX_SUBDIVISION_WORK`] steps.
    pub fn subdivide_to_depth(&self, depth: usize) -> Result<Vec<BezierCurve<V>>> {
        if depth > MAX_SUBDIVISION_DEPTH {
            return Err(Error::ParameterOutOfRange {
                what: "subdivision depth",
                value: depth as f64,
            });
        }
        let w = self.points.len();
        let work = (1usize << depth).saturating_mul(w.saturating_mul(w));
        if work > MAX_SUBDIVISION_WORK {
            return Err(Error::TooLarge {
                what: "subdivision work",
                requested: work,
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
}
