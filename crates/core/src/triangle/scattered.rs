//! Split surfaces for scattered data (lecture §9.6): the Delaunay
//! triangulation of points of the plane (spade), gradients at the data
//! points, the Clough–Tocher interpolant (§9.6.1): on every triangle three
//! cubic triangular patches meeting at its centroid, and the Powell–Sabin
//! interpolant ([`PowellSabin`], §9.6.2): six quadratic patches per
//! triangle; both `C¹` over the whole triangulation, each piece a
//! [`TriangularPatch`] so that every patch operation applies.
//!
//! The Clough–Tocher control points of a triangle `(V₁, V₂, V₃)` with
//! centroid `V₄` (lecture Fig. 9.12), written `c_abcd` with `a + b + c + d
//! = 3` for the exponents of the four points (one of `a, b, c` is 0 on
//! each sub-triangle):
//!
//! - ■ `c3000 = f(V₁)`, …, the data;
//! - ○ `c2100 = f₁ + ∇f₁·(V₂ − V₁)/3`, `c2010`, …, from the gradients;
//! - `c2001 = (c3000 + c2100 + c2010)/3`: the tangent plane at `V₁` (so
//!   the sub-patches meet with `C¹` at the vertices);
//! - × on each edge `V_A V_B` the cross-boundary derivative along a
//!   direction `E_A4 + g E_AB` is required to be linear, which fixes the
//!   point beside the edge: `c = (g(−c_A + 3c_AAB − 3c_ABB + c_B) + (−c_A +
//!   2c_AAB − c_ABB + c_AAD + c_BBD))/2` (the second difference of that
//!   quadratic derivative set to 0). Two neighbours that agree on the
//!   direction join with `C¹` across the edge. [`CrossDirection`] chooses
//!   it: the edge's normal (the lecture's "orthogonal" derivative), or the
//!   line between the two triangles' centroids (affine invariant, the
//!   choice of scipy's `CloughTocher2DInterpolator`); on the hull, the
//!   normal or the direction from the edge's midpoint to the centroid;
//! - □ `c1002 = (c1101 + c1011 + c2001)/3`, …: each point next to the
//!   centroid is the mean of its three neighbours, which makes the three
//!   sub-patches `C¹` across their common edges (the diamonds are flat);
//! - • `c0003 = (c1002 + c0102 + c0012)/3`: the centroid's point is the
//!   mean of the three around it, in their plane (`C¹` there).
//!
//! The interpolant reproduces quadratic polynomials given their exact
//! gradients: the cross-boundary derivative of a quadratic is linear along
//! every edge, and every other rule is exact for it (tested).

use alloc::vec::Vec;
use glam::DVec2;
use spade::handles::FixedVertexHandle;
use spade::{
    DelaunayTriangulation, HierarchyHintGenerator, Point2, PositionInTriangulation, Triangulation,
};

use super::barycentric::DomainTriangle;
use super::patch::TriangularPatch;
use crate::error::{Error, Result};
use crate::linalg::Matrix;
use crate::vector::check_finite;

/// The start of the walk: a `cols × rows` grid over `[lo, hi]`, each cell
/// with the triangle that holds its centre (triangle 0 for a centre
/// outside the hull: the walk finds its way from there).
#[derive(Clone, Debug)]
struct Grid {
    lo: DVec2,
    cell: DVec2,
    cols: usize,
    rows: usize,
    start: Vec<usize>,
}

/// spade's triangulation with the hierarchy of hints.
type Tri = DelaunayTriangulation<Point2<f64>, (), (), (), HierarchyHintGenerator<f64>>;

/// The Delaunay triangulation of points of the plane (lecture §9.6 step 1,
/// by spade), with each triangle's neighbours and point location.
#[derive(Clone, Debug)]
pub struct Delaunay {
    points: Vec<DVec2>,
    triangles: Vec<[usize; 3]>,
    neighbours: Vec<[Option<usize>; 3]>,
    domains: Vec<DomainTriangle>,
    /// Per triangle, `u = a₀(x − a₂) + a₁(y − a₅)` and `v = a₃(x − a₂) +
    /// a₄(y − a₅)`, `(a₂, a₅)` its corner `T`: its barycentric coordinates
    /// as an affine map, for the walk.
    affine: Vec<[f64; 6]>,
    /// A grid over the points' box: for each cell, a triangle near its
    /// centre to start the walk from.
    grid: Grid,
    /// With a hierarchy of hints: point location in `O(log n)` steps for
    /// queries in any order.
    tri: Tri,
    /// spade's face index to ours.
    face_to_triangle: Vec<usize>,
}

impl Delaunay {
    /// The Delaunay triangulation of `points` (its vertices numbered as
    /// the points; cocircular points are split by spade's choice).
    ///
    /// # Errors
    /// [`Error::TooShort`] for fewer than 3 points; [`Error::NonFinite`];
    /// [`Error::Coincident`] for a point equal to an earlier one (its
    /// index); [`Error::Degenerate`] when every point lies on one line, or
    /// when the triangulation has a triangle too flat to carry barycentric
    /// coordinates (three nearly collinear points on the hull: twice its
    /// area below `1e-12` of its longest side squared). A coordinate beyond
    /// spade's range (magnitude above about `3e60`, or nonzero below about
    /// `2e-43`) is reported as [`Error::NonFinite`].
    pub fn new(points: &[DVec2]) -> Result<Self> {
        if points.len() < 3 {
            return Err(Error::TooShort {
                what: "scattered data points",
                needed: 3,
                got: points.len(),
            });
        }
        check_finite("scattered data points", points)?;
        let mut tri: Tri = DelaunayTriangulation::new();
        for (k, p) in points.iter().enumerate() {
            let before = tri.num_vertices();
            tri.insert(Point2::new(p.x, p.y))
                .map_err(|_| Error::NonFinite {
                    what: "scattered data point (out of spade's range)",
                    index: Some(k),
                })?;
            if tri.num_vertices() == before {
                return Err(Error::Coincident {
                    what: "scattered data points (a point repeats an earlier one)",
                    index: k,
                });
            }
        }
        if tri.num_inner_faces() == 0 {
            return Err(Error::Degenerate {
                what: "scattered data (every point on one line)",
            });
        }
        let mut face_to_triangle = alloc::vec![usize::MAX; tri.num_all_faces()];
        let mut triangles = Vec::with_capacity(tri.num_inner_faces());
        for (t, face) in tri.inner_faces().enumerate() {
            face_to_triangle[face.fix().index()] = t;
            triangles.push(face.vertices().map(|v| v.fix().index()));
        }
        let mut neighbours = Vec::with_capacity(triangles.len());
        for face in tri.inner_faces() {
            // edge k of spade's face runs from vertex k to k + 1: the one
            // opposite vertex k is edge k + 1
            let edges = face.adjacent_edges();
            let across = |k: usize| {
                edges[(k + 1) % 3]
                    .rev()
                    .face()
                    .as_inner()
                    .map(|f| face_to_triangle[f.fix().index()])
            };
            neighbours.push([across(0), across(1), across(2)]);
        }
        let domains = triangles
            .iter()
            .map(|t| DomainTriangle::new(points[t[0]], points[t[1]], points[t[2]]))
            .collect::<Result<Vec<_>>>()?;
        let affine = domains
            .iter()
            .map(|d| {
                let [_, s, t] = d.corners();
                let det = d.determinant();
                // u = det(p − T, S − T)/det, v = det(R − T, p − T)/det
                let r = d.corners()[0];
                let (sx, sy) = (s.x - t.x, s.y - t.y);
                let (rx, ry) = (r.x - t.x, r.y - t.y);
                // relative to T, so that data far from the origin keep
                // their digits
                [sy / det, -sx / det, t.x, -ry / det, rx / det, t.y]
            })
            .collect();
        let mut mesh = Delaunay {
            points: points.to_vec(),
            triangles,
            neighbours,
            domains,
            affine,
            grid: Grid {
                lo: DVec2::ZERO,
                cell: DVec2::ONE,
                cols: 0,
                rows: 0,
                start: Vec::new(),
            },
            tri,
            face_to_triangle,
        };
        mesh.grid = mesh.build_grid();
        Ok(mesh)
    }

