//! # casteljau
//!
//! Geometric modelling done exactly: polynomial bases and blossoms, Bézier
//! curves and splines, B-spline curves, rational curves, conics and NURBS,
//! the differential geometry of curves, and tensor-product surfaces
//! ([`surface`]: Bézier, rational Bézier, B-spline, NURBS and Gregory).
//! Trimmed surfaces (contours in the parameter domain, the parity test) and
//! tessellation (grids, a chordal tolerance, trimmed surfaces along their
//! contours) are there, hierarchical B-spline surfaces, and models of many
//! patches (the Utah teapot ships as data). Triangular Bézier patches
//! ([`triangle`]: barycentric coordinates, de Casteljau with its
//! scaffolding, blossoms, derivatives, elevation, splits, joins and
//! tessellation) are there, and the Clough–Tocher and Powell–Sabin
//! surfaces over scattered data; meshes are not part of this release yet.
//! Every
//! algorithm names its source: the lecture course on
//! geometric modelling (`lecture §n`) or the textbook chapter on Bézier
//! methods (`chapter §6.n`).
//!
//! ## A guided tour
//!
//! **Vectors.** Geometry is `f64`. Every algorithm is generic over
//! [`Vector`], implemented for `f64` (function graphs), [`glam::DVec2`],
//! [`glam::DVec3`] and [`glam::DVec4`] (homogeneous points).
//!
//! **Polynomials** ([`poly`]): [`MonomialCurve`] with Horner's scheme,
//! [`LagrangeBasis`] and [`LagrangeCurve`], the Bernstein basis on any
//! interval ([`poly::bernstein_all`]), basis-change matrices in every
//! direction, the chapter's `N_n` ([`poly::chapter_basis_matrix`]) and
//! blossoms ([`poly::blossom_monomial`], [`poly::blossom_bezier`]).
//!
//! **Bézier curves** ([`BezierCurve`]): evaluation by de Casteljau (with the
//! whole scheme on request), the Bernstein sum, Horner on the monomial form,
//! forward differences and Bernstein tables; derivatives of any order;
//! subdivision, restriction and extrapolation, reversal and affine maps;
//! degree elevation and reduction; boxes, hulls and crossings; sampling,
//! recursive subdivision and adaptive flattening; tension; function graphs.
//! [`CubicBezier`] is the fixed-size cubic (four points by value, `Copy`)
//! for code that handles many separate cubic segments.
//!
//! ```
//! use casteljau::BezierCurve;
//! use casteljau::prelude::*; // the capability traits (flatten, nearest, arclen, …)
//! use glam::DVec2;
//! let c = BezierCurve::new(vec![
//!     DVec2::new(0.0, 0.0), DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0),
//! ])?;
//! let scheme = c.de_casteljau(0.5)?;            // the scaffolding, level by level
//! let (left, right) = c.subdivide(0.5)?;         // two halves, same curve
//! let higher = c.elevate()?;                     // chapter Ex. 6.14
//! let polyline = c.flatten(1e-3)?;               // within 1e-3 of the curve
//! assert_eq!(scheme.point(), c.eval(0.5));
//! assert_eq!(left.end_point(), right.start_point());
//! assert_eq!(higher.degree(), 4);
//! assert!(polyline.len() > 4);
//! # Ok::<(), casteljau::Error>(())
//! ```
//!
//! **B-splines** ([`curve::bspline`]): [`KnotVector`] (validated knots, span
//! lookup, Greville abscissae, local support), the Cox-de Boor basis with
//! derivatives, [`BSplineCurve`] with de Boor's algorithm (its scheme on
//! request), batch evaluation, derivatives and blossoms; Boehm insertion,
//! refinement, removal within a tolerance, degree elevation; conversion to
//! and from Bézier splines; uniform subdivision (Chaikin, cubic,
//! Lane-Riesenfeld); closed curves; parametrizations, global interpolation,
//! cubic interpolation with end conditions, least squares and fitting to a
//! tolerance.
//!
//! ```
//! use casteljau::curve::bspline::{interpolate_cubic, CubicEnds};
//! use glam::DVec2;
//! let x = [0.0, 1.0, 2.5, 3.0];
//! let c = [DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 1.0), DVec2::new(4.0, 3.0)];
//! let s = interpolate_cubic(&c, &x, CubicEnds::Natural)?;
//! let r = s.insert_knot(1.7)?;                          // Boehm, the curve unchanged
//! let segments = r.to_bezier_spline()?;                  // one cubic per span
//! assert!((s.eval(2.5) - c[2]).length() < 1e-14);
//! assert_eq!(segments.len(), 4);
//! # Ok::<(), casteljau::Error>(())
//! ```
//!
//! **Rational curves and NURBS** ([`RationalBezierCurve`], [`NurbsCurve`]):
//! polynomial curves over homogeneous points ([`Projective`]) followed by
//! the projection — homogeneous and rational de Casteljau, derivatives by
//! the Leibniz rule, subdivision, elevation, weight normalization, conic
//! types; [`curve::conic`] classifies implicit conics and builds exact
//! arcs, circles, ellipses and hyperbola branches; NURBS reuse every
//! B-spline algorithm in homogeneous space.
//!
//! ```
//! use casteljau::curve::{conic::circular_arc, arclen::arc_length, frame::planar_frame};
//! use glam::DVec2;
//! let q = circular_arc(DVec2::ZERO, 2.0, 0.0, std::f64::consts::FRAC_PI_2)?;
//! assert!((q.eval(0.3).length() - 2.0).abs() < 1e-15);            // on the circle
//! assert!((planar_frame(&q, 0.3)?.curvature - 0.5).abs() < 1e-14);  // κ = 1/r
//! assert!((arc_length(&q, 0.0, 1.0, 1e-13)? - std::f64::consts::PI).abs() < 1e-13);
//! # Ok::<(), casteljau::Error>(())
//! ```
//!
//! **Kernel** ([`kernel`]): the slice algorithms the curves are made of —
//! de Casteljau, subdivision, blossoms, Horner, elevation, span lookup,
//! Cox-de Boor with derivatives, Boehm and refinement — over control
//! polygons and over the rows and columns of control nets ([`kernel::Strided`]),
//! so that surfaces apply the same code along u and along v.
//!
//! **Surfaces** ([`surface`]): [`surface::ParamSurface`] and
//! [`surface::ParamSurfaceDeriv`] are the curve traits with `(u, v)`; the
//! tensor-product [`surface::BezierPatch`] evaluates, differentiates,
//! subdivides and elevates by running the kernel on its rows and columns.
//!
//! ```
//! use casteljau::surface::{BezierPatch, ParamSurface, surface_normal};
//! use glam::DVec3;
//! // a bilinear patch over the unit square, lifted at one corner
//! let s = BezierPatch::new(vec![
//!     vec![DVec3::ZERO, DVec3::Y],
//!     vec![DVec3::X, DVec3::new(1.0, 1.0, 1.0)],
//! ])?;
//! assert_eq!(s.eval(0.5, 0.5), DVec3::new(0.5, 0.5, 0.25));
//! assert_eq!(surface_normal(&s, 0.0, 0.0)?, DVec3::Z);
//! # Ok::<(), casteljau::Error>(())
//! ```
//!
//! **Capabilities** ([`curve::traits`]): every curve type implements the
//! same small traits — [`ParamCurve`] (domain, point), [`ParamCurveDeriv`]
//! (derivatives), [`ParamCurveBezier`] (its polynomial or rational Bézier
//! pieces), [`ParamCurveArclen`], [`ParamCurveNearest`],
//! [`ParamCurveFlatten`] and [`ParamCurveBounds`] — with each algorithm
//! written once over the pieces; [`Curve`] gathers them for trait objects,
//! and [`prelude`] imports them all. The table in [`curve::traits`] lists
//! type × capability.
//!
//! ```
//! use casteljau::prelude::*;
//! use casteljau::{BSplineCurve, NurbsCurve};
//! use glam::DVec2;
//! let s = BSplineCurve::clamped_uniform(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::X * 4.0], 2)?;
//! let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
//! for curve in [&s as &dyn Curve<Point = DVec2>, &c] {
//!     let line = curve.flatten(1e-4)?;                  // adaptive, within 1e-4
//!     let n = curve.nearest(DVec2::new(2.0, 3.0), 1e-12)?; // subdivision, then Newton
//!     let len = curve.arclen(1e-12)?;
//!     let tight = curve.bounding_box()?;
//!     assert!(line.len() > 2 && n.distance >= 0.0 && len > 0.0);
//!     assert!(curve.control_box().contains(tight.max, 1e-12));
//! }
//! # Ok::<(), casteljau::Error>(())
//! ```
//!
//! **Intersections** ([`curve::intersect`]): curve–curve hits of any two
//! planar curves by Bézier clipping with fat lines, curve–line hits,
//! self-intersections; tangential contacts and coincident stretches are
//! reported as such, and the clipping steps are data on request.
//!
//! ```
//! use casteljau::curve::intersect::intersect;
//! use casteljau::{BSplineCurve, NurbsCurve};
//! use glam::DVec2;
//! let circle = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
//! let s = BSplineCurve::clamped_uniform(vec![DVec2::new(-2.0, 0.5), DVec2::new(0.0, -1.0), DVec2::new(2.0, 0.5)], 2)?;
//! let x = intersect(&s, &circle, 1e-12)?;
//! assert_eq!(x.hits.len(), 2);
//! assert!(x.hits.iter().all(|h| (h.point.length() - 1.0).abs() < 1e-13));
//! # Ok::<(), casteljau::Error>(())
//! ```
//!
//! **Differential geometry** ([`curve::arclen`], [`curve::frame`],
//! [`curve::reparam`]): arc length to a requested accuracy and its
//! inverse, arc-length sampling,
//! planar and space Frenet frames, curvature, torsion, osculating circles,
//! curvature combs, rotation-minimizing frames, G1/G2 tests and
//! constructions at joins, reparametrization and equivalence, regularity,
//! and the nearest point on a curve.
//!
//! **Piecewise curves** ([`Piecewise`]): segments of any type whose
//! intervals chain; [`BezierSpline`] and [`RationalBezierSpline`] are the
//! Bézier and rational cases. **Bézier splines**: an interval per segment, C^k tests at the joins, C^k continuation by extrapolated de
//! Casteljau, the C1 and C2 (A-frame) constructions and the C2 cubic spline
//! from de Boor points. **Interpolation** ([`curve::interpolate`]):
//! Catmull-Rom with any parameters, open or closed, and the chapter's two
//! interpolating Bézier curves.
//!
//! ## Errors
//! Every function that takes user data validates it and returns
//! [`Error`]; nothing panics on bad input, loops forever or returns NaN
//! silently. Infallible evaluators (`eval`) document what a non-finite
//! parameter gives; their `_checked` siblings return errors.
//!
//! ## Features
//! `std` (default), `libm` (no_std maths), `serde` (the curve types, knot
//! vectors, intervals, matrices, boxes, and the results of nearest-point,
//! frame and continuity queries; curves, knot vectors and matrices are
//! validated when read), `parallel` (rayon for batch work).
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("casteljau needs the `std` or the `libm` feature for float maths");

