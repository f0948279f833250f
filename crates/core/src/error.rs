//! The one error type of the crate.
//!
//! Every public function that takes user data validates it and reports a
//! problem as a variant of [`Error`]; nothing in the crate panics on bad input.

use core::fmt;

/// Everything that can be wrong with the data handed to casteljau.
///
/// The variants are grouped: sizes and lengths ([`Error::TooShort`],
/// [`Error::LengthMismatch`], [`Error::TooLarge`]), values
/// ([`Error::NonFinite`], [`Error::ParameterOutOfRange`],
/// [`Error::IndexOutOfRange`], [`Error::InvalidInterval`],
/// [`Error::InvalidDegree`]), orderings of lists ([`Error::NotIncreasing`],
/// [`Error::Coincident`], [`Error::DoesNotChain`]), knot vectors
/// ([`Error::Knots`] with a [`KnotError`]), triangle meshes
/// ([`Error::Mesh`] with a [`MeshError`]), tolerances
/// ([`Error::InvalidTolerance`], [`Error::ToleranceTooSmall`],
/// [`Error::ToleranceNotMet`]) and what the data makes impossible
/// ([`Error::Degenerate`], [`Error::SchoenbergWhitney`],
/// [`Error::VanishingDenominator`], [`Error::VanishingDenominatorAt`],
/// [`Error::Malformed`],
/// [`Error::Singular`],
/// [`Error::NumericOverflow`], [`Error::NoConvergence`]).
///
/// The enum is `non_exhaustive`: later algorithms add variants without
/// breaking `match` statements that end in a wildcard arm.
///
/// ```
/// use casteljau::{BezierCurve, Error};
/// use glam::DVec2;
/// let err = BezierCurve::<DVec2>::new(vec![]).unwrap_err();
/// assert!(matches!(err, Error::TooShort { got: 0, .. }));
/// assert_eq!(err.to_string(), "control points must not be empty");
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A list is shorter than the operation needs (`got = 0`: it is empty).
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
    /// A size asked for (samples, steps, a matrix of the degree) is too large
    /// to allocate.
    TooLarge {
        /// What was to be allocated.
        what: &'static str,
        /// The number of items asked for (saturated at `usize::MAX`).
        requested: usize,
    },
    /// A coordinate, weight or parameter is NaN or infinite.
    NonFinite {
        /// What holds the value.
        what: &'static str,
        /// The position of the offending item in its list (`None` for a
        /// single value).
        index: Option<usize>,
    },
    /// A parameter value lies outside the allowed range.
    ParameterOutOfRange {
        /// What the parameter is.
        what: &'static str,
        /// The value given.
        value: f64,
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
    /// A parameter interval `[start, end]` is empty, reversed or not finite.
    InvalidInterval {
        /// The start given.
        start: f64,
        /// The end given.
        end: f64,
    },
    /// A degree change is impossible, for example reducing a degree-0 curve.
    InvalidDegree {
        /// The degree of the object.
        degree: usize,
        /// The degree asked for.
        requested: usize,
    },
    /// Values that must increase strictly do not: item `index` does not
    /// exceed its predecessor.
    NotIncreasing {
        /// What the values are.
        what: &'static str,
        /// The position of the first value that does not exceed its predecessor.
        index: usize,
    },
    /// Items that must be distinct coincide: item `index` equals an earlier
    /// one (interpolation nodes, consecutive data points of a chordal or
    /// centripetal parametrization).
    Coincident {
        /// What the items are.
        what: &'static str,
        /// The position of the second of two equal items.
        index: usize,
    },
    /// Consecutive segments do not chain: segment `index` does not start
    /// where segment `index − 1` ends (in its parameter interval, or in its
    /// points where a C0 join is required).
    DoesNotChain {
        /// What must chain.
        what: &'static str,
        /// The segment that does not continue its predecessor.
        index: usize,
    },
    /// A knot vector is invalid.
    Knots(KnotError),
    /// A triangle mesh is not what the operation needs (a manifold, a
    /// disc, a readable file).
    Mesh(MeshError),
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
    /// An approximation could not reach the requested tolerance.
    ToleranceNotMet {
        /// The best error reached.
        achieved: f64,
    },
    /// The input is degenerate for the operation: a zero normal, a curve that
    /// lies on the line it is intersected with, coincident points.
    Degenerate {
        /// What is degenerate.
        what: &'static str,
    },
    /// The Schoenberg-Whitney condition fails: basis function `index`
    /// vanishes at its data parameter (`t_i < x_i < t_{i+n+1}` is violated),
    /// so the collocation matrix is singular (lecture Thm. 4.5).
    SchoenbergWhitney {
        /// The basis function (and data parameter) at fault.
        index: usize,
    },
    /// The denominator of a rational curve vanishes in its domain (or a
    /// weight sum of the rational de Casteljau scheme does).
    VanishingDenominator {
        /// A parameter where it vanishes (or the first one found).
        at: f64,
    },
    /// The denominator of a rational surface vanishes (or cannot be shown
    /// not to) at `(u, v)` of its domain.
    VanishingDenominatorAt {
        /// The parameter in `u`.
        u: f64,
        /// The parameter in `v`.
        v: f64,
    },
    /// A text (a data file) is not in the format expected: line `line`
    /// (from 1) is wrong in what `what` says.
    Malformed {
        /// What is wrong.
        what: &'static str,
        /// The line, from 1.
        line: usize,
    },
    /// A linear system has no unique solution.
    Singular {
        /// The system that failed.
        what: &'static str,
    },
    /// A computation produced a non-finite value from finite input (the
    /// input is too large for f64 arithmetic), or a number does not fit the
    /// type that must hold it exactly.
    NumericOverflow {
        /// The computation.
        what: &'static str,
    },
    /// An iteration did not converge within its cap (an eigenvalue
    /// computation on a matrix too badly conditioned for it).
    NoConvergence {
        /// The computation.
        what: &'static str,
    },
}

