//! Elementary differential geometry of curves (lecture ch. 6): curvature, Frenet frames, osculating circles, torsion,
//! rotation-minimizing frames, and geometric continuity at joins. Arc
//! length and its inverse are in [`crate::curve::arclen`].

use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use crate::curve::ParamCurveDeriv;
use crate::curve::bezier_spline::BezierSpline;
use crate::error::{Error, Result};
use crate::vector::{Vector, check_finite, check_scalar};

/// The planar Frenet frame and curvature at a point (lecture Def. 6.3,
/// Thm. 6.2-6.3): `e1 = F'/‖F'‖`, `e2` = `e1` turned by +90°, signed
/// `κ = (x'y'' − x''y')/‖F'‖³` (positive where the curve bends left).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PlanarFrame {
    /// The curve point.
    pub point: DVec2,
    /// The unit tangent `e1`.
    pub tangent: DVec2,
    /// The unit normal `e2`.
    pub normal: DVec2,
    /// The signed curvature `κ`.
    pub curvature: f64,
}

impl PlanarFrame {
    /// The osculating circle `(centre, radius)`: `M = F + e2/κ`, `ρ = 1/|κ|`
    /// (lecture L2534-L2536 with the signed `κ`); `None` where `κ = 0` or
    /// the circle is too large for `f64` (a curvature near the underflow
    /// range, or a point near the overflow range).
    pub fn osculating_circle(&self) -> Option<(DVec2, f64)> {
        let centre = self.point + self.normal / self.curvature;
        let radius = 1.0 / self.curvature.abs();
        (centre.is_finite() && radius.is_finite()).then_some((centre, radius))
    }
}

/// The planar frame at `u`.
///
/// ```
/// use casteljau::curve::{conic::ellipse, frame::planar_frame};
/// use glam::DVec2;
/// // lecture L2543-L2550: the ellipse (3 cos u, 2 sin u) at its vertex (3, 0) has κ = a/b² = 3/4
/// let e = ellipse(DVec2::ZERO, 3.0, 2.0, 0.0)?;
/// let f = planar_frame(&e, 0.0)?;
/// assert!((f.curvature - 0.75).abs() < 1e-13);
/// let (m, r) = f.osculating_circle().unwrap();
/// assert!((r - 4.0 / 3.0).abs() < 1e-12 && (m.x - 5.0 / 3.0).abs() < 1e-12);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`]; [`Error::Degenerate`] where `F' = 0` (not regular,
/// lecture Def. 6.1); [`Error::NumericOverflow`].
pub fn planar_frame<C: ParamCurveDeriv<Point = DVec2> + ?Sized>(
    c: &C,
    u: f64,
) -> Result<PlanarFrame> {
    check_scalar("parameter", u)?;
    let mut d = [DVec2::ZERO; 3];
    c.derivs(u, &mut d);
    let [p, d1, d2] = d;
    check_finite("derivatives", &[p, d1, d2]).map_err(|_| Error::NumericOverflow {
        what: "curve derivatives",
    })?;
    let v = d1.norm();
    if v == 0.0 {
        return Err(Error::Degenerate {
            what: "the tangent vanishes (a singular point)",
        });
    }
    let e1 = d1 / v;
    // κ = (F' ∧ F'') / ‖F'‖³, divided step by step so that neither the
    // cube of a long tangent nor that of a short one leaves the range.
    let curvature = e1.perp_dot(d2) / v / v;
    if !curvature.is_finite() {
        return Err(Error::NumericOverflow { what: "curvature" });
    }
    Ok(PlanarFrame {
        point: p,
        tangent: e1,
        normal: e1.perp(),
        curvature,
    })
}

