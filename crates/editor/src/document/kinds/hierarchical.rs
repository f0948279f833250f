//! A hierarchical B-spline surface (lecture §7.5, after Forsey and
//! Bartels): a base surface and levels of detail, each an overlay of
//! offsets on knots refined over a region of the domain. The surface is
//! edited at one level at a time, the one chosen in the inspector: at
//! level 0 the handles are the base's control points; at a level above,
//! they are the points of the shape at that level (the coarser levels on
//! its knots plus its offsets) whose basis functions fit inside the
//! level's region, so that a drag changes the surface inside the region
//! only. The views draw the one B-spline surface equal to the hierarchy.

use casteljau::Interval;
use casteljau::KnotVector;
use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::bspline::hierarchical::HierarchicalSurface;
use casteljau::surface::{BSplineSurface, Direction, NurbsSurface};
use serde::{Deserialize, Serialize};

use super::degree_word;
use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};

/// A named hierarchical surface and the level being edited.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "HierarchicalData", into = "HierarchicalData")]
pub struct HierarchicalObject {
    /// The name shown in the object list.
    pub name: String,
    h: HierarchicalSurface<DVec3>,
    level: usize,
    /// The one surface equal to the hierarchy (drawn by the views).
    flat: NurbsSurface<DVec3>,
    /// The shape at the edited level, on its knots.
    shown: BSplineSurface<DVec3>,
    /// The net indices `(i, j)` of the handles.
    editable: Vec<(usize, usize)>,
    /// The handles: the points of `shown` at `editable`.
    handles: Vec<DVec3>,
}

/// The basis functions of a new level that fit inside its region, at
/// least, in each direction: its knots are halved until they do. A file
/// keeps only the regions; the knots follow from them by the same rule.
pub const LEVEL_FIT: usize = 3;

/// One level above the base in a file: its region and its offsets.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct LevelData {
    region_u: [f64; 2],
    region_v: [f64; 2],
    offsets: Vec<DVec3>,
}

/// The file form: the base, the levels, the level being edited.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct HierarchicalData {
    name: String,
    base: BSplineSurface<DVec3>,
    levels: Vec<LevelData>,
    level: usize,
}

impl TryFrom<HierarchicalData> for HierarchicalObject {
    type Error = Refused;
    fn try_from(d: HierarchicalData) -> Result<Self, Refused> {
        let mut h = HierarchicalSurface::new(d.base);
        for (k, l) in d.levels.iter().enumerate() {
            let level = h.refine_to(
                Interval::new(l.region_u[0], l.region_u[1])?,
                Interval::new(l.region_v[0], l.region_v[1])?,
                LEVEL_FIT,
            )?;
            let detail = &h.overlays()[level - 1].detail;
            let (rows, cols) = detail.shape();
            if l.offsets.len() != rows * cols {
                return refuse(&format!(
                    "level {}: {} offsets for a net of {rows} × {cols}",
                    k + 1,
                    l.offsets.len()
                ));
            }
            let free = h.editable(level)?;
            for (n, o) in l.offsets.iter().enumerate() {
                let (i, j) = (n / cols, n % cols);
                if free.contains(&(i, j)) {
                    h.set_offset(level, i, j, *o)?;
                } else if *o != DVec3::ZERO {
                    return refuse(&format!(
                        "level {}: offset ({i}, {j}) reaches outside the level's region and must be zero",
                        k + 1
                    ));
                }
            }
        }
        HierarchicalObject::of(d.name, h, d.level)
    }
}

impl From<HierarchicalObject> for HierarchicalData {
    fn from(o: HierarchicalObject) -> Self {
        let levels =
            o.h.overlays()
                .iter()
                .map(|l| LevelData {
                    region_u: [l.region.0.start(), l.region.0.end()],
                    region_v: [l.region.1.start(), l.region.1.end()],
                    offsets: l.detail.net().to_vec(),
                })
                .collect();
        HierarchicalData {
            name: o.name,
            base: o.h.base().clone(),
            levels,
            level: o.level,
        }
    }
}

impl HierarchicalObject {
    /// The hierarchy of `base` alone, edited at level 0.
    ///
    /// # Errors
    /// As the core's B-spline surface.
    pub fn new(name: impl Into<String>, base: BSplineSurface<DVec3>) -> Result<Self, Refused> {
        Self::of(name.into(), HierarchicalSurface::new(base), 0)
    }

