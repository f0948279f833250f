//! The B-spline and NURBS surfaces users build from curves: extrusion, the
//! ruled surface between two curves, skinning (lofting) through sections,
//! and the surfaces of revolution (cylinder, sphere, torus among them).

use alloc::vec::Vec;

use super::BSplineSurface;
use super::ops::missing_knots;
use crate::curve::bspline::{BSplineCurve, KnotVector, interpolate, knots_by_averaging};
use crate::curve::nurbs::NurbsCurve;
use crate::error::{Error, Result};
use crate::surface::nurbs::NurbsSurface;
use crate::vector::Vector;
use glam::{DVec2, DVec3};

/// The curves made compatible: the same degree (the highest, by
/// elevation) and the same knots (the union, by refinement); they must
/// share their domain.
fn compatible<V: Vector>(curves: &[BSplineCurve<V>]) -> Result<Vec<BSplineCurve<V>>> {
    let Some(first) = curves.first() else {
        return Err(Error::TooShort {
            what: "curves",
            needed: 1,
            got: 0,
        });
    };
    let d = first.domain();
    if let Some(c) = curves.iter().find(|c| c.domain() != d) {
        return Err(Error::InvalidInterval {
            start: c.domain().start(),
            end: c.domain().end(),
        });
    }
    let degree = curves.iter().map(BSplineCurve::degree).max().unwrap_or(0);
    let mut out: Vec<BSplineCurve<V>> = curves
        .iter()
        .map(|c| {
            let mut c = c.clone();
            while c.degree() < degree {
                c = c.elevate()?;
            }
            Ok(c)
        })
        .collect::<Result<_>>()?;
    // the union of the knots: every curve gets what any other has beyond it
    for k in 0..out.len() {
        for l in 0..out.len() {
            let extra = missing_knots(out[k].knots(), out[l].knots());
            if !extra.is_empty() {
                out[k] = out[k].refine(&extra)?;
            }
        }
    }
    Ok(out)
}

impl<V: Vector> BSplineSurface<V> {
    /// The curve `c` swept along `dir`: `F(u, v) = c(u) + v·dir` for
    /// `v ∈ [0, 1]` (degree 1 in `v`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite direction.
    pub fn extrusion(c: &BSplineCurve<V>, dir: V) -> Result<Self> {
        crate::vector::check_finite("extrusion direction", &[dir])?;
        let kv = KnotVector::clamped(2, 1, 0.0, 1.0)?;
        let net = c.points().iter().flat_map(|p| [*p, *p + dir]).collect();
        BSplineSurface::new(c.knots().clone(), kv, net)
    }

    /// The ruled surface `F(u, v) = (1 − v) a(u) + v b(u)` between two
    /// curves on the same domain (made compatible first: the same degree
    /// and knots).
    ///
    /// # Errors
    /// [`Error::InvalidInterval`] for curves on different domains; as
    /// [`BSplineCurve::elevate`] and [`BSplineCurve::refine`].
    pub fn ruled(a: &BSplineCurve<V>, b: &BSplineCurve<V>) -> Result<Self> {
        let c = compatible(&[a.clone(), b.clone()])?;
        let kv = KnotVector::clamped(2, 1, 0.0, 1.0)?;
        let net = c[0]
            .points()
            .iter()
            .zip(c[1].points())
            .flat_map(|(p, q)| [*p, *q])
            .collect();
        BSplineSurface::new(c[0].knots().clone(), kv, net)
    }

    /// The surface of degree `q` in `v` through the section curves (on one
    /// domain, in order): the sections are made compatible, their `v`
    /// parameters are the averages over the control points of the chordal
    /// parameters, the `v` knots the averages of those (lecture §4.6), and
    /// every column of control points is interpolated across the sections.
    /// `F(u, v_k)` is section `k`.
    ///
    /// # Errors
    /// [`Error::TooShort`] for fewer than `q + 1` sections; as
    /// [`crate::curve::bspline::interpolate`]; [`Error::Coincident`] for two
    /// equal consecutive sections.
    pub fn skin(sections: &[BSplineCurve<V>], q: usize) -> Result<Self> {
        if sections.len() <= q || q == 0 {
            return Err(Error::TooShort {
                what: "sections for the degree",
                needed: q.max(1).saturating_add(1),
                got: sections.len(),
            });
        }
        let c = compatible(sections)?;
        if let Some(s) = (1..c.len()).find(|&s| c[s].points() == c[s - 1].points()) {
            return Err(Error::Coincident {
                what: "sections",
                index: s,
            });
        }
        let rows = c[0].points().len();
        let k = c.len();
        // the chordal parameters of each control point's path, averaged
        let mut params = alloc::vec![0.0; k];
        for i in 0..rows {
            let d: Vec<f64> = (1..k)
                .map(|s| Vector::norm(c[s].points()[i] - c[s - 1].points()[i]))
                .collect();
            let total: f64 = d.iter().sum();
            if total > 0.0 {
                let mut acc = 0.0;
                for s in 1..k {
                    acc += d[s - 1] / total;
                    params[s] += acc / rows as f64;
                }
            } else {
                for (s, p) in params.iter_mut().enumerate() {
                    *p += s as f64 / (k - 1) as f64 / rows as f64;
                }
            }
        }
        params[k - 1] = 1.0;
        if let Some(s) = params.windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::Coincident {
                what: "sections",
                index: s + 1,
            });
        }
        let kv = knots_by_averaging(&params, q)?;
        let mut net = alloc::vec![V::zero(); rows * k];
        for i in 0..rows {
            let col: Vec<V> = c.iter().map(|s| s.points()[i]).collect();
            let curve = interpolate(&col, &params, q, Some(kv.clone()))?;
            net[i * k..(i + 1) * k].copy_from_slice(curve.points());
        }
        BSplineSurface::new(c[0].knots().clone(), kv, net)
    }
}

