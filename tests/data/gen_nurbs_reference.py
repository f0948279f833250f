"""Generate NURBS (rational B-spline) reference data for the casteljau test suite.

The values come from ``geomdl`` (the PyPI package ``geomdl``, NURBS-Python)
so that the Rust NURBS code in casteljau can be checked against an
independent implementation rather than against itself. Every value is
additionally re-derived here by a second, deliberately simple evaluator
(homogeneous Cox-de Boor basis and the quotient rule), and the derivatives
are checked against finite differences of the point evaluation.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_nurbs_reference.py

This writes ``tests/data/nurbs_reference.json``. The output is
deterministic: the random curves come from Python's ``random.Random`` with a
fixed seed and the file is laid out in a fixed order, so running the script
twice (with the pinned versions) produces a byte-identical file.

Conventions used throughout the file:

* A NURBS curve of degree ``k`` with ``m`` control points has the full knot
  vector ``knots`` = t[0], ..., t[m + k] (length m + k + 1, non-decreasing)
  and the domain [t[k], t[m]], with t[m] = knots[len(knots) - k - 1]. All
  knot vectors here are clamped (end knots of multiplicity k + 1).
* ``points`` is a list of rows, one row per control point, holding the
  Cartesian coordinates P_i (2 or 3 of them). They are NOT multiplied by
  the weights. ``weights`` holds the positive weights w_i, one per point.
  The curve is C(u) = sum N_i(u) w_i P_i / sum N_i(u) w_i, i.e. the
  homogeneous B-spline with control points (w_i P_i, w_i), projected.
* Every number is a JSON float that round-trips exactly to IEEE double
  precision.

File layout:

    {
      "generator": {"geomdl": str, "python": str},
      "evaluate":  [{"id", "degree", "knots", "points", "weights", "u",
                     "values", "d1", "d2"}, ...],
      "circles":   [{"id", "degree", "knots", "points", "weights",
                     "center", "radius", "u", "values"}, ...]
    }

* ``evaluate``: random rational curves of degrees 1 to 5 in 2 and 3
  dimensions, with weights drawn uniformly from [0.2, 5], plus three fixed
  curves (a rational line whose derivatives are known in closed form, a
  quarter circle, and a cubic with unit weights that equals the
  non-rational "fixed-2d-cubic" case of bspline_reference.json). Knot
  vectors are clamped: a single Bezier piece, uniform interior knots,
  random interior knots on a random domain, an interior knot of
  multiplicity 2 (degree >= 2) and one of multiplicity k (degree >= 3,
  where the curve is only C0). ``values`` is ``evaluate_single(u)``;
  ``d1`` and ``d2`` are the first and second derivatives of the rational
  curve C(u) with respect to u, from ``derivatives(u, order=2)`` (entries
  1 and 2 of its result). Note that a rational curve of degree 1 has a
  non-zero second derivative in general. ``u`` is sorted and contains both
  ends of the domain, every distinct interior knot value (multiple knots
  included) and random points.
* Convention at knots (the same as scipy's in bspline_reference.json):
  geomdl locates u in the span t[s] <= u < t[s + 1], so at an interior knot
  the values and derivatives are those of the polynomial piece to the
  RIGHT (the right limit), and at the right end t[m] of the domain those of
  the last piece (the left limit). This matters at knots of multiplicity
  >= degree, where the first derivative jumps, and at knots of multiplicity
  >= degree - 1 for the second derivative; such parameters are included on
  purpose, and the self-check confirms that geomdl matches the right limit
  there (the left limit, computed as well, differs at those knots).
* ``circles``: exact quadratic NURBS circles and circular arcs with the
  given ``center`` (2 coordinates) and ``radius``, built here with the
  standard construction of The NURBS Book (Piegl and Tiller, Algorithm
  A7.1): the arc is split into n equal pieces of sweep at most 90 degrees
  (120 for the 7-point full circle); the end points of each piece lie on
  the circle, its middle control point is the intersection of the end
  tangents and has weight cos(sweep / 2), and the knot vector is
  [0, 0, 0, 1/n, 1/n, ..., (n-1)/n, (n-1)/n, 1, 1, 1]. geomdl evaluates
  them (``values``); every value lies on the circle to 1e-14 relative to
  the radius. The full circles use the 9-point (square) and the 7-point
  (triangle) control polygons; both start and end at angle 0.

Notes on the geomdl API (version pinned in requirements.txt):

* ``geomdl.NURBS.Curve`` stores homogeneous control points. ``ctrlptsw``
  expects WEIGHTED rows (w x, w y, [w z,] w); passing Cartesian rows with
  the weight appended, (x, y, w), silently describes a different curve.
  Alternatively ``ctrlpts`` (Cartesian rows) may be set first and
  ``weights`` afterwards; geomdl then forms the weighted rows itself. Both
  routes are used here and must give identical results. The curve is
  created with ``normalize_kv=False`` so that knot vectors (and the
  domain) are used exactly as given rather than rescaled to [0, 1].
* ``derivatives(u, order=2)`` implements Algorithm A4.2 (RatCurveDerivs):
  it returns [C(u), C'(u), C''(u)] for the rational curve, not the
  derivatives of the homogeneous curve.
* geomdl 5.4.0 itself has no shapes module. The separate PyPI package
  ``geomdl.shapes`` (1.3.0) has ``curve2d.full_circle(radius)`` and
  ``curve2d.full_circle2(radius)``, but they are not exact circles:
  ``full_circle`` uses 0.707 for sqrt(2)/2 (radial error about 2.6e-5) and
  ``full_circle2`` places the 7-point polygon incorrectly (radial error
  about 0.15). The circles here are therefore constructed explicitly and
  only evaluated by geomdl.
"""

