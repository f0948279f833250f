"""Generate scipy parity reference data for the casteljau test suite.

The values come from ``scipy.interpolate`` (the PyPI package ``scipy``) so
that the Rust B-spline basis, design-matrix, interpolation and least-squares
code in casteljau can be checked, case by case, against what scipy itself
computes for the same input, rather than against itself.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_scipy_parity_reference.py

This writes ``tests/data/scipy_parity_reference.json``. The output is
deterministic: the random data come from a fixed numpy seed and the file is
laid out in a fixed order, so running the script twice (with the pinned
versions) produces a byte-identical file.

Conventions used throughout the file:

* A spline of degree ``k`` with ``m`` coefficients has the full knot vector
  ``t`` = t[0], ..., t[m + k] (length m + k + 1, non-decreasing). Its base
  interval is [t[k], t[m]], with t[m] = t[len(t) - k - 1].
* ``c``, ``y`` and ``ye`` are lists of rows, one row per coefficient (data
  point, evaluation point); a row has 1 or 2 coordinates, so a scalar spline
  has rows ``[c]``. Scalar data are passed to scipy as 1-D arrays, vector
  data as arrays of shape (n, 2).
* Every number is a JSON float that round-trips exactly to IEEE double
  precision. ``null`` stands for a nan returned by scipy (only allowed in
  ``basis_element``; none occurs with the pinned versions).
* scipy's convention at knots: at an interior knot it returns the limit from
  the right (the polynomial piece that starts there), at the right end t[m]
  of the base interval the limit from the left (the last piece).

File layout:

    {
      "generator":     {"scipy": str, "numpy": str, "python": str},
      "basis_element": [{"id", "k", "t", "x", "values", "d1", "d2"}, ...],
      "design_matrix": [{"id", "k", "t", "x", "n0", "n1", "n2"}, ...],
      "interp":        [{"id", "k", "bc_type", "x", "y", "t", "c",
                         "xe", "ye"}, ...],
      "lsq":           [{"id", "k", "x", "y", "w", "t", "c"}, ...]
    }

* ``basis_element``: ``b = BSpline.basis_element(t, extrapolate=False)`` for
  a local knot vector ``t`` = t[0], ..., t[k + 1] (k + 2 knots, repeated
  knots allowed), i.e. the single B-spline N(x; t[0], ..., t[k + 1]) of
  degree k. ``values``, ``d1`` and ``d2`` are ``b(x)``, ``b(x, nu=1)`` and
  ``b(x, nu=2)`` (flat lists, one number per x). scipy's
  ``b.derivative(nu)`` (which goes through ``splder``) refuses nu > k and
  any local knot vector with a knot of multiplicity k + 1 (basis_element
  pads t with k knots t[0] - 1 and k knots t[k + 1] + 1, which makes such a
  knot internal), so the derivatives are taken with ``nu=`` of the same
  object; where ``derivative(nu)`` works the two agree to rounding (checked
  here). An order above k gives exact zeros. ``x`` is sorted, lies in
  [t[0], t[k + 1]] and contains both ends, every distinct interior knot
  value and random points (15 values in all); extrapolate=False gives nan
  only outside that interval, so at x = t[k + 1] the value is the limit
  from the left.
* ``design_matrix``: ``n0`` is ``BSpline.design_matrix(x, t, k).toarray()``,
  one row per x and one column per basis function (m columns). ``n1`` and
  ``n2`` are the matrices of first and second derivatives: column i is
  ``BSpline(t, e_i, k).derivative(nu)(x)`` for the unit coefficient vector
  e_i, nu = 1, 2; for nu > k (degree 1, nu = 2) the column is exact zeros
  (what ``BSpline(t, e_i, k)(x, nu=nu)`` returns; checked here). ``x`` lies
  in the base interval, is sorted and contains both ends and every distinct
  interior knot value. Knot vectors are clamped (end knots of multiplicity
  k + 1, some with an interior knot of multiplicity 2 or 3) or unclamped
  (all knots simple, the base interval strictly inside the knots).
* ``interp``: ``make_interp_spline(x, y, k, bc_type=bc_type)``; ``t`` and
  ``c`` are scipy's t and c exactly as returned, ``ye`` the spline at the
  sorted parameters ``xe`` (both ends x[0], x[n - 1] and random points in
  between), so curves can be compared independently of the knot
  representation. ``bc_type`` is:

  - null (scipy's default): knots by scipy's not-a-knot rule
    (``_not_a_knot``), n coefficients, with n = len(x) and end knots
    x[0] and x[n - 1] of multiplicity k + 1. The interior knots are, for
    odd k (with h = (k + 1) / 2), the data sites x[h], ..., x[n - 1 - h]
    (for k = 1 every interior site); for even k (with h = k / 2) the
    midpoints (x[i] + x[i + 1]) / 2 for i = h, ..., n - 2 - h (computed as
    written). Either way n - k - 1 interior knots.
  - "natural" (k = 3 only): zero second derivative at both ends; the knots
    are every data site x[0], ..., x[n - 1] with the ends repeated k more
    times (x[0] and x[n - 1] of multiplicity k + 1 = 4), n + 2 coefficients.
  - "periodic" (y[0] == y[-1]): ``len(t) = n + 2k``, ``t[k:n + k]`` = the
    nodes u and t[k] = x[0], t[n + k - 1] = x[n - 1]. For odd k the nodes
    are u = x; for even k u[0] = x[0], u[n - 1] = x[n - 1] and
    u[i] = x[i] - (x[i] - x[i - 1]) / 2 (computed as written) for
    0 < i < n - 1. With d = diff(u), the k knots on each side continue the
    node spacings periodically: t[k - 1 - i] = t[k - i] - d[-1 - i % (n - 1)]
    and t[n + k + i] = t[n + k + i - 1] + d[i % (n - 1)] for i = 0..k - 1.
    ``c`` has len(t) - k - 1 = n + k - 1 rows whose last k rows equal the
    first k exactly; the base interval is exactly [x[0], x[n - 1]].

* ``lsq``: ``make_lsq_spline(x, y, t, k, w=w)`` (default method "qr") with
  a clamped knot vector ``t`` and sorted samples covering every span; ``w``
  is a list of positive weights, or null for equal weights (scipy then uses
  w_j = 1). scipy's docstring (scipy/interpolate/_bsplines.py) states the
  objective as

      \\sum_{j} \\left( w_j \\times (S(x_j) - y_j) \\right)^2

  i.e. it minimizes sum_j (w_j * (S(x_j) - y_j))**2: each residual is
  multiplied by w_j before squaring (the weight is not applied to the
  squared residual). The solver does exactly that, ``y_w = y * w[:, None]``
  with the rows of the collocation matrix scaled by w
  (``_dierckx.data_matrix(x, t, k, w)``) in ``_lsq_solve_qr``. Every case is
  checked here against a dense numpy least-squares solve of
  diag(w) A c = diag(w) y, and shown to differ from the fit with weights
  sqrt(w) (the sum_j w_j * r_j**2 reading).
"""

