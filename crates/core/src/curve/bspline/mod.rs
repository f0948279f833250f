//! B-spline curves (lecture ch. 4): knot vectors, the Cox-de Boor basis,
//! de Boor evaluation, knot insertion and removal, degree elevation,
//! conversion to and from Bézier splines, uniform subdivision,
//! interpolation and least-squares approximation.

mod basis;
mod convert;
mod curve;
mod knots;
mod refine;
mod subdivide;

pub use curve::{BSplineCurve, DeBoorScheme};
pub use knots::KnotVector;
pub use refine::{BoehmInsertion, KnotRemoval};
pub use subdivide::{chaikin, cubic_subdivision, lane_riesenfeld};
