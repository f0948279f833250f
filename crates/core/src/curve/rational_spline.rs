//! Piecewise rational Bézier curves and their C1 joins (lecture §5.1.6,
//! Thm. 5.4, eq. 5.7).

use crate::curve::Piecewise;
use crate::curve::rational::RationalBezierCurve;
use crate::error::{Error, Result};
use crate::vector::{Projective, Vector, check_finite, check_scalars};

/// A spline of rational Bézier segments whose intervals chain: [`Piecewise`]
/// over [`RationalBezierCurve`] segments (serialized as its list of segments).
///
/// ```
/// use casteljau::curve::conic::circle;
/// use glam::DVec2;
/// let c = circle(DVec2::ZERO, 2.0, 4)?; // lecture L2366-L2370: four quarter arcs
/// assert_eq!(c.len(), 4);
/// assert!((c.eval(0.37).length() - 2.0).abs() < 1e-14);
/// assert!(c.is_c1(1, 1e-12)?);
/// # Ok::<(), casteljau::Error>(())
/// ```
pub type RationalBezierSpline<V> = Piecewise<RationalBezierCurve<V>>;

impl<V: Projective> RationalBezierSpline<V> {
    /// Whether join `join` is C1: equal points and equal first derivatives
    /// within `tol` relative (lecture Thm. 5.4 in derivative form).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::InvalidTolerance`].
    pub fn is_c1(&self, join: usize, tol: f64) -> Result<bool> {
        crate::vector::check_tolerance(tol)?;
        let (f, g) = self.join(join)?;
        let u = g.domain().start();
        let mut df = [V::zero(); 2];
        let mut dg = [V::zero(); 2];
        f.derivs_checked(u, &mut df)?;
        g.derivs_checked(u, &mut dg)?;
        Ok(df
            .iter()
            .zip(&dg)
            .all(|(a, b)| (*a - *b).norm() <= tol * 1.0f64.max(a.norm()).max(b.norm())))
    }
}

/// The join point of a C1 join of two rational Bézier curves in standard
/// form over intervals of equal length: `b_n = c_0 = (w_{n−1} b_{n−1} + v_1 c_1)/(w_{n−1} + v_1)`,
/// dividing `b_{n−1} c_1` in the ratio `v_1 : w_{n−1}` (lecture Thm. 5.4, eq. 5.7).
///
/// ```
/// use casteljau::curve::rational_spline::rational_c1_join_point;
/// use glam::DVec2;
/// // lecture §5.1.6 (derived): the join (1, 0) of the circle spline
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// let p = rational_c1_join_point(DVec2::new(1.0, -1.0), DVec2::new(1.0, 1.0), s, s)?;
/// assert_eq!(p, DVec2::new(1.0, 0.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`]; [`Error::VanishingDenominator`] if `w_{n−1} + v_1 = 0`.
pub fn rational_c1_join_point<V: Vector>(prev: V, next: V, w_prev: f64, v_next: f64) -> Result<V> {
    check_finite("neighbour points", &[prev, next])?;
    check_scalars("weights", &[w_prev, v_next])?;
    let s = w_prev + v_next;
    if s == 0.0 {
        return Err(Error::VanishingDenominator { at: 0.0 });
    }
    Ok((prev * w_prev + next * v_next) / s)
}
