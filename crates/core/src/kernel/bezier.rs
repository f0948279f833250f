//! Bézier lanes: de Casteljau's algorithm in place, subdivision, blossoms,
//! Horner's scheme in Bernstein form and degree elevation (lecture §3.1-3.2,
//! Thm. 3.4-3.5; chapter §6.3, §6.7-6.9). The slice versions are what the
//! curves call; the lane versions gather a row or column of a net first.

use alloc::vec::Vec;

use super::lane::{Lane, LaneMut};
use crate::error::{Error, Result};
use crate::vector::{Vector, check_scalar, check_scalars};

/// Runs `f` on a mutable copy of `points`, kept on the stack for degrees
/// below 16 so that evaluation does not allocate.
#[inline]
pub(crate) fn with_scratch<V: Vector, R>(points: &[V], f: impl FnOnce(&mut [V]) -> R) -> R {
    super::with_zeroed::<V, 16, R>(points.len(), V::zero(), |work| {
        work.copy_from_slice(points);
        f(work)
    })
}

/// de Casteljau in place at local parameter `x`; returns `F(x)`.
#[inline]
pub(crate) fn de_casteljau_in_place<V: Vector>(work: &mut [V], x: f64) -> V {
    let n = work.len();
    for level in 1..n {
        for i in 0..n - level {
            work[i] = V::lerp(work[i], work[i + 1], x);
        }
    }
    work[0]
}

/// Replaces `w[0..len]` by its `k`-th forward differences scaled by
/// `n!/((n−k)! h^k)`, returning the new length `len − k` (0 if `k ≥ len`).
#[inline]
pub(crate) fn difference_in_place<V: Vector>(w: &mut [V], k: usize, h: f64) -> usize {
    let n = w.len() - 1;
    if k > n {
        return 0;
    }
    let mut len = w.len();
    for j in 0..k {
        let f = (n - j) as f64 / h;
        for i in 0..len - 1 {
            w[i] = (w[i + 1] - w[i]) * f;
        }
        len -= 1;
    }
    len
}

/// The `k`-th derivative at local `x` of the Bézier lane in `work` (which it
/// overwrites) over an interval of length `h`: its `k`-th differences, then
/// de Casteljau on them. Zero for `k` above the degree.
#[inline]
pub(crate) fn deriv_in_place<V: Vector>(work: &mut [V], k: usize, h: f64, x: f64) -> V {
    let len = difference_in_place(work, k, h);
    if len == 0 {
        V::zero()
    } else {
        de_casteljau_in_place(&mut work[..len], x)
    }
}

/// Splits `points` at local parameter `x` (any real: outside `[0, 1]` the
/// combinations extrapolate) into the upper edge and the diagonal of the
/// de Casteljau scheme (lecture Thm. 3.4).
pub(crate) fn split_points<V: Vector>(points: &[V], x: f64) -> (Vec<V>, Vec<V>) {
    let n = points.len();
    let mut right = points.to_vec();
    let mut left = Vec::with_capacity(n);
    left.push(right[0]);
    for level in 1..n {
        for i in 0..n - level {
            right[i] = V::lerp(right[i], right[i + 1], x);
        }
        left.push(right[0]);
    }
    // Each level overwrites all but the last entry, so right[i] = b_i^{n-1-i}:
    // the diagonal of the scheme, read from the apex to the last control point.
    (left, right)
}

/// The cubic Bernstein sum with the basis written out (chapter eq. 6.7):
/// `p` holds four points, `x` is the local parameter. Exact at `x = 0` and
/// `x = 1`; on `[0, 1]` every weight is at most 1, so no partial sum
/// exceeds the largest coordinate (no overflow for points near `f64::MAX`).
#[inline]
pub(crate) fn cubic_bernstein<V: Vector>(p: &[V; 4], x: f64) -> V {
    let y = 1.0 - x;
    let (x2, y2) = (x * x, y * y);
    p[0] * (y2 * y) + p[1] * (3.0 * x * y2) + p[2] * (3.0 * x2 * y) + p[3] * (x2 * x)
}

/// `C(n, i) b_i` for [`bernstein_horner`].
pub(crate) fn binomial_scaled<V: Vector>(points: &[V]) -> Vec<V> {
    let n = points.len() - 1;
    points
        .iter()
        .enumerate()
        .map(|(i, p)| *p * crate::poly::binomial(n, i))
        .collect()
}

