//! What the 3D view draws, as plain data: thick line segments, round points
//! and lit triangles in world coordinates. Built on the CPU from the scene;
//! drawn by the GPU pipeline, or projected by the fallback painter.

use bytemuck::{Pod, Zeroable};
use casteljau::Curve;
use casteljau::curve::frame::{rotation_minimizing_frames, space_frame};
use casteljau::glam::DVec3;

use crate::document::kind::{Shape3, fine_polyline};
use crate::document::scene::Scene;

/// A line segment from `a` to `b`, `width` pixels wide.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Segment {
    /// Start point.
    pub a: [f32; 3],
    /// Width in pixels.
    pub width: f32,
    /// End point.
    pub b: [f32; 3],
    /// Unused (alignment).
    pub pad: f32,
    /// Linear RGBA in `[0, 1]`.
    pub color: [f32; 4],
}

/// A round point, `size` pixels across.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Dot {
    /// Centre.
    pub center: [f32; 3],
    /// Diameter in pixels.
    pub size: f32,
    /// RGBA in `[0, 1]`.
    pub color: [f32; 4],
}

/// A vertex of a lit triangle.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    /// Position (w unused).
    pub pos: [f32; 4],
    /// Normal (w unused).
    pub normal: [f32; 4],
    /// RGBA in `[0, 1]`.
    pub color: [f32; 4],
}

/// Everything the 3D view draws in one frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Geometry {
    /// Thick lines.
    pub segments: Vec<Segment>,
    /// Round points.
    pub dots: Vec<Dot>,
    /// Triangles, three vertices each.
    pub triangles: Vec<MeshVertex>,
}

/// An RGBA colour from 8-bit channels.
pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> [f32; 4] {
    [
        r as f32 / 255.0,
        g as f32 / 255.0,
        b as f32 / 255.0,
        a as f32 / 255.0,
    ]
}

const CURVE: [f32; 4] = rgba(66, 135, 245, 255);
const FLAT: [f32; 4] = rgba(90, 110, 150, 255);
const POLYGON: [f32; 4] = rgba(150, 150, 150, 255);
/// Sharp edges (creases).
const SHARP: [f32; 4] = rgba(255, 140, 30, 255);
const HANDLE: [f32; 4] = rgba(235, 235, 235, 255);
const SELECTED: [f32; 4] = rgba(255, 170, 40, 255);
const GRID: [f32; 4] = rgba(55, 58, 64, 255);
const TUBE: [f32; 4] = rgba(70, 120, 210, 255);
const SURFACE: [f32; 4] = rgba(110, 150, 220, 255);
const WIRE: [f32; 4] = rgba(30, 40, 60, 255);
/// The colours of the Frenet frame: tangent, main normal, binormal.
pub const FRAME: [[f32; 4]; 3] = [
    rgba(235, 80, 70, 255),
    rgba(90, 200, 90, 255),
    rgba(80, 150, 255, 255),
];
const OSCULATING: [f32; 4] = rgba(220, 200, 90, 255);

fn f3(p: DVec3) -> [f32; 3] {
    p.as_vec3().to_array()
}

impl Geometry {
    /// Adds a segment.
    pub fn line(&mut self, a: DVec3, b: DVec3, width: f32, color: [f32; 4]) {
        if a.is_finite() && b.is_finite() {
            self.segments.push(Segment {
                a: f3(a),
                width,
                b: f3(b),
                pad: 0.0,
                color,
            });
        }
    }

    /// Adds a polyline.
    pub fn polyline(&mut self, pts: &[DVec3], width: f32, color: [f32; 4]) {
        for w in pts.windows(2) {
            self.line(w[0], w[1], width, color);
        }
    }

