//! Cubic Bézier segments with tension (chapter §6.11, eqs. 6.23-6.26).

use super::BezierCurve;
use crate::error::Result;
use crate::linalg::Matrix;
use crate::vector::{Vector, check_finite, check_scalar};

/// The matrix of chapter eq. 6.24: `P(t) = (t³, t², t, 1) · M(s) · (P0, P1, P2, P3)ᵀ`,
/// the Hermite curve with end tangents `s(P1 − P0)` and `s(P3 − P2)`.
/// `s = 3` gives the chapter's `N3` (the plain cubic), `s = 0` a straight segment.
///
/// ```
/// let m = casteljau::curve::bezier::tension_matrix(3.0)?;
/// assert_eq!(m, casteljau::poly::chapter_basis_matrix(3)?);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`crate::Error::NonFinite`] for a non-finite `s`.
pub fn tension_matrix(s: f64) -> Result<Matrix> {
    check_scalar("tension", s)?;
    Matrix::from_rows(
        4,
        4,
        alloc::vec![
            2.0 - s,
            s,
            -s,
            s - 2.0, //
            2.0 * s - 3.0,
            -2.0 * s,
            s,
            3.0 - s, //
            -s,
            s,
            0.0,
            0.0, //
            1.0,
            0.0,
            0.0,
            0.0,
        ],
    )
}

impl<V: Vector> BezierCurve<V> {
    /// The cubic with tension `s` through `p0` and `p3` with end tangents
    /// `s(p1 − p0)` and `s(p3 − p2)` (chapter eq. 6.24). It is an ordinary
    /// cubic Bézier curve with inner points `p0 + (s/3)(p1 − p0)` and
    /// `p3 − (s/3)(p3 − p2)`, so every other algorithm applies unchanged.
    /// `s = 3` is neutral; smaller `s` is tighter; `s = 0` is the straight
    /// segment `p0 + (p3 − p0)(3t² − 2t³)` (chapter eq. 6.26).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)];
    /// let c = BezierCurve::cubic_with_tension(p[0], p[1], p[2], p[3], 1.0)?;
    /// assert!((c.eval(0.5) - DVec2::new(1.25, 0.5)).length() < 1e-15); // chapter §6.11 table, s = 1
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`] for non-finite points or tension.
    pub fn cubic_with_tension(p0: V, p1: V, p2: V, p3: V, s: f64) -> Result<Self> {
        check_finite("control points", &[p0, p1, p2, p3])?;
        check_scalar("tension", s)?;
        let k = s / 3.0;
        BezierCurve::new(alloc::vec![p0, p0 + (p1 - p0) * k, p3 - (p3 - p2) * k, p3])
    }
}
