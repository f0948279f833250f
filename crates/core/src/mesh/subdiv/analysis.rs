//! The analysis of subdivision schemes by their local subdivision
//! matrices (lecture §11.3): the matrix `S` that maps the vertices near a
//! vertex to those near it after a step, its spectrum, the C¹ test from
//! it, and the limit mask from its dominant left eigenvector.
//!
//! - [`local_matrix`]: the matrix of a scheme round a vertex of valence
//!   `k`, inside or on the border, over `rings` rings of an otherwise
//!   regular mesh. It is built by running the scheme's own stencils on a
//!   model of that neighbourhood, so it is the matrix of the code that
//!   subdivides. Vertices are ordered by [`LocalMatrix::coordinates`].
//! - [`ring_matrix`]: the same for a vertex of a given mesh over its
//!   1-ring (closed for Loop's rules, whatever the tags).
//! - [`curve_matrix`]: the lecture's curve schemes (§4.5.5 and §11.3.1):
//!   Chaikin's, the cubic B-spline's, and the four-point scheme.
//! - [`Spectrum`]: eigenvalues by modulus, the test `λ1 = 1 > λ2 = λ3 >
//!   |λ4|` for surfaces (`λ1 = 1 > λ2 > |λ3|` for curves), the limit mask.
//!
//! ```
//! use casteljau::mesh::subdiv::analysis::{local_matrix, Spectrum};
//! use casteljau::mesh::subdiv::{LoopBeta, Scheme};
//! // lecture §11.3.2: Loop at a regular vertex, over its 1-ring
//! let s = local_matrix(Scheme::Loop(LoopBeta::Loop), 6, false, 1)?;
//! let sp = Spectrum::of(&s.matrix)?;
//! let want = [1.0, 0.5, 0.5, 0.25, 0.25, 0.25, 0.125];
//! for (l, w) in sp.eigenvalues.iter().zip(want) {
//!     assert!((l.re - w).abs() < 1e-12 && l.im == 0.0);
//! }
//! assert!(sp.is_c1());
//! // v∞ = ½ v0 + Σ v_i / 12
//! let mask = sp.limit_mask(&s.matrix)?;
//! assert!((mask[0] - 0.5).abs() < 1e-12 && (mask[1] - 1.0 / 12.0).abs() < 1e-12);
//! # Ok::<(), casteljau::Error>(())
//! ```

use alloc::collections::BTreeMap;
use alloc::vec::Vec;
use glam::DVec3;

use super::super::{HalfEdgeMesh, IndexedMesh, VertexId};
use super::split::Edges;
use super::{Scheme, Sharpness};
use crate::error::{Error, Result};
use crate::linalg::{Eigenvalue, Matrix};

/// Eigenvalues closer than this count as equal.
pub const TOLERANCE: f64 = 1e-9;

/// Imaginary parts below this count as zero: a multiple eigenvalue
/// without a full eigenspace (a Jordan block of size `m`) comes out of the
/// QR iteration split by about the `m`-th root of the rounding error (the
/// butterfly's `¼` at valence 6: by 1e-6).
pub const IMAGINARY_TOLERANCE: f64 = 1e-5;

/// A local subdivision matrix round a vertex of a model neighbourhood.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalMatrix {
    /// `S`: row `i` is the stencil of vertex `i` after a step, over the
    /// vertices before it.
    pub matrix: Matrix,
    /// The valence (inside) or the number of faces (on the border).
    pub valence: usize,
    /// Whether the vertex is on the border.
    pub border: bool,
    /// The rings covered.
    pub rings: usize,
    /// Per row and column: `[sector, a, b]`, the vertex `a e_sector + b
    /// e_{sector+1}` of the regular lattice of each sector (`[0, 0, 0]`:
    /// the centre, first).
    pub coordinates: Vec<[u32; 3]>,
    /// Per row and column: the vertex in the plane, for drawing (the
    /// sectors spread evenly round the centre, or over a half-turn on the
    /// border).
    pub positions: Vec<DVec3>,
}

