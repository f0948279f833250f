"""Benchmark peer: time B-spline evaluation and interpolation in ``scipy``.

The casteljau benchmark harness runs this script to get comparison timings
from an independent implementation (``scipy.interpolate``):

    PYTHON crates/bench/peers/scipy_peer.py REQUEST.json

where PYTHON is an interpreter with crates/bench/peers/requirements.txt
installed, for example:

    python3 -m venv /tmp/peer-venv \\
      && /tmp/peer-venv/bin/pip install -r crates/bench/peers/requirements.txt

REQUEST.json holds one object:

    {
      "task":        "bspline_eval" | "interp_cubic" | "surface_grid",
      "degree":      k,                       # bspline_eval only
      "knots":       [t0, t1, ...],           # bspline_eval only; full knot vector
      "coeffs":      [[x0, y0, ...], ...],    # bspline_eval only; one row per control point
      "dim":         D,                       # interp_cubic only; coordinates per point
      "degrees":     [p, q],                  # surface_grid only
      "knots_u", "knots_v": [...],            # surface_grid only; full knot vectors
      "net":         [[x, y, z], ...],        # surface_grid only; nu * nv points, row by row
      "nu", "nv":    K, L,                    # surface_grid only; grid sizes
      "params_file": "/abs/path/params.f64",  # raw little-endian float64 values
      "count":       N,                       # number of parameters / data points
      "repeats":     R                        # number of timed runs
    }

Tasks:

* ``bspline_eval``: ``scipy.interpolate.BSpline(knots, coeffs, degree)`` is
  built once, outside the timed region (coefficients as an (m, dim) array,
  len(knots) == m + degree + 1). Each run is one vectorised call
  ``spline(params)`` over the first N values of the params file.
* ``surface_grid``: ``scipy.interpolate.NdBSpline((knots_u, knots_v), c,
  (p, q))`` with ``c`` the net as an (nu, nv, 3) array, built once; the
  params file holds the K values of u then the L values of v, and the
  K * L points of the grid (u major) are formed outside the timed region.
  Each run is one vectorised call over all of them; N = K * L.
* ``interp_cubic``: the params file holds N strictly increasing abscissae
  followed by N * D ordinates (point by point: y[0][0..D], y[1][0..D], ...).
  Each run is one call ``make_interp_spline(x, y, k=3)`` with scipy's
  default not-a-knot end conditions.

Each run is timed with ``time.perf_counter`` and the fastest of the R runs
is reported. The script prints exactly one JSON object on a single line to
stdout:

    {"peer": "scipy", "version": str, "numpy": str, "task": str,
     "count": N, "best_seconds": float, "checksum": float}

``checksum`` is the correctly rounded sum (``math.fsum``) of the last run's
result, so it does not depend on summation order and can be reproduced
exactly on the Rust side: for ``bspline_eval`` every coordinate of every
evaluated point, for ``interp_cubic`` every entry of the interpolating
spline's coefficient array.

On any error it prints ``{"error": "..."}`` and exits with status 2.
"""

import json
import math
import os
import sys
import time

import numpy as np
import scipy
from scipy.interpolate import BSpline, CloughTocher2DInterpolator, NdBSpline, make_interp_spline

TASKS = ("bspline_eval", "interp_cubic", "surface_grid", "clough_tocher")

# Request keys every task needs, and those specific to one task.
COMMON_KEYS = ("task", "params_file", "count", "repeats")
TASK_KEYS = {
    "bspline_eval": ("degree", "knots", "coeffs"),
    "interp_cubic": ("dim",),
    "surface_grid": ("degrees", "knots_u", "knots_v", "net", "nu", "nv"),
    "clough_tocher": ("points",),
}


class RequestError(Exception):
    """A problem with the request or its inputs; reported as JSON."""


def fail(message):
    """Print an error object and exit with status 2."""
    print(json.dumps({"error": message}))
    sys.exit(2)


def int_field(req, key, least):
    """An integer field of the request that is at least `least`."""
    value = req[key]
    if not isinstance(value, int) or isinstance(value, bool) or value < least:
        raise RequestError(f"{key!r} must be an integer >= {least}")
    return value


