//! The kernel on lanes of a net agrees with the curves built from the same
//! points, and refuses bad lanes, spans and knots.

use casteljau::glam::DVec2;
use casteljau::kernel::{
    Lane, LaneMut, Strided, StridedMut, basis_derivs, basis_funs, blossom, boehm, de_casteljau,
    elevate, find_span, horner, refine, subdivide,
};
use casteljau::{BSplineCurve, BezierCurve, Error, KnotVector};
use proptest::prelude::*;

fn net() -> impl Strategy<Value = (usize, usize, Vec<DVec2>)> {
    (2usize..6, 2usize..6).prop_flat_map(|(rows, cols)| {
        prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), rows * cols).prop_map(move |p| {
            (
                rows,
                cols,
                p.into_iter().map(|(x, y)| DVec2::new(x, y)).collect(),
            )
        })
    })
}

proptest! {
    #[test]
    fn rows_and_columns_are_curves((rows, cols, data) in net(), x in -0.5..1.5f64) {
        for c in 0..cols {
            let lane = Strided::column(&data, cols, c).unwrap();
            prop_assert_eq!(lane.len(), rows);
            let pts: Vec<DVec2> = (0..rows).map(|r| data[r * cols + c]).collect();
            let curve = BezierCurve::new(pts.clone()).unwrap();
            prop_assert_eq!(de_casteljau(&lane, x).unwrap(), curve.eval(x));
            let h = horner(&lane, x.clamp(0.0, 1.0)).unwrap();
            prop_assert!((h - curve.eval(x.clamp(0.0, 1.0))).length() <= 1e-12 * 20.0 * rows as f64);
            let mut e = vec![DVec2::ZERO; rows + 1];
            elevate(&lane, &mut e[..]).unwrap();
            prop_assert_eq!(e, curve.elevate().unwrap().points().to_vec());
            let args: Vec<f64> = (0..rows - 1).map(|i| i as f64 / rows as f64).collect();
            prop_assert_eq!(blossom(&lane, &args).unwrap(), curve.blossom(&args).unwrap());
        }
        // subdividing every row in place, through mutable strided lanes
        let mut left = data.clone();
        let mut right = data.clone();
        for r in 0..rows {
            let lane = Strided::row(&data, cols, r).unwrap();
            let mut l = StridedMut::new(&mut left, r * cols, 1, cols).unwrap();
            let mut rr = StridedMut::new(&mut right, r * cols, 1, cols).unwrap();
            subdivide(&lane, 0.3, &mut l, &mut rr).unwrap();
            let curve = BezierCurve::new(data[r * cols..(r + 1) * cols].to_vec()).unwrap();
            let (a, b) = curve.subdivide(0.3).unwrap();
            prop_assert_eq!(&left[r * cols..(r + 1) * cols], a.points());
            prop_assert_eq!(&right[r * cols..(r + 1) * cols], b.points());
        }
    }

    #[test]
    fn insertion_and_refinement_match_the_curve(pts in prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), 4..12), x in 0.01..0.99f64, y in 0.01..0.99f64) {
        let pts: Vec<DVec2> = pts.into_iter().map(|(a, b)| DVec2::new(a, b)).collect();
        let c = BSplineCurve::clamped_uniform(pts.clone(), 3).unwrap();
        let t = c.knots().knots();
        let u = c.domain().global(x);
        let mut out = vec![DVec2::ZERO; pts.len() + 1];
        let j = boehm(t, 3, &pts[..], u, &mut out[..]).unwrap();
        prop_assert_eq!(j, c.knots().span(u).unwrap());
        prop_assert_eq!(out.clone(), c.insert_knot(u).unwrap().points().to_vec());
        let mut new = [u, c.domain().global(y)];
        new.sort_by(f64::total_cmp);
        let mut out = vec![DVec2::ZERO; pts.len() + 2];
        refine(t, 3, &pts[..], &new, &mut out[..]).unwrap();
        prop_assert_eq!(out.clone(), c.refine(&new).unwrap().points().to_vec());
        // the basis on the span sums to one and its derivatives to zero
        let mut n = [0.0; 4];
        basis_funs(t, 3, j, u, &mut n).unwrap();
        prop_assert!((n.iter().sum::<f64>() - 1.0).abs() < 1e-14);
        let mut d = [0.0; 8];
        basis_derivs(t, 3, j, u, 1, &mut d).unwrap();
        prop_assert!(d[4..].iter().sum::<f64>().abs() < 1e-10);
        prop_assert_eq!(find_span(t, 3, u).unwrap(), j);
    }
}

#[test]
fn bad_lanes_spans_and_knots_are_refused() {
    let data = [DVec2::ZERO; 6];
    assert!(matches!(
        Strided::new(&data, 4, 2, 2),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        Strided::new(&data, 0, usize::MAX, 3),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        Strided::column(&data, 3, 3),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(Strided::new(&data, 9, 1, 0).is_ok()); // an empty lane fits anywhere
    let empty: [DVec2; 0] = [];
    assert!(matches!(
        de_casteljau(&empty[..], 0.5),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        de_casteljau(&data[..], f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    let mut small = [DVec2::ZERO; 2];
    let mut other = [DVec2::ZERO; 6];
    assert!(matches!(
        subdivide(&data[..], 0.5, &mut small[..], &mut other[..]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        elevate(&data[..], &mut other[..]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        blossom(&data[..], &[0.5]),
        Err(Error::LengthMismatch { .. })
    ));
    let t = KnotVector::clamped(5, 2, 0.0, 1.0).unwrap();
    let t = t.knots();
    assert!(matches!(
        find_span(t, 2, 1.5),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        find_span(&t[..4], 2, 0.5),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        find_span(&[0.0, 0.0, 2.0, 1.0], 1, 0.5),
        Err(Error::Knots(_))
    ));
    assert!(matches!(
        find_span(&[1.0, 1.0, 1.0, 1.0], 1, 1.0),
        Err(Error::InvalidInterval { .. })
    ));
    let mut n = [0.0; 3];
    assert!(matches!(
        basis_funs(t, 2, 1, 0.5, &mut n),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        basis_funs(t, 2, 2, 0.5, &mut n[..2]),
        Err(Error::LengthMismatch { .. })
    ));
    let mut out = [DVec2::ZERO; 6];
    assert!(matches!(
        boehm(t, 2, &data[..4], 0.5, &mut out[..]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        refine(t, 2, &data[..5], &[0.7, 0.2], &mut out[..]),
        Err(Error::Knots(_))
    ));
    assert!(matches!(
        refine(t, 2, &data[..5], &[2.0], &mut out[..]),
        Err(Error::ParameterOutOfRange { .. })
    ));
    // writes go where the view says
    let mut net = [0.0; 6];
    let mut col = StridedMut::new(&mut net, 1, 3, 2).unwrap();
    col.set(1, 7.0);
    assert_eq!(net, [0.0, 0.0, 0.0, 0.0, 7.0, 0.0]);
}
