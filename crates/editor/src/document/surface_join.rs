//! How two Bézier patches of a scene join (chapter §6.20): the boundary
//! they share (any edge of one against any edge of the other, in either
//! direction), the continuity across it (C0, G1 with its factor α, C1),
//! and the second patch moved to join the first with G1 or C1 continuity.
//! C1 is judged in the surfaces' own parameters: across the boundary the
//! legs must have the ratio `α = (n_b / n_a)(h_a / h_b)` of the degrees `n`
//! and the lengths `h` of the parameter intervals across it.
//!
//! Each patch is reoriented so that the shared boundary is `v = 1` of the
//! first and `v = 0` of the second with the rows in the same order; the
//! core's join conditions apply there, and the result is carried back
//! through the same permutation of the net.

use casteljau::glam::DVec3;
use casteljau::surface::bezier::ops::JoinContinuity;
use casteljau::surface::{BezierPatch, NurbsSurface};

use super::kind::{Refused, refuse};

/// An edge of the parameter rectangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edge {
    /// `u = 0` (the first row of the net).
    U0,
    /// `u = 1` (the last row).
    U1,
    /// `v = 0` (the first column).
    V0,
    /// `v = 1` (the last column).
    V1,
}

impl Edge {
    const ALL: [Edge; 4] = [Edge::U0, Edge::U1, Edge::V0, Edge::V1];

    /// The edge of `s` in words, with its parameter: `u = 0.4`, ….
    pub fn label(self, s: &NurbsSurface<DVec3>) -> String {
        use casteljau::surface::ParamSurface as _;
        let (du, dv) = s.domain();
        match self {
            Edge::U0 => format!("u = {}", du.start()),
            Edge::U1 => format!("u = {}", du.end()),
            Edge::V0 => format!("v = {}", dv.start()),
            Edge::V1 => format!("v = {}", dv.end()),
        }
    }
}

/// A reoriented net: its shape and, for each of its points, the index of
/// that point in the original net.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Oriented {
    rows: usize,
    cols: usize,
    from: Vec<usize>,
}

/// The net of `rows × cols` reoriented so that `edge` becomes its last
/// column (`last`) or its first (`!last`), its rows reversed if `flip`.
fn orient(rows: usize, cols: usize, edge: Edge, last: bool, flip: bool) -> Oriented {
    // (i, j) of the new net → (row, column) of the old one
    let transposed = matches!(edge, Edge::U0 | Edge::U1);
    let (r2, c2) = if transposed {
        (cols, rows)
    } else {
        (rows, cols)
    };
    // whether the new columns run against the old index
    let reverse_cols = match edge {
        Edge::V1 | Edge::U1 => !last,
        Edge::V0 | Edge::U0 => last,
    };
    let mut from = Vec::with_capacity(rows * cols);
    for i in 0..r2 {
        for j in 0..c2 {
            let i = if flip { r2 - 1 - i } else { i };
            let j = if reverse_cols { c2 - 1 - j } else { j };
            let (r, c) = if transposed { (j, i) } else { (i, j) };
            from.push(r * cols + c);
        }
    }
    Oriented {
        rows: r2,
        cols: c2,
        from,
    }
}

/// The length of the parameter interval of `s` across `edge`.
fn across(s: &NurbsSurface<DVec3>, edge: Edge) -> f64 {
    use casteljau::surface::ParamSurface as _;
    let (du, dv) = s.domain();
    match edge {
        Edge::U0 | Edge::U1 => du.len(),
        Edge::V0 | Edge::V1 => dv.len(),
    }
}

/// The net of a Bézier patch (no interior knots, unit weights) of `s`.
fn bezier_net(s: &NurbsSurface<DVec3>) -> Result<(usize, usize, Vec<DVec3>), Refused> {
    let h = s.homogeneous();
    let single = |k: &casteljau::KnotVector| k.distinct().len() == 2;
    if !(single(h.knots_u()) && single(h.knots_v())) || s.weights().iter().any(|w| *w != 1.0) {
        return refuse(
            "the join inspector works on Bézier patches (no interior knots, unit weights); split the surface into its patches first",
        );
    }
    let (rows, cols) = h.shape();
    Ok((rows, cols, s.points()))
}

fn patch(o: &Oriented, net: &[DVec3]) -> Result<BezierPatch<DVec3>, Refused> {
    let pts = o.from.iter().map(|k| net[*k]).collect();
    Ok(BezierPatch::from_net(o.rows, o.cols, pts)?)
}

