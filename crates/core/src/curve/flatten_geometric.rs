//! Geometric flattening: few chords, placed by the curvature.
//!
//! A chord of length `L` across an arc of curvature `κ` stays within
//! `κL²/8` of it (the sagitta). Over a curve the chords within `tol` are
//! therefore fewest when each spans the same share of `∫ √κ ds`, and their
//! number is about `∫ √κ ds / √(8 tol)`. With `F′` and `F″` the derivatives
//! in any parameter, `√κ ds = √‖F″⊥‖ dt`, where `F″⊥` is the part of `F″`
//! normal to `F′`.
//!
//! Per Bézier piece the integral is taken by 2-point Gauss–Legendre rules
//! on 16 equal parts of the parameter, and the chords are placed at equal
//! shares of it (for `0.9 tol`, so that few fail their check). Then every
//! chord is checked, and halved (its halves checked again) where it fails:
//!
//! - on pieces of degree at most 3, the arc between two parameters is the
//!   cubic of its end points and end tangents, so its distance from the
//!   chord follows exactly from the tangents: the arc is within `tol` of
//!   the chord's segment when the cubic's inner Bézier points lie over the
//!   segment and its offset normal to it, `3s(1−s)((1−s)E_1 + sE_2)`, stays
//!   within `tol` (checked by two bounds, then by the roots of its
//!   derivative);
//! - on other pieces (higher degree, rational) the arc is cut out by de
//!   Casteljau and its control points must lie within `tol` of the chord
//!   (the arc lies in their convex hull, lecture Thm. 3.3.1, §5.1.1).
//!
//! So every point of the curve lies within `tol` of its chord, as with
//! [`crate::curve::flatten`] (Lemma 3.1, lecture §3.2.3), up to rounding;
//! that bound holds even in the parameter (`‖F(u) − L(u)‖ ≤ tol`) and
//! needs more chords, this one holds for the distance from the polyline.

use crate::curve::ParamCurveBezier;
use crate::curve::flatten::for_each_piece_chained;
use crate::curve::piece::BezierPiece;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::kernel::{
    bernstein_horner, power_cubic, power_cubic_deriv, power_cubic_deriv2, power_of_cubic,
};
use crate::vector::Vector;

/// The parts of a piece's parameter the curvature integral is taken on.
const PARTS: usize = 16;

/// The share of `tol` the chords are placed for: the integral's estimate
/// is slightly off where the curvature changes fast, and a chord placed
/// for `0.9 tol` rarely fails its check (a failing chord costs a point).
const TARGET: f64 = 0.9;

/// The deepest halving of a chord that fails its check.
const MAX_CHECK_DEPTH: usize = 24;

/// The most chords one piece may take.
const MAX_CHORDS: f64 = crate::curve::MAX_FLATTEN_CHORDS as f64;

/// Flattens `c` within `tol` by its curvature (see the module docs):
/// `emit(t, F(t))` for the start and the end of every chord.
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(0.0, 1.0), DVec2::new(1.0, 1.0), DVec2::X])?;
/// let few = c.flatten_geometric(1e-3)?;
/// let lemma = c.flatten(1e-3)?;
/// assert!(few.len() < lemma.len());
/// assert_eq!(few[0], DVec2::ZERO);
/// assert_eq!(*few.last().unwrap(), DVec2::X);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidTolerance`] for `tol ≤ 0` or non-finite;
/// [`Error::ToleranceTooSmall`] if a piece would need more than
/// [`MAX_FLATTEN_CHORDS`](crate::curve::MAX_FLATTEN_CHORDS) chords or a
/// chord more than 24 halvings.
pub fn flatten_geometric<C: ParamCurveBezier + ?Sized>(
    c: &C,
    tol: f64,
    emit: &mut dyn FnMut(f64, C::Point),
) -> Result<()> {
    for_each_piece_chained(c, tol, emit, &mut |piece, emit| {
        flatten_piece(&piece, tol, emit)
    })
}

