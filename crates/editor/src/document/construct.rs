//! Surfaces made from a planar curve of the scene (lecture §7.1): the
//! surface of revolution of the curve as a profile `(r, z) = (x, y)` about
//! the z-axis, and the extrusion of the curve, lying in the plane z = 0,
//! along z. The extrusion keeps the curve's degree, knots and weights in
//! `u`; the revolution has them in `v`, the circle in `u`. The loft
//! (skinning) of several curves passes through each of them in turn.

use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::NurbsSurface;
use casteljau::{BSplineCurve, KnotVector, NurbsCurve};

use super::kind::{Refused, refuse};
use super::kinds::{SceneObject, SurfaceObject};

/// Object `o` as a planar NURBS curve: a Bézier curve on clamped knots
/// without interior values, a Bézier spline as the B-spline of its
/// segments, a B-spline with unit weights.
///
/// # Errors
/// [`Refused`] for an object that is not a planar curve.
pub fn planar_nurbs(o: &SceneObject) -> Result<NurbsCurve<DVec2>, Refused> {
    let unit = |c: BSplineCurve<DVec2>| {
        let n = c.points().len();
        NurbsCurve::new(c.knots().clone(), c.points().to_vec(), vec![1.0; n])
    };
    Ok(match o {
        SceneObject::Nurbs(n) => n.curve.clone(),
        SceneObject::BSpline(b) => unit(b.curve.clone())?,
        SceneObject::Bezier(b) => {
            let pts = b.curve.points().to_vec();
            let d = b.curve.domain();
            let k = KnotVector::clamped(pts.len(), pts.len() - 1, d.start(), d.end())?;
            NurbsCurve::new(k, pts.clone(), vec![1.0; pts.len()])?
        }
        SceneObject::BezierSpline(s) => unit(BSplineCurve::from_bezier_spline(&s.spline)?)?,
        _ => return refuse("select a planar curve (Bézier, B-spline or NURBS) first"),
    })
}

/// The surface of revolution of planar curve `o` about the z-axis, its
/// points `(x, y)` read as `(r, z)`.
///
/// # Errors
/// [`Refused`]: not a planar curve, a point left of the axis (`x < 0`).
pub fn revolved(o: &SceneObject) -> Result<SceneObject, Refused> {
    let profile = planar_nurbs(o)?;
    if profile.points().iter().any(|p| p.x < 0.0) {
        return refuse(
            "a profile to revolve must lie right of the axis (x ≥ 0 for every control point): move it, or mirror it",
        );
    }
    let s = NurbsSurface::revolution(&profile)?;
    Ok(SurfaceObject::new(format!("{} revolved", o.name()), s).into())
}

/// The extrusion of planar curve `o` (in the plane z = 0) along z by
/// `height`: the rows `P_i` and `P_i + height·z`, each with the curve's
/// weight, so that every isoparametric curve `v = const` is the curve
/// lifted (degree 1 in `v`).
///
/// # Errors
/// [`Refused`]: not a planar curve, a height that is zero or not finite.
pub fn extruded(o: &SceneObject, height: f64) -> Result<SceneObject, Refused> {
    if !(height.is_finite() && height != 0.0) {
        return refuse("the extrusion height must be finite and not zero");
    }
    let c = planar_nurbs(o)?;
    let mut points = Vec::with_capacity(2 * c.points().len());
    let mut weights = Vec::with_capacity(2 * c.points().len());
    for (p, w) in c.points().iter().zip(c.weights()) {
        points.extend([p.extend(0.0), p.extend(height)]);
        weights.extend([*w, *w]);
    }
    let kv = KnotVector::clamped(2, 1, 0.0, 1.0)?;
    let s = NurbsSurface::new(c.knots().clone(), kv, points, weights)?;
    Ok(SurfaceObject::new(format!("{} extruded", o.name()), s).into())
}

