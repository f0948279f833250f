//! Curves: Bézier curves, Bézier splines, interpolating curves, B-splines,
//! rational curves and NURBS, their differential geometry, and the
//! capability traits that every curve type implements (see [`traits`]).

pub mod arclen;
pub mod bezier;
pub mod bezier_spline;
pub mod bounds;
pub mod bspline;
pub mod conic;
pub mod flatten;
pub mod flatten_geometric;
pub mod frame;
pub mod interpolate;
pub mod intersect;
pub mod nearest;
pub mod nurbs;
mod piece;
mod piecewise;
pub mod rational;
pub mod rational_spline;
pub mod reparam;
pub mod traits;

pub use nearest::Nearest;

/// The most samples the sampling functions make (2^24): uniform samples,
/// arc-length samples, curvature combs. More is refused with
/// [`crate::Error::TooLarge`] before anything is allocated.
pub const MAX_SAMPLES: usize = 1 << 24;

/// The most chords adaptive flattening places on one Bézier piece (2^22):
/// a tolerance that would need more (about `1e-13` of the piece's size for
/// a cubic) is refused with [`crate::Error::ToleranceTooSmall`] before the
/// work, so that one call's time and memory stay bounded.
pub const MAX_FLATTEN_CHORDS: usize = 1 << 22;

/// [`crate::Error::TooLarge`] above [`MAX_SAMPLES`].
pub(crate) fn check_samples(count: usize) -> crate::Result<()> {
    if count > MAX_SAMPLES {
        return Err(crate::Error::TooLarge {
            what: "samples",
            requested: count,
        });
    }
    Ok(())
}

/// [`check_samples`] for samples that include both ends: at least two.
pub(crate) fn check_sample_count(count: usize) -> crate::Result<()> {
    if count < 2 {
        return Err(crate::Error::TooShort {
            what: "samples",
            needed: 2,
            got: count,
        });
    }
    check_samples(count)
}
pub use piece::BezierPiece;
pub use piecewise::Piecewise;
pub use traits::{
    Curve, ParamCurve, ParamCurveArclen, ParamCurveBezier, ParamCurveBounds, ParamCurveDeriv,
    ParamCurveFlatten, ParamCurveNearest, ParamCurveSplit,
};