/// The curvature comb: for `count ≥ 2` equally spaced parameters, the
/// curve point and the tip `F − s κ e2` (drawn on the outside of each bend,
/// `s` the scale).
///
/// ```
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(3.0, 2.0), DVec2::new(4.0, 0.0)])?;
/// let comb = casteljau::curve::frame::curvature_comb(&c, 11, 0.5)?;
/// assert_eq!(comb.len(), 11);
/// assert!(comb[5].1.y > comb[5].0.y); // the curve bends right: the teeth point up and out
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`planar_frame`]; [`Error::TooShort`]; [`Error::NonFinite`] for the
/// scale; [`Error::TooLarge`] above [`MAX_SAMPLES`](crate::curve::MAX_SAMPLES).
pub fn curvature_comb<C: ParamCurveDeriv<Point = DVec2> + ?Sized>(
    c: &C,
    count: usize,
    scale: f64,
) -> Result<Vec<(DVec2, DVec2)>> {
    check_scalar("scale", scale)?;
    crate::curve::check_sample_count(count)?;
    let d = c.domain();
    (0..count)
        .map(|k| {
            let f = planar_frame(c, d.global(k as f64 / (count - 1) as f64))?;
            let tip = f.point - f.normal * (scale * f.curvature);
            if !tip.is_finite() {
                return Err(Error::NumericOverflow {
                    what: "curvature comb tooth",
                });
            }
            Ok((f.point, tip))
        })
        .collect()
}

/// The Frenet frame of a space curve (lecture Def. 6.4, eq. 6.6): tangent
/// `e1 = F'/‖F'‖`, binormal `e3 = F'×F''/‖F'×F''‖`, main normal
/// `e2 = e3 × e1`; curvature `κ = ‖F'×F''‖/‖F'‖³` and torsion
/// `τ = det(F', F'', F''')/‖F'×F''‖²` (lecture Thm. 6.6, with the
/// normalization of κ for τ as well, correcting eq. 6.9).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SpaceFrame {
    /// The curve point.
    pub point: DVec3,
    /// `e1`.
    pub tangent: DVec3,
    /// `e2`.
    pub normal: DVec3,
    /// `e3`.
    pub binormal: DVec3,
    /// `κ ≥ 0`.
    pub curvature: f64,
    /// `τ`.
    pub torsion: f64,
}

/// The Frenet frame at `u`.
///
/// ```
/// use casteljau::BSplineCurve;
/// use casteljau::curve::frame::space_frame;
/// use glam::DVec3;
/// // a helix-like cubic: the frame is orthonormal and right-handed
/// let c = BSplineCurve::clamped_uniform(vec![
///     DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 0.3), DVec3::new(-1.0, 1.0, 0.6), DVec3::new(-1.0, -1.0, 0.9),
/// ], 3)?;
/// let f = space_frame(&c, 0.4)?;
/// assert!((f.tangent.cross(f.normal) - f.binormal).length() < 1e-14);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`]; [`Error::Degenerate`] where `F'` and `F''` are
/// parallel (κ = 0: the frame and the torsion are undefined — use
/// [`rotation_minimizing_frames`] there); [`Error::NumericOverflow`].
pub fn space_frame<C: ParamCurveDeriv<Point = DVec3> + ?Sized>(
    c: &C,
    u: f64,
) -> Result<SpaceFrame> {
    check_scalar("parameter", u)?;
    let mut d = [DVec3::ZERO; 4];
    c.derivs(u, &mut d);
    let [p, d1, d2, d3] = d;
    check_finite("derivatives", &[p, d1, d2, d3]).map_err(|_| Error::NumericOverflow {
        what: "curve derivatives",
    })?;
    // With unit e1 = F'/v and F''/s, the binormal b = F'×F'' is
    // v s b̂: κ = s‖b̂‖/v² and τ = (b̂·F''')/(v s ‖b̂‖²), evaluated without
    // forming the products that overflow for long derivatives.
    let v = d1.norm();
    let s = d2.norm();
    let parallel = Error::Degenerate {
        what: "F' and F'' are parallel: κ = 0, no Frenet frame",
    };
    if v == 0.0 || s == 0.0 {
        return Err(parallel);
    }
    let e1 = d1 / v;
    let b = e1.cross(d2 / s);
    let bl = b.norm();
    if bl <= 1e-14 {
        return Err(parallel);
    }
    let e3 = b / bl;
    let curvature = s * bl / v / v;
    let torsion = e3.dot(d3) / bl / v / s;
    if !curvature.is_finite() || !torsion.is_finite() {
        return Err(Error::NumericOverflow {
            what: "curvature or torsion",
        });
    }
    Ok(SpaceFrame {
        point: p,
        tangent: e1,
        normal: e3.cross(e1),
        binormal: e3,
        curvature,
        torsion,
    })
}

/// A frame along a curve: point, unit tangent and a unit normal (the third
/// axis is `tangent × normal`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Frame {
    /// The curve point.
    pub point: DVec3,
    /// The unit tangent.
    pub tangent: DVec3,
    /// A unit normal.
    pub normal: DVec3,
}

