//! Edits shared by the kinds with knots (B-splines in the plane and in
//! space, NURBS): moving a knot, clamped knots for a new degree, the
//! midpoints of the spans, and the wording of a refused removal.

use casteljau::{Error, KnotVector};

use crate::document::kind::Refused;

/// The removal tolerance to offer for a knot whose removal moves the curve
/// by `achieved`: that bound rounded up to two significant digits.
pub fn removal_tolerance_for(achieved: f64) -> f64 {
    if !(achieved > 0.0 && achieved.is_finite()) {
        return achieved.max(0.0);
    }
    let scale = 10f64.powi(achieved.log10().floor() as i32 - 1);
    let t = (achieved / scale).ceil() * scale;
    // rounding in the scale must not land below the bound
    if t < achieved { t * (1.0 + 1e-12) } else { t }
}

/// A removal's refusal in words: a tolerance not met says which one would
/// remove the knot.
pub(crate) fn removal_refused(e: Error, knot: f64, tol: f64) -> Refused {
    match e {
        Error::ToleranceNotMet { achieved } => Refused(format!(
            "removing the knot {knot:.4} moves the curve by up to {achieved:.2e}, \
             more than the removal tolerance {tol:.2e}; a tolerance of {:.2e} removes it",
            removal_tolerance_for(achieved)
        )),
        e => e.into(),
    }
}

/// `k` with knot `index` moved to `to`.
pub(crate) fn moved(k: &KnotVector, index: usize, to: f64) -> Result<KnotVector, Refused> {
    let mut t = k.knots().to_vec();
    let slot = t
        .get_mut(index)
        .ok_or_else(|| Refused(format!("there is no knot {index}")))?;
    *slot = to;
    KnotVector::new(t, k.degree()).map_err(|e| match e {
        Error::Knots(casteljau::KnotError::Decreasing { .. }) => {
            Refused("a knot cannot pass its neighbours".into())
        }
        Error::Knots(casteljau::KnotError::MultiplicityTooHigh { max, .. }) => {
            Refused(format!("a knot may appear at most {max} times there"))
        }
        e => e.into(),
    })
}

/// Clamped uniform knots of degree `d` for `m` control points.
pub(crate) fn clamped(m: usize, d: usize) -> Result<KnotVector, Refused> {
    if d == 0 || d >= m {
        return Err(Refused(format!(
            "the degree must be between 1 and {} for {m} control points",
            m.saturating_sub(1)
        )));
    }
    Ok(KnotVector::clamped(m, d, 0.0, (m - d) as f64)?)
}

/// The midpoints of the non-empty spans of `k` inside its domain.
pub(crate) fn midpoints(k: &KnotVector) -> Vec<f64> {
    let d = k.domain();
    k.distinct()
        .windows(2)
        .map(|w| 0.5 * (w[0].0 + w[1].0))
        .filter(|m| *m > d.start() && *m < d.end())
        .collect()
}

/// The knot edits every kind with knots has in common, as [`ObjectKind`]
/// methods over the curve in field `$curve` (a B-spline or NURBS curve of
/// the core, which name these operations alike).
///
/// [`ObjectKind`]: crate::document::kind::ObjectKind
macro_rules! knot_edits {
    ($curve:ident) => {
        fn knots(&self) -> Option<&casteljau::KnotVector> {
            Some(self.$curve.knots())
        }

        fn degree(&self) -> usize {
            self.$curve.degree()
        }

        fn removal_bound(&self, dir: casteljau::surface::Direction, knot: f64) -> Option<f64> {
            crate::document::kind::curve_parameter(dir).ok()?;
            Some(self.$curve.remove_knot(knot, f64::MAX).ok()?.error)
        }

        fn insert_knot(
            &mut self,
            dir: casteljau::surface::Direction,
            knot: f64,
        ) -> Result<(), Refused> {
            crate::document::kind::curve_parameter(dir)?;
            self.$curve = self.$curve.insert_knot(knot)?;
            Ok(())
        }

        fn remove_knot(
            &mut self,
            dir: casteljau::surface::Direction,
            knot: f64,
            tol: f64,
        ) -> Result<(), Refused> {
            crate::document::kind::curve_parameter(dir)?;
            let removed = self
                .$curve
                .remove_knot(knot, tol)
                .map_err(|e| super::knots::removal_refused(e, knot, tol))?;
            self.$curve = removed.curve;
            Ok(())
        }

        fn refine_midpoints(&mut self) -> Result<(), Refused> {
            self.$curve = self
                .$curve
                .refine(&super::knots::midpoints(self.$curve.knots()))?;
            Ok(())
        }

        fn elevate(&mut self) -> Result<(), Refused> {
            self.$curve = self.$curve.elevate()?;
            Ok(())
        }
    };
}

pub(crate) use knot_edits;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_offered_removal_tolerance_covers_the_bound_in_two_digits() {
        for (bound, want) in [
            (1.234e-3, 1.3e-3),
            (9.91e-7, 1.0e-6),
            (5.0, 5.0),
            (0.0, 0.0),
        ] {
            let t = removal_tolerance_for(bound);
            assert!(t >= bound, "{bound}: {t}");
            assert!(
                (t - want).abs() <= 1e-12 * want.max(1.0),
                "{bound}: {t} vs {want}"
            );
        }
    }

    #[test]
    fn knots_move_between_neighbours_only() {
        let k = KnotVector::clamped(6, 3, 0.0, 3.0).unwrap();
        assert_eq!(moved(&k, 4, 1.5).unwrap().knots()[4], 1.5);
        assert!(moved(&k, 4, 2.5).is_err());
        assert!(moved(&k, 40, 1.0).is_err());
        assert!(clamped(4, 4).is_err() && clamped(4, 0).is_err());
        assert_eq!(midpoints(&k), vec![0.5, 1.5, 2.5]);
    }
}
