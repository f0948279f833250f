"""Generate B-spline reference data for the casteljau test suite.

The values come from ``scipy.interpolate`` (the PyPI package ``scipy``) so
that the Rust B-spline code in casteljau can be checked against an
independent implementation rather than against itself.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_bspline_reference.py

This writes ``tests/data/bspline_reference.json``. The output is
deterministic: the random splines come from a fixed numpy seed and the file
is laid out in a fixed order, so running the script twice (with the pinned
versions) produces a byte-identical file.

Conventions used throughout the file:

* A spline of degree ``k`` with ``m`` coefficients has the full knot vector
  ``knots`` = t[0], ..., t[m + k] (length m + k + 1, non-decreasing). Its
  base interval is [t[k], t[m]], with t[m] = knots[len(knots) - k - 1].
* ``coeffs`` (and ``y`` in the fitting sections) is a list of rows, one row
  per control point (data point); a row has 1, 2 or 3 coordinates, so a
  scalar spline has rows ``[c]``.
* Every number is a JSON float that round-trips exactly to IEEE double
  precision.

File layout:

    {
      "generator":     {"scipy": str, "numpy": str, "python": str},
      "evaluate":      [{"id", "degree", "knots", "coeffs", "x",
                         "values", "d1", "d2", "d3"}, ...],
      "design_matrix": [{"id", "degree", "knots", "x", "matrix"}, ...],
      "insert":        [{"id", "degree", "knots", "coeffs", "x_new", "mult",
                         "knots_out", "coeffs_out"}, ...],
      "interp":        [{"id", "degree", "x", "y", "bc_type",
                         "knots", "coeffs"}, ...],
      "lsq":           [{"id", "degree", "x", "y", "w",
                         "knots", "coeffs"}, ...]
    }

* ``evaluate``: ``BSpline(knots, coeffs, degree, extrapolate=False)`` at the
  parameters ``x`` (``values``) and its derivatives of order 1, 2 and 3
  (``d1``, ``d2``, ``d3``; each a list of rows like ``values``). A
  derivative of order above the degree is identically zero, and scipy
  returns exact zeros for it, so ``d2`` is zero for degree 1 and ``d3`` for
  degrees 1 and 2. ``x`` is sorted and contains both ends of the base
  interval, every distinct knot value strictly inside it, and random points.
  scipy's convention at knots: at an interior knot it returns the limit from
  the right (the polynomial piece that starts there), at the right end
  t[m] of the base interval the limit from the left (the last piece). This
  matters at knots where a derivative jumps, e.g. a knot of multiplicity
  ``degree``. Knot vectors are clamped (end knots of multiplicity k + 1),
  open (unclamped: all knots distinct, the base interval strictly inside),
  or clamped with interior knots of multiplicity 2 up to ``degree``.
* ``design_matrix``: ``BSpline.design_matrix(x, knots, degree).toarray()``,
  one row per parameter and one column per basis function (m columns),
  with the same knot convention as ``evaluate``.
* ``insert``: ``scipy.interpolate.insert(x_new, (knots, c, degree),
  m=mult)``, called once per coordinate with 1-D coefficient arrays.
  FITPACK returns coefficient arrays padded to the length of the new knot
  vector; only the first len(knots_out) - degree - 1 entries belong to the
  spline (the rest are unspecified, sometimes uninitialised memory) and
  only those are stored. Every case is checked here by evaluating the new
  spline against the original one. Most knot vectors are clamped; two open
  ones are included because scipy handles them correctly as well. Inserting
  exactly at the right end t[m] of the base interval is not used: scipy
  accepts it but returns a spline that differs from the original there.
* ``interp``: ``make_interp_spline(x, y, degree, bc_type=...)``; ``knots``
  and ``coeffs`` are scipy's t and c exactly as returned. ``bc_type`` is
  null (scipy's default, which for degree 3 is not-a-knot), one of the
  strings "natural", "clamped" (zero first derivative at both ends),
  "not-a-knot" or "periodic", or explicit end derivatives
  ``{"start": [[1, d0]], "end": [[1, d1]]}`` (scipy's
  ``([(1, d0)], [(1, d1)])``, each d a list with one entry per
  coordinate). For "periodic" (where y[0] == y[-1]) scipy's knot vector
  extends k knots beyond each end of the data, repeating the data spacings
  periodically: len(knots) = len(x) + 2k and the base interval is exactly
  [x[0], x[-1]]; the coeffs then have len(x) + k - 1 rows whose last k
  rows repeat the first k exactly.
* ``lsq``: ``make_lsq_spline(x, y, knots, degree, w)``, the weighted
  least-squares spline with the given (clamped) knots; ``w`` is a list of
  positive weights, or null for equal weights.
"""

