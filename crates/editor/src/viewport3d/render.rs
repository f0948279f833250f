//! The state of the ray-traced render (its window is the editor's
//! `render_ui`): the scene of the document's surfaces, traced by
//! Bézier clipping (lecture ch. 8) from the 3D view's camera a few tiles a
//! frame, restarted when the scene, the camera or the size changes; and
//! the clipping record of a picked pixel's ray against the patch it hits.

use std::sync::Arc;

use casteljau::glam::{DVec2, DVec3};
use casteljau::raytrace::{
    Camera, ClipRecord, Hit, Image, Light, Material, RenderOptions, Scene, intersect_recorded,
    render_tile,
};
use egui::Rect;

use crate::camera::OrbitCamera;
use crate::document::objects::ObjectList;

/// The tiles rendered per frame, and their side.
const TILES_PER_FRAME: usize = 6;
const TILE: usize = 16;

/// The render window's state.
#[derive(Default)]
pub struct RenderView {
    /// Whether the window is open.
    pub open: bool,
    /// The image width in pixels (the height is three quarters of it).
    pub width: usize,
    /// Cast shadow rays.
    pub shadows: bool,
    /// Rendering is paused.
    pub stopped: bool,
    /// The image so far.
    pub image: Option<Image>,
    /// The tiles rendered, of all.
    pub progress: (usize, usize),
    /// Why the last render failed.
    pub error: Option<String>,
    /// The clipping of a picked pixel's ray.
    pub probe: Option<Probe>,
    /// The step of the probe's record shown.
    pub step: usize,
    /// Where the image was drawn in the last frame, and its scale.
    pub image_rect: Option<(Rect, f32)>,
    built: Option<Built>,
    /// The texture the window shows the image in.
    pub(crate) texture: Option<egui::TextureHandle>,
}

/// The scene traced, what it was made from, and the tiles to go.
struct Built {
    objects: ObjectList,
    orbit: OrbitCamera,
    width: usize,
    shadows: bool,
    scene: Arc<Scene>,
    camera: Camera,
    /// Per surface of the scene: the object it came from.
    object_of: Vec<usize>,
    tiles: Vec<[usize; 4]>,
    next: usize,
}

/// The clipping of one ray.
pub struct Probe {
    /// The pixel.
    pub pixel: [usize; 2],
    /// The object hit.
    pub object: usize,
    /// Its patch whose clipping is shown (its index among the object's
    /// Bézier patches).
    pub patch: usize,
    /// The patch's hits.
    pub hits: Vec<Hit>,
    /// The record.
    pub record: ClipRecord,
}

/// The scene of the document's surfaces (exact, trimmed where they are)
/// and of the triangles of every other object that has some.
fn scene_of(objects: &ObjectList, eye: DVec3) -> (Scene, Vec<usize>) {
    let mut scene = Scene::new();
    let mut object_of = Vec::new();
    let m = Material {
        color: DVec3::new(0.55, 0.62, 0.85),
        ..Material::default()
    };
    for i in 0..objects.len() {
        let o = &objects[i];
        let added = if let Some(t) = o.to_trimmed() {
            scene.add_trimmed(&t, m).is_ok()
        } else if let Some(s) = o.surface() {
            scene.add_nurbs(s, m).is_ok()
        } else {
            let sh = o.shape3();
            if sh.triangles.is_empty() || sh.planar {
                false
            } else {
                let p: Vec<DVec3> = sh.triangles.iter().flat_map(|t| t.map(|c| c.0)).collect();
                let n: Vec<DVec3> = sh.triangles.iter().flat_map(|t| t.map(|c| c.1)).collect();
                let tris: Vec<[u32; 3]> = (0..sh.triangles.len() as u32)
                    .map(|k| [3 * k, 3 * k + 1, 3 * k + 2])
                    .collect();
                scene.add_triangles(&p, &n, &tris, m).is_ok()
            }
        };
        if added {
            object_of.push(i);
        }
    }
    scene.lights.push(Light::Point {
        position: eye + DVec3::new(0.0, 0.0, 5.0),
        intensity: DVec3::splat(0.8),
    });
    scene.lights.push(Light::Directional {
        direction: DVec3::new(0.3, 0.4, -1.0),
        intensity: DVec3::splat(0.35),
    });
    scene.ambient = 0.15;
    scene.background = DVec3::new(0.03, 0.035, 0.045);
    scene.build();
    (scene, object_of)
}

impl RenderView {
    /// The render options.
    fn options(&self) -> RenderOptions {
        RenderOptions {
            shadows: self.shadows,
            reflections: 0,
            tile: TILE,
        }
    }