import json
import math
import platform
import random
from pathlib import Path

import geomdl
from geomdl import NURBS

# Seed for all random data; changing it changes every random case.
SEED = 20261216

DEGREES = range(1, 6)
COORD_RANGE = (-10.0, 10.0)
WEIGHT_RANGE = (0.2, 5.0)

# Number of parameters per case (knots and ends included).
EVAL_POINTS = 9
CIRCLE_POINTS = 16

# Step of the finite-difference check of the derivatives.
FD_STEP = 1e-6
# Tolerances of the self-checks (relative to the size of the checked rows).
FD_TOLERANCE = 1e-6
INDEPENDENT_TOLERANCE = 1e-12
CIRCLE_TOLERANCE = 1e-14

OUTPUT = Path(__file__).resolve().parent / "nurbs_reference.json"

# Largest discrepancies seen by the self-checks, printed at the end.
STATS = {
    "independent_values": 0.0,
    "independent_d1": 0.0,
    "independent_d2": 0.0,
    "fd_d1": 0.0,
    "fd_d2": 0.0,
    "circle_radius": 0.0,
}
# Interior knots where the left and right limits of d1 (d2) differ.
JUMPS = {"d1": 0, "d2": 0}


def record(name, value):
    """Keep the largest value seen for one self-check statistic."""
    STATS[name] = max(STATS[name], value)


# ---------------------------------------------------------------------------
# Conversions to plain Python values


def num(x):
    """Convert a scalar to a finite Python float (exact repr in JSON)."""
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value in reference data: {value!r}")
    return value


def floats(values):
    """A sequence of numbers as a list of Python floats."""
    return [num(v) for v in values]


def rows_of(rows):
    """A sequence of rows as a list of lists of Python floats."""
    return [floats(row) for row in rows]


def rel_diff(a, b):
    """Max-norm distance of two rows, relative to the size of b (at least 1)."""
    scale = max(1.0, max(abs(v) for v in b))
    return max(abs(x - y) for x, y in zip(a, b)) / scale


# ---------------------------------------------------------------------------
# Knot vectors and parameters


def domain(knots, k):
    """The ends t[k] and t[m] of the domain of a knot vector."""
    return knots[k], knots[len(knots) - k - 1]


def interior_knot_values(knots, k):
    """Distinct knot values strictly inside the domain."""
    a, b = domain(knots, k)
    return sorted({v for v in knots if a < v < b})


def clamped(k, interior, a=0.0, b=1.0):
    """Clamped knot vector on [a, b] with the given interior knots."""
    return [a] * (k + 1) + [float(v) for v in interior] + [b] * (k + 1)


