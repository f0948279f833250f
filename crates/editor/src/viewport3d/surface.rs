//! How the 3D view shows a surface: shaded (plain, or coloured by its
//! Gaussian or mean curvature with a legend, or with zebra stripes, the
//! reflection lines designers judge G¹ and G² joins by), as a wireframe of
//! its tessellation, with isoparametric lines, normals and its control net;
//! the probe at a picked `(u, v)` (the point, its two isoparametric curves
//! and the local convex hull of the span pair, lecture §7.2); and picking
//! `(u, v)` under the pointer. A look is built once per revision of the
//! surface and display, then reused every frame.

use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::curvature::curvature;
use casteljau::surface::tessellate::{SurfaceMesh, tessellate_on};
use casteljau::surface::trim::TrimmedSurface;
use casteljau::surface::{Direction, NurbsSurface, ParamSurfaceDeriv};
use egui::Pos2;

use crate::document::ObjectKind;

use super::geometry::{Geometry, MeshVertex, rgba};

/// What colours a shaded surface.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Shading {
    /// One colour, lit.
    #[default]
    Plain,
    /// The Gaussian curvature `K` as a diverging colour map.
    Gaussian,
    /// The mean curvature `H` as a diverging colour map.
    Mean,
    /// Zebra stripes: the reflection of parallel light tubes (drawn by
    /// the wgpu pipeline; the painter without it shows plain colour).
    Zebra,
}

impl Shading {
    /// Every shading, in menu order.
    pub const ALL: [Shading; 4] = [
        Shading::Plain,
        Shading::Gaussian,
        Shading::Mean,
        Shading::Zebra,
    ];

    /// The name in the View menu.
    pub fn label(self) -> &'static str {
        match self {
            Shading::Plain => "plain",
            Shading::Gaussian => "Gaussian curvature",
            Shading::Mean => "mean curvature",
            Shading::Zebra => "zebra stripes",
        }
    }
}

/// What the 3D view shows of a surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SurfaceDisplay {
    /// Draw the lit triangles.
    pub shaded: bool,
    /// Their colouring.
    pub shading: Shading,
    /// The edges of the tessellation.
    pub wireframe: bool,
    /// Isoparametric lines at the knots and between them.
    pub iso: bool,
    /// Unit normals at the vertices of a coarse grid.
    pub normals: bool,
    /// The control net and its points (of the selected surface).
    pub net: bool,
}

impl Default for SurfaceDisplay {
    fn default() -> Self {
        SurfaceDisplay {
            shaded: true,
            shading: Shading::Plain,
            wireframe: false,
            iso: true,
            normals: false,
            net: true,
        }
    }
}

const BASE: [f32; 4] = rgba(110, 150, 220, 255);
const WIRE: [f32; 4] = rgba(30, 40, 60, 255);
const ISO: [f32; 4] = rgba(66, 135, 245, 255);
const NORMAL: [f32; 4] = rgba(120, 220, 160, 255);
const TRIM: [f32; 4] = rgba(250, 140, 60, 255);

/// A colour-mapped quantity's range for the legend: the map runs from
/// `-limit` (blue) through 0 (white) to `+limit` (red).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Legend {
    /// What is mapped.
    pub shading: Shading,
    /// The value at both ends of the map.
    pub limit: f64,
    /// The smallest and largest value on the surface.
    pub min: f64,
    /// See `min`.
    pub max: f64,
}

/// A surface as the 3D view draws it.
#[derive(Clone, Debug, Default)]
pub struct SurfaceLook {
    /// Its lines and triangles (the net and the probe are added per frame).
    pub geometry: Geometry,
    /// The tessellation, for picking.
    pub mesh: SurfaceMesh,
    /// The colour map's range, when one is shown.
    pub legend: Option<Legend>,
    /// Why there is no mesh, if there is none.
    pub error: Option<String>,
}

/// A surface object as its look is built from: its parametrization, the
/// parameters where its pieces meet and the size of its control points.
pub struct SurfaceSource<'a> {
    /// The surface.
    pub s: &'a dyn ParamSurfaceDeriv<Point = DVec3>,
    /// The distinct knots in the domain, in `u` and in `v` (the domain's
    /// ends for a single patch).
    pub breaks: [Vec<f64>; 2],
    /// The diagonal of the box of the control points.
    pub size: f64,
    /// The domain is the triangle `u + v ≤ 1` of the unit square.
    pub triangular: bool,
}

