//! Curves: Bézier curves, Bézier splines, interpolating curves and B-splines.

pub mod bezier;
pub mod bezier_spline;
pub mod bspline;
pub mod conic;
pub mod frame;
pub mod interpolate;
pub mod nurbs;
pub mod rational;
pub mod rational_spline;
pub mod reparam;
mod traits;

pub use traits::{ParamCurve, ParamCurveDeriv};
