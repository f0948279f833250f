//! Bounds of every curve type, written once over its Bézier pieces
//! ([`crate::curve::ParamCurveBounds`]): the box of the control points, the
//! tight box from the zeros of the derivative, and the convex hull.

use alloc::vec::Vec;
use glam::DVec2;

use crate::curve::ParamCurveBezier;
use crate::curve::bezier::{BoundingBox, bernstein_roots, convex_hull};
use crate::curve::piece::BezierPiece;
use crate::error::{Error, Result};
use crate::poly::bernstein_product;
use crate::vector::Vector;

/// The box of the projected Bézier control points of every piece (it holds
/// the curve when every weight is positive: lecture Thm. 3.3.1, §5.1.1).
/// O(number of control points).
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
/// assert_eq!(c.control_box().max, DVec2::new(2.0, 2.0));
/// # Ok::<(), casteljau::Error>(())
/// ```
pub fn control_box<C: ParamCurveBezier + ?Sized>(c: &C) -> BoundingBox<C::Point> {
    let mut out: Option<BoundingBox<C::Point>> = None;
    c.for_each_piece(&mut |p| {
        let b = p.control_box();
        out = Some(match out {
            None => b,
            Some(o) => o.including(b.min).including(b.max),
        });
    });
    // Every curve type has at least one piece; a start point stands in otherwise.
    out.unwrap_or_else(|| {
        let p = c.eval(c.domain().start());
        BoundingBox { min: p, max: p }
    })
}

