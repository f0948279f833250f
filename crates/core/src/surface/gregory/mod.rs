//! The Gregory patch (chapter §6.26-6.26.1): a bicubic whose four inner
//! points are split into twins, `P_ij0` and `P_ij1`, blended by rational
//! functions of `(u, v)` so that each twin shapes one boundary alone:
//!
//! - `Q11 = (u P110 + v P111)/(u + v)`,
//! - `Q21 = ((1−u) P210 + v P211)/(1 − u + v)`,
//! - `Q12 = (u P120 + (1−v) P121)/(u + 1 − v)`,
//! - `Q22 = ((1−u) P220 + (1−v) P221)/(2 − u − v)`,
//!
//! and `G(u, v) = Σ B_i³(u) B_j³(v) Q_ij(u, v)` with the twelve boundary
//! `Q_ij = P_ij` (the index `i` along `u`: the chapter prints the sum the
//! other way round, L1856, while its blends assume this order). Each blend
//! is `Q = P_s + λ(x, y) (P_t − P_s)` with `λ = x/(x + y)` in reflected
//! coordinates, whose partials of every order are closed forms, so the
//! patch has exact partials of every order (the chapter's first partials,
//! L1870, with four of its eight signs corrected). At its own corner a
//! blend is 0/0; its Bernstein weight vanishes there, and the value and
//! first partials have limits, which are returned; the twist (and higher
//! mixed partials) is not defined at the corners: there the twins' mean is
//! used.

use super::bezier::BezierPatch;
use super::traits::{ParamSurface, ParamSurfaceDeriv};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::poly::binomial;
use crate::vector::{Vector, check_finite};

/// A Gregory patch: the 4 × 4 net of a bicubic whose inner points are
/// replaced by twins.
///
/// ```
/// use casteljau::surface::{GregoryPatch, ParamSurface};
/// use glam::DVec3;
/// // chapter §6.26 [derived]: a flat grid with the twin of P11 pulled apart
/// let mut g = GregoryPatch::flat_grid();
/// g.set_twin(1, 1, [DVec3::new(1.0, 1.0, 1.0), DVec3::new(1.0, 1.0, -1.0)])?;
/// assert_eq!(g.eval(0.25, 0.75), DVec3::new(0.75, 2.25, -243.0 / 8192.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct GregoryPatch<V: Vector> {
    /// The 16 points of the bicubic net, row by row; the inner four are
    /// the means of their twins (kept for [`GregoryPatch::net`]).
    net: [V; 16],
    /// The twins of the inner points `(1,1), (2,1), (1,2), (2,2)`: `[P_ij0, P_ij1]`.
    twins: [[V; 2]; 4],
}

/// The slot of inner point `(i, j)` among the twins.
fn slot(i: usize, j: usize) -> Option<usize> {
    match (i, j) {
        (1, 1) => Some(0),
        (2, 1) => Some(1),
        (1, 2) => Some(2),
        (2, 2) => Some(3),
        _ => None,
    }
}

/// The reflected coordinates of inner blend `k` at `(u, v)`: `x` (the
/// weight of the twin `P_ij0` is `x/(x + y)`) and `y`, each with whether it
/// runs against its parameter (`x = 1 − u`, `y = 1 − v`).
fn reflected(k: usize, u: f64, v: f64) -> (f64, bool, f64, bool) {
    match k {
        0 => (u, false, v, false),
        1 => (1.0 - u, true, v, false),
        2 => (u, false, 1.0 - v, true),
        _ => (1.0 - u, true, 1.0 - v, true),
    }
}