/// A model neighbourhood: its mesh and each vertex's lattice key.
struct Model {
    mesh: HalfEdgeMesh,
    keys: Vec<[u32; 3]>,
    /// Per face: its sector and its corners' lattice coordinates.
    faces: Vec<(u32, [[u32; 2]; 3])>,
    k: u32,
    border: bool,
}

impl Model {
    /// `k` sectors of a regular lattice round a centre, `r` rings deep.
    fn new(k: usize, border: bool, r: usize) -> Result<Model> {
        let (ku, ru) = (k as u32, r as u32);
        let rays = if border { ku + 1 } else { ku };
        let mut keys = alloc::vec![[0, 0, 0]];
        for j in 0..rays {
            for a in 1..=ru {
                for b in 0..=ru - a {
                    if j == ku && b > 0 {
                        continue;
                    }
                    keys.push([j, a, b]);
                }
            }
        }
        let index: BTreeMap<[u32; 3], u32> = keys
            .iter()
            .enumerate()
            .map(|(i, key)| (*key, i as u32))
            .collect();
        let norm = |j: u32, a: u32, b: u32| normalize(ku, border, j, a, b);
        let step = if border {
            core::f64::consts::PI / (k as f64 + 1.0)
        } else {
            core::f64::consts::TAU / k as f64
        };
        let dir = |j: u32| {
            let (s, c) = crate::math::sin_cos(step * j as f64);
            DVec3::new(c, s, 0.0)
        };
        let positions: Vec<DVec3> = keys
            .iter()
            .map(|&[j, a, b]| dir(j) * a as f64 + dir(j + 1) * b as f64)
            .collect();
        let mut tris = Vec::new();
        let mut faces = Vec::new();
        for j in 0..ku {
            for a in 0..ru {
                for b in 0..ru - a {
                    let mut add = |c: [[u32; 2]; 3]| {
                        tris.push(c.map(|[a, b]| index[&norm(j, a, b)]));
                        faces.push((j, c));
                    };
                    add([[a, b], [a + 1, b], [a, b + 1]]);
                    if a + b + 2 <= ru {
                        add([[a + 1, b], [a + 1, b + 1], [a, b + 1]]);
                    }
                }
            }
        }
        let mesh = HalfEdgeMesh::new(&IndexedMesh::new(positions, tris)?)?;
        Ok(Model {
            mesh,
            keys,
            faces,
            k: ku,
            border,
        })
    }
}

/// The key of lattice point `(a, b)` of sector `j`: the centre, or owned
/// by the sector whose ray `b = 0` it is on or whose inside it is in.
fn normalize(k: u32, border: bool, j: u32, a: u32, b: u32) -> [u32; 3] {
    match (a, b) {
        (0, 0) => [0, 0, 0],
        (0, b) => [if border { j + 1 } else { (j + 1) % k }, b, 0],
        (a, b) => [j, a, b],
    }
}

/// The ring a key lies on.
fn ring(key: &[u32; 3]) -> u32 {
    key[1] + key[2]
}

