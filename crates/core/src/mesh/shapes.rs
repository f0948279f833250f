//! Meshes of known topology, for tests, examples and the editor: the
//! lecture's tetrahedron (§10.1), an icosphere, a torus (genus 1), a disc,
//! an open cylinder (two borders), a Möbius strip (not orientable) and a
//! bow-tie (two triangles sharing only a vertex).

use alloc::collections::BTreeMap;
use alloc::vec;
use alloc::vec::Vec;
use core::f64::consts::TAU;
use glam::DVec3;

use super::indexed::IndexedMesh;
use crate::error::{Error, Result};
use crate::math::sin_cos;

/// The most vertices a torus, disc, cylinder or Möbius strip of this module
/// is built with (2^24): larger counts are refused with [`Error::TooLarge`]
/// before anything is allocated.
pub const MAX_SHAPE_VERTICES: usize = 1 << 24;

/// [`Error::TooLarge`] for a shape of `a · b` vertices past
/// [`MAX_SHAPE_VERTICES`].
fn check_size(what: &'static str, a: usize, b: usize) -> Result<()> {
    let count = a.saturating_mul(b);
    if count > MAX_SHAPE_VERTICES {
        return Err(Error::TooLarge {
            what,
            requested: count,
        });
    }
    Ok(())
}

fn cos(x: f64) -> f64 {
    sin_cos(x).1
}

fn sin(x: f64) -> f64 {
    sin_cos(x).0
}

fn mesh(p: Vec<DVec3>, t: Vec<[u32; 3]>) -> IndexedMesh {
    IndexedMesh::new(p, t).expect("finite points and indices in range")
}

/// The tetrahedron of lecture §10.1: `V = {(1,1,1), (−1,1,−1), (−1,−1,1),
/// (1,−1,−1)}`, `T = {(0,1,2), (0,2,3), (0,3,1), (3,2,1)}`, every face
/// counter-clockwise seen from outside.
pub fn tetrahedron() -> IndexedMesh {
    mesh(
        vec![
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(-1.0, 1.0, -1.0),
            DVec3::new(-1.0, -1.0, 1.0),
            DVec3::new(1.0, -1.0, -1.0),
        ],
        vec![[0, 1, 2], [0, 2, 3], [0, 3, 1], [3, 2, 1]],
    )
}