/// What is wrong with a knot vector (inside [`Error::Knots`]).
///
/// ```
/// use casteljau::{Error, KnotError, KnotVector};
/// let e = KnotVector::new(vec![0.0, 0.0, 2.0, 1.0], 1).unwrap_err();
/// assert_eq!(e, Error::Knots(KnotError::Decreasing { index: 3 }));
/// assert_eq!(e.to_string(), "knot 3 is smaller than its predecessor");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum KnotError {
    /// Knot `index` is smaller than its predecessor.
    Decreasing {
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
    TooClose {
        /// The position of the second of the two knots.
        index: usize,
    },
}

/// What is wrong with a triangle mesh (inside [`Error::Mesh`]), with the
/// offending elements: vertices and faces by their indices in the input.
///
/// ```
/// use casteljau::{Error, MeshError};
/// let e = Error::from(MeshError::NonManifoldEdge { edge: [3, 7], faces: 3 });
/// assert_eq!(e.to_string(), "edge (3, 7) has 3 faces: a manifold edge has one or two");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum MeshError {
    /// An edge has more than two faces.
    NonManifoldEdge {
        /// Its vertices.
        edge: [u32; 2],
        /// How many faces it has.
        faces: usize,
    },
    /// The faces around a vertex make more than one fan (a bow-tie), or
    /// none.
    NonManifoldVertex {
        /// The vertex.
        vertex: u32,
    },
    /// Two faces run through an edge in the same direction: their
    /// orientations disagree.
    InconsistentOrientation {
        /// The edge, in the direction both faces take.
        edge: [u32; 2],
    },
    /// No orientation of the faces agrees across every edge (a Möbius
    /// strip).
    NotOrientable {
        /// A face whose orientation conflicts with its neighbours'.
        face: u32,
    },
    /// A face has the same vertices as an earlier one.
    DuplicateFace {
        /// The face.
        face: u32,
        /// The earlier face.
        of: u32,
    },
    /// A face repeats a vertex or has no area.
    DegenerateFace {
        /// The face.
        face: u32,
    },
    /// A vertex belongs to no face.
    UnreferencedVertex {
        /// The vertex.
        vertex: u32,
    },
    /// The mesh is not a topological disc (one component, one border,
    /// genus 0), as a disc parametrization needs.
    NotADisc {
        /// Its connected components.
        components: usize,
        /// Its border loops.
        borders: usize,
    },
    /// A file could not be read or written: what is wrong with it.
    File {
        /// What is wrong.
        what: &'static str,
    },
    /// Two vertices named as an edge (a crease to tag) are not joined by
    /// one.
    NotAnEdge {
        /// The two vertices.
        edge: [u32; 2],
    },
}

