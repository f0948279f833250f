//! Fast repeated sampling: tabulated Bernstein values and forward
//! differencing (chapter §6.3, Methods 1-3, Fig. 6.4).

use alloc::vec::Vec;

use super::BezierCurve;
use crate::error::{Error, Result};
use crate::math::powi;
use crate::vector::{Vector, check_scalars};

/// The Bernstein values `B_i^n(x_j)` of one degree at fixed local
/// parameters, computed once (chapter §6.3, Method 2): each point then costs
/// `n + 1` multiply-adds and no recomputation of the basis.
///
/// ```
/// use casteljau::{BezierCurve, curve::bezier::BernsteinTable};
/// use glam::DVec2;
/// let table = BernsteinTable::uniform(3, 100)?; // 101 samples, an integer index per sample
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(0.7, 1.0), DVec2::new(0.3, 1.0), DVec2::X])?;
/// let mut out = vec![DVec2::ZERO; table.len()];
/// table.eval_into(&c, &mut out)?;
/// assert!((out[50] - DVec2::new(0.5, 0.75)).length() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BernsteinTable {
    degree: usize,
    params: Vec<f64>,
    values: Vec<f64>,
}

impl BernsteinTable {
    /// The table at local parameters `params` (any reals).
    ///
    /// # Errors
    /// [`Error::TooShort`] for no parameters; [`Error::NonFinite`];
    /// [`Error::TooLarge`] if the table cannot be allocated.
    pub fn new(degree: usize, params: Vec<f64>) -> Result<Self> {
        if params.is_empty() {
            return Err(Error::TooShort {
                what: "parameters",
                needed: 1,
                got: 0,
            });
        }
        check_scalars("parameters", &params)?;
        let size = params
            .len()
            .checked_mul(degree.saturating_add(1))
            .ok_or(Error::TooLarge {
                what: "Bernstein table",
                requested: usize::MAX,
            })?;
        let mut values = crate::vector::try_vec("Bernstein table", size, 0.0)?;
        for (row, &x) in values.chunks_exact_mut(degree + 1).zip(&params) {
            crate::poly::bernstein_all_unchecked(x, row);
        }
        Ok(BernsteinTable {
            degree,
            params,
            values,
        })
    }

    /// The table at `x_j = j/steps`, j = 0..=steps (chapter §6.3: an integer
    /// index `j` instead of a real `t`).
    ///
    /// # Errors
    /// [`Error::TooShort`] for `steps = 0`; [`Error::TooLarge`].
    pub fn uniform(degree: usize, steps: usize) -> Result<Self> {
        if steps == 0 {
            return Err(Error::TooShort {
                what: "steps",
                needed: 1,
                got: 0,
            });
        }
        let count = steps.checked_add(1).ok_or(Error::TooLarge {
            what: "Bernstein table",
            requested: usize::MAX,
        })?;
        let mut params = crate::vector::try_vec("Bernstein table", count, 0.0)?;
        for (j, p) in params.iter_mut().enumerate() {
            *p = j as f64 / steps as f64;
        }
        Self::new(degree, params)
    }

    /// The degree of the tabulated basis.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The number of tabulated parameters.
    pub fn len(&self) -> usize {
        self.params.len()
    }

    /// Always false: a table holds at least one parameter.
    pub fn is_empty(&self) -> bool {
        self.params.is_empty()
    }

    /// The local parameters.
    pub fn params(&self) -> &[f64] {
        &self.params
    }

    /// The values `B_0^n(x_j), …, B_n^n(x_j)` of sample `j`.
    pub fn row(&self, j: usize) -> &[f64] {
        let w = self.degree + 1;
        self.values.get(j * w..(j + 1) * w).unwrap_or(&[])
    }

    /// The curve at every tabulated parameter into `out`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the curve's degree or `out.len()` does not match.
    pub fn eval_into<V: Vector>(&self, curve: &BezierCurve<V>, out: &mut [V]) -> Result<()> {
        if curve.degree() != self.degree {
            return Err(Error::LengthMismatch {
                what: "curve degree",
                expected: self.degree,
                got: curve.degree(),
            });
        }
        if out.len() != self.params.len() {
            return Err(Error::LengthMismatch {
                what: "output points",
                expected: self.params.len(),
                got: out.len(),
            });
        }
        for (o, row) in out
            .iter_mut()
            .zip(self.values.chunks_exact(self.degree + 1))
        {
            *o = row
                .iter()
                .zip(curve.points())
                .fold(V::zero(), |acc, (w, p)| acc + *p * *w);
        }
        crate::vector::check_result("tabulated evaluation", out)
    }
}

/// Stirling numbers of the second kind `S(j, k)` for `j, k ≤ n`, row-major.
fn stirling2(n: usize) -> Vec<f64> {
    let w = n + 1;
    let mut s = alloc::vec![0.0; w * w];
    s[0] = 1.0;
    for j in 1..=n {
        for k in 1..=j {
            s[j * w + k] = k as f64 * s[(j - 1) * w + k] + s[(j - 1) * w + k - 1];
        }
    }
    s
}

