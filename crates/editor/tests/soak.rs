//! A soak test of the real application: long random sequences of UI events
//! (clicks and drags anywhere, the wheel, keys, typed numbers such as `nan`,
//! `1e308` and garbage, undo and redo, saving, and opening damaged files).
//! Nothing may panic, the document must stay finite (it writes and reads
//! back equal, which a NaN would break), and undoing everything must give
//! back the first document.
//!
//! `CASTELJAU_SOAK_EVENTS` (default 250) and `CASTELJAU_SOAK_SEEDS`
//! (default 2) make it longer.

use std::path::PathBuf;

use casteljau_editor::files::Scripted;
use casteljau_editor::{EditorApp, Scene};
use egui::{Event, Key, Modifiers, PointerButton, Pos2, Vec2};
use egui_kittest::Harness;

const SIZE: Vec2 = Vec2::new(1280.0, 800.0);

/// A small deterministic generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pos(&mut self) -> Pos2 {
        Pos2::new(
            self.below(SIZE.x as usize) as f32,
            self.below(SIZE.y as usize) as f32,
        )
    }
}

/// What a user might type into a number field.
const TYPED: [&str; 12] = [
    "nan", "NaN", "1e308", "-1e308", "inf", "-inf", "1e-320", "garbage", "", "0", "-3.5", "1e999",
];

