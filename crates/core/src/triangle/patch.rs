//! The triangular Bézier patch `F(b) = Σ_{i+j+k=n} B_ijk^n(b) P_ijk`
//! (lecture Def. 9.3, eq. 9.6; chapter eq. 6.37) over barycentric
//! coordinates `b = [u, v, w]`, in any dimension (a height `f64`, `DVec2`,
//! `DVec3`, homogeneous `DVec4`).
//!
//! - Evaluation by de Casteljau's algorithm (lecture Alg. 9.1, eq. 9.8;
//!   chapter §6.23.1): `P^r_ijk = u P^(r−1)_(i+1)jk + v P^(r−1)_i(j+1)k +
//!   w P^(r−1)_ij(k+1)`, `F(b) = P^n_000`; [`TriangularPatch::scaffold`]
//!   keeps every level, [`TriangularPatch::intermediate`] gives one point of
//!   a level by the direct formula `P^r_ijk = Σ_{a+b+c=r} B^r_abc(b)
//!   P_(i+a)(j+b)(k+c)` (chapter L1620).
//! - The blossom `f(b₁, …, b_n)`: one de Casteljau step per argument; the
//!   control points are `P_ijk = f(R^i S^j T^k)` (Thm. 9.5).
//! - The corners `P_n00, P_0n0, P_00n` are interpolated, the boundary
//!   curves are the Bézier curves of the boundary points (Thm. 9.6), and
//!   the tangent plane at a corner is spanned by its two neighbours.
//! - Directional derivatives: `D_d F = n Σ B^(n−1)_I(b) (d_u P_(I+e₁) +
//!   d_v P_(I+e₂) + d_w P_(I+e₃))` for a direction `d` (summing to 0), and
//!   the blossom with `r` directions for the `r`-th derivative.
//! - Degree elevation (Alg. 9.2, eq. 9.10; chapter §6.23.3).
//! - Splits (Alg. 9.3; chapter §6.23.2): at a point inside, into three
//!   patches, or on an edge, into two; the sub-patch opposite corner `U`
//!   takes `P^a_0jk`, the others cyclically `P^b_i0k` and `P^c_ij0`; and
//!   1-to-4 at the edges' midpoints, each new point a blossom value
//!   (Fig. 9.7-9.8).

use alloc::vec::Vec;

use super::bernstein::bernstein_all;
use super::index::{check_degree, count, degree_of, indices, position};
use crate::curve::bezier::BezierCurve;
use crate::error::{Error, Result};
use crate::vector::check_result;
use crate::vector::{Vector, check_finite};

/// A triangular Bézier patch of degree `n`: `(n + 1)(n + 2)/2` control
/// points in the storage order of [`super::index`].
#[derive(Clone, Debug, PartialEq)]
pub struct TriangularPatch<V: Vector> {
    degree: usize,
    net: Vec<V>,
}

/// An edge of the domain triangle, named by the coordinate that vanishes
/// on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edge {
    /// `u = 0`: from `P_00n` (`v = 0`) to `P_0n0` (`v = 1`), parameter `v`.
    U0,
    /// `v = 0`: from `P_n00` (`w = 0`) to `P_00n` (`w = 1`), parameter `w`.
    V0,
    /// `w = 0`: from `P_0n0` (`u = 0`) to `P_n00` (`u = 1`), parameter `u`.
    W0,
}

/// The de Casteljau scaffolding at a point: level `r` holds the
/// `(n − r + 1)(n − r + 2)/2` points `P^r_ijk` (`i + j + k = n − r`) in the
/// storage order of degree `n − r`; the last level is the point.
#[derive(Clone, Debug, PartialEq)]
pub struct Scaffold<V> {
    levels: Vec<Vec<V>>,
}

impl<V: Copy> Scaffold<V> {
    /// The levels, the control net first and the point last.
    pub fn levels(&self) -> &[Vec<V>] {
        &self.levels
    }

