//! Damaged scene files: whatever a file holds, reading it gives a scene
//! whose every curve evaluates to finite points, or an error — never a
//! panic and never a half-read scene.

use casteljau_editor::gallery::gallery;
use casteljau_editor::{Scene, SceneObject};
use proptest::prelude::*;

fn finite_everywhere(s: &Scene) -> bool {
    s.objects.iter().all(|o| {
        let d = casteljau_editor::canvas::domain(o);
        (0..=16).all(|k| {
            let u = d.global(f64::from(k) / 16.0);
            match o {
                SceneObject::SpaceCurve { curve, .. } => curve.eval(u).is_finite(),
                _ => casteljau_editor::canvas::eval2(o, u).is_finite(),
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
