//! An interpolating surface (lecture §7.6): a grid of data points, and the
//! B-spline surface of degrees `(p, q)` through them, solved again after
//! every edit (parameters by the chosen method averaged over the rows and
//! columns, knots by averaging, then curve interpolation along every
//! column and every row of the result). Its handles are the data points;
//! its knots follow from them and are not edited.

use casteljau::KnotVector;
use casteljau::curve::bspline::Parametrization;
use casteljau::glam::DVec3;
use casteljau::surface::{BSplineSurface, Direction, NurbsSurface};
use serde::{Deserialize, Serialize};

use super::degree_word;
use crate::document::kind::{F64, ObjectKind, Refused, Shape3, refuse};

/// How the data points are given parameters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GridParametrization {
    /// Equal steps.
    Uniform,
    /// Chord lengths.
    #[default]
    Chordal,
    /// Square roots of the chord lengths.
    Centripetal,
}

impl GridParametrization {
    /// Every method, in the inspector's order.
    pub const ALL: [GridParametrization; 3] = [
        GridParametrization::Uniform,
        GridParametrization::Chordal,
        GridParametrization::Centripetal,
    ];

    /// The method's name.
    pub fn label(self) -> &'static str {
        match self {
            GridParametrization::Uniform => "uniform",
            GridParametrization::Chordal => "chordal",
            GridParametrization::Centripetal => "centripetal",
        }
    }

    fn core(self) -> Parametrization {
        match self {
            GridParametrization::Uniform => Parametrization::Uniform,
            GridParametrization::Chordal => Parametrization::Chordal,
            GridParametrization::Centripetal => Parametrization::Centripetal,
        }
    }
}

/// A named surface through a grid of data points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "InterpolatingData", into = "InterpolatingData")]
pub struct InterpolatingObject {
    /// The name shown in the object list.
    pub name: String,
    data: InterpolatingData,
    surface: NurbsSurface<DVec3>,
    /// The parameters of the data's rows (`u`) and columns (`v`).
    params: (Vec<f64>, Vec<f64>),
}

/// What an interpolating surface is made of (and its file form).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct InterpolatingData {
    name: String,
    /// Rows and columns of the data grid.
    rows: usize,
    cols: usize,
    /// The data points, row by row.
    points: Vec<DVec3>,
    /// The degrees `(p, q)` in `u` and `v`.
    degree: (usize, usize),
    parametrization: GridParametrization,
}

impl TryFrom<InterpolatingData> for InterpolatingObject {
    type Error = Refused;
    fn try_from(d: InterpolatingData) -> Result<Self, Refused> {
        if d.rows.checked_mul(d.cols) != Some(d.points.len()) {
            return refuse(&format!(
                "{} data points for a grid of {} × {}",
                d.points.len(),
                d.rows,
                d.cols
            ));
        }
        let (p, q) = d.degree;
        if !(1..d.rows).contains(&p) || !(1..d.cols).contains(&q) {
            return refuse(&format!(
                "degrees {p} × {q} need more than {p} rows and {q} columns of data ({} × {} given)",
                d.rows, d.cols
            ));
        }
        let grid: Vec<Vec<DVec3>> = d.points.chunks(d.cols).map(<[DVec3]>::to_vec).collect();
        let (s, us, vs) = BSplineSurface::interpolate_grid(&grid, p, q, d.parametrization.core())?;
        let net = s.net().to_vec();
        let n = net.len();
        let surface =
            NurbsSurface::new(s.knots_u().clone(), s.knots_v().clone(), net, vec![1.0; n])?;
        Ok(InterpolatingObject {
            name: d.name.clone(),
            data: d,
            surface,
            params: (us, vs),
        })
    }
}

impl From<InterpolatingObject> for InterpolatingData {
    fn from(o: InterpolatingObject) -> Self {
        InterpolatingData {
            name: o.name,
            ..o.data
        }
    }
}

impl InterpolatingObject {
    /// The surface of degrees `degree` through the `rows × cols` grid
    /// `points` (row by row), parametrized by `parametrization`.
    ///
    /// # Errors
    /// [`Refused`]: a grid that does not hold `rows · cols` points, fewer
    /// than `p + 1` rows or `q + 1` columns, non-finite points, consecutive
    /// equal points under a chordal or centripetal parametrization.
    pub fn new(
        name: impl Into<String>,
        (rows, cols): (usize, usize),
        points: Vec<DVec3>,
        degree: (usize, usize),
        parametrization: GridParametrization,
    ) -> Result<Self, Refused> {
        InterpolatingData {
            name: name.into(),
            rows,
            cols,
            points,
            degree,
            parametrization,
        }
        .try_into()
    }

