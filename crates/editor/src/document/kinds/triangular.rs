//! A triangular Bézier patch in space (lecture ch. 9, chapter §6.23): its
//! `(n + 1)(n + 2)/2` control points in the core's storage order (the rows
//! of the chapter's top-first numbering), over the unit triangle of the
//! parameter square, `(u, v, w = 1 − u − v)` its barycentric coordinates.
//!
//! It is a surface for every view (shading, curvature, picking, the
//! domain view), over the triangle only: the kind says so with
//! [`ObjectKind::triangular`]. Its construction at a picked point is the
//! de Casteljau scaffolding (Alg. 9.1); it splits 1-to-2 on an edge,
//! 1-to-3 inside (chapter §6.23.2), 1-to-4 at the edges' midpoints
//! (Alg. 9.4), and raises its degree (Alg. 9.2).

use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::ParamSurfaceDeriv;
use casteljau::triangle::cartesian::OverTriangle;
use casteljau::triangle::index::{count, position};
use casteljau::triangle::join::{diamonds, g1_factors, make_g1};
use casteljau::triangle::{DomainTriangle, Split, TriangularPatch};
use serde::{Deserialize, Serialize};

use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};
use crate::document::kinds::{SceneObject, degree_word};

/// How close to an edge, in barycentric coordinates, a split point snaps
/// onto it (the split is then 1-to-2).
pub const SNAP: f64 = 0.04;

/// A named triangular Bézier patch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TriangularData", into = "TriangularData")]
pub struct TriangularObject {
    /// The name shown in the object list.
    pub name: String,
    surface: OverTriangle<DVec3>,
}

/// The file form: the degree and the control points in storage order.
#[derive(Clone, Serialize, Deserialize)]
struct TriangularData {
    name: String,
    degree: usize,
    points: Vec<DVec3>,
}

impl TryFrom<TriangularData> for TriangularObject {
    type Error = Refused;
    fn try_from(d: TriangularData) -> Result<Self, Refused> {
        Ok(TriangularObject::new(
            d.name,
            TriangularPatch::new(d.degree, d.points)?,
        ))
    }
}

impl From<TriangularObject> for TriangularData {
    fn from(o: TriangularObject) -> Self {
        TriangularData {
            degree: o.patch().degree(),
            points: o.patch().net().to_vec(),
            name: o.name,
        }
    }
}

/// The unit triangle of the parameter square: `(u, v)` has barycentric
/// coordinates `(u, v, 1 − u − v)`.
fn unit_triangle() -> DomainTriangle {
    DomainTriangle::new(DVec2::X, DVec2::Y, DVec2::ZERO).expect("the unit triangle")
}

/// The barycentric coordinates of parameters `uv`.
pub fn barycentric(uv: DVec2) -> [f64; 3] {
    [uv.x, uv.y, 1.0 - uv.x - uv.y]
}

/// Parameters `l` moved into the triangle `u, v ≥ 0, u + v ≤ 1` (scaled
/// towards the origin where they are beyond the edge `u + v = 1`).
pub fn into_triangle(l: DVec2) -> DVec2 {
    let l = l.max(DVec2::ZERO);
    let s = l.x + l.y;
    if s > 1.0 { l / s } else { l }
}

/// `b` with every coordinate within [`SNAP`] of 0 set to 0 (the point
/// moved onto the edge), the others scaled to sum to 1.
///
/// # Errors
/// [`Refused`] for a point outside the triangle or one that snaps to a
/// corner (nothing to split there).
pub fn snapped(b: [f64; 3]) -> Result<[f64; 3], Refused> {
    if b.iter().any(|c| !c.is_finite() || *c < -1e-9) {
        return refuse("the split point must lie in the triangle");
    }
    let s: [f64; 3] = b.map(|c| if c < SNAP { 0.0 } else { c });
    let sum: f64 = s.iter().sum();
    if s.iter().filter(|c| **c > 0.0).count() < 2 {
        return refuse("a split at a corner changes nothing: pick a point inside or on an edge");
    }
    Ok(s.map(|c| c / sum))
}

/// The lines of a triangular net of degree `n` (points in storage order):
/// the three families of rows, `i`, `j` or `k` fixed.
pub fn net_lines<V: Copy>(n: usize, net: &[V]) -> Vec<Vec<V>> {
    let mut out = Vec::new();
    for fixed in 0..n {
        let left = n - fixed;
        out.push(
            (0..=left)
                .map(|j| net[position([fixed, j, left - j])])
                .collect(),
        );
        out.push(
            (0..=left)
                .map(|i| net[position([i, fixed, left - i])])
                .collect(),
        );
        out.push(
            (0..=left)
                .map(|i| net[position([i, left - i, fixed])])
                .collect(),
        );
    }
    out
}

