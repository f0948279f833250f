//! Reparametrization, equivalence and regularity of Bézier curves (lecture
//! §6.1, Defs. 6.1-6.2), and the nearest point on a curve.

use alloc::vec::Vec;

use crate::curve::bezier::{BezierCurve, bernstein_roots};
use crate::curve::bspline::BSplineCurve;
use crate::error::{Error, Result};
use crate::poly::binomial;
use crate::vector::{Vector, check_finite};

/// The product of a Bernstein polynomial with vector coefficients `a`
/// (degree p) and one with scalar coefficients `c` (degree q), in Bernstein
/// form of degree p + q: `e_k = Σ_{i+j=k} C(p,i) C(q,j)/C(p+q,k) a_i c_j`.
fn bernstein_product<V: Vector>(a: &[V], c: &[f64]) -> Vec<V> {
    let (p, q) = (a.len() - 1, c.len() - 1);
    let mut out = alloc::vec![V::zero(); p + q + 1];
    for (i, ai) in a.iter().enumerate() {
        for (j, cj) in c.iter().enumerate() {
            out[i + j] += *ai * (binomial(p, i) * binomial(q, j) * cj / binomial(p + q, i + j));
        }
    }
    out
}

/// The result of a nearest-point query.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest<V: Vector> {
    /// The parameter of the nearest point.
    pub param: f64,
    /// The nearest point.
    pub point: V,
    /// Its distance from the query point.
    pub distance: f64,
}

impl<V: Vector> BezierCurve<V> {
    /// The composition `F ∘ φ` with a polynomial parameter map `φ` given as a
    /// 1-D Bézier curve over its own interval (lecture §6.1: reparametrization
    /// `F̃ = F ∘ φ`), exactly in Bernstein form: de Casteljau run with the
    /// polynomial `x(u) = (φ(u) − s)/(t − s)` in place of a number. The result
    /// has degree `n·m` and `φ`'s interval. O(n² m²).
    ///
    /// ```
    /// use casteljau::{BezierCurve, Interval};
    /// use glam::DVec2;
    /// // lecture L2450-L2452: F(v) = (2v, v) on [0,1], φ(u) = 2u on [0, ½]: F̃(u) = (4u, 2u)
    /// let f = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(2.0, 1.0)])?;
    /// let phi = BezierCurve::with_interval(vec![0.0, 1.0], Interval::new(0.0, 0.5)?)?;
    /// let g = f.compose(&phi)?;
    /// assert_eq!(g.eval(0.25), DVec2::new(1.0, 0.5));
    /// assert!(g.is_equivalent_to(&f, 1e-15)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NumericOverflow`]; [`Error::TooLarge`] for an absurd degree.
    pub fn compose(&self, phi: &BezierCurve<f64>) -> Result<BezierCurve<V>> {
        let d = self.interval();
        let x: Vec<f64> = phi.points().iter().map(|v| d.local(*v)).collect();
        let y: Vec<f64> = x.iter().map(|v| 1.0 - v).collect();
        let n = self.degree();
        n.checked_mul(phi.degree()).ok_or(Error::TooLarge {
            what: "composition degree",
            requested: usize::MAX,
        })?;
        // level[i] is a Bernstein polynomial (vector coefficients) of degree k·m.
        let mut level: Vec<Vec<V>> = self.points().iter().map(|p| alloc::vec![*p]).collect();
        for k in 1..=n {
            let mut next = Vec::with_capacity(n + 1 - k);
            for i in 0..=n - k {
                let mut a = bernstein_product(&level[i], &y);
                let b = bernstein_product(&level[i + 1], &x);
                for (ai, bi) in a.iter_mut().zip(&b) {
                    *ai += *bi;
                }
                next.push(a);
            }
            level = next;
        }
        let points = level.pop().unwrap_or_default();
        crate::vector::check_result("composed control points", &points)?;
        BezierCurve::with_interval(points, phi.interval())
    }