/// The local subdivision matrix of `scheme` round a vertex of valence
/// `valence` (inside, `≥ 3`) or with `valence` faces (on the border, `≥
/// 1`), over `rings ≥ 1` rings; every other vertex is regular.
///
/// Loop's rules close over 1 ring (the matrix of lecture §11.3.2) and
/// over 2 (the one whose eigenvectors give the characteristic map); the
/// butterfly's eight-point rule needs 2 inside, and its ten-point rule 3.
///
/// # Errors
/// [`Error::TooShort`] for a valence below those, for `rings = 0`, or
/// when the scheme's stencils reach beyond `rings` rings (`needed` says
/// one more); [`Error::TooLarge`] beyond 64 sectors or 8 rings.
pub fn local_matrix(
    scheme: Scheme,
    valence: usize,
    border: bool,
    rings: usize,
) -> Result<LocalMatrix> {
    let least = if border { 1 } else { 3 };
    if valence < least {
        return Err(Error::TooShort {
            what: "valence of the centre",
            needed: least,
            got: valence,
        });
    }
    if rings == 0 {
        return Err(Error::TooShort {
            what: "rings of the neighbourhood",
            needed: 1,
            got: 0,
        });
    }
    if valence > 64 || rings > 8 {
        return Err(Error::TooLarge {
            what: "sectors or rings of the neighbourhood",
            requested: valence.max(rings),
        });
    }
    let rules = scheme.rules()?;
    // two rings more, so that every rule read is the rule of the inside
    let model = Model::new(valence, border, rings + 2)?;
    let h = &model.mesh;
    let r = rings as u32;
    let inside: Vec<usize> = (0..model.keys.len())
        .filter(|i| ring(&model.keys[*i]) <= r)
        .collect();
    let at: BTreeMap<[u32; 3], usize> = inside
        .iter()
        .enumerate()
        .map(|(row, i)| (model.keys[*i], row))
        .collect();
    let n = inside.len();
    let mut m = Matrix::try_zeros(n, n)?;
    let mut filled = alloc::vec![false; n];
    let too_far = Error::TooShort {
        what: "rings of the neighbourhood (the stencils reach beyond it)",
        needed: rings.saturating_add(1),
        got: rings,
    };
    let mut fill = |key: [u32; 3], stencil: &[(VertexId, f64)]| -> Result<()> {
        let row = at[&key];
        filled[row] = true;
        for (v, w) in stencil {
            let col = *at.get(&model.keys[v.0 as usize]).ok_or(too_far.clone())?;
            m.set(row, col, m.get(row, col) + w);
        }
        Ok(())
    };
    let mut s = Vec::new();
    let none = Sharpness::none();
    for (i, key) in model.keys.iter().enumerate() {
        if 2 * ring(key) <= r {
            s.clear();
            rules.even(h, &none, VertexId(i as u32), |v, w| s.push((v, w)));
            fill([key[0], 2 * key[1], 2 * key[2]], &s)?;
        }
    }
    let edges = Edges::new(h);
    for &g in &edges.first {
        let (j, c) = model.faces[(g / 3) as usize];
        let (p, q) = (c[(g % 3) as usize], c[((g + 1) % 3) as usize]);
        let key = normalize(model.k, model.border, j, p[0] + q[0], p[1] + q[1]);
        if ring(&key) <= r {
            s.clear();
            rules.odd(h, &none, super::HalfedgeId(g), |v, w| s.push((v, w)));
            fill(key, &s)?;
        }
    }
    debug_assert!(filled.iter().all(|f| *f));
    Ok(LocalMatrix {
        matrix: m,
        valence,
        border,
        rings,
        coordinates: inside.iter().map(|i| model.keys[*i]).collect(),
        positions: inside.iter().map(|i| h.positions()[*i]).collect(),
    })
}

/// The subdivision matrix of vertex `v` of `h` over its 1-ring (`v`
/// first, then its neighbours in the order of
/// [`HalfEdgeMesh::neighbours`]): its even stencil and the odd stencils
/// of its edges.
///
/// # Errors
/// [`Error::IndexOutOfRange`] for a vertex `h` does not have;
/// [`Error::TooShort`] when the scheme's stencils reach beyond the 1-ring
/// (the butterfly's do unless `v` is irregular and its neighbours are
/// not).
pub fn ring_matrix(
    h: &HalfEdgeMesh,
    sharp: &Sharpness,
    v: VertexId,
    scheme: Scheme,
) -> Result<(Matrix, Vec<VertexId>)> {
    super::check_index("vertex", v.0, h.vertex_count())?;
    let rules = scheme.rules()?;
    let mut ids = alloc::vec![v];
    ids.extend(h.neighbours(v));
    let n = ids.len();
    let mut m = Matrix::try_zeros(n, n)?;
    let mut bad = false;
    let mut put =
        |row: usize, w: VertexId, x: f64, m: &mut Matrix| match ids.iter().position(|u| *u == w) {
            Some(col) => m.set(row, col, m.get(row, col) + x),
            None => bad = true,
        };
    rules.even(h, sharp, v, |w, x| put(0, w, x, &mut m));
    for (i, e) in h.outgoing(v).enumerate() {
        rules.odd(h, sharp, e, |w, x| put(i + 1, w, x, &mut m));
    }
    if bad {
        return Err(Error::TooShort {
            what: "rings of the neighbourhood (the stencils reach beyond it)",
            needed: 2,
            got: 1,
        });
    }
    Ok((m, ids))
}