impl<'a> SurfaceSource<'a> {
    /// The source of object `o`, if it is a surface.
    pub fn of(o: &'a dyn ObjectKind) -> Option<Self> {
        let s = o.param_surface()?;
        let (du, dv) = s.domain();
        let breaks =
            [(Direction::U, du), (Direction::V, dv)].map(|(dir, d)| match o.knots_in(dir) {
                Some(k) => k
                    .distinct()
                    .into_iter()
                    .map(|(t, _)| t)
                    .filter(|t| *t >= d.start() && *t <= d.end())
                    .collect(),
                None => vec![d.start(), d.end()],
            });
        Some(SurfaceSource {
            s,
            breaks,
            size: box_diagonal(o.points3()),
            triangular: o.triangular(),
        })
    }
}

/// The parameters of a grid through every break and `per_span` cells per
/// span between them.
fn params(breaks: &[f64], per_span: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for w in breaks.windows(2) {
        for s in 0..per_span {
            out.push(w[0] + (w[1] - w[0]) * s as f64 / per_span as f64);
        }
    }
    out.extend(breaks.last());
    out
}

/// The segments per edge of the mesh of a triangular domain.
const TRIANGLE_STEPS: usize = 32;

/// The vertex `(a, b)` (at `u = a/m`, `v = b/m`, `a + b ≤ m`) of the mesh
/// of the triangle with `m` segments per edge, numbered row by row in `a`.
fn triangle_vertex(m: usize, a: usize, b: usize) -> u32 {
    // rows a' < a hold m + 1 − a' vertices each
    (a * (m + 1) - a * a.saturating_sub(1) / 2 + b) as u32
}

/// The mesh of `s` over the triangle `u + v ≤ 1` of the unit square, `m`
/// segments per edge: the square grid's points inside it, with triangles
/// whose diagonals run along `u + v = const`, so that the edges lie on
/// the three families of lines `u`, `v` and `w = 1 − u − v` constant.
fn triangle_mesh(
    s: &dyn ParamSurfaceDeriv<Point = DVec3>,
    m: usize,
) -> casteljau::Result<SurfaceMesh> {
    let t: Vec<f64> = (0..=m).map(|k| k as f64 / m as f64).collect();
    let grid = tessellate_on(s, &t, &t)?;
    let mut mesh = SurfaceMesh::default();
    for a in 0..=m {
        for b in 0..=(m - a) {
            let k = a * (m + 1) + b;
            mesh.positions.push(grid.positions[k]);
            mesh.normals.push(grid.normals[k]);
            mesh.uvs.push(grid.uvs[k]);
        }
    }
    let id = |a, b| triangle_vertex(m, a, b);
    for a in 0..m {
        for b in 0..(m - a) {
            mesh.triangles.push([id(a, b), id(a + 1, b), id(a, b + 1)]);
            if a + b + 2 <= m {
                mesh.triangles
                    .push([id(a + 1, b), id(a + 1, b + 1), id(a, b + 1)]);
            }
        }
    }
    Ok(mesh)
}

/// The lines of the triangle mesh of [`triangle_mesh`] with `m` segments
/// per edge, every `step`-th of each family: `u`, `v` and `w` constant.
fn triangle_families(mesh: &SurfaceMesh, m: usize, step: usize) -> Vec<Vec<DVec3>> {
    let at = |a: usize, b: usize| mesh.positions[triangle_vertex(m, a, b) as usize];
    let mut out = Vec::new();
    for f in (0..m).step_by(step.max(1)) {
        out.push((0..=(m - f)).map(|b| at(f, b)).collect());
        out.push((0..=(m - f)).map(|a| at(a, f)).collect());
        out.push((0..=(m - f)).map(|a| at(a, m - f - a)).collect());
    }
    out
}

