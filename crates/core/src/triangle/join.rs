//! Continuity between neighbouring patches (lecture §9.5; chapter §6.24
//! and §6.24.1).
//!
//! Two triangular patches `f` over `(R, S, T)` and `g` over `(Q, S, T)`
//! share the edge `ST`, their edge `u = 0` with the same corners `V = S`,
//! `W = T` (so their points `P_0jk` lie on it). With `R = ω Q + σ S + τ T`
//! in `g`'s barycentric coordinates:
//!
//! - `C^k` (Thm. 9.7, eq. 9.11): `f(S^i T^j R^l) = g(S^i T^j R^l)` for every
//!   `l ≤ k`, `i + j = n − l`; the left side is `f`'s control point
//!   `P_lij`, the right a blossom value of `g` ([`continuity`]).
//! - The diamond condition of `C¹` (Fig. 9.11): each quadrilateral
//!   `(P_0,i+1,j, P_1ij, P_0,i,j+1, Q_1ij)` is the affine image of the
//!   domain's `(S, R, T, Q)`, so in particular planar ([`diamonds`] gives
//!   each one's planarity defect).
//! - `G¹` with constant factors (chapter eq. 6.45): along the edge, the
//!   differences `B_i = P_0,i,n−i − P_0,i−1,n−i+1`, `A_i = P_1,i−1,n−i −
//!   P_0,i−1,n−i+1` and `C_i = Q_1,i−1,n−i − Q_0,i−1,n−i+1` satisfy `B_i =
//!   α A_i + β C_i` with the same `α, β` for every `i` (a planar
//!   quadrilateral each; for `α = β = 1` a parallelogram, where the chapter
//!   says "square"). [`g1_factors`] fits `α, β` and reports the residual,
//!   [`make_g1`] moves `g`'s row next to the edge to satisfy it.
//! - A rectangular patch joined to a triangular one (chapter §6.24.1,
//!   derived anew: the printed formula is inconsistent): see
//!   [`rectangle_row_for_g1`].

use alloc::vec::Vec;
use glam::DVec3;

use super::index::position;
use super::patch::TriangularPatch;
use crate::error::{Error, Result};
use crate::surface::BezierPatch;
use crate::vector::Vector;

fn check_edge<V: Vector>(f: &TriangularPatch<V>, g: &TriangularPatch<V>) -> Result<()> {
    if f.degree() != g.degree() {
        return Err(Error::InvalidDegree {
            degree: g.degree(),
            requested: f.degree(),
        });
    }
    Ok(())
}

/// Two patches of one degree, at least 1 (an edge with a row beside it).
fn check_degrees<V: Vector>(f: &TriangularPatch<V>, g: &TriangularPatch<V>) -> Result<()> {
    check_edge(f, g)?;
    if f.degree() == 0 {
        return Err(Error::InvalidDegree {
            degree: 0,
            requested: 1,
        });
    }
    Ok(())
}

fn dist<V: Vector>(a: V, b: V) -> f64 {
    let d = a - b;
    crate::math::sqrt(d.dot(d))
}

/// The size of a net: its largest coordinate (1 for a net of zeros), so
/// that tolerances scale with the data.
fn size<V: Vector>(pts: &[V]) -> f64 {
    let m = pts
        .iter()
        .flat_map(|p| (0..V::DIM).map(move |i| p.coord(i).abs()))
        .fold(0.0, f64::max);
    if m > 0.0 { m } else { 1.0 }
}

/// Two patches of one degree at least 1 whose edges `u = 0` agree within
/// rounding.
fn check_join(f: &TriangularPatch<DVec3>, g: &TriangularPatch<DVec3>) -> Result<()> {
    check_degrees(f, g)?;
    let n = f.degree();
    let scale = size(f.net()).max(size(g.net()));
    for j in 0..=n {
        let (a, b) = (
            f.net()[position([0, j, n - j])],
            g.net()[position([0, j, n - j])],
        );
        if dist(a, b) > 1e-12 * scale {
            return Err(Error::Degenerate {
                what: "triangular join (the patches' edges u = 0 differ)",
            });
        }
    }
    Ok(())
}

