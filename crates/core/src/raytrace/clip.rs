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
//!   one hit;
//! - beyond the text, a box mapped one to one by its net (every difference
//!   of neighbours in `u` crosses every difference in `v` with one sign,
//!   so that it holds at most one zero) stops as soon as Newton's method
//!   from the zero of its corners' bilinear map converges to within the
//!   accuracy inside it; it is tried before every round of clipping (on at
//!   most 64 boxes a ray), and where it fails, clipping goes on (Newton's
//!   method after refinement, as in W. Martin et al., *Practical ray
//!   tracing of trimmed NURBS surfaces*, JGT 5(1), 2000). While a record
//!   is kept, it is not taken: the record shows the lecture's clipping to
//!   convergence, with the same hits.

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

/// A patch's control net read as homogeneous points, a polynomial patch's
/// with weight 1, so that tracing a polynomial patch copies nothing.
pub(crate) trait Homogeneous {
    /// The rows (in `u`) and columns (in `v`) of the net.
    fn shape(&self) -> (usize, usize);
    /// The point `i · cols + j`.
    fn at(&self, k: usize) -> DVec4;
    /// The unit normal's limit from inside at `(u, v)`, where `F_u × F_v`
    /// vanishes (a collapsed edge).
    fn limit_normal(&self, u: f64, v: f64) -> Option<DVec3>;
}

impl Homogeneous for BezierPatch<DVec4> {
    fn shape(&self) -> (usize, usize) {
        BezierPatch::shape(self)
    }
    #[inline]
    fn at(&self, k: usize) -> DVec4 {
        self.net()[k]
    }
    fn limit_normal(&self, u: f64, v: f64) -> Option<DVec3> {
        surface_normal(&Projected(self), u, v).ok()
    }
}

impl Homogeneous for BezierPatch<DVec3> {
    fn shape(&self) -> (usize, usize) {
        BezierPatch::shape(self)
    }
    #[inline]
    fn at(&self, k: usize) -> DVec4 {
        self.net()[k].extend(1.0)
    }
    fn limit_normal(&self, u: f64, v: f64) -> Option<DVec3> {
        surface_normal(self, u, v).ok()
    }
}

/// What the projection of a patch's net tells before any clipping.
pub(crate) struct Projection {
    /// The smallest weight of the net (at least the smallest normal).
    pub(crate) wmin: f64,
    /// The largest distance of a projected point from the origin.
    pub(crate) extent: f64,
    /// The bounding box of the projected points.
    lo: DVec2,
    hi: DVec2,
}

impl Projection {
    /// Whether the bounding box holds the origin, widened by `slack`.
    fn may_hold_origin(&self, slack: f64) -> bool {
        super::net::box_holds_origin(self.lo, self.hi, slack)
    }
}