/// The cells per span: fine enough for a smooth picture, at most about
/// 96 cells per direction.
fn per_span(spans: usize) -> usize {
    (96 / spans.max(1)).clamp(1, 12)
}

/// A diverging colour map: blue for `-1`, white for `0`, red for `+1`.
pub fn diverging(x: f64) -> [f32; 4] {
    let x = x.clamp(-1.0, 1.0) as f32;
    let (cold, hot, white) = ([0.16, 0.35, 0.85], [0.85, 0.2, 0.15], [0.95, 0.95, 0.95]);
    let (from, t) = if x < 0.0 { (cold, -x) } else { (hot, x) };
    [
        white[0] + (from[0] - white[0]) * t,
        white[1] + (from[1] - white[1]) * t,
        white[2] + (from[2] - white[2]) * t,
        1.0,
    ]
}

/// The look of `s`, trimmed by `trimmed` if given, under `display`.
pub fn build(
    src: &SurfaceSource<'_>,
    trimmed: Option<&TrimmedSurface<NurbsSurface<DVec3>>>,
    display: &SurfaceDisplay,
) -> SurfaceLook {
    let s = src.s;
    let [bu, bv] = &src.breaks;
    let spans = |b: &[f64]| b.len().saturating_sub(1);
    let us = params(bu, per_span(spans(bu)));
    let vs = params(bv, per_span(spans(bv)));
    let mut look = SurfaceLook::default();
    let mesh = match trimmed {
        // the trimmed mesh follows the loops (a constrained Delaunay
        // triangulation of the adaptive grid's samples and the loops)
        Some(t) => t.tessellate(2e-3 * src.size),
        None if src.triangular => triangle_mesh(s, TRIANGLE_STEPS),
        None => tessellate_on(s, &us, &vs),
    };
    let mesh = match mesh {
        Ok(m) => m,
        Err(e) => {
            look.error = Some(format!("the surface cannot be tessellated: {e}"));
            return look;
        }
    };
    let g = &mut look.geometry;
    if display.shaded {
        let values: Option<Vec<f64>> = match display.shading {
            Shading::Gaussian | Shading::Mean => Some(
                mesh.uvs
                    .iter()
                    .map(|uv| match curvature(s, uv.x, uv.y) {
                        Ok(c) if display.shading == Shading::Gaussian => c.gaussian,
                        Ok(c) => c.mean,
                        Err(_) => f64::NAN,
                    })
                    .collect(),
            ),
            _ => None,
        };
        let colors: Vec<[f32; 4]> = match &values {
            Some(vals) => {
                let finite: Vec<f64> = vals.iter().copied().filter(|v| v.is_finite()).collect();
                let (min, max) = finite
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                        (a.min(*v), b.max(*v))
                    });
                // the map's end at the 95th percentile of |value|, so that a
                // pole or a sharp corner does not wash out the rest
                let mut mags: Vec<f64> = finite.iter().map(|v| v.abs()).collect();
                mags.sort_by(f64::total_cmp);
                let limit = mags
                    .get(((mags.len() as f64) * 0.95) as usize)
                    .or(mags.last())
                    .copied()
                    .filter(|l| *l > 1e-12)
                    .unwrap_or(1.0);
                if min <= max {
                    look.legend = Some(Legend {
                        shading: display.shading,
                        limit,
                        min,
                        max,
                    });
                }
                vals.iter()
                    .map(|v| {
                        if v.is_finite() {
                            diverging(v / limit)
                        } else {
                            rgba(128, 128, 128, 255)
                        }
                    })
                    .collect()
            }
            None => vec![BASE; mesh.positions.len()],
        };
        // the zebra stripes are made per fragment; the flag rides in the
        // normal's unused w
        let zebra = if display.shading == Shading::Zebra {
            1.0
        } else {
            0.0
        };
        for t in &mesh.triangles {
            for &i in t {
                let (p, n) = (
                    mesh.positions[i as usize].as_vec3(),
                    mesh.normals[i as usize].as_vec3(),
                );
                g.triangles.push(MeshVertex {
                    pos: [p.x, p.y, p.z, 1.0],
                    normal: [n.x, n.y, n.z, zebra],
                    color: colors[i as usize],
                });
            }
        }
    }
    let nv = vs.len();
    if display.wireframe && src.triangular {
        // the three families of lines of the triangle's mesh
        for line in triangle_families(&mesh, TRIANGLE_STEPS, 2) {
            g.polyline(&line, 1.0, WIRE);
        }
    } else if display.wireframe && trimmed.is_some() {
        for t in &mesh.triangles {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            g.polyline(&[a, b, c, a], 1.0, WIRE);
        }
    } else if display.wireframe {
        for (i, _) in us.iter().enumerate() {
            let row: Vec<DVec3> = (0..nv).map(|j| mesh.positions[i * nv + j]).collect();
            g.polyline(&row, 1.0, WIRE);
        }
        for j in 0..nv {
            let col: Vec<DVec3> = (0..us.len()).map(|i| mesh.positions[i * nv + j]).collect();
            g.polyline(&col, 1.0, WIRE);
        }
        for i in 0..us.len().saturating_sub(1) {
            for j in 0..nv.saturating_sub(1) {
                g.line(
                    mesh.positions[i * nv + j],
                    mesh.positions[(i + 1) * nv + j + 1],
                    1.0,
                    WIRE,
                );
            }
        }
    }
    if display.iso {
        // the lines at the knots: the boundaries of the Bézier patches
        let (du, dv) = s.domain();
        let inside = |u: f64, v: f64| {
            (!src.triangular || u + v <= 1.0 + 1e-12)
                && trimmed.is_none_or(|t| t.contains(DVec2::new(u, v)).unwrap_or(false))
        };
        if src.triangular {
            // the edge w = 0, which no line of the knots runs along
            let edge = triangle_families(&mesh, TRIANGLE_STEPS, TRIANGLE_STEPS);
            g.polyline(&edge[2], 1.6, ISO);
        }
        // two grid evaluations: the knots of u against fine v, and fine u
        // against the knots of v
        let fine = |d: casteljau::Interval| -> Vec<f64> {
            (0..=96).map(|k| d.global(k as f64 / 96.0)).collect()
        };
        let (ux, vx) = (bu, bv);
        let (uf, vf) = (fine(du), fine(dv));
        let mut a = vec![DVec3::ZERO; ux.len() * vf.len()];
        let mut b = vec![DVec3::ZERO; uf.len() * vx.len()];
        if s.eval_grid(ux, &vf, &mut a).is_ok() && s.eval_grid(&uf, vx, &mut b).is_ok() {
            for (i, u) in ux.iter().enumerate() {
                let line: Vec<(DVec2, DVec3)> = (0..vf.len())
                    .map(|l| (DVec2::new(*u, vf[l]), a[i * vf.len() + l]))
                    .collect();
                for piece in clipped(&line, &inside) {
                    g.polyline(&piece, 1.6, ISO);
                }
            }
            for (j, v) in vx.iter().enumerate() {
                let line: Vec<(DVec2, DVec3)> = (0..uf.len())
                    .map(|k| (DVec2::new(uf[k], *v), b[k * vx.len() + j]))
                    .collect();
                for piece in clipped(&line, &inside) {
                    g.polyline(&piece, 1.6, ISO);
                }
            }
        }
    }
    // the trim loops on the surface
    if let Some(t) = trimmed {
        for c in std::iter::once(t.outer()).chain(t.inner()) {
            if let Ok(pts) = c.polyline(1e-4) {
                let on: Vec<DVec3> = pts.iter().map(|p| s.eval(p.x, p.y)).collect();
                g.polyline(&on, 2.4, TRIM);
            }
        }
    }
    if display.normals {
        let len = normal_length(&mesh);
        let mut at = |k: usize| {
            g.line(
                mesh.positions[k],
                mesh.positions[k] + mesh.normals[k] * len,
                1.2,
                NORMAL,
            );
        };
        if trimmed.is_some() || src.triangular {
            // the vertices are not a square grid: about 150 of them
            let n = mesh.positions.len();
            for k in (0..n).step_by((n / 150).max(1)) {
                at(k);
            }
        } else {
            let step = |n: usize| (n / 12).max(1);
            for i in (0..us.len()).step_by(step(us.len())) {
                for j in (0..nv).step_by(step(nv)) {
                    at(i * nv + j);
                }
            }
        }
    }
    look.mesh = mesh;
    look
}