    /// `P^r_ijk`, `i + j + k = n − r`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a level or an index that is not there.
    pub fn at(&self, r: usize, ijk: [usize; 3]) -> Result<V> {
        let level = self.levels.get(r).ok_or(Error::IndexOutOfRange {
            what: "de Casteljau levels",
            index: r,
            len: self.levels.len(),
        })?;
        let n = self.levels.len() - 1;
        if degree_of(ijk) != Some(n - r) {
            return Err(Error::IndexOutOfRange {
                what: "indices of a de Casteljau level (i + j + k = n − r)",
                index: degree_of(ijk).unwrap_or(usize::MAX),
                len: n - r + 1,
            });
        }
        Ok(level[position(ijk)])
    }

    /// The point of the patch (the last level).
    pub fn point(&self) -> V {
        self.levels[self.levels.len() - 1][0]
    }
}

/// The result of a split: the sub-patches and, for each, its corners in
/// the barycentric coordinates of the original triangle (its own `U`, `V`,
/// `W` in that order).
#[derive(Clone, Debug, PartialEq)]
pub struct Split<V: Vector> {
    /// The sub-patches.
    pub patches: Vec<TriangularPatch<V>>,
    /// Their corners in the original barycentric coordinates.
    pub corners: Vec<[[f64; 3]; 3]>,
}

/// The corners of the four triangles of the 1-to-4 split, in the original
/// barycentric coordinates: `(U, m_UV, m_UW)`, `(m_UV, V, m_VW)`,
/// `(m_UW, m_VW, W)`, `(m_VW, m_UW, m_UV)`.
const SPLIT4_CORNERS: [[[f64; 3]; 3]; 4] = {
    const U: [f64; 3] = [1.0, 0.0, 0.0];
    const V: [f64; 3] = [0.0, 1.0, 0.0];
    const W: [f64; 3] = [0.0, 0.0, 1.0];
    const UV: [f64; 3] = [0.5, 0.5, 0.0];
    const UW: [f64; 3] = [0.5, 0.0, 0.5];
    const VW: [f64; 3] = [0.0, 0.5, 0.5];
    [[U, UV, UW], [UV, V, VW], [UW, VW, W], [VW, UW, UV]]
};

/// The outer face of scaffolding `s` (degree `n`) towards corner `x`:
/// the patch over the triangle with the scaffolding's point in place of
/// corner `x`, whose point `(a, b, c)` is the level-`abc[x]` point with
/// that index set to 0.
fn face<V: Vector>(s: &Scaffold<V>, n: usize, x: usize) -> TriangularPatch<V> {
    let net = indices(n)
        .map(|abc| {
            let mut ijk = abc;
            ijk[x] = 0;
            s.levels[abc[x]][position(ijk)]
        })
        .collect();
    TriangularPatch { degree: n, net }
}

/// Barycentric coordinates that sum to 1 within rounding.
fn check_bary(what: &'static str, b: [f64; 3]) -> Result<()> {
    check_finite(what, &b)?;
    let s = b[0] + b[1] + b[2];
    let scale = 1.0 + b[0].abs() + b[1].abs() + b[2].abs();
    if (s - 1.0).abs() > 1e-12 * scale {
        return Err(Error::ParameterOutOfRange { what, value: s });
    }
    Ok(())
}

/// Runs `f` on a copy of `net`, kept on the stack up to degree 8.
#[inline]
fn with_work<V: Vector, R>(net: &[V], f: impl FnOnce(&mut [V]) -> R) -> R {
    // two sizes, so that a low degree does not clear the larger buffer
    const SMALL: usize = count(4);
    const STACK: usize = count(8);
    let fill = |work: &mut [V]| {
        work.copy_from_slice(net);
        f(work)
    };
    if net.len() <= SMALL {
        crate::kernel::with_zeroed::<V, SMALL, R>(net.len(), V::zero(), fill)
    } else {
        crate::kernel::with_zeroed::<V, STACK, R>(net.len(), V::zero(), fill)
    }
}

/// One de Casteljau step of degree `m` with weights `b` (any triple: a
/// point, or a direction for a derivative): `count(m)` points in, the
/// `count(m − 1)` of the next level out, in place at the front.
pub(crate) fn step<V: Vector>(work: &mut [V], m: usize, [u, v, w]: [f64; 3]) {
    // row j of degree m starts at (m − j)(m − j + 1)/2 and holds P_i,j,m−i−j;
    // the new point (i, j) of degree m − 1 combines P_(i+1)jk and P_ijk+1
    // (row j) with P_i(j+1)k (row j + 1), and is stored where P_i(j+1)k
    // was: row j + 1 is read only by points of rows j + 1 and j, which come
    // first (the rows run from the top)
    for j in (0..m).rev() {
        let top = (m - 1 - j) * (m - j) / 2;
        let bot = (m - j) * (m - j + 1) / 2;
        for i in 0..(m - j) {
            work[top + i] = work[bot + i + 1] * u + work[top + i] * v + work[bot + i] * w;
        }
    }
}

