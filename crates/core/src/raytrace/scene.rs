//! A scene to ray trace: patches (Bézier, rational, and the Bézier
//! patches of B-spline, NURBS and trimmed surfaces) and triangles (a
//! tessellation, for comparison), each with a material, and lights, over
//! a bounding-volume hierarchy of the items' control boxes.

use alloc::sync::Arc;
use alloc::vec::Vec;
use glam::{DVec2, DVec3, DVec4};

use super::bvh::{Aabb, Bvh};
use super::{Hit, Ray};
use crate::error::{Error, Result};
use crate::surface::{
    BSplineSurface, BezierPatch, NurbsSurface, RationalBezierPatch, TrimmedSurface,
};

/// How a surface reflects light (Blinn–Phong, with a mirror share).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Material {
    /// The diffuse colour, linear RGB in `[0, 1]`.
    pub color: DVec3,
    /// The specular strength.
    pub specular: f64,
    /// The Blinn–Phong exponent.
    pub shininess: f64,
    /// The share of the colour that is a mirror image (0: none).
    pub mirror: f64,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            color: DVec3::new(0.8, 0.8, 0.8),
            specular: 0.4,
            shininess: 40.0,
            mirror: 0.0,
        }
    }
}

/// A light.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Light {
    /// A point light at `position` with `intensity` (linear RGB).
    Point {
        /// Where it is.
        position: DVec3,
        /// Its colour and strength.
        intensity: DVec3,
    },
    /// Parallel light travelling along `direction`.
    Directional {
        /// The way the light travels.
        direction: DVec3,
        /// Its colour and strength.
        intensity: DVec3,
    },
}

/// A predicate on a surface's parameters: whether a point belongs to it.
pub type Trim = Arc<dyn Fn(DVec2) -> bool + Send + Sync>;

/// What an item is.
#[derive(Clone)]
enum Shape {
    /// A homogeneous Bézier patch, its domain in the surface's parameters,
    /// and the trim of the surface it belongs to.
    Patch {
        h: BezierPatch<DVec4>,
        domain: [f64; 4],
        trim: Option<Trim>,
    },
    /// A triangle, with a normal per corner.
    Triangle { p: [DVec3; 3], n: [DVec3; 3] },
}

/// One thing in the scene: its shape, its material, the surface it
/// belongs to (the index of the `add_*` call) and its box.
#[derive(Clone)]
struct Item {
    shape: Shape,
    material: u32,
    surface: u32,
    bounds: Aabb,
}

/// A hit in a scene: the hit, its material and the surface hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneHit {
    /// The hit (its parameters are the surface's).
    pub hit: Hit,
    /// The material.
    pub material: Material,
    /// The surface: the index of the `add_*` call that added it.
    pub surface: usize,
}

/// Patches, triangles and lights.
///
/// ```
/// use casteljau::glam::DVec3;
/// use casteljau::raytrace::{Material, Ray, Scene};
/// use casteljau::surface::model::PatchModel;
/// let mut scene = Scene::new();
/// for p in PatchModel::utah_teapot()?.patches() {
///     scene.add_bezier(p, Material::default())?;
/// }
/// scene.build();
/// let ray = Ray::new(DVec3::new(0.0, -10.0, 1.5), DVec3::Y)?;
/// let hit = scene.nearest(&ray, 0.0)?.expect("the body");
/// assert!(hit.hit.t > 5.0 && hit.hit.t < 10.0);
/// # Ok::<(), casteljau::Error>(())
/// ```
#[derive(Clone, Default)]
pub struct Scene {
    items: Vec<Item>,
    materials: Vec<Material>,
    /// The lights.
    pub lights: Vec<Light>,
    /// The ambient share of each material's colour.
    pub ambient: f64,
    /// The colour of rays that hit nothing.
    pub background: DVec3,
    surfaces: u32,
    bvh: Bvh,
    bounds: Option<Aabb>,
}

