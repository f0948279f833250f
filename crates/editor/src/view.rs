//! The mapping between scene coordinates and screen points of the 2D
//! canvas: a uniform scale with the y axis up, panned and zoomed.

use casteljau::glam::DVec2;
use egui::{Pos2, Rect, Vec2};

/// Pan and zoom of the canvas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The scene point at the centre of the canvas.
    pub center: DVec2,
    /// Screen points per scene unit.
    pub scale: f64,
}

impl Default for View {
    fn default() -> Self {
        View {
            center: DVec2::new(0.5, -0.6),
            scale: 34.0,
        }
    }
}

impl View {
    /// The view that shows every point of `points` inside `rect`, their box
    /// centred and filling 80% of it.
    pub fn fit(points: &[DVec2], rect: Rect) -> Self {
        let (lo, hi) = points.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let size = (hi - lo).max(DVec2::splat(1e-9));
        let scale = (f64::from(rect.width()) / size.x).min(f64::from(rect.height()) / size.y) * 0.8;
        View {
            center: (lo + hi) * 0.5,
            scale,
        }
    }

    /// The screen point of scene point `p` on a canvas `rect`.
    pub fn to_screen(&self, rect: Rect, p: DVec2) -> Pos2 {
        let c = rect.center();
        Pos2::new(
            c.x + ((p.x - self.center.x) * self.scale) as f32,
            c.y - ((p.y - self.center.y) * self.scale) as f32,
        )
    }

    /// The scene point under screen point `s`.
    pub fn to_scene(&self, rect: Rect, s: Pos2) -> DVec2 {
        let c = rect.center();
        DVec2::new(
            self.center.x + (s.x - c.x) as f64 / self.scale,
            self.center.y - (s.y - c.y) as f64 / self.scale,
        )
    }

    /// Pans by a screen displacement.
    pub fn pan(&mut self, delta: Vec2) {
        self.center.x -= delta.x as f64 / self.scale;
        self.center.y += delta.y as f64 / self.scale;
    }

    /// Zooms by `factor` keeping the scene point under `at` fixed.
    pub fn zoom(&mut self, rect: Rect, at: Pos2, factor: f64) {
        let before = self.to_scene(rect, at);
        self.scale = (self.scale * factor).clamp(1e-3, 1e6);
        let after = self.to_scene(rect, at);
        self.center += before - after;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_zoom_about_a_point() {
        let rect = Rect::from_min_size(Pos2::new(10.0, 20.0), Vec2::new(400.0, 300.0));
        let mut v = View::default();
        let p = DVec2::new(1.25, -3.5);
        let s = v.to_screen(rect, p);
        assert!((v.to_scene(rect, s) - p).length() < 1e-5);
        let at = Pos2::new(100.0, 50.0);
        let fixed = v.to_scene(rect, at);
        v.zoom(rect, at, 2.0);
        assert!((v.to_scene(rect, at) - fixed).length() < 1e-9);
        v.pan(Vec2::new(v.scale as f32 * 0.5, 0.0));
        assert!((v.to_scene(rect, at) - fixed - DVec2::new(-0.5, 0.0)).length() < 1e-6);
    }

    #[test]
    fn a_fitted_view_shows_every_point_with_y_up() {
        let pts = [
            DVec2::new(10.0, 2.0),
            DVec2::new(14.0, 3.0),
            DVec2::new(12.0, 6.0),
        ];
        let rect = Rect::from_min_size(Pos2::new(100.0, 50.0), Vec2::new(300.0, 200.0));
        let v = View::fit(&pts, rect);
        for p in pts {
            let s = v.to_screen(rect, p);
            assert!(rect.shrink(10.0).contains(s), "{s:?}");
            assert!((v.to_scene(rect, s) - p).length() < 1e-4);
        }
        assert!(v.to_screen(rect, pts[2]).y < v.to_screen(rect, pts[0]).y);
        // the taller side fills 80% of the height
        assert!((v.scale * 4.0 - 160.0).abs() < 1e-9);
    }
}
