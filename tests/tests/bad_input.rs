//! Every kind of bad input gives a typed error, never a panic, a hang or a
//! silent NaN.

use casteljau::curve::bezier::{
    BernsteinTable, FunctionBezier, Hyperplane, bernstein_roots, tension_matrix,
};
use casteljau::curve::bezier_spline::{c1_join_point, c1_previous_point};
use casteljau::curve::interpolate::{
    CatmullRomEnds, CatmullRomTangents, catmull_rom, interpolating_bezier,
};
use casteljau::glam::{DVec2, DVec3};
use casteljau::poly::{
    bernstein_all, bernstein_deriv_all, bernstein_to_lagrange, binomial_u64, blossom_bezier,
    blossom_monomial, chapter_basis_matrix, lagrange_to_monomial, pascal_row,
};
use casteljau::prelude::*;
use casteljau::{
    BezierCurve, BezierSpline, Error, Interval, LagrangeBasis, LagrangeCurve, Matrix, MonomialCurve,
};
use casteljau_tests::v2;
use proptest::prelude::*;

fn cubic() -> BezierCurve<DVec2> {
    BezierCurve::new(vec![v2(0.0, 0.0), v2(1.0, 2.0), v2(3.0, 2.0), v2(2.0, 0.0)]).unwrap()
}

fn seg(points: Vec<DVec2>, a: f64, b: f64) -> BezierCurve<DVec2> {
    BezierCurve::with_interval(points, Interval::new(a, b).unwrap()).unwrap()
}

#[test]
fn empty_inputs() {
    assert!(matches!(
        BezierCurve::<DVec2>::new(vec![]),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        MonomialCurve::<f64>::new(vec![]),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        LagrangeBasis::new(vec![]),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        FunctionBezier::new(vec![], Interval::UNIT),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        blossom_monomial::<f64>(&[], &[]),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        blossom_bezier::<f64>(&[], Interval::UNIT, &[]),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        bernstein_roots(&[], 1e-9),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        BezierSpline::<DVec2>::new(vec![]),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        BernsteinTable::new(3, vec![]),
        Err(Error::TooShort { got: 0, .. })
    ));
    assert!(matches!(
        lagrange_to_monomial(&[]),
        Err(Error::TooShort { got: 0, .. })
    ));
}

#[test]
fn non_finite_coordinates_and_parameters() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            BezierCurve::new(vec![v2(0.0, 0.0), v2(bad, 1.0)]),
            Err(Error::NonFinite { index: Some(1), .. })
        ));
        assert!(matches!(
            MonomialCurve::new(vec![bad]),
            Err(Error::NonFinite { .. })
        ));
        let mut c = cubic();
        assert!(matches!(
            c.set_point(1, v2(0.0, bad)),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            c.insert_point(1, v2(bad, 0.0)),
            Err(Error::NonFinite { .. })
        ));
        assert_eq!(c, cubic(), "a refused edit leaves the curve as it was");
        assert!(matches!(c.eval_checked(bad), Err(Error::NonFinite { .. })));
        assert!(matches!(c.de_casteljau(bad), Err(Error::NonFinite { .. })));
        assert!(matches!(c.subdivide(bad), Err(Error::NonFinite { .. })));
        assert!(matches!(
            c.blossom(&[0.0, bad, 1.0]),
            Err(Error::NonFinite { .. })
        ));
        let mut out = [DVec2::ZERO; 2];
        assert!(matches!(
            c.eval_many(&[0.5, bad], &mut out),
            Err(Error::NonFinite { index: Some(1), .. })
        ));
        assert!(matches!(c.map(|p| p * bad), Err(Error::NonFinite { .. })));
        let mut b = [0.0; 4];
        assert!(matches!(
            bernstein_all(3, bad, &mut b),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            bernstein_deriv_all(3, 1, bad, Interval::UNIT, &mut b),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            LagrangeBasis::new(vec![0.0, bad]),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            LagrangeCurve::new(vec![0.0, 1.0], vec![0.0, bad]),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            Hyperplane::new(v2(1.0, bad), 0.0),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            Hyperplane::new(v2(1.0, 0.0), bad),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            bernstein_roots(&[1.0, bad], 1e-9),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(tension_matrix(bad), Err(Error::NonFinite { .. })));
        assert!(matches!(
            BezierCurve::cubic_with_tension(
                v2(0.0, 0.0),
                v2(1.0, 1.0),
                v2(2.0, 1.0),
                v2(3.0, 0.0),
                bad
            ),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            Matrix::from_rows(1, 1, vec![bad]),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            BernsteinTable::new(2, vec![0.0, bad]),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            catmull_rom(
                &[v2(0.0, 0.0), v2(1.0, bad)],
                &[0.0, 1.0],
                CatmullRomEnds::Natural,
                CatmullRomTangents::Lecture
            ),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            catmull_rom(
                &[v2(0.0, 0.0), v2(1.0, 1.0)],
                &[0.0, bad],
                CatmullRomEnds::Natural,
                CatmullRomTangents::Lecture
            ),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            interpolating_bezier(&[v2(0.0, 0.0), v2(1.0, 1.0)], &[bad, 1.0]),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            c.ck_continuation(bad, 1),
            Err(Error::NonFinite { .. })
        ));
        assert!(matches!(
            BezierSpline::from_joined_points(&[v2(0.0, 0.0), v2(1.0, bad)], 1, &[0.0, 1.0]),
            Err(Error::NonFinite { .. })
        ));
    }
}

