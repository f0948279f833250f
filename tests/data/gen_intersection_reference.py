"""Generate curve-curve intersection reference data for the casteljau test suite.

The intersections come from the independent PyPI package ``bezier``
(``bezier.Curve.intersect`` with its default, geometric strategy) so that
the Rust intersection code in casteljau can be checked against a
third-party implementation rather than against itself.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_intersection_reference.py

This writes ``tests/data/intersection_reference.json``. The output is
deterministic: the random curves come from a fixed numpy seed, every
accept/reject decision below depends only on those curves, and the file is
laid out in a fixed order, so running the script twice (with the pinned
versions) produces a byte-identical file.

File layout (all numbers are JSON floats that round-trip exactly to IEEE
double precision; a point or control point is a list [x, y], and a list of
control points has one row per point):

    {
      "generator": {"bezier": str, "numpy": str, "python": str},
      "cases":     [{"id", "a", "b", "hits", "points"}, ...]
    }

* ``a``, ``b``: the control points of two planar Bezier curves A and B;
  the degree of a curve is its number of control points minus one and its
  parameter domain is [0, 1].
* ``hits``: every intersection as a pair [s, t], with s the parameter on A
  and t the parameter on B, exactly as returned by
  ``bezier.Curve.intersect`` (A intersected with B), sorted by s and then
  by t. An empty list means the curves do not meet.
* ``points``: the point A(s) for each hit, in the same order
  (``bezier.Curve.evaluate_multi``).

Only transversal intersections are included: no tangential contact and no
overlapping pieces. Every case passes these checks, made here before it is
written:

* for every hit, |A(s) - B(t)| < 1e-10 * scale, where scale is the largest
  absolute control-point coordinate of the pair (at least 1);
* two hits differ by at least 1e-6 in s and by at least 1e-6 in t;
* at every hit the tangents A'(s) and B'(t) are nonzero and the sine of the
  angle between them is at least 1e-3;
* the number of hits equals the number of proper crossings of fine
  polylines through A and B (2003 segments each, uniform in the parameter),
  an independent check that no intersection is missing or duplicated.

Cases, in file order:

* ``fixed-*``: hand-made pairs. A cubic against a line crossing it 3 times;
  two quadratics crossing at 2 and at 4 points; two cubics crossing at 9
  points; a cubic against a quadratic crossing at 6 points; two degree-7
  curves crossing at 49 points and a degree-7 curve against a line
  crossing it 7 times; two arcs whose bounding boxes overlap but which do
  not meet; a cubic crossed by a line near its start, at s close to 0.001.
  The many-point pairs are graphs y = c * T_n(x) and x = c * T_m(y) of
  Chebyshev polynomials on [-1, 1] (c slightly above 1, the second graph
  shifted a little so that s and t differ at every hit). A hand-made pair
  that failed a check would stop the script.
* ``random-cubic-line-NN``, ``random-cubic-cubic-NN``,
  ``random-deg7-deg7-NN``: pairs with control-point coordinates drawn
  uniformly from [-10, 10] (A first, row by row, then B). A drawn pair is
  skipped when bezier raises an exception for it or when it fails a check
  above; a pair without any hit is skipped once a quarter of the pairs of
  its group have none, so most random pairs do intersect. Drawing goes on
  until the group is full; NN numbers the written pairs of a group from 00.
"""

import json
import math
import platform
from fractions import Fraction
from math import comb
from pathlib import Path

import bezier
import numpy as np

# Seed for the random curves; changing it changes every random case.
SEED = 20261215

# Random groups: (id prefix, degree of A, degree of B, number of pairs).
RANDOM_GROUPS = [
    ("random-cubic-line", 3, 1, 10),
    ("random-cubic-cubic", 3, 3, 40),
    ("random-deg7-deg7", 7, 7, 20),
]
COORD_RANGE = (-10.0, 10.0)
# At most this fraction of a random group may be pairs without a hit.
MAX_EMPTY_FRACTION = 0.25
# Give up (with an error) if a group needs more draws than this per pair.
MAX_DRAWS_PER_PAIR = 50

# Acceptance checks (see the module docstring).
RESIDUAL_TOL = 1e-10
MIN_SEPARATION = 1e-6
MIN_SINE = 1e-3
POLYLINE_SEGMENTS = 2003

OUTPUT = Path(__file__).resolve().parent / "intersection_reference.json"


def chebyshev_bernstein(n):
    """Bernstein coefficients (exact) of T_n(2s - 1) on s in [0, 1]."""
    # Power coefficients of the Chebyshev polynomials T_0 .. T_n in x.
    polys = [[Fraction(1)], [Fraction(0), Fraction(1)]]
    for k in range(2, n + 1):
        twice = [Fraction(0)] + [2 * c for c in polys[k - 1]]
        prev = polys[k - 2] + [Fraction(0)] * (len(twice) - len(polys[k - 2]))
        polys.append([p - q for p, q in zip(twice, prev)])
    # Substitute x = 2s - 1 to get power coefficients in s.
    power = [Fraction(0)] * (n + 1)
    x_pow = [Fraction(1)]
    for c in polys[n]:
        for j, v in enumerate(x_pow):
            power[j] += c * v
        nxt = [Fraction(0)] * (len(x_pow) + 1)
        for j, v in enumerate(x_pow):
            nxt[j] -= v
            nxt[j + 1] += 2 * v
        x_pow = nxt
    # Power basis to Bernstein basis: b_i = sum_j C(i, j) / C(n, j) * a_j.
    return [
        sum(Fraction(comb(i, j), comb(n, j)) * power[j] for j in range(i + 1))
        for i in range(n + 1)
    ]