impl From<MeshError> for Error {
    fn from(e: MeshError) -> Self {
        Error::Mesh(e)
    }
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MeshError::NonManifoldEdge { edge, faces } => write!(
                f,
                "edge ({}, {}) has {faces} faces: a manifold edge has one or two",
                edge[0], edge[1]
            ),
            MeshError::NonManifoldVertex { vertex } => write!(
                f,
                "the faces around vertex {vertex} do not make one fan (a bow-tie)"
            ),
            MeshError::InconsistentOrientation { edge } => write!(
                f,
                "two faces run through edge ({}, {}) in the same direction: their orientations disagree",
                edge[0], edge[1]
            ),
            MeshError::NotOrientable { face } => write!(
                f,
                "the mesh cannot be oriented consistently (face {face} conflicts): it is not orientable"
            ),
            MeshError::DuplicateFace { face, of } => {
                write!(f, "face {face} has the vertices of face {of}")
            }
            MeshError::DegenerateFace { face } => {
                write!(f, "face {face} repeats a vertex or has no area")
            }
            MeshError::UnreferencedVertex { vertex } => {
                write!(f, "vertex {vertex} belongs to no face")
            }
            MeshError::NotADisc {
                components,
                borders,
            } => write!(
                f,
                "the mesh is not a disc: {components} components and {borders} border loops (a disc has one of each and genus 0)"
            ),
            MeshError::File { what } => write!(f, "mesh file: {what}"),
            MeshError::NotAnEdge { edge } => {
                write!(
                    f,
                    "vertices {} and {} are not joined by an edge",
                    edge[0], edge[1]
                )
            }
        }
    }
}

impl core::error::Error for MeshError {}

impl From<KnotError> for Error {
    fn from(e: KnotError) -> Self {
        Error::Knots(e)
    }
}

