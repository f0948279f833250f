//! Tessellation of surfaces: uniform grids, adaptive grids to a tolerance,
//! and the meshes made from them (lecture §7; the OBJ text of a mesh).

use arbitrary::Arbitrary;
use casteljau::mesh::IndexedMesh;
use casteljau::surface::tessellate::{
    adaptive_grid, tessellate_adaptive, tessellate_grid, tessellate_on,
};

use crate::surface::{Shape, build};
use crate::{Count, Num, finite, nums, ok};

#[derive(Debug, Arbitrary)]
pub struct Input {
    shape: Shape,
    how: How,
}

#[derive(Debug, Arbitrary)]
enum How {
    Grid(Count, Count),
    On(Vec<Num>, Vec<Num>),
    Adaptive(Num),
    AdaptiveGrid(Num, Count),
}

/// Runs one input.
pub fn run(data: &[u8]) {
    let Some(input) = crate::read::<Input>(data) else {
        return;
    };
    let Some(s) = build(&input.shape) else { return };
    let mesh = match &input.how {
        How::Grid(nu, nv) => ok(tessellate_grid(s.as_ref(), nu.0, nv.0)),
        How::On(us, vs) => ok(tessellate_on(s.as_ref(), &nums(us), &nums(vs))),
        How::Adaptive(tol) => ok(tessellate_adaptive(s.as_ref(), tol.0)),
        How::AdaptiveGrid(tol, start) => {
            if let Some((us, vs)) = ok(adaptive_grid(s.as_ref(), tol.0, start.0)) {
                assert!(us.windows(2).all(|w| w[0] < w[1]) && vs.windows(2).all(|w| w[0] < w[1]));
            }
            None
        }
    };
    let Some(m) = mesh else { return };
    finite("tessellation positions", &m.positions);
    finite("tessellation texture coordinates", &m.uvs);
    let n = m.positions.len() as u32;
    assert!(
        m.triangles.iter().flatten().all(|&i| i < n),
        "a triangle index out of range"
    );
    assert!(m.normals.is_empty() || m.normals.len() == m.positions.len());
    if m.positions.len() < 1 << 16 {
        let _ = m.to_obj();
        ok(IndexedMesh::from_surface_mesh(&m));
    }
}
