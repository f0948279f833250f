//! casteljau's B-spline and NURBS surfaces against geomdl (data:
//! tests/data/surface_reference.json, made by
//! tests/data/gen_surface_reference.py) and OpenCASCADE (the same cases
//! evaluated by `Geom_BSplineSurface::D2`, tests/data/occ_surface_reference.json
//! from tests/data/gen_occ_surface_reference.py): points, the six partials
//! of total order at most 2 and the unit normal at every parameter pair, at
//! 1e-12 relative to each case's size. All take right limits at interior
//! knots.

use casteljau::KnotVector;
use casteljau::glam::DVec3;
use casteljau::surface::{BSplineSurface, NurbsSurface, ParamSurfaceDeriv, surface_normal};
use serde::Deserialize;

#[derive(Clone, Deserialize)]
struct Case {
    id: String,
    degree_u: usize,
    degree_v: usize,
    knots_u: Vec<f64>,
    knots_v: Vec<f64>,
    points: Vec<[f64; 3]>,
    weights: Option<Vec<f64>>,
    params: Vec<[f64; 2]>,
    partials: Vec<[[f64; 3]; 6]>,
    normals: Vec<[f64; 3]>,
}

#[derive(Deserialize)]
struct Reference {
    generator: serde_json::Value,
    bspline: Vec<Case>,
    nurbs: Vec<Case>,
}

fn reference() -> Reference {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/surface_reference.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Checks one case through the trait, whatever the surface type.
fn check(c: &Case, s: &dyn ParamSurfaceDeriv<Point = DVec3>) {
    // the scale of a case: its largest coordinate or derivative, at least 1
    let scale = c
        .partials
        .iter()
        .flatten()
        .flatten()
        .chain(c.points.iter().flatten())
        .fold(1.0f64, |m, v| m.max(v.abs()));
    let mut got = [DVec3::ZERO; 6];
    for (k, [u, v]) in c.params.iter().enumerate() {
        s.derivs(*u, *v, 2, &mut got).unwrap();
        for (d, (g, w)) in got.iter().zip(&c.partials[k]).enumerate() {
            let err = (*g - DVec3::from_array(*w)).abs().max_element();
            assert!(
                err <= 1e-12 * scale,
                "{} at ({u}, {v}), partial {d}: {g} vs {w:?} (error {err:e})",
                c.id
            );
        }
        let n = surface_normal(s, *u, *v).unwrap();
        let err = (n - DVec3::from_array(c.normals[k])).abs().max_element();
        assert!(
            err <= 1e-12,
            "{} normal at ({u}, {v}): {n} vs {:?}",
            c.id,
            c.normals[k]
        );
    }
}

fn knots(c: &Case) -> (KnotVector, KnotVector) {
    (
        KnotVector::new(c.knots_u.clone(), c.degree_u).unwrap(),
        KnotVector::new(c.knots_v.clone(), c.degree_v).unwrap(),
    )
}

#[test]
fn bspline_surfaces_match_geomdl() {
    let r = reference();
    assert!(r.generator["geomdl"].is_string());
    assert!(r.bspline.len() >= 16);
    // the cases cover unclamped knots and double interior knots
    assert!(r.bspline.iter().any(|c| c.knots_u[0] != c.knots_u[1]));
    for c in &r.bspline {
        let (ku, kv) = knots(c);
        let s = BSplineSurface::new(
            ku,
            kv,
            c.points.iter().map(|p| DVec3::from_array(*p)).collect(),
        )
        .unwrap();
        check(c, &s);
        // the grid evaluation agrees with the points
        let us: Vec<f64> = c.params.iter().map(|p| p[0]).collect();
        let mut g = vec![DVec3::ZERO; us.len()];
        s.eval_grid(&us, &[c.params[0][1]], &mut g).unwrap();
        for (k, &u) in us.iter().enumerate() {
            let want = DVec3::from_array(c.partials[k][0]);
            let p = s.eval(u, c.params[0][1]);
            assert!(
                (g[k] - p).abs().max_element() <= 1e-12 * (1.0 + p.abs().max_element()),
                "{} grid {k}",
                c.id
            );
            if c.params[k][1] == c.params[0][1] {
                assert!(
                    (g[k] - want).abs().max_element() <= 1e-12 * (1.0 + want.abs().max_element())
                );
            }
        }
    }
}

#[test]
fn nurbs_surfaces_match_geomdl() {
    let r = reference();
    assert!(r.nurbs.len() >= 16);
    for c in &r.nurbs {
        let (ku, kv) = knots(c);
        let w = c.weights.clone().unwrap();
        let s = NurbsSurface::new(
            ku,
            kv,
            c.points.iter().map(|p| DVec3::from_array(*p)).collect(),
            w,
        )
        .unwrap();
        check(c, &s);
    }
}

#[derive(Deserialize)]
struct OccCase {
    id: String,
    partials: Vec<[[f64; 3]; 6]>,
}

#[derive(Deserialize)]
struct OccReference {
    generator: serde_json::Value,
    bspline: Vec<OccCase>,
    nurbs: Vec<OccCase>,
}

#[test]
fn surfaces_match_opencascade() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/occ_surface_reference.json"
    );
    let occ: OccReference = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert!(occ.generator["ocp"].is_string());
    let r = reference();
    for (cases, occ_cases, rational) in [
        (&r.bspline, &occ.bspline, false),
        (&r.nurbs, &occ.nurbs, true),
    ] {
        assert_eq!(cases.len(), occ_cases.len());
        for (c, o) in cases.iter().zip(occ_cases) {
            assert_eq!(c.id, o.id);
            // the case with OpenCASCADE's partials in place of geomdl's
            let case = Case {
                partials: o.partials.clone(),
                ..c.clone()
            };
            let (ku, kv) = knots(c);
            let pts: Vec<DVec3> = c.points.iter().map(|p| DVec3::from_array(*p)).collect();
            if rational {
                check(
                    &case,
                    &NurbsSurface::new(ku, kv, pts, c.weights.clone().unwrap()).unwrap(),
                );
            } else {
                check(&case, &BSplineSurface::new(ku, kv, pts).unwrap());
            }
        }
    }
}