    /// About one cell per two triangles over the box of the points, each
    /// with the triangle spade locates at its centre (the first triangle
    /// for a centre outside the hull: the walk finds its way from there).
    fn build_grid(&self) -> Grid {
        let (lo, hi) = self
            .points
            .iter()
            .fold((self.points[0], self.points[0]), |(a, b), p| {
                (a.min(*p), b.max(*p))
            });
        let size = (hi - lo).max(DVec2::splat(1e-300));
        let n = (self.triangles.len() / 2).max(1) as f64;
        let aspect = size.x / size.y;
        let cols = ((n * aspect).sqrt().ceil() as usize).clamp(1, 4096);
        let rows = ((n / aspect).sqrt().ceil() as usize).clamp(1, 4096);
        let cell = DVec2::new(size.x / cols as f64, size.y / rows as f64);
        let mut start = Vec::with_capacity(cols * rows);
        for r in 0..rows {
            for c in 0..cols {
                let centre = lo + DVec2::new((c as f64 + 0.5) * cell.x, (r as f64 + 0.5) * cell.y);
                start.push(self.locate_spade(centre).map_or(0, |(t, _)| t));
            }
        }
        Grid {
            lo,
            cell,
            cols,
            rows,
            start,
        }
    }

    /// The points.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// The triangles, as indices of the points, counter-clockwise.
    pub fn triangles(&self) -> &[[usize; 3]] {
        &self.triangles
    }

    /// The neighbour of each triangle across the edge opposite each of
    /// its corners (`None` on the convex hull).
    pub fn neighbours(&self) -> &[[Option<usize>; 3]] {
        &self.neighbours
    }

    /// Triangle `t` as a domain triangle.
    pub fn domain(&self, t: usize) -> &DomainTriangle {
        &self.domains[t]
    }

    /// The triangle holding `p` and the barycentric coordinates of `p`
    /// there: a walk from the triangle at `p`'s grid cell across the edges
    /// `p` lies beyond, or spade's point location where the walk gives up.
    /// A point within rounding (`1e-13` in barycentric terms) of the hull
    /// counts as inside.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::ParameterOutOfRange`] outside the
    /// convex hull of the points.
    pub fn locate(&self, p: DVec2) -> Result<(usize, [f64; 3])> {
        check_finite("query point", &[p])?;
        // outside the points' box is outside the hull (and spade's range
        // is not put to the test)
        let g = &self.grid;
        let hi = g.lo + g.cell * DVec2::new(g.cols as f64, g.rows as f64);
        let slack = (hi - g.lo) * 1e-12;
        if p.cmplt(g.lo - slack).any() || p.cmpgt(hi + slack).any() {
            return Err(Error::ParameterOutOfRange {
                what: "query point (outside the convex hull of the data)",
                value: if p.x < g.lo.x || p.x > hi.x { p.x } else { p.y },
            });
        }
        if let Some(found) = self.walk(p) {
            return Ok(found);
        }
        self.locate_spade(p)
    }

    /// The walk from the grid cell's triangle towards `p`, across the edge
    /// of the most negative coordinate each time: the triangle and the
    /// coordinates there, or `None` when it leaves the hull or takes too
    /// long (then spade decides).
    fn walk(&self, p: DVec2) -> Option<(usize, [f64; 3])> {
        let g = &self.grid;
        let cell = ((p - g.lo) / g.cell).floor();
        let (c, r) = (
            (cell.x.max(0.0) as usize).min(g.cols.checked_sub(1)?),
            (cell.y.max(0.0) as usize).min(g.rows.checked_sub(1)?),
        );
        let mut t = *g.start.get(r * g.cols + c)?;
        const SLACK: f64 = -1e-13;
        for _ in 0..(64 + self.triangles.len().min(4096)) {
            let a = &self.affine[t];
            let (dx, dy) = (p.x - a[2], p.y - a[5]);
            let u = a[0] * dx + a[1] * dy;
            let v = a[3] * dx + a[4] * dy;
            let b = [u, v, 1.0 - u - v];
            let (k, least) = (0..3).fold(
                (0, b[0]),
                |(k, m), i| if b[i] < m { (i, b[i]) } else { (k, m) },
            );
            if least >= SLACK {
                return Some((t, b));
            }
            t = self.neighbours[t][k]?;
        }
        None
    }

    /// spade's point location.
    fn locate_spade(&self, p: DVec2) -> Result<(usize, [f64; 3])> {
        let face = match self.tri.locate(Point2::new(p.x, p.y)) {
            PositionInTriangulation::OnFace(f) => Some(f.index()),
            PositionInTriangulation::OnEdge(e) => {
                let e = self.tri.directed_edge(e);
                e.face()
                    .as_inner()
                    .or_else(|| e.rev().face().as_inner())
                    .map(|f| f.fix().index())
            }
            PositionInTriangulation::OnVertex(v) => self
                .tri
                .vertex(v)
                .out_edges()
                .find_map(|e| e.face().as_inner())
                .map(|f| f.fix().index()),
            _ => None,
        };
        let Some(face) = face else {
            return Err(Error::ParameterOutOfRange {
                what: "query point (outside the convex hull of the data)",
                value: p.x,
            });
        };
        let t = self.face_to_triangle[face];
        Ok((t, self.domains[t].barycentric(p)?))
    }

