//! Eigenvalues and eigenvectors of small dense matrices, for the analysis
//! of subdivision schemes (lecture §11.3): the subdivision matrix's
//! spectrum decides the continuity of the limit, and its dominant left
//! eigenvector is the limit mask.
//!
//! The eigenvalues come from the real Schur form: reduction to upper
//! Hessenberg form by stabilized elementary similarity transformations,
//! then Francis' implicitly double-shifted QR iteration (J. G. F. Francis,
//! *The QR transformation*, 1961/62; the deflation and exceptional shifts
//! of the classic EISPACK `hqr`). Eigenvectors of a real eigenvalue are
//! the null space of `A − λI`, found by elimination with full pivoting
//! and a relative threshold, so that a multiple eigenvalue yields a basis
//! of its whole eigenspace.

use alloc::vec::Vec;

use super::Matrix;
use crate::error::{Error, Result};
use crate::math::sqrt;

/// An eigenvalue `re + i·im` of a real matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Eigenvalue {
    /// The real part.
    pub re: f64,
    /// The imaginary part (`0` for a real eigenvalue; complex ones come in
    /// conjugate pairs).
    pub im: f64,
}

impl Eigenvalue {
    /// `|λ|`.
    pub fn modulus(&self) -> f64 {
        sqrt(self.re * self.re + self.im * self.im)
    }

    /// Whether the imaginary part is zero.
    pub fn is_real(&self) -> bool {
        self.im == 0.0
    }
}

/// The iterations allowed per eigenvalue before [`Error::NoConvergence`].
const MAX_ITERATIONS: usize = 60;

impl Matrix {
    /// The eigenvalues of a square matrix, by modulus from the largest
    /// (ties: the larger real part first, then the positive imaginary
    /// part), each as often as its algebraic multiplicity.
    ///
    /// ```
    /// use casteljau::Matrix;
    /// // lecture §11.3.1: the cubic B-spline's subdivision matrix
    /// let s = Matrix::from_rows(3, 3, vec![
    ///     0.5, 0.5, 0.0,
    ///     0.125, 0.75, 0.125,
    ///     0.0, 0.5, 0.5,
    /// ])?;
    /// let l: Vec<f64> = s.eigenvalues()?.iter().map(|e| e.re).collect();
    /// for (a, b) in l.iter().zip([1.0, 0.5, 0.25]) {
    ///     assert!((a - b).abs() < 1e-14);
    /// }
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for a matrix that is not square;
    /// [`Error::TooShort`] for an empty one; [`Error::NoConvergence`] if
    /// the QR iteration stalls.
    pub fn eigenvalues(&self) -> Result<Vec<Eigenvalue>> {
        let n = self.check_square()?;
        let mut a = self.data.clone();
        hessenberg(&mut a, n);
        let mut values = schur_eigenvalues(&mut a, n)?;
        values.sort_by(|x, y| {
            y.modulus()
                .total_cmp(&x.modulus())
                .then(y.re.total_cmp(&x.re))
                .then(y.im.total_cmp(&x.im))
        });
        Ok(values)
    }

    /// A basis of the right eigenvectors of the real eigenvalue `lambda`:
    /// the null space of `A − λI`, where a pivot below `tolerance` times
    /// the largest entry of `A − λI` counts as zero. Each vector is scaled
    /// to a largest entry of `1` in modulus. Empty when `lambda` is not an
    /// eigenvalue to that tolerance.
    ///
    /// # Errors
    /// As [`Matrix::eigenvalues`], and [`Error::NonFinite`] for a
    /// non-finite `lambda` or `tolerance`.
    pub fn eigenvectors(&self, lambda: f64, tolerance: f64) -> Result<Vec<Vec<f64>>> {
        let n = self.check_square()?;
        if !lambda.is_finite() || !tolerance.is_finite() {
            return Err(Error::NonFinite {
                what: "eigenvalue or tolerance",
                index: None,
            });
        }
        let mut a = self.data.clone();
        for i in 0..n {
            a[i * n + i] -= lambda;
        }
        Ok(null_space(&mut a, n, tolerance))
    }

    /// A basis of the left eigenvectors `l` (`lᵀA = λlᵀ`) of the real
    /// eigenvalue `lambda`: the right eigenvectors of `Aᵀ`, as
    /// [`Matrix::eigenvectors`].
    ///
    /// # Errors
    /// As [`Matrix::eigenvectors`].
    pub fn left_eigenvectors(&self, lambda: f64, tolerance: f64) -> Result<Vec<Vec<f64>>> {
        self.transpose().eigenvectors(lambda, tolerance)
    }

