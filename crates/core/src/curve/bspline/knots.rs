//! Knot vectors (lecture §4.1, §4.4, eq. 4.7; Def. 4.3).

use alloc::boxed::Box;
use alloc::vec::Vec;
use core::ops::RangeInclusive;

use once_cell::race::OnceBox;

use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::check_scalars;

/// The most knots a [`KnotVector`] holds (2^26, half a gigabyte of `f64`):
/// constructors that would build more return [`Error::TooLarge`] before they
/// allocate.
pub const MAX_KNOTS: usize = 1 << 26;

/// A knot vector `t_0 ≤ t_1 ≤ … ≤ t_{m+n}` for degree `n` and `m` control
/// points (lecture §4.1, L1270; generalized knot vector eq. 4.7).
///
/// Invariants, checked by [`KnotVector::new`]: finite knots that never
/// decrease; at least `2n + 2` knots (so `m ≥ n + 1`); a knot value equal to
/// the first or the last knot occurs at most `n + 1` times, any other at most
/// `n` times (lecture L1516-L1520; once for degree 0); the domain
/// `[t_n, t_m]` is not empty.
///
/// The domain is `[t_n, t_m]` (lecture L1329: the partition of unity holds
/// there). Spans are half-open, `[t_j, t_{j+1})` (lecture L1279), except the
/// last non-empty span, which is closed so that `t_m` itself belongs to the
/// domain (the lecture leaves the right end open; this is the usual choice).
///
/// ```
/// use casteljau::KnotVector;
/// // lecture L1611: n = 3, m = 6
/// let t = KnotVector::new(vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0], 3)?;
/// assert_eq!(t.control_count(), 6);
/// assert_eq!(t.span(1.5)?, 4);
/// assert_eq!(t.span(3.0)?, 5); // the right end belongs to the last span
/// assert_eq!(t.greville(), vec![0.0, 1.0 / 3.0, 1.0, 2.0, 8.0 / 3.0, 3.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "KnotData", into = "KnotData"))]
pub struct KnotVector {
    knots: Vec<f64>,
    degree: usize,
    /// The span lookup, derived from the knots when first needed.
    lookup: OnceBox<SpanLookup>,
}

/// Knot vectors are equal when their degrees and knots are.
impl PartialEq for KnotVector {
    fn eq(&self, other: &Self) -> bool {
        self.degree == other.degree && self.knots == other.knots
    }
}

/// The span lookup of a knot vector: equal cells over the domain.
#[derive(Clone, Debug)]
struct SpanLookup {
    cells: Vec<SpanCell>,
    /// `cells / (t_m − t_n)`.
    scale: f64,
    /// `t_n`, the start of the domain.
    origin: f64,
    /// The index of the last cell, `cells − 1`.
    last: f64,
}

/// One cell of the span lookup: the span of the cell's parameters below
/// `threshold` and the span at or above it. A cell that holds two or more
/// distinct knots is marked by `above == SLOW_CELL` and scanned instead.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SpanCell {
    threshold: f64,
    below: u32,
    above: u32,
}

/// The mark of a lookup cell that holds more than one distinct knot.
const SLOW_CELL: u32 = u32::MAX;

/// The cell of `u` among the cells `0..=last` from `origin`, `scale` cells
/// per unit: `(u − origin)·scale` clamped to `[0, last]` (NaN gives 0) and
/// rounded to the nearest integer by adding 1.5·2^52, which leaves the
/// integer in the low bits of the sum (exact below 2^51; `last` is below
/// 2^31). Any monotone map would do, since the table is built by this
/// same expression; this one takes four instructions where a saturating
/// conversion and an integer clamp take ten.
#[inline]
fn cell_index(u: f64, origin: f64, scale: f64, last: f64) -> usize {
    let x = (u - origin) * scale;
    let x = if x > 0.0 { x } else { 0.0 };
    let x = if x < last { x } else { last };
    // truncation keeps the low 32 bits, the integer
    (x + 6_755_399_441_055_744.0).to_bits() as u32 as usize
}