/// Horner's scheme in Bernstein form (the Volk-Schumaker scheme) on the
/// binomially scaled points: with `y = 1 − x`, `F = y^n Σ C(n,i) b_i (x/y)^i`
/// for `x < 1/2` and `F = x^n Σ C(n,i) b_i (y/x)^(n−i)` otherwise, so the
/// ratio never exceeds 1 in magnitude. O(n).
#[inline]
pub(crate) fn bernstein_horner<V: Vector>(scaled: &[V], x: f64) -> V {
    let n = scaled.len() - 1;
    let y = 1.0 - x;
    if x < 0.5 {
        let r = x / y;
        let mut acc = scaled[n];
        for p in scaled[..n].iter().rev() {
            acc = acc * r + *p;
        }
        acc * crate::math::powi(y, n)
    } else {
        let r = y / x;
        let mut acc = scaled[0];
        for p in &scaled[1..] {
            acc = acc * r + *p;
        }
        acc * crate::math::powi(x, n)
    }
}

/// `b*_i = (i b_{i−1} + (n + 1 − i) b_i)/(n + 1)`, i = 0..n+1 (lecture eq. 3.8;
/// chapter eq. 6.19), written with one division so that exact data stays exact.
pub(crate) fn elevate_points<V: Vector>(b: &[V]) -> Vec<V> {
    let n = b.len() - 1;
    let m = (n + 1) as f64;
    let mut out = Vec::with_capacity(n + 2);
    out.push(b[0]);
    for i in 1..=n {
        out.push((b[i - 1] * i as f64 + b[i] * (n + 1 - i) as f64) / m);
    }
    out.push(b[n]);
    out
}

/// Gathers a lane into a contiguous buffer (on the stack up to 16 points)
/// and runs `f` on it.
fn gathered<V: Vector, L: Lane<V> + ?Sized, R>(
    points: &L,
    f: impl FnOnce(&mut [V]) -> R,
) -> Result<R> {
    let n = points.len();
    if n == 0 {
        return Err(Error::TooShort {
            what: "control points",
            needed: 1,
            got: 0,
        });
    }
    Ok(super::with_gathered::<V, 16, R>(
        n,
        V::zero(),
        |i| points.at(i),
        f,
    ))
}

fn check_len<V: Vector, M: Lane<V> + ?Sized>(
    what: &'static str,
    out: &M,
    expected: usize,
) -> Result<()> {
    if out.len() != expected {
        return Err(Error::LengthMismatch {
            what,
            expected,
            got: out.len(),
        });
    }
    Ok(())
}

/// `F(x)` at the local parameter `x` by de Casteljau's algorithm (lecture
/// Algorithm 3.1): `b_i^k = (1 − x) b_i^{k−1} + x b_{i+1}^{k−1}`. O(n²), no
/// allocation below degree 16. Any real `x` (outside `[0, 1]` it extrapolates).
///
/// ```
/// use casteljau::kernel::{de_casteljau, Strided};
/// // the cubic of row 1 of a 2 × 4 net
/// let net = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 4.0, 6.0];
/// let row = Strided::row(&net, 4, 1)?;
/// assert_eq!(de_casteljau(&row, 0.5)?, 2.625);
/// assert_eq!(de_casteljau(&net[4..], 0.5)?, 2.625);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for no points; [`Error::NonFinite`] for a non-finite `x`.
pub fn de_casteljau<V: Vector, L: Lane<V> + ?Sized>(points: &L, x: f64) -> Result<V> {
    check_scalar("parameter", x)?;
    gathered(points, |w| de_casteljau_in_place(w, x))
}

/// Splits the Bézier lane at the local parameter `x` into the control points
/// of its two halves (lecture Thm. 3.4: the upper edge and the diagonal of
/// the scheme), written to `left` and `right` (each as long as `points`).
///
/// ```
/// use casteljau::kernel::subdivide;
/// let (mut l, mut r) = ([0.0; 3], [0.0; 3]);
/// subdivide(&[0.0, 2.0, 0.0][..], 0.5, &mut l[..], &mut r[..])?;
/// assert_eq!((l, r), ([0.0, 1.0, 1.0], [1.0, 1.0, 0.0]));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`]; [`Error::NonFinite`]; [`Error::LengthMismatch`].
pub fn subdivide<V, L, ML, MR>(points: &L, x: f64, left: &mut ML, right: &mut MR) -> Result<()>
where
    V: Vector,
    L: Lane<V> + ?Sized,
    ML: LaneMut<V> + ?Sized,
    MR: LaneMut<V> + ?Sized,
{
    check_scalar("parameter", x)?;
    let n = points.len();
    check_len("left half", left, n)?;
    check_len("right half", right, n)?;
    gathered(points, |w| {
        left.set(0, w[0]);
        for level in 1..n {
            for i in 0..n - level {
                w[i] = V::lerp(w[i], w[i + 1], x);
            }
            left.set(level, w[0]);
        }
        for (i, v) in w.iter().enumerate() {
            right.set(i, *v);
        }
    })
}