    fn of(name: String, h: HierarchicalSurface<DVec3>, level: usize) -> Result<Self, Refused> {
        if level >= h.levels() {
            return refuse(&format!(
                "there is no level {level}: the surface has levels 0 to {}",
                h.levels() - 1
            ));
        }
        let flat = h.flatten()?;
        let n = flat.net().len();
        let flat = NurbsSurface::new(
            flat.knots_u().clone(),
            flat.knots_v().clone(),
            flat.net().to_vec(),
            vec![1.0; n],
        )?;
        let shown = h.up_to(level)?;
        let editable = if level == 0 {
            let (rows, cols) = shown.shape();
            (0..rows)
                .flat_map(|i| (0..cols).map(move |j| (i, j)))
                .collect()
        } else {
            h.editable(level)?
        };
        let (_, cols) = shown.shape();
        let handles = editable
            .iter()
            .map(|&(i, j)| shown.net()[i * cols + j])
            .collect();
        Ok(HierarchicalObject {
            name,
            h,
            level,
            flat,
            shown,
            editable,
            handles,
        })
    }

    /// The hierarchy.
    pub fn hierarchy(&self) -> &HierarchicalSurface<DVec3> {
        &self.h
    }

    /// The level being edited (0: the base).
    pub fn level(&self) -> usize {
        self.level
    }

    /// The number of levels, the base included.
    pub fn levels(&self) -> usize {
        self.h.levels()
    }

    /// The same surface edited at `level`.
    ///
    /// # Errors
    /// [`Refused`] for a level that does not exist.
    pub fn at_level(&self, level: usize) -> Result<Self, Refused> {
        Self::of(self.name.clone(), self.h.clone(), level)
    }

    /// The surface with a new level over `ru × rv`, edited at that level:
    /// the finest knots halved over the region until at least 3 × 3 of the
    /// level's basis functions fit inside it. Its offsets start at zero:
    /// the surface is unchanged.
    ///
    /// # Errors
    /// [`Refused`]: a region outside the domain or too small for 3 × 3
    /// basis functions after 12 halvings.
    pub fn with_level(&self, ru: Interval, rv: Interval) -> Result<Self, Refused> {
        let mut h = self.h.clone();
        let level = h.refine_to(ru, rv, LEVEL_FIT)?;
        Self::of(self.name.clone(), h, level)
    }

    /// The one B-spline surface equal to the hierarchy, as a surface object
    /// of its own.
    pub fn flattened(&self) -> super::SurfaceObject {
        super::SurfaceObject::new(self.name.clone(), self.flat.clone())
    }

    /// The net indices `(i, j)` of the handles at the edited level.
    pub fn editable(&self) -> &[(usize, usize)] {
        &self.editable
    }

    /// The shape of the net at the edited level.
    pub fn level_shape(&self) -> (usize, usize) {
        self.shown.shape()
    }

    /// The surface with each handle of `moves` moved by its displacement
    /// (level 0: the base's points; above: the level's offsets).
    fn displaced(&self, moves: &[(usize, DVec3)]) -> Result<Self, Refused> {
        let mut h = self.h.clone();
        for &(k, by) in moves {
            let Some(&(i, j)) = self.editable.get(k) else {
                return refuse(&format!("there is no control point {k}"));
            };
            if !by.is_finite() {
                return refuse("the displacement must be finite");
            }
            if self.level == 0 {
                let p = h.base().point(i, j)?;
                h.set_base_point(i, j, p + by)?;
            } else {
                let o = h.overlays()[self.level - 1].detail.point(i, j)?;
                h.set_offset(self.level, i, j, o + by)?;
            }
        }
        Self::of(self.name.clone(), h, self.level)
    }
}

