//! A renderer: a pinhole camera, one primary ray per pixel through the
//! scene's hierarchy, Blinn–Phong shading under point and directional
//! lights with shadow rays, and mirror reflection to a chosen depth. The
//! image is made tile by tile (in parallel on rayon's pool with the
//! `parallel` feature); a callback hears of every tile and can cancel, and
//! a cancelled image says it is incomplete.

use alloc::vec::Vec;
use core::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use glam::DVec3;

use super::Ray;
use super::scene::{Light, Scene};
use crate::error::{Error, Result};

/// A pinhole camera.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "CameraData", into = "CameraData"))]
pub struct Camera {
    eye: DVec3,
    forward: DVec3,
    right: DVec3,
    up: DVec3,
    /// The image width in pixels.
    pub width: usize,
    /// The image height in pixels.
    pub height: usize,
    half: f64,
}

/// The serialized form of a [`Camera`], checked when read: finite, an
/// orthonormal frame, a positive half-height and a size [`Camera::new`]
/// accepts.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct CameraData {
    eye: DVec3,
    forward: DVec3,
    right: DVec3,
    up: DVec3,
    width: usize,
    height: usize,
    half: f64,
}

#[cfg(feature = "serde")]
impl TryFrom<CameraData> for Camera {
    type Error = Error;
    fn try_from(c: CameraData) -> Result<Self> {
        let frame = [c.forward, c.right, c.up];
        if !c.eye.is_finite() || frame.iter().any(|v| !v.is_finite()) || !c.half.is_finite() {
            return Err(Error::NonFinite {
                what: "camera",
                index: None,
            });
        }
        let unit = frame.iter().all(|v| (v.length() - 1.0).abs() <= 1e-9);
        let orthogonal = c.forward.dot(c.right).abs() <= 1e-9
            && c.forward.dot(c.up).abs() <= 1e-9
            && c.right.dot(c.up).abs() <= 1e-9;
        if !unit || !orthogonal || c.half <= 0.0 {
            return Err(Error::Degenerate {
                what: "camera frame (not orthonormal, or no field of view)",
            });
        }
        let cam = Camera {
            eye: c.eye,
            forward: c.forward,
            right: c.right,
            up: c.up,
            width: c.width,
            height: c.height,
            half: c.half,
        };
        check_render(&cam, &RenderOptions::default())?;
        Ok(cam)
    }
}

#[cfg(feature = "serde")]
impl From<Camera> for CameraData {
    fn from(c: Camera) -> Self {
        CameraData {
            eye: c.eye,
            forward: c.forward,
            right: c.right,
            up: c.up,
            width: c.width,
            height: c.height,
            half: c.half,
        }
    }
}

impl Camera {
    /// A camera at `eye` looking at `target`, `up` towards the top of the
    /// image, with a vertical field of view of `fov_y` degrees, making
    /// `width × height` pixels.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite vectors or angle;
    /// [`Error::Degenerate`] when `target` is `eye` or `up` is along the
    /// view; [`Error::ParameterOutOfRange`] unless `0 < fov_y < 180`;
    /// [`Error::TooShort`] for an empty image; [`Error::TooLarge`] beyond
    /// 16384 pixels a side.
    pub fn new(
        eye: DVec3,
        target: DVec3,
        up: DVec3,
        fov_y: f64,
        width: usize,
        height: usize,
    ) -> Result<Self> {
        if !eye.is_finite() || !target.is_finite() || !up.is_finite() || !fov_y.is_finite() {
            return Err(Error::NonFinite {
                what: "camera",
                index: None,
            });
        }
        if !(fov_y > 0.0 && fov_y < 180.0) {
            return Err(Error::ParameterOutOfRange {
                what: "field of view (degrees)",
                value: fov_y,
            });
        }
        if width == 0 || height == 0 {
            return Err(Error::TooShort {
                what: "image pixels",
                needed: 1,
                got: 0,
            });
        }
        if width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
            return Err(Error::TooLarge {
                what: "image pixels",
                requested: width.max(height),
            });
        }
        let forward = (target - eye).try_normalize().ok_or(Error::Degenerate {
            what: "camera target at the eye",
        })?;
        let right = forward.cross(up).try_normalize().ok_or(Error::Degenerate {
            what: "camera up along the view",
        })?;
        let up = right.cross(forward);
        let half = crate::math::sin_cos(fov_y.to_radians() * 0.5);
        Ok(Camera {
            eye,
            forward,
            right,
            up,
            width,
            height,
            half: half.0 / half.1,
        })
    }

    /// The ray through the point `(x, y)` of the image, in pixels from
    /// its top-left corner (`(i + ½, j + ½)` is pixel `(i, j)`'s centre).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite or far too large `x` or `y`.
    pub fn ray(&self, x: f64, y: f64) -> Result<Ray> {
        let (w, h) = (self.width as f64, self.height as f64);
        let sx = (2.0 * x / w - 1.0) * self.half * w / h;
        let sy = (1.0 - 2.0 * y / h) * self.half;
        // a unit forward plus offsets across it: never zero
        Ray::new(self.eye, self.forward + self.right * sx + self.up * sy)
    }

    /// The eye.
    pub fn eye(&self) -> DVec3 {
        self.eye
    }
}