import json
import math
import platform
from pathlib import Path

import numpy as np
import scipy
from scipy.interpolate import BSpline, make_interp_spline, make_lsq_spline

# Seed for all random data; changing it changes every random case.
SEED = 20261216

# Number of parameters per "basis_element" case (ends and knots included).
BASIS_POINTS = 15

# Number of evaluation points per "interp" case (ends included).
INTERP_EVAL_POINTS = 20

OUTPUT = Path(__file__).resolve().parent / "scipy_parity_reference.json"


# ---------------------------------------------------------------------------
# Conversions to plain Python values


def num(x):
    """Convert a scalar to a finite Python float (exact repr in JSON)."""
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value in reference data: {value!r}")
    return value


def num_or_null(x):
    """Like num, but a nan becomes None (JSON null)."""
    value = float(x)
    if math.isnan(value):
        return None
    return num(value)


def floats(values):
    """A 1-D array-like as a list of Python floats."""
    return [num(v) for v in np.asarray(values).ravel()]


def floats_or_null(values):
    """A 1-D array-like as a list of Python floats, nan as None."""
    return [num_or_null(v) for v in np.asarray(values).ravel()]


def rows_of(array):
    """An (n,) or (n, dim) array as a list of rows; 1-D gives rows [v]."""
    array = np.asarray(array, dtype=np.float64)
    if array.ndim == 1:
        array = array[:, None]
    return [[num(v) for v in row] for row in array]


def base_interval(knots, k):
    """The ends t[k] and t[m] of the base interval of a knot vector."""
    return knots[k], knots[len(knots) - k - 1]


def sorted_params(a, b, inner, rng, total):
    """Sorted parameters in [a, b]: both ends, the given inner values, and
    random points until there are `total` distinct values."""
    values = {float(a), float(b)} | {float(v) for v in inner}
    while len(values) < total:
        values.add(float(rng.uniform(a, b)))
    return sorted(values)


