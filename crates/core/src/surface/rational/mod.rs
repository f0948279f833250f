//! Rational Bézier patches (chapter §6.22, eq. 6.36; lecture §7.1): the
//! polynomial patch of the homogeneous points `(w_ij b_ij, w_ij)` followed
//! by the central projection, so that evaluation, subdivision and elevation
//! are those of [`BezierPatch`] on homogeneous points. Zero and negative
//! weights are allowed where the denominator `Σ w_ij B_i(u) B_j(v)` keeps
//! one sign on `[0, 1]²`; a patch whose denominator vanishes there is
//! refused. Also the exact surfaces of revolution (cylinder, cone, sphere,
//! torus) as sets of such patches, a quarter turn each.

use alloc::vec::Vec;

use super::bezier::BezierPatch;
use super::bezier::ops::Direction;
use super::traits::{ParamSurface, ParamSurfaceDeriv};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::{Projective, Vector, check_finite};

/// A rational Bézier patch of degree `m × n`.
///
/// ```
/// use casteljau::surface::{ParamSurface, RationalBezierPatch};
/// use glam::DVec3;
/// // a quarter of a unit cylinder: a quarter circle in u times a segment in v
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// let p = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
/// let patch = RationalBezierPatch::new(
///     vec![vec![p(1., 0., 0.), p(1., 0., 1.)], vec![p(1., 1., 0.), p(1., 1., 1.)], vec![p(0., 1., 0.), p(0., 1., 1.)]],
///     vec![vec![1.0, 1.0], vec![s, s], vec![1.0, 1.0]],
/// )?;
/// let q = patch.eval(0.3, 0.6);
/// assert!((q.x * q.x + q.y * q.y - 1.0).abs() < 1e-15 && (q.z - 0.6).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct RationalBezierPatch<V: Projective> {
    points: Vec<V>,
    weights: Vec<f64>,
    h: BezierPatch<V::Homogeneous>,
}

/// The most levels of subdivision spent proving that a denominator keeps
/// its sign (4^12 sub-patches at worst, reached only near a zero).
const SIGN_DEPTH: usize = 12;

/// Checks that the Bézier patch of the weights `w` keeps one sign on its
/// domain `[u0, u1] × [v0, v1]`: all control weights of one strict sign
/// (the patch lies in their hull), or each quarter does; a corner of the
/// other sign or zero, or a region still undecided at the depth limit, is
/// a zero of the denominator.
fn check_sign(
    w: &BezierPatch<f64>,
    sign: f64,
    (u0, u1, v0, v1): (f64, f64, f64, f64),
    depth: usize,
) -> Result<()> {
    let net = w.net();
    if net.iter().all(|x| x * sign > 0.0) {
        return Ok(());
    }
    let corners = w.corners();
    let at = [(u0, v0), (u1, v0), (u0, v1), (u1, v1)];
    if let Some(k) = corners.iter().position(|c| c * sign <= 0.0) {
        let (u, v) = at[k];
        return Err(Error::VanishingDenominatorAt { u, v });
    }
    let (um, vm) = (0.5 * (u0 + u1), 0.5 * (v0 + v1));
    if depth == 0 {
        return Err(Error::VanishingDenominatorAt { u: um, v: vm });
    }
    let [a, b, c, d] = w.split4(0.5, 0.5)?;
    check_sign(&a, sign, (u0, um, v0, vm), depth - 1)?;
    check_sign(&b, sign, (um, u1, v0, vm), depth - 1)?;
    check_sign(&c, sign, (u0, um, vm, v1), depth - 1)?;
    check_sign(&d, sign, (um, u1, vm, v1), depth - 1)
}

