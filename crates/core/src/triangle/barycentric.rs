//! Barycentric coordinates (lecture §9.1, Def. 9.1 and Thm. 9.1): a point
//! `p = u R + v S + w T` of the plane of a domain triangle `(R, S, T)`,
//! `u + v + w = 1`, the coordinates being ratios of determinants
//! `d(p, S, T)/d(R, S, T)`, …, with `d(A, B, C) = det(A − C, B − C)`
//! (twice the signed area). A triangle whose determinant vanishes
//! relative to its size (collinear corners) has no coordinates and is
//! refused. The 1D analogue is [`interval_coordinates`].

use glam::DVec2;

use crate::error::{Error, Result};
use crate::vector::check_finite;

/// A non-degenerate triangle of the plane, the domain of a patch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DomainTriangle {
    r: DVec2,
    s: DVec2,
    t: DVec2,
    /// `d(R, S, T)`.
    det: f64,
}

/// `det(a − c, b − c)`.
fn det(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let (x, y) = (a - c, b - c);
    x.x * y.y - x.y * y.x
}

/// The relative size below which a triangle's determinant counts as zero:
/// the determinant (twice the area) against the square of the longest
/// side.
const FLAT: f64 = 1e-12;

impl DomainTriangle {
    /// The triangle `(R, S, T)`; either orientation.
    ///
    /// ```
    /// use casteljau::triangle::DomainTriangle;
    /// use glam::DVec2;
    /// // lecture §9.1 [derived]: (1/4, 1/4) in the unit triangle
    /// let d = DomainTriangle::new(DVec2::ZERO, DVec2::X, DVec2::Y)?;
    /// assert_eq!(d.barycentric(DVec2::new(0.25, 0.25))?, [0.5, 0.25, 0.25]);
    /// assert!(DomainTriangle::new(DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)).is_err());
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a corner that is not finite;
    /// [`Error::Degenerate`] for collinear or coincident corners (twice the
    /// area below `1e-12` of the longest side squared).
    pub fn new(r: DVec2, s: DVec2, t: DVec2) -> Result<Self> {
        check_finite("triangle corners", &[r, s, t])?;
        let d = det(r, s, t);
        let longest = (s - r)
            .length_squared()
            .max((t - s).length_squared())
            .max((r - t).length_squared());
        if d.is_nan() || d.abs() <= FLAT * longest {
            return Err(Error::Degenerate {
                what: "domain triangle (collinear or coincident corners)",
            });
        }
        Ok(DomainTriangle { r, s, t, det: d })
    }

    /// The unit triangle `(0, 0), (1, 0), (0, 1)`.
    pub fn unit() -> Self {
        DomainTriangle {
            r: DVec2::ZERO,
            s: DVec2::X,
            t: DVec2::Y,
            det: 1.0,
        }
    }

    /// The corners `[R, S, T]`.
    pub fn corners(&self) -> [DVec2; 3] {
        [self.r, self.s, self.t]
    }

    /// `d(R, S, T)`: twice the signed area (positive counter-clockwise).
    pub fn determinant(&self) -> f64 {
        self.det
    }

    /// The barycentric coordinates `[u, v, w]` of `p` (Thm. 9.1); they sum
    /// to 1, and are all positive inside the triangle.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a point that is not finite;
    /// [`Error::NumericOverflow`] when the coordinates overflow (a point
    /// near `f64::MAX`).
    pub fn barycentric(&self, p: DVec2) -> Result<[f64; 3]> {
        check_finite("point", &[p])?;
        let u = det(p, self.s, self.t) / self.det;
        let v = det(self.r, p, self.t) / self.det;
        let w = 1.0 - u - v;
        if !(u.is_finite() && v.is_finite() && w.is_finite()) {
            return Err(Error::NumericOverflow {
                what: "barycentric coordinates",
            });
        }
        Ok([u, v, w])
    }

    /// The point with barycentric coordinates `b`.
    pub fn point(&self, [u, v, w]: [f64; 3]) -> DVec2 {
        self.r * u + self.s * v + self.t * w
    }

    /// The change of the barycentric coordinates along the vector `d` of
    /// the plane (it sums to 0): the direction a directional derivative of
    /// a patch over this triangle takes.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a vector that is not finite.
    pub fn direction(&self, d: DVec2) -> Result<[f64; 3]> {
        check_finite("direction", &[d])?;
        let du = (d.x * (self.s.y - self.t.y) - d.y * (self.s.x - self.t.x)) / self.det;
        let dv = (d.x * (self.t.y - self.r.y) - d.y * (self.t.x - self.r.x)) / self.det;
        Ok([du, dv, -du - dv])
    }