    /// Adds a dashed polyline: dashes of length `dash` with gaps as long,
    /// measured along the line (the pattern runs on across its corners).
    /// A dash that is not positive, or so short that the line would take
    /// more than 4096 of them, draws the line solid.
    pub fn dashed(&mut self, pts: &[DVec3], dash: f64, width: f32, color: [f32; 4]) {
        let total: f64 = pts.windows(2).map(|w| (w[1] - w[0]).length()).sum();
        let period = 2.0 * dash;
        if !(dash > 0.0 && period.is_finite() && total.is_finite() && total / period <= 4096.0) {
            return self.polyline(pts, width, color);
        }
        // the arc length where the current segment starts; dash k covers
        // [k·period, k·period + dash]
        let mut start = 0.0;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = (b - a).length();
            let end = start + len;
            if len > 0.0 {
                let at = |s: f64| a + (b - a) * ((s - start) / len);
                let mut k = (start / period).floor();
                while k * period < end {
                    let (d0, d1) = ((k * period).max(start), (k * period + dash).min(end));
                    if d1 > d0 {
                        self.line(at(d0), at(d1), width, color);
                    }
                    k += 1.0;
                }
            }
            start = end;
        }
    }

    /// Adds a point.
    pub fn dot(&mut self, p: DVec3, size: f32, color: [f32; 4]) {
        if p.is_finite() {
            self.dots.push(Dot {
                center: f3(p),
                size,
                color,
            });
        }
    }

    /// Adds everything of `other`.
    pub fn extend(&mut self, other: &Geometry) {
        self.segments.extend_from_slice(&other.segments);
        self.dots.extend_from_slice(&other.dots);
        self.triangles.extend_from_slice(&other.triangles);
    }

    /// Adds a triangle with one normal.
    pub fn triangle(&mut self, p: [DVec3; 3], n: [DVec3; 3], color: [f32; 4]) {
        if p.iter().chain(&n).all(|v| v.is_finite()) {
            for k in 0..3 {
                let (q, m) = (p[k].as_vec3(), n[k].as_vec3());
                self.triangles.push(MeshVertex {
                    pos: [q.x, q.y, q.z, 1.0],
                    normal: [m.x, m.y, m.z, 0.0],
                    color,
                });
            }
        }
    }
}

/// What the 3D view shows besides the curves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The selected object (its points are highlighted).
    pub selected: Option<usize>,
    /// The local parameter in `[0, 1]` of the Frenet frame.
    pub t: f64,
    /// Show the Frenet frame and osculating circle at `t`.
    pub frenet: bool,
    /// Show the space curves as shaded tubes.
    pub tube: bool,
    /// Show the planar curves in the plane z = 0.
    pub planar: bool,
    /// Draw the lit triangles of objects with a fixed mesh.
    pub shaded: bool,
    /// Draw their edges.
    pub wireframe: bool,
}

/// The parameters of a fine polyline of `c` (the rings of the tube).
fn flat_params<C: Curve + ?Sized>(c: &C) -> Vec<f64> {
    fine_polyline(c).into_iter().map(|(u, _)| u).collect()
}

/// The bounding box of every space curve's control points, if any.
pub fn space_bounds(scene: &Scene) -> Option<(DVec3, DVec3)> {
    let mut bounds: Option<(DVec3, DVec3)> = None;
    let mut add = |p: DVec3| {
        bounds = Some(bounds.map_or((p, p), |(lo, hi)| (lo.min(p), hi.max(p))));
    };
    for o in scene.objects.iter() {
        // a spline surface lies in the hull of its whole net, which may
        // hold more than its handles (a hierarchical surface's level)
        match o.surface() {
            Some(s) => s.points().into_iter().for_each(&mut add),
            None => o.points3().iter().copied().for_each(&mut add),
        }
    }
    bounds
}

/// The geometry of `scene` for the 3D view.
pub fn build(scene: &Scene, opts: &Options) -> Geometry {
    let mut g = Geometry::default();
    let (lo, hi) = space_bounds(scene).unwrap_or((DVec3::splat(-5.0), DVec3::splat(5.0)));
    // a grid in the plane z = 0 under the curves, and the axes
    let (x0, x1) = ((lo.x - 2.0).floor(), (hi.x + 2.0).ceil());
    let (y0, y1) = ((lo.y - 2.0).floor(), (hi.y + 2.0).ceil());
    let mut x = x0;
    while x <= x1 {
        g.line(DVec3::new(x, y0, 0.0), DVec3::new(x, y1, 0.0), 1.0, GRID);
        x += 1.0;
    }
    let mut y = y0;
    while y <= y1 {
        g.line(DVec3::new(x0, y, 0.0), DVec3::new(x1, y, 0.0), 1.0, GRID);
        y += 1.0;
    }
    for (k, axis) in [DVec3::X, DVec3::Y, DVec3::Z].into_iter().enumerate() {
        g.line(DVec3::ZERO, axis, 2.0, FRAME[k]);
    }
    for (i, o) in scene.objects.iter().enumerate() {
        // surfaces have their own look (see `super::surface`)
        if o.param_surface().is_some() {
            continue;
        }
        let selected = opts.selected == Some(i);
        let shape = o.shape3();
        if shape.planar {
            if opts.planar {
                for c in &shape.curves {
                    g.polyline(c, 1.2, FLAT);
                }
            }
            continue;
        }
        match o.curve3() {
            // the tube replaces the curve's line
            Some(curve) if opts.tube => {
                tube(&mut g, curve, 0.12);
                add_shape(
                    &mut g,
                    &Shape3 {
                        curves: Vec::new(),
                        ..shape
                    },
                    selected,
                );
            }
            _ => add_shape(
                &mut g,
                &Shape3 {
                    triangles: if opts.shaded {
                        shape.triangles
                    } else {
                        Vec::new()
                    },
                    wire: if opts.wireframe {
                        shape.wire
                    } else {
                        Vec::new()
                    },
                    ..shape
                },
                selected,
            ),
        }
        if selected
            && opts.frenet
            && let Some(curve) = o.curve3()
        {
            frenet(&mut g, curve, curve.domain().global(opts.t));
        }
    }
    g
}

