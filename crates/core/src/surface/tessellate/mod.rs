//! Triangle meshes of surfaces: positions, unit normals and parameters
//! `(u, v)` per vertex, three vertex indices per triangle. Any surface in
//! space tessellates on a uniform grid or on a tensor grid refined until
//! every cell is within a chordal tolerance; a trimmed surface is
//! triangulated along its contours by a constrained Delaunay triangulation
//! of its parameter domain (spade, with the `std` feature).

#[cfg(feature = "std")]
mod trimmed;

use alloc::vec::Vec;
use glam::{DVec2, DVec3};

use super::traits::{ParamSurfaceDeriv, surface_normal};
use crate::error::{Error, Result};
use crate::vector::{Vector, check_tolerance};

/// A triangle mesh with per-vertex normals and parameters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SurfaceMesh {
    /// The vertices.
    pub positions: Vec<DVec3>,
    /// The unit normal at each vertex (the limit normal where the surface
    /// is degenerate; the normal of a neighbouring point where it has none).
    pub normals: Vec<DVec3>,
    /// The parameters of each vertex.
    pub uvs: Vec<DVec2>,
    /// Three vertex indices per triangle, counter-clockwise seen from the
    /// side the normals point to.
    pub triangles: Vec<[u32; 3]>,
}

/// The most vertices a tessellation makes (2^22, about 700 MB with the
/// grid of partials, normals, parameters and triangles): a grid or a
/// tolerance that needs more is refused before anything is allocated.
pub const MAX_VERTICES: usize = 1 << 22;

/// The most grid points [`adaptive_grid`] refines to (a 1024 × 1024 grid):
/// a tolerance that needs more is refused before the finer grid is
/// examined, so that one call does at most a few million surface
/// evaluations.
pub const MAX_ADAPTIVE_VERTICES: usize = 1 << 20;

impl SurfaceMesh {
    /// Adds the vertex of `s` at `(u, v)` and returns its index.
    #[cfg(feature = "std")]
    pub(crate) fn vertex<S>(&mut self, s: &S, u: f64, v: f64) -> Result<u32>
    where
        S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
    {
        if self.positions.len() >= MAX_VERTICES {
            return Err(Error::TooLarge {
                what: "surface mesh vertices",
                requested: self.positions.len() + 1,
            });
        }
        let p = s.eval(u, v);
        crate::vector::check_result("surface point", &[p])?;
        self.positions.push(p);
        self.normals.push(normal_near(s, u, v));
        self.uvs.push(DVec2::new(u, v));
        Ok((self.positions.len() - 1) as u32)
    }

    /// Writes the mesh as Wavefront OBJ text (`v`, `vn`, `vt` and `f`
    /// lines, indices from 1).
    pub fn to_obj(&self) -> alloc::string::String {
        use core::fmt::Write;
        let mut out = alloc::string::String::new();
        for p in &self.positions {
            let _ = writeln!(out, "v {} {} {}", p.x, p.y, p.z);
        }
        for n in &self.normals {
            let _ = writeln!(out, "vn {} {} {}", n.x, n.y, n.z);
        }
        for t in &self.uvs {
            let _ = writeln!(out, "vt {} {}", t.x, t.y);
        }
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| u64::from(i) + 1);
            let _ = writeln!(out, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}");
        }
        out
    }
}

/// The normal at `(u, v)`, or where it is not defined the normal of a
/// point a little inside the domain (a pole of a patch collapsed to a
/// point), or `+z` if there is none near either.
fn normal_near<S>(s: &S, u: f64, v: f64) -> DVec3
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    if let Ok(n) = surface_normal(s, u, v) {
        return n;
    }
    let (du, dv) = s.domain();
    let (cu, cv) = (du.global(0.5), dv.global(0.5));
    let (su, sv) = (1e-6 * du.len(), 1e-6 * dv.len());
    let (uu, vv) = (u + (cu - u).signum() * su, v + (cv - v).signum() * sv);
    surface_normal(s, uu, vv).unwrap_or(DVec3::Z)
}

