//! The de Casteljau scaffolding of a surface at a picked `(u, v)` in the
//! 3D view (lecture §7.2, Figs. 7.3–7.5; chapter §6.17): on the Bézier
//! patch of the span pair there, either the tensor-product scheme (the
//! curve scheme on every column, then on the curve of their results; or
//! rows first) or the direct scheme (bilinear interpolation of 2 × 2
//! sub-nets, lecture Alg. 7.1), shown step by step. A rational patch runs
//! the scheme on its homogeneous net and shows the projected points.

use casteljau::glam::{DVec2, DVec3, DVec4};
use casteljau::surface::bezier::scheme::evaluation_cost;
use casteljau::surface::{BezierPatch, NurbsSurface};

use super::geometry::{Geometry, rgba};

/// Which scheme the scaffolding shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Scheme {
    /// The tensor product, the columns (along `u`) first.
    #[default]
    TensorU,
    /// The tensor product, the rows (along `v`) first.
    TensorV,
    /// The direct scheme: bilinear steps, then univariate ones.
    Direct,
}

impl Scheme {
    /// Every scheme, in the order the inspector lists them.
    pub const ALL: [Scheme; 3] = [Scheme::TensorU, Scheme::TensorV, Scheme::Direct];

    /// Its name in the inspector.
    pub fn label(self) -> &'static str {
        match self {
            Scheme::TensorU => "tensor product, u first",
            Scheme::TensorV => "tensor product, v first",
            Scheme::Direct => "direct (bilinear)",
        }
    }
}

/// The colours of the levels, in turn.
const LEVELS: [[f32; 4]; 5] = [
    rgba(90, 200, 90, 255),
    rgba(80, 180, 235, 255),
    rgba(235, 200, 70, 255),
    rgba(235, 120, 70, 255),
    rgba(190, 120, 235, 255),
];

fn level_color(k: usize) -> [f32; 4] {
    LEVELS[(k.max(1) - 1) % LEVELS.len()]
}

fn project(p: DVec4) -> DVec3 {
    p.truncate() / p.w
}

/// What the scaffolding found at the picked point.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaffoldInfo {
    /// The steps of the whole scheme.
    pub steps: usize,
    /// The degrees `(m, n)` of the patch.
    pub degree: (usize, usize),
    /// The span pair (counted from 0) and the local `(s, t)` in its patch.
    pub patch: (usize, usize),
    /// See `patch`.
    pub local: DVec2,
    /// A sentence for the view: the scheme, the step, the costs.
    pub caption: String,
}

/// A Bézier patch of a surface (homogeneous), the indices of its span
/// pair and the local parameters of a point in it.
type PatchAt = (BezierPatch<DVec4>, (usize, usize), DVec2);

/// The Bézier patch of `s` over the span pair holding `uv`, its indices
/// and the local parameters of `uv` in it.
fn patch_at(s: &NurbsSurface<DVec3>, uv: DVec2) -> Result<PatchAt, String> {
    let h = s.homogeneous();
    let cell = |k: &casteljau::KnotVector, t: f64| -> Result<(usize, f64), String> {
        let d = k.domain();
        let breaks: Vec<f64> = k
            .distinct()
            .into_iter()
            .map(|(x, _)| x)
            .filter(|x| *x >= d.start() && *x <= d.end())
            .collect();
        let i = breaks
            .windows(2)
            .position(|w| t < w[1])
            .unwrap_or(breaks.len().saturating_sub(2));
        let (a, b) = (breaks[i], breaks[i + 1]);
        if !(t >= d.start() && t <= d.end()) {
            return Err(format!("{t:.3} lies outside the domain"));
        }
        Ok((i, (t - a) / (b - a)))
    };
    let (iu, s_loc) = cell(h.knots_u(), uv.x)?;
    let (iv, t_loc) = cell(h.knots_v(), uv.y)?;
    let patches = s.to_bezier_patches().map_err(|e| e.to_string())?;
    let patch = patches
        .into_iter()
        .find(|(a, b, _)| (*a, *b) == (iu, iv))
        .map(|(_, _, p)| p.homogeneous().clone())
        .ok_or("no patch there")?;
    Ok((patch, (iu, iv), DVec2::new(s_loc, t_loc)))
}

