//! Small dense solvers for the systems of the texts
//! (degree reduction, interpolation), and the eigenvalues of small
//! matrices ([`eigen`]). Right-hand sides may be any [`Vector`].

mod eigen;
pub use eigen::Eigenvalue;

use alloc::vec::Vec;

use crate::error::{Error, Result};
use crate::math::sqrt;
use crate::vector::Vector;

/// A dense row-major matrix of `f64`.
///
/// Basis changes (lecture §2.2.4, Thm. 2.4) and the chapter's `N_n`
/// (chapter §6.2, eq. 6.10) are returned as `Matrix` values.
///
/// ```
/// use casteljau::Matrix;
/// let m = Matrix::from_rows(2, 2, vec![1.0, 2.0, 3.0, 4.0])?;
/// assert_eq!(m.get(1, 0), 3.0);
/// assert_eq!(m.apply(&[1.0, 1.0])?, vec![3.0, 7.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "MatrixData", into = "MatrixData"))]
pub struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

/// The serialized form of a [`Matrix`], validated by [`Matrix::from_rows`] when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct MatrixData {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

#[cfg(feature = "serde")]
impl TryFrom<MatrixData> for Matrix {
    type Error = Error;
    fn try_from(m: MatrixData) -> Result<Self> {
        Matrix::from_rows(m.rows, m.cols, m.data)
    }
}

#[cfg(feature = "serde")]
impl From<Matrix> for MatrixData {
    fn from(m: Matrix) -> Self {
        MatrixData {
            rows: m.rows,
            cols: m.cols,
            data: m.data,
        }
    }
}

/// The most rows or columns a [`Matrix`] may have (2^24): a matrix of no
/// entries may not stand for a product of millions of results.
pub const MAX_MATRIX_SIDE: usize = 1 << 24;

/// [`Error::TooLarge`] for a side past [`MAX_MATRIX_SIDE`] or a product of
/// sides that overflows; the number of entries otherwise.
fn check_sides(rows: usize, cols: usize) -> Result<usize> {
    let too_large = |requested| Error::TooLarge {
        what: "matrix side (at most MAX_MATRIX_SIDE)",
        requested,
    };
    if rows > MAX_MATRIX_SIDE || cols > MAX_MATRIX_SIDE {
        return Err(too_large(rows.max(cols)));
    }
    rows.checked_mul(cols).ok_or(too_large(usize::MAX))
}

impl Matrix {
    /// A `rows × cols` matrix of zeros (for sizes the crate has checked).
    pub(crate) fn zeros(rows: usize, cols: usize) -> Self {
        Matrix {
            rows,
            cols,
            data: alloc::vec![0.0; rows * cols],
        }
    }

    /// A `rows × cols` matrix of zeros, or [`Error::TooLarge`].
    pub(crate) fn try_zeros(rows: usize, cols: usize) -> Result<Self> {
        let n = check_sides(rows, cols)?;
        Ok(Matrix {
            rows,
            cols,
            data: crate::vector::try_vec("matrix", n, 0.0)?,
        })
    }

    /// The `n × n` identity.
    ///
    /// # Errors
    /// [`Error::TooLarge`] if `n²` entries cannot be allocated.
    pub fn identity(n: usize) -> Result<Self> {
        let mut m = Matrix::try_zeros(n, n)?;
        for i in 0..n {
            m.set(i, i, 1.0);
        }
        Ok(m)
    }

    /// A matrix from its entries in row-major order.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `data.len() != rows·cols`;
    /// [`Error::TooLarge`] for more than [`MAX_MATRIX_SIDE`] rows or
    /// columns, or if `rows·cols` overflows;
    /// [`Error::NonFinite`] for a NaN or infinite entry.
    pub fn from_rows(rows: usize, cols: usize, data: Vec<f64>) -> Result<Self> {
        let expected = check_sides(rows, cols)?;
        if data.len() != expected {
            return Err(Error::LengthMismatch {
                what: "matrix entries",
                expected,
                got: data.len(),
            });
        }
        crate::vector::check_scalars("matrix entries", &data)?;
        Ok(Matrix { rows, cols, data })
    }

    /// The number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Entry `(r, c)`; 0 outside the matrix.
    pub fn get(&self, r: usize, c: usize) -> f64 {
        if r < self.rows && c < self.cols {
            self.data[r * self.cols + c]
        } else {
            0.0
        }
    }

    pub(crate) fn set(&mut self, r: usize, c: usize, v: f64) {
        self.data[r * self.cols + c] = v;
    }