/// The serialized form of a [`KnotVector`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct KnotData {
    degree: usize,
    knots: Vec<f64>,
}

#[cfg(feature = "serde")]
impl TryFrom<KnotData> for KnotVector {
    type Error = Error;
    fn try_from(d: KnotData) -> Result<Self> {
        KnotVector::new(d.knots, d.degree)
    }
}

#[cfg(feature = "serde")]
impl From<KnotVector> for KnotData {
    fn from(k: KnotVector) -> Self {
        KnotData {
            degree: k.degree,
            knots: k.knots,
        }
    }
}

impl KnotVector {
    /// A knot vector for degree `degree`.
    ///
    /// # Errors
    /// [`Error::TooShort`] for fewer than `2n + 2` knots; [`Error::TooLarge`]
    /// for more than [`MAX_KNOTS`];
    /// [`Error::NonFinite`]; [`Error::Knots`]; [`Error::InvalidInterval`] for an
    /// empty domain `t_n = t_m`; [`Error::NumericOverflow`] when the knot
    /// range `t_last − t_0` overflows; [`Error::Knots`] for two
    /// knots that differ by less than the knot range times `f64::EPSILON`
    /// (evaluation would divide by a difference that is noise).
    ///
    /// ```
    /// use casteljau::{Error, KnotVector};
    /// assert!(KnotVector::new(vec![0.0, 0.0, 1.0, 2.0, 2.0], 1).is_ok());
    /// let close = KnotVector::new(vec![0.0, 0.0, 1e-320, 2.0, 2.0], 1);
    /// assert_eq!(close.unwrap_err(), Error::Knots(casteljau::KnotError::TooClose { index: 2 }));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn new(knots: Vec<f64>, degree: usize) -> Result<Self> {
        let n = degree;
        let needed = 2usize.saturating_mul(n).saturating_add(2);
        check_knot_count(knots.len())?;
        if knots.len() < needed {
            return Err(Error::TooShort {
                what: "knots",
                needed,
                got: knots.len(),
            });
        }
        check_scalars("knots", &knots)?;
        if let Some(i) = knots.windows(2).position(|w| w[1] < w[0]) {
            return Err(Error::Knots(crate::error::KnotError::Decreasing {
                index: i + 1,
            }));
        }
        let (first, last) = (knots[0], knots[knots.len() - 1]);
        let range = last - first;
        if !range.is_finite() {
            return Err(Error::NumericOverflow {
                what: "the knot range",
            });
        }
        if let Some(i) = knots
            .windows(2)
            .position(|w| w[1] > w[0] && w[1] - w[0] < range * f64::EPSILON)
        {
            return Err(Error::Knots(crate::error::KnotError::TooClose {
                index: i + 1,
            }));
        }
        let mut i = 0;
        while i < knots.len() {
            let mut j = i;
            while j + 1 < knots.len() && knots[j + 1] == knots[i] {
                j += 1;
            }
            let mult = j - i + 1;
            // (Degree 0 is piecewise constant: its interior knots are simple.)
            let max = if knots[i] == first || knots[i] == last {
                n + 1
            } else {
                n.max(1)
            };
            if mult > max {
                return Err(Error::Knots(crate::error::KnotError::MultiplicityTooHigh {
                    index: i,
                    multiplicity: mult,
                    max,
                }));
            }
            i = j + 1;
        }
        let m = knots.len() - n - 1;
        if knots[n] >= knots[m] {
            return Err(Error::InvalidInterval {
                start: knots[n],
                end: knots[m],
            });
        }
        Ok(KnotVector {
            knots,
            degree,
            lookup: OnceBox::new(),
        })
    }

    /// Builds the span lookup table (on the first lookup): two cells per
    /// span. Which cell a knot falls in is computed by the very expression
    /// the lookup uses ([`cell_index`]), so the parameters of a cell lie above every
    /// knot of the cells before it and below every knot of the cells after
    /// it, exactly, rounding included. A cell with one distinct knot then
    /// needs one comparison; one with none, no comparison.
    fn build_lookup(&self) -> SpanLookup {
        let n = self.degree;
        let k = &self.knots;
        let m = k.len() - n - 1;
        let (a, b) = (k[n], k[m]);
        let cells = (2 * (m - n)).clamp(1, u32::MAX as usize / 2);
        let scale = cells as f64 / (b - a);
        let last = (cells - 1) as f64;
        // the first non-empty span (t_n < t_m, so there is one)
        let mut span = n;
        while k[span] == k[span + 1] {
            span += 1;
        }
        // Each distinct knot inside the domain, in order, with the span that
        // starts there (the last index holding that value).
        let mut next = span + 1;
        let mut boundary = || -> Option<(f64, usize, usize)> {
            if next >= m || k[next] >= b {
                return None;
            }
            let t = k[next];
            while k[next + 1] == t {
                next += 1;
            }
            let j = next;
            next += 1;
            Some((t, j, cell_index(t, a, scale, last)))
        };
        let mut pending = boundary();
        let mut lookup = Vec::with_capacity(cells);
        for c in 0..cells {
            let below = span as u32;
            let mut cell = SpanCell {
                threshold: f64::INFINITY,
                below,
                above: below,
            };
            let mut count = 0;
            while let Some((t, j, _)) = pending.filter(|p| p.2 == c) {
                if count == 0 {
                    cell.threshold = t;
                    cell.above = j as u32;
                } else {
                    cell.above = SLOW_CELL;
                }
                span = j;
                count += 1;
                pending = boundary();
            }
            lookup.push(cell);
        }
        SpanLookup {
            cells: lookup,
            scale,
            origin: a,
            last,
        }
    }

    /// The span lookup table, built on first use.
    #[inline]
    fn lookup(&self) -> &SpanLookup {
        self.lookup.get_or_init(|| Box::new(self.build_lookup()))
    }

    /// The uniform knot vector `t_i = a + i (b − a)/(m + n)` for `m` control
    /// points (lecture §4.5.5: `t_i = i·h`); its domain is `[t_n, t_m]`, not
    /// `[a, b]`.
    ///
    /// ```
    /// let t = casteljau::KnotVector::uniform(4, 2, 0.0, 6.0)?;
    /// assert_eq!(t.knots(), &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    /// assert_eq!(t.domain().start(), 2.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::TooShort`] for `m ≤ n`; [`Error::InvalidInterval`] for a bad `[a, b]`;
    /// [`Error::TooLarge`] for more than [`MAX_KNOTS`] knots.
    pub fn uniform(m: usize, degree: usize, a: f64, b: f64) -> Result<Self> {
        let d = Interval::new(a, b)?;
        check_count(m, degree)?;
        let count = m + degree + 1;
        let knots = (0..count)
            .map(|i| d.global(i as f64 / (count - 1) as f64))
            .collect();
        KnotVector::new(knots, degree)
    }

    /// The knot vector of a closed curve with `m ≥ n + 1` distinct control
    /// points whose domain is exactly `[a, b]`: uniform spacing `h = (b − a)/m`
    /// running `n` steps beyond each end, for the `m + n` control points of
    /// the wrapped polygon (see [`crate::BSplineCurve::periodic`]).
    ///
    /// ```
    /// let t = casteljau::KnotVector::periodic(4, 2, 0.0, 4.0)?;
    /// assert_eq!(t.knots(), &[-2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    /// assert_eq!(t.control_count(), 6);
    /// assert_eq!((t.domain().start(), t.domain().end()), (0.0, 4.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::TooShort`] for `m ≤ n`; [`Error::InvalidInterval`] for a bad `[a, b]`;
    /// [`Error::TooLarge`] for more than [`MAX_KNOTS`] knots.
    pub fn periodic(m: usize, degree: usize, a: f64, b: f64) -> Result<Self> {
        let d = Interval::new(a, b)?;
        check_count(m, degree)?;
        let n = degree as isize;
        let knots = (-n..=m as isize + n)
            .map(|i| {
                if i == m as isize {
                    b
                } else {
                    a + i as f64 * d.len() / m as f64
                }
            })
            .collect();
        KnotVector::new(knots, degree)
    }

    /// The clamped (open) knot vector on `[a, b]`: `a` and `b` with
    /// multiplicity `n + 1` and `m − n − 1` equally spaced interior knots
    /// (lecture Thm. 4.4: the curve interpolates its end control points).
    ///
    /// ```
    /// let t = casteljau::KnotVector::clamped(6, 3, 0.0, 3.0)?;
    /// assert_eq!(t.knots(), &[0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::TooShort`] for `m ≤ n`; [`Error::InvalidInterval`] for a bad `[a, b]`;
    /// [`Error::TooLarge`] for more than [`MAX_KNOTS`] knots.
    pub fn clamped(m: usize, degree: usize, a: f64, b: f64) -> Result<Self> {
        let d = Interval::new(a, b)?;
        check_count(m, degree)?;
        let spans = m - degree;
        let interior: Vec<f64> = (1..spans)
            .map(|i| d.global(i as f64 / spans as f64))
            .collect();
        Self::clamped_with_interior(&interior, degree, a, b)
    }

    /// The clamped knot vector with the given interior knots (non-decreasing,
    /// strictly inside `(a, b)`, each of multiplicity at most `n`).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::clamped_with_interior(&[0.5, 0.5, 2.0], 2, 0.0, 3.0)?;
    /// assert_eq!(t.multiplicity(0.5), 2);
    /// assert_eq!(t.control_count(), 6);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`KnotVector::new`]; [`Error::InvalidInterval`] for a bad `[a, b]`;
    /// [`Error::ParameterOutOfRange`] for an interior knot outside `(a, b)`.
    pub fn clamped_with_interior(interior: &[f64], degree: usize, a: f64, b: f64) -> Result<Self> {
        Interval::new(a, b)?;
        check_scalars("interior knots", interior)?;
        if let Some(&v) = interior.iter().find(|&&v| v <= a || v >= b) {
            return Err(Error::ParameterOutOfRange {
                what: "interior knot",
                value: v,
            });
        }
        let count = interior
            .len()
            .saturating_add(degree.saturating_mul(2))
            .saturating_add(2);
        check_knot_count(count)?;
        let mut knots = Vec::with_capacity(count);
        knots.extend(core::iter::repeat_n(a, degree + 1));
        knots.extend_from_slice(interior);
        knots.extend(core::iter::repeat_n(b, degree + 1));
        KnotVector::new(knots, degree)
    }

    /// The knot vector of a C0 piecewise Bézier curve of degree `n` over the
    /// breaks `u_0 < … < u_L`: interior breaks of multiplicity `n`, ends
    /// `n + 1` (lecture Cor. 4.1: between two knots of multiplicity `n` the
    /// curve is a Bézier curve). It has `nL + 1` control points.
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::from_bezier_breaks(&[0.0, 1.0, 3.0], 3)?;
    /// assert_eq!(t.knots(), &[0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 3.0, 3.0, 3.0, 3.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::TooShort`] for fewer than two breaks, [`Error::NotIncreasing`],
    /// [`Error::NonFinite`], [`Error::InvalidDegree`] for degree 0.
    pub fn from_bezier_breaks(breaks: &[f64], degree: usize) -> Result<Self> {
        if degree == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 1,
            });
        }
        if breaks.len() < 2 {
            return Err(Error::TooShort {
                what: "break points",
                needed: 2,
                got: breaks.len(),
            });
        }
        check_scalars("break points", breaks)?;
        if let Some(i) = breaks.windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::NotIncreasing {
                what: "break points",
                index: i + 1,
            });
        }
        let count = degree.saturating_mul(breaks.len()).saturating_add(2);
        check_knot_count(count)?;
        let mut knots = Vec::with_capacity(count);
        knots.push(breaks[0]);
        for &b in breaks {
            knots.extend(core::iter::repeat_n(b, degree));
        }
        knots.push(breaks[breaks.len() - 1]);
        KnotVector::new(knots, degree)
    }

    /// The knots `t_0..t_{m+n}`.
    #[inline]
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The degree `n`.
    #[inline]
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The number of control points `m = #knots − n − 1`.
    #[inline]
    pub fn control_count(&self) -> usize {
        self.knots.len() - self.degree - 1
    }

    /// The domain `[t_n, t_m]`.
    pub fn domain(&self) -> Interval {
        let m = self.control_count();
        // Non-empty by construction.
        Interval::new(self.knots[self.degree], self.knots[m]).unwrap_or(Interval::UNIT)
    }

    /// Whether the first and last knots have multiplicity `n + 1`.
    pub fn is_clamped(&self) -> bool {
        let n = self.degree;
        let k = &self.knots;
        k[0] == k[n] && k[k.len() - 1] == k[k.len() - 1 - n]
    }

    /// The span `j` with `t_j ≤ u < t_{j+1}` and `n ≤ j < m`; `u = t_m` gives
    /// the last non-empty span. O(1) on average (see [`KnotVector::span_clamped`]).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::clamped(5, 2, 0.0, 3.0)?; // knots 0,0,0,1,2,3,3,3
    /// assert_eq!(t.span(0.0)?, 2);
    /// assert_eq!(t.span(1.0)?, 3);
    /// assert_eq!(t.span(3.0)?, 4);
    /// assert!(t.span(3.5).is_err());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] outside the domain (NaN included).
    pub fn span(&self, u: f64) -> Result<usize> {
        let d = self.domain();
        if !d.contains(u) {
            return Err(Error::ParameterOutOfRange {
                what: "parameter",
                value: u,
            });
        }
        Ok(self.span_clamped(u))
    }

    /// The span of `u` clamped to the domain (so that values outside it
    /// extrapolate the first or last polynomial piece). A NaN gives the first
    /// span. O(1) through a lookup table of two cells per span: one
    /// comparison, without a branch, unless a cell holds two or more
    /// distinct knots (clustered knots), where a short scan follows.
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::clamped(5, 2, 0.0, 3.0)?;
    /// assert_eq!(t.span_clamped(-1.0), 2);
    /// assert_eq!(t.span_clamped(9.0), 4);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    #[inline]
    pub fn span_clamped(&self, u: f64) -> usize {
        let l = self.lookup();
        let c = l.cells[cell_index(u, l.origin, l.scale, l.last)];
        if c.above != SLOW_CELL {
            // the span below or above the cell's knot, without a branch
            return if u >= c.threshold { c.above } else { c.below } as usize;
        }
        self.span_scan(u, c.below as usize)
    }

    /// The general scan of [`KnotVector::span_clamped`] from a first guess.
    #[cold]
    fn span_scan(&self, u: f64, mut j: usize) -> usize {
        let n = self.degree;
        let m = self.control_count();
        let k = &self.knots;
        while j > n && k[j] > u {
            // Rounding in the cell index can land one cell late.
            j -= 1;
        }
        while j + 1 < m && k[j + 1] <= u {
            j += 1;
        }
        // At the right end (or beyond) step back over empty spans; before the
        // start (or for NaN) step forward to the first non-empty span.
        while j > n && k[j] == k[j + 1] {
            j -= 1;
        }
        while k[j] == k[j + 1] {
            j += 1;
        }
        j
    }

    /// The multiplicity of the knot value `u` (0 if it is not a knot).
    pub fn multiplicity(&self, u: f64) -> usize {
        let lo = self.knots.partition_point(|&t| t < u);
        let hi = self.knots.partition_point(|&t| t <= u);
        hi - lo
    }

    /// The distinct knot values with their multiplicities.
    pub fn distinct(&self) -> Vec<(f64, usize)> {
        let mut out: Vec<(f64, usize)> = Vec::new();
        for &t in &self.knots {
            match out.last_mut() {
                Some((v, c)) if *v == t => *c += 1,
                _ => out.push((t, 1)),
            }
        }
        out
    }

    /// The Greville abscissae `t*_i = (t_{i+1} + … + t_{i+n})/n`, i = 0..m−1
    /// (lecture Def. 4.3); for degree 0 the span midpoints. They give linear
    /// precision, `Σ N_i^n(u) t*_i = u` (lecture L1963).
    ///
    /// O(m) for any degree: each window's sum is the last one's with a knot
    /// added and one taken away, in compensated (two-sum) arithmetic, and
    /// summed afresh every `n` windows, so that no error builds up along the
    /// vector. Knots so large that a window's sum would overflow are summed
    /// scaled by a power of two (exactly).
    pub fn greville(&self) -> Vec<f64> {
        let n = self.degree;
        let (first, w) = if n == 0 { (0, 2) } else { (1, n) };
        let big = self.knots.iter().fold(0.0f64, |m, t| m.max(t.abs()));
        // 2^-k with 2^k ≥ 4w: then w knots of the scaled vector sum below 2^1022
        let scale = if big * (w as f64) < 1e300 {
            1.0
        } else {
            let k = (usize::BITS - w.leading_zeros()) as usize + 2;
            1.0 / crate::math::powi(2.0, k)
        };
        let knots = &self.knots[first..];
        let mut sum = TwoSum::default();
        (0..self.control_count())
            .map(|i| {
                if i % w == 0 {
                    sum = TwoSum::default();
                    knots[i..i + w].iter().for_each(|t| sum.add(t * scale));
                } else {
                    sum.add(knots[i + w - 1] * scale);
                    sum.add(-(knots[i - 1] * scale));
                }
                sum.value() / w as f64 / scale
            })
            .collect()
    }

    /// The control points that act at `u`: `span − n ..= span` (lecture
    /// Thm. 4.1.3, local control). Clamped to the domain.
    pub fn active_controls(&self, u: f64) -> RangeInclusive<usize> {
        let j = self.span_clamped(u);
        j - self.degree..=j
    }

    /// The parameter range a control point moves: the support
    /// `[t_i, t_{i+n+1}]` of `N_i^n` met with the domain (lecture §4.1, property 2).
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// let t = KnotVector::clamped(5, 2, 0.0, 3.0)?;
    /// let s = t.support(2)?; // N_2 lives on [t_2, t_5] = [0, 3]
    /// assert_eq!((s.start(), s.end()), (0.0, 3.0));
    /// assert_eq!(t.support(0)?.end(), 1.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::Degenerate`] if the support does
    /// not meet the domain in an interval.
    pub fn support(&self, i: usize) -> Result<Interval> {
        let m = self.control_count();
        if i >= m {
            return Err(Error::IndexOutOfRange {
                what: "control point",
                index: i,
                len: m,
            });
        }
        let d = self.domain();
        let a = self.knots[i].max(d.start());
        let b = self.knots[i + self.degree + 1].min(d.end());
        Interval::new(a, b).map_err(|_| Error::Degenerate {
            what: "the basis function vanishes on the domain",
        })
    }
}

fn check_count(m: usize, degree: usize) -> Result<()> {
    if m <= degree {
        return Err(Error::TooShort {
            what: "control points",
            needed: degree.saturating_add(1),
            got: m,
        });
    }
    check_knot_count(m.saturating_add(degree).saturating_add(1))
}

/// [`Error::TooLarge`] for more than [`MAX_KNOTS`] knots, before anything is allocated.
fn check_knot_count(count: usize) -> Result<()> {
    if count > MAX_KNOTS {
        return Err(Error::TooLarge {
            what: "knot vector",
            requested: count,
        });
    }
    Ok(())
}

/// A sum kept as `hi + lo` with `lo` the rounding errors of `hi`
/// (Knuth's two-sum): as accurate as summing in twice the precision.
#[derive(Clone, Copy, Default)]
struct TwoSum {
    hi: f64,
    lo: f64,
}

impl TwoSum {
    fn add(&mut self, x: f64) {
        let s = self.hi + x;
        let b = s - self.hi;
        self.lo += (self.hi - (s - b)) + (x - b);
        self.hi = s;
    }

    fn value(&self) -> f64 {
        self.hi + self.lo
    }
}
