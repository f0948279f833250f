//! Conics: implicit classification, conic segments as rational quadratics,
//! exact circular arcs, circles, ellipses and hyperbola branches (lecture
//! §5.1 conic supplement, Thm. 5.2-5.3, §5.1.5-5.1.6; chapter §6.15 and
//! appendix forms A.7-A.8).

use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use crate::curve::bezier::BezierCurve;
use crate::curve::rational::{ConicType, RationalBezierCurve};
use crate::curve::rational_spline::RationalBezierSpline;
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::poly::MonomialCurve;
use crate::vector::{check_finite, check_scalar, check_scalars};

/// The conic `G(x, y) = a x² + b xy + c y² + d x + e y + f = 0` (lecture Def. 5.3).
///
/// ```
/// use casteljau::curve::conic::ImplicitConic;
/// use casteljau::curve::rational::ConicType;
/// // lecture L2236-L2240
/// assert_eq!(ImplicitConic::new(1.0, 0.0, 1.0, 0.0, 0.0, -1.0)?.classify()?, ConicType::Ellipse);
/// assert_eq!(ImplicitConic::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0)?.classify()?, ConicType::Parabola);
/// assert_eq!(ImplicitConic::new(0.0, 1.0, 0.0, 0.0, 0.0, -1.0)?.classify()?, ConicType::Hyperbola);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "ConicData", into = "ConicData"))]
pub struct ImplicitConic {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    f: f64,
}

/// The serialized form of an [`ImplicitConic`], validated by
/// [`ImplicitConic::new`] when read.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct ConicData {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    f: f64,
}

#[cfg(feature = "serde")]
impl TryFrom<ConicData> for ImplicitConic {
    type Error = Error;
    fn try_from(g: ConicData) -> Result<Self> {
        ImplicitConic::new(g.a, g.b, g.c, g.d, g.e, g.f)
    }
}

#[cfg(feature = "serde")]
impl From<ImplicitConic> for ConicData {
    fn from(g: ImplicitConic) -> Self {
        let ImplicitConic { a, b, c, d, e, f } = g;
        ConicData { a, b, c, d, e, f }
    }
}

impl ImplicitConic {
    /// The conic of the six coefficients.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Degenerate`] if `a = b = c = 0` (a line).
    pub fn new(a: f64, b: f64, c: f64, d: f64, e: f64, f: f64) -> Result<Self> {
        check_scalars("conic coefficients", &[a, b, c, d, e, f])?;
        if a == 0.0 && b == 0.0 && c == 0.0 {
            return Err(Error::Degenerate {
                what: "no quadratic part: a line, not a conic",
            });
        }
        Ok(ImplicitConic { a, b, c, d, e, f })
    }

    /// `G(p)`.
    pub fn value(&self, p: DVec2) -> f64 {
        let (x, y) = (p.x, p.y);
        self.a * x * x + self.b * x * y + self.c * y * y + self.d * x + self.e * y + self.f
    }

