//! The mesh measures: parametrization of a 100,000-vertex disc beside
//! libigl's `harmonic`, half-edge construction from a million triangles,
//! and reading a million-triangle OBJ beside tobj's own load.

use std::hint::black_box;
use std::time::Instant;

use casteljau::glam::{DVec2, DVec3};
use casteljau::mesh::param::{BorderMap, Solver, Weights, parametrize_with};
use casteljau::mesh::{HalfEdgeMesh, IndexedMesh, VertexId, io, shapes};
use serde_json::json;

use crate::peer;

/// The best of `runs` timings of `f` in seconds, and its last result.
fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..runs {
        let start = Instant::now();
        let r = black_box(f());
        best = best.min(start.elapsed().as_secs_f64());
        out = Some(r);
    }
    (best, out.expect("one run at least"))
}

/// A disc of about 100,000 vertices, lifted into a bump.
fn big_disc() -> IndexedMesh {
    let flat = shapes::disc(158, 633).unwrap();
    let lifted: Vec<DVec3> = flat
        .positions()
        .iter()
        .map(|p| *p + DVec3::Z * (0.5 * (-3.0 * p.length_squared()).exp()))
        .collect();
    IndexedMesh::new(lifted, flat.triangles().to_vec()).expect("a valid disc")
}

/// Parametrization of the disc: ours (harmonic and Tutte, the direct
/// solver) beside libigl's `harmonic` on the same border map.
pub fn param_disc(python: &std::path::Path) -> Result<(), String> {
    let m = big_disc();
    let h = HalfEdgeMesh::new(&m).map_err(|e| e.to_string())?;
    let mut data: Vec<f64> = m.positions().iter().flat_map(|p| p.to_array()).collect();
    data.extend(m.triangles().iter().flatten().map(|v| f64::from(*v)));
    let file = peer::write_params("mesh_param_disc", &data)?;
    let answer = peer::call(
        python,
        "igl_peer.py",
        &json!({"task": "harmonic", "params_file": file, "vertices": m.positions().len(),
                "faces": m.triangles().len(), "count": m.positions().len(), "repeats": 3}),
    )?;
    let peer_s = answer["best_seconds"].as_f64().ok_or("no peer timing")?;
    let (vs, uvs) = answer["border"]
        .as_array()
        .zip(answer["border_uv"].as_array())
        .ok_or("no border from the peer")?;
    let border: Vec<(VertexId, DVec2)> = vs
        .iter()
        .zip(uvs)
        .map(|(v, uv)| {
            let v = v.as_u64().unwrap_or(0) as u32;
            let uv = DVec2::new(uv[0].as_f64().unwrap_or(0.0), uv[1].as_f64().unwrap_or(0.0));
            (VertexId(v), uv)
        })
        .collect();
    let fixed = BorderMap::Fixed(border);
    for (name, w) in [("harmonic", Weights::Harmonic), ("tutte", Weights::Uniform)] {
        let (s, p) = best_of(3, || parametrize_with(&h, &fixed, w, Solver::Direct));
        let p = p.map_err(|e| e.to_string())?;
        let line = format!(
            "mesh_param_disc_{}_{name} {:.3} s ({} vertices)",
            m.positions().len(),
            s,
            m.positions().len()
        );
        if w == Weights::Harmonic {
            let ours_sum: f64 = p.uv.iter().flat_map(|q| [q.x, q.y]).sum();
            let theirs = answer["checksum"].as_f64().unwrap_or(f64::NAN);
            let agree = (ours_sum - theirs).abs() <= 1e-9 * theirs.abs().max(1.0);
            println!(
                "{line}; libigl harmonic {peer_s:.3} s; ratio={:.2}{}",
                peer_s / s,
                if agree { "" } else { " (RESULTS DIFFER)" }
            );
        } else {
            println!("{line}; {} flipped", p.flipped.len());
        }
    }
    Ok(())
}

/// Half-edge construction from an indexed set of a million triangles.
pub fn halfedge_build() {
    let m = shapes::torus(1000, 500, 3.0, 1.0).unwrap();
    let (s, h) = best_of(5, || HalfEdgeMesh::new(&m).expect("a valid torus"));
    println!(
        "mesh_halfedge_build_1000000 {:.1} ms, {:.1} M triangles/s ({} edges)",
        s * 1e3,
        m.triangles().len() as f64 / s / 1e6,
        h.edge_count()
    );
}

