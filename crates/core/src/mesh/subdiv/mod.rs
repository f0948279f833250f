//! Subdivision of triangle meshes (lecture ch. 11): the 1-to-4 split with
//! its even (old) and odd (new, one per edge) vertices, Loop's
//! approximating scheme (lecture §11.1) and the modified butterfly
//! (interpolating, §11.2, see [`butterfly_odd_stencil`]), with their
//! stencils as data.
//!
//! The masks are not in the text (its figures are lost); they are Loop's
//! (C. Loop, *Smooth subdivision surfaces based on triangles*, 1987) with
//! the boundary rules of Hoppe et al. (*Piecewise smooth surface
//! reconstruction*, 1994):
//!
//! - even, inside, valence `n`: `(1 − nβ) v + β Σ v_i`, with Loop's
//!   `β = (1/n)(5/8 − (3/8 + ¼ cos(2π/n))²)` or Warren's `β = 3/(8n)`
//!   (`3/16` for `n = 3`); both give the text's `1/16` at `n = 6`;
//! - even, on the border: `¾ v + ⅛ (v_prev + v_next)`, its two border
//!   neighbours;
//! - odd, inside: `⅜ (a + b) + ⅛ (c + d)`, `a b` the edge, `c d` the
//!   opposite corners; on the border: `½ (a + b)`.
//!
//! After a step the vertices are numbered: the old ones first, as they
//! were, then one per edge in the order of the edges' first half-edges.

use alloc::vec::Vec;
use glam::DVec3;

use super::{FaceId, HalfEdgeMesh, HalfedgeId, IndexedMesh, VertexId};
use crate::error::{Error, Result};

/// The most faces a subdivision makes before it is refused (about 1.6
/// GiB of connectivity and positions).
pub const MAX_FACES: usize = 1 << 26;

/// The weight of the ring in Loop's even rule for inner vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LoopBeta {
    /// Loop's `β = (1/n)(5/8 − (3/8 + ¼ cos(2π/n))²)`.
    Loop,
    /// Warren's `β = 3/(8n)`, `3/16` for valence 3 (libigl's choice).
    #[default]
    Warren,
}

impl LoopBeta {
    /// `β` for valence `n ≥ 3`.
    pub fn beta(self, n: usize) -> f64 {
        let n = n as f64;
        match self {
            LoopBeta::Loop => {
                let c = 3.0 / 8.0 + 0.25 * crate::math::sin_cos(core::f64::consts::TAU / n).1;
                (5.0 / 8.0 - c * c) / n
            }
            LoopBeta::Warren if n == 3.0 => 3.0 / 16.0,
            LoopBeta::Warren => 3.0 / (8.0 * n),
        }
    }
}

/// The edges of `h`, each once: its first half-edge, and the index of
/// every half-edge's edge.
fn edges(h: &HalfEdgeMesh) -> (Vec<HalfedgeId>, Vec<u32>) {
    let mut first = Vec::with_capacity(h.edge_count());
    let mut of = alloc::vec![u32::MAX; h.halfedge_count()];
    for e in 0..h.halfedge_count() as u32 {
        let e = HalfedgeId(e);
        let t = h.twin(e);
        if e < t {
            of[e.0 as usize] = first.len() as u32;
            of[t.0 as usize] = first.len() as u32;
            first.push(e);
        }
    }
    (first, of)
}

/// The triangles of the 1-to-4 split of `h` (lecture Fig. 11.1): for each
/// face `(a, b, c)` with edge vertices `ab`, `bc`, `ca`, the faces `(a,
/// ab, ca)`, `(b, bc, ab)`, `(c, ca, bc)` and `(ab, bc, ca)`; edge vertex
/// `k` is numbered `V + k`.
fn split_faces(h: &HalfEdgeMesh, edge_of: &[u32]) -> Vec<[u32; 3]> {
    let nv = h.vertex_count() as u32;
    let mut t = Vec::with_capacity(4 * h.face_count());
    for f in 0..h.face_count() as u32 {
        let [a, b, c] = h.face_vertices(FaceId(f)).map(|v| v.0);
        // half-edge 3f + k runs from corner k to corner k + 1
        let [ab, bc, ca] = [0, 1, 2].map(|k| nv + edge_of[(3 * f + k) as usize]);
        t.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
    }
    t
}