/// The largest width or height of an image (16384 pixels).
pub const MAX_IMAGE_SIDE: usize = 16384;

/// The deepest chain of mirror reflections [`render`] follows (32).
pub const MAX_REFLECTIONS: usize = 32;

/// Checks what [`render`] and [`render_tile`] are given: the camera's
/// public size and the options, which a caller may have set to anything.
fn check_render(camera: &Camera, options: &RenderOptions) -> Result<()> {
    let side = camera.width.max(camera.height);
    if camera.width == 0 || camera.height == 0 {
        return Err(Error::TooShort {
            what: "image pixels",
            needed: 1,
            got: 0,
        });
    }
    if side > MAX_IMAGE_SIDE {
        return Err(Error::TooLarge {
            what: "image pixels",
            requested: side,
        });
    }
    if options.reflections > MAX_REFLECTIONS {
        return Err(Error::TooLarge {
            what: "reflection depth",
            requested: options.reflections,
        });
    }
    if options.tile == 0 {
        return Err(Error::TooShort {
            what: "tile side",
            needed: 1,
            got: 0,
        });
    }
    Ok(())
}

/// How to render.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RenderOptions {
    /// Cast shadow rays to every light.
    pub shadows: bool,
    /// The depth of mirror reflections (0: none).
    pub reflections: usize,
    /// The side of a tile, in pixels.
    pub tile: usize,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            shadows: true,
            reflections: 1,
            tile: 32,
        }
    }
}

/// A rendered image.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Its width in pixels.
    pub width: usize,
    /// Its height in pixels.
    pub height: usize,
    /// Linear RGB, row by row from the top.
    pub rgb: Vec<DVec3>,
    /// Per pixel: the surface its primary ray hit (`None`: nothing, or not
    /// rendered).
    pub surface: Vec<Option<u32>>,
    /// Whether every tile was rendered (false: cancelled; the tiles not
    /// rendered are the background).
    pub complete: bool,
}

impl Image {
    /// 8-bit sRGB, three bytes a pixel, row by row from the top.
    pub fn to_srgb8(&self) -> Vec<u8> {
        let enc = |c: f64| {
            let c = c.clamp(0.0, 1.0);
            let s = if c <= 0.003_130_8 {
                12.92 * c
            } else {
                1.055 * crate::math::powf(c, 1.0 / 2.4) - 0.055
            };
            (s * 255.0 + 0.5) as u8
        };
        self.rgb
            .iter()
            .flat_map(|c| [enc(c.x), enc(c.y), enc(c.z)])
            .collect()
    }
}

/// A rendered pixel: its index, colour and surface.
type Pixel = (usize, DVec3, Option<u32>);

/// Where a render stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// The tiles rendered.
    pub done: usize,
    /// All tiles.
    pub tiles: usize,
}

