//! Reparametrization, equivalence and regularity of Bézier curves (lecture
//! §6.1, Defs. 6.1-6.2), and the nearest point on a curve.

use alloc::vec::Vec;

use crate::curve::bezier::{BezierCurve, bernstein_roots};
use crate::error::{Error, Result};
use crate::poly::{ProductRows, bernstein_product_rows};
use crate::vector::Vector;

/// The most multiply-adds [`BezierCurve::compose`] spends (2^26, tens of
/// milliseconds; about degree 350 composed with a quadratic): larger
/// compositions are refused with [`Error::TooLarge`].
pub const MAX_COMPOSE_WORK: usize = 1 << 26;

impl<V: Vector> BezierCurve<V> {
    /// The composition `F ∘ φ` with a polynomial parameter map `φ` given as a
    /// 1-D Bézier curve over its own interval (lecture §6.1: reparametrization
    /// `F̃ = F ∘ φ`), exactly in Bernstein form: de Casteljau run with the
    /// polynomial `x(u) = (φ(u) − s)/(t − s)` in place of a number. The result
    /// has degree `n·m` and `φ`'s interval. O(n³ m²): compositions of degree
    /// above [`MAX_ELEVATED_DEGREE`](crate::curve::bezier::MAX_ELEVATED_DEGREE)
    /// or of more than [`MAX_COMPOSE_WORK`] operations are refused.
    ///
    /// ```
    /// use casteljau::{BezierCurve, Interval};
    /// use glam::DVec2;
    /// // lecture L2450-L2452: F(v) = (2v, v) on [0,1], φ(u) = 2u on [0, ½]: F̃(u) = (4u, 2u)
    /// let f = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(2.0, 1.0)])?;
    /// let phi = BezierCurve::with_interval(vec![0.0, 1.0], Interval::new(0.0, 0.5)?)?;
    /// let g = f.compose(&phi)?;
    /// assert_eq!(g.eval(0.25), DVec2::new(1.0, 0.5));
    /// assert!(g.is_equivalent_to(&f, 1e-15)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NumericOverflow`]; [`Error::TooLarge`] for a degree or an
    /// amount of work above the limits.
    pub fn compose(&self, phi: &BezierCurve<f64>) -> Result<BezierCurve<V>> {
        let n = self.degree();
        let m = phi.degree();
        let degree = n.saturating_mul(m);
        if degree > crate::curve::bezier::MAX_ELEVATED_DEGREE {
            return Err(Error::TooLarge {
                what: "composition degree",
                requested: degree,
            });
        }
        // Σ_k (n − k + 1)·(k·m + 1)·(m + 1) multiply-adds, about n³m²/6.
        let (n1, m1) = (n as f64 + 1.0, m as f64 + 1.0);
        let work = n1 * n1 * n1 * m1 * m1 / 6.0;
        if work > MAX_COMPOSE_WORK as f64 {
            return Err(Error::TooLarge {
                what: "composition work",
                requested: work as usize,
            });
        }
        let d = self.domain();
        let x: Vec<f64> = phi.points().iter().map(|v| d.local(*v)).collect();
        let y: Vec<f64> = x.iter().map(|v| 1.0 - v).collect();
        // level[i] is a Bernstein polynomial (vector coefficients) of degree k·m.
        let mut level: Vec<Vec<V>> = self.points().iter().map(|p| alloc::vec![*p]).collect();
        for k in 1..=n {
            let mut next = Vec::with_capacity(n + 1 - k);
            // Every product of this level multiplies degree (k − 1)·m by m.
            let rows = ProductRows::new((k - 1) * m, m);
            for i in 0..=n - k {
                let mut a = bernstein_product_rows(&level[i], &y, &rows);
                let b = bernstein_product_rows(&level[i + 1], &x, &rows);
                for (ai, bi) in a.iter_mut().zip(&b) {
                    *ai += *bi;
                }
                next.push(a);
            }
            level = next;
        }
        let points = level.pop().unwrap_or_default();
        crate::vector::check_result("composed control points", &points)?;
        BezierCurve::with_interval(points, phi.domain())
    }

