//! Bézier splines: piecewise Bézier curves with an interval per segment,
//! continuity at the joins and the constructions of lecture §3.3 and
//! chapter §6.5.

use alloc::vec::Vec;

use crate::curve::Piecewise;
use crate::curve::bezier::BezierCurve;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::poly::binomial;
use crate::vector::{Vector, check_finite, check_scalar, check_scalars};

/// A piecewise Bézier curve (lecture Def. 3.3): [`Piecewise`] over
/// [`BezierCurve`] segments. Segments may have different degrees; positions
/// need not agree at the joins (C0 is a property that
/// [`BezierSpline::continuity`] reports, not a requirement).
///
/// ```
/// use casteljau::{BezierCurve, BezierSpline, Interval};
/// use glam::DVec2;
/// let a = BezierCurve::with_interval(vec![DVec2::ZERO, DVec2::X, DVec2::ONE], Interval::new(0.0, 1.0)?)?;
/// let b = BezierCurve::with_interval(vec![DVec2::ONE, DVec2::new(1.0, 2.0), DVec2::new(2.0, 2.0)], Interval::new(1.0, 2.0)?)?;
/// let s = BezierSpline::new(vec![a, b])?;
/// assert_eq!(s.eval(1.5), s.segments()[1].eval(1.5));
/// assert_eq!(s.continuity(0, 1e-12)?, Some(1)); // C1: (1,1)-(1,0) equals (1,2)-(1,1)
/// # Ok::<(), casteljau::Error>(())
/// ```
pub type BezierSpline<V> = Piecewise<BezierCurve<V>>;

/// The two extension points of lecture §3.3.3's A-frame at a join: the line
/// `b_{n−2} b_{n−1}` extended by `Δ_r/Δ_l` and the line `c_2 c_1` extended
/// by `Δ_l/Δ_r`. A C1 join is C2 exactly when they coincide (the de Boor
/// point of the join).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct AFrame<V: Vector> {
    /// `b_{n−1} + (Δ_r/Δ_l)(b_{n−1} − b_{n−2})`.
    pub left_apex: V,
    /// `c_1 + (Δ_l/Δ_r)(c_1 − c_2)`.
    pub right_apex: V,
}

