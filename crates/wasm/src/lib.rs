//! casteljau in the browser: the editor (module `web`, built for wasm32)
//! and a small flat-array API over the core (coordinates as
//! `[x0, y0, x1, y1, …]`), which the `web` module exports to JavaScript
//! (`flattenBezier2d`).

#[cfg(target_arch = "wasm32")]
pub mod web;

use casteljau::glam::DVec2;
use casteljau::prelude::*;
use casteljau::{BezierCurve, Error};

fn points_of(coords: &[f64]) -> Result<Vec<DVec2>, Error> {
    if !coords.len().is_multiple_of(2) {
        return Err(Error::LengthMismatch {
            what: "flat 2-D coordinates",
            expected: coords.len() + 1,
            got: coords.len(),
        });
    }
    Ok(coords
        .chunks_exact(2)
        .map(|c| DVec2::new(c[0], c[1]))
        .collect())
}

/// Flattens the planar Bézier curve with control points `coords` to a
/// polyline within `tol`, returned as flat coordinates.
///
/// ```
/// let line = casteljau_wasm::flatten_bezier_2d(&[0.0, 0.0, 1.0, 2.0, 2.0, 0.0], 1e-3)?;
/// assert_eq!(&line[..2], &[0.0, 0.0]);
/// assert_eq!(&line[line.len() - 2..], &[2.0, 0.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] for an odd number of coordinates, and the
/// errors of [`BezierCurve::new`] and [`ParamCurveFlatten::flatten`].
pub fn flatten_bezier_2d(coords: &[f64], tol: f64) -> Result<Vec<f64>, Error> {
    let curve = BezierCurve::new(points_of(coords)?)?;
    Ok(curve
        .flatten(tol)?
        .into_iter()
        .flat_map(|p| [p.x, p.y])
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_coordinates_and_bad_tolerances_are_errors() {
        assert!(matches!(
            flatten_bezier_2d(&[0.0, 0.0, 1.0], 1e-3),
            Err(Error::LengthMismatch { .. })
        ));
        assert!(matches!(
            flatten_bezier_2d(&[], 1e-3),
            Err(Error::TooShort { got: 0, .. })
        ));
        assert!(matches!(
            flatten_bezier_2d(&[0.0, 0.0, 1.0, 1.0], 0.0),
            Err(Error::InvalidTolerance { .. })
        ));
    }
}