/// The weights of the twins `P_ij0` in the blends `Q_ij(u, v)` of the inner
/// points `(1,1), (2,1), (1,2), (2,2)` (chapter §6.26): `u/(u + v)`,
/// `(1 − u)/(1 − u + v)`, `u/(u + 1 − v)`, `(1 − u)/(2 − u − v)`; the twin
/// `P_ij1` has the rest. At a blend's own corner, where it is 0/0, the
/// weight is ½.
///
/// ```
/// let w = casteljau::surface::gregory::twin_weights(0.25, 0.75);
/// assert_eq!(w, [0.25, 0.5, 0.5, 0.75]);
/// ```
pub fn twin_weights(u: f64, v: f64) -> [f64; 4] {
    core::array::from_fn(|k| {
        let (x, _, y, _) = reflected(k, u, v);
        lambda(x, y, 0, 0)
    })
}

/// `∂_x^a ∂_y^b λ` for `λ(x, y) = x/(x + y) = 1 − y g`, `g = (x + y)^{-1}`,
/// whose partials of total order `n` are `(−1)^n n! (x + y)^{−n−1}`:
/// `∂^{a,b} (y g) = y g^{(a+b)} + b g^{(a+b−1)}`. At `x + y = 0` (the
/// blend's corner) the value is ½ and every partial 0.
fn lambda(x: f64, y: f64, a: usize, b: usize) -> f64 {
    let s = x + y;
    if s == 0.0 {
        return if a + b == 0 { 0.5 } else { 0.0 };
    }
    if a + b == 0 {
        return x / s;
    }
    let g = |n: usize| -> f64 {
        let mut f = if n.is_multiple_of(2) { 1.0 } else { -1.0 };
        for k in 1..=n {
            f *= k as f64 / s;
        }
        f / s
    };
    let n = a + b;
    let yg = y * g(n) + if b > 0 { b as f64 * g(n - 1) } else { 0.0 };
    -yg
}

impl<V: Vector> GregoryPatch<V> {
    /// The Gregory patch of a bicubic Bézier patch: every twin equal to its
    /// inner point, so that the two surfaces are equal.
    ///
    /// # Errors
    /// [`Error::InvalidDegree`] unless the patch is bicubic.
    pub fn from_bicubic(p: &BezierPatch<V>) -> Result<Self> {
        if p.degree() != (3, 3) {
            return Err(Error::InvalidDegree {
                degree: p.degree().0.max(p.degree().1),
                requested: 3,
            });
        }
        let mut net = [V::zero(); 16];
        net.copy_from_slice(p.net());
        let twin = |i: usize, j: usize| [net[i * 4 + j]; 2];
        Ok(GregoryPatch {
            net,
            twins: [twin(1, 1), twin(2, 1), twin(1, 2), twin(2, 2)],
        })
    }

    /// A Gregory patch from its 20 points: the bicubic net `net` (16 points
    /// row by row, whose inner four are ignored) and the twins
    /// `[P_ij0, P_ij1]` of the inner points `(1,1), (2,1), (1,2), (2,2)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite point.
    pub fn new(net: [V; 16], twins: [[V; 2]; 4]) -> Result<Self> {
        check_finite("Gregory boundary points", &net)?;
        check_finite("Gregory twin points", twins.as_flattened())?;
        let mut g = GregoryPatch { net, twins };
        for (k, (i, j)) in [(1, 1), (2, 1), (1, 2), (2, 2)].into_iter().enumerate() {
            g.net[i * 4 + j] = (twins[k][0] + twins[k][1]) * 0.5;
        }
        Ok(g)
    }

    /// Twin pair `[P_ij0, P_ij1]` of inner point `(i, j)`, `i, j ∈ {1, 2}`:
    /// `P_ij0` shapes the cross-derivative across the boundary `v = 0` or
    /// `v = 1` next to it, `P_ij1` the one across `u = 0` or `u = 1`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a boundary point.
    pub fn twin(&self, i: usize, j: usize) -> Result<[V; 2]> {
        slot(i, j)
            .map(|k| self.twins[k])
            .ok_or(Error::IndexOutOfRange {
                what: "inner points of a Gregory patch",
                index: i * 4 + j,
                len: 16,
            })
    }