    /// Starts again if the scene, the camera or the size changed; then
    /// renders a few tiles. Whether tiles remain.
    pub fn advance(&mut self, objects: &ObjectList, orbit: &OrbitCamera) -> bool {
        if self.width == 0 {
            self.width = 320;
        }
        let stale = self.built.as_ref().is_none_or(|b| {
            !b.objects.same_revisions(objects)
                || b.orbit != *orbit
                || b.width != self.width
                || b.shadows != self.shadows
        });
        if stale {
            self.restart(objects, orbit);
        }
        if self.stopped {
            return false;
        }
        let options = self.options();
        let (Some(b), Some(img)) = (self.built.as_mut(), self.image.as_mut()) else {
            return false;
        };
        for _ in 0..TILES_PER_FRAME {
            let Some(t) = b.tiles.get(b.next).copied() else {
                break;
            };
            match render_tile(&b.scene, &b.camera, &options, t) {
                Ok(px) => {
                    for (i, c, s) in px {
                        img.rgb[i] = c;
                        img.surface[i] = s;
                    }
                }
                Err(e) => {
                    self.error = Some(e.to_string());
                    b.next = b.tiles.len();
                    break;
                }
            }
            b.next += 1;
        }
        img.complete = b.next >= b.tiles.len();
        self.progress = (b.next, b.tiles.len());
        !img.complete
    }

    fn restart(&mut self, objects: &ObjectList, orbit: &OrbitCamera) {
        let (w, h) = (self.width, self.width * 3 / 4);
        let (scene, object_of) = scene_of(objects, orbit.eye());
        let camera = Camera::new(
            orbit.eye(),
            orbit.target,
            DVec3::Z,
            orbit.fov_y.to_degrees(),
            w,
            h,
        );
        let camera = match camera {
            Ok(c) => c,
            Err(e) => {
                self.error = Some(e.to_string());
                self.built = None;
                return;
            }
        };
        // the tiles from the centre out, so that the middle shows first
        let mut tiles: Vec<[usize; 4]> = (0..h.div_ceil(TILE))
            .flat_map(|ty| (0..w.div_ceil(TILE)).map(move |tx| [tx * TILE, ty * TILE, TILE, TILE]))
            .collect();
        let c = DVec2::new(w as f64, h as f64) * 0.5;
        tiles.sort_by(|a, b| {
            let d = |t: &[usize; 4]| {
                (DVec2::new(t[0] as f64, t[1] as f64) + DVec2::splat(TILE as f64 / 2.0) - c)
                    .length_squared()
            };
            d(a).total_cmp(&d(b))
        });
        self.image = Some(Image {
            width: w,
            height: h,
            rgb: vec![scene.background; w * h],
            surface: vec![None; w * h],
            complete: false,
        });
        self.error = None;
        self.probe = None;
        self.built = Some(Built {
            objects: objects.clone(),
            orbit: *orbit,
            width: self.width,
            shadows: self.shadows,
            scene: Arc::new(scene),
            camera,
            object_of,
            tiles,
            next: 0,
        });
    }

    /// Picks pixel `(x, y)`: the clipping of its ray against the patch of
    /// the surface it hits first (none for triangles or a miss).
    pub fn pick(&mut self, objects: &ObjectList, x: usize, y: usize) {
        self.probe = None;
        self.step = 0;
        let Some(b) = &self.built else {
            return;
        };
        let Ok(ray) = b.camera.ray(x as f64 + 0.5, y as f64 + 0.5) else {
            return;
        };
        let Ok(Some(hit)) = b.scene.nearest(&ray, 0.0) else {
            return;
        };
        let object = b.object_of[hit.surface];
        let Some(s) = objects.get(object).and_then(|o| o.surface()) else {
            return;
        };
        let Ok(patches) = s.to_bezier_patches() else {
            return;
        };
        let acc = b.scene.accuracy();
        // the patch whose hit is the scene's
        let best = patches
            .iter()
            .enumerate()
            .filter_map(|(k, (_, _, p))| {
                let (hits, record) = intersect_recorded(p, &ray, acc).ok()?;
                let d = hits
                    .iter()
                    .map(|h| (h.point - hit.hit.point).length())
                    .fold(f64::INFINITY, f64::min);
                Some((d, k, hits, record))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, patch, hits, record)) = best {
            self.probe = Some(Probe {
                pixel: [x, y],
                object,
                patch,
                hits,
                record,
            });
        }
    }
}
