//! Capability traits of parametric curves: small traits that say what a
//! curve can do, each implemented next to its type by every curve type,
//! with the algorithms written once over the traits.
//!
//! | capability | trait | [`BezierCurve`](crate::BezierCurve) | [`BSplineCurve`](crate::BSplineCurve) | [`RationalBezierCurve`](crate::RationalBezierCurve) | [`NurbsCurve`](crate::NurbsCurve) | [`BezierSpline`](crate::BezierSpline) | [`RationalBezierSpline`](crate::curve::rational_spline::RationalBezierSpline) | [`CubicBezier`](crate::CubicBezier) |
//! |---|---|---|---|---|---|---|---|---|
//! | domain, point | [`ParamCurve`] | Y | Y | Y | Y | Y | Y | Y |
//! | derivatives | [`ParamCurveDeriv`] | Y | Y | Y | Y | Y | Y | Y |
//! | Bézier pieces | [`ParamCurveBezier`] | Y | Y | Y | Y | Y | Y | Y |
//! | arc length and its inverse | [`ParamCurveArclen`] | Y | Y | Y | Y | Y | Y | Y |
//! | nearest point | [`ParamCurveNearest`] | Y | Y | Y | Y | Y | Y | Y |
//! | adaptive flattening (Lemma 3.1, and by the curvature) | [`ParamCurveFlatten`] | Y | Y | Y | Y | Y | Y | Y |
//! | control box, tight box, hull | [`ParamCurveBounds`] | Y | Y | Y | Y | Y | Y | Y |
//! | split, reverse, new domain | [`ParamCurveSplit`] | Y | Y | Y | Y | Y | Y | N¹ |
//! | intersections (planar) | [`crate::curve::intersect`] | Y | Y | Y | Y | Y | Y | Y |
//!
//! ¹ A [`CubicBezier`](crate::CubicBezier) lives on `[0, 1]`; its
//! `subdivide` and `reverse` give cubics on `[0, 1]` again.
//!
//! The surfaces have the same table with their traits
//! ([`crate::surface::ParamSurface`], [`crate::surface::ParamSurfaceDeriv`],
//! [`crate::surface::surface_normal`]) in the [`crate::surface`] docs.
//!
//! [`Curve`] gathers them all (every type but the fixed cubic); it is object safe, so `&dyn Curve<Point = DVec2>`
//! holds a curve of any type, and every generic function of the crate
//! accepts such unsized curves.

use alloc::vec::Vec;

use crate::curve::bezier::BoundingBox;
use crate::curve::nearest::Nearest;
use crate::curve::piece::BezierPiece;
use crate::error::Result;
use crate::interval::Interval;
use crate::vector::Vector;

/// A parametric curve `F: [s, t] → R^d`.
///
/// ```
/// use casteljau::{BezierCurve, ParamCurve};
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::X])?;
/// assert_eq!(c.domain().end(), 1.0);
/// assert_eq!(ParamCurve::eval(&c, 0.5), DVec2::new(0.5, 0.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurve {
    /// The point type.
    type Point: Vector;

    /// The parameter domain.
    fn domain(&self) -> Interval;

    /// The point at parameter `t`. Parameters outside the domain extrapolate
    /// where the curve type allows it; a non-finite `t` gives a non-finite point.
    fn eval(&self, t: f64) -> Self::Point;
}

/// A parametric curve with derivatives of any order.
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::NurbsCurve;
/// use glam::DVec2;
/// let c = NurbsCurve::circle(DVec2::ZERO, 2.0)?;
/// let mut d = [DVec2::ZERO; 3];
/// c.derivs(0.3, &mut d); // point, velocity, acceleration
/// assert!(d[0].dot(d[1]).abs() < 1e-12); // a circle's tangent is normal to its radius
/// assert_eq!(d[1], c.deriv(0.3, 1));
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurveDeriv: ParamCurve {
    /// The `k`-th derivative with respect to the global parameter at `t`
    /// (`k = 0` is the point itself). Where it does not exist (a vanishing
    /// denominator, a non-finite `t`) the result is not finite.
    fn deriv(&self, t: f64, k: usize) -> Self::Point;

    /// The derivatives of orders `0..out.len()` at `t` into `out`, without
    /// allocating where the type allows it (the default calls
    /// [`ParamCurveDeriv::deriv`] once per order).
    fn derivs(&self, t: f64, out: &mut [Self::Point]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = self.deriv(t, k);
        }
    }
}

