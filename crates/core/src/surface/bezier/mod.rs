//! Tensor-product Bézier patches (lecture §7.1-7.3; chapter §6.16-6.21):
//! `S(u, v) = Σ_i Σ_j B_i^m(u) B_j^n(v) b_ij` over `[0, 1]²`, with the
//! index `i` along `u` and `j` along `v` (chapter eq. 6.31, whose worked
//! example swaps them: see the convention test). Every algorithm is the
//! curve kernel applied along the rows and the columns of the net.
//!
//! - [`mod@self`]: the patch, evaluation (the cheaper direction first,
//!   lecture §7.3.1), partial derivatives of every order, grids, corners,
//!   boundary and isoparametric curves;
//! - [`scheme`]: the evaluation schemes as data and the direct (bilinear)
//!   de Casteljau algorithm (lecture Alg. 7.1), with their costs;
//! - [`ops`]: subdivision, degree elevation, height fields, joins and the
//!   interpolating patch.

pub mod ops;
pub mod scheme;

use alloc::vec::Vec;

use crate::curve::bezier::BezierCurve;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::deriv_in_place;
use crate::surface::traits::{ParamSurface, ParamSurfaceDeriv, check_grid};
use crate::vector::{Vector, check_finite};

/// A Bézier patch of degree `m × n`: `(m + 1) × (n + 1)` control points
/// stored row by row, row `i` holding `b_i0 … b_in` (the points of equal
/// `u` index).
///
/// ```
/// use casteljau::surface::{BezierPatch, ParamSurface};
/// use glam::DVec3;
/// // chapter Ex. 6.22: a 3 × 4 net, degree 2 × 3
/// let p = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
/// let patch = BezierPatch::new(vec![
///     vec![p(0., 0., 0.), p(1., 0., 1.), p(2., 0., 1.), p(3., 0., 0.)],
///     vec![p(0., 1., 0.), p(1., 1., 1.), p(2., 1., 1.), p(3., 1., 0.)],
///     vec![p(0., 2., 0.), p(1., 2., 1.), p(2., 2., 1.), p(3., 2., 0.)],
/// ])?;
/// assert_eq!(patch.degree(), (2, 3));
/// // S(u, v) = (3v, 2u, 3v(1 − v))
/// assert_eq!(patch.eval(0.5, 0.5), p(1.5, 1.0, 0.75));
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        try_from = "PatchData<V>",
        into = "PatchData<V>",
        bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct BezierPatch<V: Vector> {
    net: Vec<V>,
    rows: usize,
    cols: usize,
}

/// The serialized form of a [`BezierPatch`]: its rows.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct PatchData<V> {
    rows: Vec<Vec<V>>,
}

#[cfg(feature = "serde")]
impl<V: Vector> TryFrom<PatchData<V>> for BezierPatch<V> {
    type Error = Error;
    fn try_from(d: PatchData<V>) -> Result<Self> {
        BezierPatch::new(d.rows)
    }
}

#[cfg(feature = "serde")]
impl<V: Vector> From<BezierPatch<V>> for PatchData<V> {
    fn from(p: BezierPatch<V>) -> Self {
        PatchData {
            rows: (0..p.rows).map(|i| p.lane_row(i).to_vec()).collect(),
        }
    }
}

/// The most points a lane gathers on the stack.
const STACK: usize = 16;

/// Runs `f` on the lane of `len` points `at(0..len)`, gathered on the stack
/// when short.
#[inline]
fn with_lane<V: Vector, R>(
    len: usize,
    at: impl Fn(usize) -> V,
    f: impl FnOnce(&mut [V]) -> R,
) -> R {
    crate::kernel::with_gathered::<V, STACK, R>(len, V::zero(), at, f)
}