# ---------------------------------------------------------------------------
# Sections


# (id, local knot vector t[0..k+1]); the degree is len(t) - 2.
BASIS_ELEMENTS = [
    ("deg0", [0.0, 1.0]),
    ("deg1-hat", [0.0, 1.0, 2.0]),
    ("deg1-left-double", [0.0, 0.0, 1.0]),
    ("deg2-left-triple", [0.0, 0.0, 0.0, 1.0]),
    ("deg2-mid-double", [0.0, 1.0, 1.0, 2.0]),
    ("deg2-nonuniform", [-1.0, -0.25, 0.5, 2.0]),
    ("deg3-right-double", [0.0, 0.5, 2.0, 2.0, 3.0]),
    ("deg3-uniform", [0.0, 1.0, 2.0, 3.0, 4.0]),
    ("deg3-left-quadruple", [0.0, 0.0, 0.0, 0.0, 1.0]),
    ("deg4-mid-double", [0.0, 0.5, 1.5, 1.5, 2.5, 4.0]),
    ("deg4-mid-triple", [0.0, 1.0, 1.0, 1.0, 2.0, 3.0]),
    ("deg5-nonuniform", [0.0, 0.3, 0.7, 1.2, 1.2, 2.0, 2.5]),
]


def basis_element_cases(rng):
    """Single B-splines on local knot vectors, with derivatives 1 and 2."""
    cases = []
    for case_id, t_local in BASIS_ELEMENTS:
        k = len(t_local) - 2
        a, b = t_local[0], t_local[-1]
        x = np.array(
            sorted_params(a, b, [v for v in t_local if a < v < b], rng, BASIS_POINTS)
        )
        spl = BSpline.basis_element(np.array(t_local), extrapolate=False)
        assert spl.k == k
        columns = [spl(x, nu=nu) for nu in (0, 1, 2)]
        for nu, column in enumerate(columns):
            if nu > k:
                assert np.all(column == 0.0), (case_id, nu)
                continue
            # derivative(nu) agrees where splder accepts the knot vector.
            try:
                with np.errstate(divide="ignore", invalid="ignore"):
                    other = spl.derivative(nu)(x) if nu else spl(x)
            except ValueError:
                continue
            scale = max(1.0, float(np.max(np.abs(column))))
            assert np.allclose(column, other, rtol=0, atol=1e-13 * scale), (case_id, nu)
        # Inside [t[0], t[k + 1]] the values are a partition-of-unity member.
        assert np.all((columns[0] >= 0.0) & (columns[0] <= 1.0)), case_id
        cases.append(
            {
                "id": case_id,
                "k": k,
                "t": floats(t_local),
                "x": floats(x),
                "values": floats_or_null(columns[0]),
                "d1": floats_or_null(columns[1]),
                "d2": floats_or_null(columns[2]),
            }
        )
    return cases


def clamped(k, interior, a=0.0, b=1.0):
    """Clamped knot vector on [a, b] with the given interior knots."""
    return [a] * (k + 1) + [float(v) for v in interior] + [b] * (k + 1)


def design_matrix_cases(rng):
    """Dense design matrices and their first and second derivatives."""
    plan = [
        # (id, degree, knot vector, number of parameters)
        ("clamped-uniform-deg1", 1, clamped(1, [0.25, 0.5, 0.75]), 10),
        ("open-uniform-deg2", 2, [float(i) for i in range(10)], 14),
        (
            "clamped-random-double-deg3",
            3,
            clamped(3, sorted([*rng.uniform(0.05, 0.45, size=2), 0.6, 0.6])),
            18,
        ),
        (
            "open-random-deg3",
            3,
            [-1.0] + floats(-1.0 + np.cumsum(rng.uniform(0.25, 1.5, size=12))),
            20,
        ),
        ("clamped-random-deg4", 4, clamped(4, np.sort(rng.uniform(0.05, 0.95, size=5))), 22),
        (
            "clamped-triple-deg5",
            5,
            clamped(5, [0.2, 0.5, 0.5, 0.5, 0.8], a=-1.0, b=2.0),
            25,
        ),
    ]
    cases = []
    for case_id, k, knots, count in plan:
        t = np.array(knots, dtype=np.float64)
        a, b = base_interval(knots, k)
        inner = [v for v in knots if a < v < b]
        x = np.array(sorted_params(a, b, inner, rng, count))
        m = len(t) - k - 1
        n0 = BSpline.design_matrix(x, t, k).toarray()
        assert n0.shape == (len(x), m)
        derivs = []
        for nu in (1, 2):
            matrix = np.zeros((len(x), m))
            for i in range(m):
                spl = BSpline(t, np.eye(m)[i], k)
                direct = spl(x, nu=nu)
                if nu <= k:
                    matrix[:, i] = spl.derivative(nu)(x)
                    scale = max(1.0, float(np.max(np.abs(direct))))
                    assert np.allclose(matrix[:, i], direct, rtol=0, atol=1e-11 * scale)
                else:
                    assert np.all(direct == 0.0)
            derivs.append(matrix)
        # Partition of unity: the rows of N sum to 1, those of N', N'' to 0.
        assert np.allclose(n0.sum(axis=1), 1.0, rtol=0, atol=1e-14)
        for matrix in derivs:
            scale = max(1.0, float(np.max(np.abs(matrix))))
            assert np.allclose(matrix.sum(axis=1), 0.0, rtol=0, atol=1e-12 * scale)
        cases.append(
            {
                "id": case_id,
                "k": k,
                "t": floats(t),
                "x": floats(x),
                "n0": rows_of(n0),
                "n1": rows_of(derivs[0]),
                "n2": rows_of(derivs[1]),
            }
        )
    return cases