/// Refuses a step that would make more than [`MAX_FACES`] faces.
fn check_size(faces: usize, levels: usize) -> Result<()> {
    let mut f = faces;
    for _ in 0..levels {
        f = f.saturating_mul(4);
        if f > MAX_FACES {
            return Err(Error::TooLarge {
                what: "subdivided mesh faces",
                requested: f,
            });
        }
    }
    Ok(())
}

/// The 1-to-4 split of `h` without moving anything: the old vertices, and
/// the midpoint of every edge (the even and odd vertices of lecture ch.
/// 11 before any rule).
///
/// # Errors
/// [`Error::TooLarge`] beyond [`MAX_FACES`].
pub fn split4(h: &HalfEdgeMesh) -> Result<HalfEdgeMesh> {
    check_size(h.face_count(), 1)?;
    let (first, of) = edges(h);
    let mut p = h.positions().to_vec();
    let pos = h.positions();
    p.extend(
        first
            .iter()
            .map(|e| (pos[h.from(*e).0 as usize] + pos[h.to(*e).0 as usize]) * 0.5),
    );
    HalfEdgeMesh::new(&IndexedMesh::new(p, split_faces(h, &of))?)
}

/// Loop's stencil of even vertex `v` (see the module docs): the vertices
/// and their weights, `v` first, into `out` (cleared first).
pub fn loop_even_stencil(
    h: &HalfEdgeMesh,
    v: VertexId,
    beta: LoopBeta,
    out: &mut Vec<(VertexId, f64)>,
) {
    out.clear();
    if h.is_border_vertex(v) {
        // the border neighbours: the ends of the border half-edges at v
        let next = h.to(h.halfedge(v));
        let prev = h
            .outgoing(v)
            .find(|e| h.is_border_halfedge(h.twin(*e)))
            .map_or(next, |e| h.to(e));
        out.extend([(v, 0.75), (prev, 0.125), (next, 0.125)]);
        return;
    }
    let n = h.valence(v);
    let b = beta.beta(n);
    out.push((v, 1.0 - n as f64 * b));
    out.extend(h.neighbours(v).map(|w| (w, b)));
}

/// Loop's stencil of the odd vertex of the edge of half-edge `e` (see the
/// module docs), into `out` (cleared first).
pub fn loop_odd_stencil(h: &HalfEdgeMesh, e: HalfedgeId, out: &mut Vec<(VertexId, f64)>) {
    out.clear();
    let t = h.twin(e);
    let (a, b) = (h.from(e), h.to(e));
    if h.is_border_halfedge(e) || h.is_border_halfedge(t) {
        out.extend([(a, 0.5), (b, 0.5)]);
        return;
    }
    let c = h.to(h.next(e));
    let d = h.to(h.next(t));
    out.extend([(a, 0.375), (b, 0.375), (c, 0.125), (d, 0.125)]);
}

/// `levels` steps of Loop subdivision (lecture §11.1) with `beta`: the
/// new positions by the stencils of [`loop_even_stencil`] and
/// [`loop_odd_stencil`], the faces by the 1-to-4 split. `O(F)` per level.
///
/// ```
/// use casteljau::mesh::subdiv::{LoopBeta, loop_subdivide};
/// use casteljau::mesh::{HalfEdgeMesh, shapes};
/// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
/// let fine = loop_subdivide(&ico, 2, LoopBeta::Warren)?;
/// assert_eq!(fine.face_count(), 20 * 16);
/// assert_eq!(fine.topology().euler, 2);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooLarge`] when the result would have more than
/// [`MAX_FACES`] faces (refused before anything is allocated).
pub fn loop_subdivide(h: &HalfEdgeMesh, levels: usize, beta: LoopBeta) -> Result<HalfEdgeMesh> {
    check_size(h.face_count(), levels)?;
    let mut cur = h.clone();
    let mut s = Vec::with_capacity(16);
    for _ in 0..levels {
        let (first, of) = edges(&cur);
        let pos = cur.positions();
        let apply = |s: &[(VertexId, f64)]| -> DVec3 {
            s.iter().map(|(v, w)| pos[v.0 as usize] * *w).sum()
        };
        let mut p = Vec::with_capacity(cur.vertex_count() + first.len());
        for v in 0..cur.vertex_count() as u32 {
            loop_even_stencil(&cur, VertexId(v), beta, &mut s);
            p.push(apply(&s));
        }
        for e in &first {
            loop_odd_stencil(&cur, *e, &mut s);
            p.push(apply(&s));
        }
        cur = HalfEdgeMesh::new(&IndexedMesh::new(p, split_faces(&cur, &of))?)?;
    }
    Ok(cur)
}