    /// The other ends of the edges at vertex `v`.
    fn ring(&self, v: usize) -> Vec<usize> {
        self.tri
            .vertex(FixedVertexHandle::from_index(v))
            .out_edges()
            .map(|e| e.to().fix().index())
            .collect()
    }
}

/// How the gradients at the data points are found (lecture §9.6 step 3).
#[derive(Clone, Debug, PartialEq)]
pub enum Gradients {
    /// Given, one per point.
    Exact(Vec<DVec2>),
    /// The least-squares quadratic through each point's value and its
    /// neighbours' (those sharing an edge with it; a plane where there are
    /// fewer than five or the quadratic fit is singular, and zero where
    /// neither fits).
    LocalQuadratic,
    /// The global estimate of Nielson (1983) and Renka and Cline (1984),
    /// as scipy's `CloughTocher2DInterpolator` makes it: the gradients that
    /// minimize the sum over the edges of `∫ |w''|²`, `w` the cubic along
    /// the edge with the end values and the gradients' projections on it,
    /// by Gauss–Seidel sweeps over the points in order (each point's 2 × 2
    /// system `Σ 4 E Eᵀ/L³ ∇f = Σ (6 Δf − 2 E·∇f_other) E/L³` over its
    /// edges `E`), from zero, until no gradient changes by more than `tol`
    /// (relative to it where it exceeds 1) in a sweep. The sweeps stop
    /// after [`MAX_GRADIENT_WORK`] edge visits in all, whatever
    /// `max_sweeps` says, and after 64 sweeps in a row that do not lower
    /// the largest change (the rounding of the sweeps reached: a tolerance
    /// below it cannot be met).
    Global {
        /// The stopping tolerance (scipy's default: `1e-6`).
        tol: f64,
        /// The most sweeps (scipy's default: 400).
        max_sweeps: usize,
    },
}

/// The most edge visits the sweeps of [`Gradients::Global`] make in all
/// (2^28, about a second): past it the estimate stops with
/// [`Error::ToleranceNotMet`] and the change it reached.
pub const MAX_GRADIENT_WORK: usize = 1 << 28;

/// The global minimum-curvature gradients (see [`Gradients::Global`]).
fn global_gradients(
    mesh: &Delaunay,
    values: &[f64],
    tol: f64,
    max_sweeps: usize,
) -> Result<Vec<DVec2>> {
    crate::vector::check_tolerance(tol)?;
    let n = mesh.points.len();
    let rings: Vec<Vec<usize>> = (0..n).map(|v| mesh.ring(v)).collect();
    let mut y = alloc::vec![DVec2::ZERO; n];
    let mut err = f64::INFINITY;
    let per_sweep = rings.iter().map(Vec::len).sum::<usize>().max(1);
    let (mut best, mut stalled) = (f64::INFINITY, 0usize);
    for _ in 0..max_sweeps.min((MAX_GRADIENT_WORK / per_sweep).max(1)) {
        err = 0.0f64;
        for v in 0..n {
            let (mut q, mut s) = ([0.0f64; 3], DVec2::ZERO);
            for &w in &rings[v] {
                let e = mesh.points[w] - mesh.points[v];
                let l3 = e.length().powi(3);
                q[0] += 4.0 * e.x * e.x / l3;
                q[1] += 4.0 * e.x * e.y / l3;
                q[2] += 4.0 * e.y * e.y / l3;
                let rhs = 6.0 * (values[w] - values[v]) - 2.0 * e.dot(y[w]);
                s += e * (rhs / l3);
            }
            let det = q[0] * q[2] - q[1] * q[1];
            if !det.is_finite() || det == 0.0 {
                return Err(Error::Singular {
                    what: "gradient estimate at a point (no two of its edges span the plane)",
                });
            }
            let r = DVec2::new(q[2] * s.x - q[1] * s.y, -q[1] * s.x + q[0] * s.y) / det;
            let change = (y[v] - r).abs().max_element() / r.abs().max_element().max(1.0);
            if !change.is_finite() {
                return Err(Error::NumericOverflow {
                    what: "global gradient estimate",
                });
            }
            err = err.max(change);
            y[v] = r;
        }
        if err < tol {
            return Ok(y);
        }
        // A change that has not reached a new low for STALL sweeps has met
        // the rounding of the sweeps: no further sweep gets below it.
        if err < best {
            (best, stalled) = (err, 0);
        } else {
            stalled += 1;
            if stalled >= STALL {
                return Err(Error::ToleranceNotMet { achieved: best });
            }
        }
    }
    Err(Error::ToleranceNotMet { achieved: err })
}

/// The sweeps of [`Gradients::Global`] without a new lowest change after
/// which the estimate stops.
const STALL: usize = 64;

/// The direction of the cross-boundary derivative that is linear along
/// each edge (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CrossDirection {
    /// The edge's normal (the lecture's orthogonal derivative).
    Normal,
    /// The line between the centroids of the two triangles at the edge
    /// (affine invariant; from the edge's midpoint to the centroid on the
    /// hull), as scipy's `CloughTocher2DInterpolator` takes it.
    #[default]
    Centroids,
}

/// The Clough–Tocher interpolant of scattered data (lecture §9.6.1).
#[derive(Clone, Debug)]
pub struct CloughTocher {
    mesh: Delaunay,
    values: Vec<f64>,
    gradients: Vec<DVec2>,
    /// Per triangle, the nets of the cubic patches over `(V₁, V₂, V₄)`,
    /// `(V₂, V₃, V₄)` and `(V₃, V₁, V₄)`, side by side (evaluation follows
    /// no pointers).
    nets: Vec<[[f64; 10]; 3]>,
}

/// The least-squares gradient at vertex `v`.
fn local_gradient(mesh: &Delaunay, values: &[f64], v: usize) -> DVec2 {
    let p = mesh.points[v];
    let ring = mesh.ring(v);
    let rows: Vec<(DVec2, f64)> = ring
        .iter()
        .map(|&w| (mesh.points[w] - p, values[w] - values[v]))
        .collect();
    let fit = |cols: usize| -> Option<DVec2> {
        let basis =
            |d: DVec2| -> [f64; 5] { [d.x, d.y, 0.5 * d.x * d.x, d.x * d.y, 0.5 * d.y * d.y] };
        let mut ata = alloc::vec![0.0; cols * cols];
        let mut atb = alloc::vec![0.0; cols];
        for (d, z) in &rows {
            let b = basis(*d);
            for r in 0..cols {
                atb[r] += b[r] * z;
                for c in 0..cols {
                    ata[r * cols + c] += b[r] * b[c];
                }
            }
        }
        let m = Matrix::from_rows(cols, cols, ata).ok()?;
        let x = m.solve(&atb).ok()?;
        let g = DVec2::new(x[0], x[1]);
        g.is_finite().then_some(g)
    };
    let quadratic = if rows.len() >= 5 { fit(5) } else { None };
    quadratic.or_else(|| fit(2)).unwrap_or(DVec2::ZERO)
}