#[test]
fn empty_or_reversed_intervals() {
    assert!(matches!(
        Interval::new(1.0, 1.0),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        Interval::new(2.0, 1.0),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        Interval::new(f64::NAN, 1.0),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        Interval::new(0.0, f64::INFINITY),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        Interval::new(-f64::MAX, f64::MAX),
        Err(Error::InvalidInterval { .. })
    ));
    let c = cubic();
    assert!(matches!(
        c.restrict(0.5, 0.5),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        c.restrict(0.7, 0.2),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        c.restrict_to_unit(f64::NAN, 0.2),
        Err(Error::InvalidInterval { .. })
    ));
    // a split must leave two non-empty pieces
    for u in [0.0, 1.0, -0.5, 1.5] {
        assert!(matches!(
            c.subdivide(u),
            Err(Error::ParameterOutOfRange { .. })
        ));
    }
    assert!(matches!(
        c1_join_point(v2(0.0, 0.0), v2(1.0, 0.0), 3, 3, 0.0, 1.0),
        Err(Error::InvalidInterval { .. })
    ));
    assert!(matches!(
        c1_previous_point(v2(0.0, 0.0), v2(1.0, 0.0), 3, 3, 1.0, -1.0),
        Err(Error::InvalidInterval { .. })
    ));
}

#[test]
fn tolerances_must_be_positive() {
    let c = cubic();
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            c.flatten(tol),
            Err(Error::InvalidTolerance { .. })
        ));
        assert!(matches!(
            bernstein_roots(&[1.0, -1.0], tol),
            Err(Error::InvalidTolerance { .. })
        ));
        let h = Hyperplane::line_through(v2(0.0, 1.0), v2(1.0, 1.0)).unwrap();
        assert!(matches!(
            c.hyperplane_intersections(&h, tol),
            Err(Error::InvalidTolerance { .. })
        ));
        let s = BezierSpline::new(vec![
            seg(vec![v2(0.0, 0.0), v2(1.0, 0.0)], 0.0, 1.0),
            seg(vec![v2(1.0, 0.0), v2(2.0, 0.0)], 1.0, 2.0),
        ])
        .unwrap();
        assert!(matches!(
            s.is_ck(0, 1, tol),
            Err(Error::InvalidTolerance { .. })
        ));
        assert!(matches!(
            s.continuity(0, tol),
            Err(Error::InvalidTolerance { .. })
        ));
    }
    // a tolerance far below f64 resolution for the curve's size
    let big = BezierCurve::new(vec![v2(0.0, 0.0), v2(1e10, 1e10), v2(2e10, 0.0)]).unwrap();
    assert!(matches!(
        big.flatten(1e-300),
        Err(Error::ToleranceTooSmall { .. })
    ));
}

#[test]
fn impossible_degree_changes() {
    let point = BezierCurve::new(vec![v2(1.0, 1.0)]).unwrap();
    assert!(matches!(
        point.reduce(),
        Err(Error::InvalidDegree { degree: 0, .. })
    ));
    let line = BezierCurve::new(vec![v2(0.0, 0.0), v2(1.0, 1.0)]).unwrap();
    assert!(matches!(
        line.reduce_keep_ends(),
        Err(Error::InvalidDegree { degree: 1, .. })
    ));
    assert!(line.reduce().is_ok());
    assert!(matches!(
        line.elevate_by(usize::MAX),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        line.elevate_by(casteljau::curve::bezier::MAX_ELEVATED_DEGREE),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        line.ck_continuation(2.0, 2),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        c1_join_point(v2(0.0, 0.0), v2(1.0, 0.0), 0, 3, 1.0, 1.0),
        Err(Error::InvalidDegree { .. })
    ));
}

