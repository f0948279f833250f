//! Scattered data and the split surface through it (lecture §9.6): points
//! `(x, y, z)` in space, the Delaunay triangulation of their sites `(x, y)`
//! and a `C¹` interpolant over it, Clough–Tocher (three cubic triangular
//! patches per triangle) or Powell–Sabin (six quadratic ones), with the
//! gradients at the data points estimated globally (scipy's estimate) or
//! by local quadratics.
//!
//! The object always has a surface: an edit that would leave its sites
//! without a triangulation (fewer than three, all on a line, two at one
//! place) is refused. Its handles are the data points; dragging one moves
//! its height only, or the whole point where [`ScatteredObject::heights_only`]
//! is off. The 3D view draws the surface, its macro-triangle seams (the
//! Delaunay edges lifted onto it, blue), the seams inside each triangle
//! and the triangulation in the plane `z = 0` (grey).

use std::sync::OnceLock;

use casteljau::glam::{DVec2, DVec3};
use casteljau::triangle::index::{indices, position};
use casteljau::triangle::scattered::{CloughTocher, CrossDirection, Gradients, PowellSabin};
use casteljau::triangle::tessellate::tessellate_uniform;
use casteljau::triangle::{DomainTriangle, Edge, TriangularPatch};
use serde::{Deserialize, Serialize};

use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};

/// The interpolant over the triangulation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interpolant {
    /// Three cubic patches per triangle, split at its centroid.
    #[default]
    CloughTocher,
    /// Six quadratic patches per triangle, split at its incentre.
    PowellSabin,
}

impl Interpolant {
    /// Both, in menu order.
    pub const ALL: [Interpolant; 2] = [Interpolant::CloughTocher, Interpolant::PowellSabin];

    /// Its name.
    pub fn label(self) -> &'static str {
        match self {
            Interpolant::CloughTocher => "Clough–Tocher (3 cubics per triangle)",
            Interpolant::PowellSabin => "Powell–Sabin (6 quadratics per triangle)",
        }
    }
}

/// How the gradients at the data points are estimated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Estimator {
    /// The global minimum-curvature estimate (scipy's).
    #[default]
    Global,
    /// A least-squares quadratic through each point's neighbours.
    LocalQuadratic,
}

impl Estimator {
    /// Both, in menu order.
    pub const ALL: [Estimator; 2] = [Estimator::Global, Estimator::LocalQuadratic];

    /// Its name.
    pub fn label(self) -> &'static str {
        match self {
            Estimator::Global => "global, minimum curvature (scipy's)",
            Estimator::LocalQuadratic => "local least-squares quadratic",
        }
    }

    fn gradients(self) -> Gradients {
        match self {
            Estimator::Global => Gradients::Global {
                tol: 1e-6,
                max_sweeps: 400,
            },
            Estimator::LocalQuadratic => Gradients::LocalQuadratic,
        }
    }
}

/// The built interpolant.
#[derive(Clone, Debug)]
enum Built {
    Ct(CloughTocher),
    Ps(PowellSabin),
}

impl Built {
    fn eval(&self, p: DVec2) -> Option<f64> {
        match self {
            Built::Ct(c) => c.eval(p).ok(),
            Built::Ps(s) => s.eval(p).ok(),
        }
    }

    /// Every patch with its domain triangle, triangle by triangle.
    fn pieces(&self) -> Vec<(DomainTriangle, TriangularPatch<f64>)> {
        let mut out = Vec::new();
        match self {
            Built::Ct(c) => {
                let m = c.mesh();
                for (t, tri) in m.triangles().iter().enumerate() {
                    let v = tri.map(|k| m.points()[k]);
                    let centre = (v[0] + v[1] + v[2]) / 3.0;
                    let Ok(patches) = c.patches(t) else { continue };
                    for (s, p) in patches.into_iter().enumerate() {
                        if let Ok(d) = DomainTriangle::new(v[s], v[(s + 1) % 3], centre) {
                            out.push((d, p));
                        }
                    }
                }
            }
            Built::Ps(s) => {
                for t in 0..s.mesh().triangles().len() {
                    if let Ok(pieces) = s.pieces(t) {
                        out.extend(pieces.iter().cloned());
                    }
                }
            }
        }
        out
    }
}

