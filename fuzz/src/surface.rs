//! Surfaces and trimming contours: tensor-product Bézier, rational, B-spline
//! and NURBS patches, Gregory patches, the constructions (extrusion, ruled,
//! skinned, revolved, quadrics), fitting, and trimmed surfaces (lecture ch. 7).

use arbitrary::Arbitrary;
use casteljau::curve::bspline::Parametrization;
use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::{
    BSplineSurface, BezierPatch, Contour, Direction, GregoryPatch, NurbsSurface, ParamSurfaceDeriv,
    RationalBezierPatch, TrimmedSurface, curvature, fundamental_forms, surface_normal,
};
use casteljau::{BSplineCurve, KnotVector, NurbsCurve};

use crate::{Count, Num, P2, P3, Small, finite, nums, ok, points2, points3};

/// How a surface is made.
#[derive(Debug, Arbitrary)]
pub enum Shape {
    Bezier(Small, Vec<P3>),
    Rational(Small, Vec<(P3, Num)>),
    BSpline(Count, Count, Small, Vec<P3>),
    Nurbs(Count, Count, Small, Vec<(P3, Num)>),
    Gregory(Small, Vec<P3>),
    Sphere(Num),
    Torus(Num, Num),
    Cylinder(Num, Num),
    Extrusion(Count, Vec<P3>, P3),
    Ruled(Count, Vec<P3>, Vec<P3>),
    Skin(Count, Vec<Vec<P3>>, Count),
    Revolution(Count, Vec<(P2, Num)>),
    RationalRevolution(Vec<(Num, Num)>, Vec<Num>),
    HeightField(Small, Vec<Num>),
    InterpolateGrid(Small, Vec<P3>, Count, Count),
    FitScattered(Vec<(Num, Num, P3)>, Count, Count, Count, Count),
}

/// A dynamic surface.
pub type Surface = Box<dyn ParamSurfaceDeriv<Point = DVec3>>;

fn rows<T: Clone>(v: &[T], r: Small) -> Option<Vec<Vec<T>>> {
    let r = r.0.max(1);
    let c = v.len() / r;
    (c > 0).then(|| v.chunks(c).take(r).map(<[T]>::to_vec).collect())
}

fn curve(n: Count, p: &[P3]) -> Option<BSplineCurve<DVec3>> {
    let t = ok(KnotVector::clamped(p.len(), n.0, 0.0, 1.0))?;
    ok(BSplineCurve::new(t, points3(p)))
}

fn bspline(p: Count, q: Count, r: Small, v: &[P3]) -> Option<BSplineSurface<DVec3>> {
    let grid = rows(v, r)?;
    let (m, n) = (grid.len(), grid[0].len());
    let ku = ok(KnotVector::clamped(m, p.0, 0.0, 1.0))?;
    let kv = ok(KnotVector::clamped(n, q.0, 0.0, 1.0))?;
    ok(BSplineSurface::new(
        ku,
        kv,
        grid.concat().iter().map(|p| p.get()).collect(),
    ))
}

/// The Bézier patch of a shape, when it is one.
pub fn bezier(s: &Shape) -> Option<BezierPatch<DVec3>> {
    match s {
        Shape::Bezier(r, v) => ok(BezierPatch::new(rows(&points3(v), *r)?)),
        _ => None,
    }
}

