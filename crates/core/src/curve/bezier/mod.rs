//! Bézier curves of any degree, dimension and parameter interval
//! (lecture ch. 3; chapter §6.1-6.14).
//!
//! [`BezierCurve`] holds the control points `b_0..b_n` and the interval
//! `Δ = [s, t]`; `F(u) = Σ B_i^{Δ,n}(u) b_i` (lecture Def. 3.1). The
//! submodules add the algorithms of the texts as methods:
//!
//! | module | what |
//! |---|---|
//! | `eval` | de Casteljau (and its scheme), Bernstein sum, Horner, batch evaluation |
//! | `deriv` | hodographs, derivatives of any order, end tangents |
//! | `subdivide` | splitting, restriction and extrapolation, reversal, affine maps |
//! | `degree` | elevation and least-squares reduction |
//! | `hull` | bounding boxes, convex hull, line crossings |
//! | `flatten` | uniform sampling, recursive subdivision, adaptive flattening |
//! | `tabulate` | Bernstein tables and forward differencing |
//! | `tension` | cubic segments with tension |
//! | `function` | non-parametric (function graph) curves |

use alloc::vec::Vec;

use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Vector, check_finite};

mod cubic;
mod degree;
pub(crate) mod deriv;
pub(crate) mod eval;
mod flatten;
mod function;
mod hull;
pub(crate) mod roots;
mod subdivide;
mod tabulate;
mod tension;

pub(crate) use crate::kernel::{de_casteljau_in_place, split_points, with_scratch};
pub use cubic::CubicBezier;
pub use degree::{DegreeReduction, MAX_ELEVATED_DEGREE};
pub use eval::DeCasteljauScheme;
pub use flatten::MAX_SUBDIVISION_DEPTH;
pub(crate) use flatten::flatness_bound as flatness_bound_of;
pub use function::FunctionBezier;
pub use hull::{BoundingBox, Hyperplane, convex_hull};
pub use roots::bernstein_roots;
pub use tabulate::{BernsteinTable, ForwardDifferences};
pub use tension::tension_matrix;

/// A Bézier curve `F(u) = Σ_{i=0}^{n} B_i^{Δ,n}(u) b_i` over `Δ = [s, t]`
/// (lecture Def. 3.1; chapter eq. 6.5 for `Δ = [0, 1]`).
///
/// Generic over the [`Vector`] types: `f64` (a function), `DVec2`, `DVec3`,
/// `DVec4` (homogeneous points). Parameters outside `Δ` extrapolate
/// (chapter §6.10, L871).
///
/// ```
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// // chapter L112: P(1/2) = (1/2, 3/4)
/// let c = BezierCurve::new(vec![
///     DVec2::new(0.0, 0.0), DVec2::new(0.7, 1.0), DVec2::new(0.3, 1.0), DVec2::new(1.0, 0.0),
/// ])?;
/// assert_eq!(c.eval(0.5), DVec2::new(0.5, 0.75));
/// assert_eq!(c.degree(), 3);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "BezierData<V>",
        into = "BezierData<V>",
        bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct BezierCurve<V: Vector> {
    points: Vec<V>,
    interval: Interval,
}

/// The serialized form of a [`BezierCurve`]: validated when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned")]
struct BezierData<V: Vector> {
    points: Vec<V>,
    #[serde(default)]
    interval: Interval,
}

#[cfg(feature = "serde")]
impl<V: Vector> TryFrom<BezierData<V>> for BezierCurve<V> {
    type Error = Error;
    fn try_from(d: BezierData<V>) -> Result<Self> {
        BezierCurve::with_interval(d.points, d.interval)
    }
}

#[cfg(feature = "serde")]
impl<V: Vector> From<BezierCurve<V>> for BezierData<V> {
    fn from(c: BezierCurve<V>) -> Self {
        BezierData {
            points: c.points,
            interval: c.interval,
        }
    }
}

impl<V: Vector> BezierCurve<V> {
    /// A curve over `[0, 1]` from its control points.
    ///
    /// # Errors
    /// [`Error::TooShort`] for no points; [`Error::NonFinite`] for a NaN or
    /// infinite coordinate.
    pub fn new(points: Vec<V>) -> Result<Self> {
        Self::with_interval(points, Interval::UNIT)
    }

    /// A curve over `interval` from its control points.
    ///
    /// # Errors
    /// As [`BezierCurve::new`].
    pub fn with_interval(points: Vec<V>, interval: Interval) -> Result<Self> {
        if points.is_empty() {
            return Err(Error::TooShort {
                what: "control points",
                needed: 1,
                got: 0,
            });
        }
        check_finite("control points", &points)?;
        Ok(BezierCurve { points, interval })
    }

    /// Builds from already validated parts.
    pub(crate) fn from_parts(points: Vec<V>, interval: Interval) -> Self {
        debug_assert!(!points.is_empty());
        BezierCurve { points, interval }
    }

    /// The control points `b_0..b_n`.
    #[inline]
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// The parameter interval `[s, t]`.
    #[inline]
    pub fn domain(&self) -> Interval {
        self.interval
    }

    /// The degree `n`.
    #[inline]
    pub fn degree(&self) -> usize {
        self.points.len() - 1
    }