import json
import math
import platform
from pathlib import Path

import numpy as np
import scipy
from scipy.interpolate import BSpline, insert, make_interp_spline, make_lsq_spline

# Seed for all random data; changing it changes every random case.
SEED = 20261215

DEGREES = range(1, 6)
COORD_RANGE = (-10.0, 10.0)

# Number of parameters per "evaluate" case (knots and ends included).
EVAL_POINTS = 12

# Number of points at which each "insert" result is checked.
INSERT_CHECK_POINTS = 50
INSERT_TOLERANCE = 1e-12

OUTPUT = Path(__file__).resolve().parent / "bspline_reference.json"


# ---------------------------------------------------------------------------
# Conversions to plain Python values


def num(x):
    """Convert a scalar to a finite Python float (exact repr in JSON)."""
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value in reference data: {value!r}")
    return value


def floats(values):
    """A 1-D array-like as a list of Python floats."""
    return [num(v) for v in np.asarray(values).ravel()]


def rows_of(array):
    """An (n,) or (n, dim) array as a list of rows; 1-D gives rows [v]."""
    array = np.asarray(array, dtype=np.float64)
    if array.ndim == 1:
        array = array[:, None]
    return [[num(v) for v in row] for row in array]


def base_interval(knots, k):
    """The ends t[k] and t[m] of the base interval of a knot vector."""
    return knots[k], knots[len(knots) - k - 1]


def interior_knot_values(knots, k):
    """Distinct knot values strictly inside the base interval."""
    a, b = base_interval(knots, k)
    return sorted({float(v) for v in knots if a < v < b})


# ---------------------------------------------------------------------------
# Knot vectors


def clamped(k, interior):
    """Clamped knot vector on [0, 1] with the given interior knots (in [0, 1])."""
    return [0.0] * (k + 1) + [float(v) for v in interior] + [1.0] * (k + 1)


def knot_vector(kind, k, rng):
    """A knot vector of the named kind for degree k (a list of floats).

    Kinds:
      bezier          clamped, no interior knots (a single polynomial piece)
      clamped-uniform clamped on [0, 1] with 4 equally spaced interior knots
      clamped-random  clamped on [0, 1] with 4 random interior knots
      open-uniform    unclamped, knots 0, 1, 2, ... (all simple)
      open-random     unclamped, random strictly increasing knots
      mult2           clamped, one interior knot of multiplicity 2
      multk           clamped, one interior knot of multiplicity k
    """
    if kind == "bezier":
        return clamped(k, [])
    if kind == "clamped-uniform":
        return clamped(k, [0.2, 0.4, 0.6, 0.8])
    if kind == "clamped-random":
        return clamped(k, np.sort(rng.uniform(0.05, 0.95, size=4)))
    if kind == "open-uniform":
        # 5 spans in the base interval [k, k + 5].
        return [float(i) for i in range(2 * k + 6)]
    if kind == "open-random":
        steps = rng.uniform(0.25, 1.5, size=2 * k + 5)
        return [-1.0] + floats(-1.0 + np.cumsum(steps))
    if kind == "mult2":
        a, b = rng.uniform(0.1, 0.4), rng.uniform(0.6, 0.9)
        return clamped(k, [a, 0.5, 0.5, b])
    if kind == "multk":
        a, b = rng.uniform(0.1, 0.4), rng.uniform(0.6, 0.9)
        return clamped(k, [a] + [0.5] * k + [b])
    raise ValueError(f"unknown knot-vector kind {kind!r}")


