//! The Utah teapot ray traced by Bézier clipping is watertight: its
//! silhouette mask equals the mask of a fine tessellation seen by the same
//! camera except on the silhouette itself, and no pixel misses between
//! neighbouring patches (no miss surrounded by hits). At 120 × 120 in
//! every run; `CASTELJAU_WATERTIGHT_SIZE=1024 cargo test --release -p
//! casteljau-tests --test raytrace_teapot` checks 1024 × 1024.

use casteljau::glam::DVec3;
use casteljau::raytrace::{Camera, Material, RenderOptions, Scene, render};
use casteljau::surface::model::PatchModel;

fn mask(scene: &Scene, camera: &Camera) -> Vec<bool> {
    let o = RenderOptions {
        shadows: false,
        reflections: 0,
        tile: 32,
    };
    render(scene, camera, &o, &|_| true)
        .unwrap()
        .surface
        .iter()
        .map(Option::is_some)
        .collect()
}

#[test]
fn the_teapot_has_no_cracks() {
    let teapot = PatchModel::utah_teapot().unwrap();
    let mut exact = Scene::new();
    for p in teapot.patches() {
        exact.add_bezier(p, Material::default()).unwrap();
    }
    exact.build();
    let m = teapot.tessellate(1e-3).unwrap();
    let mut fine = Scene::new();
    fine.add_triangles(&m.positions, &m.normals, &m.triangles, Material::default())
        .unwrap();
    fine.build();
    // 120 pixels a side in every run; CASTELJAU_WATERTIGHT_SIZE=1024 (in
    // release) for the full check
    let n: usize = std::env::var("CASTELJAU_WATERTIGHT_SIZE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(120);
    for eye in [
        DVec3::new(5.0, -8.4, 5.2),
        DVec3::new(-7.0, 3.0, 1.0),
        DVec3::new(0.5, 0.3, 9.0),
    ] {
        let cam = Camera::new(eye, DVec3::new(0.2, 0.0, 1.4), DVec3::Z, 40.0, n, n).unwrap();
        let (a, b) = (mask(&exact, &cam), mask(&fine, &cam));
        let at = |m: &[bool], x: i64, y: i64| {
            (0..n as i64).contains(&x)
                && (0..n as i64).contains(&y)
                && m[(y * n as i64 + x) as usize]
        };
        let mut differ = 0;
        for y in 0..n as i64 {
            for x in 0..n as i64 {
                let i = (y * n as i64 + x) as usize;
                // a miss amid hits: a crack
                let around = (-1..=1)
                    .flat_map(|dy| (-1..=1).map(move |dx| (dx, dy)))
                    .filter(|d| *d != (0, 0))
                    .all(|(dx, dy)| at(&a, x + dx, y + dy));
                assert!(a[i] || !around, "{eye}: a crack at pixel ({x}, {y})");
                if a[i] != b[i] {
                    differ += 1;
                    // only on the silhouette: the tessellation changes there
                    let edge = [(1, 0), (-1, 0), (0, 1), (0, -1)]
                        .iter()
                        .any(|(dx, dy)| at(&b, x + dx, y + dy) != b[i]);
                    assert!(edge, "{eye}: pixel ({x}, {y}) differs off the silhouette");
                }
            }
        }
        let hits = a.iter().filter(|h| **h).count();
        assert!(
            hits > n * n / 20,
            "{eye}: the teapot is in view ({hits} pixels)"
        );
        assert!(
            differ * 20 < hits,
            "{eye}: {differ} of {hits} pixels differ"
        );
    }
}