/// Renders `scene` (built) through `camera`; `progress` hears of each tile
/// as it is done and returns `false` to cancel.
///
/// ```
/// use casteljau::glam::DVec3;
/// use casteljau::raytrace::{Camera, Light, Material, RenderOptions, Scene, render};
/// use casteljau::surface::BezierPatch;
/// let mut scene = Scene::new();
/// let p = BezierPatch::new(vec![
///     vec![DVec3::new(-1.0, -1.0, 0.0), DVec3::new(-1.0, 1.0, 0.0)],
///     vec![DVec3::new(1.0, -1.0, 0.0), DVec3::new(1.0, 1.0, 0.0)],
/// ])?;
/// scene.add_bezier(&p, Material::default())?;
/// scene.lights.push(Light::Directional { direction: -DVec3::Z, intensity: DVec3::ONE });
/// scene.build();
/// let cam = Camera::new(DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO, DVec3::Y, 60.0, 16, 16)?;
/// let img = render(&scene, &cam, &RenderOptions::default(), &|_| true)?;
/// assert!(img.complete && img.surface[8 * 16 + 8] == Some(0));
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// Those of [`Scene::nearest`]; [`Error::TooShort`] for an empty image or a
/// tile side of 0; [`Error::TooLarge`] for a side above [`MAX_IMAGE_SIDE`] or
/// more than [`MAX_REFLECTIONS`] reflections.
pub fn render(
    scene: &Scene,
    camera: &Camera,
    options: &RenderOptions,
    progress: &(dyn Fn(Progress) -> bool + Sync),
) -> Result<Image> {
    check_render(camera, options)?;
    let (w, h) = (camera.width, camera.height);
    let side = options.tile.min(w.max(h));
    let tiles: Vec<(usize, usize)> = (0..h.div_ceil(side))
        .flat_map(|ty| (0..w.div_ceil(side)).map(move |tx| (tx * side, ty * side)))
        .collect();
    let total = tiles.len();
    let cancelled = AtomicBool::new(false);
    let done = AtomicUsize::new(0);
    let shade_tile = |&(x0, y0): &(usize, usize)| -> Result<Option<Vec<Pixel>>> {
        if cancelled.load(Ordering::Relaxed) {
            return Ok(None);
        }
        let px = render_tile(scene, camera, options, [x0, y0, side, side])?;
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        if !progress(Progress {
            done: n,
            tiles: total,
        }) {
            cancelled.store(true, Ordering::Relaxed);
        }
        Ok(Some(px))
    };
    #[cfg(feature = "parallel")]
    let results: Vec<_> = {
        use rayon::prelude::*;
        tiles.par_iter().map(shade_tile).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let results: Vec<_> = tiles.iter().map(shade_tile).collect();
    let mut img = Image {
        width: w,
        height: h,
        rgb: alloc::vec![scene.background; w * h],
        surface: alloc::vec![None; w * h],
        complete: true,
    };
    for r in results {
        match r? {
            Some(px) => {
                for (i, c, s) in px {
                    img.rgb[i] = c;
                    img.surface[i] = s;
                }
            }
            None => img.complete = false,
        }
    }
    Ok(img)
}

/// The pixels of the rectangle `[x0, y0, width, height]` of the image
/// (clipped to it): each pixel's index in the image, its linear colour
/// and the surface its primary ray hits. For a caller that spreads a
/// render over frames ([`render`] is made of these).
///
/// # Errors
/// As [`render`].
pub fn render_tile(
    scene: &Scene,
    camera: &Camera,
    options: &RenderOptions,
    [x0, y0, tw, th]: [usize; 4],
) -> Result<Vec<(usize, DVec3, Option<u32>)>> {
    check_render(camera, options)?;
    let (w, h) = (camera.width, camera.height);
    let size = scene
        .bounds()
        .map_or(1.0, |b| (b.max - b.min).length().max(1e-300));
    let (x1, y1) = (x0.saturating_add(tw).min(w), y0.saturating_add(th).min(h));
    let mut px = Vec::with_capacity(x1.saturating_sub(x0) * y1.saturating_sub(y0));
    for y in y0..y1 {
        for x in x0..x1 {
            let ray = camera.ray(x as f64 + 0.5, y as f64 + 0.5)?;
            let (c, s) = trace_pixel(scene, &ray, options, size, 0)?;
            px.push((y * w + x, c, s));
        }
    }
    Ok(px)
}

/// The colour seen along `ray` and the surface it hits first.
fn trace_pixel(
    scene: &Scene,
    ray: &Ray,
    o: &RenderOptions,
    size: f64,
    depth: usize,
) -> Result<(DVec3, Option<u32>)> {
    // secondary rays start a little off the surface they leave
    let t_min = if depth == 0 { 0.0 } else { 1e-9 };
    let Some(hit) = scene.nearest(ray, t_min)? else {
        return Ok((scene.background, None));
    };
    let m = hit.material;
    let dir = ray.direction().normalize();
    let mut n = hit.hit.normal;
    if n == DVec3::ZERO {
        n = -dir;
    }
    if n.dot(dir) > 0.0 {
        n = -n;
    }
    let p = hit.hit.point;
    let lift = p + n * (1e-7 * size);
    let mut c = m.color * scene.ambient;
    for light in &scene.lights {
        let (to, dist, intensity) = match *light {
            Light::Point {
                position,
                intensity,
            } => {
                let d = position - p;
                (d.normalize_or_zero(), d.length(), intensity)
            }
            Light::Directional {
                direction,
                intensity,
            } => (-direction.normalize_or_zero(), f64::INFINITY, intensity),
        };
        let lambert = n.dot(to);
        if lambert <= 0.0 || to == DVec3::ZERO {
            continue;
        }
        if o.shadows {
            let shadow = Ray::new(lift, to)?;
            if scene.occluded(&shadow, 0.0, dist)? {
                continue;
            }
        }
        let half = (to - dir).normalize_or_zero();
        let spec = crate::math::powf(n.dot(half).max(0.0), m.shininess);
        c += intensity * (m.color * lambert + DVec3::splat(m.specular * spec));
    }
    if m.mirror > 0.0 && depth < o.reflections {
        let r = dir - n * (2.0 * dir.dot(n));
        let (mirror, _) = trace_pixel(scene, &Ray::new(lift, r)?, o, size, depth + 1)?;
        c = c * (1.0 - m.mirror) + mirror * m.mirror;
    }
    Ok((c, Some(hit.surface as u32)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raytrace::Material;
    use crate::surface::BezierPatch;

    fn square(z: f64, half: f64) -> BezierPatch<DVec3> {
        BezierPatch::new(alloc::vec![
            alloc::vec![DVec3::new(-half, -half, z), DVec3::new(-half, half, z)],
            alloc::vec![DVec3::new(half, -half, z), DVec3::new(half, half, z)],
        ])
        .unwrap()
    }

    fn camera(n: usize) -> Camera {
        Camera::new(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 50.0, n, n).unwrap()
    }

    #[test]
    fn shadows_and_mirrors() {
        // a floor, a small square above it, a light straight above
        let mut s = Scene::new();
        s.add_bezier(&square(0.0, 2.0), Material::default())
            .unwrap();
        s.add_bezier(&square(1.0, 0.3), Material::default())
            .unwrap();
        s.lights.push(Light::Point {
            position: DVec3::new(0.0, 0.0, 4.0),
            intensity: DVec3::ONE,
        });
        s.build();
        // looking from the side so that the floor under the square shows
        let cam = Camera::new(
            DVec3::new(0.0, -4.0, 3.0),
            DVec3::ZERO,
            DVec3::Z,
            50.0,
            41,
            41,
        )
        .unwrap();
        let shadowed = |o: &RenderOptions| render(&s, &cam, o, &|_| true).unwrap();
        let lit = shadowed(&RenderOptions {
            shadows: false,
            ..RenderOptions::default()
        });
        let dark = shadowed(&RenderOptions::default());
        // the floor point under the square: darker with shadows
        let under = cam_pixel(&cam, DVec3::new(0.0, 0.0, 0.0));
        assert_eq!(
            dark.surface[under],
            Some(0),
            "the floor shows under the square"
        );
        assert!(
            dark.rgb[under].x < 0.5 * lit.rgb[under].x,
            "{} {}",
            dark.rgb[under],
            lit.rgb[under]
        );
        // a mirror floor shows the red square above it
        let mut m = Scene::new();
        m.add_bezier(
            &square(0.0, 2.0),
            Material {
                mirror: 0.9,
                ..Material::default()
            },
        )
        .unwrap();
        let red = Material {
            color: DVec3::new(1.0, 0.0, 0.0),
            ..Material::default()
        };
        m.add_bezier(&square(1.0, 0.8), red).unwrap();
        m.lights.push(Light::Directional {
            direction: DVec3::new(0.0, 0.0, -1.0),
            intensity: DVec3::ONE,
        });
        // the square's unlit underside shows its colour by the ambient light
        m.ambient = 1.0;
        m.build();
        // seen from under the square, the floor at y = −1.8 reflects the
        // ray up to the underside at y = 0.6
        let cam = Camera::new(
            DVec3::new(0.0, -3.0, 0.5),
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::Z,
            40.0,
            31,
            31,
        )
        .unwrap();
        let img = render(&m, &cam, &RenderOptions::default(), &|_| true).unwrap();
        let floor = cam_pixel(&cam, DVec3::new(0.0, -1.8, 0.0));
        assert_eq!(img.surface[floor], Some(0));
        let c = img.rgb[floor];
        assert!(c.x > 3.0 * c.y, "the mirror shows red: {c}");
    }

    /// The pixel that shows `p`.
    fn cam_pixel(cam: &Camera, p: DVec3) -> usize {
        let (mut best, mut at) = (f64::INFINITY, 0);
        for y in 0..cam.height {
            for x in 0..cam.width {
                let r = cam.ray(x as f64 + 0.5, y as f64 + 0.5).unwrap();
                let d = (p - r.at(r.param_of(p))).length();
                if d < best {
                    (best, at) = (d, y * cam.width + x);
                }
            }
        }
        at
    }

    #[test]
    fn progress_cancel_and_empty_scenes() {
        let mut s = Scene::new();
        s.add_bezier(&square(0.0, 1.0), Material::default())
            .unwrap();
        s.build();
        let cam = camera(64);
        let o = RenderOptions {
            tile: 16,
            ..RenderOptions::default()
        };
        let seen = AtomicUsize::new(0);
        let img = render(&s, &cam, &o, &|p| {
            assert_eq!(p.tiles, 16);
            seen.fetch_add(1, Ordering::Relaxed);
            true
        })
        .unwrap();
        assert!(img.complete && seen.load(Ordering::Relaxed) == 16);
        assert!(img.surface.iter().any(|x| x.is_some()));
        assert_eq!(img.to_srgb8().len(), 3 * 64 * 64);
        // cancelled after the first tile: incomplete, the rest background
        let img = render(&s, &cam, &o, &|_| false).unwrap();
        assert!(!img.complete);
        let rendered = img.surface.iter().filter(|x| x.is_some()).count();
        assert!(rendered < 64 * 64 / 4, "{rendered}");
        // nothing to see: the background everywhere
        let mut empty = Scene::new();
        empty.build();
        let img = render(&empty, &cam, &o, &|_| true).unwrap();
        assert!(img.complete && img.rgb.iter().all(|c| *c == empty.background));
        // a camera on the surface sees it at t = 0
        let on = Camera::new(
            DVec3::ZERO,
            DVec3::new(0.0, 0.0, -1.0),
            DVec3::Y,
            60.0,
            8,
            8,
        )
        .unwrap();
        assert!(render(&s, &on, &o, &|_| true).is_ok());
    }

    #[test]
    fn bad_cameras_are_refused() {
        let z = DVec3::ZERO;
        assert!(matches!(
            Camera::new(z, z, DVec3::Y, 60.0, 8, 8),
            Err(Error::Degenerate { .. })
        ));
        assert!(matches!(
            Camera::new(z, DVec3::Y, DVec3::Y, 60.0, 8, 8),
            Err(Error::Degenerate { .. })
        ));
        assert!(matches!(
            Camera::new(z, DVec3::X, DVec3::Y, 180.0, 8, 8),
            Err(Error::ParameterOutOfRange { .. })
        ));
        assert!(matches!(
            Camera::new(z, DVec3::X, DVec3::Y, 60.0, 0, 8),
            Err(Error::TooShort { .. })
        ));
        assert!(matches!(
            Camera::new(z, DVec3::X, DVec3::Y, 60.0, 1 << 20, 8),
            Err(Error::TooLarge { .. })
        ));
        assert!(matches!(
            Camera::new(DVec3::NAN, DVec3::X, DVec3::Y, 60.0, 8, 8),
            Err(Error::NonFinite { .. })
        ));
        let c = Camera::new(z, DVec3::X, DVec3::Z, 60.0, 8, 8).unwrap();
        assert!(c.ray(f64::NAN, 0.0).is_err());
        assert_eq!(c.eye(), z);
    }
}
