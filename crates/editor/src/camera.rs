//! The orbit camera of the 3D view: a target point looked at from a
//! distance along a direction given by yaw and pitch, with a perspective
//! projection. Screen mapping, pointer rays and dragging in the view plane
//! are here, apart from any rendering, so the GPU pipeline and the picking
//! code agree on one matrix.

use casteljau::glam::{DMat4, DVec3, DVec4};
use egui::{Pos2, Rect, Vec2};

/// An orbit camera (z is up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at.
    pub target: DVec3,
    /// Rotation about the z axis, radians.
    pub yaw: f64,
    /// Elevation above the xy plane, radians, in `(-π/2, π/2)`.
    pub pitch: f64,
    /// Distance from the target.
    pub distance: f64,
    /// Vertical field of view, radians.
    pub fov_y: f64,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        OrbitCamera {
            target: DVec3::new(3.0, -3.0, 1.2),
            yaw: -1.1,
            pitch: 0.5,
            distance: 17.0,
            fov_y: 0.8,
        }
    }
}

const PITCH_LIMIT: f64 = 1.5;

impl OrbitCamera {
    /// The camera position.
    pub fn eye(&self) -> DVec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + self.distance * DVec3::new(cp * cy, cp * sy, sp)
    }

    /// The unit direction the camera looks along.
    pub fn forward(&self) -> DVec3 {
        (self.target - self.eye()).normalize()
    }

    /// The view matrix (world to camera).
    pub fn view(&self) -> DMat4 {
        let eye = self.eye();
        let f = (self.target - eye).normalize();
        let s = f.cross(DVec3::Z).normalize();
        let u = s.cross(f);
        DMat4::from_cols(
            DVec4::new(s.x, u.x, -f.x, 0.0),
            DVec4::new(s.y, u.y, -f.y, 0.0),
            DVec4::new(s.z, u.z, -f.z, 0.0),
            DVec4::new(-s.dot(eye), -u.dot(eye), f.dot(eye), 1.0),
        )
    }

    /// The projection matrix for a viewport of `aspect` = width / height,
    /// with wgpu's depth range `[0, 1]`.
    pub fn projection(&self, aspect: f64) -> DMat4 {
        let near = (self.distance * 0.01).max(1e-4);
        let far = self.distance * 100.0 + 100.0;
        let h = 1.0 / (self.fov_y * 0.5).tan();
        let r = far / (near - far);
        DMat4::from_cols(
            DVec4::new(h / aspect.max(1e-6), 0.0, 0.0, 0.0),
            DVec4::new(0.0, h, 0.0, 0.0),
            DVec4::new(0.0, 0.0, r, -1.0),
            DVec4::new(0.0, 0.0, r * near, 0.0),
        )
    }

    /// Projection times view for a viewport `rect`.
    pub fn view_projection(&self, rect: Rect) -> DMat4 {
        self.projection(f64::from(rect.width() / rect.height().max(1.0))) * self.view()
    }

    /// The screen point of `p` in `rect`, or `None` behind the camera.
    pub fn to_screen(&self, rect: Rect, p: DVec3) -> Option<Pos2> {
        self.projector(rect)(p)
    }

    /// [`OrbitCamera::to_screen`] for many points: the camera matrix is
    /// computed once.
    pub fn projector(&self, rect: Rect) -> impl Fn(DVec3) -> Option<Pos2> + use<> {
        let vp = self.view_projection(rect);
        move |p| {
            let c = vp * DVec4::new(p.x, p.y, p.z, 1.0);
            if c.w <= 1e-9 {
                return None;
            }
            let (x, y) = (c.x / c.w, c.y / c.w);
            Some(Pos2::new(
                rect.center().x + (x * f64::from(rect.width()) * 0.5) as f32,
                rect.center().y - (y * f64::from(rect.height()) * 0.5) as f32,
            ))
        }
    }

    /// The pointer ray through screen point `s`: origin and unit direction.
    pub fn ray(&self, rect: Rect, s: Pos2) -> (DVec3, DVec3) {
        let x = f64::from((s.x - rect.center().x) / (rect.width() * 0.5));
        let y = f64::from(-(s.y - rect.center().y) / (rect.height() * 0.5));
        let inv = self.view_projection(rect).inverse();
        let near = inv * DVec4::new(x, y, 0.0, 1.0);
        let far = inv * DVec4::new(x, y, 1.0, 1.0);
        let (a, b) = (near.truncate() / near.w, far.truncate() / far.w);
        (a, (b - a).normalize())
    }

    /// Where the pointer at `s` meets the plane through `p` facing the
    /// camera: dragging a point there keeps its depth.
    pub fn drag_in_view_plane(&self, rect: Rect, p: DVec3, s: Pos2) -> Option<DVec3> {
        let n = self.forward();
        let (o, d) = self.ray(rect, s);
        let den = d.dot(n);
        if den.abs() < 1e-12 {
            return None;
        }
        let t = (p - o).dot(n) / den;
        let q = o + d * t;
        (t > 0.0 && q.is_finite()).then_some(q)
    }

    /// Orbits by a screen drag.
    pub fn orbit(&mut self, delta: Vec2) {
        self.yaw -= f64::from(delta.x) * 0.01;
        self.pitch = (self.pitch + f64::from(delta.y) * 0.01).clamp(-PITCH_LIMIT, PITCH_LIMIT);
    }

    /// Pans the target by a screen drag in a viewport of height `height`.
    pub fn pan(&mut self, delta: Vec2, height: f32) {
        let f = self.forward();
        let right = f.cross(DVec3::Z).normalize();
        let up = right.cross(f);
        let per_point = 2.0 * self.distance * (self.fov_y * 0.5).tan() / f64::from(height.max(1.0));
        self.target += (-right * f64::from(delta.x) + up * f64::from(delta.y)) * per_point;
    }

    /// Zooms by `factor` (> 1 moves closer).
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(1e-3, 1e5);
        }
    }

    /// Aims at the box `[lo, hi]` so that all of it shows in a viewport of
    /// `aspect` = width / height, with a margin: the box's bounding sphere
    /// fits the narrower of the two fields of view with 10% to spare.
    pub fn frame_box(&mut self, lo: DVec3, hi: DVec3, aspect: f64) {
        if lo.is_finite() && hi.is_finite() {
            self.target = (lo + hi) * 0.5;
            let r = ((hi - lo).length() * 0.5).max(1e-3);
            let half_y = self.fov_y * 0.5;
            let half_x = (half_y.tan() * aspect.max(1e-3)).atan();
            self.distance = r / half_y.min(half_x).sin() * 1.1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect() -> Rect {
        Rect::from_min_size(Pos2::new(100.0, 50.0), Vec2::new(400.0, 300.0))
    }

    #[test]
    fn the_target_projects_to_the_centre_and_rays_go_back_through_points() {
        let c = OrbitCamera::default();
        let s = c.to_screen(rect(), c.target).unwrap();
        assert!(s.distance(rect().center()) < 1e-3);
        let p = DVec3::new(4.0, -3.0, 2.5);
        let s = c.to_screen(rect(), p).unwrap();
        let (o, d) = c.ray(rect(), s);
        // the distance of p from the ray
        let v = p - o;
        assert!((v - d * v.dot(d)).length() < 1e-4);
    }

    #[test]
    fn dragging_in_the_view_plane_keeps_depth_and_follows_the_pointer() {
        let c = OrbitCamera::default();
        let p = DVec3::new(4.0, -3.0, 2.5);
        let s = c.to_screen(rect(), p).unwrap() + Vec2::new(30.0, -10.0);
        let q = c.drag_in_view_plane(rect(), p, s).unwrap();
        assert!((q - p).dot(c.forward()).abs() < 1e-9);
        assert!(c.to_screen(rect(), q).unwrap().distance(s) < 1e-3);
    }

    #[test]
    fn orbit_keeps_the_pitch_in_range_and_zoom_refuses_nonsense() {
        let mut c = OrbitCamera::default();
        c.orbit(Vec2::new(0.0, 1e6));
        assert!(c.pitch <= PITCH_LIMIT);
        let d = c.distance;
        c.zoom(f64::NAN);
        c.zoom(-2.0);
        assert_eq!(c.distance, d);
        c.frame_box(DVec3::ZERO, DVec3::ONE, 1.0);
        assert!((c.target - DVec3::splat(0.5)).length() < 1e-12);
    }

    #[test]
    fn a_framed_box_shows_whole_with_a_margin_in_narrow_and_wide_views() {
        for (w, h) in [(300.0, 700.0), (700.0, 300.0), (400.0, 400.0)] {
            let rect = Rect::from_min_size(Pos2::new(10.0, 20.0), Vec2::new(w, h));
            let mut c = OrbitCamera::default();
            let (lo, hi) = (DVec3::new(-3.0, -1.0, 0.0), DVec3::new(5.0, 2.0, 4.0));
            c.frame_box(lo, hi, f64::from(w / h));
            let inner = rect.shrink2(Vec2::new(w * 0.03, h * 0.03));
            for k in 0..8 {
                let p = DVec3::new(
                    if k & 1 == 0 { lo.x } else { hi.x },
                    if k & 2 == 0 { lo.y } else { hi.y },
                    if k & 4 == 0 { lo.z } else { hi.z },
                );
                let s = c.to_screen(rect, p).unwrap();
                assert!(
                    inner.contains(s),
                    "{w}x{h}: corner {k} at {s:?} outside {inner:?}"
                );
            }
        }
    }
}