/// A curve made of polynomial or rational Bézier pieces, the common form on
/// which the other capabilities are written once.
pub trait ParamCurveBezier: ParamCurveDeriv {
    /// Calls `visit` with every piece in parameter order; the pieces cover
    /// the domain and share their end parameters (empty knot spans have no
    /// piece). O(pieces · n²) at most.
    fn for_each_piece(&self, visit: &mut dyn FnMut(BezierPiece<'_, Self::Point>));

    /// The pieces, owned.
    fn pieces(&self) -> Vec<BezierPiece<'static, Self::Point>> {
        let mut out = Vec::new();
        self.for_each_piece(&mut |p| out.push(p.into_owned()));
        out
    }
}

/// Arc length and its inverse to an explicit accuracy (lecture §6.1, eq. 6.1).
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::NurbsCurve;
/// use glam::DVec2;
/// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
/// let l = c.arclen(1e-12)?;
/// assert!((l - std::f64::consts::TAU).abs() < 1e-12);
/// let half = c.inv_arclen(l / 2.0, 1e-12)?;
/// assert!((c.eval(half) - DVec2::new(-1.0, 0.0)).length() < 1e-10);
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurveArclen: ParamCurveBezier {
    /// The length over the whole domain, to the absolute accuracy `accuracy`.
    ///
    /// # Errors
    /// As [`crate::curve::arclen::arc_length`].
    fn arclen(&self, accuracy: f64) -> Result<f64> {
        let d = self.domain();
        crate::curve::arclen::piecewise_length(self, d.start(), d.end(), accuracy)
    }

    /// The length from `a` to `b` (negative for `a > b`), integrated piece by
    /// piece so that kinks at the joins cost nothing.
    ///
    /// # Errors
    /// As [`crate::curve::arclen::arc_length`].
    fn arclen_between(&self, a: f64, b: f64, accuracy: f64) -> Result<f64> {
        crate::curve::arclen::piecewise_length(self, a, b, accuracy)
    }

    /// The parameter `u` with `arclen_between(start, u) = s`, for
    /// `0 ≤ s ≤ L`, to `accuracy` in length.
    ///
    /// # Errors
    /// As [`crate::curve::arclen::param_at_length`].
    fn inv_arclen(&self, s: f64, accuracy: f64) -> Result<f64> {
        crate::curve::arclen::piecewise_param_at_length(self, s, accuracy)
    }

    /// `count ≥ 2` parameters at equal arc-length steps over the domain
    /// (the ends exact), each to `accuracy` in length; piece by piece, so
    /// that corners at the joins cost nothing (unlike
    /// [`crate::curve::arclen::sample_by_arc_length`], which integrates
    /// across them).
    ///
    /// ```
    /// use casteljau::prelude::*;
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// // two segments of lengths 1 and 3 meeting at a right angle
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::new(1.0, 3.0)];
    /// let s = BezierSpline::from_joined_points(&p, 1, &[0.0, 1.0, 2.0])?;
    /// let u = s.arclen_samples(5, 1e-12)?;
    /// assert_eq!((u[0], u[4]), (0.0, 2.0));
    /// assert!((s.eval(u[1]) - DVec2::new(1.0, 0.0)).length() < 1e-11);
    /// assert!((s.eval(u[2]) - DVec2::new(1.0, 1.0)).length() < 1e-11);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`crate::curve::arclen::sample_by_arc_length`].
    fn arclen_samples(&self, count: usize, accuracy: f64) -> Result<alloc::vec::Vec<f64>> {
        crate::curve::arclen::piecewise_samples(self, count, accuracy)
    }
}