/// The interpolant of `points` (sites and heights).
fn build(
    points: &[DVec3],
    interpolant: Interpolant,
    estimator: Estimator,
) -> Result<Built, Refused> {
    let sites: Vec<DVec2> = points.iter().map(|p| p.truncate()).collect();
    let values: Vec<f64> = points.iter().map(|p| p.z).collect();
    let g = estimator.gradients();
    Ok(match interpolant {
        Interpolant::CloughTocher => Built::Ct(CloughTocher::new(
            &sites,
            &values,
            g,
            CrossDirection::Centroids,
        )?),
        Interpolant::PowellSabin => Built::Ps(PowellSabin::new(&sites, &values, g)?),
    })
}

/// The patch over `d` as a patch in space: the graph's control points,
/// `(domain point, coefficient)`.
fn lifted(d: &DomainTriangle, p: &TriangularPatch<f64>) -> TriangularPatch<DVec3> {
    let n = p.degree();
    let net = indices(n)
        .map(|b| {
            let at = d.point(b.map(|c| c as f64 / n as f64));
            at.extend(p.net()[position(b)])
        })
        .collect();
    TriangularPatch::new(n, net).expect("a finite net of the right length")
}

/// A named set of scattered data points and its interpolant.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "ScatteredData", into = "ScatteredData")]
pub struct ScatteredObject {
    /// The name shown in the object list.
    pub name: String,
    points: Vec<DVec3>,
    /// The interpolant.
    pub interpolant: Interpolant,
    /// The gradient estimate.
    pub estimator: Estimator,
    /// Dragging a data point moves its height only.
    pub heights_only: bool,
    /// The interpolant, built with every edit (an edit it cannot be
    /// built for is refused).
    built: Built,
    /// The shape in space, built on first use after each edit.
    shape: OnceLock<Shape3>,
}

fn yes() -> bool {
    true
}

/// The file form: the data and the choices (the surface is built anew).
#[derive(Clone, Serialize, Deserialize)]
struct ScatteredData {
    name: String,
    points: Vec<DVec3>,
    #[serde(default)]
    interpolant: Interpolant,
    #[serde(default)]
    estimator: Estimator,
    #[serde(default = "yes")]
    heights_only: bool,
}

impl TryFrom<ScatteredData> for ScatteredObject {
    type Error = Refused;
    fn try_from(d: ScatteredData) -> Result<Self, Refused> {
        let mut o = ScatteredObject::new(d.name, d.points)?;
        o.heights_only = d.heights_only;
        o.edited(|o| {
            o.interpolant = d.interpolant;
            o.estimator = d.estimator;
        })?;
        Ok(o)
    }
}

impl From<ScatteredObject> for ScatteredData {
    fn from(o: ScatteredObject) -> Self {
        ScatteredData {
            name: o.name,
            points: o.points,
            interpolant: o.interpolant,
            estimator: o.estimator,
            heights_only: o.heights_only,
        }
    }
}

impl PartialEq for ScatteredObject {
    fn eq(&self, o: &Self) -> bool {
        (
            &self.name,
            &self.points,
            self.interpolant,
            self.estimator,
            self.heights_only,
        ) == (
            &o.name,
            &o.points,
            o.interpolant,
            o.estimator,
            o.heights_only,
        )
    }
}

impl ScatteredObject {
    /// The data `points` with the default interpolant (Clough–Tocher,
    /// global gradients).
    ///
    /// # Errors
    /// [`Refused`] for sites without a triangulation (see the module docs)
    /// or gradients that cannot be estimated.
    pub fn new(name: impl Into<String>, points: Vec<DVec3>) -> Result<Self, Refused> {
        let (interpolant, estimator) = (Interpolant::default(), Estimator::default());
        Ok(ScatteredObject {
            name: name.into(),
            built: build(&points, interpolant, estimator)?,
            points,
            interpolant,
            estimator,
            heights_only: true,
            shape: OnceLock::new(),
        })
    }

    /// The data points.
    pub fn points(&self) -> &[DVec3] {
        &self.points
    }

    /// The interpolant at `(x, y)`, `None` outside the sites' hull.
    pub fn height_at(&self, at: DVec2) -> Option<f64> {
        self.built.eval(at)
    }

    /// The Delaunay triangles, as indices of the data points.
    pub fn triangles(&self) -> &[[usize; 3]] {
        match &self.built {
            Built::Ct(c) => c.mesh().triangles(),
            Built::Ps(s) => s.mesh().triangles(),
        }
    }

