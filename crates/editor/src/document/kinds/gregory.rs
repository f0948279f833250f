//! A Gregory patch (chapter §6.26): the twelve boundary points of a bicubic
//! and its four inner points split into twins, `P_ij0` shaping the
//! cross-boundary derivative along `v = 0` or `v = 1` and `P_ij1` the one
//! along `u = 0` or `u = 1`, so that each boundary's tangent plane is set
//! independently of its neighbours (the twists no longer have to agree).
//!
//! Its 20 handles are numbered: the 16 points of the net row by row (row
//! `i` along `u`), where an inner slot `(i, j)` holds its twin `P_ij0`,
//! then the four `P_ij1` of `(1,1), (2,1), (1,2), (2,2)`.

use casteljau::glam::{DVec2, DVec3};
use casteljau::surface::{BezierPatch, GregoryPatch, ParamSurfaceDeriv};
use serde::{Deserialize, Serialize};

use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};

/// The inner points `(i, j)` in the order of the twins' slots.
pub const INNER: [(usize, usize); 4] = [(1, 1), (2, 1), (1, 2), (2, 2)];

/// The handle of twin `which` (0: `P_ij0`, 1: `P_ij1`) of inner slot
/// `k < 4`.
pub(crate) fn twin_handle(k: usize, which: usize) -> usize {
    let (i, j) = INNER[k];
    if which == 0 { i * 4 + j } else { 16 + k }
}

/// The boundary point whose cross-boundary derivative twin `which` of
/// inner slot `k` shapes: `P_ij0` pairs with the point of the boundary
/// `v = 0` or `v = 1` next to it, `P_ij1` with that of `u = 0` or `u = 1`
/// (`k < 4`).
pub(crate) fn twin_anchor(k: usize, which: usize) -> usize {
    let (i, j) = INNER[k];
    let edge = |t: usize| if t == 1 { 0 } else { 3 };
    if which == 0 {
        i * 4 + edge(j)
    } else {
        edge(i) * 4 + j
    }
}

/// A named Gregory patch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GregoryData", into = "GregoryData")]
pub struct GregoryObject {
    /// The name shown in the object list.
    pub name: String,
    patch: GregoryPatch<DVec3>,
    /// The 20 handles (see the module docs).
    handles: Vec<DVec3>,
}

/// The file form of a Gregory patch: its 20 handles in their order.
#[derive(Clone, Serialize, Deserialize)]
struct GregoryData {
    name: String,
    points: Vec<DVec3>,
}

impl TryFrom<GregoryData> for GregoryObject {
    type Error = Refused;
    fn try_from(d: GregoryData) -> Result<Self, Refused> {
        GregoryObject::from_handles(d.name, &d.points)
    }
}

impl From<GregoryObject> for GregoryData {
    fn from(o: GregoryObject) -> Self {
        GregoryData {
            name: o.name,
            points: o.handles,
        }
    }
}

impl GregoryObject {
    /// The Gregory patch of a bicubic Bézier patch (every twin on its
    /// inner point, so that the surfaces are equal).
    ///
    /// # Errors
    /// [`Refused`] unless the patch is bicubic.
    pub fn from_bicubic(name: impl Into<String>, p: &BezierPatch<DVec3>) -> Result<Self, Refused> {
        Ok(Self::of(name.into(), GregoryPatch::from_bicubic(p)?))
    }

    /// The patch of 20 handles in their order (see the module docs).
    ///
    /// # Errors
    /// [`Refused`]: another number of points, a non-finite one.
    pub fn from_handles(name: impl Into<String>, points: &[DVec3]) -> Result<Self, Refused> {
        if points.len() != 20 {
            return refuse(&format!(
                "a Gregory patch has 20 points, {} given",
                points.len()
            ));
        }
        let mut net = [DVec3::ZERO; 16];
        net.copy_from_slice(&points[..16]);
        let twins: [[DVec3; 2]; 4] =
            std::array::from_fn(|k| [points[twin_handle(k, 0)], points[twin_handle(k, 1)]]);
        Ok(Self::of(name.into(), GregoryPatch::new(net, twins)?))
    }