impl<V: Vector> BezierSpline<V> {
    /// The C0 spline of degree `n` whose segment `i` has the control points
    /// `points[n i ..= n (i+1)]` over `[breaks[i], breaks[i+1]]`.
    ///
    /// ```
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::new(2.0, 1.0), DVec2::new(2.0, 0.0)];
    /// let s = BezierSpline::from_joined_points(&p, 2, &[0.0, 1.0, 2.0])?;
    /// assert_eq!(s.len(), 2);
    /// assert_eq!(s.eval(1.0), DVec2::ONE);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] for degree 0; [`Error::LengthMismatch`]
    /// unless `points.len() = n (breaks.len() − 1) + 1`;
    /// [`Error::TooShort`] for fewer than two breaks; [`Error::NotIncreasing`]
    /// for breaks that do not increase; [`Error::NonFinite`].
    pub fn from_joined_points(points: &[V], degree: usize, breaks: &[f64]) -> Result<Self> {
        if degree == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 0,
            });
        }
        let segs = check_breaks(breaks)?;
        if points.len() != degree.saturating_mul(segs).saturating_add(1) {
            return Err(Error::LengthMismatch {
                what: "spline control points",
                expected: degree.saturating_mul(segs).saturating_add(1),
                got: points.len(),
            });
        }
        check_finite("spline control points", points)?;
        let segments = (0..segs)
            .map(|i| {
                Ok(BezierCurve::from_parts(
                    points[degree * i..=degree * (i + 1)].to_vec(),
                    Interval::new(breaks[i], breaks[i + 1])?,
                ))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Piecewise::from_chained(segments))
    }

    /// The control points with every join once, the numbering of
    /// [`BezierSpline::set_joined_point`]: all of segment 0, then each next
    /// segment without its first point (which the previous one ends with in
    /// a C0 spline).
    ///
    /// ```
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::new(2.0, 1.0), DVec2::new(2.0, 0.0)];
    /// let s = BezierSpline::from_joined_points(&p, 2, &[0.0, 1.0, 2.0])?;
    /// assert_eq!(s.joined_points(), p);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn joined_points(&self) -> Vec<V> {
        let mut v = Vec::new();
        for (s, seg) in self.segments.iter().enumerate() {
            v.extend_from_slice(&seg.points()[usize::from(s > 0)..]);
        }
        v
    }

    /// Moves joined point `i` (see [`BezierSpline::joined_points`]); a join
    /// point moves the end of the left segment and the start of the right
    /// one together.
    ///
    /// ```
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::new(2.0, 1.0), DVec2::new(2.0, 0.0)];
    /// let mut s = BezierSpline::from_joined_points(&p, 2, &[0.0, 1.0, 2.0])?;
    /// s.set_joined_point(2, DVec2::new(1.0, 3.0))?; // the join
    /// assert_eq!(s.segments()[0].end_point(), DVec2::new(1.0, 3.0));
    /// assert_eq!(s.segments()[1].start_point(), DVec2::new(1.0, 3.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`].
    pub fn set_joined_point(&mut self, i: usize, p: V) -> Result<()> {
        check_finite("control point", core::slice::from_ref(&p))?;
        let mut k = i;
        for s in 0..self.segments.len() {
            let n = self.segments[s].degree();
            let first = usize::from(s > 0);
            let count = n + 1 - first;
            if k < count {
                let local = k + first;
                self.segments[s].set_point(local, p)?;
                if local == n && s + 1 < self.segments.len() {
                    self.segments[s + 1].set_point(0, p)?;
                }
                return Ok(());
            }
            k -= count;
        }
        Err(Error::IndexOutOfRange {
            what: "joined control point",
            index: i,
            len: self.joined_points().len(),
        })
    }

    /// Whether the spline is C^k at join `join` (between segments `join`
    /// and `join + 1`): all derivatives of order `0..=k` agree (lecture
    /// Def. 3.4) within `tol` relative to their size
    /// (`‖F^(j) − G^(j)‖ ≤ tol · max(1, ‖F^(j)‖, ‖G^(j)‖)`).
    ///
    /// ```
    /// use casteljau::{BezierCurve, BezierSpline, Interval};
    /// use glam::DVec2;
    /// let a = BezierCurve::with_interval(vec![DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0)], Interval::new(0.0, 1.0)?)?;
    /// let b = BezierCurve::with_interval(vec![DVec2::new(3.0, 0.0), DVec2::new(5.0, 0.0), DVec2::new(5.0, 2.0), DVec2::new(6.0, 2.0)], Interval::new(1.0, 3.0)?)?;
    /// let mut s = BezierSpline::new(vec![a, b])?;
    /// assert!(s.is_ck(0, 0, 1e-12)?); // C0: they meet at (3, 0)
    /// assert!(!s.is_ck(0, 1, 1e-12)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a bad join; [`Error::InvalidTolerance`].
    pub fn is_ck(&self, join: usize, k: usize, tol: f64) -> Result<bool> {
        crate::vector::check_tolerance(tol)?;
        let (f, g) = self.join(join)?;
        let u = g.domain().start();
        // Above both degrees every derivative is zero on both sides.
        let k = k.min(f.degree().max(g.degree()));
        Ok((0..=k).all(|j| close(f.deriv(u, j), g.deriv(u, j), tol)))
    }

    /// The highest `k` for which the join is C^k, or `None` if it is not
    /// even C0. `Some(max(n, m))` means the segments are pieces of one
    /// polynomial (C^∞).
    ///
    /// # Errors
    /// As [`BezierSpline::is_ck`].
    pub fn continuity(&self, join: usize, tol: f64) -> Result<Option<usize>> {
        crate::vector::check_tolerance(tol)?;
        let (f, g) = self.join(join)?;
        let u = g.domain().start();
        let top = f.degree().max(g.degree());
        let mut best = None;
        for j in 0..=top {
            if !close(f.deriv(u, j), g.deriv(u, j), tol) {
                break;
            }
            best = Some(j);
        }
        Ok(best)
    }

    /// The A-frame of join `join` (lecture §3.3.3, L1172): needs degree ≥ 2
    /// on both sides.
    ///
    /// ```
    /// use casteljau::{BezierCurve, BezierSpline, Interval};
    /// use glam::DVec2;
    /// let a = BezierCurve::with_interval(vec![DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0)], Interval::new(0.0, 1.0)?)?;
    /// let b = BezierCurve::with_interval(vec![DVec2::new(3.0, 0.0), DVec2::new(5.0, 0.0), DVec2::new(5.0, 2.0), DVec2::new(6.0, 2.0)], Interval::new(1.0, 3.0)?)?;
    /// let mut s = BezierSpline::new(vec![a, b])?;
    /// s.make_ck(0, 2)?;
    /// let f = s.a_frame(0)?;
    /// assert!((f.left_apex - f.right_apex).length() < 1e-12); // C2: the apexes meet
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::InvalidDegree`] for a segment of degree below 2.
    pub fn a_frame(&self, join: usize) -> Result<AFrame<V>> {
        let (f, g) = self.join(join)?;
        for s in [f, g] {
            if s.degree() < 2 {
                return Err(Error::InvalidDegree {
                    degree: s.degree(),
                    requested: 2,
                });
            }
        }
        let (b, c) = (f.points(), g.points());
        let n = b.len() - 1;
        let r = g.domain().len() / f.domain().len();
        Ok(AFrame {
            left_apex: b[n - 1] + (b[n - 1] - b[n - 2]) * r,
            right_apex: c[1] + (c[1] - c[2]) / r,
        })
    }

    /// Replaces segment `i` by `seg`, which must have the same interval.
    ///
    /// ```
    /// use casteljau::{BezierCurve, BezierSpline};
    /// use glam::DVec2;
    /// let mut s = BezierSpline::from_joined_points(&[DVec2::ZERO, DVec2::X, DVec2::ONE], 1, &[0.0, 1.0, 2.0])?;
    /// let seg = BezierCurve::with_interval(vec![DVec2::X, DVec2::new(2.0, 1.0)], s.segments()[1].domain())?;
    /// s.replace_segment(1, seg)?;
    /// assert_eq!(s.eval(2.0), DVec2::new(2.0, 1.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::DoesNotChain`] for another interval.
    pub fn replace_segment(&mut self, i: usize, seg: BezierCurve<V>) -> Result<()> {
        if i >= self.segments.len() {
            return Err(Error::IndexOutOfRange {
                what: "segment",
                index: i,
                len: self.segments.len(),
            });
        }
        if seg.domain() != self.segments[i].domain() {
            return Err(Error::DoesNotChain {
                what: "segment intervals",
                index: i,
            });
        }
        self.segments[i] = seg;
        Ok(())
    }

    /// Makes join `join` C^k by moving the first `k + 1` control points of
    /// segment `join + 1`, keeping segment `join`: the derivatives of the
    /// right segment at the join are matched order by order,
    /// `c_j = Δ_r^j (m−j)!/m! · F^(j) − Σ_{i<j} C(j,i)(−1)^(j−i) c_i`
    /// (lecture Thm. 3.2 and L1135). For equal degrees this is lecture
    /// Thm. 3.7's extrapolated de Casteljau (see
    /// [`BezierCurve::ck_continuation`]); `k = 1` is the collinear
    /// construction with the ratio of the intervals (lecture §3.3.3).
    ///
    /// ```
    /// use casteljau::{BezierCurve, BezierSpline, Interval};
    /// use glam::DVec2;
    /// let a = BezierCurve::with_interval(vec![DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0)], Interval::new(0.0, 1.0)?)?;
    /// let b = BezierCurve::with_interval(vec![DVec2::new(3.0, 0.0), DVec2::new(5.0, 0.0), DVec2::new(5.0, 2.0), DVec2::new(6.0, 2.0)], Interval::new(1.0, 3.0)?)?;
    /// let mut s = BezierSpline::new(vec![a, b])?;
    /// s.make_ck(0, 2)?;
    /// assert!(s.is_ck(0, 2, 1e-12)?);
    /// // C1 with intervals 1 and 2: c1 = c0 + (Δr/Δl)(b3 − b2)
    /// assert_eq!(s.segments()[1].points()[1], DVec2::new(5.0, -2.0));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::InvalidDegree`] if `k` exceeds the
    /// right segment's degree; [`Error::NumericOverflow`].
    pub fn make_ck(&mut self, join: usize, k: usize) -> Result<()> {
        let (f, g) = self.join(join)?;
        if k > g.degree() {
            return Err(Error::InvalidDegree {
                degree: g.degree(),
                requested: k,
            });
        }
        let u = g.domain().start();
        let targets: Vec<V> = (0..=k).map(|j| f.deriv(u, j)).collect();
        self.set_start_derivatives(join, &targets)
    }

    /// Moves the first `targets.len()` control points of segment `join + 1`
    /// so that its derivatives of order `0..targets.len()` at its start are
    /// `targets`: `c_j = Δ_r^j (m−j)!/m! · G^(j) − Σ_{i<j} C(j,i)(−1)^(j−i) c_i`
    /// (lecture Thm. 3.2 and L1135), the shared step of the C^k and G^k
    /// constructions.
    pub(crate) fn set_start_derivatives(&mut self, join: usize, targets: &[V]) -> Result<()> {
        let (_, g) = self.join(join)?;
        let m = g.degree();
        if targets.len() > m + 1 {
            return Err(Error::InvalidDegree {
                degree: m,
                requested: targets.len() - 1,
            });
        }
        let h = g.domain().len();
        let mut c: Vec<V> = g.points().to_vec();
        let mut scale = 1.0; // Δ_r^j (m−j)!/m!
        for (j, t) in targets.iter().enumerate() {
            if j > 0 {
                scale *= h / (m - j + 1) as f64;
            }
            let mut cj = *t * scale;
            for (i, ci) in c.iter().enumerate().take(j) {
                let sign = if (j - i).is_multiple_of(2) { 1.0 } else { -1.0 };
                cj -= *ci * (sign * binomial(j, i));
            }
            c[j] = cj;
        }
        crate::vector::check_result("adjusted control points", &c)?;
        let interval = g.domain();
        self.segments[join + 1] = BezierCurve::from_parts(c, interval);
        Ok(())
    }

    /// Makes join `join` C1 by moving the join point to
    /// `(n Δ_r b_{n−1} + m Δ_l c_1)/(n Δ_r + m Δ_l)` on the segment
    /// `b_{n−1} c_1` (chapter eq. 6.15 for unit intervals; lecture §3.3.3),
    /// keeping every other point.
    ///
    /// ```
    /// use casteljau::{BezierCurve, BezierSpline, Interval};
    /// use glam::DVec2;
    /// let a = BezierCurve::with_interval(vec![DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0)], Interval::new(0.0, 1.0)?)?;
    /// let b = BezierCurve::with_interval(vec![DVec2::new(3.0, 0.0), DVec2::new(5.0, 0.0), DVec2::new(5.0, 2.0), DVec2::new(6.0, 2.0)], Interval::new(1.0, 3.0)?)?;
    /// let mut s = BezierSpline::new(vec![a, b])?;
    /// s.make_c1_at_joint(0)?;
    /// assert!(s.is_ck(0, 1, 1e-12)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::InvalidDegree`] for a segment of degree 0.
    pub fn make_c1_at_joint(&mut self, join: usize) -> Result<()> {
        let (f, g) = self.join(join)?;
        let p = c1_join_point(
            f.points()[f.degree().saturating_sub(1)],
            g.points()[1.min(g.degree())],
            f.degree(),
            g.degree(),
            f.domain().len(),
            g.domain().len(),
        )?;
        let n = f.degree();
        self.segments[join].points_mut_unchecked()[n] = p;
        self.segments[join + 1].points_mut_unchecked()[0] = p;
        Ok(())
    }

    /// Appends a segment over `[u_L, end]` of the last segment's degree `n`
    /// that joins C^k: its first `k + 1` points come from
    /// [`BezierCurve::ck_continuation`], the remaining `n − k` are `free`.
    ///
    /// ```
    /// use casteljau::{BezierCurve, BezierSpline, Interval};
    /// use glam::DVec2;
    /// let a = BezierCurve::with_interval(vec![DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0)], Interval::new(0.0, 1.0)?)?;
    /// let b = BezierCurve::with_interval(vec![DVec2::new(3.0, 0.0), DVec2::new(5.0, 0.0), DVec2::new(5.0, 2.0), DVec2::new(6.0, 2.0)], Interval::new(1.0, 3.0)?)?;
    /// let mut s = BezierSpline::new(vec![a, b])?;
    /// s.extend_ck(4.0, 2, &[DVec2::new(9.0, 0.0)])?;
    /// assert_eq!(s.len(), 3);
    /// assert!(s.is_ck(1, 2, 1e-9)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] if `k > n`; [`Error::LengthMismatch`] unless
    /// `free.len() = n − k`; as [`BezierCurve::ck_continuation`].
    pub fn extend_ck(&mut self, end: f64, k: usize, free: &[V]) -> Result<()> {
        let last = &self.segments[self.segments.len() - 1];
        let n = last.degree();
        if k > n {
            return Err(Error::InvalidDegree {
                degree: n,
                requested: k,
            });
        }
        if free.len() != n - k {
            return Err(Error::LengthMismatch {
                what: "free control points",
                expected: n - k,
                got: free.len(),
            });
        }
        check_finite("free control points", free)?;
        let mut points = last.ck_continuation(end, k)?;
        points.extend_from_slice(free);
        let seg = BezierCurve::from_parts(points, Interval::new(last.domain().end(), end)?);
        self.segments.push(seg);
        Ok(())
    }

    /// The C2 cubic Bézier spline of de Boor points `d_{−1}, d_0, …, d_{L+1}`
    /// (`L + 3` points) over the breaks `u_0 < … < u_L` (lecture §3.3.3,
    /// L1191, Fig. 3.17). With `Δ_i = u_{i+1} − u_i` and `Δ_{−1} = Δ_L = 0`:
    /// `b_{3i+1} = ((Δ_i + Δ_{i+1}) d_i + Δ_{i−1} d_{i+1})/(Δ_{i−1} + Δ_i + Δ_{i+1})`,
    /// `b_{3i+2} = (Δ_{i+1} d_i + (Δ_{i−1} + Δ_i) d_{i+1})/(Δ_{i−1} + Δ_i + Δ_{i+1})`,
    /// `b_{3i} = (Δ_i b_{3i−1} + Δ_{i−1} b_{3i+1})/(Δ_{i−1} + Δ_i)` at the joins,
    /// `b_0 = d_{−1}`, `b_{3L} = d_{L+1}`. Every join is an A-frame.
    ///
    /// ```
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// let d = [DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 3.0), DVec2::new(5.0, 1.0), DVec2::new(6.0, 0.0)];
    /// let s = BezierSpline::cubic_c2_from_de_boor(&d, &[0.0, 1.0, 3.0])?;
    /// assert_eq!(s.len(), 2);
    /// assert!(s.is_ck(0, 2, 1e-12)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierSpline::from_joined_points`] for the breaks;
    /// [`Error::LengthMismatch`] unless there are `L + 3` de Boor points.
    pub fn cubic_c2_from_de_boor(de_boor: &[V], breaks: &[f64]) -> Result<Self> {
        let l = check_breaks(breaks)?;
        if de_boor.len() != l + 3 {
            return Err(Error::LengthMismatch {
                what: "de Boor points",
                expected: l.saturating_add(3),
                got: de_boor.len(),
            });
        }
        check_finite("de Boor points", de_boor)?;
        // d(i) = d_i for i = -1..=L+1
        let d = |i: isize| de_boor[(i + 1) as usize];
        let delta = |i: isize| {
            if i < 0 || i >= l as isize {
                0.0
            } else {
                breaks[i as usize + 1] - breaks[i as usize]
            }
        };
        let mut b = alloc::vec![V::zero(); 3 * l + 1];
        for i in 0..l as isize {
            let (dm, d0, dp) = (delta(i - 1), delta(i), delta(i + 1));
            let sum = dm + d0 + dp;
            b[(3 * i + 1) as usize] = (d(i) * (d0 + dp) + d(i + 1) * dm) / sum;
            b[(3 * i + 2) as usize] = (d(i) * dp + d(i + 1) * (dm + d0)) / sum;
        }
        for i in 1..l {
            let (dm, d0) = (delta(i as isize - 1), delta(i as isize));
            b[3 * i] = (b[3 * i - 1] * d0 + b[3 * i + 1] * dm) / (dm + d0);
        }
        b[0] = d(-1);
        b[3 * l] = d(l as isize + 1);
        Self::from_joined_points(&b, 3, breaks)
    }
}

