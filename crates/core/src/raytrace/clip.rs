//! Bézier clipping of a ray against a rational tensor-product Bézier
//! patch (lecture ch. 8; T. Nishita, T. W. Sederberg and M. Kakimoto, *Ray
//! tracing trimmed rational surface patches*, SIGGRAPH 1990), steps 2 to
//! 7, with the inventory's corrections:
//!
//! - the patch's homogeneous net projected onto the ray's two planes gives
//!   a non-rational 2D patch `(R, S)` whose zeros are the hits (step 2);
//! - clipping in `u` measures the signed distances `d_ij` of the projected
//!   points to the line `L_u` through the origin *along the `v` edges*
//!   (the average of `P_{i,m} − P_{i,0}`), so that `D(u, v) = Σ d_ij B_i
//!   B_j` varies with `u`; `L_v` likewise along the `u` edges (step 3, the
//!   text's formula and words disagree);
//! - the convex hull of the points `(i/n, d_ij)` cut by the axis bounds
//!   the `u` where `D` can vanish (steps 4 to 6), and the patch is
//!   restricted to it by de Casteljau subdivision (step 7);
//! - `u` and `v` alternate; where a pair of clips removes less than 20 %
//!   of the box, it is split in half along its longer side and both halves
//!   are clipped (several hits);
//! - a box stops when its projected net lies within the accuracy of the
//!   ray (or within 16 times it where clipping stalls), when it is smaller
//!   than 2.5e-7 in both parameters, or at a cap on the boxes examined, its
//!   centre then a candidate; every candidate is polished by Newton's
//!   method on `(R, S) = 0`, and candidates within 1e-6 of each other are
//!   one hit.

use alloc::vec::Vec;
use glam::{DVec2, DVec3, DVec4};

use super::Ray;
use super::net::Net;
use crate::curve::bezier::convex_hull;
use crate::curve::intersect::clip::nonnegative_range;
use crate::interval::Interval;
use crate::surface::rational::rational_partials;
use crate::surface::{BezierPatch, Direction, ParamSurface, ParamSurfaceDeriv, surface_normal};
use crate::vector::Projective;

/// The most boxes one ray examines in one patch.
pub const MAX_BOXES: usize = 4096;

/// A box whose clipping stalls within this many times the accuracy of the
/// ray has converged.
const STALLED: f64 = 16.0;

/// A box this small in both parameters has converged: its centre is close
/// enough for Newton's method, and hits closer than this are one (near a
/// grazing ray, the boxes within the accuracy of it would otherwise tile
/// a thin strip along the ray's shadow by the million).
pub(crate) const SMALL_BOX: f64 = 2.5e-7;

/// A box of the patch's domain, `[u0, u1] × [v0, v1]`.
pub type DomainBox = [f64; 4];

/// One clipping step, for display (lecture Figs. 8.2 to 8.5).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ClipStep {
    /// The box of the domain before the step.
    pub domain: DomainBox,
    /// The direction clipped.
    pub direction: Direction,
    /// The projected net `(r_ij, s_ij)`, row `i` (in `u`) by row.
    pub net: Vec<DVec2>,
    /// Its rows and columns.
    pub shape: (usize, usize),
    /// The direction of the line `L_u` or `L_v` (unit).
    pub line: DVec2,
    /// The points `(i/n, d_ij)` (or `(j/m, d_ij)`) of the diagram.
    pub diagram: Vec<DVec2>,
    /// Their convex hull, counter-clockwise.
    pub hull: Vec<DVec2>,
    /// The part of `[0, 1]` where the hull meets the axis, `None`: the
    /// box holds no hit.
    pub interval: Option<(f64, f64)>,
}

/// What the clipping did: every step, the splits, the boxes that
/// converged.
#[derive(Clone, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ClipRecord {
    /// The steps, in order.
    pub steps: Vec<ClipStep>,
    /// The boxes split in two.
    pub splits: Vec<DomainBox>,
    /// The boxes that converged (each gave a candidate).
    pub converged: Vec<DomainBox>,
    /// Whether the cap on the boxes was reached.
    pub capped: bool,
}

/// The projection of the homogeneous net `h` onto the ray's planes into
/// `pts` (as many as the net has): `r_ij = ⟨n_1, P_ij⟩ + d_1 w_ij`, `s_ij`
/// likewise.
///
/// # Errors
/// [`crate::Error::NonFinite`] where the projection overflows.
pub(crate) fn project(h: &BezierPatch<DVec4>, ray: &Ray, pts: &mut [DVec2]) -> crate::Result<()> {
    let [(n1, d1), (n2, d2)] = ray.planes();
    for (q, p) in pts.iter_mut().zip(h.net()) {
        let x = p.truncate();
        *q = DVec2::new(n1.dot(x) + d1 * p.w, n2.dot(x) + d2 * p.w);
    }
    crate::vector::check_finite("projected control points", &pts[..h.net().len()])
}

