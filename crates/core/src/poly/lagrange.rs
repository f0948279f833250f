//! Lagrange basis and interpolation (lecture §2.2.1, Def. 2.2, Thm. 2.1).

use alloc::vec::Vec;

use crate::error::{Error, Result};
use crate::vector::{Vector, check_finite, check_scalars};

/// The Lagrange basis `L_i^n(u) = Π_{j≠i} (u − t_j)/(t_i − t_j)` of
/// distinct nodes `t_0, …, t_n` (lecture Def. 2.2; the expanded display at
/// L359 wrongly includes the factor `j = i`).
///
/// `L_i(t_j) = δ_ij` (lecture Thm. 2.1).
///
/// ```
/// use casteljau::LagrangeBasis;
/// // lecture L377-L385: nodes (0, 1/2, 1); at u = 1/4 the basis is (3/8, 3/4, -1/8)
/// let l = LagrangeBasis::new(vec![0.0, 0.5, 1.0])?;
/// let mut v = [0.0; 3];
/// l.eval_all(0.25, &mut v)?;
/// assert_eq!(v, [0.375, 0.75, -0.125]);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "Vec<f64>", into = "Vec<f64>"))]
pub struct LagrangeBasis {
    nodes: Vec<f64>,
    /// Barycentric weights `w_i = 1 / Π_{j≠i} (t_i − t_j)`.
    weights: Vec<f64>,
}

impl LagrangeBasis {
    /// The basis of the given nodes (any order, pairwise distinct).
    ///
    /// # Errors
    /// [`Error::TooShort`], [`Error::NonFinite`], [`Error::Coincident`];
    /// [`Error::NumericOverflow`] if the weights leave f64's range (nodes
    /// extremely close together or far apart).
    pub fn new(nodes: Vec<f64>) -> Result<Self> {
        if nodes.is_empty() {
            return Err(Error::TooShort {
                what: "nodes",
                needed: 1,
                got: 0,
            });
        }
        check_scalars("nodes", &nodes)?;
        for i in 1..nodes.len() {
            if nodes[..i].contains(&nodes[i]) {
                return Err(Error::Coincident {
                    what: "nodes",
                    index: i,
                });
            }
        }
        let weights: Vec<f64> = (0..nodes.len())
            .map(|i| {
                let p = nodes
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .fold(1.0, |p, (_, tj)| p * (nodes[i] - tj));
                1.0 / p
            })
            .collect();
        if weights.iter().any(|w| !w.is_finite() || *w == 0.0) {
            return Err(Error::NumericOverflow {
                what: "Lagrange weights",
            });
        }
        Ok(LagrangeBasis { nodes, weights })
    }

    /// The nodes `t_0, …, t_n`.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The degree `n` (number of nodes minus one).
    pub fn degree(&self) -> usize {
        self.nodes.len() - 1
    }

    /// `L_i(u)` by the product of Def. 2.2 (0 for `i > n`). Cost O(n).
    ///
    /// ```
    /// use casteljau::LagrangeBasis;
    /// let l = LagrangeBasis::new(vec![0.0, 0.5, 1.0])?;
    /// assert_eq!(l.eval(1, 0.5), 1.0);
    /// assert_eq!(l.eval(1, 2.0), -8.0); // lecture L377-L385
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    pub fn eval(&self, i: usize, u: f64) -> f64 {
        if i >= self.nodes.len() {
            return 0.0;
        }
        self.nodes
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .fold(1.0, |p, (_, tj)| p * (u - tj) / (self.nodes[i] - tj))
    }

    /// All `L_0(u) … L_n(u)` into `out` (length `n + 1`). Cost O(n²).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for a wrong `out` length; [`Error::NonFinite`] for a non-finite `u`;
    /// [`Error::NumericOverflow`] when a value overflows (nodes extremely close together).
    pub fn eval_all(&self, u: f64, out: &mut [f64]) -> Result<()> {
        if out.len() != self.nodes.len() {
            return Err(Error::LengthMismatch {
                what: "Lagrange values",
                expected: self.nodes.len(),
                got: out.len(),
            });
        }
        crate::vector::check_scalar("parameter", u)?;
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.eval(i, u);
        }
        crate::vector::check_result("Lagrange values", out)
    }
}