    /// The shape `(rows, columns)` of the data grid.
    pub fn shape(&self) -> (usize, usize) {
        (self.data.rows, self.data.cols)
    }

    /// The degrees `(p, q)`.
    pub fn degrees(&self) -> (usize, usize) {
        self.data.degree
    }

    /// The parametrization.
    pub fn parametrization(&self) -> GridParametrization {
        self.data.parametrization
    }

    /// The parameters of the data's rows and columns: `S(u_k, v_l) = D_kl`.
    pub fn params(&self) -> (&[f64], &[f64]) {
        (&self.params.0, &self.params.1)
    }

    /// The surface solved again from `data` (the name kept).
    fn solved(&self, data: InterpolatingData) -> Result<Self, Refused> {
        InterpolatingObject::try_from(InterpolatingData {
            name: self.name.clone(),
            ..data
        })
    }

    /// Another degree or parametrization, solved again.
    ///
    /// # Errors
    /// As [`InterpolatingObject::new`].
    pub fn with_method(
        &self,
        degree: (usize, usize),
        parametrization: GridParametrization,
    ) -> Result<Self, Refused> {
        self.solved(InterpolatingData {
            degree,
            parametrization,
            ..self.data.clone()
        })
    }
}

impl ObjectKind for InterpolatingObject {
    fn name(&self) -> &str {
        &self.name
    }

    fn set_name(&mut self, name: String) {
        self.name = name;
    }

    fn kind_label(&self) -> String {
        let (p, q) = self.data.degree;
        let (r, c) = self.shape();
        let what = if p == q {
            format!("{} interpolating surface", degree_word(p))
        } else {
            format!("degree {p} × {q} interpolating surface")
        };
        format!(
            "{what} through {r} × {c} points ({})",
            self.data.parametrization.label()
        )
    }

    fn heap_bytes(&self) -> usize {
        let h = self.surface.homogeneous();
        let knots = h.knots_u().knots().len() + h.knots_v().knots().len();
        self.name.len()
            + (self.data.points.len() * 3
                + h.net().len() * 4
                + knots
                + self.params.0.len()
                + self.params.1.len())
                * F64
    }

    fn surface(&self) -> Option<&NurbsSurface<DVec3>> {
        Some(&self.surface)
    }

    fn points3(&self) -> &[DVec3] {
        &self.data.points
    }

    fn degree(&self) -> usize {
        let (p, q) = self.data.degree;
        p.max(q)
    }

    fn knots(&self) -> Option<&KnotVector> {
        Some(self.surface.homogeneous().knots_u())
    }

    fn knots_in(&self, dir: Direction) -> Option<&KnotVector> {
        let h = self.surface.homogeneous();
        Some(match dir {
            Direction::U => h.knots_u(),
            Direction::V => h.knots_v(),
        })
    }

