"""Generate Bezier-curve reference data for the casteljau test suite.

The values come from the independent PyPI package ``bezier`` so that the
Rust implementation in casteljau can be checked against a third-party
implementation rather than against itself.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_bezier_reference.py

This writes ``tests/data/bezier_reference.json``. The output is
deterministic: the random curves come from a fixed numpy seed and the file
is laid out in a fixed order, so running the script twice (with the pinned
versions) produces a byte-identical file.

File layout (all numbers are JSON floats that round-trip exactly to IEEE
double precision; a point or control point is a list of coordinates, and a
list of control points has one row per point):

    {
      "generator":  {"bezier": str, "numpy": str, "python": str},
      "evaluate":   [{"id", "nodes", "s", "points"}, ...],
      "hodograph":  [{"id", "nodes", "s", "vectors"}, ...],
      "subdivide":  [{"id", "nodes", "t", "left", "right"}, ...],
      "elevate":    [{"id", "nodes", "elevated"}, ...],
      "specialize": [{"id", "nodes", "a", "b", "nodes_out"}, ...]
    }

* ``evaluate``: curve points at parameters ``s``
  (``bezier.Curve.evaluate_multi``); some parameters lie outside [0, 1],
  where the polynomial is extrapolated.
* ``hodograph``: first derivative with respect to ``s``
  (``bezier.Curve.evaluate_hodograph``).
* ``subdivide``: the pieces on [0, t] and [t, 1]; for t = 0.5 these come
  from ``bezier.Curve.subdivide``, otherwise from ``specialize(0, t)`` and
  ``specialize(t, 1)``.
* ``elevate``: the same curve written with degree + 1
  (``bezier.Curve.elevate``).
* ``specialize``: control points of the curve restricted (or extended) to
  the parameter interval [a, b] (``bezier.Curve.specialize``); some
  intervals reach outside [0, 1].
"""

import json
import math
import platform
from pathlib import Path

import bezier
import numpy as np

# Seed for the random curves; changing it changes every random case.
SEED = 20261214

# Random curves: every degree in this range for every dimension below.
DIMENSIONS = (1, 2, 3, 4)
DEGREES = range(1, 10)
COORD_RANGE = (-10.0, 10.0)

# Hand-picked curves (rows are control points).
FIXED_CURVES = [
    ("fixed-2d-cubic-a", [[0, 0], [0.7, 1], [0.3, 1], [1, 0]]),
    (
        "fixed-3d-deg6",
        [
            [1, 0, 0],
            [0, -3, 0.5],
            [-3, 0, 0.75],
            [0, 3, 1],
            [3, 0, 1.5],
            [0, -3, 1.75],
            [-1, 0, 2],
        ],
    ),
    ("fixed-3d-cubic", [[0, 1, 1], [1, 1, 0], [4, 2, 0], [6, 1, 1]]),
    ("fixed-2d-cubic-b", [[0, 0], [1, 2], [3, 2], [2, 0]]),
]

# Parameters for point and derivative evaluation: the end points, interior
# values (some not exactly representable in binary) and two extrapolated
# values on either side of [0, 1].
EVAL_PARAMS = [-0.5, 0.0, 0.125, 0.3, 0.5, 2.0 / 3.0, 0.9, 1.0, 1.25]

# Split parameters; 0.5 goes through Curve.subdivide().
SPLIT_PARAMS = [0.5, 0.3, 0.8]

# Intervals for specialize(a, b): one inside [0, 1], the rest partly or
# wholly outside it.
INTERVALS = [
    (0.25, 0.75),
    (-0.5, 0.3),
    (0.9, 1.5),
    (0.2, 1.1),
    (1.0, 2.0),
]

OUTPUT = Path(__file__).resolve().parent / "bezier_reference.json"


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


def curves():
    """All curves, in a fixed order: (id, control-point rows as floats)."""
    out = [(name, [[float(c) for c in p] for p in pts]) for name, pts in FIXED_CURVES]
    rng = np.random.default_rng(SEED)
    for dim in DIMENSIONS:
        for degree in DEGREES:
            pts = rng.uniform(*COORD_RANGE, size=(degree + 1, dim))
            out.append((f"random-{dim}d-deg{degree}", [[num(c) for c in p] for p in pts]))
    return out


def build():
    """Compute every reference case and return the JSON document as a dict."""
    doc = {
        "generator": {
            "bezier": bezier.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
        },
        "evaluate": [],
        "hodograph": [],
        "subdivide": [],
        "elevate": [],
        "specialize": [],
    }

    for name, rows in curves():
        curve = to_curve(rows)

        points = curve.evaluate_multi(np.array(EVAL_PARAMS, dtype=np.float64))
        doc["evaluate"].append(
            {"id": name, "nodes": rows, "s": list(EVAL_PARAMS), "points": rows_of(points)}
        )

        vectors = [[num(c) for c in curve.evaluate_hodograph(s)[:, 0]] for s in EVAL_PARAMS]
        doc["hodograph"].append(
            {"id": name, "nodes": rows, "s": list(EVAL_PARAMS), "vectors": vectors}
        )

        for t in SPLIT_PARAMS:
            if t == 0.5:
                left, right = curve.subdivide()
            else:
                left, right = curve.specialize(0.0, t), curve.specialize(t, 1.0)
            doc["subdivide"].append(
                {
                    "id": f"{name}-t{t!r}",
                    "nodes": rows,
                    "t": t,
                    "left": rows_of(left.nodes),
                    "right": rows_of(right.nodes),
                }
            )

        doc["elevate"].append(
            {"id": name, "nodes": rows, "elevated": rows_of(curve.elevate().nodes)}
        )

        for a, b in INTERVALS:
            doc["specialize"].append(
                {
                    "id": f"{name}-[{a!r},{b!r}]",
                    "nodes": rows,
                    "a": a,
                    "b": b,
                    "nodes_out": rows_of(curve.specialize(a, b).nodes),
                }
            )

    return doc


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