/// The mesh of `s` on the tensor grid `us × vs` (increasing parameters):
/// one vertex per grid point, two triangles per cell. The normals come
/// from the first partials; where those do not span a plane, from the
/// limit of [`surface_normal`] (or a point just inside), for up to
/// `2(|us| + |vs|) + 64` vertices (collapsed edges and isolated points),
/// and `+z` beyond that or where no normal is found.
///
/// # Errors
/// [`Error::TooShort`] for fewer than 2 parameters in a direction;
/// [`Error::TooLarge`] beyond [`MAX_VERTICES`]; [`Error::NumericOverflow`]
/// for a non-finite point.
pub fn tessellate_on<S>(s: &S, us: &[f64], vs: &[f64]) -> Result<SurfaceMesh>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    if us.len() < 2 || vs.len() < 2 {
        return Err(Error::TooShort {
            what: "grid parameters",
            needed: 2,
            got: us.len().min(vs.len()),
        });
    }
    let count = us.len().saturating_mul(vs.len());
    if count > MAX_VERTICES {
        return Err(Error::TooLarge {
            what: "surface mesh vertices",
            requested: count,
        });
    }
    // the points and first partials of the whole grid at once (the basis
    // of every parameter shared by its row or column)
    let mut grid = alloc::vec![[DVec3::ZERO; 3]; count];
    s.eval_grid_partials(us, vs, &mut grid)?;
    let mut m = SurfaceMesh {
        positions: Vec::with_capacity(count),
        normals: Vec::with_capacity(count),
        uvs: Vec::with_capacity(count),
        triangles: Vec::new(),
    };
    // Limit normals cost two second-order evaluations each: enough for
    // collapsed edges (two rows and two columns) and isolated points; a
    // surface degenerate beyond that (partials lost to underflow
    // everywhere) gets the fallback of `normal_near` at the rest.
    let mut limits = 2 * (us.len() + vs.len()) + 64;
    for (k, &u) in us.iter().enumerate() {
        for (l, &v) in vs.iter().enumerate() {
            let [p, su, sv] = grid[k * vs.len() + l];
            crate::vector::check_result("surface point", &[p])?;
            // The cross product of the unit partials: a thin or tiny
            // surface (partials near the underflow range) keeps its
            // normals, and its vertices the cheap path.
            let (lu, lv) = (su.norm(), sv.norm());
            let cross = (su / lu).cross(sv / lv);
            let len = cross.norm();
            // where the partials do not span a plane: the limit normal
            let n = if lu > 0.0 && lv > 0.0 && len.is_finite() && len > 1e-12 {
                cross / len
            } else if limits > 0 {
                limits -= 1;
                normal_near(s, u, v)
            } else {
                DVec3::Z
            };
            m.positions.push(p);
            m.normals.push(n);
            m.uvs.push(DVec2::new(u, v));
        }
    }
    let w = vs.len() as u32;
    for i in 0..us.len() as u32 - 1 {
        for j in 0..w - 1 {
            let (a, b, c, d) = (
                i * w + j,
                (i + 1) * w + j,
                (i + 1) * w + j + 1,
                i * w + j + 1,
            );
            m.triangles.push([a, b, c]);
            m.triangles.push([a, c, d]);
        }
    }
    Ok(m)
}

/// The mesh of `s` on a uniform grid of `nu × nv` cells over its domain.
///
/// ```
/// use casteljau::surface::{BezierPatch, tessellate::tessellate_grid};
/// use glam::DVec3;
/// let s = BezierPatch::new(vec![vec![DVec3::ZERO, DVec3::Y], vec![DVec3::X, DVec3::new(1.0, 1.0, 1.0)]])?;
/// let m = tessellate_grid(&s, 4, 3)?;
/// assert_eq!((m.positions.len(), m.triangles.len()), (5 * 4, 4 * 3 * 2));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::TooShort`] for zero cells; as [`tessellate_on`].
pub fn tessellate_grid<S>(s: &S, nu: usize, nv: usize) -> Result<SurfaceMesh>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    if nu == 0 || nv == 0 {
        return Err(Error::TooShort {
            what: "grid cells",
            needed: 1,
            got: 0,
        });
    }
    let count = nu
        .checked_add(1)
        .zip(nv.checked_add(1))
        .and_then(|(a, b)| a.checked_mul(b))
        .unwrap_or(usize::MAX);
    if count > MAX_VERTICES {
        return Err(Error::TooLarge {
            what: "grid points",
            requested: count,
        });
    }
    let (du, dv) = s.domain();
    let us: Vec<f64> = (0..=nu).map(|k| du.global(k as f64 / nu as f64)).collect();
    let vs: Vec<f64> = (0..=nv).map(|k| dv.global(k as f64 / nv as f64)).collect();
    tessellate_on(s, &us, &vs)
}

