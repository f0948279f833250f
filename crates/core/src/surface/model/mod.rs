//! Models of many patches: a list of bicubic (or any degree) Bézier
//! patches sharing boundaries, read from the classic patch text format,
//! with the Utah teapot (chapter §6.20: 32 bicubic patches, 306 points)
//! shipped as data, and tessellated without cracks: every patch on the
//! same uniform grid, fine enough for the chordal tolerance everywhere, and
//! the vertices of shared boundaries merged.

use alloc::collections::BTreeMap;
use alloc::vec::Vec;
use glam::DVec3;

use super::bezier::BezierPatch;
use super::tessellate::{SurfaceMesh, adaptive_grid, tessellate_grid};
use crate::error::{Error, Result};

/// The Utah teapot in the patch text format (see [`PatchModel::parse`]).
pub const UTAH_TEAPOT: &str = include_str!("../../../data/utah_teapot.txt");

/// A model of Bézier patches.
#[derive(Clone, Debug, PartialEq)]
pub struct PatchModel {
    patches: Vec<BezierPatch<DVec3>>,
}

impl PatchModel {
    /// A model of the given patches.
    pub fn new(patches: Vec<BezierPatch<DVec3>>) -> Self {
        PatchModel { patches }
    }

    /// The patches.
    pub fn patches(&self) -> &[BezierPatch<DVec3>] {
        &self.patches
    }

    /// A model from the patch text format: the number of patches `P`; `P`
    /// lines of 16 comma-separated point indices (from 1), row by row; the
    /// number of points `N`; `N` lines `x,y,z`. Blank lines and lines
    /// starting with `#` are skipped.
    ///
    /// ```
    /// use casteljau::surface::model::{PatchModel, UTAH_TEAPOT};
    /// let teapot = PatchModel::parse(UTAH_TEAPOT)?;
    /// assert_eq!(teapot.patches().len(), 32);
    /// # Ok::<(), casteljau::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Malformed`] with the line: a count or index that is not a
    /// number, a patch without 16 indices, an index out of range, a point
    /// without three finite coordinates, a missing or extra line.
    pub fn parse(text: &str) -> Result<Self> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(k, l)| (k + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let last = text.lines().count().max(1);
        let mut next =
            |what: &'static str| lines.next().ok_or(Error::Malformed { what, line: last });
        let count = |(line, l): (usize, &str), what: &'static str| {
            l.parse::<usize>()
                .map_err(|_| Error::Malformed { what, line })
        };
        let np = count(
            next("the number of patches is missing")?,
            "the number of patches is not a number",
        )?;
        let mut indices = Vec::with_capacity(np.min(1 << 16));
        for _ in 0..np {
            let (line, l) = next("a patch line is missing")?;
            let idx: Vec<usize> = l
                .split(',')
                .map(|x| x.trim().parse::<usize>())
                .collect::<core::result::Result<_, _>>()
                .map_err(|_| Error::Malformed {
                    what: "a patch index is not a whole number",
                    line,
                })?;
            if idx.len() != 16 {
                return Err(Error::Malformed {
                    what: "a patch needs 16 point indices",
                    line,
                });
            }
            indices.push((line, idx));
        }
        let nv = count(
            next("the number of points is missing")?,
            "the number of points is not a number",
        )?;
        let mut points = Vec::with_capacity(nv.min(1 << 20));
        for _ in 0..nv {
            let (line, l) = next("a point line is missing")?;
            let c: Vec<f64> = l
                .split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect::<core::result::Result<_, _>>()
                .map_err(|_| Error::Malformed {
                    what: "a point coordinate is not a number",
                    line,
                })?;
            if c.len() != 3 || c.iter().any(|x| !x.is_finite()) {
                return Err(Error::Malformed {
                    what: "a point needs three finite coordinates",
                    line,
                });
            }
            points.push(DVec3::new(c[0], c[1], c[2]));
        }
        if let Ok((line, _)) = next("") {
            return Err(Error::Malformed {
                what: "text after the last point",
                line,
            });
        }
        let patches = indices
            .into_iter()
            .map(|(line, idx)| {
                let net = idx
                    .iter()
                    .map(|&i| {
                        i.checked_sub(1).and_then(|i| points.get(i)).copied().ok_or(
                            Error::Malformed {
                                what: "a patch index is not the number of a point",
                                line,
                            },
                        )
                    })
                    .collect::<Result<Vec<_>>>()?;
                BezierPatch::from_net(4, 4, net)
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(PatchModel { patches })
    }

    /// The Utah teapot.
    ///
    /// # Errors
    /// None in practice: the shipped data is checked by the tests.
    pub fn utah_teapot() -> Result<Self> {
        Self::parse(UTAH_TEAPOT)
    }

    /// The mesh of every patch within the chordal tolerance `tol`, without
    /// cracks: every patch on the same uniform grid (as fine as the finest
    /// adaptive grid of any patch needs), then the vertices that coincide
    /// (to `1e-9` of the model's size: the shared boundaries) merged and the
    /// triangles they collapse dropped.
    ///
    /// # Errors
    /// As [`adaptive_grid`] and [`tessellate_grid`].
    pub fn tessellate(&self, tol: f64) -> Result<SurfaceMesh> {
        let mut n = 1usize;
        for p in &self.patches {
            let (us, vs) = adaptive_grid(p, tol, 2)?;
            let step = us
                .windows(2)
                .chain(vs.windows(2))
                .map(|w| w[1] - w[0])
                .fold(1.0f64, f64::min);
            n = n.max(crate::math::ceil(1.0 / step) as usize);
        }
        let lo = self
            .patches
            .iter()
            .flat_map(|p| p.net())
            .fold(DVec3::splat(f64::MAX), |a, b| a.min(*b));
        let hi = self
            .patches
            .iter()
            .flat_map(|p| p.net())
            .fold(DVec3::splat(f64::MIN), |a, b| a.max(*b));
        let quantum = 1e-9 * (hi - lo).max_element().max(f64::MIN_POSITIVE);
        let key = |p: DVec3| {
            let q = |x: f64| crate::math::round(x / quantum) as i64;
            (q(p.x), q(p.y), q(p.z))
        };
        let mut out = SurfaceMesh::default();
        let mut seen: BTreeMap<(i64, i64, i64), u32> = BTreeMap::new();
        for p in &self.patches {
            let m = tessellate_grid(p, n, n)?;
            let mut map = Vec::with_capacity(m.positions.len());
            for (k, &pos) in m.positions.iter().enumerate() {
                // a point within one quantum of a point seen: the same vertex
                // (its neighbours' bins too, so that rounding cannot split them)
                let (a, b, c) = key(pos);
                let mut found = None;
                'search: for da in -1..=1 {
                    for db in -1..=1 {
                        for dc in -1..=1 {
                            if let Some(&i) = seen.get(&(a + da, b + db, c + dc))
                                && out.positions[i as usize].distance(pos) <= quantum
                            {
                                found = Some(i);
                                break 'search;
                            }
                        }
                    }
                }
                let idx = match found {
                    Some(i) => i,
                    None => {
                        out.positions.push(pos);
                        out.normals.push(m.normals[k]);
                        out.uvs.push(m.uvs[k]);
                        let i = (out.positions.len() - 1) as u32;
                        seen.insert((a, b, c), i);
                        i
                    }
                };
                map.push(idx);
            }
            for t in &m.triangles {
                let [a, b, c] = t.map(|i| map[i as usize]);
                if a != b && b != c && a != c {
                    out.triangles.push([a, b, c]);
                }
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests;
