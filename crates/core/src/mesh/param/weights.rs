//! The weights `D_ij` of the spring model (lecture §10.3.1 and §10.3.3):
//! the inner vertex `i` sits where `Σ_j D_ij (x_i − x_j) = 0`.

use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use crate::mesh::query::corner_angle as angle;
use crate::mesh::{HalfEdgeMesh, VertexId};

/// The weights of the edges at an inner vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Weights {
    /// `D_ij = 1` (Tutte's embedding; lecture §10.3.3 a, `p = 0`).
    Uniform,
    /// `D_ij = 1/‖v_i − v_j‖^½` (a, `p = ½`).
    Centripetal,
    /// `D_ij = 1/‖v_i − v_j‖` (a, `p = 1`).
    Chordal,
    /// The discrete harmonic weights `D_ij = ½ (cot α + cot β)`, `α`, `β`
    /// the angles opposite the edge (b): a planar mesh is reproduced, but
    /// negative weights (obtuse angles) can fold the result.
    Harmonic,
    /// Floater's shape-preserving weights (c): the 1-ring flattened by the
    /// exponential map, then the mean of the barycentric coordinates of
    /// the centre in the triangles `(q_l, q_r, q_r+1)`; positive, they sum
    /// to 1, and a planar mesh is reproduced.
    #[default]
    ShapePreserving,
    /// Floater's mean-value weights (beyond the text): `D_ij = (tan(γ/2) +
    /// tan(δ/2))/‖v_i − v_j‖`, `γ`, `δ` the angles at `v_i` beside the
    /// edge; positive and reproducing planar meshes.
    MeanValue,
}

impl Weights {
    /// Every kind, in menu order.
    pub const ALL: [Weights; 6] = [
        Weights::Uniform,
        Weights::Centripetal,
        Weights::Chordal,
        Weights::Harmonic,
        Weights::ShapePreserving,
        Weights::MeanValue,
    ];

    /// Whether `D_ij = D_ji` (the system is symmetric).
    pub fn is_symmetric(self) -> bool {
        matches!(
            self,
            Weights::Uniform | Weights::Centripetal | Weights::Chordal | Weights::Harmonic
        )
    }
}

/// `cot` of the angle at `o` between `a − o` and `b − o`.
fn cot(o: DVec3, a: DVec3, b: DVec3) -> f64 {
    let (u, v) = (a - o, b - o);
    u.dot(v) / u.cross(v).length()
}

/// `tan` of half the angle at `o` between `a − o` and `b − o`.
fn tan_half(o: DVec3, a: DVec3, b: DVec3) -> f64 {
    let (u, v) = (a - o, b - o);
    u.cross(v).length() / (u.length() * v.length() + u.dot(v))
}

/// The weights `(j, D_ij)` of the edges at inner vertex `i`, appended to
/// `out` (cleared first), neighbours in the order round `i`.
pub(crate) fn weights_at(mesh: &HalfEdgeMesh, w: Weights, i: VertexId, out: &mut Vec<(u32, f64)>) {
    out.clear();
    let p = |v: VertexId| mesh.positions()[v.0 as usize];
    let vi = p(i);
    if w == Weights::ShapePreserving {
        shape_preserving(mesh, i, out);
        return;
    }
    for h in mesh.outgoing(i) {
        let j = mesh.to(h);
        let vj = p(j);
        let d = (vj - vi).length();
        // the corners beside the edge: in h's face and in its twin's
        let k = mesh.to(mesh.next(h));
        let l = mesh.to(mesh.next(mesh.twin(h)));
        let (vk, vl) = (p(k), p(l));
        let value = match w {
            Weights::Uniform => 1.0,
            Weights::Centripetal => 1.0 / crate::math::sqrt(d),
            Weights::Chordal => 1.0 / d,
            Weights::Harmonic => 0.5 * (cot(vk, vi, vj) + cot(vl, vi, vj)),
            Weights::MeanValue => (tan_half(vi, vj, vk) + tan_half(vi, vj, vl)) / d,
            Weights::ShapePreserving => unreachable!("handled above"),
        };
        out.push((j.0, value));
    }
}