    /// The reparametrization `F̃ = F ∘ φ` by a strictly increasing
    /// polynomial map (lecture §6.1, Def. 6.2: an equivalent curve): checks
    /// `φ' > 0` on `φ`'s interval, then [`BezierCurve::compose`].
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let f = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
    /// let g = f.reparametrize(&BezierCurve::new(vec![0.0, 0.2, 1.0])?)?;
    /// assert_eq!(g.degree(), 4);
    /// assert!(f.reparametrize(&BezierCurve::new(vec![0.0, 1.5, 1.0])?).is_err()); // not monotone
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Degenerate`] unless `φ` increases strictly; as [`BezierCurve::compose`].
    pub fn reparametrize(&self, phi: &BezierCurve<f64>) -> Result<BezierCurve<V>> {
        let d = phi.hodograph();
        let increasing = d.points().iter().all(|v| *v > 0.0)
            || (d.points().iter().any(|v| *v > 0.0)
                && matches!(bernstein_roots(d.points(), 1e-14), Ok(r) if r.is_empty())
                && d.eval(d.interval().start()) > 0.0);
        if !increasing {
            return Err(Error::Degenerate {
                what: "the parameter map must increase strictly",
            });
        }
        self.compose(phi)
    }

    /// Whether this curve and `other` are equivalent under an increasing
    /// affine change of parameter (lecture Def. 6.2 with `φ` affine, the only
    /// kind that keeps the degree): the same control points, after elevating
    /// the one of lower degree, within `tol` relative. A curve is equivalent
    /// to any reparametrization of it over another interval.
    ///
    /// # Errors
    /// [`Error::InvalidTolerance`].
    pub fn is_equivalent_to(&self, other: &BezierCurve<V>, tol: f64) -> Result<bool> {
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(Error::InvalidTolerance { value: tol });
        }
        let (a, b) = if self.degree() <= other.degree() {
            (self, other)
        } else {
            (other, self)
        };
        let a = a.elevate_by(b.degree() - a.degree())?;
        Ok(a.points()
            .iter()
            .zip(b.points())
            .all(|(p, q)| (*p - *q).norm() <= tol * 1.0f64.max(p.norm()).max(q.norm())))
    }

    /// The parameters in the interval where `F' = 0` (the curve is not
    /// regular there, lecture Def. 6.1; a cusp or a stop), to `tol` in the
    /// local parameter. A constant curve is singular everywhere.
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// // the cusp of the chapter's Fig. 6.1 family: F'(½) = 0
    /// let c = BezierCurve::new(vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(0.0, 1.0), DVec2::new(1.0, 0.0)])?;
    /// let s = c.singular_params(1e-12)?;
    /// assert_eq!(s.len(), 1);
    /// assert!((s[0] - 0.5).abs() < 1e-12);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::InvalidTolerance`]; [`Error::Degenerate`] for a constant curve.
    pub fn singular_params(&self, tol: f64) -> Result<Vec<f64>> {
        let h = self.hodograph();
        let mut candidates: Option<Vec<f64>> = None;
        for axis in 0..V::DIM {
            let c: Vec<f64> = h.points().iter().map(|p| p.coord(axis)).collect();
            match bernstein_roots(&c, tol) {
                Ok(r) => {
                    let r: Vec<f64> = r.into_iter().map(|x| self.interval().global(x)).collect();
                    candidates = Some(match candidates {
                        None => r,
                        Some(prev) => prev
                            .into_iter()
                            .filter(|u| {
                                r.iter()
                                    .any(|v| (u - v).abs() <= 10.0 * tol * self.interval().len())
                            })
                            .collect(),
                    });
                }
                Err(Error::Degenerate { .. }) => {} // this coordinate is constant
                Err(e) => return Err(e),
            }
        }
        candidates.ok_or(Error::Degenerate {
            what: "a constant curve is singular everywhere",
        })
    }