    /// The first control point `b_0 = F(s)`.
    #[inline]
    pub fn start_point(&self) -> V {
        self.points[0]
    }

    /// The last control point `b_n = F(t)`.
    #[inline]
    pub fn end_point(&self) -> V {
        self.points[self.points.len() - 1]
    }

    /// Replaces control point `i` (the global-control edit of chapter §6.4.7).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let mut c = c;
    /// c.set_point(1, DVec2::new(1.0, 3.0))?;
    /// assert_eq!(c.points()[1], DVec2::new(1.0, 3.0));
    /// assert!(c.set_point(9, DVec2::ZERO).is_err());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`], [`Error::NonFinite`].
    pub fn set_point(&mut self, i: usize, p: V) -> Result<()> {
        if i >= self.points.len() {
            return Err(Error::IndexOutOfRange {
                what: "control point",
                index: i,
                len: self.points.len(),
            });
        }
        check_finite("control point", core::slice::from_ref(&p))?;
        self.points[i] = p;
        Ok(())
    }

    /// Inserts a control point before index `i` (`i = n + 1` appends). This
    /// changes the whole curve (chapter §6.1, L13).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let mut c = c;
    /// c.insert_point(4, DVec2::new(4.0, 1.0))?;
    /// assert_eq!(c.degree(), 4);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`], [`Error::NonFinite`].
    pub fn insert_point(&mut self, i: usize, p: V) -> Result<()> {
        if i > self.points.len() {
            return Err(Error::IndexOutOfRange {
                what: "control point",
                index: i,
                len: self.points.len() + 1,
            });
        }
        check_finite("control point", core::slice::from_ref(&p))?;
        self.points.insert(i, p);
        Ok(())
    }

    /// Removes control point `i` and returns it.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let mut c = c;
    /// assert_eq!(c.remove_point(1)?, DVec2::new(1.0, 2.0));
    /// assert_eq!(c.degree(), 2);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::TooShort`] if it is the last point.
    pub fn remove_point(&mut self, i: usize) -> Result<V> {
        if i >= self.points.len() {
            return Err(Error::IndexOutOfRange {
                what: "control point",
                index: i,
                len: self.points.len(),
            });
        }
        if self.points.len() == 1 {
            return Err(Error::TooShort {
                what: "control points",
                needed: 2,
                got: 1,
            });
        }
        Ok(self.points.remove(i))
    }

    /// Mutable access for crate code that keeps the points finite.
    pub(crate) fn points_mut_unchecked(&mut self) -> &mut [V] {
        &mut self.points
    }

    /// The same control points over another interval.
    pub fn with_domain(&self, interval: Interval) -> Self {
        BezierCurve {
            points: self.points.clone(),
            interval,
        }
    }

    /// The blossom (polar form) at `args` (length `n`): de Casteljau with a
    /// different argument per level (lecture L816-L839; chapter §6.7).
    /// `blossom(&[s; n-i] ++ [t; i]) = b_i` (lecture Thm. 3.1).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// assert_eq!(c.blossom(&[0.0, 0.0, 1.0])?, DVec2::new(1.0, 2.0)); // b_1 = f(0, 0, 1)
    /// assert_eq!(c.blossom(&[0.5, 0.5, 0.5])?, c.eval(0.5)); // the diagonal
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// See [`crate::poly::blossom_bezier`].
    pub fn blossom(&self, args: &[f64]) -> Result<V> {
        crate::poly::blossom_bezier(&self.points, self.interval, args)
    }
}

impl<V: Vector> crate::curve::ParamCurve for BezierCurve<V> {
    type Point = V;
    fn domain(&self) -> Interval {
        self.interval
    }
    fn eval(&self, t: f64) -> V {
        BezierCurve::eval(self, t)
    }
}

impl<V: Vector> crate::curve::ParamCurveDeriv for BezierCurve<V> {
    fn deriv(&self, t: f64, k: usize) -> V {
        BezierCurve::deriv(self, t, k)
    }
}

impl<V: Vector> crate::curve::ParamCurveBezier for BezierCurve<V> {
    fn for_each_piece(&self, visit: &mut dyn FnMut(crate::curve::BezierPiece<'_, V>)) {
        visit(crate::curve::BezierPiece::polynomial(
            alloc::borrow::Cow::Borrowed(&self.points),
            self.interval,
        ));
    }
}

crate::curve::traits::impl_piecewise_capabilities!(BezierCurve<V: Vector>);

impl<V: Vector> crate::curve::ParamCurveSplit for BezierCurve<V> {
    fn split(&self, t: f64) -> Result<(Self, Self)> {
        crate::vector::check_scalar("split parameter", t)?;
        if !(t > self.interval.start() && t < self.interval.end()) {
            return Err(Error::ParameterOutOfRange {
                what: "split parameter (strictly inside the domain)",
                value: t,
            });
        }
        self.subdivide(t)
    }
    fn reverse(&self) -> Result<Self> {
        Ok(BezierCurve::reverse(self))
    }
    fn with_domain(&self, to: Interval) -> Result<Self> {
        Ok(BezierCurve::with_domain(self, to))
    }
}