/// The join of two Bézier patches along a shared boundary.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceJoin {
    /// The edge of the first patch.
    pub edge_a: Edge,
    /// The edge of the second.
    pub edge_b: Edge,
    /// Whether the edges run in opposite directions.
    pub reversed: bool,
    /// The continuity across the boundary.
    pub continuity: JoinContinuity,
    /// The factor of the legs that C1 needs.
    pub alpha_c1: f64,
    a: Oriented,
    b: Oriented,
}

/// How smooth [`made_join`] makes a join.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Smooth {
    /// Tangent planes agree; the second patch keeps its legs' mean length.
    G1,
    /// The cross derivatives agree (in the surfaces' parameters).
    C1,
}

impl SurfaceJoin {
    /// The join of `a` and `b` in words: where, and how smooth.
    pub fn describe(&self, a: &NurbsSurface<DVec3>, b: &NurbsSurface<DVec3>) -> String {
        let how = match self.continuity {
            JoinContinuity::C0 => "C0 only: the cross tangents differ in direction".to_owned(),
            JoinContinuity::G1 { alpha } => {
                format!("G1 (tangent planes agree) with α = {alpha:.3}, not C1")
            }
            JoinContinuity::C1 => "C1 (the cross derivatives agree)".to_owned(),
        };
        format!(
            "along {} of this and {} of the other{}: {how}",
            self.edge_a.label(a),
            self.edge_b.label(b),
            if self.reversed {
                " (opposite directions)"
            } else {
                ""
            }
        )
    }
}

/// The boundary `a` and `b` share (within `1e-9` of their size) and the
/// continuity across it.
///
/// # Errors
/// [`Refused`]: not Bézier patches, no shared boundary.
pub fn find_join(a: &NurbsSurface<DVec3>, b: &NurbsSurface<DVec3>) -> Result<SurfaceJoin, Refused> {
    let (ra, ca, na) = bezier_net(a)?;
    let (rb, cb, nb) = bezier_net(b)?;
    let size = na
        .iter()
        .chain(&nb)
        .fold(0.0f64, |m, p| m.max(p.abs().max_element()));
    let tol = 1e-9 * (1.0 + size);
    for edge_a in Edge::ALL {
        let oa = orient(ra, ca, edge_a, true, false);
        let pa = patch(&oa, &na)?;
        for edge_b in Edge::ALL {
            for reversed in [false, true] {
                let ob = orient(rb, cb, edge_b, false, reversed);
                // a join needs a row off the boundary on both sides
                if ob.rows != oa.rows || oa.cols < 2 || ob.cols < 2 {
                    continue;
                }
                let pb = patch(&ob, &nb)?;
                if let Ok(factor) = pa.g1_factor(&pb, tol) {
                    let (n_a, n_b) = ((oa.cols - 1) as f64, (ob.cols - 1) as f64);
                    let alpha_c1 = n_b / n_a * across(a, edge_a) / across(b, edge_b);
                    let continuity = match factor {
                        None => JoinContinuity::C0,
                        Some(alpha) if (alpha - alpha_c1).abs() <= 1e-9 * alpha_c1 => {
                            JoinContinuity::C1
                        }
                        Some(alpha) => JoinContinuity::G1 { alpha },
                    };
                    return Ok(SurfaceJoin {
                        edge_a,
                        edge_b,
                        reversed,
                        continuity,
                        alpha_c1,
                        a: oa,
                        b: ob,
                    });
                }
            }
        }
    }
    refuse("the patches share no boundary (their edges differ)")
}

