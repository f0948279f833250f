//! Operations on Bézier patches, each a curve operation applied to every
//! lane of one direction (the columns for `u`, the rows for `v`):
//! subdivision (chapter §6.17), degree elevation (§6.18, eqs. 6.34-6.35),
//! restriction and extrapolation (§6.25), the height field (§6.19), joins
//! across a shared boundary (§6.20) and the interpolating patch (§6.21).

use alloc::vec::Vec;

use super::BezierPatch;
use crate::Interval;
use crate::curve::bezier::BezierCurve;
use crate::error::{Error, Result};
use crate::kernel::{elevate_points, split_points};
use crate::linalg::Matrix;
use crate::poly::bernstein_all;
use crate::vector::{Vector, check_finite, check_scalar, check_scalars};

/// A direction of the parameter rectangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Direction {
    /// Along `u`: the lanes are the columns `b_0j … b_mj`.
    U,
    /// Along `v`: the lanes are the rows `b_i0 … b_in`.
    V,
}

impl<V: Vector> BezierPatch<V> {
    /// The lanes of direction `d`, each as a vector of points.
    fn lanes(&self, d: Direction) -> Vec<Vec<V>> {
        let (rows, cols) = self.shape();
        match d {
            Direction::U => (0..cols)
                .map(|j| (0..rows).map(|i| self.net()[i * cols + j]).collect())
                .collect(),
            Direction::V => (0..rows).map(|i| self.lane_row(i).to_vec()).collect(),
        }
    }

    /// The patch whose lanes of direction `d` are `lanes` (all of one length).
    fn from_lanes(d: Direction, lanes: Vec<Vec<V>>) -> Result<Self> {
        let count = lanes.len();
        let len = lanes.first().map_or(0, Vec::len);
        match d {
            Direction::V => BezierPatch::new(lanes),
            Direction::U => {
                let mut net = Vec::with_capacity(count * len);
                for i in 0..len {
                    net.extend(lanes.iter().map(|l| l[i]));
                }
                let p = BezierPatch::from_parts(len, count, net);
                check_finite("control net", p.net())?;
                Ok(p)
            }
        }
    }

    /// Every lane of direction `d` replaced by `f(lane)`.
    fn map_lanes(&self, d: Direction, f: impl Fn(&[V]) -> Result<Vec<V>>) -> Result<Self> {
        let lanes = self
            .lanes(d)
            .iter()
            .map(|l| f(l))
            .collect::<Result<Vec<_>>>()?;
        BezierPatch::from_lanes(d, lanes)
    }