    /// The reparametrization `F̃ = F ∘ φ` by a strictly increasing
    /// polynomial map (lecture §6.1, Def. 6.2: an equivalent curve): checks
    /// `φ' > 0` on `φ`'s interval, then [`BezierCurve::compose`].
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let f = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let g = f.reparametrize(&BezierCurve::new(vec![0.0, 0.2, 1.0])?)?;
    /// assert_eq!(g.degree(), 4);
    /// assert!(f.reparametrize(&BezierCurve::new(vec![0.0, 1.5, 1.0])?).is_err()); // not monotone
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Degenerate`] unless `φ` increases strictly; as [`BezierCurve::compose`].
    pub fn reparametrize(&self, phi: &BezierCurve<f64>) -> Result<BezierCurve<V>> {
        let d = phi.hodograph()?;
        let increasing = d.points().iter().all(|v| *v > 0.0)
            || (d.points().iter().any(|v| *v > 0.0)
                && matches!(bernstein_roots(d.points(), 1e-14), Ok(r) if r.is_empty())
                && d.eval(d.domain().start()) > 0.0);
        if !increasing {
            return Err(Error::Degenerate {
                what: "the parameter map must increase strictly",
            });
        }
        self.compose(phi)
    }

    /// Whether this curve and `other` are equivalent under an increasing
    /// affine change of parameter (lecture Def. 6.2 with `φ` affine, the only
    /// kind that keeps the degree): the same control points, after elevating
    /// the one of lower degree, within `tol` relative. A curve is equivalent
    /// to any reparametrization of it over another interval.
    ///
    /// # Errors
    /// [`Error::InvalidTolerance`].
    pub fn is_equivalent_to(&self, other: &BezierCurve<V>, tol: f64) -> Result<bool> {
        crate::vector::check_tolerance(tol)?;
        let (a, b) = if self.degree() <= other.degree() {
            (self, other)
        } else {
            (other, self)
        };
        let a = a.elevate_by(b.degree() - a.degree())?;
        Ok(a.points()
            .iter()
            .zip(b.points())
            .all(|(p, q)| (*p - *q).norm() <= tol * 1.0f64.max(p.norm()).max(q.norm())))
    }

    /// The parameters in the interval where `F' = 0` (the curve is not
    /// regular there, lecture Def. 6.1; a cusp or a stop), to `tol` in the
    /// local parameter. A constant curve is singular everywhere.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// // the cusp of the chapter's Fig. 6.1 family: F'(½) = 0
    /// let c = BezierCurve::new(vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0), DVec2::new(1.0, 0.0)])?;
    /// let s = c.singular_params(1e-12)?;
    /// assert_eq!(s.len(), 1);
    /// assert!((s[0] - 0.5).abs() < 1e-12);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidTolerance`]; [`Error::Degenerate`] for a constant curve;
    /// as [`BezierCurve::hodograph`].
    pub fn singular_params(&self, tol: f64) -> Result<Vec<f64>> {
        let h = self.hodograph()?;
        let mut candidates: Option<Vec<f64>> = None;
        for axis in 0..V::DIM {
            let c: Vec<f64> = h.points().iter().map(|p| p.coord(axis)).collect();
            match bernstein_roots(&c, tol) {
                Ok(r) => {
                    let r: Vec<f64> = r.into_iter().map(|x| self.domain().global(x)).collect();
                    candidates = Some(match candidates {
                        None => r,
                        Some(prev) => prev
                            .into_iter()
                            .filter(|u| {
                                r.iter()
                                    .any(|v| (u - v).abs() <= 10.0 * tol * self.domain().len())
                            })
                            .collect(),
                    });
                }
                Err(Error::Degenerate { .. }) => {} // this coordinate is constant
                Err(e) => return Err(e),
            }
        }
        candidates.ok_or(Error::Degenerate {
            what: "a constant curve is singular everywhere",
        })
    }

    /// Whether `F' ≠ 0` on the whole interval (lecture Def. 6.1).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::ONE])?;
    /// assert!(c.is_regular(1e-12)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::singular_params`] (a constant curve is not regular: `Ok(false)`).
    pub fn is_regular(&self, tol: f64) -> Result<bool> {
        match self.singular_params(tol) {
            Ok(s) => Ok(s.is_empty()),
            Err(Error::Degenerate { .. }) => Ok(false),
            Err(e) => Err(e),
        }
    }
}