/// A piece's point and first two derivatives in its local parameter: by
/// Horner's scheme in Bernstein form on the binomially scaled points of the
/// piece and of its hodographs (polynomial pieces up to degree 16), else by
/// de Casteljau and the Leibniz rule of [`BezierPiece::derivs_local`].
struct Evaluator<'p, 'a, V: Vector> {
    piece: &'p BezierPiece<'a, V>,
    /// `C(n, i) b_i`, then `C(n−1, i) n Δb_i`, then `C(n−2, i) n(n−1) Δ²b_i`.
    scaled: [[V; 17]; 3],
    /// The degree for the Horner path (0: use the piece's own methods).
    n: usize,
    /// A cubic's power form (Estrin's scheme: half the operations).
    power: [V; 4],
}

impl<'p, 'a, V: Vector> Evaluator<'p, 'a, V> {
    fn new(piece: &'p BezierPiece<'a, V>) -> Self {
        let p = piece.weighted_points();
        let n = p.len() - 1;
        let mut e = Evaluator {
            piece,
            scaled: [[V::zero(); 17]; 3],
            n: 0,
            power: [V::zero(); 4],
        };
        if piece.weights().is_some() || !(2..=16).contains(&n) {
            return e;
        }
        let mut diff = [V::zero(); 17];
        diff[..=n].copy_from_slice(p);
        let mut factor = 1.0;
        for (k, level) in e.scaled.iter_mut().enumerate() {
            let m = n - k;
            for i in 0..=m {
                level[i] = diff[i] * (factor * crate::poly::binomial(m, i));
            }
            for i in 0..m {
                diff[i] = diff[i + 1] - diff[i];
            }
            factor *= m as f64;
        }
        // Coordinates near f64::MAX overflow the scaling: use the piece's own methods.
        if e.scaled.iter().flatten().all(|v| v.is_finite_vec()) {
            e.n = n;
            if n == 3 {
                e.power = power_of_cubic([p[0], p[1], p[2], p[3]]);
            }
        }
        e
    }

    #[inline(always)]
    fn point(&self, x: f64) -> V {
        match self.n {
            0 => self.piece.eval_local(x),
            3 => power_cubic(self.power, x),
            n => bernstein_horner(&self.scaled[0][..=n], x),
        }
    }

    /// Whether the piece is a polynomial of degree at most 3, so that its
    /// arcs are the cubics of their ends and end tangents.
    #[inline(always)]
    fn exact_hermite(&self) -> bool {
        self.piece.weights().is_none() && self.piece.degree() <= 3
    }

    /// `F′(x)` in the local parameter `x`.
    #[inline(always)]
    fn tangent(&self, x: f64) -> V {
        match self.n {
            0 => self.derivatives(x).0,
            3 => power_cubic_deriv(self.power, x),
            n => bernstein_horner(&self.scaled[1][..n], x),
        }
    }

    /// `(F′(x), F″(x))` in the local parameter `x`.
    #[inline]
    fn derivatives(&self, x: f64) -> (V, V) {
        let n = self.n;
        if n == 3 {
            return (
                power_cubic_deriv(self.power, x),
                power_cubic_deriv2(self.power, x),
            );
        }
        if n >= 2 {
            return (
                bernstein_horner(&self.scaled[1][..n], x),
                bernstein_horner(&self.scaled[2][..n - 1], x),
            );
        }
        if self.piece.degree() == 0 {
            return (V::zero(), V::zero());
        }
        // global-parameter derivatives times the piece's length: local ones
        let h = self.piece.domain().len();
        let mut out = [V::zero(); 3];
        self.piece.derivs_local(x, &mut out);
        (out[1] * h, out[2] * (h * h))
    }
}

/// `√‖F″⊥‖`: the density of the chords (per unit of the parameter).
fn density<V: Vector>(d1: V, d2: V) -> f64 {
    let a2 = d1.norm_squared();
    let normal2 = if a2 > 0.0 {
        let s = d2.dot(d1);
        (d2.norm_squared() - s * s / a2).max(0.0)
    } else {
        d2.norm_squared() // a cusp: the whole second derivative turns
    };
    let r = crate::math::sqrt(crate::math::sqrt(normal2));
    if r.is_finite() { r } else { 0.0 }
}

