//! The modified butterfly (lecture §11.2): an interpolating scheme, the
//! old vertices kept, one new vertex per edge (D. Zorin, P. Schröder and
//! W. Sweldens, *Interpolating subdivision for meshes with arbitrary
//! topology*, SIGGRAPH 1996).
//!
//! - Both ends regular (valence 6, no sharp edge) or on a border: the
//!   ten-point rule of Dyn, Levin and Gregory with tension `w`: `½ − w`
//!   on the edge's ends, `⅛ + 2w` on the wings, `−1/16 − w` on the four
//!   tails, `w` on the two far points along the edge. `w = 0` (the
//!   default, Zorin et al.'s choice) is the eight-point butterfly.
//! - One smooth end of valence `k ≠ 6`: `¾` on it and the weights of
//!   [`butterfly_weights`] round its ring; two: the mean of both.
//! - A sharp edge (border or crease): the four-point curve rule `−1/16,
//!   9/16, 9/16, −1/16` along the sharp curve.
//! - Where a stencil point lies across a sharp edge, or beyond the end of
//!   a sharp curve, it is replaced by its reflection through the edge's
//!   midpoint or the end (a ghost point, which keeps linear functions
//!   linear). Zorin et al.'s later special boundary stencils are not used.

use alloc::vec::Vec;

use super::super::{HalfEdgeMesh, HalfedgeId, VertexId};
use super::creases::{Sharpness, VertexRule};
use crate::error::{Error, Result};

/// The weights `s_j` of Zorin's modified butterfly on the ring of a
/// smooth end of valence `k ≥ 3` (its own weight is `¾`), `s_0` on the
/// edge's other end and on round the ring: for `k ≥ 5`, `s_j = (¼ +
/// cos(2πj/k) + ½ cos(4πj/k)) / k`; for `k = 4`, `3/8, 0, −1/8, 0`; for
/// `k = 3`, `5/12, −1/12, −1/12`.
///
/// ```
/// use casteljau::mesh::subdiv::butterfly_weights;
/// let s = butterfly_weights(6)?;
/// assert!((s[0] - 7.0 / 24.0).abs() < 1e-16);
/// assert!((s.iter().sum::<f64>() - 0.25).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for `k < 3`.
pub fn butterfly_weights(k: usize) -> Result<Vec<f64>> {
    Ok(match k {
        0..=2 => {
            return Err(Error::TooShort {
                what: "valence for the butterfly's ring rule",
                needed: 3,
                got: k,
            });
        }
        3 => alloc::vec![5.0 / 12.0, -1.0 / 12.0, -1.0 / 12.0],
        4 => alloc::vec![3.0 / 8.0, 0.0, -1.0 / 8.0, 0.0],
        _ => (0..k)
            .map(|j| {
                let a = core::f64::consts::TAU * j as f64 / k as f64;
                (0.25 + crate::math::sin_cos(a).1 + 0.5 * crate::math::sin_cos(2.0 * a).1)
                    / k as f64
            })
            .collect(),
    })
}

/// The valences whose ring weights are tabulated.
const TABLE: usize = 32;

/// The butterfly's rules with the ring weights tabulated.
pub(crate) struct ButterflyRules {
    tension: f64,
    rings: Vec<Vec<f64>>,
}

impl ButterflyRules {
    pub(crate) fn new(tension: f64) -> Self {
        let rings = (0..TABLE)
            .map(|k| butterfly_weights(k).unwrap_or_default())
            .collect();
        ButterflyRules { tension, rings }
    }

    /// The ring rule of smooth vertex `v` of valence `k`, from half-edge
    /// `from` (leaving `v`), scaled.
    #[inline]
    fn ring(
        &self,
        h: &HalfEdgeMesh,
        v: VertexId,
        k: usize,
        from: HalfedgeId,
        scale: f64,
        emit: &mut impl FnMut(VertexId, f64),
    ) {
        emit(v, 0.75 * scale);
        let owned;
        let w: &[f64] = if k < TABLE {
            &self.rings[k]
        } else {
            owned = butterfly_weights(k).unwrap_or_default();
            &owned
        };
        let mut x = from;
        for s in w {
            emit(h.to(x), s * scale);
            x = h.next(h.twin(x));
        }
    }