/// An object's shape: its curves, lit triangles, control net and handles
/// (highlighted when `selected`).
fn add_shape(g: &mut Geometry, shape: &Shape3, selected: bool) {
    for c in &shape.curves {
        g.polyline(c, if selected { 3.0 } else { 2.2 }, CURVE);
    }
    for (k, t) in shape.triangles.iter().enumerate() {
        let c = shape.triangle_colors.get(k).copied().unwrap_or(SURFACE);
        g.triangle(t.map(|(p, _)| p), t.map(|(_, n)| n), c);
    }
    for w in &shape.wire {
        g.polyline(w, 1.0, WIRE);
    }
    for e in &shape.sharp {
        g.polyline(e, if selected { 3.0 } else { 2.2 }, SHARP);
    }
    add_net(g, shape, selected);
}

/// An object's control polygon or net and its handles (highlighted when
/// `selected`).
pub fn add_net(g: &mut Geometry, shape: &Shape3, selected: bool) {
    for n in &shape.net {
        g.polyline(n, 1.0, POLYGON);
    }
    // a dense net gets smaller points, so that the surface stays visible
    let size = (9.0 * (64.0 / shape.handles.len().max(1) as f32).sqrt()).clamp(4.0, 9.0);
    for p in &shape.handles {
        g.dot(*p, size, if selected { SELECTED } else { HANDLE });
    }
}

/// The Frenet frame `e1, e2, e3` at `u` and the osculating circle
/// (lecture Def. 6.4): radius `1/κ` about `F + e2/κ` in the plane of
/// `e1, e2`.
fn frenet(g: &mut Geometry, c: &dyn Curve<Point = DVec3>, u: f64) {
    let Ok(f) = space_frame(c, u) else { return };
    let len = 1.2;
    for (k, v) in [f.tangent, f.normal, f.binormal].into_iter().enumerate() {
        g.line(f.point, f.point + v * len, 3.0, FRAME[k]);
    }
    g.dot(f.point, 11.0, rgba(255, 255, 255, 255));
    let r = 1.0 / f.curvature;
    if r.is_finite() && r < 1e3 {
        let m = f.point + f.normal * r;
        let circle: Vec<DVec3> = (0..=96)
            .map(|k| {
                let a = k as f64 / 96.0 * std::f64::consts::TAU;
                m - f.normal * (r * a.cos()) + f.tangent * (r * a.sin())
            })
            .collect();
        g.polyline(&circle, 1.5, OSCULATING);
    }
}

