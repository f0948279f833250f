//! A triangular patch seen as a surface over Cartesian points of the
//! plane: [`OverTriangle`] pairs a patch with its domain triangle and
//! implements the surface traits ([`ParamSurface`], [`ParamSurfaceDeriv`]),
//! so that everything written over them (normals, curvature, grids of
//! points and partials, tessellation on a grid) applies. Its domain is the
//! triangle's bounding box; points of the box outside the triangle extend
//! the polynomial.

use glam::DVec2;

use super::barycentric::DomainTriangle;
use super::patch::TriangularPatch;
use crate::interval::Interval;
use crate::surface::{ParamSurface, ParamSurfaceDeriv};
use crate::vector::Vector;

/// A triangular patch over the Cartesian points of its domain triangle.
///
/// ```
/// use casteljau::surface::{ParamSurface, ParamSurfaceDeriv};
/// use casteljau::triangle::{DomainTriangle, TriangularPatch, cartesian::OverTriangle};
/// use glam::DVec2;
/// // z = x² over the unit triangle, as a quadratic patch
/// let p = TriangularPatch::new(2, vec![0.0, 0.0, 0.0, 0.0, 0.0, 1.0])?;
/// let s = OverTriangle::new(p, DomainTriangle::new(DVec2::X, DVec2::Y, DVec2::ZERO)?);
/// assert!((s.eval(0.5, 0.25) - 0.25).abs() < 1e-15);
/// assert!((s.deriv(0.5, 0.25, 2, 0) - 2.0).abs() < 1e-13);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct OverTriangle<V: Vector> {
    patch: TriangularPatch<V>,
    domain: DomainTriangle,
    /// The barycentric directions of the unit vectors `x` and `y`.
    dirs: [[f64; 3]; 2],
}

impl<V: Vector> OverTriangle<V> {
    /// `patch` over `domain` (its corner `U` at `domain`'s first corner).
    pub fn new(patch: TriangularPatch<V>, domain: DomainTriangle) -> Self {
        let dirs =
            [DVec2::X, DVec2::Y].map(|e| domain.direction(e).expect("a unit vector is finite"));
        OverTriangle {
            patch,
            domain,
            dirs,
        }
    }

    /// The patch.
    pub fn patch(&self) -> &TriangularPatch<V> {
        &self.patch
    }

    /// The domain triangle.
    pub fn domain_triangle(&self) -> &DomainTriangle {
        &self.domain
    }

    fn bary(&self, x: f64, y: f64) -> [f64; 3] {
        let [r, s, t] = self.domain.corners();
        let det = self.domain.determinant();
        let p = DVec2::new(x, y);
        let d = |a: DVec2, b: DVec2, c: DVec2| (a - c).perp_dot(b - c);
        let u = d(p, s, t) / det;
        let v = d(r, p, t) / det;
        [u, v, 1.0 - u - v]
    }
}

impl<V: Vector> ParamSurface for OverTriangle<V> {
    type Point = V;

    /// The bounding box of the domain triangle.
    fn domain(&self) -> (Interval, Interval) {
        let c = self.domain.corners();
        let (lo, hi) = (c[0].min(c[1]).min(c[2]), c[0].max(c[1]).max(c[2]));
        (
            Interval::new(lo.x, hi.x).expect("a triangle has width"),
            Interval::new(lo.y, hi.y).expect("a triangle has height"),
        )
    }

    /// The point over `(x, y)` (NaN for a parameter that is not finite or
    /// a point that overflows; [`ParamSurface::eval_checked`] says why).
    fn eval(&self, x: f64, y: f64) -> V {
        self.patch
            .eval(self.bary(x, y))
            .unwrap_or_else(|_| crate::vector::nan())
    }
}

impl<V: Vector> ParamSurfaceDeriv for OverTriangle<V> {
    fn deriv(&self, x: f64, y: f64, kx: usize, ky: usize) -> V {
        let mut dirs = alloc::vec![self.dirs[0]; kx];
        dirs.extend(core::iter::repeat_n(self.dirs[1], ky));
        self.patch
            .derivative(self.bary(x, y), &dirs)
            .unwrap_or_else(|_| crate::vector::nan())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::curvature::curvature;
    use crate::triangle::index::indices;
    use glam::DVec3;

    #[test]
    fn a_sphere_like_cap_has_the_curvature_of_its_graph() {
        // z = 1 − (x² + y²)/2 as a quadratic over a triangle about 0
        let d = DomainTriangle::new(
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.5, -0.5),
            DVec2::new(-0.2, 1.2),
        )
        .unwrap();
        // the graph's control points are the blossom of (x, y, z(x, y))
        let corners = d.corners();
        let blossom = |a: DVec2, b: DVec2| {
            DVec3::new(
                (a.x + b.x) / 2.0,
                (a.y + b.y) / 2.0,
                1.0 - (a.x * b.x + a.y * b.y) / 2.0,
            )
        };
        let net = indices(2)
            .map(|[i, j, _]| {
                let pick = |m: usize| -> DVec2 {
                    if m < i {
                        corners[0]
                    } else if m < i + j {
                        corners[1]
                    } else {
                        corners[2]
                    }
                };
                blossom(pick(0), pick(1))
            })
            .collect();
        let s = OverTriangle::new(TriangularPatch::new(2, net).unwrap(), d);
        let at = (0.1, 0.2);
        let p = s.eval(at.0, at.1);
        assert!((p - DVec3::new(0.1, 0.2, 1.0 - 0.025)).length() < 1e-14);
        // at the top of z = 1 − r²/2: K = 1, H = −1 (curving down)
        let c = curvature(&s, 0.0, 0.0).unwrap();
        assert!((c.gaussian - 1.0).abs() < 1e-12, "{c:?}");
        assert!((c.mean.abs() - 1.0).abs() < 1e-12, "{c:?}");
        assert!(s.eval(f64::NAN, 0.0).x.is_nan());
        assert!(s.eval_checked(f64::NAN, 0.0).is_err());
    }
}