/// The weights `s_j` of Zorin's modified butterfly on the ring of an
/// inner end of valence `k ≥ 3` (its other weight, `¾`, on the end
/// itself), `s_0` on the edge's other end and on round the ring: `k ≥ 5`:
/// `s_j = (¼ + cos(2πj/k) + ½ cos(4πj/k))/k`; `k = 4`: `3/8, 0, −1/8, 0`;
/// `k = 3`: `5/12, −1/12, −1/12` (Zorin, Schröder and Sweldens,
/// *Interpolating subdivision for meshes with arbitrary topology*, 1996).
pub fn butterfly_weights(k: usize) -> Vec<f64> {
    match k {
        3 => alloc::vec![5.0 / 12.0, -1.0 / 12.0, -1.0 / 12.0],
        4 => alloc::vec![3.0 / 8.0, 0.0, -1.0 / 8.0, 0.0],
        _ => (0..k)
            .map(|j| {
                let a = core::f64::consts::TAU * j as f64 / k as f64;
                (0.25 + crate::math::sin_cos(a).1 + 0.5 * crate::math::sin_cos(2.0 * a).1)
                    / k as f64
            })
            .collect(),
    }
}

/// The vertex opposite the edge of half-edge `e` in its face, or, across
/// the border, the reflection `from + to − other` of `other` through the
/// edge's midpoint (a ghost point that keeps linear functions linear).
fn across(h: &HalfEdgeMesh, e: HalfedgeId, other: VertexId) -> Stencil {
    if h.is_border_halfedge(e) {
        let (a, b) = (h.from(e), h.to(e));
        Stencil::Ghost(a, b, other)
    } else {
        Stencil::Vertex(h.to(h.next(e)))
    }
}

/// A point of a butterfly stencil: a vertex, or a ghost `a + b − c`.
enum Stencil {
    Vertex(VertexId),
    Ghost(VertexId, VertexId, VertexId),
}

fn push(out: &mut Vec<(VertexId, f64)>, s: Stencil, w: f64) {
    match s {
        Stencil::Vertex(v) => out.push((v, w)),
        Stencil::Ghost(a, b, c) => out.extend([(a, w), (b, w), (c, -w)]),
    }
}

/// The modified butterfly's stencil of the odd vertex of the edge of
/// half-edge `e` (see [`butterfly_weights`]), into `out` (cleared first):
///
/// - a border edge: the four-point rule `−1/16, 9/16, 9/16, −1/16` along
///   the border;
/// - both ends inner of valence 6: the eight-point rule `½ (a + b) + ⅛ (c
///   + d) − 1/16 (e + f + g + h)`;
/// - one inner end of another valence: its ring's weights; two: the mean
///   of both;
/// - otherwise (an end on the border): the eight-point rule, a tail across
///   a border edge replaced by its ghost point. (Zorin et al.'s special
///   boundary rules are not used.)
pub fn butterfly_odd_stencil(h: &HalfEdgeMesh, e: HalfedgeId, out: &mut Vec<(VertexId, f64)>) {
    out.clear();
    let t = h.twin(e);
    let (a, b) = (h.from(e), h.to(e));
    if h.is_border_halfedge(e) || h.is_border_halfedge(t) {
        // along the border, the way the border half-edges run
        let g = if h.is_border_halfedge(e) { e } else { t };
        let (p, q) = (h.from(g), h.to(g));
        let before = h
            .outgoing(p)
            .find(|x| h.is_border_halfedge(h.twin(*x)))
            .map_or(p, |x| h.to(x));
        let after = h.to(h.next(g));
        out.extend([
            (before, -1.0 / 16.0),
            (p, 9.0 / 16.0),
            (q, 9.0 / 16.0),
            (after, -1.0 / 16.0),
        ]);
        return;
    }
    let irregular = |v: VertexId| !h.is_border_vertex(v) && h.valence(v) != 6;
    let ring = |v: VertexId, from: HalfedgeId, out: &mut Vec<(VertexId, f64)>, scale: f64| {
        // the ring of v from the edge's other end, turning round v
        let k = h.valence(v);
        out.push((v, 0.75 * scale));
        let mut x = from;
        for s in butterfly_weights(k) {
            out.push((h.to(x), s * scale));
            x = h.next(h.twin(x));
        }
    };
    match (irregular(a), irregular(b)) {
        (true, true) => {
            ring(a, e, out, 0.5);
            ring(b, t, out, 0.5);
        }
        (true, false) => ring(a, e, out, 1.0),
        (false, true) => ring(b, t, out, 1.0),
        (false, false) => {
            let c = h.to(h.next(e));
            let d = h.to(h.next(t));
            out.extend([(a, 0.5), (b, 0.5), (c, 0.125), (d, 0.125)]);
            // the tails: across the wings' outer edges
            let (bc, ca) = (h.next(e), h.next(h.next(e)));
            let (ad, db) = (h.next(t), h.next(h.next(t)));
            push(out, across(h, h.twin(bc), a), -1.0 / 16.0);
            push(out, across(h, h.twin(ca), b), -1.0 / 16.0);
            push(out, across(h, h.twin(ad), b), -1.0 / 16.0);
            push(out, across(h, h.twin(db), a), -1.0 / 16.0);
        }
    }
}