impl fmt::Display for KnotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KnotError::Decreasing { index } => {
                write!(f, "knot {index} is smaller than its predecessor")
            }
            KnotError::MultiplicityTooHigh {
                index,
                multiplicity,
                max,
            } => write!(
                f,
                "knot {index} has multiplicity {multiplicity}, at most {max} allowed there"
            ),
            KnotError::TooClose { index } => write!(
                f,
                "knot {index} is closer to its predecessor than the knot range times the machine epsilon: make them equal or move them apart"
            ),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::TooShort {
                what,
                needed: 1,
                got: 0,
            } => write!(f, "{what} must not be empty"),
            Error::TooShort { what, needed, got } => {
                write!(f, "{what}: at least {needed} needed, {got} given")
            }
            Error::LengthMismatch {
                what,
                expected,
                got,
            } => write!(f, "{what}: expected length {expected}, got {got}"),
            Error::TooLarge { what, requested } => {
                write!(f, "{what}: {requested} items are too many to allocate")
            }
            Error::NonFinite {
                what,
                index: Some(index),
            } => write!(f, "{what}: item {index} is NaN or infinite"),
            Error::NonFinite { what, index: None } => write!(f, "{what} is NaN or infinite"),
            Error::ParameterOutOfRange { what, value } => {
                write!(f, "{what} {value} is out of range")
            }
            Error::IndexOutOfRange { what, index, len } => {
                write!(f, "{what} index {index} out of range (0..{len})")
            }
            Error::InvalidInterval { start, end } => write!(
                f,
                "invalid parameter interval [{start}, {end}]: need finite start < end"
            ),
            Error::InvalidDegree { degree, requested } => {
                write!(f, "cannot change degree {degree} to {requested}")
            }
            Error::NotIncreasing { what, index } => {
                write!(f, "{what} must increase strictly; item {index} does not")
            }
            Error::Coincident { what, index } => {
                write!(f, "{what}: item {index} coincides with an earlier one")
            }
            Error::DoesNotChain { what, index } => write!(
                f,
                "{what}: segment {index} does not continue segment {}",
                index.saturating_sub(1)
            ),
            Error::Knots(e) => e.fmt(f),
            Error::Mesh(e) => e.fmt(f),
            Error::InvalidTolerance { value } => {
                write!(f, "tolerance {value} must be positive and finite")
            }
            Error::ToleranceTooSmall { value } => {
                write!(f, "tolerance {value} is too small for this object")
            }
            Error::ToleranceNotMet { achieved } => {
                write!(f, "tolerance not met; best error {achieved}")
            }
            Error::Degenerate { what } => write!(f, "degenerate input: {what}"),
            Error::SchoenbergWhitney { index } => write!(
                f,
                "Schoenberg-Whitney condition fails for basis function {index}"
            ),
            Error::VanishingDenominator { at } => {
                write!(f, "the rational curve's denominator vanishes at {at}")
            }
            Error::VanishingDenominatorAt { u, v } => write!(
                f,
                "the rational surface's denominator vanishes at (u, v) = ({u}, {v})"
            ),
            Error::Malformed { what, line } => write!(f, "line {line}: {what}"),
            Error::Singular { what } => write!(f, "{what}: the linear system is singular"),
            Error::NumericOverflow { what } => {
                write!(f, "{what} overflowed f64 arithmetic")
            }
            Error::NoConvergence { what } => write!(f, "{what} did not converge"),
        }
    }
}

impl core::error::Error for Error {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            Error::Knots(e) => Some(e),
            Error::Mesh(e) => Some(e),
            _ => None,
        }
    }
}

impl core::error::Error for KnotError {}