impl<V: Vector> TriangularPatch<V> {
    /// The patch of degree `degree` over the net `net` (storage order of
    /// [`super::index`]; [`super::index::reorder`] converts other orders).
    ///
    /// # Errors
    /// [`Error::TooLarge`] beyond [`super::index::MAX_DEGREE`];
    /// [`Error::LengthMismatch`] unless the net has `(n + 1)(n + 2)/2`
    /// points; [`Error::NonFinite`] for a point that is not finite.
    pub fn new(degree: usize, net: Vec<V>) -> Result<Self> {
        check_degree(degree)?;
        if net.len() != count(degree) {
            return Err(Error::LengthMismatch {
                what: "triangular net for its degree",
                expected: count(degree),
                got: net.len(),
            });
        }
        check_finite("triangular control points", &net)?;
        Ok(TriangularPatch { degree, net })
    }

    /// The degree `n`.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The control points, in storage order.
    pub fn net(&self) -> &[V] {
        &self.net
    }

    /// Control point `P_ijk`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] unless `i + j + k = n`.
    pub fn point(&self, ijk: [usize; 3]) -> Result<V> {
        if degree_of(ijk) != Some(self.degree) {
            return Err(Error::IndexOutOfRange {
                what: "control points (i + j + k = n)",
                index: degree_of(ijk).unwrap_or(usize::MAX),
                len: self.degree + 1,
            });
        }
        Ok(self.net[position(ijk)])
    }

    /// `F(b)` by de Casteljau's algorithm (Alg. 9.1); `b` may lie outside
    /// the triangle (the polynomial is extended).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a coordinate that is not finite;
    /// [`Error::ParameterOutOfRange`] for coordinates that do not sum to 1;
    /// [`Error::NumericOverflow`] where the point overflows (coordinates far
    /// outside the triangle).
    pub fn eval(&self, b: [f64; 3]) -> Result<V> {
        check_bary("barycentric coordinates", b)?;
        let p = self.eval_unchecked(b);
        check_result("triangular patch point", &[p])?;
        Ok(p)
    }

    /// `F` at every point of `bs` into `out` (one scratch net, on the
    /// stack up to degree 8: no allocation per point).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` has a slot per point; as
    /// [`TriangularPatch::eval`] for each point.
    pub fn eval_many(&self, bs: &[[f64; 3]], out: &mut [V]) -> Result<()> {
        if bs.len() != out.len() {
            return Err(Error::LengthMismatch {
                what: "points for the barycentric coordinates",
                expected: bs.len(),
                got: out.len(),
            });
        }
        for (o, b) in out.iter_mut().zip(bs) {
            check_bary("barycentric coordinates", *b)?;
            *o = self.eval_unchecked(*b);
        }
        check_result("triangular patch points", out)
    }

    fn eval_unchecked(&self, b: [f64; 3]) -> V {
        with_work(&self.net, |work| {
            for m in (1..=self.degree).rev() {
                step(work, m, b);
            }
            work[0]
        })
    }

    /// `F(b)` from the Bernstein polynomials (eq. 9.6), a check on
    /// [`TriangularPatch::eval`].
    ///
    /// # Errors
    /// As [`TriangularPatch::eval`].
    pub fn eval_bernstein(&self, b: [f64; 3]) -> Result<V> {
        check_bary("barycentric coordinates", b)?;
        let mut basis = alloc::vec![0.0; self.net.len()];
        bernstein_all(self.degree, b, &mut basis)?;
        let p = self
            .net
            .iter()
            .zip(&basis)
            .fold(V::zero(), |acc, (p, c)| acc + *p * *c);
        check_result("triangular patch point", &[p])?;
        Ok(p)
    }