    /// The odd rule on the edge of `e`: each vertex and weight to `emit`.
    #[inline]
    pub(crate) fn odd(
        &self,
        h: &HalfEdgeMesh,
        s: &Sharpness,
        e: HalfedgeId,
        mut emit: impl FnMut(VertexId, f64),
    ) {
        let t = h.twin(e);
        let (a, b) = (h.from(e), h.to(e));
        if s.is_sharp(h, e) {
            // the four-point rule along the sharp curve
            let beyond = |p: VertexId, q: VertexId, emit: &mut dyn FnMut(VertexId, f64)| {
                let (rule, two, _) = s.classify(h, p);
                if rule == VertexRule::Crease {
                    emit(if two[0] == q { two[1] } else { two[0] }, -1.0 / 16.0);
                } else {
                    // the end of the curve: the ghost 2p − q
                    emit(p, -2.0 / 16.0);
                    emit(q, 1.0 / 16.0);
                }
            };
            beyond(a, b, &mut emit);
            emit(a, 9.0 / 16.0);
            emit(b, 9.0 / 16.0);
            beyond(b, a, &mut emit);
            return;
        }
        let (ra, ka) = self.smooth_valence(h, s, a);
        let (rb, kb) = self.smooth_valence(h, s, b);
        let (ia, ib) = (ra && ka != 6, rb && kb != 6);
        match (ia, ib) {
            (true, true) => {
                self.ring(h, a, ka, e, 0.5, &mut emit);
                self.ring(h, b, kb, t, 0.5, &mut emit);
            }
            (true, false) => self.ring(h, a, ka, e, 1.0, &mut emit),
            (false, true) => self.ring(h, b, kb, t, 1.0, &mut emit),
            (false, false) => {
                let w = self.tension;
                emit(a, 0.5 - w);
                emit(b, 0.5 - w);
                let (bc, ca) = (h.next(e), h.next(h.next(e)));
                let (ad, db) = (h.next(t), h.next(h.next(t)));
                emit(h.to(bc), 0.125 + 2.0 * w);
                emit(h.to(ad), 0.125 + 2.0 * w);
                // the tails: across the wings' outer edges
                let tail = -1.0 / 16.0 - w;
                across(h, s, bc, tail, &mut emit);
                across(h, s, ca, tail, &mut emit);
                across(h, s, ad, tail, &mut emit);
                across(h, s, db, tail, &mut emit);
                if w != 0.0 {
                    far(h, e, ra && ka == 6, w, &mut emit);
                    far(h, t, rb && kb == 6, w, &mut emit);
                }
            }
        }
    }

    /// Whether `v` is smooth (no sharp edge), and its valence.
    #[inline]
    fn smooth_valence(&self, h: &HalfEdgeMesh, s: &Sharpness, v: VertexId) -> (bool, usize) {
        let (rule, _, n) = s.classify(h, v);
        (rule == VertexRule::Smooth, n)
    }
}

/// The vertex across the edge of face half-edge `g` from its face, or,
/// across a sharp edge, the ghost `from + to − opposite`.
#[inline]
fn across(
    h: &HalfEdgeMesh,
    s: &Sharpness,
    g: HalfedgeId,
    w: f64,
    emit: &mut impl FnMut(VertexId, f64),
) {
    if s.is_sharp(h, g) {
        emit(h.from(g), w);
        emit(h.to(g), w);
        emit(h.to(h.next(g)), -w);
    } else {
        emit(h.to(h.next(h.twin(g))), w);
    }
}

/// The far point of the ten-point rule beyond the start of `e` (the
/// vertex opposite the edge's other end in a regular ring), or the ghost
/// `2a − b` where the start is not a regular smooth vertex.
#[inline]
fn far(
    h: &HalfEdgeMesh,
    e: HalfedgeId,
    regular: bool,
    w: f64,
    emit: &mut impl FnMut(VertexId, f64),
) {
    if regular {
        let mut x = e;
        for _ in 0..3 {
            x = h.next(h.twin(x));
        }
        emit(h.to(x), w);
    } else {
        emit(h.from(e), 2.0 * w);
        emit(h.to(e), -w);
    }
}
