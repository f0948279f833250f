//! Degree elevation and reduction (lecture §3.2.4-3.2.5, Thm. 3.5, eq. 3.8,
//! Thm. 3.6, eq. 3.10; chapter §6.9, eq. 6.19).

use alloc::vec::Vec;

use super::BezierCurve;
use crate::error::{Error, Result};
use crate::kernel::elevate_points;
use crate::vector::{Vector, check_result};

/// The highest degree [`BezierCurve::elevate_by`] produces; repeated
/// elevation converges only slowly to the curve (lecture L982), so higher
/// degrees are no use and would cost O(k²).
pub const MAX_ELEVATED_DEGREE: usize = 4096;

/// The result of a degree reduction: the curve and the maximum distance
/// between the control points of its elevation and the original ones, an
/// upper bound of `max_u ‖F(u) − G(u)‖` by the convex hull property
/// (the difference curve has those differences as control points).
#[derive(Clone, Debug, PartialEq)]
pub struct DegreeReduction<V: Vector> {
    /// The reduced curve (degree `n − 1`).
    pub curve: BezierCurve<V>,
    /// `max_i ‖b̌*_i − b_i‖`, an upper bound of the distance between the curves.
    pub error: f64,
}

impl<V: Vector> BezierCurve<V> {
    /// Degree elevation by one: the same curve with `n + 2` control points
    /// (lecture Thm. 3.5, eq. 3.8; chapter eq. 6.19). O(n).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// // chapter Ex. 6.14
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let e = c.elevate()?;
    /// assert_eq!(e.points()[1], DVec2::new(0.75, 1.5));
    /// assert_eq!(e.points()[3], DVec2::new(2.75, 1.5));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NumericOverflow`] if the arithmetic overflows (coordinates near f64::MAX).
    pub fn elevate(&self) -> Result<Self> {
        let points = elevate_points(&self.points);
        check_result("elevated control points", &points)?;
        Ok(BezierCurve::from_parts(points, self.interval))
    }

    /// Degree elevation by `k` (repeated; chapter Ex. 6.13). O(nk + k²).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let e = c.elevate_by(3)?;
    /// assert_eq!(e.degree(), 6);
    /// assert!((e.eval(0.3) - c.eval(0.3)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::elevate`]; [`Error::InvalidDegree`] if the new
    /// degree would exceed [`MAX_ELEVATED_DEGREE`] (`k = 0` returns the
    /// curve itself at any degree).
    pub fn elevate_by(&self, k: usize) -> Result<Self> {
        let target = self.degree().saturating_add(k);
        if k > 0 && target > MAX_ELEVATED_DEGREE {
            return Err(Error::InvalidDegree {
                degree: self.degree(),
                requested: target,
            });
        }
        let mut c = self.clone();
        for _ in 0..k {
            c = c.elevate()?;
        }
        Ok(c)
    }