/// The crate's result type.
pub type Result<T, E = Error> = core::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::string::ToString;

    /// Every variant with the extreme values a caller can build.
    fn every_variant(index: usize, x: f64) -> [Error; 35] {
        let what = "items";
        [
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
            Error::TooLarge {
                what,
                requested: index,
            },
            Error::NonFinite {
                what,
                index: Some(index),
            },
            Error::ParameterOutOfRange { what, value: x },
            Error::IndexOutOfRange {
                what,
                index,
                len: index,
            },
            Error::InvalidInterval { start: x, end: x },
            Error::InvalidDegree {
                degree: index,
                requested: index,
            },
            Error::NotIncreasing { what, index },
            Error::Coincident { what, index },
            Error::DoesNotChain { what, index },
            Error::Knots(KnotError::Decreasing { index }),
            Error::InvalidTolerance { value: x },
            Error::ToleranceTooSmall { value: x },
            Error::ToleranceNotMet { achieved: x },
            Error::Degenerate { what },
            Error::SchoenbergWhitney { index },
            Error::VanishingDenominator { at: x },
            Error::Singular { what },
            Error::NumericOverflow { what },
            Error::Knots(KnotError::MultiplicityTooHigh {
                index,
                multiplicity: index,
                max: index,
            }),
            Error::Knots(KnotError::TooClose { index }),
            Error::VanishingDenominatorAt { u: x, v: x },
            Error::Malformed { what, line: index },
            {
                let v = index as u32;
                Error::Mesh(MeshError::NonManifoldEdge {
                    edge: [v, v],
                    faces: index,
                })
            },
            Error::Mesh(MeshError::NonManifoldVertex {
                vertex: index as u32,
            }),
            Error::Mesh(MeshError::InconsistentOrientation {
                edge: [index as u32; 2],
            }),
            Error::Mesh(MeshError::NotOrientable { face: index as u32 }),
            Error::Mesh(MeshError::DuplicateFace {
                face: index as u32,
                of: index as u32,
            }),
            Error::Mesh(MeshError::DegenerateFace { face: index as u32 }),
            Error::Mesh(MeshError::UnreferencedVertex {
                vertex: index as u32,
            }),
            Error::Mesh(MeshError::NotADisc {
                components: index,
                borders: index,
            }),
            Error::Mesh(MeshError::File { what }),
            Error::NoConvergence { what },
            Error::Mesh(MeshError::NotAnEdge {
                edge: [index as u32, 0],
            }),
        ]
    }

    /// An exhaustive match: a new variant does not compile until it is
    /// added here and to [`every_variant`].
    fn ordinal(e: &Error) -> usize {
        match e {
            Error::TooShort { .. } => 0,
            Error::LengthMismatch { .. } => 1,
            Error::TooLarge { .. } => 2,
            Error::NonFinite { .. } => 3,
            Error::ParameterOutOfRange { .. } => 4,
            Error::IndexOutOfRange { .. } => 5,
            Error::InvalidInterval { .. } => 6,
            Error::InvalidDegree { .. } => 7,
            Error::NotIncreasing { .. } => 8,
            Error::Coincident { .. } => 9,
            Error::DoesNotChain { .. } => 10,
            Error::Knots(KnotError::Decreasing { .. }) => 11,
            Error::InvalidTolerance { .. } => 12,
            Error::ToleranceTooSmall { .. } => 13,
            Error::ToleranceNotMet { .. } => 14,
            Error::Degenerate { .. } => 15,
            Error::SchoenbergWhitney { .. } => 16,
            Error::VanishingDenominator { .. } => 17,
            Error::Singular { .. } => 18,
            Error::NumericOverflow { .. } => 19,
            Error::Knots(KnotError::MultiplicityTooHigh { .. }) => 20,
            Error::Knots(KnotError::TooClose { .. }) => 21,
            Error::VanishingDenominatorAt { .. } => 22,
            Error::Malformed { .. } => 23,
            Error::Mesh(MeshError::NonManifoldEdge { .. }) => 24,
            Error::Mesh(MeshError::NonManifoldVertex { .. }) => 25,
            Error::Mesh(MeshError::InconsistentOrientation { .. }) => 26,
            Error::Mesh(MeshError::NotOrientable { .. }) => 27,
            Error::Mesh(MeshError::DuplicateFace { .. }) => 28,
            Error::Mesh(MeshError::DegenerateFace { .. }) => 29,
            Error::Mesh(MeshError::UnreferencedVertex { .. }) => 30,
            Error::Mesh(MeshError::NotADisc { .. }) => 31,
            Error::Mesh(MeshError::File { .. }) => 32,
            Error::NoConvergence { .. } => 33,
            Error::Mesh(MeshError::NotAnEdge { .. }) => 34,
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
                let single = Error::NonFinite {
                    what: "tolerance",
                    index: None,
                };
                assert_eq!(single.to_string(), "tolerance is NaN or infinite");
            }
        }
        assert_eq!(
            Error::Knots(KnotError::TooClose { index: 0 }).to_string(),
            "knot 0 is closer to its predecessor than the knot range times the machine epsilon: make them equal or move them apart"
        );
        let e: Error = KnotError::Decreasing { index: 2 }.into();
        assert!(core::error::Error::source(&e).is_some());
    }
}