impl<V: Vector> BezierCurve<V> {
    /// The first `k + 1` control points of the segment over `[t, end]`
    /// (`t` the end of this curve's interval `[r, t]`) that continues this
    /// curve C^k: `c_i = b_{n−i}^i(end)`, the last point of level `i` of de
    /// Casteljau run at `end`, an extrapolation with ratio
    /// `(end − r)/(t − r) > 1` (lecture Thm. 3.7, eq. 3.11, L1153). With
    /// `k = n` the continuation is the same polynomial.
    ///
    /// ```
    /// use casteljau::{BezierCurve, Interval};
    /// use glam::DVec2;
    /// // lecture L1176-L1184: the parabola over [-1, 1] continued onto [1, 3]
    /// let f = BezierCurve::with_interval(
    ///     vec![DVec2::new(-1.0, 1.0), DVec2::new(0.0, -1.0), DVec2::new(1.0, 1.0)],
    ///     Interval::new(-1.0, 1.0)?,
    /// )?;
    /// let c = f.ck_continuation(3.0, 2)?;
    /// assert_eq!(c, vec![DVec2::new(1.0, 1.0), DVec2::new(2.0, 3.0), DVec2::new(3.0, 9.0)]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] unless `end` is
    /// beyond the interval's end; [`Error::InvalidDegree`] if `k > n`;
    /// [`Error::NumericOverflow`].
    pub fn ck_continuation(&self, end: f64, k: usize) -> Result<Vec<V>> {
        check_scalar("continuation end", end)?;
        let n = self.degree();
        if k > n {
            return Err(Error::InvalidDegree {
                degree: n,
                requested: k,
            });
        }
        if end <= self.domain().end() {
            return Err(Error::ParameterOutOfRange {
                what: "continuation end",
                value: end,
            });
        }
        let scheme = self.de_casteljau(end)?;
        let c: Vec<V> = (0..=k)
            .map(|i| {
                let level = scheme.level(i);
                level[level.len() - 1]
            })
            .collect();
        crate::vector::check_result("continuation points", &c)?;
        Ok(c)
    }
}

