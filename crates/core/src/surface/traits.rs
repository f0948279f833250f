//! What a surface can do, kurbo-style: a parametric surface has a domain
//! (two intervals) and `eval(u, v)`; one with derivatives has
//! `deriv(u, v, ku, kv)` and all partials up to an order at once; a surface
//! in space has a normal. Every surface type implements them next to its
//! definition; the algorithms written once over the traits live here.

use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::vector::Vector;
use glam::DVec3;

/// A parametric surface `S(u, v)` over a rectangle of parameters.
pub trait ParamSurface {
    /// The type of its points.
    type Point: Vector;

    /// The parameter rectangle `[u0, u1] × [v0, v1]`.
    fn domain(&self) -> (Interval, Interval);

    /// The point at `(u, v)`. Outside the domain the polynomial pieces
    /// extrapolate.
    fn eval(&self, u: f64, v: f64) -> Self::Point;

    /// [`ParamSurface::eval`] that refuses non-finite parameters and
    /// results (`eval` itself takes any value: a NaN parameter gives NaN).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite parameter;
    /// [`Error::NumericOverflow`] for a non-finite point (a zero of a
    /// rational surface's denominator outside its domain, an overflow).
    fn eval_checked(&self, u: f64, v: f64) -> Result<Self::Point> {
        crate::vector::check_scalars("surface parameters", &[u, v])?;
        let p = self.eval(u, v);
        crate::vector::check_result("surface point", &[p])?;
        Ok(p)
    }

    /// `S(u_k, v_l)` on the grid of `us × vs`, row by row (`out[k·|vs| + l]`).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `|us|·|vs|` points;
    /// [`Error::NonFinite`] for a non-finite parameter.
    fn eval_grid(&self, us: &[f64], vs: &[f64], out: &mut [Self::Point]) -> Result<()> {
        check_grid(us, vs, out.len())?;
        for (k, &u) in us.iter().enumerate() {
            for (l, &v) in vs.iter().enumerate() {
                out[k * vs.len() + l] = self.eval(u, v);
            }
        }
        Ok(())
    }
}

/// The size `(ku + 1)(kv + 1)` of a table of rational partial derivatives,
/// or `None` beyond [`MAX_PARTIALS`] entries or beyond [`MAX_PARTIALS`]·64
/// steps of the quotient rule over the table (the derivative is then NaN).
pub(crate) fn partials_len(ku: usize, kv: usize) -> Option<usize> {
    // the quotient rule's steps: Σ_{k ≤ ku} Σ_{l ≤ kv} (k + 1)(l + 1)
    let triangle = |k: usize| (k as f64 + 1.0) * (k as f64 + 2.0) / 2.0;
    table_len(ku, kv)
        .filter(|&n| n <= MAX_PARTIALS)
        .filter(|_| triangle(ku) * triangle(kv) <= (MAX_PARTIALS * 64) as f64)
}

/// The largest table of partial derivatives a rational surface computes for
/// one `deriv` (2^20 entries, and 2^26 steps of the quotient rule: orders
/// up to about 125 in both directions, or one up to about 11,500): higher
/// orders give NaN.
pub const MAX_PARTIALS: usize = 1 << 20;

/// [`Error::LengthMismatch`] unless `got` is `expected` (`None`: a length
/// past `usize::MAX`, which no slice has).
fn check_len(what: &'static str, expected: Option<usize>, got: usize) -> Result<()> {
    if expected == Some(got) {
        return Ok(());
    }
    Err(Error::LengthMismatch {
        what,
        expected: expected.unwrap_or(usize::MAX),
        got,
    })
}

/// `(a + 1)(b + 1)`, if it fits.
fn table_len(a: usize, b: usize) -> Option<usize> {
    a.checked_add(1)
        .zip(b.checked_add(1))
        .and_then(|(a, b)| a.checked_mul(b))
}