def kinds_for_degree(k):
    """Knot-vector kinds used for degree k (multiplicities stay <= k)."""
    kinds = ["bezier", "clamped-uniform", "clamped-random", "open-uniform", "open-random"]
    if k >= 2:
        kinds.append("mult2")
    if k >= 3:
        kinds.append("multk")
    return kinds


def random_coeffs(rng, count, dim):
    """`count` random control points of dimension `dim`, as an array."""
    return rng.uniform(*COORD_RANGE, size=(count, dim))


def eval_params(knots, k, rng, total=EVAL_POINTS):
    """Sorted parameters: both base-interval ends, every interior knot value,
    and random interior points up to `total` values (at least three)."""
    a, b = base_interval(knots, k)
    fixed = [a, b] + interior_knot_values(knots, k)
    extra = max(3, total - len(fixed))
    random = rng.uniform(a, b, size=extra)
    return sorted(set(fixed) | {float(v) for v in random})


# ---------------------------------------------------------------------------
# Sections


def check_one_sided(spl, knots, k, x):
    """Confirm scipy's knot convention on a piecewise-constant derivative.

    For degree k <= 3 the derivative of order k is constant on every span.
    At an interior knot scipy must give the value of the span to the right,
    and at the right end t[m] the value of the last span.
    """
    if k > 3:
        return
    a, b = base_interval(knots, k)
    breaks = [v for v in sorted(set(knots)) if a <= v <= b]
    spans = list(zip(breaks[:-1], breaks[1:]))
    for xi in x:
        if xi == b:
            lo, hi = spans[-1]
        elif xi in breaks:
            lo, hi = next(s for s in spans if s[0] == xi)
        else:
            continue
        at_knot = spl(np.array([xi]), nu=k)
        inside = spl(np.array([0.5 * (lo + hi)]), nu=k)
        assert np.allclose(at_knot, inside, rtol=1e-9, atol=1e-9), (xi, at_knot, inside)


def evaluate_case(case_id, k, knots, coeffs, x):
    """One "evaluate" case: values and derivatives 1..3 at x."""
    t = np.array(knots, dtype=np.float64)
    c = np.array(coeffs, dtype=np.float64)
    xs = np.array(x, dtype=np.float64)
    spl = BSpline(t, c, k, extrapolate=False)
    derivs = [spl(xs, nu=nu) for nu in (1, 2, 3)]
    # Orders above the degree must come back as exact zeros.
    for nu, d in zip((1, 2, 3), derivs):
        if nu > k:
            assert np.all(d == 0.0), (case_id, nu)
    check_one_sided(spl, knots, k, x)
    return {
        "id": case_id,
        "degree": k,
        "knots": floats(t),
        "coeffs": rows_of(c),
        "x": floats(xs),
        "values": rows_of(spl(xs)),
        "d1": rows_of(derivs[0]),
        "d2": rows_of(derivs[1]),
        "d3": rows_of(derivs[2]),
    }


def evaluate_cases(rng):
    """Fixed cubic case, then random splines over degrees and knot kinds."""
    fixed_knots = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0]
    fixed_coeffs = [[float(i), float(i * i)] for i in range(6)]
    fixed_x = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
    cases = [evaluate_case("fixed-2d-cubic", 3, fixed_knots, fixed_coeffs, fixed_x)]

    index = 0
    for k in DEGREES:
        for kind in kinds_for_degree(k):
            dim = 1 + index % 3
            index += 1
            knots = knot_vector(kind, k, rng)
            coeffs = random_coeffs(rng, len(knots) - k - 1, dim)
            x = eval_params(knots, k, rng)
            cases.append(evaluate_case(f"{kind}-{dim}d-deg{k}", k, knots, coeffs, x))
    return cases


def design_matrix_cases(rng):
    """Dense design matrices for two knot kinds per degree."""
    cases = []
    for k in DEGREES:
        second = "multk" if k >= 2 else "open-uniform"
        for kind in ("clamped-random", second):
            knots = knot_vector(kind, k, rng)
            x = eval_params(knots, k, rng, total=9)
            matrix = BSpline.design_matrix(
                np.array(x), np.array(knots, dtype=np.float64), k
            ).toarray()
            # Partition of unity holds on the base interval.
            assert np.allclose(matrix.sum(axis=1), 1.0, rtol=0, atol=1e-14)
            cases.append(
                {
                    "id": f"{kind}-deg{k}",
                    "degree": k,
                    "knots": floats(knots),
                    "x": floats(x),
                    "matrix": rows_of(matrix),
                }
            )
    return cases