    /// Least-squares degree reduction to `n − 1` (lecture §3.2.5, Thm. 3.6):
    /// the `b̌` minimizing `Σ ‖b̌*_i − b_i‖²`, where `b̌*` is the elevation
    /// of `b̌`, from the Gauss normal equations `AᵀA b̌ = Aᵀ b` (eq. 3.10).
    ///
    /// `AᵀA` is tridiagonal; the system is solved fraction-free on its
    /// integer form `(nA)ᵀ(nA) b̌ = n (nA)ᵀ b`, rescaled by powers of two,
    /// so that a solution that is representable comes out exact (the
    /// lecture's worked example does). The end points are in general not
    /// kept (lecture L1031: `b̌_0 = (−4, 0)`). O(n).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// // lecture L1008-L1031
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(0.0, 20.0), DVec2::new(40.0, 20.0), DVec2::new(40.0, 0.0)])?;
    /// let r = c.reduce()?;
    /// assert_eq!(r.curve.points(), &[DVec2::new(-4.0, 0.0), DVec2::new(20.0, 30.0), DVec2::new(44.0, 0.0)]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] for degree 0; [`Error::NumericOverflow`] on overflow.
    pub fn reduce(&self) -> Result<DegreeReduction<V>> {
        let n = self.degree();
        if n == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 0,
            });
        }
        let (lower, diag, upper, mut rhs) = normal_equations(&self.points);
        solve_fraction_free(&lower, &diag, &upper, &mut rhs)?;
        self.finish_reduction(rhs)
    }

    /// Degree reduction to `n − 1` that keeps the end points `b_0` and `b_n`
    /// and fits the interior points by least squares (the normal equations
    /// of lecture eq. 3.10 restricted to the free points). Needs `n ≥ 2`. O(n).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let r = c.elevate()?.reduce_keep_ends()?; // exact on an elevated curve
    /// assert_eq!(r.curve.points(), c.points());
    /// assert_eq!(r.error, 0.0);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] for degree below 2; [`Error::NumericOverflow`] on overflow.
    pub fn reduce_keep_ends(&self) -> Result<DegreeReduction<V>> {
        let n = self.degree();
        if n < 2 {
            return Err(Error::InvalidDegree {
                degree: n,
                requested: n.saturating_sub(1),
            });
        }
        let (lower, diag, upper, rhs) = normal_equations(&self.points);
        let (b0, bn) = (self.points[0], self.points[n]);
        let m = n - 1; // last index of the reduced points
        let mut out = Vec::with_capacity(n);
        out.push(b0);
        if m >= 2 {
            // unknowns 1..m-1; move the fixed end points to the right-hand side
            let mut r: Vec<V> = rhs[1..m].to_vec();
            r[0] -= b0 * lower[1];
            let last = r.len() - 1;
            r[last] -= bn * upper[m - 1];
            solve_fraction_free(&lower[1..m], &diag[1..m], &upper[1..m], &mut r)?;
            out.extend_from_slice(&r);
        }
        out.push(bn);
        self.finish_reduction(out)
    }

    fn finish_reduction(&self, points: Vec<V>) -> Result<DegreeReduction<V>> {
        check_result("reduced control points", &points)?;
        let elevated = elevate_points(&points);
        let error = elevated
            .iter()
            .zip(&self.points)
            // Halved first: the difference of two finite points can overflow.
            .fold(0.0f64, |m, (a, b)| m.max((*a * 0.5 - *b * 0.5).norm()))
            * 2.0;
        if !error.is_finite() {
            return Err(Error::NumericOverflow {
                what: "degree reduction error",
            });
        }
        Ok(DegreeReduction {
            curve: BezierCurve::from_parts(points, self.interval),
            error,
        })
    }
}

/// The integer normal equations `G d = n (nA)ᵀ b` for reducing `b_0..b_n`:
/// `G[j][j] = (n−j)² + (j+1)²`, `G[j][j+1] = G[j+1][j] = (j+1)(n−j−1)`,
/// `rhs_j = n((n−j) b_j + (j+1) b_{j+1})`, j = 0..n−1.
fn normal_equations<V: Vector>(b: &[V]) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<V>) {
    let n = b.len() - 1;
    let nf = n as f64;
    let mut lower = alloc::vec![0.0; n];
    let mut diag = alloc::vec![0.0; n];
    let mut upper = alloc::vec![0.0; n];
    let mut rhs = Vec::with_capacity(n);
    for j in 0..n {
        let (a, c) = ((n - j) as f64, (j + 1) as f64);
        diag[j] = a * a + c * c;
        if j + 1 < n {
            upper[j] = c * (n - j - 1) as f64;
            lower[j + 1] = upper[j];
        }
        rhs.push((b[j] * a + b[j + 1] * c) * nf);
    }
    (lower, diag, upper, rhs)
}

/// Fraction-free elimination of a symmetric positive definite tridiagonal
/// system with integer entries: row `i` becomes `p_{i−1}·row_i − l_i·row_{i−1}`,
/// so that every intermediate is an integer combination (exact while it
/// fits 53 bits); rows are rescaled by powers of two (exact) to stay in range.
fn solve_fraction_free<V: Vector>(
    lower: &[f64],
    diag: &[f64],
    upper: &[f64],
    rhs: &mut [V],
) -> Result<()> {
    let n = diag.len();
    let mut piv = diag.to_vec();
    let mut up = upper.to_vec();
    const BIG: f64 = 1.2676506002282294e30; // 2^100
    for i in 1..n {
        let (p, l) = (piv[i - 1], lower[i]);
        piv[i] = p * diag[i] - l * up[i - 1];
        up[i] *= p;
        let prev = rhs[i - 1];
        rhs[i] = rhs[i] * p - prev * l;
        while piv[i].abs() > BIG {
            let s = 1.0 / BIG;
            piv[i] *= s;
            up[i] *= s;
            rhs[i] = rhs[i] * s;
        }
        if piv[i] <= 0.0 || !piv[i].is_finite() {
            return Err(Error::Singular {
                what: "degree reduction",
            });
        }
    }
    rhs[n - 1] = rhs[n - 1] / piv[n - 1];
    for i in (0..n - 1).rev() {
        let next = rhs[i + 1];
        rhs[i] = (rhs[i] - next * up[i]) / piv[i];
    }
    Ok(())
}