    /// Every level of de Casteljau's algorithm at `b` (chapter §6.23.1).
    ///
    /// # Errors
    /// As [`TriangularPatch::eval`].
    pub fn scaffold(&self, b: [f64; 3]) -> Result<Scaffold<V>> {
        check_bary("barycentric coordinates", b)?;
        let mut levels = alloc::vec![self.net.clone()];
        for m in (1..=self.degree).rev() {
            let mut next = levels[levels.len() - 1].clone();
            step(&mut next, m, b);
            next.truncate(count(m - 1));
            levels.push(next);
        }
        check_result("de Casteljau points", &levels[levels.len() - 1])?;
        Ok(Scaffold { levels })
    }

    /// The intermediate point `P^r_ijk` (`i + j + k = n − r`) at `b` by the
    /// direct formula `Σ_{a+b+c=r} B^r_abc(b) P_(i+a)(j+b)(k+c)`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] unless `i + j + k + r = n`; as
    /// [`TriangularPatch::eval`].
    pub fn intermediate(&self, r: usize, [i, j, k]: [usize; 3], b: [f64; 3]) -> Result<V> {
        check_bary("barycentric coordinates", b)?;
        if degree_of([i, j, k]).and_then(|d| d.checked_add(r)) != Some(self.degree) {
            return Err(Error::IndexOutOfRange {
                what: "indices of a de Casteljau level (i + j + k = n − r)",
                index: degree_of([i, j, k]).unwrap_or(usize::MAX),
                len: self.degree.saturating_sub(r) + 1,
            });
        }
        let mut basis = alloc::vec![0.0; count(r)];
        bernstein_all(r, b, &mut basis)?;
        let p = indices(r).fold(V::zero(), |acc, [a, bb, c]| {
            acc + self.net[position([i + a, j + bb, k + c])] * basis[position([a, bb, c])]
        });
        check_result("de Casteljau point", &[p])?;
        Ok(p)
    }

    /// The blossom (polar form) `f(b₁, …, b_n)` (Thm. 9.5): symmetric and
    /// affine in each argument; `f(b, …, b) = F(b)`, and
    /// `f(R^i, S^j, T^k) = P_ijk` for the corners `R = [1, 0, 0]`, ….
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless there are `n` arguments; as
    /// [`TriangularPatch::eval`] for each.
    pub fn blossom(&self, args: &[[f64; 3]]) -> Result<V> {
        if args.len() != self.degree {
            return Err(Error::LengthMismatch {
                what: "blossom arguments (one per degree)",
                expected: self.degree,
                got: args.len(),
            });
        }
        for b in args {
            check_bary("blossom argument", *b)?;
        }
        let p = self.polar(args);
        check_result("blossom value", &[p])?;
        Ok(p)
    }

    /// The blossom with any triples (points or directions), unchecked.
    fn polar(&self, args: &[[f64; 3]]) -> V {
        let mut work = self.net.clone();
        for (m, b) in (1..=self.degree).rev().zip(args) {
            step(&mut work, m, *b);
        }
        work[0]
    }

    /// The derivative of `F` at `b` along the barycentric directions
    /// `dirs` (each summing to 0; one direction: the directional
    /// derivative, two: the second derivative, …): `n!/(n − r)!` times the
    /// blossom with the `r` directions and `n − r` copies of `b`. A
    /// direction in the plane of a [`super::DomainTriangle`] is
    /// [`super::DomainTriangle::direction`]; the Cartesian partials are the
    /// derivatives along `(1, 0)` and `(0, 1)` there.
    ///
    /// # Errors
    /// As [`TriangularPatch::eval`] for `b`; [`Error::NonFinite`] or
    /// [`Error::ParameterOutOfRange`] for a direction that is not finite
    /// or does not sum to 0.
    pub fn derivative(&self, b: [f64; 3], dirs: &[[f64; 3]]) -> Result<V> {
        check_bary("barycentric coordinates", b)?;
        for d in dirs {
            check_finite("derivative direction", d)?;
            let s = d[0] + d[1] + d[2];
            if s.abs() > 1e-12 * (d[0].abs() + d[1].abs() + d[2].abs()).max(1e-300) {
                return Err(Error::ParameterOutOfRange {
                    what: "derivative direction (its coordinates must sum to 0)",
                    value: s,
                });
            }
        }
        let r = dirs.len();
        if r > self.degree {
            return Ok(V::zero());
        }
        let factor = ((self.degree - r + 1)..=self.degree).fold(1.0, |f, m| f * m as f64);
        let mut args: Vec<[f64; 3]> = dirs.to_vec();
        args.resize(self.degree, b);
        let d = self.polar(&args) * factor;
        check_result("triangular patch derivative", &[d])?;
        Ok(d)
    }