def chebyshev_graph(n, scale, dx=Fraction(0), dy=Fraction(0), transpose=False):
    """Control points of y = scale * T_n(x) on x in [-1, 1], shifted by
    (dx, dy); with ``transpose`` the graph x = scale * T_n(y) instead."""
    rows = []
    for i, b in enumerate(chebyshev_bernstein(n)):
        u = Fraction(2 * i, n) - 1
        v = scale * b
        x, y = (v, u) if transpose else (u, v)
        rows.append([float(x + dx), float(y + dy)])
    return rows


def near_start_pair():
    """A cubic and a line through the point of the cubic at s = 0.001."""
    a = [[0.0, 0.0], [1.0, 3.0], [3.0, -1.0], [4.0, 2.0]]
    p = to_curve(a).evaluate(0.001)[:, 0]
    d = np.array([1.0, -0.5])
    b = [[num(c) for c in p - d], [num(c) for c in p + d]]
    return a, b


def fixed_pairs():
    """Hand-made pairs, in a fixed order: (id, A rows, B rows)."""
    f = Fraction
    return [
        # y = 6s(1-s)(1-2s) against y = (1 - 2s)/2: s = 1/2 and 6s(1-s) = 1/2.
        (
            "fixed-cubic-line-3",
            [[0.0, 0.0], [1.0, 2.0], [2.0, -2.0], [3.0, 0.0]],
            [[-1.0, 5.0 / 6.0], [4.0, -5.0 / 6.0]],
        ),
        (
            "fixed-quad-quad-2",
            [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]],
            [[-0.25, 1.5], [1.5, -0.5], [2.25, 1.25]],
        ),
        (
            "fixed-quad-quad-4",
            chebyshev_graph(2, f(11, 10)),
            chebyshev_graph(2, f(11, 10), f(1, 20), f(-1, 50), transpose=True),
        ),
        (
            "fixed-cubic-cubic-9",
            chebyshev_graph(3, f(6, 5)),
            chebyshev_graph(3, f(6, 5), f(1, 20), f(-1, 50), transpose=True),
        ),
        (
            "fixed-cubic-quad-6",
            chebyshev_graph(3, f(6, 5)),
            chebyshev_graph(2, f(11, 10), f(3, 100), f(-1, 50), transpose=True),
        ),
        (
            "fixed-deg7-deg7-49",
            chebyshev_graph(7, f(11, 10)),
            chebyshev_graph(7, f(11, 10), f(3, 100), f(-1, 50), transpose=True),
        ),
        (
            "fixed-deg7-line-7",
            chebyshev_graph(7, f(11, 10)),
            [[-1.1, -0.3], [1.2, 0.4]],
        ),
        # Nested arcs: B lies strictly inside the region under A.
        (
            "fixed-disjoint",
            [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]],
            [[0.5, 0.2], [0.75, 0.8], [1.25, 0.9], [1.5, 0.2]],
        ),
        ("fixed-near-start", *near_start_pair()),
    ]


def to_curve(rows):
    """Build a bezier.Curve from a list of control points (one per row)."""
    nodes = np.asfortranarray(np.array(rows, dtype=np.float64).T)
    return bezier.Curve(nodes, degree=nodes.shape[1] - 1)


def num(x):
    """Convert a scalar to a finite Python float (exact repr in JSON)."""
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value in reference data: {value!r}")
    return value


def rows_of(nodes):
    """Turn a (dim, count) numpy array into a list of points (rows)."""
    return [[num(c) for c in column] for column in np.asarray(nodes).T]


def polyline_crossings(a, b, segments=POLYLINE_SEGMENTS):
    """Number of proper crossings between polylines through curves a and b."""
    s = np.linspace(0.0, 1.0, segments + 1)
    p = a.evaluate_multi(s).T
    q = b.evaluate_multi(s).T
    p0, dp = p[:-1, None, :], (p[1:] - p[:-1])[:, None, :]
    q0, dq = q[None, :-1, :], (q[1:] - q[:-1])[None, :, :]

    def cross(u, v):
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    count = 0
    step = 200
    for lo in range(0, segments, step):
        hi = min(lo + step, segments)
        a0, da = p0[lo:hi], dp[lo:hi]
        o1 = cross(da, q0 - a0)
        o2 = cross(da, q0 + dq - a0)
        o3 = cross(dq, a0 - q0)
        o4 = cross(dq, a0 + da - q0)
        count += int(np.count_nonzero((o1 * o2 < 0) & (o3 * o4 < 0)))
    return count