/// Rotation-minimizing frames at increasing parameters, by the double
/// reflection method: each normal is the previous one reflected in the
/// bisector plane of the two points, then in the one that takes the
/// reflected tangent to the new tangent. Defined wherever the curve is
/// regular, also on straight pieces where the Frenet frame is not (the
/// documented fallback of [`space_frame`]). `normal0` must not be parallel
/// to the first tangent.
///
/// ```
/// use casteljau::BezierCurve;
/// use casteljau::curve::frame::rotation_minimizing_frames;
/// use glam::DVec3;
/// let c = BezierCurve::new(vec![DVec3::ZERO, DVec3::new(1.0, 1.0, 0.0), DVec3::new(2.0, 0.0, 1.0)])?;
/// let u: Vec<f64> = (0..=8).map(|k| k as f64 / 8.0).collect();
/// let f = rotation_minimizing_frames(&c, &u, DVec3::Z)?;
/// assert!(f.iter().all(|x| x.normal.dot(x.tangent).abs() < 1e-14));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for no parameters; [`Error::NonFinite`];
/// [`Error::Degenerate`] for a vanishing tangent or a `normal0` parallel to
/// it; [`Error::NumericOverflow`] for points (or chords between them) out
/// of the range of `f64`, at parameters far outside the domain.
pub fn rotation_minimizing_frames<C: ParamCurveDeriv<Point = DVec3> + ?Sized>(
    c: &C,
    params: &[f64],
    normal0: DVec3,
) -> Result<Vec<Frame>> {
    if params.is_empty() {
        return Err(Error::TooShort {
            what: "parameters",
            needed: 1,
            got: 0,
        });
    }
    crate::vector::check_scalars("parameters", params)?;
    check_finite("normal", &[normal0])?;
    // The point and unit tangent at u; a point or tangent out of range
    // (a parameter far outside the domain) is an overflow, not a frame.
    let at = |u: f64| -> Result<(DVec3, DVec3)> {
        let mut d = [DVec3::ZERO; 2];
        c.derivs(u, &mut d);
        let [x, t] = d;
        check_finite("curve point and tangent", &[x, t]).map_err(|_| Error::NumericOverflow {
            what: "curve point or tangent",
        })?;
        let l = t.norm();
        if l == 0.0 {
            return Err(Error::Degenerate {
                what: "the tangent vanishes",
            });
        }
        Ok((x, t / l))
    };
    // The reflection of `x` in the plane through the origin normal to `v`,
    // formed with the unit normal so that long vectors do not overflow.
    let reflect = |x: DVec3, v: DVec3| -> DVec3 {
        let l = v.norm();
        if l == 0.0 {
            return x;
        }
        let n = v / l;
        x - n * (2.0 * n.dot(x))
    };
    let (x0, t0) = at(params[0])?;
    let n0 = normal0 - t0 * normal0.dot(t0);
    if n0.norm() <= 1e-12 * normal0.norm() || n0.norm() == 0.0 {
        return Err(Error::Degenerate {
            what: "the initial normal is parallel to the tangent",
        });
    }
    let mut frames = Vec::with_capacity(params.len());
    frames.push(Frame {
        point: x0,
        tangent: t0,
        normal: n0 / n0.norm(),
    });
    for &u in &params[1..] {
        let prev = frames[frames.len() - 1];
        let (x1, t1) = at(u)?;
        // The chord of two finite points may itself overflow.
        let v1 = x1 - prev.point;
        if !v1.is_finite() {
            return Err(Error::NumericOverflow {
                what: "chord between frames",
            });
        }
        let rl = reflect(prev.normal, v1);
        let tl = reflect(prev.tangent, v1);
        let r1 = reflect(rl, t1 - tl);
        let n1 = r1 - t1 * r1.dot(t1);
        frames.push(Frame {
            point: x1,
            tangent: t1,
            normal: n1 / n1.norm(),
        });
    }
    Ok(frames)
}

