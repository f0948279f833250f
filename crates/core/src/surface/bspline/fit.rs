//! Fitting B-spline surfaces (lecture §7.6): interpolation of a grid of
//! points by the separable solution (`A E = D`, then `E = C Bᵀ`: curve
//! interpolations along the columns, then along the rows, each a banded
//! system), and least-squares approximation of scattered data, where no
//! Schoenberg-Whitney condition exists (L3002): a rank-deficient system is
//! detected and refused.

use alloc::vec::Vec;

use super::BSplineSurface;
use crate::curve::bspline::{
    KnotVector, Parametrization, interpolate, knots_by_averaging, parametrize,
};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::linalg::least_squares;
use crate::vector::{Vector, check_finite, check_scalars};

/// The parameters of a family of lanes: each lane's parametrization by
/// `method`, averaged over the lanes (so that every lane shares them).
fn averaged<V: Vector>(lanes: &[Vec<V>], method: Parametrization) -> Result<Vec<f64>> {
    let len = lanes[0].len();
    let mut acc = alloc::vec![0.0; len];
    for lane in lanes {
        let t = parametrize(lane, method, Interval::UNIT)?;
        for (a, x) in acc.iter_mut().zip(t) {
            *a += x;
        }
    }
    let n = lanes.len() as f64;
    let mut out: Vec<f64> = acc.into_iter().map(|a| a / n).collect();
    out[0] = 0.0;
    out[len - 1] = 1.0;
    Ok(out)
}

impl<V: Vector> BSplineSurface<V> {
    /// The surface of degrees `(p, q)` through the grid `data[k][l]`
    /// (`K × L` points; row `k` along `v`): parameters by `method` averaged
    /// over the rows and columns, knots by averaging, then the separable
    /// solution of lecture §7.6, curve interpolation along every column and
    /// then along every row of the result. `F(u_k, v_l) = D_kl`.
    ///
    /// ```
    /// use casteljau::curve::bspline::Parametrization;
    /// use casteljau::surface::{BSplineSurface, ParamSurface};
    /// let data: Vec<Vec<f64>> = (0..5).map(|k| (0..4).map(|l| (k * l) as f64).collect()).collect();
    /// let (s, us, vs) = BSplineSurface::interpolate_grid(&data, 3, 2, Parametrization::Uniform)?;
    /// assert!((s.eval(us[2], vs[3]) - 6.0).abs() < 1e-13);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// Returns the surface and the parameters `u_k`, `v_l`.
    ///
    /// # Errors
    /// [`Error::TooShort`] for fewer than `p + 1` rows or `q + 1` columns;
    /// [`Error::LengthMismatch`] for ragged rows; [`Error::NonFinite`];
    /// [`Error::Coincident`] for consecutive equal points under a chordal or
    /// centripetal parametrization; as [`interpolate`].
    pub fn interpolate_grid(
        data: &[Vec<V>],
        p: usize,
        q: usize,
        method: Parametrization,
    ) -> Result<(Self, Vec<f64>, Vec<f64>)> {
        let rows = data.len();
        let cols = data.first().map_or(0, Vec::len);
        // `rows <= p` rather than `rows < p + 1`: a huge degree must not overflow
        if rows <= p || cols <= q || p == 0 || q == 0 {
            return Err(Error::TooShort {
                what: "data grid for the degrees",
                needed: p
                    .max(1)
                    .saturating_add(1)
                    .saturating_mul(q.max(1).saturating_add(1)),
                got: rows.saturating_mul(cols),
            });
        }
        if let Some(r) = data.iter().find(|r| r.len() != cols) {
            return Err(Error::LengthMismatch {
                what: "rows of the data grid",
                expected: cols,
                got: r.len(),
            });
        }
        for r in data {
            check_finite("data grid", r)?;
        }
        let columns: Vec<Vec<V>> = (0..cols)
            .map(|l| data.iter().map(|r| r[l]).collect())
            .collect();
        let us = averaged(&columns, method)?;
        let vs = averaged(data, method)?;
        let (ku, kv) = (knots_by_averaging(&us, p)?, knots_by_averaging(&vs, q)?);
        // A E = D: every column through the u parameters
        let e: Vec<Vec<V>> = columns
            .iter()
            .map(|c| Ok(interpolate(c, &us, p, Some(ku.clone()))?.points().to_vec()))
            .collect::<Result<_>>()?;
        // E = C Bᵀ: every row of E through the v parameters
        let mut net = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            let row: Vec<V> = e.iter().map(|c| c[i]).collect();
            net.extend_from_slice(interpolate(&row, &vs, q, Some(kv.clone()))?.points());
        }
        Ok((BSplineSurface::new(ku, kv, net)?, us, vs))
    }

    /// The surface on the knot vectors `ku`, `kv` that minimizes
    /// `Σ ‖F(u_k, v_k) − d_k‖²` over the scattered data `(u_k, v_k, d_k)`
    /// (lecture §7.6, the tensor-product basis `A_i(u) B_j(v)`), by
    /// Householder QR. There is no Schoenberg-Whitney condition for
    /// surfaces: whether the data determine every control point is found
    /// from the factorization, and a rank-deficient system (a basis
    /// function without enough data in its support) is refused.
    /// O(K (N M)²).
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] for a parameter
    /// outside the domain; [`Error::Singular`] when the data leave control
    /// points undetermined.
    pub fn fit_scattered(data: &[(f64, f64, V)], ku: KnotVector, kv: KnotVector) -> Result<Self> {
        let (nu, nv) = (ku.control_count(), kv.control_count());
        let cols = nu.checked_mul(nv).ok_or(Error::TooLarge {
            what: "least-squares system",
            requested: usize::MAX,
        })?;
        let (du, dv) = (ku.domain(), kv.domain());
        let (n, m) = (ku.degree(), kv.degree());
        // a dense system: refuse what would not fit in memory or finish
        const MAX_ENTRIES: usize = 1 << 26;
        let entries = data.len().saturating_mul(cols);
        if entries > MAX_ENTRIES || cols > 1 << 12 {
            return Err(Error::TooLarge {
                what: "least-squares surface system (data times control points)",
                requested: entries,
            });
        }
        let mut a = alloc::vec![0.0; entries];
        let mut b = Vec::with_capacity(data.len());
        let mut bu = alloc::vec![0.0; n + 1];
        let mut bv = alloc::vec![0.0; m + 1];
        for (k, &(u, v, d)) in data.iter().enumerate() {
            check_scalars("data parameters", &[u, v])?;
            check_finite("data points", &[d])?;
            for (x, dom) in [(u, du), (v, dv)] {
                if !dom.contains(x) {
                    return Err(Error::ParameterOutOfRange {
                        what: "data parameter (outside the domain)",
                        value: x,
                    });
                }
            }
            let (ju, jv) = (ku.span_clamped(u), kv.span_clamped(v));
            crate::kernel::basis_funs(ku.knots(), n, ju, u, &mut bu)?;
            crate::kernel::basis_funs(kv.knots(), m, jv, v, &mut bv)?;
            for (a_i, &x) in bu.iter().enumerate() {
                for (b_j, &y) in bv.iter().enumerate() {
                    a[k * cols + (ju - n + a_i) * nv + (jv - m + b_j)] = x * y;
                }
            }
            b.push(d);
        }
        let net = least_squares(
            a,
            data.len(),
            cols,
            b,
            "least-squares surface: the data leave control points undetermined (no Schoenberg-Whitney condition holds for surfaces)",
        )?;
        BSplineSurface::new(ku, kv, net)
    }
}
