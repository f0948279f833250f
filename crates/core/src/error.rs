//! The one error type of the crate.
//!
//! Every public function that takes user data validates it and reports a
//! problem as a variant of [`Error`]; nothing in the crate panics on bad input.

use core::fmt;

/// Everything that can be wrong with the data handed to casteljau.
///
/// The enum is `non_exhaustive`: later algorithms add variants without
/// breaking `match` statements that end in a wildcard arm.
///
/// ```
/// use casteljau::{BezierCurve, Error};
/// use glam::DVec2;
/// let err = BezierCurve::<DVec2>::new(vec![]).unwrap_err();
/// assert!(matches!(err, Error::Empty { .. }));
/// assert_eq!(err.to_string(), "control points must not be empty");
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A list that must hold at least one item is empty.
    Empty {
        /// What the list holds.
        what: &'static str,
    },
    /// A list is shorter than the operation needs.
    TooShort {
        /// What the list holds.
        what: &'static str,
        /// The minimum length.
        needed: usize,
        /// The length given.
        got: usize,
    },
    /// Two lengths that must agree do not.
    LengthMismatch {
        /// What is being compared.
        what: &'static str,
        /// The length expected.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A coordinate, weight or parameter is NaN or infinite.
    NonFinite {
        /// What holds the value.
        what: &'static str,
        /// The position of the offending item in its list.
        index: usize,
    },
    /// A parameter interval `[start, end]` is empty, reversed or not finite.
    InvalidInterval {
        /// The start given.
        start: f64,
        /// The end given.
        end: f64,
    },
    /// A tolerance or accuracy is not a positive finite number.
    InvalidTolerance {
        /// The value given.
        value: f64,
    },
    /// A tolerance is so small that meeting it would need more work than
    /// floating point can represent (more than about 2^30 pieces).
    ToleranceTooSmall {
        /// The value given.
        value: f64,
    },
    /// A degree change is impossible, for example reducing a degree-0 curve.
    InvalidDegree {
        /// The degree of the object.
        degree: usize,
        /// The degree asked for.
        requested: usize,
    },
    /// Interpolation or basis nodes coincide.
    DuplicateNodes {
        /// The position of the second of two equal nodes.
        index: usize,
    },
    /// Nodes or parameters that must increase strictly do not.
    NotIncreasing {
        /// What the values are.
        what: &'static str,
        /// The position of the first value that does not exceed its predecessor.
        index: usize,
    },
    /// The parameter intervals of consecutive spline segments do not chain:
    /// segment `index` does not start where segment `index - 1` ends.
    IntervalsDoNotChain {
        /// The segment whose start differs from its predecessor's end.
        index: usize,
    },
    /// An index (of a join, a control point, a segment) is out of range.
    IndexOutOfRange {
        /// What is indexed.
        what: &'static str,
        /// The index given.
        index: usize,
        /// The number of items.
        len: usize,
    },
    /// A parameter value lies outside the allowed range.
    ParameterOutOfRange {
        /// What the parameter is.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// The input is degenerate for the operation: a zero normal, a curve that
    /// lies on the line it is intersected with, coincident points.
    Degenerate {
        /// What is degenerate.
        what: &'static str,
    },
    /// A size asked for (samples, steps, a matrix of the degree) is too large
    /// to allocate.
    TooLarge {
        /// What was to be allocated.
        what: &'static str,
        /// The number of items asked for (saturated at `usize::MAX`).
        requested: usize,
    },
    /// Knots decrease: knot `index` is smaller than its predecessor.
    DecreasingKnots {
        /// The position of the offending knot.
        index: usize,
    },
    /// A knot value occurs more often than allowed (the degree inside the
    /// knot vector, the degree + 1 at its ends).
    MultiplicityTooHigh {
        /// The position of the first copy of the knot.
        index: usize,
        /// How often it occurs.
        multiplicity: usize,
        /// The most that is allowed there.
        max: usize,
    },
    /// Two knots differ, but by less than the knot range times the machine
    /// epsilon: in `f64` they cannot be told apart from a multiple knot, and
    /// the ratios `(u − t_i)/(t_{i+k} − t_i)` of the evaluation overflow.
    /// Make them equal (a multiple knot) or move them apart.
    KnotsTooClose {
        /// The position of the second of the two knots.
        index: usize,
    },
    /// Consecutive data points coincide where distinct ones are needed
    /// (chordal or centripetal parametrization).
    CoincidentPoints {
        /// The position of the second of two equal points.
        index: usize,
    },
    /// The Schoenberg-Whitney condition fails: basis function `index`
    /// vanishes at its data parameter (`t_i < x_i < t_{i+n+1}` is violated),
    /// so the collocation matrix is singular (lecture Thm. 4.5).
    SchoenbergWhitney {
        /// The basis function (and data parameter) at fault.
        index: usize,
    },
    /// An approximation could not reach the requested tolerance.
    ToleranceNotMet {
        /// The best error reached.
        achieved: f64,
    },
    /// Consecutive pieces do not meet (a C0 join was required).
    NotContinuous {
        /// The piece that does not start where its predecessor ends.
        index: usize,
    },
    /// The denominator of a rational curve vanishes in its domain (or a
    /// weight sum of the rational de Casteljau scheme does).
    VanishingDenominator {
        /// A parameter where it vanishes (or the first one found).
        at: f64,
    },
    /// A linear system has no unique solution.
    Singular {
        /// The system that failed.
        what: &'static str,
    },
    /// A number does not fit the type that must hold it exactly.
    Overflow {
        /// What overflowed.
        what: &'static str,
    },
    /// A computation produced a non-finite value from finite input
    /// (the input is too large for f64 arithmetic).
    NumericOverflow {
        /// The computation.
        what: &'static str,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Empty { what } => write!(f, "{what} must not be empty"),
            Error::TooShort { what, needed, got } => {
                write!(f, "{what}: at least {needed} needed, {got} given")
            }
            Error::LengthMismatch {
                what,
                expected,
                got,
            } => write!(f, "{what}: expected length {expected}, got {got}"),
            Error::NonFinite { what, index } => {
                write!(f, "{what}: item {index} is NaN or infinite")
            }
            Error::InvalidInterval { start, end } => {
                write!(
                    f,
                    "invalid parameter interval [{start}, {end}]: need finite start < end"
                )
            }
            Error::InvalidTolerance { value } => {
                write!(f, "tolerance {value} must be positive and finite")
            }
            Error::ToleranceTooSmall { value } => {
                write!(f, "tolerance {value} is too small for this object")
            }
            Error::InvalidDegree { degree, requested } => {
                write!(f, "cannot change degree {degree} to {requested}")
            }
            Error::DuplicateNodes { index } => {
                write!(f, "node {index} equals an earlier node")
            }
            Error::NotIncreasing { what, index } => {
                write!(f, "{what} must increase strictly; item {index} does not")
            }
            Error::IntervalsDoNotChain { index } => write!(
                f,
                "segment {index} does not start where segment {} ends",
                index.saturating_sub(1)
            ),
            Error::IndexOutOfRange { what, index, len } => {
                write!(f, "{what} index {index} out of range (0..{len})")
            }
            Error::ParameterOutOfRange { what, value } => {
                write!(f, "{what} {value} is out of range")
            }
            Error::Degenerate { what } => write!(f, "degenerate input: {what}"),
            Error::TooLarge { what, requested } => {
                write!(f, "{what}: {requested} items are too many to allocate")
            }
            Error::KnotsTooClose { index } => write!(
                f,
                "knot {index} is closer to its predecessor than the knot range times the machine epsilon: make them equal or move them apart"
            ),
            Error::DecreasingKnots { index } => {
                write!(f, "knot {index} is smaller than its predecessor")
            }
            Error::MultiplicityTooHigh {
                index,
                multiplicity,
                max,
            } => write!(
                f,
                "knot {index} has multiplicity {multiplicity}, at most {max} allowed there"
            ),
            Error::CoincidentPoints { index } => {
                write!(f, "data point {index} coincides with its predecessor")
            }
            Error::SchoenbergWhitney { index } => write!(
                f,
                "Schoenberg-Whitney condition fails for basis function {index}"
            ),
            Error::ToleranceNotMet { achieved } => {
                write!(f, "tolerance not met; best error {achieved}")
            }
            Error::NotContinuous { index } => {
                write!(
                    f,
                    "piece {index} does not start where piece {} ends",
                    index.saturating_sub(1)
                )
            }
            Error::VanishingDenominator { at } => {
                write!(f, "the rational curve's denominator vanishes at {at}")
            }
            Error::Singular { what } => write!(f, "{what}: the linear system is singular"),
            Error::Overflow { what } => write!(f, "{what} overflows"),
            Error::NumericOverflow { what } => {
                write!(f, "{what} overflowed f64 arithmetic")
            }
        }
    }
}