/// The geometric continuity of two curves meeting at a join, from the
/// derivatives `F, F', F''` of the left one at its end and `G, G', G''` of
/// the right one at its start (lecture Def. 6.6, Thm. 6.8, beta constraints
/// 6.11): G1 iff `G' = β1 F'` with `β1 > 0`; G2 iff moreover
/// `G'' − β1² F'' = β2 F'` for some `β2`. Returns `None` if not even G0,
/// else the highest order (0, 1 or 2) with the betas found. Comparisons are
/// relative to `tol`.
///
/// ```
/// use casteljau::curve::frame::geometric_continuity;
/// use glam::DVec2;
/// let f = [DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(0.0, 2.0)];
/// // G' = 2 F', G'' = 4 F'' + 3 F': G2 with β = (2, 3)
/// let g = [DVec2::ZERO, DVec2::new(2.0, 0.0), DVec2::new(3.0, 8.0)];
/// let c = geometric_continuity(&f, &g, 1e-12)?.unwrap();
/// assert_eq!((c.order, c.beta1, c.beta2), (2, Some(2.0), Some(3.0)));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidTolerance`]; [`Error::NonFinite`];
/// [`Error::Degenerate`] if `F' = 0` (the left curve is not regular at the join).
pub fn geometric_continuity<V: Vector>(
    left: &[V; 3],
    right: &[V; 3],
    tol: f64,
) -> Result<Option<Continuity>> {
    crate::vector::check_tolerance(tol)?;
    check_finite("left derivatives", left)?;
    check_finite("right derivatives", right)?;
    let close = |a: V, b: V| (a - b).norm() <= tol * 1.0f64.max(a.norm()).max(b.norm());
    if !close(left[0], right[0]) {
        return Ok(None);
    }
    let f1 = left[1];
    let n = f1.norm_squared();
    if n == 0.0 {
        return Err(Error::Degenerate {
            what: "the left curve is not regular at the join",
        });
    }
    let beta1 = right[1].dot(f1) / n;
    if beta1 <= 0.0 || !close(right[1], f1 * beta1) {
        return Ok(Some(Continuity {
            order: 0,
            beta1: None,
            beta2: None,
        }));
    }
    let rest = right[2] - left[2] * (beta1 * beta1);
    let beta2 = rest.dot(f1) / n;
    let order = if close(rest, f1 * beta2) { 2 } else { 1 };
    Ok(Some(Continuity {
        order,
        beta1: Some(beta1),
        beta2: (order == 2).then_some(beta2),
    }))
}

/// The result of [`geometric_continuity`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Continuity {
    /// The highest `k` with G^k (0, 1 or 2).
    pub order: usize,
    /// `β1` (from G1 on).
    pub beta1: Option<f64>,
    /// `β2` (from G2 on).
    pub beta2: Option<f64>,
}

/// The parameters `(γ1, γ2)` of the generalized A-frame of a G2 join of two
/// Bézier curves of degree `n` (lecture Thm. 6.10, corrected): with the
/// convention `G' = β1 F'`, `G'' = β1² F'' + β2 F'` and the normalized
/// `β̂1 = β1 Δ_G/Δ_F`, `β̂2 = β2 Δ_G²/Δ_F`, take `b = 2β̂2/(n − 1)` and
/// `γ1 = 2(1 + β̂1)β̂1² / (b + 2β̂1 + 2β̂1²)`, `γ2 = (b + 2β̂1 + 2β̂1²) / (2(1 + β̂1))`.
/// Then `c1 = c0 + β̂1 (b_n − b_{n−1})` and the apex
/// `b_{n−1} + γ1 (b_{n−1} − b_{n−2}) = c1 + (c1 − c2)/γ2`. The text's printed
/// A-frame equations (L2746) do not hold; these were verified exactly.
///
/// ```
/// use casteljau::curve::frame::g2_a_frame;
/// // the ordinary C2 A-frame
/// assert_eq!(g2_a_frame(3, 1.0, 0.0, 1.0, 1.0)?, (1.0, 1.0));
/// let (g1, g2) = g2_a_frame(3, 1.5, 1.0 / 3.0, 1.0, 1.0)?;
/// assert!((g1 - 135.0 / 94.0).abs() < 1e-15 && (g2 - 47.0 / 30.0).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidDegree`] for `n < 2`; [`Error::NonFinite`];
/// [`Error::ParameterOutOfRange`] for `β1 ≤ 0` or non-positive lengths;
/// [`Error::Degenerate`] if `b + 2β̂1 + 2β̂1² = 0`.
pub fn g2_a_frame(
    n: usize,
    beta1: f64,
    beta2: f64,
    len_left: f64,
    len_right: f64,
) -> Result<(f64, f64)> {
    if n < 2 {
        return Err(Error::InvalidDegree {
            degree: n,
            requested: 2,
        });
    }
    crate::vector::check_scalars("betas", &[beta1, beta2, len_left, len_right])?;
    for (what, value) in [
        ("beta1 (must be positive)", beta1),
        ("left interval length (must be positive)", len_left),
        ("right interval length (must be positive)", len_right),
    ] {
        if value <= 0.0 {
            return Err(Error::ParameterOutOfRange { what, value });
        }
    }
    let b1 = beta1 * len_right / len_left;
    let b2 = beta2 * len_right * len_right / len_left;
    let b = 2.0 * b2 / (n - 1) as f64;
    let s = b + 2.0 * b1 + 2.0 * b1 * b1;
    if s == 0.0 {
        return Err(Error::Degenerate {
            what: "the A-frame degenerates",
        });
    }
    Ok((2.0 * (1.0 + b1) * b1 * b1 / s, s / (2.0 * (1.0 + b1))))
}