/// Uniform-step evaluation by forward differences (chapter §6.3, Method 3,
/// Fig. 6.4, generalized from cubics to any degree): after the start-up,
/// each point costs `n` vector additions (`B += dB; dB += ddB; …`).
///
/// The start-up differences come from the monomial form in the local
/// parameter: `Δ^k P(x_0) = Σ_{j≥k} a_j h^j k! S(j, k)` (Stirling numbers of
/// the second kind), which for cubics is the chapter's
/// `dB(0) = cΔt + bΔ²t + aΔ³t`, `ddB(0) = 2bΔ²t + 6aΔ³t`, `dddB = 6aΔ³t` (L376-L378).
/// Rounding drifts slowly with the number of steps (about 2e-11 after 10^5
/// steps for the chapter's teardrop); [`ForwardDifferences::resync_every`]
/// restarts the table from the exact polynomial at a fixed period.
///
/// ```
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// // chapter L408-L415: the teardrop with dt = 0.01
/// let c = BezierCurve::new(vec![DVec2::new(0.0, 1.0), DVec2::new(5.0, 0.5), DVec2::new(0.0, 0.5), DVec2::new(0.0, 1.0)])?;
/// let pts: Vec<_> = c.forward_differences(100)?.collect();
/// assert_eq!(pts.len(), 101);
/// assert!((pts[50] - DVec2::new(15.0 / 8.0, 5.0 / 8.0)).length() < 1e-13);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct ForwardDifferences<V: Vector> {
    /// Monomial coefficients in the local parameter (for restarts).
    local: Vec<V>,
    /// `P, ΔP, Δ²P, …, Δ^n P` at the current step.
    table: Vec<V>,
    step: usize,
    steps: usize,
    resync: Option<usize>,
}

impl<V: Vector> ForwardDifferences<V> {
    fn restart(&mut self) {
        let n = self.local.len() - 1;
        let h = 1.0 / self.steps as f64;
        let x0 = self.step as f64 * h;
        // Taylor shift: coefficients of P(x0 + y) in y (repeated synthetic division).
        let mut a = self.local.clone();
        for i in 0..n {
            for j in (i..n).rev() {
                let next = a[j + 1];
                a[j] += next * x0;
            }
        }
        let s = stirling2(n);
        let w = n + 1;
        let mut kfact = 1.0;
        for k in 0..=n {
            if k > 0 {
                kfact *= k as f64;
            }
            let mut d = V::zero();
            for (j, aj) in a.iter().enumerate().skip(k) {
                d += *aj * (powi(h, j) * kfact * s[j * w + k]);
            }
            self.table[k] = d;
        }
    }

    /// Restarts the difference table from the exact polynomial every
    /// `period` steps (drift control); `0` turns restarts off.
    pub fn resync_every(mut self, period: usize) -> Self {
        self.resync = (period > 0).then_some(period);
        self
    }

    /// The initial table `P(0), ΔP(0), …, Δ^n P(0)` (for the cubic the
    /// chapter's `B(0), dB(0), ddB(0), dddB`), or the current one mid-run.
    pub fn table(&self) -> &[V] {
        &self.table
    }
}

impl<V: Vector> Iterator for ForwardDifferences<V> {
    type Item = V;
    fn next(&mut self) -> Option<V> {
        if self.step > self.steps {
            return None;
        }
        if let Some(p) = self.resync
            && self.step > 0
            && self.step.is_multiple_of(p)
        {
            self.restart();
        }
        let out = self.table[0];
        let n = self.table.len();
        for k in 0..n - 1 {
            let next = self.table[k + 1];
            self.table[k] += next;
        }
        self.step += 1;
        Some(out)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let r = (self.steps + 1).saturating_sub(self.step);
        (r, Some(r))
    }
}

impl<V: Vector> ExactSizeIterator for ForwardDifferences<V> {}

impl<V: Vector> BezierCurve<V> {
    /// The `steps + 1` points at `x_j = j/steps` of the interval by forward
    /// differencing; see [`ForwardDifferences`].
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let pts: Vec<DVec2> = c.forward_differences(4)?.collect();
    /// assert_eq!(pts.len(), 5);
    /// assert!((pts[2] - c.eval(0.5)).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::TooShort`] for `steps = 0`; [`Error::NumericOverflow`] if the
    /// monomial form overflows.
    pub fn forward_differences(&self, steps: usize) -> Result<ForwardDifferences<V>> {
        if steps == 0 {
            return Err(Error::TooShort {
                what: "steps",
                needed: 1,
                got: 0,
            });
        }
        let local = self.with_domain(crate::Interval::UNIT).to_monomial()?;
        let n = self.degree();
        let mut fd = ForwardDifferences {
            local: local.coeffs().to_vec(),
            table: alloc::vec![V::zero(); n + 1],
            step: 0,
            steps,
            resync: None,
        };
        fd.restart();
        crate::vector::check_result("forward differences", &fd.table)?;
        Ok(fd)
    }
}