    /// Whether `F' ≠ 0` on the whole interval (lecture Def. 6.1).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::ONE])?;
    /// assert!(c.is_regular(1e-12)?);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::singular_params`] (a constant curve is not regular: `Ok(false)`).
    pub fn is_regular(&self, tol: f64) -> Result<bool> {
        match self.singular_params(tol) {
            Ok(s) => Ok(s.is_empty()),
            Err(Error::Degenerate { .. }) => Ok(false),
            Err(e) => Err(e),
        }
    }

    /// The point of the curve nearest to `p` over the interval: subdivision
    /// that drops pieces whose control box is farther than the best point so
    /// far (convex hull property), then Newton's method on
    /// `(F(u) − p)·F'(u) = 0` on the remaining flat pieces, the ends included.
    /// Robust at degenerate control polygons (all points equal gives the start).
    ///
    /// ```
    /// use casteljau::BezierCurve;
    /// use glam::DVec2;
    /// let c = BezierCurve::new(vec![DVec2::new(-1.0, 1.0), DVec2::new(0.0, -1.0), DVec2::new(1.0, 1.0)])?;
    /// let n = c.nearest(DVec2::new(0.0, 1.0), 1e-12)?; // the parabola y = x² seen from (0, 1)
    /// assert!((n.distance - 3f64.sqrt() / 2.0).abs() < 1e-12);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::InvalidTolerance`].
    pub fn nearest(&self, p: V, tol: f64) -> Result<Nearest<V>> {
        check_finite("query point", core::slice::from_ref(&p))?;
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(Error::InvalidTolerance { value: tol });
        }
        let d = self.interval();
        let at = |u: f64| {
            let q = self.eval(u);
            Nearest {
                param: u,
                point: q,
                distance: (q - p).norm(),
            }
        };
        let mut best = at(d.start());
        let end = at(d.end());
        if end.distance < best.distance {
            best = end;
        }
        let mut stack: Vec<(Vec<V>, f64, f64, usize)> =
            alloc::vec![(self.points().to_vec(), 0.0, 1.0, 0)];
        while let Some((pts, a, b, depth)) = stack.pop() {
            if box_distance(&pts, p) > best.distance {
                continue;
            }
            // Nearly straight (relative to its own size): one local minimum at most,
            // which Newton reaches from the projection onto the chord.
            let flat = is_flat(&pts, tol);
            if flat || depth >= 48 {
                let cand = leaf_minimum(p, d.global(a), d.global(b), |u| {
                    [self.eval(u), self.deriv(u, 1), self.deriv(u, 2)]
                });
                if cand.distance < best.distance {
                    best = cand;
                }
                continue;
            }
            let (l, r) = crate::curve::bezier::split_at_half(&pts);
            let m = 0.5 * (a + b);
            let (dl, dr) = (box_distance(&l, p), box_distance(&r, p));
            if dl <= dr {
                stack.push((r, m, b, depth + 1));
                stack.push((l, a, m, depth + 1));
            } else {
                stack.push((l, a, m, depth + 1));
                stack.push((r, m, b, depth + 1));
            }
        }
        Ok(best)
    }
}