    /// Row `r` as a slice (empty outside the matrix).
    pub fn row(&self, r: usize) -> &[f64] {
        if r < self.rows {
            &self.data[r * self.cols..(r + 1) * self.cols]
        } else {
            &[]
        }
    }

    /// The entries in row-major order.
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// The transpose.
    pub fn transpose(&self) -> Matrix {
        let mut t = Matrix::zeros(self.cols, self.rows);
        for r in 0..self.rows {
            for c in 0..self.cols {
                t.set(c, r, self.get(r, c));
            }
        }
        t
    }

    /// The product `self · other`.
    ///
    /// ```
    /// use casteljau::Matrix;
    /// let m = Matrix::from_rows(2, 2, vec![2.0, 1.0, 1.0, 3.0])?;
    /// assert_eq!(m.mul(&Matrix::identity(2)?)?, m);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the inner dimensions differ.
    pub fn mul(&self, other: &Matrix) -> Result<Matrix> {
        if self.cols != other.rows {
            return Err(Error::LengthMismatch {
                what: "matrix product",
                expected: self.cols,
                got: other.rows,
            });
        }
        let mut p = Matrix::try_zeros(self.rows, other.cols)?;
        for r in 0..self.rows {
            for k in 0..self.cols {
                let a = self.get(r, k);
                if a != 0.0 {
                    for c in 0..other.cols {
                        p.data[r * other.cols + c] += a * other.get(k, c);
                    }
                }
            }
        }
        Ok(p)
    }

    /// `self · x` for a column `x` of vectors (coefficients of a curve).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `x.len() != cols`; [`Error::TooLarge`]
    /// if the `rows` results cannot be allocated.
    pub fn apply<V: Vector>(&self, x: &[V]) -> Result<Vec<V>> {
        if x.len() != self.cols {
            return Err(Error::LengthMismatch {
                what: "matrix times vector",
                expected: self.cols,
                got: x.len(),
            });
        }
        let mut out = Vec::new();
        out.try_reserve_exact(self.rows)
            .map_err(|_| Error::TooLarge {
                what: "matrix times vector",
                requested: self.rows,
            })?;
        out.extend((0..self.rows).map(|r| {
            self.row(r)
                .iter()
                .zip(x)
                .fold(V::zero(), |acc, (a, v)| acc + *v * *a)
        }));
        Ok(out)
    }

    /// Solves `self · X = B` for a column `B` of vectors by Gaussian
    /// elimination with partial pivoting. Cost O(n³).
    ///
    /// ```
    /// use casteljau::Matrix;
    /// let m = Matrix::from_rows(2, 2, vec![2.0, 1.0, 1.0, 3.0])?;
    /// assert_eq!(m.solve(&[3.0, 4.0])?, vec![1.0, 1.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the matrix is not square or `b` has the
    /// wrong length; [`Error::Singular`] if a pivot vanishes relative to the
    /// size of the matrix's entries.
    pub fn solve<V: Vector>(&self, b: &[V]) -> Result<Vec<V>> {
        if self.rows != self.cols {
            return Err(Error::LengthMismatch {
                what: "square matrix",
                expected: self.rows,
                got: self.cols,
            });
        }
        if b.len() != self.rows {
            return Err(Error::LengthMismatch {
                what: "right-hand side",
                expected: self.rows,
                got: b.len(),
            });
        }
        let mut a = self.data.clone();
        let mut x = b.to_vec();
        lu_solve_in_place(&mut a, self.rows, &mut x)?;
        Ok(x)
    }

    /// The inverse, by one elimination with partial pivoting applied to
    /// the identity: O(n³).
    ///
    /// ```
    /// use casteljau::Matrix;
    /// let m = Matrix::from_rows(2, 2, vec![2.0, 1.0, 1.0, 3.0])?;
    /// let inv = m.inverse()?;
    /// assert!((inv.get(0, 0) - 0.6).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the matrix is not square;
    /// [`Error::Singular`] as [`Matrix::solve`]; [`Error::NumericOverflow`]
    /// if an entry of the inverse overflows.
    pub fn inverse(&self) -> Result<Matrix> {
        if self.rows != self.cols {
            return Err(Error::LengthMismatch {
                what: "square matrix",
                expected: self.rows,
                got: self.cols,
            });
        }
        let n = self.rows;
        let mut a = self.data.clone();
        let mut inv = Matrix::identity(n)?;
        let b = &mut inv.data;
        lu_in_place(&mut a, n, |op| match op {
            RowOp::Swap(k, p) => {
                for c in 0..n {
                    b.swap(k * n + c, p * n + c);
                }
            }
            RowOp::Subtract { row, pivot, factor } => {
                for c in 0..n {
                    b[row * n + c] -= factor * b[pivot * n + c];
                }
            }
        })?;
        // back substitution, a row of the inverse at a time
        for k in (0..n).rev() {
            for c in k + 1..n {
                let f = a[k * n + c];
                if f != 0.0 {
                    for j in 0..n {
                        b[k * n + j] -= f * b[c * n + j];
                    }
                }
            }
            let d = a[k * n + k];
            for j in 0..n {
                b[k * n + j] /= d;
            }
        }
        if b.iter().all(|v| v.is_finite()) {
            Ok(inv)
        } else {
            Err(Error::NumericOverflow {
                what: "matrix inverse",
            })
        }
    }
}