/// A binary curve subdivision scheme of the lecture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveScheme {
    /// Chaikin's corner cutting, the quadratic B-spline (`¾ ¼`, lecture
    /// §4.5.5, Example 2).
    Chaikin,
    /// The cubic B-spline (`½ ½` and `⅛ ¾ ⅛`, lecture §11.3.1).
    CubicBSpline,
    /// The interpolating four-point scheme (`−1/16, 9/16, 9/16, −1/16`,
    /// lecture §11.2, Fig. 11.8).
    FourPoint,
}

impl CurveScheme {
    /// The mask `a_i` from index `first`: a step makes `d'_i = Σ_j
    /// a_{i−2j} d_j`.
    pub fn mask(self) -> (i32, Vec<f64>) {
        match self {
            CurveScheme::Chaikin => (-1, alloc::vec![0.25, 0.75, 0.75, 0.25]),
            CurveScheme::CubicBSpline => (-2, alloc::vec![0.125, 0.5, 0.75, 0.5, 0.125]),
            CurveScheme::FourPoint => (
                -3,
                alloc::vec![
                    -1.0 / 16.0,
                    0.0,
                    9.0 / 16.0,
                    1.0,
                    9.0 / 16.0,
                    0.0,
                    -1.0 / 16.0
                ],
            ),
        }
    }

    /// The window the local matrix covers: the first old index and the
    /// first new index, and the size (the smallest closed window about
    /// the point at `d_0`, or for Chaikin the edge `d_0 d_1`).
    fn window(self) -> (i32, i32, usize) {
        match self {
            CurveScheme::Chaikin => (0, 1, 2),
            CurveScheme::CubicBSpline => (-1, -1, 3),
            CurveScheme::FourPoint => (-2, -2, 5),
        }
    }
}

/// The local subdivision matrix of a curve scheme from its mask: the
/// lecture's `S` of §11.3.1 for the cubic B-spline.
///
/// ```
/// use casteljau::mesh::subdiv::analysis::{curve_matrix, CurveScheme, Spectrum};
/// let s = curve_matrix(CurveScheme::CubicBSpline);
/// assert_eq!(s.row(1), &[0.125, 0.75, 0.125]);
/// let mask = Spectrum::of(&s)?.limit_mask(&s)?;
/// // v∞ = ⅙ v₋₁ + ⅔ v₀ + ⅙ v₁
/// for (a, b) in mask.iter().zip([1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0]) {
///     assert!((a - b).abs() < 1e-14);
/// }
/// # Ok::<(), casteljau::Error>(())
/// ```
pub fn curve_matrix(scheme: CurveScheme) -> Matrix {
    let (first, a) = scheme.mask();
    let (j0, i0, n) = scheme.window();
    let mut m = Matrix::zeros(n, n);
    for r in 0..n {
        for c in 0..n {
            let k = (i0 + r as i32) - 2 * (j0 + c as i32) - first;
            if (0..a.len() as i32).contains(&k) {
                m.set(r, c, a[k as usize]);
            }
        }
    }
    m
}

/// The spectrum of a subdivision matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrum {
    /// The eigenvalues, by modulus from the largest.
    pub eigenvalues: Vec<Eigenvalue>,
}

impl Spectrum {
    /// The spectrum of `s`.
    ///
    /// # Errors
    /// Those of [`Matrix::eigenvalues`].
    pub fn of(s: &Matrix) -> Result<Spectrum> {
        let mut eigenvalues = s.eigenvalues()?;
        for e in &mut eigenvalues {
            if e.im.abs() < IMAGINARY_TOLERANCE {
                e.im = 0.0;
            }
        }
        Ok(Spectrum { eigenvalues })
    }

