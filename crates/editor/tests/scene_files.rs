//! Damaged scene files: whatever a file holds, reading it gives a scene
//! whose every curve evaluates to finite points, or an error — never a
//! panic and never a half-read scene.

use casteljau_editor::document::gallery::gallery;
#[allow(unused_imports)]
use casteljau_editor::document::{BSplineObject, BezierObject, NurbsObject, SplineObject};
use casteljau_editor::{Scene, SceneObject};
use proptest::prelude::*;

fn finite_everywhere(s: &Scene) -> bool {
    s.objects.iter().all(|o| {
        // a surface: its points on a grid over its domain
        if let Some(s) = o.surface() {
            use casteljau::surface::ParamSurface as _;
            let (du, dv) = s.domain();
            return (0..=16).all(|a| {
                (0..=16).all(|b| {
                    let (u, v) = (
                        du.global(f64::from(a) / 16.0),
                        dv.global(f64::from(b) / 16.0),
                    );
                    s.eval(u, v).is_finite()
                })
            });
        }
        let d = o.domain();
        (0..=16).all(|k| {
            let u = d.global(f64::from(k) / 16.0);
            match o {
                SceneObject::SpaceCurve(BSplineObject { curve, .. }) => curve.eval(u).is_finite(),
                _ => casteljau_editor::draw::eval2(o, u).is_finite(),
            }
        })
    })
}

/// The byte offsets of the numbers in a JSON text.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'-' || b[i].is_ascii_digit() {
            let s = i;
            while i < b.len() && (b[i].is_ascii_digit() || b"-+.eE".contains(&b[i])) {
                i += 1;
            }
            out.push((s, i));
        } else {
            i += 1;
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn a_number_replaced_by_anything(pick in any::<prop::sample::Index>(), value in prop_oneof![
        Just("1e400".to_owned()), Just("-0".to_owned()), Just("0".to_owned()), Just("-1".to_owned()),
        Just("1e-320".to_owned()), Just("\"x\"".to_owned()), Just("null".to_owned()), Just("[]".to_owned()),
        any::<f64>().prop_map(|v| format!("{v:e}")), (0u32..40).prop_map(|v| v.to_string()),
    ]) {
        let text = gallery().to_json();
        let spans = numbers(&text);
        let (a, b) = spans[pick.index(spans.len())];
        let damaged = format!("{}{}{}", &text[..a], value, &text[b..]);
        if let Ok(scene) = Scene::from_json(&damaged) {
            prop_assert!(finite_everywhere(&scene));
        }
    }

    #[test]
    fn a_cut_or_a_deleted_byte(cut in any::<prop::sample::Index>(), drop in any::<prop::sample::Index>()) {
        let text = gallery().to_json();
        let at = cut.index(text.len());
        if text.is_char_boundary(at) {
            prop_assert!(Scene::from_json(&text[..at]).is_err(), "a truncated file was read");
        }
        let d = drop.index(text.len());
        if text.is_char_boundary(d) && text.is_char_boundary(d + 1) {
            let damaged = format!("{}{}", &text[..d], &text[d + 1..]);
            if let Ok(scene) = Scene::from_json(&damaged) {
                prop_assert!(finite_everywhere(&scene));
            }
        }
    }
}

/// A scene file of version 1, as the first editor wrote it: every later
/// editor must still open it.
const SCENE_V1: &str = include_str!("data/scene_v1.json");

#[test]
fn version_1_files_still_open() {
    let s = Scene::from_json(SCENE_V1).unwrap();
    let kinds: Vec<&str> = s
        .objects
        .iter()
        .map(|o| match o {
            SceneObject::Bezier(BezierObject { .. }) => "bezier",
            SceneObject::BezierSpline(SplineObject { .. }) => "bezier_spline",
            SceneObject::BSpline(BSplineObject { .. }) => "b_spline",
            SceneObject::Nurbs(NurbsObject { .. }) => "nurbs",
            SceneObject::SpaceCurve(BSplineObject { .. }) => "space_curve",
            SceneObject::Surface(_) => "surface",
            SceneObject::Interpolating(_) => "interpolating_surface",
            SceneObject::Gregory(_) => "gregory_patch",
            SceneObject::Hierarchical(_) => "hierarchical_surface",
            SceneObject::Triangular(_) => "triangular_patch",
            SceneObject::Scattered(_) => "scattered_data",
            SceneObject::Mesh(_) => "triangle_mesh",
        })
        .collect();
    assert_eq!(kinds, ["bezier", "b_spline", "nurbs", "space_curve"]);
    assert_eq!(s.objects[0].name(), "cubic Bézier");
    assert!(finite_everywhere(&s));
    // and it reads back the same after writing
    assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
}