impl CloughTocher {
    /// The interpolant of `values` at `points` with the gradients from
    /// `gradients` and the cross-boundary directions `cross`.
    ///
    /// ```
    /// use casteljau::triangle::scattered::{CloughTocher, CrossDirection, Gradients};
    /// use glam::DVec2;
    /// let pts = [DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ONE, DVec2::new(0.4, 0.6)];
    /// // a quadratic with its exact gradients is reproduced
    /// let f = |p: DVec2| 1.0 + p.x - 2.0 * p.y + p.x * p.y + 0.5 * p.y * p.y;
    /// let grad = |p: DVec2| DVec2::new(1.0 + p.y, -2.0 + p.x + p.y);
    /// let ct = CloughTocher::new(
    ///     &pts,
    ///     &pts.map(f),
    ///     Gradients::Exact(pts.map(grad).to_vec()),
    ///     CrossDirection::Normal,
    /// )?;
    /// let q = DVec2::new(0.3, 0.45);
    /// assert!((ct.eval(q)? - f(q)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`Delaunay::new`]; [`Error::LengthMismatch`] unless there is a
    /// value (and an exact gradient) per point; [`Error::NonFinite`];
    /// for [`Gradients::Global`], [`Error::InvalidTolerance`],
    /// [`Error::Singular`], [`Error::NumericOverflow`], and
    /// [`Error::ToleranceNotMet`] when the sweeps run out first.
    pub fn new(
        points: &[DVec2],
        values: &[f64],
        gradients: Gradients,
        cross: CrossDirection,
    ) -> Result<Self> {
        let (mesh, gradients) = Self::check_and_gradients(points, values, gradients)?;
        let nets = (0..mesh.triangles.len())
            .map(|t| element(&mesh, values, &gradients, cross, t))
            .collect::<Result<Vec<_>>>()?;
        Ok(CloughTocher {
            mesh,
            values: values.to_vec(),
            gradients,
            nets,
        })
    }

    /// The triangulation of `points` and the gradients there, after the
    /// checks of [`CloughTocher::new`].
    fn check_and_gradients(
        points: &[DVec2],
        values: &[f64],
        gradients: Gradients,
    ) -> Result<(Delaunay, Vec<DVec2>)> {
        if values.len() != points.len() {
            return Err(Error::LengthMismatch {
                what: "values for the scattered points",
                expected: points.len(),
                got: values.len(),
            });
        }
        check_finite("scattered data values", values)?;
        let mesh = Delaunay::new(points)?;
        let gradients = match gradients {
            Gradients::Exact(g) => {
                if g.len() != points.len() {
                    return Err(Error::LengthMismatch {
                        what: "gradients for the scattered points",
                        expected: points.len(),
                        got: g.len(),
                    });
                }
                check_finite("gradients", &g)?;
                g
            }
            Gradients::LocalQuadratic => (0..points.len())
                .map(|v| local_gradient(&mesh, values, v))
                .collect(),
            Gradients::Global { tol, max_sweeps } => {
                global_gradients(&mesh, values, tol, max_sweeps)?
            }
        };
        Ok((mesh, gradients))
    }

    /// The triangulation.
    pub fn mesh(&self) -> &Delaunay {
        &self.mesh
    }

    /// The data values.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The gradients at the data points (given or estimated).
    pub fn gradients(&self) -> &[DVec2] {
        &self.gradients
    }

    /// The three cubic patches of triangle `t`: over `(V₁, V₂, V₄)`, `(V₂,
    /// V₃, V₄)` and `(V₃, V₁, V₄)`, `V₄` its centroid.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a triangle that is not there.
    pub fn patches(&self, t: usize) -> Result<[TriangularPatch<f64>; 3]> {
        let nets = self.nets.get(t).ok_or(Error::IndexOutOfRange {
            what: "triangles",
            index: t,
            len: self.nets.len(),
        })?;
        Ok(nets.map(|net| TriangularPatch::new(3, net.to_vec()).expect("a finite cubic net")))
    }

    /// The interpolant at `p`.
    ///
    /// # Errors
    /// As [`Delaunay::locate`]: outside the convex hull the interpolant is
    /// not defined, and says so.
    pub fn eval(&self, p: DVec2) -> Result<f64> {
        let (t, b) = self.mesh.locate(p)?;
        // the sub-triangle: the one without the corner of least weight;
        // there the point's coordinates are b − min (twice) and 3·min
        let k = (0..3)
            .min_by(|x, y| b[*x].total_cmp(&b[*y]))
            .expect("three coordinates");
        let m = b[k];
        let (sub, bary) = match k {
            2 => (0, [b[0] - m, b[1] - m, 3.0 * m]),
            0 => (1, [b[1] - m, b[2] - m, 3.0 * m]),
            _ => (2, [b[2] - m, b[0] - m, 3.0 * m]),
        };
        // de Casteljau on a copy of the net (lecture Alg. 9.1)
        let mut work = self.nets[t][sub];
        for m in (1..=3).rev() {
            super::patch::step(&mut work, m, bary);
        }
        crate::vector::check_result("Clough-Tocher value", &[work[0]])?;
        Ok(work[0])
    }

    /// The interpolant at every point of `ps` into `out`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` has a slot per point; as
    /// [`CloughTocher::eval`] for each.
    pub fn eval_many(&self, ps: &[DVec2], out: &mut [f64]) -> Result<()> {
        if ps.len() != out.len() {
            return Err(Error::LengthMismatch {
                what: "values for the query points",
                expected: ps.len(),
                got: out.len(),
            });
        }
        for (o, p) in out.iter_mut().zip(ps) {
            *o = self.eval(*p)?;
        }
        Ok(())
    }
}

