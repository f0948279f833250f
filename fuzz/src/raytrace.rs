//! Rays against patches by Bézier clipping, and scenes (lecture ch. 8):
//! every hit lies on the ray ahead of its origin, inside the patch's
//! domain, with a finite point and a unit normal (or none, zero, where
//! the surface has none).

use arbitrary::Arbitrary;
use casteljau::glam::DVec3;
use casteljau::raytrace::{Camera, Material, Ray, RayIntersect, RenderOptions, Scene, render_tile};
use casteljau::surface::ParamSurface;

use crate::surface::{Shape, bezier};
use crate::{Count, Num, P3, finite, ok};

#[derive(Debug, Arbitrary)]
pub struct Input {
    shape: Shape,
    rays: Vec<(P3, P3, Num)>,
    render: Option<(P3, P3, Count, Count, Count)>,
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    let Some(p) = bezier(&input.shape) else {
        return;
    };
    let (du, dv) = p.domain();
    for (o, d, acc) in input.rays.iter().take(4) {
        let Some(ray) = ok(Ray::new(o.get(), d.get())) else {
            continue;
        };
        let Some(hits) = ok(p.intersect_ray(&ray, acc.0)) else {
            continue;
        };
        for h in &hits {
            assert!(h.t.is_finite() && h.t >= 0.0, "hit behind the ray: {h:?}");
            assert!(
                du.contains(h.uv.x) && dv.contains(h.uv.y),
                "hit outside the domain: {h:?}"
            );
            finite("hit", &[h.point, h.normal]);
            // Unit, or zero where the surface has no normal (a collapsed patch).
            let n = h.normal.length();
            assert!(n == 0.0 || (n - 1.0).abs() < 1e-6, "normal {:?}", h.normal);
        }
    }
    if let Some((eye, target, w, hgt, reflections)) = &input.render {
        let mut scene = Scene::default();
        if ok(scene.add_bezier(&p, Material::default())).is_none() {
            return;
        }
        scene.build();
        let Some(cam) = ok(Camera::new(
            eye.get(),
            target.get(),
            DVec3::Y,
            50.0,
            w.0.min(64).max(1),
            hgt.0.min(64).max(1),
        )) else {
            return;
        };
        let o = RenderOptions {
            shadows: true,
            reflections: reflections.0,
            tile: 8,
        };
        if let Some(px) = ok(render_tile(&scene, &cam, &o, [0, 0, 8, 8])) {
            assert!(
                px.iter().all(|(_, c, _)| c.is_finite()),
                "a pixel is not finite"
            );
        }
    }
}