impl<V: Vector> BezierPatch<V> {
    /// A patch from its rows of control points: row `i` is `b_i0 … b_in`.
    ///
    /// # Errors
    /// [`Error::TooShort`] for no rows or an empty row;
    /// [`Error::LengthMismatch`] for rows of different lengths;
    /// [`Error::NonFinite`] for a NaN or infinite coordinate (its index in
    /// the net, row by row).
    pub fn new(rows: Vec<Vec<V>>) -> Result<Self> {
        let cols = rows.first().map_or(0, Vec::len);
        if rows.is_empty() || cols == 0 {
            return Err(Error::TooShort {
                what: "control net",
                needed: 1,
                got: 0,
            });
        }
        if let Some(r) = rows.iter().find(|r| r.len() != cols) {
            return Err(Error::LengthMismatch {
                what: "rows of the control net",
                expected: cols,
                got: r.len(),
            });
        }
        let n = rows.len();
        Self::from_net(n, cols, rows.into_iter().flatten().collect())
    }

    /// A patch from `rows × cols` control points stored row by row.
    ///
    /// # Errors
    /// [`Error::TooShort`] for zero rows or columns;
    /// [`Error::LengthMismatch`] unless `net` holds `rows·cols` points;
    /// [`Error::NonFinite`].
    pub fn from_net(rows: usize, cols: usize, net: Vec<V>) -> Result<Self> {
        if rows == 0 || cols == 0 {
            return Err(Error::TooShort {
                what: "control net",
                needed: 1,
                got: 0,
            });
        }
        let expected = rows.checked_mul(cols).ok_or(Error::TooLarge {
            what: "control net",
            requested: usize::MAX,
        })?;
        if net.len() != expected {
            return Err(Error::LengthMismatch {
                what: "control net",
                expected,
                got: net.len(),
            });
        }
        check_finite("control net", &net)?;
        Ok(BezierPatch { net, rows, cols })
    }

    /// Builds from parts already checked.
    pub(crate) fn from_parts(rows: usize, cols: usize, net: Vec<V>) -> Self {
        debug_assert_eq!(net.len(), rows * cols);
        BezierPatch { net, rows, cols }
    }

    /// The degrees `(m, n)`: in `u` and in `v`.
    pub fn degree(&self) -> (usize, usize) {
        (self.rows - 1, self.cols - 1)
    }

    /// The control points, row by row.
    pub fn net(&self) -> &[V] {
        &self.net
    }

    /// The number of rows (`m + 1`) and columns (`n + 1`) of the net.
    pub fn shape(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }

    /// Control point `b_ij`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`].
    pub fn point(&self, i: usize, j: usize) -> Result<V> {
        if i >= self.rows || j >= self.cols {
            return Err(Error::IndexOutOfRange {
                what: "control net",
                index: i.saturating_mul(self.cols).saturating_add(j),
                len: self.net.len(),
            });
        }
        Ok(self.net[i * self.cols + j])
    }

    /// Moves control point `b_ij` to `p`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`].
    pub fn set_point(&mut self, i: usize, j: usize, p: V) -> Result<()> {
        self.point(i, j)?;
        check_finite("control point", &[p])?;
        self.net[i * self.cols + j] = p;
        Ok(())
    }

    /// Row `i`: `b_i0 … b_in`, the control polygon of the `v`-curve of the
    /// `i`-th row.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`].
    pub fn row(&self, i: usize) -> Result<&[V]> {
        if i >= self.rows {
            return Err(Error::IndexOutOfRange {
                what: "rows of the control net",
                index: i,
                len: self.rows,
            });
        }
        Ok(self.lane_row(i))
    }

    /// Row `i`, which must exist.
    pub(crate) fn lane_row(&self, i: usize) -> &[V] {
        &self.net[i * self.cols..(i + 1) * self.cols]
    }

    /// Column `j`: `b_0j … b_mj`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`].
    pub fn column(&self, j: usize) -> Result<Vec<V>> {
        if j >= self.cols {
            return Err(Error::IndexOutOfRange {
                what: "columns of the control net",
                index: j,
                len: self.cols,
            });
        }
        Ok((0..self.rows)
            .map(|i| self.net[i * self.cols + j])
            .collect())
    }

    /// The four corners `S(0,0) = b_00, S(1,0) = b_m0, S(0,1) = b_0n,
    /// S(1,1) = b_mn` (lecture Thm. 7.1(b)).
    pub fn corners(&self) -> [V; 4] {
        let (m, n) = self.degree();
        let at = |i: usize, j: usize| self.net[i * self.cols + j];
        [at(0, 0), at(m, 0), at(0, n), at(m, n)]
    }

