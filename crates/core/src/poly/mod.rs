//! Polynomial bases and polar forms (lecture ch. 2; chapter §6.1-6.2, §6.7).
//!
//! - [`MonomialCurve`]: the monomial form with Horner's scheme.
//! - [`LagrangeBasis`], [`LagrangeCurve`]: Lagrange basis and interpolation.
//! - [`bernstein`], [`bernstein_all`], [`bernstein_deriv_all`]: the Bernstein basis on any interval.
//! - Basis-change matrices between the three forms, and the chapter's `N_n`.
//! - Blossoms from monomial coefficients and from Bézier points.

mod basis_change;
mod bernstein;
mod binomial;
mod blossom;
mod lagrange;
mod monomial;

pub use basis_change::{
    MAX_BASIS_CHANGE_WORK, bernstein_to_lagrange, bernstein_to_monomial, chapter_basis_matrix,
    lagrange_to_bernstein, lagrange_to_monomial, monomial_to_bernstein, monomial_to_lagrange,
};
pub(crate) use bernstein::{
    ProductRows, bernstein_all_unchecked, bernstein_product, bernstein_product_rows,
    bernstein_with_deriv_unchecked,
};
pub use bernstein::{bernstein, bernstein_all, bernstein_deriv_all, bernstein_on};
pub use binomial::{binomial, binomial_exact, binomial_u64, pascal_row};
pub use blossom::{blossom_bezier, blossom_monomial};
pub use lagrange::{LagrangeBasis, LagrangeCurve};
pub use monomial::MonomialCurve;