    fn of(name: String, patch: GregoryPatch<DVec3>) -> Self {
        let mut handles = patch.net().to_vec();
        for (i, j) in INNER {
            let [a, b] = patch.twin(i, j).expect("an inner point has twins");
            handles[i * 4 + j] = a;
            handles.push(b);
        }
        GregoryObject {
            name,
            patch,
            handles,
        }
    }

    /// The patch.
    pub fn patch(&self) -> &GregoryPatch<DVec3> {
        &self.patch
    }

    /// Whether every twin pair coincides (the patch is then a bicubic).
    pub fn is_bicubic(&self) -> bool {
        self.patch.is_bicubic()
    }

    /// The handles with every twin pair moved to its mean (the inner
    /// points of [`GregoryPatch::net`]): the bicubic of that net.
    pub fn merged_twins(&self) -> Vec<DVec3> {
        let mut h = self.handles.clone();
        for k in 0..4 {
            let mean = (h[twin_handle(k, 0)] + h[twin_handle(k, 1)]) * 0.5;
            h[twin_handle(k, 0)] = mean;
            h[twin_handle(k, 1)] = mean;
        }
        h
    }

    fn rebuild(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        *self = Self::from_handles(self.name.clone(), points)?;
        Ok(())
    }
}

impl ObjectKind for GregoryObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        if self.is_bicubic() {
            "Gregory patch, twins joined (a bicubic)".into()
        } else {
            "Gregory patch, 12 boundary points and 4 twin pairs".into()
        }
    }

    fn heap_bytes(&self) -> usize {
        // the patch lives inline; the 20 handles are on the heap
        self.name.len() + 20 * 3 * F64
    }

    fn param_surface(&self) -> Option<&dyn ParamSurfaceDeriv<Point = DVec3>> {
        Some(&self.patch)
    }

    fn points3(&self) -> &[DVec3] {
        &self.handles
    }

    fn degree(&self) -> usize {
        3
    }

    /// The boundary polygon, and each twin joined to the boundary point
    /// whose cross-boundary derivative it shapes.
    fn shape3(&self) -> Shape3 {
        let h = &self.handles;
        let mut net: Vec<Vec<DVec3>> = vec![
            (0..4).map(|j| h[j]).collect(),
            (0..4).map(|j| h[12 + j]).collect(),
            (0..4).map(|i| h[i * 4]).collect(),
            (0..4).map(|i| h[i * 4 + 3]).collect(),
        ];
        for k in 0..4 {
            for which in 0..2 {
                net.push(vec![h[twin_anchor(k, which)], h[twin_handle(k, which)]]);
            }
        }
        Shape3 {
            net,
            handles: h.clone(),
            ..Shape3::default()
        }
    }

    /// The blended net at `uv`: each inner point `Q_ij(u, v)` on the
    /// segment between its twins, and the rows and columns of the bicubic
    /// net the patch uses there (its point at `uv` is that bicubic's).
    fn construction_at(&self, uv: DVec2) -> Shape3 {
        let q = self.patch.blended_net(uv.x, uv.y);
        let mut net: Vec<Vec<DVec3>> = (0..4)
            .map(|i| (0..4).map(|j| q[i * 4 + j]).collect())
            .chain((0..4).map(|j| (0..4).map(|i| q[i * 4 + j]).collect()))
            .collect();
        let mut handles = Vec::new();
        for (k, (i, j)) in INNER.into_iter().enumerate() {
            net.push(vec![
                self.handles[twin_handle(k, 0)],
                self.handles[twin_handle(k, 1)],
            ]);
            handles.push(q[i * 4 + j]);
        }
        Shape3 {
            net,
            handles,
            ..Shape3::default()
        }
    }

    fn move_point(&mut self, index: usize, to: DVec2) -> Result<(), Refused> {
        let _ = (index, to);
        refuse("a Gregory patch's points move in space (the 3D view)")
    }

    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        if index >= self.handles.len() {
            return refuse(&format!("there is no control point {index}"));
        }
        let mut h = self.handles.clone();
        h[index] = to;
        self.rebuild(&h)
    }

    fn translate_points3(&mut self, indices: &[usize], by: DVec3) -> Result<(), Refused> {
        if !by.is_finite() {
            return refuse("the displacement must be finite");
        }
        let mut h = self.handles.clone();
        for &k in indices {
            let Some(p) = h.get_mut(k) else {
                return refuse(&format!("there is no control point {k}"));
            };
            *p += by;
        }
        self.rebuild(&h)
    }

    fn set_points3(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        self.rebuild(points)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dome() -> GregoryObject {
        let net: Vec<DVec3> = (0..16)
            .map(|k| {
                let (i, j) = ((k / 4) as f64, (k % 4) as f64);
                DVec3::new(
                    i,
                    j,
                    if (1.0..=2.0).contains(&i) && (1.0..=2.0).contains(&j) {
                        1.0
                    } else {
                        0.0
                    },
                )
            })
            .collect();
        GregoryObject::from_bicubic("g", &BezierPatch::from_net(4, 4, net).unwrap()).unwrap()
    }

    #[test]
    fn twins_follow_their_handles_and_pair_with_their_boundary() {
        let mut g = dome();
        assert!(g.is_bicubic());
        assert_eq!(g.points3().len(), 20);
        // P_110 pairs with (1, 0) on v = 0; P_111 with (0, 1) on u = 0
        assert_eq!((twin_anchor(0, 0), twin_anchor(0, 1)), (4, 1));
        // P_221 pairs with (3, 2) on u = 1
        assert_eq!(twin_anchor(3, 1), 14);
        g.move_point3(16, DVec3::new(1.0, 1.0, 3.0)).unwrap();
        assert!(!g.is_bicubic());
        assert_eq!(
            g.patch().twin(1, 1).unwrap(),
            [DVec3::new(1.0, 1.0, 1.0), DVec3::new(1.0, 1.0, 3.0)]
        );
        // the twin P_111 alone shapes the derivative across u = 0: the
        // tangent across v = 0 at u = 1/3 is that of the bicubic still
        let before = dome();
        let d = |o: &GregoryObject, u, v, a, b| o.patch().deriv(u, v, a, b);
        assert!((d(&g, 1.0 / 3.0, 0.0, 0, 1) - d(&before, 1.0 / 3.0, 0.0, 0, 1)).length() < 1e-12);
        assert!((d(&g, 0.0, 1.0 / 3.0, 1, 0) - d(&before, 0.0, 1.0 / 3.0, 1, 0)).length() > 0.1);
        // merging the twins gives back a bicubic, through the mean
        let merged = g.merged_twins();
        g.set_points3(&merged).unwrap();
        assert!(g.is_bicubic());
        assert_eq!(g.points3()[5], DVec3::new(1.0, 1.0, 2.0));
        // the net: four boundary sides and eight twin segments
        assert_eq!(g.shape3().net.len(), 12);
        assert_eq!(
            g.param_surface().unwrap().eval(0.5, 0.5),
            g.patch().eval(0.5, 0.5)
        );
    }

    #[test]
    fn bad_edits_and_files_are_refused() {
        let mut g = dome();
        let before = g.clone();
        assert!(g.move_point3(20, DVec3::ZERO).is_err());
        assert!(g.move_point3(3, DVec3::new(f64::NAN, 0.0, 0.0)).is_err());
        assert!(
            g.translate_points3(&[1], DVec3::splat(f64::INFINITY))
                .is_err()
        );
        assert!(g.set_points3(&[DVec3::ZERO; 19]).is_err());
        assert!(g.move_point(0, DVec2::ZERO).is_err());
        assert!(
            g.insert_knot(casteljau::surface::Direction::U, 0.5)
                .is_err()
        );
        assert_eq!(g, before);
        let text = serde_json::to_string(&g).unwrap();
        let back: GregoryObject = serde_json::from_str(&text).unwrap();
        assert_eq!(back, g);
        let short = r#"{"name":"g","points":[[0,0,0]]}"#;
        assert!(serde_json::from_str::<GregoryObject>(short).is_err());
    }
}