/// A row operation of the elimination, to be applied to the right-hand
/// sides: swap rows `k` and `p`, or subtract `factor` times row `pivot`
/// from row `row`.
#[derive(Clone, Copy)]
enum RowOp {
    Swap(usize, usize),
    Subtract {
        row: usize,
        pivot: usize,
        factor: f64,
    },
}

/// Gaussian elimination with partial pivoting of a row-major `n × n`
/// matrix to upper triangular form in place, each row operation passed on
/// to `rhs`.
fn lu_in_place(a: &mut [f64], n: usize, mut rhs: impl FnMut(RowOp)) -> Result<()> {
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tiny = scale * n as f64 * f64::EPSILON;
    if scale == 0.0 && n > 0 {
        return Err(Error::Singular {
            what: "dense solve",
        });
    }
    for k in 0..n {
        let (p, pv) = (k..n)
            .map(|r| (r, a[r * n + k].abs()))
            .fold(
                (k, -1.0),
                |best, cur| if cur.1 > best.1 { cur } else { best },
            );
        if pv <= tiny {
            return Err(Error::Singular {
                what: "dense solve",
            });
        }
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
            rhs(RowOp::Swap(k, p));
        }
        let d = a[k * n + k];
        for r in k + 1..n {
            let f = a[r * n + k] / d;
            if f != 0.0 {
                for c in k..n {
                    a[r * n + c] -= f * a[k * n + c];
                }
                rhs(RowOp::Subtract {
                    row: r,
                    pivot: k,
                    factor: f,
                });
            }
        }
    }
    Ok(())
}

/// Gaussian elimination with partial pivoting on a row-major `n × n` matrix.
pub(crate) fn lu_solve_in_place<V: Vector>(a: &mut [f64], n: usize, x: &mut [V]) -> Result<()> {
    lu_in_place(a, n, |op| match op {
        RowOp::Swap(k, p) => x.swap(k, p),
        RowOp::Subtract { row, pivot, factor } => {
            let xk = x[pivot];
            x[row] -= xk * factor;
        }
    })?;
    for k in (0..n).rev() {
        let mut s = x[k];
        for c in k + 1..n {
            s -= x[c] * a[k * n + c];
        }
        x[k] = s / a[k * n + k];
    }
    if x.iter().all(Vector::is_finite_vec) {
        Ok(())
    } else {
        Err(Error::NumericOverflow {
            what: "dense solve",
        })
    }
}

