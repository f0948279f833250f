//! Hierarchical B-spline surfaces (lecture §7.5, after Forsey and Bartels,
//! SIGGRAPH 1988): a coarse surface plus overlays of local detail, each on
//! a knot grid refined only over its region (Fig. 7.7), so that fine
//! control exists where it is wanted without whole rows and columns of
//! new points elsewhere. `F̃ = F + Σ_k G_k`, where `G_k` is a B-spline
//! surface of offsets on the knots of level `k` (the knots of level
//! `k − 1` with the midpoints of their spans inserted inside the region).
//! Only the offsets whose basis functions have their support inside the
//! region can be edited; the others stay zero, so every overlay vanishes,
//! with all the derivatives the degrees allow, outside its region.

use alloc::vec::Vec;

use super::BSplineSurface;
use crate::curve::bspline::KnotVector;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::surface::bezier::ops::Direction;
use crate::surface::traits::{ParamSurface, ParamSurfaceDeriv};
use crate::vector::{Vector, check_finite};

/// One level of detail: its region and its surface of offsets.
#[derive(Clone, Debug, PartialEq)]
pub struct Overlay<V: Vector> {
    /// The region of the parameter domain the level refines.
    pub region: (Interval, Interval),
    /// The offsets, a B-spline surface on the level's knots.
    pub detail: BSplineSurface<V>,
}

/// A hierarchical B-spline surface.
///
/// ```
/// use casteljau::KnotVector;
/// use casteljau::surface::{ParamSurface, bspline::hierarchical::HierarchicalSurface};
/// use casteljau::Interval;
/// let k = KnotVector::clamped(6, 3, 0.0, 1.0)?;
/// let base = casteljau::surface::BSplineSurface::new(k.clone(), k, vec![0.0; 36])?;
/// let mut h = HierarchicalSurface::new(base);
/// let level = h.refine(Interval::new(0.25, 0.75)?, Interval::new(0.25, 0.75)?)?;
/// let (i, j) = h.editable(level)?[0];
/// h.set_offset(level, i, j, 1.0)?;
/// assert!(h.eval(0.5, 0.5) > 0.0); // the bump is inside the region
/// assert_eq!(h.eval(0.1, 0.9), 0.0); // and nothing moved outside it
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct HierarchicalSurface<V: Vector> {
    base: BSplineSurface<V>,
    overlays: Vec<Overlay<V>>,
}

/// The midpoints of the non-empty spans of `k` that meet `region`.
fn midpoints_meeting(k: &KnotVector, region: Interval) -> Vec<f64> {
    k.distinct()
        .windows(2)
        .filter(|w| w[1].0 > region.start() && w[0].0 < region.end())
        .map(|w| 0.5 * (w[0].0 + w[1].0))
        .collect()
}

/// The most halvings a new level makes to fit a basis function in its region.
const MAX_HALVINGS: usize = 12;

/// The most offsets a level holds (a region refined past this is refused
/// rather than allocated).
pub const MAX_LEVEL_POINTS: usize = 1 << 20;

impl<V: Vector> HierarchicalSurface<V> {
    /// The hierarchy of `base` alone (level 0 is the base surface).
    pub fn new(base: BSplineSurface<V>) -> Self {
        HierarchicalSurface {
            base,
            overlays: Vec::new(),
        }
    }

    /// The base surface.
    pub fn base(&self) -> &BSplineSurface<V> {
        &self.base
    }

    /// The overlays, level 1 first.
    pub fn overlays(&self) -> &[Overlay<V>] {
        &self.overlays
    }

    /// The number of levels, the base included.
    pub fn levels(&self) -> usize {
        1 + self.overlays.len()
    }

    /// The knots of level `level` (0: the base).
    fn knots_of(&self, level: usize) -> (&KnotVector, &KnotVector) {
        let s = if level == 0 {
            &self.base
        } else {
            &self.overlays[level - 1].detail
        };
        (s.knots_u(), s.knots_v())
    }