def sample_x(rng, count, spacing):
    """Strictly increasing abscissae: 0, 0.5, 1, ... or random steps."""
    if spacing == "uniform":
        return 0.5 * np.arange(count, dtype=np.float64)
    start = float(rng.uniform(-1.0, 1.0))
    steps = rng.uniform(0.3, 1.5, size=count - 1)
    return np.concatenate([[start], start + np.cumsum(steps)])


def smooth(x, dim):
    """A smooth test function with `dim` components, shape (n, dim)."""
    parts = [np.sin(x), np.cos(0.7 * x) + 0.1 * x]
    return np.column_stack(parts[:dim])


def expected_knots(x, k, bc_type):
    """The knot vector scipy is documented above to build."""
    n = len(x)
    if bc_type is None:
        if k % 2 == 1:
            h = (k + 1) // 2
            inner = x[h : n - h]
        else:
            h = k // 2
            inner = ((x[1:] + x[:-1]) / 2)[h : n - 1 - h]
        assert len(inner) == n - k - 1
        return np.r_[[x[0]] * (k + 1), inner, [x[-1]] * (k + 1)]
    if bc_type == "natural":
        return np.r_[[x[0]] * k, x, [x[-1]] * k]
    if bc_type == "periodic":
        u = x.copy()
        if k % 2 == 0:
            u[1:-1] = x[1:-1] - (x[1:-1] - x[:-2]) / 2
        d = np.diff(u)
        t = np.zeros(n + 2 * k)
        t[k : n + k] = u
        for i in range(k):
            t[k - 1 - i] = t[k - i] - d[-1 - i % (n - 1)]
            t[n + k + i] = t[n + k + i - 1] + d[i % (n - 1)]
        return t
    raise ValueError(bc_type)


def interp_case(rng, k, bc_type, dim, spacing, count):
    """One "interp" case, checked against the documented knot rule."""
    x = sample_x(rng, count, spacing)
    y = smooth(x, dim) + rng.uniform(-0.2, 0.2, size=(count, dim))
    if bc_type == "periodic":
        y[-1] = y[0]
    y_arg = y[:, 0] if dim == 1 else y
    spl = make_interp_spline(x, y_arg, k, bc_type=bc_type)

    assert spl.k == k
    assert np.array_equal(spl.t, expected_knots(x, k, bc_type)), (k, bc_type)
    assert np.allclose(spl(x), y_arg, rtol=0, atol=1e-9)
    coeff_count = {None: count, "natural": count + 2, "periodic": count + k - 1}[bc_type]
    assert len(spl.c) == coeff_count == len(spl.t) - k - 1
    if bc_type == "periodic":
        assert spl.t[k] == x[0] and spl.t[-k - 1] == x[-1]
        assert np.array_equal(spl.c[-k:], spl.c[:k])
    if bc_type == "natural":
        assert np.allclose(spl(x[[0, -1]], nu=2), 0.0, rtol=0, atol=1e-9)

    xe = np.array(sorted_params(x[0], x[-1], [], rng, INTERP_EVAL_POINTS))
    return {
        "id": f"{bc_type or 'default'}-{spacing}-{dim}d-deg{k}-n{count}",
        "k": k,
        "bc_type": bc_type,
        "x": floats(x),
        "y": rows_of(y_arg),
        "t": floats(spl.t),
        "c": rows_of(spl.c),
        "xe": floats(xe),
        "ye": rows_of(spl(xe)),
    }