/// Solves `A x = b` for a cyclic band matrix given by its rows as
/// `(column, value)` lists (every column within `half` of the row, counted
/// around the cycle): `A = B + U Vᵀ` with `B` the entries within the band
/// of the row without wrapping and `U Vᵀ` the wrapped corner entries, by the
/// Sherman-Morrison-Woodbury formula
/// `x = y − Z (I + Vᵀ Z)⁻¹ Vᵀ y`, `y = B⁻¹ b`, `Z = B⁻¹ U`: one band solve
/// per corner row plus a small dense one, O(m h²). Falls back to dense
/// elimination where `B` alone is singular.
pub(crate) fn solve_cyclic_band<V: Vector>(
    rows: &[Vec<(usize, f64)>],
    half: usize,
    b: &mut [V],
) -> Result<()> {
    let m = rows.len();
    let mut band = Banded::new(m, half, half)?;
    // Corner rows and their wrapped entries.
    let mut corner: Vec<(usize, Vec<(usize, f64)>)> = Vec::new();
    for (r, row) in rows.iter().enumerate() {
        let mut wrapped = Vec::new();
        for &(c, v) in row {
            if c + half >= r && c <= r + half {
                band.add(r, c, v);
            } else {
                wrapped.push((c, v));
            }
        }
        if !wrapped.is_empty() {
            corner.push((r, wrapped));
        }
    }
    let dense = |b: &mut [V]| {
        let mut a = alloc::vec![0.0; m * m];
        for (r, row) in rows.iter().enumerate() {
            for &(c, v) in row {
                a[r * m + c] += v;
            }
        }
        lu_solve_in_place(&mut a, m, b)
    };
    let mut y = b.to_vec();
    if band.clone().solve(&mut y).is_err() {
        return dense(b);
    }
    let k = corner.len();
    // Z = B⁻¹ U, one column per corner row.
    let mut z: Vec<Vec<f64>> = Vec::with_capacity(k);
    for (r, _) in &corner {
        let mut e = alloc::vec![0.0; m];
        e[*r] = 1.0;
        if band.clone().solve(&mut e).is_err() {
            return dense(b);
        }
        z.push(e);
    }
    // S = I + Vᵀ Z and s = Vᵀ y.
    let mut s = alloc::vec![0.0; k * k];
    let mut rhs = alloc::vec![V::zero(); k];
    for (i, (_, wrapped)) in corner.iter().enumerate() {
        for j in 0..k {
            s[i * k + j] = f64::from(u8::from(i == j))
                + wrapped.iter().map(|&(c, v)| v * z[j][c]).sum::<f64>();
        }
        for &(c, v) in wrapped {
            rhs[i] += y[c] * v;
        }
    }
    if lu_solve_in_place(&mut s, k, &mut rhs).is_err() {
        return dense(b);
    }
    for (q, o) in b.iter_mut().enumerate() {
        let mut v = y[q];
        for j in 0..k {
            v -= rhs[j] * z[j][q];
        }
        *o = v;
    }
    if b.iter().all(Vector::is_finite_vec) {
        Ok(())
    } else {
        Err(Error::Singular {
            what: "cyclic band solve",
        })
    }
}

/// A square band matrix with `kl` sub- and `ku` super-diagonals, solved by
/// Gaussian elimination with partial pivoting inside the band (the fill-in
/// of pivoting widens the upper band to `ku + kl`). O(n (kl + ku) kl).
#[derive(Clone)]
pub(crate) struct Banded {
    n: usize,
    kl: usize,
    ku: usize,
    width: usize,
    pivoting: bool,
    data: Vec<f64>,
}

impl Banded {
    /// An `n × n` zero band matrix solved with partial pivoting, or [`Error::TooLarge`].
    pub(crate) fn new(n: usize, kl: usize, ku: usize) -> Result<Self> {
        Self::with_room(n, kl, ku, true)
    }

    /// An `n × n` zero band matrix for a totally positive system (a B-spline
    /// collocation matrix whose parameters satisfy the Schoenberg-Whitney
    /// condition): Gaussian elimination without pivoting is stable for it
    /// (de Boor & Pinkus 1977), so the band needs no room for fill-in.
    pub(crate) fn totally_positive(n: usize, kl: usize, ku: usize) -> Result<Self> {
        Self::with_room(n, kl, ku, false)
    }