/// The smallest axis-aligned box holding the curve over its domain: the
/// piece ends and, per coordinate, the interior zeros of the derivative,
/// found by Bernstein subdivision ([`bernstein_roots`]). For a polynomial
/// piece the derivative's Bernstein coefficients are the differences
/// `Δx_i`; for a rational piece `x = X/W` the zeros are those of
/// `X'W − XW'`, a polynomial of degree `2n − 1` in Bernstein form
/// (products of Bernstein polynomials). O(pieces · d · n² log(1/ε)).
///
/// ```
/// use casteljau::prelude::*;
/// use casteljau::BezierCurve;
/// use glam::DVec2;
/// let c = BezierCurve::new(vec![DVec2::ZERO, DVec2::new(1.0, 2.0), DVec2::new(2.0, 0.0)])?;
/// let b = c.bounding_box()?;
/// assert_eq!(b.max, DVec2::new(2.0, 1.0)); // the apex of the parabola
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::NumericOverflow`] if a coordinate or a derivative overflows.
pub fn bounding_box<C: ParamCurveBezier + ?Sized>(c: &C) -> Result<BoundingBox<C::Point>> {
    let mut out: Option<BoundingBox<C::Point>> = None;
    let mut result = Ok(());
    c.for_each_piece(&mut |p| {
        if result.is_err() {
            return;
        }
        match piece_box(&p) {
            Ok(b) => {
                out = Some(match out {
                    None => b,
                    Some(o) => o.including(b.min).including(b.max),
                })
            }
            Err(e) => result = Err(e),
        }
    });
    result?;
    let b = out.unwrap_or_else(|| {
        let p = c.eval(c.domain().start());
        BoundingBox { min: p, max: p }
    });
    if !(b.min.is_finite_vec() && b.max.is_finite_vec()) {
        return Err(Error::NumericOverflow {
            what: "bounding box",
        });
    }
    Ok(b)
}

/// The tight box of one piece. A rational piece is first brought to its
/// balanced form (end weights equal, by the reparametrization of lecture
/// §5.1.3, `w_i ↦ w_i ρ^i`, `ρ = (w_0/w_n)^(1/n)`): the same curve, whose
/// extrema no longer crowd into an end where a weight is tiny.
fn piece_box<V: Vector>(p: &BezierPiece<'_, V>) -> Result<BoundingBox<V>> {
    match balanced(p) {
        Some(b) => piece_box_of(&b),
        None => piece_box_of(p),
    }
}

/// The balanced form of a rational piece whose end weights differ, if its
/// numbers stay finite.
fn balanced<V: Vector>(p: &BezierPiece<'_, V>) -> Option<BezierPiece<'static, V>> {
    let w = p.weights()?;
    let n = p.degree();
    let (w0, wn) = (w[0], w[n]);
    if n == 0 || w0 * wn <= 0.0 || w0 == wn {
        return None;
    }
    let rho = crate::math::powf(w0 / wn, 1.0 / n as f64);
    let factors: Vec<f64> = (0..=n).map(|i| crate::math::powi(rho, i) / w0).collect();
    let weights: Vec<f64> = w.iter().zip(&factors).map(|(w, f)| w * f).collect();
    let weighted: Vec<V> = p
        .weighted_points()
        .iter()
        .zip(&factors)
        .map(|(q, f)| *q * *f)
        .collect();
    let fine = factors.iter().all(|v| v.is_finite() && *v != 0.0)
        && weights.iter().all(|v| v.is_finite())
        && weighted.iter().all(Vector::is_finite_vec);
    fine.then(|| {
        BezierPiece::rational(
            alloc::borrow::Cow::Owned(weighted),
            alloc::borrow::Cow::Owned(weights),
            p.domain(),
        )
    })
}

fn piece_box_of<V: Vector>(p: &BezierPiece<'_, V>) -> Result<BoundingBox<V>> {
    let n = p.degree();
    let mut b = BoundingBox {
        min: p.point(0),
        max: p.point(0),
    }
    .including(p.point(n));
    if n < 2 && p.weights().is_none() {
        return Ok(b);
    }
    let pts = p.weighted_points();
    for axis in 0..V::DIM {
        let x: Vec<f64> = pts.iter().map(|q| q.coord(axis)).collect();
        // The derivative's coefficients (up to a positive factor): they
        // overflow only for coordinates (or weights) near f64::MAX, and
        // scaling by powers of two moves no root.
        let derivative = |sx: f64, sw: f64| -> Vec<f64> {
            let x: Vec<f64> = x.iter().map(|v| v * sx).collect();
            match p.weights() {
                None => x.windows(2).map(|w| w[1] - w[0]).collect(),
                Some(w) => {
                    let w: Vec<f64> = w.iter().map(|v| v * sw).collect();
                    let dx: Vec<f64> = x.windows(2).map(|v| v[1] - v[0]).collect();
                    let dw: Vec<f64> = w.windows(2).map(|v| v[1] - v[0]).collect();
                    let a = bernstein_product(&dx, &w);
                    let c = bernstein_product(&x, &dw);
                    a.iter().zip(&c).map(|(a, c)| a - c).collect()
                }
            }
        };
        if x.len() < 2 {
            continue;
        }
        let mut coeffs = derivative(1.0, 1.0);
        if coeffs.iter().any(|c| !c.is_finite()) {
            let unit = |v: &mut dyn Iterator<Item = f64>| {
                let m = v.fold(0.0f64, |m, a| m.max(a.abs()));
                if m > 1.0 {
                    // 2^−e with 2^e ≥ m: a power of two, so exact
                    crate::math::powi(0.5, crate::math::ceil(crate::math::log2(m)) as usize)
                } else {
                    1.0
                }
            };
            let sx = unit(&mut x.iter().copied());
            let sw = p.weights().map_or(1.0, |w| unit(&mut w.iter().copied()));
            coeffs = derivative(sx, sw);
        }
        if coeffs.iter().any(|c| !c.is_finite()) {
            return Err(Error::NumericOverflow {
                what: "derivative of a coordinate",
            });
        }
        let roots = match bernstein_roots(&coeffs, 1e-15) {
            Ok(r) => r,
            Err(Error::Degenerate { .. }) | Err(Error::TooShort { got: 0, .. }) => continue, // constant
            Err(e) => return Err(e),
        };
        for r in roots {
            b = b.including(p.eval_local(r));
        }
    }
    Ok(b)
}

/// The convex hull of the projected Bézier control points of a planar
/// curve, counter-clockwise (it holds the curve when every weight is
/// positive: lecture Thm. 3.3.1; chapter eq. 6.14). For a B-spline it is the
/// hull of its Bézier points, which lies inside that of its de Boor points.
///
/// ```
/// use casteljau::curve::bounds::hull;
/// use casteljau::BSplineCurve;
/// use glam::DVec2;
/// let c = BSplineCurve::clamped_uniform(vec![DVec2::ZERO, DVec2::new(2.0, 2.0), DVec2::new(4.0, 0.0)], 2)?;
/// assert_eq!(hull(&c).len(), 3);
/// # Ok::<(), casteljau::Error>(())
/// ```
pub fn hull<C: ParamCurveBezier<Point = DVec2> + ?Sized>(c: &C) -> Vec<DVec2> {
    let mut pts = Vec::new();
    c.for_each_piece(&mut |p| pts.extend((0..=p.degree()).map(|i| p.point(i))));
    convex_hull(&pts)
}
