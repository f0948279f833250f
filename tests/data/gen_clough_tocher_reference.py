"""Generate Clough-Tocher reference data for the casteljau tests.

The values come from scipy's ``CloughTocher2DInterpolator`` and its
``Delaunay`` triangulation (Qhull), so that casteljau's split surfaces are
checked against an independent implementation.

Run from the repository root:

    python3 -m venv /tmp/ref-venv \\
      && /tmp/ref-venv/bin/pip install -r tests/data/requirements.txt \\
      && /tmp/ref-venv/bin/python tests/data/gen_clough_tocher_reference.py

This writes ``tests/data/clough_tocher_reference.json``, deterministically.

Each case holds scattered points, values and the exact gradients of the
function that made them. scipy estimates its own gradients; to compare the
interpolants themselves the interpolator's ``grad`` array is replaced by the
exact gradients before evaluating (its element is the Clough-Tocher split
with the cross-boundary derivative taken along the line between the two
triangles' centroids). Layout:

    {
      "generator": {"scipy": str, "numpy": str, "python": str},
      "cases": [{
        "id": str, "points": [[x, y], ...], "values": [...],
        "gradients": [[gx, gy], ...],
        "triangles": [[i, j, k], ...],   # sorted indices, sorted list
        "queries": [[x, y], ...], "results": [...],
        "own_gradients": [[gx, gy], ...],  # scipy's estimate (tol 1e-6, 400 sweeps)
        "own_results": [...]                # the interpolant with those
      }, ...]
    }
"""

import json
import math
import platform
from pathlib import Path

import numpy as np
import scipy
from scipy.interpolate import CloughTocher2DInterpolator
from scipy.spatial import Delaunay

SEED = 20261216
OUTPUT = Path(__file__).resolve().parent / "clough_tocher_reference.json"


def num(x):
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite value in reference data: {value!r}")
    return value


def function(p):
    x, y = p[:, 0], p[:, 1]
    return np.sin(3 * x) * np.cos(2 * y) + 0.5 * x * y * y


def gradient(p):
    x, y = p[:, 0], p[:, 1]
    gx = 3 * np.cos(3 * x) * np.cos(2 * y) + 0.5 * y * y
    gy = -2 * np.sin(3 * x) * np.sin(2 * y) + x * y
    return np.stack([gx, gy], axis=1)


def case(rng, name, count):
    corners = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    pts = np.concatenate([corners, rng.uniform(0.0, 1.0, size=(count, 2))])
    values = function(pts)
    grads = gradient(pts)
    own = CloughTocher2DInterpolator(pts, values)
    queries = rng.uniform(0.02, 0.98, size=(400, 2))
    own_results = own(queries)
    own_grads = own.grad.reshape(len(pts), 2).copy()
    ip = CloughTocher2DInterpolator(pts, values)
    ip.grad = grads.reshape(ip.grad.shape).copy()
    results = ip(queries)
    tri = Delaunay(pts)
    triangles = sorted(sorted(int(i) for i in s) for s in tri.simplices)
    return {
        "id": name,
        "points": [[num(c) for c in p] for p in pts],
        "values": [num(v) for v in values],
        "gradients": [[num(c) for c in g] for g in grads],
        "triangles": triangles,
        "queries": [[num(c) for c in q] for q in queries],
        "results": [num(r) for r in results],
        "own_gradients": [[num(c) for c in g] for g in own_grads],
        "own_results": [num(r) for r in own_results],
    }


def build():
    rng = np.random.default_rng(SEED)
    return {
        "generator": {
            "scipy": scipy.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
        },
        "cases": [case(rng, "random-20", 20), case(rng, "random-200", 200)],
    }


def main():
    OUTPUT.write_text(json.dumps(build(), indent=1) + "\n")
    print(f"wrote {OUTPUT}")


if __name__ == "__main__":
    main()