/// The Powell–Sabin interpolant of scattered data (lecture §9.6.2): on
/// every triangle six quadratic triangular patches, `C¹` over the whole
/// triangulation.
///
/// Each triangle `(V₁, V₂, V₃)` is split at its incentre `Z` (●; the
/// segment between the incentres of two neighbours crosses their common
/// edge) and at one point `M` of each edge: where that segment crosses it,
/// or on the hull where the incircle touches it. The six sub-triangles
/// `(V₁, M₁₂, Z), (M₁₂, V₂, Z), (V₂, M₂₃, Z), …` carry quadratic patches
/// whose 19 control points are fixed by the data alone (a quadratic `C¹`
/// spline on this split has exactly the nine degrees of freedom of three
/// values and three gradients):
///
/// - ■ `f(V_i)`; ○ the points halfway to `M` and to `Z`, in the tangent
///   plane of `V_i`: `a_ij = f_i + ∇f_i·(M_ij − V_i)/2`, `R_i = f_i +
///   ∇f_i·(Z − V_i)/2`;
/// - × at `M_ij = (1 − λ) V_i + λ V_j`: `(1 − λ) a_ij + λ a_ji` (the edge
///   `C¹` at `M`, the diamond of the outer edge);
/// - □ halfway from `M_ij` to `Z`: `(1 − λ) R_i + λ R_j` (the diamonds of
///   the inner edges);
/// - at `Z`: `Σ μ_i R_i` with `μ` the barycentric coordinates of `Z`, the
///   plane through the three `R_i` (`C¹` at `Z`).
///
/// Quadratics are reproduced given their exact gradients (tested).
#[derive(Clone, Debug)]
pub struct PowellSabin {
    mesh: Delaunay,
    gradients: Vec<DVec2>,
    /// Per triangle, the six sub-triangles and their patches.
    pieces: Vec<[(DomainTriangle, TriangularPatch<f64>); 6]>,
}

/// The incentre of triangle `t`.
fn incentre(mesh: &Delaunay, t: usize) -> DVec2 {
    let [a, b, c] = mesh.triangles[t].map(|i| mesh.points[i]);
    let (la, lb, lc) = ((b - c).length(), (c - a).length(), (a - b).length());
    (a * la + b * lb + c * lc) / (la + lb + lc)
}

impl PowellSabin {
    /// The interpolant of `values` at `points` with the gradients from
    /// `gradients`.
    ///
    /// ```
    /// use casteljau::triangle::scattered::{Gradients, PowellSabin};
    /// use glam::DVec2;
    /// let pts = [DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ONE, DVec2::new(0.4, 0.6)];
    /// let f = |p: DVec2| 2.0 - p.x + 3.0 * p.x * p.y - p.y * p.y;
    /// let grad = |p: DVec2| DVec2::new(-1.0 + 3.0 * p.y, 3.0 * p.x - 2.0 * p.y);
    /// let ps = PowellSabin::new(&pts, &pts.map(f), Gradients::Exact(pts.map(grad).to_vec()))?;
    /// let q = DVec2::new(0.7, 0.2);
    /// assert!((ps.eval(q)? - f(q)).abs() < 1e-14);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`CloughTocher::new`].
    pub fn new(points: &[DVec2], values: &[f64], gradients: Gradients) -> Result<Self> {
        let ct_like = CloughTocher::check_and_gradients(points, values, gradients)?;
        let (mesh, gradients) = ct_like;
        let z: Vec<DVec2> = (0..mesh.triangles.len())
            .map(|t| incentre(&mesh, t))
            .collect();
        let mut pieces = Vec::with_capacity(mesh.triangles.len());
        for t in 0..mesh.triangles.len() {
            let tri = mesh.triangles[t];
            let v = tri.map(|i| mesh.points[i]);
            let f = tri.map(|i| values[i]);
            let g = tri.map(|i| gradients[i]);
            let zt = z[t];
            // the edge points M_i,i+1 and their λ
            let mut m = [DVec2::ZERO; 3];
            let mut lambda = [0.5; 3];
            for e in 0..3 {
                let (a, b) = (v[e], v[(e + 1) % 3]);
                let d = b - a;
                // the edge opposite corner e + 2
                let lam = match mesh.neighbours[t][(e + 2) % 3] {
                    Some(n) => {
                        // where Z Z' crosses the line a + λ d
                        let w = z[n] - zt;
                        let den = d.perp_dot(w);
                        (zt - a).perp_dot(w) / den
                    }
                    None => (zt - a).dot(d) / d.length_squared(),
                };
                if !(lam > 0.0 && lam < 1.0) {
                    return Err(Error::Degenerate {
                        what: "Powell-Sabin split (an edge point outside its edge)",
                    });
                }
                lambda[e] = lam;
                m[e] = a + d * lam;
            }
            let mu = mesh.domains[t].barycentric(zt)?;
            let r: [f64; 3] = core::array::from_fn(|i| f[i] + g[i].dot(zt - v[i]) / 2.0);
            let zval = (0..3).map(|i| mu[i] * r[i]).sum::<f64>();
            let mut six: Vec<(DomainTriangle, TriangularPatch<f64>)> = Vec::with_capacity(6);
            for e in 0..3 {
                let (i, j) = (e, (e + 1) % 3);
                let lam = lambda[e];
                let a_ij = f[i] + g[i].dot(m[e] - v[i]) / 2.0;
                let a_ji = f[j] + g[j].dot(m[e] - v[j]) / 2.0;
                let b_m = (1.0 - lam) * a_ij + lam * a_ji;
                let s_ij = (1.0 - lam) * r[i] + lam * r[j];
                // (V_i, M, Z) and (M, V_j, Z), nets in storage order:
                // P020 / P011 P110 / P002 P101 P200
                let first =
                    TriangularPatch::new(2, alloc::vec![b_m, s_ij, a_ij, zval, r[i], f[i]])?;
                let second =
                    TriangularPatch::new(2, alloc::vec![f[j], r[j], a_ji, zval, s_ij, b_m])?;
                six.push((DomainTriangle::new(v[i], m[e], zt)?, first));
                six.push((DomainTriangle::new(m[e], v[j], zt)?, second));
            }
            pieces.push(six.try_into().map_err(|_| Error::Degenerate {
                what: "Powell-Sabin split",
            })?);
        }
        Ok(PowellSabin {
            mesh,
            gradients,
            pieces,
        })
    }

    /// The triangulation.
    pub fn mesh(&self) -> &Delaunay {
        &self.mesh
    }

    /// The gradients at the data points (given or estimated).
    pub fn gradients(&self) -> &[DVec2] {
        &self.gradients
    }

    /// The six sub-triangles of triangle `t` and their quadratic patches,
    /// `(V₁, M₁₂, Z), (M₁₂, V₂, Z), (V₂, M₂₃, Z), …`.
    ///
    /// # Errors
    /// [`Error::IndexOutOfRange`] for a triangle that is not there.
    pub fn pieces(&self, t: usize) -> Result<&[(DomainTriangle, TriangularPatch<f64>); 6]> {
        self.pieces.get(t).ok_or(Error::IndexOutOfRange {
            what: "triangles",
            index: t,
            len: self.pieces.len(),
        })
    }

