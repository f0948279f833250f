//! The vector space all algorithms are generic over.
//!
//! Geometry is `f64`. A 1-D function graph, a planar curve, a space curve and
//! a homogeneous (rational) curve share one code path by being generic over
//! [`Vector`], which is implemented for `f64`, [`DVec2`], [`DVec3`] and
//! [`DVec4`].

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};
use glam::{DVec2, DVec3, DVec4};

use crate::error::{Error, Result};

/// A point or vector of a real affine space of fixed dimension.
///
/// Points and vectors share the type, as in glam; affine combinations are
/// written with [`Vector::lerp`] or as `a * α + b * β` with `α + β = 1`.
/// Division by a scalar divides each coordinate (correctly rounded, unlike
/// multiplication by a rounded reciprocal).
///
/// ```
/// use casteljau::Vector;
/// use glam::DVec2;
/// let a = DVec2::new(0.0, 0.0);
/// let b = DVec2::new(2.0, 4.0);
/// assert_eq!(Vector::lerp(a, b, 0.25), DVec2::new(0.5, 1.0));
/// assert_eq!(<DVec2 as Vector>::DIM, 2);
/// assert_eq!(b.coord(1), 4.0);
/// ```
pub trait Vector:
    Copy
    + Debug
    + PartialEq
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + Send
    + Sync
    + 'static
{
    /// The number of coordinates.
    const DIM: usize;

    /// The zero vector (the origin).
    fn zero() -> Self;

    /// Coordinate `i` (`i < DIM`); out-of-range indices give 0.
    fn coord(&self, i: usize) -> f64;

    /// Builds a vector from its coordinates; missing ones are 0.
    fn from_coords(coords: &[f64]) -> Self;

    /// The Euclidean inner product.
    fn dot(self, other: Self) -> f64;

    /// Whether every coordinate is finite.
    fn is_finite_vec(&self) -> bool;

    /// `(1 - t) a + t b`, the affine combination of the de Casteljau step
    /// (lecture §3.2.1, Algorithm 3.1; chapter §6.6, the mediation operator).
    #[inline]
    fn lerp(a: Self, b: Self, t: f64) -> Self {
        a * (1.0 - t) + b * t
    }

    /// The squared Euclidean norm.
    #[inline]
    fn norm_squared(self) -> f64 {
        self.dot(self)
    }

    /// The Euclidean norm, without overflow or underflow in the squares: a
    /// vector of coordinates near `1e300` (or `1e-300`) has its true length.
    ///
    /// ```
    /// use casteljau::Vector;
    /// use glam::DVec2;
    /// assert_eq!(DVec2::new(3e300, 4e300).norm(), 5e300);
    /// assert_eq!(DVec2::new(3e-300, 4e-300).norm(), 5e-300);
    /// ```
    #[inline]
    fn norm(self) -> f64 {
        let s = self.dot(self);
        if s.is_finite() && s >= f64::MIN_POSITIVE {
            return crate::math::sqrt(s);
        }
        scaled_norm(self)
    }

    /// The largest absolute coordinate (the max norm).
    #[inline]
    fn max_abs(self) -> f64 {
        (0..Self::DIM).fold(0.0, |m: f64, i| m.max(self.coord(i).abs()))
    }

    /// Coordinate-wise minimum.
    fn min_vec(self, other: Self) -> Self;

    /// Coordinate-wise maximum.
    fn max_vec(self, other: Self) -> Self;
}

impl Vector for f64 {
    const DIM: usize = 1;
    #[inline]
    fn zero() -> Self {
        0.0
    }
    #[inline]
    fn coord(&self, i: usize) -> f64 {
        if i == 0 { *self } else { 0.0 }
    }
    fn from_coords(coords: &[f64]) -> Self {
        coords.first().copied().unwrap_or(0.0)
    }
    #[inline]
    fn dot(self, other: Self) -> f64 {
        self * other
    }
    #[inline]
    fn is_finite_vec(&self) -> bool {
        self.is_finite()
    }
    #[inline]
    fn min_vec(self, other: Self) -> Self {
        self.min(other)
    }
    #[inline]
    fn max_vec(self, other: Self) -> Self {
        self.max(other)
    }
}

