//! Real roots of polynomials in Bernstein form by subdivision, using the
//! convex hull property and variation diminution (lecture Thm. 3.3.1,
//! 3.3.5; lecture §3.2.2).

use alloc::vec::Vec;

use crate::error::{Error, Result};
use crate::kernel::split_points;
use crate::vector::check_scalars;

/// The roots in `[0, 1]` of `p(x) = Σ c_i B_i^n(x)`, in increasing order,
/// each to within `tol` (roots closer than `tol` are merged).
///
/// A piece whose coefficients have no sign change has no root (variation
/// diminution), so only pieces that may hold roots are split. Roots of even
/// multiplicity are found when the coefficients change sign around them,
/// which they do near a double root (`c_1 = (a − r)(b − r) < 0` for `(x − r)²`). The recursion stops at
/// width `max(tol, 2^-60)`. Cost O(n² · r · log(1/tol)) for r roots.
///
/// ```
/// use casteljau::curve::bezier::bernstein_roots;
/// // (x - 1/4)(x - 3/4) = x² - x + 3/16 in Bernstein form: 3/16, -5/16, 3/16
/// let r = bernstein_roots(&[3.0 / 16.0, -5.0 / 16.0, 3.0 / 16.0], 1e-14)?;
/// assert!((r[0] - 0.25).abs() < 1e-14 && (r[1] - 0.75).abs() < 1e-14);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for no coefficients; [`Error::NonFinite`];
/// [`Error::InvalidTolerance`] for `tol ≤ 0`; [`Error::Degenerate`] if every
/// coefficient is zero (every point is a root).
pub fn bernstein_roots(coeffs: &[f64], tol: f64) -> Result<Vec<f64>> {
    if coeffs.is_empty() {
        return Err(Error::TooShort {
            what: "coefficients",
            needed: 1,
            got: 0,
        });
    }
    check_scalars("coefficients", coeffs)?;
    crate::vector::check_tolerance(tol)?;
    if coeffs.iter().all(|c| *c == 0.0) {
        return Err(Error::Degenerate {
            what: "the polynomial is identically zero",
        });
    }
    let width = tol.max(1.0 / (1u64 << 60) as f64);
    let mut roots = Vec::new();
    let mut stack: Vec<(Vec<f64>, f64, f64)> = alloc::vec![(coeffs.to_vec(), 0.0, 1.0)];
    while let Some((c, a, b)) = stack.pop() {
        let n = c.len() - 1;
        if c[0] == 0.0 {
            roots.push(a);
        }
        if c[n] == 0.0 {
            roots.push(b);
        }
        if !may_have_interior_root(&c) {
            continue;
        }
        if b - a <= width {
            roots.push(chord_root(&c, a, b));
            continue;
        }
        let (left, right) = split_points(&c, 0.5);
        let m = 0.5 * (a + b);
        // Push right first so that the left half is processed first.
        stack.push((right, m, b));
        stack.push((left, a, m));
    }
    roots.sort_by(f64::total_cmp);
    roots.dedup_by(|x, y| (*x - *y).abs() <= tol);
    Ok(roots)
}

/// Whether the open interval may hold a root: with all coefficients `≥ 0`
/// (or all `≤ 0`) and not all zero, every `B_i > 0` inside makes `p ≠ 0` there.
fn may_have_interior_root(c: &[f64]) -> bool {
    c.iter().any(|v| *v > 0.0) && c.iter().any(|v| *v < 0.0)
}

/// The zero of the chord from `(a, c_0)` to `(b, c_n)`, clamped to `[a, b]`.
fn chord_root(c: &[f64], a: f64, b: f64) -> f64 {
    let (f0, f1) = (c[0], c[c.len() - 1]);
    if f0 == f1 {
        return 0.5 * (a + b);
    }
    let x = f0 / (f0 - f1);
    (a + x * (b - a)).clamp(a, b)
}