/// The blossom `b[x_1, …, x_n]` of a Bézier lane at local arguments: de
/// Casteljau with argument `x_k` at level `k` (lecture L816-L839; chapter
/// §6.7). `b[0, …, 0, 1, …, 1]` with `i` ones is `b_i`.
///
/// ```
/// use casteljau::kernel::blossom;
/// assert_eq!(blossom(&[0.0, 3.0, 6.0][..], &[0.0, 1.0])?, 3.0);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`]; [`Error::LengthMismatch`] unless there are `n`
/// arguments; [`Error::NonFinite`]; [`Error::NumericOverflow`] if the value
/// overflows (arguments far outside the interval).
pub fn blossom<V: Vector, L: Lane<V> + ?Sized>(points: &L, args: &[f64]) -> Result<V> {
    let n = points.len().saturating_sub(1);
    if args.len() != n {
        return Err(Error::LengthMismatch {
            what: "blossom arguments",
            expected: n,
            got: args.len(),
        });
    }
    check_scalars("blossom arguments", args)?;
    let value = gathered(points, |w| {
        for (level, &x) in args.iter().enumerate() {
            for i in 0..n - level {
                w[i] = V::lerp(w[i], w[i + 1], x);
            }
        }
        w[0]
    })?;
    crate::vector::check_point("blossom", value)
}

/// `F(x)` by Horner's scheme in Bernstein form (the Volk-Schumaker scheme on
/// `C(n, i) b_i`, lecture §2.3): O(n) instead of de Casteljau's O(n²), to
/// rounding the same for `x ∈ [0, 1]`.
///
/// ```
/// use casteljau::kernel::horner;
/// assert_eq!(horner(&[0.0, 1.0, 4.0, 6.0][..], 0.5)?, 2.625);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`]; [`Error::NonFinite`].
pub fn horner<V: Vector, L: Lane<V> + ?Sized>(points: &L, x: f64) -> Result<V> {
    check_scalar("parameter", x)?;
    gathered(points, |w| {
        let n = w.len() - 1;
        for (i, p) in w.iter_mut().enumerate() {
            *p = *p * crate::poly::binomial(n, i);
        }
        bernstein_horner(w, x)
    })
}

/// Degree elevation of a Bézier lane (lecture Thm. 3.5, eq. 3.8; chapter
/// eq. 6.19): `b̂_i = (i b_{i−1} + (n + 1 − i) b_i)/(n + 1)`, into `out`
/// (one point longer).
///
/// ```
/// use casteljau::kernel::elevate;
/// let mut out = [0.0; 4];
/// elevate(&[0.0, 3.0, 0.0][..], &mut out[..])?;
/// assert_eq!(out, [0.0, 2.0, 2.0, 0.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`]; [`Error::LengthMismatch`] unless `out` has `n + 2` points.
pub fn elevate<V, L, M>(points: &L, out: &mut M) -> Result<()>
where
    V: Vector,
    L: Lane<V> + ?Sized,
    M: LaneMut<V> + ?Sized,
{
    check_len("elevated points", out, points.len() + 1)?;
    gathered(points, |w| {
        for (i, p) in elevate_points(w).into_iter().enumerate() {
            out.set(i, p);
        }
    })
}

/// The power form `b_0 + x (3Δb_0 + x (3Δ²b_0 + x Δ³b_0))` of a cubic in
/// Bernstein form over `[0, 1]` (lecture §2.3: the basis change).
#[inline(always)]
pub(crate) fn power_of_cubic<V: Vector>(b: [V; 4]) -> [V; 4] {
    let d1 = b[1] - b[0];
    let d2 = b[2] - b[1] * 2.0 + b[0];
    let d3 = b[3] - b[2] * 3.0 + b[1] * 3.0 - b[0];
    [b[0], d1 * 3.0, d2 * 3.0, d3]
}

/// `c_0 + x (c_1 + x (c_2 + x c_3))`, by Estrin's scheme
/// `(c_0 + c_1 x) + x² (c_2 + c_3 x)`: the operations of Horner's scheme
/// with two steps of latency instead of three.
#[inline(always)]
pub(crate) fn power_cubic<V: Vector>(c: [V; 4], x: f64) -> V {
    let x2 = x * x;
    (c[1] * x + c[0]) + (c[3] * x + c[2]) * x2
}

/// The first derivative `c_1 + x (2c_2 + 3x c_3)` of [`power_cubic`].
#[inline(always)]
pub(crate) fn power_cubic_deriv<V: Vector>(c: [V; 4], x: f64) -> V {
    c[1] + (c[2] * 2.0 + c[3] * (3.0 * x)) * x
}

/// The second derivative `2c_2 + 6x c_3` of [`power_cubic`].
#[inline(always)]
pub(crate) fn power_cubic_deriv2<V: Vector>(c: [V; 4], x: f64) -> V {
    (c[2] + c[3] * (3.0 * x)) * 2.0
}