/// Checks the parameters and the output length of a grid evaluation.
pub(crate) fn check_grid(us: &[f64], vs: &[f64], out: usize) -> Result<()> {
    crate::vector::check_scalars("u parameters", us)?;
    crate::vector::check_scalars("v parameters", vs)?;
    let expected = us.len().checked_mul(vs.len()).ok_or(Error::TooLarge {
        what: "grid",
        requested: usize::MAX,
    })?;
    check_len("grid output", Some(expected), out)
}

/// [`Error::LengthMismatch`] unless `len` is `(order+1)(order+2)/2`, the
/// length of [`ParamSurfaceDeriv::derivs`]'s output.
pub(crate) fn check_derivs(order: usize, len: usize) -> Result<()> {
    let expected = order
        .checked_add(1)
        .zip(order.checked_add(2))
        .and_then(|(a, b)| a.checked_mul(b))
        .map(|n| n / 2);
    check_len("partial derivatives", expected, len)
}

/// [`Error::LengthMismatch`] unless `len` is `(a+1)(b+1)`, the length of
/// [`ParamSurfaceDeriv::partial_table`]'s output.
pub(crate) fn check_table(a: usize, b: usize, len: usize) -> Result<()> {
    check_len("partial derivatives", table_len(a, b), len)
}

/// Fills `out` (the layout of [`ParamSurfaceDeriv::derivs`], up to
/// `order`) from a table of partials (the layout of
/// [`ParamSurfaceDeriv::partial_table`] with `a = b = order`).
pub(crate) fn derivs_from_table<P: Copy>(table: &[P], order: usize, out: &mut [P]) {
    for k in 0..=order {
        for kv in 0..=k {
            out[k * (k + 1) / 2 + kv] = table[(k - kv) * (order + 1) + kv];
        }
    }
}

/// A surface with partial derivatives of every order.
pub trait ParamSurfaceDeriv: ParamSurface {
    /// `∂^{ku+kv} S / ∂u^{ku} ∂v^{kv}` at `(u, v)` (`(0, 0)` is the point).
    fn deriv(&self, u: f64, v: f64, ku: usize, kv: usize) -> Self::Point;

    /// All partials of total order at most `order` at `(u, v)`, by order
    /// and then by `kv`: `S, S_u, S_v, S_uu, S_uv, S_vv, …` — partial
    /// `(ku, kv)` of total order `k = ku + kv` at index `k(k+1)/2 + kv`.
    /// `out` must hold `(order+1)(order+2)/2` points.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] for another length of `out`.
    fn derivs(&self, u: f64, v: f64, order: usize, out: &mut [Self::Point]) -> Result<()> {
        check_derivs(order, out.len())?;
        for k in 0..=order {
            for kv in 0..=k {
                out[k * (k + 1) / 2 + kv] = self.deriv(u, v, k - kv, kv);
            }
        }
        Ok(())
    }

    /// The partials `S^(i, j)` for `i ≤ a`, `j ≤ b` at `(u, v)` into
    /// `out[i·(b+1) + j]`: by default one [`ParamSurfaceDeriv::deriv`] each;
    /// B-spline surfaces (and through them NURBS surfaces) evaluate the
    /// basis derivatives of each direction once for the whole table.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `(a+1)(b+1)` points.
    fn partial_table(
        &self,
        u: f64,
        v: f64,
        a: usize,
        b: usize,
        out: &mut [Self::Point],
    ) -> Result<()> {
        check_table(a, b, out.len())?;
        for i in 0..=a {
            for j in 0..=b {
                out[i * (b + 1) + j] = self.deriv(u, v, i, j);
            }
        }
        Ok(())
    }