    /// `∇G(p) = (G_x, G_y)`.
    pub fn gradient(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            2.0 * self.a * p.x + self.b * p.y + self.d,
            self.b * p.x + 2.0 * self.c * p.y + self.e,
        )
    }

    /// The type from the sign of `det [[a, b/2], [b/2, c]]` (lecture
    /// L2224-L2227): positive ellipse, zero parabola, negative hyperbola.
    ///
    /// Both determinants are taken of the symmetric matrix equilibrated by a
    /// diagonal scaling `D M D` (each row and column divided by the square
    /// root of its largest entry), an affine change of coordinates that keeps
    /// the type and the signs: so `x²·10²⁰⁰ + y²·10⁻²⁰⁰ = 1` is an ellipse.
    /// "Zero" means within `1e-14` of the scaled entries (cubed for the full
    /// determinant, squared for the quadratic part).
    ///
    /// ```
    /// use casteljau::curve::conic::ImplicitConic;
    /// use casteljau::curve::rational::ConicType;
    /// let g = ImplicitConic::new(1e200, 0.0, 1e-200, 0.0, 0.0, -1.0)?;
    /// assert_eq!(g.classify()?, ConicType::Ellipse);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Degenerate`] if the full 3×3 determinant vanishes (a pair of
    /// lines, a point, or empty).
    pub fn classify(&self) -> Result<ConicType> {
        let m = [
            [self.a, self.b / 2.0, self.d / 2.0],
            [self.b / 2.0, self.c, self.e / 2.0],
            [self.d / 2.0, self.e / 2.0, self.f],
        ];
        let scale = m.map(|row| {
            let r = row.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
            if r > 0.0 {
                1.0 / crate::math::sqrt(r)
            } else {
                1.0
            }
        });
        let n: [[f64; 3]; 3] =
            core::array::from_fn(|i| core::array::from_fn(|j| m[i][j] * scale[i] * scale[j]));
        let [[a, b, d], [_, c, e], [_, _, f]] = n;
        let full = a * (c * f - e * e) - b * (b * f - e * d) + d * (b * e - c * d);
        let big = n.iter().flatten().fold(0.0f64, |acc, v| acc.max(v.abs()));
        if !full.is_finite() || full.abs() <= 1e-14 * big * big * big {
            return Err(Error::Degenerate {
                what: "degenerate conic (lines or a point)",
            });
        }
        let det = a * c - b * b;
        let q = a * a + 4.0 * b * b + c * c;
        Ok(if det.abs() <= 1e-14 * q {
            ConicType::Parabola
        } else if det > 0.0 {
            ConicType::Ellipse
        } else {
            ConicType::Hyperbola
        })
    }

    /// The arc of the conic from `p0` to `p2` as a rational quadratic
    /// (lecture §5.1.5): `b_1` is the meet of the tangents
    /// `T_i = (G_y, −G_x)` at the ends (step 2), and `w_1` follows from the
    /// shoulder point `S = m + s (b_1 − m)` on the conic (`m` the midpoint of
    /// `b_0 b_2`), `w_1 = s/(1 − s)`; this is the coefficient comparison of
    /// step 4 in another form, since `R(½) = (m + w_1 b_1)/(1 + w_1)`.
    ///
    /// ```
    /// use casteljau::curve::conic::ImplicitConic;
    /// use glam::DVec2;
    /// // lecture L2338-L2360: the unit circle from (1,0) to (0,1): b1 = (1,1), w1 = 1/√2
    /// let g = ImplicitConic::new(1.0, 0.0, 1.0, 0.0, 0.0, -1.0)?;
    /// let q = g.segment(DVec2::X, DVec2::Y)?;
    /// assert_eq!(q.points()[1], DVec2::ONE);
    /// assert!((q.weights()[1] - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Degenerate`] if an end point is not on
    /// the conic (to 1e-10 relative), if the tangents are parallel (an arc of
    /// half an ellipse or more, or points on different branches), or if no
    /// shoulder point lies between the chord and `b_1`.
    pub fn segment(&self, p0: DVec2, p2: DVec2) -> Result<RationalBezierCurve<DVec2>> {
        check_finite("arc end points", &[p0, p2])?;
        let scale = 1.0 + p0.length_squared().max(p2.length_squared());
        let coef = [self.a, self.b, self.c, self.d, self.e, self.f]
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        for p in [p0, p2] {
            if self.value(p).abs() > 1e-10 * coef * scale {
                return Err(Error::Degenerate {
                    what: "an arc end point is not on the conic",
                });
            }
        }
        let (g0, g2) = (self.gradient(p0), self.gradient(p2));
        let (t0, t2) = (DVec2::new(g0.y, -g0.x), DVec2::new(g2.y, -g2.x));
        // p0 + α t0 = p2 + β t2
        let den = t0.perp_dot(t2);
        if den.abs() <= 1e-12 * t0.length() * t2.length() {
            return Err(Error::Degenerate {
                what: "parallel end tangents: split the arc",
            });
        }
        let alpha = (p2 - p0).perp_dot(t2) / den;
        let b1 = p0 + t0 * alpha;
        let m = (p0 + p2) * 0.5;
        // G(m + s (b1 − m)) = A s² + B s + C
        let dir = b1 - m;
        let qa = self.a * dir.x * dir.x + self.b * dir.x * dir.y + self.c * dir.y * dir.y;
        let qb = self.gradient(m).dot(dir);
        let qc = self.value(m);
        let s = quadratic_root_in_unit(qa, qb, qc).ok_or(Error::Degenerate {
            what: "no conic point between the chord and the tangent meet",
        })?;
        RationalBezierCurve::new(
            alloc::vec![p0, b1, p2],
            alloc::vec![1.0, s / (1.0 - s), 1.0],
        )
    }
}