def knot_vector(kind, k, rng):
    """A clamped knot vector of the named kind for degree k.

    Kinds:
      bezier          no interior knots (a single polynomial piece) on [0, 1]
      clamped-uniform 4 equally spaced interior knots on [0, 1]
      clamped-random  4 random interior knots on a random domain [a, b]
      mult2           one interior knot of multiplicity 2, on [0, 1]
      multk           one interior knot of multiplicity k, on [0, 1]
    """
    if kind == "bezier":
        return clamped(k, [])
    if kind == "clamped-uniform":
        return clamped(k, [0.2, 0.4, 0.6, 0.8])
    if kind == "clamped-random":
        a = rng.uniform(-2.0, 0.0)
        b = a + rng.uniform(0.5, 4.0)
        width = b - a
        interior = sorted(rng.uniform(a + 0.05 * width, b - 0.05 * width) for _ in range(4))
        return clamped(k, interior, a, b)
    if kind == "mult2":
        lo, hi = rng.uniform(0.1, 0.4), rng.uniform(0.6, 0.9)
        return clamped(k, [lo, 0.5, 0.5, hi])
    if kind == "multk":
        lo, hi = rng.uniform(0.1, 0.4), rng.uniform(0.6, 0.9)
        return clamped(k, [lo] + [0.5] * k + [hi])
    raise ValueError(f"unknown knot-vector kind {kind!r}")


def kinds_for_degree(k):
    """Knot-vector kinds used for degree k (multiplicities stay <= k)."""
    kinds = ["bezier", "clamped-uniform", "clamped-random"]
    if k >= 2:
        kinds.append("mult2")
    if k >= 3:
        kinds.append("multk")
    return kinds


def params(knots, k, rng, total):
    """Sorted parameters: both domain ends, every interior knot value, and
    random interior points up to `total` values (at least three)."""
    a, b = domain(knots, k)
    fixed = [a, b] + interior_knot_values(knots, k)
    extra = max(3, total - len(fixed))
    return sorted(set(fixed) | {rng.uniform(a, b) for _ in range(extra)})


# ---------------------------------------------------------------------------
# geomdl curves


def weighted_rows(points, weights):
    """Homogeneous control points (w x, w y, [w z,] w)."""
    return [[c * w for c in p] + [w] for p, w in zip(points, weights)]


def geomdl_curve(k, knots, points, weights):
    """A geomdl NURBS curve from Cartesian points and weights.

    The weighted rows are passed through ``ctrlptsw``; the same curve is
    also built through the ``ctrlpts`` + ``weights`` setters and must give
    identical homogeneous control points.
    """
    curve = NURBS.Curve(normalize_kv=False)
    curve.degree = k
    curve.ctrlptsw = weighted_rows(points, weights)
    curve.knotvector = knots
    assert curve.knotvector == knots

    other = NURBS.Curve(normalize_kv=False)
    other.degree = k
    other.ctrlpts = [list(p) for p in points]
    other.weights = list(weights)
    other.knotvector = knots
    assert other.ctrlptsw == curve.ctrlptsw
    return curve


# ---------------------------------------------------------------------------
# Independent evaluation: homogeneous Cox-de Boor basis and quotient rule


def active_span(knots, k, u, side):
    """Index s of the non-empty span [t[s], t[s+1]] used at u.

    ``side`` "right" takes t[s] <= u < t[s+1] (the piece starting at u when
    u is a knot), "left" takes t[s] < u <= t[s+1] (the piece ending at u).
    """
    a, b = domain(knots, k)
    assert a <= u <= b
    m = len(knots) - k - 1
    for s in range(k, m):
        lo, hi = knots[s], knots[s + 1]
        if lo == hi:
            continue
        if (side == "right" and lo <= u < hi) or (side == "left" and lo < u <= hi):
            return s
    raise ValueError(f"no {side} span at u = {u!r}")


def basis_derivative(knots, i, p, order, u, span):
    """The derivative of the given order of N_{i,p} at u (Cox-de Boor).

    The degree-0 functions are the indicator of the chosen span, which
    selects the polynomial piece; terms with a zero-length support vanish.
    """
    if p == 0:
        return 1.0 if (order == 0 and i == span) else 0.0
    left_len = knots[i + p] - knots[i]
    right_len = knots[i + p + 1] - knots[i + 1]
    if order == 0:
        total = 0.0
        if left_len > 0.0:
            total += (u - knots[i]) / left_len * basis_derivative(knots, i, p - 1, 0, u, span)
        if right_len > 0.0:
            total += (knots[i + p + 1] - u) / right_len * basis_derivative(
                knots, i + 1, p - 1, 0, u, span
            )
        return total
    # N^(r)_{i,p} = p (N^(r-1)_{i,p-1} / left_len - N^(r-1)_{i+1,p-1} / right_len)
    total = 0.0
    if left_len > 0.0:
        total += p / left_len * basis_derivative(knots, i, p - 1, order - 1, u, span)
    if right_len > 0.0:
        total -= p / right_len * basis_derivative(knots, i + 1, p - 1, order - 1, u, span)
    return total