/// Object `o` as a section to loft through: a space curve as it is, a
/// planar curve lifted to the plane `z = height`; every section on the
/// domain `[0, 1]`.
///
/// # Errors
/// [`Refused`]: not a curve; a NURBS curve with weights other than 1 (the
/// loft is a B-spline surface).
fn section(o: &SceneObject, height: f64) -> Result<BSplineCurve<DVec3>, Refused> {
    let c = match o {
        SceneObject::SpaceCurve(b) => b.curve.clone(),
        _ => {
            let c = planar_nurbs(o).map_err(|_| {
                Refused(format!(
                    "{}: only curves are lofted (Bézier, B-spline, NURBS, space curves)",
                    o.name()
                ))
            })?;
            if c.weights().iter().any(|w| *w != 1.0) {
                return refuse(&format!(
                    "{}: a NURBS curve with weights other than 1 is not lofted (the loft is a B-spline surface)",
                    o.name()
                ));
            }
            let points = c.points().iter().map(|p| p.extend(height)).collect();
            BSplineCurve::new(c.knots().clone(), points)?
        }
    };
    Ok(c.with_domain(casteljau::Interval::UNIT)?)
}

/// The loft (a skinned surface: chapter §6.16's lofted surface through
/// more than two curves; lecture §7.1) of degree up to `degree` across
/// the curves `sections`, in their order: planar curves are stacked in the
/// planes `z = k·spacing` (`k` the section's place), space curves stay
/// where they are; the sections are made compatible (one degree, one knot
/// vector) and every column of their control points interpolated, so that
/// the surface passes through each section in turn.
///
/// # Errors
/// [`Refused`]: fewer than two sections, a spacing that is not finite, a
/// section that is not a curve or is rational, two equal consecutive
/// sections.
pub fn lofted(
    sections: &[&SceneObject],
    spacing: f64,
    degree: usize,
) -> Result<SceneObject, Refused> {
    if sections.len() < 2 {
        return refuse("pick at least two curves to loft through");
    }
    if !spacing.is_finite() {
        return refuse("the spacing of the sections must be finite");
    }
    let curves = sections
        .iter()
        .enumerate()
        .map(|(k, o)| section(o, k as f64 * spacing))
        .collect::<Result<Vec<_>, _>>()?;
    let q = degree.clamp(1, sections.len() - 1);
    let s = casteljau::surface::BSplineSurface::skin(&curves, q)?;
    let n = s.net().len();
    let s = NurbsSurface::new(
        s.knots_u().clone(),
        s.knots_v().clone(),
        s.net().to_vec(),
        vec![1.0; n],
    )?;
    Ok(SurfaceObject::new(format!("loft of {} curves", sections.len()), s).into())
}