/// A point `(x, y)` of the plane with its weight.
type Weighted = (f64, f64, f64);

/// The nine points and weights of the full NURBS circle of radius 1
/// (degree 2, knots `0, 0, 0, ¼, ¼, ½, ½, ¾, ¾, 1, 1, 1`).
fn unit_circle() -> Result<(KnotVector, [Weighted; 9])> {
    let s = core::f64::consts::FRAC_1_SQRT_2;
    let knots = KnotVector::new(
        alloc::vec![
            0.0, 0.0, 0.0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1.0, 1.0, 1.0
        ],
        2,
    )?;
    Ok((
        knots,
        [
            (1.0, 0.0, 1.0),
            (1.0, 1.0, s),
            (0.0, 1.0, 1.0),
            (-1.0, 1.0, s),
            (-1.0, 0.0, 1.0),
            (-1.0, -1.0, s),
            (0.0, -1.0, 1.0),
            (1.0, -1.0, s),
            (1.0, 0.0, 1.0),
        ],
    ))
}

impl NurbsSurface<DVec3> {
    /// The surface of revolution of the profile `(r, z) = profile(v)` (a
    /// NURBS curve in the half-plane `r ≥ 0`) about the z-axis, a full turn
    /// in `u`: the tensor product of the NURBS circle and the profile
    /// (lecture §7.1), points `(r_j x_i, r_j y_i, z_j)` with weights
    /// `ω_i w_j`.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] for a profile point with `r < 0`.
    pub fn revolution(profile: &NurbsCurve<DVec2>) -> Result<Self> {
        if let Some(p) = profile.points().iter().find(|p| p.x < 0.0) {
            return Err(Error::ParameterOutOfRange {
                what: "profile radius (must be at least 0)",
                value: p.x,
            });
        }
        let (ku, circle) = unit_circle()?;
        let mut points = Vec::with_capacity(9 * profile.points().len());
        let mut weights = Vec::with_capacity(points.capacity());
        for &(x, y, om) in &circle {
            for (p, w) in profile.points().iter().zip(profile.weights()) {
                points.push(DVec3::new(p.x * x, p.x * y, p.y));
                weights.push(om * w);
            }
        }
        NurbsSurface::new(ku, profile.knots().clone(), points, weights)
    }

    /// The sphere of radius `r` about the origin: the half circle from the
    /// south pole to the north pole turned about the z-axis.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] unless `r > 0` is finite.
    pub fn sphere(r: f64) -> Result<Self> {
        if !(r > 0.0 && r.is_finite()) {
            return Err(Error::ParameterOutOfRange {
                what: "sphere radius",
                value: r,
            });
        }
        let half = NurbsCurve::arc(
            DVec2::ZERO,
            r,
            -core::f64::consts::FRAC_PI_2,
            core::f64::consts::PI,
        )?;
        // the arc's end points lie on the axis up to rounding of cos(±π/2)
        let pts: Vec<DVec2> = half
            .points()
            .iter()
            .map(|p| DVec2::new(if p.x.abs() < 1e-12 * r { 0.0 } else { p.x }, p.y))
            .collect();
        let profile = NurbsCurve::new(half.knots().clone(), pts, half.weights().to_vec())?;
        Self::revolution(&profile)
    }

    /// The torus with radii `major > minor > 0` about the z-axis.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] unless `major > minor > 0` are finite.
    pub fn torus(major: f64, minor: f64) -> Result<Self> {
        if !(minor > 0.0 && major > minor && major.is_finite()) {
            return Err(Error::ParameterOutOfRange {
                what: "torus radii (major > minor > 0)",
                value: minor,
            });
        }
        Self::revolution(&NurbsCurve::circle(DVec2::new(major, 0.0), minor)?)
    }

    /// The cylinder of radius `r` from `z = 0` to `z = h`.
    ///
    /// # Errors
    /// [`Error::ParameterOutOfRange`] unless `r > 0` and `h ≠ 0` are finite.
    pub fn cylinder(r: f64, h: f64) -> Result<Self> {
        if !(r > 0.0 && r.is_finite() && h != 0.0 && h.is_finite()) {
            return Err(Error::ParameterOutOfRange {
                what: "cylinder radius and height",
                value: r,
            });
        }
        let line = NurbsCurve::new(
            KnotVector::clamped(2, 1, 0.0, 1.0)?,
            alloc::vec![DVec2::new(r, 0.0), DVec2::new(r, h)],
            alloc::vec![1.0, 1.0],
        )?;
        Self::revolution(&line)
    }
}