/// The diagonal of the box of `pts`.
fn box_diagonal(pts: &[DVec3]) -> f64 {
    let Some(first) = pts.first() else {
        return 1.0;
    };
    let (lo, hi) = pts
        .iter()
        .fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    (hi - lo).length().max(1e-9)
}

/// The parameters and points of an isoparametric curve (97 samples, one
/// grid evaluation).
fn iso_params(s: &dyn ParamSurfaceDeriv<Point = DVec3>, line: IsoLine) -> Vec<(DVec2, DVec3)> {
    let (du, dv) = s.domain();
    let (us, vs): (Vec<f64>, Vec<f64>) = match line {
        IsoLine::U(u) => (
            vec![u],
            (0..=96).map(|k| dv.global(k as f64 / 96.0)).collect(),
        ),
        IsoLine::V(v) => (
            (0..=96).map(|k| du.global(k as f64 / 96.0)).collect(),
            vec![v],
        ),
    };
    let mut pts = vec![DVec3::ZERO; us.len() * vs.len()];
    if s.eval_grid(&us, &vs, &mut pts).is_err() {
        return Vec::new();
    }
    let uvs = us
        .iter()
        .flat_map(|u| vs.iter().map(move |v| DVec2::new(*u, *v)));
    uvs.zip(pts).collect()
}