/// One piece, start point excluded.
fn flatten_piece<V: Vector>(
    piece: &BezierPiece<'_, V>,
    tol: f64,
    emit: &mut dyn FnMut(f64, V),
) -> Result<()> {
    if piece.degree() <= 1 && piece.weights().is_none() {
        // a segment (or a point) is its own chord
        emit(piece.domain().end(), piece.point(piece.degree()));
        return Ok(());
    }
    let e = Evaluator::new(piece);
    if e.n == 3 {
        // the common case, monomorphized: everything from the power form
        let c = e.power;
        let placement = place(|x| (power_cubic_deriv(c, x), power_cubic_deriv2(c, x)), tol)?;
        let at = |x: f64| (power_cubic(c, x), power_cubic_deriv(c, x));
        chord_loop(&e, &placement, at, tol, emit)
    } else {
        let placement = place(|x| e.derivatives(x), tol)?;
        chord_loop(&e, &placement, |x| (e.point(x), e.tangent(x)), tol, emit)
    }
}

/// The chords' placement from the curvature integral of a piece whose local
/// first and second derivatives `derivs` gives.
#[inline(always)]
fn place<V: Vector>(derivs: impl Fn(f64) -> (V, V), tol: f64) -> Result<Placement> {
    // 2-point Gauss–Legendre on each part: nodes 1/2 ∓ 1/(2√3), weights 1/2.
    const G: f64 = 0.288_675_134_594_812_9; // 1/(2√3)
    let mut cum = [0.0f64; PARTS + 1];
    let w = 1.0 / PARTS as f64;
    for m in 0..PARTS {
        let a = m as f64 * w;
        let node = |x: f64| {
            let (d1, d2) = derivs(a + x * w);
            density(d1, d2)
        };
        let part = 0.5 * (node(0.5 - G) + node(0.5 + G)) * w;
        cum[m + 1] = cum[m] + part;
    }
    let total = cum[PARTS];
    let mut inv_part = [0.0f64; PARTS];
    for (i, v) in inv_part.iter_mut().enumerate() {
        let part = cum[i + 1] - cum[i];
        *v = if part > 0.0 { 1.0 / part } else { 0.0 };
    }
    let chords = crate::math::ceil(total / crate::math::sqrt(8.0 * TARGET * tol)).max(1.0);
    if chords.is_nan() || chords > MAX_CHORDS {
        return Err(Error::ToleranceTooSmall { value: tol });
    }
    let chords = chords as usize;
    Ok(Placement {
        cum,
        inv_part,
        step: total / chords as f64,
        chords,
    })
}

/// Where the chords go: at equal shares `step` of the cumulated integral
/// `cum` (over the parts of the parameter, with their reciprocals).
struct Placement {
    cum: [f64; PARTS + 1],
    inv_part: [f64; PARTS],
    step: f64,
    chords: usize,
}

/// Places, checks and emits the chords of one piece; `at(x)` gives the
/// point and the tangent at the local parameter `x`.
#[inline(always)]
fn chord_loop<V: Vector>(
    e: &Evaluator<'_, '_, V>,
    pl: &Placement,
    at: impl Fn(f64) -> (V, V),
    tol: f64,
    emit: &mut dyn FnMut(f64, V),
) -> Result<()> {
    let piece = e.piece;
    let iv = piece.domain();
    let exact = e.exact_hermite();
    let w = 1.0 / PARTS as f64;
    let knot = |x: f64, p: V| Knot { x, p, t: at(x).1 };
    let mut a = knot(0.0, piece.point(0));
    let mut ready = Ready::new();
    let mut m = 0;
    for k in 1..=pl.chords {
        let b = if k == pl.chords {
            knot(1.0, piece.point(piece.degree()))
        } else {
            let c = pl.step * k as f64;
            while m + 1 < PARTS && pl.cum[m + 1] < c {
                m += 1;
            }
            let f = ((c - pl.cum[m]) * pl.inv_part[m]).clamp(0.0, 1.0);
            let x = (m as f64 + f) * w;
            let (p, t) = at(x);
            Knot { x, p, t }
        };
        let ok = if exact {
            hermite_within(&a, &b, tol)
        } else {
            arc_within(e, &a, &b, tol)
        };
        if ok {
            if ready.len() == BATCH {
                ready.flush(emit);
            }
            ready.push(iv.global(b.x), b.p);
        } else {
            ready.flush(emit);
            halve_chord(e, tol, a, b, 0, iv, emit)?;
        }
        a = b;
    }
    ready.flush(emit);
    Ok(())
}

