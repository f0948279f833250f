//! Adaptive flattening of every curve type, written once over its Bézier
//! pieces ([`crate::curve::ParamCurveFlatten`]).
//!
//! Polynomial pieces follow lecture §3.2.3 (Algorithm 3.3, L882-L893):
//! Lemma 3.1's bound `n(n−1)/8 · max‖Δ²b_i‖ ≤ tol` on every chord's piece,
//! so that every chord is within `tol` of the curve even in the parameter
//! (`‖F(u) − L(u)‖ ≤ tol`). A piece is halved while its halves need fewer
//! equal steps together than it does alone, and otherwise cut into
//! `⌈√(bound/tol)⌉` equal steps (a step of `1/N` divides the bound by `N²`),
//! so the counts are not rounded up to powers of two. The halving depth is
//! at most `⌈log_4(bound/tol)⌉`, and one scratch buffer serves it all.
//! Rational pieces are split until their projected control points lie
//! within `tol` of the chord: with positive weights the
//! piece lies in their convex hull (lecture §5.1.1), so within `tol` of the
//! chord segment; pieces whose weights are not all positive are split
//! until they are.

use alloc::vec::Vec;

use crate::curve::ParamCurveBezier;
use crate::curve::bezier::flatness_bound_of as flatness_bound;
use crate::curve::piece::BezierPiece;
use crate::error::{Error, Result};
use crate::vector::Vector;

/// The deepest recursion adaptive flattening accepts: `bound/tol ≤ 4^22`,
/// so that a piece takes at most
/// [`MAX_FLATTEN_CHORDS`](crate::curve::MAX_FLATTEN_CHORDS) equal steps.
pub(crate) const MAX_FLATTEN_DEPTH: usize = 22;

/// The deepest split of a rational piece (its weights may need a few
/// levels to turn positive before the tolerance is approached).
const MAX_RATIONAL_DEPTH: usize = MAX_FLATTEN_DEPTH + 8;

/// Flattens `c` within `tol` (see the module docs): `emit(t, F(t))` for
/// the start and the end of every chord.
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(0.0, 1.0), DVec2::new(1.0, 1.0), DVec2::X])?;
/// let mut n = 0;
/// c.flatten_with(1e-3, &mut |_, _| n += 1)?;
/// assert!(n > 2);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidTolerance`] for `tol ≤ 0` or non-finite;
/// [`Error::ToleranceTooSmall`] if a piece needs more than 22 halvings
/// (`bound/tol > 4^22`) or more than
/// [`MAX_FLATTEN_CHORDS`](crate::curve::MAX_FLATTEN_CHORDS) chords.
pub fn flatten<C: ParamCurveBezier + ?Sized>(
    c: &C,
    tol: f64,
    emit: &mut dyn FnMut(f64, C::Point),
) -> Result<()> {
    let mut slab = Vec::new();
    for_each_piece_chained(c, tol, emit, &mut |piece, emit| match piece.weights() {
        None => flatten_polynomial(&piece, tol, &mut slab, emit),
        Some(_) => flatten_rational(piece, tol, emit),
    })
}

