//! Derivatives: hodographs of any order and end tangents (lecture Thm. 3.2,
//! Cor. 3.1, L1135; chapter §6.4, eq. 6.13).

use super::{BezierCurve, with_scratch};
use crate::error::Result;
use crate::kernel::{deriv_in_place, difference_in_place};
use crate::vector::Vector;

impl<V: Vector> BezierCurve<V> {
    /// The derivative curve (hodograph) `F'(u) = n/(t−s) Σ B_i^{Δ,n−1}(u) (b_{i+1} − b_i)`
    /// of degree `n − 1` over the same interval (lecture Thm. 3.2; chapter
    /// eq. 6.13). A constant curve has the zero constant as derivative. O(n).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// // chapter L112: P'(t) = (33t²/5 − 33t/5 + 21/10, 3 − 6t)
    /// let c = BezierCurve::new(vec![
    ///     DVec2::new(0.0, 0.0), DVec2::new(0.7, 1.0), DVec2::new(0.3, 1.0), DVec2::new(1.0, 0.0),
    /// ])?;
    /// let d = c.hodograph()?;
    /// assert!((d.eval(0.0) - DVec2::new(2.1, 3.0)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NumericOverflow`](crate::Error::NumericOverflow) when a derivative control point is not
    /// finite (huge coordinates or a tiny interval).
    pub fn hodograph(&self) -> Result<BezierCurve<V>> {
        self.derivative_curve(1)
    }

    /// The `k`-th derivative curve, of degree `max(n − k, 0)`:
    /// `F^(k) = n!/((n−k)!(t−s)^k) Σ_i B_i^{Δ,n−k} Σ_j C(k,j)(−1)^(k−j) b_{i+j}`
    /// (lecture L1135). For `k > n` it is the zero constant. O(nk).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// let c = BezierCurve::new(vec![0.0, 1.0, 4.0])?; // 2u + 2u²
    /// assert_eq!(c.derivative_curve(2)?.points(), &[4.0]);
    /// assert_eq!(c.derivative_curve(5)?.points(), &[0.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::hodograph`].
    pub fn derivative_curve(&self, k: usize) -> Result<BezierCurve<V>> {
        let mut w = self.points.clone();
        let len = difference_in_place(&mut w, k, self.interval.len());
        if len == 0 {
            w.truncate(1);
            w[0] = V::zero();
        } else {
            w.truncate(len);
        }
        crate::vector::check_result("derivative control points", &w)?;
        Ok(BezierCurve::from_parts(w, self.interval))
    }

    /// The `k`-th derivative at `u` (`k = 0` gives the point). O(n²), no
    /// allocation below degree 16.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// assert_eq!(c.deriv(0.0, 1), DVec2::new(3.0, 6.0)); // n (b1 − b0)
    /// assert_eq!(c.deriv(0.3, 4), DVec2::ZERO);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn deriv(&self, u: f64, k: usize) -> V {
        if k == 0 {
            return self.eval(u);
        }
        let x = self.interval.local(u);
        let h = self.interval.len();
        with_scratch(&self.points, |w| deriv_in_place(w, k, h, x))
    }

    /// The end tangents `(F'(s), F'(t)) = (n/(t−s)(b_1 − b_0), n/(t−s)(b_n − b_{n−1}))`
    /// (lecture Thm. 3.3.3; chapter §6.4.6). Zero for degree 0.
    ///
    /// # Errors
    /// [`crate::Error::NumericOverflow`] where a tangent leaves the range of
    /// `f64` (points near `±1.8e308`, a tiny interval).
    pub fn end_tangents(&self) -> Result<(V, V)> {
        let n = self.degree();
        if n == 0 {
            return Ok((V::zero(), V::zero()));
        }
        let f = n as f64 / self.interval.len();
        let t = (
            (self.points[1] - self.points[0]) * f,
            (self.points[n] - self.points[n - 1]) * f,
        );
        check_tangents(t)
    }
}

/// The end tangents `t`, or [`crate::Error::NumericOverflow`] where one is
/// not finite.
pub(crate) fn check_tangents<V: Vector>(t: (V, V)) -> Result<(V, V)> {
    crate::vector::check_result("end tangents", &[t.0, t.1]).map(|()| t)
}