    /// The Jacobian of `F` over the domain triangle `d` at `b` (lecture
    /// §9.4, the derivatives supplement): the Cartesian partials
    /// `[∂F/∂x, ∂F/∂y]`, the two columns of the `dim × 2` matrix (the text
    /// says `2 × n`; for `F: R² → Rⁿ` it is `n × 2`).
    ///
    /// # Errors
    /// As [`TriangularPatch::derivative`].
    pub fn jacobian(&self, d: &super::DomainTriangle, b: [f64; 3]) -> Result<[V; 2]> {
        let dx = d.direction(glam::DVec2::X)?;
        let dy = d.direction(glam::DVec2::Y)?;
        Ok([self.derivative(b, &[dx])?, self.derivative(b, &[dy])?])
    }

    /// The same patch with its corners listed in another order: corner `m`
    /// of the result is corner `o[m]` of this one, so that its point
    /// `P_abc` is this one's with the exponents moved to those corners
    /// (`o` a permutation of `0, 1, 2`).
    ///
    /// ```
    /// use casteljau::triangle::TriangularPatch;
    /// let p = TriangularPatch::new(1, vec![2.0, 3.0, 1.0])?; // P010, P001, P100
    /// // corners (V, W, U): the first corner is the old V
    /// let q = p.relabelled([1, 2, 0])?;
    /// assert_eq!(q.point([1, 0, 0])?, p.point([0, 1, 0])?);
    /// assert!((q.eval([0.2, 0.3, 0.5])? - p.eval([0.5, 0.2, 0.3])?).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] unless `o` is a permutation of `0, 1, 2`.
    pub fn relabelled(&self, o: [usize; 3]) -> Result<Self> {
        let mut sorted = o;
        sorted.sort_unstable();
        if sorted != [0, 1, 2] {
            return Err(Error::IndexOutOfRange {
                what: "corners of a triangle (a permutation of 0, 1, 2)",
                index: o.into_iter().max().unwrap_or(0),
                len: 3,
            });
        }
        let net = indices(self.degree)
            .map(|abc| {
                let mut old = [0; 3];
                for m in 0..3 {
                    old[o[m]] = abc[m];
                }
                self.net[position(old)]
            })
            .collect();
        Ok(TriangularPatch {
            degree: self.degree,
            net,
        })
    }

    /// The boundary curve on `edge` (Thm. 9.6 (d); chapter eqs.
    /// 6.38-6.39), a Bézier curve of the boundary control points.
    pub fn boundary(&self, edge: Edge) -> BezierCurve<V> {
        let n = self.degree;
        let pts: Vec<V> = (0..=n)
            .map(|t| {
                let ijk = match edge {
                    Edge::U0 => [0, t, n - t],
                    Edge::V0 => [n - t, 0, t],
                    Edge::W0 => [t, n - t, 0],
                };
                self.net[position(ijk)]
            })
            .collect();
        BezierCurve::new(pts).expect("a boundary has n + 1 finite points")
    }

    /// The two vectors that span the tangent plane at corner `c` (0: `U`,
    /// 1: `V`, 2: `W`) (Thm. 9.6 (c)): the corner's neighbours on its two
    /// edges, less the corner (for `P_n00`: `P_(n−1)10 − P_n00` and
    /// `P_(n−1)01 − P_n00`).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a corner beyond 2;
    /// [`Error::InvalidDegree`] for degree 0.
    pub fn corner_tangents(&self, c: usize) -> Result<[V; 2]> {
        let n = self.degree;
        if n == 0 {
            return Err(Error::InvalidDegree {
                degree: 0,
                requested: 1,
            });
        }
        let (corner, a, b) = match c {
            0 => ([n, 0, 0], [n - 1, 1, 0], [n - 1, 0, 1]),
            1 => ([0, n, 0], [0, n - 1, 1], [1, n - 1, 0]),
            2 => ([0, 0, n], [1, 0, n - 1], [0, 1, n - 1]),
            _ => {
                return Err(Error::IndexOutOfRange {
                    what: "corners of a triangle",
                    index: c,
                    len: 3,
                });
            }
        };
        let p = self.net[position(corner)];
        Ok([self.net[position(a)] - p, self.net[position(b)] - p])
    }