/// The parameter grid of [`tessellate_adaptive`]: starting from `start`
/// cells per direction, every parameter interval whose cells deviate from
/// the surface by more than `tol` is halved, until none does. The deviation
/// is measured at samples: the midpoints of the cells' edges against their
/// chords, and their centres against the quad's mean and the midpoint of
/// the diagonal the two triangles share. Between the samples the surface
/// may stray further (a chordal tolerance checked at those points, not a
/// proven bound).
///
/// After the first pass only the cells of intervals just halved are
/// examined again (a cell whose two intervals are unchanged asked for no
/// split before and asks for none now), so the work is proportional to
/// the final grid, not to the grid times the number of passes.
///
/// # Errors
/// [`Error::InvalidTolerance`]; [`Error::TooLarge`] if the tolerance needs
/// more than [`MAX_ADAPTIVE_VERTICES`] grid points;
/// [`Error::ToleranceTooSmall`] if it needs an interval halved below the
/// resolution of `f64`; [`Error::NumericOverflow`] for surface points out
/// of range.
pub fn adaptive_grid<S>(s: &S, tol: f64, start: usize) -> Result<(Vec<f64>, Vec<f64>)>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    check_tolerance(tol)?;
    let (du, dv) = s.domain();
    let n0 = start.max(1);
    let too_many = |n: usize| Error::TooLarge {
        what: "surface mesh vertices (tolerance too small)",
        requested: n,
    };
    let first = n0.saturating_add(1).saturating_mul(n0.saturating_add(1));
    if first > MAX_ADAPTIVE_VERTICES {
        return Err(too_many(first));
    }
    let mut us: Vec<f64> = (0..=n0).map(|k| du.global(k as f64 / n0 as f64)).collect();
    let mut vs: Vec<f64> = (0..=n0).map(|k| dv.global(k as f64 / n0 as f64)).collect();
    // The intervals halved by the last pass (at first: all of them).
    let mut fresh_u = alloc::vec![true; n0];
    let mut fresh_v = alloc::vec![true; n0];
    loop {
        let (mut split_u, mut split_v) = (
            alloc::vec![false; us.len() - 1],
            alloc::vec![false; vs.len() - 1],
        );
        examine(
            s,
            &us,
            &vs,
            &fresh_u,
            &fresh_v,
            tol,
            &mut split_u,
            &mut split_v,
        )?;
        let (nu, nv) = (
            split_u.iter().filter(|&&x| x).count(),
            split_v.iter().filter(|&&x| x).count(),
        );
        if nu == 0 && nv == 0 {
            return Ok((us, vs));
        }
        let next = (us.len() + nu).saturating_mul(vs.len() + nv);
        if next > MAX_ADAPTIVE_VERTICES {
            return Err(too_many(next));
        }
        (us, fresh_u) = refine_list(&us, &split_u, tol)?;
        (vs, fresh_v) = refine_list(&vs, &split_v, tol)?;
    }
}

/// The most samples one batch of [`examine`] evaluates at once.
const BATCH: usize = 1 << 14;

/// One pass of [`adaptive_grid`]: the cells of the fresh intervals asked
/// whether they split, their samples evaluated a batch of lines at a time
/// ([`eval_grid`](crate::surface::ParamSurface::eval_grid), which shares
/// the work along a line):
/// every sample of a fresh `u` interval with the rows of the interval's
/// ends and middle, the other cells with columns.
#[allow(clippy::too_many_arguments)]
fn examine<S>(
    s: &S,
    us: &[f64],
    vs: &[f64],
    fresh_u: &[bool],
    fresh_v: &[bool],
    tol: f64,
    split_u: &mut [bool],
    split_v: &mut [bool],
) -> Result<()>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    // the grid values and the midpoints between them, interleaved
    let doubled = |t: &[f64]| -> Vec<f64> {
        let mut d = Vec::with_capacity(2 * t.len());
        for w in t.windows(2) {
            d.extend([w[0], 0.5 * (w[0] + w[1])]);
        }
        d.push(t[t.len() - 1]);
        d
    };
    let (uu, vv) = (doubled(us), doubled(vs));
    let mut buf = Vec::new();
    // by rows: the fresh u intervals, with every cell along them
    let rows = Lines {
        along: &uu,
        across: &vv,
        fresh: fresh_u,
        by_rows: true,
    };
    rows.examine(s, |_| true, tol, split_u, split_v, &mut buf)?;
    if fresh_u.iter().all(|&f| f) {
        return Ok(());
    }
    // by columns: the fresh v intervals, for the cells not examined above
    let columns = Lines {
        along: &vv,
        across: &uu,
        fresh: fresh_v,
        by_rows: false,
    };
    columns.examine(s, |i| !fresh_u[i], tol, split_v, split_u, &mut buf)
}

/// One direction of [`examine`]: the fresh intervals of `along` (grid
/// values and midpoints interleaved), each sampled on the lines of its
/// ends and middle across the whole of `across`; `by_rows` when `along`
/// holds the `u` values.
struct Lines<'a> {
    along: &'a [f64],
    across: &'a [f64],
    fresh: &'a [bool],
    by_rows: bool,
}