    fn lambda(&self, i: usize) -> Eigenvalue {
        self.eigenvalues
            .get(i)
            .copied()
            .unwrap_or(Eigenvalue { re: 0.0, im: 0.0 })
    }

    /// `λ1 = 1`, simple: the scheme is affine invariant and converges.
    pub fn dominant_is_one(&self) -> bool {
        let (l1, l2) = (self.lambda(0), self.lambda(1));
        (l1.re - 1.0).abs() < TOLERANCE && l1.im == 0.0 && l2.modulus() < 1.0 - TOLERANCE
    }

    /// The test of lecture §11.3.2 for a surface scheme: `λ1 = 1 > λ2 =
    /// λ3 > |λ4|`, `λ2` real (a necessary condition for C¹; sufficient
    /// with a regular characteristic map).
    pub fn is_c1(&self) -> bool {
        let (l2, l3, l4) = (self.lambda(1), self.lambda(2), self.lambda(3));
        self.dominant_is_one()
            && l2.im == 0.0
            && l3.im == 0.0
            && (l2.re - l3.re).abs() < TOLERANCE
            && l2.re > 0.0
            && l2.re > l4.modulus() + TOLERANCE
    }

    /// The curve version: `λ1 = 1 > λ2 > |λ3|`, `λ2` real.
    pub fn is_c1_curve(&self) -> bool {
        let (l2, l3) = (self.lambda(1), self.lambda(2));
        self.dominant_is_one() && l2.im == 0.0 && l2.re > 0.0 && l2.re > l3.modulus() + TOLERANCE
    }

    /// The limit mask: the left eigenvector of `λ1 = 1`, scaled to sum to
    /// one. Applied to the vertices round a point it gives the point's
    /// limit (lecture §11.3: row of `S^∞`).
    ///
    /// # Errors
    /// [`Error::Degenerate`] unless `λ1 = 1` is simple; those of
    /// [`Matrix::left_eigenvectors`].
    pub fn limit_mask(&self, s: &Matrix) -> Result<Vec<f64>> {
        if !self.dominant_is_one() {
            return Err(Error::Degenerate {
                what: "subdivision matrix without a simple eigenvalue 1",
            });
        }
        let v = s.left_eigenvectors(1.0, TOLERANCE)?;
        let [l] = v.as_slice() else {
            return Err(Error::Degenerate {
                what: "subdivision matrix without a simple eigenvalue 1",
            });
        };
        let sum: f64 = l.iter().sum();
        Ok(l.iter().map(|x| x / sum).collect())
    }