macro_rules! impl_glam_vector {
    ($t:ty, $dim:expr) => {
        impl Vector for $t {
            const DIM: usize = $dim;
            #[inline]
            fn zero() -> Self {
                <$t>::ZERO
            }
            #[inline]
            fn coord(&self, i: usize) -> f64 {
                if i < $dim { self[i] } else { 0.0 }
            }
            fn from_coords(coords: &[f64]) -> Self {
                let mut v = <$t>::ZERO;
                for (i, c) in coords.iter().take($dim).enumerate() {
                    v[i] = *c;
                }
                v
            }
            #[inline]
            fn dot(self, other: Self) -> f64 {
                <$t>::dot(self, other)
            }
            #[inline]
            fn is_finite_vec(&self) -> bool {
                <$t>::is_finite(*self)
            }
            #[inline]
            fn min_vec(self, other: Self) -> Self {
                <$t>::min(self, other)
            }
            #[inline]
            fn max_vec(self, other: Self) -> Self {
                <$t>::max(self, other)
            }
        }
    };
}

impl_glam_vector!(DVec2, 2);
impl_glam_vector!(DVec3, 3);
impl_glam_vector!(DVec4, 4);

/// Checks that every point of `points` is finite.
///
/// # Errors
/// [`Error::NonFinite`] naming `what` and the first offending index.
/// The homogeneous point `(w p, w)` that replaces control point `i` (of
/// `len`) of a rational curve: the index in range, `p` and `w` finite, and
/// the product not overflowing.
pub(crate) fn lift_control<V: Projective>(
    i: usize,
    len: usize,
    p: V,
    w: f64,
) -> Result<V::Homogeneous> {
    if i >= len {
        return Err(Error::IndexOutOfRange {
            what: "control point",
            index: i,
            len,
        });
    }
    check_finite("control point", core::slice::from_ref(&p))?;
    check_weights(core::slice::from_ref(&w))?;
    let h = p.lift(w);
    check_result("homogeneous point", core::slice::from_ref(&h))?;
    Ok(h)
}

/// A point with every coordinate NaN: the value of infallible evaluators
/// where the result does not exist.
pub(crate) fn nan<V: Vector>() -> V {
    V::from_coords(&[f64::NAN; 4])
}

/// Runs a batch `f(params, out)` on rayon's thread pool in chunks of 4096
/// (feature `parallel`): the first error of any chunk is returned.
#[cfg(feature = "parallel")]
pub(crate) fn par_chunked<V: Vector>(
    params: &[f64],
    out: &mut [V],
    f: impl Fn(&[f64], &mut [V]) -> Result<()> + Sync,
) -> Result<()> {
    use rayon::prelude::*;
    if params.len() != out.len() {
        return Err(Error::LengthMismatch {
            what: "output points",
            expected: params.len(),
            got: out.len(),
        });
    }
    params
        .par_chunks(4096)
        .zip(out.par_chunks_mut(4096))
        .try_for_each(|(p, o)| f(p, o))
}

/// A tolerance or accuracy must be positive and finite.
pub(crate) fn check_tolerance(value: f64) -> Result<()> {
    if value > 0.0 && value.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidTolerance { value })
    }
}

pub(crate) fn check_finite<V: Vector>(what: &'static str, points: &[V]) -> Result<()> {
    match points.iter().position(|p| !p.is_finite_vec()) {
        Some(index) => Err(Error::NonFinite {
            what,
            index: Some(index),
        }),
        None => Ok(()),
    }
}

/// A vector of `n` copies of `value`, or [`Error::TooLarge`] when the
/// allocation fails, so that absurd sizes are errors, not aborts.
pub(crate) fn try_vec<T: Clone>(
    what: &'static str,
    n: usize,
    value: T,
) -> Result<alloc::vec::Vec<T>> {
    let mut v = alloc::vec::Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| Error::TooLarge { what, requested: n })?;
    v.resize(n, value);
    Ok(v)
}

