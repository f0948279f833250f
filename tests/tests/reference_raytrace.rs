//! Rays against patches beside OpenCASCADE (data:
//! tests/data/occ_ray_reference.json, made by
//! tests/data/gen_occ_ray_reference.py): `GeomAPI_IntCS` on 10,000 rays
//! through, near and tangent to polynomial and rational Bézier patches and
//! B-spline and NURBS surfaces.
//!
//! Every hit either side reports is checked against its surface: a hit
//! whose surface point lies within 1e-9 of the ray is real. Away from
//! tangency both find the same real hits, with the same parameters at
//! 1e-9. Where they disagree the test says which is right: every real hit
//! OpenCASCADE finds we find too; the hits we find that it does not are
//! real (it misses some near a patch's border and at double roots); its
//! hits that are not within 1e-9 of the ray all lie on grazing rays, within
//! its own tolerance (1e-7, `Precision::Confusion`) of them, where the
//! surface comes no nearer than that: points of near contact, not hits. A
//! grazing ray touches the surface in a double root: the surface stays
//! within 1e-9 of the ray along a stretch about √(1e-9 / κ) long (κ its
//! curvature along the ray), any point of which is the hit, so there the
//! two need only find real hits in the same stretch (1e-2 apart at most).

use casteljau::curve::bspline::KnotVector;
use casteljau::glam::{DVec2, DVec3};
use casteljau::raytrace::{Hit, Ray, RayIntersect};
use casteljau::surface::{
    BSplineSurface, BezierPatch, NurbsSurface, ParamSurface, RationalBezierPatch,
};
use serde::Deserialize;

#[derive(Deserialize)]
struct RayCase {
    kind: String,
    origin: [f64; 3],
    direction: [f64; 3],
    hits: Vec<[f64; 3]>,
}

#[derive(Deserialize)]
struct SurfaceCase {
    id: String,
    kind: String,
    rows: usize,
    cols: usize,
    points: Vec<[f64; 3]>,
    weights: Option<Vec<f64>>,
    degree_u: Option<usize>,
    degree_v: Option<usize>,
    knots_u: Option<Vec<f64>>,
    knots_v: Option<Vec<f64>>,
    rays: Vec<RayCase>,
}

#[derive(Deserialize)]
struct Reference {
    surfaces: Vec<SurfaceCase>,
}

/// A surface to trace and to evaluate.
trait Traced: RayIntersect + ParamSurface<Point = DVec3> {}
impl<T: RayIntersect + ParamSurface<Point = DVec3>> Traced for T {}

fn surface(c: &SurfaceCase) -> Box<dyn Traced> {
    let pts: Vec<DVec3> = c.points.iter().map(|p| DVec3::from_array(*p)).collect();
    match (c.kind.as_str(), &c.weights) {
        ("bezier", None) => Box::new(BezierPatch::from_net(c.rows, c.cols, pts).unwrap()),
        ("bezier", Some(w)) => {
            Box::new(RationalBezierPatch::from_nets(c.rows, c.cols, pts, w.clone()).unwrap())
        }
        (_, w) => {
            let ku = KnotVector::new(c.knots_u.clone().unwrap(), c.degree_u.unwrap()).unwrap();
            let kv = KnotVector::new(c.knots_v.clone().unwrap(), c.degree_v.unwrap()).unwrap();
            match w {
                None => Box::new(BSplineSurface::new(ku, kv, pts).unwrap()),
                Some(w) => Box::new(NurbsSurface::new(ku, kv, pts, w.clone()).unwrap()),
            }
        }
    }
}

/// The distance from the surface point at `uv` to the ray's line.
fn off_ray(s: &dyn Traced, r: &Ray, uv: DVec2) -> f64 {
    let p = s.eval(uv.x, uv.y);
    (p - r.at(r.param_of(p))).length()
}

#[test]
fn hits_agree_with_opencascade() {
    let data: Reference =
        serde_json::from_str(include_str!("../data/occ_ray_reference.json")).unwrap();
    let (mut rays, mut same, mut theirs_missed, mut theirs_wrong) = (0, 0, 0, 0);
    for c in &data.surfaces {
        let s = surface(c);
        for (k, ray) in c.rays.iter().enumerate() {
            rays += 1;
            let r = Ray::new(
                DVec3::from_array(ray.origin),
                DVec3::from_array(ray.direction),
            )
            .unwrap();
            let ours: Vec<Hit> = s.intersect_ray(&r, 1e-12).unwrap();
            for h in &ours {
                // ours are real, and polished
                assert!(off_ray(&*s, &r, h.uv) <= 1e-10, "{} ray {k}: {h:?}", c.id);
                assert!((s.eval(h.uv.x, h.uv.y) - h.point).length() <= 1e-12);
            }
            let grazing = ray.kind == "grazing";
            // along a grazing ray the surface stays within 1e-9 of it over
            // a stretch about √(1e-9 / κ) long: any point of it is the hit
            let close = if grazing { 1e-2 } else { 1e-9 };
            let mut matched = vec![false; ours.len()];
            for &[u, v, w] in &ray.hits {
                let uv = DVec2::new(u, v);
                let off = off_ray(&*s, &r, uv);
                if off > 1e-9 {
                    // OpenCASCADE stops at its own tolerance (1e-7,
                    // Precision::Confusion): on grazing rays it reports
                    // points the surface only comes within 1e-7 of
                    assert!(grazing && off <= 1e-7, "{} ray {k}: off by {off:e}", c.id);
                    theirs_wrong += 1;
                    continue;
                }
                let m = ours.iter().position(|h| {
                    (h.uv - uv).abs().max_element() <= close && (h.t - w).abs() <= close
                });
                match m {
                    Some(i) => {
                        matched[i] = true;
                        same += 1;
                    }
                    None => panic!(
                        "{} ray {k} ({}): OpenCASCADE's real hit {uv} at t = {w} is missing from ours {ours:?}",
                        c.id, ray.kind
                    ),
                }
            }
            theirs_missed += matched.iter().filter(|m| !**m).count();
        }
    }
    eprintln!(
        "{rays} rays: {same} hits found by both, {theirs_missed} real hits OpenCASCADE misses, {theirs_wrong} of its hits on grazing rays farther than 1e-9 from them"
    );
    assert_eq!(rays, 10_000);
    assert!(same > 5_000, "{same}");
    // the disagreements are few: OpenCASCADE misses at most 2 % of ours
    assert!(theirs_missed * 50 <= same, "{theirs_missed} of {same}");
}