/// A root of `A s² + B s + C` in the open interval (0, 1), if any (the one
/// nearest to ½ when there are two).
fn quadratic_root_in_unit(a: f64, b: f64, c: f64) -> Option<f64> {
    let roots: Vec<f64> = if a.abs() <= 1e-300 {
        if b == 0.0 {
            Vec::new()
        } else {
            alloc::vec![-c / b]
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 {
            Vec::new()
        } else {
            let sq = crate::math::sqrt(disc);
            // numerically stable pair
            let q = -0.5 * (b + if b >= 0.0 { sq } else { -sq });
            let mut r = Vec::new();
            if q != 0.0 {
                r.push(c / q);
            }
            r.push(q / a);
            r
        }
    };
    roots
        .into_iter()
        .filter(|s| *s > 0.0 && *s < 1.0)
        .min_by(|x, y| (x - 0.5).abs().total_cmp(&(y - 0.5).abs()))
}

/// The exact circular arc of one rational quadratic: centre `center`,
/// radius `r`, from angle `start` sweeping `sweep` (radians, either sign,
/// `0 < |sweep| < π`): `b_1 = c + r/cos(φ/2)·(cos(θ+φ/2), sin(θ+φ/2))`,
/// `w_1 = cos(φ/2)` (lecture L2362; chapter L1129 with the corrected weight:
/// `cos(θ/2)` of the *central* angle, equivalently `sin(α/2)` of the angle at `b_1`).
///
/// ```
/// use casteljau::curve::conic::circular_arc;
/// use glam::DVec2;
/// let q = circular_arc(DVec2::ZERO, 1.0, 0.0, std::f64::consts::FRAC_PI_2)?;
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// assert!((q.eval(0.5) - DVec2::new(s, s)).length() < 1e-15); // lecture: R(½) = (√2/2, √2/2)
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] for a non-positive
/// radius or `|sweep| ∉ (0, π)` (at π the end tangents are parallel).
pub fn circular_arc(
    center: DVec2,
    r: f64,
    start: f64,
    sweep: f64,
) -> Result<RationalBezierCurve<DVec2>> {
    check_finite("centre", &[center])?;
    check_scalars("arc", &[r, start, sweep])?;
    if r <= 0.0 {
        return Err(Error::ParameterOutOfRange {
            what: "radius",
            value: r,
        });
    }
    if !(sweep.abs() > 0.0 && sweep.abs() < core::f64::consts::PI) {
        return Err(Error::ParameterOutOfRange {
            what: "sweep of one arc segment (must be in (0, π))",
            value: sweep,
        });
    }
    let (s0, c0) = crate::math::sin_cos(start);
    let (s2, c2) = crate::math::sin_cos(start + sweep);
    let (sm, cm) = crate::math::sin_cos(start + 0.5 * sweep);
    let w1 = crate::math::sin_cos(0.5 * sweep).1;
    let b0 = center + DVec2::new(c0, s0) * r;
    let b2 = center + DVec2::new(c2, s2) * r;
    let b1 = center + DVec2::new(cm, sm) * (r / w1);
    RationalBezierCurve::new(alloc::vec![b0, b1, b2], alloc::vec![1.0, w1, 1.0])
}