impl core::error::Error for Error {}

/// The crate's result type.
pub type Result<T, E = Error> = core::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    /// Every variant with the extreme values a caller can build.
    fn every_variant(index: usize, x: f64) -> [Error; 26] {
        let what = "items";
        [
            Error::Empty { what },
            Error::TooShort {
                what,
                needed: index,
                got: index,
            },
            Error::LengthMismatch {
                what,
                expected: index,
                got: index,
            },
            Error::NonFinite { what, index },
            Error::InvalidInterval { start: x, end: x },
            Error::InvalidTolerance { value: x },
            Error::ToleranceTooSmall { value: x },
            Error::InvalidDegree {
                degree: index,
                requested: index,
            },
            Error::DuplicateNodes { index },
            Error::NotIncreasing { what, index },
            Error::IntervalsDoNotChain { index },
            Error::IndexOutOfRange {
                what,
                index,
                len: index,
            },
            Error::ParameterOutOfRange { what, value: x },
            Error::Degenerate { what },
            Error::TooLarge {
                what,
                requested: index,
            },
            Error::DecreasingKnots { index },
            Error::MultiplicityTooHigh {
                index,
                multiplicity: index,
                max: index,
            },
            Error::KnotsTooClose { index },
            Error::CoincidentPoints { index },
            Error::SchoenbergWhitney { index },
            Error::ToleranceNotMet { achieved: x },
            Error::NotContinuous { index },
            Error::VanishingDenominator { at: x },
            Error::Singular { what },
            Error::Overflow { what },
            Error::NumericOverflow { what },
        ]
    }

    /// An exhaustive match: a new variant does not compile until it is
    /// added here and to [`every_variant`].
    fn ordinal(e: &Error) -> usize {
        match e {
            Error::Empty { .. } => 0,
            Error::TooShort { .. } => 1,
            Error::LengthMismatch { .. } => 2,
            Error::NonFinite { .. } => 3,
            Error::InvalidInterval { .. } => 4,
            Error::InvalidTolerance { .. } => 5,
            Error::ToleranceTooSmall { .. } => 6,
            Error::InvalidDegree { .. } => 7,
            Error::DuplicateNodes { .. } => 8,
            Error::NotIncreasing { .. } => 9,
            Error::IntervalsDoNotChain { .. } => 10,
            Error::IndexOutOfRange { .. } => 11,
            Error::ParameterOutOfRange { .. } => 12,
            Error::Degenerate { .. } => 13,
            Error::TooLarge { .. } => 14,
            Error::DecreasingKnots { .. } => 15,
            Error::MultiplicityTooHigh { .. } => 16,
            Error::KnotsTooClose { .. } => 17,
            Error::CoincidentPoints { .. } => 18,
            Error::SchoenbergWhitney { .. } => 19,
            Error::ToleranceNotMet { .. } => 20,
            Error::NotContinuous { .. } => 21,
            Error::VanishingDenominator { .. } => 22,
            Error::Singular { .. } => 23,
            Error::Overflow { .. } => 24,
            Error::NumericOverflow { .. } => 25,
        }
    }

    #[test]
    fn display_never_panics_and_names_the_values() {
        let all = every_variant(0, 0.0);
        for (i, e) in all.iter().enumerate() {
            assert_eq!(ordinal(e), i, "{e:?}");
        }
        for index in [0, 1, usize::MAX] {
            for x in [
                0.0,
                -0.0,
                f64::NAN,
                f64::INFINITY,
                f64::MIN_POSITIVE / 4.0,
                f64::MAX,
            ] {
                for e in every_variant(index, x) {
                    let s = e.to_string();
                    assert!(!s.is_empty(), "{e:?}");
                }
            }
        }
        assert_eq!(
            Error::KnotsTooClose { index: 0 }.to_string(),
            "knot 0 is closer to its predecessor than the knot range times the machine epsilon: make them equal or move them apart"
        );
    }
}