/// The partials `S^(k, l)` (`k ≤ a`, `l ≤ b`, `out[k·(b+1) + l]`) of the
/// projection `S = head(A) / weight(A)` of the homogeneous surface `A`, by
/// the quotient rule: `w S^(k,l) = A^(k,l) − Σ_{(i,j) ≠ 0} C(k,i) C(l,j) w^(i,j) S^(k−i,l−j)`.
/// Shared by every rational surface.
pub(crate) fn rational_partials<V, S>(
    h: &S,
    u: f64,
    v: f64,
    a: usize,
    b: usize,
    out: &mut [V],
) -> Result<()>
where
    V: Projective,
    S: ParamSurfaceDeriv<Point = V::Homogeneous> + ?Sized,
{
    let Some(len) = crate::surface::traits::partials_len(a, b) else {
        return Err(Error::TooLarge {
            what: "rational partial derivatives (the quotient rule's work)",
            requested: a.saturating_add(1).saturating_mul(b.saturating_add(1)),
        });
    };
    let (rows, cols) = (a + 1, b + 1);
    crate::surface::traits::check_table(a, b, out.len())?;
    // The homogeneous partials, one table (on the stack up to 3 × 3), and
    // the rows of Pascal's triangle for k and l, kept up to date as k and l
    // grow (the binomials cost one addition each).
    use crate::kernel::with_zeroed;
    with_zeroed::<V::Homogeneous, 9, Result<()>>(len, V::Homogeneous::zero(), |table| {
        h.partial_table(u, v, a, b, table)?;
        let w0 = V::weight(table[0]);
        if w0 == 0.0 || !w0.is_finite() {
            return Err(Error::VanishingDenominatorAt { u, v });
        }
        with_zeroed::<f64, 16, ()>(rows, 0.0, |ck| {
            with_zeroed::<f64, 16, ()>(cols, 0.0, |cl| {
                for k in 0..rows {
                    pascal_row(ck, k);
                    for l in 0..cols {
                        pascal_row(cl, l);
                        let mut s = V::head(table[k * cols + l]);
                        for i in 0..=k {
                            for j in 0..=l {
                                let wij = V::weight(table[i * cols + j]);
                                // (a vanishing partial of the weight adds
                                // nothing, even where its binomial overflows)
                                if i + j > 0 && wij != 0.0 {
                                    s -= out[(k - i) * cols + (l - j)] * (ck[i] * cl[j] * wij);
                                }
                            }
                        }
                        out[k * cols + l] = s / w0;
                    }
                }
            });
        });
        Ok(())
    })?;
    crate::vector::check_result("rational partial derivatives", out)
}

/// Row `n` of Pascal's triangle in `row` from row `n − 1` (row 0 when
/// `n = 0`).
fn pascal_row(row: &mut [f64], n: usize) {
    if n == 0 {
        row.fill(0.0);
        row[0] = 1.0;
        return;
    }
    for i in (1..n).rev() {
        row[i] += row[i - 1];
    }
    row[n] = 1.0;
}

impl<V: Projective> RationalBezierPatch<V> {
    /// A patch from its rows of control points and the matching rows of
    /// weights (row `i` holds the points of `u` index `i`).
    ///
    /// # Errors
    /// As [`BezierPatch::new`] for either net; [`Error::LengthMismatch`]
    /// unless the weights have the shape of the points;
    /// [`Error::VanishingDenominatorAt`] if the denominator has a zero on
    /// `[0, 1]²` (all weights zero included).
    pub fn new(points: Vec<Vec<V>>, weights: Vec<Vec<f64>>) -> Result<Self> {
        let p = BezierPatch::new(points)?;
        let w = BezierPatch::new(weights)?;
        if p.shape() != w.shape() {
            return Err(Error::LengthMismatch {
                what: "weights",
                expected: p.net().len(),
                got: w.net().len(),
            });
        }
        let (rows, cols) = p.shape();
        Self::from_nets(rows, cols, p.net().to_vec(), w.net().to_vec())
    }

    /// A patch from `rows × cols` points and weights stored row by row.
    ///
    /// # Errors
    /// As [`RationalBezierPatch::new`].
    pub fn from_nets(rows: usize, cols: usize, points: Vec<V>, weights: Vec<f64>) -> Result<Self> {
        let w = BezierPatch::from_net(rows, cols, weights)?;
        let p = BezierPatch::from_net(rows, cols, points)?;
        crate::vector::check_weights(w.net())?;
        let sign = if w.net()[0] < 0.0 { -1.0 } else { 1.0 };
        check_sign(&w, sign, (0.0, 1.0, 0.0, 1.0), SIGN_DEPTH)?;
        let h: Vec<V::Homogeneous> = p
            .net()
            .iter()
            .zip(w.net())
            .map(|(q, w)| q.lift(*w))
            .collect();
        crate::vector::check_result("homogeneous points", &h)?;
        Ok(RationalBezierPatch {
            points: p.net().to_vec(),
            weights: w.net().to_vec(),
            h: BezierPatch::from_parts(rows, cols, h),
        })
    }

