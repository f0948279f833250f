//! The evaluation schemes of a Bézier patch as data, for drawing and
//! checking: the tensor-product scheme (lecture §7.3.1; chapter §6.16.1:
//! de Casteljau on every lane of one direction, then once on the results)
//! and the direct de Casteljau algorithm (lecture Thm. 7.2, Alg. 7.1:
//! bilinear interpolation on every 2 × 2 sub-net, a pyramid of nets), with
//! the costs of both counted in convex combinations (lecture L2926-L2930).
//! The matrix form `S = U N P Nᵀ Wᵀ` (chapter eq. 6.32) gives the patch's
//! coefficients in the power basis.

use alloc::vec::Vec;

use super::BezierPatch;
use crate::Interval;
use crate::curve::bezier::{BezierCurve, DeCasteljauScheme};
use crate::error::Result;
use crate::poly::bernstein_to_monomial;
use crate::vector::{Vector, check_scalar};

/// The tensor-product scheme at `(u, v)`: the de Casteljau scheme of every
/// lane of the first direction, then the scheme of the curve of their
/// results.
#[derive(Clone, Debug, PartialEq)]
pub struct TensorScheme<V: Vector> {
    /// Whether the first direction is `u` (the lanes are the columns).
    pub u_first: bool,
    /// The scheme of each lane of the first direction.
    pub lanes: Vec<DeCasteljauScheme<V>>,
    /// The scheme on the lanes' results; its point is `S(u, v)`.
    pub last: DeCasteljauScheme<V>,
}

/// The direct de Casteljau scheme at `(u, v)`: level `r` is the net
/// `b_ij^{r,r}` of `(m + 1 − r) × (n + 1 − r)` points, each the bilinear
/// interpolation (lecture eq. 7.4) of a 2 × 2 sub-net of level `r − 1`;
/// after `min(m, n)` levels one direction is used up and the remaining
/// levels are univariate de Casteljau steps along the other (lecture
/// L2924).
#[derive(Clone, Debug, PartialEq)]
pub struct DirectScheme<V: Vector> {
    /// The levels, each `(rows, cols, points row by row)`; level 0 is the
    /// net, the last holds the one point `S(u, v)`.
    levels: Vec<(usize, usize, Vec<V>)>,
}

impl<V: Vector> DirectScheme<V> {
    /// The levels, each `(rows, cols, points row by row)`.
    pub fn levels(&self) -> &[(usize, usize, Vec<V>)] {
        &self.levels
    }

    /// `S(u, v)`: the one point of the last level.
    pub fn point(&self) -> V {
        self.levels
            .last()
            .and_then(|(_, _, p)| p.first())
            .copied()
            .unwrap_or(V::zero())
    }
}

/// The cost of evaluating a patch of degree `m × n` (lecture L2926-L2930),
/// in convex combinations of two points (a bilinear interpolation counts
/// three).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EvaluationCost {
    /// Tensor product, the lower degree first (what [`BezierPatch::eval`]
    /// does): `(hi + 1) lo(lo + 1)/2 + hi(hi + 1)/2`.
    pub tensor_cheaper: usize,
    /// Tensor product, the higher degree first.
    pub tensor_other: usize,
    /// Direct de Casteljau: `3 Σ_{r=1}^{k} (m + 1 − r)(n + 1 − r)` with
    /// `k = min(m, n)`, then `d(d + 1)/2` univariate steps for `d = |m − n|`.
    pub direct: usize,
}

/// The costs of the evaluation schemes for degree `m × n`.
///
/// ```
/// use casteljau::surface::bezier::scheme::evaluation_cost;
/// // the lecture's table: bicubic 30 against 42, degree 5 105 against 165
/// assert_eq!((evaluation_cost(3, 3).tensor_cheaper, evaluation_cost(3, 3).direct), (30, 42));
/// assert_eq!((evaluation_cost(5, 5).tensor_cheaper, evaluation_cost(5, 5).direct), (105, 165));
/// // and the order rule: degree 1 in u, 3 in v costs 10 u first, 13 v first
/// assert_eq!((evaluation_cost(1, 3).tensor_cheaper, evaluation_cost(1, 3).tensor_other), (10, 13));
/// ```
pub fn evaluation_cost(m: usize, n: usize) -> EvaluationCost {
    let tri = |d: usize| d * (d + 1) / 2;
    let (lo, hi) = (m.min(n), m.max(n));
    let direct = 3 * (1..=lo).map(|r| (m + 1 - r) * (n + 1 - r)).sum::<usize>() + tri(hi - lo);
    EvaluationCost {
        tensor_cheaper: (hi + 1) * tri(lo) + tri(hi),
        tensor_other: (lo + 1) * tri(hi) + tri(lo),
        direct,
    }
}

