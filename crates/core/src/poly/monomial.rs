//! Polynomial curves in monomial form (lecture §2.1, Def. 2.1, Algorithm 2.1).

use alloc::vec::Vec;

use crate::error::{Error, Result};
use crate::vector::{Vector, check_finite};

/// A polynomial curve `P(u) = Σ_{i=0}^{n} a_i u^i` with coefficients
/// `a_i ∈ R^d` (lecture Def. 2.1), stored in ascending order.
///
/// ```
/// use casteljau::MonomialCurve;
/// use glam::DVec3;
/// // lecture L328: a0 = (0,2,1), a1 = (-1,0,3), a2 = (1,-2,1), a3 = (7,1,5)
/// let p = MonomialCurve::new(vec![
///     DVec3::new(0.0, 2.0, 1.0), DVec3::new(-1.0, 0.0, 3.0),
///     DVec3::new(1.0, -2.0, 1.0), DVec3::new(7.0, 1.0, 5.0),
/// ])?;
/// assert_eq!(p.eval(2.0), DVec3::new(58.0, 2.0, 51.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "Vec<V>",
        into = "Vec<V>",
        bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct MonomialCurve<V: Vector> {
    coeffs: Vec<V>,
}

impl<V: Vector> MonomialCurve<V> {
    /// A curve from its coefficients `a_0, …, a_n`.
    ///
    /// # Errors
    /// [`Error::TooShort`] for no coefficients; [`Error::NonFinite`] for a NaN
    /// or infinite coordinate.
    pub fn new(coeffs: Vec<V>) -> Result<Self> {
        if coeffs.is_empty() {
            return Err(Error::TooShort {
                what: "polynomial coefficients",
                needed: 1,
                got: 0,
            });
        }
        check_finite("polynomial coefficients", &coeffs)?;
        Ok(MonomialCurve { coeffs })
    }

    /// The coefficients `a_0, …, a_n`.
    pub fn coeffs(&self) -> &[V] {
        &self.coeffs
    }

    /// The degree `n` (the number of coefficients minus one).
    pub fn degree(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// `P(u)` by Horner's scheme (lecture Algorithm 2.1): `p := a_n;
    /// p := p·u + a_i` for `i = n−1 … 0`. Cost: n multiplications and n additions.
    #[inline]
    pub fn eval(&self, u: f64) -> V {
        horner(&self.coeffs, u)
    }

    /// The derivative curve `P'(u) = Σ i a_i u^(i−1)` (degree `n − 1`; the
    /// derivative of a constant is the zero constant).
    ///
    /// ```
    /// use casteljau::MonomialCurve;
    /// let p = MonomialCurve::new(vec![1.0, 2.0, 3.0])?; // 1 + 2u + 3u²
    /// assert_eq!(p.derivative().coeffs(), &[2.0, 6.0]);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn derivative(&self) -> MonomialCurve<V> {
        let coeffs = if self.coeffs.len() == 1 {
            alloc::vec![V::zero()]
        } else {
            self.coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, a)| *a * i as f64)
                .collect()
        };
        MonomialCurve { coeffs }
    }

    /// The blossom at `args` (length `n`), lecture eq. 2.11.
    ///
    /// # Errors
    /// See [`crate::poly::blossom_monomial`].
    pub fn blossom(&self, args: &[f64]) -> Result<V> {
        crate::poly::blossom_monomial(&self.coeffs, args)
    }
}

impl<V: Vector> TryFrom<Vec<V>> for MonomialCurve<V> {
    type Error = Error;
    fn try_from(v: Vec<V>) -> Result<Self> {
        MonomialCurve::new(v)
    }
}

impl<V: Vector> From<MonomialCurve<V>> for Vec<V> {
    fn from(c: MonomialCurve<V>) -> Self {
        c.coeffs
    }
}

/// Horner's scheme on ascending coefficients (lecture Algorithm 2.1).
#[inline]
fn horner<V: Vector>(coeffs: &[V], u: f64) -> V {
    let mut it = coeffs.iter().rev();
    let mut p = *it.next().unwrap_or(&V::zero());
    for a in it {
        p = p * u + *a;
    }
    p
}
