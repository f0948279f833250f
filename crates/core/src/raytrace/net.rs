//! The projected net of a patch, `(r_ij, s_ij)` row by row, with the
//! steps of Bézier clipping done in place: restriction to a sub-interval
//! and halving by de Casteljau's algorithm along one parameter, and
//! evaluation with the first partials. The points live in any buffer (an
//! array on the stack for the common sizes), so that clipping a box
//! allocates nothing.

use glam::DVec2;

use crate::surface::Direction;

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

    /// Restricts the net along `dir` to the local interval `[a, b]`.
    pub(crate) fn restrict(&mut self, dir: Direction, a: f64, b: f64) {
        let (count, len, stride, next) = self.lanes(dir);
        let n = len - 1;
        let p = self.pts.as_mut();
        for k in 0..count {
            let s = k * next;
            let idx = |i: usize| s + i * stride;
            // the left part at b: c_i ← level-i point 0
            if b < 1.0 {
                for l in 1..=n {
                    for i in (l..=n).rev() {
                        p[idx(i)] = p[idx(i - 1)] * (1.0 - b) + p[idx(i)] * b;
                    }
                }
            }
            // then the right part at a / b
            let t = if b > 0.0 { a / b } else { 0.0 };
            if t > 0.0 {
                for l in 1..=n {
                    for i in 0..=n - l {
                        p[idx(i)] = p[idx(i)] * (1.0 - t) + p[idx(i + 1)] * t;
                    }
                }
            }
        }
    }

    /// The two halves along `dir`.
    pub(crate) fn halves(&self, dir: Direction) -> (Self, Self) {
        let (mut x, mut y) = (self.clone(), self.clone());
        x.restrict(dir, 0.0, 0.5);
        y.restrict(dir, 0.5, 1.0);
        (x, y)
    }

    /// The largest distance of a point from the origin.
    pub(crate) fn extent(&self) -> f64 {
        self.points().iter().fold(0.0f64, |m, q| m.max(q.length()))
    }

    /// Whether the bounding box holds the origin, widened by `slack`.
    pub(crate) fn may_hold_origin(&self, slack: f64) -> bool {
        let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for q in self.points() {
            lo = lo.min(*q);
            hi = hi.max(*q);
        }
        lo.x <= slack && lo.y <= slack && hi.x >= -slack && hi.y >= -slack
    }

    /// The point and the first partials at `(u, v)`, by the Bernstein sums
    /// (on the stack for degrees below 16).
    pub(crate) fn eval_partials(&self, u: f64, v: f64) -> (DVec2, DVec2, DVec2) {
        let k = self.rows.max(self.cols);
        if k <= 16 {
            self.partials_with(u, v, &mut [0.0; 5 * 16][..5 * k])
        } else {
            self.partials_with(u, v, &mut alloc::vec![0.0; 5 * k])
        }
    }

    /// [`Net::eval_partials`] with `scratch` of five rows of
    /// `max(rows, cols)` values.
    fn partials_with(&self, u: f64, v: f64, scratch: &mut [f64]) -> (DVec2, DVec2, DVec2) {
        let (n, m) = (self.rows - 1, self.cols - 1);
        let k = scratch.len() / 5;
        let (bu, rest) = scratch.split_at_mut(k);
        let (du, rest) = rest.split_at_mut(k);
        let (bv, rest) = rest.split_at_mut(k);
        let (dv, low) = rest.split_at_mut(k);
        bernstein_and_derivative(n, u, bu, du, low);
        bernstein_and_derivative(m, v, bv, dv, low);
        let (mut f, mut fu, mut fv) = (DVec2::ZERO, DVec2::ZERO, DVec2::ZERO);
        for i in 0..=n {
            for j in 0..=m {
                let q = self.at(i, j);
                f += q * (bu[i] * bv[j]);
                fu += q * (du[i] * bv[j]);
                fv += q * (bu[i] * dv[j]);
            }
        }
        (f, fu, fv)
    }
}

/// The Bernstein polynomials of degree `n` at `t` into `b` and their
/// derivatives into `d` (`n + 1` values each), with `low` (as long) as
/// scratch.
fn bernstein_and_derivative(n: usize, t: f64, b: &mut [f64], d: &mut [f64], low: &mut [f64]) {
    if n == 0 {
        b[0] = 1.0;
        d[0] = 0.0;
        return;
    }
    // degree n − 1 first, by the recurrence; then degree n and the
    // derivative n (B_{i−1}^{n−1} − B_i^{n−1})
    low.fill(0.0);
    low[0] = 1.0;
    for k in 1..n {
        for i in (0..=k).rev() {
            low[i] = low[i] * (1.0 - t) + if i > 0 { low[i - 1] * t } else { 0.0 };
        }
    }
    for i in 0..=n {
        let a = if i > 0 { low[i - 1] } else { 0.0 };
        let c = if i < n { low[i] } else { 0.0 };
        b[i] = a * t + c * (1.0 - t);
        d[i] = n as f64 * (a - c);
    }
}
