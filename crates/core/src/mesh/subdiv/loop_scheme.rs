//! Loop's approximating scheme (lecture §11.1): the even and odd rules.
//!
//! The masks are not in the text (its figures are lost); they are Loop's
//! (C. Loop, *Smooth subdivision surfaces based on triangles*, Master's
//! thesis, University of Utah, 1987) with the border and crease rules of
//! Hoppe et al. (1994, see [`super::Creases`]):
//!
//! - even, smooth or dart, valence `n`: `(1 − nβ) v + β Σ v_i`, with
//!   Loop's `β = (1/n)(5/8 − (3/8 + ¼ cos(2π/n))²)` or Warren's `β =
//!   3/(8n)` (`3/16` for `n = 3`); both give the text's `1/16` at `n = 6`
//!   (lecture §11.3.2);
//! - even, on a border or crease: `¾ v + ⅛ (v_prev + v_next)`, its two
//!   sharp neighbours; a corner stays;
//! - odd, smooth edge: `⅜ (a + b) + ⅛ (c + d)`, `a b` the edge, `c d` the
//!   opposite corners; sharp edge: `½ (a + b)`.

use super::super::{HalfEdgeMesh, HalfedgeId, VertexId};
use super::creases::{Sharpness, VertexRule};

/// The weight of the ring in Loop's even rule for smooth vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum LoopBeta {
    /// Loop's `β = (1/n)(5/8 − (3/8 + ¼ cos(2π/n))²)`.
    Loop,
    /// Warren's `β = 3/(8n)`, `3/16` for valence 3 (libigl's choice).
    #[default]
    Warren,
}

impl LoopBeta {
    /// `β` for valence `n ≥ 3`.
    ///
    /// ```
    /// use casteljau::mesh::subdiv::LoopBeta;
    /// assert_eq!(LoopBeta::Warren.beta(6), 1.0 / 16.0);
    /// assert!((LoopBeta::Loop.beta(6) - 1.0 / 16.0).abs() < 1e-16);
    /// ```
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

/// The valences whose `β` is tabulated.
const TABLE: usize = 32;

/// The longest ring kept while classifying.
const RING: usize = 16;

/// Loop's rules with `β` tabulated for the common valences.
pub(crate) struct LoopRules {
    beta: LoopBeta,
    table: [f64; TABLE],
}

impl LoopRules {
    pub(crate) fn new(beta: LoopBeta) -> Self {
        let mut table = [0.0; TABLE];
        for (n, t) in table.iter_mut().enumerate().skip(1) {
            *t = beta.beta(n);
        }
        LoopRules { beta, table }
    }

    #[inline]
    fn beta(&self, n: usize) -> f64 {
        if n < TABLE {
            self.table[n]
        } else {
            self.beta.beta(n)
        }
    }

    /// The even rule at `v`: each vertex and weight to `emit`, `v` first.
    #[inline]
    pub(crate) fn even(
        &self,
        h: &HalfEdgeMesh,
        s: &Sharpness,
        v: VertexId,
        mut emit: impl FnMut(VertexId, f64),
    ) {
        // the ring, kept on the walk that classifies (the common valences)
        let mut ring = [v; RING];
        let mut at = 0;
        let (rule, two, n) = s.classify_with(h, v, |w| {
            if at < RING {
                ring[at] = w;
            }
            at += 1;
        });
        match rule {
            VertexRule::Corner => emit(v, 1.0),
            VertexRule::Crease => {
                emit(v, 0.75);
                emit(two[0], 0.125);
                emit(two[1], 0.125);
            }
            VertexRule::Smooth | VertexRule::Dart => {
                let b = self.beta(n);
                emit(v, 1.0 - n as f64 * b);
                if n <= RING {
                    ring[..n].iter().for_each(|w| emit(*w, b));
                } else {
                    h.neighbours(v).for_each(|w| emit(w, b));
                }
            }
        }
    }

    /// The odd rule on the edge of `e`.
    #[inline]
    pub(crate) fn odd(
        h: &HalfEdgeMesh,
        s: &Sharpness,
        e: HalfedgeId,
        mut emit: impl FnMut(VertexId, f64),
    ) {
        let (a, b) = (h.from(e), h.to(e));
        if s.is_sharp(h, e) {
            emit(a, 0.5);
            emit(b, 0.5);
            return;
        }
        let t = h.twin(e);
        emit(a, 0.375);
        emit(b, 0.375);
        emit(h.to(h.next(e)), 0.125);
        emit(h.to(h.next(t)), 0.125);
    }
}
