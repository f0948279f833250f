//! Ray tracing: ray–patch tests against a bicubic Bézier patch, and the
//! Utah teapot's primary rays at 1024 × 1024.

use std::hint::black_box;

use casteljau::glam::DVec3;
use casteljau::raytrace::{Camera, Material, Ray, RayIntersect, RenderOptions, Scene, render};
use casteljau::surface::BezierPatch;
use casteljau::surface::model::PatchModel;

use crate::best_of;

/// Ray–patch tests per second on one thread: 100,000 rays at a bicubic
/// height field, half through a point of it, half beside it.
pub fn patch_tests() {
    let z = [
        0.3, -0.2, 0.5, 0.1, -0.4, 0.6, 0.0, 0.2, 0.3, -0.5, 0.4, -0.1, 0.2, 0.0, -0.3, 0.5,
    ];
    let p = BezierPatch::new(
        (0..4)
            .map(|i| {
                (0..4)
                    .map(|j| DVec3::new(i as f64 / 3.0, j as f64 / 3.0, z[4 * i + j]))
                    .collect()
            })
            .collect(),
    )
    .expect("a patch");
    let n = 100_000;
    let rays: Vec<Ray> = (0..n)
        .map(|k| {
            let (a, b) = ((k as f64 * 0.618_034) % 1.0, (k as f64 * 0.414_214) % 1.0);
            let target = if k % 2 == 0 {
                p.eval(a, b)
            } else {
                DVec3::new(a + 1.2, b, 0.0)
            };
            let dir = DVec3::new(0.3 * (a - 0.5), 0.2 * (b - 0.5), -1.0);
            Ray::new(target - dir * 3.0, dir).expect("a ray")
        })
        .collect();
    let mut hits = 0;
    let t = best_of(3, || {
        hits = 0;
        for r in &rays {
            hits += black_box(p.intersect_ray(r, 1e-9).map_or(0, |h| h.len()));
        }
    });
    println!(
        "raytrace_bicubic_patch_tests {:.2e} tests/s on one thread ({} hits of {n} rays)",
        n as f64 / t,
        hits
    );
}

/// The teapot's primary rays (no shadows or reflections) at 1024 × 1024.
pub fn teapot() {
    let mut scene = Scene::new();
    for p in PatchModel::utah_teapot().expect("the teapot").patches() {
        scene.add_bezier(p, Material::default()).expect("a patch");
    }
    scene.build();
    let cam = Camera::new(
        DVec3::new(5.0, -8.4, 5.2),
        DVec3::new(0.4, 0.0, 1.2),
        DVec3::Z,
        38.0,
        1024,
        1024,
    )
    .expect("a camera");
    let o = RenderOptions {
        shadows: false,
        reflections: 0,
        tile: 32,
    };
    let mut covered = 0;
    let t = best_of(1, || {
        let img = render(&scene, &cam, &o, &|_| true).expect("a render");
        covered = img.surface.iter().filter(|s| s.is_some()).count();
    });
    println!(
        "raytrace_teapot_1024 {t:.2} s for 1024 × 1024 primary rays on {} threads ({covered} pixels on the teapot)",
        std::thread::available_parallelism().map_or(1, usize::from)
    );
}