/// Adds the first `steps` steps of `scheme` at `uv` on `s` to `g`.
///
/// # Errors
/// A message for a point outside the domain.
pub fn scaffold(
    g: &mut Geometry,
    s: &NurbsSurface<DVec3>,
    uv: DVec2,
    scheme: Scheme,
    steps: usize,
) -> Result<ScaffoldInfo, String> {
    let (patch, cell, local) = patch_at(s, uv)?;
    let (m, n) = patch.degree();
    let (sl, tl) = (local.x, local.y);
    let cost = evaluation_cost(m, n);
    let mut final_point = None;
    let total = match scheme {
        Scheme::TensorU | Scheme::TensorV => {
            let ts = patch
                .tensor_scheme(sl, tl, Some(scheme == Scheme::TensorU))
                .map_err(|e| e.to_string())?;
            let first = ts.lanes.first().map_or(0, |l| l.degree());
            let second = ts.last.degree();
            for k in 1..=steps.min(first) {
                for lane in &ts.lanes {
                    let pts: Vec<DVec3> = lane.level(k).iter().map(|p| project(*p)).collect();
                    g.polyline(&pts, 1.6, level_color(k));
                    for p in &pts {
                        g.dot(*p, 6.0, level_color(k));
                    }
                }
            }
            if steps >= first {
                // the curve of the lanes' results: its scheme follows
                let mid: Vec<DVec3> = ts.last.level(0).iter().map(|p| project(*p)).collect();
                g.polyline(&mid, 2.2, level_color(first));
                for k in 1..=(steps - first).min(second) {
                    let pts: Vec<DVec3> = ts.last.level(k).iter().map(|p| project(*p)).collect();
                    g.polyline(&pts, 2.2, level_color(first + k));
                    for p in &pts {
                        g.dot(*p, 7.0, level_color(first + k));
                    }
                }
            }
            if steps >= first + second {
                final_point = Some(project(ts.last.point()));
            }
            first + second
        }
        Scheme::Direct => {
            let ds = patch.direct_scheme(sl, tl).map_err(|e| e.to_string())?;
            let levels = ds.levels();
            for (k, (rows, cols, pts)) in levels.iter().enumerate().skip(1).take(steps) {
                let at = |i: usize, j: usize| project(pts[i * cols + j]);
                for i in 0..*rows {
                    let row: Vec<DVec3> = (0..*cols).map(|j| at(i, j)).collect();
                    g.polyline(&row, 1.6, level_color(k));
                }
                for j in 0..*cols {
                    let col: Vec<DVec3> = (0..*rows).map(|i| at(i, j)).collect();
                    g.polyline(&col, 1.6, level_color(k));
                }
                for p in pts {
                    g.dot(project(*p), 7.0, level_color(k));
                }
            }
            if steps >= levels.len() - 1 {
                final_point = Some(project(ds.point()));
            }
            levels.len() - 1
        }
    };
    if let Some(p) = final_point {
        g.dot(p, 14.0, rgba(255, 255, 255, 255));
    }
    let shown = steps.min(total);
    let costs = match scheme {
        Scheme::Direct => format!("{} convex combinations", cost.direct),
        _ => {
            // the lecture's rule: the lower degree first is cheaper
            let this = if (scheme == Scheme::TensorU) == (m <= n) {
                cost.tensor_cheaper
            } else {
                cost.tensor_other
            };
            format!("{this} convex combinations")
        }
    };
    Ok(ScaffoldInfo {
        steps: total,
        degree: (m, n),
        patch: cell,
        local,
        caption: format!(
            "de Casteljau, {}: step {shown} of {total} on the degree {m} × {n} patch ({}, {}) at (s, t) = ({sl:.3}, {tl:.3})\n{costs} (direct {}, tensor product {} or {})",
            scheme.label(),
            cell.0,
            cell.1,
            cost.direct,
            cost.tensor_cheaper,
            cost.tensor_other,
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use casteljau::KnotVector;

    fn wave() -> NurbsSurface<DVec3> {
        let k = KnotVector::clamped(5, 3, 0.0, 1.0).unwrap();
        let pts = (0..25)
            .map(|n| {
                let (i, j) = ((n / 5) as f64, (n % 5) as f64);
                DVec3::new(i, j, (i * 0.9 + j * 0.4).sin())
            })
            .collect();
        let w = (0..25).map(|n| 1.0 + 0.1 * (n % 3) as f64).collect();
        NurbsSurface::new(k.clone(), k, pts, w).unwrap()
    }

    #[test]
    fn every_scheme_ends_on_the_surface_point() {
        let s = wave();
        for scheme in Scheme::ALL {
            for uv in [
                DVec2::new(0.3, 0.7),
                DVec2::new(0.5, 0.5),
                DVec2::new(1.0, 0.0),
            ] {
                let mut g = Geometry::default();
                let info = scaffold(&mut g, &s, uv, scheme, usize::MAX).unwrap();
                // bicubic: three steps per direction, or three bilinear ones
                let want = if scheme == Scheme::Direct { 3 } else { 6 };
                assert_eq!(info.steps, want, "{scheme:?}");
                let last = g.dots.last().unwrap();
                let want = s.eval(uv.x, uv.y).as_vec3();
                let got = casteljau::glam::Vec3::from(last.center);
                assert!(
                    (got - want).length() < 1e-5,
                    "{scheme:?} at {uv}: {got} vs {want}"
                );
                assert_eq!(last.size, 14.0);
            }
        }
    }

    #[test]
    fn the_steps_add_levels_and_the_spans_are_found() {
        let s = wave();
        let uv = DVec2::new(0.7, 0.2);
        let count = |steps| {
            let mut g = Geometry::default();
            scaffold(&mut g, &s, uv, Scheme::Direct, steps).unwrap();
            g.dots.len()
        };
        // the direct scheme of a bicubic: 9, 4 and 1 points
        assert_eq!(count(0), 0);
        assert_eq!(count(1), 9);
        assert_eq!(count(2), 13);
        assert_eq!(count(3), 14 + 1);
        let mut g = Geometry::default();
        let info = scaffold(&mut g, &s, uv, Scheme::TensorU, 2).unwrap();
        // the knots 0, 0.5, 1 in both directions: the patch (1, 0)
        assert_eq!(info.patch, (1, 0));
        assert!((info.local - DVec2::new(0.4, 0.4)).length() < 1e-12);
        assert!(info.caption.contains("step 2 of 6"), "{}", info.caption);
        assert!(scaffold(&mut g, &s, DVec2::new(1.5, 0.5), Scheme::Direct, 1).is_err());
    }
}