/// The direction of the clipping line for `dir`: along the edges of the
/// other parameter (see the module docs), or, where they vanish, across
/// the edges of `dir`; the `r` axis for a net that is a point.
fn line<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(p: &Net<P>, dir: Direction) -> DVec2 {
    let (n, m) = (p.rows - 1, p.cols - 1);
    let along_v = (p.at(0, m) - p.at(0, 0)) + (p.at(n, m) - p.at(n, 0));
    let along_u = (p.at(n, 0) - p.at(0, 0)) + (p.at(n, m) - p.at(0, m));
    let (first, second) = match dir {
        Direction::U => (along_v, along_u.perp()),
        Direction::V => (along_u, along_v.perp()),
    };
    first
        .try_normalize()
        .or_else(|| second.try_normalize())
        .unwrap_or(DVec2::X)
}

/// The local range of `dir` where `D` can come within `slack` of zero,
/// and, when `diagram` is given, the points of the diagram into it.
fn clip<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    p: &Net<P>,
    dir: Direction,
    l: DVec2,
    slack: f64,
    diagram: Option<&mut Vec<DVec2>>,
) -> Option<(f64, f64)> {
    let (k, other) = match dir {
        Direction::U => (p.rows, p.cols),
        Direction::V => (p.cols, p.rows),
    };
    let d = |a: usize, b: usize| {
        let q = match dir {
            Direction::U => p.at(a, b),
            Direction::V => p.at(b, a),
        };
        l.perp_dot(q)
    };
    let deg = k - 1;
    // the column maxima and minima, widened by the slack
    let (mut hi, mut lo) = ([f64::NEG_INFINITY; 16], [f64::INFINITY; 16]);
    for a in 0..k.min(16) {
        for b in 0..other {
            let x = d(a, b);
            hi[a] = hi[a].max(x);
            lo[a] = lo[a].min(x);
        }
        hi[a] += slack;
        lo[a] -= slack;
    }
    if let Some(out) = diagram {
        for a in 0..k {
            let x = if deg == 0 { 0.0 } else { a as f64 / deg as f64 };
            out.extend((0..other).map(|b| DVec2::new(x, d(a, b))));
        }
    }
    if deg == 0 {
        return (lo[0] <= 0.0 && hi[0] >= 0.0).then_some((0.0, 1.0));
    }
    if k > 16 {
        return Some((0.0, 1.0)); // no bound for degrees beyond 15
    }
    nonnegative_range(deg, |a| hi[a])
        .zip(nonnegative_range(deg, |a| -lo[a]))
        .map(|(a, b)| (a.0.max(b.0), a.1.min(b.1)))
        .filter(|(a, b)| a <= b)
}

/// The candidate parameters of the zeros of the projected net `p` on the
/// unit square: the centres of the boxes that converged to within `tol`
/// of the origin (in the projection's units, the homogeneous distance).
/// Records the steps into `record` when given.
pub(crate) fn candidates<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    p: &Net<P>,
    tol: f64,
    mut record: Option<&mut ClipRecord>,
) -> Vec<DVec2> {
    let slack = 4.0 * f64::EPSILON * p.extent();
    let mut out = Vec::new();
    let mut stack: Vec<(Net<P>, DomainBox)> = Vec::with_capacity(8);
    stack.push((p.clone(), [0.0, 1.0, 0.0, 1.0]));
    let centre = |b: &DomainBox| DVec2::new(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]));
    let mut boxes = 0;
    while let Some((mut q, mut b)) = stack.pop() {
        boxes += 1;
        if boxes > MAX_BOXES {
            if let Some(r) = record.as_deref_mut() {
                r.capped = true;
            }
            // what is left: each box's centre, where it is near the ray
            if q.extent() <= crate::math::sqrt(tol) {
                out.push(centre(&b));
            }
            continue;
        }
        if !q.may_hold_origin(slack + tol) {
            continue;
        }
        let before = [b[1] - b[0], b[3] - b[2]];
        let mut empty = false;
        for dir in [Direction::U, Direction::V] {
            let ext = q.extent();
            if ext <= tol {
                break;
            }
            let l = line(&q, dir);
            let s = tol + 8.0 * f64::EPSILON * ext;
            let range = match record.as_deref_mut() {
                Some(r) => {
                    let mut diagram = Vec::new();
                    let range = clip(&q, dir, l, s, Some(&mut diagram));
                    r.steps.push(ClipStep {
                        domain: b,
                        direction: dir,
                        net: q.points().to_vec(),
                        shape: (q.rows, q.cols),
                        line: l,
                        hull: convex_hull(&diagram),
                        diagram,
                        interval: range,
                    });
                    range
                }
                None => clip(&q, dir, l, s, None),
            };
            let Some((lo, hi)) = range else {
                empty = true;
                break;
            };
            // keep a hair of slack so that a hit on the cut is not lost
            let pad = 1e-12;
            let (lo, hi) = ((lo - pad).max(0.0), (hi + pad).min(1.0));
            if lo > 0.0 || hi < 1.0 {
                q.restrict(dir, lo, hi);
                let (a, c) = match dir {
                    Direction::U => (0, 1),
                    Direction::V => (2, 3),
                };
                let w = b[c] - b[a];
                (b[a], b[c]) = (b[a] + lo * w, b[a] + hi * w);
            }
        }
        if empty {
            continue;
        }
        let size = [b[1] - b[0], b[3] - b[2]];
        if q.extent() <= tol || size[0].max(size[1]) <= SMALL_BOX {
            if let Some(r) = record.as_deref_mut() {
                r.converged.push(b);
            }
            out.push(centre(&b));
            continue;
        }
        let shrunk = (size[0] * size[1]) <= 0.64 * (before[0] * before[1]);
        if shrunk {
            stack.push((q, b));
            continue;
        }
        // clipping stalls on a box the ray passes within a few times the
        // accuracy of: the rounding of its net, not another hit
        if q.extent() <= STALLED * tol {
            if let Some(r) = record.as_deref_mut() {
                r.converged.push(b);
            }
            out.push(centre(&b));
            continue;
        }
        // less than 20 % clipped in each direction: split the longer side
        if let Some(r) = record.as_deref_mut() {
            r.splits.push(b);
        }
        let dir = if size[0] >= size[1] {
            Direction::U
        } else {
            Direction::V
        };
        let (x, y) = q.halves(dir);
        let (bx, by) = match dir {
            Direction::U => {
                let m = 0.5 * (b[0] + b[1]);
                ([b[0], m, b[2], b[3]], [m, b[1], b[2], b[3]])
            }
            Direction::V => {
                let m = 0.5 * (b[2] + b[3]);
                ([b[0], b[1], b[2], m], [b[0], b[1], m, b[3]])
            }
        };
        stack.push((y, by));
        stack.push((x, bx));
    }
    out
}