    /// The domain triangles of the surface's patches (the interpolant's
    /// split of each Delaunay triangle), as corners in the plane.
    pub fn sub_triangles(&self) -> Vec<[DVec2; 3]> {
        self.built
            .pieces()
            .iter()
            .map(|(d, _)| d.corners())
            .collect()
    }

    /// The number of patches of the surface.
    pub fn patch_count(&self) -> usize {
        match &self.built {
            Built::Ct(c) => 3 * c.mesh().triangles().len(),
            Built::Ps(s) => 6 * s.mesh().triangles().len(),
        }
    }

    /// The object with `edit` applied, if it still has a surface.
    fn edited(&mut self, edit: impl FnOnce(&mut Self)) -> Result<(), Refused> {
        let mut next = self.clone();
        edit(&mut next);
        next.built = build(&next.points, next.interpolant, next.estimator)?;
        next.shape = OnceLock::new();
        *self = next;
        Ok(())
    }

    /// Sets the interpolant.
    ///
    /// # Errors
    /// As [`ScatteredObject::new`].
    pub fn set_interpolant(&mut self, i: Interpolant) -> Result<(), Refused> {
        self.edited(|o| o.interpolant = i)
    }

    /// Sets the gradient estimate.
    ///
    /// # Errors
    /// As [`ScatteredObject::new`].
    pub fn set_estimator(&mut self, e: Estimator) -> Result<(), Refused> {
        self.edited(|o| o.estimator = e)
    }

    fn make_shape(&self) -> Shape3 {
        let mut shape = Shape3 {
            handles: self.points.clone(),
            ..Shape3::default()
        };
        // the triangulation in the plane, and a stem under each point
        for t in self.triangles() {
            let v = t.map(|k| self.points[k].truncate().extend(0.0));
            shape.net.push(vec![v[0], v[1], v[2], v[0]]);
        }
        for p in &self.points {
            shape.net.push(vec![p.truncate().extend(0.0), *p]);
        }
        for (d, p) in self.built.pieces() {
            let patch = lifted(&d, &p);
            // the edge U → V of every piece lies on a Delaunay edge; the
            // others run inside the triangle
            for (edge, outer) in [(Edge::W0, true), (Edge::U0, false), (Edge::V0, false)] {
                let c = patch.boundary(edge);
                let line: Vec<DVec3> = (0..=12)
                    .map(|k| c.eval(c.domain().global(f64::from(k) / 12.0)))
                    .collect();
                if outer {
                    shape.curves.push(line);
                } else {
                    shape.net.push(line);
                }
            }
            if let Ok(mesh) = tessellate_uniform(&patch, 2 * p.degree()) {
                // upwards: the graph of a function
                let up = |n: DVec3| if n.z < 0.0 { -n } else { n };
                for t in &mesh.triangles {
                    shape.triangles.push(
                        t.map(|i| (mesh.positions[i as usize], up(mesh.normals[i as usize]))),
                    );
                }
            }
        }
        shape
    }
}

