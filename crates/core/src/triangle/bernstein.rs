//! The Bernstein polynomials over a triangle (lecture Def. 9.2, eq. 9.3;
//! chapter eq. 6.37): `B_ijk^n(u, v, w) = n!/(i! j! k!) u^i v^j w^k`, a
//! basis of the bivariate polynomials of degree at most `n` (Thm. 9.2),
//! positive inside the triangle, a partition of unity (9.4), and built by
//! the recursion (9.5) `B_ijk^n = u B_(i−1)jk^(n−1) + v B_i(j−1)k^(n−1) +
//! w B_ij(k−1)^(n−1)`; and the polar forms of the monomials `x^a y^b`
//! (Thm. 9.4).

use glam::DVec2;

use super::index::{count, indices, position};
use crate::error::{Error, Result};
use crate::poly::binomial;

/// `B_ijk^n(b)`, `n = i + j + k`, from its closed form.
pub fn bernstein([i, j, k]: [usize; 3], [u, v, w]: [f64; 3]) -> f64 {
    let n = i + j + k;
    // n!/(i! j! k!) = C(n, i) C(n − i, j)
    binomial(n, i) * binomial(n - i, j) * powi(u, i) * powi(v, j) * powi(w, k)
}

fn powi(x: f64, e: usize) -> f64 {
    (0..e).fold(1.0, |acc, _| acc * x)
}

/// Every `B_ijk^n(b)` of degree `n` into `out`, in the storage order of
/// [`super::index`], by the recursion (9.5): `O(n²)` products.
///
/// # Errors
/// [`Error::TooLarge`] beyond [`super::index::MAX_DEGREE`];
/// [`Error::LengthMismatch`] unless `out` holds `(n + 1)(n + 2)/2` values.
pub fn bernstein_all(n: usize, [u, v, w]: [f64; 3], out: &mut [f64]) -> Result<()> {
    super::index::check_degree(n)?;
    if out.len() != count(n) {
        return Err(Error::LengthMismatch {
            what: "triangular Bernstein values",
            expected: count(n),
            got: out.len(),
        });
    }
    out.iter_mut().for_each(|x| *x = 0.0);
    out[0] = 1.0;
    // degree d from a copy of degree d − 1 (at its own positions)
    let mut prev = alloc::vec![0.0; count(n)];
    for d in 1..=n {
        prev[..count(d - 1)].copy_from_slice(&out[..count(d - 1)]);
        for [i, j, k] in indices(d) {
            let at = |a: usize, b: usize, c: usize| prev[position([a, b, c])];
            let mut s = 0.0;
            if i > 0 {
                s += u * at(i - 1, j, k);
            }
            if j > 0 {
                s += v * at(i, j - 1, k);
            }
            if k > 0 {
                s += w * at(i, j, k - 1);
            }
            out[position([i, j, k])] = s;
        }
    }
    Ok(())
}

/// The polar form of the monomial `x^a y^b` taken as a polynomial of degree
/// `n = args.len() ≥ a + b` (Thm. 9.4): symmetric, affine in each
/// argument, equal to `x^a y^b` on the diagonal. It is the mean, over the
/// ways of choosing `a` arguments for `x` and `b` others for `y`, of the
/// products of their coordinates (for `n = 2`: `xy ↦ (x₁y₂ + x₂y₁)/2`).
///
/// ```
/// use casteljau::triangle::bernstein::polar_monomial;
/// use glam::DVec2;
/// let (p, q) = (DVec2::new(2.0, 3.0), DVec2::new(5.0, 7.0));
/// // Thm. 9.4's table for n = 2
/// assert_eq!(polar_monomial(1, 1, &[p, q])?, (2.0 * 7.0 + 5.0 * 3.0) / 2.0);
/// assert_eq!(polar_monomial(2, 0, &[p, q])?, 10.0);
/// assert_eq!(polar_monomial(0, 1, &[p, q])?, 5.0);
/// assert_eq!(polar_monomial(0, 0, &[p, q])?, 1.0);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidDegree`] for `a + b` beyond the number of arguments;
/// [`Error::NonFinite`] for an argument that is not finite.
pub fn polar_monomial(a: usize, b: usize, args: &[DVec2]) -> Result<f64> {
    crate::vector::check_finite("polar form arguments", args)?;
    let n = args.len();
    if a + b > n {
        return Err(Error::InvalidDegree {
            degree: n,
            requested: a + b,
        });
    }
    // s[p][q]: the sum over the arguments seen so far of the products with
    // p of them giving x and q giving y (the rest giving 1)
    let mut s = alloc::vec![alloc::vec![0.0; b + 1]; a + 1];
    s[0][0] = 1.0;
    for z in args {
        for p in (0..=a).rev() {
            for q in (0..=b).rev() {
                let mut add = 0.0;
                if p > 0 {
                    add += s[p - 1][q] * z.x;
                }
                if q > 0 {
                    add += s[p][q - 1] * z.y;
                }
                s[p][q] += add;
            }
        }
    }
    // the number of such choices: n!/(a! b! (n − a − b)!)
    let ways = binomial(n, a) * binomial(n - a, b);
    Ok(s[a][b] / ways)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn positive_a_partition_of_unity_and_the_recursion(
            n in 0usize..9, u in 0.001..1.0f64, v in 0.001..1.0f64, w in 0.001..1.0f64,
        ) {
            let s = u + v + w;
            let b = [u / s, v / s, w / s];
            let mut all = alloc::vec![0.0; count(n)];
            bernstein_all(n, b, &mut all).unwrap();
            prop_assert!((all.iter().sum::<f64>() - 1.0).abs() < 1e-13);
            for ijk in indices(n) {
                let closed = bernstein(ijk, b);
                prop_assert!(closed > 0.0);
                prop_assert!((all[position(ijk)] - closed).abs() < 1e-14);
            }
        }

        #[test]
        fn polar_forms_are_symmetric_multiaffine_and_diagonal(
            a in 0usize..3, b in 0usize..3,
            xs in prop::collection::vec((-2.0..2.0f64, -2.0..2.0f64), 4),
            t in -1.0..2.0f64,
        ) {
            let args: alloc::vec::Vec<DVec2> = xs.iter().map(|(x, y)| DVec2::new(*x, *y)).collect();
            let f = |z: &[DVec2]| polar_monomial(a, b, z).unwrap();
            // diagonal
            let p = args[0];
            let diag = f(&[p; 4]);
            prop_assert!((diag - p.x.powi(a as i32) * p.y.powi(b as i32)).abs() < 1e-12);
            // symmetric
            let mut swapped = args.clone();
            swapped.swap(0, 3);
            prop_assert!((f(&args) - f(&swapped)).abs() < 1e-12);
            // affine in the first argument
            let (q, r) = (args[1], args[2]);
            let mut mixed = args.clone();
            mixed[0] = q * (1.0 - t) + r * t;
            let (mut with_q, mut with_r) = (args.clone(), args.clone());
            with_q[0] = q;
            with_r[0] = r;
            prop_assert!((f(&mixed) - (f(&with_q) * (1.0 - t) + f(&with_r) * t)).abs() < 1e-10);
        }
    }

    #[test]
    fn bad_lengths_and_degrees_are_refused() {
        assert!(bernstein_all(3, [0.2, 0.3, 0.5], &mut [0.0; 9]).is_err());
        assert!(polar_monomial(2, 1, &[DVec2::ONE; 2]).is_err());
        assert!(polar_monomial(1, 0, &[DVec2::NAN]).is_err());
        assert!(bernstein_all(usize::MAX, [0.2, 0.3, 0.5], &mut []).is_err());
    }
}
