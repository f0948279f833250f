//! Ray traces the Utah teapot (its 32 bicubic patches, by Bézier clipping,
//! lecture ch. 8) on a mirror-glossy floor under two lights with shadows,
//! and writes a PNG; a progress bar counts the tiles. With `--tessellated
//! TOL` it traces the teapot's tessellation to `TOL` instead, to compare.
//!
//! ```sh
//! cargo run --release -p casteljau --features parallel --example raytrace -- teapot.png --size 1024
//! ```

use casteljau::glam::DVec3;
use casteljau::raytrace::{Camera, Light, Material, RenderOptions, Scene, render};
use casteljau::surface::BezierPatch;
use casteljau::surface::model::PatchModel;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mut out = "teapot.png".to_string();
    let (mut size, mut tessellated) = (512usize, None::<f64>);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--size" => size = args.next().ok_or("--size needs a number")?.parse()?,
            "--tessellated" => {
                tessellated = Some(
                    args.next()
                        .ok_or("--tessellated needs a tolerance")?
                        .parse()?,
                )
            }
            _ => out = a,
        }
    }
    let teapot = PatchModel::utah_teapot()?;
    let china = Material {
        color: DVec3::new(0.72, 0.18, 0.12),
        specular: 0.6,
        shininess: 60.0,
        mirror: 0.0,
    };
    let mut scene = Scene::new();
    match tessellated {
        Some(tol) => {
            let m = teapot.tessellate(tol)?;
            scene.add_triangles(&m.positions, &m.normals, &m.triangles, china)?;
            eprintln!("{} triangles at {tol}", m.triangles.len());
        }
        None => {
            for p in teapot.patches() {
                scene.add_bezier(p, china)?;
            }
        }
    }
    let floor = BezierPatch::new(vec![
        vec![DVec3::new(-8.0, -8.0, 0.0), DVec3::new(-8.0, 8.0, 0.0)],
        vec![DVec3::new(8.0, -8.0, 0.0), DVec3::new(8.0, 8.0, 0.0)],
    ])?;
    scene.add_bezier(
        &floor,
        Material {
            color: DVec3::new(0.55, 0.57, 0.6),
            specular: 0.2,
            shininess: 20.0,
            mirror: 0.25,
        },
    )?;
    scene.lights.push(Light::Point {
        position: DVec3::new(-6.0, -8.0, 10.0),
        intensity: DVec3::splat(0.85),
    });
    scene.lights.push(Light::Directional {
        direction: DVec3::new(0.6, 0.3, -1.0),
        intensity: DVec3::splat(0.3),
    });
    scene.build();
    let camera = Camera::new(
        DVec3::new(5.0, -8.4, 5.2),
        DVec3::new(0.4, 0.0, 1.2),
        DVec3::Z,
        38.0,
        size,
        size,
    )?;
    let options = RenderOptions::default();
    let tiles = size.div_ceil(options.tile).pow(2) as u64;
    let bar = indicatif::ProgressBar::new(tiles);
    bar.set_style(indicatif::ProgressStyle::with_template(
        "{elapsed_precise} [{bar:40}] {pos}/{len} tiles",
    )?);
    let start = std::time::Instant::now();
    let img = render(&scene, &camera, &options, &|p| {
        bar.set_position(p.done as u64);
        true
    })?;
    bar.finish();
    let took = start.elapsed();
    let file = std::fs::File::create(&out)?;
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), size as u32, size as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()?.write_image_data(&img.to_srgb8())?;
    println!(
        "{size} × {size} in {:.2} s ({:.2e} primary rays/s), {} items; wrote {out}",
        took.as_secs_f64(),
        (size * size) as f64 / took.as_secs_f64(),
        scene.len()
    );
    Ok(())
}
