//! The curvature of a surface in space, from its first and second
//! fundamental forms: Gaussian curvature `K`, mean curvature `H`, the
//! principal curvatures `κ₁ ≥ κ₂` and their directions. These are what
//! the colour maps of a surface editor show, and what designers judge G²
//! joins with (a G² join has continuous `K` and `H`; a G¹ join only a
//! continuous normal).
//!
//! With `S_u, S_v` the first and `S_uu, S_uv, S_vv` the second partials and
//! `n = S_u × S_v / |S_u × S_v|`:
//!
//! - first fundamental form `E = S_u·S_u`, `F = S_u·S_v`, `G = S_v·S_v`;
//! - second fundamental form `L = S_uu·n`, `M = S_uv·n`, `N = S_vv·n`;
//! - `K = (LN − M²) / (EG − F²)`, `H = (EN − 2FM + GL) / (2(EG − F²))`,
//!   `κ₁,₂ = H ± √(H² − K)`.
//!
//! The signs follow the normal `S_u × S_v`: `H` is negative where the
//! surface bends away from it (a sphere with outward normals has
//! `H = −1/r`). `K` does not depend on the orientation.

use glam::DVec3;

use super::traits::ParamSurfaceDeriv;
use crate::{Error, Result};

/// The curvature of a surface at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceCurvature {
    /// The unit normal `S_u × S_v / |S_u × S_v|` the signs refer to.
    pub normal: DVec3,
    /// The Gaussian curvature `K = κ₁ κ₂`.
    pub gaussian: f64,
    /// The mean curvature `H = (κ₁ + κ₂) / 2`.
    pub mean: f64,
    /// The principal curvatures, `κ₁ ≥ κ₂`.
    pub principal: [f64; 2],
    /// The unit tangent directions of `κ₁` and `κ₂` (orthogonal; at an
    /// umbilic, where every direction is principal, `S_u` normalized and
    /// the direction orthogonal to it in the tangent plane).
    pub directions: [DVec3; 2],
}

/// The first and second fundamental forms of a surface at one point, with
/// the unit normal and first partials they come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FundamentalForms {
    /// `[E, F, G] = [S_u·S_u, S_u·S_v, S_v·S_v]`.
    pub first: [f64; 3],
    /// `[L, M, N] = [S_uu·n, S_uv·n, S_vv·n]`.
    pub second: [f64; 3],
    /// The unit normal `n = S_u × S_v / |S_u × S_v|`.
    pub normal: DVec3,
    /// `S_u` and `S_v`.
    pub partials: [DVec3; 2],
}

/// The fundamental forms of `s` at `(u, v)`.
///
/// # Errors
/// As [`curvature`].
pub fn fundamental_forms<S>(s: &S, u: f64, v: f64) -> Result<FundamentalForms>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    if !(u.is_finite() && v.is_finite()) {
        return Err(Error::NonFinite {
            what: "surface parameter",
            index: None,
        });
    }
    let mut d = [DVec3::ZERO; 6];
    s.derivs(u, v, 2, &mut d)?;
    crate::vector::check_result("surface partial", &d)?;
    let (su, sv, suu, suv, svv) = (d[1], d[2], d[3], d[4], d[5]);
    let (lu, lv) = (su.length(), sv.length());
    if !(lu.is_finite() && lv.is_finite()) {
        return Err(Error::NumericOverflow {
            what: "surface partial",
        });
    }
    // the sine of the angle between the partials: no tangent plane where
    // they are parallel or one vanishes
    let cross = (su / lu).cross(sv / lv);
    let len = cross.length();
    if len.is_nan() || len <= 1e-14 {
        return Err(Error::Degenerate {
            what: "surface point without a tangent plane (parallel or vanishing partials)",
        });
    }
    let n = cross / len;
    let first = [su.dot(su), su.dot(sv), sv.dot(sv)];
    let second = [suu.dot(n), suv.dot(n), svv.dot(n)];
    crate::vector::check_result("surface fundamental form", &first)?;
    crate::vector::check_result("surface fundamental form", &second)?;
    Ok(FundamentalForms {
        first,
        second,
        normal: n,
        partials: [su, sv],
    })
}