impl Scene {
    /// An empty scene, with an ambient share of 0.1 and a dark background.
    pub fn new() -> Self {
        Scene {
            ambient: 0.1,
            background: DVec3::new(0.05, 0.06, 0.08),
            ..Scene::default()
        }
    }

    fn material(&mut self, m: Material) -> Result<u32> {
        if !m.color.is_finite()
            || !m.specular.is_finite()
            || !m.shininess.is_finite()
            || !m.mirror.is_finite()
        {
            return Err(Error::NonFinite {
                what: "material",
                index: None,
            });
        }
        self.materials.push(m);
        Ok(self.materials.len() as u32 - 1)
    }

    fn push_patch(
        &mut self,
        h: BezierPatch<DVec4>,
        domain: [f64; 4],
        trim: Option<Trim>,
        material: u32,
    ) {
        let bounds = Aabb::of(h.net().iter().map(|q| q.truncate() / q.w));
        self.items.push(Item {
            shape: Shape::Patch { h, domain, trim },
            material,
            surface: self.surfaces,
            bounds,
        });
    }

    fn next_surface(&mut self) -> usize {
        self.surfaces += 1;
        self.surfaces as usize - 1
    }

    /// Adds a polynomial patch; returns its surface index.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite material.
    pub fn add_bezier(&mut self, p: &BezierPatch<DVec3>, m: Material) -> Result<usize> {
        let m = self.material(m)?;
        self.push_patch(super::lift(p)?, [0.0, 1.0, 0.0, 1.0], None, m);
        Ok(self.next_surface())
    }

    /// Adds a rational patch; returns its surface index.
    ///
    /// # Errors
    /// As [`Scene::add_bezier`].
    pub fn add_rational(&mut self, p: &RationalBezierPatch<DVec3>, m: Material) -> Result<usize> {
        let m = self.material(m)?;
        self.push_patch(p.homogeneous().clone(), [0.0, 1.0, 0.0, 1.0], None, m);
        Ok(self.next_surface())
    }

    fn add_spans(
        &mut self,
        patches: Vec<(usize, usize, BezierPatch<DVec4>)>,
        bu: &[f64],
        bv: &[f64],
        trim: Option<Trim>,
        m: u32,
    ) -> usize {
        for (a, b, h) in patches {
            self.push_patch(h, [bu[a], bu[a + 1], bv[b], bv[b + 1]], trim.clone(), m);
        }
        self.next_surface()
    }

    /// Adds a B-spline surface as its Bézier patches; returns its surface
    /// index.
    ///
    /// # Errors
    /// As [`Scene::add_bezier`], and those of
    /// [`BSplineSurface::to_bezier_patches`].
    pub fn add_bspline(&mut self, s: &BSplineSurface<DVec3>, m: Material) -> Result<usize> {
        let m = self.material(m)?;
        let patches = s
            .to_bezier_patches()?
            .into_iter()
            .map(|(a, b, p)| Ok((a, b, super::lift(&p)?)))
            .collect::<Result<_>>()?;
        let (bu, bv) = (super::breaks(s.knots_u()), super::breaks(s.knots_v()));
        Ok(self.add_spans(patches, &bu, &bv, None, m))
    }

    /// Adds a NURBS surface as its rational Bézier patches; returns its
    /// surface index.
    ///
    /// # Errors
    /// As [`Scene::add_bspline`].
    pub fn add_nurbs(&mut self, s: &NurbsSurface<DVec3>, m: Material) -> Result<usize> {
        let m = self.material(m)?;
        let h = s.homogeneous();
        let (bu, bv) = (super::breaks(h.knots_u()), super::breaks(h.knots_v()));
        Ok(self.add_spans(h.to_bezier_patches()?, &bu, &bv, None, m))
    }