    /// The patch of the homogeneous net `h`.
    ///
    /// # Errors
    /// [`Error::VanishingDenominatorAt`] as for [`RationalBezierPatch::new`].
    pub fn from_homogeneous(h: BezierPatch<V::Homogeneous>) -> Result<Self> {
        let (rows, cols) = h.shape();
        let weights: Vec<f64> = h.net().iter().map(|q| V::weight(*q)).collect();
        let w = BezierPatch::from_parts(rows, cols, weights.clone());
        let sign = if weights[0] < 0.0 { -1.0 } else { 1.0 };
        check_sign(&w, sign, (0.0, 1.0, 0.0, 1.0), SIGN_DEPTH)?;
        let points = h
            .net()
            .iter()
            .map(|q| {
                if V::weight(*q) == 0.0 {
                    V::head(*q)
                } else {
                    V::project(*q)
                }
            })
            .collect::<Vec<V>>();
        check_finite("control net", &points)?;
        Ok(RationalBezierPatch { points, weights, h })
    }

    /// The degrees `(m, n)`.
    pub fn degree(&self) -> (usize, usize) {
        self.h.degree()
    }

    /// The control points, row by row (for weight 0 the direction of the
    /// point at infinity).
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// The weights, row by row.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The homogeneous polynomial patch.
    pub fn homogeneous(&self) -> &BezierPatch<V::Homogeneous> {
        &self.h
    }

    /// `S(u, v)`: the homogeneous patch, then the projection (eq. 6.36).
    /// Outside `[0, 1]²` it extrapolates and may meet a zero of the
    /// denominator (the point is then not finite).
    pub fn eval(&self, u: f64, v: f64) -> V {
        V::project(self.h.eval(u, v))
    }

    /// All partials `S^(ku, kv)` with `ku ≤ a`, `kv ≤ b` into `out`
    /// (`out[ku·(b+1) + kv]`), by the quotient rule on the homogeneous
    /// partials: `w S^(k,l) = A^(k,l) − Σ_{(i,j) ≠ 0} C(k,i) C(l,j) w^(i,j) S^(k−i,l−j)`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `(a+1)(b+1)` points;
    /// [`Error::VanishingDenominatorAt`] where `w(u, v) = 0`.
    pub fn partials(&self, u: f64, v: f64, a: usize, b: usize, out: &mut [V]) -> Result<()> {
        rational_partials(&self.h, u, v, a, b, out)
    }

    /// `∂^{ku+kv} S / ∂u^{ku} ∂v^{kv}` at `(u, v)` by the quotient rule;
    /// not finite where the denominator vanishes.
    pub fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        let Some(n) = crate::surface::traits::partials_len(ku, kv) else {
            return crate::vector::nan();
        };
        let mut out = alloc::vec![V::zero(); n];
        match self.partials(u, v, ku, kv, &mut out) {
            Ok(()) => out[n - 1],
            Err(_) => crate::vector::nan(),
        }
    }

    /// The two halves at `at ∈ (0, 1)` in direction `d` (the homogeneous
    /// patch split, chapter §6.17).
    ///
    /// # Errors
    /// As [`BezierPatch::subdivide`].
    pub fn subdivide(&self, d: Direction, at: f64) -> Result<(Self, Self)> {
        let (a, b) = self.h.subdivide(d, at)?;
        Ok((Self::from_homogeneous(a)?, Self::from_homogeneous(b)?))
    }

    /// The same patch with the degree in direction `d` raised by one.
    ///
    /// # Errors
    /// As [`BezierPatch::elevate`].
    pub fn elevate(&self, d: Direction) -> Result<Self> {
        Self::from_homogeneous(self.h.elevate(d)?)
    }
}

impl<V: Projective> ParamSurface for RationalBezierPatch<V> {
    type Point = V;
    fn domain(&self) -> (Interval, Interval) {
        (Interval::UNIT, Interval::UNIT)
    }
    fn eval(&self, u: f64, v: f64) -> V {
        RationalBezierPatch::eval(self, u, v)
    }
}

impl<V: Projective> ParamSurfaceDeriv for RationalBezierPatch<V> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        RationalBezierPatch::deriv(self, u, v, ku, kv)
    }
}

/// The quarter circle of radius 1 in the xy-plane starting at angle
/// `k·90°`, as a rational quadratic (points and weights `1, √2/2, 1`).
fn quarter(k: usize) -> [(f64, f64, f64); 3] {
    let s = core::f64::consts::FRAC_1_SQRT_2;
    let dirs = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)];
    let (a, b) = (dirs[k % 4], dirs[(k + 1) % 4]);
    [(a.0, a.1, 1.0), (a.0 + b.0, a.1 + b.1, s), (b.0, b.1, 1.0)]
}