impl ObjectKind for ScatteredObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        let kind = match self.interpolant {
            Interpolant::CloughTocher => "Clough–Tocher",
            Interpolant::PowellSabin => "Powell–Sabin",
        };
        format!(
            "{kind} surface through {} scattered points",
            self.points.len()
        )
    }

    fn heap_bytes(&self) -> usize {
        self.name.len() + self.points.len() * 3 * F64
    }

    fn points3(&self) -> &[DVec3] {
        &self.points
    }

    fn degree(&self) -> usize {
        match self.interpolant {
            Interpolant::CloughTocher => 3,
            Interpolant::PowellSabin => 2,
        }
    }

    fn shape3(&self) -> Shape3 {
        self.shape.get_or_init(|| self.make_shape()).clone()
    }

    /// Moves point `index` (its height only under
    /// [`ScatteredObject::heights_only`]).
    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        let Some(old) = self.points.get(index).copied() else {
            return refuse(&format!("there is no data point {index}"));
        };
        if !to.is_finite() {
            return refuse("a data point must be finite");
        }
        let to = if self.heights_only {
            old.truncate().extend(to.z)
        } else {
            to
        };
        self.edited(|o| o.points[index] = to)
    }

    fn set_points3(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        self.edited(|o| o.points = points.to_vec())
    }

    /// Adds a data point at site `at`, on the surface there (at the mean
    /// height outside the hull); `index` is where it goes in the list.
    fn insert_point(&mut self, index: usize, at: DVec2) -> Result<(), Refused> {
        if index > self.points.len() {
            return refuse(&format!("there is no place {index} in the list"));
        }
        if !at.is_finite() {
            return refuse("a data point must be finite");
        }
        let z = self.height_at(at).unwrap_or_else(|| {
            self.points.iter().map(|p| p.z).sum::<f64>() / self.points.len().max(1) as f64
        });
        self.edited(|o| o.points.insert(index, at.extend(z)))
    }

    fn delete_point(&mut self, index: usize) -> Result<(), Refused> {
        if index >= self.points.len() {
            return refuse(&format!("there is no data point {index}"));
        }
        self.edited(|o| {
            o.points.remove(index);
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn data() -> ScatteredObject {
        let pts = (0..12)
            .map(|k| {
                let a = f64::from(k) * 2.4;
                let r = 0.4 + 0.25 * f64::from(k % 4);
                let p = DVec2::new(r * a.cos(), r * a.sin()) * 3.0;
                p.extend(0.2 * p.x * p.y)
            })
            .collect();
        ScatteredObject::new("s", pts).unwrap()
    }

    #[test]
    fn the_surface_interpolates_and_both_interpolants_show_their_patches() {
        let mut o = data();
        for p in o.points().to_vec() {
            assert!((o.height_at(p.truncate()).unwrap() - p.z).abs() < 1e-12);
        }
        let t = o.triangles().len();
        assert!(t >= 10);
        assert_eq!(o.patch_count(), 3 * t);
        let shape = o.shape3();
        // three seams per triangle on its edges, drawn once per patch
        assert_eq!(shape.curves.len(), 3 * t);
        assert!(
            !shape.triangles.is_empty()
                && shape.triangles.iter().flatten().all(|(_, n)| n.z >= 0.0)
        );
        assert_eq!(shape.handles, o.points());
        o.set_interpolant(Interpolant::PowellSabin).unwrap();
        assert_eq!(o.patch_count(), 6 * t);
        assert_eq!(o.shape3().curves.len(), 6 * t);
        assert_eq!(o.degree(), 2);
        o.set_estimator(Estimator::LocalQuadratic).unwrap();
        let p = o.points()[3];
        assert!((o.height_at(p.truncate()).unwrap() - p.z).abs() < 1e-12);
        assert!(
            o.kind_label()
                .starts_with("Powell–Sabin surface through 12")
        );
    }

    #[test]
    fn drags_move_heights_and_points_come_and_go() {
        let mut o = data();
        let p = o.points()[2];
        o.move_point3(2, p + DVec3::new(5.0, 5.0, 1.0)).unwrap();
        assert_eq!(o.points()[2], p + DVec3::Z);
        assert!((o.height_at(p.truncate()).unwrap() - p.z - 1.0).abs() < 1e-12);
        o.heights_only = false;
        o.move_point3(2, p + DVec3::new(0.1, 0.0, 0.0)).unwrap();
        assert_eq!(o.points()[2], p + DVec3::new(0.1, 0.0, 0.0));
        // a new point lies on the surface
        let at = DVec2::new(0.3, -0.2);
        let z = o.height_at(at).unwrap();
        o.insert_point(12, at).unwrap();
        assert_eq!(o.points()[12], at.extend(z));
        o.delete_point(12).unwrap();
        assert_eq!(o.points().len(), 12);
    }

    #[test]
    fn edits_that_lose_the_triangulation_are_refused() {
        let mut o = data();
        let before = o.clone();
        // a second point at a site, a point out of the list, NaN
        assert!(o.insert_point(0, o.points()[4].truncate()).is_err());
        assert!(o.insert_point(99, DVec2::ZERO).is_err());
        assert!(o.insert_point(0, DVec2::NAN).is_err());
        assert!(o.move_point3(0, DVec3::NAN).is_err());
        assert!(o.move_point3(99, DVec3::ZERO).is_err());
        assert!(o.delete_point(99).is_err());
        assert_eq!(o, before);
        // three points on a line, or fewer than three
        let line = (0..3).map(|k| DVec3::new(f64::from(k), 0.0, 1.0)).collect();
        assert!(ScatteredObject::new("l", line).is_err());
        let mut three = ScatteredObject::new("t", vec![DVec3::ZERO, DVec3::X, DVec3::Y]).unwrap();
        assert!(three.delete_point(0).is_err());
        assert_eq!(three.points().len(), 3);
        let text = serde_json::to_string(&before).unwrap();
        assert_eq!(
            serde_json::from_str::<ScatteredObject>(&text).unwrap(),
            before
        );
    }
}