    /// Sets twin pair `(i, j)`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a boundary point; [`Error::NonFinite`].
    pub fn set_twin(&mut self, i: usize, j: usize, pair: [V; 2]) -> Result<()> {
        let k = slot(i, j).ok_or(Error::IndexOutOfRange {
            what: "inner points of a Gregory patch",
            index: i * 4 + j,
            len: 16,
        })?;
        check_finite("twin points", &pair)?;
        self.twins[k] = pair;
        self.net[i * 4 + j] = (pair[0] + pair[1]) * 0.5;
        Ok(())
    }

    /// Moves boundary point `(i, j)` (12 of the 16).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for an inner point or beyond the net;
    /// [`Error::NonFinite`].
    pub fn set_boundary(&mut self, i: usize, j: usize, p: V) -> Result<()> {
        if i > 3 || j > 3 || slot(i, j).is_some() {
            return Err(Error::IndexOutOfRange {
                what: "boundary points of a Gregory patch",
                index: i.saturating_mul(4).saturating_add(j),
                len: 16,
            });
        }
        check_finite("boundary point", &[p])?;
        self.net[i * 4 + j] = p;
        Ok(())
    }

    /// The 16 points, row by row, the inner ones the means of their twins.
    pub fn net(&self) -> &[V; 16] {
        &self.net
    }

    /// Whether every twin pair is equal: then the patch is the bicubic of
    /// [`GregoryPatch::net`].
    pub fn is_bicubic(&self) -> bool {
        self.twins.iter().all(|t| t[0] == t[1])
    }

    /// The bicubic net the patch uses at `(u, v)`: the twelve boundary
    /// points and the four blended inner points `Q_ij(u, v)` (chapter
    /// §6.26), row by row. `G(u, v)` is the bicubic Bézier patch of this
    /// net evaluated at `(u, v)`, which is how the editor draws its de
    /// Casteljau construction. At a blend's own corner the blend is the
    /// twins' mean.
    ///
    /// ```
    /// use casteljau::surface::{BezierPatch, GregoryPatch, ParamSurface};
    /// use glam::DVec3;
    /// let mut g = GregoryPatch::flat_grid();
    /// g.set_twin(1, 1, [DVec3::new(1.0, 1.0, 1.0), DVec3::new(1.0, 1.0, -1.0)])?;
    /// let (u, v) = (0.25, 0.75);
    /// let net = g.blended_net(u, v);
    /// // Q11 = (u P110 + v P111)/(u + v): a quarter of the way from P111 to P110
    /// assert_eq!(net[5], DVec3::new(1.0, 1.0, -0.5));
    /// let at = BezierPatch::from_net(4, 4, net.to_vec())?.eval(u, v);
    /// assert!((at - g.eval(u, v)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn blended_net(&self, u: f64, v: f64) -> [V; 16] {
        let mut net = self.net;
        for (k, (i, j)) in [(1, 1), (2, 1), (1, 2), (2, 2)].into_iter().enumerate() {
            net[i * 4 + j] = self.blend(k, u, v, 0, 0);
        }
        net
    }

    /// The partial `∂^{a+b} Q_ij / ∂u^a ∂v^b` of inner blend `k`.
    fn blend(&self, k: usize, u: f64, v: f64, a: usize, b: usize) -> V {
        let [p0, p1] = self.twins[k];
        let (x, flip_u, y, flip_v) = reflected(k, u, v);
        // d/du = −d/dx where x = 1 − u: one sign per order
        let odd = (flip_u && a % 2 == 1) != (flip_v && b % 2 == 1);
        let l = if odd {
            -lambda(x, y, a, b)
        } else {
            lambda(x, y, a, b)
        };
        if a + b == 0 {
            p1 + (p0 - p1) * l
        } else {
            (p0 - p1) * l
        }
    }

    /// `∂^{a+b} G / ∂u^a ∂v^b` at `(u, v)` by the Leibniz rule over the
    /// Bernstein factors and the blends; NaN for an order above
    /// [`MAX_DERIVATIVE_ORDER`](crate::curve::rational::MAX_DERIVATIVE_ORDER)
    /// in either direction (the blends are rational: every order is
    /// nonzero, at a cost that grows with it).
    pub fn deriv(&self, u: f64, v: f64, a: usize, b: usize) -> V {
        use crate::curve::rational::MAX_DERIVATIVE_ORDER;
        if a > MAX_DERIVATIVE_ORDER || b > MAX_DERIVATIVE_ORDER {
            return crate::vector::nan();
        }
        let mut bu = [[0.0f64; 4]; 4];
        let mut bv = [[0.0f64; 4]; 4];
        for k in 0..4 {
            for d in 0..=a.min(3) {
                bu[d][k] = bernstein3(k, u, d);
            }
            for d in 0..=b.min(3) {
                bv[d][k] = bernstein3(k, v, d);
            }
        }
        let mut acc = V::zero();
        for i in 0..4 {
            for j in 0..4 {
                match slot(i, j) {
                    None => {
                        if a <= 3 && b <= 3 {
                            acc += self.net[i * 4 + j] * (bu[a][i] * bv[b][j]);
                        }
                    }
                    Some(k) => {
                        for al in 0..=a.min(3) {
                            for be in 0..=b.min(3) {
                                let c = binomial(a, al) * binomial(b, be) * bu[al][i] * bv[be][j];
                                if c != 0.0 {
                                    acc += self.blend(k, u, v, a - al, b - be) * c;
                                }
                            }
                        }
                    }
                }
            }
        }
        acc
    }

    /// `G(u, v)`.
    pub fn eval(&self, u: f64, v: f64) -> V {
        self.deriv(u, v, 0, 0)
    }
}