impl<V: Vector> BezierSpline<V> {
    /// Makes join `join` G1 with the given `β1 > 0` by moving the second
    /// control point of the right segment: `G' = β1 F'`, i.e. `b_{n−1}`,
    /// `b_n = c_0`, `c_1` collinear with `b_n` in between (lecture Thm. 6.9);
    /// the join point is set to `b_n`.
    ///
    /// ```
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0), DVec2::new(4.0, 1.0)];
    /// let mut s = BezierSpline::from_joined_points(&p, 2, &[0.0, 1.0, 2.0])?;
    /// s.make_g1(0, 3.0)?;
    /// let c = s.geometric_continuity(0, 1e-12)?.unwrap();
    /// assert!(c.order >= 1 && (c.beta1.unwrap() - 3.0).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::InvalidDegree`] if the right
    /// segment has degree 0; [`Error::ParameterOutOfRange`] for `β1 ≤ 0`;
    /// [`Error::NonFinite`].
    pub fn make_g1(&mut self, join: usize, beta1: f64) -> Result<()> {
        check_scalar("beta1", beta1)?;
        if beta1 <= 0.0 {
            return Err(Error::ParameterOutOfRange {
                what: "beta1",
                value: beta1,
            });
        }
        let (f, _) = self.join(join)?;
        let b = f.domain().end();
        let targets = [f.eval(b), f.deriv(b, 1) * beta1];
        self.set_start_derivatives(join, &targets)
    }

    /// Makes join `join` G2 with the given `β1 > 0`, `β2` by moving the first
    /// three control points of the right segment: `G = F`, `G' = β1 F'`,
    /// `G'' = β1² F'' + β2 F'` (lecture Thm. 6.8 beta constraints), solved as
    /// in [`BezierSpline::make_ck`]. `β1 = 1, β2 = 0` is C2.
    ///
    /// ```
    /// use casteljau::BezierSpline;
    /// use glam::DVec2;
    /// let p = [DVec2::ZERO, DVec2::X, DVec2::new(2.0, 1.0), DVec2::new(3.0, 0.0), DVec2::new(4.0, 1.0), DVec2::new(5.0, 1.0), DVec2::new(6.0, 0.0)];
    /// let mut s = BezierSpline::from_joined_points(&p, 3, &[0.0, 1.0, 2.0])?;
    /// s.make_g2(0, 2.0, 0.5)?;
    /// assert_eq!(s.geometric_continuity(0, 1e-12)?.unwrap().order, 2);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`]; [`Error::InvalidDegree`] if the right
    /// segment has degree below 2; [`Error::ParameterOutOfRange`] for `β1 ≤ 0`;
    /// [`Error::NonFinite`].
    pub fn make_g2(&mut self, join: usize, beta1: f64, beta2: f64) -> Result<()> {
        crate::vector::check_scalars("betas", &[beta1, beta2])?;
        if beta1 <= 0.0 {
            return Err(Error::ParameterOutOfRange {
                what: "beta1",
                value: beta1,
            });
        }
        let (f, _) = self.join(join)?;
        let b = f.domain().end();
        let (f1, f2) = (f.deriv(b, 1), f.deriv(b, 2));
        let targets = [f.eval(b), f1 * beta1, f2 * (beta1 * beta1) + f1 * beta2];
        self.set_start_derivatives(join, &targets)
    }
}