impl TryFrom<Vec<f64>> for LagrangeBasis {
    type Error = Error;
    fn try_from(v: Vec<f64>) -> Result<Self> {
        LagrangeBasis::new(v)
    }
}

impl From<LagrangeBasis> for Vec<f64> {
    fn from(b: LagrangeBasis) -> Self {
        b.nodes
    }
}

/// The unique polynomial curve of degree ≤ n through `(t_i, p_i)`
/// (lecture Thm. 2.1): `P(u) = Σ p_i L_i(u)`.
///
/// Evaluated by the barycentric formula `Σ w_i p_i/(u − t_i) / Σ w_i/(u − t_i)`,
/// O(n) per point and exact at the nodes.
///
/// ```
/// use casteljau::LagrangeCurve;
/// use glam::DVec2;
/// let pts = vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(2.0, 4.0)];
/// let c = LagrangeCurve::new(vec![0.0, 1.0, 2.0], pts)?;
/// assert_eq!(c.eval(1.0), DVec2::new(1.0, 1.0));
/// assert!((c.eval(3.0) - DVec2::new(3.0, 9.0)).length() < 1e-12);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned")
)]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "LagrangeData<V>", into = "LagrangeData<V>")
)]
pub struct LagrangeCurve<V: Vector> {
    basis: LagrangeBasis,
    points: Vec<V>,
}

/// The serialized form of a [`LagrangeCurve`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "V: Vector + serde::Serialize + serde::de::DeserializeOwned")]
struct LagrangeData<V: Vector> {
    nodes: Vec<f64>,
    points: Vec<V>,
}

#[cfg(feature = "serde")]
impl<V: Vector> TryFrom<LagrangeData<V>> for LagrangeCurve<V> {
    type Error = Error;
    fn try_from(d: LagrangeData<V>) -> Result<Self> {
        LagrangeCurve::new(d.nodes, d.points)
    }
}

#[cfg(feature = "serde")]
impl<V: Vector> From<LagrangeCurve<V>> for LagrangeData<V> {
    fn from(c: LagrangeCurve<V>) -> Self {
        LagrangeData {
            nodes: c.basis.nodes,
            points: c.points,
        }
    }
}

impl<V: Vector> LagrangeCurve<V> {
    /// The interpolant of `points[i]` at `nodes[i]`.
    ///
    /// # Errors
    /// As [`LagrangeBasis::new`], plus [`Error::LengthMismatch`] if the
    /// lengths differ and [`Error::NonFinite`] for a bad point.
    pub fn new(nodes: Vec<f64>, points: Vec<V>) -> Result<Self> {
        let basis = LagrangeBasis::new(nodes)?;
        if points.len() != basis.nodes.len() {
            return Err(Error::LengthMismatch {
                what: "interpolation points",
                expected: basis.nodes.len(),
                got: points.len(),
            });
        }
        check_finite("interpolation points", &points)?;
        Ok(LagrangeCurve { basis, points })
    }

    /// The basis.
    pub fn basis(&self) -> &LagrangeBasis {
        &self.basis
    }

    /// The interpolated points `p_i`.
    pub fn points(&self) -> &[V] {
        &self.points
    }

    /// `P(u)`, exact at the nodes.
    pub fn eval(&self, u: f64) -> V {
        let mut num = V::zero();
        let mut den = 0.0;
        for ((t, w), p) in self
            .basis
            .nodes
            .iter()
            .zip(&self.basis.weights)
            .zip(&self.points)
        {
            let d = u - t;
            if d == 0.0 {
                return *p;
            }
            let c = w / d;
            num += *p * c;
            den += c;
        }
        let r = num / den;
        if r.is_finite_vec() {
            r
        } else {
            // Underflow of the barycentric terms far from the nodes: fall back to the product form.
            (0..self.points.len()).fold(V::zero(), |acc, i| {
                acc + self.points[i] * self.basis.eval(i, u)
            })
        }
    }
}
