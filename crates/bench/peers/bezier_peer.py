"""Benchmark peer: time Bezier-curve evaluation in the PyPI package ``bezier``.

The casteljau benchmark harness runs this script to get comparison timings
from an independent implementation:

    PYTHON crates/bench/peers/bezier_peer.py REQUEST.json

where PYTHON is an interpreter with crates/bench/peers/requirements.txt
installed, for example:

    python3 -m venv /tmp/peer-venv \\
      && /tmp/peer-venv/bin/pip install -r crates/bench/peers/requirements.txt

REQUEST.json holds one object:

    {
      "task":        "evaluate_multi" | "evaluate_single",
      "nodes":       [[x0, y0, ...], [x1, y1, ...], ...],  # one row per control point
      "params_file": "/abs/path/params.f64",  # raw little-endian float64 values
      "count":       N,                       # how many values of the file to use
      "repeats":     R                        # number of timed runs
    }

Tasks:

* ``evaluate_multi``: one vectorised call ``curve.evaluate_multi(params)``
  over all N parameters per run.
* ``evaluate_single``: a Python loop calling ``curve.evaluate(s)`` once per
  parameter per run.
* ``triangle_barycentric_multi``: the nodes are a triangular patch of
  degree ``degree`` (in ``bezier``'s node order), the params file holds
  ``count`` barycentric triples (3 * count values), and one vectorised call
  ``Triangle.evaluate_barycentric_multi`` evaluates them all per run.
* ``intersect``: ``curve.intersect(other)`` called ``count`` times per run,
  where ``other`` is the curve of the request's ``other`` nodes (same
  layout as ``nodes``); ``params_file`` is not read. The checksum is the
  ``math.fsum`` of every ``s`` and ``t`` of the hits of one call.

The curve is built once, outside the timed region. Each run is timed with
``time.perf_counter`` and the fastest of the R runs is reported. The script
prints exactly one JSON object on a single line to stdout:

    {"peer": "bezier", "version": str, "numpy": str, "task": str,
     "count": N, "best_seconds": float, "checksum": float}

``checksum`` is the correctly rounded sum (``math.fsum``) of every
coordinate of every point computed in the last run, so it does not depend
on summation order and can be reproduced exactly on the Rust side.

On any error it prints ``{"error": "..."}`` and exits with status 2.
"""

import json
import math
import os
import sys
import time

import bezier
import numpy as np

TASKS = ("evaluate_multi", "evaluate_single", "intersect", "triangle_barycentric_multi")


class RequestError(Exception):
    """A problem with the request or its inputs; reported as JSON."""


def fail(message):
    """Print an error object and exit with status 2."""
    print(json.dumps({"error": message}))
    sys.exit(2)