    /// Adds a level that refines the knots of the finest level over the
    /// region `ru × rv` and returns its number: every span that meets the
    /// region is halved, as many times as it takes (at least once, at most
    /// 12) for a basis function of the level to fit inside the region in
    /// both directions. Its offsets start at zero: the surface is unchanged.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] for a region outside the domain;
    /// [`Error::Degenerate`] for a region too small to hold a basis
    /// function of the refined knots.
    pub fn refine(&mut self, ru: Interval, rv: Interval) -> Result<usize> {
        self.refine_to(ru, rv, 1)
    }

    /// As [`HierarchicalSurface::refine`], halving the spans until at least
    /// `per_direction` basis functions of the level fit inside the region
    /// in each direction (`per_direction × per_direction` editable offsets
    /// or more; 1 is [`HierarchicalSurface::refine`]).
    ///
    /// # Errors
    /// As [`HierarchicalSurface::refine`]; [`Error::Degenerate`] also when
    /// 12 halvings do not make room for `per_direction` functions;
    /// [`Error::TooLarge`] when the level would hold more than
    /// [`MAX_LEVEL_POINTS`] offsets.
    pub fn refine_to(&mut self, ru: Interval, rv: Interval, per_direction: usize) -> Result<usize> {
        let (du, dv) = self.base.domain();
        for (r, d) in [(ru, du), (rv, dv)] {
            if r.start() < d.start() || r.end() > d.end() {
                return Err(Error::ParameterOutOfRange {
                    what: "hierarchical region (outside the domain)",
                    value: if r.start() < d.start() {
                        r.start()
                    } else {
                        r.end()
                    },
                });
            }
        }
        let level = self.levels();
        let (ku, kv) = self.knots_of(level - 1);
        let mut detail = BSplineSurface::new(
            ku.clone(),
            kv.clone(),
            alloc::vec![V::zero(); ku.control_count() * kv.control_count()],
        )?;
        for _ in 0..MAX_HALVINGS {
            let (nu, nv) = (
                midpoints_meeting(detail.knots_u(), ru),
                midpoints_meeting(detail.knots_v(), rv),
            );
            let (rows, cols) = (
                detail.knots_u().control_count() + nu.len(),
                detail.knots_v().control_count() + nv.len(),
            );
            if rows.saturating_mul(cols) > MAX_LEVEL_POINTS {
                return Err(Error::TooLarge {
                    what: "hierarchical level offsets",
                    requested: rows.saturating_mul(cols),
                });
            }
            detail = detail
                .refine(Direction::U, &nu)?
                .refine(Direction::V, &nv)?;
            self.overlays.push(Overlay {
                region: (ru, rv),
                detail: detail.clone(),
            });
            let free = self.editable(level)?;
            let count = |pick: fn(&(usize, usize)) -> usize| {
                free.iter()
                    .map(pick)
                    .collect::<alloc::collections::BTreeSet<_>>()
                    .len()
            };
            let fits = !free.is_empty()
                && count(|p| p.0) >= per_direction
                && count(|p| p.1) >= per_direction;
            if fits {
                return Ok(level);
            }
            self.overlays.pop();
        }
        Err(Error::Degenerate {
            what: "hierarchical region: too small for a basis function of the refined knots",
        })
    }

    /// The offsets of level `level ≥ 1` that can be edited: those whose
    /// basis functions have their support inside the level's region.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for level 0 or beyond the finest.
    pub fn editable(&self, level: usize) -> Result<Vec<(usize, usize)>> {
        let o = self.overlay(level)?;
        let (ru, rv) = o.region;
        let (ku, kv) = (o.detail.knots_u(), o.detail.knots_v());
        let inside = |k: &KnotVector, r: Interval, i: usize| {
            k.support(i)
                .is_ok_and(|s| s.start() >= r.start() && s.end() <= r.end())
        };
        let (rows, cols) = o.detail.shape();
        Ok((0..rows)
            .flat_map(|i| (0..cols).map(move |j| (i, j)))
            .filter(|&(i, j)| inside(ku, ru, i) && inside(kv, rv, j))
            .collect())
    }