impl GregoryPatch<glam::DVec3> {
    /// The flat grid `P_ij = (i, j, 0)` with equal twins (the chapter's
    /// test grid, §6.26).
    pub fn flat_grid() -> Self {
        let at = |k: usize| glam::DVec3::new((k / 4) as f64, (k % 4) as f64, 0.0);
        let net: [glam::DVec3; 16] = core::array::from_fn(at);
        let twin = |i: usize, j: usize| [at(i * 4 + j); 2];
        GregoryPatch {
            net,
            twins: [twin(1, 1), twin(2, 1), twin(1, 2), twin(2, 2)],
        }
    }
}

/// The `d`-th derivative of `B_k³` at `x`.
fn bernstein3(k: usize, x: f64, d: usize) -> f64 {
    let y = 1.0 - x;
    match (k, d) {
        (0, 0) => y * y * y,
        (1, 0) => 3.0 * x * y * y,
        (2, 0) => 3.0 * x * x * y,
        (3, 0) => x * x * x,
        (0, 1) => -3.0 * y * y,
        (1, 1) => 3.0 * y * (y - 2.0 * x),
        (2, 1) => 3.0 * x * (2.0 * y - x),
        (3, 1) => 3.0 * x * x,
        (0, 2) => 6.0 * y,
        (1, 2) => 6.0 * (3.0 * x - 2.0),
        (2, 2) => 6.0 * (1.0 - 3.0 * x),
        (3, 2) => 6.0 * x,
        (0, 3) => -6.0,
        (1, 3) => 18.0,
        (2, 3) => -18.0,
        (3, 3) => 6.0,
        _ => 0.0,
    }
}

impl<V: Vector> ParamSurface for GregoryPatch<V> {
    type Point = V;
    fn domain(&self) -> (Interval, Interval) {
        (Interval::UNIT, Interval::UNIT)
    }
    fn eval(&self, u: f64, v: f64) -> V {
        GregoryPatch::eval(self, u, v)
    }
}

impl<V: Vector> ParamSurfaceDeriv for GregoryPatch<V> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        GregoryPatch::deriv(self, u, v, ku, kv)
    }
}

#[cfg(test)]
mod tests;