/// The highest `k` for which `f` and `g` join with `C^k` across their
/// shared edge `u = 0` (Thm. 9.7), `r_in_g` being the barycentric
/// coordinates of `f`'s corner `R` in `g`'s triangle; conditions hold when
/// they agree within `tol` times the size of the nets. `None`: the edges
/// differ (not even `C⁰`).
///
/// ```
/// use casteljau::triangle::{TriangularPatch, join::continuity};
/// // one polynomial over (R, S, T) and (Q, S, T), R = (0,0), S = (1,0),
/// // T = (0,1), Q = (1,1): R = −Q + S + T (lecture §9.5 [derived])
/// let f = TriangularPatch::new(2, vec![3.0, 1.0, 2.0, 0.0, 5.0, 4.0])?;
/// let g = f.restrict([[-1.0, 1.0, 1.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])?;
/// assert_eq!(continuity(&f, &g, [-1.0, 1.0, 1.0], 1e-12)?, Some(2));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidDegree`] for patches of different degrees;
/// [`Error::InvalidTolerance`]; as [`TriangularPatch::blossom`] for
/// `r_in_g`.
pub fn continuity<V: Vector>(
    f: &TriangularPatch<V>,
    g: &TriangularPatch<V>,
    r_in_g: [f64; 3],
    tol: f64,
) -> Result<Option<usize>> {
    check_edge(f, g)?;
    crate::vector::check_tolerance(tol)?;
    let n = f.degree();
    let scale = size(f.net()).max(size(g.net()));
    let mut order = None;
    let mut args = Vec::with_capacity(n);
    for l in 0..=n {
        for i in 0..=(n - l) {
            let j = n - l - i;
            args.clear();
            args.extend(core::iter::repeat_n([0.0, 1.0, 0.0], i));
            args.extend(core::iter::repeat_n([0.0, 0.0, 1.0], j));
            args.extend(core::iter::repeat_n(r_in_g, l));
            let gv = g.blossom(&args)?;
            if dist(f.point([l, i, j])?, gv) > tol * scale {
                return Ok(order);
            }
        }
        order = Some(l);
    }
    Ok(order)
}

/// One diamond of the `C¹` condition (Fig. 9.11): the two edge points, the
/// points of `f` and `g` beside them, and how far the four are from one
/// plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diamond {
    /// `P_0,i+1,j`, `P_1ij` (of `f`), `P_0,i,j+1`, `Q_1ij` (of `g`).
    pub corners: [DVec3; 4],
    /// The distance of one point from the plane of the other three, where
    /// those three make the largest of the four triangles the points span
    /// (the best-conditioned plane), over the diamond's longest diagonal:
    /// 0 for a planar diamond.
    pub defect: f64,
}

/// The planarity defect of four points (see [`Diamond::defect`]): robust
/// where three of them are nearly collinear, since the plane is that of
/// the largest triangle.
///
/// # Errors
/// [`Error::NonFinite`] for a point that is not finite.
pub fn planarity_defect(p: [DVec3; 4]) -> Result<f64> {
    crate::vector::check_finite("diamond points", &p)?;
    Ok(defect_of(p))
}

fn defect_of(p: [DVec3; 4]) -> f64 {
    let diag = (p[0] - p[2]).length().max((p[1] - p[3]).length());
    if diag == 0.0 {
        return 0.0;
    }
    let mut best = (0.0, 0.0);
    for out in 0..4 {
        let t: [DVec3; 3] = core::array::from_fn(|k| p[k + usize::from(k >= out)]);
        let n = (t[1] - t[0]).cross(t[2] - t[0]);
        let area = n.length();
        if area > best.0 {
            best = (area, (p[out] - t[0]).dot(n).abs() / area);
        }
    }
    if best.0 == 0.0 {
        // all four on a line: planar
        return 0.0;
    }
    best.1 / diag
}

