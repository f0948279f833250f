//! A ray `Q(t) = p0 + t q`, `t ≥ 0`, and the two planes whose
//! intersection it is (lecture ch. 8, step 1).

use glam::DVec3;

use crate::error::{Error, Result};

/// A ray from `origin` along `direction` (not necessarily unit).
///
/// ```
/// use casteljau::raytrace::Ray;
/// use casteljau::glam::DVec3;
/// let r = Ray::new(DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0))?;
/// assert_eq!(r.at(0.5), DVec3::new(0.0, 0.0, 1.0));
/// assert!(Ray::new(DVec3::ZERO, DVec3::ZERO).is_err());
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "RayData", into = "RayData"))]
pub struct Ray {
    origin: DVec3,
    direction: DVec3,
}

/// The serialized form of a [`Ray`], validated by [`Ray::new`] when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct RayData {
    origin: DVec3,
    direction: DVec3,
}

#[cfg(feature = "serde")]
impl TryFrom<RayData> for Ray {
    type Error = Error;
    fn try_from(r: RayData) -> Result<Self> {
        Ray::new(r.origin, r.direction)
    }
}

#[cfg(feature = "serde")]
impl From<Ray> for RayData {
    fn from(r: Ray) -> Self {
        RayData {
            origin: r.origin,
            direction: r.direction,
        }
    }
}

impl Ray {
    /// The ray from `origin` along `direction`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite origin or direction;
    /// [`Error::Degenerate`] for a zero direction (or one whose square
    /// length underflows).
    pub fn new(origin: DVec3, direction: DVec3) -> Result<Self> {
        if !origin.is_finite() || !direction.is_finite() {
            return Err(Error::NonFinite {
                what: "ray origin or direction",
                index: None,
            });
        }
        let l2 = direction.length_squared();
        if l2 == 0.0 || !l2.is_normal() {
            return Err(Error::Degenerate {
                what: "ray direction (zero)",
            });
        }
        Ok(Ray { origin, direction })
    }

    /// The origin `p0`.
    pub fn origin(&self) -> DVec3 {
        self.origin
    }

    /// The direction `q`.
    pub fn direction(&self) -> DVec3 {
        self.direction
    }

    /// `p0 + t q`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.direction * t
    }

    /// The parameter of the point of the ray's line nearest `p`:
    /// `⟨p − p0, q⟩ / ⟨q, q⟩`.
    pub fn param_of(&self, p: DVec3) -> f64 {
        (p - self.origin).dot(self.direction) / self.direction.length_squared()
    }

    /// Two planes `⟨n_k, x⟩ + d_k = 0` whose intersection is the ray's
    /// line, as `(n_k, d_k)` with unit normals perpendicular to the
    /// direction and to each other (lecture ch. 8, step 1). The text's
    /// normals `(−q_y, q_x, 0)` and `(0, −q_z, q_y)` are parallel or zero
    /// when `q_y = 0`; an orthonormal basis never fails (the branchless
    /// construction of Duff et al., *Building an orthonormal basis,
    /// revisited*, 2017).
    pub fn planes(&self) -> [(DVec3, f64); 2] {
        let d = self.direction.normalize();
        let sign = 1.0f64.copysign(d.z);
        let a = -1.0 / (sign + d.z);
        let b = d.x * d.y * a;
        let n1 = DVec3::new(1.0 + sign * d.x * d.x * a, sign * b, -sign * d.x);
        let n2 = DVec3::new(b, sign + d.y * d.y * a, -d.y);
        [n1, n2].map(|n| (n, -n.dot(self.origin)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_planes_are_orthonormal_and_hold_the_ray_in_every_direction() {
        // the text's choice fails for q_y = 0 (along x, along z)
        for q in [
            DVec3::X,
            DVec3::Z,
            -DVec3::Z,
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(0.3, -0.8, 0.1),
            DVec3::new(-1e-9, 0.0, -1.0),
        ] {
            let r = Ray::new(DVec3::new(0.5, -2.0, 3.0), q).unwrap();
            let [(n1, d1), (n2, d2)] = r.planes();
            assert!((n1.length() - 1.0).abs() < 1e-15 && (n2.length() - 1.0).abs() < 1e-15);
            assert!(n1.dot(n2).abs() < 1e-15 && n1.dot(q).abs() < 1e-15 && n2.dot(q).abs() < 1e-15);
            for t in [0.0, 1.0, 7.5] {
                let p = r.at(t);
                assert!((n1.dot(p) + d1).abs() < 1e-14 && (n2.dot(p) + d2).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn bad_rays_are_refused() {
        assert!(matches!(
            Ray::new(DVec3::NAN, DVec3::X),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            Ray::new(DVec3::ZERO, DVec3::new(0.0, f64::INFINITY, 0.0)),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            Ray::new(DVec3::ZERO, DVec3::splat(1e-200)),
            Err(Error::Degenerate { .. })
        ));
        let r = Ray::new(DVec3::ONE, DVec3::new(0.0, 2.0, 0.0)).unwrap();
        assert_eq!(r.param_of(DVec3::new(5.0, 5.0, 1.0)), 2.0);
    }
}
