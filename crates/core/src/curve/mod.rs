//! Curves: Bézier curves, Bézier splines and interpolating curves.

pub mod bezier;
pub mod bezier_spline;
pub mod interpolate;
mod traits;

pub use traits::{ParamCurve, ParamCurveDeriv};