/// The nearest point on a flat leaf `[lo, hi]`: the best of nine samples,
/// a golden-section search around it (the distance is unimodal on a flat
/// leaf), and Newton's method on `(F − p)·F' = 0` to polish, kept inside the
/// leaf and never worse than what the search found. `f(u)` gives `F, F', F''`.
fn leaf_minimum<V: Vector>(p: V, lo: f64, hi: f64, f: impl Fn(f64) -> [V; 3]) -> Nearest<V> {
    let dist = |u: f64| {
        let q = f(u)[0];
        Nearest {
            param: u,
            point: q,
            distance: (q - p).norm(),
        }
    };
    let step = (hi - lo) / 8.0;
    let mut best = dist(lo);
    let mut kb = 0usize;
    for k in 1..=8 {
        let c = dist(if k == 8 { hi } else { lo + step * k as f64 });
        if c.distance < best.distance {
            best = c;
            kb = k;
        }
    }
    // Golden-section search between the neighbours of the best sample (the
    // distance is unimodal on a flat leaf), then Newton to polish.
    let (mut a, mut b) = (
        lo + step * kb.saturating_sub(1) as f64,
        (lo + step * (kb + 1) as f64).min(hi),
    );
    let g = 0.618_033_988_749_894_9; // (√5 − 1)/2
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (dist(x1).distance, dist(x2).distance);
    for _ in 0..80 {
        if b - a <= 1e-15 * (1.0 + a.abs().max(b.abs())) {
            break;
        }
        if f1 <= f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - g * (b - a);
            f1 = dist(x1).distance;
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + g * (b - a);
            f2 = dist(x2).distance;
        }
    }
    let mid = dist(0.5 * (a + b));
    if mid.distance < best.distance {
        best = mid;
    }
    let mut u = best.param;
    for _ in 0..30 {
        let [q, d1, d2] = f(u);
        let e = q - p;
        let (gg, dg) = (e.dot(d1), d1.dot(d1) + e.dot(d2));
        if dg <= 0.0 || !dg.is_finite() {
            break;
        }
        let next = (u - gg / dg).clamp(lo, hi);
        let done = (next - u).abs() <= 1e-16 * (1.0 + u.abs());
        u = next;
        if done {
            break;
        }
    }
    // Near the minimum the distance is flat to rounding: prefer Newton's point
    // (accurate in the parameter) unless it is clearly worse.
    let polished = dist(u);
    if polished.distance <= best.distance * (1.0 + 4.0 * f64::EPSILON) {
        polished
    } else {
        best
    }
}

/// Whether a piece is flat enough for Newton's method: its deviation bound
/// (lecture Lemma 3.1) is below `1e-3` of its chord, or below `tol`.
fn is_flat<V: Vector>(pts: &[V], tol: f64) -> bool {
    let chord = (pts[pts.len() - 1] - pts[0]).norm();
    let bound = crate::curve::bezier::flatness_bound_of(pts);
    bound <= 1e-3 * chord || bound <= tol
}

/// The distance from `p` to the box of `pts` (a lower bound of the distance
/// to the curve piece they control).
fn box_distance<V: Vector>(pts: &[V], p: V) -> f64 {
    let mut s = 0.0;
    for axis in 0..V::DIM {
        let (lo, hi) = pts
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), q| {
                (l.min(q.coord(axis)), h.max(q.coord(axis)))
            });
        let x = p.coord(axis);
        let d = if x < lo {
            lo - x
        } else if x > hi {
            x - hi
        } else {
            0.0
        };
        s += d * d;
    }
    crate::math::sqrt(s)
}

impl<V: Vector> BSplineCurve<V> {
    /// The point of the curve nearest to `p` over its domain, from the
    /// nearest points of its Bézier pieces (see [`BezierCurve::nearest`]).
    ///
    /// ```
    /// use casteljau::BSplineCurve;
    /// use glam::DVec2;
    /// let c = BSplineCurve::clamped_uniform(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, -1.0), DVec2::new(3.0, 1.0), DVec2::new(4.0, 0.0)], 3)?;
    /// let n = c.nearest(DVec2::new(2.0, 3.0), 1e-12)?;
    /// assert!((c.eval(n.param) - n.point).length() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`BezierCurve::nearest`]; [`Error::InvalidDegree`] for degree 0.
    pub fn nearest(&self, p: V, tol: f64) -> Result<Nearest<V>> {
        let s = self.to_bezier_spline()?;
        let mut best: Option<Nearest<V>> = None;
        for seg in s.segments() {
            if let Some(b) = &best
                && box_distance(seg.points(), p) > b.distance
            {
                continue;
            }
            let n = seg.nearest(p, tol)?;
            if best.is_none_or(|b| n.distance < b.distance) {
                best = Some(n);
            }
        }
        best.ok_or(Error::Empty { what: "segments" })
    }
}