    fn knots_follow(&self) -> Option<&'static str> {
        Some("they follow from the data points")
    }

    fn domain_note(&self) -> &'static str {
        "this surface follows its data points: it is not trimmed"
    }

    fn insert_knot(&mut self, dir: Direction, knot: f64) -> Result<(), Refused> {
        let _ = (dir, knot);
        refuse("an interpolating surface's knots follow from its data points")
    }

    fn remove_knot(&mut self, dir: Direction, knot: f64, tol: f64) -> Result<(), Refused> {
        let _ = (dir, knot, tol);
        refuse("an interpolating surface's knots follow from its data points")
    }

    fn move_knot(&mut self, dir: Direction, index: usize, to: f64) -> Result<(), Refused> {
        let _ = (dir, index, to);
        refuse("an interpolating surface's knots follow from its data points")
    }

    /// The data grid and its points (the surface itself is drawn by the 3D
    /// view's look).
    fn shape3(&self) -> Shape3 {
        let (rows, cols) = self.shape();
        let p = &self.data.points;
        let mut shape = Shape3::default();
        for i in 0..rows {
            shape.net.push(p[i * cols..(i + 1) * cols].to_vec());
        }
        for j in 0..cols {
            shape.net.push((0..rows).map(|i| p[i * cols + j]).collect());
        }
        shape.handles = p.clone();
        shape
    }

    fn move_point(&mut self, index: usize, to: casteljau::glam::DVec2) -> Result<(), Refused> {
        let _ = (index, to);
        refuse("a surface's points move in space (the 3D view)")
    }

    fn move_point3(&mut self, index: usize, to: DVec3) -> Result<(), Refused> {
        let mut points = self.data.points.clone();
        let Some(p) = points.get_mut(index) else {
            return refuse(&format!("there is no data point {index}"));
        };
        *p = to;
        self.set_points3(&points)
    }

    fn translate_points3(&mut self, indices: &[usize], by: DVec3) -> Result<(), Refused> {
        if !by.is_finite() {
            return refuse("the displacement must be finite");
        }
        let mut points = self.data.points.clone();
        for &k in indices {
            let Some(p) = points.get_mut(k) else {
                return refuse(&format!("there is no data point {k}"));
            };
            *p += by;
        }
        self.set_points3(&points)
    }

    fn set_points3(&mut self, points: &[DVec3]) -> Result<(), Refused> {
        if points.len() != self.data.points.len() {
            return refuse(&format!(
                "{} points given for {} data points",
                points.len(),
                self.data.points.len()
            ));
        }
        *self = self.solved(InterpolatingData {
            points: points.to_vec(),
            ..self.data.clone()
        })?;
        Ok(())
    }

    fn set_interpolation(
        &mut self,
        degree: (usize, usize),
        parametrization: GridParametrization,
    ) -> Result<(), Refused> {
        *self = self.with_method(degree, parametrization)?;
        Ok(())
    }

    fn set_trim(&mut self, loops: Vec<crate::document::TrimLoop>) -> Result<(), Refused> {
        let _ = loops;
        refuse("an interpolating surface is not trimmed (it follows its data points)")
    }

    fn split_surface(
        &self,
        at: casteljau::glam::DVec2,
    ) -> Result<Vec<super::SceneObject>, Refused> {
        let _ = at;
        refuse("an interpolating surface is not split (it follows its data points)")
    }

    fn elevate(&mut self) -> Result<(), Refused> {
        let (p, q) = self.data.degree;
        *self = self.with_method((p + 1, q + 1), self.data.parametrization)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wave() -> InterpolatingObject {
        let points = (0..20)
            .map(|k| {
                let (i, j) = ((k / 5) as f64, (k % 5) as f64);
                DVec3::new(i, j, (0.9 * i).sin() * (0.6 * j).cos())
            })
            .collect();
        InterpolatingObject::new("wave", (4, 5), points, (3, 3), GridParametrization::Chordal)
            .unwrap()
    }

    #[test]
    fn the_surface_passes_through_its_data_after_every_move() {
        let mut o = wave();
        o.move_point3(7, DVec3::new(1.2, 2.3, 1.5)).unwrap();
        o.translate_points3(&[0, 1, 2, 3, 4], DVec3::new(0.0, 0.0, -0.5))
            .unwrap();
        let (us, vs) = o.params();
        let (us, vs) = (us.to_vec(), vs.to_vec());
        for (k, u) in us.iter().enumerate() {
            for (l, v) in vs.iter().enumerate() {
                let d = o.points3()[k * 5 + l];
                assert!((o.surface.eval(*u, *v) - d).length() < 1e-12, "({k}, {l})");
            }
        }
        // the handles are the data; their shape is the net's
        assert_eq!(o.surface.homogeneous().shape(), (4, 5));
        let shape = o.shape3();
        assert_eq!((shape.net.len(), shape.handles.len()), (9, 20));
    }

    #[test]
    fn methods_change_and_bad_edits_are_refused() {
        let o = wave();
        for m in GridParametrization::ALL {
            let other = o.with_method((2, 3), m).unwrap();
            assert_eq!(other.degrees(), (2, 3));
            assert!(
                other.kind_label().contains(m.label()),
                "{}",
                other.kind_label()
            );
        }
        // four rows cannot carry degree 4 in u
        assert!(o.with_method((4, 3), GridParametrization::Chordal).is_err());
        let mut e = o.clone();
        assert!(e.elevate().is_err(), "degree 4 needs five rows");
        assert_eq!(e, o);
        // two equal neighbours under the chordal parametrization
        let mut c = o.clone();
        let p1 = c.points3()[1];
        assert!(c.move_point3(0, p1).is_err());
        assert_eq!(c, o);
        assert!(c.move_point3(99, DVec3::ZERO).is_err());
        assert!(c.move_point3(0, DVec3::NAN).is_err());
        assert!(c.insert_knot(Direction::U, 0.5).is_err());
        assert!(c.set_points3(&[DVec3::ZERO]).is_err());
        assert_eq!(c, o);
        // a file that does not hold its grid
        let text = serde_json::to_string(&o).unwrap();
        let back: InterpolatingObject = serde_json::from_str(&text).unwrap();
        assert_eq!(back, o);
        let bad = text.replace("\"rows\":4", "\"rows\":3");
        assert!(serde_json::from_str::<InterpolatingObject>(&bad).is_err());
    }
}