    /// Whether `p` lies in the closed triangle (every coordinate at least
    /// `−tol`).
    ///
    /// # Errors
    /// As [`DomainTriangle::barycentric`]; [`Error::NonFinite`] for a
    /// tolerance that is not finite.
    pub fn contains(&self, p: DVec2, tol: f64) -> Result<bool> {
        crate::vector::check_scalar("tolerance", tol)?;
        Ok(self.barycentric(p)?.iter().all(|c| *c >= -tol))
    }
}

/// The 1D analogue (lecture L3242): `c = α a + β b` with
/// `α = (c − b)/(a − b)` and `β = (a − c)/(a − b)`.
///
/// ```
/// assert_eq!(casteljau::triangle::barycentric::interval_coordinates(2.0, 6.0, 3.0)?, (0.75, 0.25));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::Degenerate`] for `a = b`; [`Error::NonFinite`].
pub fn interval_coordinates(a: f64, b: f64, c: f64) -> Result<(f64, f64)> {
    check_finite("interval points", &[a, b, c])?;
    if a == b {
        return Err(Error::Degenerate {
            what: "interval (equal ends)",
        });
    }
    Ok(((c - b) / (a - b), (a - c) / (a - b)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn coordinates_of_corners_centroid_and_bad_input() {
        let d = DomainTriangle::new(
            DVec2::new(1.0, 1.0),
            DVec2::new(4.0, 2.0),
            DVec2::new(2.0, 5.0),
        )
        .unwrap();
        assert_eq!(
            d.barycentric(DVec2::new(1.0, 1.0)).unwrap(),
            [1.0, 0.0, 0.0]
        );
        let c = d.barycentric(DVec2::new(7.0 / 3.0, 8.0 / 3.0)).unwrap();
        for x in c {
            assert!((x - 1.0 / 3.0).abs() < 1e-15);
        }
        assert!(d.contains(DVec2::new(2.0, 2.0), 0.0).unwrap());
        assert!(!d.contains(DVec2::new(0.0, 0.0), 0.0).unwrap());
        // clockwise corners: a negative determinant, the same coordinates
        let cw = DomainTriangle::new(DVec2::ZERO, DVec2::Y, DVec2::X).unwrap();
        assert!(cw.determinant() < 0.0);
        assert_eq!(
            cw.barycentric(DVec2::new(0.25, 0.5)).unwrap(),
            [0.25, 0.5, 0.25]
        );
        assert!(d.barycentric(DVec2::new(f64::NAN, 0.0)).is_err());
        assert!(DomainTriangle::new(DVec2::ZERO, DVec2::ZERO, DVec2::X).is_err());
        assert!(DomainTriangle::new(DVec2::ZERO, DVec2::X, DVec2::new(1e9, 1e-5)).is_err());
        assert!(
            DomainTriangle::new(DVec2::ZERO, DVec2::X, DVec2::new(0.5, f64::INFINITY)).is_err()
        );
        assert!(interval_coordinates(1.0, 1.0, 0.5).is_err());
        assert!(d.direction(DVec2::NAN).is_err());
        assert!(d.contains(DVec2::ONE, f64::NAN).is_err());
    }

    proptest! {
        #[test]
        fn point_and_coordinates_are_inverse(
            u in -2.0..2.0f64, v in -2.0..2.0f64,
            dx in -3.0..3.0f64, dy in -3.0..3.0f64,
        ) {
            let d = DomainTriangle::new(DVec2::new(-1.0, 0.5), DVec2::new(3.0, -1.0), DVec2::new(0.5, 2.5)).unwrap();
            let b = [u, v, 1.0 - u - v];
            let p = d.point(b);
            let back = d.barycentric(p).unwrap();
            for k in 0..3 {
                prop_assert!((back[k] - b[k]).abs() < 1e-12);
            }
            // a direction is the difference of the coordinates
            let q = p + DVec2::new(dx, dy);
            let dir = d.direction(DVec2::new(dx, dy)).unwrap();
            let bq = d.barycentric(q).unwrap();
            for k in 0..3 {
                prop_assert!((bq[k] - back[k] - dir[k]).abs() < 1e-11);
            }
        }
    }
}
