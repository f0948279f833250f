//! NURBS surfaces (lecture §7.1, §7.4): the B-spline surface of the
//! homogeneous points `(w_ij d_ij, w_ij)` projected, its net stored once
//! in homogeneous form; knot insertion, refinement and removal, degree
//! elevation, the Bézier patches and the support queries are those of
//! [`BSplineSurface`] on that net (the constructors from curves are the
//! B-spline surface's, and the surfaces of revolution here). The weights
//! are positive, so the denominator (a combination of non-negative basis
//! functions summing to one) is.

use alloc::vec::Vec;

use super::bezier::ops::Direction;
use super::bspline::BSplineSurface;
use super::rational::{RationalBezierPatch, rational_partials};
use super::traits::{ParamSurface, ParamSurfaceDeriv};
use crate::curve::bspline::KnotVector;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Projective, check_finite};

/// A NURBS surface.
///
/// ```
/// use casteljau::surface::{NurbsSurface, ParamSurface};
/// // the unit sphere from the NURBS circle turned about the z-axis
/// let s = NurbsSurface::sphere(1.0)?;
/// let p = s.eval(0.3, 0.8);
/// assert!((p.length() - 1.0).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        try_from = "NurbsSurfaceData<V>",
        into = "NurbsSurfaceData<V>",
        bound = "V: Projective + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct NurbsSurface<V: Projective> {
    h: BSplineSurface<V::Homogeneous>,
}

/// The serialized form of a [`NurbsSurface`]: Cartesian points and
/// weights, validated when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "V: Projective + serde::Serialize + serde::de::DeserializeOwned")]
struct NurbsSurfaceData<V: Projective> {
    knots_u: KnotVector,
    knots_v: KnotVector,
    points: Vec<V>,
    weights: Vec<f64>,
}

#[cfg(feature = "serde")]
impl<V: Projective> TryFrom<NurbsSurfaceData<V>> for NurbsSurface<V> {
    type Error = Error;
    fn try_from(d: NurbsSurfaceData<V>) -> Result<Self> {
        NurbsSurface::new(d.knots_u, d.knots_v, d.points, d.weights)
    }
}

#[cfg(feature = "serde")]
impl<V: Projective> From<NurbsSurface<V>> for NurbsSurfaceData<V> {
    fn from(s: NurbsSurface<V>) -> Self {
        NurbsSurfaceData {
            knots_u: s.h.knots_u().clone(),
            knots_v: s.h.knots_v().clone(),
            points: s.points(),
            weights: s.weights(),
        }
    }
}

impl<V: Projective> NurbsSurface<V> {
    /// A surface from its knot vectors, its points and its weights (both
    /// row by row).
    ///
    /// # Errors
    /// As [`BSplineSurface::new`]; [`Error::LengthMismatch`] unless there
    /// is one weight per point; [`Error::NonFinite`];
    /// [`Error::ParameterOutOfRange`] for a weight that is not positive.
    pub fn new(ku: KnotVector, kv: KnotVector, points: Vec<V>, weights: Vec<f64>) -> Result<Self> {
        if weights.len() != points.len() {
            return Err(Error::LengthMismatch {
                what: "weights",
                expected: points.len(),
                got: weights.len(),
            });
        }
        check_finite("control net", &points)?;
        crate::vector::check_weights(&weights)?;
        if let Some(&w) = weights.iter().find(|w| **w <= 0.0) {
            return Err(Error::ParameterOutOfRange {
                what: "NURBS weight (must be positive)",
                value: w,
            });
        }
        let h: Vec<V::Homogeneous> = points
            .iter()
            .zip(&weights)
            .map(|(p, w)| p.lift(*w))
            .collect();
        crate::vector::check_result("homogeneous points", &h)?;
        Ok(NurbsSurface {
            h: BSplineSurface::new(ku, kv, h)?,
        })
    }

    /// The surface of the homogeneous B-spline surface `h`.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] for a weight that is not positive.
    pub fn from_homogeneous(h: BSplineSurface<V::Homogeneous>) -> Result<Self> {
        if let Some(w) = h
            .net()
            .iter()
            .map(|q| V::weight(*q))
            .find(|w| w.is_nan() || *w <= 0.0)
        {
            return Err(Error::ParameterOutOfRange {
                what: "NURBS weight (must be positive)",
                value: w,
            });
        }
        Ok(NurbsSurface { h })
    }

    /// The homogeneous B-spline surface.
    pub fn homogeneous(&self) -> &BSplineSurface<V::Homogeneous> {
        &self.h
    }

    /// The control points, row by row.
    pub fn points(&self) -> Vec<V> {
        self.h.net().iter().map(|q| V::project(*q)).collect()
    }

    /// The weights, row by row.
    pub fn weights(&self) -> Vec<f64> {
        self.h.net().iter().map(|q| V::weight(*q)).collect()
    }