    fn with_room(n: usize, kl: usize, ku: usize, pivoting: bool) -> Result<Self> {
        let width = kl + ku + 1 + if pivoting { kl } else { 0 };
        let len = n.checked_mul(width).ok_or(Error::TooLarge {
            what: "band matrix",
            requested: usize::MAX,
        })?;
        Ok(Banded {
            n,
            kl,
            ku,
            width,
            pivoting,
            data: crate::vector::try_vec("band matrix", len, 0.0)?,
        })
    }

    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        i * self.width + (j + self.kl - i)
    }

    /// Adds `v` to entry `(i, j)`, which must lie in the band.
    pub(crate) fn add(&mut self, i: usize, j: usize, v: f64) {
        debug_assert!(j + self.kl >= i && j <= i + self.ku);
        let k = self.idx(i, j);
        self.data[k] += v;
    }

    /// Solves `A x = b` in place of `b`.
    ///
    /// # Errors
    /// [`Error::Singular`] if a pivot vanishes relative to the matrix's size.
    pub(crate) fn solve<V: Vector>(mut self, b: &mut [V]) -> Result<()> {
        let n = self.n;
        let kl = self.kl;
        let pivoting = self.pivoting;
        // Columns right of the diagonal kept per row: ku + kl with the
        // fill-in of pivoting, ku without.
        let reach = self.width - kl - 1;
        let scale = self.data.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let tiny = scale * f64::EPSILON * (n.max(1) as f64);
        if scale == 0.0 && n > 0 {
            return Err(Error::Singular { what: "band solve" });
        }
        for k in 0..n {
            let last_row = (k + kl).min(n - 1);
            let last_col = (k + reach).min(n - 1);
            let mut p = k;
            let mut best = self.data[self.idx(k, k)].abs();
            if pivoting {
                for r in k + 1..=last_row {
                    let v = self.data[self.idx(r, k)].abs();
                    if v > best {
                        best = v;
                        p = r;
                    }
                }
            }
            if best <= tiny {
                return Err(Error::Singular { what: "band solve" });
            }
            if p != k {
                for c in k..=last_col {
                    let (a, bb) = (self.idx(k, c), self.idx(p, c));
                    self.data.swap(a, bb);
                }
                b.swap(k, p);
            }
            let d = self.data[self.idx(k, k)];
            for r in k + 1..=last_row {
                let f = self.data[self.idx(r, k)] / d;
                if f != 0.0 {
                    for c in k..=last_col {
                        let v = self.data[self.idx(k, c)];
                        let i = self.idx(r, c);
                        self.data[i] -= f * v;
                    }
                    let bk = b[k];
                    b[r] -= bk * f;
                }
            }
        }
        for k in (0..n).rev() {
            let last_col = (k + reach).min(n - 1);
            let mut s = b[k];
            for c in k + 1..=last_col {
                s -= b[c] * self.data[self.idx(k, c)];
            }
            b[k] = s / self.data[self.idx(k, k)];
        }
        if b.iter().all(Vector::is_finite_vec) {
            Ok(())
        } else {
            Err(Error::NumericOverflow { what: "band solve" })
        }
    }
}

/// The least-squares solution `x` of `A x ≈ b` for the `rows × cols`
/// matrix `a` (row by row, `rows ≥ cols`) by Householder QR, one column
/// at a time; a column whose part orthogonal to the earlier ones is below
/// `1e-10` of its norm (or zero) makes the system rank-deficient: the error
/// [`Error::Singular`] with `what`. O(rows · cols²).
pub(crate) fn least_squares<V: Vector>(
    mut a: Vec<f64>,
    rows: usize,
    cols: usize,
    mut b: Vec<V>,
    what: &'static str,
) -> Result<Vec<V>> {
    if rows < cols || a.len() != rows * cols || b.len() != rows {
        return Err(Error::Singular { what });
    }
    let at = |a: &[f64], i: usize, j: usize| a[i * cols + j];
    for j in 0..cols {
        let original = sqrt((0..rows).map(|i| at(&a, i, j) * at(&a, i, j)).sum::<f64>());
        let norm = sqrt((j..rows).map(|i| at(&a, i, j) * at(&a, i, j)).sum::<f64>());
        if norm.is_nan() || norm <= 1e-10 * original {
            return Err(Error::Singular { what });
        }
        let ajj = at(&a, j, j);
        let alpha = if ajj > 0.0 { -norm } else { norm };
        let v0 = ajj - alpha;
        let vtv = v0 * v0
            + (j + 1..rows)
                .map(|i| at(&a, i, j) * at(&a, i, j))
                .sum::<f64>();
        a[j * cols + j] = alpha;
        if vtv == 0.0 {
            continue;
        }
        for k in j + 1..cols {
            let s = v0 * at(&a, j, k)
                + (j + 1..rows)
                    .map(|i| at(&a, i, j) * at(&a, i, k))
                    .sum::<f64>();
            let f = 2.0 * s / vtv;
            a[j * cols + k] -= f * v0;
            for i in j + 1..rows {
                let aij = at(&a, i, j);
                a[i * cols + k] -= f * aij;
            }
        }
        let mut s = b[j] * v0;
        for i in j + 1..rows {
            s += b[i] * at(&a, i, j);
        }
        let f = 2.0 / vtv;
        b[j] -= s * (f * v0);
        for i in j + 1..rows {
            let aij = at(&a, i, j);
            b[i] -= s * (f * aij);
        }
    }
    let mut x = alloc::vec![V::zero(); cols];
    for j in (0..cols).rev() {
        let mut r = b[j];
        for k in j + 1..cols {
            r -= x[k] * at(&a, j, k);
        }
        x[j] = r / at(&a, j, j);
    }
    crate::vector::check_result("least-squares solution", &x)?;
    Ok(x)
}