/// The join point `P_n = Q_0` that makes two segments of degrees `n`, `m`
/// over intervals of lengths `Δ_l`, `Δ_r` C1, given their neighbours
/// `P_{n−1}` and `Q_1`: `(n Δ_r P_{n−1} + m Δ_l Q_1)/(n Δ_r + m Δ_l)`
/// (chapter eq. 6.15 for `Δ_l = Δ_r`: `P_n = m/(m+n) Q_1 + n/(m+n) P_{n−1}`).
///
/// ```
/// use casteljau::curve::bezier_spline::c1_join_point;
/// use glam::DVec2;
/// let p = c1_join_point(DVec2::new(4.75, -2.25), DVec2::new(7.0, 0.0), 4, 5, 1.0, 1.0)?;
/// assert_eq!(p, DVec2::new(6.0, -1.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidDegree`] for a degree 0; [`Error::NonFinite`];
/// [`Error::InvalidInterval`] for non-positive lengths.
pub fn c1_join_point<V: Vector>(
    prev: V,
    next: V,
    n: usize,
    m: usize,
    left_len: f64,
    right_len: f64,
) -> Result<V> {
    let (wl, wr) = c1_weights(n, m, left_len, right_len)?;
    check_finite("neighbour points", &[prev, next])?;
    Ok(prev * wl + next * wr)
}