/// The runs of `samples` whose parameters `inside` accepts.
fn clipped(samples: &[(DVec2, DVec3)], inside: &dyn Fn(f64, f64) -> bool) -> Vec<Vec<DVec3>> {
    let mut runs: Vec<Vec<DVec3>> = vec![Vec::new()];
    for (uv, p) in samples {
        if inside(uv.x, uv.y) {
            runs.last_mut().expect("one run at least").push(*p);
        } else if runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| r.len() > 1);
    runs
}

/// A twentieth of the mesh's bounding box diagonal.
fn normal_length(mesh: &SurfaceMesh) -> f64 {
    let Some(first) = mesh.positions.first() else {
        return 1.0;
    };
    let (lo, hi) = mesh
        .positions
        .iter()
        .fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    ((hi - lo).length() / 20.0).max(1e-6)
}

/// An isoparametric curve: `u` fixed or `v` fixed.
#[derive(Clone, Copy, Debug)]
pub enum IsoLine {
    /// The curve `v ↦ S(u, v)`.
    U(f64),
    /// The curve `u ↦ S(u, v)`.
    V(f64),
}

/// The isoparametric curve `line` of `s` as a polyline of 97 points.
pub fn iso_line(s: &dyn ParamSurfaceDeriv<Point = DVec3>, line: IsoLine) -> Vec<DVec3> {
    iso_params(s, line).into_iter().map(|(_, p)| p).collect()
}

/// The colour of the probe: the picked point, its lines and local hull.
pub const PROBE: [f32; 4] = rgba(235, 90, 210, 255);

