//! The projected net of a patch, `(r_ij, s_ij)` row by row, with the
//! steps of Bézier clipping done in place: restriction to a sub-interval
//! and halving by de Casteljau's algorithm along one parameter, and
//! evaluation with the first partials. The points live in any buffer (an
//! array on the stack for the common sizes), so that clipping a box
//! allocates nothing.

use glam::DVec2;

use crate::poly::bernstein_with_deriv_unchecked;
use crate::surface::Direction;
use crate::vector::Vector;

/// A net of `rows × cols` points in `pts` (the first `rows · cols`).
#[derive(Clone, Debug)]
pub(crate) struct Net<P> {
    pub(crate) rows: usize,
    pub(crate) cols: usize,
    pub(crate) pts: P,
}

impl<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone> Net<P> {
    /// The points in use.
    #[inline]
    pub(crate) fn points(&self) -> &[DVec2] {
        &self.pts.as_ref()[..self.rows * self.cols]
    }

    #[inline]
    pub(crate) fn at(&self, i: usize, j: usize) -> DVec2 {
        self.pts.as_ref()[i * self.cols + j]
    }

    /// The lanes along `dir`: their count, length, the stride within a
    /// lane and the stride from one lane to the next.
    #[inline]
    fn lanes(&self, dir: Direction) -> (usize, usize, usize, usize) {
        match dir {
            // along u: the columns
            Direction::U => (self.cols, self.rows, self.cols, 1),
            Direction::V => (self.rows, self.cols, 1, self.cols),
        }
    }

    /// Restricts the net along `dir` to the local interval `[a, b]`, lane
    /// by lane on a contiguous copy (fixed-size for degrees up to 3, on
    /// the stack up to 16 points).
    pub(crate) fn restrict(&mut self, dir: Direction, a: f64, b: f64) {
        let (count, len, stride, next) = self.lanes(dir);
        let p = self.pts.as_mut();
        match len {
            4 => restrict_lanes::<4>(p, count, stride, next, a, b),
            3 => restrict_lanes::<3>(p, count, stride, next, a, b),
            2 => restrict_lanes::<2>(p, count, stride, next, a, b),
            _ => {
                let mut small = [DVec2::ZERO; 16];
                let mut large = alloc::vec::Vec::new();
                let lane: &mut [DVec2] = if len <= 16 {
                    &mut small[..len]
                } else {
                    large.resize(len, DVec2::ZERO);
                    &mut large
                };
                for k in 0..count {
                    let s = k * next;
                    for (i, c) in lane.iter_mut().enumerate() {
                        *c = p[s + i * stride];
                    }
                    restrict_lane(lane, a, b);
                    for (i, c) in lane.iter().enumerate() {
                        p[s + i * stride] = *c;
                    }
                }
            }
        }
    }

    /// The largest distance of a point from the origin.
    pub(crate) fn extent(&self) -> f64 {
        let squared = self
            .points()
            .iter()
            .fold(0.0f64, |m, q| m.max(q.length_squared()));
        extent_from_squared(squared, self.points())
    }

    /// Whether the bounding box holds the origin, widened by `slack`.
    pub(crate) fn may_hold_origin(&self, slack: f64) -> bool {
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for q in self.points() {
            lo = lo.min(*q);
            hi = hi.max(*q);
        }
        box_holds_origin(lo, hi, slack)
    }

    /// Whether the net maps its box one to one: every difference of
    /// neighbours along `u` crosses every difference along `v` with the
    /// same strict sign. The partials `F_u` and `F_v` then lie in two
    /// cones of which no vectors are parallel, and `F(q) − F(p) = Δu A +
    /// Δv B` with `A` and `B` averages of them vanishes only for `p = q`.
    /// The test is sufficient, not necessary: it also asks the `v`
    /// differences to lie within 90° of the first of them, and says no
    /// where a difference vanishes.
    pub(crate) fn one_to_one(&self) -> bool {
        let (rows, cols) = (self.rows, self.cols);
        if rows < 2 || cols < 2 {
            return false; // a curve
        }
        let p = self.points();
        // the cone of the v differences: its edges lo and hi, where every
        // difference lies within 90° of the first (a cone of less than 180°)
        let first = p[1] - p[0];
        let (mut lo, mut hi) = (first, first);
        for row in p.chunks_exact(cols) {
            for w in row.windows(2) {
                let b = w[1] - w[0];
                if b.dot(first).partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
                    return false; // also a zero or non-finite difference
                }
                // within the half plane the sign of the cross product
                // orders the directions
                if lo.perp_dot(b) < 0.0 {
                    lo = b;
                }
                if hi.perp_dot(b) > 0.0 {
                    hi = b;
                }
            }
        }
        // a cross b is linear in b: its sign is one over the cone where it
        // is one on the cone's two edges
        let sign = (p[cols] - p[0]).perp_dot(lo).signum();
        p.iter().zip(&p[cols..]).all(|(x, y)| {
            (*y - *x).perp_dot(lo) * sign > 0.0 && (*y - *x).perp_dot(hi) * sign > 0.0
        })
    }

    /// The point and the first partials at `(u, v)`, by the Bernstein sums.
    pub(crate) fn eval_partials(&self, u: f64, v: f64) -> (DVec2, DVec2, DVec2) {
        partials(self.rows, self.cols, |k| self.pts.as_ref()[k], u, v)
    }
}

/// The largest distance from the origin of the points `pts`, from
/// `squared`, the largest of their squared lengths (the lengths
/// themselves where the squares overflow or underflow).
pub(crate) fn extent_from_squared(squared: f64, pts: &[DVec2]) -> f64 {
    if squared.is_finite() && squared >= f64::MIN_POSITIVE {
        crate::math::sqrt(squared)
    } else {
        pts.iter().fold(0.0f64, |m, q| m.max(q.length()))
    }
}