    /// `[S, S_u, S_v]` on the grid `us × vs`, row by row
    /// (`out[k·|vs| + l]`): by default point by point; B-spline and NURBS
    /// surfaces compute the basis of every parameter once for the grid.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds `|us|·|vs|` entries;
    /// [`Error::NonFinite`] for a non-finite parameter.
    fn eval_grid_partials(
        &self,
        us: &[f64],
        vs: &[f64],
        out: &mut [[Self::Point; 3]],
    ) -> Result<()> {
        check_grid(us, vs, out.len())?;
        let mut d = [Self::Point::zero(); 3];
        for (k, &u) in us.iter().enumerate() {
            for (l, &v) in vs.iter().enumerate() {
                self.derivs(u, v, 1, &mut d)?;
                out[k * vs.len() + l] = d;
            }
        }
        Ok(())
    }
}

/// The unit normal `S_u × S_v / |S_u × S_v|` of a surface in space at
/// `(u, v)`. Where the first partials are parallel or one vanishes (a
/// degenerate corner or edge: coincident control points, a pole), the
/// normal is the limit of `S_u × S_v` from inside the domain: along the
/// diagonal `(u + σ_u h, v + σ_v h)`, `h → 0⁺` (`σ = −1` at the end of a
/// direction's interval, `+1` elsewhere), the first non-vanishing term of
/// `S_u × S_v = N₀ + h N₁ + h² N₂ + …`, with
/// `N₁ = D_u × S_v + S_u × D_v`, `N₂ = D_u × D_v` and
/// `D_u = σ_u S_uu + σ_v S_uv`, `D_v = σ_u S_uv + σ_v S_vv`.
///
/// ```
/// use casteljau::surface::{BezierPatch, surface_normal};
/// use glam::DVec3;
/// // a triangle-like patch: the edge u = 0 collapses to one point
/// let apex = DVec3::ZERO;
/// let p = BezierPatch::new(vec![
///     vec![apex, apex],
///     vec![DVec3::X, DVec3::new(1.0, 1.0, 0.0)],
/// ])?;
/// assert_eq!(surface_normal(&p, 0.0, 0.5)?, DVec3::Z);
/// # Ok::<(), casteljau::Error>(())
/// ```
///
/// # Errors
/// [`Error::Degenerate`] where no direction is defined (a surface that
/// collapses to a curve or a point there).
pub fn surface_normal<S>(s: &S, u: f64, v: f64) -> Result<DVec3>
where
    S: ParamSurfaceDeriv<Point = DVec3> + ?Sized,
{
    let mut d = [DVec3::ZERO; 6];
    s.derivs(u, v, 2, &mut d)?;
    let [_, su, sv, suu, suv, svv] = d;
    let (du, dv) = s.domain();
    let sign_u = if u >= du.end() { -1.0 } else { 1.0 };
    let sign_v = if v >= dv.end() { -1.0 } else { 1.0 };
    let (d_u, d_v) = (suu * sign_u + suv * sign_v, suv * sign_u + svv * sign_v);
    // the scale against which a term counts as zero
    let scale = [su, sv, d_u, d_v]
        .iter()
        .map(|x| x.norm())
        .fold(0.0f64, f64::max);
    // The first term from the unit partials, so that partials near the
    // underflow range (a thin or tiny surface) keep their normal.
    let (lu, lv) = (su.norm(), sv.norm());
    if lu > 0.0 && lv > 0.0 {
        let t = (su / lu).cross(sv / lv);
        let n = t.norm();
        if n.is_finite() && n > 0.0 && n * (lu / scale) * (lv / scale) > 1e-12 {
            return Ok(t / n);
        }
    }
    let terms = [d_u.cross(sv) + su.cross(d_v), d_u.cross(d_v)];
    for (k, t) in (1u32..).zip(terms) {
        let n = t.norm();
        // a term counts where it is not rounding noise of the products
        // (compared by quotients: the square of the scale may leave the range)
        if n.is_finite() && n > 0.0 && n / scale / scale > 1e-12 * f64::from(k + 1) {
            return Ok(t / n);
        }
    }
    Err(Error::Degenerate {
        what: "surface normal (the surface collapses here)",
    })
}