/// A circular arc of any sweep `0 < |sweep| ≤ 2π` as a C1 rational
/// quadratic spline of `⌈|sweep|/(π/2)⌉` equal arcs over `[0, k]`.
///
/// ```
/// use casteljau::curve::conic::{arc_spline, circle};
/// use glam::DVec2;
/// let s = arc_spline(DVec2::ZERO, 1.0, 0.0, 3.0 * std::f64::consts::FRAC_PI_2)?;
/// assert_eq!(s.len(), 3);
/// assert!((s.eval(3.0) - DVec2::new(0.0, -1.0)).length() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`circular_arc`], with `|sweep| ≤ 2π`.
pub fn arc_spline(
    center: DVec2,
    r: f64,
    start: f64,
    sweep: f64,
) -> Result<RationalBezierSpline<DVec2>> {
    check_scalar("sweep", sweep)?;
    let tau = 2.0 * core::f64::consts::PI;
    if !(sweep.abs() > 0.0 && sweep.abs() <= tau) {
        return Err(Error::ParameterOutOfRange {
            what: "arc sweep (must be in (0, 2π])",
            value: sweep,
        });
    }
    let k = crate::math::ceil(sweep.abs() / (0.5 * core::f64::consts::PI)).max(1.0) as usize;
    arc_pieces(center, r, start, sweep, k)
}

/// The full circle from `segments ≥ 3` equal arcs (lecture L2366-L2370
/// with 4; 3 is the fewest possible, each arc below π).
///
/// ```
/// use casteljau::curve::conic::{arc_spline, circle};
/// use glam::DVec2;
/// let c = circle(DVec2::new(1.0, 0.0), 2.0, 3)?;
/// assert_eq!(c.len(), 3);
/// assert!(((c.eval(1.7) - DVec2::new(1.0, 0.0)).length() - 2.0).abs() < 1e-14);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::ParameterOutOfRange`] for fewer than 3 segments or a bad radius;
/// [`Error::TooLarge`] for more than [`MAX_CIRCLE_SEGMENTS`].
pub fn circle(center: DVec2, r: f64, segments: usize) -> Result<RationalBezierSpline<DVec2>> {
    if segments < 3 {
        return Err(Error::ParameterOutOfRange {
            what: "circle segments (at least 3)",
            value: segments as f64,
        });
    }
    if segments > MAX_CIRCLE_SEGMENTS {
        return Err(Error::TooLarge {
            what: "circle segments",
            requested: segments,
        });
    }
    arc_pieces(center, r, 0.0, 2.0 * core::f64::consts::PI, segments)
}

/// The most arcs [`circle`] makes a circle of (2^16).
pub const MAX_CIRCLE_SEGMENTS: usize = 1 << 16;

fn arc_pieces(
    center: DVec2,
    r: f64,
    start: f64,
    sweep: f64,
    k: usize,
) -> Result<RationalBezierSpline<DVec2>> {
    let step = sweep / k as f64;
    let mut segs = Vec::with_capacity(k);
    let mut prev_end: Option<DVec2> = None;
    for i in 0..k {
        let arc = circular_arc(center, r, start + step * i as f64, step)?;
        // Share the join points exactly.
        let mut p = arc.points().to_vec();
        if let Some(e) = prev_end {
            p[0] = e;
        }
        if i + 1 == k && (sweep.abs() - 2.0 * core::f64::consts::PI).abs() < 1e-15 {
            p[2] = segs
                .first()
                .map_or(p[2], |s: &RationalBezierCurve<DVec2>| s.points()[0]);
        }
        prev_end = Some(p[2]);
        segs.push(RationalBezierCurve::with_interval(
            p,
            arc.weights().to_vec(),
            Interval::new(i as f64, (i + 1) as f64)?,
        )?);
    }
    RationalBezierSpline::new(segs)
}

/// The ellipse with centre `center`, semi-axes `a, b > 0` and the first
/// axis at angle `rotation`: the affine image of the unit circle of four
/// arcs (rational curves are affinely invariant, lecture §5.1.1.5).
///
/// ```
/// use casteljau::curve::conic::ellipse;
/// use glam::DVec2;
/// let e = ellipse(DVec2::ZERO, 3.0, 2.0, 0.0)?;
/// let p = e.eval(0.7);
/// assert!((p.x * p.x / 9.0 + p.y * p.y / 4.0 - 1.0).abs() < 1e-14);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] for non-positive axes.
pub fn ellipse(
    center: DVec2,
    a: f64,
    b: f64,
    rotation: f64,
) -> Result<RationalBezierSpline<DVec2>> {
    check_finite("centre", &[center])?;
    check_scalars("ellipse", &[a, b, rotation])?;
    if a <= 0.0 || b <= 0.0 {
        return Err(Error::ParameterOutOfRange {
            what: "semi-axis",
            value: a.min(b),
        });
    }
    let (s, c) = crate::math::sin_cos(rotation);
    let map = |p: DVec2| center + DVec2::new(c * a * p.x - s * b * p.y, s * a * p.x + c * b * p.y);
    let unit = circle(DVec2::ZERO, 1.0, 4)?;
    let segs = unit
        .segments()
        .iter()
        .map(|q| {
            RationalBezierCurve::with_interval(
                q.points().iter().map(|p| map(*p)).collect(),
                q.weights().to_vec(),
                q.domain(),
            )
        })
        .collect::<Result<Vec<_>>>()?;
    RationalBezierSpline::new(segs)
}

