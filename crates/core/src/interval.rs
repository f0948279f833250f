//! Parameter intervals `[s, t]` (lecture Def. 2.4; chapter §6.10).

use crate::error::{Error, Result};

/// A parameter interval `Δ = [s, t]` with finite `s < t`.
///
/// Bézier curves are defined over any such interval (lecture Def. 3.1); the
/// local parameter is `φ(u) = (u − s)/(t − s)` (lecture Def. 2.4).
///
/// ```
/// use casteljau::Interval;
/// let d = Interval::new(-1.0, 1.0)?;
/// assert_eq!(d.local(0.0), 0.5);
/// assert_eq!(d.global(0.25), -0.5);
/// assert!(Interval::new(1.0, 1.0).is_err());
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "[f64; 2]", into = "[f64; 2]"))]
pub struct Interval {
    start: f64,
    end: f64,
}

impl Interval {
    /// The unit interval `[0, 1]`.
    pub const UNIT: Interval = Interval {
        start: 0.0,
        end: 1.0,
    };

    /// Builds `[start, end]`.
    ///
    /// # Errors
    /// [`Error::InvalidInterval`] if either end is not finite, if
    /// `start >= end`, or if the length `end − start` overflows.
    pub fn new(start: f64, end: f64) -> Result<Self> {
        if start.is_finite() && end.is_finite() && start < end && (end - start).is_finite() {
            Ok(Interval { start, end })
        } else {
            Err(Error::InvalidInterval { start, end })
        }
    }

    /// The start `s`.
    #[inline]
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The end `t`.
    #[inline]
    pub fn end(&self) -> f64 {
        self.end
    }

    /// The length `t − s` (always positive).
    #[inline]
    pub fn len(&self) -> f64 {
        self.end - self.start
    }

    /// The local parameter `(u − s)/(t − s)` of a global `u` (on `[0, 1]`
    /// `u` itself, without the division).
    #[inline]
    pub fn local(&self, u: f64) -> f64 {
        if self.start == 0.0 && self.end == 1.0 {
            return u;
        }
        (u - self.start) / (self.end - self.start)
    }

    /// The global parameter `s + x (t − s)` of a local `x`.
    ///
    /// Exact at `x = 0` and `x = 1`.
    #[inline]
    pub fn global(&self, x: f64) -> f64 {
        if x == 1.0 {
            self.end
        } else {
            self.start + x * (self.end - self.start)
        }
    }

    /// The reflection `s + t − u` of `u` in the interval (the parameter of a
    /// reversed curve), exact at the ends: `s ↦ t`, `t ↦ s`.
    ///
    /// ```
    /// use casteljau::Interval;
    /// let d = Interval::new(0.2, 1.2)?;
    /// assert_eq!(d.reflect(1.2), 0.2); // 0.2 + 1.2 − 1.2 would round to 0.19999999999999996
    /// assert_eq!(d.reflect(0.2), 1.2);
    /// assert!((d.reflect(0.5) - 0.9).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    #[inline]
    pub fn reflect(&self, u: f64) -> f64 {
        if u == self.start {
            self.end
        } else if u == self.end {
            self.start
        } else {
            self.start + self.end - u
        }
    }

    /// The point of the interval nearest to `u` (`u` itself inside it; NaN
    /// stays NaN). Unlike `f64::clamp` it has no bounds to check: an
    /// interval's ends are ordered.
    ///
    /// ```
    /// use casteljau::Interval;
    /// let d = Interval::new(0.0, 2.0)?;
    /// assert_eq!((d.clamp(-1.0), d.clamp(0.5), d.clamp(3.0)), (0.0, 0.5, 2.0));
    /// assert!(d.clamp(f64::NAN).is_nan());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    #[inline]
    pub fn clamp(&self, u: f64) -> f64 {
        if u < self.start {
            self.start
        } else if u > self.end {
            self.end
        } else {
            u
        }
    }

    /// Whether `u` lies in the closed interval.
    #[inline]
    pub fn contains(&self, u: f64) -> bool {
        self.start <= u && u <= self.end
    }
}

impl Default for Interval {
    fn default() -> Self {
        Interval::UNIT
    }
}

impl TryFrom<[f64; 2]> for Interval {
    type Error = Error;
    fn try_from(v: [f64; 2]) -> Result<Self> {
        Interval::new(v[0], v[1])
    }
}

impl From<Interval> for [f64; 2] {
    fn from(i: Interval) -> Self {
        [i.start, i.end]
    }
}
