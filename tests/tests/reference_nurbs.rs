//! casteljau's NURBS against geomdl (data: tests/data/nurbs_reference.json,
//! made by tests/data/gen_nurbs_reference.py), at 1e-12 relative to each
//! case's size. Both take right limits at interior knots.

use casteljau::curve::nurbs::NurbsCurve;
use casteljau::glam::{DVec2, DVec3};
use casteljau::{KnotVector, Projective};
use casteljau_tests::reference::{self, Nodes};

fn rows<V: Projective>(r: &Nodes) -> Vec<V> {
    r.iter().map(|x| V::from_coords(x)).collect()
}

fn scale(sets: &[&Nodes]) -> f64 {
    sets.iter()
        .flat_map(|s| s.iter().flatten())
        .fold(1.0f64, |m, v| m.max(v.abs()))
}

#[track_caller]
fn check<V: Projective>(id: &str, got: &[V], want: &Nodes, sc: f64) {
    let want: Vec<V> = rows(want);
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        let err = (*g - *w).max_abs();
        assert!(
            err <= 1e-12 * sc,
            "{id}[{k}]: {g:?} vs {w:?} (error {err:e})"
        );
    }
}

fn eval_case<V: Projective>(c: &reference::NurbsEvaluate) {
    let n = NurbsCurve::new(
        KnotVector::new(c.knots.clone(), c.degree).unwrap(),
        rows::<V>(&c.points),
        c.weights.clone(),
    )
    .unwrap();
    let vals: Vec<V> = c.u.iter().map(|&u| n.eval(u)).collect();
    check(&c.id, &vals, &c.values, scale(&[&c.points, &c.values]));
    let mut batch = vec![V::zero(); c.u.len()];
    n.eval_many(&c.u, &mut batch).unwrap();
    check(&c.id, &batch, &c.values, scale(&[&c.points, &c.values]));
    let (mut d1, mut d2) = (Vec::new(), Vec::new());
    for &u in &c.u {
        let mut d = [V::zero(); 3];
        n.derivs_checked(u, &mut d).unwrap();
        d1.push(d[1]);
        d2.push(d[2]);
    }
    check(
        &format!("{} d1", c.id),
        &d1,
        &c.d1,
        scale(&[&c.points, &c.d1]),
    );
    check(
        &format!("{} d2", c.id),
        &d2,
        &c.d2,
        scale(&[&c.points, &c.d2]),
    );
}

#[test]
fn nurbs_evaluation_and_derivatives_match_geomdl() {
    let r = reference::nurbs();
    assert!(r.generator["geomdl"].is_string());
    assert!(r.evaluate.len() >= 20);
    for c in &r.evaluate {
        match c.points[0].len() {
            2 => eval_case::<DVec2>(c),
            3 => eval_case::<DVec3>(c),
            d => panic!("dimension {d}"),
        }
    }
}

#[test]
fn nurbs_circles_match_geomdl_and_lie_on_the_circle() {
    for c in &reference::nurbs().circles {
        let n = NurbsCurve::new(
            KnotVector::new(c.knots.clone(), c.degree).unwrap(),
            rows::<DVec2>(&c.points),
            c.weights.clone(),
        )
        .unwrap();
        let centre = DVec2::new(c.center[0], c.center[1]);
        let vals: Vec<DVec2> = c.u.iter().map(|&u| n.eval(u)).collect();
        check(&c.id, &vals, &c.values, scale(&[&c.points]));
        for p in &vals {
            assert!(
                ((*p - centre).length() - c.radius).abs()
                    <= 1e-14 * (c.radius + centre.length()) * 2.0,
                "{}",
                c.id
            );
        }
    }
    // ours: the same construction
    let ours = NurbsCurve::circle(DVec2::new(1.5, -2.0), 2.5).unwrap();
    let theirs = reference::nurbs()
        .circles
        .into_iter()
        .find(|c| c.points.len() == 9 && c.radius == 2.5)
        .unwrap();
    for (p, q) in ours.points().iter().zip(rows::<DVec2>(&theirs.points)) {
        assert!((*p - q).length() < 1e-15);
    }
}
