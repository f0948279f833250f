//! Tensor-product B-spline surfaces (lecture §7.4-7.5, Def. 7.2):
//! `F(u, v) = Σ_i Σ_j N_i^{n,T}(u) N_j^{m,S}(v) d_ij` over
//! `[t_n, t_N] × [s_m, s_M]`. Evaluation and derivatives use the kernel's
//! basis functions on the span of each direction; knot insertion,
//! refinement, removal, degree elevation and the conversion to Bézier
//! patches are the curve operations applied to every row or column
//! ([`ops`]); extrusion, ruled surfaces, surfaces of revolution and
//! skinning are in [`construct`].

pub mod construct;
pub mod fit;
pub mod hierarchical;
pub mod ops;

use alloc::vec::Vec;

use crate::curve::bspline::{BSplineCurve, KnotVector};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::{basis_derivs_on_span, basis_on_span, with_zeroed};
use crate::surface::traits::{ParamSurface, ParamSurfaceDeriv, check_grid};
use crate::vector::{Vector, check_finite};

/// A B-spline surface: knot vectors in `u` and `v` and the net `d_ij` of
/// `N × M` points stored row by row (row `i` holds the points of `u`
/// index `i`).
///
/// ```
/// use casteljau::KnotVector;
/// use casteljau::surface::{BSplineSurface, ParamSurface};
/// // a biquadratic surface over a 4 × 3 net: the height is i·j
/// let ku = KnotVector::clamped(4, 2, 0.0, 1.0)?;
/// let kv = KnotVector::clamped(3, 2, 0.0, 1.0)?;
/// let net = (0..4).flat_map(|i| (0..3).map(move |j| (i * j) as f64)).collect();
/// let s = BSplineSurface::new(ku, kv, net)?;
/// // clamped knots interpolate the corners (lecture Thm. 7.3(c))
/// assert_eq!((s.eval(0.0, 0.0), s.eval(1.0, 1.0)), (0.0, 6.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        try_from = "SurfaceData<V>",
        into = "SurfaceData<V>",
        bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct BSplineSurface<V: Vector> {
    ku: KnotVector,
    kv: KnotVector,
    net: Vec<V>,
}

/// The serialized form of a [`BSplineSurface`]: validated when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned")]
struct SurfaceData<V: Vector> {
    knots_u: KnotVector,
    knots_v: KnotVector,
    net: Vec<V>,
}

#[cfg(feature = "serde")]
impl<V: Vector> TryFrom<SurfaceData<V>> for BSplineSurface<V> {
    type Error = Error;
    fn try_from(d: SurfaceData<V>) -> Result<Self> {
        BSplineSurface::new(d.knots_u, d.knots_v, d.net)
    }
}

#[cfg(feature = "serde")]
impl<V: Vector> From<BSplineSurface<V>> for SurfaceData<V> {
    fn from(s: BSplineSurface<V>) -> Self {
        SurfaceData {
            knots_u: s.ku,
            knots_v: s.kv,
            net: s.net,
        }
    }
}

/// The most basis values a direction keeps on the stack (degree 15).
const STACK: usize = 16;

/// The most basis values and derivatives of one direction kept on the
/// stack (orders below 8 at degree 15).
const TABLE: usize = 8 * STACK;