/// The neighbour `P_{n−1} = P_n − (m Δ_l)/(n Δ_r) (Q_1 − Q_0)` that makes a
/// join at `P_n = Q_0` C1 (chapter eq. 6.15 solved for `P_{n−1}`; the
/// worked example at L517-L521 has `P_3 = (19/4, −9/4)`, not the book's
/// `(21/4, −9/4)`).
///
/// ```
/// use casteljau::curve::bezier_spline::c1_previous_point;
/// use glam::DVec2;
/// let p3 = c1_previous_point(DVec2::new(6.0, -1.0), DVec2::new(7.0, 0.0), 4, 5, 1.0, 1.0)?;
/// assert_eq!(p3, DVec2::new(4.75, -2.25));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`c1_join_point`].
pub fn c1_previous_point<V: Vector>(
    joint: V,
    next: V,
    n: usize,
    m: usize,
    left_len: f64,
    right_len: f64,
) -> Result<V> {
    c1_weights(n, m, left_len, right_len)?;
    check_finite("points", &[joint, next])?;
    let r = (m as f64 * left_len) / (n as f64 * right_len);
    Ok(joint - (next - joint) * r)
}

fn c1_weights(n: usize, m: usize, left_len: f64, right_len: f64) -> Result<(f64, f64)> {
    if n == 0 || m == 0 {
        return Err(Error::InvalidDegree {
            degree: 0,
            requested: 1,
        });
    }
    check_scalars("interval lengths", &[left_len, right_len])?;
    if left_len <= 0.0 || right_len <= 0.0 {
        return Err(Error::InvalidInterval {
            start: left_len,
            end: right_len,
        });
    }
    let (a, b) = (n as f64 * right_len, m as f64 * left_len);
    Ok((a / (a + b), b / (a + b)))
}

fn check_breaks(breaks: &[f64]) -> Result<usize> {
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
    Ok(breaks.len() - 1)
}

fn close<V: Vector>(a: V, b: V, tol: f64) -> bool {
    (a - b).norm() <= tol * 1.0f64.max(a.norm()).max(b.norm())
}
