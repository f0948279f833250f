//! Structured fuzz inputs: numbers biased towards the values that break
//! numeric code, counts biased towards both small and absurd sizes, and
//! the checks every target applies to results.

use arbitrary::{Arbitrary, Result as ArbResult, Unstructured};
use casteljau::glam::{DVec2, DVec3};
use casteljau::{Error, Vector};

/// A number: mostly small values on a coarse grid (so ties and repeats are
/// common), often NaN, infinities, signed zeros, subnormals and values near
/// the overflow range, sometimes any bit pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl<'a> Arbitrary<'a> for Num {
    fn arbitrary(u: &mut Unstructured<'a>) -> ArbResult<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(Num(match tag {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 0.0,
            4 => -0.0,
            5 => 5e-324,
            6 => f64::MIN_POSITIVE / 3.0,
            7 => 1e308,
            8 => -1e308,
            9 => f64::MAX,
            10 => 1e-300,
            11 => 1e300,
            12 => 1e-15,
            13 => 1.0 + f64::EPSILON,
            14..=17 => f64::from_bits(u.arbitrary()?),
            18..=159 => (f64::from(tag) - 88.0) / 8.0,
            _ => f64::from(u.arbitrary::<i16>()?) / 256.0,
        }))
    }

    fn size_hint(_depth: usize) -> (usize, Option<usize>) {
        (1, Some(9))
    }
}

/// A count or index: mostly below 24, sometimes absurd (`usize::MAX`,
/// 2^31, 2^40, just past the crate's limits) and sometimes large but sane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Count(pub usize);

impl<'a> Arbitrary<'a> for Count {
    fn arbitrary(u: &mut Unstructured<'a>) -> ArbResult<Self> {
        let tag: u8 = u.arbitrary()?;
        Ok(Count(match tag {
            0 => usize::MAX,
            1 => usize::MAX / 2,
            2 => 1 << 31,
            3 => 1 << 40,
            4 => (1 << 26) + 1,
            5 => 4097,
            6 => 1 << 16,
            7 => 1000,
            _ => usize::from(tag % 24),
        }))
    }

    fn size_hint(_depth: usize) -> (usize, Option<usize>) {
        (1, Some(1))
    }
}

/// A small count (below 16), for loops the harness itself runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Small(pub usize);

impl<'a> Arbitrary<'a> for Small {
    fn arbitrary(u: &mut Unstructured<'a>) -> ArbResult<Self> {
        Ok(Small(usize::from(u.arbitrary::<u8>()? % 16)))
    }

    fn size_hint(_depth: usize) -> (usize, Option<usize>) {
        (1, Some(1))
    }
}

/// A point in the plane.
#[derive(Clone, Copy, Debug, PartialEq, Arbitrary)]
pub struct P2(pub Num, pub Num);

impl P2 {
    /// The point.
    pub fn get(self) -> DVec2 {
        DVec2::new(self.0.0, self.1.0)
    }
}

/// A point in space.
#[derive(Clone, Copy, Debug, PartialEq, Arbitrary)]
pub struct P3(pub Num, pub Num, pub Num);

impl P3 {
    /// The point.
    pub fn get(self) -> DVec3 {
        DVec3::new(self.0.0, self.1.0, self.2.0)
    }
}

/// The numbers of a list.
pub fn nums(v: &[Num]) -> Vec<f64> {
    v.iter().map(|n| n.0).collect()
}

/// The points of a list.
pub fn points2(v: &[P2]) -> Vec<DVec2> {
    v.iter().map(|p| p.get()).collect()
}

/// The points of a list.
pub fn points3(v: &[P3]) -> Vec<DVec3> {
    v.iter().map(|p| p.get()).collect()
}

/// Formats an error (its `Display` must never panic) and drops it.
pub fn seen(e: &Error) {
    let s = format!("{e}");
    assert!(!s.is_empty());
}

/// An `Ok` holding non-finite values is a broken promise.
pub fn finite<V: Vector>(what: &str, v: &[V]) {
    assert!(
        v.iter().all(Vector::is_finite_vec),
        "{what}: Ok result is not finite: {v:?}"
    );
}

/// The value of a result if it is `Ok`; the error is displayed.
pub fn ok<T>(r: casteljau::Result<T>) -> Option<T> {
    match r {
        Ok(v) => Some(v),
        Err(e) => {
            seen(&e);
            None
        }
    }
}

/// An `Ok` scalar is finite.
pub fn ok_scalar(what: &str, r: casteljau::Result<f64>) -> Option<f64> {
    let v = ok(r)?;
    assert!(v.is_finite(), "{what}: Ok result is not finite: {v}");
    Some(v)
}

/// An `Ok` point is finite.
pub fn ok_point<V: Vector>(what: &str, r: casteljau::Result<V>) -> Option<V> {
    let v = ok(r)?;
    finite(what, &[v]);
    Some(v)
}

/// The largest absolute coordinate of some points (at least 1).
pub fn scale<V: Vector>(v: &[V]) -> f64 {
    v.iter().fold(1.0f64, |m, p| m.max(p.max_abs()))
}

/// Whether a batch result agrees with the single evaluation: to `1e-9`
/// relative to the larger of the values and `scale`, or both not finite.
/// An infinite `scale` (see [`growth`]) means no comparison is made.
pub fn agree<V: Vector>(batch: V, single: V, scale: f64) -> bool {
    if scale.is_infinite() {
        return true;
    }
    if !batch.is_finite_vec() || !single.is_finite_vec() {
        return !batch.is_finite_vec() && !single.is_finite_vec();
    }
    let size = scale.max(batch.max_abs()).max(single.max_abs());
    (batch - single).max_abs() <= 1e-9 * size
}

/// The growth of rounding errors when a degree-`n` polynomial piece on
/// `[a, b]` is evaluated at `t`: `(|1 − x| + |x|)^n` for the local `x`
/// (1 inside the interval, fast growth outside).
///
/// Beyond one interval length past either end the comparison is not made
/// (infinity): extrapolation that far is arithmetic on cancelling terms,
/// and two correct methods may round it differently.
pub fn growth(t: f64, d: casteljau::Interval, n: usize) -> f64 {
    let x = d.local(t);
    if !(-1.0..=2.0).contains(&x) {
        return f64::INFINITY;
    }
    ((1.0 - x).abs() + x.abs()).powi(n.min(i32::MAX as usize) as i32)
}

/// Whether coordinates of this size leave the arithmetic its headroom: the
/// promise that evaluation inside the domain is finite is checked for
/// coordinates up to `1e300` (sums of products of values near `f64::MAX`
/// may round past it).
pub fn sane(scale: f64) -> bool {
    scale <= 1e300
}