/// Newton's method on `(R, S)(u, v) = 0` from `start`, kept in the unit
/// square: the parameters, and the size of `(R, S)` there.
pub(crate) fn polish<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    p: &Net<P>,
    start: DVec2,
) -> (DVec2, f64) {
    let mut x = start;
    let (mut f, mut fu, mut fv) = p.eval_partials(x.x, x.y);
    for _ in 0..16 {
        let det = fu.perp_dot(fv);
        if det == 0.0 || !det.is_finite() {
            break;
        }
        // solve [fu fv] δ = −f
        let delta = DVec2::new(f.perp_dot(fv), fu.perp_dot(f)) / -det;
        let next = (x + delta).clamp(DVec2::ZERO, DVec2::ONE);
        let (g, gu, gv) = p.eval_partials(next.x, next.y);
        if g.length() >= f.length() {
            break;
        }
        (x, f, fu, fv) = (next, g, gu, gv);
        if delta.length() <= 1e-16 {
            break;
        }
    }
    (x, f.length())
}

/// A homogeneous patch as the rational surface it projects to, for the
/// surface machinery (its partials by the shared quotient rule).
struct Projected<'a>(&'a BezierPatch<DVec4>);

impl ParamSurface for Projected<'_> {
    type Point = DVec3;
    fn domain(&self) -> (Interval, Interval) {
        (Interval::UNIT, Interval::UNIT)
    }
    fn eval(&self, u: f64, v: f64) -> DVec3 {
        DVec3::project(self.0.eval(u, v))
    }
}

impl ParamSurfaceDeriv for Projected<'_> {
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> DVec3 {
        // the normal needs partials up to order 2 in each parameter
        let Some(n) = crate::surface::traits::partials_len(ku, kv) else {
            return DVec3::NAN;
        };
        let mut out = [DVec3::ZERO; 9];
        match out
            .get_mut(..n)
            .map(|o| rational_partials(self.0, u, v, ku, kv, o))
        {
            Some(Ok(())) => out[n - 1],
            _ => DVec3::NAN,
        }
    }
}

/// The point and the unit normal `F_u × F_v` of the homogeneous patch `h`
/// at `(u, v)` (first partials by the quotient rule); where they are
/// parallel (a collapsed edge), [`surface_normal`]'s limit from inside;
/// zero where the surface has no normal.
pub(crate) fn point_normal(h: &BezierPatch<DVec4>, u: f64, v: f64) -> (DVec3, DVec3) {
    let a = h.eval(u, v);
    let (au, av) = (h.deriv(u, v, 1, 0), h.deriv(u, v, 0, 1));
    let p = DVec3::project(a);
    let fu = (au.truncate() - p * au.w) / a.w;
    let fv = (av.truncate() - p * av.w) / a.w;
    let n = fu.cross(fv);
    if n.length() > 1e-10 * fu.length() * fv.length() {
        return (p, n.normalize());
    }
    (
        p,
        surface_normal(&Projected(h), u, v).unwrap_or(DVec3::ZERO),
    )
}