/// Floater's shape-preserving weights at inner vertex `i` (lecture
/// §10.3.3 c).
fn shape_preserving(mesh: &HalfEdgeMesh, i: VertexId, out: &mut Vec<(u32, f64)>) {
    let p = |v: VertexId| mesh.positions()[v.0 as usize];
    let vi = p(i);
    let ring: Vec<VertexId> = mesh.neighbours(i).collect();
    let n = ring.len();
    // (i) the exponential map: angles scaled to sum to 2π, lengths kept
    let gamma: Vec<f64> = (0..n)
        .map(|l| angle(vi, p(ring[l]), p(ring[(l + 1) % n])))
        .collect();
    let rho = core::f64::consts::TAU / gamma.iter().sum::<f64>();
    let mut sigma = 0.0;
    let q: Vec<DVec2> = (0..n)
        .map(|l| {
            let (s, c) = crate::math::sin_cos(sigma);
            sigma += rho * gamma[l];
            DVec2::new(c, s) * (p(ring[l]) - vi).length()
        })
        .collect();
    // (ii) for each l, the triangle (q_l, q_r, q_r+1) holding the origin
    let mut lambda = alloc::vec![0.0; n];
    for l in 0..n {
        let mut best: Option<(f64, usize, [f64; 3])> = None;
        for r in 0..n {
            let r1 = (r + 1) % n;
            if r == l || r1 == l {
                continue;
            }
            let (a, b, c) = (q[l], q[r], q[r1]);
            let det = (b - a).perp_dot(c - a);
            if det.abs() <= f64::MIN_POSITIVE {
                continue;
            }
            let tb = (-a).perp_dot(c - a) / det;
            let tc = (b - a).perp_dot(-a) / det;
            let ta = 1.0 - tb - tc;
            let least = ta.min(tb).min(tc);
            if best.is_none_or(|(m, ..)| least > m) {
                best = Some((least, r, [ta, tb, tc]));
            }
        }
        if let Some((_, r, t)) = best {
            lambda[l] += t[0];
            lambda[r] += t[1];
            lambda[(r + 1) % n] += t[2];
        }
    }
    for (l, v) in ring.iter().enumerate() {
        out.push((v.0, lambda[l] / n as f64));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{IndexedMesh, shapes};

    /// A planar fan round the origin: the centre and `n` ring vertices.
    fn fan(ring: &[DVec2]) -> HalfEdgeMesh {
        let mut p = alloc::vec![DVec3::ZERO];
        p.extend(ring.iter().map(|q| q.extend(0.0)));
        let n = ring.len() as u32;
        let t = (0..n).map(|k| [0, 1 + k, 1 + (k + 1) % n]).collect();
        HalfEdgeMesh::new(&IndexedMesh::new(p, t).unwrap()).unwrap()
    }

    #[test]
    fn reproducing_weights_put_the_centre_at_their_mean() {
        let ring = [
            DVec2::new(1.0, 0.1),
            DVec2::new(0.6, 0.9),
            DVec2::new(-0.8, 1.1),
            DVec2::new(-1.3, -0.2),
            DVec2::new(-0.2, -0.9),
            DVec2::new(0.9, -0.7),
        ];
        let m = fan(&ring);
        let mut w = Vec::new();
        for kind in [
            Weights::Harmonic,
            Weights::ShapePreserving,
            Weights::MeanValue,
        ] {
            weights_at(&m, kind, VertexId(0), &mut w);
            let sum: f64 = w.iter().map(|x| x.1).sum();
            let centre: DVec3 = w
                .iter()
                .map(|(j, x)| m.positions()[*j as usize] * *x)
                .sum::<DVec3>()
                / sum;
            assert!(centre.length() < 1e-14, "{kind:?}: {centre}");
            if kind != Weights::Harmonic {
                assert!(w.iter().all(|x| x.1 > 0.0));
            }
        }
        weights_at(&m, Weights::ShapePreserving, VertexId(0), &mut w);
        assert!((w.iter().map(|x| x.1).sum::<f64>() - 1.0).abs() < 1e-14);
        // the 1/‖·‖^p family: 1, |d|^−½, |d|^−1
        weights_at(&m, Weights::Chordal, VertexId(0), &mut w);
        let j = w[0].0 as usize;
        assert!((w[0].1 - 1.0 / m.positions()[j].length()).abs() < 1e-15);
        weights_at(&m, Weights::Uniform, VertexId(0), &mut w);
        assert!(w.iter().all(|x| x.1 == 1.0) && w.len() == 6);
        assert!(Weights::Harmonic.is_symmetric() && !Weights::MeanValue.is_symmetric());
        let _ = shapes::disc(1, 3).unwrap();
    }

    #[test]
    fn a_valence_three_vertex_gets_its_barycentric_coordinates() {
        let ring = [
            DVec2::new(2.0, 0.0),
            DVec2::new(-1.0, 1.5),
            DVec2::new(-1.0, -1.0),
        ];
        let m = fan(&ring);
        let mut w = Vec::new();
        weights_at(&m, Weights::ShapePreserving, VertexId(0), &mut w);
        let centre: DVec3 = w.iter().map(|(j, x)| m.positions()[*j as usize] * *x).sum();
        assert!(centre.length() < 1e-14);
    }
}