    /// The two halves at `at ∈ (0, 1)` in direction `d`, each over `[0, 1]²`
    /// again: de Casteljau on every lane (chapter §6.17). O(m n max(m, n)).
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] unless `0 < at < 1`; [`Error::NonFinite`].
    pub fn subdivide(&self, d: Direction, at: f64) -> Result<(Self, Self)> {
        check_scalar("split parameter", at)?;
        if !(at > 0.0 && at < 1.0) {
            return Err(Error::ParameterOutOfRange {
                what: "split parameter",
                value: at,
            });
        }
        let (lo, hi): (Vec<_>, Vec<_>) = self.lanes(d).iter().map(|l| split_points(l, at)).unzip();
        Ok((
            BezierPatch::from_lanes(d, lo)?,
            BezierPatch::from_lanes(d, hi)?,
        ))
    }

    /// The four patches meeting at `S(u, v)` (chapter §6.17: de Casteljau on
    /// the columns, then on the rows of the result), in the order
    /// `[u low v low, u high v low, u low v high, u high v high]`; each
    /// reproduces `S` on its quarter.
    ///
    /// ```
    /// use casteljau::surface::{BezierPatch, ParamSurface};
    /// let p = BezierPatch::new(vec![vec![0.0, 1.0, 3.0], vec![2.0, 2.0, 0.0]])?;
    /// let [a, _, _, d] = p.split4(0.5, 0.25)?;
    /// assert!((a.eval(1.0, 1.0) - p.eval(0.5, 0.25)).abs() < 1e-15);
    /// assert!((d.eval(0.5, 0.5) - p.eval(0.75, 0.625)).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] unless both lie in `(0, 1)`.
    pub fn split4(&self, u: f64, v: f64) -> Result<[Self; 4]> {
        let (ul, uh) = self.subdivide(Direction::U, u)?;
        let (a, c) = ul.subdivide(Direction::V, v)?;
        let (b, d) = uh.subdivide(Direction::V, v)?;
        Ok([a, b, c, d])
    }

    /// The same patch with the degree in direction `d` raised by one
    /// (chapter eq. 6.34 on every lane: `R_i = i/(m+1) P_{i−1} + (1 − i/(m+1)) P_i`).
    ///
    /// # Errors
    /// [`Error::NumericOverflow`] if the new points overflow.
    pub fn elevate(&self, d: Direction) -> Result<Self> {
        self.map_lanes(d, |l| Ok(elevate_points(l)))
    }

    /// Degree elevation in both directions at once (chapter eq. 6.35, the
    /// bilinear form, is the composition of the two).
    ///
    /// # Errors
    /// As [`BezierPatch::elevate`].
    pub fn elevate_both(&self) -> Result<Self> {
        self.elevate(Direction::U)?.elevate(Direction::V)
    }

    /// The patch over `[a, b] × [c, d]` of `S`, reparametrized to `[0, 1]²`:
    /// `Q(s, t) = S(a + s (b − a), c + t (d − c))`, by restricting every lane
    /// (chapter §6.25; outside `[0, 1]` this extrapolates).
    ///
    /// # Errors
    /// [`Error::InvalidInterval`] unless `a < b` and `c < d` are finite;
    /// [`Error::NumericOverflow`] for a far extrapolation.
    pub fn restrict(&self, a: f64, b: f64, c: f64, d: f64) -> Result<Self> {
        let lane = |l: &[V], lo: f64, hi: f64| -> Result<Vec<V>> {
            let curve = BezierCurve::from_parts(l.to_vec(), Interval::UNIT);
            Ok(curve.restrict_to_unit(lo, hi)?.points().to_vec())
        };
        self.map_lanes(Direction::U, |l| lane(l, a, b))?
            .map_lanes(Direction::V, |l| lane(l, c, d))
    }

    /// The same surface with `u` and `v` exchanged: `T(u, v) = S(v, u)`, the
    /// net transposed (so that the joins across `v = 1` / `v = 0` serve the
    /// boundaries in `u` too).
    pub fn transposed(&self) -> Self {
        let (rows, cols) = self.shape();
        let net = (0..cols)
            .flat_map(|j| (0..rows).map(move |i| (i, j)))
            .map(|(i, j)| self.net()[i * cols + j])
            .collect();
        BezierPatch::from_parts(cols, rows, net)
    }

    /// [`BezierPatch::interpolate`] at the uniform parameters `k/K`, `l/L`.
    ///
    /// # Errors
    /// As [`BezierPatch::interpolate`].
    pub fn interpolate_uniform(q: Vec<Vec<V>>) -> Result<Self> {
        let rows = q.len();
        let cols = q.first().map_or(0, Vec::len);
        let uniform = |n: usize| -> Vec<f64> {
            (0..n)
                .map(|k| {
                    if n > 1 {
                        k as f64 / (n - 1) as f64
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        Self::interpolate(q, &uniform(rows), &uniform(cols))
    }

    /// The patch that interpolates the data `q[k][l]` at the parameters
    /// `(us[k], vs[l])` (chapter §6.21): `B_m(u_k) P B_n(v_l)ᵀ = Q_kl`,
    /// solved as two small systems, `P = M_u⁻¹ Q M_v⁻ᵀ`: the columns of
    /// `Q` by `M_u`, then the rows of the result by `M_v`, where
    /// `M[k][i] = B_i(u_k)`. Its degree is `(|us| − 1) × (|vs| − 1)`.
    ///
    /// ```
    /// use casteljau::surface::{BezierPatch, ParamSurface};
    /// let q = vec![vec![0.0, 1.0, 0.0], vec![1.0, 3.0, 1.0]];
    /// let p = BezierPatch::interpolate(q, &[0.0, 1.0], &[0.0, 0.5, 1.0])?;
    /// assert!((p.eval(1.0, 0.5) - 3.0).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::TooShort`] or [`Error::LengthMismatch`] for data that does
    /// not match the parameters; [`Error::NonFinite`];
    /// [`Error::NotIncreasing`] for parameters that do not increase
    /// strictly (the systems are then singular).
    pub fn interpolate(q: Vec<Vec<V>>, us: &[f64], vs: &[f64]) -> Result<Self> {
        let data = BezierPatch::new(q)?;
        let (rows, cols) = data.shape();
        for (what, t, len) in [("u parameters", us, rows), ("v parameters", vs, cols)] {
            if t.len() != len {
                return Err(Error::LengthMismatch {
                    what,
                    expected: len,
                    got: t.len(),
                });
            }
            check_scalars(what, t)?;
            if let Some(k) = t.windows(2).position(|w| w[1] <= w[0]) {
                return Err(Error::NotIncreasing { what, index: k + 1 });
            }
        }
        let collocation = |t: &[f64]| -> Result<Matrix> {
            let n = t.len() - 1;
            let mut data = alloc::vec![0.0; t.len() * t.len()];
            for (k, &x) in t.iter().enumerate() {
                bernstein_all(n, x, &mut data[k * (n + 1)..(k + 1) * (n + 1)])?;
            }
            Matrix::from_rows(n + 1, n + 1, data)
        };
        let (mu, mv) = (collocation(us)?, collocation(vs)?);
        data.map_lanes(Direction::U, |l| mu.solve(l))?
            .map_lanes(Direction::V, |l| mv.solve(l))
    }

    /// Whether `self` and `other` join with continuity C0 across the
    /// boundary `v = 1` of `self` and `v = 0` of `other` (the same number
    /// of rows and `b_in = c_i0` within `tol`), and then the factor `α` of
    /// the G1 condition `b_in − b_i,n−1 = α (c_i1 − c_i0)` shared by every
    /// row (chapter §6.20; the degrees across the boundary may differ).
    /// `Ok(None)` for C0 without a common `α`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for different numbers of rows;
    /// [`Error::Degenerate`] where the boundaries differ by more than `tol`;
    /// [`Error::InvalidTolerance`].
    pub fn g1_factor(&self, other: &Self, tol: f64) -> Result<Option<f64>> {
        crate::vector::check_tolerance(tol)?;
        let (rows, cols) = self.shape();
        let (orows, ocols) = other.shape();
        if rows != orows {
            return Err(Error::LengthMismatch {
                what: "rows across the boundary",
                expected: rows,
                got: orows,
            });
        }
        let b = |i: usize, j: usize| self.net()[i * cols + j];
        let c = |i: usize, j: usize| other.net()[i * ocols + j];
        if (0..rows).any(|i| (b(i, cols - 1) - c(i, 0)).max_abs() > tol) {
            return Err(Error::Degenerate {
                what: "boundary: the patches do not share it (no C0 join)",
            });
        }
        if cols < 2 || ocols < 2 {
            return Ok(None);
        }
        // α from the longest cross-boundary leg of other, then checked on every row
        let mut alpha = None;
        for i in 0..rows {
            let (p, q) = (b(i, cols - 1) - b(i, cols - 2), c(i, 1) - c(i, 0));
            let qn = q.max_abs();
            if qn > tol {
                let k = (0..V::DIM)
                    .max_by(|&x, &y| q.coord(x).abs().total_cmp(&q.coord(y).abs()))
                    .unwrap_or(0);
                alpha = Some(p.coord(k) / q.coord(k));
                break;
            }
        }
        let Some(a) = alpha else { return Ok(None) };
        let ok = (0..rows).all(|i| {
            let (p, q) = (b(i, cols - 1) - b(i, cols - 2), c(i, 1) - c(i, 0));
            (p - q * a).max_abs() <= tol * (1.0 + a.abs())
        });
        Ok((ok && a > 0.0).then_some(a))
    }

    /// `other` moved so that it joins `self` across `v = 1` / `v = 0` with
    /// G1 continuity and factor `alpha > 0`: its first column becomes the
    /// boundary of `self`, its second `c_i1 = c_i0 + (b_in − b_i,n−1)/α`
    /// (chapter §6.20). The rest of `other` stays.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for different numbers of rows;
    /// [`Error::TooShort`] if either patch has degree 0 across the boundary;
    /// [`Error::ParameterOutOfRange`] unless `alpha > 0` is finite.
    pub fn joined_g1(&self, other: &Self, alpha: f64) -> Result<Self> {
        if !(alpha > 0.0 && alpha.is_finite()) {
            return Err(Error::ParameterOutOfRange {
                what: "G1 factor",
                value: alpha,
            });
        }
        let (rows, cols) = self.shape();
        let (orows, ocols) = other.shape();
        if rows != orows {
            return Err(Error::LengthMismatch {
                what: "rows across the boundary",
                expected: rows,
                got: orows,
            });
        }
        if cols < 2 || ocols < 2 {
            return Err(Error::TooShort {
                what: "columns across the boundary",
                needed: 2,
                got: cols.min(ocols),
            });
        }
        let mut net = other.net().to_vec();
        for i in 0..rows {
            let edge = self.net()[i * cols + cols - 1];
            let leg = edge - self.net()[i * cols + cols - 2];
            net[i * ocols] = edge;
            net[i * ocols + 1] = edge + leg * (1.0 / alpha);
        }
        BezierPatch::from_net(rows, ocols, net)
    }
}

/// How two patches join across a shared boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JoinContinuity {
    /// They share the boundary, their cross tangents differ in direction.
    C0,
    /// The cross tangents agree in direction with one factor `alpha > 0`
    /// for the whole boundary (chapter §6.20).
    G1 {
        /// The factor of the cross-boundary legs.
        alpha: f64,
    },
    /// The cross derivatives are equal: `G1` with `alpha = n'/n`.
    C1,
}

impl<V: Vector> BezierPatch<V> {
    /// The continuity of the join of `self` (its boundary `v = 1`) and
    /// `other` (its boundary `v = 0`), within `tol`.
    ///
    /// ```
    /// use casteljau::surface::{BezierPatch, bezier::ops::JoinContinuity};
    /// let a = BezierPatch::new(vec![vec![0.0, 1.0, 2.0], vec![1.0, 2.0, 3.0]])?;
    /// let b = a.joined_c1(&BezierPatch::new(vec![vec![0.0; 4], vec![0.0; 4]])?)?;
    /// assert_eq!(a.join_continuity(&b, 1e-12)?, JoinContinuity::C1);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierPatch::g1_factor`].
    pub fn join_continuity(&self, other: &Self, tol: f64) -> Result<JoinContinuity> {
        let (n, n2) = (self.degree().1 as f64, other.degree().1 as f64);
        Ok(match self.g1_factor(other, tol)? {
            None => JoinContinuity::C0,
            Some(alpha) if n > 0.0 && (alpha - n2 / n).abs() <= tol * (1.0 + alpha) => {
                JoinContinuity::C1
            }
            Some(alpha) => JoinContinuity::G1 { alpha },
        })
    }

    /// `other` moved so that it joins `self` across `v = 1` / `v = 0` with
    /// continuity C1: [`BezierPatch::joined_g1`] with `alpha = n'/n`, so that
    /// `n (b_in − b_i,n−1) = n' (c_i1 − c_i0)` (the degrees across the
    /// boundary may differ).
    ///
    /// # Errors
    /// As [`BezierPatch::joined_g1`].
    pub fn joined_c1(&self, other: &Self) -> Result<Self> {
        let (n, n2) = (self.degree().1, other.degree().1);
        if n == 0 || n2 == 0 {
            return Err(Error::TooShort {
                what: "columns across the boundary",
                needed: 2,
                got: 1,
            });
        }
        self.joined_g1(other, n2 as f64 / n as f64)
    }
}

impl BezierPatch<glam::DVec3> {
    /// The nonparametric patch `(u, v, s(u, v))` of the heights `h[i][j]`
    /// (chapter §6.19): control points `(i/m, j/n, h_ij)` on the regular
    /// grid (the chapter prints `(i/m, j/n)` with the sums the other way
    /// round; the grid must follow the degrees: `i/m` along `u`).
    ///
    /// ```
    /// use casteljau::surface::{BezierPatch, ParamSurface};
    /// let p = BezierPatch::height_field(vec![vec![0.0, 1.0, 0.0], vec![2.0, 2.0, 2.0]])?;
    /// let s = p.eval(0.25, 0.5);
    /// assert_eq!((s.x, s.y), (0.25, 0.5));
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierPatch::new`].
    pub fn height_field(h: Vec<Vec<f64>>) -> Result<Self> {
        let heights = BezierPatch::new(h)?;
        let (rows, cols) = heights.shape();
        let (m, n) = ((rows - 1).max(1) as f64, (cols - 1).max(1) as f64);
        let net = (0..rows)
            .flat_map(|i| (0..cols).map(move |j| (i, j)))
            .map(|(i, j)| glam::DVec3::new(i as f64 / m, j as f64 / n, heights.net()[i * cols + j]))
            .collect();
        BezierPatch::from_net(rows, cols, net)
    }
}