/// The surface of revolution of the profile `(r_i, z_i)` with weights
/// `w_i` (a rational Bézier curve in the rz half-plane) about the z-axis:
/// four patches, a quarter turn each, whose `u` runs around the axis and
/// `v` along the profile (lecture §7.1: the tensor product of a circle and
/// the profile). The points of the quarter turn are `(r x_k, r y_k, z)`
/// with weights `w_i ω_k` for the quarter circle `(x_k, y_k, ω_k)`.
///
/// ```
/// use casteljau::surface::{ParamSurface, rational::revolution};
/// // a cone: the segment from (r, z) = (1, 0) to (0, 1)
/// let cone = revolution(&[(1.0, 0.0), (0.0, 1.0)], &[1.0, 1.0])?;
/// let q = cone[2].eval(0.4, 0.25);
/// assert!(((q.x * q.x + q.y * q.y).sqrt() - (1.0 - q.z)).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for no profile points; [`Error::LengthMismatch`]
/// unless there is one weight per point; [`Error::NonFinite`];
/// [`Error::VanishingDenominatorAt`] for a profile whose denominator
/// vanishes.
pub fn revolution(
    profile: &[(f64, f64)],
    weights: &[f64],
) -> Result<Vec<RationalBezierPatch<glam::DVec3>>> {
    if profile.is_empty() {
        return Err(Error::TooShort {
            what: "profile",
            needed: 1,
            got: 0,
        });
    }
    if weights.len() != profile.len() {
        return Err(Error::LengthMismatch {
            what: "profile weights",
            expected: profile.len(),
            got: weights.len(),
        });
    }
    (0..4)
        .map(|k| {
            let q = quarter(k);
            let mut pts = Vec::with_capacity(3 * profile.len());
            let mut ws = Vec::with_capacity(3 * profile.len());
            for &(x, y, om) in &q {
                for (&(r, z), &w) in profile.iter().zip(weights) {
                    // the middle point of the quarter lies at the corner of
                    // the square: (r x, r y) with x, y ∈ {0, ±1}
                    pts.push(glam::DVec3::new(r * x, r * y, z));
                    ws.push(w * om);
                }
            }
            RationalBezierPatch::from_nets(3, profile.len(), pts, ws)
        })
        .collect()
}

/// The unit sphere about the origin: the half circle from the south to the
/// north pole (two quarter arcs, weights `1, √2/2, 1`) turned about the
/// z-axis, eight patches.
///
/// # Errors
/// None in practice (the data is fixed); the type is that of [`revolution`].
pub fn sphere() -> Result<Vec<RationalBezierPatch<glam::DVec3>>> {
    let s = core::f64::consts::FRAC_1_SQRT_2;
    let mut out = revolution(&[(0.0, -1.0), (1.0, -1.0), (1.0, 0.0)], &[1.0, s, 1.0])?;
    out.extend(revolution(
        &[(1.0, 0.0), (1.0, 1.0), (0.0, 1.0)],
        &[1.0, s, 1.0],
    )?);
    Ok(out)
}

/// The torus with radii `major > minor > 0` about the z-axis: the circle of
/// radius `minor` about `(major, 0)` in the rz half-plane (four quarter
/// arcs) turned about the axis, sixteen patches.
///
/// # Errors
/// [`Error::ParameterOutOfRange`] unless `major > minor > 0` are finite.
pub fn torus(major: f64, minor: f64) -> Result<Vec<RationalBezierPatch<glam::DVec3>>> {
    if !(minor > 0.0 && major > minor && major.is_finite()) {
        return Err(Error::ParameterOutOfRange {
            what: "torus radii (major > minor > 0)",
            value: minor,
        });
    }
    let mut out = Vec::with_capacity(16);
    for k in 0..4 {
        let q = quarter(k);
        let profile: Vec<(f64, f64)> = q
            .iter()
            .map(|&(x, y, _)| (major + minor * x, minor * y))
            .collect();
        let w: Vec<f64> = q.iter().map(|&(_, _, om)| om).collect();
        out.extend(revolution(&profile, &w)?);
    }
    Ok(out)
}

/// The cylinder of radius `r` from `z = 0` to `z = h`: four patches.
///
/// # Errors
/// [`Error::ParameterOutOfRange`] unless `r > 0` and `h ≠ 0` are finite.
pub fn cylinder(r: f64, h: f64) -> Result<Vec<RationalBezierPatch<glam::DVec3>>> {
    if !(r > 0.0 && r.is_finite() && h != 0.0 && h.is_finite()) {
        return Err(Error::ParameterOutOfRange {
            what: "cylinder radius and height",
            value: r,
        });
    }
    revolution(&[(r, 0.0), (r, h)], &[1.0, 1.0])
}

#[cfg(test)]
mod tests;