/// The probe of object `o` at `(u, v)` (global parameters): the point,
/// its two isoparametric curves, the object's construction there (a
/// Gregory patch's blended net), and with `hull`, for a NURBS surface, the
/// control points whose convex hull holds the surface over the span pair
/// there (with their sub-net).
pub fn probe(g: &mut Geometry, o: &dyn ObjectKind, uv: DVec2, hull: bool) {
    let Some(ps) = o.param_surface() else {
        return;
    };
    let (u, v) = (uv.x, uv.y);
    if o.triangular() {
        // the lines u, v and w = 1 − u − v constant through the point,
        // inside the triangle
        let inside = |a: f64, b: f64| a + b <= 1.0 + 1e-12;
        let w = 1.0 - u - v;
        let diagonal: Vec<(DVec2, DVec3)> = (0..=96)
            .map(|k| {
                let a = (1.0 - w) * k as f64 / 96.0;
                let at = DVec2::new(a, 1.0 - w - a);
                (at, ps.eval(at.x, at.y))
            })
            .collect();
        let lines = [
            iso_params(ps, IsoLine::U(u)),
            iso_params(ps, IsoLine::V(v)),
            diagonal,
        ];
        for line in &lines {
            for piece in clipped(line, &inside) {
                g.polyline(&piece, 3.0, PROBE);
            }
        }
    } else {
        g.polyline(&iso_line(ps, IsoLine::U(u)), 3.0, PROBE);
        g.polyline(&iso_line(ps, IsoLine::V(v)), 3.0, PROBE);
    }
    let made = o.construction_at(uv);
    for line in &made.net {
        g.polyline(line, 1.6, PROBE);
    }
    for p in &made.handles {
        g.dot(*p, 10.0, PROBE);
    }
    let Some(s) = o.surface().filter(|_| hull) else {
        g.dot(ps.eval(u, v), 13.0, rgba(255, 255, 255, 255));
        return;
    };
    let (rows, cols) = s.local_hull(u, v);
    let pts = s.points();
    let (_, n) = s.homogeneous().shape();
    for i in rows.clone() {
        let row: Vec<DVec3> = cols.clone().map(|j| pts[i * n + j]).collect();
        g.polyline(&row, 2.0, PROBE);
    }
    for j in cols.clone() {
        let col: Vec<DVec3> = rows.clone().map(|i| pts[i * n + j]).collect();
        g.polyline(&col, 2.0, PROBE);
    }
    for i in rows {
        for j in cols.clone() {
            g.dot(pts[i * n + j], 11.0, PROBE);
        }
    }
    g.dot(s.eval(u, v), 13.0, rgba(255, 255, 255, 255));
}

/// The parameters of the surface point under `pos`: the nearest triangle
/// of `mesh` (projected by `to`, its depth measured from `eye`) that holds
/// `pos`, interpolated there.
pub fn pick_uv(
    mesh: &SurfaceMesh,
    to: &dyn Fn(DVec3) -> Option<Pos2>,
    eye: DVec3,
    pos: Pos2,
) -> Option<DVec2> {
    let screen: Vec<Option<Pos2>> = mesh.positions.iter().map(|p| to(*p)).collect();
    let mut best: Option<(f64, DVec2)> = None;
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| i as usize);
        let (Some(pa), Some(pb), Some(pc)) = (screen[a], screen[b], screen[c]) else {
            continue;
        };
        let Some([wa, wb, wc]) = barycentric(pa, pb, pc, pos) else {
            continue;
        };
        let depth = (mesh.positions[a] * wa + mesh.positions[b] * wb + mesh.positions[c] * wc
            - eye)
            .length();
        if best.is_none_or(|(d, _)| depth < d) {
            let uv = mesh.uvs[a] * wa + mesh.uvs[b] * wb + mesh.uvs[c] * wc;
            best = Some((depth, uv));
        }
    }
    best.map(|(_, uv)| uv)
}

