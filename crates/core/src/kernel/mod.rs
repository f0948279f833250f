//! The kernel: slice algorithms over control polygons and over the rows
//! and columns of control nets ([`Lane`], [`Strided`]). Curves call them on
//! their points; a tensor-product surface calls the same functions along u
//! on every row and along v on every column, so that a surface algorithm is
//! a curve algorithm applied twice, not a copy; rational objects call them
//! on homogeneous points.
//!
//! - Bézier: [`de_casteljau`], [`subdivide`], [`blossom`], [`horner`], [`elevate`];
//! - B-spline: [`find_span`], [`basis_funs`], [`basis_derivs`], [`boehm`], [`refine`].
//!
//! ```
//! use casteljau::kernel::{de_casteljau, Strided};
//! use glam::DVec3;
//! // a bilinear patch as a 2 × 2 net: along u on each column, then along v
//! let net = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 1.0)];
//! let (u, v) = (0.25, 0.5);
//! let col0 = de_casteljau(&Strided::column(&net, 2, 0)?, u)?;
//! let col1 = de_casteljau(&Strided::column(&net, 2, 1)?, u)?;
//! let p = de_casteljau(&[col0, col1][..], v)?;
//! assert_eq!(p, DVec3::new(0.5, 0.25, 0.125));
//! # Ok::<(), casteljau::Error>(())
//! ```

mod bezier;
mod bspline;
mod lane;
mod scratch;

pub(crate) use bezier::{
    bernstein_horner, binomial_scaled, cubic_bernstein, de_casteljau_in_place, deriv_in_place,
    difference_in_place, elevate_points, power_cubic, power_cubic_deriv, power_cubic_deriv2,
    power_of_cubic, split_points, with_scratch,
};
pub use bezier::{blossom, de_casteljau, elevate, horner, subdivide};
pub use bspline::{
    MAX_BASIS_TABLE, MAX_BASIS_WORK, basis_derivs, basis_funs, boehm, find_span, refine,
};
pub(crate) use bspline::{basis_derivs_on_span, basis_on_span, boehm_ratio, refine_points};
pub(crate) use bspline::{check_basis_degree, check_basis_work};
pub use lane::{Lane, LaneMut, Strided, StridedMut};
pub(crate) use scratch::{with_gathered, with_zeroed};
