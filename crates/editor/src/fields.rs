//! Number fields of the inspector: a value is dragged (one undo step per
//! drag) or typed (applied once, on Enter or when the field loses focus;
//! Esc keeps the old value). Typed text that is not a number, not finite
//! or outside the field's stated range is refused with a message, and
//! the field keeps its width whatever is typed.

use std::cell::RefCell;
use std::ops::RangeInclusive;

/// What a field accepts.
#[derive(Clone, Debug)]
pub(crate) struct NumberSpec {
    /// What the value is, for messages ("coordinate", "weight", …).
    pub(crate) what: &'static str,
    /// The values accepted.
    pub(crate) range: RangeInclusive<f64>,
    /// Whether the lower end of the range is excluded.
    pub(crate) positive: bool,
    /// The change per pixel of a drag.
    pub(crate) speed: f64,
}

/// Coordinates of control points: within ±1,000,000.
pub(crate) const COORDINATE: NumberSpec = NumberSpec {
    what: "coordinate",
    range: -1e6..=1e6,
    positive: false,
    speed: 0.05,
};

/// Knots: within ±1,000,000.
pub(crate) const KNOT: NumberSpec = NumberSpec {
    what: "knot",
    range: -1e6..=1e6,
    positive: false,
    speed: 0.01,
};

/// Weights: positive, at most 1,000,000.
pub(crate) const WEIGHT: NumberSpec = NumberSpec {
    what: "weight",
    range: 0.0..=1e6,
    positive: true,
    speed: 0.01,
};

impl NumberSpec {
    /// The value of `text`, or why it is refused.
    pub(crate) fn parse(&self, text: &str) -> Result<f64, String> {
        let t = text.trim();
        let v: f64 = t
            .parse()
            .map_err(|_| format!("{} {t:?} is not a number", self.what))?;
        let (lo, hi) = (*self.range.start(), *self.range.end());
        if !v.is_finite() {
            Err(format!("a {} must be a finite number, not {t}", self.what))
        } else if self.positive && v <= 0.0 {
            Err(format!("a {} must be positive, not {t}", self.what))
        } else if v < lo || v > hi {
            Err(format!(
                "a {} must lie within {} to {}, not {t}",
                self.what,
                short(lo),
                short(hi)
            ))
        } else {
            Ok(v)
        }
    }
}

/// `1000000` as `1e6`, other values as they are.
fn short(v: f64) -> String {
    if v.abs() >= 1e5 {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// How a field changed in this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct FieldChange {
    /// The value changed (typed and accepted, or dragged).
    pub(crate) changed: bool,
    /// A drag of the value began.
    pub(crate) drag_start: bool,
    /// The value is being dragged.
    pub(crate) dragging: bool,
    /// A drag of the value ended.
    pub(crate) drag_end: bool,
}

impl FieldChange {
    /// The changes of two fields of one row together.
    pub(crate) fn or(self, o: FieldChange) -> FieldChange {
        FieldChange {
            changed: self.changed | o.changed,
            drag_start: self.drag_start | o.drag_start,
            dragging: self.dragging | o.dragging,
            drag_end: self.drag_end | o.drag_end,
        }
    }
}

/// A number field for `value`; a refused text leaves `value` as it was and
/// puts the reason into `refusal`.
pub(crate) fn number_field(
    ui: &mut egui::Ui,
    value: &mut f64,
    spec: &NumberSpec,
    refusal: &RefCell<Option<String>>,
) -> (egui::Response, FieldChange) {
    let lo = if spec.positive {
        // a drag stops just above zero
        spec.range.start().max(1e-6)
    } else {
        *spec.range.start()
    };
    let old = *value;
    let mut r = ui.add_sized(
        [58.0, ui.spacing().interact_size.y],
        egui::DragValue::new(value)
            .speed(spec.speed)
            .range(lo..=*spec.range.end())
            .max_decimals(6)
            .update_while_editing(false)
            .custom_parser(|text| match spec.parse(text) {
                Ok(v) => Some(v),
                Err(why) => {
                    *refusal.borrow_mut() = Some(why);
                    None
                }
            }),
    );
    // Esc while typing keeps the old value (the field applies its text when
    // it loses focus, which is seen a frame after the key)
    let esc = r.id.with("escape");
    let escaped_now = ui.input(|i| i.key_pressed(egui::Key::Escape))
        && (r.has_focus() || r.lost_focus() || r.changed());
    if escaped_now {
        ui.data_mut(|d| d.insert_temp(esc, true));
    }
    if ui.data(|d| d.get_temp::<bool>(esc)).is_some() {
        if r.changed() {
            *value = old;
            r.flags.remove(egui::response::Flags::CHANGED);
            refusal.borrow_mut().take();
            ui.data_mut(|d| d.remove_temp::<bool>(esc));
        } else if !escaped_now && !r.has_focus() {
            ui.data_mut(|d| d.remove_temp::<bool>(esc));
        }
    }
    let change = FieldChange {
        changed: r.changed(),
        drag_start: r.drag_started(),
        dragging: r.dragged(),
        drag_end: r.drag_stopped(),
    };
    (r, change)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texts_are_refused_with_their_reason() {
        assert_eq!(COORDINATE.parse(" 2.5 "), Ok(2.5));
        assert_eq!(COORDINATE.parse("-1e6"), Ok(-1e6));
        for (text, why) in [
            ("1e308", "within -1e6 to 1e6"),
            ("nan", "finite"),
            ("inf", "finite"),
            ("hello", "not a number"),
            ("", "not a number"),
        ] {
            let e = COORDINATE.parse(text).unwrap_err();
            assert!(e.contains(why), "{text}: {e}");
        }
        for (text, why) in [("0", "positive"), ("-1", "positive"), ("nan", "finite")] {
            let e = WEIGHT.parse(text).unwrap_err();
            assert!(e.contains(why), "{text}: {e}");
        }
        assert_eq!(WEIGHT.parse("0.5"), Ok(0.5));
    }
}