/// The control points of `b` moved so that it joins `a` along their
/// shared boundary with continuity `smooth`: the row of `b` next to the
/// boundary is set from `a`'s legs (chapter §6.20) with the factor `α` of
/// C1, or for G1 the one that keeps `b`'s legs as long on average as they
/// are.
///
/// # Errors
/// As [`find_join`].
pub fn made_join(
    a: &NurbsSurface<DVec3>,
    b: &NurbsSurface<DVec3>,
    smooth: Smooth,
) -> Result<Vec<DVec3>, Refused> {
    let j = find_join(a, b)?;
    let (_, _, na) = bezier_net(a)?;
    let (_, _, nb) = bezier_net(b)?;
    let (pa, pb) = (patch(&j.a, &na)?, patch(&j.b, &nb)?);
    let (ca, cb) = (j.a.cols, j.b.cols);
    let mean = |net: &[DVec3], cols: usize, last: bool| -> f64 {
        let rows = net.len() / cols;
        let legs: f64 = (0..rows)
            .map(|i| {
                let (e, n) = if last {
                    (i * cols + cols - 1, i * cols + cols - 2)
                } else {
                    (i * cols, i * cols + 1)
                };
                (net[e] - net[n]).length()
            })
            .sum();
        legs / rows as f64
    };
    let (la, lb) = (mean(pa.net(), ca, true), mean(pb.net(), cb, false));
    let alpha = match smooth {
        Smooth::C1 => j.alpha_c1,
        Smooth::G1 if lb > 0.0 && la > 0.0 => la / lb,
        Smooth::G1 => 1.0,
    };
    let joined = pa.joined_g1(&pb, alpha)?;
    let mut out = nb.clone();
    for (k, p) in joined.net().iter().enumerate() {
        out[j.b.from[k]] = *p;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use casteljau::KnotVector;
    use casteljau::surface::Direction;

    fn bicubic() -> NurbsSurface<DVec3> {
        let k = KnotVector::clamped(4, 3, 0.0, 1.0).unwrap();
        let pts = (0..16)
            .map(|n| {
                let (i, j) = ((n / 4) as f64, (n % 4) as f64);
                DVec3::new(i, j, (0.8 * i + 0.3 * j).sin())
            })
            .collect();
        NurbsSurface::new(k.clone(), k, pts, vec![1.0; 16]).unwrap()
    }

    #[test]
    fn the_halves_of_a_split_patch_join_c1_in_every_orientation() {
        let s = bicubic();
        for (dir, edges) in [
            (Direction::U, (Edge::U1, Edge::U0)),
            (Direction::V, (Edge::V1, Edge::V0)),
        ] {
            let (a, b) = s.split(dir, 0.4).unwrap();
            let j = find_join(&a, &b).unwrap();
            assert_eq!(j.continuity, JoinContinuity::C1, "{j:?}");
            assert_eq!((j.edge_a, j.edge_b, j.reversed), (edges.0, edges.1, false));
            // and the other way round: C1 is symmetric
            let j = find_join(&b, &a).unwrap();
            assert_eq!((j.edge_a, j.edge_b), (edges.1, edges.0));
            assert_eq!(j.continuity, JoinContinuity::C1, "{j:?}");
        }
        // the second half with its rows reversed: the edges run against
        // each other; and transposed: a u edge meets a v edge
        let (a, b) = s.split(Direction::V, 0.4).unwrap();
        let (rows, cols) = b.homogeneous().shape();
        let h = b.homogeneous();
        let reversed_net: Vec<DVec3> = (0..rows)
            .flat_map(|i| (0..cols).map(move |j| (rows - 1 - i, j)))
            .map(|(i, j)| b.points()[i * cols + j])
            .collect();
        let flip = |k: &casteljau::KnotVector| {
            let d = k.domain();
            let t: Vec<f64> = k
                .knots()
                .iter()
                .rev()
                .map(|x| d.start() + d.end() - x)
                .collect();
            casteljau::KnotVector::new(t, k.degree()).unwrap()
        };
        let rb = NurbsSurface::new(
            flip(h.knots_u()),
            h.knots_v().clone(),
            reversed_net,
            vec![1.0; rows * cols],
        )
        .unwrap();
        let j = find_join(&a, &rb).unwrap();
        assert_eq!((j.edge_a, j.edge_b, j.reversed), (Edge::V1, Edge::V0, true));
        assert_eq!(j.continuity, JoinContinuity::C1, "{j:?}");
        let transposed: Vec<DVec3> = (0..cols)
            .flat_map(|j| (0..rows).map(move |i| (i, j)))
            .map(|(i, j)| b.points()[i * cols + j])
            .collect();
        let tb = NurbsSurface::new(
            h.knots_v().clone(),
            h.knots_u().clone(),
            transposed,
            vec![1.0; rows * cols],
        )
        .unwrap();
        let j = find_join(&a, &tb).unwrap();
        assert_eq!(
            (j.edge_a, j.edge_b, j.reversed),
            (Edge::V1, Edge::U0, false)
        );
        assert_eq!(j.continuity, JoinContinuity::C1, "{j:?}");
    }

    #[test]
    fn a_kinked_join_is_c0_and_made_g1_keeps_the_boundary() {
        let s = bicubic();
        let (a, b) = s.split(Direction::V, 0.5).unwrap();
        // kink b: lift its second column
        let mut pts = b.points();
        for i in 0..4 {
            pts[i * 4 + 1].z += 0.7 + 0.1 * i as f64;
        }
        let h = b.homogeneous();
        let kinked =
            NurbsSurface::new(h.knots_u().clone(), h.knots_v().clone(), pts, vec![1.0; 16])
                .unwrap();
        let j = find_join(&a, &kinked).unwrap();
        assert_eq!(j.continuity, JoinContinuity::C0);
        let words = j.describe(&a, &kinked);
        assert!(words.contains("C0") && words.contains("v = 0.5"), "{words}");
        for (smooth, want_c1) in [(Smooth::G1, false), (Smooth::C1, true)] {
            let fixed_pts = made_join(&a, &kinked, smooth).unwrap();
            let fixed = NurbsSurface::new(
                h.knots_u().clone(),
                h.knots_v().clone(),
                fixed_pts,
                vec![1.0; 16],
            )
            .unwrap();
            let j = find_join(&a, &fixed).unwrap();
            match j.continuity {
                JoinContinuity::C1 => assert!(want_c1, "{j:?}"),
                JoinContinuity::G1 { .. } => assert!(!want_c1, "{j:?}"),
                JoinContinuity::C0 => panic!("{j:?}"),
            }
            // the boundary did not move, and C1 gives the old surface's
            // cross derivative back
            for k in 0..=8 {
                let u = f64::from(k) / 8.0;
                assert!((fixed.eval(u, 0.5) - s.eval(u, 0.5)).length() < 1e-12);
                if want_c1 {
                    let (da, db) = (a.deriv(u, 0.5, 0, 1), fixed.deriv(u, 0.5, 0, 1));
                    assert!(
                        (da - db).length() < 1e-9 * da.length().max(1.0),
                        "{da} vs {db}"
                    );
                }
            }
        }
    }

    #[test]
    fn patches_apart_or_not_bezier_are_refused() {
        let s = bicubic();
        let far = {
            let pts = s.points().iter().map(|p| *p + DVec3::splat(10.0)).collect();
            let h = s.homogeneous();
            NurbsSurface::new(h.knots_u().clone(), h.knots_v().clone(), pts, vec![1.0; 16]).unwrap()
        };
        assert!(find_join(&s, &far).is_err());
        let refined = s.insert_knot(Direction::U, 0.5).unwrap();
        let e = find_join(&refined, &s).unwrap_err();
        assert!(e.0.contains("Bézier patches"), "{e}");
        let sphere = NurbsSurface::sphere(1.0).unwrap();
        assert!(find_join(&sphere, &s).is_err());
    }

    #[test]
    fn orientations_are_permutations() {
        for edge in Edge::ALL {
            for last in [false, true] {
                for flip in [false, true] {
                    let o = orient(3, 5, edge, last, flip);
                    let mut seen = o.from.clone();
                    seen.sort_unstable();
                    assert_eq!(seen, (0..15).collect::<Vec<_>>());
                    // the edge is the last (or first) column
                    let col = if last { o.cols - 1 } else { 0 };
                    let on_edge: Vec<usize> =
                        (0..o.rows).map(|i| o.from[i * o.cols + col]).collect();
                    let want: Vec<usize> = match edge {
                        Edge::U0 => (0..5).collect(),
                        Edge::U1 => (10..15).collect(),
                        Edge::V0 => vec![0, 5, 10],
                        Edge::V1 => vec![4, 9, 14],
                    };
                    // in order along the edge (reversed with `flip`), and
                    // the column next to it is the row next to the edge
                    let mut want = want;
                    if flip {
                        want.reverse();
                    }
                    assert_eq!(on_edge, want, "{edge:?} {last} {flip}");
                    let next = if last { o.cols - 2 } else { 1 };
                    let inner: Vec<usize> =
                        (0..o.rows).map(|i| o.from[i * o.cols + next]).collect();
                    let step: isize = match edge {
                        Edge::U0 => 5,
                        Edge::U1 => -5,
                        Edge::V0 => 1,
                        Edge::V1 => -1,
                    };
                    for (e, n) in on_edge.iter().zip(&inner) {
                        assert_eq!(*n as isize - *e as isize, step, "{edge:?} {last} {flip}");
                    }
                }
            }
        }
    }
}