/// The `n` diamonds across the shared edge `u = 0` of two patches in space
/// (lecture Fig. 9.11), with their planarity defects.
///
/// # Errors
/// [`Error::InvalidDegree`] for patches of different degrees or degree 0.
pub fn diamonds(f: &TriangularPatch<DVec3>, g: &TriangularPatch<DVec3>) -> Result<Vec<Diamond>> {
    check_degrees(f, g)?;
    let n = f.degree();
    let at = |p: &TriangularPatch<DVec3>, ijk: [usize; 3]| p.net()[position(ijk)];
    Ok((0..n)
        .map(|i| {
            let j = n - 1 - i;
            let corners = [
                at(f, [0, i + 1, j]),
                at(f, [1, i, j]),
                at(f, [0, i, j + 1]),
                at(g, [1, i, j]),
            ];
            Diamond {
                corners,
                defect: defect_of(corners),
            }
        })
        .collect())
}

/// The differences `B_i`, `A_i` (of `f`) and `C_i` (of `g`), `i = 1..n`,
/// along the shared edge (chapter eqs. 6.41-6.43).
fn edge_differences(
    f: &TriangularPatch<DVec3>,
    g: &TriangularPatch<DVec3>,
) -> Vec<(DVec3, DVec3, DVec3)> {
    let n = f.degree();
    let at = |p: &TriangularPatch<DVec3>, ijk: [usize; 3]| p.net()[position(ijk)];
    (1..=n)
        .map(|i| {
            let base = at(f, [0, i - 1, n - i + 1]);
            (
                at(f, [0, i, n - i]) - base,
                at(f, [1, i - 1, n - i]) - base,
                at(g, [1, i - 1, n - i]) - at(g, [0, i - 1, n - i + 1]),
            )
        })
        .collect()
}

/// The constant factors `(α, β)` that best satisfy `B_i = α A_i + β C_i`
/// along the shared edge (least squares over every `i`), and the largest
/// residual `|B_i − α A_i − β C_i|` relative to the largest `|B_i|`: the
/// tangent planes agree along the edge, with constant factors, where it is
/// 0 (chapter §6.24). The join is then `G¹` without a fold when `α/β > 0`
/// (the cross-boundary vectors `A_i` and `C_i` on opposite sides of the
/// edge); `α/β < 0` means that `g` doubles back over `f`.
///
/// # Errors
/// [`Error::InvalidDegree`] for patches of different degrees or degree
/// 0; [`Error::Degenerate`] for edges that differ or cross-boundary
/// differences that are parallel everywhere (no plane to be in).
pub fn g1_factors(
    f: &TriangularPatch<DVec3>,
    g: &TriangularPatch<DVec3>,
) -> Result<(f64, f64, f64)> {
    check_join(f, g)?;
    let d = edge_differences(f, g);
    // the normal equations of min Σ |B − αA − βC|²
    let (mut aa, mut ac, mut cc, mut ab, mut cb) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (b, a, c) in &d {
        aa += a.dot(*a);
        ac += a.dot(*c);
        cc += c.dot(*c);
        ab += a.dot(*b);
        cb += c.dot(*b);
    }
    let det = aa * cc - ac * ac;
    if det.is_nan() || det.abs() <= 1e-24 * (aa * cc).max(1e-300) {
        return Err(Error::Degenerate {
            what: "triangular join (the cross-boundary differences are parallel)",
        });
    }
    let alpha = (ab * cc - cb * ac) / det;
    let beta = (aa * cb - ac * ab) / det;
    let longest = d.iter().map(|(b, ..)| b.length()).fold(0.0, f64::max);
    let worst = d
        .iter()
        .map(|(b, a, c)| (*b - *a * alpha - *c * beta).length())
        .fold(0.0, f64::max);
    Ok((alpha, beta, worst / longest.max(1e-300)))
}