def insert_case(case_id, k, knots, coeffs, x_new, mult):
    """One "insert" case, checked against the original spline."""
    t = np.array(knots, dtype=np.float64)
    c = np.array(coeffs, dtype=np.float64)
    columns = []
    t_out = None
    for j in range(c.shape[1]):
        tt, cc, kk = insert(x_new, (t, c[:, j].copy(), k), m=mult)
        assert kk == k
        assert t_out is None or np.array_equal(t_out, tt)
        t_out = np.asarray(tt, dtype=np.float64)
        # Drop FITPACK's padding beyond the real coefficients.
        columns.append(np.asarray(cc, dtype=np.float64)[: len(t_out) - k - 1])
    c_out = np.column_stack(columns)

    assert len(t_out) == len(t) + mult
    assert np.count_nonzero(t_out == x_new) == np.count_nonzero(t == x_new) + mult
    a, b = base_interval(knots, k)
    xs = np.linspace(a, b, INSERT_CHECK_POINTS)
    error = np.max(np.abs(BSpline(t_out, c_out, k)(xs) - BSpline(t, c, k)(xs)))
    assert error < INSERT_TOLERANCE, (case_id, error)

    return {
        "id": case_id,
        "degree": k,
        "knots": floats(t),
        "coeffs": rows_of(c),
        "x_new": num(x_new),
        "mult": mult,
        "knots_out": floats(t_out),
        "coeffs_out": rows_of(c_out),
    }


def insert_cases(rng):
    """Knot insertion: fresh values, existing knots, first and last spans.

    Multiplicities are kept at most the degree (including the existing
    multiplicity of the knot being raised).
    """
    cases = []
    index = 0
    for k in DEGREES:
        dim = 1 + index % 3
        index += 1
        # Clamped on [0, 1] with three simple interior knots; the middle one
        # is reused as the "existing" knot.
        interior = np.sort(rng.uniform(0.15, 0.85, size=3))
        knots = clamped(k, interior)
        coeffs = random_coeffs(rng, len(knots) - k - 1, dim)
        existing = float(interior[1])
        fresh = float(rng.uniform(interior[0], interior[1]))
        first = float(rng.uniform(0.0, interior[0]))
        last = float(rng.uniform(interior[2], 1.0))

        plan = [("fresh", fresh, 1)]
        if k >= 2:
            plan.append(("existing", existing, 1))
            plan.append(("fresh", fresh, 2))
        if k >= 3:
            plan.append(("fresh", fresh, k))
            plan.append(("existing", existing, k - 1))
        plan.append(("first-span", first, 1))
        plan.append(("last-span", last, min(2, k)))

        for label, x_new, mult in plan:
            case_id = f"clamped-{dim}d-deg{k}-{label}-m{mult}"
            cases.append(insert_case(case_id, k, knots, coeffs, x_new, mult))

    # Two open (unclamped) knot vectors.
    for k, dim in ((2, 2), (3, 3)):
        knots = knot_vector("open-uniform", k, rng)
        coeffs = random_coeffs(rng, len(knots) - k - 1, dim)
        a, b = base_interval(knots, k)
        x_new = float(rng.uniform(a, b))
        cases.append(insert_case(f"open-{dim}d-deg{k}-fresh-m1", k, knots, coeffs, x_new, 1))
    return cases


def sample_x(rng, count, start=0.0):
    """Strictly increasing, non-uniformly spaced abscissae."""
    steps = rng.uniform(0.3, 1.5, size=count - 1)
    return np.concatenate([[start], start + np.cumsum(steps)])


def smooth(x, dim):
    """A smooth test function with `dim` components, shape (n, dim)."""
    parts = [np.sin(x), np.cos(0.7 * x) + 0.1 * x, np.exp(-0.1 * x) * np.sin(1.3 * x)]
    return np.column_stack(parts[:dim])