/// The nearest point of a curve to a query point, to an explicit accuracy
/// (subdivision with box pruning, then Newton's method; see
/// [`crate::curve::nearest`]).
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::BezierSpline;
/// use glam::DVec2;
/// let p = [DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 0.0), DVec2::new(3.0, -1.0), DVec2::new(4.0, 0.0)];
/// let s = BezierSpline::from_joined_points(&p, 2, &[0.0, 1.0, 2.0])?;
/// let n = s.nearest(DVec2::new(3.0, -3.0), 1e-12)?;
/// assert!((n.point - DVec2::new(3.0, -0.5)).length() < 1e-9);
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurveNearest: ParamCurveBezier {
    /// The nearest point to `p` over the domain, its parameter to about
    /// `accuracy`.
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`] for a non-finite `p`;
    /// [`crate::Error::InvalidTolerance`] unless `accuracy` is positive and finite.
    fn nearest(&self, p: Self::Point, accuracy: f64) -> Result<Nearest<Self::Point>> {
        crate::curve::nearest::nearest(self, p, accuracy)
    }
}

/// Adaptive flattening: a polyline within a tolerance of the curve
/// (lecture §3.2.3, Algorithm 3.3, Lemma 3.1; rational pieces by their hull).
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::NurbsCurve;
/// use glam::DVec2;
/// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
/// let line = c.flatten(1e-4)?;
/// assert!(line.iter().all(|p| (p.length() - 1.0).abs() < 1e-12)); // on the circle
/// // every chord within 1e-4 of the circle: its midpoint at most 1e-4 inside
/// assert!(line.windows(2).all(|w| 1.0 - ((w[0] + w[1]) / 2.0).length() <= 1e-4));
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurveFlatten: ParamCurveBezier {
    /// Calls `emit(t, F(t))` for the start point and then for the end of
    /// every chord, so that the polyline is within `tol` of the curve.
    ///
    /// # Errors
    /// [`crate::Error::InvalidTolerance`] unless `tol` is positive and finite;
    /// [`crate::Error::ToleranceTooSmall`] if a piece needs more than
    /// [`MAX_FLATTEN_CHORDS`](crate::curve::MAX_FLATTEN_CHORDS) chords.
    fn flatten_with(&self, tol: f64, emit: &mut dyn FnMut(f64, Self::Point)) -> Result<()> {
        crate::curve::flatten::flatten(self, tol, emit)
    }

    /// [`ParamCurveFlatten::flatten_with`] collected into a polyline.
    ///
    /// # Errors
    /// As [`ParamCurveFlatten::flatten_with`].
    fn flatten(&self, tol: f64) -> Result<Vec<Self::Point>> {
        let mut out = Vec::new();
        self.flatten_with(tol, &mut |_, p| out.push(p))?;
        Ok(out)
    }

    /// Flattening by the curvature ([`crate::curve::flatten_geometric`]):
    /// every point of the curve within `tol` of the polyline, with fewer
    /// chords than [`ParamCurveFlatten::flatten_with`] (whose bound holds
    /// even in the parameter).
    ///
    /// # Errors
    /// [`crate::Error::InvalidTolerance`] unless `tol` is positive and finite;
    /// [`crate::Error::ToleranceTooSmall`] if a piece needs more than
    /// [`MAX_FLATTEN_CHORDS`](crate::curve::MAX_FLATTEN_CHORDS) chords or a
    /// chord more than 24 halvings.
    fn flatten_geometric_with(
        &self,
        tol: f64,
        emit: &mut dyn FnMut(f64, Self::Point),
    ) -> Result<()> {
        crate::curve::flatten_geometric::flatten_geometric(self, tol, emit)
    }

    /// [`ParamCurveFlatten::flatten_geometric_with`] collected into a polyline.
    ///
    /// # Errors
    /// As [`ParamCurveFlatten::flatten_geometric_with`].
    fn flatten_geometric(&self, tol: f64) -> Result<Vec<Self::Point>> {
        let mut out = Vec::new();
        self.flatten_geometric_with(tol, &mut |_, p| out.push(p))?;
        Ok(out)
    }
}

/// Bounding boxes: the box of the Bézier control points and the tight box
/// (see [`crate::curve::bounds`]); [`crate::curve::bounds::hull`] gives the
/// convex hull of planar curves.
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::NurbsCurve;
/// use glam::DVec2;
/// let c = NurbsCurve::circle(DVec2::new(1.0, 2.0), 3.0)?;
/// let b = c.bounding_box()?;
/// assert!((b.min - DVec2::new(-2.0, -1.0)).length() < 1e-12);
/// assert!((b.max - DVec2::new(4.0, 5.0)).length() < 1e-12);
/// assert!(c.control_box().contains(b.min, 0.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurveBounds: ParamCurveBezier {
    /// The box of the projected Bézier control points of every piece: it
    /// holds the curve when the weights are positive (convex hull property,
    /// lecture Thm. 3.3.1). O(number of control points).
    fn control_box(&self) -> BoundingBox<Self::Point> {
        crate::curve::bounds::control_box(self)
    }

    /// The smallest box holding the curve over its domain: the ends of the
    /// pieces and the zeros of each coordinate's derivative (for rational
    /// pieces the numerator `X'W − XW'`), found in Bernstein form.
    ///
    /// # Errors
    /// [`crate::Error::NumericOverflow`] if a coordinate overflows.
    fn bounding_box(&self) -> Result<BoundingBox<Self::Point>> {
        crate::curve::bounds::bounding_box(self)
    }
}

/// Curves that can be cut in two, traversed backwards and moved to another
/// parameter domain — the operations [`crate::curve::Piecewise`] needs of
/// its segments, and which it offers itself.
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::{BSplineCurve, Interval, NurbsCurve};
/// use glam::DVec2;
/// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
/// let (a, b) = ParamCurveSplit::split(&c, 0.3)?;
/// assert!((a.eval(0.1) - c.eval(0.1)).length() < 1e-14 && (b.eval(0.8) - c.eval(0.8)).length() < 1e-14);
/// let r = ParamCurveSplit::reverse(&c)?;
/// assert!((r.eval(0.2) - c.eval(0.8)).length() < 1e-14);
/// let m = ParamCurveSplit::with_domain(&c, Interval::new(0.0, 10.0)?)?;
/// assert!((m.eval(5.0) - c.eval(0.5)).length() < 1e-14);
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait ParamCurveSplit: ParamCurve + Sized {
    /// The parts before and after `t`, strictly inside the domain, each over
    /// its part of the domain.
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`]; [`crate::Error::ParameterOutOfRange`]
    /// unless `t` lies strictly inside the domain.
    fn split(&self, t: f64) -> Result<(Self, Self)>;

    /// The curve traversed backwards over the same domain,
    /// `G(u) = F(s + e − u)`.
    ///
    /// # Errors
    /// Where the reflected parameters round together (knots at the limits of f64).
    fn reverse(&self) -> Result<Self>;

    /// The same point set over the domain `to`, by the affine map of the
    /// domain onto `to`.
    ///
    /// # Errors
    /// Where the mapped parameters round together (knots at the limits of f64).
    fn with_domain(&self, to: Interval) -> Result<Self>;
}

