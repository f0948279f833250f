//! Binomial coefficients (chapter §6.1.1, eqs. 6.1-6.3; lecture §2.2.2).

use crate::error::{Error, Result};

/// `C(n, k)` exactly as an integer, `None` when it exceeds `u128`.
///
/// Uses `C(n, i+1) = C(n, i)·(n − i)/(i + 1)`, which divides exactly at each
/// step (lecture §2.2.2, L405-L409). `C(n, k) = 0` for `k > n`.
pub fn binomial_exact(n: usize, k: usize) -> Option<u128> {
    if k > n {
        return Some(0);
    }
    let k = k.min(n - k);
    let mut r: u128 = 1;
    for i in 0..k {
        // r·(n−i) is divisible by (i+1): r = C(n, i) and C(n, i)(n−i) = (i+1) C(n, i+1).
        let num = r.checked_mul((n - i) as u128)?;
        r = num / (i as u128 + 1);
    }
    Some(r)
}

/// `C(n, k)` as a `u64`.
///
/// ```
/// assert_eq!(casteljau::poly::binomial_u64(5, 2)?, 10);
/// assert!(casteljau::poly::binomial_u64(68, 34).is_err());
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NumericOverflow`] when the value exceeds `u64::MAX` (first at `n = 68`).
pub fn binomial_u64(n: usize, k: usize) -> Result<u64> {
    binomial_exact(n, k)
        .and_then(|v| u64::try_from(v).ok())
        .ok_or(Error::NumericOverflow {
            what: "binomial coefficient",
        })
}

/// `C(n, k)` as an `f64`: exact whenever the value has at most 53 bits,
/// correctly rounded while it fits `u128`, and a float product beyond.
///
/// ```
/// assert_eq!(casteljau::poly::binomial(7, 3), 35.0);
/// assert_eq!(casteljau::poly::binomial(3, 4), 0.0);
/// ```
pub fn binomial(n: usize, k: usize) -> f64 {
    if let Some(v) = binomial_exact(n, k) {
        return v as f64;
    }
    let k = k.min(n - k);
    let mut r = 1.0;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
        if r.is_infinite() {
            break;
        }
    }
    r
}

/// Row `n` of Pascal's triangle, `C(n, 0..=n)`, into `out` (length `n + 1`),
/// by the recurrence `C(i, j) = C(i−1, j−1) + C(i−1, j)` (chapter §6.1.1).
///
/// ```
/// let mut row = [0.0; 6];
/// casteljau::poly::pascal_row(5, &mut row)?;
/// assert_eq!(row, [1.0, 5.0, 10.0, 10.0, 5.0, 1.0]);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] if `out.len() != n + 1`.
pub fn pascal_row(n: usize, out: &mut [f64]) -> Result<()> {
    if out.len() != n.saturating_add(1) {
        return Err(Error::LengthMismatch {
            what: "Pascal row",
            expected: n.saturating_add(1),
            got: out.len(),
        });
    }
    out[0] = 1.0;
    for i in 1..=n {
        out[i] = 1.0;
        for j in (1..i).rev() {
            out[j] += out[j - 1];
        }
    }
    Ok(())
}