def interp_cases(rng):
    """make_interp_spline for the default and named boundary conditions."""
    plan = [
        # (degree, bc label, dim, number of points)
        (1, None, 1, 6),
        (2, None, 2, 7),
        (3, None, 1, 9),
        (4, None, 3, 10),
        (5, None, 2, 12),
        (3, "not-a-knot", 2, 8),
        (3, "natural", 1, 8),
        (3, "natural", 3, 11),
        (3, "clamped", 2, 9),
        (3, "derivs", 1, 7),
        (3, "derivs", 2, 10),
        (3, "periodic", 1, 8),
        (3, "periodic", 2, 12),
    ]
    cases = []
    for k, label, dim, count in plan:
        x = sample_x(rng, count, start=float(rng.uniform(-1.0, 1.0)))
        y = smooth(x, dim) + rng.uniform(-0.2, 0.2, size=(count, dim))
        if label == "periodic":
            y[-1] = y[0]
        if label == "derivs":
            d0 = rng.uniform(-2.0, 2.0, size=dim)
            d1 = rng.uniform(-2.0, 2.0, size=dim)
            stored_bc = {"start": [[1, floats(d0)]], "end": [[1, floats(d1)]]}
        else:
            stored_bc = label

        # Scalar data goes to scipy as a 1-D array, vector data as (n, dim).
        y_arg = y[:, 0] if dim == 1 else y
        if label == "derivs":
            bc = (
                [(1, d0[0] if dim == 1 else d0)],
                [(1, d1[0] if dim == 1 else d1)],
            )
        else:
            bc = label
        spl = make_interp_spline(x, y_arg, k, bc_type=bc)
        assert np.allclose(spl(x), y_arg, rtol=0, atol=1e-9)
        if label == "periodic":
            assert len(spl.t) == count + 2 * k
            assert spl.t[k] == x[0] and spl.t[-k - 1] == x[-1]
            assert np.array_equal(spl.c[-k:], spl.c[:k])

        name = label or "default"
        cases.append(
            {
                "id": f"{name}-{dim}d-deg{k}-n{count}",
                "degree": k,
                "x": floats(x),
                "y": rows_of(y_arg),
                "bc_type": stored_bc,
                "knots": floats(spl.t),
                "coeffs": rows_of(spl.c),
            }
        )
    return cases


def lsq_cases(rng):
    """Least-squares splines of noisy samples, with and without weights."""
    plan = [
        # (degree, dim, weighted, number of interior knots, number of samples)
        (3, 1, False, 3, 30),
        (3, 1, True, 4, 40),
        (3, 2, True, 3, 35),
        (3, 3, False, 5, 50),
        (1, 2, True, 4, 25),
        (2, 1, False, 3, 30),
        (4, 1, True, 2, 30),
        (5, 2, False, 3, 45),
    ]
    cases = []
    for k, dim, weighted, n_interior, count in plan:
        a, b = 0.0, 6.0
        # Both ends are samples; the rest are random, so data cover every span.
        x = np.sort(np.concatenate([[a, b], rng.uniform(a, b, size=count - 2)]))
        y = smooth(x, dim) + rng.normal(0.0, 0.05, size=(count, dim))
        interior = np.sort(rng.uniform(a + 0.5, b - 0.5, size=n_interior))
        t = np.concatenate([[a] * (k + 1), interior, [b] * (k + 1)])
        w = rng.uniform(0.5, 2.0, size=count) if weighted else None

        y_arg = y[:, 0] if dim == 1 else y
        spl = make_lsq_spline(x, y_arg, t, k, w=w)
        cases.append(
            {
                "id": f"{'weighted' if weighted else 'plain'}-{dim}d-deg{k}-n{count}",
                "degree": k,
                "x": floats(x),
                "y": rows_of(y_arg),
                "w": floats(w) if weighted else None,
                "knots": floats(spl.t),
                "coeffs": rows_of(spl.c),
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
        "evaluate": evaluate_cases(rng),
        "design_matrix": design_matrix_cases(rng),
        "insert": insert_cases(rng),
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