/// The chord ends waiting for the emitter: handed over in batches, so that
/// the chord loop makes no call (a call would spill its registers).
const BATCH: usize = 32;

struct Ready<V: Vector> {
    items: [(f64, V); BATCH],
    len: usize,
}

impl<V: Vector> Ready<V> {
    fn new() -> Self {
        Ready {
            items: [(0.0, V::zero()); BATCH],
            len: 0,
        }
    }

    fn len(&self) -> usize {
        self.len
    }

    #[inline(always)]
    fn push(&mut self, t: f64, p: V) {
        self.items[self.len] = (t, p);
        self.len += 1;
    }

    #[inline(never)]
    fn flush(&mut self, emit: &mut dyn FnMut(f64, V)) {
        for &(t, p) in &self.items[..self.len] {
            emit(t, p);
        }
        self.len = 0;
    }
}

/// A chord's end: its local parameter, point and tangent.
#[derive(Clone, Copy)]
struct Knot<V: Vector> {
    x: f64,
    p: V,
    t: V,
}

impl<V: Vector> Knot<V> {
    #[inline(always)]
    fn at(e: &Evaluator<'_, '_, V>, x: f64, p: V) -> Self {
        Knot {
            x,
            p,
            t: e.tangent(x),
        }
    }
}

/// The deviation from the chord line of the cubic through the chord's ends
/// with its end tangents (the arc itself for pieces up to degree 3).
///
/// With `D = p_b − p_a` and `h = x_b − x_a`, that cubic's inner Bézier
/// points are `p_a + h t_a/3` and `p_b − h t_b/3`, and its offset from the
/// chord is `3s(1−s)((1−s)E_1 + s E_2)` with `E_1`, `E_2` their offsets
/// normal to `D`. Along `E_1` the offset is the cubic `g(s)` with
/// `g′ = 0` at the roots of `3(s_1 − s_2)s² + (2s_2 − 4s_1)s + s_1`
/// (`s_1 = ‖E_1‖`, `s_2` the component of `E_2` along `E_1`); the rest of
/// `E_2`, normal to both, adds at most `4/9` of its length (zero in the plane).
fn chord_deviation<V: Vector>(a: &Knot<V>, b: &Knot<V>) -> f64 {
    let h = b.x - a.x;
    let d = b.p - a.p;
    let dd = d.norm_squared();
    let normal = |v: V| if dd > 0.0 { v - d * (v.dot(d) / dd) } else { v };
    let e1 = normal(a.t * (h / 3.0));
    let e2 = normal(b.t * (-h / 3.0));
    let l1 = e1.norm();
    let (s1, rest) = if l1 > 0.0 {
        let s2 = e2.dot(e1) / l1;
        (l1, (s2, (e2 - e1 * (s2 / l1)).norm()))
    } else {
        (0.0, (e2.norm(), 0.0))
    };
    let (s2, rest) = rest;
    let g = |s: f64| (3.0 * s * (1.0 - s) * ((1.0 - s) * s1 + s * s2)).abs();
    // the roots in (0, 1) of g′/3 = qa s² + qb s + qc
    let (qa, qb, qc) = (3.0 * (s1 - s2), 2.0 * s2 - 4.0 * s1, s1);
    let mut best = g(0.5);
    if qa.abs() > 1e-12 * (qb.abs() + qc.abs()) {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let r = crate::math::sqrt(disc);
            for s in [(-qb + r) / (2.0 * qa), (-qb - r) / (2.0 * qa)] {
                if s > 0.0 && s < 1.0 {
                    best = best.max(g(s));
                }
            }
        }
    } else if qb != 0.0 {
        let s = -qc / qb;
        if s > 0.0 && s < 1.0 {
            best = best.max(g(s));
        }
    }
    let dev = best + 4.0 / 9.0 * rest;
    if dev.is_nan() { f64::INFINITY } else { dev }
}