/// `g` with its row next to the shared edge moved so that the join with
/// `f` is `G¹` with the factors `(α, β)`: `C_i = (B_i − α A_i)/β`
/// (chapter eq. 6.45 solved for `g`).
///
/// # Errors
/// As [`g1_factors`] for the patches; [`Error::Degenerate`] for factors
/// that are not finite or with `α/β ≤ 0` (a fold, or no cross
/// derivative).
pub fn make_g1(
    f: &TriangularPatch<DVec3>,
    g: &TriangularPatch<DVec3>,
    alpha: f64,
    beta: f64,
) -> Result<TriangularPatch<DVec3>> {
    check_join(f, g)?;
    if !(alpha.is_finite() && beta.is_finite()) || alpha * beta <= 0.0 {
        return Err(Error::Degenerate {
            what: "G1 factors (finite, with α/β > 0: otherwise the patches fold over each other)",
        });
    }
    let n = f.degree();
    let mut net = g.net().to_vec();
    for (i, (b, a, _)) in (1..=n).zip(edge_differences(f, g)) {
        let base = g.net()[position([0, i - 1, n - i + 1])];
        net[position([1, i - 1, n - i])] = base + (b - a * alpha) / beta;
    }
    TriangularPatch::new(n, net)
}

/// The second row of a rectangular patch of degree `(m, n)` that joins
/// triangular patch `t` of degree `n` with `G¹` along `t`'s edge `u = 0`
/// and the rectangle's edge `u = 0` (chapter §6.24.1, derived anew).
///
/// The rectangle's boundary is `P_0j = t_0,j,n−j` (`t`'s edge from `P_00n`
/// at `w` to `P_0n0`, the rectangle's `v` from 0 to 1). Along it, with `s`
/// the edge parameter, the rectangle's cross derivative is `m Σ B_j^n(s)
/// (P_1j − P_0j)`; the triangle's derivative towards its corner `U` (the
/// direction `(1, 0, −1)`) is `n Σ B_j^(n−1)(s) Δ_j`, `Δ_j = t_1,j,n−1−j −
/// t_0,j,n−j`, and the edge tangent `n Σ B_j^(n−1)(s) τ_j`, `τ_j =
/// t_0,j+1,n−1−j − t_0,j,n−j`. `G¹` with constant factors asks `∂_u P =
/// α ∂_U t + β ∂_s t`; written in degree `n` (the two triangle terms
/// elevated once: the chapter's elevation of the triangle's two rows) it
/// gives the `n + 1` conditions
/// `P_1j = P_0j + (n/m) (α E[Δ]_j + β E[τ]_j)`, `E[c]_j = (j/n) c_(j−1) +
/// (1 − j/n) c_j`, one planar quadrilateral each. The printed version
/// mixes index sums, puts `β/n` where `(1 − β)/n` belongs and counts `n`
/// conditions for `n + 1` quadrilaterals.
///
/// The rectangle's cross derivative points into the rectangle and the
/// triangle's into the triangle, so a join without a fold has `α < 0`.
///
/// # Errors
/// [`Error::InvalidDegree`] unless the rectangle has degree `n` along the
/// edge; [`Error::Degenerate`] for a rectangle whose boundary is not the
/// triangle's edge, or `α ≥ 0` (a fold); [`Error::NonFinite`] for factors
/// that are not finite.
pub fn rectangle_row_for_g1(
    rect: &BezierPatch<DVec3>,
    t: &TriangularPatch<DVec3>,
    alpha: f64,
    beta: f64,
) -> Result<BezierPatch<DVec3>> {
    let (m, n) = rect.degree();
    if n != t.degree() || m == 0 || n == 0 {
        return Err(Error::InvalidDegree {
            degree: n,
            requested: t.degree(),
        });
    }
    if !(alpha.is_finite() && beta.is_finite()) {
        return Err(Error::NonFinite {
            what: "G1 factors",
            index: Some(usize::from(alpha.is_finite())),
        });
    }
    if alpha >= 0.0 {
        return Err(Error::Degenerate {
            what: "rectangle-triangle join (α ≥ 0 folds the rectangle back over the triangle)",
        });
    }
    let at = |ijk: [usize; 3]| t.net()[position(ijk)];
    let scale = size(rect.net()).max(size(t.net()));
    for j in 0..=n {
        if dist(rect.point(0, j)?, at([0, j, n - j])) > 1e-12 * scale {
            return Err(Error::Degenerate {
                what: "rectangle-triangle join (the rectangle's edge u = 0 is not the triangle's)",
            });
        }
    }
    let delta: Vec<DVec3> = (0..n)
        .map(|j| at([1, j, n - 1 - j]) - at([0, j, n - j]))
        .collect();
    let tau: Vec<DVec3> = (0..n)
        .map(|j| at([0, j + 1, n - 1 - j]) - at([0, j, n - j]))
        .collect();
    let elevated = |c: &[DVec3], j: usize| {
        let lo = if j > 0 {
            c[j - 1] * (j as f64 / n as f64)
        } else {
            DVec3::ZERO
        };
        let hi = if j < n {
            c[j] * (1.0 - j as f64 / n as f64)
        } else {
            DVec3::ZERO
        };
        lo + hi
    };
    let mut net = rect.net().to_vec();
    for j in 0..=n {
        let d = (elevated(&delta, j) * alpha + elevated(&tau, j) * beta) * (n as f64 / m as f64);
        net[(n + 1) + j] = rect.point(0, j)? + d;
    }
    BezierPatch::from_net(m + 1, n + 1, net)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::triangle::index::indices;

    fn wavy(n: usize) -> TriangularPatch<DVec3> {
        TriangularPatch::new(
            n,
            indices(n)
                .map(|[i, j, k]| {
                    let (a, b, c) = (i as f64, j as f64, k as f64);
                    DVec3::new(a - 0.5 * c, b + 0.2 * a, (a * 1.3 - b * 0.7 + c).cos())
                })
                .collect(),
        )
        .unwrap()
    }

    /// `f` over (R, S, T) and the same polynomial over (Q, S, T), Q =
    /// (1,1) for R = (0,0), S = (1,0), T = (0,1): R = −Q + S + T.
    fn one_polynomial(n: usize) -> (TriangularPatch<DVec3>, TriangularPatch<DVec3>) {
        let f = wavy(n);
        let g = f
            .restrict([[-1.0, 1.0, 1.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
            .unwrap();
        (f, g)
    }

    #[test]
    fn one_polynomial_joins_with_every_order_and_flat_diamonds() {
        for n in 1..=5 {
            let (f, g) = one_polynomial(n);
            assert_eq!(
                continuity(&f, &g, [-1.0, 1.0, 1.0], 1e-11).unwrap(),
                Some(n)
            );
            for d in diamonds(&f, &g).unwrap() {
                assert!(d.defect < 1e-12, "{d:?}");
                // the affine image of (S, R, T, Q): R = −Q + S + T
                let [s, r, t, q] = d.corners;
                assert!((r - (s + t - q)).length() < 1e-11);
            }
            let (alpha, beta, residual) = g1_factors(&f, &g).unwrap();
            assert!(residual < 1e-12, "{alpha} {beta} {residual}");
        }
    }

    #[test]
    fn a_moved_point_lowers_the_order_and_bends_a_diamond() {
        let (f, g) = one_polynomial(3);
        // move g's point Q_120 (next to the edge): C0 only
        let mut net = g.net().to_vec();
        net[position([1, 2, 0])] += DVec3::new(0.0, 0.0, 0.5);
        let bent = TriangularPatch::new(3, net).unwrap();
        assert_eq!(
            continuity(&f, &bent, [-1.0, 1.0, 1.0], 1e-11).unwrap(),
            Some(0)
        );
        let ds = diamonds(&f, &bent).unwrap();
        assert!(ds[2].defect > 0.01 && ds[0].defect < 1e-12 && ds[1].defect < 1e-12);
        assert!(g1_factors(&f, &bent).unwrap().2 > 1e-3);
        // an interior point two rows in: still C1
        let mut net = g.net().to_vec();
        net[position([2, 1, 0])] += DVec3::new(0.0, 0.0, 0.5);
        let inner = TriangularPatch::new(3, net).unwrap();
        assert_eq!(
            continuity(&f, &inner, [-1.0, 1.0, 1.0], 1e-11).unwrap(),
            Some(1)
        );
        // another edge: not even C0
        let lifted =
            TriangularPatch::new(3, g.net().iter().map(|p| *p + DVec3::Z).collect()).unwrap();
        assert_eq!(
            continuity(&f, &lifted, [-1.0, 1.0, 1.0], 1e-11).unwrap(),
            None
        );
        assert!(g1_factors(&f, &lifted).is_err());
    }

    #[test]
    fn make_g1_repairs_a_kinked_join() {
        let (f, g) = one_polynomial(3);
        let mut net = g.net().to_vec();
        for j in 0..3 {
            net[position([1, j, 2 - j])] += DVec3::new(0.1, -0.2, 0.4);
        }
        let kinked = TriangularPatch::new(3, net).unwrap();
        assert!(g1_factors(&f, &kinked).unwrap().2 > 1e-3);
        let fixed = make_g1(&f, &kinked, 0.7, 1.3).unwrap();
        let (alpha, beta, residual) = g1_factors(&f, &fixed).unwrap();
        assert!(residual < 1e-12 && (alpha - 0.7).abs() < 1e-10 && (beta - 1.3).abs() < 1e-10);
        for d in diamonds(&f, &fixed).unwrap() {
            assert!(d.defect < 1e-12);
        }
        // the normals agree along the edge
        for s in [0.1, 0.5, 0.9] {
            let (a, b) = (
                f.normal([0.0, s, 1.0 - s]).unwrap(),
                fixed.normal([0.0, s, 1.0 - s]).unwrap(),
            );
            assert!(a.cross(b).length() < 1e-10, "{a} {b}");
        }
        assert!(make_g1(&f, &kinked, 0.5, 0.0).is_err());
        // a fold (α/β < 0) and a patch on another edge are refused
        assert!(make_g1(&f, &kinked, -0.5, 1.0).is_err());
        let lifted =
            TriangularPatch::new(3, g.net().iter().map(|p| *p + DVec3::Z).collect()).unwrap();
        assert!(make_g1(&f, &lifted, 1.0, 1.0).is_err());
        assert!(continuity(&f, &g, [-1.0, 1.0, 1.0], f64::NAN).is_err());
        assert!(planarity_defect([DVec3::NAN; 4]).is_err());
        assert!(g1_factors(&f, &wavy(2)).is_err());
    }

    #[test]
    fn a_rectangle_row_for_g1_makes_the_three_tangents_coplanar() {
        let t = wavy(3);
        // a bicubic whose edge u = 0 is the triangle's edge (P_00n to P_0n0)
        let net: Vec<DVec3> = (0..16)
            .map(|k| {
                let (i, j) = (k / 4, k % 4);
                let edge = t.net()[position([0, j, 3 - j])];
                edge + DVec3::new(-(i as f64), 0.3 * i as f64, 0.1 * (i * j) as f64)
            })
            .collect();
        let rect = BezierPatch::from_net(4, 4, net).unwrap();
        let joined = rectangle_row_for_g1(&rect, &t, -0.8, 0.4).unwrap();
        for s in [0.0, 0.2, 0.5, 0.77, 1.0] {
            let on_t = [0.0, s, 1.0 - s];
            let cross_r = joined.deriv(0.0, s, 1, 0);
            let cross_t = t.derivative(on_t, &[[1.0, 0.0, -1.0]]).unwrap();
            let along = t.derivative(on_t, &[[0.0, 1.0, -1.0]]).unwrap();
            // the conditions themselves: ∂_u P = α ∂_U t + β ∂_s t
            assert!(
                (cross_r - (cross_t * -0.8 + along * 0.4)).length() < 1e-12,
                "s = {s}"
            );
            assert!(cross_r.dot(cross_t.cross(along)).abs() < 1e-10);
        }
        // the edges must agree, the degrees too
        let mut moved = rect.net().to_vec();
        moved[0] += DVec3::X;
        let off = BezierPatch::from_net(4, 4, moved).unwrap();
        assert!(rectangle_row_for_g1(&off, &t, 1.0, 1.0).is_err());
        assert!(rectangle_row_for_g1(&rect, &wavy(2), 1.0, 1.0).is_err());
        assert!(rectangle_row_for_g1(&rect, &t, f64::NAN, 1.0).is_err());
        assert!(rectangle_row_for_g1(&rect, &t, 0.5, 1.0).is_err());
    }
}