def independent_eval(k, knots, points, weights, u, side):
    """C(u), C'(u) and C''(u) of the rational curve on the chosen side."""
    span = active_span(knots, k, u, side)
    lifted = weighted_rows(points, weights)
    dim = len(points[0])
    # Homogeneous curve A(u) = (w C, w) and its first two derivatives.
    homo = []
    for order in range(3):
        row = [0.0] * (dim + 1)
        for i in range(span - k, span + 1):
            n = basis_derivative(knots, i, k, order, u, span)
            row = [r + n * c for r, c in zip(row, lifted[i])]
        homo.append(row)
    (a0, w0), (a1, w1), (a2, w2) = [(h[:dim], h[dim]) for h in homo]
    # Quotient rule: A = w C, A' = w' C + w C', A'' = w'' C + 2 w' C' + w C''.
    c0 = [x / w0 for x in a0]
    c1 = [(x - w1 * y) / w0 for x, y in zip(a1, c0)]
    c2 = [(x - 2.0 * w1 * y - w2 * z) / w0 for x, y, z in zip(a2, c1, c0)]
    return c0, c1, c2


# ---------------------------------------------------------------------------
# Finite differences


def fd_derivative(f, u, a, b, knots, h=FD_STEP):
    """Second-order finite difference of the row-valued f at u.

    Central inside a span; one-sided at knots, from the side that geomdl's
    convention uses (right at interior knots and at a, left at b), so the
    stencil never straddles a knot where the derivative may jump.
    """
    if u == b:
        f0, f1, f2 = f(u), f(u - h), f(u - 2.0 * h)
        return [(3.0 * p - 4.0 * q + r) / (2.0 * h) for p, q, r in zip(f0, f1, f2)]
    if u in knots:
        f0, f1, f2 = f(u), f(u + h), f(u + 2.0 * h)
        return [(-3.0 * p + 4.0 * q - r) / (2.0 * h) for p, q, r in zip(f0, f1, f2)]
    return [(p - q) / (2.0 * h) for p, q in zip(f(u + h), f(u - h))]


def check_fd_room(knots, u, h=FD_STEP):
    """The stencil at u must not reach another knot value."""
    others = [abs(u - t) for t in set(knots) if t != u]
    assert min(others) > 4.0 * h, (u, min(others))


# ---------------------------------------------------------------------------
# Sections


def evaluate_case(case_id, k, knots, points, weights, u):
    """One "evaluate" case: values and rational derivatives 1, 2 at u."""
    curve = geomdl_curve(k, knots, points, weights)
    a, b = domain(knots, k)
    values, d1, d2 = [], [], []
    for x in u:
        point = curve.evaluate_single(x)
        ders = curve.derivatives(x, order=2)
        assert len(ders) == 3
        assert rel_diff(ders[0], point) < 1e-14, (case_id, x)
        values.append(point)
        d1.append(ders[1])
        d2.append(ders[2])

    # Independent evaluation on geomdl's side of every knot.
    for x, p0, p1, p2 in zip(u, values, d1, d2):
        side = "left" if x == b else "right"
        c0, c1, c2 = independent_eval(k, knots, points, weights, x, side)
        record("independent_values", rel_diff(p0, c0))
        record("independent_d1", rel_diff(p1, c1))
        record("independent_d2", rel_diff(p2, c2))
        for got, want in ((p0, c0), (p1, c1), (p2, c2)):
            assert rel_diff(got, want) < INDEPENDENT_TOLERANCE, (case_id, x, got, want)
        if a < x < b:
            # Count the knots where the two one-sided limits really differ,
            # i.e. where the right-limit convention above was exercised.
            _, o1, o2 = independent_eval(k, knots, points, weights, x, "left")
            JUMPS["d1"] += rel_diff(o1, c1) > 1e-6
            JUMPS["d2"] += rel_diff(o2, c2) > 1e-6

    # Finite differences: d1 from the points, d2 from geomdl's d1.
    def first(x):
        return curve.derivatives(x, order=1)[1]

    for x, p1, p2 in zip(u, d1, d2):
        check_fd_room(knots, x)
        e1 = rel_diff(fd_derivative(curve.evaluate_single, x, a, b, knots), p1)
        e2 = rel_diff(fd_derivative(first, x, a, b, knots), p2)
        record("fd_d1", e1)
        record("fd_d2", e2)
        assert e1 < FD_TOLERANCE, (case_id, x, e1)
        assert e2 < FD_TOLERANCE, (case_id, x, e2)

    return {
        "id": case_id,
        "degree": k,
        "knots": floats(knots),
        "points": rows_of(points),
        "weights": floats(weights),
        "u": floats(u),
        "values": rows_of(values),
        "d1": rows_of(d1),
        "d2": rows_of(d2),
    }