#[test]
fn newer_and_foreign_files_are_refused_with_a_reason() {
    let newer = SCENE_V1.replacen("\"version\": 1", "\"version\": 7", 1);
    let e = Scene::from_json(&newer).unwrap_err().to_string();
    assert!(
        e.contains("newer casteljau") && e.contains("version 7"),
        "{e}"
    );
    let zero = SCENE_V1.replacen("\"version\": 1", "\"version\": 0", 1);
    assert!(
        Scene::from_json(&zero)
            .unwrap_err()
            .to_string()
            .contains("unsupported version 0")
    );
    let unversioned = SCENE_V1.replacen("\"version\": 1,", "", 1);
    assert!(
        Scene::from_json(&unversioned)
            .unwrap_err()
            .to_string()
            .contains("no version")
    );
    let foreign = SCENE_V1.replacen("casteljau-scene", "svg", 1);
    assert!(
        Scene::from_json(&foreign)
            .unwrap_err()
            .to_string()
            .contains("unknown format")
    );
    assert!(
        Scene::from_json("[1, 2]")
            .unwrap_err()
            .to_string()
            .contains("not a scene file")
    );
}

#[test]
fn surfaces_save_and_open_in_version_2_files() {
    use casteljau_editor::document::gallery;
    let mut s = Scene::from_json(SCENE_V1).unwrap();
    for o in [
        gallery::sphere(),
        gallery::torus(),
        gallery::surface_patch(),
    ] {
        s.objects.push(o.unwrap());
    }
    s.objects.push(gallery::interpolating_patch().unwrap());
    let text = s.to_json();
    assert!(text.contains("\"version\": 2") && text.contains("\"kind\": \"surface\""));
    assert!(text.contains("\"kind\": \"interpolating_surface\""));
    let back = Scene::from_json(&text).unwrap();
    assert_eq!(back, s);
    assert!(finite_everywhere(&back));
    // a surface whose first weight was edited to zero in the file is refused
    // the weights of the first surface (the NURBS circle's come before it)
    let surface = text.find("\"kind\": \"surface\"").unwrap();
    let at = surface + text[surface..].find("\"weights\": [").unwrap();
    let start = at + text[at..].find(|c: char| c.is_ascii_digit()).unwrap();
    let end = start + text[start..].find([',', '\n']).unwrap();
    let bad = format!("{}0.0{}", &text[..start], &text[end..]);
    assert!(matches!(
        Scene::from_json(&bad),
        Err(casteljau_editor::SceneError::Format(_))
    ));
}

#[test]
fn gregory_and_hierarchical_surfaces_are_saved_and_opened_and_damaged_ones_refused() {
    use casteljau_editor::document::gallery::{gregory_patch, hierarchical_patch};
    let mut scene = Scene::default();
    scene.objects.push(gregory_patch().unwrap());
    scene.objects.push(hierarchical_patch().unwrap());
    let text = scene.to_json();
    assert_eq!(Scene::from_json(&text).unwrap(), scene);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["scene"]["objects"][0]["kind"], "gregory_patch");
    assert_eq!(v["scene"]["objects"][1]["kind"], "hierarchical_surface");
    // a Gregory patch short of a point
    let mut bad = v.clone();
    bad["scene"]["objects"][0]["points"]
        .as_array_mut()
        .unwrap()
        .pop();
    let e = Scene::from_json(&bad.to_string()).unwrap_err().to_string();
    assert!(e.contains("20 points"), "{e}");
    // a level's region outside the domain, or an offset short
    let mut bad = v.clone();
    bad["scene"]["objects"][1]["levels"][0]["region_u"] = serde_json::json!([-1.0, 0.5]);
    assert!(Scene::from_json(&bad.to_string()).is_err());
    let mut bad = v;
    bad["scene"]["objects"][1]["levels"][0]["offsets"]
        .as_array_mut()
        .unwrap()
        .pop();
    let e = Scene::from_json(&bad.to_string()).unwrap_err().to_string();
    assert!(e.contains("offsets for a net"), "{e}");
}