extern crate alloc;

pub mod curve;
mod error;
mod interval;
pub mod kernel;
mod linalg;
mod math;
pub mod mesh;
mod parallel;
pub mod poly;
pub mod raytrace;
pub mod surface;
pub mod triangle;
mod vector;

pub use curve::bezier::{BezierCurve, CubicBezier};
pub use curve::bezier_spline::BezierSpline;
pub use curve::bspline::{BSplineCurve, KnotVector};
pub use curve::nurbs::NurbsCurve;
pub use curve::rational::RationalBezierCurve;
pub use curve::rational_spline::RationalBezierSpline;
pub use curve::{
    BezierPiece, Curve, ParamCurve, ParamCurveArclen, ParamCurveBezier, ParamCurveBounds,
    ParamCurveDeriv, ParamCurveFlatten, ParamCurveNearest, ParamCurveSplit, Piecewise,
};
pub use error::{Error, KnotError, MeshError, Result};
pub use glam;
pub use interval::Interval;
pub use linalg::{Eigenvalue, MAX_MATRIX_SIDE, Matrix};
pub use poly::{LagrangeBasis, LagrangeCurve, MonomialCurve};
pub use vector::{Projective, Vector};

// The README's example runs as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;

/// The capability traits of curves, and the ray intersection of
/// surfaces, for `use casteljau::prelude::*;`.
pub mod prelude {
    pub use crate::curve::{
        Curve, ParamCurve, ParamCurveArclen, ParamCurveBezier, ParamCurveBounds, ParamCurveDeriv,
        ParamCurveFlatten, ParamCurveNearest, ParamCurveSplit,
    };
    pub use crate::raytrace::RayIntersect;
}