impl TriangularObject {
    /// The object of `patch`.
    pub fn new(name: impl Into<String>, patch: TriangularPatch<DVec3>) -> Self {
        TriangularObject {
            name: name.into(),
            surface: OverTriangle::new(patch, unit_triangle()),
        }
    }

    /// The patch.
    pub fn patch(&self) -> &TriangularPatch<DVec3> {
        self.surface.patch()
    }

    fn set_patch(&mut self, patch: TriangularPatch<DVec3>) {
        self.surface = OverTriangle::new(patch, unit_triangle());
    }

    /// The pieces of a split, each an object named after this one.
    fn pieces(&self, split: Split<DVec3>) -> Vec<SceneObject> {
        split
            .patches
            .into_iter()
            .enumerate()
            .map(|(k, p)| TriangularObject::new(format!("{} {}", self.name, k + 1), p).into())
            .collect()
    }

    /// The corners `P_n00`, `P_0n0`, `P_00n`.
    pub fn corners(&self) -> [DVec3; 3] {
        let n = self.patch().degree();
        [[n, 0, 0], [0, n, 0], [0, 0, n]].map(|ijk| self.patch().net()[position(ijk)])
    }
}

/// How two triangular patches meet along a common edge (lecture §9.5,
/// Fig. 9.11; chapter §6.24).
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeJoin {
    /// The diamonds across the edge, each with its planarity defect.
    pub diamonds: Vec<casteljau::triangle::join::Diamond>,
    /// The least-squares `G¹` factors `(α, β)` and the residual of
    /// `B_i = α A_i + β C_i` (0: `G¹` with constant factors).
    pub g1: Result<(f64, f64, f64), String>,
    /// The corners of `g` in the order that puts the common edge at its
    /// `u = 0` (for [`EdgeJoin::made_g1`]).
    order_g: [usize; 3],
    f: TriangularPatch<DVec3>,
    g: TriangularPatch<DVec3>,
}

impl EdgeJoin {
    /// The largest planarity defect of the diamonds.
    pub fn defect(&self) -> f64 {
        self.diamonds.iter().map(|d| d.defect).fold(0.0, f64::max)
    }

    /// The second patch with its row next to the edge moved so that the
    /// join is `G¹` with the least-squares factors (chapter §6.24).
    ///
    /// # Errors
    /// [`Refused`] where the factors fold the patches over each other or
    /// do not exist.
    pub fn made_g1(&self) -> Result<TriangularPatch<DVec3>, Refused> {
        let (alpha, beta, _) = self.g1.clone().map_err(Refused)?;
        let g = make_g1(&self.f, &self.g, alpha, beta)?;
        let mut back = [0; 3];
        for (m, o) in self.order_g.iter().enumerate() {
            back[*o] = m;
        }
        Ok(g.relabelled(back)?)
    }
}

/// The join of `f` and `g` along the edge they share (two corners in
/// common, within `1e-9` of the nets' size), or `None` without one.
///
/// # Errors
/// [`Refused`] for patches of different degrees.
pub fn edge_join(f: &TriangularObject, g: &TriangularObject) -> Result<Option<EdgeJoin>, Refused> {
    if f.patch().degree() != g.patch().degree() {
        return refuse(&format!(
            "the patches have degrees {} and {}: raise the lower one first",
            f.patch().degree(),
            g.patch().degree()
        ));
    }
    let (cf, cg) = (f.corners(), g.corners());
    let size = cf
        .iter()
        .chain(&cg)
        .flat_map(|a| cf.iter().map(move |b| (*a - *b).length()))
        .fold(0.0, f64::max);
    let same = |a: DVec3, b: DVec3| (a - b).length() <= 1e-9 * size.max(1.0);
    for (a, b) in [(1, 2), (2, 0), (0, 1)] {
        for (c, d) in [(0, 1), (1, 0), (1, 2), (2, 1), (2, 0), (0, 2)] {
            if same(cf[a], cg[c]) && same(cf[b], cg[d]) {
                // the corners off the edge become U; the edge runs V → W
                let order_f = [3 - a - b, a, b];
                let order_g = [3 - c - d, c, d];
                let fr = f.patch().relabelled(order_f)?;
                let gr = g.patch().relabelled(order_g)?;
                return Ok(Some(EdgeJoin {
                    diamonds: diamonds(&fr, &gr)?,
                    g1: g1_factors(&fr, &gr).map_err(|e| e.to_string()),
                    order_g,
                    f: fr,
                    g: gr,
                }));
            }
        }
    }
    Ok(None)
}