/// `levels` steps of the modified butterfly (lecture §11.2): the old
/// vertices kept (it interpolates), one new vertex per edge by
/// [`butterfly_odd_stencil`], the faces by the 1-to-4 split.
///
/// ```
/// use casteljau::mesh::subdiv::butterfly_subdivide;
/// use casteljau::mesh::{HalfEdgeMesh, shapes};
/// let ico = HalfEdgeMesh::new(&shapes::icosphere(0))?;
/// let fine = butterfly_subdivide(&ico, 1)?;
/// assert_eq!(&fine.positions()[..12], ico.positions());
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`loop_subdivide`].
pub fn butterfly_subdivide(h: &HalfEdgeMesh, levels: usize) -> Result<HalfEdgeMesh> {
    check_size(h.face_count(), levels)?;
    let mut cur = h.clone();
    let mut s = Vec::with_capacity(16);
    for _ in 0..levels {
        let (first, of) = edges(&cur);
        let pos = cur.positions();
        let mut p = pos.to_vec();
        for e in &first {
            butterfly_odd_stencil(&cur, *e, &mut s);
            p.push(s.iter().map(|(v, w)| pos[v.0 as usize] * *w).sum());
        }
        cur = HalfEdgeMesh::new(&IndexedMesh::new(p, split_faces(&cur, &of))?)?;
    }
    Ok(cur)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes;

    #[test]
    fn the_regular_masks_are_the_lectures() {
        // lecture §11.3.2: 10/16 for the vertex, 1/16 for each neighbour
        assert!((LoopBeta::Loop.beta(6) - 1.0 / 16.0).abs() < 1e-15);
        assert_eq!(LoopBeta::Warren.beta(6), 1.0 / 16.0);
        assert_eq!(LoopBeta::Warren.beta(3), 3.0 / 16.0);
        let h = HalfEdgeMesh::new(&shapes::torus(8, 8, 2.0, 0.7)).unwrap();
        let mut s = Vec::new();
        loop_even_stencil(&h, VertexId(9), LoopBeta::Loop, &mut s);
        assert_eq!(s.len(), 7);
        assert!((s[0].1 - 10.0 / 16.0).abs() < 1e-15);
        assert!((s.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-15);
        loop_odd_stencil(&h, HalfedgeId(0), &mut s);
        assert_eq!(
            s.iter().map(|x| x.1).collect::<Vec<_>>(),
            [0.375, 0.375, 0.125, 0.125]
        );
    }

    #[test]
    fn a_step_keeps_the_topology_and_a_plane_stays_flat() {
        for m in [
            shapes::icosphere(1),
            shapes::torus(6, 5, 2.0, 0.6),
            shapes::disc(3, 7),
        ] {
            let h = HalfEdgeMesh::new(&m).unwrap();
            let t0 = h.topology();
            let f = loop_subdivide(&h, 2, LoopBeta::Loop).unwrap();
            let t = f.topology();
            assert_eq!(
                (t.euler, t.genus, t.borders),
                (t0.euler, t0.genus, t0.borders)
            );
            assert_eq!(t.faces, 16 * t0.faces);
            assert_eq!(
                t.vertices,
                t0.vertices + t0.edges + (t0.edges * 2 + 3 * t0.faces)
            );
        }
        // a flat disc stays in its plane; its border on the polygon's hull
        let f = loop_subdivide(
            &HalfEdgeMesh::new(&shapes::disc(3, 7)).unwrap(),
            1,
            LoopBeta::Warren,
        )
        .unwrap();
        assert!(
            f.positions()
                .iter()
                .all(|p| p.z == 0.0 && p.length() <= 1.0 + 1e-12)
        );
        // split4 alone puts the odd vertices at the midpoints
        let tet = HalfEdgeMesh::new(&shapes::tetrahedron()).unwrap();
        let s = split4(&tet).unwrap();
        assert_eq!((s.vertex_count(), s.face_count()), (10, 16));
        assert_eq!(&s.positions()[..4], tet.positions());
    }

    #[test]
    fn the_butterfly_weights_are_zorins_and_sum_to_a_quarter() {
        // lecture §11.2 [derived]: k = 5 and k = 6
        let w5 = butterfly_weights(5);
        let want5 = [0.35, 0.0309017, -0.0809017, -0.0809017, 0.0309017];
        assert!(w5.iter().zip(want5).all(|(a, b)| (a - b).abs() < 1e-7));
        let w6 = butterfly_weights(6);
        let want6 = [
            7.0 / 24.0,
            1.0 / 12.0,
            -1.0 / 12.0,
            -1.0 / 24.0,
            -1.0 / 12.0,
            1.0 / 12.0,
        ];
        assert!(w6.iter().zip(want6).all(|(a, b)| (a - b).abs() < 1e-15));
        for k in 3..=12 {
            assert!(
                (butterfly_weights(k).iter().sum::<f64>() - 0.25).abs() < 1e-15,
                "{k}"
            );
        }
    }

    #[test]
    fn the_butterfly_interpolates_and_keeps_a_plane() {
        // an icosahedron: every vertex of valence 5
        let ico = HalfEdgeMesh::new(&shapes::icosphere(0)).unwrap();
        let f = butterfly_subdivide(&ico, 2).unwrap();
        assert_eq!(&f.positions()[..12], ico.positions());
        assert_eq!(f.topology().euler, 2);
        // every stencil's weights sum to 1, on a closed and an open mesh
        let mut s = Vec::new();
        for m in [shapes::torus(7, 5, 2.0, 0.6), shapes::disc(3, 7)] {
            let h = HalfEdgeMesh::new(&m).unwrap();
            for e in 0..h.halfedge_count() as u32 {
                butterfly_odd_stencil(&h, HalfedgeId(e), &mut s);
                assert!((s.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-14);
            }
        }
        // a tilted plane stays a plane (linear precision), ghosts included
        let d = shapes::disc(3, 9);
        let lifted: Vec<DVec3> = d
            .positions()
            .iter()
            .map(|p| DVec3::new(p.x, p.y, 0.3 * p.x - 0.7 * p.y + 2.0))
            .collect();
        let h =
            HalfEdgeMesh::new(&IndexedMesh::new(lifted, d.triangles().to_vec()).unwrap()).unwrap();
        let f = butterfly_subdivide(&h, 2).unwrap();
        for p in f.positions() {
            assert!((p.z - (0.3 * p.x - 0.7 * p.y + 2.0)).abs() < 1e-13);
        }
    }

    #[test]
    fn too_many_levels_are_refused_before_allocating() {
        let h = HalfEdgeMesh::new(&shapes::icosphere(2)).unwrap();
        assert!(matches!(
            loop_subdivide(&h, 40, LoopBeta::Loop),
            Err(Error::TooLarge { .. })
        ));
        assert!(matches!(
            butterfly_subdivide(&h, 40),
            Err(Error::TooLarge { .. })
        ));
        assert_eq!(loop_subdivide(&h, 0, LoopBeta::Loop).unwrap(), h);
    }
}
