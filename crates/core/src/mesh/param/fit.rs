//! A B-spline surface fitted to a parametrized mesh (beyond the text: the
//! parametrization of lecture §10.3 gives the parameters of the
//! least-squares surface fit of lecture §7.6).

use alloc::vec::Vec;
use glam::DVec3;

use super::Parametrization;
use crate::curve::bspline::KnotVector;
use crate::error::{Error, Result};
use crate::mesh::HalfEdgeMesh;
use crate::surface::BSplineSurface;

/// A surface fitted to a mesh, with its error.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceFit {
    /// The surface.
    pub surface: BSplineSurface<DVec3>,
    /// The largest distance `‖S(u_i, v_i) − p_i‖` over the vertices.
    pub max_error: f64,
    /// The root-mean-square distance.
    pub rms_error: f64,
}

/// The least-squares B-spline surface of degree `degree` in `u` and `v`
/// through the vertices of `mesh` at the parameters of `param` (which
/// must fill the unit square: a [`super::BorderMap::Polygon`] with four
/// corners), on uniform clamped knots refined (the spans doubled) until
/// every vertex is within `tol` or the data no longer determine the
/// control points. `O(V (N M)²)` per attempt.
///
/// # Errors
/// [`Error::InvalidTolerance`]; [`Error::InvalidDegree`] for degree 0 or
/// above 5; [`Error::LengthMismatch`] for a parametrization of another
/// mesh; [`Error::ToleranceNotMet`] with the best error reached when the
/// refinement stops first; as [`BSplineSurface::fit_scattered`].
pub fn fit_surface(
    mesh: &HalfEdgeMesh,
    param: &Parametrization,
    degree: usize,
    tol: f64,
) -> Result<SurfaceFit> {
    crate::vector::check_tolerance(tol)?;
    if degree == 0 || degree > 5 {
        return Err(Error::InvalidDegree {
            degree,
            requested: degree,
        });
    }
    if param.uv.len() != mesh.vertex_count() {
        return Err(Error::LengthMismatch {
            what: "parameters (one per vertex)",
            expected: mesh.vertex_count(),
            got: param.uv.len(),
        });
    }
    let data: Vec<(f64, f64, DVec3)> = param
        .uv
        .iter()
        .zip(mesh.positions())
        .map(|(t, p)| (t.x.clamp(0.0, 1.0), t.y.clamp(0.0, 1.0), *p))
        .collect();
    let mut best: Option<SurfaceFit> = None;
    let mut spans = 1;
    loop {
        let k = KnotVector::clamped(degree + spans, degree, 0.0, 1.0)?;
        let surface = match BSplineSurface::fit_scattered(&data, k.clone(), k) {
            Ok(s) => s,
            // the data leave control points free, or the system is too
            // large: the refinement ends
            Err(Error::Singular { .. } | Error::TooLarge { .. }) if best.is_some() => break,
            Err(e) => return Err(e),
        };
        let (mut max, mut sum) = (0.0f64, 0.0);
        for (u, v, p) in &data {
            let d = (surface.eval(*u, *v) - *p).length();
            max = max.max(d);
            sum += d * d;
        }
        let fit = SurfaceFit {
            surface,
            max_error: max,
            rms_error: crate::math::sqrt(sum / data.len() as f64),
        };
        let done = fit.max_error <= tol;
        if best.as_ref().is_none_or(|b| fit.max_error < b.max_error) {
            best = Some(fit);
        }
        if done {
            break;
        }
        spans *= 2;
    }
    let best = best.expect("one fit at least");
    if best.max_error > tol {
        return Err(Error::ToleranceNotMet {
            achieved: best.max_error,
        });
    }
    Ok(best)
}