/// The norm of a vector whose squares overflow or underflow: scaled by its
/// largest coordinate first.
#[cold]
fn scaled_norm<V: Vector>(v: V) -> f64 {
    let s = v.dot(v);
    if s.is_nan() {
        return f64::NAN;
    }
    let m = v.max_abs();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    let u = v / m;
    m * crate::math::sqrt(u.dot(u))
}

/// Checks weights: finite, and zero or normal. A subnormal weight (below
/// `f64::MIN_POSITIVE`, about `2.2e-308`) leaves a denominator that
/// underflows to zero where the curve is still defined.
pub(crate) fn check_weights(w: &[f64]) -> Result<()> {
    check_scalars("weights", w)?;
    match w.iter().position(|w| *w != 0.0 && !w.is_normal()) {
        Some(i) => Err(Error::ParameterOutOfRange {
            what: "weight (subnormal: the denominator would underflow)",
            value: w[i],
        }),
        None => Ok(()),
    }
}

/// Checks that a scalar is finite.
pub(crate) fn check_scalar(what: &'static str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite { what, index: None })
    }
}

/// Checks that every scalar of `values` is finite.
pub(crate) fn check_scalars(what: &'static str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite {
            what,
            index: Some(index),
        }),
        None => Ok(()),
    }
}

/// `p` itself if it is finite, else [`Error::NumericOverflow`] (a point
/// computed from finite data that overflowed).
pub(crate) fn check_point<V: Vector>(what: &'static str, p: V) -> Result<V> {
    check_result(what, core::slice::from_ref(&p)).map(|()| p)
}

/// Checks a freshly computed list of points: a non-finite result from finite
/// input means f64 overflowed.
pub(crate) fn check_result<V: Vector>(what: &'static str, points: &[V]) -> Result<()> {
    if points.iter().all(Vector::is_finite_vec) {
        Ok(())
    } else {
        Err(Error::NumericOverflow { what })
    }
}

/// A point type with a homogeneous counterpart one dimension up, the weight
/// last (lecture §5, L2090-L2099): `(x, y) ↦ (w x, w y, w)`. Rational curves
/// are polynomial curves over [`Projective::Homogeneous`] followed by the
/// projection.
///
/// ```
/// use casteljau::Projective;
/// use glam::{DVec2, DVec3};
/// let h = DVec2::new(1.0, 2.0).lift(4.0);
/// assert_eq!(h, DVec3::new(4.0, 8.0, 4.0));
/// assert_eq!(DVec2::project(h), DVec2::new(1.0, 2.0));
/// ```
pub trait Projective: Vector {
    /// The homogeneous type: one more coordinate, the weight.
    type Homogeneous: Vector;

    /// `(w p, w)`.
    fn lift(self, w: f64) -> Self::Homogeneous;

    /// The weight (last coordinate) of a homogeneous point.
    fn weight(h: Self::Homogeneous) -> f64;

    /// The first coordinates of a homogeneous point, not divided by the weight.
    fn head(h: Self::Homogeneous) -> Self;

    /// The central projection `head / weight` (non-finite for weight 0).
    #[inline]
    fn project(h: Self::Homogeneous) -> Self {
        Self::head(h) / Self::weight(h)
    }
}

impl Projective for f64 {
    type Homogeneous = DVec2;
    #[inline]
    fn lift(self, w: f64) -> DVec2 {
        DVec2::new(self * w, w)
    }
    #[inline]
    fn weight(h: DVec2) -> f64 {
        h.y
    }
    #[inline]
    fn head(h: DVec2) -> f64 {
        h.x
    }
}

impl Projective for DVec2 {
    type Homogeneous = DVec3;
    #[inline]
    fn lift(self, w: f64) -> DVec3 {
        (self * w).extend(w)
    }
    #[inline]
    fn weight(h: DVec3) -> f64 {
        h.z
    }
    #[inline]
    fn head(h: DVec3) -> DVec2 {
        h.truncate()
    }
}

impl Projective for DVec3 {
    type Homogeneous = DVec4;
    #[inline]
    fn lift(self, w: f64) -> DVec4 {
        (self * w).extend(w)
    }
    #[inline]
    fn weight(h: DVec4) -> f64 {
        h.w
    }
    #[inline]
    fn head(h: DVec4) -> DVec3 {
        h.truncate()
    }
}