impl<V: Vector> BezierPatch<V> {
    /// The tensor-product scheme at `(u, v)`, the lower degree first (as
    /// [`BezierPatch::eval`] runs it), or the other way round with
    /// `u_first` given.
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`] for a non-finite parameter.
    pub fn tensor_scheme(&self, u: f64, v: f64, u_first: Option<bool>) -> Result<TensorScheme<V>> {
        check_scalar("parameter u", u)?;
        check_scalar("parameter v", v)?;
        let (m, n) = self.degree();
        let u_first = u_first.unwrap_or(m <= n);
        let (rows, cols) = self.shape();
        let lanes: Vec<DeCasteljauScheme<V>> = if u_first {
            (0..cols)
                .map(|j| {
                    let pts = (0..rows).map(|i| self.net()[i * cols + j]).collect();
                    BezierCurve::from_parts(pts, Interval::UNIT).de_casteljau(u)
                })
                .collect::<Result<_>>()?
        } else {
            (0..rows)
                .map(|i| {
                    BezierCurve::from_parts(self.lane_row(i).to_vec(), Interval::UNIT)
                        .de_casteljau(v)
                })
                .collect::<Result<_>>()?
        };
        let mid: Vec<V> = lanes.iter().map(DeCasteljauScheme::point).collect();
        let last = BezierCurve::from_parts(mid, Interval::UNIT).de_casteljau(if u_first {
            v
        } else {
            u
        })?;
        Ok(TensorScheme {
            u_first,
            lanes,
            last,
        })
    }

    /// The direct de Casteljau scheme at `(u, v)` (lecture Alg. 7.1, with
    /// the univariate steps after `min(m, n)` levels when `m ≠ n`).
    ///
    /// ```
    /// use casteljau::surface::{BezierPatch, ParamSurface};
    /// let p = BezierPatch::new(vec![vec![0.0, 1.0, 4.0], vec![2.0, 3.0, 5.0]])?;
    /// let s = p.direct_scheme(0.3, 0.6)?;
    /// assert_eq!(s.levels().len(), 3); // the net, one bilinear level, one step in v
    /// assert!((s.point() - p.eval(0.3, 0.6)).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`] for a non-finite parameter.
    pub fn direct_scheme(&self, u: f64, v: f64) -> Result<DirectScheme<V>> {
        check_scalar("parameter u", u)?;
        check_scalar("parameter v", v)?;
        let (mut rows, mut cols) = self.shape();
        let mut levels = alloc::vec![(rows, cols, self.net().to_vec())];
        while rows > 1 || cols > 1 {
            let (_, _, p) = &levels[levels.len() - 1];
            let at = |i: usize, j: usize| p[i * cols + j];
            let (r2, c2) = (rows - usize::from(rows > 1), cols - usize::from(cols > 1));
            let mut next = Vec::with_capacity(r2 * c2);
            for i in 0..r2 {
                for j in 0..c2 {
                    next.push(match (rows > 1, cols > 1) {
                        // eq. 7.4: ((1−u), u) [[b00, b01], [b10, b11]] ((1−v), v)ᵀ
                        (true, true) => V::lerp(
                            V::lerp(at(i, j), at(i, j + 1), v),
                            V::lerp(at(i + 1, j), at(i + 1, j + 1), v),
                            u,
                        ),
                        (true, false) => V::lerp(at(i, j), at(i + 1, j), u),
                        _ => V::lerp(at(i, j), at(i, j + 1), v),
                    });
                }
            }
            rows = r2;
            cols = c2;
            levels.push((rows, cols, next));
        }
        Ok(DirectScheme { levels })
    }

    /// The coefficients `a_kl` of the patch in the power basis,
    /// `S(u, v) = Σ_k Σ_l a_kl u^k v^l`, row by row (`k` along `u`): the
    /// matrix form `U N P Nᵀ Wᵀ` of chapter eq. 6.32 with the powers in
    /// ascending order. O(m² n + m n²).
    ///
    /// # Errors
    /// [`crate::Error::NumericOverflow`] for degrees whose basis matrices
    /// overflow.
    pub fn power_coefficients(&self) -> Result<Vec<V>> {
        let (m, n) = self.degree();
        let (rows, cols) = self.shape();
        let (mu, mv) = (
            bernstein_to_monomial(m, Interval::UNIT)?,
            bernstein_to_monomial(n, Interval::UNIT)?,
        );
        // N_u P: the columns in the power basis of u
        let mut half = alloc::vec![V::zero(); rows * cols];
        for j in 0..cols {
            let col: Vec<V> = (0..rows).map(|i| self.net()[i * cols + j]).collect();
            for (k, a) in mu.apply(&col)?.into_iter().enumerate() {
                half[k * cols + j] = a;
            }
        }
        // then every row in the power basis of v
        let mut out = Vec::with_capacity(rows * cols);
        for k in 0..rows {
            out.extend(mv.apply(&half[k * cols..(k + 1) * cols])?);
        }
        Ok(out)
    }
}

/// `Σ_k Σ_l a_kl u^k v^l` for power coefficients `a` of `rows × cols`
/// (from [`BezierPatch::power_coefficients`]), by Horner's scheme in both
/// directions.
///
/// # Errors
/// [`crate::Error::LengthMismatch`] unless `a` holds `rows · cols` values.
pub fn eval_power<V: Vector>(a: &[V], rows: usize, cols: usize, u: f64, v: f64) -> Result<V> {
    if Some(a.len()) != rows.checked_mul(cols) {
        return Err(crate::Error::LengthMismatch {
            what: "power coefficients",
            expected: rows.saturating_mul(cols),
            got: a.len(),
        });
    }
    let mut acc = V::zero();
    for k in (0..rows).rev() {
        let mut row = V::zero();
        for l in (0..cols).rev() {
            row = row * v + a[k * cols + l];
        }
        acc = acc * u + row;
    }
    Ok(acc)
}