def load_request(path):
    """Read and validate the request file; return it as a dict."""
    try:
        with open(path, encoding="utf-8") as f:
            req = json.load(f)
    except OSError as e:
        raise RequestError(f"cannot read request file {path!r}: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise RequestError(f"request file {path!r} is not valid JSON: {e}") from e
    if not isinstance(req, dict):
        raise RequestError("request must be a JSON object")

    for key in COMMON_KEYS:
        if key not in req:
            raise RequestError(f"request is missing {key!r}")
    task = req["task"]
    if task not in TASKS:
        raise RequestError(f"unknown task {task!r}; expected one of {', '.join(TASKS)}")
    for key in TASK_KEYS[task]:
        if key not in req:
            raise RequestError(f"request is missing {key!r} (needed by {task!r})")

    int_field(req, "count", 0)
    int_field(req, "repeats", 1)
    req["params_file"] = str(req["params_file"])
    return req


def load_spline(req):
    """Validate the spline fields of a bspline_eval request; build it."""
    degree = int_field(req, "degree", 0)
    try:
        knots = np.array(req["knots"], dtype=np.float64)
        coeffs = np.array(req["coeffs"], dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise RequestError(
            f"'knots' must be a list of numbers and 'coeffs' a list of "
            f"equal-length coordinate lists: {e}"
        ) from e
    if knots.ndim != 1:
        raise RequestError("'knots' must be a flat list of numbers")
    if coeffs.ndim != 2 or coeffs.shape[0] < degree + 1 or coeffs.shape[1] < 1:
        raise RequestError(
            f"'coeffs' must hold at least degree + 1 = {degree + 1} non-empty rows"
        )
    if knots.size != coeffs.shape[0] + degree + 1:
        raise RequestError(
            f"'knots' has {knots.size} entries; {coeffs.shape[0]} coefficients of "
            f"degree {degree} need {coeffs.shape[0] + degree + 1}"
        )
    if not (np.all(np.isfinite(knots)) and np.all(np.isfinite(coeffs))):
        raise RequestError("'knots' and 'coeffs' must contain only finite numbers")
    if np.any(np.diff(knots) < 0):
        raise RequestError("'knots' must be non-decreasing")
    return BSpline(knots, coeffs, degree)


def load_values(path, count):
    """Read the first `count` little-endian float64 values from `path`."""
    if not os.path.isfile(path):
        raise RequestError(f"params file {path!r} does not exist")
    values = np.fromfile(path, dtype="<f8", count=count)
    if values.size < count:
        raise RequestError(f"params file {path!r} holds {values.size} values, {count} requested")
    if not np.all(np.isfinite(values)):
        raise RequestError(f"params file {path!r} contains non-finite values")
    # scipy works fastest on native-order, contiguous float64.
    return np.ascontiguousarray(values, dtype=np.float64)


def best_of(repeats, run):
    """Call `run()` `repeats` times; the fastest time and the last result."""
    best = math.inf
    result = None
    for _ in range(repeats):
        start = time.perf_counter()
        result = run()
        best = min(best, time.perf_counter() - start)
    return best, result


def bench_bspline_eval(req):
    """Vectorised evaluation of one spline at every parameter."""
    spline = load_spline(req)
    params = load_values(req["params_file"], req["count"])
    best, points = best_of(req["repeats"], lambda: spline(params))
    return best, math.fsum(points.ravel().tolist())


def bench_interp_cubic(req):
    """Cubic not-a-knot interpolation of N points of dimension D."""
    count = req["count"]
    dim = int_field(req, "dim", 1)
    if count < 4:
        raise RequestError("'count' must be at least 4 for cubic interpolation")
    values = load_values(req["params_file"], count * (dim + 1))
    x = values[:count]
    y = values[count:].reshape(count, dim)
    if np.any(np.diff(x) <= 0):
        raise RequestError("the abscissae in the params file must be strictly increasing")
    best, spline = best_of(req["repeats"], lambda: make_interp_spline(x, y, k=3))
    return best, math.fsum(np.asarray(spline.c).ravel().tolist())


def bench_surface_grid(req):
    """Vectorised evaluation of a tensor-product B-spline on a grid."""
    p, q = (int(d) for d in req["degrees"])
    ku = np.array(req["knots_u"], dtype=np.float64)
    kv = np.array(req["knots_v"], dtype=np.float64)
    net = np.array(req["net"], dtype=np.float64)
    rows, cols = ku.size - p - 1, kv.size - q - 1
    if net.shape != (rows * cols, 3):
        raise RequestError(f"'net' must hold {rows} x {cols} points of 3 coordinates")
    nu, nv = int_field(req, "nu", 1), int_field(req, "nv", 1)
    if nu * nv != req["count"]:
        raise RequestError("'count' must be nu * nv")
    values = load_values(req["params_file"], nu + nv)
    uu, vv = np.meshgrid(values[:nu], values[nu:], indexing="ij")
    xi = np.ascontiguousarray(np.stack([uu.ravel(), vv.ravel()], axis=-1))
    spline = NdBSpline((ku, kv), net.reshape(rows, cols, 3), (p, q))
    best, points = best_of(req["repeats"], lambda: spline(xi))
    return best, math.fsum(points.ravel().tolist())


def bench_clough_tocher(req):
    """Build the Clough-Tocher interpolant of `points` scattered values and
    evaluate it at `count` queries; the params file holds the points (x, y
    pairs), their values, then the queries (x, y pairs)."""
    n, m = int_field(req, "points", 3), req["count"]
    values = load_values(req["params_file"], 3 * n + 2 * m)
    pts = values[: 2 * n].reshape(n, 2)
    z = values[2 * n : 3 * n]
    queries = np.ascontiguousarray(values[3 * n :].reshape(m, 2))

    def run():
        return CloughTocher2DInterpolator(pts, z)(queries)

    best, result = best_of(req["repeats"], run)
    if not np.all(np.isfinite(result)):
        raise RequestError("a query lies outside the convex hull of the points")
    return best, math.fsum(result.ravel().tolist())


BENCHES = {
    "bspline_eval": bench_bspline_eval,
    "interp_cubic": bench_interp_cubic,
    "surface_grid": bench_surface_grid,
    "clough_tocher": bench_clough_tocher,
}


def main(argv):
    if len(argv) != 2:
        fail(f"usage: {os.path.basename(argv[0])} REQUEST.json")
    try:
        req = load_request(argv[1])
        best, checksum = BENCHES[req["task"]](req)
    except RequestError as e:
        fail(str(e))
    except Exception as e:  # anything unexpected still yields a JSON error
        fail(f"{type(e).__name__}: {e}")

    print(
        json.dumps(
            {
                "peer": "scipy",
                "version": scipy.__version__,
                "numpy": np.__version__,
                "task": req["task"],
                "count": req["count"],
                "best_seconds": best,
                "checksum": checksum,
            }
        )
    )


if __name__ == "__main__":
    main(sys.argv)