    /// The size of a square, non-empty, finite matrix.
    fn check_square(&self) -> Result<usize> {
        if self.rows != self.cols {
            return Err(Error::LengthMismatch {
                what: "columns of a square matrix",
                expected: self.rows,
                got: self.cols,
            });
        }
        if self.rows == 0 {
            return Err(Error::TooShort {
                what: "matrix rows",
                needed: 1,
                got: 0,
            });
        }
        Ok(self.rows)
    }
}

/// Reduces the row-major `n × n` matrix `a` to upper Hessenberg form by
/// elementary similarity transformations with pivoting (the entries below
/// the subdiagonal are set to zero).
fn hessenberg(a: &mut [f64], n: usize) {
    for m in 1..n.saturating_sub(1) {
        let (mut x, mut p) = (0.0f64, m);
        for j in m..n {
            if a[j * n + m - 1].abs() > x.abs() {
                x = a[j * n + m - 1];
                p = j;
            }
        }
        if p != m {
            for j in m - 1..n {
                a.swap(p * n + j, m * n + j);
            }
            for j in 0..n {
                a.swap(j * n + p, j * n + m);
            }
        }
        if x != 0.0 {
            for i in m + 1..n {
                let y = a[i * n + m - 1] / x;
                if y != 0.0 {
                    a[i * n + m - 1] = 0.0;
                    for j in m..n {
                        a[i * n + j] -= y * a[m * n + j];
                    }
                    for j in 0..n {
                        a[j * n + m] += y * a[j * n + i];
                    }
                }
            }
        }
    }
}

/// `|a|` with the sign of `b`.
fn with_sign(a: f64, b: f64) -> f64 {
    if b >= 0.0 { a.abs() } else { -a.abs() }
}

/// The eigenvalues of the upper Hessenberg matrix `a` (destroyed) by the
/// shifted QR iteration, deflating one or two at a time from the bottom.
fn schur_eigenvalues(a: &mut [f64], n: usize) -> Result<Vec<Eigenvalue>> {
    let at = |i: isize, j: isize| (i as usize) * n + j as usize;
    let mut out = Vec::with_capacity(n);
    let norm: f64 = (0..n)
        .flat_map(|i| (i.saturating_sub(1)..n).map(move |j| (i, j)))
        .map(|(i, j)| a[i * n + j].abs())
        .sum();
    let mut nn = n as isize - 1;
    let mut shift = 0.0;
    let mut its = 0;
    while nn >= 0 {
        // the lowest negligible subdiagonal entry
        let mut l = nn;
        while l >= 1 {
            let mut s = a[at(l - 1, l - 1)].abs() + a[at(l, l)].abs();
            if s == 0.0 {
                s = norm;
            }
            if a[at(l, l - 1)].abs() + s == s {
                a[at(l, l - 1)] = 0.0;
                break;
            }
            l -= 1;
        }
        let mut x = a[at(nn, nn)];
        if l == nn {
            out.push(Eigenvalue {
                re: x + shift,
                im: 0.0,
            });
            nn -= 1;
            its = 0;
            continue;
        }
        let mut y = a[at(nn - 1, nn - 1)];
        let mut w = a[at(nn, nn - 1)] * a[at(nn - 1, nn)];
        if l == nn - 1 {
            // a 2 × 2 block: a real pair or a complex conjugate pair
            let p = 0.5 * (y - x);
            let q = p * p + w;
            let z = sqrt(q.abs());
            x += shift;
            if q >= 0.0 {
                let z = p + with_sign(z, p);
                let lo = if z != 0.0 { x - w / z } else { x + z };
                out.push(Eigenvalue { re: x + z, im: 0.0 });
                out.push(Eigenvalue { re: lo, im: 0.0 });
            } else {
                out.push(Eigenvalue { re: x + p, im: z });
                out.push(Eigenvalue { re: x + p, im: -z });
            }
            nn -= 2;
            its = 0;
            continue;
        }
        if its == MAX_ITERATIONS {
            return Err(Error::NoConvergence {
                what: "QR iteration for the eigenvalues",
            });
        }
        if its == 10 || its == 20 || its == 40 {
            // an exceptional shift breaks a cycle
            shift += x;
            for i in 0..=nn {
                a[at(i, i)] -= x;
            }
            let s = a[at(nn, nn - 1)].abs() + a[at(nn - 1, nn - 2)].abs();
            x = 0.75 * s;
            y = x;
            w = -0.4375 * s * s;
        }
        its += 1;
        // two consecutive small subdiagonal entries, where the double
        // shift's bulge starts
        let mut m = nn - 2;
        let (mut p, mut q, mut r);
        loop {
            let z = a[at(m, m)];
            let rr = x - z;
            let ss = y - z;
            p = (rr * ss - w) / a[at(m + 1, m)] + a[at(m, m + 1)];
            q = a[at(m + 1, m + 1)] - z - rr - ss;
            r = a[at(m + 2, m + 1)];
            let s = p.abs() + q.abs() + r.abs();
            p /= s;
            q /= s;
            r /= s;
            if m == l {
                break;
            }
            let u = a[at(m, m - 1)].abs() * (q.abs() + r.abs());
            let v = p.abs() * (a[at(m - 1, m - 1)].abs() + z.abs() + a[at(m + 1, m + 1)].abs());
            if u + v == v {
                break;
            }
            m -= 1;
        }
        for i in m + 2..=nn {
            a[at(i, i - 2)] = 0.0;
            if i != m + 2 {
                a[at(i, i - 3)] = 0.0;
            }
        }
        // the double QR step on rows l..=nn, columns m..=nn
        let mut k = m;
        while k < nn {
            if k != m {
                p = a[at(k, k - 1)];
                q = a[at(k + 1, k - 1)];
                r = if k != nn - 1 {
                    a[at(k + 2, k - 1)]
                } else {
                    0.0
                };
                x = p.abs() + q.abs() + r.abs();
                if x != 0.0 {
                    p /= x;
                    q /= x;
                    r /= x;
                }
            }
            let s = with_sign(sqrt(p * p + q * q + r * r), p);
            if s != 0.0 {
                if k == m {
                    if l != m {
                        a[at(k, k - 1)] = -a[at(k, k - 1)];
                    }
                } else {
                    a[at(k, k - 1)] = -s * x;
                }
                p += s;
                x = p / s;
                y = q / s;
                let z = r / s;
                q /= p;
                r /= p;
                for j in k..=nn {
                    let mut t = a[at(k, j)] + q * a[at(k + 1, j)];
                    if k != nn - 1 {
                        t += r * a[at(k + 2, j)];
                        a[at(k + 2, j)] -= t * z;
                    }
                    a[at(k + 1, j)] -= t * y;
                    a[at(k, j)] -= t * x;
                }
                let last = nn.min(k + 3);
                for i in l..=last {
                    let mut t = x * a[at(i, k)] + y * a[at(i, k + 1)];
                    if k != nn - 1 {
                        t += z * a[at(i, k + 2)];
                        a[at(i, k + 2)] -= t * r;
                    }
                    a[at(i, k + 1)] -= t * q;
                    a[at(i, k)] -= t;
                }
            }
            k += 1;
        }
    }
    if out.iter().all(|e| e.re.is_finite() && e.im.is_finite()) {
        Ok(out)
    } else {
        Err(Error::NumericOverflow {
            what: "QR iteration for the eigenvalues",
        })
    }
}