/// The projection of the homogeneous net `h` onto the ray's planes into
/// the points of `net` (as many as the net has): `r_ij = ⟨n_1, P_ij⟩ + d_1
/// w_ij`, `s_ij` likewise; with the smallest weight, the extent and the
/// bounding box of the projection, found in the same pass.
///
/// # Errors
/// [`crate::Error::NonFinite`] where the projection overflows.
pub(crate) fn project<H: Homogeneous + ?Sized, P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    h: &H,
    ray: &Ray,
    net: &mut Net<P>,
) -> crate::Result<Projection> {
    let [(n1, d1), (n2, d2)] = ray.planes();
    let (rows, cols) = h.shape();
    let pts = &mut net.pts.as_mut()[..rows * cols];
    let (mut lo, mut hi) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
    let (mut wmin, mut squared, mut finite) = (f64::INFINITY, 0.0f64, true);
    for (k, q) in pts.iter_mut().enumerate() {
        let p = h.at(k);
        let x = p.truncate();
        *q = DVec2::new(n1.dot(x) + d1 * p.w, n2.dot(x) + d2 * p.w);
        finite &= q.is_finite();
        lo = lo.min(*q);
        hi = hi.max(*q);
        squared = squared.max(q.length_squared());
        wmin = wmin.min(p.w.abs());
    }
    if !finite {
        // which point: the error names it
        crate::vector::check_finite("projected control points", pts)?;
    }
    Ok(Projection {
        wmin: wmin.max(f64::MIN_POSITIVE),
        extent: super::net::extent_from_squared(squared, pts),
        lo,
        hi,
    })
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
    // the distances d_ij of the points to the line, found once for the
    // common sizes (on the fly beyond 64 points)
    let pts = p.points();
    let mut dist = [0.0f64; 64];
    for (x, q) in dist.iter_mut().zip(pts) {
        *x = l.perp_dot(*q);
    }
    let d = |a: usize, b: usize| {
        let i = match dir {
            Direction::U => a * other + b,
            Direction::V => b * k + a,
        };
        if pts.len() <= 64 {
            dist[i]
        } else {
            l.perp_dot(pts[i])
        }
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
/// unit square, polished by Newton's method: from the centres of the
/// boxes that converged to within `tol` of the origin (in the
/// projection's units, the homogeneous distance), and the zeros that
/// Newton's method found in boxes mapped one to one, each to `found`.
/// Records the steps into `record` when given.
pub(crate) fn candidates<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    p: &Net<P>,
    projection: &Projection,
    tol: f64,
    mut record: Option<&mut ClipRecord>,
    mut found: impl FnMut(DVec2),
) {
    let slack = 4.0 * f64::EPSILON * projection.extent;
    if !projection.may_hold_origin(slack + tol) {
        return; // the ray misses the control box: no copy of the net
    }
    // the boxes still to examine (the second halves of splits); the box
    // at hand is clipped in place
    let mut stack: Vec<(Net<P>, DomainBox)> = Vec::new();
    let centre = |b: &DomainBox| DVec2::new(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]));
    let (mut boxes, mut newton_tries) = (0, 0);
    let mut next = Some((p.clone(), [0.0, 1.0, 0.0, 1.0]));
    while let Some((mut q, mut b)) = next.take().or_else(|| stack.pop()) {
        loop {
            boxes += 1;
            if boxes > MAX_BOXES {
                if let Some(r) = record.as_deref_mut() {
                    r.capped = true;
                }
                // what is left: each box's centre, where it is near the ray
                if q.extent() <= crate::math::sqrt(tol) {
                    found(polish(p, centre(&b), slack).0);
                }
                break;
            }
            // Newton's method first, on a box that holds at most one zero
            // (not while recording: the record shows the lecture's
            // clipping to convergence), a bounded number of times a ray
            if record.is_none() && newton_tries < MAX_NEWTON_TRIES {
                newton_tries += 1;
                if let Some(uv) = newton_in_box(p, &q, &b, tol, slack) {
                    found(uv);
                    break;
                }
            }
            match clip_box(&mut q, &mut b, tol, slack, record.as_deref_mut()) {
                Clipped::Empty => break,
                Clipped::Converged => {
                    if let Some(r) = record.as_deref_mut() {
                        r.converged.push(b);
                    }
                    found(polish(p, centre(&b), slack).0);
                    break;
                }
                Clipped::Shrunk => continue,
                Clipped::Stalled => {}
            }
            // less than 20 % clipped in each direction: split the longer
            // side, go on with the first half and keep the second
            if let Some(r) = record.as_deref_mut() {
                r.splits.push(b);
            }
            let dir = if b[1] - b[0] >= b[3] - b[2] {
                Direction::U
            } else {
                Direction::V
            };
            let mut second = q.clone();
            q.restrict(dir, 0.0, 0.5);
            second.restrict(dir, 0.5, 1.0);
            let mut other = b;
            match dir {
                Direction::U => {
                    let m = 0.5 * (b[0] + b[1]);
                    (b[1], other[0]) = (m, m);
                }
                Direction::V => {
                    let m = 0.5 * (b[2] + b[3]);
                    (b[3], other[2]) = (m, m);
                }
            }
            stack.push((second, other));
        }
    }
}

/// The most boxes of one ray on which Newton's method is tried (where it
/// keeps failing, as near a grazing ray, clipping alone goes on).
const MAX_NEWTON_TRIES: usize = 64;

/// The zero of the projected net `p` in the box `b`, where `q` (the net
/// on `b`) maps the box one to one, so that it holds at most one zero,
/// and Newton's method from the zero of its corners' bilinear map (see
/// [`bilinear_zero`]) converges to a point of the box
/// within `tol` of the origin (polished down to `slack`, the rounding of
/// the net); `None` where any of that fails (clipping goes on).
fn newton_in_box<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    p: &Net<P>,
    q: &Net<P>,
    b: &DomainBox,
    tol: f64,
    slack: f64,
) -> Option<DVec2> {
    if !q.one_to_one() {
        return None;
    }
    let st = bilinear_zero(q);
    let start = DVec2::new(b[0] + st.x * (b[1] - b[0]), b[2] + st.y * (b[3] - b[2]));
    let (uv, r) = polish(p, start, slack);
    let inside = b[0] <= uv.x && uv.x <= b[1] && b[2] <= uv.y && uv.y <= b[3];
    (r <= tol && inside).then_some(uv)
}