    /// The left eigenvectors of the subdominant eigenvalue(s), as many as
    /// its eigenspace has: the tangent masks at the centre (Loop inside:
    /// two, for `λ2 = λ3`).
    ///
    /// # Errors
    /// As [`Spectrum::limit_mask`], and [`Error::Degenerate`] for a
    /// complex `λ2`.
    pub fn tangent_masks(&self, s: &Matrix) -> Result<Vec<Vec<f64>>> {
        self.limit_mask(s)?;
        let l2 = self.lambda(1);
        if l2.im != 0.0 {
            return Err(Error::Degenerate {
                what: "subdivision matrix with a complex subdominant eigenvalue",
            });
        }
        s.left_eigenvectors(l2.re, 1e-7)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;
    use crate::mesh::subdiv::LoopBeta;

    fn re(s: &Spectrum) -> Vec<f64> {
        s.eigenvalues.iter().map(|e| e.re).collect()
    }

    #[test]
    fn the_regular_loop_matrix_is_the_lectures() {
        // lecture §11.3.2, L4098: S = (1/16)[10 1 1 1 1 1 1; 6 6 2 0 0 0 2; ...]
        let s = local_matrix(Scheme::Loop(LoopBeta::Warren), 6, false, 1).unwrap();
        assert_eq!(s.matrix.rows(), 7);
        assert_eq!(s.coordinates[0], [0, 0, 0]);
        let row0: Vec<f64> = s.matrix.row(0).iter().map(|x| x * 16.0).collect();
        assert_eq!(row0, [10.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
        for i in 1..7 {
            let r: Vec<f64> = s.matrix.row(i).iter().map(|x| x * 16.0).collect();
            assert_eq!(r[0], 6.0);
            assert_eq!(r[i], 6.0);
            assert_eq!(r.iter().filter(|x| **x == 2.0).count(), 2, "{r:?}");
        }
        // [text error] L4100 prints 1, 1/2, 1/4, 1/4, 1/4, 1/4, 1/8; the
        // spectrum is 1, 1/2, 1/2, 1/4, 1/4, 1/4, 1/8
        let sp = Spectrum::of(&s.matrix).unwrap();
        let want = [1.0, 0.5, 0.5, 0.25, 0.25, 0.25, 0.125];
        assert!(re(&sp).iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12));
        assert_eq!(sp.tangent_masks(&s.matrix).unwrap().len(), 2);
    }

    #[test]
    fn loop_is_c1_at_every_valence_and_its_mask_is_the_closed_form() {
        for beta in [LoopBeta::Loop, LoopBeta::Warren] {
            for k in 3..=12 {
                for rings in [1, 2] {
                    let s = local_matrix(Scheme::Loop(beta), k, false, rings).unwrap();
                    let sp = Spectrum::of(&s.matrix).unwrap();
                    assert!(sp.is_c1(), "{beta:?} {k} {rings}: {:?}", re(&sp));
                    // λ2 = 3/8 + ¼ cos(2π/k)
                    let l2 = 0.375 + 0.25 * (core::f64::consts::TAU / k as f64).cos();
                    assert!((sp.eigenvalues[1].re - l2).abs() < 1e-10);
                    let mask = sp.limit_mask(&s.matrix).unwrap();
                    // χ = 1/(k + 3/(8β)) on each neighbour
                    let chi = 1.0 / (k as f64 + 3.0 / (8.0 * beta.beta(k)));
                    assert!((mask[0] - (1.0 - k as f64 * chi)).abs() < 1e-10);
                    for (m, c) in mask.iter().zip(&s.coordinates).skip(1) {
                        let want = if c[1] + c[2] == 1 { chi } else { 0.0 };
                        assert!((m - want).abs() < 1e-10, "{k} {c:?} {m}");
                    }
                }
            }
        }
    }

    #[test]
    fn the_border_matrix_has_the_cubic_b_spline_inside() {
        // a border vertex with k faces: the border curve's ⅙ ⅔ ⅙
        for k in 1..=6 {
            let s = local_matrix(Scheme::Loop(LoopBeta::Warren), k, true, 1).unwrap();
            let sp = Spectrum::of(&s.matrix).unwrap();
            let mask = sp.limit_mask(&s.matrix).unwrap();
            for (m, c) in mask.iter().zip(&s.coordinates) {
                let want = match (c[0] as usize, c[1] + c[2]) {
                    (_, 0) => 2.0 / 3.0,
                    (0, 1) => 1.0 / 6.0,
                    (j, 1) if j == k => 1.0 / 6.0,
                    _ => 0.0,
                };
                assert!((m - want).abs() < 1e-10, "{k} {c:?}");
            }
        }
    }

    #[test]
    fn the_butterfly_needs_two_rings_and_has_zorins_spectrum() {
        assert!(matches!(
            local_matrix(Scheme::BUTTERFLY, 6, false, 1),
            Err(Error::TooShort { needed: 2, .. })
        ));
        for k in 3..=10 {
            let s = local_matrix(Scheme::BUTTERFLY, k, false, 2).unwrap();
            let sp = Spectrum::of(&s.matrix).unwrap();
            assert!(sp.dominant_is_one(), "{k}");
            // the ring weights were chosen for λ2 = λ3 = ½ (and ¼ next)
            assert!(
                (sp.eigenvalues[1].re - 0.5).abs() < 1e-9,
                "{k}: {:?}",
                re(&sp)
            );
            assert!(sp.is_c1(), "{k}: {:?}", re(&sp));
            // it interpolates: the limit of the centre is the centre
            let mask = sp.limit_mask(&s.matrix).unwrap();
            assert!((mask[0] - 1.0).abs() < 1e-9);
            assert!(mask[1..].iter().all(|m| m.abs() < 1e-9));
        }
        assert!(local_matrix(Scheme::Butterfly { tension: 0.02 }, 6, false, 3).is_ok());
    }

    #[test]
    fn curve_schemes() {
        let c = curve_matrix(CurveScheme::CubicBSpline);
        // lecture §11.3.1: S = [[½ ½ 0] [⅛ ¾ ⅛] [0 ½ ½]], spectrum 1, ½, ¼
        assert_eq!(
            c.as_slice(),
            &[0.5, 0.5, 0.0, 0.125, 0.75, 0.125, 0.0, 0.5, 0.5]
        );
        let sp = Spectrum::of(&c).unwrap();
        assert!(
            re(&sp)
                .iter()
                .zip([1.0, 0.5, 0.25])
                .all(|(a, b)| (a - b).abs() < 1e-14)
        );
        assert!(sp.is_c1_curve());
        let ch = curve_matrix(CurveScheme::Chaikin);
        assert_eq!(ch.as_slice(), &[0.75, 0.25, 0.25, 0.75]);
        let sp = Spectrum::of(&ch).unwrap();
        assert!(sp.is_c1_curve());
        let mask = sp.limit_mask(&ch).unwrap();
        assert!((mask[0] - 0.5).abs() < 1e-14 && (mask[1] - 0.5).abs() < 1e-14);
        let fp = curve_matrix(CurveScheme::FourPoint);
        let sp = Spectrum::of(&fp).unwrap();
        assert!(sp.is_c1_curve(), "{:?}", re(&sp));
        assert!((sp.eigenvalues[1].re - 0.5).abs() < 1e-12);
        let mask = sp.limit_mask(&fp).unwrap();
        assert!((mask[2] - 1.0).abs() < 1e-12, "it interpolates: {mask:?}");
        for s in [&c, &ch, &fp] {
            for r in 0..s.rows() {
                assert!((s.row(r).iter().sum::<f64>() - 1.0).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn a_mesh_vertex_has_the_model_matrix_and_bad_input_is_refused() {
        let h = HalfEdgeMesh::new(&shapes::icosphere(0)).unwrap();
        let (m, ids) = ring_matrix(
            &h,
            &Sharpness::none(),
            VertexId(0),
            Scheme::Loop(LoopBeta::Loop),
        )
        .unwrap();
        assert_eq!(ids.len(), 6);
        let model = local_matrix(Scheme::Loop(LoopBeta::Loop), 5, false, 1).unwrap();
        let a = re(&Spectrum::of(&m).unwrap());
        let b = re(&Spectrum::of(&model.matrix).unwrap());
        assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-12));
        assert!(matches!(
            ring_matrix(&h, &Sharpness::none(), VertexId(99), Scheme::BUTTERFLY),
            Err(Error::IndexOutOfRange { .. })
        ));
        let t = HalfEdgeMesh::new(&shapes::torus(8, 8, 2.0, 0.7).unwrap()).unwrap();
        assert!(matches!(
            ring_matrix(&t, &Sharpness::none(), VertexId(0), Scheme::BUTTERFLY),
            Err(Error::TooShort { .. })
        ));
        assert!(matches!(
            local_matrix(Scheme::BUTTERFLY, 2, false, 2),
            Err(Error::TooShort {
                needed: 3,
                got: 2,
                ..
            })
        ));
        assert!(matches!(
            local_matrix(Scheme::BUTTERFLY, 5, false, 0),
            Err(Error::TooShort { .. })
        ));
        assert!(matches!(
            local_matrix(Scheme::BUTTERFLY, 500, false, 2),
            Err(Error::TooLarge { .. })
        ));
        assert!(matches!(
            local_matrix(Scheme::Butterfly { tension: f64::NAN }, 5, false, 2),
            Err(Error::NonFinite { .. })
        ));
    }
}