/// A basis of the null space of the row-major `n × n` matrix `a`
/// (destroyed), by Gauss–Jordan elimination with full pivoting: a pivot
/// below `tolerance` times the largest entry ends it, the columns left
/// are free.
fn null_space(a: &mut [f64], n: usize, tolerance: f64) -> Vec<Vec<f64>> {
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if scale == 0.0 {
        return (0..n)
            .map(|i| {
                let mut e = alloc::vec![0.0; n];
                e[i] = 1.0;
                e
            })
            .collect();
    }
    let tiny = tolerance.abs() * scale;
    // columns in pivot order: cols[..rank] hold pivots
    let mut cols: Vec<usize> = (0..n).collect();
    let mut rank = 0;
    while rank < n {
        let (mut pr, mut pc, mut best) = (rank, rank, 0.0f64);
        for r in rank..n {
            for (c, col) in cols.iter().enumerate().skip(rank) {
                let v = a[r * n + col].abs();
                if v > best {
                    (pr, pc, best) = (r, c, v);
                }
            }
        }
        if best <= tiny {
            break;
        }
        for j in 0..n {
            a.swap(pr * n + j, rank * n + j);
        }
        cols.swap(pc, rank);
        let c = cols[rank];
        let d = a[rank * n + c];
        for j in 0..n {
            a[rank * n + j] /= d;
        }
        for r in 0..n {
            if r != rank {
                let f = a[r * n + c];
                if f != 0.0 {
                    for j in 0..n {
                        a[r * n + j] -= f * a[rank * n + j];
                    }
                }
            }
        }
        rank += 1;
    }
    cols[rank..]
        .iter()
        .map(|&free| {
            let mut x = alloc::vec![0.0; n];
            x[free] = 1.0;
            for (i, &pc) in cols[..rank].iter().enumerate() {
                x[pc] = -a[i * n + free];
            }
            let m = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            x.iter_mut().for_each(|v| *v /= m);
            x
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(n: usize, d: &[f64]) -> Matrix {
        Matrix::from_rows(n, n, d.to_vec()).unwrap()
    }

    #[test]
    fn triangular_diagonal_and_rotation_spectra() {
        let t = m(3, &[2.0, 1.0, 5.0, 0.0, -3.0, 1.0, 0.0, 0.0, 0.5]);
        let e = t.eigenvalues().unwrap();
        let re: Vec<f64> = e.iter().map(|x| x.re).collect();
        assert_eq!(re, [-3.0, 2.0, 0.5]);
        // a rotation by 90°: ±i
        let r = m(2, &[0.0, -1.0, 1.0, 0.0]);
        let e = r.eigenvalues().unwrap();
        assert_eq!(e[0], Eigenvalue { re: 0.0, im: 1.0 });
        assert_eq!(e[1], Eigenvalue { re: 0.0, im: -1.0 });
        assert!(!e[0].is_real() && (e[0].modulus() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn the_eigenvalues_of_a_companion_matrix_are_the_roots() {
        // x⁴ − 10x³ + 35x² − 50x + 24 = (x−1)(x−2)(x−3)(x−4)
        let c = m(
            4,
            &[
                10.0, -35.0, 50.0, -24.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
                0.0,
            ],
        );
        let e = c.eigenvalues().unwrap();
        for (x, want) in e.iter().zip([4.0, 3.0, 2.0, 1.0]) {
            assert!((x.re - want).abs() < 1e-12 && x.im == 0.0, "{e:?}");
        }
    }

    #[test]
    fn the_null_space_spans_a_multiple_eigenvalue() {
        // diag(1, 1/2, 1/2) in a rotated basis keeps a 2-d eigenspace
        let a = m(3, &[1.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.5]);
        assert_eq!(a.eigenvectors(0.5, 1e-10).unwrap().len(), 2);
        assert_eq!(a.eigenvectors(1.0, 1e-10).unwrap(), [vec![1.0, 0.0, 0.0]]);
        assert!(a.eigenvectors(0.3, 1e-10).unwrap().is_empty());
        // a Jordan block has one eigenvector only
        let j = m(2, &[0.5, 1.0, 0.0, 0.5]);
        assert_eq!(j.eigenvectors(0.5, 1e-10).unwrap().len(), 1);
        let l = j.left_eigenvectors(0.5, 1e-10).unwrap();
        assert_eq!(l, [vec![0.0, 1.0]]);
    }

    proptest::proptest! {
        #[test]
        fn the_spectrum_keeps_the_trace_and_its_eigenvectors_solve(
            n in 1usize..9,
            d in proptest::collection::vec(-4.0f64..4.0, 64),
        ) {
            let a = Matrix::from_rows(n, n, d[..n * n].to_vec()).unwrap();
            let e = a.eigenvalues().unwrap();
            proptest::prop_assert_eq!(e.len(), n);
            let trace: f64 = (0..n).map(|i| a.get(i, i)).sum();
            let sum: f64 = e.iter().map(|x| x.re).sum();
            let im: f64 = e.iter().map(|x| x.im).sum();
            proptest::prop_assert!((trace - sum).abs() < 1e-9 * (1.0 + trace.abs()));
            proptest::prop_assert!(im.abs() < 1e-9);
            // a well-separated real eigenvalue has a computable eigenvector
            let apart = |x: &Eigenvalue| {
                e.iter().filter(|y| (y.re - x.re).abs() + (y.im - x.im).abs() < 0.05).count() == 1
            };
            for x in e.iter().filter(|x| x.is_real() && apart(x)) {
                let v = a.eigenvectors(x.re, 1e-8).unwrap();
                proptest::prop_assert!(!v.is_empty(), "{x:?} of {a:?}");
                let av = a.apply(&v[0]).unwrap();
                for (p, q) in av.iter().zip(&v[0]) {
                    proptest::prop_assert!((p - x.re * q).abs() < 1e-6);
                }
            }
        }
    }

    #[test]
    fn bad_matrices_are_refused() {
        let r = Matrix::from_rows(2, 3, vec![0.0; 6]).unwrap();
        assert!(matches!(r.eigenvalues(), Err(Error::LengthMismatch { .. })));
        // non-finite entries never make a matrix
        assert!(Matrix::from_rows(1, 1, vec![f64::NAN]).is_err());
        let one = m(1, &[3.0]);
        assert!(matches!(
            one.eigenvectors(f64::INFINITY, 1e-9),
            Err(Error::NonFinite { .. })
        ));
        assert_eq!(one.eigenvalues().unwrap()[0].re, 3.0);
    }
}