/// Flattens one piece, its start point excluded, into the emitter.
pub(crate) type PieceFlattener<'f, V> =
    dyn FnMut(BezierPiece<'_, V>, &mut dyn FnMut(f64, V)) -> Result<()> + 'f;

/// The piece loop shared by the flattenings: checks `tol`, emits each
/// piece's start where the curve jumps (else the previous piece's end
/// stands for it), then lets `piece_fn` emit the rest of the piece.
pub(crate) fn for_each_piece_chained<C: ParamCurveBezier + ?Sized>(
    c: &C,
    tol: f64,
    emit: &mut dyn FnMut(f64, C::Point),
    piece_fn: &mut PieceFlattener<'_, C::Point>,
) -> Result<()> {
    crate::vector::check_tolerance(tol)?;
    let mut result = Ok(());
    let mut last: Option<C::Point> = None;
    c.for_each_piece(&mut |piece| {
        if result.is_err() {
            return;
        }
        // The start of a piece is the end of the one before it unless the
        // curve jumps there by more than the tolerance (pieces built
        // separately agree only to rounding; a smaller jump is within `tol`
        // of the vertex already emitted).
        let start = piece.point(0);
        let jumps = last.is_none_or(|l| (start - l).norm() > tol);
        if jumps {
            emit(piece.domain().start(), start);
        }
        let end = piece.point(piece.degree());
        result = piece_fn(piece, emit);
        last = Some(end);
    });
    result
}

/// One polynomial piece, start point excluded.
fn flatten_polynomial<V: Vector>(
    piece: &BezierPiece<'_, V>,
    tol: f64,
    slab: &mut Vec<V>,
    emit: &mut dyn FnMut(f64, V),
) -> Result<()> {
    let points = piece.weighted_points();
    let bound = flatness_bound(points);
    let depth = if bound <= tol {
        0
    } else {
        crate::math::ceil(crate::math::log2(bound / tol) / 2.0) as usize
    };
    if depth > MAX_FLATTEN_DEPTH || !bound.is_finite() {
        return Err(Error::ToleranceTooSmall { value: tol });
    }
    let len = points.len();
    // Per level: the piece being split (len) and its right half (len).
    let slab_len = len.checked_mul(2 * (depth + 1)).ok_or(Error::TooLarge {
        what: "flattening scratch",
        requested: usize::MAX,
    })?;
    slab.clear();
    slab.try_reserve(slab_len).map_err(|_| Error::TooLarge {
        what: "flattening scratch",
        requested: slab_len,
    })?;
    slab.resize(slab_len, V::zero());
    slab[..len].copy_from_slice(points);
    let iv = piece.domain();
    let (s, t) = (iv.start(), iv.end());
    flatten_rec(slab, len, 0, depth, 0.0, 1.0, tol, &mut |x, p| {
        let u = if x == 1.0 { t } else { s + x * (t - s) };
        emit(u, p)
    });
    Ok(())
}

/// One rational piece, start point excluded: depth-first splitting, the
/// left half first, so that the chords come out in order.
fn flatten_rational<V: Vector>(
    piece: BezierPiece<'_, V>,
    tol: f64,
    emit: &mut dyn FnMut(f64, V),
) -> Result<()> {
    let mut stack = alloc::vec![(piece.into_owned(), 0usize)];
    let mut chords = 0usize;
    while let Some((p, depth)) = stack.pop() {
        let dev = p.chord_deviation();
        if dev <= tol {
            chords += 1;
            emit(p.domain().end(), p.point(p.degree()));
            continue;
        }
        if chords >= crate::curve::MAX_FLATTEN_CHORDS {
            return Err(Error::ToleranceTooSmall { value: tol });
        }
        // The deviation falls by about 4 per halving: refuse before the
        // work when the tolerance needs more halvings than the polynomial case.
        let needed = if dev.is_finite() {
            crate::math::ceil(crate::math::log2(dev / tol) / 2.0)
        } else {
            0.0
        };
        if depth >= MAX_RATIONAL_DEPTH || dev.is_nan() || needed > MAX_FLATTEN_DEPTH as f64 {
            return Err(Error::ToleranceTooSmall { value: tol });
        }
        let (l, r) = p.split(0.5);
        stack.push((r, depth + 1));
        stack.push((l, depth + 1));
    }
    Ok(())
}

/// The number of equal parameter steps after which Lemma 3.1's bound
/// `bound` falls to `tol`: a step of `1/N` of the piece divides the bound
/// by `N²`.
fn steps(bound: f64, tol: f64) -> usize {
    if bound <= tol {
        1
    } else {
        crate::math::ceil(crate::math::sqrt(bound / tol)) as usize
    }
}

/// Level `d` of the slab holds the current piece at `[2·len·d, 2·len·d + len)`
/// and a spare right half after it. A piece is halved while its halves need
/// fewer equal steps together than it does alone (where the curve bends
/// unevenly); otherwise it is cut into its number of equal steps, each of
/// which meets Lemma 3.1's bound (so that counts need not be powers of two).
#[allow(clippy::too_many_arguments)]
fn flatten_rec<V: Vector>(
    slab: &mut [V],
    len: usize,
    d: usize,
    max_depth: usize,
    a: f64,
    b: f64,
    tol: f64,
    emit: &mut impl FnMut(f64, V),
) {
    let base = 2 * len * d;
    let here = steps(flatness_bound(&slab[base..base + len]), tol);
    if here <= 1 {
        emit(b, slab[base + len - 1]);
        return;
    }
    if d == max_depth {
        uniform_steps(&slab[base..base + len], here, a, b, emit);
        return;
    }
    // Split in place: the left half goes to level d+1's piece, the right half
    // to this level's spare slot.
    let (this, next) = slab.split_at_mut(base + 2 * len);
    let (piece, spare) = this[base..].split_at_mut(len);
    spare.copy_from_slice(piece);
    let child = &mut next[..len];
    child[0] = spare[0];
    for level in 1..len {
        for i in 0..len - level {
            spare[i] = V::lerp(spare[i], spare[i + 1], 0.5);
        }
        child[level] = spare[0];
    }
    if steps(flatness_bound(child), tol) + steps(flatness_bound(spare), tol) >= here {
        uniform_steps(&this[base..base + len], here, a, b, emit);
        return;
    }
    let m = 0.5 * (a + b);
    flatten_rec(slab, len, d + 1, max_depth, a, m, tol, emit);
    // The right half, saved in this level's spare slot, becomes level d+1's piece.
    let (this, next) = slab.split_at_mut(base + 2 * len);
    next[..len].copy_from_slice(&this[base + len..base + 2 * len]);
    flatten_rec(slab, len, d + 1, max_depth, m, b, tol, emit);
}

/// Emits the ends of `count` equal parameter steps of a piece over the local
/// `[a, b]` (de Casteljau at each; the last point exactly).
fn uniform_steps<V: Vector>(
    piece: &[V],
    count: usize,
    a: f64,
    b: f64,
    emit: &mut impl FnMut(f64, V),
) {
    use crate::kernel::{de_casteljau_in_place, with_scratch};
    for j in 1..count {
        let x = j as f64 / count as f64;
        emit(
            a + x * (b - a),
            with_scratch(piece, |w| de_casteljau_in_place(w, x)),
        );
    }
    emit(b, piece[piece.len() - 1]);
}