def interp_cases(rng):
    """Default (not-a-knot) knots for degrees 1..5, then natural and periodic."""
    cases = []
    for k in range(1, 6):
        for spacing in ("uniform", "random"):
            for dim in (1, 2):
                for count in (8, 13, 21):
                    cases.append(interp_case(rng, k, None, dim, spacing, count))
    for dim, spacing, count in ((1, "random", 8), (2, "uniform", 13), (1, "random", 21)):
        cases.append(interp_case(rng, 3, "natural", dim, spacing, count))
    for k in range(2, 6):
        for dim, spacing, count in ((1, "random", 8), (2, "uniform", 13)):
            cases.append(interp_case(rng, k, "periodic", dim, spacing, count))
    return cases


def lsq_cases(rng):
    """Weighted least-squares splines of noisy samples (one unweighted)."""
    plan = [
        # (degree, dim, weighted, number of interior knots, number of samples)
        (2, 1, True, 3, 30),
        (2, 2, True, 4, 40),
        (3, 1, True, 4, 40),
        (3, 2, True, 3, 35),
        (3, 1, False, 5, 50),
    ]
    cases = []
    for k, dim, weighted, n_interior, count in plan:
        a, b = 0.0, 6.0
        # Both ends are samples; the rest are random, so data cover every span.
        x = np.sort(np.concatenate([[a, b], rng.uniform(a, b, size=count - 2)]))
        y = smooth(x, dim) + rng.normal(0.0, 0.05, size=(count, dim))
        interior = np.sort(rng.uniform(a + 0.5, b - 0.5, size=n_interior))
        t = np.array(clamped(k, interior, a=a, b=b))
        w = rng.uniform(0.2, 3.0, size=count) if weighted else None

        y_arg = y[:, 0] if dim == 1 else y
        spl = make_lsq_spline(x, y_arg, t, k, w=w)
        assert np.array_equal(spl.t, t)

        # The objective is sum_j (w_j * (S(x_j) - y_j))**2.
        ww = np.ones(count) if w is None else w
        design = BSpline.design_matrix(x, t, k).toarray()
        ref = np.linalg.lstsq(ww[:, None] * design, ww[:, None] * y, rcond=None)[0]
        assert np.allclose(spl.c.reshape(ref.shape), ref, rtol=0, atol=1e-10)
        if weighted:
            sw = np.sqrt(ww)
            other = np.linalg.lstsq(sw[:, None] * design, sw[:, None] * y, rcond=None)[0]
            assert not np.allclose(other, ref, rtol=0, atol=1e-6)

        cases.append(
            {
                "id": f"{'weighted' if weighted else 'plain'}-{dim}d-deg{k}-n{count}",
                "k": k,
                "x": floats(x),
                "y": rows_of(y_arg),
                "w": floats(w) if weighted else None,
                "t": floats(spl.t),
                "c": rows_of(spl.c),
            }
        )
    return cases


def build():
    """Compute every reference case and return the JSON document as a dict."""
    rng = np.random.default_rng(SEED)
    # Sections draw from one generator in a fixed order.
    return {
        "generator": {
            "scipy": scipy.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
        },
        "basis_element": basis_element_cases(rng),
        "design_matrix": design_matrix_cases(rng),
        "interp": interp_cases(rng),
        "lsq": lsq_cases(rng),
    }


def dumps(doc):
    """Serialise with one case per line: compact, yet diff-friendly."""

    def enc(value):
        return json.dumps(value, allow_nan=False, separators=(",", ":"))

    lines = ["{", f' "generator": {enc(doc["generator"])},']
    sections = [key for key in doc if key != "generator"]
    for i, key in enumerate(sections):
        cases = doc[key]
        lines.append(f" {json.dumps(key)}: [")
        for j, case in enumerate(cases):
            lines.append("  " + enc(case) + ("," if j + 1 < len(cases) else ""))
        lines.append(" ]" + ("," if i + 1 < len(sections) else ""))
    lines.append("}")
    text = "\n".join(lines) + "\n"
    # The custom layout must still be exactly the same document.
    assert json.loads(text) == doc
    return text


def main():
    doc = build()
    OUTPUT.write_text(dumps(doc), encoding="utf-8")
    counts = ", ".join(f"{k}={len(v)}" for k, v in doc.items() if k != "generator")
    print(f"wrote {OUTPUT} ({counts})")


if __name__ == "__main__":
    main()