impl<V: Vector> BSplineSurface<V> {
    /// A surface from its knot vectors and its net, row by row
    /// (`ku.control_count()` rows of `kv.control_count()` points).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the net has that many points;
    /// [`Error::NonFinite`] for a non-finite coordinate.
    pub fn new(ku: KnotVector, kv: KnotVector, net: Vec<V>) -> Result<Self> {
        let expected =
            ku.control_count()
                .checked_mul(kv.control_count())
                .ok_or(Error::TooLarge {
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
        Ok(BSplineSurface { ku, kv, net })
    }

    /// The knot vector in `u`.
    pub fn knots_u(&self) -> &KnotVector {
        &self.ku
    }

    /// The knot vector in `v`.
    pub fn knots_v(&self) -> &KnotVector {
        &self.kv
    }

    /// The degrees `(n, m)`.
    pub fn degree(&self) -> (usize, usize) {
        (self.ku.degree(), self.kv.degree())
    }

    /// The net, row by row.
    pub fn net(&self) -> &[V] {
        &self.net
    }

    /// The shape `(N, M)` of the net.
    pub fn shape(&self) -> (usize, usize) {
        (self.ku.control_count(), self.kv.control_count())
    }

    /// Control point `d_ij`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`].
    pub fn point(&self, i: usize, j: usize) -> Result<V> {
        let (rows, cols) = self.shape();
        if i >= rows || j >= cols {
            return Err(Error::IndexOutOfRange {
                what: "control net",
                index: i.saturating_mul(cols).saturating_add(j),
                len: self.net.len(),
            });
        }
        Ok(self.net[i * cols + j])
    }

    /// Moves `d_ij` to `p`: the surface changes only over the support
    /// `[t_i, t_{i+n+1}] × [s_j, s_{j+m+1}]` ([`BSplineSurface::support`]).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::NonFinite`].
    pub fn set_point(&mut self, i: usize, j: usize, p: V) -> Result<()> {
        self.point(i, j)?;
        check_finite("control point", &[p])?;
        let cols = self.shape().1;
        self.net[i * cols + j] = p;
        Ok(())
    }

    /// The parameter rectangle that control point `d_ij` influences (local
    /// support, lecture Thm. 7.3).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`].
    pub fn support(&self, i: usize, j: usize) -> Result<(Interval, Interval)> {
        self.point(i, j)?;
        Ok((self.ku.support(i)?, self.kv.support(j)?))
    }

    /// The control points whose convex hull holds the surface over the span
    /// pair of `(u, v)` (the local convex hull, lecture Thm. 7.3(a)): rows
    /// `i..=i+n` and columns `j..=j+m`, returned as `(i, j)`.
    pub fn local_hull(
        &self,
        u: f64,
        v: f64,
    ) -> (
        core::ops::RangeInclusive<usize>,
        core::ops::RangeInclusive<usize>,
    ) {
        (self.ku.active_controls(u), self.kv.active_controls(v))
    }

    /// `∂^{ku+kv} F / ∂u^{ku} ∂v^{kv}` at `(u, v)`: the non-zero basis
    /// functions (and their derivatives) of both directions on the spans of
    /// `u` and `v` (lecture eq. 4.3), then the `(n+1)(m+1)` points of the
    /// span pair weighted by the products of the two (the tensor product of
    /// two de Boor evaluations as one sum, whose cost does not depend on the
    /// order). Outside the domain the end spans extrapolate. O(n² + m² + n m); no allocation
    /// below degree 16.
    pub fn deriv(&self, u: f64, v: f64, du: usize, dv: usize) -> V {
        let (n, m) = self.degree();
        if du > n || dv > m {
            return V::zero();
        }
        let (ju, jv) = (self.ku.span_clamped(u), self.kv.span_clamped(v));
        let (tu, tv) = (self.ku.knots(), self.kv.knots());
        let cols = self.shape().1;
        let sum = |bu: &[f64], bv: &[f64]| {
            let mut acc = V::zero();
            for (a, &nu) in bu.iter().enumerate() {
                let row = (ju - n + a) * cols + jv - m;
                let mut inner = V::zero();
                for (b, &nv) in bv.iter().enumerate() {
                    inner += self.net[row + b] * nv;
                }
                acc += inner * nu;
            }
            acc
        };
        with_zeroed::<f64, TABLE, V>((du + 1) * (n + 1), 0.0, |bu| {
            with_zeroed::<f64, TABLE, V>((dv + 1) * (m + 1), 0.0, |bv| {
                basis_values(tu, n, ju, u, du, bu);
                basis_values(tv, m, jv, v, dv, bv);
                sum(&bu[du * (n + 1)..], &bv[dv * (m + 1)..])
            })
        })
    }

    /// The partials `F^(i, j)`, `i ≤ a`, `j ≤ b`, at `(u, v)` into
    /// `out[i·(b+1) + j]`: the basis derivatives of each direction once
    /// (lecture eq. 4.3), then one pass over the `(n+1)(m+1)` points of the
    /// span pair. Partials past the degree are zero. No allocation below
    /// degree 16 and orders below 8.
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// use casteljau::surface::BSplineSurface;
    /// let ku = KnotVector::clamped(4, 2, 0.0, 1.0)?;
    /// let kv = KnotVector::clamped(5, 3, 0.0, 1.0)?;
    /// let net = (0..20).map(|k| ((k * k) % 7) as f64).collect();
    /// let s = BSplineSurface::new(ku, kv, net)?;
    /// let mut t = [0.0; 2 * 4];
    /// s.partial_table(0.3, 0.6, 1, 3, &mut t)?;
    /// for (i, j) in [(0, 0), (1, 0), (0, 2), (1, 3)] {
    ///     assert!((t[i * 4 + j] - s.deriv(0.3, 0.6, i, j)).abs() < 1e-12);
    /// }
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `(a+1)(b+1)` points.
    pub fn partial_table(&self, u: f64, v: f64, a: usize, b: usize, out: &mut [V]) -> Result<()> {
        crate::surface::traits::check_table(a, b, out.len())?;
        out.fill(V::zero());
        let (n, m) = self.degree();
        let (da, db) = (a.min(n), b.min(m));
        let (ju, jv) = (self.ku.span_clamped(u), self.kv.span_clamped(v));
        let (tu, tv) = (self.ku.knots(), self.kv.knots());
        let cols = self.shape().1;
        let mut fill = |bu: &[f64], bv: &[f64], inner: &mut [V]| {
            for r in 0..=n {
                let row = (ju - n + r) * cols + jv - m;
                for (j, x) in inner.iter_mut().enumerate() {
                    let mut acc = V::zero();
                    for c in 0..=m {
                        acc += self.net[row + c] * bv[j * (m + 1) + c];
                    }
                    *x = acc;
                }
                for i in 0..=da {
                    let w = bu[i * (n + 1) + r];
                    for (j, x) in inner.iter().enumerate() {
                        out[i * (b + 1) + j] += *x * w;
                    }
                }
            }
        };
        with_zeroed::<f64, TABLE, ()>((da + 1) * (n + 1), 0.0, |bu| {
            with_zeroed::<f64, TABLE, ()>((db + 1) * (m + 1), 0.0, |bv| {
                with_zeroed::<V, 8, ()>(db + 1, V::zero(), |inner| {
                    basis_values(tu, n, ju, u, da, bu);
                    basis_values(tv, m, jv, v, db, bv);
                    fill(bu, bv, inner);
                });
            });
        });
        Ok(())
    }

    /// The point at `(u, v)` ([`BSplineSurface::deriv`] of order 0).
    pub fn eval(&self, u: f64, v: f64) -> V {
        self.deriv(u, v, 0, 0)
    }

    /// `F` on the grid `us × vs` into `out`, row by row: the spans and
    /// basis functions of every `v` once, then for each `u` the curve of
    /// the row `F(u, ·)` (its control points, the columns combined by the
    /// basis of `u`), evaluated at every `v` from the stored basis.
    /// O(|us| N n + |vs| m² + |us| |vs| m); no allocation per point.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `|us|·|vs|` points;
    /// [`Error::NonFinite`] for a non-finite parameter.
    pub fn eval_grid(&self, us: &[f64], vs: &[f64], out: &mut [V]) -> Result<()> {
        self.eval_grid_map(us, vs, out, |p| p)
    }

    /// [`BSplineSurface::eval_grid`] with every point passed through `map`
    /// on its way out (the projection of a NURBS surface's homogeneous
    /// points).
    pub(crate) fn eval_grid_map<W>(
        &self,
        us: &[f64],
        vs: &[f64],
        out: &mut [W],
        map: impl Fn(V) -> W,
    ) -> Result<()> {
        check_grid(us, vs, out.len())?;
        let (n, m) = self.degree();
        let cols = self.shape().1;
        let (tu, tv) = (self.ku.knots(), self.kv.knots());
        let mut left = alloc::vec![0.0; n.max(m) + 1];
        let mut right = left.clone();
        // the v basis, once
        let mut vspan = Vec::with_capacity(vs.len());
        let mut vbasis = alloc::vec![0.0; vs.len() * (m + 1)];
        for (l, &v) in vs.iter().enumerate() {
            let jv = self.kv.span_clamped(v);
            basis_on_span(
                tv,
                m,
                jv,
                v,
                &mut vbasis[l * (m + 1)..(l + 1) * (m + 1)],
                &mut left[..=m],
                &mut right[..=m],
            );
            vspan.push(jv - m);
        }
        let mut bu = alloc::vec![0.0; n + 1];
        let mut row = alloc::vec![V::zero(); cols];
        for (k, &u) in us.iter().enumerate() {
            let ju = self.ku.span_clamped(u);
            basis_on_span(tu, n, ju, u, &mut bu, &mut left[..=n], &mut right[..=n]);
            // the row curve's control points: the columns combined along u
            for (j, r) in row.iter_mut().enumerate() {
                let mut acc = V::zero();
                for (a, &w) in bu.iter().enumerate() {
                    acc += self.net[(ju - n + a) * cols + j] * w;
                }
                *r = acc;
            }
            let line = &mut out[k * vs.len()..(k + 1) * vs.len()];
            for (l, o) in line.iter_mut().enumerate() {
                let (j0, b) = (vspan[l], &vbasis[l * (m + 1)..(l + 1) * (m + 1)]);
                let mut acc = V::zero();
                for (c, &w) in b.iter().enumerate() {
                    acc += row[j0 + c] * w;
                }
                *o = map(acc);
            }
        }
        Ok(())
    }

    /// `[F, F_u, F_v]` on the grid `us × vs` into `out`, row by row: the
    /// spans and the basis functions with their first derivatives of every
    /// `v` once, then for each `u` the two row curves `F(u, ·)` and
    /// `F_u(u, ·)` (the columns combined by the basis of `u` and by its
    /// derivative), each evaluated at every `v` from the stored basis and
    /// its derivative (lecture eq. 4.3 along both directions). What a
    /// tessellation with normals needs, at a few multiply-adds per point.
    ///
    /// ```
    /// use casteljau::KnotVector;
    /// use casteljau::surface::{BSplineSurface, ParamSurfaceDeriv};
    /// let k = KnotVector::clamped(5, 3, 0.0, 1.0)?;
    /// let s = BSplineSurface::new(k.clone(), k, (0..25).map(|x| ((x * 7) % 11) as f64).collect())?;
    /// let (us, vs) = ([0.0, 0.3, 1.0], [0.2, 0.5]);
    /// let mut out = vec![[0.0; 3]; 6];
    /// s.eval_grid_partials(&us, &vs, &mut out)?;
    /// let [f, fu, fv] = out[1 * 2 + 1]; // (0.3, 0.5)
    /// assert!((f - s.deriv(0.3, 0.5, 0, 0)).abs() < 1e-12);
    /// assert!((fu - s.deriv(0.3, 0.5, 1, 0)).abs() < 1e-11);
    /// assert!((fv - s.deriv(0.3, 0.5, 0, 1)).abs() < 1e-11);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BSplineSurface::eval_grid`].
    pub fn eval_grid_partials(&self, us: &[f64], vs: &[f64], out: &mut [[V; 3]]) -> Result<()> {
        check_grid(us, vs, out.len())?;
        let (n, m) = self.degree();
        let cols = self.shape().1;
        let (tu, tv) = (self.ku.knots(), self.kv.knots());
        // the v basis and its derivative, once: rows 0 and 1 of m + 1
        let w = m + 1;
        let mut vspan = Vec::with_capacity(vs.len());
        let mut vbasis = alloc::vec![0.0; vs.len() * 2 * w];
        for (l, &v) in vs.iter().enumerate() {
            let jv = self.kv.span_clamped(v);
            basis_derivs_on_span(tv, m, jv, v, 1, &mut vbasis[l * 2 * w..(l + 1) * 2 * w]);
            vspan.push(jv - m);
        }
        let mut bu = alloc::vec![0.0; 2 * (n + 1)];
        let (mut row, mut row_u) = (alloc::vec![V::zero(); cols], alloc::vec![V::zero(); cols]);
        for (k, &u) in us.iter().enumerate() {
            let ju = self.ku.span_clamped(u);
            basis_derivs_on_span(tu, n, ju, u, 1, &mut bu);
            let (b0, b1) = bu.split_at(n + 1);
            for j in 0..cols {
                let (mut acc, mut acc_u) = (V::zero(), V::zero());
                for a in 0..=n {
                    let p = self.net[(ju - n + a) * cols + j];
                    acc += p * b0[a];
                    acc_u += p * b1[a];
                }
                row[j] = acc;
                row_u[j] = acc_u;
            }
            let line = &mut out[k * vs.len()..(k + 1) * vs.len()];
            for (l, o) in line.iter_mut().enumerate() {
                let j0 = vspan[l];
                let (c0, c1) = vbasis[l * 2 * w..(l + 1) * 2 * w].split_at(w);
                let (mut f, mut fu, mut fv) = (V::zero(), V::zero(), V::zero());
                for c in 0..w {
                    f += row[j0 + c] * c0[c];
                    fu += row_u[j0 + c] * c0[c];
                    fv += row[j0 + c] * c1[c];
                }
                *o = [f, fu, fv];
            }
        }
        Ok(())
    }

    /// The isoparametric curve `v ↦ F(u0, v)`: a B-spline in `v` whose
    /// points are the columns evaluated at `u0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `u0`.
    pub fn iso_u(&self, u0: f64) -> Result<BSplineCurve<V>> {
        crate::vector::check_scalar("parameter u", u0)?;
        let (rows, cols) = self.shape();
        let pts = (0..cols)
            .map(|j| {
                let col = (0..rows).map(|i| self.net[i * cols + j]).collect();
                BSplineCurve::from_parts(self.ku.clone(), col).eval(u0)
            })
            .collect();
        BSplineCurve::new(self.kv.clone(), pts)
    }

    /// The isoparametric curve `u ↦ F(u, v0)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `v0`.
    pub fn iso_v(&self, v0: f64) -> Result<BSplineCurve<V>> {
        crate::vector::check_scalar("parameter v", v0)?;
        let (rows, cols) = self.shape();
        let pts = (0..rows)
            .map(|i| {
                BSplineCurve::from_parts(
                    self.kv.clone(),
                    self.net[i * cols..(i + 1) * cols].to_vec(),
                )
                .eval(v0)
            })
            .collect();
        BSplineCurve::new(self.ku.clone(), pts)
    }
}

/// Rows `0..=d` of the basis derivatives on span `j` into `out`
/// (`(d + 1) × (n + 1)` values).
fn basis_values(t: &[f64], n: usize, j: usize, u: f64, d: usize, out: &mut [f64]) {
    if d == 0 {
        with_zeroed::<f64, STACK, ()>(n + 1, 0.0, |left| {
            with_zeroed::<f64, STACK, ()>(n + 1, 0.0, |right| {
                basis_on_span(t, n, j, u, &mut out[..=n], left, right);
            });
        });
    } else {
        basis_derivs_on_span(t, n, j, u, d, &mut out[..(d + 1) * (n + 1)]);
    }
}

impl<V: Vector> ParamSurface for BSplineSurface<V> {
    type Point = V;
    fn domain(&self) -> (Interval, Interval) {
        (self.ku.domain(), self.kv.domain())
    }
    fn eval(&self, u: f64, v: f64) -> V {
        BSplineSurface::eval(self, u, v)
    }
    fn eval_grid(&self, us: &[f64], vs: &[f64], out: &mut [V]) -> Result<()> {
        BSplineSurface::eval_grid(self, us, vs, out)
    }
}

impl<V: Vector> ParamSurfaceDeriv for BSplineSurface<V> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        BSplineSurface::deriv(self, u, v, ku, kv)
    }

    fn partial_table(&self, u: f64, v: f64, a: usize, b: usize, out: &mut [V]) -> Result<()> {
        BSplineSurface::partial_table(self, u, v, a, b, out)
    }

    fn derivs(&self, u: f64, v: f64, order: usize, out: &mut [V]) -> Result<()> {
        crate::surface::traits::check_derivs(order, out.len())?;
        if order <= 2 {
            let mut t = [V::zero(); 9];
            let t = &mut t[..(order + 1) * (order + 1)];
            self.partial_table(u, v, order, order, t)?;
            crate::surface::traits::derivs_from_table(t, order, out);
        } else {
            let mut t = alloc::vec![V::zero(); (order + 1) * (order + 1)];
            self.partial_table(u, v, order, order, &mut t)?;
            crate::surface::traits::derivs_from_table(&t, order, out);
        }
        Ok(())
    }

    fn eval_grid_partials(&self, us: &[f64], vs: &[f64], out: &mut [[V; 3]]) -> Result<()> {
        BSplineSurface::eval_grid_partials(self, us, vs, out)
    }
}

#[cfg(test)]
mod tests;