/// Builds the surface of a shape (refused shapes are `None`).
pub fn build(s: &Shape) -> Option<Surface> {
    Some(match s {
        Shape::Bezier(..) => Box::new(bezier(s)?),
        Shape::Rational(r, v) => {
            let g = rows(v, *r)?;
            let pts = g
                .iter()
                .map(|row| row.iter().map(|(p, _)| p.get()).collect())
                .collect();
            let w = g
                .iter()
                .map(|row| row.iter().map(|(_, w)| w.0).collect())
                .collect();
            Box::new(ok(RationalBezierPatch::new(pts, w))?)
        }
        Shape::BSpline(p, q, r, v) => Box::new(bspline(*p, *q, *r, v)?),
        Shape::Nurbs(p, q, r, v) => {
            let g = rows(v, *r)?;
            let (m, n) = (g.len(), g[0].len());
            let ku = ok(KnotVector::clamped(m, p.0, 0.0, 1.0))?;
            let kv = ok(KnotVector::clamped(n, q.0, 0.0, 1.0))?;
            let flat = g.concat();
            let pts = flat.iter().map(|(p, _)| p.get()).collect();
            let w = flat.iter().map(|(_, w)| w.0).collect();
            Box::new(ok(NurbsSurface::new(ku, kv, pts, w))?)
        }
        Shape::Gregory(r, v) => {
            let p = ok(BezierPatch::new(rows(&points3(v), *r)?))?;
            Box::new(ok(GregoryPatch::from_bicubic(&p))?)
        }
        Shape::Sphere(r) => Box::new(ok(NurbsSurface::sphere(r.0))?),
        Shape::Torus(a, b) => Box::new(ok(NurbsSurface::torus(a.0, b.0))?),
        Shape::Cylinder(r, h) => Box::new(ok(NurbsSurface::cylinder(r.0, h.0))?),
        Shape::Extrusion(n, p, d) => {
            Box::new(ok(BSplineSurface::extrusion(&curve(*n, p)?, d.get()))?)
        }
        Shape::Ruled(n, a, b) => {
            Box::new(ok(BSplineSurface::ruled(&curve(*n, a)?, &curve(*n, b)?))?)
        }
        Shape::Skin(n, sections, q) => {
            let cs: Option<Vec<_>> = sections.iter().take(8).map(|s| curve(*n, s)).collect();
            Box::new(ok(BSplineSurface::skin(&cs?, q.0))?)
        }
        Shape::Revolution(n, pw) => {
            let p: Vec<DVec2> = pw.iter().map(|(p, _)| p.get()).collect();
            let w = pw.iter().map(|(_, w)| w.0).collect();
            let t = ok(KnotVector::clamped(p.len(), n.0, 0.0, 1.0))?;
            let prof = ok(NurbsCurve::new(t, p, w))?;
            Box::new(ok(NurbsSurface::revolution(&prof))?)
        }
        Shape::RationalRevolution(profile, w) => {
            let prof: Vec<(f64, f64)> = profile.iter().map(|(a, b)| (a.0, b.0)).collect();
            let patches = ok(casteljau::surface::rational::revolution(&prof, &nums(w)))?;
            Box::new(patches.into_iter().next()?)
        }
        Shape::HeightField(r, h) => Box::new(ok(BezierPatch::height_field(rows(&nums(h), *r)?))?),
        Shape::InterpolateGrid(r, v, p, q) => {
            let g = rows(&points3(v), *r)?;
            let (s, us, vs) = ok(BSplineSurface::interpolate_grid(
                &g,
                p.0,
                q.0,
                Parametrization::Chordal,
            ))?;
            assert!(us.windows(2).all(|w| w[0] < w[1]) && vs.windows(2).all(|w| w[0] < w[1]));
            Box::new(s)
        }
        Shape::FitScattered(data, p, q, m, n) => {
            let d: Vec<(f64, f64, DVec3)> =
                data.iter().map(|(u, v, x)| (u.0, v.0, x.get())).collect();
            let ku = ok(KnotVector::clamped(m.0, p.0, 0.0, 1.0))?;
            let kv = ok(KnotVector::clamped(n.0, q.0, 0.0, 1.0))?;
            Box::new(ok(BSplineSurface::fit_scattered(&d, ku, kv))?)
        }
    })
}

/// A surface, operations on it and, for a Bézier patch, a trimming.
#[derive(Debug, Arbitrary)]
pub struct Input {
    shape: Shape,
    ops: Vec<Op>,
    other: Option<Shape>,
    trim: Option<(Vec<P2>, Vec<Vec<P2>>, Vec<P2>)>,
}

#[derive(Debug, Arbitrary)]
enum Op {
    Eval(Num, Num),
    Deriv(Num, Num, Count, Count),
    Derivs(Num, Num, Count),
    Normal(Num, Num),
    Curvature(Num, Num),
    Grid(Vec<Num>, Vec<Num>),
    Subdivide(bool, Num),
    Split4(Num, Num),
    Elevate(bool),
    Restrict(Num, Num, Num, Num),
    Iso(bool, Num),
    Join(Num),
    BSplineOp(u8, bool, Num, Vec<Num>),
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    if let Some(bez) = bezier(&input.shape) {
        for op in input.ops.iter().take(12) {
            bezier_op(&bez, input.other.as_ref().and_then(bezier).as_ref(), op);
        }
        if let Some((outer, holes, probes)) = &input.trim {
            trim(bez, outer, holes, probes);
        }
        return;
    }
    if let Shape::BSpline(p, q, r, v) = &input.shape {
        if let Some(s) = bspline(*p, *q, *r, v) {
            for op in input.ops.iter().take(12) {
                if let Op::BSplineOp(kind, dir, t, ts) = op {
                    bspline_op(&s, *kind, *dir, *t, ts);
                }
            }
        }
    }
    let Some(s) = build(&input.shape) else { return };
    for op in input.ops.iter().take(12) {
        surface_op(s.as_ref(), op);
    }
}

fn dir(u: bool) -> Direction {
    if u { Direction::U } else { Direction::V }
}