impl ObjectKind for HierarchicalObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        let (n, m) = self.h.base().degree();
        let degree = if n == m {
            degree_word(n)
        } else {
            format!("degree {n} × {m}")
        };
        format!(
            "hierarchical {degree} B-spline surface, {} levels, editing level {} ({} points)",
            self.levels(),
            self.level,
            self.handles.len()
        )
    }

    fn heap_bytes(&self) -> usize {
        let nets: usize = std::iter::once(self.h.base().net().len())
            .chain(self.h.overlays().iter().map(|o| o.detail.net().len()))
            .sum();
        let flat = self.flat.homogeneous().net().len() * 4;
        let shown = self.shown.net().len() * 3;
        self.name.len() + (nets * 3 + flat + shown + self.handles.len() * 5) * F64
    }

    fn surface(&self) -> Option<&NurbsSurface<DVec3>> {
        Some(&self.flat)
    }

    fn points3(&self) -> &[DVec3] {
        &self.handles
    }

    fn knots_in(&self, dir: Direction) -> Option<&KnotVector> {
        let h = self.flat.homogeneous();
        Some(match dir {
            Direction::U => h.knots_u(),
            Direction::V => h.knots_v(),
        })
    }

    /// At a level above the base, the block of editable offsets.
    fn net_shape(&self) -> Option<(usize, usize)> {
        let rows = self
            .editable
            .iter()
            .map(|p| p.0)
            .collect::<std::collections::BTreeSet<_>>()
            .len();
        (rows > 0).then(|| (rows, self.editable.len() / rows))
    }

    fn knots_follow(&self) -> Option<&'static str> {
        Some("they come from the levels (add a level over a region in the inspector)")
    }

    fn domain_note(&self) -> &'static str {
        "the levels' regions are outlined, the edited one filled: pick (u, v) to place a new level"
    }

    fn domain_regions(&self) -> Vec<([DVec2; 2], bool)> {
        self.h
            .overlays()
            .iter()
            .enumerate()
            .map(|(k, o)| {
                let (ru, rv) = o.region;
                (
                    [
                        DVec2::new(ru.start(), rv.start()),
                        DVec2::new(ru.end(), rv.end()),
                    ],
                    k + 1 == self.level,
                )
            })
            .collect()
    }

    fn degree(&self) -> usize {
        let (n, m) = self.h.base().degree();
        n.max(m)
    }

    fn insert_knot(&mut self, dir: Direction, knot: f64) -> Result<(), Refused> {
        let _ = (dir, knot);
        refuse("a hierarchical surface's knots come from its levels: add a level over a region")
    }

    fn remove_knot(&mut self, dir: Direction, knot: f64, tol: f64) -> Result<(), Refused> {
        let _ = (dir, knot, tol);
        refuse("a hierarchical surface's knots come from its levels: add a level over a region")
    }

    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        let _ = (dir, index, to);
        refuse("a hierarchical surface's knots come from its levels: add a level over a region")
    }

    /// The net of the edited level: the lines through its handles (at a
    /// level above the base, the block of offsets inside the region).
    fn shape3(&self) -> Shape3 {
        let (_, cols) = self.shown.shape();
        let net = self.shown.net();
        let rows_of = |e: &[(usize, usize)]| {
            let mut r: Vec<usize> = e.iter().map(|p| p.0).collect();
            r.dedup();
            r
        };
        let is: Vec<usize> = rows_of(&self.editable);
        let mut js: Vec<usize> = self.editable.iter().map(|p| p.1).collect();
        js.sort_unstable();
        js.dedup();
        let mut lines = Vec::new();
        for &i in &is {
            lines.push(js.iter().map(|&j| net[i * cols + j]).collect());
        }
        for &j in &js {
            lines.push(is.iter().map(|&i| net[i * cols + j]).collect());
        }
        Shape3 {
            net: lines,
            handles: self.handles.clone(),
            ..Shape3::default()
        }
    }

    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        let _ = (index, to);
        refuse("a surface's points move in space (the 3D view)")
    }

    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        let Some(from) = self.handles.get(index) else {
            return refuse(&format!("there is no control point {index}"));
        };
        *self = self.displaced(&[(index, to - *from)])?;
        Ok(())
    }

    fn translate_points3(&mut self, indices: &[usize], by: DVec3) -> Result<(), Refused> {
        let moves: Vec<(usize, DVec3)> = indices.iter().map(|&k| (k, by)).collect();
        *self = self.displaced(&moves)?;
        Ok(())
    }

    fn set_points3(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        if points.len() != self.handles.len() {
            return refuse(&format!(
                "{} points given for {} control points",
                points.len(),
                self.handles.len()
            ));
        }
        let moves: Vec<(usize, DVec3)> = points
            .iter()
            .zip(&self.handles)
            .enumerate()
            .map(|(k, (p, q))| (k, *p - *q))
            .collect();
        *self = self.displaced(&moves)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wave() -> HierarchicalObject {
        let k = KnotVector::clamped(6, 3, 0.0, 1.0).unwrap();
        let net = (0..36)
            .map(|n| DVec3::new((n / 6) as f64, (n % 6) as f64, 0.0))
            .collect();
        HierarchicalObject::new("h", BSplineSurface::new(k.clone(), k, net).unwrap()).unwrap()
    }

    fn region(a: f64, b: f64) -> Interval {
        Interval::new(a, b).unwrap()
    }

    #[test]
    fn a_level_moves_the_surface_inside_its_region_only() {
        let base = wave();
        assert_eq!(base.points3().len(), 36);
        let o = base.with_level(region(0.3, 0.7), region(0.3, 0.7)).unwrap();
        assert_eq!((o.level(), o.levels()), (1, 2));
        // a new level changes nothing, and its handles lie on the old net
        for (u, v) in [(0.5, 0.5), (0.1, 0.9)] {
            assert!((o.flat.eval(u, v) - base.flat.eval(u, v)).length() < 1e-12);
        }
        assert!(
            !o.points3().is_empty() && o.points3().len() < o.level_shape().0 * o.level_shape().1
        );
        let mut m = o.clone();
        let k = m.points3().len() / 2;
        let to = m.points3()[k] + DVec3::Z;
        m.move_point3(k, to).unwrap();
        assert_eq!(m.points3()[k], to);
        assert!(m.flat.eval(0.5, 0.5).z > 0.0);
        // nothing moved outside the region (the flat surface, refined,
        // agrees to rounding)
        for (u, v) in [(0.2, 0.5), (0.5, 0.25), (0.8, 0.8), (0.0, 0.0)] {
            let (a, b) = (m.hierarchy().eval(u, v), base.hierarchy().eval(u, v));
            assert_eq!(a, b, "({u}, {v})");
            assert!((m.flat.eval(u, v) - a).length() < 1e-12);
        }
        // back to the base: moving a base point carries the detail along
        let mut b = m.at_level(0).unwrap();
        assert_eq!(b.points3().len(), 36);
        let bump = b.flat.eval(0.5, 0.5) - base.flat.eval(0.5, 0.5);
        b.translate_points3(&(0..36).collect::<Vec<_>>(), DVec3::X)
            .unwrap();
        let moved = b.flat.eval(0.5, 0.5) - base.flat.eval(0.5, 0.5) - DVec3::X;
        assert!((moved - bump).length() < 1e-12);
        // the flattened surface is the same surface
        let f = b.flattened();
        assert!((f.surface.eval(0.45, 0.55) - b.flat.eval(0.45, 0.55)).length() < 1e-15);
        // the regions for the domain view; the file round trip
        assert_eq!(
            m.domain_regions(),
            vec![([DVec2::splat(0.3), DVec2::splat(0.7)], true)]
        );
        let text = serde_json::to_string(&m).unwrap();
        assert_eq!(
            serde_json::from_str::<HierarchicalObject>(&text).unwrap(),
            m
        );
    }

    #[test]
    fn bad_levels_edits_and_files_are_refused() {
        let o = wave()
            .with_level(region(0.3, 0.7), region(0.3, 0.7))
            .unwrap();
        let mut m = o.clone();
        assert!(m.at_level(2).is_err());
        assert!(m.with_level(region(-0.5, 0.5), region(0.2, 0.4)).is_err());
        assert!(
            m.with_level(region(0.4, 0.4 + 1e-7), region(0.2, 0.4))
                .is_err()
        );
        assert!(m.move_point3(999, DVec3::ZERO).is_err());
        assert!(m.move_point3(0, DVec3::NAN).is_err());
        assert!(m.translate_points3(&[0], DVec3::INFINITY).is_err());
        assert!(m.set_points3(&[DVec3::ZERO]).is_err());
        assert!(m.insert_knot(Direction::U, 0.5).is_err());
        assert!(m.set_weight(0, 2.0).is_err());
        assert_eq!(m, o);
        // a file whose locked offset is not zero, or with too few offsets
        let mut v = serde_json::to_value(&o).unwrap();
        v["levels"][0]["offsets"][0] = serde_json::json!([0.0, 0.0, 1.0]);
        let e = serde_json::from_value::<HierarchicalObject>(v)
            .unwrap_err()
            .to_string();
        assert!(e.contains("must be zero"), "{e}");
        let mut v = serde_json::to_value(&o).unwrap();
        v["levels"][0]["offsets"].as_array_mut().unwrap().pop();
        assert!(serde_json::from_value::<HierarchicalObject>(v).is_err());
        let mut v = serde_json::to_value(&o).unwrap();
        v["level"] = serde_json::json!(5);
        assert!(serde_json::from_value::<HierarchicalObject>(v).is_err());
    }
}