    /// `∂^{ku+kv} S / ∂u^{ku} ∂v^{kv}` at `(u, v)`: along the cheaper
    /// direction first (lecture §7.3.1: the lower degree first), on every
    /// lane the `k`-th differences and de Casteljau, then the same on the
    /// results. `(0, 0)` is the point. O(m n (m + n)); no allocation below
    /// degree 16 in each direction.
    pub fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        let (m, n) = self.degree();
        if ku > m || kv > n {
            return V::zero();
        }
        let (rows, cols, net) = (self.rows, self.cols, &self.net);
        if m <= n {
            // along u on each column, then along v on the results
            with_lane(
                cols,
                |j| {
                    with_lane(
                        rows,
                        |i| net[i * cols + j],
                        |w| deriv_in_place(w, ku, 1.0, u),
                    )
                },
                |w| deriv_in_place(w, kv, 1.0, v),
            )
        } else {
            with_lane(
                rows,
                |i| {
                    with_lane(
                        cols,
                        |j| net[i * cols + j],
                        |w| deriv_in_place(w, kv, 1.0, v),
                    )
                },
                |w| deriv_in_place(w, ku, 1.0, u),
            )
        }
    }

    /// The point at `(u, v)` ([`BezierPatch::deriv`] of order 0).
    pub fn eval(&self, u: f64, v: f64) -> V {
        self.deriv(u, v, 0, 0)
    }

    /// The isoparametric curve `v ↦ S(u0, v)`: the Bézier curve of degree
    /// `n` whose points are the columns evaluated at `u0` (chapter §6.16).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `u0`.
    pub fn iso_u(&self, u0: f64) -> Result<BezierCurve<V>> {
        crate::vector::check_scalar("parameter u", u0)?;
        let (rows, cols, net) = (self.rows, self.cols, &self.net);
        let pts = (0..cols)
            .map(|j| {
                with_lane(
                    rows,
                    |i| net[i * cols + j],
                    |w| deriv_in_place(w, 0, 1.0, u0),
                )
            })
            .collect();
        BezierCurve::new(pts)
    }

    /// The isoparametric curve `u ↦ S(u, v0)`, of degree `m`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `v0`.
    pub fn iso_v(&self, v0: f64) -> Result<BezierCurve<V>> {
        crate::vector::check_scalar("parameter v", v0)?;
        let pts = (0..self.rows)
            .map(|i| {
                with_lane(
                    self.cols,
                    |j| self.lane_row(i)[j],
                    |w| deriv_in_place(w, 0, 1.0, v0),
                )
            })
            .collect();
        BezierCurve::new(pts)
    }

    /// The four boundary curves, the Bézier curves of the boundary rows and
    /// columns (lecture Thm. 7.1(d)): `S(0, v)`, `S(1, v)`, `S(u, 0)`,
    /// `S(u, 1)`.
    pub fn boundary(&self) -> [BezierCurve<V>; 4] {
        let (m, n) = self.degree();
        let col = |j: usize| {
            (0..self.rows)
                .map(|i| self.net[i * self.cols + j])
                .collect()
        };
        [
            BezierCurve::from_parts(self.lane_row(0).to_vec(), Interval::UNIT),
            BezierCurve::from_parts(self.lane_row(m).to_vec(), Interval::UNIT),
            BezierCurve::from_parts(col(0), Interval::UNIT),
            BezierCurve::from_parts(col(n), Interval::UNIT),
        ]
    }

    /// `S` on the grid `us × vs` into `out`, row by row: the Bernstein
    /// values of every `v` once for the grid, those of each `u` once for
    /// its row, the columns of the net reduced to a curve at each `u`, and
    /// then `O(n)` per point. O(|vs| n² + |us| (m² + m n + |vs| n)) for
    /// degree `m × n`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `|us|·|vs|` points;
    /// [`Error::NonFinite`] for a non-finite parameter; [`Error::TooLarge`]
    /// for a table of Bernstein values that cannot be allocated.
    pub fn eval_grid(&self, us: &[f64], vs: &[f64], out: &mut [V]) -> Result<()> {
        check_grid(us, vs, out.len())?;
        let (rows, cols, net) = (self.rows, self.cols, &self.net);
        let bv = v_table(vs, cols, crate::poly::bernstein_all_unchecked)?;
        let mut bu = alloc::vec![0.0; rows];
        let mut curve = alloc::vec![V::zero(); cols];
        for (&u, row) in us.iter().zip(out.chunks_exact_mut(vs.len().max(1))) {
            crate::poly::bernstein_all_unchecked(u, &mut bu);
            for (j, c) in curve.iter_mut().enumerate() {
                *c = (0..rows).fold(V::zero(), |acc, i| acc + net[i * cols + j] * bu[i]);
            }
            for (o, b) in row.iter_mut().zip(bv.chunks_exact(cols)) {
                *o = curve
                    .iter()
                    .zip(b)
                    .fold(V::zero(), |acc, (c, w)| acc + *c * *w);
            }
        }
        Ok(())
    }
}