/// The barycentric coordinates of `p` in the screen triangle `a b c`, if it
/// holds `p` (and is not degenerate).
fn barycentric(a: Pos2, b: Pos2, c: Pos2, p: Pos2) -> Option<[f64; 3]> {
    let (ax, ay) = (f64::from(a.x), f64::from(a.y));
    let (bx, by) = (f64::from(b.x) - ax, f64::from(b.y) - ay);
    let (cx, cy) = (f64::from(c.x) - ax, f64::from(c.y) - ay);
    let (px, py) = (f64::from(p.x) - ax, f64::from(p.y) - ay);
    let det = bx * cy - by * cx;
    if det.abs() < 1e-9 {
        return None;
    }
    let wb = (px * cy - py * cx) / det;
    let wc = (bx * py - by * px) / det;
    let wa = 1.0 - wb - wc;
    let eps = -1e-9;
    (wa >= eps && wb >= eps && wc >= eps).then_some([wa, wb, wc])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_colour_map_runs_blue_white_red() {
        assert_eq!(diverging(0.0), [0.95, 0.95, 0.95, 1.0]);
        assert!(diverging(-1.0)[2] > 0.8 && diverging(-1.0)[0] < 0.2);
        assert!(diverging(1.0)[0] > 0.8 && diverging(1.0)[2] < 0.2);
        assert_eq!(diverging(7.0), diverging(1.0));
    }

    #[test]
    fn a_sphere_maps_its_constant_curvature_and_picks_its_parameters() {
        let s = NurbsSurface::sphere(2.0).unwrap();
        let o = crate::document::SurfaceObject::new("sphere", s.clone());
        let display = SurfaceDisplay {
            shading: Shading::Gaussian,
            ..SurfaceDisplay::default()
        };
        let look = build(&SurfaceSource::of(&o).unwrap(), None, &display);
        let legend = look.legend.expect("a colour map has a legend");
        assert!((legend.limit - 0.25).abs() < 1e-9, "{legend:?}");
        assert!((legend.max - 0.25).abs() < 1e-9, "{legend:?}");
        assert_eq!(look.geometry.triangles.len(), look.mesh.triangles.len() * 3);
        // looking down the z axis from above, the pointer at the centre is
        // over the north pole's cap: its picked point lies on top
        let to = |p: DVec3| {
            Some(Pos2::new(
                (100.0 + p.x * 10.0) as f32,
                (100.0 - p.y * 10.0) as f32,
            ))
        };
        let eye = DVec3::new(0.0, 0.0, 50.0);
        let uv = pick_uv(&look.mesh, &to, eye, Pos2::new(103.0, 101.0)).expect("over the sphere");
        let p = s.eval(uv.x, uv.y);
        assert!(p.z > 1.8, "{p} at {uv}");
        assert!((p.x - 0.3).abs() < 0.05 && (p.y + 0.1).abs() < 0.05, "{p}");
        assert!(pick_uv(&look.mesh, &to, eye, Pos2::new(0.0, 0.0)).is_none());
    }

    #[test]
    fn zebra_flags_its_vertices_and_plain_does_not() {
        let o = crate::document::SurfaceObject::new("c", NurbsSurface::cylinder(1.0, 2.0).unwrap());
        let s = SurfaceSource::of(&o).unwrap();
        let zebra = build(
            &s,
            None,
            &SurfaceDisplay {
                shading: Shading::Zebra,
                ..SurfaceDisplay::default()
            },
        );
        assert!(zebra.geometry.triangles.iter().all(|v| v.normal[3] == 1.0));
        let plain = build(&s, None, &SurfaceDisplay::default());
        assert!(plain.geometry.triangles.iter().all(|v| v.normal[3] == 0.0));
        assert!(plain.legend.is_none());
        let bare = build(
            &s,
            None,
            &SurfaceDisplay {
                shaded: false,
                iso: false,
                ..SurfaceDisplay::default()
            },
        );
        assert!(bare.geometry.triangles.is_empty() && bare.geometry.segments.is_empty());
        let wire = build(
            &s,
            None,
            &SurfaceDisplay {
                shaded: false,
                iso: false,
                wireframe: true,
                ..SurfaceDisplay::default()
            },
        );
        assert!(!wire.geometry.segments.is_empty());
    }

    #[test]
    fn a_gregory_patch_is_drawn_over_its_unit_square_with_its_blends_probed() {
        let o = match crate::document::gallery::gregory_patch().unwrap() {
            crate::document::SceneObject::Gregory(g) => *g,
            _ => unreachable!(),
        };
        let src = SurfaceSource::of(&o).unwrap();
        assert_eq!(src.breaks, [vec![0.0, 1.0], vec![0.0, 1.0]]);
        let look = build(&src, None, &SurfaceDisplay::default());
        assert!(look.error.is_none());
        // the mesh lies on the patch
        for (p, uv) in look.mesh.positions.iter().zip(&look.mesh.uvs) {
            assert!((*p - o.patch().eval(uv.x, uv.y)).length() < 1e-12);
        }
        let mut g = Geometry::default();
        probe(&mut g, &o, DVec2::new(0.3, 0.6), true);
        // the two isoparametric lines, the blended net's 8 rows and columns
        // with the 4 twin segments; its 4 blended points and the point
        assert!(
            g.segments.len() >= 2 * 96 + 8 * 3 + 4,
            "{}",
            g.segments.len()
        );
        assert_eq!(g.dots.len(), 5);
    }
}