    /// The degrees `(n, m)`.
    pub fn degree(&self) -> (usize, usize) {
        self.h.degree()
    }

    /// `F(u, v)`: the homogeneous point, projected.
    pub fn eval(&self, u: f64, v: f64) -> V {
        V::project(self.h.eval(u, v))
    }

    /// The partials `F^(k, l)` for `k ≤ a`, `l ≤ b` into `out`
    /// (`out[k·(b+1) + l]`), by the quotient rule on the homogeneous
    /// partials.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `(a+1)(b+1)` points;
    /// [`Error::TooLarge`] for orders past
    /// [`MAX_PARTIALS`](crate::surface::traits::MAX_PARTIALS);
    /// [`Error::VanishingDenominatorAt`]; [`Error::NumericOverflow`].
    pub fn partials(&self, u: f64, v: f64, a: usize, b: usize, out: &mut [V]) -> Result<()> {
        rational_partials(&self.h, u, v, a, b, out)
    }

    /// `∂^{ku+kv} F / ∂u^{ku} ∂v^{kv}` at `(u, v)`.
    pub fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        let Some(n) = crate::surface::traits::partials_len(ku, kv) else {
            return crate::vector::nan();
        };
        crate::kernel::with_zeroed::<V, 9, V>(n, V::zero(), |out| {
            match self.partials(u, v, ku, kv, out) {
                Ok(()) => out[n - 1],
                Err(_) => crate::vector::nan(),
            }
        })
    }

    /// `knot` inserted once in direction `d` (on the homogeneous net).
    ///
    /// # Errors
    /// As [`BSplineSurface::insert_knot`].
    pub fn insert_knot(&self, d: Direction, knot: f64) -> Result<Self> {
        Ok(NurbsSurface {
            h: self.h.insert_knot(d, knot)?,
        })
    }

    /// The knots `new` inserted in direction `d`.
    ///
    /// # Errors
    /// As [`BSplineSurface::refine`].
    pub fn refine(&self, d: Direction, new: &[f64]) -> Result<Self> {
        Ok(NurbsSurface {
            h: self.h.refine(d, new)?,
        })
    }

    /// The degree in direction `d` raised by one.
    ///
    /// # Errors
    /// As [`BSplineSurface::elevate`].
    pub fn elevate(&self, d: Direction) -> Result<Self> {
        Ok(NurbsSurface {
            h: self.h.elevate(d)?,
        })
    }

    /// The two surfaces before and after `t` in direction `d` (the split of
    /// the homogeneous surface, [`BSplineSurface::split`]).
    ///
    /// ```
    /// use casteljau::surface::{Direction, NurbsSurface, ParamSurface};
    /// let s = NurbsSurface::sphere(1.0)?;
    /// let (du, dv) = s.domain();
    /// let (a, b) = s.split(Direction::U, du.global(0.4))?;
    /// let (u, v) = (du.global(0.2), dv.global(0.7));
    /// assert!((a.eval(u, v) - s.eval(u, v)).length() < 1e-14);
    /// assert!((b.eval(du.global(0.9), v) - s.eval(du.global(0.9), v)).length() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineSurface::split`].
    pub fn split(&self, d: Direction, t: f64) -> Result<(Self, Self)> {
        let (l, r) = self.h.split(d, t)?;
        Ok((
            NurbsSurface::from_homogeneous(l)?,
            NurbsSurface::from_homogeneous(r)?,
        ))
    }

    /// One copy of `knot` removed in direction `d` if the homogeneous net
    /// moves by at most `tol`.
    ///
    /// # Errors
    /// As [`BSplineSurface::remove_knot`]; [`Error::ParameterOutOfRange`]
    /// if the new weights are not positive.
    pub fn remove_knot(
        &self,
        d: Direction,
        knot: f64,
        tol: f64,
    ) -> Result<crate::curve::bspline::KnotRemoval<Self>> {
        let r = self.h.remove_knot(d, knot, tol)?;
        Ok(crate::curve::bspline::KnotRemoval {
            curve: NurbsSurface::from_homogeneous(r.curve)?,
            error: r.error,
        })
    }

    /// The parameter rectangle that control point `(i, j)` influences.
    ///
    /// # Errors
    /// As [`BSplineSurface::support`].
    pub fn support(&self, i: usize, j: usize) -> Result<(Interval, Interval)> {
        self.h.support(i, j)
    }

    /// The rows and columns of the control points whose convex hull holds
    /// the surface over the span pair of `(u, v)` (positive weights keep the
    /// local convex hull property).
    pub fn local_hull(
        &self,
        u: f64,
        v: f64,
    ) -> (
        core::ops::RangeInclusive<usize>,
        core::ops::RangeInclusive<usize>,
    ) {
        self.h.local_hull(u, v)
    }

    /// The rational Bézier patches, one per pair of non-empty spans.
    ///
    /// # Errors
    /// As [`BSplineSurface::to_bezier_patches`].
    pub fn to_bezier_patches(&self) -> Result<Vec<(usize, usize, RationalBezierPatch<V>)>> {
        self.h
            .to_bezier_patches()?
            .into_iter()
            .map(|(a, b, p)| Ok((a, b, RationalBezierPatch::from_homogeneous(p)?)))
            .collect()
    }
}