/// The Gaussian and mean curvature, principal curvatures and directions of
/// `s` at `(u, v)` (see the module docs for the formulas and signs).
///
/// ```
/// use casteljau::surface::NurbsSurface;
/// use casteljau::surface::curvature::curvature;
/// // the exact NURBS sphere of radius 2: K = 1/4 and |H| = 1/2 everywhere
/// let s = NurbsSurface::sphere(2.0)?;
/// let c = curvature(&s, 0.3, 0.6)?;
/// assert!((c.gaussian - 0.25).abs() < 1e-12);
/// assert!((c.mean.abs() - 0.5).abs() < 1e-12);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite parameter or partial;
/// [`Error::Degenerate`] where the surface has no tangent plane (a pole, a
/// collapsed edge: parallel or vanishing first partials);
/// [`Error::NumericOverflow`] where a fundamental form or a curvature is
/// out of the range of `f64`.
pub fn curvature<S>(s: &S, u: f64, v: f64) -> Result<SurfaceCurvature>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    let FundamentalForms {
        second: [l, m, nn],
        normal,
        partials: [su, sv],
        ..
    } = fundamental_forms(s, u, v)?;
    // The shape operator in the orthonormal tangent frame e₁ = S_u/|S_u|,
    // e₂ = n × e₁, where it is the symmetric matrix [[p, q], [q, r]]. With
    // A = [[α, β], [0, γ]] the partials in that frame (S_u = α e₁,
    // S_v = β e₁ + γ e₂) it is A⁻ᵀ II A⁻¹, and `EG − F² = (αγ)²` never
    // has to be formed: on a steep surface the cancellation in `EG − F²`
    // loses every digit of it.
    let alpha = su.length();
    let e1 = su / alpha;
    let e2 = normal.cross(e1);
    let (beta, gamma) = (sv.dot(e1), sv.dot(e2));
    let w = beta / alpha;
    let p = l / alpha / alpha;
    let q = (m - w * l) / alpha / gamma;
    let r = (nn - 2.0 * w * m + w * w * l) / gamma / gamma;
    let gaussian = p * r - q * q;
    let mean = 0.5 * (p + r);
    // κ₁,₂ = H ± √(((p − r)/2)² + q²), never a negative discriminant
    let half = 0.5 * (p - r);
    let disc = crate::math::hypot(half, q);
    let principal = [mean + disc, mean - disc];
    crate::vector::check_result("surface curvature", &[gaussian, principal[0], principal[1]])?;
    // the eigenvector of κ₁, from the better conditioned row of
    // [[p − κ₁, q], [q, r − κ₁]]; at an umbilic, e₁
    let (x, y) = if disc <= 1e-12 * (mean.abs() + disc) {
        (1.0, 0.0)
    } else if half >= 0.0 {
        (half / disc + 1.0, q / disc)
    } else {
        (q / disc, 1.0 - half / disc)
    };
    let t = e1 * x + e2 * y;
    let d1 = t / t.length();
    let d2 = normal.cross(d1);
    Ok(SurfaceCurvature {
        normal,
        gaussian,
        mean,
        principal,
        directions: [d1, d2],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::{BezierPatch, NurbsSurface};

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-11 * (1.0 + b.abs())
    }

    #[test]
    fn the_sphere_has_constant_curvature() {
        let r = 1.5;
        let s = NurbsSurface::sphere(r).unwrap();
        for (u, v) in [(0.1, 0.2), (0.37, 0.5), (0.8, 0.93), (0.5, 0.25)] {
            let c = curvature(&s, u, v).unwrap();
            assert!(close(c.gaussian, 1.0 / (r * r)), "{c:?}");
            assert!(close(c.mean.abs(), 1.0 / r), "{c:?}");
            for k in c.principal {
                assert!(close(k, c.mean), "an umbilic: {c:?}");
            }
            // the normal is radial
            let p = crate::surface::ParamSurface::eval(&s, u, v);
            assert!(c.normal.cross(p).length() < 1e-12 * p.length());
        }
    }

    #[test]
    fn the_cylinder_has_zero_gaussian_curvature_and_its_principal_directions() {
        let r = 0.75;
        let s = NurbsSurface::cylinder(r, 2.0).unwrap();
        let (du, dv) = crate::surface::ParamSurface::domain(&s);
        for (x, y) in [(0.1, 0.3), (0.45, 0.6), (0.9, 0.1)] {
            let (u, v) = (du.global(x), dv.global(y));
            let c = curvature(&s, u, v).unwrap();
            assert!(c.gaussian.abs() < 1e-11, "{c:?}");
            assert!(close(c.mean.abs(), 0.5 / r), "{c:?}");
            let ks = [c.principal[0].abs(), c.principal[1].abs()];
            assert!(ks.contains(&0.0) || ks.iter().any(|k| *k < 1e-11));
            assert!(ks.iter().any(|k| close(*k, 1.0 / r)));
            // the straight direction is the axis, the bent one is around it
            let flat = if c.principal[0].abs() < c.principal[1].abs() {
                0
            } else {
                1
            };
            assert!(c.directions[flat].cross(DVec3::Z).length() < 1e-9, "{c:?}");
            assert!(c.directions[1 - flat].z.abs() < 1e-9, "{c:?}");
            assert!(c.directions[0].dot(c.directions[1]).abs() < 1e-12);
        }
    }

    #[test]
    fn the_torus_follows_its_closed_form() {
        // K = cos φ / (r (R + r cos φ)) with φ the angle around the tube,
        // which the distance of the point from the axis gives
        let (big, small) = (2.0, 0.6);
        let s = NurbsSurface::torus(big, small).unwrap();
        for (u, v) in [(0.1, 0.2), (0.4, 0.55), (0.77, 0.9), (0.5, 0.05)] {
            let c = curvature(&s, u, v).unwrap();
            let p = crate::surface::ParamSurface::eval(&s, u, v);
            let rho = (p.x * p.x + p.y * p.y).sqrt();
            let cos_phi = (rho - big) / small;
            let want = cos_phi / (small * (big + small * cos_phi));
            assert!(close(c.gaussian, want), "{} vs {want}", c.gaussian);
            let h = (big + 2.0 * small * cos_phi) / (2.0 * small * (big + small * cos_phi));
            assert!(close(c.mean.abs(), h), "{} vs {h}", c.mean);
        }
    }

    #[test]
    fn a_saddle_has_negative_gaussian_curvature_at_its_centre() {
        // z = x y over [-1, 1]²: a bilinear patch, K = −1 at the origin
        let p = BezierPatch::new(vec![
            vec![DVec3::new(-1.0, -1.0, 1.0), DVec3::new(-1.0, 1.0, -1.0)],
            vec![DVec3::new(1.0, -1.0, -1.0), DVec3::new(1.0, 1.0, 1.0)],
        ])
        .unwrap();
        let c = curvature(&p, 0.5, 0.5).unwrap();
        assert!(close(c.gaussian, -1.0), "{c:?}");
        assert!(c.mean.abs() < 1e-12);
        assert!(
            close(c.principal[0], 1.0) && close(c.principal[1], -1.0),
            "{c:?}"
        );
        // a plane has none
        let plane = BezierPatch::new(vec![
            vec![DVec3::ZERO, DVec3::Y],
            vec![DVec3::X, DVec3::new(1.0, 1.0, 0.0)],
        ])
        .unwrap();
        let c = curvature(&plane, 0.3, 0.7).unwrap();
        assert_eq!((c.gaussian, c.mean), (0.0, 0.0));
        // its forms: S_u = x, S_v = y, flat
        let f = fundamental_forms(&plane, 0.3, 0.7).unwrap();
        assert_eq!(f.first, [1.0, 0.0, 1.0]);
        assert_eq!(f.second, [0.0, 0.0, 0.0]);
        assert_eq!(f.normal, DVec3::Z);
        assert!(c.directions.iter().all(|d| d.is_normalized()));
    }

    #[test]
    fn poles_and_bad_parameters_are_refused() {
        let s = NurbsSurface::sphere(1.0).unwrap();
        let (du, dv) = crate::surface::ParamSurface::domain(&s);
        // one parameter end of the sphere is a pole
        // the sphere's two poles: both ends of one parameter
        let degenerate =
            |u: f64, v: f64| matches!(curvature(&s, u, v), Err(Error::Degenerate { .. }));
        let across_u =
            degenerate(du.start(), dv.global(0.3)) && degenerate(du.end(), dv.global(0.3));
        let across_v =
            degenerate(du.global(0.3), dv.start()) && degenerate(du.global(0.3), dv.end());
        assert!(
            across_u != across_v,
            "both poles, in one parameter: {across_u} {across_v}"
        );
        assert!(matches!(
            curvature(&s, f64::NAN, 0.5),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            curvature(&s, 0.5, f64::INFINITY),
            Err(Error::NonFinite { .. })
        ));
    }
}