/// Emits the halves of a chord that failed its check, each checked again
/// and halved again where it fails.
#[cold]
fn halve_chord<V: Vector>(
    e: &Evaluator<'_, '_, V>,
    tol: f64,
    a: Knot<V>,
    b: Knot<V>,
    depth: usize,
    iv: Interval,
    emit: &mut dyn FnMut(f64, V),
) -> Result<()> {
    if depth >= MAX_CHECK_DEPTH {
        return Err(Error::ToleranceTooSmall { value: tol });
    }
    let x = 0.5 * (a.x + b.x);
    let m = Knot::at(e, x, e.point(x));
    if !m.p.is_finite_vec() {
        return Err(Error::ToleranceTooSmall { value: tol });
    }
    for (a, b) in [(a, m), (m, b)] {
        if within(e, &a, &b, tol) {
            emit(iv.global(b.x), b.p);
        } else {
            halve_chord(e, tol, a, b, depth + 1, iv, emit)?;
        }
    }
    Ok(())
}

/// Whether the chord `[a, b]` stays within `tol` of its arc
/// ([`chord_deviation`]), first by two bounds that need no root: that of the
/// cubic's control polygon, `3/4 max(‖E_1‖, ‖E_2‖)` (neither a square root
/// nor a division; exact for symmetric arcs), then one that follows the
/// arc's asymmetry.
#[inline(always)]
fn within<V: Vector>(e: &Evaluator<'_, '_, V>, a: &Knot<V>, b: &Knot<V>, tol: f64) -> bool {
    if e.exact_hermite() {
        hermite_within(a, b, tol)
    } else {
        arc_within(e, a, b, tol)
    }
}

/// [`within`] for pieces of degree at most 3.
#[inline(always)]
fn hermite_within<V: Vector>(a: &Knot<V>, b: &Knot<V>, tol: f64) -> bool {
    let h = b.x - a.x;
    let d = b.p - a.p;
    let dd = d.norm_squared();
    let third = h * (1.0 / 3.0);
    let (t1, t2) = (a.t * third, b.t * third);
    // The inner Bézier points must lie over the chord (their feet on the
    // segment): then so does the arc, and its distance from the segment is
    // that from the line.
    let (f1, f2) = (t1.dot(d), t2.dot(d));
    if !(f1 >= 0.0 && f1 <= dd && f2 >= 0.0 && f2 <= dd) {
        return false;
    }
    // ‖d‖ times the offsets' lengths ‖E_i‖ normal to d, squared: in the
    // plane by cross products, else ‖dd v − d (v·d)‖²/dd.
    let (q1, q2) = if V::DIM == 2 {
        let cross = |v: V| v.coord(0) * d.coord(1) - v.coord(1) * d.coord(0);
        let (c1, c2) = (cross(t1), cross(t2));
        (c1 * c1, c2 * c2)
    } else {
        let normal = |v: V| (v * dd - d * v.dot(d)).norm_squared() / dd;
        (normal(t1), normal(t2))
    };
    let limit2 = tol * tol * dd;
    if (if q1 > q2 { q1 } else { q2 }) * (9.0 / 16.0) <= limit2 {
        return true;
    }
    // With l = ‖E‖: |(1−s)E_1 + sE_2| ≤ m + (s − ½)(l_2 − l_1), m = (l_1 + l_2)/2,
    // and 3s(1−s) ≤ 3/4, |3s(1−s)(s − ½)| ≤ 1/(4√3).
    let (l1, l2) = (crate::math::sqrt(q1), crate::math::sqrt(q2));
    let limit = crate::math::sqrt(limit2);
    if 0.375 * (l1 + l2) + 0.144_337_567_297_406_4 * (l1 - l2).abs() <= limit {
        return true;
    }
    chord_deviation(a, b) <= tol
}

/// For pieces whose arcs are not cubics (higher degrees, rational pieces):
/// whether the control points of the arc, cut out of the piece by de
/// Casteljau, lie within `tol` of the chord (then the arc does: it lies in
/// their convex hull, lecture Thm. 3.3.1, §5.1.1).
#[cold]
fn arc_within<V: Vector>(e: &Evaluator<'_, '_, V>, a: &Knot<V>, b: &Knot<V>, tol: f64) -> bool {
    let upto = if b.x < 1.0 {
        e.piece.split(b.x).0
    } else {
        e.piece.clone().into_owned()
    };
    let arc = if a.x > 0.0 {
        upto.split(a.x / b.x).1
    } else {
        upto
    };
    arc.chord_deviation() <= tol
}
