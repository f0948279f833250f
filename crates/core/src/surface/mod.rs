//! Surfaces (lecture ch. 7; chapter §6.16-6.26): the capability traits
//! ([`ParamSurface`], [`ParamSurfaceDeriv`], [`surface_normal`]) and the
//! tensor-product Bézier patch ([`BezierPatch`]), whose algorithms are the
//! curve kernel applied along `u` and along `v`, and the rational patch
//! ([`RationalBezierPatch`]: the same on homogeneous points, with the exact
//! surfaces of revolution); the curvature of a surface in space
//! ([`curvature()`]: Gaussian, mean and principal curvatures from the
//! fundamental forms).
//!
//! | type | [`ParamSurface`] (domain, point, grid) | [`ParamSurfaceDeriv`] (partials of every order) | [`surface_normal`] (3D) |
//! |---|---|---|---|
//! | [`BezierPatch`] | Y | Y | Y |
//! | [`RationalBezierPatch`] | Y | Y | Y |
//! | [`BSplineSurface`] | Y | Y | Y |
//! | [`NurbsSurface`] | Y | Y | Y |
//! | [`GregoryPatch`] | Y | Y | Y |
//! | [`bspline::hierarchical::HierarchicalSurface`] | Y | Y | Y |
//! | [`TrimmedSurface`] (as its surface; [`TrimmedSurface::contains`] trims) | Y | Y | Y |

pub mod bezier;
pub mod bspline;
pub mod curvature;
pub mod gregory;
pub mod model;
pub mod nurbs;
pub mod rational;
pub mod tessellate;
pub mod traits;
pub mod trim;

pub use bezier::BezierPatch;
pub use bezier::ops::Direction;
pub use bspline::BSplineSurface;
pub use curvature::{FundamentalForms, SurfaceCurvature, curvature, fundamental_forms};
pub use gregory::GregoryPatch;
pub use nurbs::NurbsSurface;
pub use rational::RationalBezierPatch;
pub use traits::{ParamSurface, ParamSurfaceDeriv, surface_normal};
pub use trim::{Contour, TrimmedSurface};