/// Reading a million-triangle OBJ into the half-edge mesh, beside tobj's
/// own load of the same text.
pub fn obj_read() {
    let m = shapes::torus(1000, 500, 3.0, 1.0).unwrap();
    let text = io::write_obj(&m);
    let (ours, h) = best_of(3, || {
        let f = io::read_obj(text.as_bytes()).expect("a valid file");
        HalfEdgeMesh::new(&f.mesh).expect("a valid torus")
    });
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let (theirs, _) = best_of(3, || {
        let mut r = text.as_bytes();
        tobj::load_obj_buf(&mut r, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
            .expect("a valid file")
    });
    println!(
        "mesh_obj_read_1000000 {:.0} ms into the half-edge mesh ({} faces); tobj's load alone {:.0} ms; {:.1} MB of text",
        ours * 1e3,
        h.face_count(),
        theirs * 1e3,
        text.len() as f64 / 1e6
    );
}

/// One step of Loop subdivision of a million-face torus, ours beside
/// libigl's `loop`.
pub fn loop_step(python: &std::path::Path) -> Result<(), String> {
    use casteljau::mesh::subdiv::{LoopBeta, loop_subdivide};
    let m = shapes::torus(1000, 500, 3.0, 1.0).unwrap();
    let h = HalfEdgeMesh::new(&m).map_err(|e| e.to_string())?;
    let (ours, fine) = best_of(3, || loop_subdivide(&h, 1, LoopBeta::Warren));
    let fine = fine.map_err(|e| e.to_string())?;
    let mut data: Vec<f64> = m.positions().iter().flat_map(|p| p.to_array()).collect();
    data.extend(m.triangles().iter().flatten().map(|v| f64::from(*v)));
    let file = peer::write_params("mesh_loop_step", &data)?;
    let answer = peer::call(
        python,
        "igl_peer.py",
        &json!({"task": "loop", "params_file": file, "vertices": m.positions().len(),
                "faces": m.triangles().len(), "count": m.triangles().len(), "repeats": 3}),
    )?;
    let theirs = answer["best_seconds"].as_f64().ok_or("no peer timing")?;
    let sum: f64 = fine.positions().iter().flat_map(|p| p.to_array()).sum();
    let want = answer["checksum"].as_f64().unwrap_or(f64::NAN);
    let agree = (sum - want).abs() <= 1e-9 * want.abs().max(1.0);
    println!(
        "mesh_loop_step_1000000 {:.0} ms, {:.1} M input faces/s; libigl loop {:.0} ms; ratio={:.2}{}",
        ours * 1e3,
        m.triangles().len() as f64 / ours / 1e6,
        theirs * 1e3,
        theirs / ours,
        if agree { "" } else { " (RESULTS DIFFER)" }
    );
    Ok(())
}

/// Three levels of the butterfly on a 100,000-face torus (every vertex of
/// valence 6, where Zorin's modified rule is pymeshlab's eight-point
/// one), ours beside pymeshlab's, with the memory of each level.
pub fn butterfly_levels(python: &std::path::Path) -> Result<(), String> {
    use casteljau::mesh::subdiv::{Options, Scheme, subdivide};
    let m = shapes::torus(250, 200, 3.0, 1.0).unwrap();
    let h = HalfEdgeMesh::new(&m).map_err(|e| e.to_string())?;
    let mut memory = Vec::new();
    let mut cur = h.clone();
    for _ in 0..3 {
        let o = Options {
            scheme: Scheme::BUTTERFLY,
            levels: 1,
            ..Options::default()
        };
        cur = subdivide(&cur, None, &o).map_err(|e| e.to_string())?.mesh;
        // positions and out per vertex; to, next, twin per half-edge
        memory.push((
            cur.face_count(),
            28 * cur.vertex_count() + 12 * cur.halfedge_count(),
        ));
    }
    let o = Options {
        scheme: Scheme::BUTTERFLY,
        levels: 3,
        ..Options::default()
    };
    let (ours, fine) = best_of(3, || subdivide(&h, None, &o));
    let fine = fine.map_err(|e| e.to_string())?.mesh;
    let mut data: Vec<f64> = m.positions().iter().flat_map(|p| p.to_array()).collect();
    data.extend(m.triangles().iter().flatten().map(|v| f64::from(*v)));
    let file = peer::write_params("mesh_butterfly", &data)?;
    let answer = peer::call(
        python,
        "meshlab_peer.py",
        &json!({"task": "butterfly", "params_file": file, "vertices": m.positions().len(),
                "faces": m.triangles().len(), "levels": 3, "repeats": 3}),
    )?;
    let theirs = answer["best_seconds"].as_f64().ok_or("no peer timing")?;
    // the torus is centred: compare the sum against the size of its terms
    let sum: f64 = fine.positions().iter().flat_map(|p| p.to_array()).sum();
    let size: f64 = fine.positions().iter().map(|p| p.abs().element_sum()).sum();
    let want = answer["checksum"].as_f64().unwrap_or(f64::NAN);
    let agree = (sum - want).abs() <= 1e-12 * size
        && answer["faces_out"].as_u64() == Some(fine.face_count() as u64);
    let levels: Vec<String> = memory
        .iter()
        .map(|(f, b)| format!("{f} faces {:.1} MB", *b as f64 / 1e6))
        .collect();
    println!(
        "mesh_butterfly_3_levels_100000 {:.0} ms; pymeshlab {:.0} ms; ratio={:.2}; levels: {}{}",
        ours * 1e3,
        theirs * 1e3,
        theirs / ours,
        levels.join(", "),
        if agree { "" } else { " (RESULTS DIFFER)" }
    );
    Ok(())
}