impl<V: Vector> ParamSurface for BezierPatch<V> {
    type Point = V;
    fn domain(&self) -> (Interval, Interval) {
        (Interval::UNIT, Interval::UNIT)
    }
    fn eval(&self, u: f64, v: f64) -> V {
        BezierPatch::eval(self, u, v)
    }
    fn eval_grid(&self, us: &[f64], vs: &[f64], out: &mut [V]) -> Result<()> {
        BezierPatch::eval_grid(self, us, vs, out)
    }
}

impl<V: Vector> ParamSurfaceDeriv for BezierPatch<V> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        BezierPatch::deriv(self, u, v, ku, kv)
    }

    /// The Bernstein values and first derivatives of every `v` once for
    /// the grid and of each `u` once for its row; then `O(m)` per point
    /// (chapter §6.6: the partials are sums over the same net).
    fn eval_grid_partials(&self, us: &[f64], vs: &[f64], out: &mut [[V; 3]]) -> Result<()> {
        check_grid(us, vs, out.len())?;
        let (n, m) = self.degree();
        let (w, cols) = (2 * (m + 1), self.cols);
        let bv = v_table(vs, w, basis_with_deriv)?;
        let mut bu = alloc::vec![0.0; 2 * (n + 1)];
        let (mut c, mut d) = (alloc::vec![V::zero(); cols], alloc::vec![V::zero(); cols]);
        for (&u, row) in us.iter().zip(out.chunks_exact_mut(vs.len().max(1))) {
            basis_with_deriv(u, &mut bu);
            let (b, db) = bu.split_at(n + 1);
            // the columns at u, and their u-derivatives: two curves in v
            for j in 0..cols {
                let (mut p, mut q) = (V::zero(), V::zero());
                for i in 0..=n {
                    let x = self.net[i * cols + j];
                    p += x * b[i];
                    q += x * db[i];
                }
                (c[j], d[j]) = (p, q);
            }
            for (o, b) in row.iter_mut().zip(bv.chunks_exact(w)) {
                let (b, db) = b.split_at(m + 1);
                let (mut p, mut pu, mut pv) = (V::zero(), V::zero(), V::zero());
                for j in 0..cols {
                    p += c[j] * b[j];
                    pu += d[j] * b[j];
                    pv += c[j] * db[j];
                }
                *o = [p, pu, pv];
            }
        }
        Ok(())
    }
}

/// A table of `stride` values for each of `vs`, filled by `fill(v, row)`:
/// the Bernstein values of a grid's `v` parameters, computed once for all
/// its rows.
fn v_table(vs: &[f64], stride: usize, fill: impl Fn(f64, &mut [f64])) -> Result<Vec<f64>> {
    let what = "Bernstein values of a grid";
    let len = vs.len().checked_mul(stride).ok_or(Error::TooLarge {
        what,
        requested: usize::MAX,
    })?;
    let mut table = crate::vector::try_vec(what, len, 0.0)?;
    for (row, &v) in table.chunks_exact_mut(stride).zip(vs) {
        fill(v, row);
    }
    Ok(table)
}

/// [`crate::poly::bernstein_with_deriv_unchecked`] into the two halves of `out`.
fn basis_with_deriv(x: f64, out: &mut [f64]) {
    let (b, d) = out.split_at_mut(out.len() / 2);
    crate::poly::bernstein_with_deriv_unchecked(x, b, d);
}

#[cfg(test)]
mod tests;