impl<V: crate::vector::Projective> crate::curve::rational::RationalBezierCurve<V> {
    /// The point of the curve nearest to `p` over its interval. With
    /// positive weights the curve lies in the convex hull of its control
    /// points, so the subdivision of [`BezierCurve::nearest`] prunes pieces
    /// by their boxes; otherwise the pieces are only refined (no pruning).
    /// Newton's method on `(R(u) − p)·R'(u) = 0` finishes each candidate.
    ///
    /// ```
    /// use casteljau::curve::conic::circular_arc;
    /// use glam::DVec2;
    /// let q = circular_arc(DVec2::ZERO, 2.0, 0.0, 1.5)?;
    /// let n = q.nearest(DVec2::new(3.0, 3.0), 1e-12)?;
    /// assert!((n.distance - (18f64.sqrt() - 2.0)).abs() < 1e-12);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::InvalidTolerance`]; the errors of the
    /// rational derivatives.
    pub fn nearest(&self, p: V, tol: f64) -> Result<Nearest<V>> {
        check_finite("query point", core::slice::from_ref(&p))?;
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(Error::InvalidTolerance { value: tol });
        }
        let positive = self.weights().iter().all(|w| *w > 0.0);
        let d = self.interval();
        let at = |u: f64| {
            let q = self.eval(u);
            Nearest {
                param: u,
                point: q,
                distance: (q - p).norm(),
            }
        };
        let mut best = at(d.start());
        let end = at(d.end());
        if end.distance < best.distance {
            best = end;
        }
        let mut stack: Vec<(crate::curve::rational::RationalBezierCurve<V>, usize)> =
            alloc::vec![(self.clone(), 0)];
        while let Some((piece, depth)) = stack.pop() {
            if positive && box_distance(piece.points(), p) > best.distance {
                continue;
            }
            let flat = is_flat(piece.points(), tol);
            let pd = piece.interval();
            if flat || depth >= 48 || !positive && depth >= 12 {
                let cand = leaf_minimum(p, pd.start(), pd.end(), |u| {
                    let mut der = [V::zero(); 3];
                    match self.derivs(u, &mut der) {
                        Ok(()) => der,
                        Err(_) => [self.eval(u); 3],
                    }
                });
                if cand.distance < best.distance {
                    best = cand;
                }
                continue;
            }
            let (l, r) = piece.subdivide(pd.start() + 0.5 * pd.len())?;
            // The nearer half first, so that good candidates prune early.
            if box_distance(l.points(), p) <= box_distance(r.points(), p) {
                stack.push((r, depth + 1));
                stack.push((l, depth + 1));
            } else {
                stack.push((l, depth + 1));
                stack.push((r, depth + 1));
            }
        }
        Ok(best)
    }
}

impl<V: crate::vector::Projective> crate::curve::nurbs::NurbsCurve<V> {
    /// The point of the curve nearest to `p` over its domain, from its
    /// rational Bézier pieces (see [`crate::RationalBezierCurve::nearest`]).
    ///
    /// ```
    /// use casteljau::curve::nurbs::NurbsCurve;
    /// use glam::DVec2;
    /// let c = NurbsCurve::circle(DVec2::ZERO, 1.0)?;
    /// let n = c.nearest(DVec2::new(3.0, 4.0), 1e-12)?;
    /// assert!((n.distance - 4.0).abs() < 1e-12);
    /// assert!((n.point - DVec2::new(0.6, 0.8)).length() < 1e-12);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`crate::RationalBezierCurve::nearest`]; [`Error::InvalidDegree`] for degree 0.
    pub fn nearest(&self, p: V, tol: f64) -> Result<Nearest<V>> {
        let s = self.to_rational_bezier_spline()?;
        let mut best: Option<Nearest<V>> = None;
        for seg in s.segments() {
            let n = seg.nearest(p, tol)?;
            if best.is_none_or(|b| n.distance < b.distance) {
                best = Some(n);
            }
        }
        best.ok_or(Error::Empty { what: "segments" })
    }
}