impl Lines<'_> {
    /// Asks the cells of the fresh intervals whose index across `take`
    /// admits, a batch of lines at a time, whether they split along or across.
    fn examine<S>(
        &self,
        s: &S,
        take: impl Fn(usize) -> bool,
        tol: f64,
        split_along: &mut [bool],
        split_across: &mut [bool],
        buf: &mut Vec<DVec3>,
    ) -> Result<()>
    where
        S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
    {
        let (across, n) = (self.across, self.across.len());
        let per = (BATCH / (3 * n)).max(1);
        let fresh: Vec<usize> = (0..self.fresh.len()).filter(|&i| self.fresh[i]).collect();
        let mut lines = Vec::new();
        for chunk in fresh.chunks(per) {
            lines.clear();
            lines.extend(
                chunk
                    .iter()
                    .flat_map(|&i| self.along[2 * i..2 * i + 3].iter().copied()),
            );
            buf.resize(lines.len() * n, DVec3::ZERO);
            if self.by_rows {
                s.eval_grid(&lines, across, buf)?;
            } else {
                s.eval_grid(across, &lines, buf)?;
            }
            let l = lines.len();
            for (k, &i) in chunk.iter().enumerate() {
                for j in (0..split_across.len()).filter(|&j| take(j)) {
                    // sample (a, b) of the cell, a along u and b along v
                    let at = |a: usize, b: usize| {
                        if self.by_rows {
                            buf[(3 * k + a) * n + 2 * j + b]
                        } else {
                            buf[(2 * j + a) * l + 3 * k + b]
                        }
                    };
                    let (ask_u, ask_v) = cell_asks(at, tol)?;
                    let (ask_along, ask_across) = if self.by_rows {
                        (ask_u, ask_v)
                    } else {
                        (ask_v, ask_u)
                    };
                    split_along[i] |= ask_along;
                    split_across[j] |= ask_across;
                }
            }
        }
        Ok(())
    }
}

/// Whether a cell asks for its u and its v interval to be halved (see
/// [`adaptive_grid`]), from its samples `at(a, b)`: `a` = 0, 1, 2 for the
/// start, middle and end of its u interval, `b` likewise along v.
fn cell_asks(at: impl Fn(usize, usize) -> DVec3, tol: f64) -> Result<(bool, bool)> {
    let c = [at(0, 0), at(2, 0), at(0, 2), at(2, 2)];
    let dev = |p: DVec3, q: DVec3| p.distance(q);
    // along u: the edges v0 and v1 at their midpoints; along v likewise
    let eu = dev(at(1, 0), (c[0] + c[1]) * 0.5).max(dev(at(1, 2), (c[2] + c[3]) * 0.5));
    let ev = dev(at(0, 1), (c[0] + c[2]) * 0.5).max(dev(at(2, 1), (c[1] + c[3]) * 0.5));
    // the centre against the quad's mean and against the midpoint of
    // the diagonal the two triangles share
    let centre = at(1, 1);
    let ec = dev(centre, (c[0] + c[1] + c[2] + c[3]) * 0.25).max(dev(centre, (c[0] + c[3]) * 0.5));
    if !(eu.is_finite() && ev.is_finite() && ec.is_finite()) {
        return Err(Error::NumericOverflow {
            what: "surface points of the tessellation",
        });
    }
    Ok((
        eu > tol || (ec > tol && eu >= ev),
        ev > tol || (ec > tol && ev > eu),
    ))
}

/// `t` with the marked intervals halved, and which intervals of the result
/// are new halves. An interval too narrow to halve in `f64` is
/// [`Error::ToleranceTooSmall`].
fn refine_list(t: &[f64], split: &[bool], tol: f64) -> Result<(Vec<f64>, Vec<bool>)> {
    let mut out = Vec::with_capacity(t.len() * 2);
    let mut fresh = Vec::with_capacity(t.len() * 2);
    for (k, w) in t.windows(2).enumerate() {
        out.push(w[0]);
        if split[k] {
            let m = 0.5 * (w[0] + w[1]);
            if !(w[0] < m && m < w[1]) {
                return Err(Error::ToleranceTooSmall { value: tol });
            }
            out.push(m);
            fresh.extend([true, true]);
        } else {
            fresh.push(false);
        }
    }
    out.push(t[t.len() - 1]);
    Ok((out, fresh))
}

/// The mesh of `s` to the chordal tolerance `tol` (checked at the samples of
/// [`adaptive_grid`]) on that grid (a tensor grid: no cracks inside the
/// surface).
///
/// ```
/// use casteljau::surface::{NurbsSurface, tessellate::tessellate_adaptive};
/// let s = NurbsSurface::sphere(1.0)?;
/// let m = tessellate_adaptive(&s, 1e-3)?;
/// assert!(m.positions.iter().all(|p| (p.length() - 1.0).abs() < 1e-14));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// As [`adaptive_grid`] and [`tessellate_on`].
pub fn tessellate_adaptive<S>(s: &S, tol: f64) -> Result<SurfaceMesh>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    let (us, vs) = adaptive_grid(s, tol, 4)?;
    tessellate_on(s, &us, &vs)
}

#[cfg(test)]
mod tests;