    fn overlay(&self, level: usize) -> Result<&Overlay<V>> {
        level
            .checked_sub(1)
            .and_then(|k| self.overlays.get(k))
            .ok_or(Error::IndexOutOfRange {
                what: "hierarchical levels (overlays are 1 and up)",
                index: level,
                len: self.levels(),
            })
    }

    /// Sets offset `(i, j)` of level `level` (editing by level: only that
    /// level's region changes).
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a level or an offset that does not
    /// exist; [`Error::Degenerate`] for an offset that is not editable (its
    /// support leaves the region); [`Error::NonFinite`].
    pub fn set_offset(&mut self, level: usize, i: usize, j: usize, offset: V) -> Result<()> {
        check_finite("offset", &[offset])?;
        if !self.editable(level)?.contains(&(i, j)) {
            self.overlay(level)?.detail.point(i, j)?;
            return Err(Error::Degenerate {
                what: "hierarchical offset: its support leaves the level's region",
            });
        }
        self.overlays[level - 1].detail.set_point(i, j, offset)
    }

    /// Moves the base's control point `(i, j)`: the coarse shape, with the
    /// detail of the levels above carried along.
    ///
    /// # Errors
    /// As [`BSplineSurface::set_point`].
    pub fn set_base_point(&mut self, i: usize, j: usize, p: V) -> Result<()> {
        self.base.set_point(i, j, p)
    }

    /// The partial `(ku, kv)` of `F̃`: the base's plus every level's.
    pub fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        let mut acc = self.base.deriv(u, v, ku, kv);
        for o in &self.overlays {
            acc += o.detail.deriv(u, v, ku, kv);
        }
        acc
    }

    /// `F̃(u, v)`.
    pub fn eval(&self, u: f64, v: f64) -> V {
        self.deriv(u, v, 0, 0)
    }

    /// The single B-spline surface equal to the hierarchy, on the knots of
    /// the finest level (every level refined to them and summed).
    ///
    /// # Errors
    /// As [`BSplineSurface::refine`].
    pub fn flatten(&self) -> Result<BSplineSurface<V>> {
        self.up_to(self.levels() - 1)
    }

    /// The surface of levels `0..=level` summed on the knots of `level`:
    /// its control point `(i, j)` is where offset `(i, j)` of that level
    /// puts the surface's shape at that level (the coarser levels refined
    /// to its knots, plus the offset). Editing a level in those terms moves
    /// an offset by the displacement of its point.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] beyond the finest level; as
    /// [`BSplineSurface::refine`].
    pub fn up_to(&self, level: usize) -> Result<BSplineSurface<V>> {
        if level >= self.levels() {
            return Err(Error::IndexOutOfRange {
                what: "hierarchical levels",
                index: level,
                len: self.levels(),
            });
        }
        let (ku, kv) = self.knots_of(level);
        let (ku, kv) = (ku.clone(), kv.clone());
        let to_finest = |s: &BSplineSurface<V>| -> Result<BSplineSurface<V>> {
            let extra_u = super::ops::missing_knots(s.knots_u(), &ku);
            let extra_v = super::ops::missing_knots(s.knots_v(), &kv);
            s.refine(Direction::U, &extra_u)?
                .refine(Direction::V, &extra_v)
        };
        let mut net = to_finest(&self.base)?.net().to_vec();
        for o in &self.overlays[..level] {
            for (a, b) in net.iter_mut().zip(to_finest(&o.detail)?.net()) {
                *a += *b;
            }
        }
        BSplineSurface::new(ku, kv, net)
    }
}

impl<V: Vector> ParamSurface for HierarchicalSurface<V> {
    type Point = V;
    fn domain(&self) -> (Interval, Interval) {
        self.base.domain()
    }
    fn eval(&self, u: f64, v: f64) -> V {
        HierarchicalSurface::eval(self, u, v)
    }
}

impl<V: Vector> ParamSurfaceDeriv for HierarchicalSurface<V> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> V {
        HierarchicalSurface::deriv(self, u, v, ku, kv)
    }
}