/// Checks that apply to every surface.
fn surface_op(s: &dyn ParamSurfaceDeriv<Point = DVec3>, op: &Op) {
    let (du, dv) = s.domain();
    match op {
        Op::Eval(u, v) => {
            let p = s.eval(u.0, v.0);
            if du.contains(u.0) && dv.contains(v.0) {
                finite("surface point inside the domain", &[p]);
            }
        }
        Op::Deriv(u, v, a, b) => {
            let _ = s.deriv(u.0, v.0, a.0, b.0);
        }
        Op::Derivs(u, v, k) => {
            let n = (k.0.min(6) + 1) * (k.0.min(6) + 2) / 2;
            let mut out = vec![DVec3::ZERO; n];
            ok(s.derivs(u.0, v.0, k.0, &mut out));
        }
        Op::Normal(u, v) => {
            if let Some(n) = ok(surface_normal(s, u.0, v.0)) {
                assert!(
                    n.is_finite() && (n.length() - 1.0).abs() < 1e-9,
                    "normal {n:?}"
                );
            }
        }
        Op::Curvature(u, v) => {
            if let Some(k) = ok(curvature(s, u.0, v.0)) {
                assert!(k.gaussian.is_finite() && k.mean.is_finite() && k.normal.is_finite());
            }
            if let Some(f) = ok(fundamental_forms(s, u.0, v.0)) {
                assert!(f.first.iter().chain(&f.second).all(|x| x.is_finite()));
            }
        }
        Op::Grid(us, vs) => {
            let (us, vs) = (nums(us), nums(vs));
            let mut out = vec![[DVec3::ZERO; 3]; us.len() * vs.len()];
            ok(s.eval_grid_partials(&us, &vs, &mut out));
        }
        _ => {}
    }
}

fn bezier_op(p: &BezierPatch<DVec3>, other: Option<&BezierPatch<DVec3>>, op: &Op) {
    match op {
        Op::Subdivide(u, t) => {
            if let Some((a, b)) = ok(p.subdivide(dir(*u), t.0)) {
                finite("subdivided patch", a.net());
                finite("subdivided patch", b.net());
            }
        }
        Op::Split4(u, v) => {
            if let Some(parts) = ok(p.split4(u.0, v.0)) {
                parts.iter().for_each(|q| finite("split patch", q.net()));
            }
        }
        Op::Elevate(both) => {
            let e = if *both {
                p.elevate_both()
            } else {
                p.elevate(Direction::U)
            };
            if let Some(e) = ok(e) {
                finite("elevated patch", e.net());
            }
        }
        Op::Restrict(a, b, c, d) => {
            if let Some(r) = ok(p.restrict(a.0, b.0, c.0, d.0)) {
                finite("restricted patch", r.net());
            }
        }
        Op::Iso(u, t) => {
            let c = if *u { p.iso_u(t.0) } else { p.iso_v(t.0) };
            if let Some(c) = ok(c) {
                finite("iso curve", c.points());
            }
        }
        Op::Join(tol) => {
            if let Some(q) = other {
                ok(p.g1_factor(q, tol.0));
                ok(p.join_continuity(q, tol.0));
                if let Some(j) = ok(p.joined_c1(q)) {
                    finite("C1 neighbour", j.net());
                }
            }
        }
        op => surface_op(p, op),
    }
}

fn bspline_op(s: &BSplineSurface<DVec3>, kind: u8, u: bool, t: Num, ts: &[Num]) {
    let d = dir(u);
    let r = match kind % 6 {
        0 => s.split(d, t.0).map(|(a, _)| a),
        1 => s.insert_knot(d, t.0),
        2 => s.refine(d, &nums(ts)),
        3 => s.elevate(d),
        4 => s.remove_knot(d, t.0, 1e-9).map(|r| r.curve),
        _ => {
            if let Some(patches) = ok(s.to_bezier_patches()) {
                patches
                    .iter()
                    .for_each(|(_, _, p)| finite("Bézier patch of a B-spline", p.net()));
            }
            return;
        }
    };
    if let Some(r) = ok(r) {
        finite("B-spline surface", r.net());
    }
}

fn contour(v: &[P2]) -> Contour {
    let mut p = points2(v);
    if let Some(&first) = p.first() {
        p.push(first);
    }
    Contour::Polyline(p)
}

fn trim(p: BezierPatch<DVec3>, outer: &[P2], holes: &[Vec<P2>], probes: &[P2]) {
    let inner = holes.iter().take(4).map(|h| contour(h)).collect();
    let Some(t) = ok(TrimmedSurface::new(p, contour(outer), inner)) else {
        return;
    };
    for q in probes.iter().take(8) {
        ok(t.contains(q.get()));
        let d = t.distance_to_contours(q.get());
        assert!(d.is_nan() || d >= 0.0);
        ok(t.outer().ray_crossings(q.get()));
    }
    if let Some(m) = ok(t.tessellate(0.05)) {
        finite("trimmed tessellation", &m.positions);
        let n = m.positions.len() as u32;
        assert!(
            m.triangles.iter().flatten().all(|&i| i < n),
            "a triangle index out of range"
        );
    }
}
