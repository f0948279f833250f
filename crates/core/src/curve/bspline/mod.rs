//! B-spline curves (lecture ch. 4): knot vectors, the Cox-de Boor basis,
//! de Boor evaluation, knot insertion and removal, degree elevation,
//! conversion to and from Bézier splines, uniform subdivision,
//! interpolation and least-squares approximation.

mod basis;
mod convert;
mod curve;
mod design;
mod element;
mod fit;
mod interp;
mod knots;
mod parametrize;
mod refine;
mod split;
mod subdivide;

pub(crate) use curve::SpanCache;
pub use curve::{BSplineCurve, DeBoorScheme, MAX_PIECE_TABLE, MAX_PIECE_TABLE_WORK};
pub use design::{DesignMatrix, MAX_DESIGN_ENTRIES};
pub use element::BasisElement;
pub use fit::{
    CubicEnds, Fit, MAX_INTERPOLATION_WORK, fit_least_squares, fit_to_tolerance, interpolate,
    interpolate_cubic,
};
pub use interp::{interpolate_not_a_knot, interpolate_periodic, not_a_knot_knots, periodic_knots};
pub use knots::{KnotVector, MAX_KNOTS};
pub use parametrize::{Parametrization, check_schoenberg_whitney, knots_by_averaging, parametrize};
pub use refine::{BoehmInsertion, KnotRemoval};
pub use subdivide::{chaikin, cubic_subdivision, lane_riesenfeld};