    /// Adds a trimmed NURBS surface: its patches, the hits outside its
    /// contours dropped (lecture §7.7); returns its surface index.
    ///
    /// # Errors
    /// As [`Scene::add_nurbs`].
    pub fn add_trimmed(
        &mut self,
        s: &TrimmedSurface<NurbsSurface<DVec3>>,
        m: Material,
    ) -> Result<usize> {
        let m = self.material(m)?;
        let h = s.surface().homogeneous();
        let (bu, bv) = (super::breaks(h.knots_u()), super::breaks(h.knots_v()));
        let t = s.clone();
        let trim: Trim = Arc::new(move |uv| t.contains(uv).unwrap_or(false));
        Ok(self.add_spans(h.to_bezier_patches()?, &bu, &bv, Some(trim), m))
    }

    /// Adds triangles (a tessellation: positions, a unit normal per vertex,
    /// three vertex indices per triangle); returns their surface index.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless there is a normal per position;
    /// [`Error::IndexOutOfRange`] for a vertex index out of range.
    pub fn add_triangles(
        &mut self,
        positions: &[DVec3],
        normals: &[DVec3],
        triangles: &[[u32; 3]],
        m: Material,
    ) -> Result<usize> {
        if normals.len() != positions.len() {
            return Err(Error::LengthMismatch {
                what: "vertex normals",
                expected: positions.len(),
                got: normals.len(),
            });
        }
        if let Some(bad) = triangles
            .iter()
            .flatten()
            .find(|v| **v as usize >= positions.len())
        {
            return Err(Error::IndexOutOfRange {
                what: "triangle vertex",
                index: *bad as usize,
                len: positions.len(),
            });
        }
        let m = self.material(m)?;
        for t in triangles {
            let p = t.map(|v| positions[v as usize]);
            let n = t.map(|v| normals[v as usize]);
            self.items.push(Item {
                shape: Shape::Triangle { p, n },
                material: m,
                surface: self.surfaces,
                bounds: Aabb::of(p),
            });
        }
        Ok(self.next_surface())
    }

    /// Builds the hierarchy over the items (after adding them).
    pub fn build(&mut self) {
        let boxes: Vec<Aabb> = self.items.iter().map(|i| i.bounds).collect();
        self.bvh = Bvh::new(&boxes);
        self.bounds = boxes.iter().copied().reduce(|a, b| a.union(&b));
    }

    /// The box of every item (`None` for an empty scene or before
    /// [`Scene::build`]).
    pub fn bounds(&self) -> Option<Aabb> {
        self.bounds
    }

    /// The number of items (patches and triangles).
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether nothing was added.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The accuracy of hits in this scene: `1e-9` of its size.
    pub fn accuracy(&self) -> f64 {
        self.bounds
            .map_or(1e-9, |b| 1e-9 * (b.max - b.min).length().max(1e-300))
    }

    /// The nearest hit of `ray` beyond `t_min`, if any (built scenes only:
    /// an unbuilt one has no hierarchy and nothing is hit).
    ///
    /// # Errors
    /// Those of the patches' clipping ([`super::RayIntersect`]).
    pub fn nearest(&self, ray: &Ray, t_min: f64) -> Result<Option<SceneHit>> {
        self.first_hit(ray, t_min, f64::INFINITY)
    }

    /// Whether anything lies on the ray between `t_min` and `t_max` (a
    /// shadow ray).
    ///
    /// # Errors
    /// As [`Scene::nearest`].
    pub fn occluded(&self, ray: &Ray, t_min: f64, t_max: f64) -> Result<bool> {
        Ok(self.first_hit(ray, t_min, t_max)?.is_some())
    }