/// A shaded tube of radius `r` around the curve, oriented by
/// rotation-minimizing frames (they exist where the Frenet frame does not).
fn tube(g: &mut Geometry, c: &dyn Curve<Point = DVec3>, r: f64) {
    const AROUND: usize = 12;
    let params = flat_params(c);
    let t0 = c.deriv(params[0], 1);
    let seed = if t0.cross(DVec3::Z).length() > 1e-6 * t0.length() {
        DVec3::Z.cross(t0)
    } else {
        DVec3::X.cross(t0)
    };
    let Ok(frames) = rotation_minimizing_frames(c, &params, seed) else {
        return;
    };
    let ring = |f: &casteljau::curve::frame::Frame| -> Vec<(DVec3, DVec3)> {
        let b = f.tangent.cross(f.normal);
        (0..=AROUND)
            .map(|k| {
                let a = k as f64 / AROUND as f64 * std::f64::consts::TAU;
                let n = f.normal * a.cos() + b * a.sin();
                (f.point + n * r, n)
            })
            .collect()
    };
    let rings: Vec<_> = frames.iter().map(ring).collect();
    for w in rings.windows(2) {
        for k in 0..AROUND {
            let (a, b, c2, d2) = (w[0][k], w[0][k + 1], w[1][k], w[1][k + 1]);
            g.triangle([a.0, b.0, c2.0], [a.1, b.1, c2.1], TUBE);
            g.triangle([b.0, d2.0, c2.0], [b.1, d2.1, c2.1], TUBE);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dashed_line_draws_half_its_length_across_corners() {
        let mut g = Geometry::default();
        // an L of length 3 + 1 with dashes of 0.5: [0, 0.5], [1, 1.5],
        // [2, 2.5], [3, 3.5] along it, the last one round the corner
        g.dashed(
            &[
                DVec3::ZERO,
                DVec3::new(3.0, 0.0, 0.0),
                DVec3::new(3.0, 1.0, 0.0),
            ],
            0.5,
            1.0,
            GRID,
        );
        let drawn: f64 = g
            .segments
            .iter()
            .map(|s| (DVec3::from(s.a.map(f64::from)) - DVec3::from(s.b.map(f64::from))).length())
            .sum();
        assert!((drawn - 2.0).abs() < 1e-6, "{drawn}");
        assert_eq!(g.segments.len(), 4);
        // a dash that is not positive draws the whole line
        let mut h = Geometry::default();
        h.dashed(&[DVec3::ZERO, DVec3::X], 0.0, 1.0, GRID);
        assert_eq!(h.segments.len(), 1);
    }

    #[test]
    fn a_shape_brings_its_curves_net_handles_and_lit_triangles() {
        let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
        let shape = Shape3 {
            curves: vec![vec![a, b, c]],
            net: vec![vec![a, c]],
            handles: vec![a, b, c],
            triangles: vec![[(a, DVec3::Z), (b, DVec3::Z), (c, DVec3::Z)]],
            ..Shape3::default()
        };
        let mut g = Geometry::default();
        add_shape(&mut g, &shape, true);
        assert_eq!(
            (g.segments.len(), g.dots.len(), g.triangles.len()),
            (3, 3, 3)
        );
        // a coloured triangle and its wireframe edge
        let coloured = Shape3 {
            triangle_colors: vec![[1.0, 0.0, 0.0, 1.0]],
            wire: vec![vec![a, b]],
            ..shape.clone()
        };
        let mut g = Geometry::default();
        add_shape(&mut g, &coloured, true);
        assert_eq!(g.segments.len(), 4);
        assert!(g.triangles.iter().all(|v| v.color == [1.0, 0.0, 0.0, 1.0]));
        assert!(g.triangles.iter().all(|v| v.normal[2] == 1.0));
        assert!(g.dots.iter().all(|d| d.color == SELECTED));
        // non-finite corners are left out, never drawn
        let mut bad = shape.clone();
        bad.triangles[0][1].0 = DVec3::NAN;
        let mut g = Geometry::default();
        add_shape(&mut g, &bad, false);
        assert!(g.triangles.is_empty());
    }
    use crate::document::gallery::gallery;

    fn opts() -> Options {
        Options {
            selected: Some(3),
            t: 0.3,
            frenet: true,
            tube: true,
            planar: true,
            shaded: true,
            wireframe: false,
        }
    }

    #[test]
    fn the_gallery_gives_lines_points_and_a_tube() {
        let g = build(&gallery(), &opts());
        // 12 control points of the space curve, one frame origin
        assert_eq!(g.dots.len(), 13);
        assert_eq!(g.triangles.len() % 3, 0);
        // one ring of 12 quads (2 triangles each) between consecutive samples
        let space = gallery()
            .objects
            .iter()
            .find_map(|o| flat_params(o.curve3()?).len().into())
            .unwrap();
        let rings = space;
        assert!(rings > 20, "{rings} samples");
        assert_eq!(g.triangles.len(), (rings - 1) * 12 * 2 * 3);
        assert!(g.segments.iter().all(|s| s.a.iter().all(|x| x.is_finite())));
        let plain = build(
            &gallery(),
            &Options {
                tube: false,
                ..opts()
            },
        );
        assert!(plain.triangles.is_empty());
        assert!(plain.segments.len() > rings);
    }

    #[test]
    fn the_frenet_frame_is_drawn_from_the_curve_point() {
        let scene = gallery();
        let Some(curve) = scene.objects[3].curve3() else {
            panic!("the gallery's fourth object is the space curve");
        };
        let mut g = Geometry::default();
        let u = curve.domain().global(0.3);
        frenet(&mut g, curve, u);
        let p = f3(curve.eval(u));
        assert_eq!(g.segments[0].a, p);
        assert_eq!(g.dots[0].center, p);
    }
}