fn env(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Frames without `run`, which refuses a UI that keeps repainting (a
/// progressive render).
fn frames(h: &mut Harness<'static, EditorApp>) {
    for _ in 0..2 {
        h.step();
    }
}

fn button(h: &mut Harness<'static, EditorApp>, p: Pos2, b: PointerButton, m: Modifiers) {
    h.event(Event::PointerMoved(p));
    h.step();
    for pressed in [true, false] {
        h.event(Event::PointerButton {
            pos: p,
            button: b,
            pressed,
            modifiers: m,
        });
    }
    frames(h);
}

fn drag(h: &mut Harness<'static, EditorApp>, p0: Pos2, p1: Pos2, m: Modifiers) {
    h.event(Event::ModifiersChanged(m));
    h.event(Event::PointerMoved(p0));
    h.step();
    h.event(Event::PointerButton {
        pos: p0,
        button: PointerButton::Primary,
        pressed: true,
        modifiers: m,
    });
    h.step();
    for k in 1..=4 {
        h.event(Event::PointerMoved(p0 + (p1 - p0) * (k as f32 / 4.0)));
        h.step();
    }
    h.event(Event::PointerButton {
        pos: p1,
        button: PointerButton::Primary,
        pressed: false,
        modifiers: m,
    });
    h.event(Event::ModifiersChanged(Modifiers::NONE));
    frames(h);
}

fn key(h: &mut Harness<'static, EditorApp>, k: Key, m: Modifiers) {
    for pressed in [true, false] {
        h.event(Event::Key {
            key: k,
            physical_key: None,
            pressed,
            repeat: false,
            modifiers: m,
        });
    }
    frames(h);
}

/// The document writes and reads back equal: no NaN or infinity (JSON has
/// none) and nothing lost.
fn assert_finite(scene: &Scene, step: usize) {
    let json = scene.to_json();
    let back = Scene::from_json(&json)
        .unwrap_or_else(|e| panic!("step {step}: the document does not read back: {e}"));
    assert!(
        back == *scene,
        "step {step}: the document changed in a round trip (a NaN?)"
    );
}

/// A copy of `text` damaged in one of several ways.
fn damaged(text: &str, rng: &mut Rng) -> Vec<u8> {
    let mut b = text.as_bytes().to_vec();
    match rng.below(5) {
        0 => b.truncate(rng.below(b.len().max(1))),
        1 => {
            for _ in 0..8 {
                let i = rng.below(b.len().max(1));
                if let Some(c) = b.get_mut(i) {
                    *c = (rng.next() % 256) as u8;
                }
            }
        }
        2 => {
            let s = String::from_utf8_lossy(&b).replacen("1", "1e999", 3);
            b = s.into_bytes();
        }
        3 => {
            let s = String::from_utf8_lossy(&b).replacen("\"points\"", "\"pts\"", 1);
            b = s.into_bytes();
        }
        _ => b = b"\xff\xfe not a scene".to_vec(),
    }
    b
}

fn soak(seed: u64, events: usize, dir: &std::path::Path) {
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut h = Harness::builder()
        .with_size(SIZE)
        .build_ui_state(|ui, app: &mut EditorApp| app.ui(ui), EditorApp::new());
    frames(&mut h);
    let first = h.state().session.doc.scene.clone();
    let saved: PathBuf = dir.join(format!("soak-{seed}.json"));
    let broken: PathBuf = dir.join(format!("soak-{seed}-damaged.json"));
    for step in 0..events {
        // Every dialog answers with the soak's own files.
        let answer = if rng.below(2) == 0 { &saved } else { &broken };
        h.state_mut().session.files.dialogs =
            Box::new(Scripted::new(vec![Some(answer.clone()); 4]));
        match rng.below(100) {
            0..=24 => {
                let b = match rng.below(6) {
                    0 => PointerButton::Secondary,
                    _ => PointerButton::Primary,
                };
                let m = match rng.below(8) {
                    0 => Modifiers::SHIFT,
                    1 => Modifiers::ALT,
                    2 => Modifiers::COMMAND,
                    _ => Modifiers::NONE,
                };
                let p = rng.pos();
                button(&mut h, p, b, m);
            }
            25..=44 => {
                // A control point of one of the objects, dragged anywhere.
                let objects = h.state().session.doc.scene.objects.len().max(1);
                let (o, i) = (rng.below(objects), rng.below(12));
                if let Some(p0) = h.state().handle_screen_pos(o, i) {
                    let p1 = if rng.below(4) == 0 {
                        rng.pos()
                    } else {
                        p0 + Vec2::new(rng.below(81) as f32 - 40.0, rng.below(81) as f32 - 40.0)
                    };
                    drag(&mut h, p0, p1, Modifiers::NONE);
                }
            }
            45..=54 => {
                let (p0, p1) = (rng.pos(), rng.pos());
                let m = if rng.below(5) == 0 {
                    Modifiers::ALT
                } else {
                    Modifiers::NONE
                };
                drag(&mut h, p0, p1, m);
            }
            55..=69 => {
                // Focus something, type, confirm.
                let p = rng.pos();
                button(&mut h, p, PointerButton::Primary, Modifiers::NONE);
                let text = TYPED[rng.below(TYPED.len())];
                key(&mut h, Key::A, Modifiers::COMMAND);
                h.event(Event::Text(text.into()));
                frames(&mut h);
                key(&mut h, Key::Enter, Modifiers::NONE);
            }
            70..=79 => key(&mut h, Key::Z, Modifiers::COMMAND),
            80..=84 => key(&mut h, Key::Z, Modifiers::COMMAND | Modifiers::SHIFT),
            85..=87 => {
                let p = rng.pos();
                h.event(Event::PointerMoved(p));
                h.event(Event::MouseWheel {
                    unit: egui::MouseWheelUnit::Line,
                    delta: Vec2::new(0.0, rng.below(7) as f32 - 3.0),
                    phase: egui::TouchPhase::Move,
                    source: egui::MouseWheelSource::Wheel,
                    modifiers: Modifiers::NONE,
                });
                frames(&mut h);
            }
            88..=90 => {
                let k = [
                    Key::Escape,
                    Key::Delete,
                    Key::Tab,
                    Key::Space,
                    Key::Backspace,
                ][rng.below(5)];
                key(&mut h, k, Modifiers::NONE);
            }
            91..=94 => {
                let answer = saved.clone();
                h.state_mut().session.files.dialogs = Box::new(Scripted::new(vec![Some(answer)]));
                key(&mut h, Key::S, Modifiers::COMMAND | Modifiers::SHIFT);
            }
            _ => {
                // Open a damaged copy of the last save (or of the document).
                let text = std::fs::read_to_string(&saved)
                    .unwrap_or_else(|_| h.state().session.doc.scene.to_json());
                std::fs::write(&broken, damaged(&text, &mut rng)).unwrap();
                let before = h.state().session.doc.scene.clone();
                h.state_mut().session.files.dialogs =
                    Box::new(Scripted::new(vec![Some(broken.clone())]));
                key(&mut h, Key::O, Modifiers::COMMAND);
                let now = &h.state().session.doc.scene;
                // A damaged file either reads as a scene or keeps the document.
                if Scene::load(&broken).is_err() {
                    assert!(
                        *now == before,
                        "step {step}: a bad file changed the document"
                    );
                }
            }
        }
        if step % 10 == 0 {
            assert_finite(&h.state().session.doc.scene, step);
        }
    }
    assert_finite(&h.state().session.doc.scene, events);
    // Undo everything: the first document again.
    let mut undone = 0;
    while h.state().session.doc.history.can_undo() {
        h.state_mut().session.undo();
        undone += 1;
        assert!(undone <= 100_000, "undo does not end");
    }
    assert!(
        h.state().session.doc.scene == first,
        "seed {seed}: undoing all {undone} steps did not restore the first document"
    );
    eprintln!("seed {seed}: {events} events, {undone} steps undone");
    // The events reached the document: a session that edits nothing tests nothing.
    assert!(undone > 0, "seed {seed}: no event changed the document");
}

#[test]
fn random_sessions_never_panic_stay_finite_and_undo_to_the_start() {
    let dir = std::env::temp_dir().join(format!("casteljau-soak-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let events = env("CASTELJAU_SOAK_EVENTS", 250);
    for seed in 1..=env("CASTELJAU_SOAK_SEEDS", 2) as u64 {
        soak(seed, events, &dir);
    }
    std::fs::remove_dir_all(&dir).ok();
}
