"""Generate triangular Bezier patch reference data for the casteljau tests.

The values come from the independent PyPI package ``bezier`` (its
``Triangle``), so that casteljau's triangular patches are checked against a
third-party implementation rather than against themselves.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_triangle_reference.py

This writes ``tests/data/triangle_reference.json``, deterministically (fixed
numpy seed, fixed order).

Layout (points are lists of coordinates; a net lists its control points in
``bezier``'s node order: rows parallel to the edge where the third
barycentric coordinate vanishes, from that edge up, i.e. for degree 2
b200, b110, b020, b101, b011, b002, exponents of (l1, l2, l3)):

    {
      "generator": {"bezier": str, "numpy": str, "python": str},
      "cases": [{
        "id": str, "degree": int, "nodes": [[...], ...],
        "barycentric": [[l1, l2, l3], ...], "points": [[...], ...],
        "cartesian": [[s, t], ...], "cartesian_points": [[...], ...],
        "subdivide": [nodes_a, nodes_b, nodes_c, nodes_d],
        "elevated": nodes
      }, ...]
    }

* ``points``: ``Triangle.evaluate_barycentric`` at ``barycentric`` (some
  outside the triangle, where the polynomial is extended; ``bezier``
  checks its weights unless told not to, ``verify=False``).
* ``cartesian_points``: ``Triangle.evaluate_cartesian(s, t)``, the point
  with barycentric coordinates (1 - s - t, s, t).
* ``subdivide``: ``Triangle.subdivide()``: the corner triangle at l1 = 1,
  the middle one (turned half round: its corners are the midpoints
  opposite l1, l2, l3 in that order), the corner at l2 = 1, the corner at
  l3 = 1.
* ``elevated``: ``Triangle.elevate()``.
"""

import json
import math
import platform
from pathlib import Path

import bezier
import numpy as np

SEED = 20261216
DIMENSIONS = (1, 2, 3)
DEGREES = range(1, 8)
COORD_RANGE = (-10.0, 10.0)
BARYCENTRIC = [
    (1.0, 0.0, 0.0),
    (0.0, 1.0, 0.0),
    (0.0, 0.0, 1.0),
    (1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0),
    (0.2, 0.3, 0.5),
    (0.125, 0.625, 0.25),
    (0.7, 0.05, 0.25),
    (-0.25, 0.5, 0.75),
    (1.25, -0.5, 0.25),
]
CARTESIAN = [(0.0, 0.0), (0.25, 0.5), (0.1, 0.8), (0.6, 0.3), (1.2, -0.1)]
OUTPUT = Path(__file__).resolve().parent / "triangle_reference.json"


def num(x):
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value in reference data: {value!r}")
    return value


def rows_of(nodes):
    return [[num(c) for c in column] for column in np.asarray(nodes).T]


def point(p):
    return [num(c) for c in np.asarray(p).ravel()]


def build():
    rng = np.random.default_rng(SEED)
    cases = []
    for dim in DIMENSIONS:
        for degree in DEGREES:
            count = (degree + 1) * (degree + 2) // 2
            pts = rng.uniform(*COORD_RANGE, size=(dim, count))
            tri = bezier.Triangle(np.asfortranarray(pts), degree=degree, copy=True)
            cases.append(
                {
                    "id": f"random-{dim}d-deg{degree}",
                    "degree": degree,
                    "nodes": rows_of(pts),
                    "barycentric": [list(b) for b in BARYCENTRIC],
                    "points": [point(tri.evaluate_barycentric(*b, verify=False)) for b in BARYCENTRIC],
                    "cartesian": [list(c) for c in CARTESIAN],
                    "cartesian_points": [
                        point(tri.evaluate_cartesian(*c, verify=False)) for c in CARTESIAN
                    ],
                    "subdivide": [rows_of(t.nodes) for t in tri.subdivide()],
                    "elevated": rows_of(tri.elevate().nodes),
                }
            )
    return {
        "generator": {
            "bezier": bezier.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
        },
        "cases": cases,
    }


def main():
    OUTPUT.write_text(json.dumps(build(), indent=1) + "\n")
    print(f"wrote {OUTPUT}")


if __name__ == "__main__":
    main()