impl ObjectKind for TriangularObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        let n = self.patch().degree();
        format!(
            "{} triangular Bézier patch, {} points",
            degree_word(n),
            count(n)
        )
    }

    fn heap_bytes(&self) -> usize {
        self.name.len() + self.patch().net().len() * 3 * F64
    }

    fn param_surface(&self) -> Option<&dyn ParamSurfaceDeriv<Point = DVec3>> {
        Some(&self.surface)
    }

    fn triangular(&self) -> bool {
        true
    }

    fn domain_note(&self) -> &'static str {
        "a triangular patch over u, v, w ≥ 0, u + v + w = 1: pick a point for its de Casteljau scaffolding"
    }

    fn points3(&self) -> &[DVec3] {
        self.patch().net()
    }

    fn degree(&self) -> usize {
        self.patch().degree()
    }

    /// The triangular net: its rows in the three directions.
    fn shape3(&self) -> Shape3 {
        let p = self.patch();
        Shape3 {
            net: net_lines(p.degree(), p.net()),
            handles: p.net().to_vec(),
            ..Shape3::default()
        }
    }

    /// The de Casteljau scaffolding at `uv` (Alg. 9.1): the nets of the
    /// levels `1 ..= n − 1` and their points, and the point.
    fn construction_at(&self, uv: DVec2) -> Shape3 {
        let Ok(s) = self.patch().scaffold(barycentric(uv)) else {
            return Shape3::default();
        };
        let n = self.patch().degree();
        let mut out = Shape3::default();
        for (r, level) in s.levels().iter().enumerate().skip(1) {
            out.net.extend(net_lines(n - r, level));
            out.handles.extend(level.iter().copied());
        }
        out
    }

    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        if index >= self.patch().net().len() {
            return refuse(&format!("there is no control point {index}"));
        }
        let mut net = self.patch().net().to_vec();
        net[index] = to;
        let p = TriangularPatch::new(self.patch().degree(), net)?;
        self.set_patch(p);
        Ok(())
    }

    fn set_points3(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        if points.len() != self.patch().net().len() {
            return refuse("another number of points than the patch has");
        }
        let p = TriangularPatch::new(self.patch().degree(), points.to_vec())?;
        self.set_patch(p);
        Ok(())
    }

    /// Alg. 9.2 (chapter §6.23.3).
    fn elevate(&mut self) -> Result<(), Refused> {
        if self.patch().degree() >= 12 {
            return refuse("degree 12 is as high as the editor raises a triangular patch");
        }
        let p = self.patch().elevate();
        self.set_patch(p);
        Ok(())
    }

    /// 1-to-3 at an interior point, 1-to-2 at a point within [`SNAP`] of
    /// an edge (chapter §6.23.2).
    fn split_surface(&self, at: DVec2) -> Result<Vec<SceneObject>, Refused> {
        let b = snapped(barycentric(at))?;
        Ok(self.pieces(self.patch().split_at(b)?))
    }

    /// At the midpoints of the edges, by blossoms (lecture Fig. 9.7-9.8).
    fn split_in_four(&self) -> Result<Vec<SceneObject>, Refused> {
        Ok(self.pieces(self.patch().split4()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use casteljau::triangle::index::indices;

    pub(crate) fn dome(n: usize) -> TriangularObject {
        let net = indices(n)
            .map(|[i, j, k]| {
                let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                let z = if i.min(j).min(k) > 0 { 1.0 } else { 0.0 };
                DVec3::new(3.0 * u + 1.5 * v, 2.6 * v, z)
            })
            .collect();
        TriangularObject::new("t", TriangularPatch::new(n, net).unwrap())
    }

    #[test]
    fn the_patch_is_a_surface_over_the_unit_triangle() {
        let o = dome(3);
        let s = o.param_surface().unwrap();
        let b = [0.2, 0.3, 0.5];
        assert_eq!(s.eval(0.2, 0.3), o.patch().eval(b).unwrap());
        assert!(o.triangular());
        // the corners are the corner points
        assert_eq!(s.eval(1.0, 0.0), o.corners()[0]);
        assert_eq!(s.eval(0.0, 0.0), o.corners()[2]);
        // the net: 3n rows; the scaffolding: levels 1 and 2 with their
        // rows, and the point
        assert_eq!(o.shape3().net.len(), 9);
        let c = o.construction_at(DVec2::new(0.2, 0.3));
        assert_eq!(c.handles.len(), 6 + 3 + 1);
        assert_eq!(c.net.len(), 6 + 3);
        assert_eq!(*c.handles.last().unwrap(), s.eval(0.2, 0.3));
        assert_eq!(o.kind_label(), "cubic triangular Bézier patch, 10 points");
    }

    #[test]
    fn splits_snap_to_edges_and_keep_the_surface() {
        let o = dome(3);
        // inside: 1-to-3; near an edge: 1-to-2; at a corner: refused
        assert_eq!(o.split_surface(DVec2::new(0.3, 0.3)).unwrap().len(), 3);
        let two = o.split_surface(DVec2::new(0.5, 0.48)).unwrap();
        assert_eq!(two.len(), 2);
        assert!(o.split_surface(DVec2::new(0.99, 0.0)).is_err());
        assert!(o.split_surface(DVec2::new(0.8, 0.8)).is_err());
        let four = o.split_in_four().unwrap();
        assert_eq!(four.len(), 4);
        // the pieces of the 1-to-4 split meet the original's midpoint
        let mid = o.param_surface().unwrap().eval(0.5, 0.5);
        let SceneObject::Triangular(first) = &four[1] else {
            panic!("a triangular piece")
        };
        assert!((first.corners()[0] - mid).length() < 1e-12);
        assert_eq!(
            snapped([0.5, 0.48, 0.02]).unwrap(),
            [0.5 / 0.98, 0.48 / 0.98, 0.0]
        );
    }

    #[test]
    fn pieces_of_a_split_join_smoothly_until_one_is_pulled() {
        let o = dome(3);
        let parts = o.split_surface(DVec2::new(0.3, 0.3)).unwrap();
        let tri = |s: &SceneObject| match s {
            SceneObject::Triangular(t) => (**t).clone(),
            _ => panic!("a triangular piece"),
        };
        let (f, mut g) = (tri(&parts[0]), tri(&parts[1]));
        let j = edge_join(&f, &g).unwrap().unwrap();
        assert_eq!(j.diamonds.len(), 3);
        assert!(j.defect() < 1e-12, "{}", j.defect());
        assert!(j.g1.as_ref().unwrap().2 < 1e-12);
        // pull an inner point of g: the diamonds bend; made G1 again
        let inner = (0..g.points3().len())
            .find(|&k| {
                let [i, jj, kk] = indices(3).nth(k).unwrap();
                i.min(jj).min(kk) > 0
            })
            .unwrap();
        let p = g.points3()[inner] + DVec3::new(0.0, 0.0, 0.7);
        g.move_point3(inner, p).unwrap();
        let bent = edge_join(&f, &g).unwrap().unwrap();
        assert!(bent.defect() > 1e-3);
        let mended = TriangularObject::new("g", bent.made_g1().unwrap());
        let again = edge_join(&f, &mended).unwrap().unwrap();
        assert!(again.defect() < 1e-9, "{}", again.defect());
        // the mended patch keeps g's corners in place
        assert_eq!(mended.corners(), g.corners());
        // no common edge, or another degree
        let far = dome(3);
        let mut moved = far.clone();
        moved
            .set_points3(
                &far.points3()
                    .iter()
                    .map(|p| *p + DVec3::splat(9.0))
                    .collect::<Vec<_>>(),
            )
            .unwrap();
        assert!(edge_join(&far, &moved).unwrap().is_none());
        assert!(edge_join(&far, &dome(4)).is_err());
    }

    #[test]
    fn elevation_keeps_the_surface_and_bad_edits_are_refused() {
        let mut o = dome(2);
        let before = o.clone();
        o.elevate().unwrap();
        assert_eq!(o.degree(), 3);
        let (a, b) = (
            before.param_surface().unwrap().eval(0.2, 0.5),
            o.param_surface().unwrap().eval(0.2, 0.5),
        );
        assert!((a - b).length() < 1e-14);
        let mut o = before.clone();
        assert!(o.move_point3(6, DVec3::ZERO).is_err());
        assert!(o.move_point3(0, DVec3::NAN).is_err());
        assert!(o.set_points3(&[DVec3::ZERO; 5]).is_err());
        assert!(o.split_surface(DVec2::new(f64::NAN, 0.2)).is_err());
        assert_eq!(o, before);
        let text = serde_json::to_string(&o).unwrap();
        assert_eq!(serde_json::from_str::<TriangularObject>(&text).unwrap(), o);
        let short = r#"{"name":"t","degree":2,"points":[[0,0,0]]}"#;
        assert!(serde_json::from_str::<TriangularObject>(short).is_err());
    }
}