/// The unit icosahedron with every triangle split into four `levels`
/// times, the new vertices pushed onto the unit sphere: `10·4^L + 2`
/// vertices, `20·4^L` faces (at most 6 levels).
pub fn icosphere(levels: usize) -> IndexedMesh {
    let g = (1.0 + crate::math::sqrt(5.0)) / 2.0;
    let mut p: Vec<DVec3> = [
        (-1.0, g, 0.0),
        (1.0, g, 0.0),
        (-1.0, -g, 0.0),
        (1.0, -g, 0.0),
        (0.0, -1.0, g),
        (0.0, 1.0, g),
        (0.0, -1.0, -g),
        (0.0, 1.0, -g),
        (g, 0.0, -1.0),
        (g, 0.0, 1.0),
        (-g, 0.0, -1.0),
        (-g, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
    .collect();
    let mut t: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels.min(6) {
        let mut mid: BTreeMap<(u32, u32), u32> = BTreeMap::new();
        let mut m = |a: u32, b: u32, p: &mut Vec<DVec3>| -> u32 {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                p.push(((p[a as usize] + p[b as usize]) * 0.5).normalize());
                p.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(4 * t.len());
        for [a, b, c] in t {
            let (ab, bc, ca) = (m(a, b, &mut p), m(b, c, &mut p), m(c, a, &mut p));
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        t = next;
    }
    mesh(p, t)
}

/// A torus of radii `big > small > 0` about the z axis: `m ≥ 3` steps
/// round the axis, `n ≥ 3` round the tube (genus 1, no border).
///
/// ```
/// let t = casteljau::mesh::shapes::torus(16, 8, 2.0, 0.5)?;
/// assert_eq!(t.positions().len(), 128);
/// assert!(casteljau::mesh::shapes::torus(16, 8, f64::NAN, 0.5).is_err());
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::ParameterOutOfRange`] unless `big > small > 0` are finite (and
/// `big + small` is); [`Error::TooLarge`] past [`MAX_SHAPE_VERTICES`].
pub fn torus(m: usize, n: usize, big: f64, small: f64) -> Result<IndexedMesh> {
    if !(small > 0.0 && big > small && (big + small).is_finite()) {
        return Err(Error::ParameterOutOfRange {
            what: "torus radii (big > small > 0)",
            value: small,
        });
    }
    let (m, n) = (m.max(3), n.max(3));
    check_size("torus vertices", m, n)?;
    let mut p = Vec::with_capacity(m * n);
    for i in 0..m {
        let a = TAU * i as f64 / m as f64;
        for j in 0..n {
            let b = TAU * j as f64 / n as f64;
            let r = big + small * cos(b);
            p.push(DVec3::new(r * cos(a), r * sin(a), small * sin(b)));
        }
    }
    let id = |i: usize, j: usize| ((i % m) * n + j % n) as u32;
    let mut t = Vec::with_capacity(2 * m * n);
    for i in 0..m {
        for j in 0..n {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Ok(mesh(p, t))
}

/// The unit disc in the plane z = 0: a centre vertex and `rings ≥ 1`
/// rings of `sectors ≥ 3` vertices each (one border loop).
///
/// # Errors
/// [`Error::TooLarge`] past [`MAX_SHAPE_VERTICES`].
pub fn disc(rings: usize, sectors: usize) -> Result<IndexedMesh> {
    let (rings, sectors) = (rings.max(1), sectors.max(3));
    check_size("disc vertices", rings, sectors)?;
    let mut p = vec![DVec3::ZERO];
    for r in 1..=rings {
        let rad = r as f64 / rings as f64;
        for s in 0..sectors {
            // alternate rings turned by half a sector: better triangles
            let a = TAU * (s as f64 + 0.5 * (r % 2) as f64) / sectors as f64;
            p.push(DVec3::new(rad * cos(a), rad * sin(a), 0.0));
        }
    }
    let id = |r: usize, s: usize| (1 + (r - 1) * sectors + s % sectors) as u32;
    let mut t = Vec::new();
    for s in 0..sectors {
        t.push([0, id(1, s), id(1, s + 1)]);
    }
    for r in 1..rings {
        for s in 0..sectors {
            // ring r inside ring r + 1
            let (a, b) = (id(r, s), id(r, s + 1));
            let (c, d) = if r % 2 == 1 {
                (id(r + 1, s), id(r + 1, s + 1))
            } else {
                (id(r + 1, s + sectors - 1), id(r + 1, s))
            };
            t.push([a, c, d]);
            t.push([a, d, b]);
        }
    }
    Ok(mesh(p, t))
}

/// An open cylinder of radius 1 and height 1 about the z axis: `m ≥ 3`
/// steps round, `n ≥ 1` along (two border loops, genus 0).
///
/// # Errors
/// [`Error::TooLarge`] past [`MAX_SHAPE_VERTICES`].
pub fn cylinder(m: usize, n: usize) -> Result<IndexedMesh> {
    let (m, n) = (m.max(3), n.max(1));
    check_size("cylinder vertices", m, n.saturating_add(1))?;
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..m {
            let a = TAU * i as f64 / m as f64;
            p.push(DVec3::new(cos(a), sin(a), j as f64 / n as f64));
        }
    }
    let id = |i: usize, j: usize| (j * m + i % m) as u32;
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..m {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Ok(mesh(p, t))
}

/// A Möbius strip of `n ≥ 3` quads (two triangles each) round a circle of
/// radius 2: one border loop, not orientable.
///
/// # Errors
/// [`Error::TooLarge`] past [`MAX_SHAPE_VERTICES`].
pub fn mobius(n: usize) -> Result<IndexedMesh> {
    let n = n.max(3);
    check_size("Möbius strip vertices", n, 2)?;
    let mut p = Vec::new();
    for i in 0..n {
        let a = TAU * i as f64 / n as f64;
        let centre = DVec3::new(2.0 * cos(a), 2.0 * sin(a), 0.0);
        // the strip's half-width turns by half a turn on the way round
        let w = DVec3::new(cos(a) * cos(a / 2.0), sin(a) * cos(a / 2.0), sin(a / 2.0)) * 0.5;
        p.push(centre - w);
        p.push(centre + w);
    }
    let mut t = Vec::new();
    for i in 0..n {
        let (a, b) = (2 * i as u32, 2 * i as u32 + 1);
        // the last quad joins the first with its sides swapped
        let (c, d) = if i + 1 < n { (a + 2, b + 2) } else { (1, 0) };
        t.push([a, c, d]);
        t.push([a, d, b]);
    }
    Ok(mesh(p, t))
}

/// Two triangles that share only vertex 0 (a bow-tie: not a manifold).
pub fn bowtie() -> IndexedMesh {
    mesh(
        vec![
            DVec3::ZERO,
            DVec3::new(1.0, 0.5, 0.0),
            DVec3::new(1.0, -0.5, 0.0),
            DVec3::new(-1.0, -0.5, 0.0),
            DVec3::new(-1.0, 0.5, 0.0),
        ],
        vec![[0, 2, 1], [0, 4, 3]],
    )
}