def random_points(rng, count, dim):
    """`count` random control points of dimension `dim`."""
    return [[rng.uniform(*COORD_RANGE) for _ in range(dim)] for _ in range(count)]


def random_weights(rng, count):
    """`count` random positive weights."""
    return [rng.uniform(*WEIGHT_RANGE) for _ in range(count)]


def fixed_cases():
    """Curves with known closed forms or known non-rational counterparts."""
    cases = []

    # Rational line from (0, 0) to (1, 0) with weights 1 and 3:
    # x(u) = 3u / (1 + 2u), x' = 3 / (1 + 2u)^2, x'' = -12 / (1 + 2u)^3.
    u = [0.0, 0.125, 0.25, 0.5, 0.75, 1.0]
    case = evaluate_case(
        "fixed-2d-rational-line", 1, [0.0, 0.0, 1.0, 1.0], [[0.0, 0.0], [1.0, 0.0]], [1.0, 3.0], u
    )
    for x, p, d1, d2 in zip(u, case["values"], case["d1"], case["d2"]):
        s = 1.0 + 2.0 * x
        assert abs(p[0] - 3.0 * x / s) < 1e-15 and p[1] == 0.0
        assert abs(d1[0] - 3.0 / s**2) < 1e-14 and d1[1] == 0.0
        assert abs(d2[0] + 12.0 / s**3) < 1e-13 and d2[1] == 0.0
    cases.append(case)

    # Quarter of the unit circle: C(u) lies on the circle, C' is tangent.
    u = [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0]
    case = evaluate_case(
        "fixed-2d-quarter-circle",
        2,
        [0.0, 0.0, 0.0, 1.0, 1.0, 1.0],
        [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        [1.0, math.sqrt(0.5), 1.0],
        u,
    )
    for p, d1 in zip(case["values"], case["d1"]):
        assert abs(math.hypot(*p) - 1.0) < 1e-15
        assert abs(p[0] * d1[0] + p[1] * d1[1]) < 1e-14
    cases.append(case)

    # Unit weights: the "fixed-2d-cubic" B-spline of bspline_reference.json.
    cases.append(
        evaluate_case(
            "fixed-2d-cubic-unit-weights",
            3,
            [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 3.0, 3.0],
            [[float(i), float(i * i)] for i in range(6)],
            [1.0] * 6,
            [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0],
        )
    )
    return cases


def evaluate_cases(rng):
    """Fixed curves, then random curves over degrees and knot kinds."""
    cases = fixed_cases()
    index = 0
    for k in DEGREES:
        for kind in kinds_for_degree(k):
            dim = 2 + index % 2
            index += 1
            knots = knot_vector(kind, k, rng)
            count = len(knots) - k - 1
            points = random_points(rng, count, dim)
            weights = random_weights(rng, count)
            u = params(knots, k, rng, EVAL_POINTS)
            case_id = f"{kind}-{dim}d-deg{k}"
            cases.append(evaluate_case(case_id, k, knots, points, weights, u))
    return cases


# Exact cosines and sines of the angles (in degrees) that the circle
# constructions meet, so that e.g. the 9-point circle has the control
# points (1, 0), (1, 1), (0, 1), ... exactly.
_EXACT_COS = {
    0: 1.0,
    30: math.sqrt(3.0) / 2.0,
    45: math.sqrt(0.5),
    60: 0.5,
    90: 0.0,
    120: -0.5,
    135: -math.sqrt(0.5),
    150: -math.sqrt(3.0) / 2.0,
    180: -1.0,
}


def cos_deg(angle):
    """cos of an angle in degrees, exact (correctly rounded) where known."""
    reduced = angle % 360.0
    if reduced > 180.0:
        reduced = 360.0 - reduced
    if reduced in _EXACT_COS:
        return _EXACT_COS[reduced]
    return math.cos(math.radians(angle))


def sin_deg(angle):
    """sin of an angle in degrees, via cos(90 - angle)."""
    return cos_deg(90.0 - angle)


def arc(center, radius, start, sweep, pieces):
    """Control points, weights and knots of an exact NURBS circular arc.

    The arc starts at angle ``start`` (degrees) and sweeps ``sweep`` degrees
    counter-clockwise in ``pieces`` equal quadratic pieces (each of sweep
    below 180 degrees). The middle control point of a piece with unit end
    directions e0, e1 is the intersection of the end tangents,
    center + radius (e0 + e1) / (1 + e0 . e1), with weight cos(sweep / 2).
    """
    step = sweep / pieces
    assert 0.0 < step < 180.0
    cx, cy = center
    directions = [
        (cos_deg(start + j * step), sin_deg(start + j * step)) for j in range(pieces + 1)
    ]
    cos_step = cos_deg(step)
    mid_weight = cos_deg(step / 2.0)
    points = [[cx + radius * directions[0][0], cy + radius * directions[0][1]]]
    weights = [1.0]
    for (x0, y0), (x1, y1) in zip(directions[:-1], directions[1:]):
        scale = radius / (1.0 + cos_step)
        points.append([cx + scale * (x0 + x1), cy + scale * (y0 + y1)])
        points.append([cx + radius * x1, cy + radius * y1])
        weights += [mid_weight, 1.0]
    interior = [j / pieces for j in range(1, pieces) for _ in range(2)]
    return points, weights, clamped(2, interior)


def circle_case(case_id, center, radius, start, sweep, pieces, rng):
    """One "circles" case, checked to lie on the circle."""
    points, weights, knots = arc(center, radius, start, sweep, pieces)
    curve = geomdl_curve(2, knots, points, weights)
    u = params(knots, 2, rng, CIRCLE_POINTS)
    values = [curve.evaluate_single(x) for x in u]
    cx, cy = center
    for x, p in zip(u, values):
        error = abs(math.hypot(p[0] - cx, p[1] - cy) - radius) / radius
        record("circle_radius", error)
        assert error <= CIRCLE_TOLERANCE, (case_id, x, error)
        side = "left" if x == 1.0 else "right"
        mine, _, _ = independent_eval(2, knots, points, weights, x, side)
        assert rel_diff(p, mine) < INDEPENDENT_TOLERANCE, (case_id, x)
    # The arc starts and ends at the expected angles.
    for p, angle in ((values[0], start), (values[-1], start + sweep)):
        assert abs(p[0] - (cx + radius * cos_deg(angle))) < 1e-14 * max(1.0, radius)
        assert abs(p[1] - (cy + radius * sin_deg(angle))) < 1e-14 * max(1.0, radius)
    return {
        "id": case_id,
        "degree": 2,
        "knots": floats(knots),
        "points": rows_of(points),
        "weights": floats(weights),
        "center": floats(center),
        "radius": num(radius),
        "u": floats(u),
        "values": rows_of(values),
    }


def circle_cases(rng):
    """Full circles (9- and 7-point) and arcs for a few centers and radii."""
    plan = [
        # (id, center, radius, start angle, sweep, pieces)
        ("full-9pt-unit", (0.0, 0.0), 1.0, 0.0, 360.0, 4),
        ("full-9pt", (1.5, -2.0), 2.5, 0.0, 360.0, 4),
        ("full-7pt-unit", (0.0, 0.0), 1.0, 0.0, 360.0, 3),
        ("full-7pt", (-0.75, 0.5), 0.4, 0.0, 360.0, 3),
        ("quarter-unit", (0.0, 0.0), 1.0, 0.0, 90.0, 1),
        ("half-90to270", (0.25, 0.25), 1.75, 90.0, 180.0, 2),
        ("arc-30to250", (2.0, 1.0), 3.0, 30.0, 220.0, 3),
    ]
    return [
        circle_case(case_id, center, radius, start, sweep, pieces, rng)
        for case_id, center, radius, start, sweep, pieces in plan
    ]


def build():
    """Compute every reference case and return the JSON document as a dict."""
    rng = random.Random(SEED)
    # Sections draw from one generator in a fixed order.
    return {
        "generator": {
            "geomdl": geomdl.__version__,
            "python": platform.python_version(),
        },
        "evaluate": evaluate_cases(rng),
        "circles": circle_cases(rng),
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
    print("largest self-check discrepancies (relative):")
    for name, value in STATS.items():
        print(f"  {name}: {value:.3e}")
    print(f"interior knots with a jump: d1 {JUMPS['d1']}, d2 {JUMPS['d2']}")


if __name__ == "__main__":
    main()