/// The zero in the unit square of the bilinear map through the four
/// corners of the net `q`, by three steps of Newton's method from the
/// centre (the start of Newton's method on the net itself, which the
/// corners approximate to first order); the centre where the steps fail.
fn bilinear_zero<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(q: &Net<P>) -> DVec2 {
    let (n, m) = (q.rows - 1, q.cols - 1);
    let a = q.at(0, 0);
    let (e, f) = (q.at(n, 0) - a, q.at(0, m) - a);
    let g = q.at(n, m) - q.at(n, 0) - q.at(0, m) + a;
    let mut x = DVec2::splat(0.5);
    for _ in 0..3 {
        let value = a + e * x.x + f * x.y + g * (x.x * x.y);
        let (du, dv) = (e + g * x.y, f + g * x.x);
        let det = du.perp_dot(dv);
        if det == 0.0 || !det.is_finite() {
            return DVec2::splat(0.5);
        }
        let step = DVec2::new(value.perp_dot(dv), du.perp_dot(value)) / -det;
        x = (x + step).clamp(DVec2::ZERO, DVec2::ONE);
    }
    if x.is_finite() { x } else { DVec2::splat(0.5) }
}

/// What one round of clipping did to a box.
enum Clipped {
    /// The box holds no hit.
    Empty,
    /// The box converged: its centre is a candidate.
    Converged,
    /// The box shrank by more than a fifth: clip it again.
    Shrunk,
    /// The box shrank too little: split it.
    Stalled,
}

/// One round of clipping of the box `b` with the projected net `q`: in
/// `u`, then in `v`, restricting both in place.
fn clip_box<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    q: &mut Net<P>,
    b: &mut DomainBox,
    tol: f64,
    slack: f64,
    mut record: Option<&mut ClipRecord>,
) -> Clipped {
    if !q.may_hold_origin(slack + tol) {
        return Clipped::Empty;
    }
    let before = [b[1] - b[0], b[3] - b[2]];
    let mut ext = q.extent();
    for dir in [Direction::U, Direction::V] {
        if ext <= tol {
            break;
        }
        let l = line(q, dir);
        let s = tol + 8.0 * f64::EPSILON * ext;
        let range = match record.as_deref_mut() {
            Some(r) => {
                let mut diagram = Vec::new();
                let range = clip(q, dir, l, s, Some(&mut diagram));
                r.steps.push(ClipStep {
                    domain: *b,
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
            None => clip(q, dir, l, s, None),
        };
        let Some((lo, hi)) = range else {
            return Clipped::Empty;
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
            ext = q.extent();
        }
    }
    let size = [b[1] - b[0], b[3] - b[2]];
    if ext <= tol || size[0].max(size[1]) <= SMALL_BOX {
        return Clipped::Converged;
    }
    if size[0] * size[1] <= 0.64 * (before[0] * before[1]) {
        return Clipped::Shrunk;
    }
    // clipping stalls on a box the ray passes within a few times the
    // accuracy of: the rounding of its net, not another hit
    if ext <= STALLED * tol {
        return Clipped::Converged;
    }
    Clipped::Stalled
}

/// Newton's method on `(R, S)(u, v) = 0` from `start`, kept in the unit
/// square, until `(R, S)` stops shrinking or is within `floor` (the
/// rounding of the net) of the origin: the parameters, and the size of
/// `(R, S)` there.
pub(crate) fn polish<P: AsRef<[DVec2]> + AsMut<[DVec2]> + Clone>(
    p: &Net<P>,
    start: DVec2,
    floor: f64,
) -> (DVec2, f64) {
    let mut x = start;
    let (mut f, mut fu, mut fv) = p.eval_partials(x.x, x.y);
    for _ in 0..16 {
        if f.length() <= floor {
            break;
        }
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
/// at `(u, v)` (the point and first partials of the homogeneous net in one
/// pass of Bernstein sums, then the quotient rule); where they are
/// parallel (a collapsed edge), [`surface_normal`]'s limit from inside;
/// zero where the surface has no normal.
pub(crate) fn point_normal<H: Homogeneous + ?Sized>(h: &H, u: f64, v: f64) -> (DVec3, DVec3) {
    let (rows, cols) = h.shape();
    let (a, au, av) = super::net::partials(rows, cols, |k| h.at(k), u, v);
    let p = DVec3::project(a);
    let fu = (au.truncate() - p * au.w) / a.w;
    let fv = (av.truncate() - p * av.w) / a.w;
    let n = fu.cross(fv);
    if n.length() > 1e-10 * fu.length() * fv.length() {
        return (p, n.normalize());
    }
    (p, h.limit_normal(u, v).unwrap_or(DVec3::ZERO))
}