impl<V: Projective> NurbsSurface<V> {
    /// `F` on the grid `us × vs` into `out`, row by row: the homogeneous
    /// grid ([`BSplineSurface::eval_grid`]), each point projected as it is
    /// made.
    ///
    /// # Errors
    /// As [`BSplineSurface::eval_grid`].
    pub fn eval_grid(&self, us: &[f64], vs: &[f64], out: &mut [V]) -> Result<()> {
        self.h.eval_grid_map(us, vs, out, V::project)
    }
}

impl<V: Projective> NurbsSurface<V> {
    /// `[S, S_u, S_v]` on the grid `us × vs` into `out`, row by row: the
    /// homogeneous grid of [`BSplineSurface::eval_grid_partials`], then the
    /// quotient rule `S_u = (A_u − w_u S) / w` at every point.
    ///
    /// ```
    /// use casteljau::surface::{NurbsSurface, ParamSurface};
    /// let s = NurbsSurface::sphere(1.0)?;
    /// let (du, dv) = s.domain();
    /// let (us, vs) = ([du.global(0.3)], [dv.global(0.6)]);
    /// let mut out = [[glam::DVec3::ZERO; 3]; 1];
    /// s.eval_grid_partials(&us, &vs, &mut out)?;
    /// assert!((out[0][0] - s.eval(us[0], vs[0])).length() < 1e-14);
    /// assert!((out[0][1] - s.deriv(us[0], vs[0], 1, 0)).length() < 1e-12);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineSurface::eval_grid`]; [`Error::NumericOverflow`] where a
    /// weight sum vanishes.
    pub fn eval_grid_partials(&self, us: &[f64], vs: &[f64], out: &mut [[V; 3]]) -> Result<()> {
        let mut h = alloc::vec![[<V::Homogeneous as crate::vector::Vector>::zero(); 3]; out.len()];
        self.h.eval_grid_partials(us, vs, &mut h)?;
        for (o, [a, au, av]) in out.iter_mut().zip(&h) {
            let (p, w) = (V::head(*a), V::weight(*a));
            let (pu, wu) = (V::head(*au), V::weight(*au));
            let (pv, wv) = (V::head(*av), V::weight(*av));
            if w == 0.0 {
                return Err(Error::NumericOverflow {
                    what: "NURBS surface: a vanishing weight sum",
                });
            }
            let s = p * (1.0 / w);
            *o = [s, (pu - s * wu) * (1.0 / w), (pv - s * wv) * (1.0 / w)];
        }
        Ok(())
    }
}

impl<V: Projective> ParamSurface for NurbsSurface<V> {
    type Point = V;
    fn domain(&self) -> (Interval, Interval) {
        self.h.domain()
    }
    fn eval(&self, u: f64, v: f64) -> V {
        NurbsSurface::eval(self, u, v)
    }
    fn eval_grid(&self, us: &[f64], vs: &[f64], out: &mut [V]) -> Result<()> {
        NurbsSurface::eval_grid(self, us, vs, out)
    }
}

impl<V: Projective> ParamSurfaceDeriv for NurbsSurface<V> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        NurbsSurface::deriv(self, u, v, ku, kv)
    }

    /// The quotient rule on one table of homogeneous partials; a zero of
    /// the denominator gives NaN entries, as [`NurbsSurface::deriv`] does,
    /// and so do orders past [`MAX_PARTIALS`](crate::surface::traits::MAX_PARTIALS).
    fn partial_table(&self, u: f64, v: f64, a: usize, b: usize, out: &mut [V]) -> Result<()> {
        crate::surface::traits::check_table(a, b, out.len())?;
        if self.partials(u, v, a, b, out).is_err() {
            out.fill(crate::vector::nan());
        }
        Ok(())
    }

    fn derivs(&self, u: f64, v: f64, order: usize, out: &mut [V]) -> Result<()> {
        crate::surface::traits::check_derivs(order, out.len())?;
        let Some(n) = crate::surface::traits::partials_len(order, order) else {
            out.fill(crate::vector::nan());
            return Ok(());
        };
        crate::kernel::with_zeroed::<V, 9, Result<()>>(n, V::zero(), |t| {
            self.partial_table(u, v, order, order, t)?;
            crate::surface::traits::derivs_from_table(t, order, out);
            Ok(())
        })
    }

    fn eval_grid_partials(&self, us: &[f64], vs: &[f64], out: &mut [[V; 3]]) -> Result<()> {
        NurbsSurface::eval_grid_partials(self, us, vs, out)
    }
}
