//! Ray tracing: ray–patch tests against a bicubic Bézier patch, and the
//! Utah teapot's primary rays at 1024 × 1024.

use std::hint::black_box;

use casteljau::glam::DVec3;
use casteljau::raytrace::{Camera, Material, Ray, RayIntersect, RenderOptions, Scene, render};
use casteljau::surface::BezierPatch;
use casteljau::surface::model::PatchModel;

use serde_json::json;

use crate::{best_of, peer};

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

/// The teapot's primary rays at 1024 × 1024 against the exact patches
/// (ours) and against tessellations of them by Embree (embreex): the rays
/// per second, each tessellation's time and memory, and how far each
/// hit is from the exact surface along the ray.
pub fn embree(python: &std::path::Path) -> Result<(), String> {
    let teapot = PatchModel::utah_teapot().map_err(|e| e.to_string())?;
    let mut scene = Scene::new();
    for p in teapot.patches() {
        scene
            .add_bezier(p, Material::default())
            .map_err(|e| e.to_string())?;
    }
    scene.build();
    let n = 1024;
    let cam = Camera::new(
        DVec3::new(5.0, -8.4, 5.2),
        DVec3::new(0.4, 0.0, 1.2),
        DVec3::Z,
        38.0,
        n,
        n,
    )
    .map_err(|e| e.to_string())?;
    let rays: Vec<Ray> = (0..n * n)
        .map(|i| cam.ray((i % n) as f64 + 0.5, (i / n) as f64 + 0.5))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let o = RenderOptions {
        shadows: false,
        reflections: 0,
        tile: 32,
    };
    let ours = best_of(1, || {
        black_box(render(&scene, &cam, &o, &|_| true).ok());
    });
    // the exact hits of every 16th pixel, for the accuracy
    let sample: Vec<(usize, f64)> = (0..n * n)
        .step_by(16)
        .filter_map(|i| Some((i, scene.nearest(&rays[i], 0.0).ok()??.hit.t)))
        .collect();
    println!(
        "raytrace_teapot_embree ours (Bézier clipping on the 32 patches) {:.2e} rays/s, {} hits sampled",
        (n * n) as f64 / ours,
        sample.len()
    );
    let ray_data: Vec<f64> = rays
        .iter()
        .flat_map(|r| {
            r.origin()
                .to_array()
                .into_iter()
                .chain(r.direction().to_array())
        })
        .collect();
    let rays_file = peer::write_params("teapot_rays", &ray_data)?;
    for tol in [1e-3, 1e-4] {
        let start = std::time::Instant::now();
        let m = teapot.tessellate(tol).map_err(|e| e.to_string())?;
        let tess = start.elapsed().as_secs_f64();
        let mut data: Vec<f64> = m.positions.iter().flat_map(|p| p.to_array()).collect();
        data.extend(m.triangles.iter().flatten().map(|v| f64::from(*v)));
        let mesh_file = peer::write_params("teapot_mesh", &data)?;
        let out_file = rays_file.with_file_name("teapot_t.f64");
        let answer = peer::call(
            python,
            "embree_peer.py",
            &json!({"task": "trace", "mesh_file": mesh_file, "vertices": m.positions.len(),
                    "faces": m.triangles.len(), "rays_file": rays_file, "rays": n * n,
                    "out_file": out_file, "repeats": 3}),
        )?;
        let theirs = answer["best_seconds"].as_f64().ok_or("no peer timing")?;
        let build = answer["build_seconds"].as_f64().unwrap_or(f64::NAN);
        let bytes = std::fs::read(&out_file).map_err(|e| e.to_string())?;
        let t: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
            .collect();
        // how far Embree's hit is from the exact one, along the (unit
        // length scaled) ray
        let mut errs: Vec<f64> = sample
            .iter()
            .filter(|(i, _)| t.get(*i).is_some_and(|x| x.is_finite()))
            .map(|(i, exact)| (t[*i] - exact).abs() * rays[*i].direction().length())
            .collect();
        errs.sort_by(f64::total_cmp);
        let missed = sample
            .iter()
            .filter(|(i, _)| !t.get(*i).is_some_and(|x| x.is_finite()))
            .count();
        let memory = 12 * m.positions.len() + 12 * m.triangles.len();
        println!(
            "raytrace_teapot_embree tessellated to {tol:e}: {} triangles in {:.0} ms, {:.1} MB in single precision; Embree build {:.0} ms, {:.2e} rays/s ({:.1} times ours); its hits off the exact surface by median {:.1e}, max {:.1e}; {missed} sampled exact hits it misses",
            m.triangles.len(),
            tess * 1e3,
            memory as f64 / 1e6,
            build * 1e3,
            (n * n) as f64 / theirs,
            ours / theirs,
            errs.get(errs.len() / 2).copied().unwrap_or(f64::NAN),
            errs.last().copied().unwrap_or(f64::NAN),
        );
    }
    println!(
        "raytrace_teapot_embree ours are on the exact surface to the clipping accuracy ({:.0e})",
        scene.accuracy()
    );
    Ok(())
}