    /// The interpolant at `p`.
    ///
    /// # Errors
    /// As [`Delaunay::locate`].
    pub fn eval(&self, p: DVec2) -> Result<f64> {
        let (t, _) = self.mesh.locate(p)?;
        // the sub-triangle that holds p best: the largest least coordinate
        let mut best: Option<(f64, usize, [f64; 3])> = None;
        for (k, (d, _)) in self.pieces[t].iter().enumerate() {
            let b = d.barycentric(p)?;
            let least = b[0].min(b[1]).min(b[2]);
            if best.is_none_or(|(l, ..)| least > l) {
                best = Some((least, k, b));
            }
        }
        let (_, k, b) = best.expect("six pieces");
        self.pieces[t][k].1.eval(b)
    }
}

/// The cross-boundary point beside edge `A → B` (see the module docs).
fn beside(g: f64, a: f64, aab: f64, abb: f64, b: f64, aad: f64, bbd: f64) -> f64 {
    (g * (-a + 3.0 * aab - 3.0 * abb + b) + (-a + 2.0 * aab - abb + aad + bbd)) / 2.0
}

/// The nets of the three patches of triangle `t`.
fn element(
    mesh: &Delaunay,
    values: &[f64],
    grads: &[DVec2],
    cross: CrossDirection,
    t: usize,
) -> Result<[[f64; 10]; 3]> {
    let [i1, i2, i3] = mesh.triangles[t];
    let (v1, v2, v3) = (mesh.points[i1], mesh.points[i2], mesh.points[i3]);
    let v4 = (v1 + v2 + v3) / 3.0;
    let (f1, f2, f3) = (values[i1], values[i2], values[i3]);
    let (g1, g2, g3) = (grads[i1], grads[i2], grads[i3]);
    // ○ from the gradients, and the tangent-plane points towards V4
    let c3000 = f1;
    let c2100 = f1 + g1.dot(v2 - v1) / 3.0;
    let c2010 = f1 + g1.dot(v3 - v1) / 3.0;
    let c0300 = f2;
    let c1200 = f2 + g2.dot(v1 - v2) / 3.0;
    let c0210 = f2 + g2.dot(v3 - v2) / 3.0;
    let c0030 = f3;
    let c1020 = f3 + g3.dot(v1 - v3) / 3.0;
    let c0120 = f3 + g3.dot(v2 - v3) / 3.0;
    let c2001 = (c3000 + c2100 + c2010) / 3.0;
    let c0201 = (c0300 + c1200 + c0210) / 3.0;
    let c0021 = (c0030 + c1020 + c0120) / 3.0;
    // × the direction E_A4 + g E_AB on the edge A → B opposite corner o
    let g_of = |o: usize, a: DVec2, b: DVec2, c_of: [usize; 3]| -> f64 {
        match (cross, mesh.neighbours[t][o]) {
            (CrossDirection::Normal, _) => -(v4 - a).dot(b - a) / (b - a).length_squared(),
            (CrossDirection::Centroids, None) => -0.5,
            (CrossDirection::Centroids, Some(n)) => {
                let [j1, j2, j3] = mesh.triangles[n];
                let centre = (mesh.points[j1] + mesh.points[j2] + mesh.points[j3]) / 3.0;
                let c = mesh.domains[t]
                    .barycentric(centre)
                    .expect("a finite centroid");
                // V4' − V4 ∝ (V4 − A) + g (B − A)
                let [co, cb] = [c[c_of[0]], c[c_of[2]]];
                (cb - co) / (3.0 * co - 1.0)
            }
        }
    };
    let c0111 = beside(
        g_of(0, v2, v3, [0, 1, 2]),
        c0300,
        c0210,
        c0120,
        c0030,
        c0201,
        c0021,
    );
    let c1011 = beside(
        g_of(1, v3, v1, [1, 2, 0]),
        c0030,
        c1020,
        c2010,
        c3000,
        c0021,
        c2001,
    );
    let c1101 = beside(
        g_of(2, v1, v2, [2, 0, 1]),
        c3000,
        c2100,
        c1200,
        c0300,
        c2001,
        c0201,
    );
    // □ and • the ring about the centroid and the centroid
    let c1002 = (c1101 + c1011 + c2001) / 3.0;
    let c0102 = (c1101 + c0111 + c0201) / 3.0;
    let c0012 = (c1011 + c0111 + c0021) / 3.0;
    let c0003 = (c1002 + c0102 + c0012) / 3.0;
    // each sub-patch P_ijk, in storage order, over (A, B, V4)
    // each sub-patch's net in storage order, from its exponents
    let net = |pts: &dyn Fn([usize; 3]) -> f64| -> [f64; 10] {
        let mut out = [0.0; 10];
        for (o, ijk) in out.iter_mut().zip(super::index::indices(3)) {
            *o = pts(ijk);
        }
        out
    };

    // c_abcd by exponents of (V1, V2, V3, V4)
    let c = |a: usize, b: usize, cc: usize, d: usize| -> f64 {
        match (a, b, cc, d) {
            (3, 0, 0, 0) => c3000,
            (0, 3, 0, 0) => c0300,
            (0, 0, 3, 0) => c0030,
            (0, 0, 0, 3) => c0003,
            (2, 1, 0, 0) => c2100,
            (2, 0, 1, 0) => c2010,
            (2, 0, 0, 1) => c2001,
            (0, 2, 1, 0) => c0210,
            (0, 2, 0, 1) => c0201,
            (0, 0, 2, 1) => c0021,
            (1, 2, 0, 0) => c1200,
            (1, 0, 2, 0) => c1020,
            (1, 0, 0, 2) => c1002,
            (0, 1, 2, 0) => c0120,
            (0, 1, 0, 2) => c0102,
            (0, 0, 1, 2) => c0012,
            (1, 1, 0, 1) => c1101,
            (1, 0, 1, 1) => c1011,
            _ => c0111,
        }
    };
    let nets = [
        net(&|[i, j, k]| c(i, j, 0, k)),
        net(&|[i, j, k]| c(0, i, j, k)),
        net(&|[i, j, k]| c(j, 0, i, k)),
    ];
    check_finite("Clough-Tocher control points", nets.as_flattened())?;
    Ok(nets)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::triangle::join::continuity;

    /// Points scattered over the unit square, with its corners.
    fn scattered(n: usize) -> Vec<DVec2> {
        let mut s = 12345u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut pts = alloc::vec![DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::ONE];
        pts.extend((0..n).map(|_| DVec2::new(next(), next())));
        pts
    }

    fn quadratic(p: DVec2) -> f64 {
        0.5 - 1.2 * p.x + 0.7 * p.y + 1.5 * p.x * p.x - 0.8 * p.x * p.y + 2.0 * p.y * p.y
    }

    fn quadratic_grad(p: DVec2) -> DVec2 {
        DVec2::new(-1.2 + 3.0 * p.x - 0.8 * p.y, 0.7 - 0.8 * p.x + 4.0 * p.y)
    }

    #[test]
    fn quadratics_are_reproduced_with_their_gradients() {
        let pts = scattered(40);
        let z: Vec<f64> = pts.iter().map(|p| quadratic(*p)).collect();
        let g: Vec<DVec2> = pts.iter().map(|p| quadratic_grad(*p)).collect();
        for cross in [CrossDirection::Normal, CrossDirection::Centroids] {
            let ct = CloughTocher::new(&pts, &z, Gradients::Exact(g.clone()), cross).unwrap();
            for q in scattered(200).iter().skip(4) {
                assert!((ct.eval(*q).unwrap() - quadratic(*q)).abs() < 1e-13, "{q}");
            }
            // the data are interpolated
            for (p, v) in pts.iter().zip(&z) {
                assert!((ct.eval(*p).unwrap() - v).abs() < 1e-14);
            }
        }
        // the local quadratic estimate is exact for a quadratic where a
        // point has five neighbours or more (fewer: a plane)
        let ct =
            CloughTocher::new(&pts, &z, Gradients::LocalQuadratic, CrossDirection::Normal).unwrap();
        let mut exact = 0;
        for (v, (a, b)) in ct.gradients().iter().zip(&g).enumerate() {
            if ct.mesh().ring(v).len() >= 5 {
                assert!((*a - *b).length() < 1e-9, "{a} vs {b}");
                exact += 1;
            }
        }
        assert!(exact > 30);
    }

    #[test]
    fn the_interpolant_is_c1_across_every_edge() {
        let pts = scattered(30);
        let z: Vec<f64> = pts
            .iter()
            .map(|p| (3.0 * p.x).sin() * (2.0 * p.y).cos())
            .collect();
        for cross in [CrossDirection::Normal, CrossDirection::Centroids] {
            let ct = CloughTocher::new(&pts, &z, Gradients::LocalQuadratic, cross).unwrap();
            let mesh = ct.mesh();
            let mut interior = 0;
            for (t, tri) in mesh.triangles().iter().enumerate() {
                let v4 = (pts[tri[0]] + pts[tri[1]] + pts[tri[2]]) / 3.0;
                for o in 0..3 {
                    // the edge A → B opposite corner o, and the sub-patch on it
                    let (a, b) = (tri[(o + 1) % 3], tri[(o + 2) % 3]);
                    let sub = ct.patches(t).unwrap()[(o + 1) % 3].clone();
                    // over (V4, A, B): the shared edge is u = 0
                    let f = sub.relabelled([2, 0, 1]).unwrap();
                    let Some(n) = mesh.neighbours()[t][o] else {
                        continue;
                    };
                    interior += 1;
                    let ntri = mesh.triangles()[n];
                    let on = (0..3).find(|k| ntri[*k] != a && ntri[*k] != b).unwrap();
                    // the neighbour's edge runs B → A; its sub-patch over
                    // (B, A, V4') written over (V4', A, B)
                    assert_eq!((ntri[(on + 1) % 3], ntri[(on + 2) % 3]), (b, a));
                    let nsub = ct.patches(n).unwrap()[(on + 1) % 3].clone();
                    let g = nsub.relabelled([2, 1, 0]).unwrap();
                    let w4 = (pts[ntri[0]] + pts[ntri[1]] + pts[ntri[2]]) / 3.0;
                    let there = DomainTriangle::new(w4, pts[a], pts[b]).unwrap();
                    let r = there.barycentric(v4).unwrap();
                    let order = continuity(&f, &g, r, 1e-11).unwrap();
                    assert!(order >= Some(1), "{cross:?} across {a}-{b}: {order:?}");
                }
                // and within the triangle, between its sub-patches over
                // (V1, V2, V4) and (V2, V3, V4), across V2 V4: the first as
                // it is, the second over (V3, V2, V4)
                let p = ct.patches(t).unwrap();
                let f = p[0].clone();
                let g = p[1].relabelled([1, 0, 2]).unwrap();
                let there = DomainTriangle::new(pts[tri[2]], pts[tri[1]], v4).unwrap();
                let r = there.barycentric(pts[tri[0]]).unwrap();
                assert!(continuity(&f, &g, r, 1e-11).unwrap() >= Some(1));
            }
            assert!(interior > 20);
        }
    }

    #[test]
    fn powell_sabin_reproduces_quadratics_and_is_c1_across_every_edge() {
        let pts = scattered(40);
        let z: Vec<f64> = pts.iter().map(|p| quadratic(*p)).collect();
        let g: Vec<DVec2> = pts.iter().map(|p| quadratic_grad(*p)).collect();
        let ps = PowellSabin::new(&pts, &z, Gradients::Exact(g)).unwrap();
        for q in scattered(200).iter().skip(4) {
            assert!((ps.eval(*q).unwrap() - quadratic(*q)).abs() < 1e-13, "{q}");
        }
        // general data: C1 across every edge of every sub-triangle that
        // meets another (pieces share an edge when two of their corners
        // coincide)
        let w: Vec<f64> = pts
            .iter()
            .map(|p| (3.0 * p.x).sin() * (2.0 * p.y).cos())
            .collect();
        let ps = PowellSabin::new(&pts, &w, Gradients::LocalQuadratic).unwrap();
        let all: Vec<(usize, &(DomainTriangle, TriangularPatch<f64>))> =
            (0..ps.mesh().triangles().len())
                .flat_map(|t| ps.pieces(t).unwrap().iter().map(move |p| (t, p)))
                .collect();
        let interior_edges = ps
            .mesh()
            .neighbours()
            .iter()
            .flatten()
            .filter(|n| n.is_some())
            .count()
            / 2;
        let mut across = 0;
        let same = |a: DVec2, b: DVec2| (a - b).length() < 1e-12;
        let mut shared = 0;
        for (x, (ta, (da, pa))) in all.iter().enumerate() {
            for (tb, (db, pb)) in all.iter().skip(x + 1) {
                let (ca, cb) = (da.corners(), db.corners());
                // the corners of a opposite which the edge is shared
                let pairs: Vec<(usize, usize)> = (0..3)
                    .flat_map(|i| (0..3).map(move |j| (i, j)))
                    .filter(|(i, j)| same(ca[*i], cb[*j]))
                    .collect();
                if pairs.len() != 2 {
                    continue;
                }
                shared += 1;
                across += usize::from(ta != tb);
                let oa = (0..3).find(|i| pairs.iter().all(|p| p.0 != *i)).unwrap();
                let ob = (0..3).find(|j| pairs.iter().all(|p| p.1 != *j)).unwrap();
                // write both over (their own opposite corner, S, T) with the
                // same S and T
                let (s_a, t_a) = (pairs[0].0, pairs[1].0);
                let (s_b, t_b) = (pairs[0].1, pairs[1].1);
                let f = pa.relabelled([oa, s_a, t_a]).unwrap();
                let g = pb.relabelled([ob, s_b, t_b]).unwrap();
                let there = DomainTriangle::new(cb[ob], cb[s_b], cb[t_b]).unwrap();
                let r = there.barycentric(ca[oa]).unwrap();
                let order = continuity(&f, &g, r, 1e-11).unwrap();
                assert!(order >= Some(1), "{order:?} between {ca:?} and {cb:?}");
            }
        }
        assert!(shared > 100, "{shared}");
        // each interior edge of the triangulation: two halves, each shared
        // by a piece on either side (the edge point M is the same from both)
        assert_eq!(across, 2 * interior_edges);
    }

    #[test]
    fn the_global_estimate_is_exact_for_a_plane_and_says_when_it_stops_short() {
        let pts = scattered(30);
        let plane = |p: DVec2| 2.0 - 3.0 * p.x + 0.5 * p.y;
        let z: Vec<f64> = pts.iter().map(|p| plane(*p)).collect();
        let g = Gradients::Global {
            tol: 1e-12,
            max_sweeps: 2000,
        };
        let ct = CloughTocher::new(&pts, &z, g, CrossDirection::Centroids).unwrap();
        for grad in ct.gradients() {
            assert!((*grad - DVec2::new(-3.0, 0.5)).length() < 1e-9, "{grad}");
        }
        let short = Gradients::Global {
            tol: 1e-12,
            max_sweeps: 1,
        };
        assert!(matches!(
            CloughTocher::new(&pts, &z, short, CrossDirection::Centroids),
            Err(Error::ToleranceNotMet { .. })
        ));
        let bad = Gradients::Global {
            tol: 0.0,
            max_sweeps: 10,
        };
        assert!(CloughTocher::new(&pts, &z, bad, CrossDirection::Centroids).is_err());
    }

    #[test]
    fn the_walk_finds_what_spade_finds_and_data_far_away_keep_their_digits() {
        let pts = scattered(300);
        let mesh = Delaunay::new(&pts).unwrap();
        let mut walked = 0;
        for q in scattered(500).iter().skip(4) {
            let (t, b) = mesh.locate(*q).unwrap();
            let (ts, bs) = mesh.locate_spade(*q).unwrap();
            walked += usize::from(mesh.walk(*q).is_some());
            // the same triangle, or a neighbour with q on their edge
            if t != ts {
                assert!(b.iter().chain(&bs).any(|c| c.abs() < 1e-12), "{q}");
            }
            assert!(b.iter().all(|c| *c >= -1e-12), "{b:?}");
        }
        assert!(walked > 480);
        // the same data a million units away: the same interpolant
        let far: Vec<DVec2> = pts.iter().map(|p| *p + DVec2::splat(1e6)).collect();
        let z: Vec<f64> = pts.iter().map(|p| (3.0 * p.x).sin() + p.y).collect();
        let c = CrossDirection::Centroids;
        let near = CloughTocher::new(&pts, &z, Gradients::LocalQuadratic, c).unwrap();
        let away = CloughTocher::new(&far, &z, Gradients::LocalQuadratic, c).unwrap();
        for q in scattered(100).iter().skip(4) {
            let (a, b) = (
                near.eval(*q).unwrap(),
                away.eval(*q + DVec2::splat(1e6)).unwrap(),
            );
            assert!((a - b).abs() < 1e-7, "{a} vs {b}");
        }
        // far outside the box: refused at once
        assert!(near.eval(DVec2::splat(1e300)).is_err());
    }

    #[test]
    fn bad_data_and_queries_are_refused() {
        let pts = scattered(5);
        let z = alloc::vec![1.0; pts.len()];
        let c = CrossDirection::Centroids;
        assert!(CloughTocher::new(&pts[..2], &z[..2], Gradients::LocalQuadratic, c).is_err());
        assert!(CloughTocher::new(&pts, &z[1..], Gradients::LocalQuadratic, c).is_err());
        let mut twice = pts.clone();
        twice.push(pts[3]);
        let mut z2 = z.clone();
        z2.push(1.0);
        assert!(matches!(
            CloughTocher::new(&twice, &z2, Gradients::LocalQuadratic, c),
            Err(Error::Coincident { index: 9, .. })
        ));
        let line: Vec<DVec2> = (0..5)
            .map(|k| DVec2::new(k as f64, 2.0 * k as f64))
            .collect();
        assert!(matches!(
            Delaunay::new(&line),
            Err(Error::Degenerate { .. })
        ));
        let mut nan = pts.clone();
        nan[2].x = f64::NAN;
        assert!(Delaunay::new(&nan).is_err());
        let mut bad = z.clone();
        bad[0] = f64::INFINITY;
        assert!(CloughTocher::new(&pts, &bad, Gradients::LocalQuadratic, c).is_err());
        assert!(
            CloughTocher::new(&pts, &z, Gradients::Exact(alloc::vec![DVec2::ZERO]), c).is_err()
        );
        let ct = CloughTocher::new(&pts, &z, Gradients::LocalQuadratic, c).unwrap();
        assert!(matches!(
            ct.eval(DVec2::new(1.5, 0.5)),
            Err(Error::ParameterOutOfRange { .. })
        ));
        assert!(ct.eval(DVec2::new(f64::NAN, 0.5)).is_err());
        // on an edge and at a vertex the point is found
        assert!((ct.eval(DVec2::new(0.5, 0.0)).unwrap() - 1.0).abs() < 1e-14);
        assert!((ct.eval(DVec2::ONE).unwrap() - 1.0).abs() < 1e-14);
        assert!(ct.patches(10_000).is_err());
        let ps = PowellSabin::new(&pts, &z, Gradients::LocalQuadratic).unwrap();
        assert!(ps.eval(DVec2::new(-0.5, 0.5)).is_err());
        assert!((ps.eval(DVec2::new(0.5, 0.0)).unwrap() - 1.0).abs() < 1e-14);
        assert!(ps.pieces(10_000).is_err());
        assert!(PowellSabin::new(&twice, &z2, Gradients::LocalQuadratic).is_err());
        let mut out = [0.0; 1];
        assert!(ct.eval_many(&[DVec2::ZERO, DVec2::ONE], &mut out).is_err());
    }
}