/// Every capability at once, for trait objects: `&dyn Curve<Point = DVec2>`.
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::{BSplineCurve, BezierCurve, NurbsCurve};
/// use glam::DVec2;
/// let curves: Vec<Box<dyn Curve<Point = DVec2>>> = vec![
///     Box::new(BezierCurve::new(vec![DVec2::ZERO, DVec2::X])?),
///     Box::new(BSplineCurve::clamped_uniform(vec![DVec2::ZERO, DVec2::Y, DVec2::ONE], 2)?),
///     Box::new(NurbsCurve::circle(DVec2::ZERO, 1.0)?),
/// ];
/// for c in &curves {
///     assert!(c.flatten(1e-3)?.len() >= 2);
///     let frame = casteljau::curve::frame::planar_frame(c.as_ref(), 0.5);
///     assert!(frame.is_ok());
/// }
/// # Ok::<(), casteljau::Error>(())
/// ```
pub trait Curve:
    ParamCurveArclen + ParamCurveNearest + ParamCurveFlatten + ParamCurveBounds
{
}

impl<C: ParamCurveArclen + ParamCurveNearest + ParamCurveFlatten + ParamCurveBounds + ?Sized> Curve
    for C
{
}

/// Implements the capabilities that are written once over the Bézier
/// pieces ([`ParamCurveArclen`], [`ParamCurveNearest`],
/// [`ParamCurveFlatten`], [`ParamCurveBounds`]) for a curve type.
macro_rules! impl_piecewise_capabilities {
    ($ty:ident < $v:ident : $bound:path >) => {
        impl<$v: $bound> $crate::curve::ParamCurveArclen for $ty<$v> {}
        impl<$v: $bound> $crate::curve::ParamCurveNearest for $ty<$v> {}
        impl<$v: $bound> $crate::curve::ParamCurveFlatten for $ty<$v> {}
        impl<$v: $bound> $crate::curve::ParamCurveBounds for $ty<$v> {}
    };
}
pub(crate) use impl_piecewise_capabilities;