#[test]
fn splines_whose_intervals_do_not_chain() {
    let a = seg(vec![v2(0.0, 0.0), v2(1.0, 0.0)], 0.0, 1.0);
    let gap = seg(vec![v2(1.0, 0.0), v2(2.0, 0.0)], 1.5, 2.0);
    let overlap = seg(vec![v2(1.0, 0.0), v2(2.0, 0.0)], 0.5, 2.0);
    assert!(matches!(
        BezierSpline::new(vec![a.clone(), gap]),
        Err(Error::DoesNotChain {
            what: "segment intervals",
            index: 1
        })
    ));
    assert!(matches!(
        BezierSpline::new(vec![a.clone(), overlap]),
        Err(Error::DoesNotChain {
            what: "segment intervals",
            index: 1
        })
    ));
    let pts = [v2(0.0, 0.0), v2(1.0, 0.0), v2(2.0, 0.0)];
    assert!(matches!(
        BezierSpline::from_joined_points(&pts, 1, &[0.0, 1.0, 1.0]),
        Err(Error::NotIncreasing { index: 2, .. })
    ));
    assert!(matches!(
        BezierSpline::from_joined_points(&pts, 1, &[0.0]),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        BezierSpline::from_joined_points(&pts, 2, &[0.0, 1.0, 2.0]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        BezierSpline::from_joined_points(&pts, 0, &[0.0, 1.0]),
        Err(Error::InvalidDegree { .. })
    ));
    assert!(matches!(
        BezierSpline::cubic_c2_from_de_boor(&pts, &[0.0, 1.0]),
        Err(Error::LengthMismatch { .. })
    ));
    let b = seg(vec![v2(1.0, 0.0), v2(2.0, 0.0)], 1.0, 2.0);
    let mut s = BezierSpline::new(vec![a, b]).unwrap();
    assert!(matches!(
        s.is_ck(1, 0, 1e-9),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(s.a_frame(0), Err(Error::InvalidDegree { .. })));
    assert!(matches!(s.make_ck(0, 2), Err(Error::InvalidDegree { .. })));
    assert!(matches!(
        s.make_ck(3, 0),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        s.extend_ck(3.0, 1, &[v2(0.0, 0.0)]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        s.extend_ck(1.5, 1, &[]),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        s.extend_ck(3.0, 2, &[]),
        Err(Error::InvalidDegree { .. })
    ));
    assert_eq!(s.len(), 2, "refused edits leave the spline as it was");
}

#[test]
fn wrong_lengths_and_indices() {
    let c = cubic();
    let mut out = [DVec2::ZERO; 3];
    assert!(matches!(
        c.eval_many(&[0.0, 1.0], &mut out),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        c.blossom(&[0.0, 1.0]),
        Err(Error::LengthMismatch {
            expected: 3,
            got: 2,
            ..
        })
    ));
    assert!(matches!(
        blossom_monomial(&[1.0, 2.0], &[]),
        Err(Error::LengthMismatch { .. })
    ));
    let mut b = [0.0; 3];
    assert!(matches!(
        bernstein_all(3, 0.5, &mut b),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        pascal_row(3, &mut b),
        Err(Error::LengthMismatch { .. })
    ));
    let mut cc = cubic();
    assert!(matches!(
        cc.set_point(4, DVec2::ZERO),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        cc.insert_point(5, DVec2::ZERO),
        Err(Error::IndexOutOfRange { .. })
    ));
    assert!(matches!(
        cc.remove_point(4),
        Err(Error::IndexOutOfRange { .. })
    ));
    let mut p = BezierCurve::new(vec![1.0]).unwrap();
    assert!(matches!(p.remove_point(0), Err(Error::TooShort { .. })));
    assert!(matches!(c.sample_uniform(1), Err(Error::TooShort { .. })));
    assert!(matches!(
        c.sample_uniform(usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    assert!(matches!(
        c.subdivide_to_depth(21),
        Err(Error::ParameterOutOfRange { .. })
    ));
    assert!(matches!(
        c.forward_differences(0),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        BernsteinTable::uniform(3, 0),
        Err(Error::TooShort { .. })
    ));
    assert!(matches!(
        BernsteinTable::uniform(3, usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    let t = BernsteinTable::uniform(2, 4).unwrap();
    assert!(matches!(
        t.eval_into(&c, &mut [DVec2::ZERO; 5]),
        Err(Error::LengthMismatch { .. })
    ));
    let q = BezierCurve::new(vec![DVec2::ZERO, DVec2::X, DVec2::Y]).unwrap();
    assert!(matches!(
        t.eval_into(&q, &mut [DVec2::ZERO; 4]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        LagrangeCurve::new(vec![0.0, 1.0], vec![1.0]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        Matrix::from_rows(2, 2, vec![1.0]),
        Err(Error::LengthMismatch { .. })
    ));
    let m = Matrix::from_rows(2, 2, vec![1.0, 2.0, 3.0, 4.0]).unwrap();
    assert!(matches!(m.apply(&[1.0]), Err(Error::LengthMismatch { .. })));
    assert!(matches!(m.solve(&[1.0]), Err(Error::LengthMismatch { .. })));
    assert!(matches!(
        m.mul(&Matrix::from_rows(1, 1, vec![1.0]).unwrap()),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        Matrix::identity(usize::MAX),
        Err(Error::TooLarge { .. })
    ));
    // a product of dimensions that wraps around is refused, not accepted
    assert!(matches!(
        Matrix::from_rows(usize::MAX, 2, vec![]),
        Err(Error::TooLarge { .. })
    ));
}

#[test]
fn matrices_read_from_json_are_validated() {
    for bad in [
        r#"{"rows":1,"cols":3,"data":[]}"#,
        r#"{"rows":2,"cols":2,"data":[1.0,2.0,3.0]}"#,
        r#"{"rows":9223372036854775808,"cols":2,"data":[]}"#,
    ] {
        assert!(serde_json::from_str::<Matrix>(bad).is_err(), "{bad}");
    }
    let m: Matrix = serde_json::from_str(r#"{"rows":1,"cols":2,"data":[1.0,2.0]}"#).unwrap();
    assert_eq!(m.get(0, 1), 2.0);
    assert_eq!(
        serde_json::to_string(&m).unwrap(),
        r#"{"rows":1,"cols":2,"data":[1.0,2.0]}"#
    );
}

#[test]
fn duplicate_nodes_and_singular_systems() {
    assert!(matches!(
        LagrangeBasis::new(vec![0.0, 1.0, 0.0]),
        Err(Error::Coincident {
            what: "nodes",
            index: 2
        })
    ));
    assert!(matches!(
        lagrange_to_monomial(&[0.5, 0.5]),
        Err(Error::Coincident {
            what: "nodes",
            index: 1
        })
    ));
    assert!(matches!(
        bernstein_to_lagrange(&[0.5, 0.5], Interval::UNIT),
        Err(Error::Coincident { .. })
    ));
    let singular = Matrix::from_rows(2, 2, vec![1.0, 2.0, 2.0, 4.0]).unwrap();
    assert!(matches!(
        singular.solve(&[1.0, 1.0]),
        Err(Error::Singular { .. })
    ));
    assert!(matches!(singular.inverse(), Err(Error::Singular { .. })));
    assert!(matches!(
        interpolating_bezier(
            &[v2(0.0, 0.0), v2(1.0, 1.0), v2(2.0, 0.0)],
            &[0.0, 0.5, 0.5]
        ),
        Err(Error::NotIncreasing { index: 2, .. })
    ));
    assert!(matches!(
        interpolating_bezier(&[v2(0.0, 0.0)], &[0.0]),
        Err(Error::TooShort { .. })
    ));
    let pts = [v2(0.0, 0.0), v2(1.0, 1.0), v2(2.0, 0.0)];
    assert!(matches!(
        catmull_rom(
            &pts,
            &[0.0, 2.0, 1.0],
            CatmullRomEnds::Natural,
            CatmullRomTangents::Secant
        ),
        Err(Error::NotIncreasing { index: 2, .. })
    ));
    assert!(matches!(
        catmull_rom(
            &pts,
            &[0.0, 1.0, 2.0],
            CatmullRomEnds::Closed,
            CatmullRomTangents::Lecture
        ),
        Err(Error::LengthMismatch { expected: 4, .. })
    ));
    assert!(matches!(
        catmull_rom(
            &pts[..1],
            &[0.0],
            CatmullRomEnds::Natural,
            CatmullRomTangents::Lecture
        ),
        Err(Error::TooShort { .. })
    ));
}

#[test]
fn degenerate_geometry() {
    assert!(matches!(
        Hyperplane::new(v2(0.0, 0.0), 1.0),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        Hyperplane::line_through(v2(1.0, 1.0), v2(1.0, 1.0)),
        Err(Error::Degenerate { .. })
    ));
    let on_line = BezierCurve::new(vec![v2(0.0, 1.0), v2(3.0, 1.0), v2(5.0, 1.0)]).unwrap();
    let h = Hyperplane::line_through(v2(0.0, 1.0), v2(1.0, 1.0)).unwrap();
    assert!(matches!(
        on_line.hyperplane_intersections(&h, 1e-12),
        Err(Error::Degenerate { .. })
    ));
    assert!(matches!(
        bernstein_roots(&[0.0, 0.0, 0.0], 1e-12),
        Err(Error::Degenerate { .. })
    ));
}

#[test]
fn overflow_is_reported() {
    assert!(matches!(
        binomial_u64(68, 34),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(matches!(
        chapter_basis_matrix(37),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(chapter_basis_matrix(36).is_ok());
    assert!(matches!(
        chapter_basis_matrix(usize::MAX),
        Err(Error::NumericOverflow { .. })
    ));
    let huge = BezierCurve::new(vec![DVec3::splat(-f64::MAX), DVec3::splat(f64::MAX)]).unwrap();
    assert!(matches!(
        huge.eval_checked(2.0),
        Err(Error::NumericOverflow { .. })
    ));
    assert!(matches!(
        huge.restrict(0.0, 3.0),
        Err(Error::NumericOverflow { .. })
    ));
    let mut out = [DVec3::ZERO];
    assert!(matches!(
        huge.eval_many(&[-1.0], &mut out),
        Err(Error::NumericOverflow { .. })
    ));
    let wide = BezierCurve::new(vec![-f64::MAX, f64::MAX, -f64::MAX]).unwrap();
    assert!(matches!(wide.elevate(), Err(Error::NumericOverflow { .. })));
    assert!(matches!(
        wide.flatten(1.0),
        Err(Error::ToleranceTooSmall { .. })
    ));
}

#[test]
fn corrupt_serialized_curves_are_rejected() {
    let ok: BezierCurve<DVec2> =
        serde_json::from_str(r#"{"points":[[0,0],[1,1]],"interval":[0,2]}"#).unwrap();
    assert_eq!(ok.domain().end(), 2.0);
    assert!(
        serde_json::from_str::<BezierCurve<DVec2>>(r#"{"points":[],"interval":[0,1]}"#).is_err()
    );
    assert!(
        serde_json::from_str::<BezierCurve<DVec2>>(r#"{"points":[[0,0]],"interval":[1,0]}"#)
            .is_err()
    );
    assert!(
        serde_json::from_str::<BezierCurve<DVec2>>(r#"{"points":[[0,0]],"interval":[0]}"#).is_err()
    );
    assert!(serde_json::from_str::<LagrangeBasis>("[0.0, 0.0]").is_err());
    let spline =
        r#"[{"points":[[0,0],[1,0]],"interval":[0,1]},{"points":[[1,0],[2,0]],"interval":[2,3]}]"#;
    assert!(serde_json::from_str::<BezierSpline<DVec2>>(spline).is_err());
    // round trip
    let c = BezierCurve::with_interval(
        vec![v2(0.1, 0.2), v2(1.0 / 3.0, 7.0)],
        Interval::new(-1.0, 0.5).unwrap(),
    )
    .unwrap();
    let back: BezierCurve<DVec2> =
        serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
    assert_eq!(back, c);
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1e3..1e3f64,
        1 => prop::num::f64::ANY,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::MAX),
        1 => Just(0.0),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Arbitrary floats (NaN, infinities, huge values) never make a function
    /// panic, and what a validated operation returns is finite.
    #[test]
    fn no_panics_and_no_silent_nan(
        coords in prop::collection::vec(any_f64(), 0..14),
        a in any_f64(),
        b in any_f64(),
        k in 0usize..6,
    ) {
        let pts: Vec<DVec2> = coords.chunks_exact(2).map(|c| v2(c[0], c[1])).collect();
        let finite = |v: &[DVec2]| v.iter().all(|p| p.is_finite());
        if let Ok(c) = BezierCurve::new(pts.clone()) {
            if let Ok(p) = c.eval_checked(a) { prop_assert!(p.is_finite()); }
            if let Ok((l, r)) = c.subdivide(a) { prop_assert!(finite(l.points()) && finite(r.points())); }
            if let Ok(r) = c.restrict(a, b) { prop_assert!(finite(r.points())); }
            if let Ok(e) = c.elevate_by(k) { prop_assert!(finite(e.points())); }
            if let Ok(r) = c.reduce() { prop_assert!(finite(r.curve.points()) && !r.error.is_nan()); }
            if let Ok(r) = c.reduce_keep_ends() { prop_assert!(finite(r.curve.points()) && !r.error.is_nan()); }
            if let Ok(f) = c.flatten(a.abs()) { prop_assert!(finite(&f)); }
            if let Ok(s) = c.de_casteljau(a) { prop_assert!(s.level(0).len() == c.points().len()); }
            let _ = c.blossom(&vec![a; c.degree()]);
            let _ = c.bounding_box().unwrap();
            let _ = c.convex_hull();
            let _ = c.subdivide_to_depth(k);
            if let Ok(fd) = c.forward_differences(k + 1) { let _ = fd.count(); }
            if let Ok(h) = Hyperplane::new(v2(a, b), a) {
                let _ = c.polygon_crossings(&h);
                let _ = c.hyperplane_intersections(&h, 1e-9);
            }
            let mut out = vec![DVec2::ZERO; 3];
            if c.eval_many(&[a, b, 0.5], &mut out).is_ok() { prop_assert!(finite(&out)); }
            if let Ok(m) = c.to_monomial() { prop_assert!(finite(m.coeffs())); }
            let _ = c.ck_continuation(b, k);
        }
        if pts.len() >= 2 {
            let params: Vec<f64> = (0..pts.len()).map(|i| i as f64 * a.abs().max(1e-3)).collect();
            if let Ok(s) = catmull_rom(&pts, &params, CatmullRomEnds::Natural, CatmullRomTangents::Secant) {
                for seg in s.segments() { prop_assert!(finite(seg.points())); }
            }
            if let Ok(c) = interpolating_bezier(&pts, &params) { prop_assert!(finite(c.points())); }
        }
        let xs: Vec<f64> = coords.clone();
        if let Ok(l) = LagrangeBasis::new(xs.clone()) { let _ = l.eval(k, a); }
        let _ = bernstein_roots(&xs, a.abs());
        let _ = lagrange_to_monomial(&xs);
        let _ = casteljau::poly::bernstein(k * 1000, k, a);
    }
}

#[test]
fn huge_coordinates_evaluate_in_batches_as_one_by_one() {
    // near f64::MAX the binomially scaled points of the batch path overflow;
    // the batch then falls back to de Casteljau instead of failing
    for n in [2usize, 3, 5, 8] {
        let pts: Vec<f64> = (0..=n)
            .map(|i| if i % 2 == 0 { 1.7e308 } else { -1.7e308 })
            .collect();
        let c = BezierCurve::new(pts).unwrap();
        let u: Vec<f64> = (0..=10).map(|k| f64::from(k) / 10.0).collect();
        let mut out = vec![0.0; u.len()];
        c.eval_many(&u, &mut out).unwrap();
        for (x, p) in u.iter().zip(&out) {
            assert!(p.is_finite());
            assert!(
                (p - c.eval(*x)).abs() <= 1e-12 * 1.7e308,
                "n = {n}, u = {x}"
            );
        }
    }
    // extrapolation far outside still reports the overflow
    let c = BezierCurve::new(vec![0.0, 1e300, -1e300, 1e300, 0.0]).unwrap();
    let mut out = [0.0];
    assert!(matches!(
        c.eval_many(&[1e10], &mut out),
        Err(Error::NumericOverflow { .. })
    ));
}

#[test]
fn tight_boxes_of_curves_near_f64_max() {
    // the hodograph's differences overflow; the box's extrema do not move
    let big = f64::MAX;
    let c = BezierCurve::new(vec![v2(big, 0.0), v2(-big, 1.0), v2(big, 0.0)]).unwrap();
    let b = c.bounding_box().unwrap();
    assert_eq!(b.max.x, big);
    // x(t) = big (1 − 2t)²: its minimum 0 at t = 1/2, found as a root
    assert!(b.min.x.abs() <= big * 1e-15);
    assert!((b.max.y - 0.5).abs() < 1e-15);
    let r = casteljau::RationalBezierCurve::new(
        vec![v2(big / 4.0, 0.0), v2(-big / 4.0, 1.0), v2(big / 4.0, 0.0)],
        vec![1.0, 2.0, 1.0],
    )
    .unwrap();
    assert!(r.bounding_box().unwrap().max.y > 0.5);
}