/// Whether the box `[lo, hi]` widened by `slack` holds the origin.
pub(crate) fn box_holds_origin(lo: DVec2, hi: DVec2, slack: f64) -> bool {
    lo.x <= slack && lo.y <= slack && hi.x >= -slack && hi.y >= -slack
}

/// [`restrict_lane`] on the `count` lanes of `N` points of `p`, the lane
/// `k` at `k · next + i · stride`, in fixed-size copies.
fn restrict_lanes<const N: usize>(
    p: &mut [DVec2],
    count: usize,
    stride: usize,
    next: usize,
    a: f64,
    b: f64,
) {
    for k in 0..count {
        let s = k * next;
        let mut lane: [DVec2; N] = core::array::from_fn(|i| p[s + i * stride]);
        restrict_lane(&mut lane, a, b);
        for (i, c) in lane.into_iter().enumerate() {
            p[s + i * stride] = c;
        }
    }
}

/// The de Casteljau restriction of the control points `c` of a curve on
/// `[0, 1]` to `[a, b]` in place: the left part at `b`, then the right
/// part of that at `a / b`.
#[inline(always)]
fn restrict_lane(c: &mut [DVec2], a: f64, b: f64) {
    let n = c.len() - 1;
    if b < 1.0 {
        // c_i ← level-i point 0
        for l in 1..=n {
            for i in (l..=n).rev() {
                c[i] = c[i - 1] * (1.0 - b) + c[i] * b;
            }
        }
    }
    let t = if b > 0.0 { a / b } else { 0.0 };
    if t > 0.0 {
        for l in 1..=n {
            for i in 0..=n - l {
                c[i] = c[i] * (1.0 - t) + c[i + 1] * t;
            }
        }
    }
}

/// The point and the first partials at `(u, v)` of the tensor-product
/// Bézier net of `rows × cols` points `at(i · cols + j)`, by the Bernstein
/// sums (scratch on the stack for degrees below 16).
pub(crate) fn partials<V: Vector>(
    rows: usize,
    cols: usize,
    at: impl Fn(usize) -> V,
    u: f64,
    v: f64,
) -> (V, V, V) {
    let k = rows.max(cols);
    if (rows, cols) == (4, 4) {
        let ([bu, du], [bv, dv]) = (cubic_bernstein(u), cubic_bernstein(v));
        tensor_sums(4, at, [&bu, &du, &bv, &dv])
    } else if k <= 16 {
        partials_with(rows, cols, at, u, v, &mut [0.0; 4 * 16][..4 * k])
    } else {
        partials_with(rows, cols, at, u, v, &mut alloc::vec![0.0; 4 * k])
    }
}

/// The cubic Bernstein polynomials at `t` and their derivatives, written
/// out (a third fewer instructions for a hit than the recursion of
/// [`bernstein_with_deriv_unchecked`] on four values): `(1 − t)³, 3t(1 − t)², 3t²(1 − t), t³` and `−3(1 − t)², 3(1 −
/// t)(1 − 3t), 3t(2 − 3t), 3t²`.
#[inline(always)]
fn cubic_bernstein(t: f64) -> [[f64; 4]; 2] {
    let s = 1.0 - t;
    let (ss, tt) = (s * s, t * t);
    [
        [ss * s, 3.0 * t * ss, 3.0 * tt * s, tt * t],
        [
            -3.0 * ss,
            3.0 * s * (1.0 - 3.0 * t),
            3.0 * t * (2.0 - 3.0 * t),
            3.0 * tt,
        ],
    ]
}

/// [`partials`] with `scratch` of four rows of `max(rows, cols)` values
/// (the Bernstein values and derivatives of [`bernstein_with_deriv_unchecked`]).
fn partials_with<V: Vector>(
    rows: usize,
    cols: usize,
    at: impl Fn(usize) -> V,
    u: f64,
    v: f64,
    scratch: &mut [f64],
) -> (V, V, V) {
    let k = scratch.len() / 4;
    let (bu, rest) = scratch.split_at_mut(k);
    let (du, rest) = rest.split_at_mut(k);
    let (bv, dv) = rest.split_at_mut(k);
    let (bu, du, bv, dv) = (
        &mut bu[..rows],
        &mut du[..rows],
        &mut bv[..cols],
        &mut dv[..cols],
    );
    bernstein_with_deriv_unchecked(u, bu, du);
    bernstein_with_deriv_unchecked(v, bv, dv);
    tensor_sums(cols, at, [bu, du, bv, dv])
}

/// `Σ P_ij B_i B_j`, `Σ P_ij B'_i B_j` and `Σ P_ij B_i B'_j` over the net
/// of `cols` columns `at(i · cols + j)`, from the values `[B_i, B'_i, B_j,
/// B'_j]`: the sums along `v` of each row, then weighted in `u`.
#[inline(always)]
fn tensor_sums<V: Vector>(
    cols: usize,
    at: impl Fn(usize) -> V,
    [bu, du, bv, dv]: [&[f64]; 4],
) -> (V, V, V) {
    let (mut f, mut fu, mut fv) = (V::default(), V::default(), V::default());
    for (i, (&b, &d)) in bu.iter().zip(du).enumerate() {
        let (mut r, mut rv) = (V::default(), V::default());
        for (j, (&c, &e)) in bv.iter().zip(dv).enumerate() {
            let q = at(i * cols + j);
            r += q * c;
            rv += q * e;
        }
        f += r * b;
        fu += r * d;
        fv += rv * b;
    }
    (f, fu, fv)
}