/// A flat bicubic B-spline surface of 5 × 5 points, `size` wide, in the
/// plane z = 0 about `centre`: a plane to pull into shape.
///
/// # Errors
/// A size that is not positive and finite.
pub fn plane(centre: DVec3, size: f64) -> Result<SceneObject, Refused> {
    if !(size.is_finite() && size > 0.0) {
        return refuse("the plane's size must be positive");
    }
    let k = KnotVector::clamped(5, 3, 0.0, 1.0)?;
    let points = (0..25)
        .map(|n| {
            let (i, j) = ((n / 5) as f64 / 4.0 - 0.5, (n % 5) as f64 / 4.0 - 0.5);
            centre + DVec3::new(i * size, j * size, 0.0)
        })
        .collect();
    let s = NurbsSurface::new(k.clone(), k, points, vec![1.0; 25])?;
    Ok(SurfaceObject::new("plane", s).into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::document::gallery::gallery;
    use casteljau::surface::ParamSurface;

    #[test]
    fn a_loft_passes_through_its_sections_in_their_planes() {
        let g = gallery();
        let (bezier, bspline, circle, helix) =
            (&g.objects[0], &g.objects[1], &g.objects[2], &g.objects[3]);
        let SceneObject::Surface(s) = lofted(&[bezier, bspline, helix], 2.0, 3).unwrap() else {
            panic!("a loft is a surface");
        };
        // degree 2 across three sections; along u the higher degree, 3
        assert_eq!(s.surface.degree(), (3, 2));
        let (du, dv) = s.surface.domain();
        // F(u, 0) is the Bézier curve in the plane z = 0, F(u, 1) the helix
        let (c0, c2) = (section(bezier, 0.0).unwrap(), section(helix, 4.0).unwrap());
        for k in 0..=10 {
            let u = du.global(k as f64 / 10.0);
            assert!((s.surface.eval(u, dv.start()) - c0.eval(u)).length() < 1e-12);
            assert!((s.surface.eval(u, dv.end()) - c2.eval(u)).length() < 1e-12);
        }
        // the B-spline in the middle lies in the plane z = 2, on some v
        let c1 = section(bspline, 2.0).unwrap();
        let v1 = (0..=2000)
            .map(|k| dv.global(k as f64 / 2000.0))
            .min_by(|a, b| {
                let e = |v: f64| (s.surface.eval(0.5, v) - c1.eval(0.5)).length();
                e(*a).total_cmp(&e(*b))
            })
            .unwrap();
        assert!((s.surface.eval(0.5, v1) - c1.eval(0.5)).length() < 1e-3);
        // refusals: too few, a circle (rational), a surface, the same
        // curve twice in the same place, a spacing that is not finite
        assert!(lofted(&[bezier], 1.0, 3).is_err());
        let e = lofted(&[bezier, circle], 1.0, 3).unwrap_err().to_string();
        assert!(e.contains("weights other than 1"), "{e}");
        let patch = crate::document::gallery::surface_patch().unwrap();
        assert!(lofted(&[bezier, &patch], 1.0, 3).is_err());
        assert!(lofted(&[helix, helix], 1.0, 1).is_err());
        assert!(lofted(&[bezier, bspline], f64::NAN, 1).is_err());
    }

    #[test]
    fn revolving_the_gallery_curves_keeps_their_profile() {
        let g = gallery();
        // the NURBS circle lies partly left of the axis: refused
        for o in g.objects.iter() {
            let Ok(c) = planar_nurbs(o) else {
                assert!(o.curve2().is_none(), "{}", o.name());
                continue;
            };
            let shifted = {
                // moved right of the axis, the profile revolves
                let dx = 1.0 - c.points().iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
                let pts: Vec<DVec2> = c
                    .points()
                    .iter()
                    .map(|p| *p + DVec2::new(dx, 0.0))
                    .collect();
                SceneObject::Nurbs(crate::document::NurbsObject::new(
                    "profile",
                    NurbsCurve::new(c.knots().clone(), pts, c.weights().to_vec()).unwrap(),
                ))
            };
            let SceneObject::Surface(s) = revolved(&shifted).unwrap() else {
                panic!("a surface")
            };
            let prof = planar_nurbs(&shifted).unwrap();
            let (du, dv) = s.surface.domain();
            for k in 0..=8 {
                let v = dv.global(f64::from(k) / 8.0);
                let p = prof.eval(prof.domain().global(f64::from(k) / 8.0));
                let q = s.surface.eval(du.global(0.3), v);
                assert!(
                    ((q.x * q.x + q.y * q.y).sqrt() - p.x).abs() < 1e-12,
                    "{}",
                    o.name()
                );
                assert!((q.z - p.y).abs() < 1e-12);
            }
        }
        let circle = g
            .objects
            .iter()
            .find(|o| o.name() == "NURBS circle")
            .unwrap();
        assert!(revolved(circle).is_err(), "left of the axis");
    }

    #[test]
    fn an_extrusion_lifts_the_curve_and_a_plane_is_flat() {
        let g = gallery();
        let o = g.objects.get(1).unwrap();
        let c = o.curve2().unwrap();
        let SceneObject::Surface(s) = extruded(o, 2.5).unwrap() else {
            panic!("a surface")
        };
        let (du, _) = s.surface.domain();
        for k in 0..=10 {
            let x = f64::from(k) / 10.0;
            let p = c.eval(c.domain().global(x));
            for v in [0.0, 0.4, 1.0] {
                let q = s.surface.eval(du.global(x), v);
                assert!((q - p.extend(2.5 * v)).length() < 1e-12);
            }
        }
        assert!(extruded(o, 0.0).is_err() && extruded(o, f64::NAN).is_err());
        let SceneObject::Surface(p) = plane(DVec3::new(1.0, 2.0, 3.0), 4.0).unwrap() else {
            panic!()
        };
        assert!(p.surface.points().iter().all(|q| q.z == 3.0));
        assert_eq!(p.surface.eval(0.5, 0.5), DVec3::new(1.0, 2.0, 3.0));
        assert!(plane(DVec3::ZERO, -1.0).is_err());
        // not a curve
        assert!(extruded(&SceneObject::Surface(p.clone()), 1.0).is_err());
    }
}