    /// The same surface of degree `n + 1` (Alg. 9.2, eq. 9.10):
    /// `Q_ijk = (i P_(i−1)jk + j P_i(j−1)k + k P_ij(k−1))/(n + 1)`.
    pub fn elevate(&self) -> Self {
        let n = self.degree;
        let m = (n + 1) as f64;
        // A convex combination, weights first: points near the overflow
        // range stay finite (the sum of `i·b` before the division did not).
        let net = indices(n + 1)
            .map(|[i, j, k]| {
                let mut q = V::zero();
                if i > 0 {
                    q += self.net[position([i - 1, j, k])] * (i as f64 / m);
                }
                if j > 0 {
                    q += self.net[position([i, j - 1, k])] * (j as f64 / m);
                }
                if k > 0 {
                    q += self.net[position([i, j, k - 1])] * (k as f64 / m);
                }
                q
            })
            .collect();
        TriangularPatch { degree: n + 1, net }
    }

    /// The patch over the triangle with corners `corners` (barycentric
    /// coordinates of this one's domain): its control points are the
    /// blossom values `f(A^a B^b C^c)` (Thm. 9.5). The corners may lie
    /// outside the triangle (the polynomial extended).
    ///
    /// # Errors
    /// As [`TriangularPatch::eval`] for each corner;
    /// [`Error::NumericOverflow`] where a point overflows.
    pub fn restrict(&self, corners: [[f64; 3]; 3]) -> Result<Self> {
        for c in corners {
            check_bary("corner of a sub-triangle", c)?;
        }
        let n = self.degree;
        let mut args = Vec::with_capacity(n);
        let net = indices(n)
            .map(|[a, b, c]| {
                args.clear();
                args.extend(core::iter::repeat_n(corners[0], a));
                args.extend(core::iter::repeat_n(corners[1], b));
                args.extend(core::iter::repeat_n(corners[2], c));
                self.polar(&args)
            })
            .collect::<Vec<_>>();
        check_result("restricted triangular net", &net)?;
        Ok(TriangularPatch { degree: n, net })
    }

    /// Splits the patch at the point `p` of its domain (Alg. 9.3; chapter
    /// §6.23.2) from one run of de Casteljau's algorithm: inside, into
    /// three patches (1-to-3), over `(p, V, W)`, `(U, p, W)` and
    /// `(U, V, p)`; on an edge, into the two of them that are not flat
    /// (1-to-2). Each sub-patch's control points are the outer face of the
    /// scaffolding towards it: `P^a_0jk`, `P^b_i0k` and `P^c_ij0`.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] for a point outside the triangle (a
    /// negative coordinate) or at a corner (nothing to split); as
    /// [`TriangularPatch::eval`].
    pub fn split_at(&self, p: [f64; 3]) -> Result<Split<V>> {
        // a coordinate within rounding of 0 is 0: the point is on the edge
        let p = p.map(|c| if c.abs() <= 1e-14 { 0.0 } else { c });
        let s = self.scaffold(p)?;
        if let Some(c) = p.iter().find(|c| **c < 0.0) {
            return Err(Error::ParameterOutOfRange {
                what: "split point (outside the triangle)",
                value: *c,
            });
        }
        if p.iter().filter(|c| **c > 0.0).count() < 2 {
            return Err(Error::ParameterOutOfRange {
                what: "split point (at a corner: nothing to split)",
                value: p.iter().copied().fold(0.0, f64::max),
            });
        }
        let n = self.degree;
        let unit = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let mut out = Split {
            patches: Vec::new(),
            corners: Vec::new(),
        };
        for (x, &px) in p.iter().enumerate() {
            if px <= 0.0 {
                continue;
            }
            let mut corners = unit;
            corners[x] = p;
            out.patches.push(face(&s, n, x));
            out.corners.push(corners);
        }
        Ok(out)
    }