    fn first_hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Result<Option<SceneHit>> {
        let accuracy = self.accuracy();
        let mut best: Option<SceneHit> = None;
        let mut error = None;
        self.bvh.traverse(ray, t_max, |k, bound| {
            let item = &self.items[k as usize];
            let hit = match &item.shape {
                Shape::Patch { h, domain, trim } => match super::trace(h, ray, accuracy, None) {
                    Ok(hits) => hits.into_iter().find_map(|mut x| {
                        let [u0, u1, v0, v1] = *domain;
                        x.uv = DVec2::new(u0 + (u1 - u0) * x.uv.x, v0 + (v1 - v0) * x.uv.y);
                        let inside = trim.as_ref().is_none_or(|f| f(x.uv));
                        (x.t > t_min && x.t < bound && inside).then_some(x)
                    }),
                    Err(e) => {
                        error = Some(e);
                        None
                    }
                },
                Shape::Triangle { p, n } => {
                    triangle(p, n, ray).filter(|x| x.t > t_min && x.t < bound)
                }
            };
            let x = hit?;
            best = Some(SceneHit {
                hit: x,
                material: self.materials[item.material as usize],
                surface: item.surface as usize,
            });
            Some(x.t)
        });
        match error {
            Some(e) => Err(e),
            None => Ok(best),
        }
    }
}

/// Where `ray` meets the triangle `p` (Möller–Trumbore: T. Möller and B.
/// Trumbore, *Fast, minimum storage ray/triangle intersection*, 1997): the
/// ray parameter `t ≥ 0` and the barycentric weights `(u, v)` of corners 1
/// and 2; `None` for a miss or a ray in the triangle's plane.
///
/// ```
/// use casteljau::glam::DVec3;
/// use casteljau::raytrace::{Ray, ray_triangle};
/// let r = Ray::new(DVec3::new(0.2, 0.3, 1.0), -DVec3::Z)?;
/// let (t, uv) = ray_triangle(&r, &[DVec3::ZERO, DVec3::X, DVec3::Y]).unwrap();
/// assert!((t - 1.0).abs() < 1e-15 && (uv.x - 0.2).abs() < 1e-15);
/// # Ok::<(), casteljau::Error>(())
/// ```
pub fn ray_triangle(ray: &Ray, p: &[DVec3; 3]) -> Option<(f64, DVec2)> {
    let d = ray.direction();
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let q = d.cross(e2);
    let det = e1.dot(q);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let s = ray.origin() - p[0];
    let u = s.dot(q) / det;
    let r = s.cross(e1);
    let v = d.dot(r) / det;
    let t = e2.dot(r) / det;
    (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t >= 0.0).then_some((t, DVec2::new(u, v)))
}