def load_request(path):
    """Read and validate the request file; return its fields."""
    try:
        with open(path, encoding="utf-8") as f:
            req = json.load(f)
    except OSError as e:
        raise RequestError(f"cannot read request file {path!r}: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise RequestError(f"request file {path!r} is not valid JSON: {e}") from e
    if not isinstance(req, dict):
        raise RequestError("request must be a JSON object")

    for key in ("task", "nodes", "params_file", "count", "repeats"):
        if key not in req:
            raise RequestError(f"request is missing {key!r}")

    task = req["task"]
    if task not in TASKS:
        raise RequestError(f"unknown task {task!r}; expected one of {', '.join(TASKS)}")

    count, repeats = req["count"], req["repeats"]
    for key, value, least in (("count", count, 0), ("repeats", repeats, 1)):
        if not isinstance(value, int) or isinstance(value, bool) or value < least:
            raise RequestError(f"{key!r} must be an integer >= {least}")

    try:
        rows = np.array(req["nodes"], dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise RequestError(f"'nodes' must be a list of equal-length coordinate lists: {e}") from e
    if rows.ndim != 2 or rows.shape[0] < 1 or rows.shape[1] < 1:
        raise RequestError("'nodes' must be a non-empty list of non-empty coordinate lists")
    if not np.all(np.isfinite(rows)):
        raise RequestError("'nodes' must contain only finite numbers")

    return task, rows, str(req["params_file"]), count, repeats


def load_params(path, count):
    """Read the first `count` little-endian float64 values from `path`."""
    if not os.path.isfile(path):
        raise RequestError(f"params file {path!r} does not exist")
    params = np.fromfile(path, dtype="<f8", count=count)
    if params.size < count:
        raise RequestError(
            f"params file {path!r} holds {params.size} values, {count} requested"
        )
    if not np.all(np.isfinite(params)):
        raise RequestError(f"params file {path!r} contains non-finite values")
    # evaluate_multi wants native-order, contiguous float64.
    return np.ascontiguousarray(params, dtype=np.float64)


def bench_multi(curve, params, repeats):
    """Best time of `repeats` vectorised evaluations; checksum of the last."""
    best = math.inf
    result = None
    for _ in range(repeats):
        start = time.perf_counter()
        result = curve.evaluate_multi(params)
        best = min(best, time.perf_counter() - start)
    return best, math.fsum(result.ravel().tolist())


def bench_single(curve, params, repeats):
    """Best time of `repeats` loops of single-point evaluations."""
    values = [float(s) for s in params]  # plain Python floats, prepared untimed
    evaluate = curve.evaluate
    best = math.inf
    results = []
    for _ in range(repeats):
        results = [None] * len(values)
        start = time.perf_counter()
        for i, s in enumerate(values):
            results[i] = evaluate(s)
        best = min(best, time.perf_counter() - start)
    return best, math.fsum(c for point in results for c in point.ravel().tolist())


def bench_triangle(triangle, triples, repeats):
    """Best time of `repeats` vectorised triangle evaluations; checksum."""
    best = math.inf
    result = None
    for _ in range(repeats):
        start = time.perf_counter()
        result = triangle.evaluate_barycentric_multi(triples, verify=False)
        best = min(best, time.perf_counter() - start)
    return best, math.fsum(result.ravel().tolist())


def bench_intersect(curve, other, count, repeats):
    """Best time of `repeats` runs of `count` intersections; checksum of one."""
    best = math.inf
    hits = None
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(count):
            hits = curve.intersect(other)
        best = min(best, time.perf_counter() - start)
    return best, math.fsum(hits.ravel().tolist())


def main(argv):
    if len(argv) != 2:
        fail(f"usage: {os.path.basename(argv[0])} REQUEST.json")
    try:
        task, rows, params_file, count, repeats = load_request(argv[1])
        # bezier stores control points as columns: shape (dim, degree + 1).
        nodes = np.asfortranarray(rows.T)
        if task != "triangle_barycentric_multi":
            curve = bezier.Curve(nodes, degree=nodes.shape[1] - 1)
        if task == "triangle_barycentric_multi":
            with open(argv[1], encoding="utf-8") as f:
                degree = int(json.load(f)["degree"])
            triangle = bezier.Triangle(np.asfortranarray(rows.T), degree=degree)
            triples = load_params(params_file, 3 * count).reshape(count, 3)
            best, checksum = bench_triangle(triangle, np.asfortranarray(triples), repeats)
        elif task == "intersect":
            with open(argv[1], encoding="utf-8") as f:
                other_rows = np.array(json.load(f)["other"], dtype=np.float64)
            other_nodes = np.asfortranarray(other_rows.T)
            other = bezier.Curve(other_nodes, degree=other_nodes.shape[1] - 1)
            best, checksum = bench_intersect(curve, other, count, repeats)
        else:
            params = load_params(params_file, count)
            bench = bench_multi if task == "evaluate_multi" else bench_single
            best, checksum = bench(curve, params, repeats)
    except RequestError as e:
        fail(str(e))
    except Exception as e:  # anything unexpected still yields a JSON error
        fail(f"{type(e).__name__}: {e}")

    print(
        json.dumps(
            {
                "peer": "bezier",
                "version": bezier.__version__,
                "numpy": np.__version__,
                "task": task,
                "count": count,
                "best_seconds": best,
                "checksum": checksum,
            }
        )
    )


if __name__ == "__main__":
    main(sys.argv)