    /// The 1-to-4 split by four runs of de Casteljau's algorithm, after
    /// Farin and Prautzsch (lecture Alg. 9.4, Fig. 9.9), equal to
    /// [`TriangularPatch::split4`]: split at the midpoint `m₁` of `VW`
    /// into `(U, V, m₁)` and `(U, m₁, W)`; split those at the midpoints
    /// `m₂` of `UV` and `m₃` of `UW`, which gives the corner triangles
    /// `(m₂, V, m₁)` and `(m₃, m₁, W)` and leaves `(U, m₂, m₁)`; run the
    /// algorithm on that one at `m₃`, which lies outside it (barycentric
    /// `(1, −1, 1)` there): the outer faces of that scaffolding are the
    /// corner triangle `(U, m₂, m₃)` and the middle one. (The figure is not
    /// in the lecture's text; the fourth step is derived.) The pieces come
    /// in the order of [`TriangularPatch::split4`].
    pub fn split4_by_splits(&self) -> Split<V> {
        let n = self.degree;
        let run = |p: &Self, at: [f64; 3]| p.scaffold(at).expect("fixed coordinates");
        // (U, V, m1) is the face towards W, (U, m1, W) the face towards V
        let s1 = run(self, [0.0, 0.5, 0.5]);
        let (uvm1, um1w) = (face(&s1, n, 2), face(&s1, n, 1));
        // (m2, V, m1) and (U, m2, m1)
        let s2 = run(&uvm1, [0.5, 0.5, 0.0]);
        let (corner_v, um2m1) = (face(&s2, n, 0), face(&s2, n, 1));
        // (m3, m1, W)
        let corner_w = face(&run(&um1w, [0.5, 0.0, 0.5]), n, 0);
        // in (U, m2, m1): m3 = U − m2 + m1; the face towards m1 is
        // (U, m2, m3), the face towards U is (m3, m2, m1)
        let s4 = run(&um2m1, [1.0, -1.0, 1.0]);
        let corner_u = face(&s4, n, 2);
        let m3m2m1 = face(&s4, n, 0);
        // the middle triangle as (m1, m3, m2): the corners of (m3, m2, m1)
        // turned round
        let middle = m3m2m1.relabelled([2, 0, 1]).expect("a permutation");
        Split {
            patches: alloc::vec![corner_u, corner_v, corner_w, middle],
            corners: SPLIT4_CORNERS.to_vec(),
        }
    }

    /// The 1-to-4 split at the midpoints of the edges (lecture Fig.
    /// 9.7-9.8), each new control point a blossom value: the three corner
    /// triangles `(U, m_UV, m_UW)`, `(m_UV, V, m_VW)`, `(m_UW, m_VW, W)`,
    /// then the middle one `(m_VW, m_UW, m_UV)`, each with the orientation
    /// of the original.
    pub fn split4(&self) -> Split<V> {
        let corners = SPLIT4_CORNERS.to_vec();
        let patches = corners
            .iter()
            .map(|c| self.restrict(*c).expect("midpoints are valid coordinates"))
            .collect();
        Split { patches, corners }
    }
}

impl TriangularPatch<glam::DVec3> {
    /// The unit normal at `b`: the cross product of the derivatives along
    /// the edges `U → V` and `U → W`, normalized (oriented so that a
    /// counter-clockwise net `P_n00, P_0n0, P_00n` faces its viewer).
    ///
    /// # Errors
    /// As [`TriangularPatch::eval`]; [`Error::Degenerate`] where the two
    /// derivatives are parallel.
    pub fn normal(&self, b: [f64; 3]) -> Result<glam::DVec3> {
        let du = self.derivative(b, &[[-1.0, 1.0, 0.0]])?;
        let dw = self.derivative(b, &[[-1.0, 0.0, 1.0]])?;
        let n = du.cross(dw);
        let len = n.length();
        if !len.is_finite() || len <= 1e-14 * du.length() * dw.length() || len == 0.0 {
            return Err(Error::Degenerate {
                what: "triangular patch normal (parallel derivatives)",
            });
        }
        Ok(n / len)
    }
}

#[cfg(test)]
mod tests;
