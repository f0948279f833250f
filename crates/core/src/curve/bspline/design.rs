//! The collocation (design) matrix of a knot vector with derivative rows,
//! in band form (scipy's `BSpline.design_matrix`, and its derivatives).

use alloc::vec::Vec;

use super::knots::KnotVector;
use crate::error::{Error, Result};
use crate::kernel::basis_derivs_on_span;
use crate::linalg::Matrix;
use crate::vector::check_scalar;

/// The design matrix `A^(d)_{ri} = (N_i^n)^(d)(x_r)` for the orders
/// `d = 0..=order` (lecture eq. 4.16 and its derivatives, eq. 4.3), stored
/// as bands: row `r` has its `n + 1` non-zero columns from
/// [`DesignMatrix::first_column`] on.
///
/// ```
/// use casteljau::KnotVector;
/// let t = KnotVector::clamped(5, 2, 0.0, 3.0)?;
/// let a = t.design_matrix_derivs(&[0.0, 1.5, 3.0], 2)?;
/// assert_eq!((a.rows(), a.cols()), (3, 5));
/// assert_eq!(a.first_column(1), 1);
/// assert_eq!(a.band(1, 0), &[0.125, 0.75, 0.125]);
/// let n1 = a.dense(1)?; // rows of N'
/// assert!(n1.row(1).iter().sum::<f64>().abs() < 1e-15); // Σ N_i' = 0
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DesignMatrix {
    cols: usize,
    degree: usize,
    order: usize,
    first: Vec<usize>,
    values: Vec<f64>,
}

impl DesignMatrix {
    /// The number of rows (parameters).
    pub fn rows(&self) -> usize {
        self.first.len()
    }

    /// The number of columns (basis functions).
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// The highest derivative order stored.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The first non-zero column of row `r` (`0` past the last row).
    pub fn first_column(&self, r: usize) -> usize {
        self.first.get(r).copied().unwrap_or(0)
    }

    /// The `n + 1` values `(N_{c}^n)^(d)(x_r)` for `c` from
    /// [`DesignMatrix::first_column`] on (empty for `r` or `d` out of range).
    pub fn band(&self, r: usize, d: usize) -> &[f64] {
        let w = self.degree + 1;
        if r >= self.rows() || d > self.order {
            return &[];
        }
        let at = (r * (self.order + 1) + d) * w;
        &self.values[at..at + w]
    }

    /// Entry `(r, c)` of the order-`d` matrix (0 outside the band or the matrix).
    pub fn get(&self, r: usize, c: usize, d: usize) -> f64 {
        let f = self.first_column(r);
        match c.checked_sub(f) {
            Some(q) => self.band(r, d).get(q).copied().unwrap_or(0.0),
            None => 0.0,
        }
    }

    /// The order-`d` matrix, dense.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] for `d` above the stored order;
    /// [`Error::TooLarge`].
    pub fn dense(&self, d: usize) -> Result<Matrix> {
        if d > self.order {
            return Err(Error::ParameterOutOfRange {
                what: "derivative order",
                value: d as f64,
            });
        }
        let mut a = Matrix::try_zeros(self.rows(), self.cols)?;
        for r in 0..self.rows() {
            let f = self.first[r];
            for (q, v) in self.band(r, d).iter().enumerate() {
                a.set(r, f + q, *v);
            }
        }
        Ok(a)
    }
}

/// The most entries a [`DesignMatrix`] holds, `(order + 1)(n + 1)` per
/// parameter (2^26, half a gigabyte).
pub const MAX_DESIGN_ENTRIES: usize = 1 << 26;

impl KnotVector {
    /// The design matrix and its derivative rows up to `order` at the
    /// parameters `x` (each in the domain), in band form. O(#x · order · n²).
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] outside the
    /// domain; [`Error::TooLarge`] beyond [`MAX_DESIGN_ENTRIES`], for a
    /// degree whose derivative table exceeds
    /// [`MAX_BASIS_TABLE`](crate::kernel::MAX_BASIS_TABLE), or beyond
    /// [`MAX_BASIS_WORK`](crate::kernel::MAX_BASIS_WORK) steps in all.
    pub fn design_matrix_derivs(&self, x: &[f64], order: usize) -> Result<DesignMatrix> {
        let n = self.degree();
        crate::kernel::check_basis_degree(n)?;
        crate::kernel::check_basis_work(n, order, x.len())?;
        let w = n + 1;
        let per_row =
            order
                .checked_add(1)
                .and_then(|o| o.checked_mul(w))
                .ok_or(Error::TooLarge {
                    what: "design matrix",
                    requested: usize::MAX,
                })?;
        let len = per_row.checked_mul(x.len()).ok_or(Error::TooLarge {
            what: "design matrix",
            requested: usize::MAX,
        })?;
        if len > MAX_DESIGN_ENTRIES {
            return Err(Error::TooLarge {
                what: "design matrix",
                requested: len,
            });
        }
        let mut values = crate::vector::try_vec("design matrix", len, 0.0)?;
        let mut first = Vec::with_capacity(x.len());
        for (r, &u) in x.iter().enumerate() {
            check_scalar("parameter", u)?;
            let j = self.span(u)?;
            basis_derivs_on_span(
                self.knots(),
                n,
                j,
                u,
                order,
                &mut values[r * per_row..(r + 1) * per_row],
            );
            first.push(j - n);
        }
        Ok(DesignMatrix {
            cols: self.control_count(),
            degree: n,
            order,
            first,
            values,
        })
    }
}