def check_pair(a_rows, b_rows):
    """Intersect A with B and run every acceptance check.

    Returns (hits, points, None) for an accepted pair, or
    (None, None, reason) for a rejected one.
    """
    a, b = to_curve(a_rows), to_curve(b_rows)
    try:
        raw = a.intersect(b)
    except Exception as exc:  # bezier signals hard cases by raising
        return None, None, f"bezier raised {type(exc).__name__}"
    hits = sorted((num(s), num(t)) for s, t in np.asarray(raw).T)
    if not hits:
        return [], [], None

    for values in (sorted(h[0] for h in hits), sorted(h[1] for h in hits)):
        if any(v1 - v0 < MIN_SEPARATION for v0, v1 in zip(values, values[1:])):
            return None, None, "hits too close"

    scale = max(1.0, float(np.max(np.abs(np.array(a_rows + b_rows)))))
    s_values = np.array([h[0] for h in hits], dtype=np.float64)
    t_values = np.array([h[1] for h in hits], dtype=np.float64)
    points_a = a.evaluate_multi(s_values)
    points_b = b.evaluate_multi(t_values)
    residual = np.max(np.hypot(*(points_a - points_b)))
    if not residual < RESIDUAL_TOL * scale:
        return None, None, "residual too large"

    for s, t in hits:
        da = a.evaluate_hodograph(s)[:, 0]
        db = b.evaluate_hodograph(t)[:, 0]
        norms = np.hypot(*da) * np.hypot(*db)
        if not norms > 0.0:
            return None, None, "zero tangent"
        if abs(da[0] * db[1] - da[1] * db[0]) / norms < MIN_SINE:
            return None, None, "near-tangential hit"

    if polyline_crossings(a, b) != len(hits):
        return None, None, "polyline count differs"

    return [list(h) for h in hits], rows_of(points_a), None


def case(case_id, a_rows, b_rows, hits, points):
    return {"id": case_id, "a": a_rows, "b": b_rows, "hits": hits, "points": points}


def build():
    """Compute every reference case; return the document and a summary."""
    doc = {
        "generator": {
            "bezier": bezier.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
        },
        "cases": [],
    }
    summary = []

    fixed = fixed_pairs()
    for case_id, a_rows, b_rows in fixed:
        hits, points, reason = check_pair(a_rows, b_rows)
        if reason is not None:
            raise RuntimeError(f"hand-made pair {case_id} failed: {reason}")
        doc["cases"].append(case(case_id, a_rows, b_rows, hits, points))
    summary.append(("fixed", len(fixed), {}))

    rng = np.random.default_rng(SEED)
    for prefix, deg_a, deg_b, count in RANDOM_GROUPS:
        max_empty = int(MAX_EMPTY_FRACTION * count)
        written, empty, draws = 0, 0, 0
        rejected = {}
        while written < count:
            draws += 1
            if draws > MAX_DRAWS_PER_PAIR * count:
                raise RuntimeError(f"{prefix}: too many rejected draws")
            a_rows = [[num(c) for c in p] for p in rng.uniform(*COORD_RANGE, size=(deg_a + 1, 2))]
            b_rows = [[num(c) for c in p] for p in rng.uniform(*COORD_RANGE, size=(deg_b + 1, 2))]
            hits, points, reason = check_pair(a_rows, b_rows)
            if reason is None and not hits:
                if empty >= max_empty:
                    reason = "no hit (quota full)"
                else:
                    empty += 1
            if reason is not None:
                rejected[reason] = rejected.get(reason, 0) + 1
                continue
            doc["cases"].append(case(f"{prefix}-{written:02d}", a_rows, b_rows, hits, points))
            written += 1
        rejected["empty pairs written"] = empty
        summary.append((prefix, written, rejected))

    return doc, summary


def dumps(doc):
    """Serialise with one case per line: compact, yet diff-friendly."""

    def enc(value):
        return json.dumps(value, allow_nan=False, separators=(",", ":"))

    lines = ["{", f' "generator": {enc(doc["generator"])},']
    sections = [key for key in doc if key != "generator"]
    for i, key in enumerate(sections):
        cases = doc[key]
        lines.append(f" {json.dumps(key)}: [")
        for j, item in enumerate(cases):
            lines.append("  " + enc(item) + ("," if j + 1 < len(cases) else ""))
        lines.append(" ]" + ("," if i + 1 < len(sections) else ""))
    lines.append("}")
    text = "\n".join(lines) + "\n"
    # The custom layout must still be exactly the same document.
    assert json.loads(text) == doc
    return text


def main():
    doc, summary = build()
    text = dumps(doc)
    OUTPUT.write_text(text, encoding="utf-8")
    total_hits = sum(len(c["hits"]) for c in doc["cases"])
    print(f"wrote {OUTPUT} ({len(doc['cases'])} cases, {total_hits} hits, {len(text)} bytes)")
    for kind, written, notes in summary:
        extra = "".join(f", {k}: {v}" for k, v in sorted(notes.items()))
        print(f"  {kind}: {written} cases{extra}")


if __name__ == "__main__":
    main()