/// The hit of `ray` with the triangle `p`, its normal interpolated from
/// `n`.
fn triangle(p: &[DVec3; 3], n: &[DVec3; 3], ray: &Ray) -> Option<Hit> {
    let (t, uv) = ray_triangle(ray, p)?;
    let normal = (n[0] * (1.0 - uv.x - uv.y) + n[1] * uv.x + n[2] * uv.y).normalize_or_zero();
    Some(Hit {
        t,
        uv,
        point: ray.at(t),
        normal,
        residual: 0.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raytrace::RayIntersect;
    use crate::surface::model::PatchModel;

    fn teapot() -> (Scene, Vec<BezierPatch<DVec3>>) {
        let patches = PatchModel::utah_teapot().unwrap().patches().to_vec();
        let mut s = Scene::new();
        for p in &patches {
            s.add_bezier(p, Material::default()).unwrap();
        }
        s.build();
        (s, patches)
    }

    #[test]
    fn the_hierarchy_finds_the_nearest_hit_of_every_patch() {
        let (scene, patches) = teapot();
        assert_eq!(scene.len(), 32);
        let acc = scene.accuracy();
        for k in 0..200 {
            let a = k as f64 * 0.618_034 * core::f64::consts::TAU;
            let eye = DVec3::new(
                8.0 * a.cos(),
                8.0 * a.sin(),
                1.0 + 2.0 * (k as f64 * 0.37).sin(),
            );
            let target = DVec3::new(0.3 * (k as f64).sin(), 0.2 * (k as f64 * 1.3).cos(), 1.4);
            let ray = Ray::new(eye, target - eye).unwrap();
            let brute = patches
                .iter()
                .enumerate()
                .filter_map(|(i, p)| p.nearest_hit(&ray, acc).unwrap().map(|h| (i, h)))
                .min_by(|a, b| a.1.t.total_cmp(&b.1.t));
            let ours = scene.nearest(&ray, 0.0).unwrap();
            match (brute, ours) {
                (None, None) => {}
                (Some((i, h)), Some(s)) => {
                    assert!((h.t - s.hit.t).abs() <= 1e-9, "{k}: {h:?} {s:?}");
                    // the same surface, or a hit on the edge two share
                    assert!(s.surface == i || (h.point - s.hit.point).length() < 1e-9);
                }
                (a, b) => panic!("{k}: brute force {a:?}, hierarchy {b:?}"),
            }
        }
        // nothing is hit behind the camera, or beyond a bound
        let ray = Ray::new(DVec3::new(0.0, -10.0, 1.5), -DVec3::Y).unwrap();
        assert!(scene.nearest(&ray, 0.0).unwrap().is_none());
        let ray = Ray::new(DVec3::new(0.0, -10.0, 1.5), DVec3::Y).unwrap();
        assert!(!scene.occluded(&ray, 0.0, 2.0).unwrap());
        assert!(scene.occluded(&ray, 0.0, 20.0).unwrap());
    }

    #[test]
    fn triangles_trimmed_and_bad_items() {
        let mut s = Scene::new();
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y];
        s.add_triangles(&p, &[DVec3::Z; 3], &[[0, 1, 2]], Material::default())
            .unwrap();
        assert!(
            s.add_triangles(&p, &[DVec3::Z; 2], &[[0, 1, 2]], Material::default())
                .is_err()
        );
        assert!(
            s.add_triangles(&p, &[DVec3::Z; 3], &[[0, 1, 5]], Material::default())
                .is_err()
        );
        let bad = Material {
            color: DVec3::NAN,
            ..Material::default()
        };
        assert!(
            s.add_triangles(&p, &[DVec3::Z; 3], &[[0, 1, 2]], bad)
                .is_err()
        );
        s.build();
        let down = |x: f64, y: f64| Ray::new(DVec3::new(x, y, 1.0), -DVec3::Z).unwrap();
        let h = s.nearest(&down(0.2, 0.3), 0.0).unwrap().unwrap();
        assert!((h.hit.t - 1.0).abs() < 1e-15 && h.hit.normal == DVec3::Z && h.surface == 0);
        assert!(s.nearest(&down(0.8, 0.8), 0.0).unwrap().is_none());
        // a NURBS sphere trimmed to its upper half in v has a hole below
        let sphere = NurbsSurface::sphere(1.0).unwrap();
        let (du, dv) = crate::surface::ParamSurface::domain(&sphere);
        let (u0, u1, v0, v1) = (du.start(), du.end(), dv.start(), dv.end());
        let vm = 0.5 * (v0 + v1);
        let outer = crate::surface::trim::Contour::Polyline(vec![
            DVec2::new(u0, vm),
            DVec2::new(u1, vm),
            DVec2::new(u1, v1),
            DVec2::new(u0, v1),
            DVec2::new(u0, vm),
        ]);
        let t = TrimmedSurface::new(sphere.clone(), outer, vec![]).unwrap();
        let mut s = Scene::new();
        s.add_trimmed(&t, Material::default()).unwrap();
        s.build();
        let up = Ray::new(DVec3::new(0.1, 0.0, -3.0), DVec3::Z).unwrap();
        let hits: Vec<Hit> = sphere.intersect_ray(&up, 1e-12).unwrap();
        assert_eq!(hits.len(), 2);
        let h = s.nearest(&up, 0.0).unwrap().unwrap();
        // the first hit of the whole sphere is trimmed away on one side
        let kept: Vec<&Hit> = hits.iter().filter(|x| t.contains(x.uv).unwrap()).collect();
        assert_eq!(kept.len(), 1);
        assert!((h.hit.t - kept[0].t).abs() < 1e-9);
        let empty = Scene::new();
        assert!(
            empty.nearest(&up, 0.0).unwrap().is_none()
                && empty.is_empty()
                && empty.bounds().is_none()
        );
    }
}