/// The branch `x > 0` of the hyperbola `x²/a² − y²/b² = 1` for
/// `t ∈ [t0, t1] ⊂ (−1, 1)`, in the chapter's form (A.8):
/// `(a(1 + t²), 2bt) / (1 − t²)`, as a rational quadratic reparametrized to
/// `[0, 1]` (its homogeneous polynomial converted to Bézier form).
///
/// ```
/// use casteljau::curve::conic::hyperbola_branch;
/// let h = hyperbola_branch(1.0, 2.0, -0.5, 0.8)?;
/// let p = h.eval(0.3);
/// assert!((p.x * p.x - p.y * p.y / 4.0 - 1.0).abs() < 1e-13);
/// assert_eq!(h.conic_type()?, casteljau::curve::rational::ConicType::Hyperbola);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] for non-positive
/// axes or `t` outside `(−1, 1)`; [`Error::InvalidInterval`] unless `t0 < t1`.
pub fn hyperbola_branch(a: f64, b: f64, t0: f64, t1: f64) -> Result<RationalBezierCurve<DVec2>> {
    check_scalars("hyperbola", &[a, b, t0, t1])?;
    if a <= 0.0 || b <= 0.0 {
        return Err(Error::ParameterOutOfRange {
            what: "semi-axis",
            value: a.min(b),
        });
    }
    for t in [t0, t1] {
        if !(t > -1.0 && t < 1.0) {
            return Err(Error::ParameterOutOfRange {
                what: "hyperbola parameter (must be in (−1, 1))",
                value: t,
            });
        }
    }
    let d = Interval::new(t0, t1)?;
    let h = MonomialCurve::new(alloc::vec![
        DVec3::new(a, 0.0, 1.0),
        DVec3::new(0.0, 2.0 * b, 0.0),
        DVec3::new(a, 0.0, -1.0),
    ])?;
    let bez = BezierCurve::from_monomial(&h, d)?.with_domain(Interval::UNIT);
    RationalBezierCurve::from_homogeneous(bez)
}

impl ConicType {
    /// The type of a rational quadratic with weights `w0, w1, w2` (lecture
    /// Thm. 5.2): from `κ = w1²/(w0 w2)`, as [`RationalBezierCurve::conic_type`].
    ///
    /// ```
    /// use casteljau::curve::rational::ConicType;
    /// assert_eq!(ConicType::of_weights(1.0, 0.5, 1.0)?, ConicType::Ellipse);
    /// assert_eq!(ConicType::of_weights(1.0, 1.0, 1.0)?, ConicType::Parabola);
    /// assert_eq!(ConicType::of_weights(1.0, 2.0, 1.0)?, ConicType::Hyperbola);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Degenerate`] if `w0 w2 ≤ 0` or `w1 = 0`.
    pub fn of_weights(w0: f64, w1: f64, w2: f64) -> Result<ConicType> {
        check_scalars("weights", &[w0, w1, w2])?;
        if w0 * w2 <= 0.0 || w1 == 0.0 {
            return Err(Error::Degenerate {
                what: "not a proper conic arc",
            });
        }
        let kappa = w1 * w1 / (w0 * w2);
        Ok(if kappa < 1.0 {
            ConicType::Ellipse
        } else if kappa == 1.0 {
            ConicType::Parabola
        } else {
            ConicType::Hyperbola
        })
    }
}
